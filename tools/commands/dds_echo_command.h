// `shipsim dds-echo [TOPIC...]`: subscribe to shipsim's DDS topics and print every sample as one JSON line.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/commands/command.h"

namespace shipsim::tools {

struct DdsEchoOptions {
  std::vector<std::string> topics;  // empty: all four
  uint32_t domain_id = 0;
  std::string config_file;
  int count = 0;                    // exit 0 after this many samples; 0 = until a signal
  double timeout_s = 0;             // exit 3 if no sample by then; 0 = wait forever
};
// One {"topic": ..., "data": {...}} line per sample on stdout, line-buffered. Exit 0, 2 bad topic, 1 DDS error,
// 3 timeout.
int DdsEchoMain(const DdsEchoOptions& opt);
CommandHandler AddDdsEchoCommand(CLI::App* parent);

}  // namespace shipsim::tools
