//! The boresight pipeline as library calls, with typed options and results:
//!
//! ```text
//! log bytes --reader--> samples --stations--> raw stations --solver--> angles, QC
//!           --survey--> trajectory --uncertainty--> covariances
//! ```
//!
//! [`process_log`] runs the whole of it on a probe log, [`solve_readings`] solves station
//! readings already averaged, [`position_uncertainty`] evaluates an ISCWSA error model along
//! a trajectory, [`calibrate_log`] fits a sensor model to a stand run, and
//! [`inspect_log`] says what a log holds. The `boresight` binary is a thin wrapper of these;
//! any program can call them the same way. Nothing here knows a terminal, a command line
//! or an output format (those are the binary's and `boresight-formats`').
//!
//! ```
//! use boresight_pipeline::{Log, Settings, process_log};
//! use boresight_solver::{NorthReference, ProbeModel, SolveModel, Solver};
//!
//! let log = Log::open("../../fixtures/logs/demo_ros2.mcap".as_ref())?;
//! let probe = ProbeModel::load("../../fixtures/solve/probe.toml".as_ref())?;
//! let north = NorthReference::new(3.5_f64.to_radians(), 0.0);
//! let settings = Settings::new(Solver::new(probe, SolveModel::Exact, north)?);
//! let run = process_log(&log, &settings, &mut |_| {})?;
//! assert_eq!(run.stations.len(), 40);
//! let td = run.trajectory.last().ok_or("no stations")?;
//! assert!((td.md - 1200.0).abs() < 1e-9 && (td.tvd - 1023.34).abs() < 0.01);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod calibrate;
mod clearance;
mod error;
mod inspect;
mod process;
mod solve;
mod uncertainty;
mod window;

pub use boresight_reader::{Log, ReadError, ReadOptions, ReadReport};
pub use boresight_stations::{NoiseFloor, RawStation, StationConfig};
pub use boresight_types::{M_PER_IN, STANDARD_GRAVITY, Sample, Units};
pub use boresight_uncertainty::clearance::{Approach, SeparationRule};
pub use boresight_uncertainty::{
    Covariance, ErrorModel, Field, ModelError, RunVar, UncertaintyError, bundled_names,
};
pub use calibrate::{CalibrationRun, calibrate_log};
pub use clearance::{ClearanceRow, OffsetClearance, OffsetWell, clearance};
pub use error::PipelineError;
pub use inspect::{Inspection, SampleSpan, inspect_log};
pub use process::{
    Processed, Settings, SolvedStation, StationMode, Surveyed, detect_stations, find_stations,
    process_log, solve_and_survey,
};
pub use solve::{QcSummary, SolvedReading, StationReading, solve_readings, summarize};
pub use uncertainty::{
    PositionUncertainty, SourceShare, UncertaintySettings, position_uncertainty,
    position_uncertainty_at, uncertainty_at_points,
};
