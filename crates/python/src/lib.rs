//! `boresight` from Python (docs/guide/python.md): the pipeline's entry points behind a
//! Python API, Arrow in and out through pyo3-arrow's PyCapsule interface, the GIL released
//! while the engine works, each failure a Python exception of its kind (`errors`). This
//! crate only wires arguments; the work is the libraries'.

/// The engine's allocations through mimalloc, as in the command line (py-polars does the
/// same with its allocator): a log read and solved allocates large columns one after
/// another, and the system allocator hands them back to the kernel between steps
/// (measured: `process_log` 11% slower than the command line without it).
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

mod approaches;
mod arrow;
mod errors;
mod field_scan;
mod process;
mod readings;
mod settings;
mod survey_table;
mod tables;
mod well_program;

use std::ffi::CString;
use std::path::PathBuf;

use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::process::ProcessArgs;
use crate::settings::FieldArgs;
use crate::survey_table::{SurveyInput, TrajectoryArgs};

/// A Python `UserWarning` with `text`: what a run assumed, said as the command line says
/// it on stderr.
fn warn(py: Python<'_>, text: &str) -> PyResult<()> {
    let message =
        CString::new(text.replace('\0', " ")).map_err(|e| errors::argument(e.to_string()))?;
    PyErr::warn(py, &py.get_type::<PyUserWarning>(), &message, 2)
}

/// Raw probe log (MCAP or CSV) -> stations -> angles -> QC -> trajectory, as a
/// `pyarrow.Table` with `boresight process`'s columns and metadata. `error_model=
/// "calibration"` propagates the probe's own terms, `calibration_errors=True` puts them in
/// place of the named model's sensor terms (docs/guide/own-uncertainty.md). `progress`, when
/// given, is called with the fraction read (0 to 1) as the read goes on; an exception it
/// raises is raised once the run ends, and it is not called again.
#[pyfunction]
#[pyo3(signature = (
    path, *, calibration=None, declination=None, grid_convergence=None, site=None, date=None,
    ref_gravity=None, ref_b_total=None, ref_dip=None, accel_unit="g", stations=None,
    units="m", method="minimum-curvature", tie_in=None, vs_azimuth=None, msa=false,
    error_model=None, calibration_errors=false, latitude=None, sigma=None, skip_corrupt=false,
    progress=None
))]
#[allow(clippy::too_many_arguments)] // ok: Python keyword arguments, one per option
fn process_log(
    py: Python<'_>,
    path: PathBuf,
    calibration: Option<PathBuf>,
    declination: Option<f64>,
    grid_convergence: Option<f64>,
    site: Option<Vec<f64>>,
    date: Option<String>,
    ref_gravity: Option<f64>,
    ref_b_total: Option<f64>,
    ref_dip: Option<f64>,
    accel_unit: &str,
    stations: Option<f64>,
    units: &str,
    method: &str,
    tie_in: Option<Vec<f64>>,
    vs_azimuth: Option<f64>,
    msa: bool,
    error_model: Option<String>,
    calibration_errors: bool,
    latitude: Option<f64>,
    sigma: Option<f64>,
    skip_corrupt: bool,
    progress: Option<Py<PyAny>>,
) -> PyResult<Py<PyAny>> {
    let args = ProcessArgs {
        path,
        calibration,
        field: FieldArgs {
            ref_gravity,
            ref_b_total,
            ref_dip,
            declination,
            grid_convergence,
            site,
            date,
        },
        accel_unit: accel_unit.to_string(),
        stations,
        units: units.to_string(),
        method: method.to_string(),
        tie_in,
        vs_azimuth,
        msa,
        error_model,
        calibration_errors,
        latitude,
        sigma,
        skip_corrupt,
        progress,
    };
    Ok(process::run(py, &args)?.into_pyarrow(py)?.unbind())
}

