#include "tools/commands/command.h"

#include <vector>

#include <CLI/CLI.hpp>

namespace shipsim::tools {

CommandHandler AddCommandTable(CLI::App* parent, std::initializer_list<AddCommandFn> commands) {
  std::vector<CommandHandler> handlers;
  for (AddCommandFn add : commands) handlers.push_back(add(parent));
  return {parent, [handlers = std::move(handlers)] {
            for (const CommandHandler& h : handlers) {
              if (h.command->parsed()) return h.run();
            }
            return 2;
          }};
}

}  // namespace shipsim::tools
