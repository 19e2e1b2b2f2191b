#!/usr/bin/env python3
"""Comparison plots and tables of the S-175 coefficient sets for docs/maneuvering.md (issue #12).

Python 3 standard library only. Runs `shipsim maneuver --json` on the 35 deg turning and 10/10, 20/20 zig-zag
scenarios of the three S-175-hull files (config/ships/s175.yaml, s175_sr108_derived.yaml, sr108.yaml), writes SVG
plots to docs/img/ and prints the Markdown tables that docs/maneuvering.md shows. It also runs the sensitivity of
the s175.yaml turning indices to its least certain inputs, on temporary copies of the ship file (nothing in
config/ is changed).

  python3 tools/scripts/s175_maneuver_compare.py [--shipsim build/bin/shipsim] [--img docs/img]
                                                 [--reference-csv PATH]

The digitised "Yasukawa EXP" 10/10 zig-zag (S5: icetea0113/Ship_CA_MMG result/Yasukawa_EXP.csv, model scale 1/50,
provenance undocumented; ../shared/reference/s175_reference.md 3.2) is not redistributed here: the plot marks its
two heading peaks as tabulated in s175_reference.md 3.2 (+16.19 deg at 11.8 s, -18.67 deg at 31.5 s, model time),
with model time scaled by sqrt(50). With --reference-csv pointing at a local copy of that CSV (columns x = model
time s, Curve1 = heading deg) the whole curve is drawn as well.
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCALE_T = math.sqrt(50.0)  # model 1/50 -> full-scale time
EXP_PEAKS = [(11.8 * SCALE_T, 16.19), (31.5 * SCALE_T, -18.67)]  # s175_reference.md 3.2 [V] S5 file content

SETS = [  # (label, scenario prefix, colour)
    ("s175.yaml (Table 1 propeller/rudder, Kijima 1990 hull)", "s175_", "#1f77b4"),
    ("s175_sr108_derived.yaml (SR108 transcription)", "s175_sr108_derived_", "#d62728"),
    ("sr108.yaml (Son & Nomoto, condition B, container.m)", "sr108_", "#7f7f7f"),
]
MANEUVERS = ["turning_35_calm", "zigzag_10_10", "zigzag_20_20"]


def run(shipsim, scenario, out):
    p = subprocess.run([shipsim, "maneuver", scenario, "--json", "--out", out], capture_output=True, text=True,
                       check=False)
    if p.returncode != 0:
        sys.exit(f"{scenario}: shipsim failed:\n{p.stderr}")
    j = json.loads(p.stdout)
    with open(os.path.join(out, j["scenario"] + ".csv"), newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for i, r in enumerate(csv.DictReader(f)) if i % 10 == 0]
    return j, rows


# ---------------------------------------------------------------- SVG
class Svg:
    def __init__(self, w, h):
        self.w, self.h, self.items = w, h, []

    def line(self, pts, colour, width=1.5, dash=None):
        d = " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<polyline fill="none" stroke="{colour}" stroke-width="{width}"{extra} points="{d}"/>')

    def text(self, x, y, s, size=12, anchor="start", colour="#000"):
        s = s.replace("&", "&amp;").replace("<", "&lt;")
        self.items.append(f'<text x="{x:.1f}" y="{y:.1f}" font-family="sans-serif" font-size="{size}" '
                          f'text-anchor="{anchor}" fill="{colour}">{s}</text>')

    def marker(self, x, y, colour, r=5):
        self.items.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="{r}" fill="none" stroke="{colour}" stroke-width="2"/>')

    def write(self, path):
        with open(path, "w") as f:
            f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.w}" height="{self.h}" '
                    f'viewBox="0 0 {self.w} {self.h}">\n<rect width="100%" height="100%" fill="white"/>\n')
            f.write("\n".join(self.items))
            f.write("\n</svg>\n")


class Axes:
    def __init__(self, svg, x0, y0, w, h, xr, yr, xlabel, ylabel, equal=False):
        self.svg, self.x0, self.y0, self.w, self.h = svg, x0, y0, w, h
        self.xr, self.yr = xr, yr
        if equal:  # same scale on both axes
            sx, sy = w / (xr[1] - xr[0]), h / (yr[1] - yr[0])
            s = min(sx, sy)
            cx, cy = 0.5 * (xr[0] + xr[1]), 0.5 * (yr[0] + yr[1])
            self.xr = (cx - 0.5 * w / s, cx + 0.5 * w / s)
            self.yr = (cy - 0.5 * h / s, cy + 0.5 * h / s)
        svg.line([(x0, y0), (x0 + w, y0), (x0 + w, y0 + h), (x0, y0 + h), (x0, y0)], "#000", 1)
        for v in ticks(*self.xr):
            px = self.px(v, self.yr[0])[0]
            svg.line([(px, y0 + h), (px, y0 + h + 4)], "#000", 1)
            svg.line([(px, y0), (px, y0 + h)], "#ddd", 0.5)
            svg.text(px, y0 + h + 16, fmt(v), 11, "middle")
        for v in ticks(*self.yr):
            py = self.px(self.xr[0], v)[1]
            svg.line([(x0 - 4, py), (x0, py)], "#000", 1)
            svg.line([(x0, py), (x0 + w, py)], "#ddd", 0.5)
            svg.text(x0 - 6, py + 4, fmt(v), 11, "end")
        svg.text(x0 + w / 2, y0 + h + 32, xlabel, 12, "middle")
        svg.items.append(f'<text x="{x0 - 42}" y="{y0 + h / 2}" font-family="sans-serif" font-size="12" '
                         f'text-anchor="middle" transform="rotate(-90 {x0 - 42} {y0 + h / 2})">{ylabel}</text>')

    def px(self, x, y):
        return (self.x0 + (x - self.xr[0]) / (self.xr[1] - self.xr[0]) * self.w,
                self.y0 + self.h - (y - self.yr[0]) / (self.yr[1] - self.yr[0]) * self.h)

    def plot(self, xs, ys, colour, width=1.5, dash=None):
        pts = [self.px(x, y) for x, y in zip(xs, ys)
               if self.xr[0] <= x <= self.xr[1] and self.yr[0] - 1e9 < y < self.yr[1] + 1e9]
        if pts:
            self.svg.line(pts, colour, width, dash)


def ticks(lo, hi, n=6):
    step = 10 ** math.floor(math.log10((hi - lo) / n))
    for m in (1, 2, 5, 10):
        if (hi - lo) / (step * m) <= n:
            step *= m
            break
    v = math.ceil(lo / step) * step
    out = []
    while v <= hi + 1e-9:
        out.append(v)
        v += step
    return out


def fmt(v):
    return f"{v:g}" if abs(v) >= 1e-9 else "0"


def legend(svg, x, y, entries):
    for i, (label, colour, dash) in enumerate(entries):
        yy = y + 16 * i
        svg.line([(x, yy - 4), (x + 24, yy - 4)], colour, 2, dash)
        svg.text(x + 30, yy, label, 11)


# ---------------------------------------------------------------- plots
def plot_turns(results, path):
    svg = Svg(760, 620)
    lpp = 175.0
    ax = Axes(svg, 70, 40, 640, 480, (-1.0, 5.0), (-0.5, 4.5), "transfer y / L", "advance x / L", equal=True)
    svg.text(380, 22, "35 deg starboard turn, Fn 0.15, calm water", 14, "middle")
    for label, prefix, colour in SETS:
        rows = results[prefix + "turning_35_calm"][1]
        rows = [r for r in rows if r["t_s"] <= 800]
        ax.plot([r["y_m"] / lpp for r in rows], [r["x_m"] / lpp for r in rows], colour, 2)
    legend(svg, 90, 570, [(s[0], s[2], None) for s in SETS])
    svg.write(path)


def plot_zigzag(results, name, path, reference_csv=None):
    svg = Svg(860, 560)
    ax = Axes(svg, 70, 40, 740, 380, (0, 600), (-30, 30) if "10_10" in name else (-45, 45), "time t [s] (full scale)",
              "heading psi, rudder delta [deg]")
    title = "10/10" if "10_10" in name else "20/20"
    svg.text(430, 22, f"{title} zig-zag, Fn 0.15, calm water (solid: heading, dashed: rudder)", 14, "middle")
    for label, prefix, colour in SETS:
        rows = results[prefix + name][1]
        ax.plot([r["t_s"] for r in rows], [r["psi_deg"] for r in rows], colour, 2)
        ax.plot([r["t_s"] for r in rows], [r["rudder_deg"] for r in rows], colour, 1, "4,3")
    entries = [(s[0], s[2], None) for s in SETS]
    if "10_10" in name:
        for t, psi in EXP_PEAKS:
            x, y = ax.px(t, psi)
            svg.marker(x, y, "#2ca02c")
        entries.append(("'Yasukawa EXP' digitised peaks (S5, 1/50 model, time x sqrt(50); s175_reference.md 3.2)",
                        "#2ca02c", "1,3"))
        if reference_csv:
            with open(reference_csv, newline="") as f:
                ref = [(float(r["x"]) * SCALE_T, float(r["Curve1"])) for r in csv.DictReader(f)]
            ax.plot([t for t, _ in ref], [p for _, p in ref], "#2ca02c", 2, "1,3")
    legend(svg, 90, 480, entries)
    svg.write(path)


# ---------------------------------------------------------------- sensitivity
VARIANTS = [  # (label, [(regex of the line's value, replacement)])
    ("baseline s175.yaml", []),
    ("Kijima cubic range beta_m 0.25 rad (y_vvv -4.201, n_vvv 0.409)",
     [(r"(    y_vvv: \{value: )-3.0007", r"\g<1>-4.2009"), (r"(    n_vvv: \{value: )0.29225", r"\g<1>0.4092")]),
    ("Kijima cubic range beta_m 0.50 rad (y_vvv -2.100, n_vvv 0.205)",
     [(r"(    y_vvv: \{value: )-3.0007", r"\g<1>-2.1005"), (r"(    n_vvv: \{value: )0.29225", r"\g<1>0.2046")]),
    ("Y'vvr sign as measured for S1/KVLCC2 (+0.329)", [(r"(    y_vvr: \{value: )-0.32909", r"\g<1>0.32909")]),
    ("viscous roll damping at 2 deg amplitude (0.0104)",
     [(r"(    viscous_damping_ratio: \{value: )0.0156", r"\g<1>0.0104")]),
    ("viscous roll damping at 10 deg amplitude (0.0254)",
     [(r"(    viscous_damping_ratio: \{value: )0.0156", r"\g<1>0.0254")]),
    ("wake fraction w_P0 0.236 (Taylor 0.5 Cb - 0.05)", [(r"(    w_p0: \{value: )0.184", r"\g<1>0.236")]),
]
TURN_KEYS = [("propeller_rps", "n [rps]", 3), ("advance_m", "advance [m]", 0), ("transfer_m", "transfer [m]", 0),
             ("tactical_diameter_m", "tactical D [m]", 0), ("steady_diameter_m", "steady D [m]", 0),
             ("steady_speed_mps", "steady U [m/s]", 2), ("drift_angle_deg", "drift [deg]", 1),
             ("max_heel_deg", "max heel [deg]", 2), ("steady_heel_deg", "steady heel [deg]", 2)]


def sensitivity(shipsim, out):
    tmp = tempfile.mkdtemp(prefix="s175_sens_")
    try:
        os.makedirs(os.path.join(tmp, "ships"))
        os.makedirs(os.path.join(tmp, "scenarios"))
        os.symlink(os.path.join(ROOT, "config", "hulls"), os.path.join(tmp, "hulls"))
        base = open(os.path.join(ROOT, "config", "ships", "s175.yaml")).read()
        scen = open(os.path.join(ROOT, "config", "scenarios", "s175_turning_35_calm.yaml")).read()
        rows = []
        for i, (label, subs) in enumerate(VARIANTS):
            text = base
            for pat, rep in subs:
                text, n = re.subn(pat, rep, text)
                if n != 1:
                    sys.exit(f"variant '{label}': pattern {pat!r} matched {n} times")
            open(os.path.join(tmp, "ships", f"v{i}.yaml"), "w").write(text)
            s = scen.replace("ship: ../ships/s175.yaml", f"ship: ../ships/v{i}.yaml")
            s = s.replace("name: s175_turning_35_calm", f"name: v{i}")
            sp = os.path.join(tmp, "scenarios", f"v{i}.yaml")
            open(sp, "w").write(s)
            j, _ = run(shipsim, sp, out)
            rows.append((label, j))
        return rows
    finally:
        shutil.rmtree(tmp)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shipsim", default=os.path.join(ROOT, "build", "bin", "shipsim"))
    ap.add_argument("--img", default=os.path.join(ROOT, "docs", "img"))
    ap.add_argument("--reference-csv", default=None)
    a = ap.parse_args()
    out = tempfile.mkdtemp(prefix="s175_cmp_")
    try:
        results = {}
        for _, prefix, _ in SETS:
            for m in MANEUVERS:
                sc = os.path.join(ROOT, "config", "scenarios", prefix + m + ".yaml")
                results[prefix + m] = run(a.shipsim, sc, out)
        os.makedirs(a.img, exist_ok=True)
        plot_turns(results, os.path.join(a.img, "s175_turning_35.svg"))
        plot_zigzag(results, "zigzag_10_10", os.path.join(a.img, "s175_zigzag_10_10.svg"), a.reference_csv)
        plot_zigzag(results, "zigzag_20_20", os.path.join(a.img, "s175_zigzag_20_20.svg"))

        print("### 35 deg starboard turn (Fn 0.15)\n")
        print("| ship file | " + " | ".join(h for _, h, _ in TURN_KEYS) + " |")
        print("|---|" + "---|" * len(TURN_KEYS))
        for label, prefix, _ in SETS:
            j = results[prefix + "turning_35_calm"][0]
            print(f"| {label} | " + " | ".join(f"{j[k]:.{d}f}" for k, _, d in TURN_KEYS) + " |")
        print("\n### Zig-zags (Fn 0.15)\n")
        print("| ship file | n [rps] | 10/10 overshoots [deg] | 10/10 period [s] | 20/20 overshoots [deg] |"
              " 20/20 period [s] |")
        print("|---|---|---|---|---|---|")
        for label, prefix, _ in SETS:
            z1 = results[prefix + "zigzag_10_10"][0]
            z2 = results[prefix + "zigzag_20_20"][0]
            print(f"| {label} | {z1['propeller_rps']:.3f} | {z1['overshoot1_deg']:.1f}, {z1['overshoot2_deg']:.1f}"
                  f" | {z1['period_s']:.0f} | {z2['overshoot1_deg']:.1f}, {z2['overshoot2_deg']:.1f}"
                  f" | {z2['period_s']:.0f} |")
        print("| 'Yasukawa EXP' digitised (S5; s175_reference.md 3.2) | (1.42 paper) | 6.2, 8.7 | - | - | - |")

        print("\n### Sensitivity of the s175.yaml turning indices\n")
        print("| variant | " + " | ".join(h for _, h, _ in TURN_KEYS) + " |")
        print("|---|" + "---|" * len(TURN_KEYS))
        for label, j in sensitivity(a.shipsim, out):
            print(f"| {label} | " + " | ".join(f"{j[k]:.{d}f}" for k, _, d in TURN_KEYS) + " |")
    finally:
        shutil.rmtree(out)


if __name__ == "__main__":
    main()
