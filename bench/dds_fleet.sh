#!/usr/bin/env bash
# Benchmark (not a test; not registered with ctest): the DDS load of an N-ship exercise (default 20) on this
# machine, in its own network namespace holding only lo (nothing leaves the machine), on config/dds/exercise.xml
# (SHIPSIM_DDS_INTERFACE=lo, multicast on lo) as a multi-machine exercise would use it.
#
#  - 1 real simulator, `shipsim run config/scenarios/s175_turning_35_calm.yaml --ship-id ship01` (100 Hz loop);
#  - N-1 lightweight peers, `dds_fleet_probe pub`: the real bridge::DdsBridge with the simulator's topics, QoS,
#    rates and sample sizes, fed 100 Hz TickRecords by a thread instead of the physics (20 real loops would load
#    the 2 cores with physics, not DDS);
#  - 1 console, `dds_fleet_probe sub`, subscribed to all four topics of every ship: samples/s, ShipState lost
#    (gaps in each ship's tick sequence) and latency receipt - ShipState.utc_time_s.
# Over the measured window (after a warm-up): bytes and packets/s on lo (/proc/net/dev; on lo a packet is counted
# once, as it would cross a LAN once), and the CPU time of each process (/proc/PID/stat utime + stime).
# Writes bench/results/dds_fleet_<date>.json and .md. Figures only: no pass/fail. docs/dds.md "A 20-ship exercise".
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: bench/dds_fleet.sh [--ships N] [--duration S | --quick] [--warmup S] [--out DIR]

  --ships N     ships in the exercise, 2..60 (default 20: 1 simulator + N-1 peers)
  --duration S  measured seconds, whole number >= 5 (default 30)
  --quick       10 s measured
  --warmup S    seconds before measuring, for discovery (default 8)
  --out DIR     where results go (default bench/results)

Environment: SHIPSIM, PROBE = paths to the shipsim and dds_fleet_probe binaries (default build/bin/...; build them
with `ninja -C build shipsim dds_fleet_probe`; this script does not build). Needs root (unshare -n).
EOF
}

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${SHIPSIM:-$ROOT/build/bin/shipsim}
PROBE=${PROBE:-$ROOT/build/bin/dds_fleet_probe}
SCENARIO=$ROOT/config/scenarios/s175_turning_35_calm.yaml
CFG=$ROOT/config/dds/exercise.xml
SHIPS=20 DURATION=30 WARMUP=8 OUT=$ROOT/bench/results
while [[ $# -gt 0 ]]; do
  case $1 in
    --ships) SHIPS=${2:?--ships needs a value}; shift 2 ;;
    --duration) DURATION=${2:?--duration needs a value}; shift 2 ;;
    --quick) DURATION=10; shift ;;
    --warmup) WARMUP=${2:?--warmup needs a value}; shift 2 ;;
    --out) OUT=${2:?--out needs a value}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "bench/dds_fleet.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[[ $SHIPS =~ ^[0-9]+$ && $SHIPS -ge 2 && $SHIPS -le 60 ]] || { echo "--ships: '$SHIPS' is not 2..60" >&2; exit 2; }
[[ $DURATION =~ ^[0-9]+$ && $DURATION -ge 5 ]] || { echo "--duration: '$DURATION' is not a whole number >= 5" >&2; exit 2; }
[[ $WARMUP =~ ^[0-9]+$ ]] || { echo "--warmup: '$WARMUP' is not a whole number" >&2; exit 2; }
for b in "$BIN" "$PROBE"; do [[ -x $b ]] || { echo "bench/dds_fleet.sh: $b not built" >&2; exit 2; }; done

if [[ -z ${SHIPSIM_NETNS:-} ]]; then
  export SHIPSIM_NETNS=1
  exec unshare -n -- bash "$0" --ships "$SHIPS" --duration "$DURATION" --warmup "$WARMUP" --out "$OUT"
fi
ip link set lo up multicast on
ip route add 224.0.0.0/4 dev lo 2>/dev/null || true  # multicast leaves by lo (the only interface)
export SHIPSIM_DDS_INTERFACE=lo SHIPSIM_DDS_MAX_PARTICIPANTS=$((SHIPS + 4))

tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
dds=(--dds-domain 5 --dds-config "$CFG")
total=$((WARMUP + DURATION + 4))

"$BIN" run "$SCENARIO" --ship-id ship01 --duration "$total" --no-status "${dds[@]}" --telemetry "$tmp/tel.json" \
  >"$tmp/run.out" 2>"$tmp/run.err" &
pids+=($!); sim=$!
peers=()
for k in $(seq 2 "$SHIPS"); do
  id=$(printf "ship%02d" "$k")
  "$PROBE" pub --ship-id "$id" --index "$k" --duration "$total" "${dds[@]}" 2>"$tmp/pub_$id.err" &
  pids+=($!); peers+=($!)
done
# the console measures from the warm-up's end for DURATION + 2 s, so that it is still running at the last snapshot
"$PROBE" sub --warmup "$WARMUP" --duration $((DURATION + 2)) "${dds[@]}" >"$tmp/sub.json" 2>"$tmp/sub.err" &
pids+=($!); sub=$!

