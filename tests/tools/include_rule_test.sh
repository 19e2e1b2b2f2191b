#!/usr/bin/env bash
# The one-way dependency rule rejects what it forbids, twice:
#  1. tools/check_includes.sh, on a scratch copy of the sources, passes as the tree is and fails, naming the file,
#     for each forbidden include planted in turn (the loop including the panel solver, the step including the
#     offline analysis, io including bridge, bridge including the panel solver, config including a panel header
#     other than the plain-data hull_offsets.h);
#  2. the links: binaries that use only rt_core, io, bridge or config load no BLAS, LAPACKE or UMFPACK, while the
#     panel solver's test does (so the check can see them).
# Usage: include_rule_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src=$1 bin=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for d in rt_core io bridge config tools; do cp -r "$src/$d" "$scratch/"; done
"$src/tools/check_includes.sh" "$scratch" >/dev/null || { echo "FAIL: the rule rejects the tree as it is"; exit 1; }

plant() {  # file, include line, expected: reject|accept
  local file=$1 line=$2 want=$3 out rc=0
  cp "$scratch/$file" "$scratch/$file.orig"
  sed -i "0,/^#include/s||$line\n#include|" "$scratch/$file"
  out=$("$src/tools/check_includes.sh" "$scratch" 2>&1) || rc=$?
  mv "$scratch/$file.orig" "$scratch/$file"
  if [[ $want == reject ]]; then
    if [[ $rc -eq 0 ]]; then echo "FAIL: '$line' in $file was accepted"; exit 1; fi
    if ! grep -q "$file" <<<"$out"; then echo "FAIL: the message does not name $file:"; echo "$out"; exit 1; fi
    echo "ok: '$line' in $file rejected"
  else
    if [[ $rc -ne 0 ]]; then echo "FAIL: '$line' in $file was rejected:"; echo "$out"; exit 1; fi
    echo "ok: '$line' in $file accepted"
  fi
}
plant rt_core/loop/loop.cc '#include "rt_core/panel/bvp.h"' reject
plant rt_core/step.cc '#include "rt_core/analysis/maneuver.h"' reject
plant rt_core/loop/loop.h '#include <lapacke.h>' reject
plant rt_core/seakeeping/frames.h '#include "rt_core/panel/time_domain.h"' reject
plant io/can_node.cc '#include "bridge/dds_bridge.h"' reject
plant bridge/dds_bridge.cc '#include "rt_core/panel/mesh.h"' reject
plant config/hull_offsets.cc '#include "rt_core/panel/mesh.h"' reject
plant config/hull_offsets.cc '#include "rt_core/panel/hull_offsets.h"' accept
plant rt_core/panel/bvp.cc '#include "rt_core/waves.h"' accept

# 2. the links
linked() { ldd "$bin/$1" | grep -E -c "lib(openblas|blas|lapacke|lapack|umfpack|cholmod)\." || true; }
for t in rt_core_loop_test rt_core_step_test io_n2k_test io_can_node_test bridge_test config_test; do
  [[ -x "$bin/$t" ]] || { echo "FAIL: $bin/$t not built"; exit 1; }
  n=$(linked "$t")
  if [[ $n -ne 0 ]]; then echo "FAIL: $t loads BLAS/LAPACKE/SuiteSparse:"; ldd "$bin/$t" | grep -E "blas|lapack|umfpack|cholmod"; exit 1; fi
  echo "ok: $t links no BLAS, LAPACKE or SuiteSparse"
done
n=$(linked rt_core_panel_solver_test)
if [[ $n -eq 0 ]]; then echo "FAIL: the panel solver's test shows no BLAS: the link check cannot see them"; exit 1; fi
echo "ok: rt_core_panel_solver_test loads them ($n libraries), as it should"
