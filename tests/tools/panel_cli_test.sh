#!/usr/bin/env bash
# `shipsim panel mesh` end to end: --json prints one object and nothing else on stdout while progress goes
# to stderr; the hemisphere's and the cylinder's volumes against the exact ones; the S-175 from its ship file's
# hull_geometry writes its VTK, PNG and JSON files with the volume within 0.5 % of 24 009 m^3; bad input exits 2 with
# a message naming what is wrong.
set -euo pipefail
bin=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

grep -q "mesh" <<<"$("$bin" panel --help)" || fail "panel --help lists mesh"
grep -q -- "--draft-over-radius" <<<"$("$bin" panel mesh --help)" || fail "panel mesh --help"
set +e; "$bin" panel >/dev/null 2>&1; rc=$?; set -e
[[ $rc -eq 2 ]] || fail "panel without a subcommand exit $rc"

# hemisphere: stdout is exactly one JSON object, progress on stderr
"$bin" panel mesh hemisphere --radius 2 --json --out "$tmp/h" > "$tmp/h.json" 2> "$tmp/h.err"
[[ $(wc -l < "$tmp/h.json") -eq 1 ]] || fail "hemisphere --json: more than one line on stdout"
grep -q "shipsim panel mesh: " "$tmp/h.err" || fail "no progress on stderr"
python3 - "$tmp/h.json" <<'PY'
import json, math, os, sys
j = json.load(open(sys.argv[1]))
h = j["hydrostatics"]
exact = 2 / 3 * math.pi * 2.0**3
assert abs(h["volume_m3"] / exact - 1) < 0.02, (h["volume_m3"], exact)
for k in ["volume_m3", "waterplane_area_m2", "lcf_m", "bm_t_m", "bm_l_m", "gm_t_m", "gm_l_m", "c33_n_per_m",
          "c35_n", "c44_n_m_per_rad", "c55_n_m_per_rad"]:
    assert isinstance(h[k], float), k
assert len(h["centre_of_buoyancy_m"]) == 3 and h["centre_of_buoyancy_m"][2] < 0
assert abs(h["centre_of_buoyancy_m"][2] / (-3 / 8 * 2.0) - 1) < 0.03
assert abs(h["c33_n_per_m"] / (1025 * 9.81 * math.pi * 4.0) - 1) < 0.02
assert j["panels"]["body"] > 0 and j["panels"]["free_surface"] > 0
assert j["quality"]["closed_waterline"] and j["quality"]["inward_normals"] == 0
for f in j["files"].values():
    assert os.path.getsize(f) > 0, f
PY

# cylinder: draft / radius 1.5
"$bin" panel mesh cylinder --draft-over-radius 1.5 --json --no-free-surface --out "$tmp/c" > "$tmp/c.json" 2>/dev/null
python3 - "$tmp/c.json" <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1]))
assert j["parameters"]["draft_m"] == 1.5
v = j["hydrostatics"]["volume_m3"]
assert abs(v / (math.pi * 1.5) - 1) < 0.02, v
assert j["panels"]["free_surface"] == 0 and j["files"]["free_surface_vtk"] is None
PY

# S-175 from its ship file: the files, and the volume against the ShipX displacement
"$bin" panel mesh "$root/config/ships/s175.yaml" --json --out "$tmp/s" > "$tmp/s.json" 2> "$tmp/s.err" \
  || { cat "$tmp/s.err"; fail "s175"; }
for f in s175_body.vtp s175_fs.vtp s175_mesh.png s175_hydrostatics.json; do
  [[ -s "$tmp/s/$f" ]] || fail "missing $f"
done
grep -q '^89504e470d0a1a0a$' <<<"$(head -c 8 "$tmp/s/s175_mesh.png" | od -An -tx1 | tr -d ' \n')" || fail "png signature"
grep -q '<VTKFile type="PolyData"' "$tmp/s/s175_body.vtp" || fail "vtp header"
python3 - "$tmp/s.json" "$tmp/s/s175_hydrostatics.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert json.load(open(sys.argv[2])) == j, "the JSON file holds what --json printed"
v = j["hydrostatics"]["volume_m3"]
assert abs(v / 24009.4 - 1) < 0.005, v
assert j["kind"] == "ship" and j["rho_kgpm3"] == 1025.0
assert abs(j["kg_m"] - 9.55) < 1e-9
assert abs(j["hydrostatics"]["gm_t_m"] - 0.996) < 0.3, j["hydrostatics"]["gm_t_m"]
PY

