#include "tools/commands/check_config_command.h"

#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "config/config.h"

namespace shipsim::tools {

int CheckConfigMain(const std::vector<std::string>& files) {
  int bad = 0;
  for (const auto& f : files) {
    const auto diags = config::CheckFile(f);
    for (const auto& d : diags) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
    if (!diags.empty()) ++bad;
  }
  if (bad == 0) std::fprintf(stderr, "%zu file(s) valid\n", files.size());
  return bad == 0 ? 0 : 2;
}

CommandHandler AddCheckConfigCommand(CLI::App* parent) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* c = parent->add_subcommand(
      "check-config", "Validate ship and scenario files: exit 0 if all are valid, 2 if not; each error on stderr as "
                      "FILE:LINE: KEY: message");
  c->add_option("FILE", *files, "ship or scenario files")->required();
  return {c, [files] { return CheckConfigMain(*files); }};
}

}  // namespace shipsim::tools
