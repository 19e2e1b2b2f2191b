#!/usr/bin/env bash
# `shipsim station` in a real browser (Debian's headless Chromium driven by python3-selenium), inside a private
# network namespace (only lo; re-executes itself under `unshare -n`, or `unshare -rn` without root): a simulator
# (`shipsim run` of tests/testdata/scenarios/s175_station.yaml, 4x real time, DDS on), `dds-echo` as the witness of
# what the simulator publishes, and the station. tests/station/station_browser_test.py drives the page and checks
# it against the witness; this script checks the command line and, at the end, the simulator's own counters.
# Keeps the page's screenshot in a turn as ARTEFACTS/station_turn.png. Exit 77 (skip) when no namespace can be made.
# Usage: tests/station/station_browser_test.sh BIN REPO ARTEFACTS
set -euo pipefail
bin=$1
root=$2
artefacts=$3
source "$(dirname "$0")/../netns.sh"
in_private_netns station_browser "$0" "$@"
for tool in chromium chromedriver; do
  command -v $tool >/dev/null || { echo "FAIL: $tool not installed (run tools/setup)"; exit 1; }
done
# Debian's python3-selenium is in Debian's python3, which another python3 earlier on PATH (pyenv) does not see
py=/usr/bin/python3
"$py" -c "import selenium" 2>/dev/null || { echo "FAIL: python3-selenium not installed (run tools/setup)"; exit 1; }

source "$(dirname "$0")/../scratch.sh"
scratch_dir "*.err" "*.out"
mkdir -p "$artefacts"

# ---- the command line: bad --listen, a non-loopback address without --allow-remote ---------------------------
grep -q -- "--allow-remote" <<<"$("$bin" station --help)" || fail "station --help lists --allow-remote"
set +e
"$bin" station --listen 127.0.0.1 --duration 1 >/dev/null 2>"$tmp/e1.txt"; rc1=$?
"$bin" station --listen nowhere:80 --duration 1 >/dev/null 2>"$tmp/e2.txt"; rc2=$?
"$bin" station --listen 127.0.0.1:70000 --duration 1 >/dev/null 2>"$tmp/e3.txt"; rc3=$?
"$bin" station --listen 0.0.0.0:8081 --duration 1 >/dev/null 2>"$tmp/e4.txt"; rc4=$?
set -e
[[ $rc1 -eq 2 && $rc2 -eq 2 && $rc3 -eq 2 && $rc4 -eq 2 ]] || fail "bad --listen exits $rc1 $rc2 $rc3 $rc4 (want 2)"
grep -q "expected ADDR:PORT" "$tmp/e1.txt" || fail "no port: $(cat "$tmp/e1.txt")"
grep -q "'nowhere' is not a numeric IP address" "$tmp/e2.txt" || fail "bad host: $(cat "$tmp/e2.txt")"
grep -q "port '70000'" "$tmp/e3.txt" || fail "bad port: $(cat "$tmp/e3.txt")"
grep -q "not a loopback address.*--allow-remote" "$tmp/e4.txt" || fail "remote without flag: $(cat "$tmp/e4.txt")"

# ---- the live session ------------------------------------------------------------------------------------------
sc="$root/tests/testdata/scenarios/s175_station.yaml"
# long enough for a slow machine (a sanitizer build, a loaded CI): stopped by SIGTERM after the browser checks
# ShipState at 10 Hz of simulated time (40 a second at 4x; the default 50 Hz would make 200): the station shows
# 10 a second anyway, and the witness, the station and the browser have less to do on a slow machine
"$bin" run "$sc" --speed 4 --duration 1200 --dds-state-rate 10 --no-status --telemetry "$tmp/tel.json" >"$tmp/run.out" 2>"$tmp/run.err" &
pids+=($!); run_pid=$!
# a second ship of the exercise on the same domain, from another origin; stopped by SIGTERM at the end
"$bin" run "$root/tests/testdata/scenarios/s175_station_ship2.yaml" --ship-id ship2 --duration 3600 --dds-state-rate 10 --no-status \
  --telemetry "$tmp/tel2.json" >"$tmp/run2.out" 2>"$tmp/run2.err" &
