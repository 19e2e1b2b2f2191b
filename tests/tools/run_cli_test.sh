#!/usr/bin/env bash
# `shipsim run` end to end: every shipped scenario runs (maneuvers included); a trace has the maneuver CSV's
# columns plus the tick; a deterministic run reproduces its trace byte for byte; bad flags exit 2; SIGTERM and
# SIGINT stop a real-time run at a tick boundary with exit 0 and complete trace and telemetry files.
set -euo pipefail
bin=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

grep -q -- "--deterministic" <<<"$("$bin" run --help)" || fail "run --help"

# every shipped scenario, deterministic, 20 s; those with the live panel solver are their table cases plus the
# seakeeping.panel section (tests/tools/run_panel_test.sh runs the coupling; their set-up alone is half a minute), so
# here they are run once, on their table model, for 1 s
for f in "$root"/config/scenarios/*.yaml; do
  args=(--duration 20)
  if grep -q '^  panel:' "$f"; then args=(--duration 1 --no-panel); fi
  "$bin" run "$f" --no-dds --deterministic --speed max --no-status "${args[@]}" > "$tmp/out.json" \
    || fail "run $f"
  python3 -c "import json,sys; j=json.load(open('$tmp/out.json')); assert j['ticks'] > 0" || fail "output of $f"
done

# trace columns and byte-for-byte reproduction
sc="$root/config/scenarios/s175_zigzag_10_10.yaml"
"$bin" run "$sc" --no-dds --deterministic --speed max --duration 200 --trace "$tmp/a.csv" --telemetry "$tmp/a.json" >/dev/null
"$bin" run "$sc" --no-dds --deterministic --speed max --duration 200 --trace "$tmp/b.csv" >/dev/null
grep -q '^tick,t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,p_degps,phi_deg,rudder_deg,n_rps,wave_surge_m,wave_sway_m,wave_heave_m,wave_roll_deg,wave_pitch_deg,wave_yaw_deg$' <<<"$(head -1 "$tmp/a.csv")" \
  || fail "trace header"
[[ $(wc -l < "$tmp/a.csv") -eq 20002 ]] || fail "trace rows: $(wc -l < "$tmp/a.csv")"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || fail "deterministic traces differ"
python3 - "$tmp/a.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["ticks", "overruns", "tick_compute_us_p50", "tick_compute_us_p99", "wake_latency_us_p99",
          "wake_latency_us_max", "worker_results", "worker_late"]:
    assert k in j, k
assert j["ticks"] == 20000 and j["mode"] == "deterministic"
assert j["final_state"]["tick"] == 20000
PY


# --waves: the sea from the start over the scenario's waves section, in that section's syntax. The scenario's own
# sea given again gives its trace bit for bit; 'calm' gives no wave motions; bad input exits 2 naming the option
sc_w="$root/config/scenarios/s175_straight_head_10.yaml"
w_run() { "$bin" run "$sc_w" --no-dds --deterministic --speed max --duration 30 --no-status "$@" >/dev/null; }
w_run --trace "$tmp/w_file.csv" || fail "run $sc_w"
w_run --waves '{height: 3.5 m, wavelength_ratio: 1.0, direction: 0 deg}' --trace "$tmp/w_same.csv" || fail "--waves same"
w_run --waves calm --trace "$tmp/w_calm.csv" || fail "--waves calm"
w_run --waves '{height: 3.5 m, wavelength_ratio: 1.0, direction: 90 deg}' --trace "$tmp/w_beam.csv" || fail "--waves beam"
cmp -s "$tmp/w_file.csv" "$tmp/w_same.csv" || fail "--waves with the scenario's own sea changed the trace"
python3 - "$tmp/w_file.csv" "$tmp/w_calm.csv" "$tmp/w_beam.csv" <<'PY'
import csv, sys
def col(path, name): return [float(r[name]) for r in csv.DictReader(open(path))]
heave = max(abs(x) for x in col(sys.argv[1], "wave_heave_m"))
assert heave > 0.1, f"the scenario's head sea moves the ship: heave {heave}"
for c in ["wave_surge_m", "wave_sway_m", "wave_heave_m", "wave_roll_deg", "wave_pitch_deg", "wave_yaw_deg"]:
    assert max(abs(x) for x in col(sys.argv[2], c)) == 0.0, f"--waves calm: {c} not zero"
roll_head = max(abs(x) for x in col(sys.argv[1], "wave_roll_deg"))
roll_beam = max(abs(x) for x in col(sys.argv[3], "wave_roll_deg"))
assert roll_beam > 10 * max(roll_head, 1e-6), f"--waves from 90 deg: roll {roll_beam} against head {roll_head}"
PY
set +e
err=$(w_run --waves '{height: 3.5 m, wavelength_ratio: 0.1, direction: 0 deg}' 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] || fail "--waves too steep: exit $rc"
grep -q -- "--waves:1: waves.height: too steep" <<<"$err" || fail "--waves too steep: message: $err"
set +e
err=$(w_run --waves '3.5 8.9 180' 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q -- "--waves:1: waves: expected 'calm' or a mapping" <<<"$err" || fail "--waves scalar: $rc $err"

# bad input
set +e
"$bin" run "$sc" --no-dds --speed fast >/dev/null 2>&1; rc1=$?
"$bin" run "$sc" --no-dds --rate 0 >/dev/null 2>&1; rc2=$?
set -e
[[ $rc1 -eq 2 && $rc2 -eq 2 ]] || fail "bad flags exit $rc1 $rc2"

# signals: a long real-time run, stopped once it is ticking (its first trace rows are on disk: the start can take
# seconds under ASan beside other tests, and a signal before the first tick would test nothing), then ~0.5 s on
for sig in TERM INT; do
  rm -f "$tmp/s.csv"
  "$bin" run "$root/config/scenarios/s175_turning_35_calm.yaml" --no-dds --no-status --trace "$tmp/s.csv" \
    --telemetry "$tmp/s.json" > "$tmp/s.out" &
  pid=$!
  for _ in $(seq 300); do
    [[ -f "$tmp/s.csv" ]] && (( $(wc -l < "$tmp/s.csv") > 1 )) && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  (( $(wc -l < "$tmp/s.csv") > 1 )) || fail "SIG$sig: no trace row within 30 s of the start"
  sleep 0.5
  kill -s "$sig" "$pid"
  set +e; wait "$pid"; rc=$?; set -e
  [[ $rc -eq 0 ]] || fail "SIG$sig exit $rc"
  python3 - "$tmp/s.json" "$tmp/s.csv" "$tmp/s.out" <<'PY'
import json, sys
tel = json.load(open(sys.argv[1]))
assert tel["stopped_by_signal"] is True
rows = open(sys.argv[2]).read().splitlines()
last = rows[-1].split(",")
assert len(last) == 18, "last trace row complete"  # tick, 11 state columns, 6 wave-motion columns
assert int(last[0]) == tel["final_state"]["tick"] == tel["ticks"], (last[0], tel["ticks"])
assert 0 < tel["ticks"] < 100 * 30, tel["ticks"]   # it ran, then stopped long before its end
out = json.loads(open(sys.argv[3]).read())
assert out["final_state"]["tick"] == tel["ticks"]
PY
done
echo "run cli tests passed"
