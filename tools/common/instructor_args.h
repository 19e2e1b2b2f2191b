// An instructor command as the user writes it (an action and its values as text), parsed into a request for
// bridge/dds_client.h. Shared by `shipsim instructor` (its command line) and `shipsim station` (the page's orders),
// so that both go through the same checks: the syntax here, the ranges in the simulator (bridge/validation.h).
#pragma once

#include <expected>
#include <string>
#include <vector>

#include "bridge/dds_client.h"

namespace shipsim::tools {

// The actions: "pause", "resume", "reset", "waves", "rudder", "telegraph".
bool IsInstructorAction(const std::string& action);

// `action` with `args`: waves H_M T_S FROM_DEG | waves jonswap|pm HS_M TP_S FROM_DEG [gamma G] [spreading S]
// [directions M] [components N] [seed K] | rudder DEG | telegraph RPM; none for pause, resume, reset. Values go out
// as given (range checks are the simulator's); the error names the action and the offending value, e.g.
// "rudder: 'abc' is not a number".
std::expected<bridge::InstructorRequest, std::string> ParseInstructorArgs(const std::string& action,
                                                                          const std::vector<std::string>& args,
                                                                          const std::string& ship_id);

// One line for the log: "waves H 3.5 m, T 8.86 s, from 0 deg", "rudder 35 deg", ...
std::string DescribeInstructorRequest(const bridge::InstructorRequest& r);

}  // namespace shipsim::tools
