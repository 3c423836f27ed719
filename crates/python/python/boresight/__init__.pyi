"""Type stubs of boresight (the functions are implemented in Rust, boresight._boresight)."""

import os
from typing import Any, Callable, Sequence

import pyarrow as pa

__version__: str

class BoresightError(Exception): ...
class InputError(BoresightError): ...
class ModelError(BoresightError): ...
class SetupError(BoresightError): ...

_Path = str | os.PathLike[str]

def process_log(
    path: _Path,
    *,
    calibration: _Path | None = None,
    declination: float | None = None,
    grid_convergence: float | None = None,
    site: Sequence[float] | None = None,
    date: str | None = None,
    ref_gravity: float | None = None,
    ref_b_total: float | None = None,
    ref_dip: float | None = None,
    accel_unit: str = "g",
    stations: float | None = None,
    units: str = "m",
    method: str = "minimum-curvature",
    tie_in: Sequence[float] | None = None,
    vs_azimuth: float | None = None,
    msa: bool = False,
    error_model: str | None = None,
    calibration_errors: bool = False,
    latitude: float | None = None,
    sigma: float | None = None,
    skip_corrupt: bool = False,
    progress: Callable[[float], object] | None = None,
) -> pa.Table:
    """A raw probe log (MCAP or CSV) through the whole pipeline: stations, angles, QC,
    trajectory (and its covariance with ``error_model``; ``"calibration"``: the probe's own
    terms, from the calibration file's covariance and the stations' noise;
    ``calibration_errors=True``: the named model with its sensor terms replaced by those). ``stations``: None for the stops,
    else the bin length in metres of a moving log. Angles in degrees; ``site`` is
    (latitude, longitude[, altitude_m]) with ``date`` YYYY-MM-DD for the World Magnetic
    Model. ``progress`` is called with the fraction of the log read (0 to 1)."""

def trajectory(
    survey: _Path | Any,
    *,
    units: str = "m",
    method: str = "minimum-curvature",
    tie_in: Sequence[float] | None = None,
    vs_azimuth: float | None = None,
    error_model: str | None = None,
    declination: float | None = None,
    grid_convergence: float | None = None,
    site: Sequence[float] | None = None,
    date: str | None = None,
    ref_gravity: float | None = None,
    ref_b_total: float | None = None,
    ref_dip: float | None = None,
    latitude: float | None = None,
    sigma: float | None = None,
) -> pa.Table:
    """A station list (a file, or any Arrow table with md, inc, azi in degrees) to its
    trajectory by minimum curvature, with the ISCWSA covariance columns when
    ``error_model`` names a model (an OWSG id or short name, ``iscwsa-mwd-rev4``, or a
    model file)."""

def clearance(
    reference: _Path | Any,
    offsets: dict[str, _Path | Any],
    *,
    error_model: str,
    units: str = "m",
    method: str = "minimum-curvature",
    declination: float | None = None,
    grid_convergence: float | None = None,
    site: Sequence[float] | None = None,
    date: str | None = None,
    ref_gravity: float | None = None,
    ref_b_total: float | None = None,
    ref_dip: float | None = None,
    latitude: float | None = None,
    k: float | None = None,
    sigma_pa: float | None = None,
    surface_margin: float | None = None,
    ref_hole: float | None = None,
    offset_hole: float | None = None,
) -> pa.Table:
    """Closest approach and ISCWSA separation factor of each offset (name -> file or Arrow
    table) against the reference, one row per reference station per offset; the rule's
    k, sigma_pa (m), surface_margin (m) and hole diameters (inches) as in the command."""

def scan(
    reference: _Path | Any,
    field: dict[str, _Path | Any],
    *,
    error_model: str,
    radius: float | None = None,
    stop: float | None = None,
    review: float | None = None,
    units: str = "m",
    method: str = "minimum-curvature",
    declination: float | None = None,
    grid_convergence: float | None = None,
    site: Sequence[float] | None = None,
    date: str | None = None,
    ref_gravity: float | None = None,
    ref_b_total: float | None = None,
    ref_dip: float | None = None,
    latitude: float | None = None,
    k: float | None = None,
    sigma_pa: float | None = None,
    surface_margin: float | None = None,
    ref_hole: float | None = None,
    offset_hole: float | None = None,
) -> tuple[pa.Table, pa.Table]:
    """The reference against every well of the field (name -> file or Arrow table) that
    comes within radius metres (1000 by default), as `boresight scan`: the clearance rows
    of those wells and the alarm summary, one row per well, its status by stop (1.0) and
    review (1.5)."""

def well(
    path: _Path, *, sigma: float | None = None, k: float | None = None
) -> tuple[pa.Table, pa.Table]:
    """A well file's survey program to (its definitive survey, its overlap QC), as
    `boresight well`: the legs joined, the covariance across them, each row's leg, tool and
    run; the overlap limits at k σ (2 by default)."""

def solve(
    path: _Path,
    *,
    calibration: _Path | None = None,
    declination: float | None = None,
    grid_convergence: float | None = None,
    site: Sequence[float] | None = None,
    date: str | None = None,
    ref_gravity: float | None = None,
    ref_b_total: float | None = None,
    ref_dip: float | None = None,
    accel_unit: str = "g",
    msa: bool = False,
) -> pa.Table:
    """Averaged station readings (md, gx..bz[, temp_c]) to angles and QC, one row each."""

def calibrate(
    path: _Path,
    *,
    ref_b_total: float | None = None,
    ref_dip: float | None = None,
    ref_gravity: float | None = None,
    site: Sequence[float] | None = None,
    date: str | None = None,
    accel_unit: str = "g",
) -> tuple[str, str]:
    """A stand run to the probe's calibration: (the calibration file's TOML text, the
    fit's report)."""

def read_table(path: _Path) -> pa.Table:
    """A table file (CSV, JSON, WITSML, LAS; Parquet by pyarrow) as a pyarrow.Table."""

def write_table(
    table: Any, path: _Path, *, precision: int | None = None, units_row: bool = False
) -> None:
    """Any Arrow table written by extension (CSV, JSON, WITSML, LAS; Parquet by pyarrow)."""

def models() -> list[dict[str, str]]:
    """The bundled error models: id, short_name, tool_type, long_name, revision."""