pids+=($!); run2_pid=$!
"$bin" dds-echo >"$tmp/echo.jsonl" 2>"$tmp/echo.err" &
pids+=($!); echo_pid=$!
"$bin" station --listen 127.0.0.1:8080 >"$tmp/station.out" 2>"$tmp/station.err" &
pids+=($!); station_pid=$!
# the same station beyond loopback: every address of the namespace (lo only), so it needs the token
"$bin" station --listen 0.0.0.0:8081 --allow-remote >"$tmp/remote.out" 2>"$tmp/remote.err" &
pids+=($!); remote_pid=$!
for _ in $(seq 100); do
  grep -q "serving" "$tmp/station.out" 2>/dev/null && grep -q "^shipsim station: token" "$tmp/remote.out" 2>/dev/null \
    && break
  sleep 0.1
done
grep -q "serving http://127.0.0.1:8080/ (loopback only" "$tmp/station.out" || fail "station did not start"
token=$(sed -n 's/^shipsim station: token \([0-9a-f]*\)$/\1/p' "$tmp/remote.out")
[[ ${#token} -eq 32 ]] || fail "no 32-digit token printed: $(cat "$tmp/remote.out")"

"$py" "$root/tests/station/station_browser_test.py" --tmp "$tmp" --artefacts "$artefacts" --token "$token" \
  --station-pid "$station_pid" --bin "$bin" --ship2-scenario "$root/tests/testdata/scenarios/s175_station_ship2.yaml" \
  --panel-scenario "$root/tests/testdata/scenarios/s175_panel_small.yaml" || fail "browser checks"

# ---- afterwards: the simulator ran on undisturbed and counted exactly the page's commands -----------------------
kill -TERM "$run_pid" "$run2_pid"
wait "$run_pid" || fail "shipsim run exit $? on SIGTERM"
wait "$run2_pid" || fail "shipsim run (ship2) exit $? on SIGTERM"
kill -TERM "$station_pid" "$remote_pid"
wait "$station_pid" || fail "station exit $? on SIGTERM"
wait "$remote_pid" || fail "remote station exit $? on SIGTERM"
kill -INT "$echo_pid"; wait "$echo_pid" || true
python3 - "$tmp" <<'PY' || fail "the simulator's counters"
import json, sys
tmp = sys.argv[1]
tel = json.load(open(f"{tmp}/tel.json"))
d = tel["dds"]
# accepted: the page's two sea states (regular, JONSWAP), its pause, resume, rudder order and reset; rejected: its
# 40 m waves; ignored: the telegraph order for ship2 (see below). The unparsable rudder order, the reload and the
# closing sent nothing.
assert d["commands_accepted"] == 6 and d["commands_rejected"] == 1 and d["commands_ignored"] == 1, d
assert tel["stopped_by_signal"] is True and tel["ticks"] > 10000, tel["ticks"]  # ran until stopped
print("simulator: DDS commands accepted", d["commands_accepted"], "rejected", d["commands_rejected"],
      "ignored (for ship2)", d["commands_ignored"],
      "ticks", tel["ticks"], "overruns", tel["overruns"], "(reported, not judged)")
tel2 = json.load(open(f"{tmp}/tel2.json"))
# ship2 took its telegraph order only. The commands are on one topic for every ship: each bridge sees those sent
# to the other ship and counts them as ignored (not for this ship), not as rejected, changing nothing
assert tel2["dds"]["commands_accepted"] == 1 and tel2["dds"]["commands_rejected"] == 0, tel2["dds"]
assert tel2["dds"]["commands_ignored"] == 7, tel2["dds"]
assert tel2["final_state"]["rudder_order_deg"] == 0 and tel2["final_state"]["rps_order"] == 1.0, tel2["final_state"]
assert tel2["stopped_by_signal"] is True and tel2["ticks"] > 1000, tel2["ticks"]
# the second simulator started as ship2 near the end (the browser checks): ship2 and it counted one clash each,
# ship1 none
assert d["ship_id_clashes"] == 0 and tel2["dds"]["ship_id_clashes"] == 1, (d, tel2["dds"])
assert json.load(open(f"{tmp}/tel_clash.json"))["dds"]["ship_id_clashes"] == 1
PY
grep -q "page .* gone" "$tmp/station.err" || fail "the station did not see the page go"
grep -q "stopped; HTTP requests" "$tmp/station.err" || fail "station summary"
grep -Eq "unauthorized [1-9]" "$tmp/remote.err" \
  || fail "the remote station refused nothing: $(tail -1 "$tmp/remote.err")"
echo "station browser tests passed"