/// A station list (a file, or an Arrow table with md, inc, azi) -> trajectory, with the
/// covariance columns when `error_model` names a model.
#[pyfunction]
#[pyo3(signature = (
    survey, *, units="m", method="minimum-curvature", tie_in=None, vs_azimuth=None,
    error_model=None, declination=None, grid_convergence=None, site=None, date=None,
    ref_gravity=None, ref_b_total=None, ref_dip=None, latitude=None, sigma=None
))]
#[allow(clippy::too_many_arguments)] // ok: Python keyword arguments, one per option
fn trajectory(
    py: Python<'_>,
    survey: &Bound<'_, PyAny>,
    units: &str,
    method: &str,
    tie_in: Option<Vec<f64>>,
    vs_azimuth: Option<f64>,
    error_model: Option<String>,
    declination: Option<f64>,
    grid_convergence: Option<f64>,
    site: Option<Vec<f64>>,
    date: Option<String>,
    ref_gravity: Option<f64>,
    ref_b_total: Option<f64>,
    ref_dip: Option<f64>,
    latitude: Option<f64>,
    sigma: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let input = SurveyInput::extract(survey)?;
    let args = TrajectoryArgs {
        units: units.to_string(),
        method: method.to_string(),
        tie_in,
        vs_azimuth,
        error_model,
        field: FieldArgs {
            ref_gravity,
            ref_b_total,
            ref_dip,
            declination,
            grid_convergence,
            site,
            date,
        },
        latitude,
        sigma,
    };
    Ok(survey_table::run(py, input, &args)?
        .into_pyarrow(py)?
        .unbind())
}

/// The separation rule from the keyword arguments given, the command's defaults for the
/// others.
fn separation(
    k: Option<f64>,
    sigma_pa: Option<f64>,
    surface_margin: Option<f64>,
    ref_hole: Option<f64>,
    offset_hole: Option<f64>,
) -> boresight_pipeline::ClearanceSettings {
    let d = boresight_pipeline::ClearanceSettings::default();
    boresight_pipeline::ClearanceSettings {
        k: k.unwrap_or(d.k),
        sigma_pa_m: sigma_pa.unwrap_or(d.sigma_pa_m),
        surface_margin_m: surface_margin.unwrap_or(d.surface_margin_m),
        ref_hole_in: ref_hole.unwrap_or(d.ref_hole_in),
        offset_hole_in: offset_hole.unwrap_or(d.offset_hole_in),
    }
}

/// Closest approach and ISCWSA separation factor of `offsets` (a dict of name to file or
/// Arrow table) against `reference`, one row per reference station per offset.
#[pyfunction]
#[pyo3(signature = (
    reference, offsets, *, error_model, units="m", method="minimum-curvature",
    declination=None, grid_convergence=None, site=None, date=None, ref_gravity=None,
    ref_b_total=None, ref_dip=None, latitude=None, k=None, sigma_pa=None,
    surface_margin=None, ref_hole=None, offset_hole=None
))]
#[allow(clippy::too_many_arguments)] // ok: Python keyword arguments, one per option
fn clearance(
    py: Python<'_>,
    reference: &Bound<'_, PyAny>,
    offsets: &Bound<'_, pyo3::types::PyDict>,
    error_model: String,
    units: &str,
    method: &str,
    declination: Option<f64>,
    grid_convergence: Option<f64>,
    site: Option<Vec<f64>>,
    date: Option<String>,
    ref_gravity: Option<f64>,
    ref_b_total: Option<f64>,
    ref_dip: Option<f64>,
    latitude: Option<f64>,
    k: Option<f64>,
    sigma_pa: Option<f64>,
    surface_margin: Option<f64>,
    ref_hole: Option<f64>,
    offset_hole: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let offsets = offsets
        .iter()
        .map(|(name, well)| Ok((name.extract::<String>()?, SurveyInput::extract(&well)?)))
        .collect::<PyResult<Vec<_>>>()?;
    let args = approaches::ClearanceArgs {
        units: units.to_string(),
        method: method.to_string(),
        error_model,
        field: FieldArgs {
            ref_gravity,
            ref_b_total,
            ref_dip,
            declination,
            grid_convergence,
            site,
            date,
        },
        latitude,
        rule: separation(k, sigma_pa, surface_margin, ref_hole, offset_hole),
    };
    let input = SurveyInput::extract(reference)?;
    Ok(approaches::run(py, input, offsets, &args)?
        .into_pyarrow(py)?
        .unbind())
}

