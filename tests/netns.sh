# Sourced by the test scripts that open sockets (DDS, HTTP): `in_private_netns NAME "$0" "$@"` re-executes the
# calling script inside a private network namespace holding only lo (`unshare -n`, or `unshare -rn` without
# root), then brings lo up with multicast for DDS discovery, so that no test packet can leave the machine.
# Exit 77 (ctest's skip) when no namespace can be made. NAME prefixes the skip message.
in_private_netns() {
  local name=$1
  shift
  if [[ -z ${SHIPSIM_NETNS:-} ]]; then
    export SHIPSIM_NETNS=1
    if unshare -n true 2>/dev/null; then exec unshare -n -- bash "$@"; fi
    if unshare -rn true 2>/dev/null; then exec unshare -rn -- bash "$@"; fi
    echo "$name: SKIP: cannot create a network namespace (unshare -n / -rn refused)"
    exit 77
  fi
  ip link set lo up multicast on
}
