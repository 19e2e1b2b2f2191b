#!/usr/bin/env bash
# The source paper's findings (Seo & Kim 2011, section 3.2; docs/validation.md section 5) from the live panel
# coupling itself, turning, at the CI-size mesh of tests/testdata/scenarios/s175_panel_small.yaml (136 hull panels,
# not converged: the findings, not the numbers; each 1,500 s turn takes a few seconds). Its table fallback is the
# panel database here, as in the six full-size scenarios. Checked:
#  - the drift per turn is larger at lambda/L 0.7 than at 1.0 in head seas;
#  - every turn drifts along and across the waves (5-85 deg off their direction of travel);
#  - a port turn in head seas drifts as far as the starboard turn, its lateral part mirrored (the paper's Fig. 6);
#  - head and beam seas give the same drift per turn, rotated by 90 deg (the turn periodic in the waves' frame);
#  - the live solver answered most of each run (the tau band and the ramps aside), live again at the end, with at
#    most a couple of caught divergences.
# Usage: panel_live_findings_test.sh SHIPSIM REPO_DIR
set -euo pipefail
bin=$1
root=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export OPENBLAS_NUM_THREADS=1
export SHIPSIM_CACHE_DIR="$tmp/cache"
src="$root/tests/testdata/scenarios/s175_panel_small.yaml"
make() {  # NAME LAMBDA_OVER_L FROM_DEG DIRECTION
  sed -e "s|\.\./\.\./\.\./config/|$root/config/|" -e "s|  duration: 60 s|  duration: 1500 s|" \
      -e "s|name: s175_panel_small |name: $1 |" -e "s|hydro/s175_veres.nc|hydro/s175_panel.nc|" \
      -e "s|wavelength_ratio: 0.7, direction: 0 deg|wavelength_ratio: $2, direction: $3 deg|" \
      -e "s|  direction: starboard|  direction: $4|" "$src" >"$tmp/$1.yaml"
  grep -q "wavelength_ratio: $2, direction: $3 deg" "$tmp/$1.yaml" || fail "$1: the sea was not set"
  grep -q "hydro/s175_panel.nc" "$tmp/$1.yaml" || fail "$1: the database was not set"
}
make head_07 0.7 0 starboard
make head_10 1.0 0 starboard
make port_head_07 0.7 0 port
make beam_07 0.7 90 starboard
"$bin" maneuver "$tmp"/head_07.yaml "$tmp"/head_10.yaml "$tmp"/port_head_07.yaml "$tmp"/beam_07.yaml \
  --out "$tmp/out" --json >"$tmp/reports.json" 2>"$tmp/err" || { tail -20 "$tmp/err" >&2; fail "maneuver"; }
python3 - "$tmp/reports.json" <<'PY' || fail "findings"
import json, sys
r = dict(zip(["head_07", "head_10", "port_head_07", "beam_07"], json.load(open(sys.argv[1]))))
travel = {"head_07": 180, "head_10": 180, "port_head_07": 180, "beam_07": 270}
def off(c):
    return (r[c]["drift_direction_deg"] - travel[c] + 180) % 360 - 180
for c, x in r.items():
    p = x["panel"]
    print(f"  {c}: drift {x['drift_distance_m']:.0f} m to {x['drift_direction_deg']:.0f} deg ({off(c):+.0f} off the "
          f"travel), tactical diameter {x['tactical_diameter_m']:.0f} m; tau band {p['critical_tau_snapshots']} of "
          f"{p['worker_results']} answers, {p['restarts']} restarts, {p['divergences']} divergences, weight at the end "
          f"{p['worker_weight_at_end']}")
    assert x["seakeeping_mode"] == "live_panel", c
    # the coarse mesh's solution diverged once in the lambda/L 0.7 turns (caught: answered kLiveDiverged, restarted)
    assert p["divergences"] <= 2, (c, p["divergences"])
    assert p["critical_tau_snapshots"] < 0.5 * p["worker_results"], c
    assert p["worker_weight_at_end"] == 1.0, c  # live at the end: the steady turn is out of the band
    assert 5 < abs(off(c)) < 85, (c, off(c))
assert r["head_07"]["drift_distance_m"] > r["head_10"]["drift_distance_m"], "shorter waves: more drift"
s, q = r["head_07"], r["port_head_07"]
assert abs(q["drift_distance_m"] / s["drift_distance_m"] - 1) < 0.02, "port and starboard drift"
assert off("port_head_07") * off("head_07") < 0 and abs(off("port_head_07") + off("head_07")) < 2, "mirrored"
b = r["beam_07"]
assert abs(b["drift_distance_m"] / s["drift_distance_m"] - 1) < 0.1, "head and beam: the same drift per turn"
assert abs(off("beam_07") - off("head_07")) < 10, "head and beam: rotated by 90 deg"
PY
echo "panel_live_findings: ok"
