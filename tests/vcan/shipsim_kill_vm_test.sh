#!/usr/bin/env bash
# SIGKILL mid-run on a real vcan (issue #16 §4): in the qemu VM (tests/vcan/README.md) shipsim runs on vcan0 with
# --can-log and --trace while a helm (cansend, source 0x23) gives rudder orders; once the log holds inbound orders
# and shipsim's own sensor frames, shipsim is killed with SIGKILL. Afterwards the CAN log's complete lines (all but a
# torn last line, if any) must parse with the candump parser: the guest replays them with `shipsim run
# --deterministic --can-replay`, which stops with FILE:LINE at the first line it cannot read, and checks their form
# with grep; and the trace's complete rows must have their 18 fields. The checks run in the guest, because the
# serial console that carries the output to the host can pick up kernel messages.
# Usage: tests/vcan/shipsim_kill_vm_test.sh BUILD_DIR
set -euo pipefail
(($# == 1)) || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
[[ -x $build/bin/shipsim ]] || { echo "vcan_kill: $build/bin/shipsim missing" >&2; exit 1; }
# shellcheck source=tests/vcan/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vcan_prepare_vm "$build"
work=$(mktemp -d "${TMPDIR:-/tmp}/vcan-kill.XXXXXX")
trap 'rm -rf "$work"' EXIT
cat >"$work/guest.sh" <<'GUEST'
/shipsim/bin/shipsim run /shipsim/tests/testdata/scenarios/s175_can.yaml --can vcan0 --no-dds --no-status \
  --duration 60 --can-log /tmp/can.log --trace /tmp/trace.csv >/tmp/out.json 2>/tmp/err.txt &
sim=$!
( while kill -0 $sim 2>/dev/null; do cansend vcan0 09F10D23#00F8A30DFF7FFFFF; usleep 200000; done ) &
helm=$!
# wait (at most 120 s: a TCG guest on a loaded host is slow) for 10 inbound orders and 50 of shipsim's own frames
i=0
while :; do
  n_in=$(grep -c ' 09F10D23#' /tmp/can.log 2>/dev/null || true)
  n_out=$(grep -c '40#' /tmp/can.log 2>/dev/null || true)
  [ "${n_in:-0}" -ge 10 ] && [ "${n_out:-0}" -ge 50 ] && break
  i=$((i + 1)); [ $i -lt 1200 ] || { echo "the log never filled: in ${n_in:-0} out ${n_out:-0}"; break; }
  usleep 100000
done
kill -KILL $sim
wait $sim
echo "shipsim rc=$?"
kill $helm 2>/dev/null; wait $helm 2>/dev/null
# complete lines only: a file not ending in a newline has a torn last line
complete() { if [ -s "$1" ] && [ -n "$(tail -c 1 "$1")" ]; then sed '$d' "$1"; else cat "$1"; fi; }
complete /tmp/can.log >/tmp/can_complete.log
complete /tmp/trace.csv >/tmp/trace_complete.csv
echo "can lines $(wc -l </tmp/can.log) complete $(wc -l </tmp/can_complete.log)"
echo "can inbound $(grep -c ' 09F10D23#' /tmp/can_complete.log) outbound $(grep -c '40#' /tmp/can_complete.log)"
echo "can malformed $(grep -cvE '^\([0-9]+\.[0-9]{6}\) vcan0 [0-9A-F]{8}#[0-9A-F]*$' /tmp/can_complete.log)"
echo "trace rows $(($(wc -l </tmp/trace_complete.csv) - 1)) bad $(sed 1d /tmp/trace_complete.csv | awk -F, 'NF != 18' | wc -l)"
/shipsim/bin/shipsim run /shipsim/tests/testdata/scenarios/s175_can.yaml --deterministic --speed max --duration 5 \
  --no-dds --no-status --can-replay /tmp/can_complete.log >/tmp/replay.json 2>/tmp/replay.err
echo "replay rc=$?"
echo "replay accepted $(grep -o '"commands_accepted": *[0-9]*' /tmp/replay.json | head -n 1 | grep -o '[0-9]*$')"
echo @@ERR; cat /tmp/err.txt; echo @@REPLAYERR; cat /tmp/replay.err; echo @@REPLAY; cat /tmp/replay.json; echo @@DONE
GUEST
"$vcan_dir/run_in_vm.sh" --vm "$VCAN_VM_DIR" --timeout "${VCAN_TIMEOUT:-300}" "$work/guest.sh" </dev/null \
  >"$work/vm.txt" || { cat "$work/vm.txt"; echo "vcan_kill: the VM run failed" >&2; exit 1; }
python3 - "$work/vm.txt" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read()
def num(pattern):
    m = re.search(pattern, text, re.M)
    assert m, f"missing: {pattern}\n" + text[-3000:]
    return [int(g) for g in m.groups()]
assert "shipsim rc=137" in text, "shipsim was not killed by SIGKILL (rc 137):\n" + text[-3000:]
lines, complete = num(r"^can lines (\d+) complete (\d+)$")
n_in, n_out = num(r"^can inbound (\d+) outbound (\d+)$")
[malformed] = num(r"^can malformed (\d+)$")
rows, bad = num(r"^trace rows (\d+) bad (\d+)$")
print(f"CAN log: {lines} lines, {complete} complete ({n_in} inbound orders, {n_out} own frames), "
      f"{malformed} malformed; trace: {rows} complete rows, {bad} bad")
assert complete >= lines - 1 and n_in >= 10 and n_out >= 50
assert malformed == 0, "a complete CAN log line does not have candump -l's form"
assert rows > 0 and bad == 0
assert "replay rc=0" in text, "the candump parser refused the killed run's CAN log:\n" + text[-3000:]
[accepted] = num(r"^replay accepted (\d+)$")
assert accepted == n_in, f"the replay decoded {accepted} of the log's {n_in} orders"
PY
echo "vcan_kill: passed"
