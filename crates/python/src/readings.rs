//! `boresight.solve` (averaged station readings to angles and QC, as `boresight solve`)
//! and `boresight.calibrate` (a stand run to the probe's calibration file, as `boresight
//! calibrate`).

use std::path::{Path, PathBuf};

use boresight_formats::read_station_readings;
use boresight_pipeline::{
    Log, PipelineError, ReadOptions, StationConfig, calibrate_log, load_probe, solve_readings,
};
use boresight_render::{calibration_file, calibration_report, solve_output};
use boresight_solver::{ProbeModel, SolveModel, Solver};
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::arrow::to_arrow;
use crate::errors;
use crate::settings::{self, FieldArgs};

/// g per unit of the accelerometer readings, by the command line's names.
pub fn accel_to_g(unit: &str) -> PyResult<f64> {
    match unit {
        "g" => Ok(1.0),
        "mps2" => Ok(1.0 / boresight_pipeline::STANDARD_GRAVITY),
        other => Err(errors::argument(format!(
            "accel_unit '{other}': 'g' or 'mps2'"
        ))),
    }
}

/// The solved readings' table.
pub fn solve(
    py: Python<'_>,
    path: &Path,
    calibration: Option<PathBuf>,
    field: &FieldArgs,
    accel_unit: &str,
    msa: bool,
) -> PyResult<PyTable> {
    let probe = match &calibration {
        Some(p) => load_probe(p).map_err(errors::pipeline)?,
        None => ProbeModel::ideal(),
    };
    let reference = field.resolve()?;
    let limits = settings::qc_limits(&reference, None, None, None);
    let solver = Solver::new(probe, SolveModel::Exact, reference.north())
        .map_err(|e| errors::input(e.to_string()))?;
    let readings = read_station_readings(path, accel_to_g(accel_unit)?).map_err(errors::format)?;
    let table = py
        .detach(|| {
            let (solved, _, fit) =
                solve_readings(&readings, &solver, &limits, msa).map_err(|source| {
                    PipelineError::Msa {
                        path: path.to_path_buf(),
                        source,
                    }
                })?;
            Ok::<_, PipelineError>(solve_output(
                &solved,
                fit.as_ref(),
                &solver,
                calibration.as_deref(),
                path,
            ))
        })
        .map_err(errors::pipeline)?;
    to_arrow(table)
}

/// The calibration file's text (TOML) and the fit's report.
pub fn calibrate(
    py: Python<'_>,
    path: &Path,
    field: &FieldArgs,
    accel_unit: &str,
) -> PyResult<(String, String)> {
    let reference = field.resolve()?.stand().map_err(errors::setup)?;
    let read = ReadOptions {
        accel_to_g: accel_to_g(accel_unit)?,
        ..ReadOptions::default()
    };
    py.detach(|| {
        let log = Log::open(path)?;
        let run = calibrate_log(&log, &read, StationConfig::default(), &reference)?;
        let file = calibration_file(&path.display().to_string(), &run, &reference);
        Ok::<_, PipelineError>((file, calibration_report(run.stills, &run.calibration)))
    })
    .map_err(errors::pipeline)
}
