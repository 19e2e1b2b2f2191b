#!/usr/bin/env bash
# The live panel coupling's waves over DDS (docs/live_coupling.md, "WaveField"), in a private network namespace:
# `shipsim run` on the CI-size panel scenario publishes WaveField; while the panel solver ramps up the
# samples are the sea state alone (disturbance 0: the Airy wave to 1e-4 m), after it they carry its diffracted and
# radiated waves (disturbance 1: the same Airy wave plus centimetres to decimetres near the hull, nothing far out),
# and the run's JSON counts them. Exit 77 (skip) when no namespace can be made.
# Usage: tests/tools/run_panel_dds_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$(cd "$2" && pwd)
source "$(dirname "$0")/../netns.sh"
in_private_netns run_panel_dds "$0" "$@"
source "$(dirname "$0")/../scratch.sh"
scratch_dir "*.err"
export OPENBLAS_NUM_THREADS=1
export SHIPSIM_CACHE_DIR="$tmp/cache"
sc="$root/tests/testdata/scenarios/s175_panel_small.yaml"
# 40 s of simulated time at (at most) twice real time, deterministic (the loop waits for the worker: however slow
# the build, e.g. under ThreadSanitizer, its grids stay fresh); the solver is past its ramp from 12.2 s
"$bin" dds-echo wave_field --timeout 60 >"$tmp/echo.jsonl" 2>"$tmp/echo.err" &
pids+=($!); echo_pid=$!
"$bin" run "$sc" --deterministic --speed 2 --duration 40 --no-status >"$tmp/run.json" 2>"$tmp/run.err" || fail "run"
kill "$echo_pid" 2>/dev/null || true
wait "$echo_pid" 2>/dev/null || true
python3 - "$tmp" <<'PY' || fail "WaveField samples"
import json, math, sys
d = sys.argv[1]
samples = []
for line in open(f"{d}/echo.jsonl"):
    try:
        e = json.loads(line)
    except json.JSONDecodeError:
        continue
    samples.append(e.get("data", e))
assert samples, "no WaveField"
g = 9.81
def airy(s, i, j):
    n, h = s["nx"], 0.5 * (s["nx"] - 1)
    x = s["center_x_m"] + (i - h) * s["spacing_m"]
    y = s["center_y_m"] + (j - h) * s["spacing_m"]
    w = 2 * math.pi / s["period_s"]
    k = w * w / g
    b = s["direction_rad"] + math.pi
    return 0.5 * s["height_m"] * s["ramp"] * math.cos(k * (x * math.cos(b) + y * math.sin(b)) - w * s["sim_time_s"])
plain = [s for s in samples if s["disturbance"] == 0]
live = [s for s in samples if s["disturbance"] == 1]
assert plain and live, (len(plain), len(live))
# the ramp: 2 design encounter periods (1.028 rad/s: 12.2 s)
assert min(s["sim_time_s"] for s in plain) < 12.2, "no sample of the sea alone during the ramp"
assert min(s["sim_time_s"] for s in live) >= 12.2, "disturbance during the ramp"
for s in plain:
    n = s["nx"]
    assert max(abs(s["elevation_m"][i * n + j] - airy(s, i, j)) for i in range(n) for j in range(n)) < 1e-4
for s in live:
    n = s["nx"]
    diff = [abs(s["elevation_m"][i * n + j] - airy(s, i, j)) for i in range(n) for j in range(n)]
    assert all(math.isfinite(v) for v in diff)
    assert 0.01 < max(diff) < 3.5, max(diff)          # the ship's waves: real, and below the incident height
    assert diff[0] < 1e-4 and diff[-1] < 1e-4, diff[0]  # the grid's corners, 200 m out: beyond the free surface
r = json.load(open(f"{d}/run.json"))
assert r["dds"]["wavefield_with_disturbance"] >= len(live) >= 1, r["dds"]
print(f"  {len(plain)} WaveField samples of the sea alone, {len(live)} with the panel solver's waves "
      f"(largest {max(max(abs(s['elevation_m'][k] - airy(s, k // s['nx'], k % s['nx'])) for k in range(len(s['elevation_m']))) for s in live):.3f} m)")
PY
echo "run_panel_dds: ok"
