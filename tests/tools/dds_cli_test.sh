#!/usr/bin/env bash
# DDS end to end through the command line, inside a private network namespace (only lo, multicast on;
# the script re-executes itself under `unshare -n`, or `unshare -rn` without root): `shipsim run` on a calm
# scenario publishes ShipState/ShipInfo/SimStatus/WaveField; `dds-echo` prints them as JSON lines; a late joiner
# still gets ShipInfo; `instructor pause`/`resume` freeze and restart simulated time; out-of-range waves and rudder
# are rejected with reasons in SimStatus and change nothing; a console killed with SIGKILL and restarted does not
# disturb the loop; tshark on lo sees our topic and type names. Exit 77 (skip) when no namespace can be made.
# Usage: tests/tools/dds_cli_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../netns.sh"
in_private_netns dds_cli "$0" "$@"
command -v tshark >/dev/null || { echo "FAIL: tshark not installed (run tools/setup)"; exit 1; }

source "$(dirname "$0")/../scratch.sh"
scratch_dir "*.err" run.out
now() { date +%s.%N; }
sc="$root/tests/testdata/scenarios/s175_can.yaml"  # calm water, straight ahead at Fn 0.15, origin 59.9N 10.7E

# ---- command line only: help, bad input, nobody there ------------------------------------------------------------
for sub in dds-echo instructor console; do grep -q "Usage" <<<"$("$bin" "$sub" --help)" || fail "$sub --help"; done
grep -q -- "--no-dds" <<<"$("$bin" run --help)" || fail "run --help lists --no-dds"
set +e
"$bin" dds-echo no_such_topic >/dev/null 2>&1; rc1=$?
"$bin" instructor waves 1 2 >/dev/null 2>&1; rc2=$?
"$bin" instructor jump >/dev/null 2>&1; rc3=$?
set -e
[[ $rc1 -eq 2 && $rc2 -eq 2 && $rc3 -eq 2 ]] || fail "bad input exits $rc1 $rc2 $rc3 (want 2)"

# ---- the live session ------------------------------------------------------------------------------------------
tshark -i lo -a duration:25 -w "$tmp/cap.pcapng" >"$tmp/tshark.out" 2>"$tmp/tshark.err" &
pids+=($!); tshark_pid=$!
for _ in $(seq 100); do grep -q "Capturing on" "$tmp/tshark.err" 2>/dev/null && break; sleep 0.1; done
grep -q "Capturing on" "$tmp/tshark.err" || fail "tshark did not start capturing"

# nobody on the domain yet: both give up with exit 3 (meanwhile the run starts)
set +e
"$bin" dds-echo --timeout 1 --dds-domain 7 >/dev/null 2>&1; rc1=$?
"$bin" instructor pause --timeout 1 --dds-domain 7 >/dev/null 2>&1; rc2=$?
set -e
[[ $rc1 -eq 3 && $rc2 -eq 3 ]] || fail "no simulator: dds-echo exit $rc1, instructor exit $rc2 (want 3)"

t_start=$(now)
"$bin" run "$sc" --duration 20 --no-status --telemetry "$tmp/tel.json" >"$tmp/run.out" 2>"$tmp/run.err" &
pids+=($!); run_pid=$!
"$bin" dds-echo --timeout 10 >"$tmp/echo.jsonl" 2>"$tmp/echo.err" &
pids+=($!); echo_pid=$!
"$bin" console >"$tmp/console1.txt" 2>"$tmp/console1.err" &
pids+=($!); con1_pid=$!
sleep 3
"$bin" dds-echo ship_info --count 1 --timeout 8 >"$tmp/late.jsonl" 2>"$tmp/late.err" || fail "late joiner: no ShipInfo"

"$bin" instructor pause 2>"$tmp/pause.err" || fail "instructor pause"
t_paused=$(now)
sleep 2
t_resume=$(now)
"$bin" instructor resume 2>"$tmp/resume.err" || fail "instructor resume"
t_resumed=$(now)
sleep 1
t_reject=$(now)
"$bin" instructor waves 40 10 0 2>"$tmp/waves.err" || fail "instructor waves (sent, to be rejected)"
"$bin" instructor rudder 80 2>"$tmp/rudder.err" || fail "instructor rudder (sent, to be rejected)"
t_rejected=$(now)

# the console: SIGKILL, restart. The loop must go on undisturbed: every tick taken, no DDS write error, the new
# console served. Overruns are reported, not asserted: on this VM one can happen at any time (timing claims are
# benchmarks here, never pass/fail tests).
overruns() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['overruns'])" "$tmp/tel.json"; }
sleep 1.2
ovr_before=$(overruns)
kill -9 "$con1_pid"
{ wait "$con1_pid" || true; } 2>/dev/null
"$bin" console >"$tmp/console2.txt" 2>"$tmp/console2.err" &
pids+=($!); con2_pid=$!
sleep 2.5
ovr_after=$(overruns)
echo "overruns around the console kill: $ovr_before -> $ovr_after (reported, not judged)"

wait "$run_pid" || fail "shipsim run exit $?"
t_end=$(now)
kill -TERM "$con2_pid"
wait "$con2_pid" || fail "console exit $? on SIGTERM"
kill -INT "$echo_pid"
wait "$echo_pid" || fail "dds-echo exit $? on SIGINT"
kill -INT "$tshark_pid" 2>/dev/null || true
wait "$tshark_pid" 2>/dev/null || true

# ---- what was seen ---------------------------------------------------------------------------------------------
python3 - "$tmp" "$t_start" "$t_paused" "$t_resume" "$t_resumed" "$t_reject" "$t_rejected" "$t_end" <<'PY' \
  || fail "DDS samples"
