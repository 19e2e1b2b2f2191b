#!/usr/bin/env bash
# `shipsim panel drift` end to end, fast cases only (a coarse hemisphere at one ka; the S-175 comparison is
# tools/scripts/s175_panel_drift.py): --json prints one JSON array and nothing else on stdout while progress goes to
# stderr; the keys of the contract are there and finite; the hemisphere's mean drift in head seas (waves along -x)
# points along the waves (fx_nd < 0: reflection pushes the body down-wave; Maruo 1960: the mean drift force is
# never against the waves at zero speed), its sway force and yaw moment vanish by symmetry, and the far field agrees
# in sign (both the momentum flux and Maruo's form, with the contours apart); --free adds the motions, the heave RAO within 10 % of the one-degree-of-freedom response with Hulme's
# (1982) added mass and damping and the fixed run's exciting force (the hemisphere at ka 1 is near its heave
# resonance, so this checks the damping); near_far compares near and far field and warns exactly when they differ by
# more than 3 %; bad input exits 2 with a message naming the flag.
set -euo pipefail
bin=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$bin" panel --help > "$tmp/help"
grep -q "drift" "$tmp/help" || fail "panel --help lists drift"
"$bin" panel drift --help > "$tmp/help"  # (not piped into grep -q: pipefail would see the SIGPIPE)
grep -q -- "--lambda-over-l" "$tmp/help" || fail "panel drift --help"
grep -q -- "viscous_damping_ratio" "$tmp/help" || fail "panel drift --help: the roll damping"

# bad input: exit 2 with the flag named
expect2() {  # expect2 PATTERN ARGS...
  local pat=$1; shift
  set +e; "$bin" panel drift "$@" > "$tmp/o" 2> "$tmp/e"; local rc=$?; set -e
  [[ $rc -eq 2 ]] || { cat "$tmp/e"; fail "panel drift $*: exit $rc, expected 2"; }
  grep -q -- "$pat" "$tmp/e" || { cat "$tmp/e"; fail "panel drift $*: no '$pat' in the message"; }
  [[ ! -s "$tmp/o" ]] || fail "panel drift $*: something on stdout"
}
expect2 "--ka" hemisphere
expect2 "--ka" hemisphere --ka 0
expect2 "--ka" hemisphere --ka 1,-2
expect2 "ka" hemisphere --ka abc
expect2 "--lambda-over-l" hemisphere --lambda-over-l 1
expect2 "--ka" "$root/config/ships/s175.yaml" --ka 1
expect2 "--lambda-over-l" "$root/config/ships/s175.yaml" --lambda-over-l 0
expect2 "--lambda-over-l" "$root/config/ships/s175.yaml"
expect2 "unknown body" sphere --ka 1
expect2 "no such ship file" nowhere/ship.yaml --lambda-over-l 1
expect2 "--heading" hemisphere --ka 1 --heading 720
expect2 "--dof" hemisphere --ka 1 --free --dof heave,spin
expect2 "--dof" hemisphere --ka 1 --dof heave
expect2 "--free and --fixed" hemisphere --ka 1 --free --fixed
expect2 "--gyration" hemisphere --ka 1 --free --dof heave,roll
expect2 "--roll-damping-ratio" hemisphere --ka 1 --free --roll-damping-ratio -0.1
expect2 "--roll-damping-ratio applies to a free body" hemisphere --ka 1 --roll-damping-ratio 0.05
expect2 "--gyration applies to a free body" hemisphere --ka 1 --gyration 0.5,0.5,0.5
expect2 "--periods" hemisphere --ka 1 --periods 4 --ramp-periods 3 --analysis-periods 3
expect2 "--steps-per-period" hemisphere --ka 1 --steps-per-period 2
expect2 "--radiation spin" hemisphere --ka 1 --radiation spin
expect2 "--radiation prescribes" hemisphere --ka 1 --radiation heave --free
expect2 "--radiation prescribes" "$root/config/ships/s175.yaml" --lambda-over-l 1 --radiation pitch --fixed
expect2 "--radiation prescribes" "$root/config/ships/s175.yaml" --lambda-over-l 1 --radiation pitch --dof heave
expect2 "--steps-per-period" "$root/config/ships/s175.yaml" --lambda-over-l 1 --radiation pitch --steps-per-period 2

