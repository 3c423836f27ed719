#!/usr/bin/env python3
"""A clearance benchmark set: a 10,000-station reference well and 20 offset wells of
10,000 stations each, from slots 5 m apart on a 4 x 5 grid, each building to 60 degrees on
its own azimuth (1 m course lengths). Each file's first row carries its slot (tvd, north,
east), so `boresight clearance` ties it in there.

    python3 scripts/bench/make_clearance_set.py /tmp/clr [STATIONS] [OFFSETS]
"""
import math
import os
import sys

out = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 10_000
offsets = int(sys.argv[3]) if len(sys.argv) > 3 else 20
os.makedirs(out, exist_ok=True)


def write(path, north, east, azimuth, kop):
    with open(path, "w") as f:
        f.write("md,inc,azi,tvd,north,east\n")
        for k in range(n):
            md = float(k)
            inc = 0.0 if md < kop else min(60.0, (md - kop) * 0.1)
            azi = (azimuth + 0.001 * md) % 360.0 if inc > 0 else 0.0
            if k == 0:
                f.write(f"{md},{inc},{azi},0,{north},{east}\n")
            else:
                f.write(f"{md},{inc},{azi},,,\n")


write(os.path.join(out, "reference.csv"), 0.0, 0.0, 45.0, 400.0)
for i in range(offsets):
    row, col = divmod(i, 5)
    write(os.path.join(out, f"offset_{i:02d}.csv"), 5.0 * (row + 1), 5.0 * col,
          (45.0 + 17.0 * i) % 360.0, 300.0 + 20.0 * i)
