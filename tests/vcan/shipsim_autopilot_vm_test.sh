#!/usr/bin/env bash
# The reference autopilot in the loop, on real SocketCAN (issue #16 section 2). Inside the qemu VM
# (tests/vcan/README.md) `shipsim run` sails the S-175 in regular beam seas with no rudder program
# (tests/testdata/scenarios/s175_autopilot_beam.yaml) on vcan0, recording the bus (--can-log); `shipsim autopilot`,
# a separate process, reads its heading and rate of turn, holds course 000 and at 120 s changes course 30 deg to
# starboard, sending rudder orders (PGN 127245 from 0x23). The host then bounds the autopilot's report (heading
# error, overshoot, rudder activity; the bounds are explained below), checks the simulator's side (every order
# accepted, no watchdog trip, the trace's final heading), and replays the recorded log deterministically twice:
# the two replays' traces must be byte-identical (cmp), and identical to the VM's live trace (by the guest's sha256:
# 28,000 rows are too many for the serial console) unless an order reached the VM's loop after its tick (commands_late,
# reported as in vcan_can_hil).
# Both processes run at --speed 3 (the autopilot's clock scaled to match) so that 280 s of simulated time take
# ~95 s of the VM's (144 s measured while other builds loaded the host); the report's times are the autopilot's clock
# in simulated seconds: when the emulated CPU falls behind, the simulator's time lags it (337 s of autopilot time for
# 280 s simulated in that run). Overruns are not failed: timing here is noisy; the bounds hold either way.
# Usage: tests/vcan/shipsim_autopilot_vm_test.sh BUILD_DIR REPO_DIR
set -euo pipefail
(($# == 2)) || { echo "usage: $0 BUILD_DIR REPO_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
repo=$(cd "$2" && pwd)
[[ -x $build/bin/shipsim ]] || { echo "vcan_autopilot: $build/bin/shipsim missing" >&2; exit 1; }
# shellcheck source=tests/vcan/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vcan_prepare_vm "$build"

work=$(mktemp -d "${TMPDIR:-/tmp}/vcan-ap.XXXXXX")
trap 'rm -rf "$work"' EXIT
scenario=tests/testdata/scenarios/s175_autopilot_beam.yaml
duration=280                        # simulated s
speed=${VCAN_AP_SPEED:-3}
change_at=120                       # s: the 30 deg course change
settle=80                           # s: the steady windows start this long after a course is set
cat >"$work/guest.sh" <<GUEST
/shipsim/bin/shipsim autopilot --can vcan0 --gains /shipsim/config/autopilot/s175.yaml --course 0 --course-change 30 \
  --at $change_at --settle $settle --speed $speed --wait 120 --scenario /shipsim/$scenario --report /tmp/report.json \
  2>/tmp/ap.txt &
ap=\$!
/shipsim/bin/shipsim run /shipsim/$scenario --can vcan0 --no-dds --no-status --duration $duration --speed $speed \
  --can-log /tmp/can.log --trace /tmp/trace.csv --telemetry /tmp/tel.json >/tmp/out.json 2>/tmp/err.txt
echo "shipsim rc=\$?"
# the autopilot steers until the simulator has ended (so its watchdog never starves), then stops on SIGINT and
# writes its report
kill -INT \$ap
wait \$ap
echo "autopilot rc=\$?"
echo @@ERR; cat /tmp/err.txt; echo @@TEL; cat /tmp/tel.json
echo @@AP; tail -c 600 /tmp/ap.txt; echo
echo @@REPORT; cat /tmp/report.json; echo
echo @@CANLOG; cat /tmp/can.log
echo @@TRACE; sed -n '1p;\$p' /tmp/trace.csv
echo @@TRACESUM; sha256sum /tmp/trace.csv
echo @@DONE
GUEST

"$vcan_dir/run_in_vm.sh" --vm "$VCAN_VM_DIR" --timeout "${VCAN_TIMEOUT:-400}" "$work/guest.sh" </dev/null \
  >"$work/vm.txt" || { tail -c 4000 "$work/vm.txt"; echo "vcan_autopilot: the VM run failed" >&2; exit 1; }

python3 - "$work" "$change_at" <<'PY'
import json, math, sys
work, change_at = sys.argv[1], float(sys.argv[2])
text = open(f"{work}/vm.txt").read()
def section(name, nxt):
    a = text.index(f"@@{name}\n") + len(name) + 3
    return text[a:text.index(f"@@{nxt}\n", a)]
assert "shipsim rc=0" in text, "shipsim did not exit 0:\n" + text[-3000:]
assert "autopilot rc=0" in text, "the autopilot did not exit 0:\n" + section("AP", "REPORT")
print("\n".join(l for l in section("AP", "REPORT").replace("\r", "\n").splitlines() if l.startswith("autopilot:")))
tel = json.loads(section("TEL", "AP"))
rep = json.loads(section("REPORT", "CANLOG"))
open(f"{work}/can.log", "w").write(section("CANLOG", "TRACE"))
open(f"{work}/trace_vm.sha256", "w").write(section("TRACESUM", "DONE").split()[0])
head, last = section("TRACE", "TRACESUM").strip().splitlines()[-2:]
row = dict(zip(head.split(","), last.split(",")))
can = tel["can"]
print(f"shipsim: orders accepted {can['commands_accepted']}, rejected {can['rejected_total']}, watchdog trips "
      f"{tel['rudder_watchdog_trips']}, late {tel['commands_late']}, overruns {tel['overruns']}")
print("report:", json.dumps({k: v for k, v in rep.items() if k != "gains"}))
fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: fails.append(what)
# The simulator's side: every order the autopilot sent was accepted, the watchdog never starved.
check(can["rejected_total"] == 0, "no order rejected")
check(tel["rudder_watchdog_trips"] == 0, "the rudder watchdog never tripped")
# (the order answering the simulator's very last heading may arrive after its loop ended: up to 2 are allowed)
check(rep["orders_sent"] - 2 <= can["commands_accepted"] <= rep["orders_sent"],
      f"every order sent was accepted ({can['commands_accepted']} of {rep['orders_sent']})")
# One order per heading received, and headings throughout the run (10 Hz in the scenario; at least half of them even
# when the emulated CPU falls behind): a node that stopped steering halfway would fall short.
check(rep["orders_sent"] == rep["heading_samples"], f"one order per heading ({rep['orders_sent']} orders)")
check(rep["heading_samples"] >= 0.5 * 10 * rep["duration_s"] and rep["duration_s"] > 260,
      f"headings {rep['heading_samples']} over {rep['duration_s']:.1f} s")
# Bounds. Steady windows: 80-120 s on course 000 and 200-280 s on course 030 (80 s after each course is set). The
# host twin of this test (tests/tools/autopilot_test.cc: the same model, sea, gains and timeline in simulated time)
# gives RMS 0.37 deg, max 0.80 deg, overshoot 0.46 deg, rudder RMS 14.1 deg, mean |rate| 0.46 deg/s; the same run
# there with the gains broken one way at a time gives: no integral action RMS 1.50 deg (the ~12 deg standing rudder
# of this sea needs a 1.5 deg error through kp alone); kd x3 (sluggish) RMS 2.46 deg; kd / 10 (underdamped) RMS
# 2.77 deg, overshoot 6.2 deg, mean |rate| 0.64 deg/s. The bounds sit between, with room for the VM's timing
# (orders a tick late, a rate of turn 0.1 s old, the clock's jitter), not for a broken loop:
# - steady heading error RMS < 1 deg and max < 3 deg: course keeping to a degree is what a heading autopilot is for;
# - overshoot < 5 deg (a sixth of the change), and the new course actually reached (time_to_course_s), or a ship
#   that never turned would show overshoot 0;
# - rudder activity: mean |d order/dt| < 1 deg/s (a loop hunting at the 2.3 deg/s rate limit exceeds it) and
#   rudder RMS < 20 deg (bang-bang at the 25 deg limit exceeds it; the standing rudder alone is ~12 deg).
check(rep["heading_error_rms_deg"] < 1.0, f"steady heading error RMS {rep['heading_error_rms_deg']:.3f} < 1 deg")
check(rep["heading_error_max_deg"] < 3.0, f"steady heading error max {rep['heading_error_max_deg']:.3f} < 3 deg")
check(rep["steady_time_s"] > 100, f"steady windows {rep['steady_time_s']:.1f} s > 100 s")
ch = rep["changes"][0]
check(abs(ch["at_s"] - change_at) < 1e-9 and abs(ch["change_deg"] - 30) < 1e-9, "one change of +30 deg at 120 s")
check(ch["time_to_course_s"] is not None, f"the new course was reached ({ch['time_to_course_s']} s after the change)")
check(0 <= rep["overshoot_deg"] < 5.0, f"overshoot {rep['overshoot_deg']:.3f} < 5 deg")
check(rep["rudder_rate_mean_abs_degps"] < 1.0, f"rudder mean |rate| {rep['rudder_rate_mean_abs_degps']:.4f} < 1 deg/s")
check(rep["rudder_rms_deg"] < 20.0, f"rudder RMS {rep['rudder_rms_deg']:.3f} < 20 deg")
# The simulator's own trajectory agrees: its last heading is within 2 deg of the new course.
psi = float(row["psi_deg"]) % 360 if "psi_deg" in row else None
check(psi is not None and abs((psi - 30 + 180) % 360 - 180) < 2.0, f"the trace's final heading {psi} within 2 deg of 030")
open(f"{work}/late", "w").write(str(tel["commands_late"]))
if fails: sys.exit("vcan_autopilot: FAIL: " + "; ".join(fails))
PY

# replay the VM's log on the host, twice: the same orders at the same ticks
for i in 1 2; do
  "$build/bin/shipsim" run "$repo/$scenario" --deterministic --speed max --no-dds --no-status --duration "$duration" \
    --can-replay "$work/can.log" --trace "$work/trace_replay$i.csv" >/dev/null
done
cmp "$work/trace_replay1.csv" "$work/trace_replay2.csv" ||
  { echo "vcan_autopilot: FAIL: two replays of the same log differ" >&2; exit 1; }
echo "vcan_autopilot: two replays of the recorded log are byte-identical ($(wc -l <"$work/trace_replay1.csv") rows)"
late=$(cat "$work/late")
if [[ $(sha256sum "$work/trace_replay1.csv" | cut -d' ' -f1) == "$(cat "$work/trace_vm.sha256")" ]]; then
  echo "vcan_autopilot: the replay is byte-identical to the VM's live trace (sha256)"
elif [[ $late -gt 0 ]]; then
  echo "vcan_autopilot: $late order(s) reached the VM's loop after their tick, so the replay differs from the live run (reported, not a failure)"
else
  echo "vcan_autopilot: FAIL: the replay's trace differs from the recorded session" >&2
  exit 1
fi
echo "vcan_autopilot: passed"
