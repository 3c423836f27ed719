#!/usr/bin/env python3
"""The Python peer of `boresight process` for the benchmark (never a dependency of the
tool): the official MCAP reader with its ROS 2 decoder, numpy for stations, the sensor
model, the solve and minimum curvature, pyarrow for the Parquet file.

    pip install mcap mcap-ros2-support numpy pyarrow
    python3 scripts/bench/python_process.py LOG.mcap PROBE.toml DECLINATION OUT.parquet
Prints the wall time and the station count.
"""
import math
import sys
import time
import tomllib

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

G0 = 9.80665


def axes(m):
    r = np.radians
    def ay(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    def ax(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])
    def az(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])
    g = lambda k: r(m.get(k, 0.0))
    fx = (ay(g("beta1") + g("delta_beta1")) @ az(g("delta_x")))[0]
    fy = (ax(g("beta2") + g("delta_beta2")) @ az(g("delta_y")))[1]
    fz = (ax(g("lambda")) @ ay(g("epsilon")))[2]
    return np.array([fx, fy, fz])


def main():
    log, probe_path, declination, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
    t0 = time.perf_counter()
    probe = tomllib.load(open(probe_path, "rb"))
    mag_cal, acc_cal = probe.get("magnetometer", {}), probe.get("accelerometer", {})
    s_inv = np.linalg.inv(axes(mag_cal))
    imu_t, imu, mag_t, mag, dep_t, dep = [], [], [], [], [], []
    with open(log, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message, ros in reader.iter_decoded_messages():
            if channel.topic == "/imu":
                a = ros.linear_acceleration
                imu_t.append(message.log_time)
                imu.append((a.x, a.y, a.z))
            elif channel.topic == "/mag":
                b = ros.magnetic_field
                mag_t.append(message.log_time)
                mag.append((b.x, b.y, b.z))
            elif channel.topic == "/depth":
                dep_t.append(message.log_time)
                dep.append(ros.data)
    t = np.array(imu_t, dtype=np.int64)
    g = -np.array(imu) / G0
    mt = np.array(mag_t, dtype=np.int64)
    m = np.array(mag) * 1e9
    m = np.column_stack([np.interp(t, mt, m[:, k]) for k in range(3)])
    md = np.interp(t, np.array(dep_t, dtype=np.int64), np.array(dep))
    # Stills: depth within 5 cm of the run's first sample for at least 3 s (+0.5 s trims).
    still = np.abs(np.diff(md, prepend=md[0])) < 1e-6
    edges = np.flatnonzero(np.diff(np.concatenate([[0], still.astype(np.int8), [0]])))
    stations = []
    for a, b in zip(edges[::2], edges[1::2]):
        lo = np.searchsorted(t, t[a] + 500_000_000)
        hi = np.searchsorted(t, t[b - 1] - 500_000_000, side="right")
        if hi - lo < 2 or t[hi - 1] - t[lo] < 3_000_000_000:
            continue
        stations.append((md[lo:hi].mean(), np.median(g[lo:hi], axis=0), np.median(m[lo:hi], axis=0)))
    smd = np.array([s[0] for s in stations])
    gr = np.array([s[1] for s in stations])
    mr = np.array([s[2] for s in stations])
    gc = (gr - np.array(acc_cal.get("bias", [0, 0, 0]))) / np.array(acc_cal.get("scale", [1, 1, 1]))
    mc = ((mr - np.array(mag_cal.get("bias", [0, 0, 0]))) / np.array(mag_cal.get("scale", [1, 1, 1]))) @ s_inv.T
    inc = np.arctan2(np.hypot(gc[:, 0], gc[:, 1]), gc[:, 2])
    tf = np.arctan2(gc[:, 1], -gc[:, 0])
    x1 = mc[:, 0] * np.cos(tf) - mc[:, 1] * np.sin(tf)
    e = -(mc[:, 0] * np.sin(tf) + mc[:, 1] * np.cos(tf))
    n = x1 * np.cos(inc) + mc[:, 2] * np.sin(inc)
    azi = np.mod(np.arctan2(e, n) + math.radians(declination), 2 * math.pi)
    # Minimum curvature from a tie-in at 0.
    md_all = np.concatenate([[0.0], smd])
    i_all = np.concatenate([[0.0], inc])
    a_all = np.concatenate([[0.0], azi])
    i1, i2, a1, a2 = i_all[:-1], i_all[1:], a_all[:-1], a_all[1:]
    beta = 2 * np.arcsin(np.sqrt(np.sin((i2 - i1) / 2) ** 2 + np.sin(i1) * np.sin(i2) * np.sin((a2 - a1) / 2) ** 2))
    rf = np.where(beta < 1e-4, 1 + beta ** 2 / 12, 2 / np.where(beta == 0, 1, beta) * np.tan(beta / 2))
    dmd = np.diff(md_all)
    north = np.concatenate([[0], np.cumsum(dmd / 2 * (np.sin(i1) * np.cos(a1) + np.sin(i2) * np.cos(a2)) * rf)])
    east = np.concatenate([[0], np.cumsum(dmd / 2 * (np.sin(i1) * np.sin(a1) + np.sin(i2) * np.sin(a2)) * rf)])
    tvd = np.concatenate([[0], np.cumsum(dmd / 2 * (np.cos(i1) + np.cos(i2)) * rf)])
    dls = np.concatenate([[0], np.degrees(beta) / dmd * 30])
    pq.write_table(pa.table({"md": md_all, "inc": np.degrees(i_all), "azi": np.degrees(a_all),
                             "tvd": tvd, "north": north, "east": east, "dls": dls}), out)
    print(f"python pipeline: {time.perf_counter() - t0:.2f} s, {len(stations)} stations")


if __name__ == "__main__":
    main()
