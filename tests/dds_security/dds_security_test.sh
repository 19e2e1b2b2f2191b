#!/usr/bin/env bash
# DDS Security end to end (docs/dds_security.md): a simulator with the secure configuration serves a permitted
# console and a permitted instructor station (`shipsim station`, with its own identity), and refuses an
# authenticated-but-unpermitted intruder, an intruder with forged permissions (signed by a CA nobody trusts) and
# an unsecured participant. Also checks, from a capture on lo, that topic names and sample
# keys never cross the wire in clear.
#   tests/dds_security/dds_security_test.sh BUILD_DIR REPO_DIR
# Runs in its own network namespace (only lo, nothing leaves the machine); needs root for that (else exit 77,
# skipped). About 30 s.
set -uo pipefail

build=${1:?usage: $0 BUILD_DIR REPO_DIR}
repo=${2:?usage: $0 BUILD_DIR REPO_DIR}
build=$(cd "$build" && pwd)
repo=$(cd "$repo" && pwd)

if [[ -z ${SHIPSIM_DDS_NETNS:-} ]]; then
  if ! unshare -n true 2>/dev/null; then
    echo "SKIP: cannot create a network namespace (unshare -n needs root)"
    exit 77
  fi
  SHIPSIM_DDS_NETNS=1 exec unshare -n bash "$0" "$build" "$repo"
fi
ip link set lo up multicast on

