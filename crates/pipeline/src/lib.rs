//! The boresight pipeline as library calls, with typed options and results:
//!
//! ```text
//! log bytes --reader--> samples --stations--> raw stations --solver--> angles, QC
//!           --survey--> trajectory --uncertainty--> covariances
//! ```
//!
//! The run's set-up is resolved here once, for every front end: [`ReferenceField`] (given
//! values, or the World Magnetic Model at a [`Site`]) with its range checks, the QC limits,
//! the stand's field and the error model's field made from it ([`UncertaintySettings::new`]),
//! and the probe read from its calibration file ([`load_probe`]).
//!
//! [`process_log`] runs the whole of it on a probe log (the error model too, when the
//! settings name one), [`solve_readings`] solves station readings already averaged,
//! [`position_uncertainty`] evaluates an ISCWSA error model along a trajectory,
//! [`clearance`] compares a reference well with offset wells, [`scan`] with every well of a
//! field near it, [`scan_pairs`] every pair of a field's wells, [`calibrate_log`] fits a
//! sensor model to a stand run, and [`inspect_log`] says what a log holds. The
//! `boresight` binary is a thin wrapper of these, with `boresight-render` shaping the
//! results into tables; any program can call them the same way. Nothing here knows a
//! terminal, a command line or polars.
//!
//! ```
//! use boresight_pipeline::{FieldValues, Log, ReferenceField, Settings, load_probe, process_log};
//! use boresight_solver::{SolveModel, Solver};
//!
//! let log = Log::open("../../fixtures/logs/demo_ros2.mcap".as_ref())?;
//! let probe = load_probe("../../fixtures/solve/probe.toml".as_ref())?;
//! let field = ReferenceField::resolve(&FieldValues {
//!     declination_deg: Some(3.5),
//!     ..FieldValues::default()
//! })?;
//! let settings = Settings::new(Solver::new(probe, SolveModel::Exact, field.north())?);
//! let run = process_log(&log, &settings, &mut |_| {})?;
//! assert_eq!(run.stations.len(), 40);
//! let td = run.trajectory.last().ok_or("no stations")?;
//! assert!((td.md - 1200.0).abs() < 1e-9 && (td.tvd - 1023.34).abs() < 0.01);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod assumptions;
mod calibrate;
mod clearance;
mod clearance_between;
mod error;
mod field_index;
mod inspect;
mod kept_uncertainty;
mod own_uncertainty;
mod probe;
mod process;
mod run_median;
mod scan;
mod scan_pairs;
mod setup;
mod solve;
mod survey_file;
mod uncertainty;
mod well;
mod well_model;
mod well_overlap;
mod window;

pub use assumptions::{
    Assumption, field_assumption, gravity_scale, run_assumptions, station_assumptions,
};
pub use boresight_reader::{Log, ReadError, ReadOptions, ReadReport};
pub use boresight_stations::{NoiseFloor, RawStation, StationConfig};
pub use boresight_types::Share;
pub use boresight_types::{M_PER_IN, STANDARD_GRAVITY, Sample, StationReading, Units};
pub use boresight_uncertainty::clearance::{Approach, SeparationRule};
pub use boresight_uncertainty::{
    AssumedParameter, BundledModel, Covariance, ErrorModel, Field, HashCheck, LoadOptions,
    ModelError, RunVar, UncertaintyError, XCL_TORTUOSITY_DEG_PER_100FT, bundled_models,
    bundled_names,
};
pub use calibrate::{CalibrationRun, calibrate_log};
pub use clearance::{
    ClearanceRow, ClearanceSettings, OffsetClearance, OffsetWell, clearance, clearance_with,
    shared_path_md,
};
pub use error::PipelineError;
pub use field_index::FieldIndex;
pub use inspect::{Inspection, SampleSpan, inspect_log};
pub use own_uncertainty::{
    OwnModel, OwnTerms, OwnUncertainty, OwnUncertaintyError, is_sensor_term, own_model, probe_terms,
};
pub use probe::{load_calibration, load_probe};
pub use process::{
    Processed, ReadProgress, Settings, SolvedStation, StationMode, Surveyed, detect_stations,
    find_stations, process_log, solve_and_survey,
};
pub use run_median::RunMedian;
pub use scan::{
    AlarmRule, DEFAULT_RADIUS_M, FieldScan, Status, WellAlarm, alarms, scan, scan_with,
};
pub use scan_pairs::{FieldPairs, scan_pairs};
pub use setup::{FieldValue, FieldValues, ReferenceField, SetupError, Site, UncertaintyOptions};
pub use solve::{QcSummary, SolvedReading, solve_readings, summarize};
pub use survey_file::{SurveyOptions, slot_tie_in, survey_trajectory};
pub use uncertainty::{
    PositionUncertainty, SourceShare, Toolface, UncertaintySettings, position_uncertainty,
    position_uncertainty_at, uncertainty_at_points,
};
pub use well::{DEFAULT_OVERLAP_K, DefinitiveLeg, WellOptions, WellSurvey, well_survey};
pub use well_model::{ProgramLeg, WellModel};
pub use well_overlap::OverlapRow;
