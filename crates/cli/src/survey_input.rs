//! A survey file to a trajectory, shared by the commands that read station lists
//! (`trajectory`, `clearance`): the file's declared length unit converted to the run's
//! (MDs and slot together), and errors naming the file's line.

use std::path::Path;

use anyhow::{Result, anyhow, bail};
use boresight_formats::{SurveyColumns, read_survey};
use boresight_pipeline::Units;
use boresight_survey::{Stations, SurveyError, TieIn, Trajectory};

use crate::args::SurveyArgs;

/// Reads a survey (with its slot, the first row's position, when it lists one); a file
/// that says its length unit (WITSML, LAS, a Parquet file of this tool) is converted to the
/// run's, with a note on stderr.
pub fn read(path: &Path, units: Units) -> Result<SurveyColumns> {
    let source = path.display().to_string();
    let mut survey = read_survey(path)?;
    if survey.md.is_empty() {
        bail!("{source}: no stations");
    }
    if let Some(declared) = survey.convert_to(units) {
        eprintln!(
            "{source}: depths in {}, converted to {} (--units)",
            declared.name(),
            units.name()
        );
    }
    Ok(survey)
}

/// The warning for a survey whose angles all fit radians (read as degrees), to be said
/// with its result: `None` for one that does not look so.
pub fn radians_warning(survey: &SurveyColumns, source: &str) -> Option<String> {
    survey.looks_like_radians().then(|| {
        format!(
            "boresight: warning: {source}: every inclination lies within 0..π and every \
             azimuth within 0..2π, and the header names no angle unit: read as degrees; if \
             the file is in radians, say so in its header (inc (rad), azi (rad))"
        )
    })
}

/// Computes the trajectory in `units`, naming the file's line when a station is at fault.
/// The survey's columns (degrees) are moved in, not copied or converted.
pub fn compute(
    survey: &mut SurveyColumns,
    source: &str,
    tie_in: &TieIn,
    args: &SurveyArgs,
) -> Result<Trajectory> {
    let take = std::mem::take;
    let stations = Stations::from_degrees(
        take(&mut survey.md),
        take(&mut survey.inc),
        take(&mut survey.azi),
    )?
    .in_units(args.units.into());
    let mut t = Trajectory::compute(stations, tie_in, args.method.into())
        .map_err(|e| survey_error(e, survey, source))?;
    t.set_vs_azimuth(args.vs_azimuth.map(f64::to_radians));
    Ok(t)
}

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

fn survey_error(e: SurveyError, survey: &SurveyColumns, source: &str) -> anyhow::Error {
    match e.row() {
        Some(r) => anyhow!("{source}: {}: {e}", survey.place_of_row(r)),
        None => anyhow!("{source}: {e}"),
    }
}
