#!/usr/bin/env bash
# The live panel worker's faults in the whole simulator (issue #16 section 4; docs/loop.md "Faults"): `shipsim run`
# on the CI-size S-175 live scenario (tests/testdata/scenarios/s175_panel_small.yaml), in a private network namespace
# with the DDS bridge on. The faults:
#  - the live solver diverging by itself: the coarse mesh's solution in the lambda/L 0.7 head-sea turn grows
#    beyond first order at about 1,385 s (the same bits on every CPU: deterministic linear algebra); the worker drops
#    it and restarts, the loop runs on the table meanwhile;
#  - returning NaN, diverging (a runaway answer), throwing, stalling: laid over the real solver's answers with
#    --worker-fault (tools/session/worker_faults.h).
# In every case: the schedule on simulated time (one trace row per tick, t = k dt), the state finite, the fault
# counted in the run's JSON and in the last SimStatus (key for key), and the outputs written. Exact counts
# in deterministic mode; the real-time stall only by what does not depend on this machine's timing.
# Exit 77 (skip) when no namespace can be made.
# Usage: tests/tools/worker_fault_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$(cd "$2" && pwd)
source "$(dirname "$0")/../netns.sh"
in_private_netns worker_fault "$0" "$@"
source "$(dirname "$0")/../scratch.sh"
scratch_dir "*.err"
export OPENBLAS_NUM_THREADS=1
export SHIPSIM_CACHE_DIR="$tmp/cache"
src="$root/tests/testdata/scenarios/s175_panel_small.yaml"
sed -e "s|\.\./\.\./\.\./config/|$root/config/|" -e "s|  duration: 60 s|  duration: 1420 s|" \
    -e "s|hydro/s175_veres.nc|hydro/s175_panel.nc|" "$src" >"$tmp/long.yaml"
grep -q "duration: 1420 s" "$tmp/long.yaml" || fail "the long scenario was not made"

# run NAME [ARGS...]: shipsim run with a trace, JSON to NAME.json
run() {
  local name=$1
  shift
  "$bin" run "$@" --no-status --trace "$tmp/$name.csv" >"$tmp/$name.json" 2>"$tmp/$name.err" || fail "$name: exit $?"
}
# with a dds-echo of SimStatus for the run's whole length
run_dds() {
  local name=$1
  shift
  "$bin" dds-echo sim_status --timeout 60 >"$tmp/$name.status.jsonl" 2>"$tmp/$name.echo.err" &
  local echo_pid=$!
  pids+=("$echo_pid")
  sleep 0.5
  run "$name" "$@"
  sleep 0.5
  kill "$echo_pid" 2>/dev/null || true
  wait "$echo_pid" 2>/dev/null || true
}

run_dds diverged "$tmp/long.yaml" --deterministic --speed max
run_dds throw "$src" --deterministic --speed 20 --duration 70 --worker-fault throw@30:8
# paced (20 x real time: 3 s a run) so that the witness sees SimStatus during the run, not only the last one
run_dds nan "$src" --deterministic --speed 20 --worker-fault nan@30:5
run_dds runaway "$src" --deterministic --speed 20 --worker-fault diverge@30
run_dds plain "$src" --deterministic --speed 20
run_dds stall_det "$src" --deterministic --speed 20 --worker-fault stall@30:2
run_dds stall_rt "$src" --speed 4 --duration 50 --worker-fault stall@20:3

python3 - "$tmp" <<'PY' || fail "checks"
import csv, json, math, sys
d = sys.argv[1]
REJECTED, STALLED, DEGRADED = 1 << 5, 1 << 6, 1 << 7