# a coarse fixed hemisphere in head seas at ka 1: fast settings (a few seconds)
fast=(--n-azimuth 16 --n-polar 6 --panels-per-wavelength 10 --steps-per-period 24 --periods 10 --ramp-periods 2
      --analysis-periods 3 --domain-wavelengths 4)
"$bin" panel drift hemisphere --ka 1 "${fast[@]}" --json --out "$tmp/out" > "$tmp/fixed.json" 2> "$tmp/fixed.err" \
  || { cat "$tmp/fixed.err"; fail "fixed hemisphere"; }
grep -q "shipsim panel drift: " "$tmp/fixed.err" || fail "no progress on stderr"
for f in hemisphere_h180_drift.csv hemisphere_h180_drift_history.csv hemisphere_h180_drift_history.svg; do
  [[ -s "$tmp/out/$f" ]] || fail "--out: missing $f"
done
"$bin" panel drift hemisphere --ka 1 "${fast[@]}" --free --json > "$tmp/free.json" 2> "$tmp/free.err" \
  || { cat "$tmp/free.err"; fail "free hemisphere"; }
python3 - "$tmp/fixed.json" "$tmp/free.json" <<'PY'
import json, math, sys
fixed = json.load(open(sys.argv[1]))
free = json.load(open(sys.argv[2]))
terms = ["waterline", "hydrostatic_n2", "velocity_squared", "hydrostatic_n1", "pressure_n1", "delta_grad",
         "displacement_2", "total"]
def finite(*v):
    return all(isinstance(x, (int, float)) and math.isfinite(x) for x in v)
for rows, name in ((fixed, "fixed"), (free, "free")):
    assert isinstance(rows, list) and len(rows) == 1, name
    r = rows[0]
    assert r["ka"] == 1, r["ka"]
    assert finite(r["fx_nd"], r["fy_nd"], r["mz_nd"]), (name, r)
    assert set(terms) <= set(r["terms"]), (name, sorted(r["terms"]))
    for t in terms:
        assert finite(*(r["terms"][t][k] for k in ("fx_nd", "fy_nd", "mz_nd"))), (name, t)
    assert abs(r["terms"]["total"]["fx_nd"] - r["fx_nd"]) < 1e-12, name
    assert finite(*(r["far_field"][k] for k in ("fx_nd", "fy_nd", "mz_nd"))), (name, r["far_field"])
    # Maruo's form on the same contour: force only, the scattered power positive, nothing dissipated (no damping)
    fm = r["far_field_maruo"]
    assert finite(fm["fx_nd"], fm["fy_nd"], fm["scattered_power_w_per_m2"]) and "mz_nd" not in fm, (name, fm)
    assert fm["ring"] == r["far_field"]["ring"] and fm["scattered_power_w_per_m2"] > 0, (name, fm)
    assert fm["dissipated_power_w_per_m2"] == 0, (name, fm)
    assert fm["fx_nd"] < 0, (name, fm)
    assert len(r["far_field_contours"]) >= 1, name
    for c in r["far_field_contours"]:
        assert finite(c["wavelengths_out"], c["distance_m"], c["ring_points_per_wavelength"],
                      c["momentum_flux"]["fx_nd"], c["maruo"]["fx_nd"]), (name, c)
    for k in ("n_body", "n_fs", "dt_s", "periods", "ramp_s", "analysis_start_s", "analysis_end_s", "wall_s"):
        assert finite(r["run"][k]), (name, k)
    # head seas on a body symmetric about y = 0: no sway force, no yaw moment
    scale = max(abs(r["fx_nd"]), 1e-3)
    assert abs(r["fy_nd"]) < 0.02 * scale, (name, r["fy_nd"], r["fx_nd"])
    assert abs(r["mz_nd"]) < 0.02 * scale, (name, r["mz_nd"])
    # waves travel along -x (heading 180): the mean drift pushes the body along them, near and far field alike
    assert r["fx_nd"] < 0 and r["far_field"]["fx_nd"] < 0, (name, r["fx_nd"], r["far_field"]["fx_nd"])
    print(f"{name}: fx_nd {r['fx_nd']:.4f}, far field {r['far_field']['fx_nd']:.4f}, fy_nd {r['fy_nd']:.2e}, "
          f"{r['run']['n_body']} + {r['run']['n_fs']} panels, {r['run']['wall_s']:.1f} s")
