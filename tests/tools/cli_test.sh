#!/usr/bin/env bash
# End-to-end tests of the shipsim command line: subcommand help, check-config exit codes and error format,
# maneuver output files and the --json key contract.
set -euo pipefail
bin=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# help on every subcommand
for sub in maneuver check-config; do
  grep -q "Usage" <<<"$("$bin" "$sub" --help)" || fail "$sub --help"
done
grep -q "maneuver" <<<"$("$bin" --help)" || fail "top-level --help lists subcommands"

# bad command line: exit 2, a message on stderr
set +e; "$bin" maneuver --no-such-flag >/dev/null 2>"$tmp/err"; rc=$?; set -e
[[ $rc -eq 2 ]] || fail "bad flag exit $rc"

# check-config: valid files -> 0; a broken file -> 2 with FILE:LINE: KEY: message
"$bin" check-config "$root"/config/ships/*.yaml "$root"/config/scenarios/*.yaml 2>/dev/null || fail "shipped configs"
sed 's/^  lpp: 175.0 m$/  lpp: -175.0 m/; s/^  gm: 0.996 m$/  gm: 0.996/' "$root/config/ships/s175.yaml" > "$tmp/bad.yaml"
set +e; "$bin" check-config "$tmp/bad.yaml" 2>"$tmp/err"; rc=$?; set -e
[[ $rc -eq 2 ]] || fail "check-config on a bad file exit $rc"
lpp_line=$(grep -n '^  lpp:' "$tmp/bad.yaml" | cut -d: -f1)
gm_line=$(grep -n '^  gm:' "$tmp/bad.yaml" | cut -d: -f1)
grep -q "^$tmp/bad.yaml:$lpp_line: particulars.lpp: " "$tmp/err" || { cat "$tmp/err"; fail "lpp error format"; }
grep -q "^$tmp/bad.yaml:$gm_line: particulars.gm: " "$tmp/err" || { cat "$tmp/err"; fail "gm error reported too"; }

# maneuver: files written; --json prints one object with the contract keys
out="$tmp/out"
"$bin" maneuver "$root/config/scenarios/s175_turning_35_calm.yaml" --out "$out" --json > "$tmp/turn.json"
for f in s175_turning_35_calm.csv s175_turning_35_calm.json s175_turning_35_calm.svg; do
  [[ -s "$out/$f" ]] || fail "missing $f"
done
# the 11 state columns first (readers of the older CSV keep working), the first-order wave motions appended
grep -q '^t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,p_degps,phi_deg,rudder_deg,n_rps,wave_surge_m,wave_sway_m,wave_heave_m,wave_roll_deg,wave_pitch_deg,wave_yaw_deg$' <<<"$(head -1 "$out/s175_turning_35_calm.csv")" \
  || fail "csv header"
python3 - "$tmp/turn.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["lpp_m", "advance_m", "transfer_m", "tactical_diameter_m", "steady_diameter_m", "steady_speed_mps",
          "drift_angle_deg", "steady_heel_deg"]:
    assert isinstance(j[k], float), k
assert j["lpp_m"] == 175.0
assert 0 < j["transfer_m"] < j["tactical_diameter_m"]
assert j["steady_heel_deg"] < 0, "outward heel in a starboard turn"
PY
"$bin" maneuver "$root/config/scenarios/s175_zigzag_10_10.yaml" --out "$out" --json > "$tmp/zz.json"
python3 - "$tmp/zz.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["lpp_m", "overshoot1_deg", "overshoot2_deg"]:
    assert isinstance(j[k], float), k
assert all("pass" in c for c in j["imo_msc137_criteria"])
PY
# the plots (cairo's SVG surface; text as glyph outlines): well-formed SVG, 900 px wide, the zig-zag's two panels
# taller than the turn's one, glyphs drawn, the turn's ship outlines and track among the paths
python3 - "$out/s175_turning_35_calm.svg" "$out/s175_zigzag_10_10.svg" <<'PY' || fail "svg"
import sys, xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
sizes = []
for path in sys.argv[1:]:
    root = ET.parse(path).getroot()
    assert root.tag == ns + "svg", root.tag
    vb = [float(v) for v in root.get("viewBox").split()]
    assert vb[:3] == [0, 0, 900] and vb[3] > 300, (path, vb)
    assert float(root.get("width").removesuffix("px")) == vb[2] and float(root.get("height").removesuffix("px")) == vb[3]
    assert len(root.findall(".//" + ns + "symbol")) > 20, "glyphs"
    assert len(root.findall(".//" + ns + "use")) > 50, "text"
    sizes.append((vb[3], len(root.findall(".//" + ns + "path"))))
(turn_h, turn_paths), (zz_h, zz_paths) = sizes
assert turn_paths > 30 + 20, turn_paths  # 30 ship outlines, the track, grid, frame
assert zz_h > 0.3 * 810 + 0.55 * 810, zz_h  # two panels
PY
# autopilot: bad flags and a bad gains file exit 2 naming the flag or FILE:LINE: KEY, before any bus is opened;
# valid input gets as far as the interface (this kernel has no SocketCAN: exit 1 naming --can)
ap() { set +e; "$bin" autopilot "$@" >/dev/null 2>"$tmp/err"; rc=$?; set -e; }
ap --can vcan0 --course 400
[[ $rc -eq 2 ]] && grep -q -- "--course: 400 is outside" "$tmp/err" || { cat "$tmp/err"; fail "autopilot --course 400"; }
ap --can vcan0 --course 10 --course-change 30
[[ $rc -eq 2 ]] && grep -q -- "--course-change given 1 time(s) but --at 0" "$tmp/err" || { cat "$tmp/err"; fail "autopilot --at missing"; }
ap --can vcan0 --course 10 --course-change 30 --at 50 --course-change -30 --at 20
[[ $rc -eq 2 ]] && grep -q -- "--at: the times must increase" "$tmp/err" || { cat "$tmp/err"; fail "autopilot --at order"; }
ap --can vcan0 --course 10 --course-change 30 --at 50 --duration 40
[[ $rc -eq 2 ]] && grep -q -- "--at: 50 s is not before the end" "$tmp/err" || { cat "$tmp/err"; fail "autopilot --at after --duration"; }
ap --course 10
[[ $rc -eq 2 ]] && grep -q -- "--can" "$tmp/err" || { cat "$tmp/err"; fail "autopilot without --can"; }
sed 's/^  kd: 100 s /  kd: 100 deg /' "$root/config/autopilot/s175.yaml" >"$tmp/gains.yaml"
kd_line=$(grep -n '^  kd:' "$tmp/gains.yaml" | cut -d: -f1)
ap --can vcan0 --course 10 --gains "$tmp/gains.yaml"
[[ $rc -eq 2 ]] && grep -q "^$tmp/gains.yaml:$kd_line: autopilot.kd: " "$tmp/err" || { cat "$tmp/err"; fail "autopilot gains error"; }
ap --can vcan0 --course 10 --gains "$root/config/autopilot/s175.yaml"
[[ $rc -eq 1 ]] && grep -q -- "--can vcan0: " "$tmp/err" || { cat "$tmp/err"; fail "autopilot on a kernel without CAN"; }

echo "cli tests passed"
