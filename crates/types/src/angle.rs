//! The one home of angle wrapping. Every crate works in radians and normalises azimuths
//! to [0, 2π); differences of two azimuths are taken the short way round.

use std::f64::consts::{PI, TAU};

/// Wraps an angle to [0, 2π). A value a hair below zero comes back as 0, not as 2π.
#[inline]
pub fn wrap_tau(a: f64) -> f64 {
    // The usual inputs (atan2 results, sums of two angles) need one addition at most;
    // `rem_euclid` is an fmod call, costlier than the whole solve around it. Each branch
    // gives the same bits as `rem_euclid` (the subtraction is exact by Sterbenz's lemma).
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

/// Wraps an angle (usually a difference of two azimuths) to [−π, π).
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    wrap_tau(a + PI) - PI
}

/// Wraps an angle to (−π, π]: a half turn either way counts as +π. The error models' turn
/// between stations uses this convention (an azimuth change of exactly 180° is a turn of
/// +180°, as the ISCWSA workbooks take it).
#[inline]
pub fn wrap_pi_upper(a: f64) -> f64 {
    let r = wrap_pi(a);
    if r <= -PI { r + TAU } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_tau_stays_in_range_and_matches_rem_euclid() {
        assert_eq!(wrap_tau(-1e-300), 0.0);
        assert_eq!(wrap_tau(TAU), 0.0);
        assert!((wrap_tau(-PI / 2.0) - 1.5 * PI).abs() < 1e-15);
        assert!((wrap_tau(5.0 * TAU + 1.0) - 1.0).abs() < 1e-12);
        for k in -4000..4000 {
            let a = k as f64 * 0.00731;
            let r = a.rem_euclid(TAU);
            let expected = if r >= TAU { 0.0 } else { r };
            assert_eq!(wrap_tau(a).to_bits(), expected.to_bits(), "{a}");
        }
    }

    #[test]
    fn wrap_pi_takes_the_short_way() {
        let d = wrap_pi(359f64.to_radians() - 1f64.to_radians());
        assert!((d.to_degrees() + 2.0).abs() < 1e-12);
        let d = wrap_pi(1f64.to_radians() - 359f64.to_radians());
        assert!((d.to_degrees() - 2.0).abs() < 1e-12);
        assert_eq!(wrap_pi(PI), -PI);
        assert_eq!(wrap_pi_upper(PI), PI);
        assert_eq!(wrap_pi_upper(-PI), PI);
        assert_eq!(wrap_pi_upper(0.5), wrap_pi(0.5));
    }
}
