#!/usr/bin/env python3
"""boresight's gyro models against welleng 0.30's, an independent evaluation of the same
ISCWSA JSON definitions: GYRO-NS (A020Gb), GYRO-NS-CT (A021Gc, stationary to 15 degrees then
continuous) and GYRO-MWD (A019Gb), on random wells to 85 degrees of inclination (the two
stationary tools fail at 90, "Tool model fails at 90 deg inclination"): the largest
relative difference of the NEV covariance per well and model.

GYRO-NS-CT is checked without its gyrocompass terms (GXY-B1S, GXY-B2S, GXY-G4, GXY-RN),
which welleng evaluates at each continuous station's own inclination where boresight holds
them from the initialisation (SPE 90408 Fig. C1 box 9, which Appendix E's example #3
confirms; docs/validation.md): its continuous drift and random walk, depth, misalignment
and accelerometer terms must agree; the whole model's difference is reported.

    python3 scripts/peer_gyro.py BORESIGHT_BINARY [WELLS]

Exits 1 when a well differs by more than the limit (relative to the largest variance at
the station). Needs `pip install welleng` (scripts/requirements.txt).
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import welleng as we  # noqa: E402

BIN = sys.argv[1]
WELLS = int(sys.argv[2]) if len(sys.argv) > 2 else 10
FIELD = dict(b_total=50000.0, dip=72.0, declination=-4.0)
LATITUDE = 60.0
MODELS = {"A020Gb": "GYRO-NS", "A021Gc": "GYRO-NS-CT", "A019Gb": "GYRO-MWD"}
LIMIT = 2e-4
# The terms the two readings hold differently (see above).
HELD = {"GXY-B1S", "GXY-B2S", "GXY-G4", "GXY-RN"}
MODELS_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "crates",
                          "uncertainty", "models", "generic_iscwsa")


def random_well(rng):
    """A vertical section, then builds, holds and turns to at most 85 degrees."""
    md, inc, azi = [0.0], [0.0], [0.0]
    kop = rng.uniform(100, 900)
    while md[-1] < kop:
        md.append(md[-1] + 30.0)
        inc.append(0.0)
        azi.append(0.0)
    a0 = rng.uniform(0, 360)
    target = rng.uniform(10, 85)
    for _ in range(int(rng.integers(40, 200))):
        step = rng.uniform(5, 60)
        md.append(md[-1] + step)
        i = inc[-1] + np.clip(target - inc[-1], -1, 1) * rng.uniform(0, 3) * step / 30
        inc.append(float(np.clip(i, 0.5, 85.0)))
        a = (azi[-1] if inc[-2] > 0 else a0) + rng.normal(0, 1.5) * step / 30
        azi.append(float(a % 360))
        if rng.random() < 0.03:
            target = rng.uniform(10, 85)
    return np.array(md), np.array(inc), np.array(azi)


def welleng_cov(md, inc, azi, name, without=()):
    h = we.survey.SurveyHeader(latitude=LATITUDE, longitude=2, G=9.80665, convergence=0,
                               azi_reference="true", **FIELD)
    s = we.survey.Survey(md=md, inc=inc, azi=azi, header=h, error_model=name)
    c = s.cov_nev
    for term in without:
        # welleng's per-term covariance, 3 x 3 x stations.
        t = np.asarray(s.err.errors.errors[term].cov_NEV)
        c = c - (t if t.shape == c.shape else np.moveaxis(t, -1, 0))
    return np.stack([c[:, 0, 0], c[:, 1, 1], c[:, 2, 2], c[:, 0, 1], c[:, 0, 2], c[:, 1, 2]], 1)


def without_terms(model, terms, tmp):
    """A copy of the bundled model file without `terms` (read with
    --accept-modified-model, its hash no longer the published one)."""
    with open(os.path.join(MODELS_DIR, model + ".json")) as f:
        m = json.load(f)
    m["terms"] = [t for t in m["terms"] if t["term"] not in terms]
    path = os.path.join(tmp, model + "-partial.json")
    with open(path, "w") as f:
        json.dump(m, f)
    return path


def boresight_cov(md, inc, azi, model, tmp, extra=()):
    src = os.path.join(tmp, "s.csv")
    out = os.path.join(tmp, "o.csv")
    with open(src, "w") as f:
        f.write("md,inc,azi\n")
        for r in zip(md, inc, azi):
            f.write("%r,%r,%r\n" % tuple(float(x) for x in r))
    run = subprocess.run([BIN, "trajectory", src, "-o", out, "--error-model", model,
                          "--ref-b-total", str(FIELD["b_total"]), "--ref-dip", str(FIELD["dip"]),
                          "--declination", str(FIELD["declination"]),
                          "--latitude", str(LATITUDE), *extra],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("boresight failed: " + run.stderr)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return np.array([[float(r[k]) for k in ("nn", "ee", "vv", "ne", "nv", "ev")] for r in rows])


def relative(a, b):
    """The largest difference relative to the largest variance at the station, the tie-in
    row apart."""
    a, b = a[1:], b[1:]
    scale = np.maximum(np.max(np.abs(b[:, :3]), axis=1, keepdims=True), 1e-12)
    return float(np.max(np.abs(a - b) / scale))


def main():
    rng = np.random.default_rng(20261220)
    worst = {m: 0.0 for m in MODELS}
    with tempfile.TemporaryDirectory() as tmp:
        for w in range(WELLS):
            md, inc, azi = random_well(rng)
            for model, name in MODELS.items():
                if model == "A021Gc":
                    whole = relative(boresight_cov(md, inc, azi, model, tmp),
                                     welleng_cov(md, inc, azi, name))
                    print("well %2d %-10s: whole model (held terms read otherwise) %.2e"
                          % (w, name, whole))
                    a = boresight_cov(md, inc, azi, without_terms(model, HELD, tmp), tmp,
                                      ["--accept-modified-model"])
                    b = welleng_cov(md, inc, azi, name, HELD)
                else:
                    a = boresight_cov(md, inc, azi, model, tmp)
                    b = welleng_cov(md, inc, azi, name)
                # Row 0, the tie-in at the surface: welleng gives it the depth reference's
                # variance; the ISCWSA listings and boresight give 0.
                a, b = a[1:], b[1:]
                scale = np.maximum(np.max(np.abs(b[:, :3]), axis=1, keepdims=True), 1e-12)
                d = np.abs(a - b) / scale
                rel = float(np.max(d))
                if rel > LIMIT:
                    k = np.unravel_index(np.argmax(d), d.shape)
                    print("   %s worst at md %.2f (inc %.2f) element %d: %r vs %r"
                          % (name, md[k[0] + 1], inc[k[0] + 1], k[1], a[k], b[k]))
                worst[model] = max(worst[model], rel)
                print("well %2d %-10s: %4d stations, TD %7.1f m, max inc %5.1f: max relative difference %.2e"
                      % (w, name, len(md), md[-1], inc.max(), rel))
    for model, name in MODELS.items():
        print("%-10s worst %.2e (limit %.0e)" % (name, worst[model], LIMIT))
    sys.exit(0 if max(worst.values()) <= LIMIT else 1)


if __name__ == "__main__":
    main()
