#!/usr/bin/env python3
"""S-175 in regular waves at zero speed: the time-domain Rankine panel solver against VERES and the Capytaine BEM.

Runs `shipsim panel drift config/ships/s175.yaml --lambda-over-l LIST --heading H --json` for the headings 180 (head
seas), 135 (bow quartering) and 90 (beam seas from starboard), caches each heading's JSON in
docs/img/panel/s175_panel_drift_<H>.json (a cached file is reused when its lambda/L list matches; --rerun runs
again), and draws docs/img/panel/s175_panel_drift_<H>.svg: heave, pitch and roll RAOs against VERES strip theory
(../shared/data/s175_veres/input.re1, zero speed) and the Capytaine 2.3.1 BEM on the same 1,830-panel mesh
(../shared/data/s175_bem/rao_{head,beam}_{roll5pct,nodamp}.csv; head and beam seas only), and the mean drift
coefficients sigma_x (all headings), sigma_y and sigma_n (oblique and beam) against VERES (.re2), with the far-field
(momentum-flux) drift of the same runs, and in beam seas the short-wave limit of a wall-sided hull, total
reflection on the weather side: F_Y -> 1/2 rho g A^2 L_wl, sigma_Y -> L_wl L / (2 B^2). A second figure per heading,
s175_panel_drift_terms_<H>.svg, shows the terms of the paper's eq. (9) apart.

Conventions (the JSON's, tools/commands/panel_drift_command.h): heading H = the direction the waves travel to,
counter-clockwise from +x (x fwd, y port): 180 head seas, 90 waves from starboard; sigma_x = -F_x/(rho g A^2 B^2/L)
(added resistance > 0), sigma_y = F_y/(rho g A^2 B^2/L), sigma_n = M_z/(rho g A^2 B^2), y to port, z up, about G;
motions: translations per A, rotations per kA. VERES (x aft, y starboard, z up; heading h, 0 = head seas, waves
travelling to starboard for 0 < h < 180: config/hydro_db_file.cc ImportVeres) gives the side opposite ours; by
port-starboard symmetry heading H is VERES h = 180 - H with sigma_X, sigma_Y unchanged and sigma_N negated (that is
how the importer completes the other side). VERES has 10-degree headings: H = 135 is interpolated linearly between
h = 40 and 50. RAO amplitudes only (the phases depend on each code's reference time and axes).

Usage: tools/scripts/s175_panel_drift.py [--shipsim build/bin/shipsim] [--headings 180,135,90]
       [--lambda-over-l 0.4,...] [--rerun] [--plot-only] [-- extra shipsim options]
Standard-library Python only (the SVG is written by hand). Slow: minutes per heading (progress on stderr).
"""
import argparse
import cmath
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "data"))
if not os.path.isdir(SHARED):
    SHARED = "/work/shared/data"
OUT = os.path.join(ROOT, "docs", "img", "panel")
SHIP = os.path.join("config", "ships", "s175.yaml")
LAMBDAS = [0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.2, 1.4, 1.6, 2.0]
G = 9.81
L_PP, BEAM = 175.0, 25.4


# ---------------------------------------------------------------- reference data

def read_veres_tokens(path, header_lines=6):
    with open(path) as f:
        lines = f.read().splitlines()[header_lines:]
    return [float(t) for line in lines for t in line.split()]


def veres_motions(path):
    """{(speed_index, heading_deg): [(omega, [6 complex])]} of a VERES .re1, values as in the file."""
    t = read_veres_tokens(path)
    i = 7  # rho g, Lpp B T, LCG VCG
    nv, nh, nf, ndof = (int(x) for x in t[i:i + 4])
    i += 4
    out = {}
    for s in range(nv):
        i += 5  # U sink trim x_mot z_mot
        for _ in range(nh):
            h = t[i]
            i += 1
            rows = []
            for _ in range(nf):
                om = t[i]
                i += 1
                v = [0j] * 6
                for _ in range(ndof):
                    d, re, im = int(t[i]), t[i + 1], t[i + 2]
                    i += 3
                    v[d - 1] = complex(re, im)
                rows.append((om, v))
            out[(s, round(h))] = sorted(rows)
    return out


