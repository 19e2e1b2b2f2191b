#!/usr/bin/env bash
# CAN faults on a real vcan (docs/can.md "Faults"), in one VM boot: while shipsim runs on vcan0 with the rudder
# allow-listed to the helm (tests/testdata/scenarios/s175_can_faults.yaml), the guest sends
#   - the helm's order (10 deg, 0x23), then a spoofed hard-over order from 0x30 (a known node, not allowed for 127245);
#   - malformed frames and invalid values: DLC 5, the angle "not available" (0x7FFF), 40 deg (beyond 35 deg);
#   - error frames with CAN_ERR_BUSOFF and CAN_ERR_RESTARTED (vcan has no controller; cansend's 8-digit id with
#     0x20000000 sends an error frame, which vcan echoes to the sockets that asked for error frames);
#   - a babbling node: cangen -g 0 (no gap) for 3 s, spoofed 127245 frames from 0x31 with random data, and a second
#     one with random extended ids (which the node's kernel filters drop).
# Checked: shipsim ends normally after all its ticks (the schedule on simulated time), every trace row finite, each
# fault counted under its name in the telemetry JSON, the spoofed order never executed (the 127245 feedback echoes
# the helm's order to the end), and shipsim heard on the bus during the flood.
# Usage: tests/vcan/shipsim_can_faults_vm_test.sh BUILD_DIR
set -euo pipefail
(($# == 1)) || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
[[ -x $build/bin/shipsim ]] || { echo "vcan_can_faults: $build/bin/shipsim missing" >&2; exit 1; }
# shellcheck source=tests/vcan/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vcan_prepare_vm "$build"
work=$(mktemp -d "${TMPDIR:-/tmp}/vcan-faults.XXXXXX")
trap 'rm -rf "$work"' EXIT
cat >"$work/guest.sh" <<'GUEST'
/shipsim/bin/shipsim run /shipsim/tests/testdata/scenarios/s175_can_faults.yaml --can vcan0 --no-dds --no-status \
  --duration 14 --telemetry /tmp/tel.json --trace /tmp/trace.csv --can-log /tmp/can.log >/tmp/out.json 2>/tmp/err.txt &
sim=$!
timeout 120 candump -n 1 vcan0,00000040:000000FF >/dev/null || echo "no frame from shipsim within 120 s"
cansend vcan0 09F10D23#00F8D106FF7FFFFF     # the helm: 10 deg
sleep 1
cansend vcan0 09F10D30#00F823E8FF7FFFFF     # spoofed: -35 deg from 0x30
cansend vcan0 09F10D23#00F8A30DFF           # DLC 5
cansend vcan0 09F10D23#00F8FF7FFF7FFFFF     # angle order not available
cansend vcan0 09F10D23#00F8451BFF7FFFFF     # 40 deg: beyond the steering gear
cansend vcan0 20000040#0000000000000000     # error frame: bus-off
cansend vcan0 20000100#0000000000000000     # error frame: controller restarted
candump -L vcan0,00000040:000000FF >/tmp/during.log &
dump=$!
cangen vcan0 -g 0 -i -e -I 09F10D31 -L 8 -D r >/dev/null 2>&1 &
flood1=$!
cangen vcan0 -g 0 -i -e >/dev/null 2>&1 &
flood2=$!
sleep 3
kill $flood1 $flood2; wait $flood1 $flood2 2>/dev/null
kill -INT $dump; sleep 0.5; kill -KILL $dump 2>/dev/null; wait $dump 2>/dev/null
wait $sim
echo "shipsim rc=$?"
echo @@TEL; cat /tmp/tel.json; echo @@ERR; cat /tmp/err.txt; echo @@DURING; cat /tmp/during.log
# the trace in brief (the serial console is slow): rows (ticks 0 ... 1400), rows out of tick order or off the
# t = tick * dt grid, rows with a non-finite value, the header and the last row
echo @@TRACE
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) { if ($i == "t_s") c = i; if ($i == "tick") n = i }; next }
         { d = $c - 0.01 * k; if ($n != k || d > 1e-9 || d < -1e-9) off++; k++ }
         tolower($0) ~ /nan|inf/ { bad++ }
         END { printf "rows %d off_grid %d non_finite %d\n", k, off, bad }' /tmp/trace.csv
