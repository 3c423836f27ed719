"""boresight from Python: each function on the fixtures gives the command line's numbers,
tables go through pyarrow and polars both ways, bad input raises the exception of its kind,
and the archive example runs on a Dask LocalCluster of worker processes."""

import math
import shutil
import sys
import warnings
from pathlib import Path

import duckdb
import polars as pl
import pyarrow as pa
import pyarrow.csv as pacsv
import pytest

import boresight
from conftest import FIXTURES, ROOT, run_cli

DEMO = str(FIXTURES / "logs" / "demo_ros2.mcap")
PROBE = str(FIXTURES / "solve" / "probe.toml")
FIELD = dict(declination=3.5, ref_b_total=50000.0, ref_dip=65.0)
ISCWSA1 = str(FIXTURES / "reference" / "iscwsa1_mwd_rev5_wellpath_cov.csv")


def same_numbers(ours: pa.Table, theirs: pa.Table, columns) -> None:
    """Equal to the last bit: the same engine, and CSV's shortest form reads back exactly."""
    assert ours.num_rows == theirs.num_rows
    for c in columns:
        a, b = ours.column(c).to_pylist(), theirs.column(c).to_pylist()
        for x, y in zip(a, b):
            assert (x is None and y is None) or x == y or (math.isnan(x) and math.isnan(y)), c


def test_process_log_gives_the_command_lines_numbers(cli, tmp_path):
    out = tmp_path / "run.csv"
    run_cli(cli, "process", DEMO, "--calibration", PROBE, "--declination", "3.5",
            "--ref-b-total", "50000", "--ref-dip", "65", "-o", str(out))
    table = boresight.process_log(DEMO, calibration=PROBE, **FIELD)
    expected = pacsv.read_csv(out)
    assert table.column_names == expected.column_names
    numeric = [n for n in table.column_names if n != "qc"]
    same_numbers(table, expected, numeric)
    assert table.column("qc").to_pylist()[1:] == [
        q.as_py() or "" for q in expected.column("qc")
    ][1:]
    meta = {k.decode(): v.decode() for k, v in table.schema.metadata.items()}
    assert meta["declination_deg"] == "3.5" and meta["calibration"] == PROBE
    assert meta["ref_b_total_nt"] == "50000"


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_progress_is_reported_as_a_fraction_read(tmp_path):
    # A log of more than 65 536 samples, so that the read reports along the way.
    log = tmp_path / "long.csv"
    rows = ["time_s,gx,gy,gz,bx,by,bz,md_m"]
    rows += [f"{k * 0.01:.2f},0,0,1,20000,0,45000,{100 + (k // 2000) * 10}"
             for k in range(150_000)]
    log.write_text("\n".join(rows) + "\n")
    seen = []
    boresight.process_log(str(log), declination=0.0, progress=seen.append)
    assert len(seen) == 2 and all(0.0 < f <= 1.0 for f in seen), seen
    assert seen == sorted(seen)


def test_what_a_run_assumes_is_a_warning():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        boresight.process_log(DEMO)
    said = [str(w.message) for w in caught if issubclass(w.category, UserWarning)]
    assert any("no declination given" in s for s in said), said
    assert any("ideal orthogonal probe" in s for s in said), said
    assert any("run's own median" in s for s in said), said


def test_trajectory_with_an_error_model_gives_the_command_lines_covariance(cli, tmp_path):
    out = tmp_path / "t.csv"
    args = ["--error-model", "A001Mc", "--ref-b-total", "50000", "--ref-dip", "72",
            "--declination", "-4"]
    run_cli(cli, "trajectory", ISCWSA1, *args, "-o", str(out))
    table = boresight.trajectory(ISCWSA1, error_model="A001Mc", ref_b_total=50000,
                                 ref_dip=72, declination=-4)
    expected = pacsv.read_csv(out)
    assert table.column_names == expected.column_names
    same_numbers(table, expected, table.column_names)
    meta = {k.decode(): v.decode() for k, v in table.schema.metadata.items()}
    assert meta["error_model"].endswith("A001Mc")


