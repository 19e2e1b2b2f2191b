#!/usr/bin/env bash
# Benchmark (not a test; not registered with ctest): wake-up latency of shipsim's fixed-rate loop against cyclictest.
#
# For each rate (100 Hz and 1000 Hz) it runs `shipsim run` on a calm-water scenario and cyclictest AT THE SAME TIME,
# with the same interval, the same scheduling (SCHED_FIFO 80 + mlockall for both when permitted, normal scheduling
# for both otherwise) and the same pinning (neither pinned by default; --cpu N pins both measurement threads to N).
# Ours: wake_latency_us_* and tick_compute_us_* from `--telemetry`. cyclictest: p99 and max from its 1 us histogram.
# Prints a table and writes bench/results/loop_latency_<date>.json and .md. Figures only: no pass/fail.
# Method and results: docs/realtime.md, "Benchmark: wake-up latency against cyclictest".
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: bench/loop_latency.sh [--duration S | --quick] [--priority N] [--cpu N] [--rates "100 1000"] [--out DIR]
                             [--scenario FILE] [--tag NAME] [--shipsim-args "ARGS"]

  --duration S   seconds per rate, whole number (default 60; two rates -> about 2 min in all)
  --quick        10 s per rate (smoke run)
  --priority N   SCHED_FIFO priority for both programs (default 80); 0 = normal scheduling for both
  --cpu N        pin both measurement threads to CPU N (shipsim --cpu N, cyclictest -a N); default: neither pinned
  --rates LIST   loop rates in Hz (default "100 1000"); each must divide 1,000,000 us into a whole interval
  --out DIR      where results go (default bench/results)
  --scenario F   the scenario shipsim runs (default config/scenarios/s175_turning_35_calm.yaml)
  --tag NAME     results are named NAME_<date>_<time>.json/.md (default loop_latency)
  --shipsim-args "ARGS"  more arguments for `shipsim run` (e.g. "--no-dds"), split on spaces; recorded in the JSON
  --rss          sample shipsim's VmRSS and VmHWM (/proc/PID/status) every 10 s; the series goes into the JSON

Environment: SHIPSIM=path to the shipsim binary (default build/bin/shipsim; build it with
`ninja -C build shipsim`; this script does not build).
EOF
}

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${SHIPSIM:-$ROOT/build/bin/shipsim}
SCENARIO=$ROOT/config/scenarios/s175_turning_35_calm.yaml
duration=60
prio=80
cpu=""
rates="100 1000"
outdir=$ROOT/bench/results
quick=0
tag=loop_latency
extra=""
rss=0
HIST_MAX_US=100000   # cyclictest histogram range: 100 ms of 1 us bins (a ~47 ms max has been seen on this VM)

while (($#)); do
  case $1 in
    --duration) duration=${2:?}; shift 2 ;;
    --duration=*) duration=${1#*=}; shift ;;
    --quick) duration=10; quick=1; shift ;;
    --priority) prio=${2:?}; shift 2 ;;
    --cpu) cpu=${2:?}; shift 2 ;;
    --rates) rates=${2:?}; shift 2 ;;
    --out) outdir=${2:?}; shift 2 ;;
    --scenario) SCENARIO=$(realpath "${2:?}"); shift 2 ;;
    --tag) tag=${2:?}; shift 2 ;;
    --shipsim-args) extra=${2?}; shift 2 ;;
    --rss) rss=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "loop_latency.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[[ $duration =~ ^[1-9][0-9]*$ ]] || { echo "loop_latency.sh: --duration must be a whole number of seconds" >&2; exit 2; }
[[ $prio =~ ^[0-9]+$ ]] && ((prio <= 99)) || { echo "loop_latency.sh: --priority must be 0..99" >&2; exit 2; }
[[ -z $cpu || $cpu =~ ^[0-9]+$ ]] || { echo "loop_latency.sh: --cpu must be a CPU number" >&2; exit 2; }
[[ $tag =~ ^[A-Za-z0-9_-]+$ ]] || { echo "loop_latency.sh: --tag must be letters, digits, _ or -" >&2; exit 2; }
read -ra extra_args <<<"$extra"
for r in $rates; do
  [[ $r =~ ^[1-9][0-9]*$ ]] && ((1000000 % r == 0)) || { echo "loop_latency.sh: bad rate '$r'" >&2; exit 2; }
