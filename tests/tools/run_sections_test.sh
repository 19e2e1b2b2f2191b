#!/usr/bin/env bash
# One scenario file runs the whole simulator (issue #16 §1): its `can:`, `dds:` and `initial.waves:` (with
# `seakeeping:`) sections reach `shipsim run`, and each command-line flag overrides its section's setting:
#   --dds-domain, --ship-id, --dds-state-rate, --dds-config over dds.domain, dds.ship_id, dds.state_rate, dds.config;
#   --no-dds over the whole section (and over dds.enabled: true); a flag does not turn on a section's enabled: false;
#   the CAN interface is the command line's only (--can; a replay with --can-replay), the rest of CAN is can:'s.
# Reads the settings in force from the telemetry JSON (dds.domain_id, ship_id, state_rate_hz, config_file) and
# checks a reader on the overriding domain gets the overriding ship id. Inside a private network namespace.
# Usage: tests/tools/run_sections_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../netns.sh"
in_private_netns run_sections "$0" "$@"

source "$(dirname "$0")/../scratch.sh"
scratch_dir
cp "$root/config/dds/loopback.xml" "$tmp/file.xml"
cp "$root/config/dds/loopback.xml" "$tmp/flag.xml"
scenario() {  # NAME DDS_SECTION: a scenario in $tmp with the given dds: section (empty: none)
  cat >"$tmp/$1.yaml" <<YAML
scenario:
  name: sections test
  ship: $root/config/ships/s175.yaml
  dt: 0.01 s
  duration: 600 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
  waves: {height: 3 m, period: 10 s, direction: 30 deg}
seakeeping:
  database: $root/config/hydro/s175_veres.nc
can:
  source_address: 0x40
  accepted_sources: [0x24]     # not the recorded helm's 0x23: its orders must be refused
  watchdog: {timeout: 3 s, policy: midships}
$2
YAML
  "$bin" check-config "$tmp/$1.yaml" >/dev/null 2>&1 || fail "$1.yaml invalid"
}
scenario with_dds "dds: {domain: 5, ship_id: from_file, state_rate: 10 Hz, config: file.xml}"
scenario dds_off "dds: {enabled: false, domain: 5}"
scenario no_section ""
helm=$root/tests/testdata/can/s175_helm_session.log
run() {  # NAME SCENARIO ARGS...: a short deterministic run with the recorded helm replayed
  local name=$1 sc=$2
  shift 2
  "$bin" run "$tmp/$sc.yaml" --deterministic --speed max --duration 12 --can-replay "$helm" --no-status \
    --telemetry "$tmp/$name.json" --trace "$tmp/$name.csv" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err" \
    || fail "$name: exit $?"
}
run file with_dds
run flags with_dds --dds-domain 6 --ship-id from_flag --dds-state-rate 20 --dds-config "$tmp/flag.xml"
run half with_dds --ship-id from_flag
run nodds with_dds --no-dds
run off dds_off --dds-domain 6
run defaults no_section

python3 - "$tmp" "$root" <<'PY' || fail "settings in force"
import csv, json, os, sys
tmp, root = sys.argv[1:]
tel = {n: json.load(open(f"{tmp}/{n}.json")) for n in ("file", "flags", "half", "nodds", "off", "defaults")}
def dds(n, domain, ship, rate, cfg):
    d = tel[n].get("dds")
    assert d and d["enabled"], (n, d)
    got = (d["domain_id"], d["ship_id"], d["state_rate_hz"], os.path.realpath(d["config_file"]))
    want = (domain, ship, rate, os.path.realpath(cfg))
    assert got == want, (n, got, want)
dds("file", 5, "from_file", 10, f"{tmp}/file.xml")                 # the section
dds("flags", 6, "from_flag", 20, f"{tmp}/flag.xml")                # every flag over it
dds("half", 5, "from_flag", 10, f"{tmp}/file.xml")                 # one flag: the rest stays the section's
dds("defaults", 0, "ship1", 50, f"{root}/config/dds/loopback.xml")  # no section: the built-in defaults
assert "dds" not in tel["nodds"], "--no-dds over the section"
assert "dds" not in tel["off"], "enabled: false stays off under --dds-domain"
for n, t in tel.items():
    # can: reached the run: the recorded helm (0x23) is not among accepted_sources [0x24]; the watchdog's 3 s
    # midships policy trips once (no accepted rudder order ever arrives)
    r = t["can_replay"]
    assert r["rx_frames"] == 124 and r["commands_accepted"] == 0, (n, r)
    assert r["rejected"]["source_not_accepted"] == 124, (n, r["rejected"])
    assert t["rudder_watchdog_trips"] == 1 and t["final_state"]["rudder_order_deg"] == 0, n
    # initial.waves + seakeeping reached the run: first-order motions in the trace
    rows = list(csv.DictReader(open(f"{tmp}/{n}.csv")))
    assert len(rows) == 1201 and max(abs(float(r["wave_heave_m"])) for r in rows) > 0.1, n
# the same state history whatever the DDS settings
traces = {open(f"{tmp}/{n}.csv").read() for n in tel}
assert len(traces) == 1, "DDS settings changed the trace"
print("settings in force as expected:", {n: (t.get("dds") or {}).get("ship_id") for n, t in tel.items()})
PY

# on the wire: a reader on the overriding domain gets the overriding ship id
"$bin" run "$tmp/with_dds.yaml" --duration 8 --no-status --dds-domain 6 --ship-id from_flag >"$tmp/live.out" \
  2>"$tmp/live.err" &
live_pid=$!
pids+=("$live_pid")
timeout 20 "$bin" dds-echo ship_state --count 1 --timeout 15 --dds-domain 6 >"$tmp/echo.jsonl" 2>"$tmp/echo.err" \
  || fail "no ShipState on domain 6"
grep -q '"ship_id":"from_flag"' "$tmp/echo.jsonl" || fail "ShipState on domain 6 is not from_flag's: $(cat "$tmp/echo.jsonl")"
kill -TERM "$live_pid"
wait "$live_pid" || fail "live run: exit $? on SIGTERM"
echo "run sections tests passed"
