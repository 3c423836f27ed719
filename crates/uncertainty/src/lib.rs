//! Position uncertainty by the ISCWSA error models (docs/model.md#position-uncertainty).
//!
//! The models are the industry's own JSON exchange files (iscwsa/error-models): a library
//! of terms with their weighting functions as formula strings, and models (the OWSG tool
//! codes) that pick terms and give their magnitudes. [`ErrorModel`] reads and checks one,
//! refusing by name anything it cannot evaluate; [`propagate`] evaluates it along a survey
//! (and [`propagate_with`] at points between stations too). [`clearance`] finds the closest
//! approach of an offset well and the separation factor (docs/model.md#clearance).
//! No I/O beyond reading a model file, no terminal, no table library.
//!
//! ```
//! use boresight_uncertainty::{ErrorModel, Field, Survey, propagate};
//!
//! // MWD+SRGM along a well vertical to 500 m, then at 30° due east to 1000 m.
//! let model = ErrorModel::find("MWD+SRGM")?;
//! let d = f64::to_radians;
//! let field = Field { declination: d(-4.0), ..Field::new(9.80665, 50_000.0, d(72.0)) };
//! let md = [0.0, 500.0, 501.0, 1000.0];
//! let inc = [0.0, 0.0, d(30.0), d(30.0)];
//! let azi = [0.0, 0.0, d(90.0), d(90.0)];
//! let tvd = [0.0, 500.0, 500.87, 932.0];
//! let survey = Survey { md: &md, inc: &inc, azi: &azi, tvd: &tvd, toolface: None };
//! let covariances = propagate(&model, &field, &survey, None)?;
//! let [nn, ee, vv, ..] = covariances[3].nev_terms();
//! // Errors grow down the well, and none is negative.
//! assert!(nn > 0.0 && ee > 0.0 && vv > 0.0);
//! assert!(covariances[3].nev_terms()[1] > covariances[1].nev_terms()[1]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod angles;
mod bundled_files;
mod canonical;
pub mod clearance;
mod covariance;
mod error;
pub mod expr;
mod field;
pub mod files;
mod gyro;
mod gyro_weights;
mod legs;
mod model;
mod propagate;
mod survey;
mod toolface;
mod weights;

pub use angles::{AngleErrors, angle_errors, angle_errors_at};
pub use covariance::{Covariance, SixTerms};
pub use error::{ModelError, UncertaintyError};
pub use field::{DepthAt, Field, TieOn};
pub use gyro::{GyroAxes, GyroMode, GyroModes, GyroRange, GyroRole};
pub use legs::{Leg, LegTerm, Share, leg_terms, propagate_legs, restarts};
pub use model::{
    AssumedParameter, BundledModel, ErrorModel, HashCheck, LoadOptions, Propagation, RunVar,
    StationVar, Term, Var, Weights, XCL_TORTUOSITY_DEG_PER_100FT, bundled_models, bundled_names,
};
pub use propagate::{
    KEEP_LIMIT, Kept, PerSource, propagate, propagate_biased, propagate_kept, propagate_with,
};
pub use survey::{Survey, Virtual};
pub use toolface::borehole_toolface;
