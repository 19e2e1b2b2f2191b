#!/usr/bin/env bash
# The soak (issue #16 §6): one hour of simulated time at 100 Hz, deterministic, in a short-crested sea with the
# reduced-order seakeeping (tests/testdata/scenarios/s175_soak.yaml, two ramped sea-state changes), steered by a
# replayed hour of helm orders on CAN (tests/tools/soak_helm_log.py: 7,201 frames) and publishing on DDS, run twice:
# once as fast as it goes, once paced at 60x real time (under ASan: as fast too) with a DDS reader attached, memory
# sampled in both.
# Checks: no memory growth after warm-up (VmRSS from /proc/PID/status, bound below), no frame lost (every tick, every
# replayed frame accepted and applied, no command dropped or late, no trace row dropped, no DDS write error) and the
# same trace (sha256) on the rerun. Inside a private network namespace (tests/netns.sh). Timing is reported, never
# judged. Usage: tests/tools/soak_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../netns.sh"
in_private_netns soak "$0" "$@"

source "$(dirname "$0")/../scratch.sh"
scratch_dir
sc=$root/tests/testdata/scenarios/s175_soak.yaml
log=$tmp/helm.log
frames=$(python3 "$root/tests/tools/soak_helm_log.py" "$log" 3600) || fail "helm log generator"
[[ $(wc -l <"$log") -eq $frames ]] || fail "helm log: $frames frames announced, $(wc -l <"$log") lines"

# sample VmRSS/VmHWM (kB) of PID every 0.25 s into FILE until it exits: "t_s rss_kb hwm_kb"
sample_rss() {
  local pid=$1 out=$2 t0
  t0=$(date +%s.%N)
  while [[ -r /proc/$pid/status ]]; do
    awk -v t="$(date +%s.%N)" -v t0="$t0" '/^VmRSS:/{r=$2} /^VmHWM:/{h=$2} END{if (r) printf "%.2f %d %d\n", t - t0, r, h}' \
      "/proc/$pid/status" 2>/dev/null || true
    sleep 0.25
  done >"$out"
}

run() {  # NAME SPEED: one soak run, its memory sampled
  local name=$1 speed=$2 t0 t1 pid
  t0=$(date +%s.%N)
  "$bin" run "$sc" --deterministic --speed "$speed" --can-replay "$log" --trace "$tmp/$name.csv" \
    --telemetry "$tmp/$name.json" --no-status >"$tmp/$name.out" 2>"$tmp/$name.err" &
  pid=$!
  pids+=("$pid")
  sample_rss "$pid" "$tmp/$name.rss"
  wait "$pid" || fail "$name: shipsim run exit $?"
  t1=$(date +%s.%N)
  python3 -c "print(f'$name (--speed $speed): {$t1 - $t0:.1f} s wall')"
}

# Under AddressSanitizer (CI's second pass) freed memory waits in ASan's quarantine (up to 256 MB) instead of being
# reused, so RSS grows by design there: the memory bound is then reported, not checked, and the rerun (with the
# reader) goes as fast as it can too: paced, the hour takes 60 s of wall time in which ASan checks nothing more.
asan=0 rerun_speed=60
if grep -q libasan <<<"$(ldd "$bin" 2>/dev/null)"; then
  asan=1 rerun_speed=max
  echo "AddressSanitizer build: the memory bound is reported only; the rerun at --speed max"
fi

run fast max
# the rerun, paced, with a DDS reader: more samples go out, the state history must not change
"$bin" dds-echo ship_state --timeout 30 >"$tmp/echo.jsonl" 2>"$tmp/echo.err" &
echo_pid=$!
pids+=("$echo_pid")
run paced "$rerun_speed"
kill -INT "$echo_pid" 2>/dev/null || true
wait "$echo_pid" || true

ha=$(sha256sum <"$tmp/fast.csv" | cut -d' ' -f1)
hb=$(sha256sum <"$tmp/paced.csv" | cut -d' ' -f1)
echo "trace sha256: $ha (fast), $hb (paced rerun)"
[[ $ha == "$hb" ]] || fail "the rerun's trace differs"
[[ $(wc -l <"$tmp/fast.csv") -eq 360002 ]] || fail "trace rows: $(wc -l <"$tmp/fast.csv") (want header + 360,001)"


