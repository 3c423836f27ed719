#!/usr/bin/env python3
"""boresight's clearance against welleng's IscwsaClearance (an independent implementation
that also searches between reference stations, `minimize_sf`), on random pads where the
offsets cross the reference's path between its stations: the minimum SF per offset, and
how much lower it is than the minimum at the stations alone.

    python3 scripts/peer_clearance.py BORESIGHT_BINARY [PADS]

Both tools evaluate MWD+SRGM (A001Mc) in the same field, no hole radii, k 3.5, sigma_pa
0.5 m, surface margin 0.3 m. Exits 1 when a minimum SF below 5 differs by more than 0.05.
Needs `pip install welleng` (scripts/requirements.txt).
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import welleng as we  # noqa: E402

BIN = sys.argv[1]
PADS = int(sys.argv[2]) if len(sys.argv) > 2 else 10
FIELD = dict(b_total=50000.0, dip=72.0, declination=-4.0)
LIMIT = 0.05


def build_hold(kop, rate, inc_max, azi, td, step=30.0):
    """Vertical to `kop`, `rate` deg/30 m to `inc_max` on `azi`, held to `td`."""
    md = np.arange(0.0, td + 1e-9, step)
    inc = np.clip((md - kop) * rate / 30.0, 0.0, inc_max)
    return md, inc, np.where(inc > 0, azi, 0.0)


def positions(md, inc, azi, start):
    """Minimum curvature from `start` (north, east, tvd)."""
    out = [np.array(start, dtype=float)]
    i, a = np.radians(inc), np.radians(azi)
    for k in range(1, len(md)):
        cos_dl = math.cos(i[k] - i[k - 1]) - math.sin(i[k - 1]) * math.sin(i[k]) * (1 - math.cos(a[k] - a[k - 1]))
        dl = math.acos(max(-1.0, min(1.0, cos_dl)))
        rf = 1.0 if dl < 1e-9 else 2 / dl * math.tan(dl / 2)
        h = (md[k] - md[k - 1]) / 2 * rf
        step = h * np.array([
            math.sin(i[k - 1]) * math.cos(a[k - 1]) + math.sin(i[k]) * math.cos(a[k]),
            math.sin(i[k - 1]) * math.sin(a[k - 1]) + math.sin(i[k]) * math.sin(a[k]),
            math.cos(i[k - 1]) + math.cos(i[k]),
        ])
        out.append(out[-1] + step)
    return np.array(out)


def pad(rng):
    """A reference from (0, 0) and three offsets from slots 10-25 m away, each aimed at a
    point 1-40 m from the reference's path in its upper half."""
    azi = rng.uniform(0, 360)
    ref = build_hold(rng.uniform(200, 500), rng.uniform(2, 4), rng.uniform(30, 60), azi, 2000.0)
    ref_pos = positions(*ref, (0.0, 0.0, 0.0))
    offsets = []
    for _ in range(3):
        # Aim at a point of the reference's hold, missed by a few metres.
        k = int(rng.integers(len(ref[0]) // 5, len(ref[0]) // 2))
        miss = rng.normal(0, 1, 3)
        target = ref_pos[k] + miss / np.linalg.norm(miss) * rng.uniform(1, 40)
        bearing = rng.uniform(0, 2 * math.pi)
        slot = np.array([math.cos(bearing), math.sin(bearing), 0.0]) * rng.uniform(10, 25)
        d = target - slot
        horiz = math.hypot(d[0], d[1])
        o_azi = math.degrees(math.atan2(d[1], d[0])) % 360
        # A build-hold from the slot whose hold points at the target: solve for the
        # inclination by bisection on the horizontal reach at the target's TVD.
        kop = rng.uniform(100, 300)
        rate = 3.0
        lo, hi = 1.0, 80.0
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            r = 30 * 180 / (math.pi * rate)
            build_md = mid * 30 / rate
            reach_b = r * (1 - math.cos(math.radians(mid)))
            tvd_b = kop + r * math.sin(math.radians(mid))
            reach = reach_b + max(d[2] - tvd_b, 0) * math.tan(math.radians(mid))
            lo, hi = (mid, hi) if reach < horiz else (lo, mid)
        md, inc, az = build_hold(kop, rate, mid, o_azi, 2200.0)
        offsets.append((md, inc, az, slot))
    return ref, offsets


def welleng_survey(md, inc, azi, start):
    h = we.survey.SurveyHeader(latitude=60, longitude=2, G=9.80665, convergence=0,
                               azi_reference="true", **FIELD)
    return we.survey.Survey(md=md, inc=inc, azi=azi, header=h, error_model="MWD+SRGM",
                            start_nev=list(start), radius=0.0)


def write_survey(path, md, inc, azi, start):
    p = positions(md, inc, azi, start)
    with open(path, "w") as f:
        f.write("md,inc,azi,tvd,north,east\n")
        for k in range(len(md)):
            f.write("%r,%r,%r,%r,%r,%r\n" % (float(md[k]), float(inc[k]), float(azi[k]),
                                            float(p[k][2]), float(p[k][0]), float(p[k][1])))


def boresight_minima(ref_path, offset_paths, tmp):
    out = os.path.join(tmp, "c.csv")
    cmd = [BIN, "clearance", ref_path]
    for o in offset_paths:
        cmd += ["--offset", o]
    cmd += ["--error-model", "A001Mc", "--ref-b-total", str(FIELD["b_total"]), "--ref-dip",
            str(FIELD["dip"]), "--declination", str(FIELD["declination"]), "-o", out]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode not in (0, 3):
        sys.exit("boresight failed: " + run.stderr)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    found = {}
    for r in rows:
        name = r["offset"]
        sf = float(r["sf"])
        all_, stations = found.get(name, (math.inf, math.inf))
        found[name] = (min(all_, sf), min(stations, sf) if r["ref_point"] == "station" else stations)
    return [found[os.path.splitext(os.path.basename(o))[0]] for o in offset_paths]


def main():
    rng = np.random.default_rng(20261218)
    worst = 0.0
    compared = 0
    lowered = []
    with tempfile.TemporaryDirectory() as tmp:
        for p in range(PADS):
            ref, offsets = pad(rng)
            ref_path = os.path.join(tmp, f"ref{p}.csv")
            write_survey(ref_path, *ref, (0.0, 0.0, 0.0))
            paths = []
            for j, (md, inc, azi, slot) in enumerate(offsets):
                path = os.path.join(tmp, f"pad{p}_off{j}.csv")
                write_survey(path, md, inc, azi, (slot[0], slot[1], 0.0))
                paths.append(path)
            ours = boresight_minima(ref_path, paths, tmp)
            r_survey = welleng_survey(*ref, (0.0, 0.0, 0.0))
            for (md, inc, azi, slot), (ours_min, ours_stations) in zip(offsets, ours):
                o_survey = welleng_survey(md, inc, azi, (slot[0], slot[1], 0.0))
                c = we.clearance.IscwsaClearance(r_survey, o_survey, k=3.5, sigma_pa=0.5, Sm=0.3)
                theirs = float(np.nanmin(c.sf))
                if min(ours_min, theirs) < 5.0:
                    worst = max(worst, abs(ours_min - theirs))
                    compared += 1
                lowered.append(ours_stations - ours_min)
                print(f"pad {p}: min SF boresight {ours_min:.4f} (stations alone {ours_stations:.4f}), "
                      f"welleng {theirs:.4f}, difference {ours_min - theirs:+.4f}")
    print(f"{compared} offsets with a minimum SF below 5: worst difference {worst:.4f} (limit {LIMIT}); "
          f"the search between stations lowered the minimum by up to {max(lowered):.3f}")
    if worst > LIMIT:
        sys.exit(1)


if __name__ == "__main__":
    main()
