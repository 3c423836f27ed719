//! `boresight.scan`: a reference against every well of a field within a radius
//! (docs/guide/clearance.md#the-field-scan), as `boresight scan` computes it: the rows of
//! the wells within the radius and the alarm summary, one row per well.

use boresight_pipeline::{AlarmRule, OffsetWell, alarms, scan};
use boresight_render::{ClearanceRun, ScanRun, scan_output, scan_summary_table};
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::approaches::{ClearanceArgs, prepare};
use crate::arrow::to_arrow;
use crate::errors;
use crate::survey_table::{SurveyInput, well};

/// The scan's own arguments, beside the clearance ones.
pub struct ScanArgs {
    pub clearance: ClearanceArgs,
    /// The radius, m.
    pub radius_m: f64,
    pub alarm: AlarmRule,
}

/// The wells' trajectories, the field's index, the candidates' clearance (with the GIL
/// released): the rows and the summary as Arrow tables.
pub fn run(
    py: Python<'_>,
    reference: SurveyInput,
    field: Vec<(String, SurveyInput)>,
    a: &ScanArgs,
) -> PyResult<(PyTable, PyTable)> {
    let c = &a.clearance;
    if !(a.radius_m.is_finite() && a.radius_m > 0.0) {
        return Err(errors::argument(
            "radius must be a positive number of metres",
        ));
    }
    if !(a.alarm.stop.is_finite() && a.alarm.review.is_finite() && a.alarm.stop <= a.alarm.review) {
        return Err(errors::argument(
            "the rule's stop and review must be numbers, stop at most review",
        ));
    }
    let (units, method, uncertainty) = prepare(c, "scan")?;
    let (reference, reference_name) = well(reference, units, method)?;
    let mut seen = std::collections::HashSet::new();
    let wells = field
        .into_iter()
        .map(|(name, input)| {
            if !seen.insert(name.clone()) {
                return Err(errors::argument(format!(
                    "two wells of the field are named {name}"
                )));
            }
            Ok(OffsetWell::survey(name, well(input, units, method)?.0))
        })
        .collect::<PyResult<Vec<_>>>()?;
    let rule = c.rule.rule(units);
    let radius = a.radius_m * units.per_metre();
    let found = py
        .detach(|| scan(&reference, &wells, &uncertainty, &rule, radius))
        .map_err(errors::pipeline)?;
    let report = alarms(&found.wells, &a.alarm);
    let run = ScanRun {
        clearance: ClearanceRun {
            reference: &reference_name,
            units,
            settings: &c.rule,
            uncertainty: &uncertainty,
        },
        radius_m: a.radius_m,
        alarm: &a.alarm,
        field: found.field,
    };
    Ok((
        to_arrow(scan_output(&found, &run))?,
        to_arrow(scan_summary_table(&report, &run))?,
    ))
}
