#!/usr/bin/env python3
"""The S-175's two hydrodynamic databases side by side: the panel solver's (config/hydro/s175_panel.nc, written by
`shipsim panel hydro-db`) and VERES strip theory's (config/hydro/s175_veres.nc, imported from the same .re1/.re2 as
../shared/data/s175_veres).

Reads the panel database's cases (config/hydro/s175_panel.nc.cases.jsonl, the values the .nc holds but for the two diverged following-sea
cases, NaN there, which are not drawn: the test tools_panel_hydro_db_test checks both) and VERES's text files (the readers of
tools/scripts/s175_panel_drift.py; VERES interpolated linearly in U to the panel database's speeds), and draws
docs/img/panel/s175_hydro_db_compare.svg: per speed, head-sea heave, pitch and sigma_x, beam-sea roll and sigma_y.
Conventions as tools/scripts/s175_panel_speed.py (sigma_x = -F_x / (rho g A^2 B^2 / L), sigma_y = F_y / (...);
rotations per kA).

Usage: tools/scripts/s175_hydro_db_compare.py [--cases config/hydro/s175_panel.nc.cases.jsonl]
Standard-library Python only.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import s175_panel_drift as zs  # noqa: E402
import s175_panel_speed as sp  # noqa: E402

RHO, G, L, B = 1025.0, 9.81, 175.0, 25.4


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", default=os.path.join(zs.ROOT, "config", "hydro", "s175_panel.nc.cases.jsonl"))
    a = ap.parse_args()
    cases = []
    with open(a.cases) as f:
        for line in f:
            try:
                cases.append(json.loads(line))
            except json.JSONDecodeError:
                pass  # an interrupted line
    speeds = sorted({c["speed_mps"] for c in cases})
    sf = RHO * G * B * B / L
    panels = []
    for u in speeds:
        fn = u / math.sqrt(G * L)
        for heading, keys in ((180, ("heave", "pitch", "sigma_x")), (90, ("roll", "sigma_y"))):
            rows = sorted((c for c in cases if c["speed_mps"] == u and c["heading_deg"] == heading),
                          key=lambda c: c["lambda_over_l"])
            if not rows:
                continue
            panel = []
            for c in rows:
                k = 2 * math.pi / (c["lambda_over_l"] * L)
                rao = [complex(*z) for z in c["rao"]]
                panel.append({"lambda_over_l": c["lambda_over_l"], "heave": abs(rao[2]), "roll": abs(rao[3]) / k,
                              "pitch": abs(rao[4]) / k, "sigma_x": -c["drift"][0] / sf, "sigma_y": c["drift"][1] / sf})
            veres, vlabel = sp.veres_at_speed(heading, u)
            veres = [v for v in veres if 0.4 <= v["lambda_over_l"] <= 1.7]
            for key in keys:
                panels.append({"title": f"Fn {fn:.2f}, heading {heading}: {key}", "xlabel": "lambda / L",
                               "ylabel": key if key.startswith("sigma") else
                               ("heave / A" if key == "heave" else f"{key} / (k A)"),
                               "series": [zs.series(panel, key, "panel database", zs.COLOURS["panel"], marker=True),
                                          zs.series(veres, key, vlabel, zs.COLOURS["veres"])]})
    out = os.path.join(zs.OUT, "s175_hydro_db_compare.svg")
    zs.svg_panels(out, "S-175: the panel solver's database against VERES's (config/hydro)", panels, cols=5, pw=330,
                  ph=260)
    print(f"s175_hydro_db_compare: wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
