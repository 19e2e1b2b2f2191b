#!/usr/bin/env bash
# Benchmark (not a test): the real-time soak of issue #16 §6. Ten minutes (by default) of `shipsim run` in real time
# at 100 Hz on the soak scenario (tests/testdata/scenarios/s175_soak.yaml: the S-175 in a short-crested JONSWAP sea
# with the reduced-order seakeeping, DDS publishing on loopback) with cyclictest side by side, through
# bench/loop_latency.sh: the wake-up figures as ratios to cyclictest in the same run, overruns, tick compute, and
# shipsim's VmRSS/VmHWM every 10 s. CAN is not in it: a replay needs --deterministic, and this host has no CAN bus
# (the soak test, tests/tools/soak_test.sh, replays an hour of helm orders deterministically).
# Results: bench/results/soak_realtime_<date>_<time>.json and .md. Extra arguments go to loop_latency.sh
# (e.g. --duration 60 for a short run, --cpu N, --priority N).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exec "$ROOT/bench/loop_latency.sh" --scenario "$ROOT/tests/testdata/scenarios/s175_soak.yaml" --rates 100 \
  --duration 600 --tag soak_realtime --rss "$@"
