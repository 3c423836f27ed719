#!/usr/bin/env python3
"""Monte Carlo check of the probe's own uncertainty (docs/guide/own-uncertainty.md).

Many realisations of the same probe: each a stand run and a survey run with their own
noise, calibrated and processed by boresight with `--error-model calibration`. The scatter
of the realisations' positions about the truth is compared with the covariance boresight
propagated for each of them, at several MDs:

- the mean squared Mahalanobis distance of the horizontal error, over 2 (1 when the
  covariance is right: the distance is chi-squared with 2 degrees of freedom);
- per axis (north, east, vertical), the RMS error over the RMS propagated sigma.

Two generators make the logs: `boresight simulate` (the tool's own), and the one in this
file, written from the sensor model of docs/model.md without the tool's code (numpy):
its own attitudes, toolfaces, noise and CSV writer.

    scripts/montecarlo_own_uncertainty.py BORESIGHT [REALISATIONS] [--generator both|own|independent]
        [--check] [--table]

--table also prints the guide's side-by-side table: the 1 sigma lateral and high-side at TD
from A001Mc, from A001Mc --calibration-errors, from the probe's own terms alone, and the
Monte Carlo truth (the realisations' scatter about the truth, of the own generator).

--check exits 1 when a figure at TD falls outside the acceptance bands (mean d^2/2 in
[0.6, 1.5], each sigma ratio in [0.5, 1.6]).
"""

import argparse
import csv
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
PROBE = ROOT / "fixtures" / "solve" / "probe.toml"
B_TOTAL, DIP_DEG = 50000.0, 65.0
CHECK_MDS = [300.0, 600.0, 900.0, 1200.0]
STAND_STILLS = 72


def run(cmd):
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed ({done.returncode}):\n{done.stderr}")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# --- the independent generator ------------------------------------------------------------
# The probe of fixtures/solve/probe.toml, rebuilt here from docs/model.md: fluxgate axes
# from the paper's mounting angles, raw = scale * (axes . true) + bias.


def mounting_axes(beta1, delta_beta1, delta_x, beta2, delta_beta2, delta_y, lam, eps):
    d = np.radians
    b1, b2 = d(beta1 + delta_beta1), d(beta2 + delta_beta2)
    dx, dy, lam, eps = d(delta_x), d(delta_y), d(lam), d(eps)
    fx = np.array([math.cos(b1) * math.cos(dx), math.cos(b1) * math.sin(dx), -math.sin(b1)])
    fy = np.array([-math.cos(b2) * math.sin(dy), math.cos(b2) * math.cos(dy), math.sin(b2)])
    fz = np.array([math.cos(lam) * math.sin(eps), -math.sin(lam), math.cos(lam) * math.cos(eps)])
    return np.vstack([fx, fy, fz])


MAG_AXES = mounting_axes(25.0, 0.35, -0.2, 25.0, -0.25, 0.15, 0.3, -0.2)
MAG_BIAS = np.array([120.0, -80.0, 40.0])
MAG_SCALE = np.array([1.002, 0.998, 1.001])
ACC_BIAS = np.array([0.0015, -0.001, 0.0005])
ACC_SCALE = np.array([1.001, 0.999, 1.0005])


def body_from_earth(inc, azi, tf):
    """Earth (north, east, down) to body: azimuth about down, inclination about the
    new east, toolface about the tool axis (docs/model.md#frames-and-angles)."""
    ci, si = math.cos(inc), math.sin(inc)
    ca, sa = math.cos(azi), math.sin(azi)
    ct, st = math.cos(tf), math.sin(tf)
    rz = np.array([[ca, sa, 0], [-sa, ca, 0], [0, 0, 1]])
    ry = np.array([[ci, 0, -si], [0, 1, 0], [si, 0, ci]])
    rt = np.array([[ct, st, 0], [-st, ct, 0], [0, 0, 1]])
    return rt @ ry @ rz