def test_solve_and_calibrate_give_the_command_lines_results(cli, tmp_path):
    readings = str(FIXTURES / "solve" / "stations.csv")
    out = tmp_path / "s.csv"
    run_cli(cli, "solve", readings, "--calibration", PROBE, "--declination", "0", "-o", str(out))
    table = boresight.solve(readings, calibration=PROBE, declination=0.0)
    expected = pacsv.read_csv(out)
    assert table.column_names == expected.column_names
    same_numbers(table, expected, [c for c in table.column_names if c not in ("qc", "temp")])
    # A stand run from the simulator, calibrated both ways: the same file.
    stand = tmp_path / "stand.csv"
    run_cli(cli, "simulate", "--stand", "24", "--calibration", PROBE, "-o", str(stand))
    fitted = tmp_path / "fitted.toml"
    run_cli(cli, "calibrate", str(stand), "--ref-b-total", "50000", "--ref-dip", "65",
            "-o", str(fitted))
    text, report = boresight.calibrate(stand, ref_b_total=50000, ref_dip=65)
    assert text == fitted.read_text()
    assert "residuals" in report and "after" in report
    with pytest.raises(boresight.SetupError, match="total field"):
        boresight.calibrate(stand)


def test_the_probes_own_uncertainty_gives_the_command_lines_covariance(cli, tmp_path):
    stand = tmp_path / "stand.csv"
    run_cli(cli, "simulate", "--stand", "72", "--stop-seconds", "6", "--rate", "20",
            "--calibration", PROBE, "-o", str(stand))
    fitted = tmp_path / "fitted.toml"
    fitted.write_text(boresight.calibrate(stand, ref_b_total=50000, ref_dip=65)[0])
    assert "[uncertainty]" in fitted.read_text()
    for extra, model in [([], "calibration"), (["--calibration-errors"], "A001Mc")]:
        out = tmp_path / "own.csv"
        run_cli(cli, "process", DEMO, "--calibration", str(fitted), "--declination", "3.5",
                "--ref-b-total", "50000", "--ref-dip", "65", "--error-model", model, *extra,
                "-o", str(out))
        table = boresight.process_log(DEMO, calibration=fitted, error_model=model,
                                      calibration_errors=bool(extra), **FIELD)
        same_numbers(table, pacsv.read_csv(out), ["nn", "ee", "vv", "sigma_h", "sigma_l"])
        meta = {k.decode(): v.decode() for k, v in table.schema.metadata.items()}
        assert "CAL01" in meta["error_model_own_sources"]
        assert ("ABZ" in meta["error_model_replaced"]) == bool(extra)
    # A calibration without the section says why, and so does a model that needs stations.
    with pytest.raises(boresight.BoresightError, match=r"no \[uncertainty\] section"):
        boresight.process_log(DEMO, calibration=PROBE, error_model="calibration", **FIELD)
    with pytest.raises(ValueError, match="process_log"):
        boresight.trajectory(ISCWSA1, error_model="calibration")


def test_clearance_gives_the_command_lines_separation_factors(cli, tmp_path):
    ref = str(FIXTURES / "clearance" / "reference_well.csv")
    offsets = {name: str(FIXTURES / "clearance" / f"{name}_well.csv")
               for name in ["offset_01", "offset_02"]}
    out = tmp_path / "c.csv"
    run_cli(cli, "clearance", ref, "--offset", offsets["offset_01"], "--offset",
            offsets["offset_02"], "--error-model", "iscwsa-mwd-rev4", "--ref-b-total", "50000",
            "--ref-dip", "65", "--declination", "3", "-o", str(out))
    expected = pacsv.read_csv(out)
    table = boresight.clearance(ref, offsets, error_model="iscwsa-mwd-rev4",
                                ref_b_total=50000, ref_dip=65, declination=3)
    assert table.column_names == expected.column_names
    assert table.column("offset").to_pylist() == [
        n.replace("_well", "") for n in expected.column("offset").to_pylist()
    ]
    same_numbers(table, expected, [c for c in table.column_names if c != "offset"])
    # The offsets as Arrow tables: the same numbers.
    as_tables = {n: boresight.read_table(p) for n, p in offsets.items()}
    again = boresight.clearance(ref, as_tables, error_model="iscwsa-mwd-rev4",
                                ref_b_total=50000, ref_dip=65, declination=3)
    same_numbers(again, table, ["sf", "cc_dist"])


