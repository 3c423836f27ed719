#!/usr/bin/env python3
"""Random wells through `boresight trajectory` and through wellpathpy (an independent
implementation, numpy), in metres and in feet; prints the worst position difference per
km (per 1000 ft) of hole and the worst DLS difference. Exits 1 beyond 1e-6 per km.

    pip install wellpathpy
    python3 scripts/compare_wellpathpy.py target/release/boresight [WELLS] [SEED]

A comparison with a peer, never a dependency of the tool.
"""
import csv
import math
import os
import random
import subprocess
import sys
import tempfile

import numpy as np
import wellpathpy as wp

LIMIT_PER_KM = 1e-6


def random_well(rng, unit):
    """A few hundred stations: builds, holds, turns through north, horizontal and
    upward-turning sections, course lengths from 1 to 60 m (or ft x 3.28)."""
    n = rng.randint(20, 400)
    scale = 1.0 if unit == "m" else 1 / 0.3048
    md, inc, azi = [0.0], [0.0], [rng.uniform(0, 360)]
    for _ in range(n - 1):
        md.append(md[-1] + rng.uniform(1, 60) * scale)
        inc.append(min(max(inc[-1] + rng.gauss(0, 3), 0.0), 120.0))
        azi.append((azi[-1] + rng.gauss(0, 4)) % 360.0)
    return md, inc, azi


def run_boresight(exe, md, inc, azi, unit, tmp):
    src, dst = os.path.join(tmp, "s.csv"), os.path.join(tmp, "t.csv")
    with open(src, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["md", "inc", "azi"])
        w.writerows(zip(map(repr, md), map(repr, inc), map(repr, azi)))
    subprocess.run([exe, "trajectory", src, "-o", dst, "--units", unit],
                   check=True, stderr=subprocess.DEVNULL)
    with open(dst) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in ("md", "tvd", "north", "east", "dls")}


def main():
    exe = sys.argv[1]
    wells = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 2026)
    worst = {"m": 0.0, "ft": 0.0}
    worst_dls = {"m": 0.0, "ft": 0.0}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(wells):
            unit = "m" if i % 2 == 0 else "ft"
            md, inc, azi = random_well(rng, unit)
            ours = run_boresight(exe, md, inc, azi, unit, tmp)
            course = 30 if unit == "m" else 100
            tvd, north, east, dls = wp.mincurve.minimum_curvature(
                np.array(md), np.array(inc), np.array(azi), course_length=course)
            # Per 1000 units of hole in the well's own unit: m per km, ft per 1000 ft.
            km = (md[-1] - md[0]) / 1000.0
            diff = max(np.max(np.abs(ours["tvd"] - tvd)), np.max(np.abs(ours["north"] - north)),
                       np.max(np.abs(ours["east"] - east)))
            worst[unit] = max(worst[unit], diff / max(km, 1e-3))
            # wellpathpy's first DLS is 0 by definition (no interval above it); so is ours.
            worst_dls[unit] = max(worst_dls[unit], float(np.max(np.abs(ours["dls"] - dls))))
    ok = True
    for unit in ("m", "ft"):
        print(f"{unit}: worst position difference {worst[unit]:.3e} {unit} per 1000 {unit}; "
              f"worst DLS difference {worst_dls[unit]:.3e} deg per {30 if unit == 'm' else 100} {unit}")
        ok &= worst[unit] <= LIMIT_PER_KM
    print(f"{wells} wells: {'within' if ok else 'BEYOND'} {LIMIT_PER_KM:g} per km")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
