#!/usr/bin/env bash
# Two simulators with one ship id on one DDS domain (issue #16 section 3), inside a private network namespace
# (tests/netns.sh): their samples would merge under one key on every console. `shipsim run --ship-id own` twice (the
# second started after the first had published its ShipInfo) and a third with `--ship-id other` beside them, all on
# config/dds/loopback.xml. Checked: both `own` runs warn once on stderr, naming the id and the flag to change, and
# count exactly one other writer (`ship_id_clashes` 1 in the telemetry JSON's "dds" object and in SimStatus); the
# `other` run neither warns nor counts, nor is it counted; a console on `own` flags the clash in its title; every
# run goes on (the mistake is the operator's) and ends cleanly on SIGTERM. Exit 77 (skip) when no namespace can be
# made. Usage: tests/tools/ship_id_clash_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../netns.sh"
in_private_netns ship_id_clash "$0" "$@"

source "$(dirname "$0")/../scratch.sh"
scratch_dir "*.err" console.txt
# waits up to $2 s for the fixed string $3 in file $1
wait_for() {
  for _ in $(seq $(($2 * 10))); do
    grep -qF -- "$3" "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}
sc="$root/tests/testdata/scenarios/s175_can.yaml"  # calm water, straight ahead
dds=(--dds-domain 7)
warning="shipsim run: warning: DDS: another simulator publishes ship id 'own' on domain 7 (1 other writer): its \
state and ours merge on the bridge consoles and both take its commands; give each process its own --ship-id \
(dds.ship_id in the scenario)"

run() {  # NAME SHIP_ID: a long real-time run, stopped by SIGTERM below
  "$bin" run "$sc" --ship-id "$2" --duration 120 --no-status "${dds[@]}" --telemetry "$tmp/$1.json" \
    >"$tmp/$1.out" 2>"$tmp/$1.err" &
  pids+=($!)
}
run first own
first=$!
# the first one's ShipInfo is out before the second exists: the second gets it from the writer's history
timeout 20 "$bin" dds-echo ship_info --count 1 --timeout 15 "${dds[@]}" >"$tmp/info.jsonl" 2>"$tmp/info.err" \
  || fail "no ShipInfo from the first run"
run second own
second=$!
run other other
other=$!

wait_for "$tmp/first.err" 20 "$warning" || fail "the first run did not warn of the second"
wait_for "$tmp/second.err" 20 "$warning" || fail "the second run did not warn of the first"
sleep 2  # a few more checks and SimStatus samples, after the third run's ShipInfo too
timeout 20 "$bin" dds-echo sim_status --count 12 --timeout 15 "${dds[@]}" >"$tmp/status.jsonl" 2>"$tmp/status.err" \
  || fail "dds-echo sim_status: exit $?"
# a console on the clashing id (no terminal: a text snapshot per second) says so in its title
"$bin" console --ship-id own --duration 4 "${dds[@]}" >"$tmp/console.txt" 2>"$tmp/console.err" \
  || fail "console: exit $?"
grep -qF "[SHIP ID CLASH: 1 other simulator publishes 'own']" "$tmp/console.txt" || fail "console: no clash flag"

for p in "$first" "$second" "$other"; do kill -0 "$p" || fail "a run ended early (pid $p)"; done
kill -TERM "$first" "$second" "$other"
wait "$first" || fail "first run: exit $? on SIGTERM"
wait "$second" || fail "second run: exit $? on SIGTERM"
wait "$other" || fail "other run: exit $? on SIGTERM"

for n in first second; do
  [[ $(grep -cF "another simulator publishes ship id" "$tmp/$n.err") == 1 ]] || fail "$n: not exactly one warning"
done
! grep -q "another simulator publishes\|cannot check" "$tmp/other.err" || fail "the other ship warned"
! grep -q "cannot check" "$tmp/first.err" "$tmp/second.err" || fail "the check did not run"

python3 - "$tmp" <<'PY' || fail "counts"
import json, sys
tmp = sys.argv[1]
tel = {n: json.load(open(f"{tmp}/{n}.json")) for n in ("first", "second", "other")}
for n, t in tel.items():
    d = t["dds"]
    print(n, "ship_id", d["ship_id"], "ship_id_clashes", d["ship_id_clashes"], "ticks", t["ticks"])
    assert d["enabled"] and "ship_id_check_error" not in d and t["stopped_by_signal"] is True, (n, d)
    assert t["ticks"] > 300, (n, t["ticks"])  # ran on after the clash
# exactly one other writer each (the third run's ShipInfo is another key); the other ship counts none
assert tel["first"]["dds"]["ship_id_clashes"] == 1 and tel["second"]["dds"]["ship_id_clashes"] == 1, tel
assert tel["other"]["dds"]["ship_id"] == "other" and tel["other"]["dds"]["ship_id_clashes"] == 0, tel["other"]
# the final line on stdout carries the same counters
for n, want in (("first", 1), ("second", 1), ("other", 0)):
    out = json.loads(open(f"{tmp}/{n}.out").read().strip().splitlines()[-1])
    assert out["dds"]["ship_id_clashes"] == want, (n, out.get("dds"))
# SimStatus: every sample of 'own' (from either run, all after both had warned) says 1; 'other' says 0
st = [json.loads(l)["data"] for l in open(f"{tmp}/status.jsonl") if l.strip()]
own = [s["ship_id_clashes"] for s in st if s["ship_id"] == "own"]
oth = [s["ship_id_clashes"] for s in st if s["ship_id"] == "other"]
print("SimStatus ship_id_clashes: own", own, "other", oth)
assert own and all(c == 1 for c in own), own
assert oth and all(c == 0 for c in oth), oth
PY
echo "ship id clash tests passed"
