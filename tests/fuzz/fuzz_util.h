// What the fuzz targets share: a scratch file for the loaders that take a path, and the check that an error that
// comes back as a value says something.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace shipsim::fuzz {

// Reports a broken contract (not a sanitizer's finding) the way libFuzzer reports a crash: message, then abort,
// so that the input is kept as a crash file.
[[noreturn]] inline void Fail(std::string_view what) {
  std::fprintf(stderr, "fuzz contract broken: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

// One scratch file per process (libFuzzer runs one input at a time in a process), in TMPDIR or /tmp, with the
// given suffix; rewritten for every input; removed at exit.
class ScratchFile {
 public:
  explicit ScratchFile(std::string_view suffix) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/shipsim_fuzz_" + std::to_string(getpid()) + std::string(suffix);
  }
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& Write(const uint8_t* data, size_t size) const {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) Fail("cannot create the scratch file " + path_);
    if (size > 0 && std::fwrite(data, 1, size, f) != size) Fail("cannot write the scratch file " + path_);
    std::fclose(f);
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace shipsim::fuzz
