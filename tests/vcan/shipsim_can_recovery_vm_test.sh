#!/usr/bin/env bash
# SocketCAN recovery on a real vcan: vcan0 goes down for 2 s while shipsim runs on it. The node
# must count the loss, keep the loop running, reopen its socket once the interface is back, and be heard on the
# bus again (a candump started after the interface came back sees its sensor frames).
# Usage: tests/vcan/shipsim_can_recovery_vm_test.sh BUILD_DIR
set -euo pipefail
(($# == 1)) || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
[[ -x $build/bin/shipsim ]] || { echo "vcan_recovery: $build/bin/shipsim missing" >&2; exit 1; }
# shellcheck source=tests/vcan/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vcan_prepare_vm "$build"
work=$(mktemp -d "${TMPDIR:-/tmp}/vcan-rec.XXXXXX")
trap 'rm -rf "$work"' EXIT
cat >"$work/guest.sh" <<'GUEST'
/shipsim/bin/shipsim run /shipsim/tests/testdata/scenarios/s175_can.yaml --can vcan0 --no-dds --no-status --duration 9 \
  --telemetry /tmp/tel.json >/tmp/out.json 2>/tmp/err.txt &
sim=$!
# take the interface down only once shipsim is on the bus (its first sensor frame): on a loaded host the emulated
# guest may need more than 2 s to start it, and an interface that is down at start is an error, not a recovery
timeout 120 candump -n 1 vcan0,00000040:000000FF >/dev/null || echo "no frame from shipsim within 120 s"
sleep 1
ip link set vcan0 down
sleep 2
ip link set vcan0 up
candump -L vcan0,00000040:000000FF >/tmp/after.log &
dump=$!
wait $sim
echo "shipsim rc=$?"
kill -INT $dump; sleep 1; kill -KILL $dump 2>/dev/null; wait $dump
echo @@TEL; cat /tmp/tel.json; echo @@ERR; cat /tmp/err.txt; echo @@AFTER; cat /tmp/after.log; echo @@DONE
GUEST
"$vcan_dir/run_in_vm.sh" --vm "$VCAN_VM_DIR" --timeout "${VCAN_TIMEOUT:-240}" "$work/guest.sh" </dev/null \
  >"$work/vm.txt" || { cat "$work/vm.txt"; echo "vcan_recovery: the VM run failed" >&2; exit 1; }
python3 - "$work/vm.txt" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read()
def section(name, nxt):
    a = text.index(f"@@{name}\n") + len(name) + 3
    return text[a:text.index(f"@@{nxt}\n", a)]
assert "shipsim rc=0" in text, text[-3000:]
tel = json.loads(section("TEL", "ERR"))
can = tel["can"]
after = re.findall(r"^\(\d+\.\d+\) vcan0 ([0-9A-F]{8})#", section("AFTER", "DONE"), re.M)
print(f"ticks {tel['ticks']}, interface_down {can['interface_down']}, reopened {can['reopened']}, "
      f"tx {can['tx_frames']}, frames heard after the interface came back: {len(after)}")
assert tel["ticks"] == 900, "the loop must keep running while CAN is down"
assert can["interface_down"] >= 1 and can["reopened"] >= 1
assert len(after) > 50, "shipsim was not heard on the bus after recovery"
PY
echo "vcan_recovery: passed"
