// JSON files: pretty-printed (two-space indent) with a final newline; the atomic variant writes PATH.tmp and renames
// it over PATH, so that a reader polling the file (the run's telemetry, rewritten every second) never sees half of
// one.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace shipsim::tools {

// false if the file could not be written
bool WriteJsonFile(const std::string& path, const nlohmann::json& j);
bool WriteJsonFileAtomically(const std::string& path, const nlohmann::json& j);

}  // namespace shipsim::tools
