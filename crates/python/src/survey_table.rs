//! `boresight.trajectory`: a station list (a file, or any Arrow table with md, inc and azi)
//! to its trajectory, with its position uncertainty when an error model is named, as
//! `boresight trajectory` computes it.

use std::path::Path;

use boresight_formats::{SurveyColumns, read_survey, survey_from_table};
use boresight_pipeline::{
    PipelineError, SurveyOptions, position_uncertainty, slot_tie_in, survey_trajectory,
};
use boresight_render::{RowUncertainty, Rows, trajectory_output};
use boresight_survey::Trajectory;
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::arrow::{from_arrow, to_arrow};
use crate::errors;
use crate::settings::{self, FieldArgs};

/// Where the stations come from.
pub enum SurveyInput {
    /// A file: CSV, JSON, WITSML or LAS (Parquet through pyarrow, in the Python layer).
    Path(String),
    /// An Arrow table, already read.
    Table(PyTable),
}

/// The arguments of `trajectory`, gathered.
pub struct TrajectoryArgs {
    pub units: String,
    pub method: String,
    pub tie_in: Option<Vec<f64>>,
    pub vs_azimuth: Option<f64>,
    pub error_model: Option<String>,
    pub field: FieldArgs,
    pub latitude: Option<f64>,
    pub sigma: Option<f64>,
}

/// Reads the survey, its declared length unit converted to `units`.
pub fn survey(
    input: SurveyInput,
    units: boresight_pipeline::Units,
) -> PyResult<(SurveyColumns, String)> {
    let (mut s, source) = match input {
        SurveyInput::Path(p) => (read_survey(Path::new(&p)).map_err(errors::format)?, p),
        SurveyInput::Table(t) => {
            let table = from_arrow(t, "the survey table")?;
            let name = "the survey table".to_string();
            (
                survey_from_table(Path::new(&name), table).map_err(errors::format)?,
                name,
            )
        }
    };
    if s.md.is_empty() {
        return Err(errors::input(format!("{source}: no stations")));
    }
    s.convert_to(units);
    Ok((s, source))
}

impl SurveyInput {
    /// A path (str or `os.PathLike`) or any Arrow table.
    pub fn extract(value: &Bound<'_, PyAny>) -> PyResult<Self> {
        match value.extract::<std::path::PathBuf>() {
            Ok(p) => Ok(SurveyInput::Path(p.display().to_string())),
            Err(_) => Ok(SurveyInput::Table(value.extract::<PyTable>()?)),
        }
    }
}

/// A well's trajectory: tied in at its slot when it lists one, else at `tie_in`.
pub fn well(
    input: SurveyInput,
    units: boresight_pipeline::Units,
    method: boresight_survey::Method,
) -> PyResult<(Trajectory, String)> {
    let (mut s, source) = survey(input, units)?;
    let options = SurveyOptions {
        tie_in: slot_tie_in(&s).unwrap_or_default(),
        units,
        method,
        vs_azimuth: None,
    };
    let t = survey_trajectory(&mut s, &source, &options).map_err(errors::pipeline)?;
    Ok((t, source))
}

/// The trajectory table, the work done with the GIL released.
pub fn run(py: Python<'_>, input: SurveyInput, a: &TrajectoryArgs) -> PyResult<PyTable> {
    let units = settings::units(&a.units)?;
    let (mut s, source) = survey(input, units)?;
    let tie_in = settings::tie_in(a.tie_in.clone())?
        .or_else(|| slot_tie_in(&s))
        .unwrap_or_default();
    let options = SurveyOptions {
        tie_in,
        units,
        method: settings::method(&a.method)?,
        vs_azimuth: a.vs_azimuth.map(f64::to_radians),
    };
    let reference = a.field.resolve()?;
    let uncertainty =
        settings::uncertainty(a.error_model.as_deref(), &reference, a.latitude, a.sigma)?;
    let stations = s.md.len();
    let table = py
        .detach(|| {
            let t = survey_trajectory(&mut s, &source, &options)?;
            let covariance = match &uncertainty {
                Some(u) => Some(position_uncertainty(&t, u)?),
                None => None,
            };
            let rows = Rows::Stations {
                tie_in_rows: t.len() - stations,
            };
            let with = uncertainty
                .as_ref()
                .zip(covariance.as_ref())
                .map(|(settings, c)| RowUncertainty {
                    settings,
                    covariances: &c.covariances,
                    bias: c.bias.as_deref(),
                });
            Ok::<_, PipelineError>(trajectory_output(t, rows, &tie_in, &source, with))
        })
        .map_err(errors::pipeline)?;
    to_arrow(table)
}
