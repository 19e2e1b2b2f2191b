#include "tools/session/panel_cache.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>

#ifndef SHIPSIM_PANEL_ASSEMBLY_SHA256
#error "SHIPSIM_PANEL_ASSEMBLY_SHA256 (the assembly sources' hash, tools/CMakeLists.txt) must be defined"
#endif

namespace shipsim::tools {
namespace {
namespace fs = std::filesystem;
constexpr char kMagic[] = "SHIPSIM-BSYS-1\n";  // 15 bytes and the terminator, not written
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::size_t kKeySize = 64;

uint64_t Checksum(const double* data, std::size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) {
    uint64_t w;
    std::memcpy(&w, data + i, sizeof w);
    h = (h ^ w) * 0x100000001b3ull;
    h ^= h >> 31;
  }
  return h;
}

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

// Reads `path` into an operator; the reason it is unusable otherwise.
std::expected<Eigen::MatrixXd, std::string> ReadOperator(const fs::path& path, const std::string& key, int n_body,
                                                         int n_fs) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::unexpected("cannot be opened");
  char magic[kMagicSize];
  char file_key[kKeySize];
  int64_t nb = 0, nf = 0;
  in.read(magic, kMagicSize);
  in.read(file_key, kKeySize);
  in.read(reinterpret_cast<char*>(&nb), sizeof nb);
  in.read(reinterpret_cast<char*>(&nf), sizeof nf);
  if (!in) return std::unexpected("truncated header");
  if (std::memcmp(magic, kMagic, kMagicSize) != 0) return std::unexpected("not a shipsim system file");
  if (std::string(file_key, kKeySize) != key) return std::unexpected("another key inside");
  if (nb != n_body || nf != n_fs)
    return std::unexpected(fmt::format("{} + {} panels inside, {} + {} expected", nb, nf, n_body, n_fs));
  const Eigen::Index n = n_body + n_fs;
  Eigen::MatrixXd op(n, n);
  in.read(reinterpret_cast<char*>(op.data()), static_cast<std::streamsize>(sizeof(double) * op.size()));
  uint64_t sum = 0;
  in.read(reinterpret_cast<char*>(&sum), sizeof sum);
  if (!in) return std::unexpected("truncated");
  if (in.peek() != std::char_traits<char>::eof()) return std::unexpected("longer than its header says");
  if (Checksum(op.data(), static_cast<std::size_t>(op.size())) != sum) return std::unexpected("bad checksum");
  return op;
}

std::expected<void, std::string> WriteOperator(const fs::path& path, const std::string& key,
                                               const panel::BoundarySystem& s) {
  const Eigen::MatrixXd& op = s.solution_operator();
  const fs::path tmp = path.string() + fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return std::unexpected(fmt::format("cannot create {}", tmp.string()));
    const int64_t nb = s.n_body(), nf = s.n_fs();
    const uint64_t sum = Checksum(op.data(), static_cast<std::size_t>(op.size()));
    out.write(kMagic, kMagicSize);
    out.write(key.data(), kKeySize);
    out.write(reinterpret_cast<const char*>(&nb), sizeof nb);
    out.write(reinterpret_cast<const char*>(&nf), sizeof nf);
    out.write(reinterpret_cast<const char*>(op.data()), static_cast<std::streamsize>(sizeof(double) * op.size()));
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      return std::unexpected(fmt::format("writing {} failed (disk full?)", tmp.string()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return std::unexpected(fmt::format("cannot rename into {}: {}", path.string(), ec.message()));
  }
  return {};
}

// Removes the least recently used files until the directory holds at most max_bytes (the file just written kept).
void Evict(const fs::path& dir, std::uint64_t max_bytes, const fs::path& keep,
           const std::function<void(const std::string&)>& say) {
  struct Entry {
    fs::path path;
    std::uint64_t bytes;
    fs::file_time_type used;
  };
  std::vector<Entry> files;
  std::uint64_t total = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec) || e.path().extension() != ".bsys") continue;
    const std::uint64_t b = e.file_size(ec);
    files.push_back({e.path(), b, e.last_write_time(ec)});
    total += b;
  }
  std::sort(files.begin(), files.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const Entry& f : files) {
    if (total <= max_bytes) break;
    if (f.path == keep) continue;
    if (fs::remove(f.path, ec)) {
      total -= f.bytes;
      if (say) say(fmt::format("panel system cache: removed {} (least recently used; the cache is over {:.1f} GB)",
                               f.path.string(), static_cast<double>(max_bytes) / 1e9));
    }
  }
}
}  // namespace

