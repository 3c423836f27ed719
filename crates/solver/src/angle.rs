//! Angle helpers: the crate works in radians and normalises azimuths to [0, 2π).

use std::f64::consts::{PI, TAU};

/// Wraps an angle to [0, 2π). A value a hair below zero comes back as 0, not as 2π.
#[inline]
pub fn wrap_tau(a: f64) -> f64 {
    // The usual inputs (atan2 results, sums of two angles) need one addition at most;
    // `rem_euclid` is an fmod call, costlier than the whole solve around it.
    let r = if (0.0..TAU).contains(&a) {
        a
    } else if (-TAU..0.0).contains(&a) {
        a + TAU
    } else if (TAU..2.0 * TAU).contains(&a) {
        a - TAU
    } else {
        a.rem_euclid(TAU)
    };
    if r >= TAU { 0.0 } else { r }
}

/// Wraps an angle (usually a difference of two azimuths) to [-π, π).
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    wrap_tau(a + PI) - PI
}

pub use boresight_trig::atan2;

/// Degrees to radians (at the edges of the crate).
pub fn to_radians(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees (at the edges of the crate).
pub fn to_degrees(rad: f64) -> f64 {
    rad.to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_tau_stays_in_range() {
        assert_eq!(wrap_tau(-1e-300), 0.0);
        assert_eq!(wrap_tau(TAU), 0.0);
        assert!((wrap_tau(-PI / 2.0) - 1.5 * PI).abs() < 1e-15);
        assert!((wrap_tau(5.0 * TAU + 1.0) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn wrap_pi_takes_the_short_way() {
        let d = wrap_pi(to_radians(359.0) - to_radians(1.0));
        assert!((to_degrees(d) + 2.0).abs() < 1e-12);
        let d = wrap_pi(to_radians(1.0) - to_radians(359.0));
        assert!((to_degrees(d) - 2.0).abs() < 1e-12);
    }
}