head -n 1 /tmp/trace.csv; tail -n 1 /tmp/trace.csv
echo @@LOG; grep ' 09F10D40#' /tmp/can.log; echo @@DONE
GUEST
"$vcan_dir/run_in_vm.sh" --vm "$VCAN_VM_DIR" --timeout "${VCAN_TIMEOUT:-300}" "$work/guest.sh" </dev/null \
  >"$work/vm.txt" || { tail -c 4000 "$work/vm.txt"; echo "vcan_can_faults: the VM run failed" >&2; exit 1; }
python3 - "$work/vm.txt" <<'PY'
import json, math, re, sys
text = open(sys.argv[1]).read()
def section(name, nxt):
    a = text.index(f"@@{name}\n") + len(name) + 3
    return text[a:text.index(f"@@{nxt}\n", a)]
assert "shipsim rc=0" in text, text[-3000:]
tel = json.loads(section("TEL", "ERR"))
can = tel["can"]
rej = can["rejected"]
print(f"ticks {tel['ticks']}, rx {can['rx_frames']}, rx_backlogged {can['rx_backlogged']}, "
      f"rx_kernel_dropped {can['rx_kernel_dropped']}, source_rejected {can['source_rejected']}, "
      f"bus_off {can['bus_off']}, restarted {can['restarted']}, error_frames {can['error_frames']}, "
      f"wrong_length {rej['wrong_length']}, not_available {rej['not_available']}, out_of_range {rej['out_of_range']}, "
      f"accepted {can['commands_accepted']}, tx {can['tx_frames']}, tx_queue_full {can['tx_queue_full']}")
# the schedule on simulated time: every tick, one trace row each, t = tick * dt, all finite
assert tel["ticks"] == 1400, "the loop must run all its ticks"
summary, header, last = section("TRACE", "LOG").strip().splitlines()
m = re.fullmatch(r"rows (\d+) off_grid (\d+) non_finite (\d+)", summary)
assert m, summary
assert m.groups() == ("1401", "0", "0"), f"trace: {summary}"
head, last = header.split(","), last.split(",")
assert all(math.isfinite(float(v)) for v in last), last
# each fault counted under its name
assert can["bus_off"] >= 1 and can["restarted"] >= 1, "the error frames were not counted"
assert can["error_frames"] >= 2
assert rej["wrong_length"] >= 1 and rej["not_available"] >= 1 and rej["out_of_range"] >= 1
assert can["source_rejected"]["127245"] >= 1000, "the flood of spoofed 127245 frames was not counted"
# (the random-id flood may hit a command PGN from a random source now and then: counted there, not asserted)
assert rej["source_not_accepted"] == sum(can["source_rejected"].values())
assert can["commands_accepted"] >= 1
assert can["interface_down"] == 0
# the spoofed order was never executed: the 127245 feedback's angle order (bytes 2-3) is the helm's to the end
orders = re.findall(r"09F10D40#....(....)", section("LOG", "DONE"))
assert orders, "no 127245 feedback in the CAN log"
assert "23E8" not in orders, "the spoofed -35 deg order was executed"
assert orders[-1] == "D106", f"the last executed order is {orders[-1]}, not the helm's 10 deg (D106)"
rud = head.index("rudder_deg")
assert abs(float(last[rud]) - 10) < 0.5, f"rudder at the end {last[rud]} deg"
# shipsim kept publishing while the bus was flooded
heard = re.findall(r"^\(\d+\.\d+\) vcan0 09F11240#", section("DURING", "TRACE"), re.M)
print(f"heading frames (127250) from shipsim heard during the 3 s flood: {len(heard)}")
assert len(heard) >= 3, "shipsim was not heard on the bus during the flood"
PY
echo "vcan_can_faults: passed"