bin=$build/bin/shipsim
scenario=$repo/config/scenarios/s175_turning_35_calm.yaml   # calm water
plain=$repo/config/dds/loopback.xml
domain=42
tmp=$(mktemp -d)
sim_pid=""
cap_pid=""
cleanup() {
  [[ -z $cap_pid ]] || kill "$cap_pid" 2>/dev/null
  [[ -z $sim_pid ]] || kill "$sim_pid" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
t_start=${EPOCHREALTIME/./}
step() { local us=$((${EPOCHREALTIME/./} - t_start)); printf '\n== [%3d.%d s] %s\n' $((us / 1000000)) $((us / 100000 % 10)) "$*"; }
# the system python (a pyenv shim costs about 1 s per start, too slow between steps)
py=$(command -v /usr/bin/python3 || command -v python3)
ok() { echo "   ok: $*"; }
bad() { echo "   FAIL: $*"; failures=$((failures + 1)); }
die() { echo "FAIL: $*"; for f in "$tmp"/run.err; do [[ -s $f ]] && { echo "--- $f"; tail -20 "$f"; }; done; exit 1; }

[[ -x $bin ]] || die "$bin not found"
"$bin" dds-echo --help >/dev/null 2>&1 || die "$bin has no dds-echo"

# echo_state CONFIG COUNT TIMEOUT OUT: dds-echo ship_state; prints its exit code
echo_state() {
  local rc=0
  timeout $(($3 + 10)) "$bin" dds-echo ship_state --count "$2" --timeout "$3" --dds-config "$1" --dds-domain $domain \
    > "$4" 2> "$4.err" || rc=$?
  echo $rc
}
# flags of the last sample in FILE (dds-echo output), or "none"
last_flags() { "$py" - "$1" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
rows = [r for r in rows if r.get("topic") == "ship_state"]
print(rows[-1]["data"]["status_flags"] if rows else "none")
PY
}
samples() { grep -c '"topic"' "$1" 2>/dev/null || true; }
instructor() {  # CONFIG ACTION -> exit code; output in $tmp/instr.out
  local rc=0
  timeout 30 "$bin" instructor "$2" --timeout "${3:-6}" --dds-config "$1" --dds-domain $domain \
    > "$tmp/instr.out" 2>&1 || rc=$?
  echo $rc
}
show() { [[ -s $1 ]] && sed 's/^/      | /' "$1" | head -5; true; }

step "PKI: tools/dds_security/make_pki.sh"
"$repo/tools/dds_security/make_pki.sh" "$tmp/pki" || die "make_pki.sh"
pki=$tmp/pki

# Capture lo during (a), while only secure participants run (if dumpcap is there): checked for plaintext after (a).
# (Later the plain participant of (c) would send its own discovery data in clear.)
if command -v dumpcap >/dev/null; then
  dumpcap -q -i lo -f udp -w "$tmp/lo.pcapng" >/dev/null 2>&1 &
  cap_pid=$!
  sleep 1
fi

# The simulator runs until the last DDS step is done and is then stopped with SIGTERM (a clean stop, exit 0): a
# fixed run length raced the steps' fixed timeouts under ASan (the last step began 0.1 s after a 25 s run ended).
step "simulator: shipsim run (secure: simulator.xml), until stopped (at most 100 s), domain $domain"
"$bin" run "$scenario" --duration 100 --dds-config "$pki/simulator.xml" --dds-domain $domain --no-status \
  --telemetry "$tmp/tel.json" > "$tmp/run.json" 2> "$tmp/run.err" &
sim_pid=$!
sleep 1
kill -0 $sim_pid 2>/dev/null || die "shipsim run exited at once"

# ---- (a) the permitted console ----
step "(a) console.xml: dds-echo ship_state --count 3"
rc=$(echo_state "$pki/console.xml" 3 15 "$tmp/a1")
n=$(samples "$tmp/a1")
echo "   exit $rc, $n samples, last status_flags $(last_flags "$tmp/a1")"
show "$tmp/a1.err"
[[ $rc == 0 && $n -ge 3 ]] && ok "the console receives ShipState" || bad "console got no ShipState (exit $rc)"

step "(a) console.xml: instructor pause"
rc=$(instructor "$pki/console.xml" pause)
echo "   exit $rc"; show "$tmp/instr.out"
[[ $rc == 0 ]] && ok "pause sent" || bad "instructor pause exit $rc"
paused=no
for try in 1 2 3 4 5; do
  sleep 0.3
  echo_state "$pki/console.xml" 2 10 "$tmp/a2" >/dev/null
  f=$(last_flags "$tmp/a2")
  echo "   try $try: status_flags $f"
  if [[ $f =~ ^[0-9]+$ ]] && (((f & 4) != 0)); then paused=yes; break; fi
done
[[ $paused == yes ]] && ok "ShipState shows paused (bit 2)" || bad "no paused flag after pause"

step "(a) console.xml: instructor resume"
rc=$(instructor "$pki/console.xml" resume)
echo "   exit $rc"; show "$tmp/instr.out"
[[ $rc == 0 ]] && ok "resume sent" || bad "instructor resume exit $rc"
resumed=no
for try in 1 2 3 4 5; do
  sleep 0.3
  echo_state "$pki/console.xml" 2 10 "$tmp/a3" >/dev/null
  f=$(last_flags "$tmp/a3")
  echo "   try $try: status_flags $f"
  if [[ $f =~ ^[0-9]+$ ]] && (((f & 4) == 0)); then resumed=yes; break; fi
done
[[ $resumed == yes ]] && ok "running again (bit 2 clear)" || bad "still paused after resume"

step "(a) station.xml: shipsim station relays ShipState and takes pause and resume from a page"
"$bin" station --listen 127.0.0.1:8090 --dds-config "$pki/station.xml" --dds-domain $domain \
  > "$tmp/station.out" 2> "$tmp/station.err" &
station_pid=$!
rc=0
timeout 40 "$py" "$repo/tests/station/station_ws.py" 8090 --timeout 30 --command pause --command resume \
  > "$tmp/station_ws.out" 2>&1 || rc=$?
kill -TERM $station_pid 2>/dev/null; wait $station_pid 2>/dev/null
show "$tmp/station_ws.out"
[[ $rc == 0 ]] && grep -q ship_state_tick "$tmp/station_ws.out" && ok "the station's page gets ShipState" \
  || { bad "no ShipState through the station (exit $rc)"; show "$tmp/station.err"; }
[[ $(grep -c '"ok": true' "$tmp/station_ws.out") == 2 ]] && ok "pause and resume sent with the station's identity" \
  || bad "the station did not send pause and resume"

# stop the capture: from here on, non-secure participants join
if [[ -n $cap_pid ]]; then kill -INT "$cap_pid" 2>/dev/null; wait "$cap_pid" 2>/dev/null; cap_pid=""; captured=yes; fi

# ---- (b) intruders, (c) no security: in parallel, each waits its timeout ----
step "(b) intruder.xml, intruder_forged.xml, (c) loopback.xml: dds-echo ship_state --timeout 6 (in parallel)"
for who in intruder intruder_forged plain; do
  cfg=$pki/$who.xml
  [[ $who == plain ]] && cfg=$plain
  (echo_state "$cfg" 1 6 "$tmp/e_$who" > "$tmp/e_$who.rc") &
done
wait_for_echoes() { local i; for i in $(seq 1 200); do
  [[ -s $tmp/e_intruder.rc && -s $tmp/e_intruder_forged.rc && -s $tmp/e_plain.rc ]] && return; sleep 0.1; done; }
wait_for_echoes
for who in intruder intruder_forged plain; do
  rc=$(cat "$tmp/e_$who.rc" 2>/dev/null || echo "?")
  n=$(samples "$tmp/e_$who")
  echo "   $who: exit $rc, $n samples"
  show "$tmp/e_$who.err"
  if [[ $n == 0 && $rc != 0 && $rc != "?" ]]; then
    ok "$who receives nothing (exit $rc: $([[ $rc == 3 ]] && echo 'timed out, never matched' || echo 'refused'))"
  else
    bad "$who: exit $rc, $n samples"
  fi
done

step "(b)/(c) instructor pause from intruder.xml, intruder_forged.xml, loopback.xml (in parallel)"
for who in intruder intruder_forged plain; do
  cfg=$pki/$who.xml
  [[ $who == plain ]] && cfg=$plain
  (rc=0; timeout 30 "$bin" instructor pause --timeout 4 --dds-config "$cfg" --dds-domain $domain \
     > "$tmp/i_$who.out" 2>&1 || rc=$?; echo $rc > "$tmp/i_$who.rc") &
done
for i in $(seq 1 200); do
  [[ -s $tmp/i_intruder.rc && -s $tmp/i_intruder_forged.rc && -s $tmp/i_plain.rc ]] && break; sleep 0.1; done
for who in intruder intruder_forged plain; do
  rc=$(cat "$tmp/i_$who.rc" 2>/dev/null || echo "?")
  echo "   $who: exit $rc"; show "$tmp/i_$who.out"
  case $rc in
    3) ok "$who: no simulator matched, nothing sent" ;;
    0) echo "   $who: sent; must have had no effect (checked below)" ;;
    *) ok "$who: refused locally (exit $rc)" ;;
  esac