snap() {  # lo's rx bytes and packets, then each process's utime+stime (clock ticks)
  awk '$1 == "lo:" {print $2, $3}' /proc/net/dev
  for p in "$sim" "$sub" "${peers[@]}"; do awk '{print $14 + $15}' "/proc/$p/stat" 2>/dev/null || echo 0; done
}
sleep "$WARMUP"
snap >"$tmp/snap0"; t0=$(date +%s.%N); cut -d' ' -f1-3 /proc/loadavg >"$tmp/load0"
sleep "$DURATION"
snap >"$tmp/snap1"; t1=$(date +%s.%N)
wait "$sub" || { echo "the console probe failed:"; cat "$tmp/sub.err"; exit 1; }
wait "$sim" || { echo "shipsim run failed:"; tail "$tmp/run.err"; exit 1; }
for p in "${peers[@]}"; do wait "$p" || { echo "a peer failed:"; cat "$tmp"/pub_*.err; exit 1; }; done

mkdir -p "$OUT"
stamp=$(date -u +%Y-%m-%d_%H%M%S)
python3 - "$tmp" "$t0" "$t1" "$SHIPS" "$DURATION" "$OUT/dds_fleet_$stamp" "$(getconf CLK_TCK)" "$(nproc)" <<'PY'
import json, sys
tmp, t0, t1, ships, duration, base, hz, ncpu = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), \
    int(sys.argv[5]), sys.argv[6], int(sys.argv[7]), int(sys.argv[8])
s0 = [l.split() for l in open(f"{tmp}/snap0")]
s1 = [l.split() for l in open(f"{tmp}/snap1")]
dt = t1 - t0
rx_bytes = (int(s1[0][0]) - int(s0[0][0])) / dt
rx_pkts = (int(s1[0][1]) - int(s0[0][1])) / dt
cpu = [(int(b[0]) - int(a[0])) / hz / dt * 100 for a, b in zip(s0[1:], s1[1:])]
sim_cpu, sub_cpu, peer_cpu = cpu[0], cpu[1], cpu[2:]
sub = json.load(open(f"{tmp}/sub.json"))
tel = json.load(open(f"{tmp}/tel.json"))
r = {
    "ships": ships, "duration_s": duration, "window_s": dt, "config": "config/dds/exercise.xml (lo, multicast)",
    "cpus": ncpu, "loadavg_at_start": open(f"{tmp}/load0").read().strip(),
    "lo_bytes_per_s": rx_bytes, "lo_packets_per_s": rx_pkts,
    "lo_bytes_per_s_per_ship": rx_bytes / ships, "lo_kbit_per_s": rx_bytes * 8 / 1e3,
    "cpu_percent": {"simulator": sim_cpu, "console": sub_cpu, "peer_mean": sum(peer_cpu) / len(peer_cpu),
                    "peer_max": max(peer_cpu), "peers_total": sum(peer_cpu), "all": sum(cpu)},
    "console": {k: sub[k] for k in ("ships", "ship_state_samples", "ship_state_lost", "ship_state_per_s",
                                    "other_samples", "latency_ms")},
    "simulator": {"ticks": tel["ticks"], "overruns": tel["overruns"], "tick_compute_us_p99": tel["tick_compute_us_p99"],
                  "dds": tel["dds"]},
    "per_ship": sub["per_ship"],
}
json.dump(r, open(base + ".json", "w"), indent=1)
lat = sub["latency_ms"]
md = f"""# DDS load of a {ships}-ship exercise on one machine (bench/dds_fleet.sh)

{ships} ships (1 `shipsim run` + {ships - 1} `dds_fleet_probe pub` peers) and 1 console (`dds_fleet_probe sub`, all
topics of all ships), config/dds/exercise.xml on lo with multicast, {dt:.1f} s measured, {ncpu} CPUs (load average
at the start {r['loadavg_at_start']}: the machine is shared).

| quantity | value |
|---|---:|
| lo traffic | {rx_bytes / 1e3:.1f} kB/s ({rx_bytes * 8 / 1e6:.2f} Mbit/s), {rx_pkts:.0f} packets/s |
| per ship | {rx_bytes / ships / 1e3:.2f} kB/s, {rx_pkts / ships:.1f} packets/s |
| ShipState received by the console | {sub['ship_state_per_s']:.0f} samples/s from {sub['ships']} ships, {sub['ship_state_lost']} lost of {sub['ship_state_samples'] + sub['ship_state_lost']} |
| latency tick -> console, ms | p50 {lat['p50']:.2f}, p90 {lat['p90']:.2f}, p99 {lat['p99']:.2f}, p99.9 {lat['p999']:.2f}, max {lat['max']:.2f} |
| CPU, simulator (`shipsim run`, physics + bridge) | {sim_cpu:.1f} % of one core |
| CPU, one peer (bridge only), mean / max | {sum(peer_cpu) / len(peer_cpu):.1f} % / {max(peer_cpu):.1f} % |
| CPU, the console | {sub_cpu:.1f} % |
| CPU, all {ships + 1} processes | {sum(cpu):.1f} % of one core (of {ncpu * 100} %) |
| simulator: ticks, overruns, tick p99 | {tel['ticks']}, {tel['overruns']}, {tel['tick_compute_us_p99']:.1f} µs |
"""
open(base + ".md", "w").write(md)
print(md)
print("written:", base + ".json", base + ".md")
PY
