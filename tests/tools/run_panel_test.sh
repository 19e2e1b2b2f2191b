#!/usr/bin/env bash
# `shipsim run` with the live panel coupling (docs/live_coupling.md) on the CI-size scenario
# tests/testdata/scenarios/s175_panel_small.yaml (the S-175 turning in head waves, a coarse mesh):
#  - deterministic runs are byte-identical, with and without worker jitter;
#  - until the panel solver's first usable answer the run is the table model's (--no-panel) to the bit, then it
#    departs; the weight fades in at 1 / blend_time and the degraded flag clears;
#  - the run's JSON reports the panel set-up; the telemetry the blend;
#  - a real-time run (paced at 4 x real time) couples too and reports its counters (no timing decides a pass);
#  - bad panel settings exit 2 naming the key;
#  - the factorised system is kept (a cache in the test's own directory): the first run builds and keeps it, the
#    next read it, with the same bits (the jittered run below is a cache hit, compared with the first).
# Usage: run_panel_test.sh SHIPSIM REPO_DIR
set -euo pipefail
bin=$1
root=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# One OpenBLAS thread for the set-up (the worker uses one anyway): its own threads are uninstrumented code whose spin
# waits ThreadSanitizer cannot see, so in the TSan pass every threaded kernel (the set-up's infinite-frequency added
# mass) showed as a race in dgemm_oncopy; our threads - the loop's, the worker's, the feeder's - are what is tested.
export OPENBLAS_NUM_THREADS=1
export SHIPSIM_CACHE_DIR="$tmp/cache"
sc="$root/tests/testdata/scenarios/s175_panel_small.yaml"
run() { "$bin" run "$sc" --no-dds --no-status "$@"; }

run --deterministic --speed max --trace "$tmp/a.csv" --telemetry "$tmp/a_tel.json" >"$tmp/a.json" 2>"$tmp/a.err" \
  || { cat "$tmp/a.err" >&2; fail "deterministic run"; }
run --deterministic --speed max --trace "$tmp/b.csv" --worker-jitter-ms 3 >/dev/null 2>&1 || fail "jittered run"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || fail "deterministic traces differ with worker jitter"
run --deterministic --speed max --trace "$tmp/t.csv" --no-panel >"$tmp/t.json" 2>/dev/null || fail "--no-panel run"
grep -q "panel solver: .* panels ready" "$tmp/a.err" || fail "no set-up progress on stderr"
grep -q "panel system: kept in the cache $tmp/cache/" "$tmp/a.err" || fail "the first run did not keep its system"
run --deterministic --speed max --duration 1 >"$tmp/c.json" 2>"$tmp/c.err" || fail "cached run"
grep -q "panel system: from the cache $tmp/cache/" "$tmp/c.err" || fail "the second run did not read the cache"
run --deterministic --speed max --duration 1 --no-panel-cache >"$tmp/n.json" 2>"$tmp/n.err" || fail "--no-panel-cache"
grep -q "cache" "$tmp/n.err" && fail "--no-panel-cache: the cache was used"
python3 - "$tmp" <<'PY' || fail "cache outcomes in the JSON"
import json, sys
d = sys.argv[1]
got = [json.load(open(f"{d}/{n}.json"))["panel"]["system_cache"] for n in "acn"]
assert got == ["miss", "hit", "off"], got
assert json.load(open(f"{d}/c.json"))["panel"]["system_cache_file"].startswith(f"{d}/cache/")
PY
python3 - "$tmp" <<'PY' || fail "coupled run"
import csv, json, sys
d = sys.argv[1]
a = list(csv.DictReader(open(f"{d}/a.csv")))
t = list(csv.DictReader(open(f"{d}/t.csv")))
assert len(a) == len(t) == 6001, (len(a), len(t))
for k in ["wave_x_n", "wave_y_n", "wave_k_nm", "wave_n_nm", "worker_weight", "flags"]:
    assert k in a[0], k
