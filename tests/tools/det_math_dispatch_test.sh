#!/usr/bin/env bash
# Trajectories do not depend on which CPU runs them (rt_core/det_math.h). glibc picks FMA/AVX2 variants of sin,
# cos, exp, pow and atan2 on CPUs that have them and SSE2 variants elsewhere (older CPUs, the qemu TCG guest of
# tests/vcan), and the variants differ in the last bit now and then: a HIL session recorded in the VM did not replay
# bit-identical on the host (CI, 2026-12-12). This reruns every shipped scenario, the 600 s scripted run, a
# recorded CAN session and the live panel coupling (also under other OpenBLAS kernels) with glibc's FMA/AVX2/SSE4
# variants switched off (GLIBC_TUNABLES) and compares the traces byte for byte with the default run. It first shows that the switch changes glibc's own results here; on a CPU
# without FMA there is nothing to switch and the test is skipped (77).
# Usage: tests/tools/det_math_dispatch_test.sh SHIPSIM REPO_DIR
set -euo pipefail
(($# == 2)) || { echo "usage: $0 SHIPSIM REPO_DIR" >&2; exit 2; }
shipsim=$1
repo=$(cd "$2" && pwd)
off='glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX,-SSE4_1,-SSE4_2'
work=$(mktemp -d "${TMPDIR:-/tmp}/det-math.XXXXXX")
trap 'rm -rf "$work"' EXIT

# glibc's own libm, through python3's math module, with and without the switch
probe='import math, struct, hashlib
h = hashlib.sha256(); x = 0.1
for i in range(200000):
    x = math.fmod(x * 1.618033988749895 + 0.1234567, 7.0) - 3.5
    h.update(struct.pack("4d", math.sin(x), math.cos(x), math.exp(x), math.atan2(x, 1.3)))
print(h.hexdigest())'
if ! grep -qw fma /proc/cpuinfo || ! grep -qw avx2 /proc/cpuinfo; then
  echo "det_math_dispatch: this CPU has no FMA/AVX2, so glibc has no second variant to compare: skipped"
  exit 77
fi
if [[ $(python3 -c "$probe") == $(GLIBC_TUNABLES=$off python3 -c "$probe") ]]; then
  echo "det_math_dispatch: GLIBC_TUNABLES=$off does not change glibc's results here: skipped"
  exit 77
fi
echo "det_math_dispatch: glibc's sin/cos/exp/atan2 give different bits with $off (as on a CPU without FMA)"

fail=0
compare() {  # NAME ARGS...: runs shipsim twice, compares the traces
  local name=$1
  shift
  "$shipsim" run "$@" --deterministic --speed max --no-dds --no-status --trace "$work/a.csv" >/dev/null
  GLIBC_TUNABLES=$off "$shipsim" run "$@" --deterministic --speed max --no-dds --no-status --trace "$work/b.csv" \
    >/dev/null
  if cmp -s "$work/a.csv" "$work/b.csv"; then
    echo "  $name: identical ($(($(wc -l <"$work/a.csv") - 1)) rows)"
  else
    echo "  $name: DIFFERS from row $(cmp "$work/a.csv" "$work/b.csv" | awk '{print $NF}')" >&2
    fail=1
  fi
}
# the scenarios in waves (a `seakeeping:` database: the reduced-order seakeeping in every tick) for 700 s each, which
# covers their approach and the wave-trough execute, to keep the test's time in bounds
for s in "$repo"/config/scenarios/*.yaml "$repo"/tests/testdata/scenarios/s175_script_600s.yaml; do
  if grep -q '^  panel:' "$s"; then
    # the live panel coupling's full-size scenarios: their table model is their table case's, compared here; the
    # coupling itself below, on the CI-size mesh (the full-size set-up alone is half a minute each)
    continue
  elif grep -q '^seakeeping:' "$s"; then
    compare "$(basename "$s") (first 700 s)" "$s" --duration 700
  else
    compare "$(basename "$s")" "$s"
  fi
done
# the live panel coupling (the panel solver's deterministic mode: detla and the spline's separable solve), also
# under other OpenBLAS kernels (the panel solver's other dispatch; tests/tools/panel_det_dispatch_test.sh has the
# solver alone)
panel_sc="$repo/tests/testdata/scenarios/s175_panel_small.yaml"
# --no-panel-cache: each run assembles and factorises (a kept operator would hide the dispatch of those)
compare "s175_panel_small.yaml (live panel coupling)" "$panel_sc" --no-panel-cache
for k in Prescott Sandybridge SkylakeX; do
  "$shipsim" run "$panel_sc" --deterministic --speed max --no-dds --no-status --no-panel-cache \
    --trace "$work/a.csv" >/dev/null
  OPENBLAS_CORETYPE=$k "$shipsim" run "$panel_sc" --deterministic --speed max --no-dds --no-status --no-panel-cache \
    --trace "$work/b.csv" >/dev/null 2>&1
  if cmp -s "$work/a.csv" "$work/b.csv"; then
    echo "  s175_panel_small.yaml with OPENBLAS_CORETYPE=$k: identical"
  else
    echo "  s175_panel_small.yaml with OPENBLAS_CORETYPE=$k: DIFFERS" >&2
    fail=1
  fi
done
compare "s175_helm_session.log (CAN replay)" "$repo/tests/testdata/scenarios/s175_can.yaml" --duration 28 \
  --can-replay "$repo/tests/testdata/can/s175_helm_session.log"
((fail == 0)) || { echo "det_math_dispatch: FAIL: a trajectory depends on glibc's CPU dispatch" >&2; exit 1; }
echo "det_math_dispatch: passed"
