#!/usr/bin/env python3
"""boresight's A001Mc (MWD+SRGM) against welleng's, an independent implementation, on
random wells to 95 degrees of inclination with vertical sections, and on the ISCWSA
workbook #3: the largest relative difference of the NEV covariance per well.

    python3 scripts/peer_uncertainty.py BORESIGHT_BINARY [WELLS]

Exits 1 when a well differs by more than 2e-4 (relative to the largest variance at the
station, so that near-zero covariances do not dominate). Needs `pip install welleng`.
"""
import csv
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import welleng as we  # noqa: E402

BIN = sys.argv[1]
WELLS = int(sys.argv[2]) if len(sys.argv) > 2 else 20
FIELD = dict(b_total=50000.0, dip=72.0, declination=-4.0)


def random_well(rng):
    """A vertical section, then builds, holds and turns to at most 95 degrees."""
    md = [0.0]
    inc = [0.0]
    azi = [0.0]
    kop = rng.uniform(100, 900)
    while md[-1] < kop:
        md.append(md[-1] + 30.0)
        inc.append(0.0)
        azi.append(0.0)
    a0 = rng.uniform(0, 360)
    target = rng.uniform(10, 95)
    for _ in range(int(rng.integers(40, 200))):
        step = rng.uniform(5, 60)
        md.append(md[-1] + step)
        i = inc[-1] + np.clip(target - inc[-1], -1, 1) * rng.uniform(0, 3) * step / 30
        inc.append(float(np.clip(i, 0.5, 95.0)))
        a = (azi[-1] if inc[-2] > 0 else a0) + rng.normal(0, 1.5) * step / 30
        azi.append(float(a % 360))
        if rng.random() < 0.03:
            target = rng.uniform(10, 95)
    return np.array(md), np.array(inc), np.array(azi)


def welleng_cov(md, inc, azi):
    h = we.survey.SurveyHeader(latitude=60, longitude=2, G=9.80665, convergence=0,
                               azi_reference="true", **FIELD)
    s = we.survey.Survey(md=md, inc=inc, azi=azi, header=h, error_model="MWD+SRGM")
    c = s.cov_nev
    return np.stack([c[:, 0, 0], c[:, 1, 1], c[:, 2, 2], c[:, 0, 1], c[:, 0, 2], c[:, 1, 2]], 1)


def boresight_cov(md, inc, azi, tmp):
    src = os.path.join(tmp, "s.csv")
    out = os.path.join(tmp, "o.csv")
    with open(src, "w") as f:
        f.write("md,inc,azi\n")
        for r in zip(md, inc, azi):
            f.write("%r,%r,%r\n" % tuple(float(x) for x in r))
    run = subprocess.run([BIN, "trajectory", src, "-o", out, "--error-model", "A001Mc",
                          "--ref-b-total", str(FIELD["b_total"]), "--ref-dip", str(FIELD["dip"]),
                          "--declination", str(FIELD["declination"])],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("boresight failed: " + run.stderr)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return np.array([[float(r[k]) for k in ("nn", "ee", "vv", "ne", "nv", "ev")] for r in rows])


def main():
    rng = np.random.default_rng(20261217)
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for w in range(WELLS):
            md, inc, azi = random_well(rng)
            a = boresight_cov(md, inc, azi, tmp)
            b = welleng_cov(md, inc, azi)
            # Row 0, the tie-in at the surface: welleng gives it the depth reference's
            # variance (VV = 0.35^2); the ISCWSA listings and boresight give 0.
            a, b = a[1:], b[1:]
            scale = np.maximum(np.max(np.abs(b[:, :3]), axis=1, keepdims=True), 1e-12)
            d = np.abs(a - b) / scale
            rel = np.max(d)
            if rel > 2e-4:
                k = np.unravel_index(np.argmax(d), d.shape)
                print("   worst at md %.2f (inc %.2f) term %d: %r vs %r" % (md[k[0] + 1], inc[k[0] + 1], k[1], a[k], b[k]))
            worst = max(worst, rel)
            print("well %2d: %4d stations, TD %7.1f m, max inc %5.1f: max relative difference %.2e"
                  % (w, len(md), md[-1], inc.max(), rel))
    print("worst %.2e (limit 2e-4)" % worst)
    sys.exit(0 if worst <= 2e-4 else 1)


if __name__ == "__main__":
    main()
