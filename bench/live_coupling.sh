#!/usr/bin/env bash
# Benchmark (not a test; not registered with ctest): the live panel coupling of issue #15 (docs/live_coupling.md).
# On one scenario with seakeeping.panel (default: the S-175, Fn 0.15, head seas lambda/L 0.7 on its scenario's mesh),
# in one run of this script:
#  1. deterministic mode, unpaced: the wall time per simulated second of the stepping (set-up apart), as a
#     multiple of real time;
#  2. real-time mode at 100 Hz: the worker's answers per simulated second, how many arrived late (after k + L),
#     the request-to-applied latency against the loop's budget (L ticks) and the worker period (M ticks), fallbacks
#     to the table, and the loop's own tick p99 and wake-up p99 with the worker running;
#  3. the same real-time run with --no-panel (the table alone): the loop's tick p99 and wake p99 without the worker,
#     the baseline the coupled run's are reported against (ratios).
# The goal of the issue: no late answers at one panel step per 0.1 s of simulated time, in real time, here.
# Usage: bench/live_coupling.sh [--scenario FILE] [--duration S] [--tag TAG]   (about 2 x duration + 2 min)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
shipsim=${SHIPSIM:-$root/build/bin/shipsim}
scenario=$root/config/scenarios/s175_turning_35_head_07_panel.yaml
duration=120
tag=""
while (($#)); do
  case $1 in
    --scenario) scenario=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --tag) tag=_$2; shift 2 ;;
    -h|--help) sed -n 2,14p "$0"; exit 0 ;;
    *) echo "live_coupling.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x $shipsim ]] || { echo "live_coupling.sh: $shipsim not built (ninja -C build shipsim)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/live-coupling.XXXXXX")
trap 'rm -rf "$work"' EXIT
stamp=$(date -u +%Y-%m-%d_%H%M%S)
out=$root/bench/results/live_coupling_${stamp}${tag}

echo "live_coupling: deterministic, ${duration} s of $(basename "$scenario")" >&2
t0=$(date +%s.%N)
"$shipsim" run "$scenario" --deterministic --speed max --duration "$duration" --no-dds --no-status \
  --telemetry "$work/det_tel.json" >"$work/det.json" 2>"$work/det.err"
t1=$(date +%s.%N)
echo "live_coupling: real time, ${duration} s" >&2
"$shipsim" run "$scenario" --duration "$duration" --no-dds --no-status --telemetry "$work/rt_tel.json" \
  >"$work/rt.json" 2>"$work/rt.err"
echo "live_coupling: real time, the table alone (--no-panel), ${duration} s" >&2
"$shipsim" run "$scenario" --duration "$duration" --no-dds --no-status --no-panel --telemetry "$work/tab_tel.json" \
  >"$work/tab.json" 2>"$work/tab.err"

python3 - "$work" "$t0" "$t1" "$duration" "$scenario" "$out" <<'PY'
import json, os, platform, sys
work, t0, t1, duration, scenario, out = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), \
    sys.argv[5], sys.argv[6]
ld = lambda n: json.load(open(os.path.join(work, n)))
det, det_tel, rt, rt_tel, tab_tel = ld("det.json"), ld("det_tel.json"), ld("rt.json"), ld("rt_tel.json"), ld("tab_tel.json")
p = det["panel"]
wall = (t1 - t0) - p["setup_s"]
period_ticks = rt_tel["worker_period_ticks"]
latency_ticks = rt_tel["worker_latency_ticks"]
rate = rt_tel["rate_hz"]
r = {
    "scenario": os.path.relpath(scenario),
    "machine": platform.node(), "cpus": os.cpu_count(),
    "panels": {"body": p["body_panels"], "free_surface": p["free_surface_panels"]},
    "panel_time_step_s": p["time_step_s"],
    "setup_s": p["setup_s"],
    "deterministic": {"simulated_s": duration, "stepping_wall_s": wall, "x_real_time": duration / wall,
                      "panel_steps": p["panel_steps"], "wall_per_panel_step_ms": 1e3 * wall / p["panel_steps"]},
    "real_time": {
        "worker_requests": rt_tel["worker_requests"], "worker_results": rt_tel["worker_results"],
        "results_per_simulated_s": rt_tel["worker_results"] / duration,
        "worker_late": rt_tel["worker_late"], "worker_busy_skips": rt_tel["worker_busy_skips"],
        "worker_lateness_ticks_max": rt_tel["worker_lateness_ticks_max"],
        "worker_latency_us_p50": rt_tel["worker_latency_us_p50"], "worker_latency_us_p99": rt_tel["worker_latency_us_p99"],
        "worker_latency_us_max": rt_tel["worker_latency_us_max"],
        "latency_budget_us": 1e6 * latency_ticks / rate, "worker_period_us": 1e6 * period_ticks / rate,
        "worker_degradations": rt_tel["worker_degradations"], "worker_stalls": rt_tel["worker_stalls"],
        "restarts": rt["panel"]["restarts"], "weight_at_end": rt_tel["worker_weight"],
        "tick_compute_us_p99": rt_tel["tick_compute_us_p99"], "wake_latency_us_p99": rt_tel["wake_latency_us_p99"],
        "overruns": rt_tel["overruns"],
    },
    "table_alone_real_time": {"tick_compute_us_p99": tab_tel["tick_compute_us_p99"],
                              "wake_latency_us_p99": tab_tel["wake_latency_us_p99"], "overruns": tab_tel["overruns"]},
}
rt_ = r["real_time"]
rt_["tick_p99_ratio_to_table_alone"] = rt_["tick_compute_us_p99"] / max(tab_tel["tick_compute_us_p99"], 1e-9)
rt_["wake_p99_ratio_to_table_alone"] = rt_["wake_latency_us_p99"] / max(tab_tel["wake_latency_us_p99"], 1e-9)
json.dump(r, open(out + ".json", "w"), indent=1)
d = r["deterministic"]
md = f"""| scenario | panels | set-up | deterministic | real time: answers / s, late, latency p99 (budget L, period M) | fallbacks | tick p99 / table alone | wake p99 / table alone |
|---|---|---|---|---|---|---|---|
| {os.path.basename(scenario)} | {p['body_panels']} + {p['free_surface_panels']} | {p['setup_s']:.1f} s | {d['x_real_time']:.2f} x real time ({d['wall_per_panel_step_ms']:.1f} ms a panel step) | {rt_['results_per_simulated_s']:.2f}, {rt_['worker_late']} late of {rt_['worker_results']}, {rt_['worker_latency_us_p99']/1e3:.1f} ms ({rt_['latency_budget_us']/1e3:.0f}, {rt_['worker_period_us']/1e3:.0f} ms) | {rt_['worker_degradations']} | {rt_['tick_p99_ratio_to_table_alone']:.2f} | {rt_['wake_p99_ratio_to_table_alone']:.2f} |
"""
open(out + ".md", "w").write(md)
print(md)
print(f"wrote {out}.json and .md")
PY
