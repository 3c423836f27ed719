#!/usr/bin/env python3
"""A synthetic field of wells: pads of build-and-hold wells, their slots 2.5 m apart, each
well a survey CSV whose first row gives its slot (tvd, north, east), in a folder per pad;
and a new well on the first pad. What `fixtures/field/` holds (4 pads of 6) and what
`scripts/bench/field_scan.py` scans at scale (40 pads of 50).

    python3 scripts/make_field_fixture.py [OUT_DIR] [--wells N] [--pads P] [--seed S]

Deterministic for a seed (numpy's PCG64). The new well is `new-well.csv` beside the
`wells/` folder; one well of the first pad is aimed at a point 4 m below the new well's
path between two of its stations (its hold then crosses that path closer still), so that
the field has a well to stop for.
"""
import argparse
import math
import os

import numpy as np

STEP = 30.0


def build_hold(kop, rate, inc_max, azi, td):
    """Vertical to `kop`, `rate` deg/30 m to `inc_max` towards `azi`, held to `td`."""
    md = np.arange(0.0, td + 1e-9, STEP)
    inc = np.clip((md - kop) * rate / 30.0, 0.0, inc_max)
    return md, inc, np.where(inc > 0, azi, 0.0)


def random_well(rng, td_range=(1200, 2500)):
    return build_hold(rng.uniform(150, 600), rng.uniform(1.5, 3.5), rng.uniform(15, 75),
                      rng.uniform(0, 360), rng.uniform(*td_range))


def positions(md, inc, azi, slot):
    """Minimum curvature from the slot (north, east, tvd 0)."""
    out = [np.array([slot[0], slot[1], 0.0])]
    i, a = np.radians(inc), np.radians(azi)
    for k in range(1, len(md)):
        cos_dl = math.cos(i[k] - i[k - 1]) - math.sin(i[k - 1]) * math.sin(i[k]) * (1 - math.cos(a[k] - a[k - 1]))
        dl = math.acos(max(-1.0, min(1.0, cos_dl)))
        rf = 1.0 if dl < 1e-9 else 2 / dl * math.tan(dl / 2)
        h = (md[k] - md[k - 1]) / 2 * rf
        out.append(out[-1] + h * np.array([
            math.sin(i[k - 1]) * math.cos(a[k - 1]) + math.sin(i[k]) * math.cos(a[k]),
            math.sin(i[k - 1]) * math.sin(a[k - 1]) + math.sin(i[k]) * math.sin(a[k]),
            math.cos(i[k - 1]) + math.cos(i[k]),
        ]))
    return np.array(out)


def aimed_at(target, slot, kop=200.0, rate=3.0, td=2000.0):
    """A build-and-hold from `slot` whose hold passes through `target` (north, east, tvd):
    the inclination by bisection on the horizontal reach at the target's depth."""
    d = np.asarray(target) - np.array([slot[0], slot[1], 0.0])
    horiz = math.hypot(d[0], d[1])
    azi = math.degrees(math.atan2(d[1], d[0])) % 360
    r = 30 * 180 / (math.pi * rate)
    lo, hi = 1.0, 85.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        reach = r * (1 - math.cos(math.radians(mid)))
        tvd_b = kop + r * math.sin(math.radians(mid))
        reach += max(d[2] - tvd_b, 0) * math.tan(math.radians(mid))
        lo, hi = (mid, hi) if reach < horiz else (lo, mid)
    return build_hold(kop, rate, mid, azi, td)


def write_survey(path, md, inc, azi, slot):
    with open(path, "w") as f:
        f.write("md,inc,azi,tvd,north,east\n")
        for k in range(len(md)):
            first = f",0,{slot[0]!r},{slot[1]!r}" if k == 0 else ",,,"
            f.write(f"{float(md[k])!r},{float(inc[k])!r},{float(azi[k])!r}{first}\n")


def make_field(root, wells, pads, seed, pad_spacing=800.0):
    """Writes the field under `root` (`wells/padNN/NAME.csv`, `new-well.csv`); returns the
    new well's path and survey, and every well's {name: (path, md, inc, azi, slot)}."""
    rng = np.random.default_rng(seed)
    per_pad = wells // pads
    cols = math.ceil(math.sqrt(pads))
    new_slot = (11.25, 6.25)
    new = build_hold(400.0, 2.5, 55.0, 30.0, 2400.0)
    new_pos = positions(*new, new_slot)
    surveys = {}
    for p in range(pads):
        centre = (pad_spacing * (p // cols), pad_spacing * (p % cols))
        folder = os.path.join(root, "wells", f"pad{p:02d}")
        os.makedirs(folder, exist_ok=True)
        for w in range(per_pad):
            slot = (centre[0] + 2.5 * (w % 10), centre[1] + 2.5 * (w // 10))
            if p == 0 and w == 1:
                # Aimed 4 m off the new well's path, halfway between two of its stations.
                k = len(new[0]) // 2
                mid = 0.5 * (new_pos[k] + new_pos[k + 1])
                survey = aimed_at(mid + np.array([0.0, 0.0, 4.0]), slot)
            else:
                survey = random_well(rng)
            name = f"P{p:02d}-W{w:02d}"
            path = os.path.join(folder, name + ".csv")
            write_survey(path, *survey, slot)
            surveys[name] = (path, *survey, slot)
    ref = os.path.join(root, "new-well.csv")
    write_survey(ref, *new, new_slot)
    return ref, (*new, new_slot), surveys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out", nargs="?", default="fixtures/field")
    ap.add_argument("--wells", type=int, default=24)
    ap.add_argument("--pads", type=int, default=4)
    ap.add_argument("--seed", type=int, default=20261219)
    a = ap.parse_args()
    make_field(a.out, a.wells, a.pads, a.seed)
    print(f"{a.out}: {a.wells // a.pads * a.pads} wells on {a.pads} pads, and new-well.csv")


if __name__ == "__main__":
    main()