done

[[ -x $BIN ]] || { echo "loop_latency.sh: $BIN not found; build it first: ninja -C $ROOT/build shipsim" >&2; exit 1; }
[[ -f $SCENARIO ]] || { echo "loop_latency.sh: scenario $SCENARIO not found" >&2; exit 1; }
command -v python3 >/dev/null || { echo "loop_latency.sh: python3 is needed for the arithmetic" >&2; exit 1; }

# --- cyclictest (Debian package rt-tests; nothing else is downloaded) ---
if ! command -v cyclictest >/dev/null; then
  echo "== cyclictest missing: installing the Debian package rt-tests"
  if ((EUID == 0)); then SUDO=(); else SUDO=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${SUDO[@]}" apt-get install -y rt-tests || { "${SUDO[@]}" apt-get update && "${SUDO[@]}" apt-get install -y rt-tests; }
  command -v cyclictest >/dev/null || { echo "loop_latency.sh: cyclictest still missing after installing rt-tests" >&2; exit 1; }
fi

# --- scheduling: SCHED_FIFO for both, or for neither ---
rt_note=""
if ((prio > 0)); then
  if chrt -f "$prio" true 2>/dev/null; then
    rt_mode="SCHED_FIFO $prio + mlockall"
  else
    rt_note="SCHED_FIFO $prio refused on this machine (chrt -f $prio failed): both run with normal scheduling"
    echo "!! $rt_note"
    prio=0
  fi
fi
((prio > 0)) || rt_mode="normal scheduling (SCHED_OTHER), no mlockall"
ours_sched=() ct_sched=()
if ((prio > 0)); then ours_sched=(--rt-priority "$prio" --mlockall); ct_sched=(-p "$prio" -m); fi
ours_pin=() ct_pin=()
if [[ -n $cpu ]]; then ours_pin=(--cpu "$cpu"); ct_pin=(-a "$cpu"); pin_mode="both measurement threads pinned to CPU $cpu"
else pin_mode="neither pinned (the kernel places both)"; fi

