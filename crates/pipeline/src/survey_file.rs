//! A survey read from a file (a station list, a listing, a trajectory of this tool) to its
//! trajectory: shared by the commands and the Python package that read station lists, so
//! that each ties a survey in and names a bad row the same way.

use boresight_formats::SurveyColumns;
use boresight_survey::{Method, Stations, SurveyError, TieIn, Trajectory};
use boresight_types::Units;

use crate::PipelineError;

/// The tie-in at the survey's own first row, when the file lists its position there (its
/// slot, or a sidetrack's kick-off): that row's MD and direction, the position listed.
pub fn slot_tie_in(survey: &SurveyColumns) -> Option<TieIn> {
    let [tvd, north, east] = survey.slot?;
    Some(TieIn {
        md: *survey.md.first()?,
        inc: survey.inc.first()?.to_radians(),
        azi: survey.azi.first()?.to_radians(),
        tvd,
        north,
        east,
    })
}

/// How a survey's trajectory is computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurveyOptions {
    /// The known point it starts from.
    pub tie_in: TieIn,
    /// The length unit of its MDs (already converted to it, `SurveyColumns::convert_to`).
    pub units: Units,
    /// How the path between stations is modelled.
    pub method: Method,
    /// Vertical-section azimuth, rad; `None`: the closure azimuth at TD.
    pub vs_azimuth: Option<f64>,
}

/// The trajectory of `survey` (its columns, degrees, moved in rather than copied), a bad
/// station named by its line or record in `source`.
pub fn survey_trajectory(
    survey: &mut SurveyColumns,
    source: &str,
    options: &SurveyOptions,
) -> Result<Trajectory, PipelineError> {
    let take = std::mem::take;
    let stations = Stations::from_degrees(
        take(&mut survey.md),
        take(&mut survey.inc),
        take(&mut survey.azi),
    )
    .map_err(|e| located(e, survey, source))?
    .in_units(options.units);
    let mut t = Trajectory::compute(stations, &options.tie_in, options.method)
        .map_err(|e| located(e, survey, source))?;
    t.set_vs_azimuth(options.vs_azimuth);
    Ok(t)
}

/// A survey error with the line (CSV, LAS) or record of the station at fault.
fn located(e: SurveyError, survey: &SurveyColumns, source: &str) -> PipelineError {
    PipelineError::SurveyFile {
        source_name: source.to_string(),
        place: e.row().map(|r| survey.place_of_row(r)),
        source: e,
    }
}
