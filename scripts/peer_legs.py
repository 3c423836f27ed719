#!/usr/bin/env python3
"""boresight's survey programs (`boresight well`) against two independent evaluations, on
random wells of three legs: MWD+IFR1 (A005Mc) in the top hole, then two runs of MWD+SRGM
(A001Mc), each tie `globals_shared`.

1. The composition of convention C27 written here in numpy over welleng's own per-term
   error vectors (each leg's model evaluated by welleng along the whole well; random terms
   summed as covariances, systematic ones restarted at each tie, well and global ones one
   sum): the same reading of the spec, an independent evaluation of it. Exits 1 when the
   position σ (the square roots of NN, EE, VV) differs by more than 2e-4 of the largest σ
   at a station (the tolerance of `peer_uncertainty.py` for one leg).
2. welleng's `SurveyComposition`, whose reading differs: each section ties on at the
   previous one's last station (that station is the first of both), and its components are
   composed apart (random terms carried across a tie of the same model). Reported, not
   judged, with its own difference from welleng's plain `Survey` of one section (no tie).

    python3 scripts/peer_legs.py BORESIGHT_BINARY [WELLS]

Needs `pip install welleng`.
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
WELLS = int(sys.argv[2]) if len(sys.argv) > 2 else 10
FIELD = dict(b_total=50000.0, dip=72.0, declination=-4.0)
TOOLS = [("A005Mc", "MWD+IFR1"), ("A001Mc", "MWD+SRGM"), ("A001Mc", "MWD+SRGM")]
# A third argument names the top leg's tool (id:welleng name), e.g. A020Gb:GYRO-NS, a
# north-seeking gyro in the top hole.
if len(sys.argv) > 3:
    TOOLS[0] = tuple(sys.argv[3].split(":", 1))
# welleng refuses a well past a model's limit anywhere along it (89 degrees for GYRO-NS).
MAX_INC = 85.0 if len(sys.argv) > 3 else 90.0


def random_well(rng):
    """Vertical to a kick-off, then builds, holds and turns to at most 90 degrees."""
    md, inc, azi = [0.0], [0.0], [0.0]
    kop = rng.uniform(200, 600)
    while md[-1] < kop:
        md.append(md[-1] + 30.0)
        inc.append(0.0)
        azi.append(0.0)
    a0 = rng.uniform(0, 360)
    target = rng.uniform(20, MAX_INC)
    for _ in range(int(rng.integers(60, 150))):
        md.append(md[-1] + 30.0)
        inc.append(float(np.clip(inc[-1] + np.clip(target - inc[-1], -2, 2), 0.5, MAX_INC)))
        azi.append(float(((azi[-1] if inc[-2] > 0 else a0) + rng.normal(0, 1.0)) % 360))
    return np.array(md), np.array(inc), np.array(azi)


def boresight_sigma(md, inc, azi, cuts, tmp):
    bounds = [0] + cuts + [len(md)]
    legs = []
    for i, (tool, _) in enumerate(TOOLS):
        path = os.path.join(tmp, "leg%d.csv" % i)
        with open(path, "w") as f:
            f.write("md,inc,azi\n")
            for k in range(bounds[i], bounds[i + 1]):
                f.write("%r,%r,%r\n" % (float(md[k]), float(inc[k]), float(azi[k])))
        to = "to = %r\n" % float(md[bounds[i + 1] - 1]) if i < 2 else ""
        legs.append('[[leg]]\nsurvey = "%s"\ntool = "%s"\nrun = "r%d"\n%s' % (path, tool, i, to))
    well = os.path.join(tmp, "w.toml")
    with open(well, "w") as f:
        f.write('name = "W"\n[field]\nb_total = %r\ndip = %r\ndeclination = %r\nlatitude = 60.0\n\n%s'
                % (FIELD["b_total"], FIELD["dip"], FIELD["declination"], "\n".join(legs)))
    out = os.path.join(tmp, "o.csv")
    run = subprocess.run([BIN, "well", well, "-o", out], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("boresight failed: " + run.stderr)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return np.array([[float(r[k]) for k in ("nn", "ee", "vv")] for r in rows]) ** 0.5


def welleng_sigma(md, inc, azi, cuts):
    h = we.survey.SurveyHeader(latitude=60, longitude=2, G=9.80665, convergence=0,
                               azi_reference="true", **FIELD)
    bounds = [0] + cuts + [len(md)]
    sections = []
    for i, (_, name) in enumerate(TOOLS):
        lo = bounds[i] - 1 if i > 0 else 0  # the tie station, first of this section too
        hi = bounds[i + 1]
        sections.append(we.composition.SurveySection(
            md=md[lo:hi], inc=inc[lo:hi], azi=azi[lo:hi], error_model=name,
            tool_id="r%d" % i, header=h, share_mode="globals_shared" if i else None))
    s = we.composition.SurveyComposition(sections, header=h).survey()
    c = s.cov_nev
    return np.stack([c[:, 0, 0], c[:, 1, 1], c[:, 2, 2]], 1) ** 0.5


def welleng_header():
    return we.survey.SurveyHeader(latitude=60, longitude=2, G=9.80665, convergence=0,
                                  azi_reference="true", **FIELD)


def composed_sigma(md, inc, azi, cuts):
    """C27 over welleng's per-term vectors: station k's errors from its leg's model."""
    bounds = [0] + cuts + [len(md)]
    leg_of = np.zeros(len(md), dtype=int)
    for i in range(3):
        leg_of[bounds[i]:bounds[i + 1]] = i
    terms = []
    for _, name in TOOLS:
        s = we.survey.Survey(md=md, inc=inc, azi=azi, header=welleng_header(), error_model=name)
        terms.append(s.err.errors.errors)
    names = sorted(set().union(*[t.keys() for t in terms]))
    n = len(md)
    cov = np.zeros((n, 3, 3))
    for name in names:
        mode = next(t[name].propagation for t in terms if name in t)
        zero = np.zeros((n, 3))
        e = np.array([terms[leg_of[k]][name].e_NEV[k] if name in terms[leg_of[k]] else zero[k] for k in range(n)])
        e_star = np.array([terms[leg_of[k]][name].e_NEV_star[k] if name in terms[leg_of[k]] else zero[k] for k in range(n)])
        if mode == "random":
            run = np.zeros((3, 3))
            for k in range(n):
                cov[k] += run + np.outer(e_star[k], e_star[k])
                run += np.outer(e[k], e[k])
        else:
            restarts = mode == "systematic"
            closed = np.zeros((3, 3))
            total = np.zeros(3)
            for k in range(n):
                if restarts and k in cuts:
                    closed += np.outer(total, total)
                    total = np.zeros(3)
                s = total + e_star[k]
                cov[k] += closed + np.outer(s, s)
                total = total + e[k]
    return np.sqrt(np.stack([cov[:, 0, 0], cov[:, 1, 1], cov[:, 2, 2]], 1))