work=$(mktemp -d "${TMPDIR:-/tmp}/loop_latency.XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'echo "interrupted" >&2; exit 130' INT TERM

stamp=$(date +%Y-%m-%d_%H%M%S)
nrates=$(wc -w <<<"$rates")
total=$(((duration + 3) * nrates))
echo "== loop_latency: rates [$rates] Hz, $duration s each (about $total s in all, done near $(date -d "+$total sec" +%H:%M:%S))"
echo "   scheduling: $rt_mode; pinning: $pin_mode"
echo "   shipsim: $BIN"
echo "   cyclictest: $(command -v cyclictest) ($(cyclictest --help 2>&1 | head -1))"

steal() { awk '/^cpu /{print $9}' /proc/stat; }   # steal time of all CPUs, USER_HZ ticks

i=0
for rate in $rates; do
  i=$((i + 1))
  iv=$((1000000 / rate))
  loops=$((rate * duration))
  d=$work/$rate
  mkdir -p "$d"
  echo "-- [$i/$nrates] $rate Hz (interval $iv us, $loops cycles): shipsim run + cyclictest side by side," \
       "expected $((duration + 2)) s, until about $(date -d "+$((duration + 2)) sec" +%H:%M:%S)"
  s0=$(steal)
  cut -d' ' -f1-3 /proc/loadavg >"$d/load.txt"   # load average before and after: the other work on the machine
  t0=$(date +%s.%N)
  "$BIN" run "$SCENARIO" --rate "$rate" --duration "$duration" --telemetry "$d/ours.json" --no-status \
    "${ours_sched[@]}" "${ours_pin[@]}" ${extra_args[@]+"${extra_args[@]}"} >"$d/ours.out" 2>"$d/ours.err" &
  spid=$!
  cyclictest -i "$iv" -l "$loops" -q -h "$HIST_MAX_US" --histfile="$d/ct.hist" \
    "${ct_sched[@]}" "${ct_pin[@]}" >"$d/ct.out" 2>"$d/ct.err" &
  cpid=$!
  pids=("$spid" "$cpid")
  : >"$d/rss.txt"
  if ((rss)); then
    # seconds since start, VmRSS and VmHWM in kB, every 10 s while shipsim runs
    ( while sleep 10; do
        st=$(awk '/^VmRSS:/{r=$2} /^VmHWM:/{h=$2} END{if (r) print r, h}' "/proc/$spid/status" 2>/dev/null) || break
        [[ -n $st ]] || break
        echo "$(python3 -c "print(round($(date +%s.%N) - $t0, 1))") $st"
      done >"$d/rss.txt" ) &
    rpid=$!
    pids+=("$rpid")
  fi
  # What the kernel actually gave each thread (class FF = SCHED_FIFO, TS = normal), seen 2 s in.
  sleep 2
  {
    echo "shipsim:"; ps -L -o tid=,cls=,rtprio=,psr=,comm= -p "$spid" 2>/dev/null || true
    echo "cyclictest:"; ps -L -o tid=,cls=,rtprio=,psr=,comm= -p "$cpid" 2>/dev/null || true
  } >"$d/threads.txt"
  src=0 crc=0
  wait "$spid" || src=$?
  wait "$cpid" || crc=$?
  if ((rss)); then kill "$rpid" 2>/dev/null || true; wait "$rpid" 2>/dev/null || true; fi
  pids=()
  t1=$(date +%s.%N)
  s1=$(steal)
  cut -d' ' -f1-3 /proc/loadavg >>"$d/load.txt"
  echo "$src $crc $t0 $t1 $s0 $s1" >"$d/meta.txt"
  if ((src != 0)); then echo "!! shipsim exited $src:"; sed 's/^/   /' "$d/ours.err" >&2; exit 1; fi
  if ((crc != 0)); then echo "!! cyclictest exited $crc:"; sed 's/^/   /' "$d/ct.err" >&2; exit 1; fi
  python3 -c "print(f'   done in {$t1 - $t0:.1f} s')"
done

mkdir -p "$outdir"
suffix=""
((quick)) && suffix="_quick"
json=$outdir/${tag}_${stamp}${suffix}.json
md=$outdir/${tag}_${stamp}${suffix}.md
echo "-- analysis (python3)"
python3 - "$work" "$json" "$md" "$duration" "$prio" "$rt_mode" "$rt_note" "$pin_mode" "$HIST_MAX_US" "$SCENARIO" \
  "$ROOT" "$extra" $rates <<'PY'
import json, math, os, platform, re, sys, datetime

work, json_path, md_path, duration, prio, rt_mode, rt_note, pin_mode, hist_max, scenario, root, extra = sys.argv[1:13]
rates = [int(r) for r in sys.argv[13:]]
duration, prio, hist_max = int(duration), int(prio), int(hist_max)
hz = os.sysconf("SC_CLK_TCK")


def ct_histogram(path):
    """cyclictest --histfile: lines 'BIN COUNT' (BIN in whole us, latency truncated to us), then '# ...' summary."""
    bins, summary = {}, {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^(\d+)\s+(\d+)\s*$", line)
            if m:
                if int(m.group(2)):
                    bins[int(m.group(1))] = int(m.group(2))
                continue
            m = re.match(r"^#\s*([A-Za-z ]+):\s*(\d+)", line)
            if m:
                summary[m.group(1).strip()] = int(m.group(2))
    return bins, summary


def ct_quantile(bins, overflows, mx, q):
    """Same rule as shipsim's LatencyHistogram::QuantileNs: the upper edge of the bin holding sample ceil(q*n),
    capped at the max. A 1 us bin k holds [k, k+1) us, so its upper edge is k+1."""
    n = sum(bins.values()) + overflows
    rank = max(1, math.ceil(q * n))
    seen = 0
    for k in sorted(bins):
        seen += bins[k]
        if seen >= rank:
            return float(min(k + 1, mx))
    return float(mx)  # in the overflow (>= histogram range): only the max is known


def ratio(a, b):
    return round(a / b, 3) if b > 0 else None


rows = []
for rate in rates:
    d = os.path.join(work, str(rate))
    ours = json.load(open(os.path.join(d, "ours.json")))
    bins, summ = ct_histogram(os.path.join(d, "ct.hist"))
    overflows = summ.get("Histogram Overflows", 0)
    ct_max = float(summ.get("Max Latencies", max(bins) if bins else 0))
    ct_n = sum(bins.values()) + overflows
    src, crc, t0, t1, s0, s1 = open(os.path.join(d, "meta.txt")).read().split()
    threads = open(os.path.join(d, "threads.txt")).read()
    ours_err = open(os.path.join(d, "ours.err")).read().strip()
    ct_err = open(os.path.join(d, "ct.err")).read().strip()
    ct_p50 = ct_quantile(bins, overflows, ct_max, 0.5)
    ct_p99 = ct_quantile(bins, overflows, ct_max, 0.99)
    ct_p999 = ct_quantile(bins, overflows, ct_max, 0.999)
    row = {
        "rate_hz": rate,
        "interval_us": 1_000_000 // rate,
        "ours": {
            "ticks": ours["ticks"],
            "overruns": ours["overruns"],
            "wake_latency_us_p50": ours["wake_latency_us_p50"],
            "wake_latency_us_p99": ours["wake_latency_us_p99"],
            "wake_latency_us_p999": ours["wake_latency_us_p999"],
            "wake_latency_us_max": ours["wake_latency_us_max"],
            "tick_compute_us_p50": ours["tick_compute_us_p50"],
            "tick_compute_us_p99": ours["tick_compute_us_p99"],
            "tick_compute_us_p999": ours["tick_compute_us_p999"],
            "tick_compute_us_max": ours["tick_compute_us_max"],
            "stderr": ours_err,
        },
        "cyclictest": {
            "cycles": ct_n,
            "histogram_overflows": overflows,
            "latency_us_min": summ.get("Min Latencies"),
            "latency_us_avg": summ.get("Avg Latencies"),
            "latency_us_p50": ct_p50,
            "latency_us_p99": ct_p99,
            "latency_us_p999": ct_p999,
            "latency_us_max": ct_max,
            "stderr": ct_err,
        },
        "ratio_p50": ratio(ours["wake_latency_us_p50"], ct_p50),
        "ratio_p99": ratio(ours["wake_latency_us_p99"], ct_p99),
        "ratio_max": ratio(ours["wake_latency_us_max"], ct_max),
        "wall_s": round(float(t1) - float(t0), 2),
        "steal_s_all_cpus": round((int(s1) - int(s0)) / hz, 2),
        "threads_seen": threads,
        "loadavg_before_after": open(os.path.join(d, "load.txt")).read().split("\n")[:2],
        "rss_kb": [[float(a), int(b), int(c)] for a, b, c in
                   (l.split() for l in open(os.path.join(d, "rss.txt")) if len(l.split()) == 3)],
    }
    rows.append(row)

result = {
    "benchmark": "bench/loop_latency.sh",
    "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
    "scenario": os.path.relpath(scenario, root),
    "shipsim_extra_args": extra,
    "duration_s_per_rate": duration,
    "scheduling": rt_mode,
    "scheduling_note": rt_note,
    "pinning": pin_mode,
    "cyclictest_histogram": f"1 us bins up to {hist_max} us; p50/p99/p999 = upper edge of the bin (k+1 us), capped at max",
    "ours_histogram": "log-linear, 16 sub-buckets per octave; p50/p99/p999 = upper edge of the bucket, capped at max",
    "goals_from_issue": {"ratio_p99_at_most": 1.2, "tick_compute_us_p99_at_most": 20},
    "machine": {
        "kernel": platform.release(),
        "kernel_version": platform.version(),
        "cpus": os.cpu_count(),
        "preempt_rt": os.path.exists("/sys/kernel/realtime") and open("/sys/kernel/realtime").read().strip() == "1",
        "clocksource": open("/sys/devices/system/clocksource/clocksource0/current_clocksource").read().strip()
        if os.path.exists("/sys/devices/system/clocksource/clocksource0/current_clocksource") else None,
    },
    "rates": rows,
}
os.makedirs(os.path.dirname(json_path), exist_ok=True)
with open(json_path, "w") as f:
    json.dump(result, f, indent=2)
    f.write("\n")


def fmt(x):
    if x is None:
        return "n/a"
    return f"{x:.1f}" if abs(x) < 1000 else f"{x:,.0f}"


head = ("| rate | ours wake p50 [us] | cyclictest p50 [us] | ratio p50 | ours wake p99 [us] | ours wake max [us] | cyclictest p99 [us] | cyclictest max [us] "
        "| ratio p99 | ratio max | tick compute p50 [us] | tick compute p99 [us] | overruns |")
sep = "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
lines = [head, sep]
for r in rows:
    o, c = r["ours"], r["cyclictest"]
    rp = "n/a" if r["ratio_p99"] is None else f"{r['ratio_p99']:.2f}"
    rm = "n/a" if r["ratio_max"] is None else f"{r['ratio_max']:.2f}"
    r50 = "n/a" if r["ratio_p50"] is None else f"{r['ratio_p50']:.2f}"
    lines.append(f"| {r['rate_hz']} Hz | {fmt(o['wake_latency_us_p50'])} | {fmt(c['latency_us_p50'])} | {r50} "
                 f"| {fmt(o['wake_latency_us_p99'])} | {fmt(o['wake_latency_us_max'])} "
                 f"| {fmt(c['latency_us_p99'])} | {fmt(c['latency_us_max'])} | {rp} | {rm} "
                 f"| {o['tick_compute_us_p50']:.2f} | {o['tick_compute_us_p99']:.2f} "
                 f"| {o['overruns']} / {o['ticks']} ticks |")
notes = [
    "",
    f"{result['date']}, {result['scenario']}{' ' + extra if extra else ''}, {duration} s per rate, {rt_mode}; {pin_mode}; "
    f"kernel {result['machine']['kernel']}, {result['machine']['cpus']} CPUs.",
]
if rt_note:
    notes.append(f"**{rt_note}.**")
for r in rows:
    o, c = r["ours"], r["cyclictest"]
    notes.append(f"{r['rate_hz']} Hz: p50 ours {fmt(o['wake_latency_us_p50'])} us / cyclictest {fmt(c['latency_us_p50'])} us; "
                 f"p99.9 ours {fmt(o['wake_latency_us_p999'])} us / cyclictest {fmt(c['latency_us_p999'])} us; "
                 f"cyclictest {c['cycles']} cycles, {c['histogram_overflows']} beyond {hist_max} us; "
                 f"steal time during the phase {r['steal_s_all_cpus']} s (all CPUs); load average before / after "
                 f"{' / '.join(r['loadavg_before_after'])}.")
    if r["rss_kb"]:
        first, last = r["rss_kb"][0], r["rss_kb"][-1]
        notes.append(f"{r['rate_hz']} Hz shipsim memory: VmRSS {first[1]} kB at {first[0]} s, {last[1]} kB at "
                     f"{last[0]} s (max {max(x[1] for x in r['rss_kb'])} kB); VmHWM {last[2]} kB at the end.")
    for who, err in (("shipsim", o["stderr"]), ("cyclictest", c["stderr"])):
        if err:
            notes.append(f"{r['rate_hz']} Hz {who} stderr: `{' | '.join(err.splitlines())}`")
notes.append("Goals (no pass/fail here): ratio p99 <= 1.2; tick compute p99 <= 20 us.")
md = "\n".join(lines + notes) + "\n"
with open(md_path, "w") as f:
    f.write(md)
print()
print(md)
for r in rows:
    print(f"threads seen 2 s into the {r['rate_hz']} Hz phase (tid class rtprio cpu name):")
    print("  " + r["threads_seen"].strip().replace("\n", "\n  "))
print(f"wrote {os.path.relpath(json_path, root)} and {os.path.relpath(md_path, root)}")
PY
