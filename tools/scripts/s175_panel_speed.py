#!/usr/bin/env python3
"""S-175 in regular waves at forward speed: the Neumann-Kelvin time-domain Rankine solver against VERES strip theory.

Runs `shipsim panel drift config/ships/s175.yaml --froude-number F --heading H --lambda-over-l LIST --json` (the
settings below, plus anything after --) for the headings given, caches each run's JSON in
docs/img/panel/s175_speed_fn<F>_<H>.json (reused when its command matches; --rerun runs again) and draws
docs/img/panel/s175_speed_fn<F>_<H>.svg: heave and pitch (head seas) or heave and roll (beam seas) RAOs and the
drift coefficients (sigma_x; in beam seas sigma_y and sigma_n as well) against VERES (../shared/data/s175_veres:
.re1, .re2), interpolated linearly in the speed between VERES's 0, 5, 10, 15 and 20 kn runs (Fn 0.15 is 12.08 kn:
between 10 and 15, as ../shared/reference/s175_reference.md 5.4), and the terms of eq. (9) apart.

--convergence: the head-sea case lambda/L = 0.7 at the Froude number given, over the free-surface panel size (panels
per shortest wavelength), the domain (wavelengths) and the time step (steps per encounter period), one at a time
from the base settings; writes docs/img/panel/s175_speed_convergence_fn<F>.csv and prints it as a Markdown table.

Conventions as tools/scripts/s175_panel_drift.py (whose VERES readers and SVG writer this uses): heading H = the
direction the waves travel to, ccw from +x (x fwd, y port): 180 head seas, 90 waves from starboard; VERES heading
h = 180 - H, sigma_N negated; motions: translations per A, rotations per kA; RAO amplitudes only.

Usage: tools/scripts/s175_panel_speed.py [--shipsim build/bin/shipsim] [--froude-number 0.15] [--headings 180,90]
       [--lambda-over-l 0.5,...] [--convergence] [--rerun] [--plot-only] [-- extra shipsim options]
Standard-library Python only. About ten seconds to a minute per wavelength on two cores (progress on stderr).
"""
import argparse
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import s175_panel_drift as zs  # noqa: E402  (the zero-speed script: VERES readers, SVG)

ROOT, SHARED, OUT, SHIP = zs.ROOT, zs.SHARED, zs.OUT, zs.SHIP
LAMBDAS = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6]
VERES_SPEEDS_KN = [0.0, 5.0, 10.0, 15.0, 20.0]  # input.veres VELO(1..5)
KNOT = 1852.0 / 3600.0
# the base settings of the runs (docs/forward_speed.md, "The S-175 at speed"): the free surface out to 2 wavelengths
# (beach 1), its panels no larger than half the shortest wave at speed
BASE = {"--panels-per-short-wavelength": "2", "--domain-wavelengths": "2", "--beach-wavelengths": "1",
        "--steps-per-period": "40"}


def veres_at_speed(heading, speed_mps):
    """VERES for our heading at speed_mps (linear in U between the bracketing VERES speeds; headings of 10 deg
    only): lambda/L, heave, roll, pitch, sigma_x, sigma_y, sigma_n in the JSON's conventions."""
    h = round(180.0 - heading)
    if h % 10 or not 0 <= h <= 180:
        raise SystemExit(f"s175_panel_speed: heading {heading}: VERES has 10-degree headings 0..180 only")
    mot = zs.veres_motions(os.path.join(SHARED, "s175_veres", "input.re1"))
    drf = zs.veres_drift(os.path.join(SHARED, "s175_veres", "input.re2"))
    kn = speed_mps / KNOT
    hi = next((i for i, v in enumerate(VERES_SPEEDS_KN) if v >= kn - 1e-9), None)
    if hi is None:
        raise SystemExit(f"s175_panel_speed: {kn:.1f} kn is beyond VERES's 20 kn")
    lo = max(hi - 1, 0)
    w = 0.0 if hi == lo else (kn - VERES_SPEEDS_KN[lo]) / (VERES_SPEEDS_KN[hi] - VERES_SPEEDS_KN[lo])

    a, b = zs.veres_rows(mot, drf, lo, h), zs.veres_rows(mot, drf, hi, h)
    label = (f"VERES {VERES_SPEEDS_KN[lo]:g} kn" if w == 0 else
             f"VERES {VERES_SPEEDS_KN[lo]:g}-{VERES_SPEEDS_KN[hi]:g} kn interp. ({kn:.2f} kn)")
    return [{key: (1 - w) * ra[key] + w * rb[key] for key in ra} for ra, rb in zip(a, b)], label


def command(shipsim, fn, heading, lambdas, settings, extra):
    return ([shipsim, "panel", "drift", SHIP, "--froude-number", f"{fn:g}", "--heading", f"{heading:g}",
             "--lambda-over-l", ",".join(f"{x:g}" for x in lambdas), "--json"] +
            [a for kv in settings.items() for a in kv] + extra)


