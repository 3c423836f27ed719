"""The Python package against the command line on the same work, and the error model
against welleng in the same Python process (docs/benchmarks.md#the-python-package).

    python scripts/bench/python_speed.py BORESIGHT_BIN LOG [STATIONS] [ROUNDS] [CLEARANCE_SET]

Interleaved rounds (the machine is shared): each round runs the CLI, then the Python call,
on the same input; the figures are each side's median and range. STATIONS (default 100000)
is the size of the synthetic survey for the error model; welleng runs once on it.
CLEARANCE_SET (default /tmp/clr) is a folder from scripts/bench/make_clearance_set.py: its
reference against its offsets, and a stand run simulated there for `calibrate`.
"""

import math
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

import boresight


def timed(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def survey(n: int) -> pa.Table:
    """A smooth well of n stations 1 m apart: build to 60°, turning."""
    md = np.arange(n, dtype=float)
    inc = np.minimum(md * 0.03, 60.0)
    azi = (30.0 + md * 0.002) % 360.0
    return pa.table({"md": md, "inc": inc, "azi": azi})


def report(name, cli, py):
    m_cli, m_py = statistics.median(cli), statistics.median(py)
    print(f"{name}: CLI {m_cli:.3f} s ({min(cli):.3f}-{max(cli):.3f}), "
          f"Python {m_py:.3f} s ({min(py):.3f}-{max(py):.3f}), Python/CLI {m_py / m_cli:.3f}")


def main(bin_path: str, log: str, stations: int = 100_000, rounds: int = 5,
         clearance_set: str = "/tmp/clr") -> None:
    tmp = Path(tempfile.mkdtemp())
    clr = Path(clearance_set)
    if clr.is_dir():
        ref = clr / "reference.csv"
        offsets = sorted(p for p in clr.glob("offset_*.csv"))
        args = ["--error-model", "A001Mc", "--ref-b-total", "50000", "--ref-dip", "72",
                "--declination", "-4"]
        cli, py = [], []
        for _ in range(rounds):
            cli.append(timed(lambda: subprocess.run(
                [bin_path, "clearance", str(ref), *sum((["--offset", str(o)] for o in offsets), []),
                 *args, "-o", str(tmp / "c.parquet")], check=True, capture_output=True)))
            py.append(timed(lambda: boresight.write_table(boresight.clearance(
                str(ref), {o.stem: str(o) for o in offsets}, error_model="A001Mc",
                ref_b_total=50000, ref_dip=72, declination=-4), tmp / "d.parquet")))
        report(f"clearance, {len(offsets)} offsets (to Parquet)", cli, py)
        stand = tmp / "stand.mcap"
        subprocess.run([bin_path, "simulate", "--stand", "72", "--calibration",
                        str(Path(__file__).parents[2] / "fixtures" / "solve" / "probe.toml"),
                        "-o", str(stand)], check=True, capture_output=True)
        cli, py = [], []
        for _ in range(rounds):
            cli.append(timed(lambda: subprocess.run(
                [bin_path, "calibrate", str(stand), "--ref-b-total", "50000", "--ref-dip", "65",
                 "-o", str(tmp / "p.toml")], check=True, capture_output=True)))
            py.append(timed(lambda: (tmp / "q.toml").write_text(boresight.calibrate(
                stand, ref_b_total=50000, ref_dip=65)[0])))
        report("calibrate, a 72-orientation stand run", cli, py)
    cli, py = [], []
    for _ in range(rounds):
        cli.append(timed(lambda: subprocess.run(
            [bin_path, "process", log, "--declination", "0", "-o", str(tmp / "p.parquet")],
            check=True, capture_output=True)))
        py.append(timed(lambda: boresight.write_table(
            boresight.process_log(log, declination=0.0), tmp / "q.parquet")))
    report(f"process_log {Path(log).name} (to Parquet)", cli, py)

    table = survey(stations)
    pq.write_table(table, tmp / "s.parquet")
    field = ["--ref-b-total", "50000", "--ref-dip", "72", "--declination", "-4"]
    cli, py = [], []
    for _ in range(rounds):
        cli.append(timed(lambda: subprocess.run(
            [bin_path, "trajectory", str(tmp / "s.parquet"), "--error-model", "A001Mc", *field,
             "-o", str(tmp / "t.parquet")], check=True, capture_output=True)))
        py.append(timed(lambda: boresight.write_table(boresight.trajectory(
            table, error_model="A001Mc", ref_b_total=50000, ref_dip=72, declination=-4),
            tmp / "u.parquet")))
    report(f"trajectory + A001Mc, {stations} stations (to Parquet)", cli, py)
    ours = statistics.median(py)

    import welleng as we

    start = time.perf_counter()
    header = we.survey.SurveyHeader(latitude=60, longitude=2, G=9.80665, convergence=0,
                                    azi_reference="true", b_total=50000, dip=72,
                                    declination=-4)
    s = we.survey.Survey(md=table.column("md").to_numpy(), inc=table.column("inc").to_numpy(),
                         azi=table.column("azi").to_numpy(), header=header,
                         error_model="MWD+SRGM")
    _ = s.cov_nev
    theirs = time.perf_counter() - start
    print(f"welleng MWD+SRGM on the same {stations} stations: {theirs:.2f} s; "
          f"boresight.trajectory {ours:.3f} s: {theirs / ours:.0f}x")


if __name__ == "__main__":
    extra = sys.argv[3:]
    numbers = [int(a) for a in extra[:2]]
    main(sys.argv[1], sys.argv[2], *numbers, *extra[2:3])