w = [float(r["worker_weight"]) for r in a]
first = next(i for i, x in enumerate(w) if x > 0)
# ramp 2 encounter periods (6.1 s each) + one window: the first usable answer near 18.3 s
assert 1700 < first < 1950, first
DEGRADED = 1 << 7
assert all(int(r["flags"]) & DEGRADED for r in a[1:first]), "degraded flag before the panel solver is usable"
assert not any(int(r["flags"]) & DEGRADED for r in a[first:]), "degraded flag after"
# the fade: 1 / blend_time (4 s) per second, 0.0025 per tick
assert abs(w[first] - 0.0025) < 1e-12 and abs(w[first + 200] - 0.5025) < 1e-9 and w[-1] == 1.0, (w[first], w[-1])
# until then the run is the table model's to the bit; then it departs. (The blended record holds the wave forces of
# its own tick's step, the additive one those computed after it for the next step: one row apart.)
cols = ["x_m", "y_m", "psi_deg", "u_mps", "v_mps", "r_degps", "phi_deg"]
for i in range(first):
    assert all(a[i][c] == t[i][c] for c in cols), ("differs before the panel solver", i)
    if i >= 1:
        assert all(a[i][c] == t[i - 1][c] for c in ["wave_x_n", "wave_y_n", "wave_n_nm"]), ("forces", i)
assert a[first]["x_m"] != t[first]["x_m"] or a[first + 1]["x_m"] != t[first + 1]["x_m"]
assert a[first]["wave_x_n"] != t[first - 1]["wave_x_n"]
assert abs(float(a[-1]["wave_x_n"]) - float(t[-1]["wave_x_n"])) > 1e3  # a different drift (N)
j = json.load(open(f"{d}/a.json"))
p = j["panel"]
assert p["restarts"] == 1 and p["panel_steps"] == 599 and p["deterministic_linear_algebra"] is True, p
assert p["body_panels"] > 0 and p["free_surface_panels"] > 0 and p["worker_weight"] == 1.0, p
assert "panel" not in json.load(open(f"{d}/t.json"))
tel = json.load(open(f"{d}/a_tel.json"))
assert tel["worker_coupling"] == "blend" and tel["worker_degradations"] == 0, tel
assert tel["worker_degraded_ticks"] == first - 1 and tel["worker_results"] == 599, tel
PY

# real time, paced at 4 x real time for 30 s of simulated time (about 8 s): the worker's answers are applied as they
# come; the counters are reported, whatever this machine's timing made of them
run --speed 4 --duration 30 --telemetry "$tmp/rt.json" >"$tmp/rt_out.json" 2>/dev/null || fail "real-time run"
python3 - "$tmp/rt.json" "$tmp/rt_out.json" <<'PY' || fail "real-time run's report"
import json, sys
tel, out = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert tel["mode"] == "real_time" and tel["worker_coupling"] == "blend", tel
for k in ["worker_results", "worker_late", "worker_degradations", "worker_degraded_ticks", "worker_weight"]:
    assert k in tel, k
assert tel["worker_results"] > 0 and out["panel"]["panel_steps"] > 0
print(f"  real time x4: {tel['worker_results']} results, {tel['worker_late']} late, weight {tel['worker_weight']:.3f}, "
      f"{tel['worker_degradations']} fallbacks, {out['panel']['restarts']} restarts")
PY

