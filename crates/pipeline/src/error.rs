use std::path::PathBuf;

use boresight_reader::ReadError;
use boresight_solver::calibrate::CalibrationError;
use boresight_solver::msa::MsaError;
use boresight_survey::SurveyError;

/// What stops a pipeline run, naming the log (and the station) at fault.
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    #[error(transparent)]
    Read(#[from] ReadError),
    #[error("{}: no stations found (no still of at least the --min-still duration)", path.display())]
    NoStations { path: PathBuf },
    #[error("{}: the log has no depth, so its stations have no MD (a stand run? see `boresight calibrate`)", path.display())]
    NoDepth { path: PathBuf },
    #[error("{}: two stations at MD {md:.3} (the second from t = {t_s:.3} s): survey each depth once", path.display())]
    DuplicateMd { path: PathBuf, md: f64, t_s: f64 },
    #[error("{}: {source}", path.display())]
    Survey { path: PathBuf, source: SurveyError },
    #[error("{}: --msa: {source}", path.display())]
    Msa { path: PathBuf, source: MsaError },
    #[error("--error-model: {0}")]
    Uncertainty(boresight_uncertainty::UncertaintyError),
    #[error("{}: {source}", path.display())]
    Calibration {
        path: PathBuf,
        source: CalibrationError,
    },
}
