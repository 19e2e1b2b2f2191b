#!/usr/bin/env bash
# The S-175 turn in regular head waves end to end (what `tools/run` shows a newcomer): `shipsim maneuver` on the
# calm-water turn and on config/scenarios/s175_turning_35_head_07.yaml (VERES drift, lambda/L 0.7, H 3.5 m, waves
# from north, the rudder put over at a wave trough) with --compare-plot. Checks the JSON contract (drift_distance_m,
# drift_direction_deg, the sea state and the database), that the turn drifts far more in waves than in calm water
# and roughly down-wave (the source paper, Seo & Kim 2011, Figs. 4-6: the circles drift with the waves, more in
# short waves), that the comparison plot holds two long trajectories, and that `shipsim run` on a wave scenario
# reports first-order motions in its trace.
# Usage: tests/tools/waves_cli_test.sh SHIPSIM REPO_DIR
set -euo pipefail
bin=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

calm="$root/config/scenarios/s175_turning_35_calm.yaml"
head07="$root/config/scenarios/s175_turning_35_head_07.yaml"
"$bin" maneuver "$calm" "$head07" --out "$tmp" --json --compare-plot "$tmp/cmp.svg" > "$tmp/both.json"
python3 - "$tmp/both.json" <<'PY' || fail "maneuver JSON"
import json, math, sys
calm, head = json.load(open(sys.argv[1]))
assert calm["waves"] is None and calm["seakeeping_database"] is None
w = head["waves"]
assert w["spectrum"] == "regular" and w["height_m"] == 3.5 and w["direction_from_deg"] == 0.0, w
assert abs(w["wavelength_ratio"] - 0.7) < 1e-12, w
assert head["seakeeping_database"].endswith("config/hydro/s175_veres.nc"), head["seakeeping_database"]
assert head["execute"] == "wave_trough_midship" and head["execute_time_s"] >= 600.0
# the execute waits at most one encounter period after the approach (T = 8.86 s; the encounter period is shorter)
assert head["execute_time_s"] < 600.0 + 8.86, head["execute_time_s"]
for k in ["drift_distance_m", "drift_direction_deg"]:
    assert isinstance(head[k], float), k
L = head["lpp_m"]
d, chi = head["drift_distance_m"], head["drift_direction_deg"]
print(f"calm: drift {calm['drift_distance_m']:.1f} m; head lambda/L 0.7: drift {d:.1f} m towards {chi:.0f} deg")
# calm water: the steady turn closes on itself (the residual is the turn still settling: metres, not lengths)
assert calm["drift_distance_m"] < 0.1 * L, calm["drift_distance_m"]
assert d > 0.2 * L and d > 5 * calm["drift_distance_m"], d
# down-wave: the waves come from north (0 deg) and travel south (180 deg); the drift has a lateral part too
assert 0 <= chi < 360 and abs(chi - 180) < 75, chi
# in waves the approach runs slower (added resistance at a constant propeller rate)
assert head["speed_at_execute_mps"] < calm["speed_at_execute_mps"] - 0.05, head["speed_at_execute_mps"]
PY
python3 - "$tmp/cmp.svg" <<'PY' || fail "comparison plot"
import sys, xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
root = ET.parse(sys.argv[1]).getroot()
# the series colours of ComparisonPlot: #222 (the first, calm) and #c03 (the second), long polylines
tracks = {}
for p in root.iter(ns + "path"):
    st, d = p.get("style") or "", p.get("d") or ""
    for name, rgb in [("calm", "rgb(13.333333%,13.333333%,13.333333%)"), ("waves", "rgb(80%,0%,20%)")]:
        if rgb in st and d.count("L") > 1000:
            tracks[name] = d.count("L")
assert set(tracks) == {"calm", "waves"}, tracks
PY
# beam waves from starboard: the mean drift yaw moment would turn an unsteered ship 25 deg off during the approach;
# the scenario's approach autopilot holds the heading, so the waves meet the ship abeam (chi = 90 deg) at the execute
beam07="$root/config/scenarios/s175_turning_35_beam_07.yaml"
"$bin" maneuver "$beam07" --out "$tmp" --json > "$tmp/beam.json"
python3 - "$tmp/beam.json" "$tmp/s175_turning_35_beam_07.csv" <<'PY' || fail "beam-sea approach heading"
import csv, json, sys
r = json.load(open(sys.argv[1]))
te = r["execute_time_s"]
rows = list(csv.DictReader(open(sys.argv[2])))
row = min(rows, key=lambda x: abs(float(x["t_s"]) - te))
psi = float(row["psi_deg"])
psi = psi - 360 if psi > 180 else psi
print(f"beam lambda/L 0.7: heading {psi:.2f} deg at the execute ({te:.2f} s)")
assert abs(psi) < 2.0, psi
PY
# --ship: the same scenario on the second S-175 data set (issue #12: the spread between the two files); the
# SR108-derived file self-propels at 0.995 rps at Fn 0.15 (its K_T), the default file at 1.31 rps (B-series)
"$bin" maneuver "$calm" --ship "$root/config/ships/s175_sr108_derived.yaml" --out "$tmp/sr108" --json > "$tmp/alt.json"
python3 - "$tmp/alt.json" "$tmp/both.json" <<'PY' || fail "--ship"
import json, sys
alt, (calm, _) = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert "SR108-derived" in alt["ship"] and "SR108-derived" not in calm["ship"], (alt["ship"], calm["ship"])
assert abs(alt["propeller_rps"] - 0.995) < 0.002 and abs(calm["propeller_rps"] - 1.312) < 0.002
assert alt["tactical_diameter_m"] != calm["tactical_diameter_m"]
PY
if "$bin" maneuver "$calm" --ship "$root/config/scenarios/s175_zigzag_10_10.yaml" --out "$tmp" 2> "$tmp/err"; then
  fail "--ship with a scenario file accepted"
fi
grep -q "(--ship) is invalid" "$tmp/err" || fail "--ship error: $(cat "$tmp/err")"
for f in s175_turning_35_head_07.csv s175_turning_35_head_07.json s175_turning_35_head_07.svg; do
  [[ -s "$tmp/$f" ]] || fail "missing $f"
done

# `shipsim run` attaches the reduced-order seakeeping: heave and pitch in the trace's wave-motion columns
"$bin" run "$root/config/scenarios/s175_straight_head_10.yaml" --no-dds --no-status --deterministic --speed max \
  --duration 60 --trace "$tmp/run.csv" > "$tmp/run.json"
python3 - "$tmp/run.csv" <<'PY' || fail "run trace motions"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
heave = max(abs(float(r["wave_heave_m"])) for r in rows[1000:])
pitch = max(abs(float(r["wave_pitch_deg"])) for r in rows[1000:])
print(f"run, head seas lambda/L 1.0, H 3.5 m: heave amplitude {heave:.2f} m, pitch {pitch:.2f} deg")
# VERES at Fn 0.15 (s175_reference.md 5.4): heave/zeta_a 0.80, pitch/(k zeta_a) 0.82 -> 1.4 m and 2.9 deg; loose
# bounds: the motions are there and of that order
assert 0.5 < heave < 3.0 and 1.0 < pitch < 6.0, (heave, pitch)
PY
echo "waves cli tests passed"