# --n-end: the S-175's bluff ends (the bulb cut at the FP, the transom) three panels across: 2 x 2 more end panels
# per girth row, the same volume
"$bin" panel mesh "$root/config/ships/s175.yaml" --panels 40 --n-end 3 --no-free-surface --json --out "$tmp/s3" \
  > "$tmp/s3.json" 2>/dev/null || fail "s175 --n-end 3"
"$bin" panel mesh "$root/config/ships/s175.yaml" --panels 40 --no-free-surface --json --out "$tmp/s1" \
  > "$tmp/s1.json" 2>/dev/null || fail "s175 --panels 40"
python3 - "$tmp/s1.json" "$tmp/s3.json" <<'PY'
import json, sys
one, three = (json.load(open(f)) for f in sys.argv[1:])
ng = one["parameters"]["n_girth"]
assert one["parameters"]["n_end"] == 1 and three["parameters"]["n_end"] == 3, three["parameters"]
assert three["panels"]["body"] == one["panels"]["body"] + 2 * 2 * ng, (one["panels"], three["panels"], ng)
v1, v3 = one["hydrostatics"]["volume_m3"], three["hydrostatics"]["volume_m3"]
assert abs(v3 / v1 - 1) < 1e-9, (v1, v3)
assert three["quality"]["closed_waterline"] and three["quality"]["inward_normals"] == 0
PY

# legacy VTK on request
"$bin" panel mesh box --vtk-format legacy --out "$tmp/b" > "$tmp/b.txt" 2>/dev/null
grep -q '^# vtk DataFile Version 3.0$' <<<"$(head -1 "$tmp/b/box_body.vtk")" || fail "legacy vtk"
grep -q "volume" "$tmp/b.txt" || fail "text report"

# bad input: exit 2, one message on stderr naming what and where, nothing on stdout
expect_bad() {  # pattern, arguments...
  local pattern=$1 rc
  shift
  set +e; "$bin" panel mesh "$@" --json --out "$tmp/bad" > "$tmp/bad.out" 2> "$tmp/bad.err"; rc=$?; set -e
  [[ $rc -eq 2 ]] || fail "panel mesh $* exit $rc"
  [[ ! -s "$tmp/bad.out" ]] || fail "panel mesh $*: stdout not empty"
  grep -q -- "$pattern" "$tmp/bad.err" || { cat "$tmp/bad.err"; fail "panel mesh $*: message"; }
}
expect_bad "unknown body 'sphere'" sphere
expect_bad "$tmp/none.yaml: no such ship file" "$tmp/none.yaml"
expect_bad "kvlcc2.yaml: the ship file has no \`hull_geometry:\`" "$root/config/ships/kvlcc2.yaml"
expect_bad "--radius" hemisphere --radius -1
expect_bad "--radius" hemisphere --radius nan
expect_bad "--n-polar does not apply to box" box --n-polar 4
expect_bad "--n-end does not apply to hemisphere" hemisphere --n-end 2
expect_bad "--n-end: expected 1 to" "$root/config/ships/s175.yaml" --n-end 0
expect_bad "--wigley-c" wigley --wigley-c 1,2
expect_bad "--beach-width" hemisphere --fs-distance 1 --beach-width 3
expect_bad "give one" hemisphere --shortest-wavelength 3 --fs-panel 1
"$bin" panel mesh hemisphere --shortest-wavelength 3.0 --panels-per-wavelength 15 --json --out "$tmp/w" 2>/dev/null |
  python3 -c "import json,sys; f=json.load(sys.stdin)['free_surface']; assert abs(f['max_panel_m'] - 0.2) < 1e-12, f" ||
  fail "--shortest-wavelength: panel size"

sed 's/^  draft: 9.5 m$/  draft: -9.5 m/' "$root/config/ships/s175.yaml" > "$tmp/bad_ship.yaml"
expect_bad "^$tmp/bad_ship.yaml:[0-9]*: particulars.draft: " "$tmp/bad_ship.yaml"

# panel radiation: the contract's JSON array (keys ka, added_mass_nd, damping_nd), progress on stderr, files with
# --out. A coarse and short run (the accuracy is tested in rt_core_panel_hulme_test): the heave of the hemisphere at
# ka 0.5 and 1 must still land within 15 % of Hulme (1982), which a sign or scale error could not.
"$bin" panel radiation hemisphere --mode heave --ka 0.5,1 --panels 16 --panels-per-wavelength 10 \
  --steps-per-period 20 --json --out "$tmp/r" \
  --reference "$root/tests/testdata/benchmarks/hulme1982_hemisphere_heave.csv" > "$tmp/r.json" 2> "$tmp/r.err"