def test_scan_gives_the_command_lines_rows_and_summary(cli, tmp_path):
    ref = str(FIXTURES / "field" / "new-well.csv")
    pad = FIXTURES / "field" / "wells" / "pad00"
    field = {p.stem: str(p) for p in sorted(pad.glob("*.csv"))}
    rows, summary = tmp_path / "rows.csv", tmp_path / "summary.csv"
    model = ["--error-model", "A001Mc", "--ref-b-total", "50000", "--ref-dip", "72",
             "--declination", "-4"]
    run_cli(cli, "scan", ref, "--field", str(pad), *model, "--radius", "500",
            "--rule", "stop=1,review=2", "-o", str(rows), "--summary", str(summary))
    got_rows, got_summary = boresight.scan(ref, field, error_model="A001Mc", ref_b_total=50000,
                                           ref_dip=72, declination=-4, radius=500, stop=1,
                                           review=2)
    for ours, path in [(got_rows, rows), (got_summary, summary)]:
        theirs = pacsv.read_csv(path)
        assert ours.column_names == theirs.column_names
        text = [c for c in ours.column_names if pa.types.is_string(ours.schema.field(c).type)]
        for c in text:
            assert ours.column(c).to_pylist() == theirs.column(c).to_pylist(), c
        same_numbers(ours, theirs, [c for c in ours.column_names if c not in text])
    assert got_summary.num_rows > 0
    statuses = set(got_summary.column("status").to_pylist())
    assert statuses <= {"stop", "review", "ok"}
    with pytest.raises(ValueError, match="radius"):
        boresight.scan(ref, field, error_model="A001Mc", ref_b_total=50000, ref_dip=72,
                       declination=-4, radius=-1)


@pytest.mark.parametrize("make", ["pyarrow", "polars", "pandas"])
def test_a_survey_table_goes_in_from_any_arrow_producer(make):
    md, inc, azi = [0.0, 100.0, 200.0, 300.0], [0.0, 5.0, 10.0, 15.0], [0.0, 45.0, 45.0, 50.0]
    if make == "pyarrow":
        survey = pa.table({"md": md, "inc": inc, "azi": azi})
    elif make == "polars":
        survey = pl.DataFrame({"md": md, "inc": inc, "azi": azi})
    else:
        import pandas as pd

        survey = pa.Table.from_pandas(pd.DataFrame({"MD": md, "Incl": inc, "Azim": azi}))
    t = boresight.trajectory(survey)
    # Minimum curvature of a 5° dogleg over 100 m, by the formula (docs/model.md).
    beta = math.radians(5.0)
    ratio = 2.0 / beta * math.tan(beta / 2.0)
    tvd = 50.0 * (1.0 + math.cos(beta)) * ratio
    assert t.num_rows == 4
    assert t.column("dls").to_pylist()[1] == pytest.approx(1.5, abs=1e-12)
    assert t.column("tvd").to_pylist()[1] == pytest.approx(tvd, abs=1e-9)


def test_tables_round_trip_through_the_codecs_and_pyarrow(tmp_path):
    t = boresight.trajectory(ISCWSA1, error_model="A001Mc", ref_b_total=50000, ref_dip=72,
                             declination=-4)
    for name in ["t.csv", "t.json", "t.xml", "t.las", "t.parquet"]:
        path = tmp_path / name
        boresight.write_table(t, path)
        back = boresight.read_table(path)
        assert back.num_rows == t.num_rows, name
        for c in ["md", "tvd", "north", "east"]:
            a, b = back.column(c).to_pylist(), t.column(c).to_pylist()
            tol = 1e-9 if name != "t.xml" else 1e-6
            assert all(abs(x - y) <= tol * max(1.0, abs(y)) for x, y in zip(a, b)), (name, c)
    # Parquet keeps the run's settings as metadata.
    back = boresight.read_table(tmp_path / "t.parquet")
    assert back.schema.metadata[b"error_model"] == t.schema.metadata[b"error_model"]
    # polars reads what the engine returns, without a copy through Python objects.
    frame = pl.from_arrow(t)
    assert frame.height == t.num_rows and frame["md"][-1] == t.column("md")[-1].as_py()
    boresight.write_table(frame, tmp_path / "p.csv", precision=3, units_row=True)
    lines = (tmp_path / "p.csv").read_text().splitlines()
    assert lines[1].startswith("m,deg,deg,m,m,m,deg/30m,m")


