//! Stations (MD, inclination, azimuth) to a well trajectory
//! (docs/model.md#minimum-curvature).
//!
//! Minimum curvature by default, with the stable half-angle form of the dogleg and a
//! series for the ratio factor, so that a straight leg never divides by zero; the older
//! methods for comparison with old reports; positions anywhere on the arc; vertical
//! section and closure.
//!
//! Angles are radians; lengths are in the stations' own unit ([`Stations::in_units`]),
//! which the trajectory carries on: the crate never converts. DLS is kept as radians per
//! unit length, scaled at the edges.
//!
//! ```
//! use boresight_survey::{Method, Station, Stations, TieIn, Trajectory};
//! use boresight_types::Units;
//!
//! // A build from vertical to 30° over 300 ft, on azimuth 45°.
//! let d = f64::to_radians;
//! let stations = Stations::from(vec![
//!     Station { md: 0.0, inc: 0.0, azi: d(45.0) },
//!     Station { md: 300.0, inc: d(30.0), azi: d(45.0) },
//! ])
//! .in_units(Units::Ft);
//! let t = Trajectory::compute(stations, &TieIn::default(), Method::MinimumCurvature)?;
//! let td = t.last().ok_or("no points")?;
//! // A circular arc of 300 ft turning 30°: TVD = R sin 30°, R = 300 / (π/6).
//! let radius = 300.0 / d(30.0);
//! assert!((td.tvd - radius * 0.5).abs() < 1e-9);
//! assert_eq!(t.units(), Units::Ft);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod error;
mod interpolate;
mod kernel;
mod method;
mod stations;
mod trajectory;
mod validate;

pub use error::SurveyError;
pub use method::Method;
pub use stations::{AngleUnit, Station, Stations, TieIn};
pub use trajectory::{Closure, Columns, Point, Trajectory};
