//! `boresight.clearance`: closest approach and ISCWSA separation factor of offset wells
//! against a reference (docs/guide/clearance.md), as `boresight clearance` computes them.

use boresight_pipeline::{ClearanceSettings, OffsetWell, UncertaintySettings, Units, clearance};
use boresight_render::{ClearanceRun, clearance_output};
use boresight_survey::Method;
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::arrow::to_arrow;
use crate::errors;
use crate::settings::{self, FieldArgs};
use crate::survey_table::{SurveyInput, well};

/// The arguments of `clearance`, gathered.
pub struct ClearanceArgs {
    pub units: String,
    pub method: String,
    pub error_model: String,
    pub field: FieldArgs,
    pub latitude: Option<f64>,
    pub rule: ClearanceSettings,
}

/// The units, the method and the error model of a clearance (or a scan, `what`).
pub fn prepare(a: &ClearanceArgs, what: &str) -> PyResult<(Units, Method, UncertaintySettings)> {
    let units: Units = settings::units(&a.units)?;
    let method = settings::method(&a.method)?;
    let field = a.field.resolve()?;
    let Some(uncertainty) = settings::uncertainty(Some(&a.error_model), &field, a.latitude, None)?
    else {
        return Err(errors::argument(format!("{what} needs an error model")));
    };
    Ok((units, method, uncertainty))
}

/// The wells' trajectories, their covariances and every approach, with the GIL released.
pub fn run(
    py: Python<'_>,
    reference: SurveyInput,
    offsets: Vec<(String, SurveyInput)>,
    a: &ClearanceArgs,
) -> PyResult<PyTable> {
    let (units, method, uncertainty) = prepare(a, "clearance")?;
    let (reference, reference_name) = well(reference, units, method)?;
    let offsets = offsets
        .into_iter()
        .map(|(name, input)| Ok(OffsetWell::survey(name, well(input, units, method)?.0)))
        .collect::<PyResult<Vec<_>>>()?;
    let results = py
        .detach(|| clearance(&reference, &offsets, &uncertainty, &a.rule.rule(units)))
        .map_err(errors::pipeline)?;
    let run = ClearanceRun {
        reference: &reference_name,
        units,
        settings: &a.rule,
        uncertainty: &uncertainty,
    };
    to_arrow(clearance_output(&results, &run))
}
