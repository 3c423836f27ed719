"""boresight: borehole survey probe logs to well trajectories, from Python.

The engine is the Rust pipeline of the ``boresight`` command line; this package calls it
in-process. Tables come back as ``pyarrow.Table`` (with the run's settings as schema
metadata, as in the Parquet files the command writes) and any Arrow table goes in: pyarrow,
polars, DuckDB relations, or pandas through ``pyarrow.Table.from_pandas``. The GIL is
released while the engine works, so threads and Dask workers run logs side by side.

Each failure raises an exception of its kind, all under :class:`BoresightError`:
:class:`InputError` (a log, survey or table that cannot be read or surveyed),
:class:`ModelError` (an error model unknown, unsupported or failing) and
:class:`SetupError` (settings that contradict each other or the physics). What a run
assumed (a declination of 0, an ideal probe, no reference field) is a ``UserWarning``.

See docs/guide/python.md in the repository.
"""

from __future__ import annotations

import os
from typing import Any

import pyarrow as pa

from . import _boresight
from ._boresight import (
    BoresightError,
    InputError,
    ModelError,
    SetupError,
    __version__,
    calibrate,
    clearance,
    models,
    process_log,
    scan,
    solve,
    trajectory,
    well,
)

__all__ = [
    "BoresightError",
    "InputError",
    "ModelError",
    "SetupError",
    "__version__",
    "calibrate",
    "clearance",
    "models",
    "process_log",
    "read_table",
    "scan",
    "solve",
    "trajectory",
    "well",
    "write_table",
]


def _is_parquet(path: str | os.PathLike[str]) -> bool:
    return os.fspath(path).lower().endswith((".parquet", ".pq"))


def read_table(path: str | os.PathLike[str]) -> pa.Table:
    """A table file as a ``pyarrow.Table``: CSV, JSON, WITSML 1.4.1.1 (``.xml``), LAS 2.0
    (``.las``) by the engine's codecs, Parquet by pyarrow (its key-value metadata kept as
    the schema's)."""
    if _is_parquet(path):
        import pyarrow.parquet as pq

        return pq.read_table(path)
    return _boresight.read_table(path)


def write_table(
    table: Any,
    path: str | os.PathLike[str],
    *,
    precision: int | None = None,
    units_row: bool = False,
) -> None:
    """Writes any Arrow table (pyarrow, polars, ...) in the format of ``path``'s extension:
    CSV, JSON, WITSML 1.4.1.1 or LAS 2.0 by the engine's codecs, whole or not at all;
    Parquet by pyarrow. ``precision``: decimals in CSV and JSON; ``units_row``: a row of
    units under the CSV header."""
    if _is_parquet(path):
        import pyarrow.parquet as pq

        table = pa.table(table)
        # As the command line writes Parquet: no dictionary for the numbers, whose values
        # rarely repeat (probing for one costs most of the write), one for the text.
        text = [f.name for f in table.schema if pa.types.is_string(f.type)]
        pq.write_table(table, path, use_dictionary=text)
        return
    _boresight.write_table(table, path, precision=precision, units_row=units_row)
