#!/usr/bin/env python3
"""Station readings of the tilted-fluxgate probe inside a magnetised drill string, made
independently of the Rust code, to check multi-station analysis (`solve --msa`).

Writes fixtures/msa/{stations.csv, joint.csv, truth.csv, east_west.csv}. Pure Python (math only), with
the forward model of scripts/make_solve_fixture.py (docs/model.md (frames, tilted fluxgates, the sensor model)) and its
probe (fixtures/solve/probe.toml): the drill string adds 350 nT along the tool axis and
(25, -40) nT across it, in the body frame, before the fluxgates see the field. joint.csv is
the same run (same noise) but for one station (MD 1300) next to a steel joint that adds
900 nT across the tool: an outlier MSA must leave out and name. 81 stations
over 2.5 km: a build to 60 degrees turning from 35 to 93.5 degrees true azimuth, then to
88 degrees inclination near magnetic east, where the last stations are too close to
east-west for the axial term. Toolfaces are random, readings carry 1 nT and 0.0001 g of
noise (what a 10 s station averages down to).

truth.csv: md, inc, azi (true), dip, and tvd, north, east by minimum curvature written out
here. east_west.csv: 12 stations all within 10 degrees of horizontal magnetic east-west
(a run MSA must refuse).

    python3 scripts/make_msa_fixture.py
"""
import math
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_solve_fixture import (ACC_BIAS, ACC_SCALE, B_TOTAL, DECLINATION, DIP, GRAVITY,  # noqa: E402
                                MAG_BIAS, MAG_SCALE, R, apply, axes, ay, az, matmul)

OUT = Path(__file__).resolve().parent.parent / "fixtures" / "msa"
INTERFERENCE = [25.0, -40.0, 350.0]  # body x, y, z (axial), nT
JOINT = [0.0, 900.0, 0.0]
NOISE_NT, NOISE_G = 1.0, 1e-4


def readings(rng, s, inc, azi_true, tf, extra=(0.0, 0.0, 0.0)):
    azi_mag = (azi_true - DECLINATION) % 360.0
    c = matmul(az(R(tf)), matmul(ay(R(inc)), az(R(azi_mag))))
    g = apply(c, [0.0, 0.0, GRAVITY])
    m = apply(c, [B_TOTAL * math.cos(R(DIP)), 0.0, B_TOTAL * math.sin(R(DIP))])
    m = [m[k] + INTERFERENCE[k] + extra[k] for k in range(3)]
    raw_g = [ACC_SCALE[k] * g[k] + ACC_BIAS[k] + rng.gauss(0, NOISE_G) for k in range(3)]
    sm = apply(s, m)
    raw_m = [MAG_SCALE[k] * sm[k] + MAG_BIAS[k] + rng.gauss(0, NOISE_NT) for k in range(3)]
    return raw_g, raw_m


def min_curvature(stations):
    """(md, inc, azi) degrees -> (tvd, north, east) from the origin, written out."""
    out = [(0.0, 0.0, 0.0)]
    prev = (0.0, 0.0, 0.0)
    for md, inc, azi in stations:
        md0, i0, a0 = prev
        i1, i2, a1, a2 = R(i0), R(inc), R(a0), R(azi)
        cos_dl = math.cos(i2 - i1) - math.sin(i1) * math.sin(i2) * (1 - math.cos(a2 - a1))
        dl = math.acos(max(-1.0, min(1.0, cos_dl)))
        rf = 1.0 if dl < 1e-9 else 2.0 / dl * math.tan(dl / 2.0)
        h = (md - md0) / 2.0 * rf
        tvd, n, e = out[-1]
        out.append((tvd + h * (math.cos(i1) + math.cos(i2)),
                    n + h * (math.sin(i1) * math.cos(a1) + math.sin(i2) * math.cos(a2)),
                    e + h * (math.sin(i1) * math.sin(a1) + math.sin(i2) * math.sin(a2))))
        prev = (md, inc, azi)
    return out[1:]


def write(path, header, rows, comment=None):
    with open(path, "w") as f:
        if comment:
            f.write(f"# {comment}\n")
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(repr(v) for v in row) + "\n")


def main():
    rng = random.Random(20261216)
    s = axes()
    OUT.mkdir(parents=True, exist_ok=True)
    plan = []
    for i in range(81):
        md = 100.0 + 30.0 * i
        inc = min(60.0, 0.5 + 2.0 * i) if md < 1900 else min(88.0, 60.0 + 2.0 * (md - 1900) / 30.0)
        azi = min(93.5, 35.0 + 1.2 * i)
        plan.append((md, inc, azi))
    stations, joint = [], []
    for md, inc, azi in plan:
        tf, state = rng.uniform(0, 360), rng.getstate()
        g, m = readings(rng, s, inc, azi, tf)
        stations.append([md, *g, *m])
        if md == 1300.0:
            rng.setstate(state)  # the same noise, and the joint's field
            g, m = readings(rng, s, inc, azi, tf, JOINT)
        joint.append([md, *g, *m])
    positions = min_curvature(plan)
    write(OUT / "stations.csv", ["md", "gx", "gy", "gz", "bx", "by", "bz"], stations)
    write(OUT / "joint.csv", ["md", "gx", "gy", "gz", "bx", "by", "bz"], joint)
    write(OUT / "truth.csv", ["md", "inc", "azi", "dip", "tvd", "north", "east"],
          [[md, inc, azi, DIP, *p] for (md, inc, azi), p in zip(plan, positions)],
          "made by scripts/make_msa_fixture.py: the attitudes and positions the readings were made from")
    ew = []
    for i in range(12):
        g, m = readings(rng, s, 85.0 + 0.2 * i, 90.0 + DECLINATION + i - 6, rng.uniform(0, 360))
        ew.append([1000.0 + 30.0 * i, *g, *m])
    write(OUT / "east_west.csv", ["md", "gx", "gy", "gz", "bx", "by", "bz"], ew)


if __name__ == "__main__":
    main()
