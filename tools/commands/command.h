// How a subcommand registers: `CommandHandler Add<Name>Command(CLI::App* parent)` adds the subcommand to `parent`
// with its options and returns the handler that runs it once the command line is parsed (post-parse fix-ups such as
// `run --speed max` included). shipsim.cc is a table of these; a group (`panel`) is one, with a table of its own.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>

namespace shipsim::tools {

struct CommandHandler {
  CLI::App* command = nullptr;  // the subcommand the Add function created
  std::function<int()> run;     // its exit code
};

using AddCommandFn = CommandHandler (*)(CLI::App* parent);

// The start of every Add<Name>Command: the subcommand under `parent` and its options object, which the handler
// shares (the options are filled while parsing, read when the handler runs).
template <class Options>
std::pair<CLI::App*, std::shared_ptr<Options>> NewCommand(CLI::App* parent, const std::string& name,
                                                          const std::string& help) {
  return {parent->add_subcommand(name, help), std::make_shared<Options>()};
}

// Registers every command under `parent` and returns the handler that runs the one the command line chose (exit 2
// when none was: the parser's require_subcommand normally rules that out).
CommandHandler AddCommandTable(CLI::App* parent, std::initializer_list<AddCommandFn> commands);

}  // namespace shipsim::tools