def load(name, ticks):
    r = json.load(open(f"{d}/{name}.json"))
    rows = list(csv.DictReader(open(f"{d}/{name}.csv")))
    assert r["ticks"] == ticks and len(rows) == ticks + 1, (name, r["ticks"], len(rows))
    for k, row in enumerate(rows):
        assert int(row["tick"]) == k and abs(float(row["t_s"]) - 0.01 * k) < 1e-9, (name, k)
        assert all(math.isfinite(float(v)) for key, v in row.items() if key != "flags"), (name, k)
    assert all(math.isfinite(v) for v in r["final_state"].values() if isinstance(v, float)), name
    return r, rows

def last_status(name):
    st = [json.loads(line) for line in open(f"{d}/{name}.status.jsonl") if line.startswith("{")]
    st = [s.get("data", s) for s in st]
    assert st, f"{name}: no SimStatus"
    return max(st, key=lambda s: s["sim_time_s"])

# the last SimStatus (the bridge's, when it stops) carries the run's final counters: the JSON's, key for key
def agrees(name, r):
    s, w = last_status(name), r["worker"]
    assert s["sim_time_s"] == r["final_state"]["t_s"], (name, s["sim_time_s"])
    for k in ("results", "late", "rejected_nonfinite", "rejected_implausible", "exceptions", "stalls", "not_ready",
              "restarts", "diverged", "degradations", "degraded_ticks", "weight"):
        assert s["worker_" + k] == w[k], (name, k, s["worker_" + k], w[k])
    return s

# the live solver's own divergence: dropped by the worker, counted by the loop, in SimStatus
r, rows = load("diverged", 142000)
w, p = r["worker"], r["panel"]
assert w["diverged"] == p["divergences"] >= 1, (w, p["divergences"])
assert w["restarts"] == p["restarts"] >= 2 + w["diverged"], w  # the start, the tau band's exit, each divergence
assert w["rejected_nonfinite"] + w["rejected_implausible"] + w["exceptions"] == 0, w  # nothing absurd reached the loop
assert w["weight"] == 1.0, w  # live again at the end
late = [float(x["worker_weight"]) for x in rows if float(x["t_s"]) > 1300]
assert min(late) == 0.0, "the loop ran on the table while the solver restarted"
s = agrees("diverged", r)
assert s["sim_time_s"] == 1420, s
print(f"  diverged: {w['diverged']} divergence(s) of the live solver, {w['restarts']} restarts, "
      f"{w['degradations']} fallbacks to the table; SimStatus at {s['sim_time_s']} s agrees")

# throw@30:8: 80 answers lost; the 8 s gap restarts the solver; back by 70 s; SimStatus
r, rows = load("throw", 7000)
w = r["worker"]
inj = w["injected_faults"][0]
assert inj["injected"] == 80 and w["exceptions"] == 80, w
assert w["restarts"] == 2 and w["weight"] == 1.0, w
assert all(int(x["flags"]) & REJECTED for x in rows if 30.2 <= float(x["t_s"]) < 38.0), "rejected from 30 s"
assert not int(rows[-1]["flags"]) & (REJECTED | DEGRADED), rows[-1]["flags"]
agrees("throw", r)
print(f"  throw@30:8: 80 exceptions, 2 restarts (the 8 s gap), live again; SimStatus agrees")

# nan@30:5: 50 answers rejected whole, the solver's own history untouched (no restart), live again
r, rows = load("nan", 6000)
w = r["worker"]
assert w["injected_faults"][0]["injected"] == 50 and w["rejected_nonfinite"] == 50, w
assert w["restarts"] == 1 and w["weight"] == 1.0, w
agrees("nan", r)
print("  nan@30:5: 50 answers rejected as non-finite, live again")

