#include "tools/output/json_file.h"

#include <filesystem>
#include <fstream>

namespace shipsim::tools {

bool WriteJsonFile(const std::string& path, const nlohmann::json& j) {
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  return static_cast<bool>(f);
}

bool WriteJsonFileAtomically(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  if (!WriteJsonFile(tmp, j)) return false;
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

}  // namespace shipsim::tools
