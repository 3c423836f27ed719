#!/usr/bin/env python3
"""Station readings of a tilted-fluxgate probe, made independently of the Rust code.

Writes fixtures/solve/{probe.toml, stations.csv, truth.csv}. Pure Python (math only): the
forward model is written out from docs/model.md (frames, tilted fluxgates, the sensor model) with explicit 3x3 lists,
sharing no code with the crate it tests. truth.csv also holds what the paper's eq. 10,
as printed, gives for the same readings (for `--model paper-eq10`).

    python3 scripts/make_solve_fixture.py
"""
import math
import random
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "fixtures" / "solve"
R = math.radians

# The probe of the calibration file's documented example (docs/reference/formats.md#calibration-file).
MOUNT = dict(beta1=25.0, delta_beta1=0.35, delta_x=-0.2, beta2=25.0, delta_beta2=-0.25,
             delta_y=0.15, lambda_=0.3, epsilon=-0.2)
MAG_BIAS = [120.0, -80.0, 40.0]
MAG_SCALE = [1.002, 0.998, 1.001]
ACC_BIAS = [0.0015, -0.001, 0.0005]
ACC_SCALE = [1.001, 0.999, 1.0005]
# The site.
B_TOTAL, DIP, DECLINATION, GRAVITY = 50_000.0, 65.0, 3.5, 1.0


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def az(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, s, 0], [-s, c, 0], [0, 0, 1]]


def ay(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, -s], [0, 1, 0], [s, 0, c]]


def ax(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, s], [0, -s, c]]


def axes():
    m = {k: R(v) for k, v in MOUNT.items()}
    fx = matmul(ay(m["beta1"] + m["delta_beta1"]), az(m["delta_x"]))[0]
    fy = matmul(ax(m["beta2"] + m["delta_beta2"]), az(m["delta_y"]))[1]
    fz = matmul(ax(m["lambda_"]), ay(m["epsilon"]))[2]
    return [fx, fy, fz]


def inverse_angles(g, m):
    """docs/model.md#the-orthogonal-probe, written out again."""
    gx, gy, gz = g
    mx, my, mz = m
    inc = math.atan2(math.hypot(gx, gy), gz)
    tf = math.atan2(gy, -gx)
    x1 = mx * math.cos(tf) - my * math.sin(tf)
    e = -(mx * math.sin(tf) + my * math.cos(tf))
    n = x1 * math.cos(inc) + mz * math.sin(inc)
    d = mz * math.cos(inc) - x1 * math.sin(inc)
    return inc, math.atan2(e, n), tf, math.atan2(d, math.hypot(n, e))


def eq10(s, p):
    """The paper's eq. 10 exactly as printed (rows of s are k, l, n)."""
    (kx, lx, nx), (ky, ly, ny), (kz, lz, nz) = s
    mx, my, mz = p
    return [(mx - lx / ly * my - nx / nz * mz) / kx,
            (my - ky / kx * mx - ny / nz * mz) / ly,
            (mz - lz / ly * my - kz / kx * mx) / nz]


def deg360(a):
    d = math.degrees(a) % 360.0
    return 0.0 if d >= 360.0 else d


def main():
    rng = random.Random(20261212)
    s = axes()
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "probe.toml").write_text(
        "# The probe of the calibration file's documented example (docs/reference/formats.md#calibration-file): fluxgates tilted 25 degrees, misaligned.\n"
        "[magnetometer]\n"
        + "".join(f"{k.rstrip('_')} = {v!r}\n" for k, v in MOUNT.items())
        + f"bias = {MAG_BIAS!r}     # nT\nscale = {MAG_SCALE!r}\n\n"
        "[accelerometer]\n"
        f"bias = {ACC_BIAS!r} # g\nscale = {ACC_SCALE!r}\n")
    stations, truth = [], []
    md = 0.0
    for i in range(40):
        md += 30.0 if i else 100.0
        inc = min(88.0, 0.8 + 2.4 * i) + rng.uniform(-0.3, 0.3)
        azi_true = (35.0 + 1.5 * i + rng.uniform(-1, 1)) % 360.0
        tf = rng.uniform(0, 360)
        azi_mag = (azi_true - DECLINATION) % 360.0
        c = matmul(az(R(tf)), matmul(ay(R(inc)), az(R(azi_mag))))
        g = apply(c, [0.0, 0.0, GRAVITY])
        m = apply(c, [B_TOTAL * math.cos(R(DIP)), 0.0, B_TOTAL * math.sin(R(DIP))])
        raw_g = [ACC_SCALE[k] * g[k] + ACC_BIAS[k] for k in range(3)]
        sm = apply(s, m)
        raw_m = [MAG_SCALE[k] * sm[k] + MAG_BIAS[k] for k in range(3)]
        temp = 40.0 + 0.9 * i
        stations.append([md, *raw_g, *raw_m, temp])
        # eq. 10 on the bias- and scale-corrected readings; accelerometer exact.
        p = [(raw_m[k] - MAG_BIAS[k]) / MAG_SCALE[k] for k in range(3)]
        gc = [(raw_g[k] - ACC_BIAS[k]) / ACC_SCALE[k] for k in range(3)]
        _, a10, _, d10 = inverse_angles(gc, eq10(s, p))
        truth.append([md, inc, azi_true, tf % 360.0, azi_mag, DIP, GRAVITY, B_TOTAL,
                      deg360(a10), math.degrees(d10)])
    with open(OUT / "stations.csv", "w") as f:
        f.write("md,gx,gy,gz,bx,by,bz,temp_c\n")
        for row in stations:
            f.write(",".join(repr(v) for v in row) + "\n")
    with open(OUT / "truth.csv", "w") as f:
        f.write("# made by scripts/make_solve_fixture.py: the attitudes the readings were made from\n")
        f.write("md,inc,azi,toolface,azi_mag,dip,g_total,b_total,azi_mag_eq10,dip_eq10\n")
        for row in truth:
            f.write(",".join(repr(v) for v in row) + "\n")


if __name__ == "__main__":
    main()
