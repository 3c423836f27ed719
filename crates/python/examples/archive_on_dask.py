"""Process an archive of probe logs on a Dask cluster into a hive-partitioned Parquet
dataset, read back by DuckDB (docs/guide/python.md#an-archive-on-a-cluster).

The archive is a folder of ``<well>/<run>.mcap`` (or ``.csv``) logs. Dask schedules, one
task per log; each task runs ``boresight.process_log`` (the GIL released, so a worker's
threads run logs side by side) and returns an Arrow table with its ``well`` and ``run``;
pyarrow writes them as ``well=<well>/run=<run>/part-0.parquet``.

    python examples/archive_on_dask.py ARCHIVE OUT [--workers N] [option=value ...]

Options are ``process_log``'s keyword arguments (``calibration=probe.toml``,
``declination=3.5``, ...); numbers are read as numbers.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.dataset as ds

import boresight


def logs_of(archive: Path) -> list[tuple[str, str, Path]]:
    """Every log of the archive as (well, run, path), in a stable order."""
    found = []
    for path in sorted(archive.glob("*/*")):
        if path.suffix.lower() in (".mcap", ".csv") and not path.name.endswith(".truth.csv"):
            found.append((path.parent.name, path.stem, path))
    return found


def process_one(well: str, run: str, path: str, options: dict[str, Any]) -> pa.Table:
    """One log, on a worker: its trajectory and station columns, with its well and run."""
    import warnings

    with warnings.catch_warnings():
        # What a run assumed is in the table's metadata and the options; a worker's
        # warnings would go to its own stderr.
        warnings.simplefilter("ignore", UserWarning)
        table = boresight.process_log(path, **options)
    n = table.num_rows
    return table.append_column("well", pa.array([well] * n)).append_column(
        "run", pa.array([run] * n)
    )


def process_archive(archive: Path, out: Path, client: Any, options: dict[str, Any]) -> dict:
    """Every log of ``archive`` through ``client`` (a dask.distributed Client) into the
    dataset at ``out``; returns what was done and how fast."""
    logs = logs_of(archive)
    start = time.perf_counter()
    futures = [
        client.submit(process_one, well, run, str(path), options, pure=False)
        for well, run, path in logs
    ]
    tables = client.gather(futures)
    # The engine's metadata differs per log (its input path): the dataset keeps the columns.
    tables = [t.replace_schema_metadata(None) for t in tables]
    ds.write_dataset(
        pa.concat_tables(tables),
        out,
        format="parquet",
        partitioning=["well", "run"],
        partitioning_flavor="hive",
        existing_data_behavior="overwrite_or_ignore",
    )
    seconds = time.perf_counter() - start
    return {"logs": len(logs), "seconds": seconds, "logs_per_second": len(logs) / seconds}


def main(argv: list[str]) -> None:
    from dask.distributed import Client, LocalCluster

    args = [a for a in argv if "=" not in a]
    options: dict[str, Any] = {}
    for a in argv:
        if "=" in a and not a.startswith("--"):
            key, value = a.split("=", 1)
            try:
                options[key] = float(value)
            except ValueError:
                options[key] = value
    workers = 2
    if "--workers" in args:
        workers = int(args[args.index("--workers") + 1])
        args = [a for a in args if a not in ("--workers", str(workers))]
    archive, out = Path(args[0]), Path(args[1])
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True) as cluster:
        with Client(cluster) as client:
            done = process_archive(archive, out, client, options)
    print(
        f"{done['logs']} logs in {done['seconds']:.2f} s: "
        f"{done['logs_per_second']:.1f} logs/s on {workers} workers"
    )


if __name__ == "__main__":
    main(sys.argv[1:])