assert "motions" not in fixed[0] and "excitation" in fixed[0]
m = free[0]["motions"]
for k in ("surge", "sway", "heave", "roll", "pitch", "yaw"):
    assert finite(m[k]["amplitude"], m[k]["phase_deg"]), k
assert m["heave"]["free"] and not m["roll"]["free"]
# the heave RAO against the body's own equation of motion with Hulme's (1982, Table 1) A33' 0.4284 and B33' 0.2484
# at ka 1 and the fixed body's exciting force: |X3| / |C33 - w^2 (M + A33) - i w B33| (a = 1 m, M = rho V of the mesh,
# A and B on Hulme's smooth volume; surge does not couple with heave on a body symmetric fore and aft)
rho, g, a = 1025.0, 9.81, 1.0
w = free[0]["omega_radps"]
v_exact = 2 / 3 * math.pi * a**3
mass = free[0]["body"]["mass_kg"]
c33 = free[0]["body"]["restoring_about_g"]["c33_n_per_m"]
den = complex(c33 - w**2 * (mass + 0.4284 * rho * v_exact), -w * 0.2484 * rho * v_exact * w)
x3 = fixed[0]["excitation"]["heave"]["amplitude_per_m"]
expected = x3 / abs(den)
print(f"free heave RAO {m['heave']['amplitude']:.4f}, from Hulme's A, B and X3 {expected:.4f}")
assert abs(m["heave"]["amplitude"] / expected - 1) < 0.10, (m["heave"]["amplitude"], expected)
assert m["sway"]["amplitude"] < 0.02 * m["surge"]["amplitude"] + 1e-6, (m["sway"], m["surge"])
PY
# --deterministic (the CPU-independent kernels of det_linalg.h) solves the same problem: the same drift to rounding
"$bin" panel drift hemisphere --ka 1 "${fast[@]}" --deterministic --json > "$tmp/det.json" 2> "$tmp/det.err" \
  || { cat "$tmp/det.err"; fail "fixed hemisphere --deterministic"; }
python3 - "$tmp/fixed.json" "$tmp/det.json" <<'PY'
import json, sys
a, b = (json.load(open(f))[0] for f in sys.argv[1:3])
assert b["run"]["deterministic"] is True and a["run"]["deterministic"] is False
assert abs(b["fx_nd"] - a["fx_nd"]) <= 1e-8 * abs(a["fx_nd"]), (a["fx_nd"], b["fx_nd"])
print(f"--deterministic: fx_nd {b['fx_nd']!r} against {a['fx_nd']!r}")
PY
# --delta-grad-by-parts: the same delta . grad integral without the fitted gradient (docs/seakeeping.md, "The delta .
# grad term by parts"), on the free hemisphere (held fixed there is no delta): the other terms to the bit,
# delta_grad and the total close (a coarse mesh: within 10 %)
"$bin" panel drift hemisphere --ka 1 "${fast[@]}" --free --delta-grad-by-parts --json > "$tmp/parts.json" \
  2> "$tmp/parts.err" || { cat "$tmp/parts.err"; fail "free hemisphere --delta-grad-by-parts"; }
python3 - "$tmp/free.json" "$tmp/parts.json" <<'PY'
import json, sys
a, b = (json.load(open(f))[0] for f in sys.argv[1:3])
assert b["run"]["delta_grad_by_parts"] is True and a["run"]["delta_grad_by_parts"] is False
for t in a["terms"]:
    if t not in ("delta_grad", "total"):
        assert a["terms"][t] == b["terms"][t], (t, a["terms"][t], b["terms"][t])