def veres_drift(path):
    """{(speed_index, heading_deg): [(omega, sX, sY, sN)]} of a VERES .re2."""
    t = read_veres_tokens(path)
    i = 5  # rho g, Lpp B T
    nv, nh, nf = (int(x) for x in t[i:i + 3])
    i += 3
    out = {}
    for s in range(nv):
        for _ in range(nh):
            h = t[i + 1]
            i += 2
            rows = [tuple(t[i + 4 * k:i + 4 * k + 4]) for k in range(nf)]
            i += 4 * nf
            out[(s, round(h))] = sorted(rows)
    return out


def veres_rows(mot, drf, speed_index, h):
    """One VERES speed and heading h (VERES's, 0 = head seas) of veres_motions and veres_drift: per frequency
    lambda/L, heave/A, roll/(kA), pitch/(kA), sigma_x, sigma_y, sigma_n in the JSON's conventions (sigma_N
    negated: the other side)."""
    rows = []
    for (om, v), (om2, sx, sy, sn) in zip(mot[(speed_index, h)], drf[(speed_index, h)]):
        assert abs(om - om2) < 1e-3, (om, om2)
        k = om * om / G
        rows.append({"lambda_over_l": 2 * math.pi / k / L_PP, "heave": abs(v[2]), "roll": abs(v[3]) / k,
                     "pitch": abs(v[4]) / k, "sigma_x": sx, "sigma_y": sy, "sigma_n": -sn})
    return rows


def veres_for_heading(heading):
    """VERES at zero speed for our heading: lambda/L, heave/A, roll/(kA), pitch/(kA), sigma_x, sigma_y, sigma_n in the
    JSON's conventions (see the module docstring), interpolated between the neighbouring 10-degree headings."""
    mot = veres_motions(os.path.join(SHARED, "s175_veres", "input.re1"))
    drf = veres_drift(os.path.join(SHARED, "s175_veres", "input.re2"))
    h = 180.0 - heading
    if not 0 <= h <= 180:
        raise SystemExit(f"s175_panel_drift: heading {heading}: VERES comparison for 0..180 only")
    lo = int(math.floor(h / 10.0 + 1e-9)) * 10
    hi = lo if abs(h - lo) < 1e-9 else min(lo + 10, 180)
    w = 0.0 if hi == lo else (h - lo) / 10.0

    a, b = veres_rows(mot, drf, 0, lo), veres_rows(mot, drf, 0, hi)
    return [{key: (1 - w) * ra[key] + w * rb[key] for key in ra} for ra, rb in zip(a, b)], (lo, hi)


def capytaine(heading, case):
    name = {180: "head", 90: "beam"}.get(int(heading))
    if name is None or heading != int(heading):
        return None
    path = os.path.join(SHARED, "s175_bem", f"rao_{name}_{case}.csv")
    rows = []
    with open(path) as f:
        lines = [ln for ln in f.read().splitlines() if ln and not ln.startswith("#")]
    keys = lines[0].split(",")
    for ln in lines[1:]:
        v = dict(zip(keys, (float(x) for x in ln.split(","))))
        rows.append({"lambda_over_l": v["lambda_over_L"], "heave": v["heave_abs"], "roll": v["roll_abs"],
                     "pitch": v["pitch_abs"]})
    return rows


# ---------------------------------------------------------------- running shipsim

def find_shipsim(given):
    if given:
        return given
    for cand in ("build/bin/shipsim", "build-cli/bin/shipsim", "build/tools/shipsim", "build-cli/tools/shipsim"):
        p = os.path.join(ROOT, cand)
        if os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    raise SystemExit("s175_panel_drift: no shipsim binary found; give --shipsim")


def run_heading(shipsim, heading, lambdas, extra):
    cmd = [shipsim, "panel", "drift", SHIP, "--lambda-over-l", ",".join(f"{x:g}" for x in lambdas), "--heading",
           f"{heading:g}", "--json"] + extra
    print(f"s175_panel_drift: {' '.join(cmd)}", file=sys.stderr, flush=True)
    t0 = time.time()
    # progress (stderr) passes through; stdout is the JSON
    r = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise SystemExit(f"s175_panel_drift: heading {heading}: shipsim exit {r.returncode}")
    rows = json.loads(r.stdout)
    print(f"s175_panel_drift: heading {heading}: {len(rows)} wavelengths in {time.time() - t0:.0f} s",
          file=sys.stderr, flush=True)
    return {"command": " ".join(["shipsim"] + cmd[1:]), "heading_deg": heading, "lambda_over_l": lambdas,
            "wall_s": time.time() - t0, "rows": rows}


