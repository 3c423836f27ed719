//! Position uncertainty by the ISCWSA error models (docs/model.md#position-uncertainty).
//!
//! The models are the industry's own JSON exchange files (iscwsa/error-models): a library
//! of terms with their weighting functions as formula strings, and models (the OWSG tool
//! codes) that pick terms and give their magnitudes. [`ErrorModel`] reads and checks one,
//! refusing by name anything it cannot evaluate; [`propagate`] evaluates it along a survey
//! (and [`propagate_with`] at points between stations too). [`clearance`] finds the closest
//! approach of an offset well and the separation factor (docs/model.md#clearance).
//! No I/O beyond reading a model file, no terminal, no table library.

#![warn(missing_docs)]

mod bundled_files;
pub mod clearance;
mod covariance;
mod error;
pub mod expr;
mod field;
pub mod files;
mod model;
mod propagate;
mod weights;

pub use covariance::{Covariance, SixTerms};
pub use error::{ModelError, UncertaintyError};
pub use field::{Field, TieOn};
pub use model::{ErrorModel, Propagation, RunVar, StationVar, Term, Var, Weights, bundled_names};
pub use propagate::{PerSource, Survey, Virtual, propagate, propagate_with};