python3 - "$tmp" "$frames" "$asan" <<'PY' || fail "soak checks"
import json, math, sys
tmp, frames, asan = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
# RSS after warm-up: the first 20 % of the samples (start-up, the first sea state, DDS discovery) are the warm-up;
# from there to the end VmRSS may not grow by more than BOUND_KB (allocator and page-cache noise), on either run
BOUND_KB = 2048
for name in ("fast", "paced"):
    tel = json.load(open(f"{tmp}/{name}.json"))
    ok = lambda cond, what: cond or sys.exit(f"{name}: {what}")
    ok(tel["ticks"] == 360000 and tel["final_state"]["tick"] == 360000, f"ticks {tel['ticks']}")
    ok(tel["overruns"] == 0 and tel["stopped_by_signal"] is False, "overruns / stopped")
    for k in ("commands_dropped", "commands_late", "trace_dropped", "rudder_watchdog_trips", "step_non_finite"):
        ok(tel[k] == 0, f"{k} = {tel[k]}")
    ok(tel["script_events_applied"] == 2, f"script events applied {tel['script_events_applied']}")
    ok(tel["commands_applied"] == frames + 2, f"commands applied {tel['commands_applied']} (want {frames} + 2)")
    cr = tel["can_replay"]
    ok(cr["rx_frames"] == frames and cr["commands_accepted"] == frames, f"replay {cr['rx_frames']} / {cr['commands_accepted']}")
    ok(cr["rejected_total"] == 0 and cr["inbox_full"] == 0, f"replay rejected {cr['rejected_total']}")
    ok(abs(tel["final_state"]["rudder_order_deg"] + 10) < 0.01, f"last order {tel['final_state']['rudder_order_deg']}")
    ok(tel["final_state"]["rps_order"] == 50 / 60, f"last telegraph {tel['final_state']['rps_order']}")
    ok(all(math.isfinite(v) for v in tel["final_state"].values()), "final state finite")
    d = tel["dds"]
    ok(d["enabled"] and d["ship_id"] == "soak" and d["write_errors"] == 0 and d["state_published"] > 0, f"dds {d}")
    rss = [tuple(map(float, l.split())) for l in open(f"{tmp}/{name}.rss") if len(l.split()) == 3]
    if name == "fast" and len(rss) < 5:  # done in about a second: too short a series to judge; the paced run is
        print(f"fast: {len(rss)} memory samples only (the run took {rss[-1][0] if rss else 0:.1f} s): not judged")
        continue
    ok(len(rss) >= 20 or name == "fast", f"only {len(rss)} memory samples")
    warm = rss[len(rss) // 5]
    growth = max(r[1] for r in rss[len(rss) // 5:]) - warm[1]
    print(f"{name}: {len(rss)} memory samples over {rss[-1][0]:.1f} s; VmRSS {int(warm[1])} kB after warm-up "
          f"({warm[0]:.1f} s), {int(rss[-1][1])} kB at the end, largest growth {int(growth)} kB (bound {BOUND_KB}); "
          f"VmHWM {int(rss[-1][2])} kB; DDS ShipState published {d['state_published']}; "
          f"tick compute p99 {tel['tick_compute_us_p99']} us")
    ok(asan or growth <= BOUND_KB, f"VmRSS grew by {growth} kB after warm-up (bound {BOUND_KB} kB)")
samples = [json.loads(l) for l in open(f"{tmp}/echo.jsonl")]
states = [s["data"] for s in samples if s["topic"] == "ship_state"]
assert states and all(s["ship_id"] == "soak" for s in states), "the reader got no ShipState of ship 'soak'"
ticks = [s["tick"] for s in states]
assert ticks == sorted(ticks), "ShipState in tick order"
print(f"DDS reader: {len(states)} ShipState samples, ticks {ticks[0]}..{ticks[-1]}")
PY
echo "soak test passed"
