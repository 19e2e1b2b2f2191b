#!/usr/bin/env python3
"""The source paper's six S-175 turning cases three ways (issue #15, part 2; docs/live_coupling.md):

  table, VERES         config/scenarios/s175_turning_35_{head,beam}_{07,10,12}.yaml (the VERES database)
  table, panel solver  the same with config/hydro/s175_panel.nc (the panel solver's own database, 820 hull panels)
  live panel coupling  config/scenarios/s175_turning_35_{head,beam}_{07,10,12}_panel.yaml (the same mesh, live;
                       its table fallback, where the solver has no answer, is the panel database too)

Each case is one `shipsim maneuver A B C --compare-plot` run: the three trajectories on one figure from the execute
(docs/img/live/s175_live_<case>.svg and .png), a JSON of the three reports' figures
(docs/img/live/s175_live_<case>.json) and the live run's wave pattern round the ship 30, 90 and 180 s after the
execute time (s175_live_<case>_t<T>_waves.png, the paper's Fig. 3). Besides the paper's six starboard cases, the
head-sea ones turned to port (port_head_07, port_head_10: the paper's Fig. 6), their scenario files written from the
starboard ones with `direction: port`. Cases already in docs/img/live are not rerun unless --rerun. Two cases run at
a time (the live solve is one thread; a case takes about 11 minutes here). Prints the summary table of the docs.

Usage: tools/scripts/s175_live_coupling.py [--shipsim build/bin/shipsim] [--cases head_07,beam_10] [--rerun]
"""
import argparse
import concurrent.futures
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SC = os.path.join(ROOT, "config", "scenarios")
OUT = os.path.join(ROOT, "docs", "img", "live")
CASES = [f"{k}_{c}" for k in ("head", "beam") for c in ("07", "10", "12")] + ["port_head_07", "port_head_10"]
# the wave pattern round the turning ship (the paper's Fig. 3) at these times [s] after the execute time
SNAPSHOTS_S = [30, 90, 180]
KEYS = ["speed_at_execute_mps", "advance_m", "transfer_m", "tactical_diameter_m", "steady_diameter_m",
        "steady_speed_mps", "drift_angle_deg", "steady_heel_deg", "max_heel_deg", "drift_distance_m",
        "drift_direction_deg", "execute_time_s"]


def scenario(case, tmp, suffix="", panel_table=False):
    """A case's scenario file: as shipped, or (port_ cases) the starboard one turned to port, or (panel_table) with
    the panel solver's database instead of VERES's; rewritten ones in tmp with their paths made absolute."""
    port = case.startswith("port_")
    base = case[len("port_"):] if port else case
    path = os.path.join(SC, f"s175_turning_35_{base}{suffix}.yaml")
    if not port and not panel_table:
        return path
    src = open(path).read()
    name = f"s175_turning_35_{base}{suffix}"
    # the table cases are on VERES, the live cases' fallback on the panel database
    shipped_db = "s175_panel.nc" if suffix == "_panel" else "s175_veres.nc"
    assert f"  name: {name}" in src and f"database: ../hydro/{shipped_db}" in src, case
    new_name = f"s175_turning_35_{case}{suffix}" + ("_panel_table" if panel_table else "")
    s = src.replace(f"  name: {name} ", f"  name: {new_name} ", 1)
    if port:
        assert "  direction: starboard\n" in s, case
        s = s.replace("  direction: starboard\n", "  direction: port\n", 1)
    db = "s175_panel.nc" if panel_table else shipped_db
    s = s.replace(f"database: ../hydro/{shipped_db}", f"database: {ROOT}/config/hydro/{db}", 1)
    s = s.replace("ship: ../ships/", f"ship: {ROOT}/config/ships/", 1)
    out = os.path.join(tmp, f"{new_name}.yaml")
    open(out, "w").write(s)
    return out


def run_case(shipsim, case):
    with tempfile.TemporaryDirectory() as tmp:
        files = [scenario(case, tmp), scenario(case, tmp, panel_table=True), scenario(case, tmp, "_panel")]
        svg = os.path.join(OUT, f"s175_live_{case}.svg")
        cmd = [shipsim, "maneuver", *files, "--out", tmp, "--json", "--compare-plot", f"{svg},{svg[:-4]}.png",
               "--panel-snapshots", ",".join(str(t) for t in SNAPSHOTS_S)]
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"s175_live_coupling: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr[-3000:]}")
        reports = json.loads(r.stdout)
        for f in sorted(os.listdir(tmp)):  # the wave patterns of the live run
            if f.endswith("_waves.png"):
                t = f.rsplit("_t", 1)[1][:-len("_waves.png")]
                shutil.copy(os.path.join(tmp, f), os.path.join(OUT, f"s175_live_{case}_t{t}_waves.png"))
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
            label_case = c.replace("port_", "port, ").replace("_", " λ/L ")
            label_case = label_case.replace("07", "0.7").replace("10", "1.0").replace("12", "1.2")
            print(f"| {label_case} "
                  f"| {label} | {fmt(r['speed_at_execute_mps'], '{:.2f}')} m/s | {fmt(r['advance_m'])} m "
                  f"| {fmt(r['tactical_diameter_m'])} m | {fmt(r['steady_diameter_m'])} m "
                  f"| {fmt(r['drift_angle_deg'], '{:.1f}')}° | {fmt(r['steady_heel_deg'], '{:.2f}')}° "
                  f"| {fmt(r['drift_distance_m'])} m | {fmt(r['drift_direction_deg'])}° |")


if __name__ == "__main__":
    main()
