#!/usr/bin/env python3
"""The source paper's six S-175 turning cases three ways (issue #15, part 2; docs/live_coupling.md):

  table, VERES         config/scenarios/s175_turning_35_{head,beam}_{07,10,12}.yaml (the VERES database)
  table, panel solver  the same with config/hydro/s175_panel.nc (the panel solver's own database, 820 hull panels)
  live panel coupling  config/scenarios/s175_turning_35_{head,beam}_{07,10,12}_panel.yaml (the same mesh, live)

Each case is one `shipsim maneuver A B C --compare-plot` run: the three trajectories on one figure from the execute
(docs/img/live/s175_live_<case>.svg and .png) and a JSON of the three reports' figures
(docs/img/live/s175_live_<case>.json). Cases already in docs/img/live are not rerun unless --rerun. Two cases run at
a time (the live solve is one thread; a case takes about 5 minutes here). Prints the summary table of the docs.

Usage: tools/scripts/s175_live_coupling.py [--shipsim build/bin/shipsim] [--cases head_07,beam_10] [--rerun]
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SC = os.path.join(ROOT, "config", "scenarios")
OUT = os.path.join(ROOT, "docs", "img", "live")
CASES = [f"{k}_{c}" for k in ("head", "beam") for c in ("07", "10", "12")]
KEYS = ["speed_at_execute_mps", "advance_m", "transfer_m", "tactical_diameter_m", "steady_diameter_m",
        "steady_speed_mps", "drift_angle_deg", "steady_heel_deg", "max_heel_deg", "drift_distance_m",
        "drift_direction_deg", "execute_time_s"]


def panel_table_scenario(case, tmp):
    """The VERES case with the panel solver's database instead, paths made absolute."""
    src = open(os.path.join(SC, f"s175_turning_35_{case}.yaml")).read()
    name = f"s175_turning_35_{case}"
    assert f"  name: {name}" in src and "database: ../hydro/s175_veres.nc" in src, case
    s = src.replace(f"  name: {name} ", f"  name: {name}_panel_table ", 1)
    s = s.replace("database: ../hydro/s175_veres.nc", f"database: {ROOT}/config/hydro/s175_panel.nc", 1)
    s = s.replace("ship: ../ships/", f"ship: {ROOT}/config/ships/", 1)
    path = os.path.join(tmp, f"{name}_panel_table.yaml")
    open(path, "w").write(s)
    return path


def run_case(shipsim, case):
    with tempfile.TemporaryDirectory() as tmp:
        files = [os.path.join(SC, f"s175_turning_35_{case}.yaml"), panel_table_scenario(case, tmp),
                 os.path.join(SC, f"s175_turning_35_{case}_panel.yaml")]
        svg = os.path.join(OUT, f"s175_live_{case}.svg")
        cmd = [shipsim, "maneuver", *files, "--out", tmp, "--json", "--compare-plot", svg]
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"s175_live_coupling: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr[-3000:]}")
        reports = json.loads(r.stdout)
        subprocess.run([shipsim, "maneuver", *files, "--out", tmp, "--compare-plot", svg[:-4] + ".png"], cwd=ROOT,
                       capture_output=True, text=True, check=True)
    ways = ["table_veres", "table_panel", "live_panel"]
    out = {"case": case, "source": "tools/scripts/s175_live_coupling.py"}
    for way, rep in zip(ways, reports):
        out[way] = {k: rep.get(k) for k in KEYS}
        out[way]["seakeeping_mode"] = rep["seakeeping_mode"]
        out[way]["seakeeping_database"] = os.path.relpath(rep["seakeeping_database"], ROOT)
        if "panel" in rep:
            out[way]["panel"] = rep["panel"]
    json.dump(out, open(os.path.join(OUT, f"s175_live_{case}.json"), "w"), indent=1)
    return out


def fmt(v, f="{:.0f}"):
    return "-" if v is None else f.format(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shipsim", default=os.path.join(ROOT, "build", "bin", "shipsim"))
    ap.add_argument("--cases", default=",".join(CASES))
    ap.add_argument("--rerun", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    cases = a.cases.split(",")
    todo = [c for c in cases if a.rerun or not os.path.exists(os.path.join(OUT, f"s175_live_{c}.json"))]
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for case in pool.map(lambda c: run_case(a.shipsim, c), todo):
            print(f"s175_live_coupling: {case['case']} done", file=sys.stderr)
    print("| case | way | speed at execute | advance | tactical D | steady D | drift angle | steady heel |"
          " drift per turn | its direction |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for c in cases:
        d = json.load(open(os.path.join(OUT, f"s175_live_{c}.json")))
        for way, label in (("table_veres", "table, VERES"), ("table_panel", "table, panel database"),
                           ("live_panel", "live panel coupling")):
            r = d[way]
            print(f"| {c.replace('_', ' λ/L ').replace('07', '0.7').replace('10', '1.0').replace('12', '1.2')} "
                  f"| {label} | {fmt(r['speed_at_execute_mps'], '{:.2f}')} m/s | {fmt(r['advance_m'])} m "
                  f"| {fmt(r['tactical_diameter_m'])} m | {fmt(r['steady_diameter_m'])} m "
                  f"| {fmt(r['drift_angle_deg'], '{:.1f}')}° | {fmt(r['steady_heel_deg'], '{:.2f}')}° "
                  f"| {fmt(r['drift_distance_m'])} m | {fmt(r['drift_direction_deg'])}° |")


if __name__ == "__main__":
    main()