da, db = a["terms"]["delta_grad"]["fx_nd"], b["terms"]["delta_grad"]["fx_nd"]
assert da != db and abs(db - da) < 0.1 * max(abs(da), abs(a["fx_nd"])), (da, db)
assert abs(b["fx_nd"] - a["fx_nd"]) < 0.1 * abs(a["fx_nd"]), (a["fx_nd"], b["fx_nd"])
print(f"--delta-grad-by-parts: delta_grad {db:.4f} against {da:.4f}, fx_nd {b['fx_nd']:.4f} against {a['fx_nd']:.4f}")
PY
# --radiation: the S-175 pitching in calm water on a coarse mesh (a second): no incident wave, so no Maruo form; the
# near field and the radiated waves' momentum flux agree in sign and roughly in size (on this 20 x 4 mesh within
# 40 %; the converged comparison is docs/seakeeping.md's), the flux is the same on both contours, no sway force or
# yaw moment on a hull symmetric about y = 0, and the result scales as (xi/k)^2 (per kA as the motions)
rad=(--lambda-over-l 1 --n-length 20 --n-girth 4 --panels-per-wavelength 8 --steps-per-period 24 --periods 10
     --ramp-periods 2 --analysis-periods 3)
"$bin" panel drift "$root/config/ships/s175.yaml" --radiation pitch "${rad[@]}" --json --out "$tmp/rad" \
  > "$tmp/rad.json" 2> "$tmp/rad.err" || { cat "$tmp/rad.err"; fail "S-175 --radiation pitch"; }
for f in drift.csv drift_history.csv drift_history.svg; do
  f=s175_radiation_pitch_$f
  [[ -s "$tmp/rad/$f" ]] || fail "--radiation --out: missing $f"
done
grep -q -- "--radiation pitch" "$tmp/rad/s175_radiation_pitch_drift.csv" || fail "--radiation: the CSV's header"
# the text table without a Maruo form (its columns nan), on the fast hemisphere
"$bin" panel drift hemisphere --ka 1 "${fast[@]}" --radiation heave > "$tmp/rad.txt" 2> /dev/null \
  || fail "hemisphere --radiation heave, text"
grep -q "radiation alone in heave" "$tmp/rad.txt" || fail "--radiation: the text table's title"
tail -1 "$tmp/rad.txt" | grep -q "nan *nan$" || { cat "$tmp/rad.txt"; fail "--radiation: Maruo columns not nan"; }
python3 - "$tmp/rad.json" <<'PY'
import json, math, sys
rows = json.load(open(sys.argv[1]))
assert isinstance(rows, list) and len(rows) == 1
r = rows[0]
assert r["radiation"]["mode"] == "pitch" and "(xi/k)^2" in r["radiation"]["normalised_per"], r["radiation"]
assert "far_field_maruo" not in r and "motions" not in r and "excitation" not in r and "heading_deg" not in r
assert r["body"]["radiation"] == "pitch" and r["body"]["free"] is False
f = r["radiation"]["force_per_unit_amplitude"]
assert f["pitch"]["amplitude"] > 0 and f["heave"]["amplitude"] > 0
assert f["roll"]["amplitude"] < 1e-6 * f["pitch"]["amplitude"], f
near, far = r["sigma_x"], r["far_field"]["sigma_x"]
assert math.isfinite(near) and math.isfinite(far) and near * far > 0, (near, far)
assert abs(near / far - 1) < 0.4, (near, far)
flux = [c["momentum_flux"]["sigma_x"] for c in r["far_field_contours"]]
assert len(flux) >= 2 and all(abs(x / flux[0] - 1) < 0.1 for x in flux), flux
assert all("maruo" not in c for c in r["far_field_contours"])
assert abs(r["sigma_y"]) < 1e-6 * abs(near) and abs(r["sigma_n"]) < 1e-6 * abs(near), r
# per (xi/k)^2: the dimensional force per rad^2 is sigma_x rho g B^2/L / k^2
k, B, L = r["k_1pm"], r["beam_m"], r["lpp_m"]
fx_per_rad2 = r["drift_force"]["fx_n_per_m2"]
assert abs(-fx_per_rad2 * k**2 / (1025 * 9.81 * B**2 / L) / near - 1) < 1e-9, (fx_per_rad2, near)
print(f"S-175 radiating in pitch (20 x 4): sigma_x {near:.4f}, momentum flux {far:.4f}, contours {flux}")
PY

