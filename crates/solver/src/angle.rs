//! Angle helpers: the crate works in radians and normalises azimuths to [0, 2π). The
//! wrapping itself lives in `boresight_types::angle`, the project's one home for it.

pub use boresight_trig::atan2;
pub use boresight_types::angle::{wrap_pi, wrap_tau};

/// Degrees to radians (at the edges of the crate).
pub fn to_radians(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees (at the edges of the crate).
pub fn to_degrees(rad: f64) -> f64 {
    rad.to_degrees()
}