done
echo_state "$pki/console.xml" 2 10 "$tmp/b9" >/dev/null
f=$(last_flags "$tmp/b9")
echo "   console sees status_flags $f"
[[ $f =~ ^[0-9]+$ ]] && (((f & 4) == 0)) && ok "not paused: the intruders' commands had no effect" \
  || bad "state paused or unreadable after the intruders' pause ($f)"

step "SimStatus (console.xml): commands accepted/rejected by the bridge"
timeout 20 "$bin" dds-echo sim_status --count 1 --timeout 8 --dds-config "$pki/console.xml" --dds-domain $domain \
  > "$tmp/st" 2>/dev/null
acc=$("$py" -c "import json,sys; r=[json.loads(l) for l in open(sys.argv[1]) if l.strip()]; d=r[-1]['data']; \
print(d['dds_commands_accepted'], d['dds_commands_rejected'])" "$tmp/st" 2>/dev/null || echo "? ?")
echo "   accepted rejected: $acc"
[[ $acc == "4 0" ]] && ok "exactly the console's and the station's pause and resume reached the simulator" \
  || bad "expected 4 accepted, 0 rejected; got $acc"

step "simulator exit (SIGTERM)"
kill -TERM "$sim_pid" 2>/dev/null
wait $sim_pid
rc=$?
sim_pid=""
echo "   shipsim run exit $rc"
[[ $rc == 0 ]] && ok "clean exit" || { bad "shipsim run exit $rc"; tail -20 "$tmp/run.err"; }
if [[ -s $tmp/run.err ]]; then echo "   its stderr (last lines):"; tail -5 "$tmp/run.err" | sed 's/^/      | /'; fi
# the simulator's grant lets its bridge read ShipInfo: the check for another simulator with its ship id runs
# (docs/dds.md "Several ships in one exercise"); without it the bridge warns and leaves ship_id_check_error
chk=$("$py" -c "import json,sys; d=json.load(open(sys.argv[1])).get('dds', {}); \
print(d.get('ship_id_check_error', 'none'), d.get('ship_id_clashes'))" "$tmp/tel.json" 2>/dev/null || echo "? ?")
if [[ $chk == "none 0" ]] && ! grep -q "cannot check that no other simulator" "$tmp/run.err"; then
  ok "the ship-id check ran under Security (ShipInfo readable by the simulator), no clash"
