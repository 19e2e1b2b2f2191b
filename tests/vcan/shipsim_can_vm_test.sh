#!/usr/bin/env bash
# Real SocketCAN, end to end: inside the qemu VM (tests/vcan/README.md) shipsim runs on vcan0;
# can-utils' cansend gives rudder orders as a helm at source 0x23 would (PGN 127245), `shipsim helm` gives a
# telegraph order, candump records the bus. The host checks that the rudder feedback (127245 from 0x40), the heading
# (127250) and the engine speed (127488) respond as commanded, that every order was accepted, and then replays the
# VM's CAN log deterministically and compares the traces byte for byte (a recorded HIL session reproduces on another
# CPU: the guest's emulated CPU has no FMA, so glibc's libm would round differently there; rt_core/det_math.h).
# Usage: tests/vcan/shipsim_can_vm_test.sh BUILD_DIR REPO_DIR
set -euo pipefail
(($# == 2)) || { echo "usage: $0 BUILD_DIR REPO_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
repo=$(cd "$2" && pwd)
[[ -x $build/bin/shipsim ]] || { echo "vcan_can: $build/bin/shipsim missing" >&2; exit 1; }
# shellcheck source=tests/vcan/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vcan_prepare_vm "$build"

work=$(mktemp -d "${TMPDIR:-/tmp}/vcan-can.XXXXXX")
trap 'rm -rf "$work"' EXIT
duration=28
cat >"$work/guest.sh" <<GUEST
candump -L vcan0 >/tmp/candump.log &
dump=\$!
i=0
until grep -q 'vcan0.*raw' /proc/net/can/rcvlist_all 2>/dev/null; do
  i=\$((i + 1)); [ \$i -lt 100 ] || { echo "candump never bound vcan0"; exit 1; }
  sleep 0.05
done
/shipsim/bin/shipsim run /shipsim/tests/testdata/scenarios/s175_can.yaml --can vcan0 --no-dds --no-status \\
  --duration $duration --can-log /tmp/can.log --trace /tmp/trace.csv --telemetry /tmp/tel.json \\
  >/tmp/out.json 2>/tmp/err.txt &
sim=\$!
sleep 1
# 10 s of 20 deg to starboard, repeated every 0.5 s as a helm does
i=0; while [ \$i -lt 20 ]; do cansend vcan0 09F10D23#00F8A30DFF7FFFFF; usleep 500000; i=\$((i + 1)); done
# 4 s of shipsim helm: rudder 10 deg to port, telegraph 55 rpm
/shipsim/bin/shipsim helm --can vcan0 --rudder -10 --telegraph 55 --duration 4 2>/tmp/helm.txt
# the rest of the run: 10 deg to port by cansend, until shipsim ends (so its watchdog never starves)
while kill -0 \$sim 2>/dev/null; do cansend vcan0 09F10D23#00F82FF9FF7FFFFF; usleep 500000; done
wait \$sim
echo "shipsim rc=\$?"
kill -INT \$dump; wait \$dump
echo @@OUT; cat /tmp/out.json; echo @@ERR; cat /tmp/err.txt; echo @@TEL; cat /tmp/tel.json
echo @@HELM; tail -c 300 /tmp/helm.txt; echo
echo @@CANDUMP; cat /tmp/candump.log
echo @@CANLOG; cat /tmp/can.log
echo @@TRACE; cat /tmp/trace.csv
echo @@TRACESUM; sha256sum /tmp/trace.csv
echo @@DONE
GUEST

"$vcan_dir/run_in_vm.sh" --vm "$VCAN_VM_DIR" --timeout "${VCAN_TIMEOUT:-240}" "$work/guest.sh" </dev/null \
  >"$work/vm.txt" || { cat "$work/vm.txt"; echo "vcan_can: the VM run failed" >&2; exit 1; }

python3 - "$work" <<'PY'
import json, math, re, sys
work = sys.argv[1]
text = open(f"{work}/vm.txt").read()
def section(name, nxt):
    a = text.index(f"@@{name}\n") + len(name) + 3
    return text[a:text.index(f"@@{nxt}\n", a)]
assert "shipsim rc=0" in text, "shipsim did not exit 0:\n" + text[-3000:]
err = section("ERR", "TEL")
tel = json.loads(section("TEL", "HELM"))
open(f"{work}/can.log", "w").write(section("CANLOG", "TRACE"))
open(f"{work}/trace_vm.csv", "w").write(section("TRACE", "TRACESUM"))
# the guest's own checksum of its trace: the copy that crossed the serial console can pick up kernel messages
# (timekeeping and RCU-stall warnings of a TCG guest on a loaded host), a checksum line rarely does
open(f"{work}/trace_vm.sha256", "w").write(section("TRACESUM", "DONE").split()[0] if section("TRACESUM", "DONE").split() else "")
frames = re.findall(r"^\((\d+\.\d+)\) vcan0 ([0-9A-F]{8})#([0-9A-F]*)$", section("CANDUMP", "CANLOG"), re.M)
assert frames, "no frames on the bus"
def s16(b, i): v = b[i] | b[i + 1] << 8; return v - 65536 if v >= 32768 else v
def u16(b, i): return b[i] | b[i + 1] << 8
def s32(b, i): v = int.from_bytes(b[i:i + 4], "little"); return v - 2**32 if v >= 2**31 else v
rudder, heading, rpm, rot = [], [], [], []
for t, cid, data in frames:
    b = bytes.fromhex(data)
    if cid == "09F10D40": rudder.append(math.degrees(s16(b, 4) * 1e-4))   # 127245 position, from us
    if cid == "09F11240": heading.append(math.degrees(u16(b, 1) * 1e-4))  # 127250 heading
    if cid == "09F20040": rpm.append(u16(b, 1) * 0.25)                    # 127488 engine speed
    if cid == "09F11340": rot.append(math.degrees(s32(b, 1) * 3.125e-8))  # 127251 rate of turn, deg/s
print(f"bus: {len(frames)} frames; 127245 x{len(rudder)}, 127250 x{len(heading)}, 127488 x{len(rpm)}")
assert len(rudder) > 100 and len(heading) > 100 and len(rpm) > 100, "feedback missing or too rare"
print(f"rudder feedback: max {max(rudder):+.2f} deg, min {min(rudder):+.2f} deg, last {rudder[-1]:+.2f} deg")
assert max(rudder) > 19.9 and max(rudder) <= 20.01, "rudder did not follow the 20 deg order"
assert min(rudder) < -9.9 and min(rudder) >= -10.01, "rudder did not follow the -10 deg order"
# the rudder's rate, from our own frames in the CAN log (simulation time stamps, so VM stalls do not matter)
own = [(float(t), bytes.fromhex(d)) for t, cid, d in
       re.findall(r"^\((\d+\.\d+)\) \S+ ([0-9A-F]{8})#([0-9A-F]*)$", open(f"{work}/can.log").read(), re.M)
       if cid == "09F10D40"]
rate = max(abs(math.degrees((s16(b2, 4) - s16(b1, 4)) * 1e-4)) / (t2 - t1) for (t1, b1), (t2, b2) in zip(own, own[1:]))
print(f"rudder rate from the log: max {rate:.3f} deg/s (steering gear: 2.32 deg/s)")
assert rate <= 2.32 * 1.01 + math.degrees(1e-4) / 0.1, "rudder moved faster than its rate"
change = [((h - heading[0] + 180) % 360) - 180 for h in heading]  # signed, + to starboard
peak = max(change)
print(f"heading: first {heading[0]:.2f} deg, peak change {peak:+.2f} deg, last change {change[-1]:+.2f} deg")
print(f"rate of turn: peak {max(rot):+.3f} deg/s, last {rot[-1]:+.3f} deg/s")
# starboard rudder first: the bow swings to starboard; after the order to port the swing slows
assert peak > 2.0 and max(rot) > 0.1, "the heading did not respond to the starboard order"
assert rot[-1] < max(rot) - 0.1, "the rate of turn did not respond to the port order"
print(f"engine: first {rpm[0]:.2f} rpm, last {rpm[-1]:.2f} rpm")
assert abs(rpm[-1] - 55) < 1.5, "engine speed did not follow the telegraph order"
can = tel["can"]
print(f"shipsim CAN counters: accepted {can['commands_accepted']}, rejected {can['rejected_total']}, "
      f"tx {can['tx_frames']}, queue full {can['tx_queue_full']}; watchdog trips {tel['rudder_watchdog_trips']}, "
      f"late commands {tel['commands_late']}, overruns {tel['overruns']}")
assert can["commands_accepted"] >= 70 and can["rejected_total"] == 0
assert tel["rudder_watchdog_trips"] == 0
open(f"{work}/late", "w").write(str(tel["commands_late"]))
PY

# replay the VM's log on the host: the same orders at the same ticks
"$build/bin/shipsim" run "$repo/tests/testdata/scenarios/s175_can.yaml" --deterministic --speed max --no-dds --no-status \
  --duration "$duration" --can-replay "$work/can.log" --trace "$work/trace_replay.csv" >/dev/null
late=$(cat "$work/late")
replay_sum=$(sha256sum "$work/trace_replay.csv" | cut -d' ' -f1)
if cmp -s "$work/trace_vm.csv" "$work/trace_replay.csv"; then
  echo "vcan_can: replay of the recorded session is byte-identical ($(wc -l <"$work/trace_vm.csv") trace rows)"
elif [[ $replay_sum == "$(cat "$work/trace_vm.sha256")" ]]; then
  echo "vcan_can: replay of the recorded session is byte-identical (by the guest's sha256; the console copy was garbled:"
  diff "$work/trace_vm.csv" "$work/trace_replay.csv" | head -6 || true
  echo ")"
elif [[ $late -gt 0 ]]; then
  echo "vcan_can: $late order(s) reached the VM's loop after their tick, so the replay differs there (reported, not a failure)"
else
  # both sides of the first differences, and how many rows differ in all
  diff "$work/trace_vm.csv" "$work/trace_replay.csv" >"$work/diff.txt" || true
  echo "rows that differ: $(grep -c '^<' "$work/diff.txt") of $(wc -l <"$work/trace_vm.csv"), in $(grep -c '^[0-9]' "$work/diff.txt") hunk(s)"
  grep '^[0-9]' "$work/diff.txt" | head -5
  echo "VM:"; grep '^<' "$work/diff.txt" | head -4
  echo "replay:"; grep '^>' "$work/diff.txt" | head -4
  echo "vcan_can: FAIL: the replay's trace differs from the recorded session" >&2
  exit 1
fi
echo "vcan_can: passed"
