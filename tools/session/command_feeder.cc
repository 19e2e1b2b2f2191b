#include "tools/session/command_feeder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shipsim::tools {

CommandFeeder::CommandFeeder(CommandInbox* inbox, std::vector<TimedCommand> commands)
    : inbox_(inbox), commands_(std::move(commands)) {
  std::stable_sort(commands_.begin(), commands_.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
}

void CommandFeeder::Feed() {
  while (next_ < commands_.size() && inbox_->Push(commands_[next_])) ++next_;
  if (next_ == commands_.size()) {
    inbox_->Close();
  } else {
    inbox_->SetWatermark(std::nextafter(commands_[next_].t_s, -std::numeric_limits<double>::infinity()));
  }
}

}  // namespace shipsim::tools