# ---------------------------------------------------------------- SVG

COLOURS = {"panel": "#1f77b4", "far": "#17becf", "maruo": "#9467bd", "veres": "#d62728", "bem": "#2ca02c", "bem0": "#2ca02c",
           "limit": "#555555"}
TERM_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#000000"]


def nice_ticks(lo, hi, n=5):
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
        lo, hi = (lo - 1, lo + 1) if math.isfinite(lo) else (0, 1)
    step = 10 ** math.floor(math.log10((hi - lo) / n))
    for m in (1, 2, 2.5, 5, 10):
        if (hi - lo) / (m * step) <= n:
            step *= m
            break
    t0 = math.floor(lo / step) * step
    ticks = []
    t = t0
    while t <= hi + 1e-9 * step:
        ticks.append(round(t, 12))
        t += step
    if ticks[-1] < hi:
        ticks.append(ticks[-1] + step)
    return ticks


def esc(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def svg_panels(path, title, panels, cols=2, pw=440, ph=290):
    """panels: [{title, xlabel, ylabel, series: [{x, y, label, color, dashed, marker}], notes}]"""
    rows = (len(panels) + cols - 1) // cols
    W, H = cols * pw, rows * ph + 40
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" '
           f'font-family="sans-serif" font-size="11">', f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="22" text-anchor="middle" font-size="15">{esc(title)}</text>']
    for n, p in enumerate(panels):
        ox, oy = (n % cols) * pw, 40 + (n // cols) * ph
        l, r, t, b = ox + 62, ox + pw - 12, oy + 26, oy + ph - 44
        xs = [x for s in p["series"] for x, y in zip(s["x"], s["y"]) if y is not None and math.isfinite(y)]
        ys = [y for s in p["series"] for y in s["y"] if y is not None and math.isfinite(y)]
        if not xs:
            continue
        xt = nice_ticks(min(xs), max(xs))
        ylo, yhi = min(ys + [0.0]), max(ys + [0.0])
        yt = nice_ticks(ylo, yhi if yhi > ylo else ylo + 1)
        x0, x1, y0, y1 = xt[0], xt[-1], yt[0], yt[-1]

        def X(v):
            return l + (v - x0) / (x1 - x0) * (r - l)

        def Y(v):
            return b - (v - y0) / (y1 - y0) * (b - t)

        out.append(f'<text x="{(l + r) / 2}" y="{oy + 16}" text-anchor="middle" font-size="12">{esc(p["title"])}</text>')
        for v in xt:
            out.append(f'<line x1="{X(v):.1f}" y1="{t}" x2="{X(v):.1f}" y2="{b}" stroke="#e5e5e5"/>')
            out.append(f'<text x="{X(v):.1f}" y="{b + 14}" text-anchor="middle">{v:g}</text>')
        for v in yt:
            out.append(f'<line x1="{l}" y1="{Y(v):.1f}" x2="{r}" y2="{Y(v):.1f}" stroke="#e5e5e5"/>')
            out.append(f'<text x="{l - 5}" y="{Y(v) + 4:.1f}" text-anchor="end">{v:g}</text>')
        if y0 < 0 < y1:
            out.append(f'<line x1="{l}" y1="{Y(0):.1f}" x2="{r}" y2="{Y(0):.1f}" stroke="#999"/>')
        out.append(f'<rect x="{l}" y="{t}" width="{r - l}" height="{b - t}" fill="none" stroke="#333"/>')
        out.append(f'<text x="{(l + r) / 2}" y="{b + 30}" text-anchor="middle">{esc(p["xlabel"])}</text>')
        out.append(f'<text x="{ox + 14}" y="{(t + b) / 2}" text-anchor="middle" '
                   f'transform="rotate(-90 {ox + 14} {(t + b) / 2})">{esc(p["ylabel"])}</text>')
        ly = t + 12
        for s in p["series"]:
            pts = [(X(x), Y(y)) for x, y in zip(s["x"], s["y"]) if y is not None and math.isfinite(y)]
            if not pts:
                continue
            dash = ' stroke-dasharray="5,3"' if s.get("dashed") else ""
            if len(pts) > 1 and not s.get("points_only"):
                d = " ".join(f"{px:.1f},{py:.1f}" for px, py in pts)
                out.append(f'<polyline points="{d}" fill="none" stroke="{s["color"]}" stroke-width="1.6"{dash}/>')
            if s.get("marker"):
                for px, py in pts:
                    out.append(f'<circle cx="{px:.1f}" cy="{py:.1f}" r="2.6" fill="{s["color"]}"/>')
            if s.get("label"):
                out.append(f'<line x1="{r - 150}" y1="{ly - 4}" x2="{r - 130}" y2="{ly - 4}" stroke="{s["color"]}" '
                           f'stroke-width="1.6"{dash}/>')
                out.append(f'<text x="{r - 126}" y="{ly}" font-size="10">{esc(s["label"])}</text>')
                ly += 13
        for k, note in enumerate(p.get("notes", [])):
            out.append(f'<text x="{l + 6}" y="{b - 8 - 12 * (len(p["notes"]) - 1 - k)}" font-size="9.5" '
                       f'fill="#444">{esc(note)}</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


# ---------------------------------------------------------------- figures

def series(rows, key, label, colour, dashed=False, marker=False):
    return {"x": [r["lambda_over_l"] for r in rows], "y": [r[key] for r in rows], "label": label, "color": colour,
            "dashed": dashed, "marker": marker}


def figures(cache, heading):
    rows = cache["rows"]
    lam = [r["lambda_over_l"] for r in rows]
    veres, (hlo, hhi) = veres_for_heading(heading)
    veres = [v for v in veres if 0.3 <= v["lambda_over_l"] <= max(lam) * 1.05]
    vlabel = f"VERES h {hlo}" if hlo == hhi else f"VERES h {hlo}-{hhi} interp."
    bem, bem0 = capytaine(heading, "roll5pct"), capytaine(heading, "nodamp")
    if bem:
        bem = [b for b in bem if b["lambda_over_l"] <= max(lam) * 1.05]
        bem0 = [b for b in bem0 if b["lambda_over_l"] <= max(lam) * 1.05]
    panel = [{"lambda_over_l": r["lambda_over_l"], "heave": r["motions"]["heave"]["amplitude"],
              "roll": r["motions"]["roll"]["amplitude"], "pitch": r["motions"]["pitch"]["amplitude"],
              "sigma_x": r["sigma_x"], "sigma_y": r["sigma_y"], "sigma_n": r["sigma_n"],
              "ff_x": r["far_field"]["sigma_x"], "ff_y": r["far_field"]["sigma_y"],
              "ff_n": r["far_field"]["sigma_n"],
              "mf_x": r.get("far_field_maruo", {}).get("sigma_x"),
              "mf_y": r.get("far_field_maruo", {}).get("sigma_y")} for r in rows if "motions" in r]
    has_maruo = all(p["mf_x"] is not None for p in panel) and bool(panel)
    zeta = rows[0].get("roll_damping", {}).get("zeta", 0)
    panels = []
    for key, ylabel in (("heave", "heave / A"), ("pitch", "pitch / (k A)"), ("roll", "roll / (k A)")):
        if heading in (180, 0) and key == "roll":
            continue
        ser = [series(panel, key, "panel (time domain)", COLOURS["panel"], marker=True),
               series(veres, key, vlabel, COLOURS["veres"])]
        if bem:
            ser.append(series(bem, key, "Capytaine, roll 5 %", COLOURS["bem"]))
            if key == "roll":
                ser.append(series(bem0, key, "Capytaine, no added B44", COLOURS["bem0"], dashed=True))
        notes = [f"viscous roll zeta {zeta:g} (ship file)"] if key == "roll" else []
        panels.append({"title": f"{key} RAO", "xlabel": "lambda / L", "ylabel": ylabel, "series": ser, "notes": notes})
    drift_keys = [("sigma_x", "ff_x", "mf_x", "sigma_x = -F_x / (rho g A^2 B^2 / L)")]
    if heading not in (180, 0):
        drift_keys += [("sigma_y", "ff_y", "mf_y", "sigma_y = F_y / (rho g A^2 B^2 / L)"),
                       ("sigma_n", "ff_n", None, "sigma_n = M_z / (rho g A^2 B^2)")]
    for key, ff, mf, ylabel in drift_keys:
        ser = [series(panel, key, "panel, pressure integration", COLOURS["panel"], marker=True),
               series(panel, ff, "panel, far field (momentum flux)", COLOURS["far"], dashed=True, marker=True),
               series(veres, key, vlabel, COLOURS["veres"])]
        if mf and has_maruo:
            ser.insert(2, series(panel, mf, "panel, far field (Maruo)", COLOURS["maruo"], dashed=True, marker=True))
        notes = []
        if key == "sigma_y" and heading == 90:
            lwl = rows[0].get("waterline_length_m") or L_PP
            lim = lwl * L_PP / (2 * BEAM ** 2)
            ser.append({"x": [min(lam), max(lam)], "y": [lim, lim], "label": "wall-sided short-wave limit",
                        "color": COLOURS["limit"], "dashed": True})
            notes.append(f"limit L_wl L / (2 B^2) = {lim:.1f} (L_wl {lwl:.1f} m)")
        if key == "sigma_n":
            notes.append("VERES sigma_N negated (the other side, y to port)")
        panels.append({"title": key, "xlabel": "lambda / L", "ylabel": ylabel, "series": ser, "notes": notes})
    title = (f"S-175, zero speed, heading {heading:g} deg ({ {180: 'head seas', 90: 'beam seas from starboard'}.get(heading, 'oblique') }): "
             f"Rankine time domain vs VERES and Capytaine")
    svg_panels(os.path.join(OUT, f"s175_panel_drift_{heading:g}.svg"), title, panels)

    # the terms of eq. (9) apart
    tkeys = ["sigma_x"] if heading in (180, 0) else ["sigma_x", "sigma_y", "sigma_n"]
    order = ["waterline", "hydrostatic_n2", "velocity_squared", "hydrostatic_n1", "pressure_n1", "delta_grad",
             "displacement_2", "total"]  # drift.h's (the paper's) order; the JSON object is sorted by name
    names = [n for n in order if n in rows[0]["terms"]] + [n for n in rows[0]["terms"] if n not in order]
    tp = []
    for key in tkeys:
        ser = []
        for i, nm in enumerate(names):
            ser.append({"x": lam, "y": [r["terms"][nm][key] for r in rows], "label": nm,
                        "color": "#000000" if nm == "total" else TERM_COLOURS[i % (len(TERM_COLOURS) - 1)],
                        "dashed": nm != "total", "marker": nm == "total"})
        ser.append(series(panel, {"sigma_x": "ff_x", "sigma_y": "ff_y", "sigma_n": "ff_n"}[key], "far field",
                          "#17becf", marker=True))
        tp.append({"title": f"{key}: the terms of eq. (9)", "xlabel": "lambda / L", "ylabel": key, "series": ser})
    svg_panels(os.path.join(OUT, f"s175_panel_drift_terms_{heading:g}.svg"),
               f"S-175, heading {heading:g} deg: mean drift by term (direct pressure integration)", tp,
               cols=min(len(tp), 3), pw=460 if len(tp) > 1 else 760, ph=320)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shipsim")
    ap.add_argument("--headings", default="180,135,90")
    ap.add_argument("--lambda-over-l", default=",".join(f"{x:g}" for x in LAMBDAS))
    ap.add_argument("--rerun", action="store_true", help="run shipsim even when a matching cache exists")
    ap.add_argument("--plot-only", action="store_true", help="draw from the cached JSON only")
    ap.add_argument("extra", nargs="*", help="after --: more shipsim panel drift options")
    a = ap.parse_args()
    headings = [float(h) for h in a.headings.split(",")]
    headings = [int(h) if h == int(h) else h for h in headings]
    lambdas = [float(x) for x in a.lambda_over_l.split(",")]
    os.makedirs(OUT, exist_ok=True)
    shipsim = None if a.plot_only else find_shipsim(a.shipsim)
    for h in headings:
        path = os.path.join(OUT, f"s175_panel_drift_{h:g}.json")
        cache = None
        if os.path.exists(path):
            with open(path) as f:
                cache = json.load(f)
            if cache.get("lambda_over_l") != lambdas and not a.plot_only:
                cache = None
        if (cache is None or a.rerun) and not a.plot_only:
            cache = run_heading(shipsim, h, lambdas, a.extra)
            with open(path, "w") as f:
                json.dump(cache, f, indent=1)
                f.write("\n")
        if cache is None:
            print(f"s175_panel_drift: no cached {path}; skipping heading {h}", file=sys.stderr)
            continue
        figures(cache, h)
        print(f"s175_panel_drift: wrote {os.path.relpath(path, ROOT)} and s175_panel_drift{{,_terms}}_{h:g}.svg",
              file=sys.stderr)


if __name__ == "__main__":
    main()