std::string DefaultPanelCacheDir() {
  if (std::string d = Env("SHIPSIM_CACHE_DIR"); !d.empty()) return d;
  if (std::string d = Env("XDG_CACHE_HOME"); !d.empty()) return d + "/shipsim/panel";
  if (std::string d = Env("HOME"); !d.empty()) return d + "/.cache/shipsim/panel";
  return {};
}

std::string PanelCacheKey(const panel::Mesh& body, const panel::Mesh& free_surface,
                          const panel::BoundarySystemOptions& options) {
  // 32 hex digits of the fingerprint and the first 32 of the sources' SHA-256
  return panel::BoundarySystemFingerprint(body, free_surface, options) +
         std::string(SHIPSIM_PANEL_ASSEMBLY_SHA256).substr(0, 32);
}

const char* PanelCacheOutcomeName(PanelCacheOutcome o) {
  switch (o) {
    case PanelCacheOutcome::kOff: return "off";
    case PanelCacheOutcome::kHit: return "hit";
    case PanelCacheOutcome::kMiss: return "miss";
    case PanelCacheOutcome::kUnusable: return "unusable";
  }
  return "?";
}

std::expected<panel::BoundarySystem, std::string> CachedBoundarySystem(
    const panel::Mesh& body, const panel::Mesh& free_surface, const panel::BoundarySystemOptions& options,
    const PanelCache& cache, const panel::ProgressFn& progress, const std::function<void(const std::string&)>& say,
    PanelCacheOutcome* outcome, std::string* file) {
  auto set = [&](PanelCacheOutcome o) {
    if (outcome) *outcome = o;
  };
  if (cache.dir.empty() || options.mode != panel::SolveMode::kOperator) {
    set(PanelCacheOutcome::kOff);
    return panel::BoundarySystem::Build(body, free_surface, options, progress);
  }
  const std::string key = PanelCacheKey(body, free_surface, options);
  const fs::path dir(cache.dir), path = dir / (key + ".bsys");
  if (file) *file = path.string();
  std::error_code ec;
  PanelCacheOutcome result = PanelCacheOutcome::kMiss;
  if (fs::exists(path, ec)) {
    const auto t0 = std::chrono::steady_clock::now();
    auto op = ReadOperator(path, key, body.size(), free_surface.size());
    if (op) {
      auto s = panel::BoundarySystem::FromOperator(body.size(), free_surface.size(), std::move(*op), options);
      if (s) {
        fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // recently used
        if (say)
          say(fmt::format("panel system: from the cache {} ({:.2f} GB in {:.1f} s)", path.string(),
                          static_cast<double>(fs::file_size(path, ec)) / 1e9,
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
        set(PanelCacheOutcome::kHit);
        return s;
      }
      op = std::unexpected(s.error());
    }
    if (say) say(fmt::format("panel system cache: {} is not used ({}): building the system anew", path.string(),
                             op.error()));
    result = PanelCacheOutcome::kUnusable;
  }
  set(result);
  auto built = panel::BoundarySystem::Build(body, free_surface, options, progress);
  if (!built) return built;
  fs::create_directories(dir, ec);
  if (auto w = WriteOperator(path, key, *built); !w) {
    if (say) say(fmt::format("panel system cache: not written ({}); the next start builds it again", w.error()));
    return built;
  }
  if (say) say(fmt::format("panel system: kept in the cache {} for the next start", path.string()));
  Evict(dir, cache.max_bytes, path, say);
  return built;
}

}  // namespace shipsim::tools
