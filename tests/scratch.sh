# Sourced by the test scripts that start processes: `scratch_dir [LOG...]` makes the scratch directory $tmp and the
# list $pids (append the pid of every process started in the background). At exit every pid in $pids is killed
# (SIGKILL) and reaped, and $tmp removed. `fail MSG...` prints "FAIL: MSG" and the last 20 lines of each non-empty
# file of $tmp that a LOG pattern names (globs relative to $tmp; default *.err), then exits 1.
scratch_dir() {
  tmp=$(mktemp -d)
  pids=()
  _scratch_logs=("${@:-*.err}")
  trap _scratch_cleanup EXIT
}

_scratch_cleanup() {
  local p
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}

fail() {
  echo "FAIL: $*"
  local pat f
  for pat in "${_scratch_logs[@]}"; do
    for f in "$tmp"/$pat; do [[ -s $f ]] && { echo "--- $f"; tail -20 "$f"; }; done
  done
  exit 1
}
