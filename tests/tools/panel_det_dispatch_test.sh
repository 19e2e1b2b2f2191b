#!/usr/bin/env bash
# The panel solver's deterministic mode (BoundarySystemOptions::deterministic, rt_core/panel/det_linalg.h) gives the
# same bits whichever CPU runs it. Two run-time dispatches could change them: glibc's FMA/AVX2 variants of its
# transcendentals (the meshes and the influence integrals use rt_core/det_math.h instead) and OpenBLAS's kernels,
# chosen by the CPU or by OPENBLAS_CORETYPE (the deterministic mode uses detla's fixed loops instead). This runs
# tests/tools/panel_det_probe (a hemisphere in head waves, 200 steps; hashes of the mesh, the matrices, the operator,
# the solutions and the forces) by default, with glibc's variants switched off, and with every OpenBLAS kernel in
# the list that this CPU runs, and requires the deterministic hashes to be identical in all. It shows that it can
# tell: glibc's own results change with the switch, and the OpenBLAS path's hashes change with OPENBLAS_CORETYPE
# (the table is printed). If neither dispatch has a second variant on this machine it skips (77).
# Usage: tests/tools/panel_det_dispatch_test.sh PANEL_DET_PROBE
set -euo pipefail
(($# == 1)) || { echo "usage: $0 PANEL_DET_PROBE" >&2; exit 2; }
probe=$1
off='glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX,-SSE4_1,-SSE4_2'
kernels=(Prescott Core2 Nehalem Sandybridge Haswell Zen SkylakeX Cooperlake)
work=$(mktemp -d "${TMPDIR:-/tmp}/panel-det.XXXXXX")
trap 'rm -rf "$work"' EXIT
export OPENBLAS_NUM_THREADS=1  # one kernel, no thread-count effects in the BLAS path's hash

det_lines() { grep -E '^(mesh|assembly|det\.)' "$1"; }
value() { awk -v k="$2" '$1 == k { print $2 }' "$1"; }

"$probe" >"$work/default.out"
GLIBC_TUNABLES=$off "$probe" >"$work/hwcaps.out"
runs=(default hwcaps)
labels=("default (OpenBLAS: $(OPENBLAS_VERBOSE=2 "$probe" 2>&1 >/dev/null | awk '/Core:/ { print $2 }'))"
        "GLIBC_TUNABLES=$off")
for k in "${kernels[@]}"; do
  core=$(OPENBLAS_CORETYPE=$k OPENBLAS_VERBOSE=2 "$probe" 2>"$work/$k.err" >"$work/$k.out"; awk '/Core:/ { print $2 }' "$work/$k.err")
  if [[ ${core,,} != "${k,,}" ]]; then
    echo "  OPENBLAS_CORETYPE=$k: not available on this CPU (OpenBLAS chose ${core:-?}), left out"
    continue
  fi
  runs+=("$k")
  labels+=("OPENBLAS_CORETYPE=$k")
done

fail=0
printf '  %-50s %-16s %-16s %-16s %-16s %-16s\n' run det.forces blas.forces det.live blas.live glibc
for i in "${!runs[@]}"; do
  f=$work/${runs[$i]}.out
  printf '  %-50s %-16s %-16s %-16s %-16s %-16s\n' "${labels[$i]}" "$(value "$f" det.forces)" \
    "$(value "$f" blas.forces)" "$(value "$f" det.live)" "$(value "$f" blas.live)" "$(value "$f" glibc)"
  if ! diff <(det_lines "$work/default.out") <(det_lines "$f") >"$work/diff"; then
    echo "  ${labels[$i]}: the deterministic path DIFFERS from the default run:" >&2
    sed 's/^/    /' "$work/diff" >&2
    fail=1
  fi
done
((fail == 0)) || { echo "panel_det_dispatch: FAIL: the deterministic panel solver depends on the CPU dispatch" >&2; exit 1; }

# the test can tell: the same comparison on the OpenBLAS path and on glibc's functions
blas_distinct=$(for r in "${runs[@]}"; do value "$work/$r.out" blas.forces; done | sort -u | wc -l)
glibc_changes=0
[[ $(value "$work/default.out" glibc) != "$(value "$work/hwcaps.out" glibc)" ]] && glibc_changes=1
echo "panel_det_dispatch: ${#runs[@]} runs; the OpenBLAS path's forces take $blas_distinct distinct hashes," \
  "glibc's functions $( ((glibc_changes)) && echo change || echo do not change) with the hwcaps switch;" \
  "the deterministic path's hashes are identical in all"
if ((blas_distinct < 2 && glibc_changes == 0)); then
  echo "panel_det_dispatch: neither dispatch has a second variant here, so the comparison shows nothing: skipped"
  exit 77
fi
echo "panel_det_dispatch: passed"