grep -q "shipsim panel radiation: ka 1 (2/2): time stepping" "$tmp/r.err" || fail "radiation: no progress on stderr"
python3 - "$tmp/r.json" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1]))
assert isinstance(rows, list) and [r["ka"] for r in rows] == [0.5, 1.0], rows
hulme = {0.5: (0.5861, 0.3391), 1.0: (0.4284, 0.2484)}
for r in rows:
    a, b = hulme[r["ka"]]
    assert abs(r["added_mass_nd"] / a - 1) < 0.15, r
    assert abs(r["damping_nd"] / b - 1) < 0.15, r
    assert abs(r["reference_added_mass_nd"] - a) < 1e-9, r
PY
for f in hemisphere_heave_radiation.csv hemisphere_heave_radiation.svg hemisphere_heave_force.csv \
         hemisphere_heave_ka1_fields.vtp hemisphere_heave_ka1_elevation.png; do
  [[ -s "$tmp/r/$f" ]] || fail "radiation --out: $f missing"
done
python3 - "$tmp/r/hemisphere_heave_radiation.svg" <<'PY' || fail "radiation svg"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()  # well-formed; two panels (added mass, damping) of the SVG surface
assert root.tag == "{http://www.w3.org/2000/svg}svg", root.tag
vb = [float(v) for v in root.get("viewBox").split()]
assert vb[:3] == [0, 0, 900] and vb[3] > 2 * 0.55 * 810, vb
PY
for field in elevation_m potential_m2ps velocity_mps pressure_pa; do
  grep -q "Name=\"$field\"" "$tmp/r/hemisphere_heave_ka1_fields.vtp" || fail "radiation fields: no $field"
done
expect_bad_radiation() {
  local pattern=$1; shift
  set +e; "$bin" panel radiation "$@" > "$tmp/bad.out" 2> "$tmp/bad.err"; local rc=$?; set -e
  [[ $rc -eq 2 ]] || fail "panel radiation $* exit $rc"
  grep -q -- "$pattern" "$tmp/bad.err" || { cat "$tmp/bad.err"; fail "panel radiation $*: message"; }
}
expect_bad_radiation "--mode sideways" hemisphere --mode sideways --ka 1
expect_bad_radiation "--ka 0: expected" hemisphere --ka 0,1
expect_bad_radiation "--ka" hemisphere
expect_bad_radiation "unknown body" sphere --ka 1
expect_bad_radiation "--periods must cover" hemisphere --ka 1 --periods 4
expect_bad_radiation "--froude-number 2: expected" hemisphere --ka 1 --froude-number 2
expect_bad_radiation "--zero-speed-free-surface: only with" hemisphere --ka 1 --zero-speed-free-surface

# --froude-number: the cross-coupling columns. Wigley I at Fn 0.2 oscillating at kL = 2 pi (ka 0.31416 on the
# half-beam): with the free surface at zero speed the pitch motion's heave force is Salvesen, Tuck & Faltinsen's
# A35 = -U B33/w^2, B35 = U A33 from the zero-speed heave run (rt_core_panel_forward_speed_test has the full set);
# the Neumann-Kelvin run has the speed's own keys.
# (The mesh and windows are as coarse as the check allows: the STF relations are an identity of the m-terms and hold
# to 0.3 % even here, and under ASan each of these runs costs 10-30 s.)
wig=(wigley --ka 0.31416 --panels 16 --panels-per-wavelength 8 --steps-per-period 20 --periods 7
     --analysis-periods 2 --domain-wavelengths 3 --beach-wavelengths 1.2 --json)
