// The panel solver's factorised system kept on disk, so that the second start of a live-coupled scenario skips the
// assembly, the LU factorisation and the solution operator (about 25 s for the S-175's 820 + 4,674 panels; the
// operator is N^2 doubles, 0.24 GB there). docs/live_coupling.md, "Start-up".
//
// Key: BoundarySystemFingerprint (the meshes' panels bit for bit, far_ratio, mode, deterministic) and the version of
// the code that assembles and factorises (a SHA-256 of its sources, taken when CMake configures: rt_core/panel's
// bvp, influence, det_linalg and the det_math transcendentals). A file is `<dir>/<key>.bsys`:
//   "SHIPSIM-BSYS-1\n", the key (64 bytes), n_body, n_fs (int64), the operator (N^2 doubles, column-major, this
//   machine's byte order), a 64-bit checksum of it.
// Read back, the operator has the bits it was written with, so a cached start computes exactly what a fresh one does
// (tests/tools/panel_cache_test.cc). A file that does not match (another key, size, a bad checksum, truncated) is
// not used: the system is built and the file replaced, and `say` tells which and why. Writing is atomic (a
// temporary file renamed); a failure to write (a full or read-only disk) is said and the run goes on.
//
// Where: $SHIPSIM_CACHE_DIR if set, else $XDG_CACHE_HOME/shipsim/panel, else $HOME/.cache/shipsim/panel. Size: the
// least recently used files are removed once the directory holds more than max_bytes (8 GiB by default; the
// S-175's six scenarios: 0.24 GB each mesh).
#pragma once

#include <cstdint>
#include <expected>
#include <functional>
#include <string>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/mesh.h"

namespace shipsim::tools {

struct PanelCache {
  std::string dir;                      // empty: no cache (build every time)
  std::uint64_t max_bytes = 8ull << 30;
};

// The default directory (see above); empty if neither variable is set.
std::string DefaultPanelCacheDir();

// The key of a system: its fingerprint and the assembly code's version.
std::string PanelCacheKey(const panel::Mesh& body, const panel::Mesh& free_surface,
                          const panel::BoundarySystemOptions& options);

enum class PanelCacheOutcome { kOff, kHit, kMiss, kUnusable };
const char* PanelCacheOutcomeName(PanelCacheOutcome o);

// The system from the cache, or built (BoundarySystem::Build with `progress`) and then written to it. `outcome`,
// `file`: what happened and the file used (for the run's JSON). Errors: the build's.
std::expected<panel::BoundarySystem, std::string> CachedBoundarySystem(
    const panel::Mesh& body, const panel::Mesh& free_surface, const panel::BoundarySystemOptions& options,
    const PanelCache& cache, const panel::ProgressFn& progress, const std::function<void(const std::string&)>& say,
    PanelCacheOutcome* outcome = nullptr, std::string* file = nullptr);

}  // namespace shipsim::tools