# `shipsim maneuver` on it (400 s: the turn past 180 deg). With the panel solver never ready (a ramp longer than the
# run) the live path - the fixed-rate loop with the worker - is the table path (RunManeuver) to the bit: the same CSV,
# the same indices. With it, the same JSON keys plus the panel's, and another drift.
long="$tmp/long.yaml"
sed "s|\.\./\.\./\.\./config/|$root/config/|; s|  duration: 60 s|  duration: 400 s|" "$sc" >"$long"
sed 's|ramp_periods: 2|ramp_periods: 100|' "$long" >"$tmp/never.yaml"
"$bin" maneuver "$tmp/never.yaml" --out "$tmp/m1" --json >"$tmp/m_never.json" 2>/dev/null || fail "maneuver (never ready)"
"$bin" maneuver "$tmp/never.yaml" --out "$tmp/m2" --json --no-panel >"$tmp/m_table.json" || fail "maneuver --no-panel"
cmp -s "$tmp/m1/never.csv" "$tmp/m2/never.csv" || fail "the live path with the panel solver never ready is not the table's"
"$bin" maneuver "$long" --out "$tmp/m3" --json --panel-snapshots 0,60 >"$tmp/m_live.json" 2>"$tmp/m_live.err" \
  || fail "maneuver (live)"
for t in 0 60; do
  for f in long_t${t}_waves.vtp long_t${t}_waves.png long_t${t}_waves_total.png; do
    [[ -s "$tmp/m3/$f" ]] || fail "no wave pattern $f"
  done
done
grep -q "live panel coupling: 100%" "$tmp/m_live.err" || fail "no progress"
python3 - "$tmp" <<'PY' || fail "maneuver reports"
import json, sys
d = sys.argv[1]
never, table, live = (json.load(open(f"{d}/m_{k}.json")) for k in ("never", "table", "live"))
assert never["seakeeping_mode"] == "live_panel" and table["seakeeping_mode"] == "table"
for k in table:
    if k not in ("seakeeping_mode", "scenario_file", "scenario"):
        assert never[k] == table[k], k
assert never["panel"]["worker_weight_at_end"] == 0.0
assert set(table) <= set(live), set(table) - set(live)
# the turn slows the ship into tau = U omega_e / g near 1/4 at about 130 s (tau 0.26, psi 71 deg) and keeps it there
# (0.23-0.28) to the end: the worker answers nothing there (kLiveCriticalTau) and the loop fades to the table once
p = live["panel"]
assert p["critical_tau_snapshots"] > 2000 and p["divergences"] == 0, p
assert p["worker_degradations"] == 1 and p["worker_weight_at_end"] == 0.0 and p["restarts"] >= 1, p
assert live["panel"]["wave_patterns"] == 2
for k in ("tactical_diameter_m", "advance_m", "transfer_m"):
    assert k in live, k
assert live["advance_m"] != table["advance_m"]
PY

# bad settings: exit 2, the key named
bad() {  # NAME SED-EXPRESSION EXPECTED-TEXT
  sed "$2" "$sc" >"$tmp/bad.yaml"
  sed -i "s|\.\./\.\./\.\./config/|$root/config/|" "$tmp/bad.yaml"
  set +e
  "$bin" run "$tmp/bad.yaml" --no-dds --no-status --deterministic --speed max --duration 1 >/dev/null 2>"$tmp/bad.err"
  local rc=$?
  set -e
  [[ $rc -eq 2 ]] || { cat "$tmp/bad.err" >&2; fail "$1: exit $rc, expected 2"; }
  grep -q "$3" "$tmp/bad.err" || { cat "$tmp/bad.err" >&2; fail "$1: no '$3' in the error"; }
}
bad "negative time step" 's|time_step: 0.1 s|time_step: -0.1 s|' "seakeeping.panel.time_step"
bad "unknown key" 's|    ramp_periods: 2|    ramp_periods: 2\n    panles: 3|' "seakeeping.panel.panles"
bad "calm initial sea" 's|  waves: {height: 3.5 m, wavelength_ratio: 0.7, direction: 0 deg}||' "regular wave"
bad "ramp of zero periods" 's|ramp_periods: 2|ramp_periods: 0|' "seakeeping.panel.ramp_periods"
set +e
"$bin" run "$sc" --no-dds --no-status --waves '{height: 2 m, period: 8 s, direction: 90 deg}' --duration 1 \
  >/dev/null 2>"$tmp/w.err"
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q -- "--no-panel" "$tmp/w.err" || fail "--waves with the panel solver: exit $rc"
echo "run_panel: passed"
