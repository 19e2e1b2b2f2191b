#!/usr/bin/env python3
"""Writes a helm's CAN traffic for the soak test (tests/tools/soak_test.sh) in candump -l format, simulation time:
an hour (or DURATION s) of NMEA 2000 rudder orders (PGN 127245 from the helm at 0x23) every 0.5 s, the way a helm
repeats its order, alternating 10 deg starboard and 10 deg port every 60 s (a slow zig-zag), and telegraph orders
(proprietary PGN 65305, manufacturer 2046, industry 4) at 900 s (60 rpm) and 2700 s (50 rpm).
Usage: soak_helm_log.py OUT [DURATION_S]. Prints the number of frames written."""
import math
import sys


def rudder_frame(deg):
    # instance 0, direction-order bits unset (0xF8: reserved ones), angle order int16 in 1e-4 rad, position n/a
    a = round(math.radians(deg) / 1e-4)
    lo, hi = a & 0xFF, (a >> 8) & 0xFF
    return f"09F10D23#00F8{lo:02X}{hi:02X}FF7FFFFF"


def telegraph_frame(rpm):
    # manufacturer 2046 | reserved 11b | industry 4 = 0x9FFE, engine instance 0, rate order uint16 in 0.25 rpm
    r = round(rpm / 0.25)
    return f"08FF1923#FE9F00{r & 0xFF:02X}{(r >> 8) & 0xFF:02X}7FFFFF"


def main():
    out = sys.argv[1]
    duration = float(sys.argv[2]) if len(sys.argv) > 2 else 3600.0
    frames = []
    k = 0
    while True:
        t = 0.2 + 0.5 * k  # the first order at 0.2 s, then every 0.5 s (under the 2 s watchdog)
        if t >= duration - 0.5:
            break
        frames.append((t, rudder_frame(10 if int(t // 60) % 2 == 0 else -10)))
        k += 1
    for t, rpm in ((900.05, 60), (2700.05, 50)):
        if t < duration:
            frames.append((t, telegraph_frame(rpm)))
    frames.sort(key=lambda f: f[0])
    with open(out, "w") as f:
        for t, fr in frames:
            sec = int(t)
            us = round((t - sec) * 1e6)
            f.write(f"({sec:010d}.{us:06d}) vcan0 {fr}\n")
    print(len(frames))


if __name__ == "__main__":
    main()