def test_bad_input_raises_the_exception_of_its_kind(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("md,inc,azi\n0,0,0\n100,200,0\n")
    with pytest.raises(boresight.InputError, match="line 3"):
        boresight.trajectory(str(bad))
    with pytest.raises(boresight.InputError, match="No such file"):
        boresight.process_log(str(tmp_path / "missing.mcap"))
    with pytest.raises(boresight.ModelError, match="A001Mc \\(MWD\\+SRGM\\)"):
        boresight.trajectory(ISCWSA1, error_model="NOPE")
    with pytest.raises(boresight.SetupError, match="within \\[-90, 90\\]"):
        boresight.process_log(DEMO, ref_dip=95)
    with pytest.raises(boresight.SetupError, match="magnetic field"):
        boresight.trajectory(ISCWSA1, error_model="A001Mc", declination=0)
    with pytest.raises(ValueError, match="units"):
        boresight.trajectory(ISCWSA1, units="furlong")
    assert issubclass(boresight.InputError, boresight.BoresightError)
    models = boresight.models()
    assert {"id": "A001Mc", "short_name": "MWD+SRGM"}.items() <= models[0].items()


def test_the_archive_example_runs_on_a_dask_cluster(tmp_path):
    from dask.distributed import Client, LocalCluster

    sys.path.insert(0, str(ROOT / "crates" / "python" / "examples"))
    import archive_on_dask

    archive = tmp_path / "archive"
    for well, run, log in [("A-1", "run1", "demo_ros2.mcap"), ("A-1", "run2", "demo_json.mcap"),
                           ("B-2", "run1", "demo.csv"), ("B-2", "run2", "demo_ros2.mcap")]:
        (archive / well).mkdir(parents=True, exist_ok=True)
        shutil.copy(FIXTURES / "logs" / log, archive / well / f"{run}{Path(log).suffix}")
    out = tmp_path / "dataset"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        done = archive_on_dask.process_archive(
            archive, out, client, dict(calibration=PROBE, **FIELD)
        )
    assert done["logs"] == 4
    assert (out / "well=A-1" / "run=run2").is_dir()
    rows = duckdb.sql(
        f"select well, run, count(*) as n, max(md) as td from "
        f"read_parquet('{out}/**/*.parquet', hive_partitioning = true) "
        f"group by well, run order by well, run"
    ).fetchall()
    assert rows == [("A-1", "run1", 41, 1200.0), ("A-1", "run2", 41, 1200.0),
                    ("B-2", "run1", 41, 1200.0), ("B-2", "run2", 41, 1200.0)]


def test_well_gives_the_command_lines_survey_and_overlaps(cli, tmp_path):
    well = str(FIXTURES / "well" / "D-1.toml")
    out, overlaps = tmp_path / "d1.csv", tmp_path / "overlaps.csv"
    run_cli(cli, "well", well, "--overlaps", str(overlaps), "-o", str(out))
    got, got_overlaps = boresight.well(well)
    for ours, path in [(got, out), (got_overlaps, overlaps)]:
        theirs = pacsv.read_csv(path)
        assert ours.column_names == theirs.column_names
        text = [c for c in ours.column_names if pa.types.is_string(ours.schema.field(c).type)]
        for c in text:
            # pyarrow reads `true` as a boolean and an empty cell as null.
            want = ["" if v is None else str(v).lower() if isinstance(v, bool) else str(v)
                    for v in theirs.column(c).to_pylist()]
            assert [str(v) for v in ours.column(c).to_pylist()] == want, c
        same_numbers(ours, theirs, [c for c in ours.column_names if c not in text])
    assert got.column("leg").to_pylist()[-1] == 3
    assert set(got_overlaps.column("ok").to_pylist()) == {"true"}
    with pytest.raises(boresight.InputError, match="no-such.toml"):
        boresight.well(str(tmp_path / "no-such.toml"))
    with pytest.raises(ValueError, match="k must be"):
        boresight.well(well, k=0)
