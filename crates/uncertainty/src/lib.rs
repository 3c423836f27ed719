//! Position uncertainty by the ISCWSA error models (domain.md §10).
//!
//! The models are the industry's own JSON exchange files (iscwsa/error-models): a library
//! of terms with their weighting functions as formula strings, and models (the OWSG tool
//! codes) that pick terms and give their magnitudes. [`ErrorModel`] reads and checks one,
//! refusing by name anything it cannot evaluate; [`propagate`] evaluates it along a survey
//! (and [`propagate_with`] at points between stations too). [`clearance`] finds the closest
//! approach of an offset well and the separation factor (domain.md §11).
//! No I/O beyond reading a model file, no terminal, no table library.

mod bundled_files;
pub mod clearance;
mod engine;
mod error;
pub mod expr;
pub mod files;
mod model;

pub use engine::{
    Covariance, Field, PerSource, SixTerms, Survey, TieOn, Virtual, propagate, propagate_with,
};
pub use error::{ModelError, UncertaintyError};
pub use model::{ErrorModel, Propagation, RunVar, StationVar, Term, Var, Weights, bundled_names};
