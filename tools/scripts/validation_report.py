#!/usr/bin/env python3
"""Regenerates docs/validation.md and its figures docs/img/validation_*.svg from the simulator itself.

Runs `shipsim maneuver` on the S-175 turning cases of the source paper (Seo & Kim, IWWWFB 2011, section 3: Fn 0.15,
rudder 35 deg, regular head and beam waves, lambda/L 0.7, 1.0, 1.2, H 3.5 m) beside the calm-water turn, and
`shipsim run` on the straight-running head- and following-sea cases; checks the head-sea speed loss by hand against
VERES's added-resistance coefficient sigma_X (../shared/reference/s175_reference.md 5.3a); writes the tables, the
plots and the text. Every number in the report comes from this run, so the report follows the ship data and the
databases when they change: rerun this script after such a change.

Usage: tools/scripts/validation_report.py [--shipsim build/bin/shipsim] [--work out/validation]
(run from anywhere; paths are relative to the repository). Takes about a minute.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import textwrap

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SC = os.path.join(ROOT, "config", "scenarios")
IMG = os.path.join(ROOT, "docs", "img")
CALM = "s175_turning_35_calm"
CASES = [(kind, code) for kind in ("head", "beam") for code in ("07", "10", "12")]
STRAIGHT = ["s175_straight_head_10", "s175_straight_following_10"]

# VERES strip theory, S-175 T 9.5 m (MSS HYDRO/vessels_shipx/s175), head seas, sigma_X = R_aw / (rho g zeta_a^2 B^2/L),
# the raw VERES numbers of ../shared/reference/s175_reference.md Table 5.3a, rows lambda/L 0.984 and 1.080, at
# 0, 10, 15 and 20 kn. Interpolated here linearly in lambda/L and in speed (the database the simulator reads also
# has 5 kn, which the reference table leaves out: the hand value differs from the simulator's by that).
SIGMA_X_HEAD = {0.984: {0: 1.16, 10: 4.39, 15: 8.28, 20: 8.06}, 1.080: {0: 0.87, 10: 3.29, 15: 7.37, 20: 11.26}}
# s175_reference.md 5.4, interpolated to Fn 0.15 (U = 6.215 m/s): following seas sigma_X at lambda/L 1.0, and the
# head-sea value the issue quotes
SIGMA_X_FOLLOWING_FN015 = -2.03
SIGMA_X_HEAD_FN015 = 5.82
# s175_reference.md 5.4, beam seas at Fn 0.15: sigma_Y by lambda/L, and 5.6: the total-reflection bound 1/2 (L/B)^2
SIGMA_Y_BEAM_FN015 = {"07": 24.0, "10": 11.9, "12": 7.6}
SIGMA_Y_REFLECTION = 23.7
KNOT = 1852.0 / 3600.0


def run(cmd):
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"validation_report: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
    return r.stdout


def quantity(v):
    """'175.0 m' or {value: ..., source: ...} or a number -> the number (the ship file's units are SI here)."""
    if isinstance(v, dict):
        v = v["value"]
    if isinstance(v, str):
        return float(re.match(r"\s*([-+0-9.eE]+)", v).group(1))
    return float(v)


def wrap360(a):
    return a % 360.0


def angle_diff(a, b):
    """a - b wrapped to (-180, 180]."""
    d = (a - b + 180.0) % 360.0 - 180.0
    return d if d != -180.0 else 180.0


class Ship:
    """What the hand check needs from the ship file: calm resistance R'_0 and the MMG propeller (straight running:
    the wake is w_P0, thrust (1 - t_P) rho n^2 D^4 K_T(J), J = u (1 - w_P0) / (n D))."""

    def __init__(self, path):
        s = yaml.safe_load(open(path))
        p, mmg = s["particulars"], s["mmg"]
        self.file = os.path.relpath(path, ROOT)
        self.rho = quantity(s["environment"]["water_density"])
        self.g = quantity(s["environment"]["gravity"])
        self.L, self.B, self.d = quantity(p["lpp"]), quantity(p["breadth"]), quantity(p["draft"])
        self.r0 = quantity(mmg["hull"]["r0"])
        pr = mmg["propeller"]
        self.D, self.tp, self.wp = quantity(pr["diameter"]), quantity(pr["t_p"]), quantity(pr["w_p0"])
        self.kt = [float(k) for k in pr["k_t"]]

    def resistance(self, u):
        return 0.5 * self.rho * self.L * self.d * u * u * self.r0

    def thrust(self, u, n):
        j = u * (1 - self.wp) / (n * self.D)
        return (1 - self.tp) * self.rho * n * n * self.D ** 4 * (self.kt[0] + self.kt[1] * j + self.kt[2] * j * j)

    def drift_scale(self, zeta_a):  # rho g zeta_a^2 B^2 / L
        return self.rho * self.g * zeta_a ** 2 * self.B ** 2 / self.L


def bisect(f, lo, hi):
    flo = f(lo)
    for _ in range(200):
        m = 0.5 * (lo + hi)
        if (f(m) > 0) == (flo > 0):
            lo = m
        else:
            hi = m
    return 0.5 * (lo + hi)


def sigma_x_head(lam_over_l, u):
    (l0, t0), (l1, t1) = sorted(SIGMA_X_HEAD.items())
    w = (lam_over_l - l0) / (l1 - l0)
    by_kn = {kn: t0[kn] + w * (t1[kn] - t0[kn]) for kn in t0}
    kn = u / KNOT
    nodes = sorted(by_kn)
    for a, b in zip(nodes, nodes[1:]):
        if kn <= b:
            return by_kn[a] + (by_kn[b] - by_kn[a]) * (kn - a) / (b - a)
    return by_kn[nodes[-1]]


def maneuver(names, plot=None):
    cmd = [ARGS.shipsim, "maneuver"] + [os.path.join(ARGS.scenarios, n + ".yaml") for n in names]
    cmd += ["--out", ARGS.work, "--json"]
    if plot:
        cmd += ["--compare-plot", plot]
    j = json.loads(run(cmd))
    return j if isinstance(j, list) else [j]


def straight(name):
    trace = os.path.join(ARGS.work, name + ".trace.csv")
    run([ARGS.shipsim, "run", os.path.join(ARGS.scenarios, name + ".yaml"), "--deterministic", "--speed", "max", "--no-dds",
         "--no-status", "--trace", trace])
    rows = list(csv.DictReader(open(trace)))
    t = [float(r["t_s"]) for r in rows]
    u = [float(r["u_mps"]) for r in rows]
    tail = [i for i, ti in enumerate(t) if ti >= t[-1] - 300]
    res = {"t": t[::100], "u": u[::100], "u_end": sum(u[i] for i in tail) / len(tail), "n": float(rows[-1]["n_rps"])}
    for col in ["wave_heave_m", "wave_pitch_deg", "wave_surge_m"]:
        res[col] = max(abs(float(rows[i][col])) for i in tail)
    sc = yaml.safe_load(open(os.path.join(ARGS.scenarios, name + ".yaml")))
    res["waves"] = sc["initial"]["waves"]
    return res


def speed_plot(path, series, u0):
    """A small SVG of u(t): the straight runs beside the calm-water approach speed (hand-written: no matplotlib)."""
    W, H, ml, mr, mt, mb = 900, 420, 70, 20, 40, 50
    tmax = max(max(s["t"]) for _, s, _ in series)
    umin = min(min(s["u"]) for _, s, _ in series + [("", {"u": [u0]}, "")])
    umax = max(max(s["u"]) for _, s, _ in series + [("", {"u": [u0]}, "")])
    umin, umax = math.floor(umin * 2) / 2 - 0.5, math.ceil(umax * 2) / 2 + 0.5
    X = lambda t: ml + (W - ml - mr) * t / tmax
    Y = lambda u: mt + (H - mt - mb) * (umax - u) / (umax - umin)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" '
           'font-family="sans-serif" font-size="13">', f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{ml}" y="24" font-weight="bold">S-175, straight running at the calm-water self-propulsion '
           'rate: surge speed u(t), regular waves H 3.5 m, lambda/L 1.0</text>']
    u = umin
    while u <= umax + 1e-9:
        out.append(f'<line x1="{ml}" x2="{W - mr}" y1="{Y(u):.1f}" y2="{Y(u):.1f}" stroke="#ddd"/>'
                   f'<text x="{ml - 8}" y="{Y(u) + 4:.1f}" text-anchor="end">{u:g}</text>')
        u += 0.5
    for t in range(0, int(tmax) + 1, 250):
        out.append(f'<line x1="{X(t):.1f}" x2="{X(t):.1f}" y1="{mt}" y2="{H - mb}" stroke="#ddd"/>'
                   f'<text x="{X(t):.1f}" y="{H - mb + 18}" text-anchor="middle">{t}</text>')
    out.append(f'<text x="{(W + ml) / 2}" y="{H - 10}" text-anchor="middle">t [s]</text>')
    out.append(f'<text x="18" y="{(H + mt - mb) / 2}" transform="rotate(-90 18 {(H + mt - mb) / 2})" '
               'text-anchor="middle">u [m/s]</text>')
    out.append(f'<line x1="{ml}" x2="{W - mr}" y1="{Y(u0):.1f}" y2="{Y(u0):.1f}" stroke="#222" '
               'stroke-dasharray="6 4"/>')
    legend = [("calm water (the approach speed, Fn 0.15)", "#222")]
    for label, s, color in series:
        pts = " ".join(f"{X(t):.1f},{Y(v):.1f}" for t, v in zip(s["t"], s["u"]))
        out.append(f'<polyline points="{pts}" fill="none" stroke="{color}" stroke-width="1.8"/>')
        legend.append((label, color))
    for i, (label, color) in enumerate(legend):
        y = mt + 18 + 18 * i
        out.append(f'<line x1="{W - 360}" x2="{W - 330}" y1="{y - 4}" y2="{y - 4}" stroke="{color}" '
                   'stroke-width="2"/>' f'<text x="{W - 322}" y="{y}">{label}</text>')
    out.append("</svg>")
    open(path, "w").write("\n".join(out) + "\n")


