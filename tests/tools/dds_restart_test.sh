#!/usr/bin/env bash
# A DDS console killed and restarted (issue #16 §4), inside a private network namespace (tests/netns.sh): `shipsim
# run` publishes; a `shipsim dds-echo` is SIGKILLed mid-run and a new one started. The restarted one receives state
# again (newer ticks than the killed one saw) and, as a late joiner, ShipInfo (transient local); the simulator's
# loop went on meanwhile (SimStatus ticks move on across the gap, telemetry has every tick of the run); no DDS write
# failed; SimStatus carries the worker-fault counters (zero: no worker), and a console shows them. Overruns are printed, not judged (timing on
# this VM is noisy). Exit 77 (skip) when no namespace can be made.
# Usage: tests/tools/dds_restart_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../netns.sh"
in_private_netns dds_restart "$0" "$@"

source "$(dirname "$0")/../scratch.sh"
scratch_dir
# waits up to $2 s for a line of topic $3 in file $1
wait_topic() {
  for _ in $(seq $(($2 * 10))); do
    grep -q "\"topic\": *\"$3\"" "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}
sc="$root/tests/testdata/scenarios/s175_can.yaml"  # calm water, straight ahead

"$bin" run "$sc" --duration 14 --no-status --telemetry "$tmp/tel.json" >"$tmp/run.out" 2>"$tmp/run.err" &
pids+=($!); run_pid=$!
"$bin" dds-echo >"$tmp/echo1.jsonl" 2>"$tmp/echo1.err" &
pids+=($!); echo1_pid=$!
wait_topic "$tmp/echo1.jsonl" 10 ship_state || fail "first dds-echo: no ShipState"
wait_topic "$tmp/echo1.jsonl" 10 sim_status || fail "first dds-echo: no SimStatus"
sleep 1
kill -9 "$echo1_pid"
{ wait "$echo1_pid" || true; } 2>/dev/null
sleep 1.5  # the simulator goes on alone (and its writers see the reader vanish)
"$bin" dds-echo >"$tmp/echo2.jsonl" 2>"$tmp/echo2.err" &
pids+=($!); echo2_pid=$!
wait_topic "$tmp/echo2.jsonl" 10 ship_state || fail "restarted dds-echo: no ShipState"
wait_topic "$tmp/echo2.jsonl" 10 ship_info || fail "restarted dds-echo: no ShipInfo (late joiner)"
wait_topic "$tmp/echo2.jsonl" 10 sim_status || fail "restarted dds-echo: no SimStatus"
# a console (no terminal: a text snapshot per second) shows the worker-fault counters from SimStatus
"$bin" console >"$tmp/console.txt" 2>"$tmp/console.err" &
pids+=($!); con_pid=$!

wait "$run_pid" || fail "shipsim run exit $?"
sleep 0.3
kill -INT "$echo2_pid"
wait "$echo2_pid" || fail "restarted dds-echo exit $? on SIGINT"
kill -TERM "$con_pid"
wait "$con_pid" || fail "console exit $? on SIGTERM"
grep -q "^worker     rejected: non-finite 0  implausible 0  threw 0   stalls 0   diverged 0  restarts 0$" "$tmp/console.txt" \
  || fail "console: no worker-fault line"

python3 - "$tmp" <<'PY' || fail "samples"
import json, math, sys
tmp = sys.argv[1]
def load(name):
    by = {"ship_state": [], "ship_info": [], "sim_status": [], "wave_field": []}
    with open(f"{tmp}/{name}") as f:
        lines = f.read().split("\n")
    for line in lines:
        if not line.strip():
            continue
        try:
            j = json.loads(line)
        except json.JSONDecodeError:
            continue  # the killed one's last line may be torn
        by[j["topic"]].append(j["data"])
    return by
a, b = load("echo1.jsonl"), load("echo2.jsonl")
last_a = max(s["tick"] for s in a["ship_state"])
first_b = min(s["tick"] for s in b["ship_state"])
print(f"killed echo's last ShipState tick {last_a}, restarted echo's first {first_b}")
# the restarted console gets state again, newer than anything before the kill (1.5 s without a reader: 150 ticks)
assert first_b > last_a + 100, (last_a, first_b)
ticks_b = [s["tick"] for s in b["ship_state"]]
assert ticks_b == sorted(ticks_b), "ShipState in tick order"
assert len(b["ship_state"]) > 50, len(b["ship_state"])
for s in b["ship_state"]:
    assert all(math.isfinite(v) for v in s.values() if isinstance(v, float)), s
    assert 5.5 < s["sog_mps"] < 7.0, s["sog_mps"]
# ShipInfo for the late joiner: transient local durability
info = b["ship_info"]
assert len(info) >= 1 and info[0]["ship_id"] == "ship1" and info[0]["lpp_m"] == 175.0, info
# the loop went on while no console listened: SimStatus ticks across the gap
st_a, st_b = a["sim_status"], b["sim_status"]
assert st_a and st_b
assert min(s["ticks"] for s in st_b) > max(s["ticks"] for s in st_a), "SimStatus ticks moved on"
for s in st_a + st_b:
    for k in ["worker_rejected_nonfinite", "worker_rejected_implausible", "worker_exceptions", "worker_stalls"]:
        assert s[k] == 0, (k, s[k])
    assert s["dds_commands_rejected"] == 0
# every tick of the run, no DDS write failed, the run not stopped by a signal
tel = json.load(open(f"{tmp}/tel.json"))
assert tel["ticks"] == 1400 and tel["stopped_by_signal"] is False, tel["ticks"]
d = tel["dds"]
assert d["enabled"] and d["write_errors"] == 0, d
assert d["state_published"] >= len(a["ship_state"]) + len(b["ship_state"]), d
for k in ["worker_rejected_nonfinite", "worker_rejected_implausible", "worker_exceptions", "worker_stalls"]:
    assert tel[k] == 0, (k, tel[k])
print("overruns", tel["overruns"], "(reported, not judged); state published", d["state_published"])
PY
echo "dds restart tests passed"
