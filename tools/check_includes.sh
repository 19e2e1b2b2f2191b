#!/usr/bin/env bash
# Enforces the one-way dependency rule on #include lines (docs/ARCHITECTURE.md):
#   tools -> everything;  config -> rt_core (of the panel solver only the plain-data rt_core/panel/hull_offsets.h),
#   io/can_config.h and bridge/dds_config.h (the PODs a scenario's `can:` and `dds:` sections fill);
#   io -> rt_core;  bridge -> rt_core;  io and bridge never the panel solver or the offline analysis;
#   rt_core -> standard library, Eigen, SuiteSparse only; inside it, the model, the step, the seakeeping seam and
#   the loop (everything but rt_core/panel/ and rt_core/analysis/) never include the panel solver, the offline
#   analysis or a BLAS/LAPACK/SuiteSparse header. Boost (Beast, for `shipsim station`) is tools/station's alone.
# The CMake links say the same (rt_core/CMakeLists.txt); tests/tools/include_rule_test.sh shows both reject a
# forbidden dependency. Usage: check_includes.sh [ROOT] (default: this repository). Exit 1 and list every offending
# line.
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root" || exit 2
status=0
sources() {  # the C++ files under the given paths
  find "$@" \( -name '*.h' -o -name '*.cc' \) -type f 2>/dev/null | sort
}
check() {  # label, regex of forbidden project includes, regex of forbidden system includes, allowed headers, paths...
  local label=$1 bad_project=$2 bad_system=$3 allowed=$4 hits files
  shift 4
  mapfile -t files < <(sources "$@")
  [[ ${#files[@]} -eq 0 ]] && return
  if [[ -n "$bad_project" ]]; then
    hits=$(grep -nHE "^\s*#\s*include\s+\"($bad_project)/" "${files[@]}")
    if [[ -n "$allowed" ]]; then hits=$(grep -vE "#\s*include\s+\"($allowed)\"" <<<"$hits"); fi
    if [[ -n "$hits" ]]; then echo "$label must not include ($bad_project):"; echo "$hits"; status=1; fi
  fi
  if [[ -n "$bad_system" ]]; then
    hits=$(grep -nHE "^\s*#\s*include\s+<($bad_system)" "${files[@]}")
    if [[ -n "$hits" ]]; then echo "$label must not use ($bad_system):"; echo "$hits"; status=1; fi
  fi
}
blas="cblas|lapacke|lapack\.h|umfpack|cholmod|suitesparse/|SuiteSparse"
check "rt_core" "io|bridge|config|tools" "yaml-cpp|fmt/|nlohmann|CLI/|dds/|linux/can|sys/socket|boost/" "" rt_core
# the model, step, forces, waves, seakeeping seam and loop: rt_core without panel/ and analysis/
mapfile -t core < <(find rt_core -maxdepth 1 -type f; find rt_core -mindepth 1 -maxdepth 1 -type d \
                      ! -name panel ! -name analysis)
check "rt_core outside panel/ and analysis/" "rt_core/panel|rt_core/analysis" "$blas" "" "${core[@]}"
check "io" "bridge|config|tools|rt_core/panel|rt_core/analysis" "yaml-cpp|dds/|boost/" "" io
check "bridge" "io|config|tools|rt_core/panel|rt_core/analysis" "yaml-cpp|linux/can|boost/" "" bridge
check "config" "io|bridge|tools|rt_core/panel|rt_core/analysis" "boost/" \
  "io/can_config\.h|bridge/dds_config\.h|rt_core/panel/hull_offsets\.h" config
[[ $status -eq 0 ]] && echo "include rule holds"
exit $status