/// A reference against every well of `field` (a dict of name to file or Arrow table) that
/// comes within `radius` metres: the clearance rows of those wells (minima between
/// reference stations included) and the alarm summary (one row per well, its status by
/// `stop` and `review`), as `boresight scan` writes them.
#[pyfunction]
#[pyo3(signature = (
    reference, field, *, error_model, radius=None, stop=None, review=None, units="m",
    method="minimum-curvature", declination=None, grid_convergence=None, site=None,
    date=None, ref_gravity=None, ref_b_total=None, ref_dip=None, latitude=None, k=None,
    sigma_pa=None, surface_margin=None, ref_hole=None, offset_hole=None
))]
#[allow(clippy::too_many_arguments)] // ok: Python keyword arguments, one per option
fn scan(
    py: Python<'_>,
    reference: &Bound<'_, PyAny>,
    field: &Bound<'_, pyo3::types::PyDict>,
    error_model: String,
    radius: Option<f64>,
    stop: Option<f64>,
    review: Option<f64>,
    units: &str,
    method: &str,
    declination: Option<f64>,
    grid_convergence: Option<f64>,
    site: Option<Vec<f64>>,
    date: Option<String>,
    ref_gravity: Option<f64>,
    ref_b_total: Option<f64>,
    ref_dip: Option<f64>,
    latitude: Option<f64>,
    k: Option<f64>,
    sigma_pa: Option<f64>,
    surface_margin: Option<f64>,
    ref_hole: Option<f64>,
    offset_hole: Option<f64>,
) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
    let wells = field
        .iter()
        .map(|(name, well)| Ok((name.extract::<String>()?, SurveyInput::extract(&well)?)))
        .collect::<PyResult<Vec<_>>>()?;
    let alarm = boresight_pipeline::AlarmRule::default();
    let args = field_scan::ScanArgs {
        clearance: approaches::ClearanceArgs {
            units: units.to_string(),
            method: method.to_string(),
            error_model,
            field: FieldArgs {
                ref_gravity,
                ref_b_total,
                ref_dip,
                declination,
                grid_convergence,
                site,
                date,
            },
            latitude,
            rule: separation(k, sigma_pa, surface_margin, ref_hole, offset_hole),
        },
        radius_m: radius.unwrap_or(boresight_pipeline::DEFAULT_RADIUS_M),
        alarm: boresight_pipeline::AlarmRule {
            stop: stop.unwrap_or(alarm.stop),
            review: review.unwrap_or(alarm.review),
        },
    };
    let input = SurveyInput::extract(reference)?;
    let (rows, summary) = field_scan::run(py, input, wells, &args)?;
    Ok((
        rows.into_pyarrow(py)?.unbind(),
        summary.into_pyarrow(py)?.unbind(),
    ))
}

/// Station readings already averaged (md, gx, gy, gz, bx, by, bz[, temp_c]; a CSV file)
/// to angles and QC, one row per reading.
#[pyfunction]
#[pyo3(signature = (
    path, *, calibration=None, declination=None, grid_convergence=None, site=None, date=None,
    ref_gravity=None, ref_b_total=None, ref_dip=None, accel_unit="g", msa=false
))]
#[allow(clippy::too_many_arguments)] // ok: Python keyword arguments, one per option
fn solve(
    py: Python<'_>,
    path: PathBuf,
    calibration: Option<PathBuf>,
    declination: Option<f64>,
    grid_convergence: Option<f64>,
    site: Option<Vec<f64>>,
    date: Option<String>,
    ref_gravity: Option<f64>,
    ref_b_total: Option<f64>,
    ref_dip: Option<f64>,
    accel_unit: &str,
    msa: bool,
) -> PyResult<Py<PyAny>> {
    let field = FieldArgs {
        ref_gravity,
        ref_b_total,
        ref_dip,
        declination,
        grid_convergence,
        site,
        date,
    };
    let table = readings::solve(py, &path, calibration, &field, accel_unit, msa)?;
    Ok(table.into_pyarrow(py)?.unbind())
}