def earth_vectors():
    dip = math.radians(DIP_DEG)
    g = np.array([0.0, 0.0, 1.0])
    m = B_TOTAL * np.array([math.cos(dip), 0.0, math.sin(dip)])
    return g, m


def raw_readings(inc, azi, tf):
    c = body_from_earth(inc, azi, tf)
    g, m = earth_vectors()
    gb, mb = c @ g, c @ m
    return ACC_SCALE * gb + ACC_BIAS, MAG_SCALE * (MAG_AXES @ mb) + MAG_BIAS


def write_log(path, stops, rng, noise_g, noise_nt, seconds, rate, depth=True):
    """Stops of `seconds` at `rate` Hz, with a short move (a depth step and a toolface
    turn, read as motion) between them."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        head = ["time_s", "gx", "gy", "gz", "bx", "by", "bz"] + (["md_m"] if depth else [])
        w.writerow(head)
        t = 1_700_000_000.0
        dt = 1.0 / rate
        prev = None
        for md, inc, azi, tf in stops:
            if prev is not None:
                # Moving: 2 s of vibration between stops.
                for k in range(int(2 * rate)):
                    f_ = (k + 1) / (2 * rate)
                    a, mm = raw_readings(
                        prev[1] + f_ * (inc - prev[1]), prev[2] + f_ * (azi - prev[2]), prev[3] + 6.0 * f_
                    )
                    a = a + rng.normal(0, 0.02, 3)
                    mm = mm + rng.normal(0, noise_nt, 3)
                    d = [prev[0] + f_ * (md - prev[0])] if depth else []
                    w.writerow([f"{t:.4f}", *a, *mm, *d])
                    t += dt
            a0, m0 = raw_readings(inc, azi, tf)
            for _ in range(int(seconds * rate)):
                a = a0 + rng.normal(0, noise_g, 3)
                mm = m0 + rng.normal(0, noise_nt, 3)
                w.writerow([f"{t:.4f}", *a, *mm, *([md] if depth else [])])
                t += dt
            prev = (md, inc, azi, tf)


def demo_plan():
    """The demo well: vertical to 300 m, 3 deg/30 m to 45 deg on 60 deg, held to 1200 m;
    a station every 30 m."""
    out = []
    for k in range(1, 41):
        md = 30.0 * k
        inc = 0.0 if md <= 300 else min(45.0, 3.0 * (md - 300) / 30.0)
        out.append((md, math.radians(inc), math.radians(60.0)))
    return out


def min_curve(stations):
    """Positions by minimum curvature from the origin (md, inc, azi in radians)."""
    pos = [(0.0, 0.0, 0.0, 0.0)]
    prev = (0.0, 0.0, 0.0)
    n = e = v = 0.0
    for md, inc, azi in stations:
        md0, i0, a0 = prev
        dl = math.acos(
            max(-1.0, min(1.0, math.cos(inc - i0) - math.sin(i0) * math.sin(inc) * (1 - math.cos(azi - a0))))
        )
        rf = 1.0 if dl < 1e-9 else 2.0 / dl * math.tan(dl / 2.0)
        h = (md - md0) / 2.0 * rf
        n += h * (math.sin(i0) * math.cos(a0) + math.sin(inc) * math.cos(azi))
        e += h * (math.sin(i0) * math.sin(a0) + math.sin(inc) * math.sin(azi))
        v += h * (math.cos(i0) + math.cos(inc))
        pos.append((md, n, e, v))
        prev = (md, inc, azi)
    return pos


def independent_realisation(work, i, bin_):
    rng = np.random.default_rng(10_000 + i)
    # A stand: orientations spread over the sphere (inclinations 0-180, azimuths, toolfaces).
    stills = []
    for k in range(STAND_STILLS):
        u = (k + 0.5) / STAND_STILLS
        inc = math.acos(1 - 2 * u)
        azi = (k * 2.399963) % (2 * math.pi)
        tf = rng.uniform(0, 2 * math.pi)
        stills.append((0.0, inc, azi, tf))
    stand = work / f"istand{i}.csv"
    write_log(stand, stills, rng, 2e-4, 5.0, 12.0, 50.0, depth=False)
    probe = work / f"iprobe{i}.toml"
    run([bin_, "calibrate", stand, "--ref-b-total", str(B_TOTAL), "--ref-dip", str(DIP_DEG), "-o", probe])
    plan = demo_plan()
    stops = [(md, inc, azi, rng.uniform(0, 2 * math.pi)) for md, inc, azi in plan]
    log = work / f"irun{i}.csv"
    write_log(log, stops, rng, 2e-4, 5.0, 12.0, 50.0)
    truth = {round(md, 6): (n, e, v) for md, n, e, v in min_curve(plan)}
    return probe, log, truth


def own_realisation(work, i, bin_):
    stand = work / f"stand{i}.csv"
    run([bin_, "simulate", "--stand", str(STAND_STILLS), "--calibration", PROBE, "--seed", str(2 * i + 1), "-o", stand])
    probe = work / f"probe{i}.toml"
    run([bin_, "calibrate", stand, "--ref-b-total", str(B_TOTAL), "--ref-dip", str(DIP_DEG), "-o", probe])
    log = work / f"run{i}.csv"
    run([bin_, "simulate", "--calibration", PROBE, "--seed", str(2 * i + 2), "-o", log])
    truth = {
        round(float(r["md"]), 6): (float(r["north"]), float(r["east"]), float(r["tvd"]))
        for r in rows(work / f"run{i}.truth.csv")
    }
    return probe, log, truth


def realise(kind, work, i, bin_):
    probe, log, truth = (own_realisation if kind == "own" else independent_realisation)(work, i, bin_)
    out = work / f"{kind}{i}.csv"
    run(
        [bin_, "process", log, "--calibration", probe, "--declination", "0", "--ref-b-total", str(B_TOTAL),
         "--ref-dip", str(DIP_DEG), "--error-model", "calibration", "-o", out]
    )
    result = {}
    for r in rows(out):
        md = round(float(r["md"]), 6)
        if md in truth and md in CHECK_MDS:
            tn, te, tv = truth[md]
            err = np.array([float(r["north"]) - tn, float(r["east"]) - te, float(r["tvd"]) - tv])
            cov = np.array(
                [
                    [float(r["nn"]), float(r["ne"]), float(r["nv"])],
                    [float(r["ne"]), float(r["ee"]), float(r["ev"])],
                    [float(r["nv"]), float(r["ev"]), float(r["vv"])],
                ]
            )
            result[md] = (err, cov)
            result[("hole", md)] = (float(r["inc"]), float(r["azi"]))
            result[("sigma", md)] = (float(r["sigma_h"]), float(r["sigma_l"]))
    result["files"] = (out, work / f"{kind}{i}.probe", log, probe)
    return result


def hole_frame(err, inc_deg, azi_deg):
    """(high side, lateral) components of a NEV error."""
    i, a = math.radians(inc_deg), math.radians(azi_deg)
    h = np.array([math.cos(i) * math.cos(a), math.cos(i) * math.sin(a), -math.sin(i)])
    lat = np.array([-math.sin(a), math.cos(a), 0.0])
    return float(err @ h), float(err @ lat)


def table(results, bin_, work):
    """The guide's side-by-side table at TD (m, 1 sigma)."""
    td = CHECK_MDS[-1]
    hl = np.array([hole_frame(r[td][0], *r[("hole", td)]) for r in results])
    truth = np.sqrt((hl**2).mean(0))
    own = np.sqrt(np.mean([np.square(r[("sigma", td)]) for r in results], axis=0))
    _, _, log, probe = results[0]["files"]
    figures = {}
    for label, extra in [("A001Mc", []), ("A001Mc --calibration-errors", ["--calibration-errors"])]:
        out = work / "table.csv"
        sources = work / "table_sources.csv"
        run(
            [bin_, "process", log, "--calibration", probe, "--declination", "0", "--ref-b-total", str(B_TOTAL),
             "--ref-dip", str(DIP_DEG), "--error-model", "A001Mc", *extra, "--error-sources", sources, "-o", out]
        )
        last = rows(out)[-1]
        figures[label] = (float(last["sigma_h"]), float(last["sigma_l"]))
        if not extra:
            # A001Mc's sensor terms alone: the sum of their shares at TD, in the hole frame.
            i, a = math.radians(float(last["inc"])), math.radians(float(last["azi"]))
            h = np.array([math.cos(i) * math.cos(a), math.cos(i) * math.sin(a), -math.sin(i)])
            lat = np.array([-math.sin(a), math.cos(a), 0.0])
            cov = np.zeros((3, 3))
            sensor = ("AB", "AS", "MB", "MS")
            for r in rows(sources):
                if float(r["md"]) == td and r["source"].startswith(sensor):
                    c = [[r["nn"], r["ne"], r["nv"]], [r["ne"], r["ee"], r["ev"]], [r["nv"], r["ev"], r["vv"]]]
                    cov += np.array(c, dtype=float)
            figures["A001Mc, its 14 sensor terms alone"] = (math.sqrt(h @ cov @ h), math.sqrt(lat @ cov @ lat))
    print()
    print(f"| at TD ({td:.0f} m MD), 1 sigma | high side (m) | lateral (m) |")
    print("|---|---|---|")
    for label in ["A001Mc", "A001Mc --calibration-errors", "A001Mc, its 14 sensor terms alone"]:
        h, lat = figures[label]
        print(f"| {label} | {h:.4f} | {lat:.4f} |")
    print(f"| the probe's own (`--error-model calibration`), RMS over the realisations | {own[0]:.4f} | {own[1]:.4f} |")
    print(f"| Monte Carlo truth: the scatter of {len(results)} realisations about the truth | {truth[0]:.4f} | {truth[1]:.4f} |")


