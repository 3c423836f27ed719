//! A survey file to a trajectory, shared by the commands that read station lists
//! (`trajectory`, `clearance`): the file's declared length unit converted to the run's
//! (MDs and slot together), and errors naming the file's line.

use std::path::Path;

use anyhow::{Result, bail};
use boresight_formats::{SurveyColumns, read_survey};
use boresight_pipeline::{SurveyOptions, Units, survey_trajectory};
use boresight_survey::{TieIn, Trajectory};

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
    let options = SurveyOptions {
        tie_in: *tie_in,
        units: args.units.into(),
        method: args.method.into(),
        vs_azimuth: args.vs_azimuth.map(f64::to_radians),
    };
    Ok(survey_trajectory(survey, source, &options)?)
}