def wrap_md(md, width=118):
    """Long prose lines wrapped (tables, images and headings kept); a bullet's continuation indented by two."""
    out = []
    for line in md.split("\n"):
        if len(line) <= width or line.startswith(("|", "![", "#", "```")):
            out.append(line)
            continue
        indent = "  " if line.startswith(("- ", "  ")) else ""
        out.extend(textwrap.wrap(line, width=width, subsequent_indent=indent, break_long_words=False,
                                 break_on_hyphens=False))
    return "\n".join(out)


def fmt_opt(v, f):
    return "—" if v is None else format(v, f)


LIVE = os.path.join(IMG, "live")
SNAPSHOT_S = 0.1  # the live scenarios' worker period: loop.worker_period 10 ticks of dt 0.01 s
LIVE_CASES = [f"{k}_{c}" for k in ("head", "beam") for c in ("07", "10", "12")] + ["port_head_07", "port_head_10"]
WAYS = [("table_veres", "table, VERES"), ("table_panel", "table, panel database"), ("live_panel", "live panel")]


def travel_deg(case):
    """The waves' direction of travel at the execute (the ship heading north): head seas to 180, beam to 270."""
    return 270.0 if case.startswith("beam") else 180.0


def live_section(L):
    """Section 5 from the JSON files of tools/scripts/s175_live_coupling.py (docs/img/live): the six cases and the
    two port turns three ways. That script takes about 45 minutes, so this one reads its results instead of
    rerunning it; the JSON files name their scenarios and databases."""
    cases = {}
    for c in LIVE_CASES:
        f = os.path.join(LIVE, f"s175_live_{c}.json")
        if os.path.exists(f):
            cases[c] = json.load(open(f))
    if not cases:
        return ("## 5. The panel solver three ways\n\nNot run: `tools/scripts/s175_live_coupling.py` writes "
                "docs/img/live/s175_live_*.json, which this section reads.\n")
    rows = []
    for c, d in cases.items():
        kind = "port, head" if c.startswith("port") else c.split("_")[0]
        lam = {"07": "0.7", "10": "1.0", "12": "1.2"}[c[-2:]]
        for way, label in WAYS:
            r = d[way]
            rel = angle_diff(r["drift_direction_deg"], travel_deg(c))
            p = r.get("panel", {})
            band = f"{p['critical_tau_snapshots'] * SNAPSHOT_S:.0f} s" if "critical_tau_snapshots" in p else ""
            rows.append(f"| {kind} | {lam} | {label} | {r['speed_at_execute_mps']:.2f} | {r['advance_m'] / L:.2f} | "
                        f"{r['tactical_diameter_m'] / L:.2f} | {r['drift_distance_m']:.0f} | "
                        f"{r['drift_distance_m'] / L:.2f} | {r['drift_direction_deg']:.0f} | {rel:+.0f} | "
                        f"{r['steady_speed_mps']:.2f} | {r['steady_heel_deg']:.2f} | {band} |")

    def drift(c, way):
        return cases[c][way]["drift_distance_m"] if c in cases else None

    def rel(c, way):
        return angle_diff(cases[c][way]["drift_direction_deg"], travel_deg(c)) if c in cases else None

    # the findings, each computed
    lines = []
    shorter = []
    for way, label in WAYS:
        parts = []
        for kind in ("head", "beam", "port_head"):
            a, b = drift(f"{kind}_07", way), drift(f"{kind}_10", way)
            if a is not None and b is not None:
                parts.append(f"{kind.replace('_', ' ')} {a / b:.1f}×")
                shorter.append(a > b)
        lines.append(f"{label}: " + ", ".join(parts))
    holds = all(shorter) and shorter
    f1 = ("**Drift per turn larger at λ/L 0.7 than 1.0: holds in every case, three ways** (drift at 0.7 over drift at "
          "1.0: " if holds else "**Drift per turn larger at λ/L 0.7 than 1.0: not in every case** (drift at 0.7 over "
          "drift at 1.0: ") + "; ".join(lines) + ")."
    rels = [rel(c, w) for c in cases for w, _ in WAYS]
    along_across = all(5 < abs(x) < 85 for x in rels)
    f2 = (f"**Along and across the waves**: every drift direction lies between {min(abs(x) for x in rels):.0f}° and "
          f"{max(abs(x) for x in rels):.0f}° off the waves' direction of travel, so each turn drifts down-wave and to "
          f"the side, as the paper reports after Ueno et al. (2003)" +
          ("." if along_across else " - but not every case has both components (a drift within 5° of the travel "
           "direction, or across it)."))
    port = []
    for c10 in ("07", "10"):
        s_, p_ = f"head_{c10}", f"port_head_{c10}"
        if s_ in cases and p_ in cases:
            for way, label in WAYS:
                port.append((c10, label, drift(p_, way) / drift(s_, way), rel(s_, way), rel(p_, way)))
    if port:
        mirrored = all(a * b < 0 for _, _, _, a, b in port)
        similar = all(0.67 < q < 1.5 for _, _, q, _, _ in port)
        qs = [q for _, _, q, _, _ in port]
        f3 = ("**Port turns in head seas** drift " +
              (f"{min(qs):.2f} times as far as the starboard turns" if abs(max(qs) - min(qs)) < 0.005 else
               f"{min(qs):.2f}-{max(qs):.2f} times as far as the starboard turns") +
              ", three ways at λ/L 0.7 and 1.0, with the lateral part to the other side (" +
              ", ".join(f"{b:+.0f}° against {a:+.0f}°" for _, _, _, a, b in port) + "). " +
              ("That is the paper's \"similar tendency of drift magnitude and direction\" (its Fig. 6)."
               if mirrored and similar else "Not everywhere the paper's \"similar tendency\": see the numbers."))
    else:
        f3 = "**Port turns**: not run."
    mem = []
    for c in cases:
        tp, lv = cases[c]["table_panel"], cases[c]["live_panel"]
        mem.append((c, 100 * (lv["drift_distance_m"] / tp["drift_distance_m"] - 1),
                    100 * (lv["tactical_diameter_m"] / tp["tactical_diameter_m"] - 1)))
    f4 = ("**The memory effect** (live against the quasi-steady table on the same solver and mesh; the live run's "
          "table fallback is that table): drift per turn " +
          ", ".join(f"{c.replace('_', ' ')} {d:+.0f} %" for c, d, _ in mem) + "; tactical diameter " +
          ", ".join(f"{c.replace('_', ' ')} {t:+.0f} %" for c, _, t in mem) + ".")
    # head and beam: the same drift per turn, rotated by 90 degrees (the periodic turn), for each way
    rot = []
    for c in ("07", "10", "12"):
        h, b = f"head_{c}", f"beam_{c}"
        if h in cases and b in cases:
            for way, _ in WAYS:
                rot.append((abs(drift(b, way) / drift(h, way) - 1),
                            abs(angle_diff(cases[b][way]["drift_direction_deg"],
                                           cases[h][way]["drift_direction_deg"] + 90))))
    f5 = ""
    if rot:
        f5 = (f"**Head and beam seas give the same drift per turn, rotated by 90°**, for the live coupling as for "
              f"the tables (largest difference {100 * max(r for r, _ in rot):.0f} % in distance, "
              f"{max(a for _, a in rot):.0f}° in direction): after 360° of heading change the turn is periodic in "
              f"the waves' frame, the live solver's history included.")
    data = []
    for c in ("head_07", "head_10", "head_12"):
        if c in cases:
            data.append(f"{cases[c]['table_veres']['drift_distance_m'] / cases[c]['table_panel']['drift_distance_m']:.1f}")
    f6 = ("**The data make the big difference, not the coupling**: VERES drifts the turning ship "
          + " / ".join(data) + " times as far as the panel database at λ/L 0.7 / 1.0 / 1.2 (section 4: its beam-sea "
          "σY at the total-reflection bound); the live coupling stays within a few tens of percent of the table on "
          "its own solver.") if data else ""
    bands = [cases[c]["live_panel"]["panel"]["critical_tau_snapshots"] * SNAPSHOT_S for c in cases
             if "panel" in cases[c]["live_panel"]]
    f7 = (f"**How much of each live turn is live**: the solver is blind within the τ band, which every turn crosses "
          f"as the ship slows from the approach speed (τ about 0.5-0.65 in head seas) to the steady turn (τ below "
          f"0.2): {min(bands):.0f}-{max(bands):.0f} s of each run (the τ band column), plus a new ramp after it "
          f"(4 encounter periods and a window); the loop runs on the panel table meanwhile and fades back to the "
          f"solver after (`worker_degradations` 1 in every run).") if bands else ""
    prose = ""
    if "head_10" in cases:
        h = cases["head_10"]
        rels_tp = [rel(c, "table_panel") for c in cases if not c.startswith("port")]
        rels_tv = [rel(c, "table_veres") for c in cases if not c.startswith("port")]
        prose = f"""**Why the live coupling departs from the quasi-steady table, and why not more.** The table gives at each
instant the steady drift of a ship running straight at its current surge speed on its current heading to the waves,
interpolated between the database's two speeds (0 and Fn 0.15) and eight directions 45° apart. The live solver's
answer is the running mean of eq. (9) over the local encounter period, on a free surface that still carries the
waves of the last minutes' headings, at the ship's actual speed, drift angle and yaw rate. Three things therefore
differ: (1) the speed: the added resistance grows faster than linearly between 0 and Fn 0.15, so the table,
interpolating linearly, overstates it at the reduced approach speed in head seas - at λ/L 1.0 the approach settles
at {h['live_panel']['speed_at_execute_mps']:.2f} m/s live against {h['table_panel']['speed_at_execute_mps']:.2f} m/s
on the table (the execute's speed then shapes the advance and the first turn); (2) the drift angle (about 15° in
the steady turn) and the yaw rate, which the table does not see; (3) the history: the waves the ship made on
earlier headings, and the running mean's lag of half an encounter period. In the steady turn (about 2.2 m/s,
encounter periods of 9-12 s, a heading change of some 10° per period) the history changes little within a period,
hence differences of tens of percent in the drift per turn and a few percent in the tactical diameter, not more.

**What does not agree, or cannot be checked here.**

- Magnitudes against the paper's Figs. 4-6: its trajectories are not available as numbers, nor are the
  experiments it compares with (s175_reference.md 3.1); the comparison is in direction and trend. The paper found
  its coupled computation to drift more than the experiments; here the drift is 1.5 L per turn or less with the
  panel solver at λ/L 0.7, 6 L with VERES.
- The direction of the drift: with the panel solver's data the turn drifts {min(rels_tp):+.0f}° to
  {max(rels_tp):+.0f}° off the waves' travel, with VERES's {min(rels_tv):+.0f}° to {max(rels_tv):+.0f}°: the lateral
  part is larger with the panel solver. Why (the balance of the surge drift against the lateral drift and the yaw
  moment over the circle) has not been analysed.
- The port turns in head seas are the starboard turns mirrored (the same figures, the drift's lateral part to the
  other side): the MMG model, the hull mesh and head seas are all port-starboard symmetric, so the paper's "similar
  tendency" holds here by construction;
  the paper's own port turns differ from its starboard ones (propeller and hull asymmetries of the real ship), which
  this model does not have.
- The first-order motions are reported, not fed back, and the MMG keeps its own roll restoring and damping
  ([live_coupling.md](live_coupling.md), "What comes from where"); the paper couples the seakeeping motions in
  4 DOF."""
    md = f"""## 5. The panel solver three ways, and the live coupling (issue #15)

`tools/scripts/s175_live_coupling.py` runs each case three ways in one `shipsim maneuver` run: the table model on
VERES (the cases of section 1), the table model on the panel solver's own database (`config/hydro/s175_panel.nc`,
820 hull panels) and the live coupling (`config/scenarios/s175_turning_35_<case>_panel.yaml`: the time-domain
Rankine panel solver on the loop's worker, the same mesh, blended with and falling back on that database;
[live_coupling.md](live_coupling.md)); besides the six starboard cases, the two head-sea port turns of the paper's
Fig. 6. Its JSON files (docs/img/live) are read here. τ band: the time the live run spent at τ = Uω_e/g within
0.05 of 1/4, where the solver has no answer and the loop ran on the table.

| seas | λ/L | way | speed at execute [m/s] | advance [L] | tactical diameter [L] | drift per turn [m] | [L] | drift direction [°] | drift − travel [°] | steady speed [m/s] | steady heel [°] | τ band |
|---|---|---|---|---|---|---|---|---|---|---|---|---|
{chr(10).join(rows)}

- {f1}
- {f2}
- {f3}
- {f5}
- {f6}
- {f4}
- {f7}

Trajectories (from the execute; VERES black, panel database red, live blue):

| | λ/L 0.7 | λ/L 1.0 | λ/L 1.2 |
|---|---|---|---|
| head | ![](img/live/s175_live_head_07.png) | ![](img/live/s175_live_head_10.png) | ![](img/live/s175_live_head_12.png) |
| beam | ![](img/live/s175_live_beam_07.png) | ![](img/live/s175_live_beam_10.png) | ![](img/live/s175_live_beam_12.png) |
| port, head | ![](img/live/s175_live_port_head_07.png) | ![](img/live/s175_live_port_head_10.png) | |

The wave pattern round the turning ship from the live run (head seas λ/L 0.7, the paper's Fig. 3): the
disturbance - diffracted and radiated waves - 30, 90 and 180 s after the execute time:

| 30 s | 90 s | 180 s |
|---|---|---|
| ![](img/live/s175_live_head_07_t30_waves.png) | ![](img/live/s175_live_head_07_t90_waves.png) | ![](img/live/s175_live_head_07_t180_waves.png) |

{prose}
"""
    return md


