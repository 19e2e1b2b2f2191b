#!/usr/bin/env bash
# Two own ships in one exercise across a virtual link (issue #16 section 3): the script re-executes itself in a
# private network namespace holding only lo (tests/netns.sh), then makes two more namespaces A and B (children
# under `unshare -n`, entered with nsenter) joined by a veth pair, 10.77.0.1/24 and 10.77.0.2/24, multicast on.
# No interface of the host's network is in any of them, so no packet can leave the machine. In A:
# `shipsim run --ship-id own1`, its console (no terminal: a snapshot per second) and dds-echo as witness; in B the
# same for own2; every one on config/dds/exercise.xml with SHIPSIM_DDS_INTERFACE naming its end of the veth.
# Checked: each side's witness sees the other ship's ShipState and ShipInfo over the link, with the positions the
# other side's witness saw it publish; each console lists the other ship in its traffic with the range, bearing,
# CPA and TCPA computed here independently from the two states it names; a rudder order for own1, sent from B,
# reaches own1 and changes nothing on own2, which counts it as ignored and not as rejected.
# Exit 77 (skip) when no namespace can be made. Usage: tests/tools/exercise_netns_test.sh BIN REPO
set -euo pipefail
bin=$1
root=$2
source "$(dirname "$0")/../netns.sh"
in_private_netns exercise_netns "$0" "$@"
for t in ip nsenter unshare; do command -v $t >/dev/null || { echo "FAIL: $t not installed"; exit 1; }; done

source "$(dirname "$0")/../scratch.sh"
scratch_dir "*.err" "console_*.txt"

# this namespace: lo only (nothing that reaches the host's network)
others=$(ip -o link show | awk -F': ' '$2 != "lo" {print $2}')
[[ -z $others ]] || fail "the outer namespace has interfaces besides lo: $others"

# two child namespaces, each held by a sleeping process, joined by a veth pair created here and moved into them
unshare -n sleep 600 & pids+=($!); ns_a=$!
unshare -n sleep 600 & pids+=($!); ns_b=$!
for _ in $(seq 50); do
  [[ $(readlink /proc/$ns_a/ns/net) != $(readlink /proc/$$/ns/net) &&
     $(readlink /proc/$ns_b/ns/net) != $(readlink /proc/$$/ns/net) ]] 2>/dev/null && break
  sleep 0.1
done
ip link add exa type veth peer name exb || fail "ip link add veth"
ip link set exa netns "$ns_a" && ip link set exb netns "$ns_b" || fail "moving the veth ends"
# commands in A or B: nsenter joins the namespace and execs env, which execs the command (no shell in between, so
# that $! is the command itself and a signal sent to it reaches it)
in_a=(nsenter -t "$ns_a" -n env SHIPSIM_DDS_INTERFACE=exa)
in_b=(nsenter -t "$ns_b" -n env SHIPSIM_DDS_INTERFACE=exb)
"${in_a[@]}" sh -c 'ip link set lo up multicast on && ip addr add 10.77.0.1/24 dev exa && ip link set exa up multicast on' \
  || fail "namespace A"
"${in_b[@]}" sh -c 'ip link set lo up multicast on && ip addr add 10.77.0.2/24 dev exb && ip link set exb up multicast on' \
  || fail "namespace B"
for _ in $(seq 50); do grep -q "state UP" <<<"$("${in_a[@]}" ip -o link show exa)" && break; sleep 0.1; done
grep -qv ": lo:" <<<"$(ip -o link show)" && fail "a veth end stayed in the outer namespace"

cfg="$root/config/dds/exercise.xml"
dds=(--dds-domain 12 --dds-config "$cfg")
sc="$root/tests/testdata/scenarios"

"${in_a[@]}" "$bin" dds-echo --timeout 15 "${dds[@]}" >"$tmp/echo_a.jsonl" 2>"$tmp/echo_a.err" &
pids+=($!); echo_a=$!
"${in_b[@]}" "$bin" dds-echo --timeout 15 "${dds[@]}" >"$tmp/echo_b.jsonl" 2>"$tmp/echo_b.err" &
pids+=($!); echo_b=$!
"${in_a[@]}" "$bin" run "$sc/exercise_own1.yaml" --ship-id own1 --duration 30 --no-status "${dds[@]}" \
  --telemetry "$tmp/tel1.json" >"$tmp/run1.out" 2>"$tmp/run1.err" &
pids+=($!); run1=$!
"${in_b[@]}" "$bin" run "$sc/exercise_own2.yaml" --ship-id own2 --duration 30 --no-status "${dds[@]}" \
  --telemetry "$tmp/tel2.json" >"$tmp/run2.out" 2>"$tmp/run2.err" &
