#!/usr/bin/env bash
# SIGTERM and SIGKILL mid-run of `shipsim run --trace T --telemetry J` (issue #16 §4), on a deterministic replay of a
# recorded CAN session (tests/testdata/can/s175_helm_session.log), so that every trace row can be checked against
# a full run byte for byte. Paced slowly (--speed 0.01: one row of about 220 bytes a second), so that a writer which
# only wrote when its stream buffer filled (8 KiB: 37 rows) would show nothing for 37 s:
#  - SIGTERM: exit 0; the trace complete (one row per tick, the last line whole) and a prefix of the full run's;
#    the final telemetry (stopped_by_signal, final_state) and the final state on stdout.
#  - SIGKILL: every complete row of the trace parses and is the full run's row; only the last line may be torn; the
#    telemetry file is the last complete rewrite (atomic rename), valid JSON, never ahead of the trace.
# The kill waits until the trace holds 3 complete rows (each on the file within kTraceFlushInterval, 200 ms, of its
# tick: about 3 s after the start); a writer that does not flush meanwhile has nothing there before 37 s, and the
# wait gives up at 25 s. That bound is about liveness (8 x the expected 3 s), not speed.
# Usage: tests/tools/run_kill_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../scratch.sh"
scratch_dir
sc="$root/tests/testdata/scenarios/s175_can.yaml"
log="$root/tests/testdata/can/s175_helm_session.log"
common=(run "$sc" --no-dds --no-status --deterministic --can-replay "$log" --duration 30)

# the full run: the reference rows
"$bin" "${common[@]}" --speed max --trace "$tmp/ref.csv" >/dev/null 2>"$tmp/ref.err" || fail "reference run"
[[ $(wc -l <"$tmp/ref.csv") -eq 3002 ]] || fail "reference rows $(wc -l <"$tmp/ref.csv")"

# complete lines (newline-terminated) in a file
complete_lines() { if [[ -e $1 ]]; then tr -cd '\n' <"$1" | wc -c; else echo 0; fi; }
wait_rows() {  # $1 file, $2 complete data rows wanted (the header is one more line); gives up after 25 s
  local end=$((SECONDS + 25))
  while ((SECONDS < end)); do
    (($(complete_lines "$1") >= $2 + 1)) && return 0
    sleep 0.1
  done
  return 1
}

for sig in TERM KILL; do
  rm -f "$tmp/t.csv" "$tmp/t.json" "$tmp/t.json.tmp" "$tmp/can.log"
  "$bin" "${common[@]}" --speed 0.01 --trace "$tmp/t.csv" --telemetry "$tmp/t.json" --can-log "$tmp/can.log" \
    >"$tmp/t.out" 2>"$tmp/t.err" &
  pid=$!
  pids+=("$pid")
  wait_rows "$tmp/t.csv" 3 || fail "SIG$sig: the trace holds fewer than 3 complete rows after 25 s (not flushed)"
  # the telemetry file is first written after 1 s; wait for it, so that SIGKILL leaves one
  for _ in $(seq 300); do [[ -s $tmp/t.json ]] && break; sleep 0.1; done
  [[ -s $tmp/t.json ]] || fail "SIG$sig: no telemetry file while running"
  kill -s "$sig" "$pid"
  set +e; wait "$pid"; rc=$?; set -e
  if [[ $sig == TERM ]]; then
    [[ $rc -eq 0 ]] || fail "SIGTERM: exit $rc"
  else
    [[ $rc -eq 137 ]] || fail "SIGKILL: exit $rc (want 128 + 9)"
  fi
  [[ -e $tmp/can.log ]] || fail "SIG$sig: --can-log file not created"
  python3 - "$sig" "$tmp" <<'PY' || fail "SIG$sig: outputs"
import json, sys
sig, tmp = sys.argv[1], sys.argv[2]
ref = open(f"{tmp}/ref.csv").read().split("\n")
data = open(f"{tmp}/t.csv").read()
lines = data.split("\n")
torn = lines.pop()  # after the last newline: "" if the file ends with a whole line
assert lines[0] == ref[0], "header"
rows = lines[1:]
for i, row in enumerate(rows):
    f = row.split(",")
    assert len(f) == 18 and int(f[0]) == i, (i, row)  # tick, 11 state columns, 6 wave-motion columns
    [float(x) for x in f[1:]]
    assert row == ref[i + 1], f"row {i} differs from the full run's"
assert len(rows) >= 3
tel = json.load(open(f"{tmp}/t.json"))  # whole: rewritten by rename
if sig == "TERM":
    assert torn == "", "SIGTERM: the trace ends with a whole line"
    assert tel["stopped_by_signal"] is True
    assert tel["ticks"] == tel["final_state"]["tick"] == len(rows) - 1, (tel["ticks"], len(rows))
    assert 0 < tel["ticks"] < 3000
    out = json.loads(open(f"{tmp}/t.out").read())
    assert out["final_state"]["tick"] == tel["ticks"]
    assert tel["can_replay"]["commands_accepted"] > 0, tel.get("can_replay")
else:
    # a torn last line is allowed (it is the start of the next row); the telemetry is a running rewrite (no final)
    assert ref[len(rows) + 1].startswith(torn), "the torn tail is the start of the next row"
    # (the loop publishes its running telemetry every 100 ticks, 100 s at this pace: it still says 0 ticks)
    assert "stopped_by_signal" not in tel and 0 <= tel["ticks"] <= len(rows) - 1, tel
print(f"SIG{sig}: {len(rows)} complete rows, torn tail {len(torn)} bytes, telemetry ticks {tel['ticks']}")
PY
done
echo "run kill tests passed"