def main():
    os.makedirs(ARGS.work, exist_ok=True)
    os.makedirs(IMG, exist_ok=True)
    ship = Ship(os.path.join(ROOT, "config", "ships", "s175.yaml"))

    # --- turning: each case beside calm water, then all head / all beam cases on one plot each
    turns = {}
    for kind, code in CASES:
        name = f"s175_turning_35_{kind}_{code}"
        calm, case = maneuver([CALM, name], os.path.join(IMG, f"validation_turning_{kind}_{code}.svg"))
        turns[CALM], turns[name] = calm, case
    for kind in ("head", "beam"):
        maneuver([CALM] + [f"s175_turning_35_{kind}_{c}" for c in ("07", "10", "12")],
                 os.path.join(IMG, f"validation_turning_{kind}_all.svg"))
    calm = turns[CALM]
    L = calm["lpp_m"]

    # --- straight running
    runs = {n: straight(n) for n in STRAIGHT}
    u0 = calm["approach_speed_mps"]
    speed_plot(os.path.join(IMG, "validation_straight_speed.svg"),
               [("head seas (waves from ahead)", runs[STRAIGHT[0]], "#c03"),
                ("following seas (waves from astern)", runs[STRAIGHT[1]], "#06c")], u0)

    # --- the hand check of the head-sea speed loss
    n0 = calm["propeller_rps"]
    zeta_a = 0.5 * quantity(runs[STRAIGHT[0]]["waves"]["height"])
    lam_l = float(runs[STRAIGHT[0]]["waves"]["wavelength_ratio"])
    q = ship.drift_scale(zeta_a)
    n_hand = bisect(lambda n: ship.thrust(u0, n) - ship.resistance(u0), 0.05, 5.0)
    raw_u0 = SIGMA_X_HEAD_FN015 * q
    u_fixed = bisect(lambda u: ship.thrust(u, n0) - ship.resistance(u) - raw_u0, 0.3, 1.5 * u0)
    u_var = bisect(lambda u: ship.thrust(u, n0) - ship.resistance(u) - sigma_x_head(lam_l, u) * q, 0.3, 1.5 * u0)
    u_head = runs[STRAIGHT[0]]["u_end"]
    raw_sim = ship.thrust(u_head, n0) - ship.resistance(u_head)  # what the drift force must be at the settled speed
    u_follow_hand = bisect(lambda u: ship.thrust(u, n0) - ship.resistance(u) - SIGMA_X_FOLLOWING_FN015 * q, 0.3,
                           2.0 * u0)
    u_follow = runs[STRAIGHT[1]]["u_end"]

    # --- the turning table
    rows = []
    for kind, code in CASES:
        j = turns[f"s175_turning_35_{kind}_{code}"]
        w = j["waves"]
        travel = wrap360(w["direction_from_deg"] + 180)
        dd, ddir = j["drift_distance_m"], j["drift_direction_deg"]
        rows.append({
            "kind": kind, "code": code, "j": j, "lam": w["wavelength_ratio"], "T": w["period_s"],
            "travel": travel, "dd": dd, "ddir": ddir,
            "off": None if ddir is None else angle_diff(ddir, travel),
        })

    def row_text(r):
        j = r["j"]
        return (f"| {r['kind']} | {r['lam']:.1f} | {r['T']:.2f} | {j['execute_time_s']:.1f} | "
                f"{j['speed_at_execute_mps']:.2f} | {j['advance_m'] / L:.2f} | {j['tactical_diameter_m'] / L:.2f} | "
                f"{fmt_opt(r['dd'], '.0f')} | {fmt_opt(None if r['dd'] is None else r['dd'] / L, '.2f')} | "
                f"{fmt_opt(r['ddir'], '.0f')} | {r['travel']:.0f} | {fmt_opt(r['off'], '+.0f')} |")

    table = "\n".join(row_text(r) for r in rows)
    by = {(r["kind"], r["code"]): r for r in rows}

    def dd(kind, code):
        r = by[(kind, code)]
        return r["dd"] / L if r["dd"] is not None else float("nan")

    short_largest = {k: max(("07", "10", "12"), key=lambda c: dd(k, c)) for k in ("head", "beam")}
    ratio = {(k, c): dd(k, c) / dd(k, "12") for k in ("head", "beam") for c in ("07", "10")}
    db = turns["s175_turning_35_head_07"]["seakeeping_database"]
    db_rel = os.path.relpath(db, ROOT) if os.path.isabs(db) else db
    loss_pct = 100 * (1 - u_head / u0)
    offs = [abs(r["off"]) for r in rows if r["off"] is not None]
    down_wave = bool(offs) and max(offs) < 90
    shorter_more = all(dd(k, "07") > dd(k, "12") for k in ("head", "beam"))
    largest_L = max(dd(k, "07") for k in ("head", "beam"))
    same = all(abs(dd("head", c) / dd("beam", c) - 1) < 0.02 for c in ("07", "10", "12"))
    if same:
        same_text = ("**Head and beam seas give the same drift per turn, rotated by 90°**: between 360° and 720° of "
                     "heading change the turn is periodic in the waves' frame, and the displacement over one period "
                     "does not depend on where the period starts. The wave direction at the execute changes the first "
                     "turn only (the advance, the tactical diameter).")
    else:
        same_text = ("**Head and beam seas give different drifts per turn**: the turn between 360° and 720° is not yet "
                     "periodic in the waves' frame, so the wave direction at the execute still matters there.")
    if down_wave:
        drift_dir_text = (f"**The turning circle drifts down-wave**, as the paper's Figs. 4–6 show it: the drift "
                          f"direction lies within {max(offs):.0f}° of the direction the waves travel, with a lateral "
                          f"part (the signed \"drift − travel\" column).")
    else:
        drift_dir_text = (f"**The drift is not everywhere down-wave**: the drift direction departs by up to "
                          f"{max(offs) if offs else float('nan'):.0f}° from the direction the waves travel (the "
                          f"signed \"drift − travel\" column), where the paper's Figs. 4–6 show the circles carried "
                          f"down-wave.")
    if shorter_more:
        trend_text = (f"**Shorter waves drift the ship more**: the drift per turn is largest at λ/L "
                      f"{short_largest['head'][0]}.{short_largest['head'][1]} in head seas and at λ/L "
                      f"{short_largest['beam'][0]}.{short_largest['beam'][1]} in beam seas; λ/L 0.7 gives "
                      f"{ratio[('head', '07')]:.1f} (head) and {ratio[('beam', '07')]:.1f} (beam) times the drift of "
                      f"λ/L 1.2.")
    else:
        trend_text = (f"**The trend with wavelength is mixed**: λ/L 0.7 gives {ratio[('head', '07')]:.1f} (head) and "
                      f"{ratio[('beam', '07')]:.1f} (beam) times the drift of λ/L 1.2.")
    gain_pct = 100 * (u_follow / u0 - 1)

    md = f"""# Validation: the S-175 turning in regular waves, and straight running in waves

Generated by `tools/scripts/validation_report.py` from the simulator itself (`shipsim maneuver`, `shipsim run`); do
not edit by hand: rerun the script after a change of the ship data (`{ship.file}`), the hydrodynamic database
(`{db_rel}`) or the models. Every number and figure below comes from that run, but those of section 5, which come
from the run of `tools/scripts/s175_live_coupling.py` (45 minutes: the live panel coupling) that it reads.

What runs: the MMG 4-DOF maneuvering model of the S-175 (condition A; coefficients estimated, see
[ship_data.md](ship_data.md)) with the reduced-order seakeeping of `rt_core/seakeeping/reduced_order.h`: every step
the mean (second-order) drift force X_W, Y_W and moment N_W of the regular wave, interpolated in the VERES
strip-theory database at the ship's surge speed, its heading relative to the waves and the wave frequency, enters the
surge, sway and yaw equations (docs/seakeeping.md). The first-order motions (RAO superposition) are reported, not fed
back. This is the two-time-scale idea (Skejic & Faltinsen 2008) with tabulated drift, not the source paper's coupled
Rankine-panel computation (WISH), so the agreement sought is in kind, not in number.

## 1. The source paper's turning cases

Seo & Kim (IWWWFB 2011, `../shared/reference/source_paper.txt`, section 3) turn the S-175 at Fn 0.15 with rudder
±35° in calm water and in regular waves of H = 3.5 m (H/L = 0.02), λ/L = 0.7 and 1.0, head (χ = 180°) and beam
(χ = 90°) seas at the execute; the rudder starts when a wave trough passes midship. Here: the 35° starboard turn, λ/L
0.7, 1.0 and 1.2, head and beam (waves from starboard) seas, files `config/scenarios/s175_turning_35_{{head,beam}}_
{{07,10,12}}.yaml`. The ship starts heading north; head seas come from north (travel to 180°), beam seas from east
(travel to 270°). The propeller turns at the calm-water self-propulsion rate for Fn 0.15 ({n0:.4f} rps with the ship
file's propeller model; the paper's 1.42 rps belongs to its model propeller, whose open-water curve is not public)
through a 600 s straight approach, steered on the initial heading by a PID autopilot (`maneuver.approach_autopilot`:
without it the drift yaw moment turns the ship 25° off in beam seas before the execute; at λ/L 0.7 holding the
heading takes about 22° of rudder against the VERES drift moment, a further sign that those coefficients are large),
in which
the speed settles to its in-waves value, and the turn (`maneuver.execute: wave_trough_midship`, `execute_time: 600 s`:
the first trough at midship after it). Drift per turn (`drift_distance_m`, `drift_direction_deg` of `shipsim maneuver
--json`): the displacement between the positions at 360° and 720° of heading change after the execute, its direction
clockwise from north as a current's set.

Calm water (`{CALM}.yaml`): advance {calm['advance_m'] / L:.2f} L, tactical diameter
{calm['tactical_diameter_m'] / L:.2f} L, steady speed {calm['steady_speed_mps']:.2f} m/s, drift per turn
{calm['drift_distance_m']:.1f} m (the turn still settling: the baseline for the numbers below).

| seas | λ/L | T [s] | execute [s] | speed at execute [m/s] | advance [L] | tactical diameter [L] | drift per turn [m] | [L] | drift direction [°] | wave travel [°] | drift − travel [°] |
|---|---|---|---|---|---|---|---|---|---|---|---|
{table}

(In waves the "steady diameter" of the JSON is a circle fitted to a trochoid and means little; the advance and the
tactical diameter are measured from the execute, in the ship's axes at the execute.)

What the cases show:

- {drift_dir_text} The paper: "the turning trajectories are moved in both the horizontal and perpendicular directions
  with respect to wave progress direction" (after Ueno et al. 2003).
- {trend_text} The paper: "when wave length is short, the drift distance is large ... because lateral drift force
  and yaw drift moment become large in short wave length". The VERES tables agree in kind: beam-sea σY at Fn 0.15 is {SIGMA_Y_BEAM_FN015['07']},
  {SIGMA_Y_BEAM_FN015['10']} and {SIGMA_Y_BEAM_FN015['12']} at λ/L 0.7, 1.0, 1.2 (s175_reference.md 5.4). In a turn the ship
  sees every relative heading, so the beam-on part of each circle dominates the drift in head and beam cases alike.
- {same_text}
- **The approach is slower in head seas** (the added resistance at a constant propeller rate; section 2), so the
  execute starts at a lower speed than in calm water, and the advance shrinks.
- **Magnitude**: up to {largest_L:.1f} ship lengths per turn at λ/L 0.7. The paper itself finds its
  computed trajectories "more drift than those of experiment" and blames over- or under-estimated drift forces; here
  the VERES beam-sea drift is the likely cause (section 4). Experiments with drift distances or directions are NOT
  publicly available (s175_reference.md 3.1: Yasukawa & Nakayama's numbers not found), so this comparison with the
  paper's Figs. 4–6 is qualitative only: direction and trend, no numbers.

Each case beside the calm-water turn (from the execute, relative to the position there; north up):

| | λ/L 0.7 | λ/L 1.0 | λ/L 1.2 |
|---|---|---|---|
| head | ![](img/validation_turning_head_07.svg) | ![](img/validation_turning_head_10.svg) | ![](img/validation_turning_head_12.svg) |
| beam | ![](img/validation_turning_beam_07.svg) | ![](img/validation_turning_beam_10.svg) | ![](img/validation_turning_beam_12.svg) |

All head-sea cases, and all beam-sea cases, with the calm turn:

![head seas](img/validation_turning_head_all.svg)

![beam seas](img/validation_turning_beam_all.svg)

`tools/run` without arguments runs the calm turn and the head-sea λ/L 0.7 turn and writes both trajectories to
`out/s175_turning_35_calm_vs_head_07.svg`.

## 2. Straight running in head seas: the speed loss, checked by hand

`config/scenarios/s175_straight_head_10.yaml`: straight ahead at the calm-water self-propulsion rate n = {n0:.4f} rps,
regular head waves λ/L {lam_l:.1f}, H {2 * zeta_a:g} m, from the start. The speed falls from {u0:.3f} m/s to
**{u_head:.3f} m/s** (mean of the last 300 s of 2000 s), a loss of {loss_pct:.0f} %.

Hand check (surge balance at constant rps, the ship file's own numbers; `{ship.file}`):

- calm resistance from the MMG R'_0 = {ship.r0:g}: R_0(u) = ½ ρ L d u² R'_0 = {ship.resistance(u0) / 1e6:.3f} MN at
  {u0:.3f} m/s;
- thrust (1 − t_P) ρ n² D⁴ K_T(J), J = u (1 − w_P0)/(n D) (D {ship.D:g} m, t_P {ship.tp:g}, w_P0 {ship.wp:g}, K_T
  {ship.kt}); it balances R_0 at {u0:.3f} m/s for n = {n_hand:.4f} rps (the simulator: {n0:.4f} rps);
- added resistance R_aw = σX ρ g ζa² B²/L with ρ g ζa² B²/L = {q / 1e3:.1f} kN (ζa {zeta_a:g} m, B {ship.B:g} m, L
  {ship.L:g} m). At Fn 0.15, σX = {SIGMA_X_HEAD_FN015} (VERES, s175_reference.md 5.4) gives R_aw = {raw_u0 / 1e6:.3f} MN,
  {raw_u0 / ship.resistance(u0):.1f} times the calm resistance;
- holding that R_aw while the speed falls, thrust = R_0(u) + R_aw at u = {u_fixed:.2f} m/s. But σX falls with the speed
  (VERES, head seas, λ/L 1.0 interpolated between the 0.984 and 1.080 rows of s175_reference.md Table 5.3a: σX
  {sigma_x_head(lam_l, 0):.2f} at 0 kn, {sigma_x_head(lam_l, 10 * KNOT):.2f} at 10 kn, {sigma_x_head(lam_l, 15 * KNOT):.2f}
  at 15 kn); with σX(u) linear in speed between those, the balance gives **u = {u_var:.2f} m/s** (σX
  {sigma_x_head(lam_l, u_var):.2f} there).

The simulator's {u_head:.3f} m/s is {100 * (u_head / u_var - 1):+.0f} % from the hand value: the database has a 5 kn
node that the reference table leaves out and is interpolated in wave frequency where the hand check interpolates in
λ/L; at the simulated speed the surge balance needs R_aw = {raw_sim / 1e6:.3f} MN, σX = {raw_sim / q:.2f}. First-order
motions in the settled run: heave {runs[STRAIGHT[0]]['wave_heave_m']:.2f} m, pitch
{runs[STRAIGHT[0]]['wave_pitch_deg']:.2f}° (amplitudes; VERES at Fn 0.15: heave/ζa 0.803 → {0.803 * zeta_a:.2f} m,
pitch/(kζa) 0.820 → {math.degrees(0.820 * 2 * math.pi / (lam_l * ship.L) * zeta_a):.2f}°, at the higher speed).

A loss of {loss_pct:.0f} % of the speed in H = 3.5 m head seas at λ/L 1.0 is the VERES added resistance at its peak (λ/L ≈ 1,
the heave and pitch resonance) against a calm resistance that the estimated R'_0 puts at {ship.resistance(u0) / 1e6:.2f}
MN; s175_reference.md 5.4 notes the same ratio of about 2.6.

![u(t) in head and following seas](img/validation_straight_speed.svg)

## 3. Following seas

`config/scenarios/s175_straight_following_10.yaml`: the same, waves from astern. VERES's σX is **negative** there
(s175_reference.md 5.4: σX = {SIGMA_X_FOLLOWING_FN015} at λ/L 1.0, Fn 0.15; 5.3 notes: "in following and stern-quartering
seas it can be negative"): the mean drift pushes the ship ahead, a thrust of {-SIGMA_X_FOLLOWING_FN015 * q / 1e6:.3f} MN at
Fn 0.15. The simulated speed rises from {u0:.3f} m/s to **{u_follow:.3f} m/s** ({gain_pct:+.0f} %); the hand balance with
σX held at {SIGMA_X_FOLLOWING_FN015} gives {u_follow_hand:.2f} m/s. First-order motions: heave
{runs[STRAIGHT[1]]['wave_heave_m']:.2f} m, pitch {runs[STRAIGHT[1]]['wave_pitch_deg']:.2f}° (the encounter frequency is
low in following seas). A speed gain from a mean wave force in following seas is what the tables say; whether a real
S-175 gains that much is doubtful: strip theory's drift in following seas at low encounter frequency is the least
reliable part of the tables, and no measurement is available to check it.

## 4. The beam-sea drift: probably overestimated in short waves

A wall-sided hull reflecting short beam waves totally feels F_Y → ½ ρ g ζa² L_wl, σY → ½ (L/B)² = {SIGMA_Y_REFLECTION}
(s175_reference.md 5.6): an upper bound. VERES's zero-speed beam-sea σY exceeds it at λ/L 0.44–0.65 (28.9–31.3,
Table 5.3b) and reaches {SIGMA_Y_BEAM_FN015['07']} at λ/L 0.7 and Fn 0.15 (5.4), where a real hull reflects only part of
the wave. So the lateral drift force is probably too large in the short waves, and with it the drift of the λ/L 0.7
turns (and of λ/L 1.0, less so); the third-party SWAN tables of 5.5 give a beam σY of only about 2 at λ/L 0.72. The
drift per turn above is therefore an upper estimate, most so at λ/L 0.7. A panel solver's drift (the database source
is a scenario setting, `seakeeping.database`: a Capytaine or shipsim-panel file replaces VERES's where it has
drift) would be the check; the zero-speed Capytaine file in `config/hydro/` has no drift.

{live_section(L)}
## 6. What is not validated

- No measured drift of a turning S-175 in waves is available (s175_reference.md 3.1, 5.7): the turning cases are
  compared with the paper's descriptions only.
- The S-175 MMG coefficients are estimated (Son & Nomoto's SR108 values transcribed, Kijima's regression;
  [ship_data.md](ship_data.md)); so is the calm resistance that sets the speed loss.
- The drift is interpolated at the ship's surge speed and relative heading; the turn's drift angle, the yaw rate and
  the time-varying terms of the paper's formulation are not in the tables.
- The paper's port turns (Fig. 6) are run with the panel solver three ways (section 5), not in section 1.
"""
    open(os.path.join(ROOT, "docs", "validation.md"), "w").write(wrap_md(md))
    print(f"validation_report: wrote docs/validation.md and docs/img/validation_*.svg; head-sea speed {u_head:.3f} m/s "
          f"(hand {u_var:.2f}), following {u_follow:.3f} m/s")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shipsim", default=os.path.join(ROOT, "build", "bin", "shipsim"))
    ap.add_argument("--work", default=os.path.join(ROOT, "out", "validation"))
    ap.add_argument("--scenarios", default=SC, help="where the scenario files are (default config/scenarios)")
    ARGS = ap.parse_args()
    main()
