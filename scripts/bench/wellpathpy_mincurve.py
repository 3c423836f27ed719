#!/usr/bin/env python3
"""The peers' timings for the trajectory benchmarks (never a dependency of the tool).

  mincurve: wellpathpy's vectorised numpy minimum curvature over the survey in memory.
  e2e:      what `boresight trajectory SURVEY.csv -o OUT.parquet` does, in Python:
            pyarrow reads the CSV, wellpathpy computes positions, DLS and vertical section,
            pyarrow writes Parquet.

    python3 scripts/bench/wellpathpy_mincurve.py mincurve|e2e|once SURVEY.csv [OUT.parquet]
mincurve and e2e print the best of 5 warm runs inside one interpreter; once does the e2e
work a single time, to be timed as a whole command beside `boresight trajectory`
(interpreter start and imports included, as a user running the script pays them).
"""
import sys
import time

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import wellpathpy as wp


def positions(md, inc, azi):
    tvd, north, east, dls = wp.mincurve.minimum_curvature(md, inc, azi, course_length=30)
    closure = np.arctan2(east[-1], north[-1])
    vsec = north * np.cos(closure) + east * np.sin(closure)
    return tvd, north, east, dls, vsec


def e2e(src, dst):
    t = pacsv.read_csv(src)
    md, inc, azi = (t.column(c).to_numpy() for c in ("md", "inc", "azi"))
    tvd, north, east, dls, vsec = positions(md, inc, azi)
    out = pa.table({"md": md, "inc": inc, "azi": azi, "tvd": tvd, "north": north,
                    "east": east, "dls": dls, "vsec": vsec})
    pq.write_table(out, dst)


def main():
    mode, src = sys.argv[1], sys.argv[2]
    best = float("inf")
    if mode == "mincurve":
        t = pacsv.read_csv(src)
        md, inc, azi = (t.column(c).to_numpy() for c in ("md", "inc", "azi"))
        for _ in range(5):
            t0 = time.perf_counter()
            wp.mincurve.minimum_curvature(md, inc, azi, course_length=30)
            best = min(best, time.perf_counter() - t0)
    elif mode == "once":
        e2e(src, sys.argv[3])
        return
    else:
        dst = sys.argv[3]
        for _ in range(5):
            t0 = time.perf_counter()
            e2e(src, dst)
            best = min(best, time.perf_counter() - t0)
    print(f"{mode}: best of 5 = {best:.4f} s")


if __name__ == "__main__":
    main()
