//! The shapes of boresight's outputs, over the pipeline's results (as ripgrep's printer
//! shapes what its searcher found): each command's table with its columns in the order of
//! docs/reference/columns.md, the key-value metadata that goes with it, and the summaries and
//! reports a person reads. Degrees and DLS per course length appear here, at the edge. Pure:
//! no I/O; the files are the codecs' (`boresight-formats`).
//!
//! [`process_output`], [`trajectory_output`] and [`clearance_output`] give a command's
//! finished table, covariance columns and metadata included; the other functions are its
//! parts.
//!
//! ```
//! use boresight_render::trajectory_table;
//! use boresight_survey::{Method, Station, TieIn, Trajectory};
//! use boresight_types::Units;
//!
//! let stations = [
//!     Station { md: 0.0, inc: 0.0, azi: 0.0 },
//!     Station { md: 100.0, inc: 0.1, azi: 0.5 },
//! ];
//! let t = Trajectory::compute(&stations, &TieIn::default(), Method::MinimumCurvature)?;
//! let table = trajectory_table(&t.points(), Units::M);
//! let names: Vec<&str> = table.columns.iter().map(|(n, _)| n.as_str()).collect();
//! assert_eq!(names, ["md", "inc", "azi", "tvd", "north", "east", "dls", "vsec"]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod calibration;
mod clearance;
mod inspect;
mod metadata;
mod msa;
mod output;
mod process;
mod scan;
mod trajectory;
mod truth;
mod uncertainty;
mod well;

pub use calibration::{calibration_file, calibration_report};
pub use clearance::{
    ClearanceRun, clearance_metadata, clearance_output, clearance_summary, clearance_table,
};
pub use inspect::{inspect_json, inspect_text};
pub use metadata::{reference_metadata, solver_metadata};
pub use msa::{msa_metadata, msa_report};
pub use output::{RowUncertainty, Rows, process_output, solve_output, trajectory_output};
pub use process::{process_table, solve_table, stations_table};
pub use scan::{
    ScanRun, pairs_output, pairs_report, pairs_summary_table, scan_metadata, scan_output,
    scan_report, scan_summary_table,
};
pub use trajectory::{
    RowKinds, station_rows, trajectory_metadata, trajectory_summary, trajectory_table,
};
pub use truth::{plan_truth_table, stand_truth_table, survey_truth_table};
pub use uncertainty::{
    covariance_columns, ellipse_sigma_of, error_sources_table, uncertainty_columns,
    uncertainty_metadata,
};
pub use well::{overlap_summary, overlaps_table, well_output};
