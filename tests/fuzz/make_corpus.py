#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets (tests/fuzz/corpus/<target>/) from the repository's own files:
real frames and lines of tests/testdata/can, the shipped ship and scenario files, the Capytaine database, and
valid and invalid instructor commands in the dds_command target's layout (dds_command_fuzz.cc). Rerun after a
format change; libFuzzer adds what it finds to a scratch copy, never here (tools/fuzz). Crash inputs kept as
regression seeds live beside the generated ones under names starting with 'crash-' and are not touched."""
import pathlib
import struct

root = pathlib.Path(__file__).resolve().parents[2]
corpus = root / "tests/fuzz/corpus"


def put(target, name, data):
    d = corpus / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def clear(target):
    d = corpus / target
    if d.exists():
        for f in d.iterdir():
            if not f.name.startswith("crash-"):
                f.unlink()


for t in ("n2k", "candump", "config", "hydro_db", "dds_command"):
    clear(t)

# ---- candump: the helm session log, whole and by a few lines; odd lines
log = (root / "tests/testdata/can/s175_helm_session.log").read_text()
put("candump", "s175_helm_session.log", log)
lines = log.splitlines()
put("candump", "first_lines.log", "\n".join(lines[:4]) + "\n")
put("candump", "standard_and_rtr.log", "(0000000001.000000) vcan0 123#DEADBEEF\n(0000000002.5) can0 7FF#R\n")
put("candump", "fast_packet_127237.log",
    "(0000000003.000000) vcan0 09F10D23#A015FFC7FFFFE803\n"
    "(0000000003.001000) vcan0 09F10D23#A1FFFFFFFFFFFFFF\n"
    "(0000000003.002000) vcan0 09F10D23#A2FFFFFFFFFFFFFF\n")
put("candump", "bad_lines.log", "(1.0) vcan0 1234#00\n(abc) vcan0 123#00\n(2.0)\n")


# ---- n2k: 13-byte records (can_id LE, DLC, 8 data bytes) from the log's frames
def record(can_id, data):
    data = bytes(data)
    return struct.pack("<IB", can_id, len(data)) + data.ljust(8, b"\xff")


def frames_of(text):
    out = []
    for line in text.splitlines():
        _, _, frame = line.split(" ", 2)
        cid, _, data = frame.partition("#")
        can_id = int(cid, 16) | (0x80000000 if len(cid) == 8 else 0)
        out.append(record(can_id, bytes.fromhex(data) if data != "R" else b""))
    return out


session = frames_of(log)
put("n2k", "helm_session_first_16", b"".join(session[:16]))
put("n2k", "helm_session_last_16", b"".join(session[-16:]))
fp = frames_of((corpus / "candump/fast_packet_127237.log").read_text())
put("n2k", "fast_packet_127237", b"".join(fp))
put("n2k", "fast_packet_127237_out_of_order", fp[0] + fp[2] + fp[1])
put("n2k", "fast_packet_interleaved", fp[0] + fp[0] + fp[1] + fp[2])

# ---- config: the shipped ship and scenario files and the test ones (small)
for p in sorted((root / "config/ships").glob("*.yaml")):
    put("config", "ship_" + p.name, p.read_bytes())
for name in ("s175_turning_35_calm.yaml", "s175_turning_35_head_10.yaml", "kvlcc2_zigzag_10_10.yaml",
             "sr108_turning_35_calm.yaml"):
    put("config", "scenario_" + name, (root / "config/scenarios" / name).read_bytes())
for p in sorted((root / "tests/testdata/config").glob("*.yaml")):
    put("config", "test_" + p.name, p.read_bytes())
put("config", "scenario_can.yaml", (root / "tests/testdata/scenarios/s175_can.yaml").read_bytes())

# ---- hydro_db: the Capytaine BEM result (plain Capytaine layout, NetCDF-4), 40 kB
# ---- hydro_db (hydro_db_fuzz.cc): odd first byte + a classic NetCDF file; even first byte + the ops that write a
# NetCDF-4 file. The classic seed is the ncgen output of classic.cdl (tests/fuzz/corpus_src), kept as bytes.
classic = (root / "tests/fuzz/corpus_src/classic.nc").read_bytes()
put("hydro_db", "classic_char_dofs", b"\x01" + classic)
put("hydro_db", "classic_truncated", b"\x01" + classic[:200])
DIMS = ["forward_speed", "wave_direction", "omega", "radiating_dof", "influenced_dof", "complex", "three", "other"]
VARS = ["forward_speed", "wave_direction", "omega", "radiating_dof", "influenced_dof", "complex", "added_mass",
        "radiation_damping", "excitation_force", "rao", "drift_force", "rho", "g", "water_depth", "inertia_matrix",
        "hydrostatic_stiffness", "body_name", "motion_reference"]
T_DOUBLE, T_STRING = 0, 5


def dim(name, n):
    return bytes([0, DIMS.index(name), n])


def var(name, t, *dims):
    return bytes([1, VARS.index(name), t, len(dims)] + [DIMS.index(d) for d in dims])


def capytaine_like(with_speed):
    """A plain Capytaine dataset: 2 frequencies, 1 direction, 6 dofs, no rao: the loader computes the RAOs."""
    ops = dim("omega", 2) + dim("wave_direction", 1) + dim("radiating_dof", 6) + dim("influenced_dof", 6)
    ops += dim("complex", 2)
    defs = [("omega", T_DOUBLE, ["omega"]), ("wave_direction", T_DOUBLE, ["wave_direction"]),
            ("radiating_dof", T_STRING, ["radiating_dof"]), ("influenced_dof", T_STRING, ["influenced_dof"]),
            ("complex", T_STRING, ["complex"]),
            ("added_mass", T_DOUBLE, ["omega", "radiating_dof", "influenced_dof"]),
            ("radiation_damping", T_DOUBLE, ["omega", "radiating_dof", "influenced_dof"]),
            ("excitation_force", T_DOUBLE, ["complex", "omega", "wave_direction", "influenced_dof"]),
            ("rho", T_DOUBLE, []), ("g", T_DOUBLE, []), ("water_depth", T_DOUBLE, []),
            ("inertia_matrix", T_DOUBLE, ["influenced_dof", "radiating_dof"]),
            ("hydrostatic_stiffness", T_DOUBLE, ["influenced_dof", "radiating_dof"])]
    if with_speed:
        defs.append(("forward_speed", T_DOUBLE, []))
    for name, t, dims in defs:
        ops += var(name, t, *dims)
    # values in definition order; Number(): k < 200 picks kMenu[k % 16] * (1 + (k // 16) * 0.25)
    one, one25, zero, pi, g, rho, big, inf = 1, 17, 0, 4, 5, 6, 7, 192 + 11  # 203: raw bytes follow; not used
    vals = bytes([one, one25]) + bytes([pi]) + bytes(range(6)) + bytes(range(6)) + bytes([6, 7])
    vals += bytes([big if i % 7 == 0 else zero for i in range(36)]) * 2            # added mass, damping
    vals += bytes([one] * 24)                                                    # excitation
    vals += bytes([rho, g, 11])                                                  # rho, g, water_depth (inf)
    vals += bytes([big if i % 7 == 0 else zero for i in range(36)]) * 2          # inertia, stiffness
    if with_speed:
        vals += bytes([zero])
    return b"\x00" + ops + b"\xff" + vals


put("hydro_db", "structured_capytaine", capytaine_like(True))
put("hydro_db", "structured_capytaine_no_speed", capytaine_like(False))


# ---- dds_command: InstructorFields in dds_command_fuzz.cc's layout
def cmd(action, h=0.0, t=0.0, d=0.0, rudder=0.0, rps=0.0, spectrum=0, gamma=3.3, spread=0.0, comps=0, dirs=1,
        seed=1, ship=b"\0"):
    return struct.pack("<q5dq2d2qQ", action, h, t, d, rudder, rps, spectrum, gamma, spread, comps, dirs, seed) + ship


put("dds_command", "pause", cmd(0))
put("dds_command", "reset", cmd(2))
put("dds_command", "waves_regular", cmd(3, h=2.0, t=8.0, d=1.0))
put("dds_command", "waves_jonswap_spread", cmd(3, h=4.0, t=10.0, d=-1.0, spectrum=1, spread=10.0, comps=64, dirs=9))
put("dds_command", "waves_too_steep", cmd(3, h=20.0, t=3.0))
put("dds_command", "rudder", cmd(4, rudder=0.3))
put("dds_command", "rudder_beyond", cmd(4, rudder=0.7))
put("dds_command", "telegraph_nan", cmd(5, rps=float("nan")))
put("dds_command", "wrong_ship", cmd(1, ship=b"other"))
