#!/usr/bin/env python3
"""A synthetic 1M-station survey CSV for the trajectory benchmarks (same well as
crates/survey/benches/minimum_curvature.rs: 1 m course lengths, smooth drift).

    python3 scripts/bench/make_survey.py /tmp/survey_1m.csv [N]
"""
import math
import sys

path = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
with open(path, "w") as f:
    f.write("md,inc,azi\n")
    for i in range(n):
        x = float(i)
        inc = min(0.2 + 1.2 * abs(math.sin(x * 1e-4)), 3.0)
        azi = (x * 3e-4) % (2 * math.pi)
        f.write(f"{x!r},{math.degrees(inc)!r},{math.degrees(azi)!r}\n")