else
  bad "ship-id check under Security: ship_id_check_error, ship_id_clashes = $chk"
fi

if [[ ${captured:-} == yes ]]; then
  step "wire: capture of lo during (a) (dumpcap; secure participants only)"
  if [[ -s $tmp/lo.pcapng ]]; then
    pkts=$(tshark -r "$tmp/lo.pcapng" -Y rtps 2>/dev/null | wc -l)
    # SEDP (endpoint discovery: topic and type names) as tshark decodes it; none if it is encrypted
    sedp_clear=$(tshark -r "$tmp/lo.pcapng" -Y rtps.param.topicName 2>/dev/null | wc -l)
    # frames with a topic name in their bytes: only the authentication handshake may carry one, because the
    # handshake sends each side's signed permissions document in clear (DDS Security 1.1, 9.3.2; DATA(s) /
    # DATA_FRAG(s) = ParticipantStatelessMessage)
    tshark -r "$tmp/lo.pcapng" -Y 'frame contains "rt/shipsim/"' -T fields -e _ws.col.Info 2>/dev/null \
      > "$tmp/topic_frames.txt"
    hs=$(grep -c '(s)' "$tmp/topic_frames.txt" || true)
    other=$(grep -vc '(s)' "$tmp/topic_frames.txt" || true)
    key_clear=$(grep -a -c 'ship1' "$tmp/lo.pcapng" || true)
    echo "   RTPS packets: $pkts (encrypted SEC_PREFIX/SEC_BODY: $(tshark -r "$tmp/lo.pcapng" -Y rtps.sm.id==0x31 \
      2>/dev/null | wc -l)); SEDP decodable: $sedp_clear; frames naming rt/shipsim/*: $hs handshake, $other other;" \
      "byte string 'ship1' (the sample key): $key_clear"
    ((pkts > 0)) && ok "traffic captured" || bad "no RTPS traffic captured on lo"
    [[ $sedp_clear == 0 && $other == 0 ]] && ok "topic names never in clear outside the handshake (SEDP encrypted)" \
      || bad "topic names in clear: SEDP $sedp_clear, other frames $other"
    [[ $key_clear == 0 ]] && ok "sample keys never in clear (data encrypted)" || bad "sample content in clear"
  else
    echo "   no capture file; skipped"
  fi
fi


echo
if ((failures > 0)); then echo "FAIL: $failures check(s) failed"; exit 1; fi
echo "PASS"
