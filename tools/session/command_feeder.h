// Feeds timed commands (a scenario's script, a replayed CAN log) into a loop inbox ahead of the loop, raising the
// inbox's watermark as it goes, so that a deterministic run applies each at its tick whatever the thread timing.
#pragma once

#include <vector>

#include "rt_core/loop/loop.h"

namespace shipsim::tools {

class CommandFeeder {
 public:
  CommandFeeder(CommandInbox* inbox, std::vector<TimedCommand> commands);
  // Pushes what fits; closes the inbox after the last command. Call it until the loop ends.
  void Feed();

 private:
  CommandInbox* inbox_;
  std::vector<TimedCommand> commands_;
  size_t next_ = 0;
};

}  // namespace shipsim::tools