def run(shipsim, fn, heading, lambdas, settings, extra):
    cmd = command(shipsim, fn, heading, lambdas, settings, extra)
    print(f"s175_panel_speed: {' '.join(cmd)}", file=sys.stderr, flush=True)
    t0 = time.time()
    r = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise SystemExit(f"s175_panel_speed: heading {heading}: shipsim exit {r.returncode}")
    return {"command": " ".join(["shipsim"] + cmd[1:]), "heading_deg": heading, "froude_number": fn,
            "wall_s": time.time() - t0, "rows": json.loads(r.stdout)}


def cached(path, shipsim, fn, heading, lambdas, settings, extra, rerun, plot_only):
    want = " ".join(command("shipsim", fn, heading, lambdas, settings, extra))
    if os.path.isfile(path) and not rerun:
        with open(path) as f:
            c = json.load(f)
        if plot_only or c.get("command") == want:
            return c
    if plot_only:
        raise SystemExit(f"s175_panel_speed: --plot-only: no cache {path}")
    c = run(shipsim, fn, heading, lambdas, settings, extra)
    with open(path, "w") as f:
        json.dump(c, f, indent=1)
    return c


def figure(cache, heading, fn):
    rows = [r for r in cache["rows"] if "motions" in r]
    speed = rows[0]["forward_speed_mps"]
    veres, vlabel = veres_at_speed(heading, speed)
    lam = [r["lambda_over_l"] for r in rows]
    veres = [v for v in veres if 0.3 <= v["lambda_over_l"] <= max(lam) * 1.05]
    panel = [{"lambda_over_l": r["lambda_over_l"], "heave": r["motions"]["heave"]["amplitude"],
              "roll": r["motions"]["roll"]["amplitude"], "pitch": r["motions"]["pitch"]["amplitude"],
              "sigma_x": r["sigma_x"], "sigma_y": r["sigma_y"], "sigma_n": r["sigma_n"]} for r in rows]
    C = zs.COLOURS
    panels = []
    for key in ("heave", "pitch") if heading in (180, 0) else ("heave", "roll"):
        panels.append({"title": f"{key} RAO", "xlabel": "lambda / L",
                       "ylabel": "heave / A" if key == "heave" else f"{key} / (k A)",
                       "series": [zs.series(panel, key, "panel, Neumann-Kelvin", C["panel"], marker=True),
                                  zs.series(veres, key, vlabel, C["veres"])]})
    keys = ["sigma_x"] if heading in (180, 0) else ["sigma_x", "sigma_y", "sigma_n"]
    for key in keys:
        notes = []
        if key == "sigma_x":
            near = [r["lambda_over_l"] for r in rows if r.get("near_critical_tau")]
            if near:
                notes.append("near tau = 1/4 (no periodic solution): " + ", ".join(f"{x:g}" for x in near))
        panels.append({"title": key, "xlabel": "lambda / L", "ylabel": key, "notes": notes,
                       "series": [zs.series(panel, key, "panel, pressure integration", C["panel"], marker=True),
                                  zs.series(veres, key, vlabel, C["veres"])]})
    name = {180: "head seas", 90: "beam seas from starboard"}.get(heading, "oblique")
    title = f"S-175 at Fn {fn:g} ({speed:.2f} m/s), heading {heading:g} deg ({name}): Rankine time domain vs VERES"
    stem = os.path.join(OUT, f"s175_speed_fn{fn:g}_{heading:g}")
    zs.svg_panels(stem + ".svg", title, panels)
    # the terms of eq. (9)
    tp = []
    names = ["waterline", "velocity_squared", "hydrostatic_n1", "pressure_n1", "delta_grad", "total"]
    for key in keys:
        ser = [{"x": lam, "y": [r["terms"][nm][key] for r in rows], "label": nm,
                "color": "#000000" if nm == "total" else zs.TERM_COLOURS[i], "dashed": nm != "total",
                "marker": nm == "total"} for i, nm in enumerate(names)]
        tp.append({"title": f"{key}: the terms of eq. (9) at speed", "xlabel": "lambda / L", "ylabel": key,
                   "series": ser})
    zs.svg_panels(stem + "_terms.svg", f"S-175 at Fn {fn:g}, heading {heading:g} deg: drift by term", tp,
                  cols=min(len(tp), 3), pw=460 if len(tp) > 1 else 760, ph=320)
    print(f"s175_panel_speed: wrote {stem}.svg, {stem}_terms.svg", file=sys.stderr)
    # the table the docs quote
    print(f"\nheading {heading:g}, Fn {fn:g}: lambda/L | panel heave, VERES | panel {'pitch' if heading == 180 else 'roll'}, "
          f"VERES | panel sigma_x, VERES" + (" | sigma_y, VERES | sigma_n, VERES" if heading != 180 else ""))
    rot = "pitch" if heading in (180, 0) else "roll"
    for p in panel:
        v = min(veres, key=lambda q: abs(q["lambda_over_l"] - p["lambda_over_l"]))
        # VERES at this lambda/L: linear between its two neighbours
        vs = sorted(veres, key=lambda q: q["lambda_over_l"])
        for a, b in zip(vs, vs[1:]):
            if a["lambda_over_l"] <= p["lambda_over_l"] <= b["lambda_over_l"]:
                t = (p["lambda_over_l"] - a["lambda_over_l"]) / (b["lambda_over_l"] - a["lambda_over_l"])
                v = {k: (1 - t) * a[k] + t * b[k] for k in a}
        line = (f"| {p['lambda_over_l']:g} | {p['heave']:.3f} | {v['heave']:.3f} | {p[rot]:.3f} | {v[rot]:.3f} | "
                f"{p['sigma_x']:.2f} | {v['sigma_x']:.2f} |")
        if heading != 180:
            line += f" {p['sigma_y']:.2f} | {v['sigma_y']:.2f} | {p['sigma_n']:.3f} | {v['sigma_n']:.3f} |"
        print(line)