def summarise(kind, results):
    """Per MD: mean d^2/2 (horizontal) and the sigma ratios (N, E, V)."""
    figures = {}
    for md in CHECK_MDS:
        pairs = [r[md] for r in results if md in r]
        if not pairs:
            continue
        d2 = [e[:2] @ np.linalg.solve(c[:2, :2], e[:2]) for e, c in pairs]
        ratios = [
            math.sqrt(np.mean([e[a] ** 2 for e, _ in pairs]) / np.mean([c[a, a] for _, c in pairs]))
            for a in range(3)
        ]
        sig = [math.sqrt(np.mean([c[a, a] for _, c in pairs])) * 1000 for a in range(3)]
        figures[md] = (float(np.mean(d2)) / 2.0, ratios)
        print(
            f"{kind:<11} {md:7.0f} m  n={len(pairs):3d}  mean d2/2 {np.mean(d2) / 2:5.2f}  "
            f"sigma ratio N {ratios[0]:4.2f} E {ratios[1]:4.2f} V {ratios[2]:4.2f}  "
            f"(propagated 1 sigma N {sig[0]:.2f} E {sig[1]:.2f} V {sig[2]:.2f} mm)"
        )
    return figures


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("boresight")
    p.add_argument("realisations", nargs="?", type=int, default=30)
    p.add_argument("--generator", choices=["both", "own", "independent"], default="both")
    p.add_argument("--check", action="store_true")
    p.add_argument("--table", action="store_true")
    a = p.parse_args()
    kinds = ["own", "independent"] if a.generator == "both" else [a.generator]
    failed = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for kind in kinds:
            results = [realise(kind, work, i, a.boresight) for i in range(a.realisations)]
            figures = summarise(kind, results)
            m, ratios = figures[CHECK_MDS[-1]]
            if not 0.6 <= m <= 1.5 or not all(0.5 <= r <= 1.6 for r in ratios):
                failed.append(kind)
            if a.table and kind == "own":
                table(results, a.boresight, work)
    if a.check and failed:
        sys.exit(f"outside the acceptance bands at TD: {', '.join(failed)}")


if __name__ == "__main__":
    main()
