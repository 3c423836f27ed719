//! Position increments of one interval by each method (domain.md §8).

use std::f64::consts::PI;

/// How the path between two stations is modelled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// A circular arc tangent to both station directions (the industry standard).
    #[default]
    MinimumCurvature,
    /// A straight line along the lower station's direction.
    Tangential,
    /// Half the interval along each station's direction (minimum curvature without the
    /// ratio factor).
    BalancedTangential,
    /// A straight line along the mean inclination and the mean azimuth (taken the short
    /// way round, so 350° and 10° average to 0°, not 180°).
    AverageAngle,
    /// A curve whose inclination and azimuth change linearly with MD.
    RadiusOfCurvature,
}

impl Method {
    pub const ALL: [Method; 5] = [
        Method::MinimumCurvature,
        Method::Tangential,
        Method::BalancedTangential,
        Method::AverageAngle,
        Method::RadiusOfCurvature,
    ];

    /// The name on the command line and in metadata.
    pub fn name(self) -> &'static str {
        match self {
            Method::MinimumCurvature => "minimum-curvature",
            Method::Tangential => "tangential",
            Method::BalancedTangential => "balanced-tangential",
            Method::AverageAngle => "average-angle",
            Method::RadiusOfCurvature => "radius-of-curvature",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// A station's direction with its sines and cosines, computed once per station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Direction {
    pub inc: f64,
    pub azi: f64,
    pub sin_inc: f64,
    pub cos_inc: f64,
    pub sin_azi: f64,
    pub cos_azi: f64,
}

impl Direction {
    #[inline(always)]
    pub fn new(inc: f64, azi: f64) -> Self {
        let (sin_inc, cos_inc) = inc.sin_cos();
        let (sin_azi, cos_azi) = azi.sin_cos();
        Self {
            inc,
            azi,
            sin_inc,
            cos_inc,
            sin_azi,
            cos_azi,
        }
    }

