#!/usr/bin/env python3
"""The field scan at scale: a synthetic field of 2,000 wells on 40 pads, a new well on one
pad, scanned against the whole field and against its 10 nearest wells alone, side by side
with welleng's IscwsaClearance on those 10 (a user's loop over them). Runs interleaved,
the median of each reported; the peak memory of the whole-field scan.

    python3 scripts/bench/field_scan.py BORESIGHT_BINARY [ROUNDS] [--wells N] [--pads P]

Every tool evaluates MWD+SRGM (A001Mc) in the same field, no hole radii, k 3.5. welleng
comes from scripts/requirements.txt. The field is written under a temporary folder.
"""
import argparse
import csv
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from make_field_fixture import make_field  # noqa: E402

warnings.filterwarnings("ignore")
import welleng as we  # noqa: E402

FIELD = dict(b_total=50000.0, dip=72.0, declination=-4.0)
MODEL = ["--error-model", "A001Mc", "--ref-b-total", "50000", "--ref-dip", "72",
         "--declination", "-4"]


def timed(cmd):
    start = time.perf_counter()
    run = subprocess.run(cmd, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if run.returncode not in (0, 3):
        sys.exit(f"{' '.join(cmd)} failed: {run.stderr}")
    return elapsed, run


def welleng_survey(md, inc, azi, slot):
    h = we.survey.SurveyHeader(latitude=60, longitude=2, G=9.80665, convergence=0,
                               azi_reference="true", **FIELD)
    return we.survey.Survey(md=md, inc=inc, azi=azi, header=h, error_model="MWD+SRGM",
                            start_nev=[slot[0], slot[1], 0.0], radius=0.0)


def welleng_loop(ref, nearest, surveys):
    start = time.perf_counter()
    r = welleng_survey(*ref)
    minima = {}
    for name in nearest:
        _, md, inc, azi, slot = surveys[name]
        o = welleng_survey(md, inc, azi, slot)
        c = we.clearance.IscwsaClearance(r, o, k=3.5, sigma_pa=0.5, Sm=0.3)
        minima[name] = float(np.nanmin(c.sf))
    return time.perf_counter() - start, minima


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("rounds", nargs="?", type=int, default=3)
    ap.add_argument("--wells", type=int, default=2000)
    ap.add_argument("--pads", type=int, default=40)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as root:
        ref, ref_survey, surveys = make_field(root, a.wells, a.pads, 20261219, pad_spacing=2000.0)
        stations = sum(len(s[1]) for s in surveys.values())
        print(f"field: {len(surveys)} wells on {a.pads} pads, {stations} stations; "
              f"reference {len(ref_survey[0])} stations")
        field_cmd = [a.binary, "scan", ref, "--field", os.path.join(root, "wells"), *MODEL,
                     "-o", os.path.join(root, "rows.csv"), "--summary",
                     os.path.join(root, "summary.csv")]
        # The first run alone, for the peak memory of the whole-field scan.
        elapsed, run = timed(field_cmd)
        peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        print(run.stderr.strip().splitlines()[0])
        with open(os.path.join(root, "rows.csv")) as f:
            rows = list(csv.DictReader(f))
        least = {}
        for r in rows:
            least[r["offset"]] = min(least.get(r["offset"], math.inf), float(r["cc_dist"]))
        nearest = sorted(least, key=least.get)[:10]
        near = os.path.join(root, "near10")
        os.makedirs(near)
        for name in nearest:
            os.symlink(surveys[name][0], os.path.join(near, name + ".csv"))
        near_cmd = [a.binary, "scan", ref, "--field", near, *MODEL, "-o",
                    os.path.join(root, "near_rows.csv"), "--summary",
                    os.path.join(root, "near_summary.csv")]
        times = {"field": [elapsed], "near10": [], "welleng10": []}
        minima = {}
        for _ in range(a.rounds):
            times["near10"].append(timed(near_cmd)[0])
            t, minima = welleng_loop(ref_survey, nearest, surveys)
            times["welleng10"].append(t)
            times["field"].append(timed(field_cmd)[0])
        with open(os.path.join(root, "near_summary.csv")) as f:
            ours = {r["well"]: float(r["min_sf"]) for r in csv.DictReader(f)}
        worst = max(abs(ours[n] - minima[n]) for n in nearest if min(ours[n], minima[n]) < 5)\
            if any(min(ours[n], minima[n]) < 5 for n in nearest) else 0.0
        med = {k: statistics.median(v) for k, v in times.items()}
        print(f"whole field ({len(surveys)} wells, {len(least)} within 1000 m): "
              f"{med['field']:.3f} s (runs {', '.join(f'{x:.3f}' for x in times['field'])}); "
              f"peak RSS {peak_mb:.0f} MB")
        print(f"10 nearest alone: {med['near10']:.3f} s "
              f"(runs {', '.join(f'{x:.3f}' for x in times['near10'])})")
        print(f"welleng IscwsaClearance, the same 10: {med['welleng10']:.3f} s "
              f"(runs {', '.join(f'{x:.3f}' for x in times['welleng10'])})")
        print(f"field / 10 nearest: {med['field'] / med['near10']:.1f}x; "
              f"welleng / boresight on the 10: {med['welleng10'] / med['near10']:.0f}x; "
              f"welleng on 10 / boresight on the field: {med['welleng10'] / med['field']:.1f}x")
        print(f"min SF on the 10 nearest: worst difference from welleng {worst:.4f} (SF < 5)")


if __name__ == "__main__":
    main()
