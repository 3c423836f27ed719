//! Stations (MD, inclination, azimuth) to a well trajectory (domain.md §8).
//!
//! Minimum curvature by default, with the stable half-angle form of the dogleg and a
//! series for the ratio factor, so that a straight leg never divides by zero; the older
//! methods for comparison with old reports; positions anywhere on the arc; vertical
//! section and closure.
//!
//! Angles are radians; lengths are in whatever unit the stations are (m or ft): the crate
//! never converts. DLS is kept as radians per unit length, scaled at the edges.

mod error;
mod interpolate;
mod method;
mod trajectory;

pub use error::SurveyError;
pub use method::Method;
pub use trajectory::{AngleUnit, Closure, Columns, Point, Station, Stations, TieIn, Trajectory};
