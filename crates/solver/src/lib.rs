//! From probe readings to survey angles.
//!
//! The sensor model is the one of Milovzorov & Yasoveev (Avtometriya 2018): three
//! accelerometers and three fluxgates, the fluxgates possibly mounted at large angles to
//! the body axes so that a small-diameter probe can carry long cores. `docs/model.md`
//! restates it with the paper's misprints corrected; the sections cited in this crate
//! (`§2`, `§3`, ...) are that page's, in its order (frames, the orthogonal probe, tilted
//! fluxgates, the sensor model, north references, quality control).
//!
//! The pipeline inside the crate:
//! raw readings --[`TriadModel`] (bias, scale, axes S⁻¹)--> body vectors
//! --[`angles_from_body`] (§2)--> inclination, toolface, magnetic azimuth, dip
//! --[`NorthReference`] (§5)--> true or grid azimuth --[`QcLimits`] (§6)--> flags.
//!
//! Angles are radians everywhere in this crate; degrees live at the edges (files, CLI).
//! Finding stations in a log is `boresight-stations`' work, simulating one
//! `boresight-sim`'s: this crate is the sensor maths alone.
//!
//! ```
//! use boresight_solver::forward::{Attitude, EarthField, ideal_body_vectors};
//! use boresight_solver::{NorthReference, ProbeModel, SolveModel, Solver};
//!
//! // What an ideal probe reads at 30° inclination, azimuth 120°, toolface 45°, solved back.
//! let d = f64::to_radians;
//! let field = EarthField { gravity: 1.0, b_total: 50_000.0, dip: d(65.0) };
//! let attitude = Attitude { inclination: d(30.0), azimuth: d(120.0), toolface: d(45.0) };
//! let (g, m) = ideal_body_vectors(&attitude, &field);
//! let solver = Solver::new(ProbeModel::ideal(), SolveModel::Exact, NorthReference::new(d(3.5), 0.0))?;
//! let s = solver.solve(&g, &m);
//! assert!((s.angles.inclination - d(30.0)).abs() < 1e-12);
//! assert!((s.angles.azimuth_mag - d(120.0)).abs() < 1e-12);
//! assert!((s.azimuth - d(123.5)).abs() < 1e-12);
//! assert!((s.angles.dip - d(65.0)).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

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
pub mod sensitivity;
mod sensor;
mod solve;

pub use error::ModelError;
pub use forward::{Attitude, EarthField};
pub use nalgebra::{Matrix3, Vector3};
pub use north::{NorthReference, SiteField, WmmError, wmm_field};
pub use qc::{QcFlag, QcFlags, QcLimits};
pub use sensor::{MountingAngles, ProbeModel, TriadModel, mounting_axes, mounting_from_axes};
pub use solve::{BodyAngles, SolveModel, Solver, StationSolution, angles_from_body, paper_eq10};