import json, math, sys
tmp = sys.argv[1]
t_start, t_paused, t_resume, t_resumed, t_reject, t_rejected, t_end = map(float, sys.argv[2:])
by = {"ship_state": [], "ship_info": [], "sim_status": [], "wave_field": []}
for line in open(f"{tmp}/echo.jsonl"):
    j = json.loads(line)
    assert set(j) == {"topic", "data"}, j.keys()
    by[j["topic"]].append(j["data"])
for k, v in by.items():
    assert v, f"no {k} samples"
print("samples:", {k: len(v) for k, v in by.items()})

# ShipState: plausible values (S-175 at Fn 0.15 straight ahead from 59.9N 10.7E), 50 Hz
st = by["ship_state"]
for s in st:
    assert s["ship_id"] == "ship1"
    assert 5.5 < s["sog_mps"] < 7.0, s["sog_mps"]
    assert abs(s["heading_rad"]) < 1e-6 and abs(s["lat_deg"] - 59.9) < 0.01 and abs(s["lon_deg"] - 10.7) < 1e-6
    assert 0.5 < s["rps_actual"] < 2 and all(math.isfinite(s[k]) for k in s if isinstance(s[k], float))
assert 500 < len(st) < 1100, len(st)   # 20 s at 50 Hz, less the start-up
ticks = [s["tick"] for s in st]
assert ticks == sorted(ticks), "ShipState in tick order"

# ShipInfo, on the live echo and on the late joiner
for info in by["ship_info"] + [json.loads(l)["data"] for l in open(f"{tmp}/late.jsonl")]:
    assert info["ship_id"] == "ship1" and info["lpp_m"] == 175.0 and info["hull_model"], info
    assert abs(info["max_rudder_rad"] - math.radians(35)) < 1e-9 and info["origin_lat_deg"] == 59.9, info
assert len(open(f"{tmp}/late.jsonl").read().splitlines()) == 1

# pause: sim_time stands still with status_flags bit 2; resume: it moves on
paused = [s for s in st if t_paused + 0.3 < s["utc_time_s"] < t_resume]
assert len(paused) > 50, len(paused)
assert max(s["sim_time_s"] for s in paused) == min(s["sim_time_s"] for s in paused), "sim_time stopped"
assert all(s["status_flags"] & 4 for s in paused), "paused flag"
after = [s for s in st if t_resumed + 0.3 < s["utc_time_s"] < t_reject]
assert len(after) > 20, len(after)
assert after[-1]["sim_time_s"] > after[0]["sim_time_s"] and not any(s["status_flags"] & 4 for s in after)
assert any(s["paused"] for s in by["sim_status"]), "SimStatus.paused"

# rejections: the reasons in SimStatus, nothing changed (rudder order, calm wave field)
reasons = {r["reason"] for s in by["sim_status"] for r in s["recent_rejections"] if r["source"] == "dds"}
assert any(r.startswith("SET_WAVES") and "height" in r for r in reasons), reasons
assert any(r.startswith("SET_RUDDER") for r in reasons), reasons
last = by["sim_status"][-1]
assert last["dds_commands_rejected"] == 2 and last["dds_commands_accepted"] == 2, last
assert all(s["rudder_ordered_rad"] == 0 and s["rudder_actual_rad"] == 0 for s in st), "rudder unchanged"
late_waves = by["wave_field"][-1]
assert late_waves["nx"] * late_waves["ny"] == len(late_waves["elevation_m"]) > 0
assert all(z == 0 for w in by["wave_field"] for z in w["elevation_m"]), "still calm"

# the run: every tick, DDS counters
tel = json.load(open(f"{tmp}/tel.json"))
assert tel["ticks"] == 2000 and tel["stopped_by_signal"] is False, tel["ticks"]
assert tel["final_state"]["t_s"] < 20 - 1.5, tel["final_state"]["t_s"]   # ~2 s of it paused
d = tel["dds"]
assert d["enabled"] and d["commands_accepted"] == 2 and d["commands_rejected"] == 2 and d["write_errors"] == 0, d
assert d["state_published"] >= len(st), d
out = json.loads(open(f"{tmp}/run.out").read())
assert out["ticks"] == 2000 and out["dds"]["commands_rejected"] == 2
print("overruns", tel["overruns"], "tick p99", tel["tick_compute_us_p99"], "us")
PY

for f in console1 console2; do
  grep -q "^heading" "$tmp/$f.txt" || fail "$f: no snapshot"
done
grep -q "rejected   t .* dds: SET_" "$tmp/console2.txt" || fail "console2: rejections not shown"

# tshark: our topic and type names on the wire (SEDP)
tshark -r "$tmp/cap.pcapng" -Y rtps -T fields -e rtps.param.topicName -e rtps.param.typeName \
  >"$tmp/rtps.txt" 2>/dev/null || fail "tshark -r"
for t in ship_state ship_info sim_status wave_field instructor_command; do
  grep -q "rt/shipsim/$t" "$tmp/rtps.txt" || fail "tshark: no topic rt/shipsim/$t"
done
for t in ShipState ShipInfo SimStatus WaveField InstructorCommand; do
  grep -q "shipsim_msgs::msg::dds_::${t}_" "$tmp/rtps.txt" || fail "tshark: no type shipsim_msgs::msg::dds_::${t}_"
done

# --no-dds: nothing on the wire, no dds section
"$bin" run "$sc" --duration 1 --speed max --no-status --no-dds --telemetry "$tmp/nodds.json" >/dev/null
python3 -c "import json,sys; assert 'dds' not in json.load(open(sys.argv[1]))" "$tmp/nodds.json" || fail "--no-dds"
echo "dds cli tests passed"