def convergence(shipsim, fn, extra, rerun, plot_only):
    # the hull's panels (--panels: 40 is the ships' default, 820 panels; 60 gives 1,830, 80 about 3,200), the
    # free surface's panel size, its extent and the time step
    studies = [("--panels", ["40", "60", "80"]),
               ("--panels-per-short-wavelength", ["1", "1.5", "2", "2.5"]), ("--domain-wavelengths", ["1.5", "2", "3"]),
               ("--steps-per-period", ["30", "40", "60"])]
    rows = []
    for flag, values in studies:
        for v in values:
            settings = dict(BASE)
            settings[flag] = v
            if flag == "--domain-wavelengths":
                settings["--beach-wavelengths"] = f"{float(v) / 2:g}"
            path = os.path.join(OUT, f"s175_speed_conv_fn{fn:g}_{flag.strip('-')}_{v}.json")
            c = cached(path, shipsim, fn, 180, [0.7], settings, extra, rerun, plot_only)
            r = c["rows"][0]
            rows.append({"varied": flag.strip("-"), "value": v, "n_body": r["run"]["n_body"], "n_fs": r["run"]["n_fs"],
                         "fs_panel_m": r["run"]["free_surface_panel_m"], "extent_m": r["run"]["free_surface_extent_m"],
                         "dt_s": r["run"]["dt_s"], "heave": r["motions"]["heave"]["amplitude"],
                         "pitch": r["motions"]["pitch"]["amplitude"], "sigma_x": r["sigma_x"],
                         "courant_max": r["courant_number_max"], "wall_s": r["run"]["wall_s"]})
    path = os.path.join(OUT, f"s175_speed_convergence_fn{fn:g}.csv")
    keys = list(rows[0])
    with open(path, "w") as f:
        f.write(f"# S-175, Fn {fn:g}, head seas, lambda/L 0.7: shipsim panel drift with {BASE} and one setting "
                "varied at a time\n" + ",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.6g}" if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")
    print(f"\n| varied | value | N_body | N_fs | fs panel [m] | extent [m] | dt [s] | heave/A | pitch/kA | sigma_x | "
          "Courant max | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['varied']} | {r['value']} | {r['n_body']} | {r['n_fs']} | {r['fs_panel_m']:.2f} | {r['extent_m']:.0f} | "
              f"{r['dt_s']:.3f} | {r['heave']:.3f} | {r['pitch']:.3f} | {r['sigma_x']:.2f} | {r['courant_max']:.2f} | "
              f"{r['wall_s']:.0f} |")
    print(f"s175_panel_speed: wrote {path}", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shipsim")
    ap.add_argument("--froude-number", type=float, default=0.15)
    ap.add_argument("--headings", default="180,90")
    ap.add_argument("--lambda-over-l", default=",".join(f"{x:g}" for x in LAMBDAS))
    ap.add_argument("--convergence", action="store_true", help="the convergence table (head seas, lambda/L 0.7)")
    ap.add_argument("--rerun", action="store_true", help="run shipsim even when a matching cache exists")
    ap.add_argument("--plot-only", action="store_true", help="draw from the cached JSON only")
    ap.add_argument("extra", nargs="*", help="after --: more shipsim panel drift options")
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    shipsim = None if a.plot_only else zs.find_shipsim(a.shipsim)
    fn = a.froude_number
    if a.convergence:
        convergence(shipsim, fn, a.extra, a.rerun, a.plot_only)
        return
    lambdas = [float(x) for x in a.lambda_over_l.split(",")]
    for h in (float(x) for x in a.headings.split(",")):
        path = os.path.join(OUT, f"s175_speed_fn{fn:g}_{h:g}.json")
        c = cached(path, shipsim, fn, h, lambdas, BASE, a.extra, a.rerun, a.plot_only)
        figure(c, h, fn)


if __name__ == "__main__":
    main()
