//! `boresight.well(path)`: a well file's survey program to its definitive survey and its
//! overlap QC, as `boresight well` (docs/guide/wells.md).

use std::path::Path;

use boresight_pipeline::{DEFAULT_OVERLAP_K, UncertaintyOptions, WellOptions, well_survey};
use boresight_render::{overlaps_table, well_output};
use pyo3::prelude::*;

use crate::arrow::to_arrow;
use crate::errors;

/// The definitive survey and the overlap rows, as Arrow tables; the ellipse columns at
/// `sigma` σ, the overlap limits at `k` σ.
pub fn run(
    py: Python<'_>,
    path: &Path,
    sigma: Option<f64>,
    k: Option<f64>,
) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
    let positive = |v: Option<f64>, what: &str, default: f64| match v {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(errors::argument(format!(
            "{what} must be a positive number, not {x}"
        ))),
        v => Ok(v.unwrap_or(default)),
    };
    let options = WellOptions {
        uncertainty: UncertaintyOptions {
            ellipse_sigma: positive(sigma, "sigma", UncertaintyOptions::default().ellipse_sigma)?,
            ..UncertaintyOptions::default()
        },
        overlap_k: positive(k, "k", DEFAULT_OVERLAP_K)?,
        ..WellOptions::default()
    };
    let mut well = py
        .detach(|| well_survey(path, &options))
        .map_err(errors::pipeline)?;
    let overlaps = std::mem::take(&mut well.overlaps);
    let table = well_output(well, &path.display().to_string());
    Ok((
        to_arrow(table)?.into_pyarrow(py)?.unbind(),
        to_arrow(overlaps_table(&overlaps))?
            .into_pyarrow(py)?
            .unbind(),
    ))
}