    /// Unit tangent (north, east, down).
    #[inline]
    pub fn tangent(&self) -> [f64; 3] {
        [
            self.sin_inc * self.cos_azi,
            self.sin_inc * self.sin_azi,
            self.cos_inc,
        ]
    }
}

/// The dogleg β between two directions, from the half-angle form of domain.md §8:
/// `sin(β/2) = sqrt(sin²(ΔI/2) + sin I1 sin I2 sin²(ΔA/2))`, which keeps every digit of a
/// small dogleg where the acos form loses half of them. Returns sin(β/2) and β.
#[inline(always)]
pub(crate) fn dogleg(d1: &Direction, d2: &Direction) -> (f64, f64) {
    let s_di = (0.5 * (d2.inc - d1.inc)).sin();
    let s_da = (0.5 * (d2.azi - d1.azi)).sin();
    let h = s_di * s_di + d1.sin_inc * d2.sin_inc * s_da * s_da;
    let s = h.sqrt().min(1.0);
    (s, 2.0 * s.asin())
}

/// The ratio factor `RF = (2/β) tan(β/2)`, written with s = sin(β/2) as
/// `s / (cos(β/2) · β/2)`, and its series `1 + β²/12 + β⁴/120` for small β.
#[inline(always)]
pub(crate) fn ratio_factor(s: f64, beta: f64) -> f64 {
    if beta < 1e-4 {
        let b2 = beta * beta;
        1.0 + b2 / 12.0 + b2 * b2 / 120.0
    } else {
        s / ((1.0 - s * s).sqrt() * 0.5 * beta)
    }
}

/// A reversal (β = π) has no arc: the tangents are opposite.
pub(crate) fn is_reversal(beta: f64) -> bool {
    PI - beta < 1e-9
}

/// sin(x)/x, with its series near zero.
#[inline]
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// The short way from a to b, in [-π, π).
#[inline]
pub(crate) fn angle_step(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(2.0 * PI);
    if d >= PI { d - 2.0 * PI } else { d }
}

/// (ΔN, ΔE, ΔTVD) over a course length `dmd` from d1 to d2, and the dogleg β.
#[inline(always)]
pub(crate) fn increment(
    method: Method,
    dmd: f64,
    d1: &Direction,
    d2: &Direction,
) -> ([f64; 3], f64) {
    let (s, beta) = dogleg(d1, d2);
    let delta = match method {
        Method::MinimumCurvature | Method::BalancedTangential => {
            let rf = if method == Method::MinimumCurvature {
                ratio_factor(s, beta)
            } else {
                1.0
            };
            let k = 0.5 * dmd * rf;
            [
                k * (d1.sin_inc * d1.cos_azi + d2.sin_inc * d2.cos_azi),
                k * (d1.sin_inc * d1.sin_azi + d2.sin_inc * d2.sin_azi),
                k * (d1.cos_inc + d2.cos_inc),
            ]
        }
        Method::Tangential => {
            let t = d2.tangent();
            [dmd * t[0], dmd * t[1], dmd * t[2]]
        }
        Method::AverageAngle => {
            let inc = 0.5 * (d1.inc + d2.inc);
            let azi = d1.azi + 0.5 * angle_step(d1.azi, d2.azi);
            let (si, ci) = inc.sin_cos();
            let (sa, ca) = azi.sin_cos();
            [dmd * si * ca, dmd * si * sa, dmd * ci]
        }
        Method::RadiusOfCurvature => {
            // Inclination and azimuth linear in MD. With h = half the change and m the
            // mean: (cos I1 − cos I2)/ΔI = sin(mI)·sinc(hI), (sin A2 − sin A1)/ΔA =
            // cos(mA)·sinc(hA), (cos A1 − cos A2)/ΔA = sin(mA)·sinc(hA),
            // (sin I2 − sin I1)/ΔI = cos(mI)·sinc(hI): no division by a zero change.
            let di = d2.inc - d1.inc;
            let da = angle_step(d1.azi, d2.azi);
            let (mi, hi) = (d1.inc + 0.5 * di, 0.5 * di);
            let (ma, ha) = (d1.azi + 0.5 * da, 0.5 * da);
            let (smi, cmi) = mi.sin_cos();
            let (sma, cma) = ma.sin_cos();
            let horizontal = dmd * smi * sinc(hi);
            [
                horizontal * cma * sinc(ha),
                horizontal * sma * sinc(ha),
                dmd * cmi * sinc(hi),
            ]
        }
    };
    (delta, beta)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(inc_deg: f64, azi_deg: f64) -> Direction {
        Direction::new(inc_deg.to_radians(), azi_deg.to_radians())
    }

    #[test]
    fn dogleg_matches_the_acos_form_where_that_is_accurate() {
        let (a, b) = (dir(30.0, 40.0), dir(47.0, 12.0));
        let cos_beta =
            (b.inc - a.inc).cos() - a.inc.sin() * b.inc.sin() * (1.0 - (b.azi - a.azi).cos());
        let (_, beta) = dogleg(&a, &b);
        assert!((beta - cos_beta.acos()).abs() < 1e-14);
    }

    #[test]
    fn tiny_doglegs_keep_their_digits() {
        let a = dir(30.0, 40.0);
        let b = Direction::new(a.inc + 1e-9, a.azi);
        let (_, beta) = dogleg(&a, &b);
        let exact = (a.inc + 1e-9) - a.inc; // the representable step
        assert!((beta / exact - 1.0).abs() < 1e-15, "{beta:e} {exact:e}");
    }

    #[test]
    fn ratio_factor_is_continuous_at_the_series_switch() {
        let f = |beta: f64| ratio_factor((0.5 * beta).sin(), beta);
        for b in [1e-4 * (1.0 - 1e-12), 1e-4, 1e-4 * (1.0 + 1e-12)] {
            assert!((f(b) - (2.0 / b) * (b / 2.0).tan()).abs() < 1e-15);
        }
        assert_eq!(f(0.0), 1.0);
    }

    #[test]
    fn average_angle_wraps_through_north() {
        let (d, _) = increment(
            Method::AverageAngle,
            100.0,
            &dir(90.0, 350.0),
            &dir(90.0, 10.0),
        );
        assert!((d[0] - 100.0).abs() < 1e-12 && d[1].abs() < 1e-12, "{d:?}");
    }

    #[test]
    fn straight_legs_agree_across_methods() {
        let a = dir(33.0, 123.0);
        let expected = a.tangent().map(|t| 50.0 * t);
        for m in Method::ALL {
            let (d, beta) = increment(m, 50.0, &a, &a);
            assert_eq!(beta, 0.0);
            for k in 0..3 {
                assert!((d[k] - expected[k]).abs() < 1e-12, "{m:?} {d:?}");
            }
        }
    }
}