pids+=($!); run2=$!
"${in_a[@]}" "$bin" console --ship-id own1 --duration 26 "${dds[@]}" >"$tmp/console_a.txt" 2>"$tmp/console_a.err" &
pids+=($!); con_a=$!
"${in_b[@]}" "$bin" console --ship-id own2 --duration 26 "${dds[@]}" >"$tmp/console_b.txt" 2>"$tmp/console_b.err" &
pids+=($!); con_b=$!

sleep 10
# a rudder order for own1, sent from B: it crosses the link; own2 sees it on the shared topic and ignores it
"${in_b[@]}" "$bin" instructor rudder 20 --ship-id own1 "${dds[@]}" 2>"$tmp/instructor.err" \
  || fail "instructor rudder 20 --ship-id own1 (from B): exit $?"
t_order=$(date +%s.%N)

wait "$con_a" || fail "console A exit $?"
wait "$con_b" || fail "console B exit $?"
wait "$run1" || fail "run own1 exit $?"
wait "$run2" || fail "run own2 exit $?"
kill -INT "$echo_a" "$echo_b" 2>/dev/null || true
wait "$echo_a" || fail "dds-echo A exit $? on SIGINT"
wait "$echo_b" || fail "dds-echo B exit $? on SIGINT"

python3 - "$tmp" "$t_order" <<'PY' || fail "what the two sides saw"
import json, math, re, sys
tmp, t_order = sys.argv[1], float(sys.argv[2])

def load(side):
    by = {}
    for line in open(f"{tmp}/echo_{side}.jsonl"):
        j = json.loads(line)
        by.setdefault((j["topic"], j["data"]["ship_id"]), []).append(j["data"])
    return by
a, b = load("a"), load("b")
for side, by in (("A", a), ("B", b)):
    print(side, "heard:", {f"{k[0]}/{k[1]}": len(v) for k, v in sorted(by.items())})

# each side hears the other ship (ShipState, ShipInfo) across the veth, as well as its own
for by, own, other in ((a, "own1", "own2"), (b, "own2", "own1")):
    for ship in (own, other):
        assert len(by.get(("ship_state", ship), [])) > 300, (own, ship, "ShipState")
        assert by.get(("ship_info", ship)), (own, ship, "ShipInfo")
    info = by[("ship_info", other)][-1]
    assert info["lpp_m"] == 175.0 and info["ship_id"] == other, info

# the right positions: the other ship's states as heard across the link are the states its own side heard,
# tick for tick, bit for bit; and each ship is where its scenario puts it (straight north from its origin)
def by_tick(samples): return {s["tick"]: s for s in samples}
for here, there, ship in ((a, b, "own2"), (b, a, "own1")):
    far, near = by_tick(here[("ship_state", ship)]), by_tick(there[("ship_state", ship)])
    common = sorted(set(far) & set(near))
    assert len(common) > 300, (ship, len(common))
    for t in common:
        for k in ("x_m", "y_m", "lat_deg", "lon_deg", "heading_rad", "sog_mps", "rudder_ordered_rad"):
            assert far[t][k] == near[t][k], (ship, t, k, far[t][k], near[t][k])
o1, o2 = a[("ship_state", "own1")], a[("ship_state", "own2")]
assert abs(o1[0]["lat_deg"] - 59.9) < 0.01 and abs(o1[0]["lon_deg"] - 10.7) < 1e-6, o1[0]
assert abs(o2[0]["lat_deg"] - 59.91) < 0.01 and abs(o2[0]["lon_deg"] - 10.72) < 1e-6, o2[0]

# the order for own1: own1 took it, own2 did not change and ignored it, rejecting nothing
o1_b = b[("ship_state", "own1")]
assert any(abs(s["rudder_ordered_rad"] - math.radians(20)) < 1e-9 for s in o1_b), "own1's rudder order (seen in B)"
assert all(s["rudder_ordered_rad"] == 0 for s in o1 if s["utc_time_s"] < t_order - 3), "own1 before the order"
for side in (a, b):
    assert all(s["rudder_ordered_rad"] == 0 and s["rudder_actual_rad"] == 0 for s in side[("ship_state", "own2")])
    assert all(abs(s["heading_rad"]) < 1e-9 for s in side[("ship_state", "own2")]), "own2 keeps its heading"
assert max(abs(s["heading_rad"] - (2 * math.pi if s["heading_rad"] > math.pi else 0)) for s in o1_b) > 0.01, "own1 turns"
tel1, tel2 = (json.load(open(f"{tmp}/tel{i}.json"))["dds"] for i in (1, 2))
print("own1 DDS:", tel1, "\nown2 DDS:", tel2)
assert tel1["commands_accepted"] == 1 and tel1["commands_rejected"] == 0 and tel1["commands_ignored"] == 0, tel1
assert tel2["commands_accepted"] == 0 and tel2["commands_rejected"] == 0 and tel2["commands_ignored"] == 1, tel2
# two ship ids: neither counts the other as a second writer of its own id (tests/tools/ship_id_clash_test.sh)
assert tel1["ship_id_clashes"] == 0 and tel2["ship_id_clashes"] == 0, (tel1, tel2)
for i in (1, 2):
    assert "another simulator publishes" not in open(f"{tmp}/run{i}.err").read(), f"run own{i} warned of a clash"
