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
put("hydro_db", "s175_capytaine_bem.nc", (root / "config/hydro/s175_capytaine_bem.nc").read_bytes())
put("hydro_db", "not_netcdf", b"CDF\x01\x00\x00\x00\x00")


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