# near_far: the near field against the far field on the contour nearest the body (Maruo's form for a wave, the
# momentum flux for --radiation), near / far - 1 in the force the far field carries most of, and a warning on stderr
# exactly when it is not within 3 %. The hemisphere at the command's defaults and 80 steps per period agrees
# (measured 2026-12-25: +1.5 % half a wavelength out, where the ring has 8 points per wavelength; +3.0 % at the
# default 40 steps); the fast settings above do not (+5.5 %).
"$bin" panel drift hemisphere --ka 1 --steps-per-period 80 --json > "$tmp/def.json" 2> "$tmp/def.err" \
  || { cat "$tmp/def.err"; fail "hemisphere at the defaults, 80 steps per period"; }
python3 - "$tmp" <<'PY'
import json, math, sys
d = sys.argv[1]
for name, ref in (("def", "maruo"), ("fixed", "maruo"), ("free", "maruo"), ("rad", "momentum_flux")):
    r = json.load(open(f"{d}/{name}.json"))[0]
    err = open(f"{d}/{name}.err").read()
    nf = r["near_far"]
    assert nf["far_field"] == ref, (name, nf)
    k = nf["component"]
    c = r["far_field_contours"][0]
    assert nf["wavelengths_out"] == c["wavelengths_out"] == 0.5, (name, nf, c["wavelengths_out"])
    assert nf["ring_points_per_wavelength"] == c["ring_points_per_wavelength"], (name, nf)
    assert nf["distance_m"] == c["distance_m"] > 0, (name, nf)
    assert nf["near"] == r[k] and nf["far"] == c[ref][k], (name, nf)
    forces = [x for x in r if x in ("fx_nd", "fy_nd", "sigma_x", "sigma_y")]
    assert all(abs(c[ref][x]) <= abs(nf["far"]) for x in forces), (name, nf, c[ref])  # the largest far-field force
    assert abs(nf["relative_difference"] - (r[k] / c[ref][k] - 1)) < 1e-12, (name, nf)
    assert nf["within_3_percent"] == (abs(nf["relative_difference"]) <= 0.03), (name, nf)
    warned = "warning: the near field's" in err
    assert warned == (not nf["within_3_percent"]), (name, nf, warned)
    print(f"{name}: near_far {k} {nf['near']:.4f} against {nf['far']:.4f} ({ref}), "
          f"{100 * nf['relative_difference']:+.1f} %, warned {warned}")
r = json.load(open(f"{d}/def.json"))[0]
assert r["near_far"]["within_3_percent"], r["near_far"]  # the defaults at 80 steps agree
r = json.load(open(f"{d}/fixed.json"))[0]
assert not r["near_far"]["within_3_percent"], r["near_far"]  # the coarse settings do not, and say so
PY

# --froude-number: the S-175 at Fn 0.15 in head seas of lambda/L 0.7 (the validation case's speed and wave) on a
# coarse mesh (seconds): the contract's keys, the speed's facts beside them (U = Fn sqrt(g Lpp), omega_e = omega + k U
# in head seas, the shortest wave 11.8 m), added resistance (sigma_x > 0), no sway force or yaw moment by symmetry,
# and no far field (the zero-speed forms): null
expect2 "--froude-number 2: expected" "$root/config/ships/s175.yaml" --lambda-over-l 1 --froude-number 2
expect2 "--zero-speed-free-surface: only with" "$root/config/ships/s175.yaml" --lambda-over-l 1 --zero-speed-free-surface
expect2 "--downstream-wavelengths, --downstream-column-density: only with" "$root/config/ships/s175.yaml" \
  --lambda-over-l 1 --downstream-wavelengths 1
expect2 "--downstream-column-density 0" "$root/config/ships/s175.yaml" --lambda-over-l 1 --froude-number 0.15 \
  --downstream-column-density 0
expect2 "--downstream-wavelengths -1" "$root/config/ships/s175.yaml" --lambda-over-l 1 --froude-number 0.15 \
  --downstream-wavelengths -1
expect2 "--panels-per-short-wavelength -1" "$root/config/ships/s175.yaml" --lambda-over-l 1 --froude-number 0.1 \
  --panels-per-short-wavelength -1
spd=(--n-length 20 --n-girth 4 --panels-per-short-wavelength 1 --domain-wavelengths 1.5 --beach-wavelengths 0.75
     --steps-per-period 24 --periods 10 --ramp-periods 3 --analysis-periods 3)
