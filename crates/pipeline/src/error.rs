use boresight_types::Shortest;
use std::path::PathBuf;

use boresight_formats::FormatError;
use boresight_reader::ReadError;
use boresight_solver::ModelError;
use boresight_solver::calibrate::CalibrationError;
use boresight_solver::msa::MsaError;
use boresight_survey::SurveyError;

use crate::setup::SetupError;

/// What stops a pipeline run, naming the log (and the station) at fault. The messages
/// name what is wrong, never a front end's option: the binary adds those hints.
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    /// The log could not be read.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// A file the run needs (a calibration, a survey) could not be read.
    #[error(transparent)]
    Format(#[from] FormatError),
    /// The run's set-up is incomplete or out of range.
    #[error(transparent)]
    Setup(#[from] SetupError),
    /// The calibration file describes no usable probe.
    #[error("{}: {source}", path.display())]
    Probe {
        /// The calibration file.
        path: PathBuf,
        /// What is wrong with its values.
        source: ModelError,
    },
    /// No still lasted the shortest duration a station needs.
    #[error("{}: no stations found (no still of at least the minimum still duration)", path.display())]
    NoStations {
        /// The log.
        path: PathBuf,
    },
    /// The log has no depth channel.
    #[error("{}: the log has no depth, so its stations have no MD ({})", path.display(), no_depth_hint(columns))]
    NoDepth {
        /// The log.
        path: PathBuf,
        /// A CSV log's header (empty for MCAP): where the depth column was looked for.
        columns: Vec<String>,
    },
    /// Two stations at one MD.
    #[error("{}: two stations at MD {:.3} (the second from t = {:.3} s): survey each depth once", path.display(), Shortest(*md), Shortest(*t_s))]
    DuplicateMd {
        /// The log.
        path: PathBuf,
        /// The MD, in the run's unit.
        md: f64,
        /// Where the second station starts on the log's clock, s.
        t_s: f64,
    },
    /// The trajectory could not be computed.
    #[error("{}: {source}", path.display())]
    Survey {
        /// The log or survey.
        path: PathBuf,
        /// The station at fault.
        source: SurveyError,
    },
    /// A survey file's stations could not make a trajectory.
    #[error("{source_name}: {}{source}", place.as_ref().map_or(String::new(), |p| format!("{p}: ")))]
    SurveyFile {
        /// The file.
        source_name: String,
        /// The line or record of the station at fault, when one is.
        place: Option<String>,
        /// What is wrong with it.
        source: SurveyError,
    },
    /// The multi-station analysis could not determine its terms.
    #[error("{}: multi-station analysis: {source}", path.display())]
    Msa {
        /// The log.
        path: PathBuf,
        /// Why.
        source: MsaError,
    },
    /// The error model could not be evaluated on the survey.
    #[error("error model: {0}")]
    Uncertainty(boresight_uncertainty::UncertaintyError),
    /// The probe's own uncertainty could not be set up or built.
    #[error("error model: {0}")]
    OwnUncertainty(#[from] crate::own_uncertainty::OwnUncertaintyError),
    /// The error model could not be evaluated on a log's stations.
    #[error("{}: error model: {source}", path.display())]
    LogUncertainty {
        /// The log.
        path: PathBuf,
        /// Why.
        source: Box<boresight_uncertainty::UncertaintyError>,
    },
    /// The stand run could not be fitted.
    #[error("{}: {source}", path.display())]
    Calibration {
        /// The stand run's log.
        path: PathBuf,
        /// Why.
        source: CalibrationError,
    },
    /// A well file's program that cannot be composed: legs that do not follow each other
    /// down the well, a parent that is the well itself or a cycle of parents, a kick-off
    /// off the parent.
    #[error("{}: {}{message}", file.display(), leg.map_or(String::new(), |(n, line)| format!("leg {n} (line {line}): ")))]
    Well {
        /// The well file.
        file: PathBuf,
        /// The leg at fault and the line of its `[[leg]]`, if one is.
        leg: Option<(usize, usize)>,
        /// What is wrong.
        message: String,
    },
    /// A leg of a well file whose stations or tool could not be had.
    #[error("{}: leg {leg} (line {line}): {source}", file.display())]
    WellLeg {
        /// The well file.
        file: PathBuf,
        /// The leg, 1-based.
        leg: usize,
        /// The line of its `[[leg]]`.
        line: usize,
        /// Why.
        source: Box<PipelineError>,
    },
    /// An error-model file or name that cannot be read.
    #[error(transparent)]
    ErrorModel(#[from] boresight_uncertainty::ModelError),
    /// Wells of a clearance run in different length units.
    #[error("{name}: its lengths are in {found}, the reference's in {expected}")]
    MixedUnits {
        /// The well.
        name: String,
        /// The reference's unit.
        expected: &'static str,
        /// The well's unit.
        found: &'static str,
    },
}

/// Where a log's depth is looked for, for [`PipelineError::NoDepth`].
fn no_depth_hint(columns: &[String]) -> String {
    if columns.is_empty() {
        "looked for a depth topic, /depth (std_msgs/msg/Float64) or /probe/depth; a stand run \
         calibrates a probe, it does not survey a well"
            .into()
    } else {
        format!(
            "looked for the column md_m, in metres; the header has: {}",
            columns.join(", ")
        )
    }
}
