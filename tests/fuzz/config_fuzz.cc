// libFuzzer target: the ship and scenario files (config/config.h) through the loaders' real entry points. The input
// is a YAML file's content; it is written to scenarios/input.yaml in a scratch directory whose ships/, hulls/
// and hydro/ link to the repository's config/ folders, so that a scenario's `ship: ../ships/s175.yaml` (and a
// ship's `../hulls/...`, a scenario's `../hydro/...`) resolve as for the shipped files. It goes through CheckFile
// (which tells ship from scenario), LoadShipFile and LoadScenarioFile. Checked besides "no crash, no sanitizer
// report, no exception": an error list is never empty on failure, and every diagnostic has a message and names a
// file (the input's, or for a scenario's ship the ship file's).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "config/config.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/support/source_dir.h"

namespace {

using namespace shipsim::config;
using shipsim::fuzz::Fail;
namespace fs = std::filesystem;

class ScratchTree {
 public:
  ScratchTree() {
    const char* tmp = std::getenv("TMPDIR");
    root_ = fs::path(tmp && *tmp ? tmp : "/tmp") / ("shipsim_fuzz_config_" + std::to_string(getpid()));
    std::error_code ec;
    fs::remove_all(root_, ec);
    fs::create_directories(root_ / "scenarios");
    for (const char* d : {"ships", "hulls", "hydro"})
      fs::create_directory_symlink(fs::path(shipsim_test::SourceDir()) / "config" / d, root_ / d);
  }
  ~ScratchTree() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  std::string Write(const uint8_t* data, size_t size) const {
    const std::string path = (root_ / "scenarios" / "input.yaml").string();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) Fail("cannot create " + path);
    if (size > 0 && std::fwrite(data, 1, size, f) != size) Fail("cannot write " + path);
    std::fclose(f);
    return path;
  }

 private:
  fs::path root_;
};

void CheckDiagnostics(const Diagnostics& d, const char* what) {
  for (const Diagnostic& x : d) {
    if (x.message.empty()) Fail(std::string(what) + ": a diagnostic without a message: " + Format(x));
    if (x.file.empty()) Fail(std::string(what) + ": a diagnostic that names no file: " + Format(x));
    if (x.line < 0) Fail(std::string(what) + ": a negative line: " + Format(x));
  }
}

template <typename T>
void CheckResult(const std::expected<T, Diagnostics>& r, const char* what) {
  if (r) return;
  if (r.error().empty()) Fail(std::string(what) + ": failed with no diagnostic");
  CheckDiagnostics(r.error(), what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ScratchTree tree;
  const std::string path = tree.Write(data, size);
  try {
    CheckDiagnostics(CheckFile(path), "CheckFile");
    CheckResult(LoadShipFile(path), "LoadShipFile");
    CheckResult(LoadScenarioFile(path), "LoadScenarioFile");
    CheckResult(LoadHullGeometry(path), "LoadHullGeometry");
  } catch (const std::exception& e) {
    Fail(std::string("a loader threw: ") + e.what());
  }
  return 0;
}
