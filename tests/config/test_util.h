// Helpers for the config loader tests: temp files, one-line edits of fixture texts, diagnostic matchers.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <expected>
#include <string>
#include <string_view>

#include "config/config.h"
#include "tests/support/source_dir.h"

namespace shipsim::config::testing {

namespace fs = std::filesystem;

inline std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The text of tests/testdata/config/NAME.
inline std::string Fixture(std::string_view name) {
  const fs::path path = fs::path(shipsim_test::SourceDir()) / "tests" / "testdata" / "config" / name;
  const std::string text = ReadText(path);
  EXPECT_FALSE(text.empty()) << "missing fixture " << path;
  return text;
}

// `text` with its only occurrence of `from` replaced by `to`.
inline std::string Replace(const std::string& text, std::string_view from, std::string_view to) {
  const size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "'" << from << "' not in the text";
  if (pos == std::string::npos) return text;
  EXPECT_EQ(text.find(from, pos + 1), std::string::npos) << "'" << from << "' occurs more than once";
  std::string out = text;
  out.replace(pos, from.size(), to);
  return out;
}

// 1-based line of the first occurrence of `needle`, 0 if absent.
inline int LineOf(const std::string& text, std::string_view needle) {
  const size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << "'" << needle << "' not in the text";
  if (pos == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

inline std::string Dump(const Diagnostics& diags) {
  std::string out;
  for (const auto& d : diags) out += "  " + Format(d) + "\n";
  return out;
}

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("shipsim_config_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return dir_; }
  // Writes `text` to DIR/name (creating subdirectories) and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

 private:
  fs::path dir_;
};

// True if some diagnostic is exactly at file:line with `key` and its formatted text contains `message`.
inline ::testing::AssertionResult HasDiagnostic(const Diagnostics& diags, const std::string& file, int line,
                                                const std::string& key, std::string_view message) {
  const std::string prefix = file + ":" + std::to_string(line) + ": " + (key.empty() ? "" : key + ": ");
  for (const auto& d : diags) {
    const std::string f = Format(d);
    if (d.file == file && d.line == line && d.key == key && f.starts_with(prefix) &&
        f.find(message) != std::string::npos) {
      return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure() << "no diagnostic '" << prefix << "...' containing '" << message << "'; got:\n"
                                       << Dump(diags);
}

// Exactly one diagnostic, and it matches.
inline ::testing::AssertionResult IsSingleDiagnostic(const Diagnostics& diags, const std::string& file, int line,
                                                     const std::string& key, std::string_view message) {
  if (diags.size() != 1) {
    return ::testing::AssertionFailure() << "expected 1 diagnostic, got " << diags.size() << ":\n" << Dump(diags);
  }
  return HasDiagnostic(diags, file, line, key, message);
}

// A ship file in DIR/ships/ship.yaml and scenarios in DIR/scenarios/.
class ScenarioFixture : public ::testing::Test {
 protected:
  ScenarioFixture() : ship_path_(dir_.Write("ships/ship.yaml", Fixture("mmg_ship.yaml"))) {}

  std::expected<Scenario, Diagnostics> Load(const std::string& text) {
    path_ = dir_.Write("scenarios/scenario.yaml", text);
    return LoadScenarioFile(path_);
  }
  Diagnostics Fail(const std::string& text) {
    const auto r = Load(text);
    EXPECT_FALSE(r.has_value()) << "loaded although it should not";
    return r ? Diagnostics{} : r.error();
  }
  Scenario Ok(const std::string& text) {
    const auto r = Load(text);
    EXPECT_TRUE(r.has_value()) << Dump(r.error());
    return r.value_or(Scenario{});
  }
  std::string ShipPath() const { return (dir_.path() / "ships" / "ship.yaml").lexically_normal().string(); }

  TempDir dir_;
  std::string ship_path_;
  std::string path_;
};

}  // namespace shipsim::config::testing
