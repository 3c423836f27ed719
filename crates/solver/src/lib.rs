//! From probe readings to survey angles.
//!
//! The sensor model is the one of Milovzorov & Yasoveev (Avtometriya 2018): three
//! accelerometers and three fluxgates, the fluxgates possibly mounted at large angles to
//! the body axes so that a small-diameter probe can carry long cores. `domain.md` restates
//! it with the paper's misprints corrected; the section numbers cited in this crate
//! (`§2`, `§3`, ...) are that page's.
//!
//! The pipeline inside the crate:
//! raw readings --[`TriadModel`] (bias, scale, axes S⁻¹)--> body vectors
//! --[`angles_from_body`] (§2)--> inclination, toolface, magnetic azimuth, dip
//! --[`NorthReference`] (§5)--> true or grid azimuth --[`QcLimits`] (§6)--> flags.
//!
//! Angles are radians everywhere in this crate; degrees live at the edges (files, CLI).
//! Finding stations in a log is `boresight-stations`' work, simulating one
//! `boresight-sim`'s: this crate is the sensor maths alone.

#![warn(missing_docs)]

pub mod angle;
pub mod calibrate;
mod calibration_spec;
mod error;
pub mod forward;
pub mod msa;
mod north;
mod qc;
pub mod rotation;
mod sensor;
mod solve;

pub use error::ModelError;
pub use forward::{Attitude, EarthField};
pub use nalgebra::{Matrix3, Vector3};
pub use north::{NorthReference, SiteField, WmmError, wmm_field};
pub use qc::{QcFlag, QcFlags, QcLimits};
pub use sensor::{MountingAngles, ProbeModel, TriadModel, mounting_axes, mounting_from_axes};
pub use solve::{BodyAngles, SolveModel, Solver, StationSolution, angles_from_body, paper_eq10};
