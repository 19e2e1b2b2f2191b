#!/usr/bin/env bash
# The exercise network's interface disappears under a running simulator (a cable pulled; here the veth deleted):
# the loop goes on, and SIGTERM still ends the run cleanly with its outputs written. With Cyclone 0.10's default
# per-socket receive threads it did not: they sit in recvmsg, dds_delete waits for them, and they are woken only
# by a packet to their own socket, which cannot be sent any more (config/dds/exercise.xml says why it runs one
# receive thread). The script re-executes itself in a private network namespace holding only lo
# (tests/netns.sh), makes a child namespace A joined to it by a veth pair (10.78.0.1/24, 10.78.0.2/24), runs
# `shipsim run` in A on config/dds/exercise.xml, deletes the veth 4 s in, sends SIGTERM 6 s later and expects the
# process gone within 10 s, exit 0, stopped by the signal, the telemetry written and the trace past the loss.
# Exit 77 (skip) when no namespace can be made. Usage: tests/tools/dds_link_loss_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../netns.sh"
in_private_netns dds_link_loss "$0" "$@"
for t in ip nsenter unshare; do command -v $t >/dev/null || { echo "FAIL: $t not installed"; exit 1; }; done

source "$(dirname "$0")/../scratch.sh"
scratch_dir run.err

others=$(ip -o link show | awk -F': ' '$2 != "lo" {print $2}')
[[ -z $others ]] || fail "the outer namespace has interfaces besides lo: $others"
ip link set lo up
unshare -n sleep 600 & pids+=($!); ns_a=$!
for _ in $(seq 50); do
  [[ $(readlink /proc/$ns_a/ns/net) != $(readlink /proc/$$/ns/net) ]] 2>/dev/null && break
  sleep 0.1
done
ip link add lla type veth peer name llb || fail "ip link add veth"
ip link set lla netns "$ns_a" || fail "moving the veth end"
in_a=(nsenter -t "$ns_a" -n env SHIPSIM_DDS_INTERFACE=lla)
"${in_a[@]}" sh -c 'ip link set lo up multicast on && ip addr add 10.78.0.1/24 dev lla && ip link set lla up multicast on' \
  || fail "namespace A"
ip addr add 10.78.0.2/24 dev llb && ip link set llb up multicast on || fail "the outer end"

"${in_a[@]}" "$bin" run "$root/tests/testdata/scenarios/exercise_own1.yaml" --ship-id own1 --duration 120 --no-status \
  --dds-domain 13 --dds-config "$root/config/dds/exercise.xml" --trace "$tmp/trace.csv" \
  --telemetry "$tmp/tel.json" >"$tmp/run.out" 2>"$tmp/run.err" &
pids+=($!); run=$!
sleep 4
kill -0 $run 2>/dev/null || fail "shipsim run ended before the link was deleted"
ip link del llb || fail "ip link del"  # takes both ends: the simulator's interface is gone
sleep 6
kill -0 $run 2>/dev/null || fail "shipsim run ended on the link's loss instead of running on"
kill -TERM $run
for _ in $(seq 100); do kill -0 $run 2>/dev/null || break; sleep 0.1; done
if kill -0 $run 2>/dev/null; then
  fail "shipsim run still there 10 s after SIGTERM with its interface gone (Cyclone's receive threads?)"
fi
rc=0
wait $run || rc=$?
[[ $rc == 0 ]] || fail "exit $rc after SIGTERM"
python3 - "$tmp/run.out" "$tmp/tel.json" "$tmp/trace.csv" <<'EOF' || fail "outputs"
import csv, json, sys
out, tel, trace = sys.argv[1:]
final = [json.loads(l) for l in open(out) if l.startswith("{")]
assert final and final[-1].get("stopped_by_signal") is True, f"no final JSON line stopped by the signal: {final}"
t = json.load(open(tel))
rows = list(csv.DictReader(open(trace)))
last = float(rows[-1]["t_s"])
# the link went at about 4 s of wall time; real-time mode skips missed periods, so under load simulated time may
# lag wall time a little: 5 s simulated is past the loss with a margin
assert last > 5.0, f"trace ends at {last} s: the loop did not go on after the link's loss"
assert t["ticks"] >= len(rows) - 1, (t["ticks"], len(rows))
print(f"ok: exit 0 after SIGTERM, trace to {last:.2f} s, {t['ticks']} ticks, {t['overruns']} overruns")
EOF
echo "PASS: the interface lost mid-run; the loop ran on and SIGTERM ended the run cleanly"