/// A well file's survey program (legs of station lists and raw logs, each with its tool) to
/// its definitive survey, with the uncertainty across the legs, and the overlap QC of each
/// leg against the one above: (survey, overlaps).
#[pyfunction]
#[pyo3(signature = (path, *, sigma=None, k=None))]
fn well(
    py: Python<'_>,
    path: PathBuf,
    sigma: Option<f64>,
    k: Option<f64>,
) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
    well_program::run(py, &path, sigma, k)
}

/// A stand run (many still orientations, no depth) to the probe's calibration: the
/// calibration file's text (TOML, for `calibration=`) and the fit's report (residuals
/// before and after, each parameter with its standard error).
#[pyfunction]
#[pyo3(signature = (
    path, *, ref_b_total=None, ref_dip=None, ref_gravity=None, site=None, date=None,
    accel_unit="g"
))]
#[allow(clippy::too_many_arguments)] // ok: Python keyword arguments, one per option
fn calibrate(
    py: Python<'_>,
    path: PathBuf,
    ref_b_total: Option<f64>,
    ref_dip: Option<f64>,
    ref_gravity: Option<f64>,
    site: Option<Vec<f64>>,
    date: Option<String>,
    accel_unit: &str,
) -> PyResult<(String, String)> {
    let field = FieldArgs {
        ref_gravity,
        ref_b_total,
        ref_dip,
        site,
        date,
        ..FieldArgs::default()
    };
    readings::calibrate(py, &path, &field, accel_unit)
}

/// A table file (CSV, JSON, WITSML, LAS) as a `pyarrow.Table`.
#[pyfunction]
fn read_table(py: Python<'_>, path: PathBuf) -> PyResult<Py<PyAny>> {
    let path = path.display().to_string();
    Ok(tables::read(py, &path)?.into_pyarrow(py)?.unbind())
}

/// An Arrow table written as CSV, JSON, WITSML or LAS (by extension), whole or not at all.
#[pyfunction]
#[pyo3(signature = (table, path, *, precision=None, units_row=false))]
fn write_table(
    py: Python<'_>,
    table: PyTable,
    path: PathBuf,
    precision: Option<usize>,
    units_row: bool,
) -> PyResult<()> {
    tables::write(py, table, &path.display().to_string(), precision, units_row)
}

/// The bundled error models: a list of dicts (id, short_name, tool_type, long_name,
/// revision).
#[pyfunction]
fn models(py: Python<'_>) -> PyResult<Vec<Py<PyAny>>> {
    boresight_pipeline::bundled_models()
        .into_iter()
        .map(|m| {
            let d = pyo3::types::PyDict::new(py);
            d.set_item("id", m.id)?;
            d.set_item("short_name", m.short_name)?;
            d.set_item("tool_type", m.tool_type)?;
            d.set_item("long_name", m.long_name)?;
            d.set_item("revision", m.revision)?;
            Ok(d.into_any().unbind())
        })
        .collect()
}

/// The extension module.
#[pymodule]
fn _boresight(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_function(wrap_pyfunction!(process_log, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory, m)?)?;
    m.add_function(wrap_pyfunction!(well, m)?)?;
    m.add_function(wrap_pyfunction!(clearance, m)?)?;
    m.add_function(wrap_pyfunction!(scan, m)?)?;
    m.add_function(wrap_pyfunction!(solve, m)?)?;
    m.add_function(wrap_pyfunction!(calibrate, m)?)?;
    m.add_function(wrap_pyfunction!(read_table, m)?)?;
    m.add_function(wrap_pyfunction!(write_table, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add("BoresightError", py.get_type::<errors::BoresightError>())?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("ModelError", py.get_type::<errors::ModelError>())?;
    m.add("SetupError", py.get_type::<errors::SetupError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
