// Every ship and scenario file in config/ (found at run time, so files added later are covered) loads cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "config/config.h"
#include "tests/config/test_util.h"
#include "tests/support/source_dir.h"

namespace shipsim::config {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> YamlFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(entry.path());
  }
  std::ranges::sort(files);
  return files;
}

TEST(ShippedFiles, EveryShipFileLoads) {
  const auto files = YamlFiles(fs::path(shipsim_test::SourceDir()) / "config" / "ships");
  EXPECT_TRUE(std::ranges::any_of(files, [](const fs::path& p) { return p.filename() == "s175.yaml"; }));
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const auto ship = LoadShipFile(f.string());
    EXPECT_TRUE(ship.has_value()) << testing::Dump(ship.error());
    EXPECT_TRUE(CheckFile(f.string()).empty());
  }
}

TEST(ShippedFiles, EveryScenarioFileLoads) {
  for (const auto& f : YamlFiles(fs::path(shipsim_test::SourceDir()) / "config" / "scenarios")) {
    SCOPED_TRACE(f.string());
    const auto sc = LoadScenarioFile(f.string());
    EXPECT_TRUE(sc.has_value()) << testing::Dump(sc.error());
    EXPECT_TRUE(CheckFile(f.string()).empty());
  }
}

TEST(ShippedFiles, RelativePathsFromTheRepositoryRoot) {
  // The tests run with the repository root as working directory, as `shipsim check-config` users do.
  EXPECT_TRUE(CheckFile("config/ships/s175.yaml").empty()) << testing::Dump(CheckFile("config/ships/s175.yaml"));
}

}  // namespace
}  // namespace shipsim::config
