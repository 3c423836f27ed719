#!/usr/bin/env python3
"""A continuous log of the tilted-fluxgate probe that moves, spins and shakes, made
independently of the Rust code and its simulator (fixtures/logs/continuous_py.csv and
continuous_py.truth.csv), to check `process --stations every:M` (docs/model.md#stations-while-moving).

Pure Python (math, random): the forward model and the probe of
scripts/make_solve_fixture.py (fixtures/solve/probe.toml); the path is analytic
(inclination and azimuth linear in MD by parts), its positions integrated numerically in
0.01 m steps (not by minimum curvature). The tool moves at 0.5 m/s from MD 0 to 300 m,
turns at 3 deg/s, logs at 50 Hz with 0.0002 g and 5 nT of sensor noise, plus 0.01 g of
vibration and 40 nT of fluxgate noise while it moves; every 50 s the winch jerks the tool
(0.05 g along its axis for 2 s), which the estimator must leave out, and from 400 to 408 s
(MD 200-204) it jerks for 8 s, which leaves the bin MOVING.

truth.csv holds the path every metre of MD (0, 1, ... 300 m): the tests interpolate it at
each bin's MD (the mean MD of the samples a bin used, which a jerk moves off the centre).

    python3 scripts/make_continuous_fixture.py
"""
import math
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_solve_fixture import (ACC_BIAS, ACC_SCALE, B_TOTAL, DECLINATION, DIP, GRAVITY,  # noqa: E402
                                MAG_BIAS, MAG_SCALE, R, apply, axes, ay, az, matmul)

OUT = Path(__file__).resolve().parent.parent / "fixtures" / "logs"
RATE, SPEED, SPIN = 50.0, 0.5, 3.0  # Hz, m/s, deg/s
END = 300.0


def direction(md):
    """Inclination and true azimuth (degrees) along the path."""
    inc = 0.0 if md < 50 else min(30.0, (md - 50.0) * 30.0 / 250.0)
    azi = 20.0 if md < 50 else 20.0 + (min(md, END) - 50.0) * 40.0 / 250.0
    return inc, azi


def tangent(md):
    inc, azi = (R(v) for v in direction(md))
    return (math.cos(inc), math.sin(inc) * math.cos(azi), math.sin(inc) * math.sin(azi))


def positions(mds, step=0.01):
    """TVD, north, east at each of `mds` (increasing), by the trapezoid rule."""
    out, p, md, k = [], [0.0, 0.0, 0.0], 0.0, 0
    t0 = tangent(0.0)
    while k < len(mds):
        nxt = min(md + step, mds[k])
        t1 = tangent(nxt)
        for i in range(3):
            p[i] += 0.5 * (t0[i] + t1[i]) * (nxt - md)
        md, t0 = nxt, t1
        if md >= mds[k] - 1e-12:
            out.append(tuple(p))
            k += 1
    return out


def main():
    rng = random.Random(20261216)
    s = axes()
    n = int(END / SPEED * RATE)
    tf0 = rng.uniform(0, 360)
    rows = []
    for i in range(n + 1):
        t = i / RATE
        md = min(END, SPEED * t)
        inc, azi_true = direction(md)
        tf = (tf0 + SPIN * t) % 360.0
        azi_mag = (azi_true - DECLINATION) % 360.0
        c = matmul(az(R(tf)), matmul(ay(R(inc)), az(R(azi_mag))))
        g = apply(c, [0.0, 0.0, GRAVITY])
        m = apply(c, [B_TOTAL * math.cos(R(DIP)), 0.0, B_TOTAL * math.sin(R(DIP))])
        jolt = 0.05 if ((t % 50.0) < 2.0 and t > 1.0) or 400.0 <= t < 408.0 else 0.0
        g = [g[0] + rng.gauss(0, 0.01), g[1] + rng.gauss(0, 0.01), g[2] + jolt + rng.gauss(0, 0.01)]
        raw_g = [ACC_SCALE[k] * g[k] + ACC_BIAS[k] + rng.gauss(0, 2e-4) for k in range(3)]
        sm = apply(s, m)
        raw_m = [MAG_SCALE[k] * sm[k] + MAG_BIAS[k] + rng.gauss(0, 5.0) + rng.gauss(0, 40.0)
                 for k in range(3)]
        rows.append([round(t, 3), *raw_g, *raw_m, md])
    with open(OUT / "continuous_py.csv", "w") as f:
        f.write("time_s,gx,gy,gz,bx,by,bz,md_m\n")
        for r in rows:
            f.write(",".join(f"{v:.8g}" for v in r) + "\n")
    centres = [float(k) for k in range(int(END) + 1)]
    with open(OUT / "continuous_py.truth.csv", "w") as f:
        f.write("# made by scripts/make_continuous_fixture.py: the path every metre of MD\n")
        f.write("md,inc,azi,tvd,north,east,dip,g_total,b_total\n")
        for md, (tvd, north, east) in zip(centres, positions(centres)):
            inc, azi = direction(md)
            f.write(",".join(repr(v) for v in (md, inc, azi, tvd, north, east, DIP, GRAVITY, B_TOTAL)) + "\n")


if __name__ == "__main__":
    main()