"$bin" panel radiation "${wig[@]}" --mode heave > "$tmp/w0.json" 2> /dev/null
"$bin" panel radiation "${wig[@]}" --mode pitch --froude-number 0.2 --zero-speed-free-surface > "$tmp/wz.json" 2> /dev/null
"$bin" panel radiation "${wig[@]}" --mode pitch --froude-number 0.2 > "$tmp/wnk.json" 2> "$tmp/wnk.err"
python3 - "$tmp/w0.json" "$tmp/wz.json" "$tmp/wnk.json" <<'PY' || fail "radiation --froude-number"
import json, sys
h0, pz, pnk = (json.load(open(f))[0] for f in sys.argv[1:4])
assert "added_mass_column" not in h0, h0  # only at speed
u, w = pz["forward_speed_mps"], pz["omega_radps"]
assert abs(u - 0.2 * (9.81 * 3.0) ** 0.5) < 1e-9 and pz["froude_length_m"] == 3.0, pz
a35, b35 = pz["added_mass_column"]["heave"], pz["damping_column"]["heave"]
assert abs(a35 / (-u * h0["damping"] / w**2) - 1) < 0.03, (a35, h0)
assert abs(b35 / (u * h0["added_mass"]) - 1) < 0.03, (b35, h0)
assert pz["added_mass_column"]["pitch"] == pz["added_mass"] and pz["speed_in_free_surface"] is False
assert pnk["speed_in_free_surface"] is True and pnk["courant_number_max"] > pnk["courant_number_min"] > 0, pnk
assert set(pnk["damping_column_nd"]) == {"surge", "sway", "heave", "roll", "pitch", "yaw"}, pnk
assert 0.4 < pnk["tau"] < 0.6 and pnk["near_critical_tau"] is False, pnk
assert pnk["periodicity_error"] < 0.05, pnk
PY
# Fn 0.1 at the same frequency is tau = U w / g = 0.25: flagged in the row and on stderr, not hung
"$bin" panel radiation "${wig[@]}" --mode pitch --froude-number 0.1 > "$tmp/wc.json" 2> "$tmp/wc.err"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))[0]; assert r["near_critical_tau"] is True and abs(r["tau"] - 0.25) < 0.01, r' \
  "$tmp/wc.json" || fail "radiation: tau 1/4 not flagged"
grep -q "warning: ka 0.31416: tau = U omega / g = 0.251 is within 0.05 of 1/4" "$tmp/wc.err" || fail "radiation: no tau warning"
# panel spectrum: the step matrix's eigenvalues (docs/forward_speed.md). On a small free surface (192 panels) at
# Fn 0.2: the semi-Lagrangian march with its filter at most 1, without the filter and explicit above 1.
spec=(hemisphere --panels 16 --ka 1 --froude-number 0.2 --panels-per-wavelength 6 --domain-wavelengths 1.5
      --beach-wavelengths 0.5 --json)
"$bin" panel spectrum "${spec[@]}" --out "$tmp/sp" > "$tmp/sp.json" 2> "$tmp/sp.err"
"$bin" panel spectrum "${spec[@]}" --scheme explicit > "$tmp/spx.json" 2> /dev/null
"$bin" panel spectrum "${spec[@]}" --filter 0 > "$tmp/sp0.json" 2> /dev/null
python3 - "$tmp/sp.json" "$tmp/spx.json" "$tmp/sp0.json" "$tmp/sp/hemisphere_spectrum.csv" <<'PY' || fail "panel spectrum"
import csv, json, sys
sl, ex, nf = (json.load(open(f)) for f in sys.argv[1:4])
assert sl["scheme"] == "semi-lagrangian" and sl["filter"] == 0.05 and sl["n_fs"] == 192, sl
assert sl["spectral_radius"] <= 1 + 1e-9 and sl["unstable_count"] == 0, sl
assert ex["scheme"] == "explicit" and ex["spectral_radius"] > 1.05 and ex["unstable_count"] > 50, ex
assert nf["filter"] == 0 and nf["spectral_radius"] > 1.001, nf
rows = [r for r in csv.reader(l for l in open(sys.argv[4]) if not l.startswith("#"))][1:]
assert len(rows) == 2 * sl["n_fs"], len(rows)
assert abs(max(float(r[2]) for r in rows) - sl["spectral_radius"]) < 1e-12
PY
[[ -s "$tmp/sp/hemisphere_spectrum.svg" ]] || fail "panel spectrum: no svg"
expect_bad_spectrum() {
  local pattern=$1; shift
  set +e; "$bin" panel spectrum "$@" > "$tmp/bad.out" 2> "$tmp/bad.err"; local rc=$?; set -e
  [[ $rc -eq 2 ]] || fail "panel spectrum $* exit $rc"
  grep -q -- "$pattern" "$tmp/bad.err" || { cat "$tmp/bad.err"; fail "panel spectrum $*: message"; }
}
expect_bad_spectrum "--scheme upwind: expected" hemisphere --scheme upwind
expect_bad_spectrum "--filter 2: expected" hemisphere --filter 2
expect_bad_spectrum "too many for a dense eigen-decomposition" hemisphere --panels 16 --max-fs 10
echo "panel cli tests passed"
