#!/usr/bin/env python3
"""Small MCAP logs written by the official Python writers, so that the reader is proven
against a writer that is not ours (fixtures/interop/).

    pip install mcap mcap-ros2-support
    python3 scripts/make_interop_fixtures.py

An ideal orthogonal probe, 20 Hz, stops of 6 s at MD 100, 130 and 160 m with moves of 15 s
between; readings from the forward model of docs/model.md#the-orthogonal-probe written out in plain Python.
Writes python_json.mcap (mcap.writer, JSON on /probe/*), python_ros2.mcap (mcap_ros2.writer,
sensor_msgs Imu and MagneticField, std_msgs Float64 on /depth), samples.csv (every sample as
written: the reader must give these back) and truth.csv (the stations).
"""
import json
import math
from pathlib import Path

from mcap.writer import Writer
from mcap_ros2.writer import Writer as Ros2Writer

OUT = Path(__file__).resolve().parent.parent / "fixtures" / "interop"
G0 = 9.80665
B, DIP = 48_000.0, math.radians(62.0)
RATE = 20
STOPS = [  # md, inc, azi (magnetic), toolface, degrees
    (100.0, 12.0, 45.0, 30.0),
    (130.0, 15.0, 47.0, 75.0),
    (160.0, 18.5, 50.0, 200.0),
]


def readings(inc, azi, tf):
    t, a, f, nu = (math.radians(v) for v in (inc, azi, tf)), None, None, DIP
    t, a, f = (math.radians(inc), math.radians(azi), math.radians(tf))
    g = (-math.cos(f) * math.sin(t), math.sin(f) * math.sin(t), math.cos(t))
    m = (
        math.cos(nu) * (math.cos(a) * math.cos(t) * math.cos(f) - math.sin(a) * math.sin(f)) - math.sin(nu) * math.sin(t) * math.cos(f),
        -math.cos(nu) * (math.cos(a) * math.cos(t) * math.sin(f) + math.sin(a) * math.cos(f)) + math.sin(nu) * math.sin(t) * math.sin(f),
        math.cos(nu) * math.cos(a) * math.sin(t) + math.sin(nu) * math.cos(t),
    )
    return g, tuple(B * x for x in m)


def samples():
    """(t_ns, g, m, md): moves interpolate the attitude linearly between stops."""
    out = []
    t_ns = 1_700_000_000_000_000_000
    step = 1_000_000_000 // RATE
    previous = (70.0, 10.0, 44.0, 0.0)
    for stop in STOPS:
        for k in range(15 * RATE):  # move
            w = k / (15 * RATE)
            md, inc, azi, tf = (p + w * (s - p) for p, s in zip(previous, stop))
            g, m = readings(inc, azi, tf)
            out.append((t_ns, g, m, md))
            t_ns += step
        for _ in range(6 * RATE):  # stand
            g, m = readings(*stop[1:])
            out.append((t_ns, g, m, stop[0]))
            t_ns += step
        previous = stop
    return out


IMU = """std_msgs/Header header
geometry_msgs/Quaternion orientation
float64[9] orientation_covariance
geometry_msgs/Vector3 angular_velocity
float64[9] angular_velocity_covariance
geometry_msgs/Vector3 linear_acceleration
float64[9] linear_acceleration_covariance
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
================================================================================
MSG: geometry_msgs/Quaternion
float64 x
float64 y
float64 z
float64 w
================================================================================
MSG: geometry_msgs/Vector3
float64 x
float64 y
float64 z
"""
MAG = """std_msgs/Header header
geometry_msgs/Vector3 magnetic_field
float64[9] magnetic_field_covariance
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
================================================================================
MSG: geometry_msgs/Vector3
float64 x
float64 y
float64 z
"""


def write_json(path, data):
    with open(path, "wb") as f:
        w = Writer(f, chunk_size=8192)
        w.start(profile="", library="python mcap")
        ids = {}
        for topic, title in [("/probe/accel", "accel"), ("/probe/mag", "mag"), ("/probe/depth", "depth")]:
            schema = w.register_schema(name=f"probe.{title}", encoding="jsonschema",
                                       data=json.dumps({"type": "object"}).encode())
            ids[topic] = w.register_channel(topic=topic, message_encoding="json", schema_id=schema)
        for k, (t, g, m, md) in enumerate(data):
            w.add_message(ids["/probe/accel"], t, json.dumps(dict(zip("xyz", g))).encode(), t, k)
            w.add_message(ids["/probe/mag"], t, json.dumps(dict(zip("xyz", m))).encode(), t, k)
            if k % 4 == 0:
                w.add_message(ids["/probe/depth"], t, json.dumps({"md_m": md}).encode(), t, k)
        w.finish()


def write_ros2(path, data):
    with open(path, "wb") as f:
        w = Ros2Writer(f, chunk_size=8192)
        imu = w.register_msgdef("sensor_msgs/msg/Imu", IMU)
        mag = w.register_msgdef("sensor_msgs/msg/MagneticField", MAG)
        dep = w.register_msgdef("std_msgs/msg/Float64", "float64 data\n")
        zero9 = [0.0] * 9
        for k, (t, g, m, md) in enumerate(data):
            header = {"stamp": {"sec": t // 1_000_000_000, "nanosec": t % 1_000_000_000}, "frame_id": "probe"}
            # REP-145: specific force, the negative of the gravity the tool reports.
            w.write_message("/imu", imu, {
                "header": header, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
                "orientation_covariance": zero9, "angular_velocity": {"x": 0.0, "y": 0.0, "z": 0.0},
                "angular_velocity_covariance": zero9,
                "linear_acceleration": {"x": -g[0] * G0, "y": -g[1] * G0, "z": -g[2] * G0},
                "linear_acceleration_covariance": zero9}, log_time=t, publish_time=t, sequence=k)
            w.write_message("/mag", mag, {
                "header": header,
                "magnetic_field": {"x": m[0] * 1e-9, "y": m[1] * 1e-9, "z": m[2] * 1e-9},
                "magnetic_field_covariance": zero9}, log_time=t, publish_time=t, sequence=k)
            if k % 4 == 0:
                w.write_message("/depth", dep, {"data": md}, log_time=t, publish_time=t, sequence=k)
        w.finish()


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    data = samples()
    write_json(OUT / "python_json.mcap", data)
    write_ros2(OUT / "python_ros2.mcap", data)
    with open(OUT / "samples.csv", "w") as f:
        f.write("timestamp_ns,gx,gy,gz,bx,by,bz,md_m\n")
        for t, g, m, md in data:
            f.write(",".join([str(t)] + [repr(v) for v in (*g, *m, md)]) + "\n")
    with open(OUT / "truth.csv", "w") as f:
        f.write("md,inc,azi_mag,toolface\n")
        for s in STOPS:
            f.write(",".join(repr(v) for v in s) + "\n")


if __name__ == "__main__":
    main()