def relative(a, b):
    """|a - b| per station, relative to the largest σ there."""
    return np.max(np.abs(a - b), axis=1) / np.maximum(b.max(axis=1), 1e-9)


def main():
    rng = np.random.default_rng(20261220)
    worst_c27, worst_composition, worst_single = 0.0, 0.0, 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for w in range(WELLS):
            md, inc, azi = random_well(rng)
            n = len(md)
            cuts = sorted(int(x) for x in rng.choice(np.arange(n // 5, 4 * n // 5), 2, replace=False))
            ours = boresight_sigma(md, inc, azi, cuts, tmp)[1:]
            c27 = composed_sigma(md, inc, azi, cuts)[1:]
            composition = welleng_sigma(md, inc, azi, cuts)[1:]
            # welleng's composition of one section, against its own plain survey of it.
            h = welleng_header()
            plain = we.survey.Survey(md=md, inc=inc, azi=azi, header=h, error_model=TOOLS[1][1]).cov_nev
            single = we.composition.SurveyComposition([we.composition.SurveySection(
                md=md, inc=inc, azi=azi, error_model=TOOLS[1][1], tool_id="a", header=h)],
                header=h).survey().cov_nev
            diag = lambda c: np.sqrt(np.stack([c[:, 0, 0], c[:, 1, 1], c[:, 2, 2]], 1))[1:]
            r27 = relative(ours, c27).max()
            rcomp = relative(ours, composition).max()
            rsingle = relative(diag(single), diag(plain)).max()
            worst_c27 = max(worst_c27, r27)
            worst_composition = max(worst_composition, rcomp)
            worst_single = max(worst_single, rsingle)
            print("well %2d: %3d stations, ties at MD %.0f and %.0f: C27 over welleng's vectors %.1e;"
                  " SurveyComposition %.3f (its one section against its plain survey %.3f)"
                  % (w, n, md[cuts[0]], md[cuts[1]], r27, rcomp, rsingle))
    print("worst: C27 over welleng's vectors %.2e (limit 2e-4); SurveyComposition %.3f;"
          " SurveyComposition of one section against welleng's plain survey %.3f"
          % (worst_c27, worst_composition, worst_single))
    sys.exit(0 if worst_c27 <= 2e-4 else 1)


if __name__ == "__main__":
    main()
