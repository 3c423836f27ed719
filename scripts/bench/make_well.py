#!/usr/bin/env python3
"""A synthetic deviated well for the error-model benchmarks: 1 m course lengths, vertical
to 500 m, a 3°/30 m build to 90°, then horizontal with a slow turn.

    python3 scripts/bench/make_well.py /tmp/well_100k.csv [N]
"""
import math
import sys

path = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 100_000
with open(path, "w") as f:
    f.write("md,inc,azi\n")
    for i in range(n):
        md = float(i)
        inc = 0.0 if md < 500 else min(90.0, (md - 500) * 0.1)
        azi = 0.0 if inc == 0 else (30.0 + 20.0 * math.sin(md * 1e-4)) % 360
        f.write(f"{md!r},{inc!r},{azi!r}\n")