"$bin" panel drift "$root/config/ships/s175.yaml" --froude-number 0.15 --heading 180 --lambda-over-l 0.7 "${spd[@]}" \
  --json --out "$tmp/spd" > "$tmp/spd.json" 2> "$tmp/spd.err" || { cat "$tmp/spd.err"; fail "S-175 --froude-number 0.15"; }
# the wave pattern: VTK with the three elevations, two PNG top views
for f in waves.vtp waves.png waves_total.png; do
  [[ -s "$tmp/spd/s175_h180_fn0.15_lol0.7_$f" ]] || fail "--froude-number --out: missing s175_h180_fn0.15_lol0.7_$f"
done
for k in elevation_m incident_elevation_m total_elevation_m; do
  grep -q "Name=\"$k\"" "$tmp/spd/s175_h180_fn0.15_lol0.7_waves.vtp" || fail "wave pattern VTK: no $k"
done
grep -q "encounter 1.02" "$tmp/spd.err" || { cat "$tmp/spd.err"; fail "--froude-number: the encounter frequency on stderr"; }
python3 - "$tmp/spd.json" <<'PY'
import json, math, sys
rows = json.load(open(sys.argv[1]))
assert isinstance(rows, list) and len(rows) == 1
r = rows[0]
for k in ("lambda_over_l", "sigma_x", "sigma_y", "sigma_n", "motions", "froude_number", "forward_speed_mps",
          "encounter_omega_radps", "encounter_period_s", "tau", "near_critical_tau", "short_wavelength_m",
          "speed_in_free_surface", "courant_number_max", "courant_number_min", "panel_froude_number_max",
          "panel_froude_number_min", "periodicity_error"):
    assert k in r, k
g, L = 9.81, 175.0
u = 0.15 * math.sqrt(g * L)
assert abs(r["forward_speed_mps"] - u) < 1e-9 and r["froude_number"] == 0.15, r["forward_speed_mps"]
w, k = r["omega_radps"], r["k_1pm"]
assert abs(r["encounter_omega_radps"] - (w + k * u)) < 1e-9, r["encounter_omega_radps"]
assert abs(r["encounter_period_s"] - 2 * math.pi / r["encounter_omega_radps"]) < 1e-9
assert abs(r["period_s"] - 2 * math.pi / w) < 1e-9
assert abs(r["short_wavelength_m"] - 11.8) < 0.1, r["short_wavelength_m"]
assert abs(r["tau"] - u * r["encounter_omega_radps"] / g) < 1e-9 and not r["near_critical_tau"]
assert r["speed_in_free_surface"] is True
assert r["courant_number_max"] > r["courant_number_min"] > 0
assert r["periodicity_error"] < 0.05, r["periodicity_error"]
assert r["sigma_x"] > 0, r["sigma_x"]
assert abs(r["sigma_y"]) < 1e-6 * r["sigma_x"] and abs(r["sigma_n"]) < 1e-6 * r["sigma_x"], r
assert r["far_field"]["sigma_x"] is None and r["far_field"]["ring"] == -1
m = r["motions"]
assert m["heave"]["amplitude"] > 0 and m["pitch"]["amplitude"] > 0 and m["roll"]["amplitude"] < 1e-6
print(f"S-175 Fn 0.15 head seas lambda/L 0.7 (20 x 4, coarse): sigma_x {r['sigma_x']:.3f}, heave "
      f"{m['heave']['amplitude']:.3f}, pitch {m['pitch']['amplitude']:.3f}, N_fs {r['run']['n_fs']}")
PY
# following waves the ship outruns: refused, with the reason (a run that cannot be done: exit 1)
set +e
"$bin" panel drift "$root/config/ships/s175.yaml" --froude-number 0.3 --heading 0 --lambda-over-l 0.3 "${spd[@]}" \
  > "$tmp/o" 2> "$tmp/e"
rc=$?
set -e
[[ $rc -eq 1 ]] && grep -q "outruns these following waves" "$tmp/e" || { cat "$tmp/e"; fail "following seas: exit $rc"; }

echo "panel drift CLI: ok"