st2 = b[("sim_status", "own2")][-1]
assert st2["dds_commands_ignored"] == 1 and st2["dds_commands_rejected"] == 0 and not st2["recent_rejections"], st2

# the consoles: the last snapshot of each lists the other ship; recompute range, bearing, CPA and TCPA here from
# the two states the snapshot names (its own tick; the other ship's sim time) on a local tangent plane (WGS84)
A_, F_ = 6378137.0, 1 / 298.257223563
E2 = F_ * (2 - F_)
def radii(lat):
    s2 = math.sin(math.radians(lat)) ** 2
    return A_ * (1 - E2) / (1 - E2 * s2) ** 1.5, A_ / math.sqrt(1 - E2 * s2)
def rel(own, tgt):
    m, _ = radii(own["lat_deg"])
    _, n = radii((own["lat_deg"] + tgt["lat_deg"]) / 2)
    dx = math.radians(tgt["lat_deg"] - own["lat_deg"]) * m
    dy = math.radians(tgt["lon_deg"] - own["lon_deg"]) * n * math.cos(math.radians((own["lat_deg"] + tgt["lat_deg"]) / 2))
    v = lambda s: (s["sog_mps"] * math.cos(s["cog_rad"]), s["sog_mps"] * math.sin(s["cog_rad"]))
    (ax, ay), (bx, by) = v(own), v(tgt)
    wx, wy = bx - ax, by - ay
    t = -(dx * wx + dy * wy) / (wx * wx + wy * wy)
    return math.hypot(dx, dy), math.degrees(math.atan2(dy, dx)) % 360, math.hypot(dx + wx * t, dy + wy * t), t

for side, by, own, other in (("a", a, "own1", "own2"), ("b", b, "own2", "own1")):
    text = open(f"{tmp}/console_{side}.txt").read()
    snaps = [s for s in text.split("\n\n") if "traffic" in s and "range" in s]
    assert snaps, f"console {side}: no snapshot with traffic\n{text[-2000:]}"
    found = None
    for snap in reversed(snaps):  # the latest snapshot whose two states both witnesses hold (best effort: few lost)
        tick = int(re.search(r"^sim time .* tick (\d+)", snap, re.M).group(1))
        line = next(l for l in snap.splitlines() if l.strip().startswith(other + " "))
        m = re.search(r"S-175 container ship \(175 m\)  range (\d+) m ([\d.]+) nm  brg ([\d.]+)°  CPA (\d+) m "
                      r"([\d.]+) nm  TCPA (-?)(\d+):([\d.]+)(?: \(opening\))?  \(t ([\d.]+) s, ([\d.]+) ([\d.]+)\)", line)
        assert m, line
        t_other = float(m[9])
        mine = by_tick(by[("ship_state", own)]).get(tick)
        theirs = [s for s in by[("ship_state", other)] if abs(s["sim_time_s"] - t_other) < 0.006]
        if mine and theirs:
            found = (snap, line, m, mine, theirs[0])
            break
    assert found, f"console {side}: no snapshot whose states the witness heard"
    snap, line, m, mine, tgt = found
    print(f"console {side}:", line.strip())
    rng, rng_nm, brg, cpa = float(m[1]), float(m[2]), float(m[3]), float(m[4])
    tcpa = (-1 if m[6] else 1) * (int(m[7]) * 60 + float(m[8]))
    lat_o, lon_o = float(m[10]), float(m[11])
    assert abs(tgt["lat_deg"] - lat_o) < 1e-6 and abs(tgt["lon_deg"] - lon_o) < 1e-6, (tgt, lat_o, lon_o)
    r, bearing, c, t = rel(mine, tgt)
    print(f"  recomputed: range {r:.1f} m, brg {bearing:.2f}, CPA {c:.1f} m, TCPA {t:.1f} s")
    assert abs(rng - r) <= 0.6 and abs(rng_nm - r / 1852) <= 0.006, (rng, r)
    assert abs((brg - bearing + 180) % 360 - 180) <= 0.06, (brg, bearing)
    assert abs(cpa - c) <= 0.6 and abs(tcpa - t) <= 0.06, (cpa, c, tcpa, t)
    assert 800 < r < 3000, r  # the ships are about 1.1 km N and 1.1 km E apart, then own1 turns
    assert re.search(r"^traffic    1 other ship$", snap, re.M), snap
    if own == "own2":
        assert re.search(r"DDS accepted 0 rejected 0 ignored 1 \(for other ships\)", snap), snap
print("two ships across the veth: ok")
PY
echo "exercise netns test passed"