# diverge@30: applied until the bound, then rejected; the share dropped at once, not faded: the ship barely feels it
r, rows = load("runaway", 6000)
w = r["worker"]
n = w["injected_faults"][0]["injected"]
# the roll bound W GM sin 30 deg (1.2e8 N m for the S-175) rejects first: K = 1e5 x 4^k passes for k <= 5, so 6
# runaway answers are applied; the last of the 301 laid over (the request at 60 s) is never taken
applied = n - 1 - w["rejected_implausible"]
assert n == 301 and applied == 6, (n, w)
assert w["weight"] == 0.0, w
agrees("runaway", r)
heel = max(abs(float(x["phi_deg"])) for x in rows)
r0, rows0 = load("plain", 6000)
heel0 = max(abs(float(x["phi_deg"])) for x in rows0)
assert heel < heel0 + 5, (heel, heel0)
print(f"  diverge@30: {applied} runaway answers applied, {w['rejected_implausible']} rejected; "
      f"largest heel {heel:.1f} deg (unfaulted {heel0:.1f})")

# a deterministic stall is waited for: nothing changes, to the byte
assert open(f"{d}/stall_det.csv").read() == open(f"{d}/plain.csv").read(), "a deterministic stall changed the trace"
r, _ = load("stall_det", 6000)
assert r["worker"]["injected_faults"][0]["injected"] == 1 and r["worker"]["stalls"] == 0, r["worker"]
agrees("stall_det", r)
print("  stall@30:2 deterministic: waited for, the trace byte for byte the unfaulted run's")

# a real-time stall: the loop goes on without the worker, counts one stall, takes the answer late
r, rows = load("stall_rt", 5000)
w = r["worker"]
# the injected stall is one; the count is at least one (the worker thread descheduled for a quarter of a second of
# wall time on a loaded machine would be a stall of its own, and rightly counted)
assert w["injected_faults"][0]["injected"] == 1 and w["stalls"] >= 1 and w["late"] >= 1, w
assert w["busy_skips"] > 0, w
agrees("stall_rt", r)
# the injected stall's run of stalled ticks: the one that starts a second of simulated time after the request at
# 20 s was due (another, of the machine's own, may come and go elsewhere)
runs, start = [], None
for k, x in enumerate(rows):
    on = bool(int(x["flags"]) & STALLED)
    if on and start is None:
        start = k
    if not on and start is not None:
        runs.append((start, k - 1))
        start = None
if start is not None:
    runs.append((start, len(rows) - 1))
mine = [(a, b) for a, b in runs if 20.0 <= float(rows[a]["t_s"]) < 23.0]
assert len(mine) == 1, [(rows[a]["t_s"], rows[b]["t_s"]) for a, b in runs]
a, b = mine[0]
assert float(rows[b]["t_s"]) - float(rows[a]["t_s"]) > 3, "a 3 s wall stall at 4x real time lasts seconds"
assert all(int(x["flags"]) & DEGRADED for x in rows[a:b + 1]), "on the table through the stall"
print(f"  stall@20:3 real time: {w['stalls']} stall(s), {w['busy_skips']} requests skipped, stalled "
      f"{float(rows[a]['t_s']):.2f}-{float(rows[b]['t_s']):.2f} s of simulated time, {w['restarts']} restarts")
PY
# bad specs: exit 2, the spec named, nothing run
for bad in "bogus@3" "nan" "stall@3" "throw@-1" "nan@3:0"; do
  rc=0
  "$bin" run "$src" --no-dds --no-status --worker-fault "$bad" >"$tmp/bad.out" 2>"$tmp/bad.txt" || rc=$?
  [[ $rc == 2 ]] || fail "--worker-fault $bad: exit $rc, not 2"
  grep -qF -- "--worker-fault '$bad'" "$tmp/bad.txt" || fail "--worker-fault $bad: not named: $(cat "$tmp/bad.txt")"
  [[ ! -s $tmp/bad.out ]] || fail "--worker-fault $bad: a run's output"
done
rc=0
"$bin" run "$src" --no-panel --no-dds --no-status --worker-fault nan@3 >/dev/null 2>"$tmp/bad.txt" || rc=$?
[[ $rc == 2 ]] && grep -q "no seakeeping worker" "$tmp/bad.txt" || fail "--worker-fault without a worker: exit $rc"
echo "worker_fault: ok"
