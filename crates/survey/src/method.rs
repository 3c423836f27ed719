//! Position increments of one interval by each method (docs/model.md#minimum-curvature).

use std::f64::consts::PI;

use boresight_trig::{atan_first_quadrant, atan_short, is_atan_short, kernel_sin, sin_cos};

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
    /// Every method, minimum curvature first.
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

    /// The method of a name as [`Method::name`] writes it.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// A station's direction with its sines and cosines, computed once per station.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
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
        let (sin_inc, cos_inc) = sin_cos(inc);
        let (sin_azi, cos_azi) = sin_cos(azi);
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

/// The dogleg β between two directions, with sin(β/2) and cos(β/2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dogleg {
    pub sin_half: f64,
    pub cos_half: f64,
    pub beta: f64,
}

/// The half-angle form of docs/model.md#minimum-curvature:
/// `sin²(β/2) = sin²(ΔI/2) + sin I1 sin I2 sin²(ΔA/2)`, which keeps every digit of a
/// small dogleg where the acos form loses half of them, and its complement written as a
/// sum of two squares, `cos²(β/2) = cos²(ΔI/2) cos²(ΔA/2) + cos²(ΣI/2) sin²(ΔA/2)` with
/// `cos²(ΣI/2) = cos²(ΔI/2) − sin I1 sin I2`, which keeps the digits of a large one
/// (`1 − sin²` would lose them near a reversal); β/2 is the atan of the two.
#[inline(always)]
pub(crate) fn dogleg(d1: &Direction, d2: &Direction) -> Dogleg {
    let (sin_half, cos_half) = if is_small_turn(d1, d2) {
        half_sines_small(d1, d2)
    } else {
        half_sines_any(d1, d2)
    };
    Dogleg {
        sin_half,
        cos_half,
        beta: 2.0 * half_atan(sin_half, cos_half),
    }
}

/// β/2 from its sine and cosine: the short series for a dogleg under 3.6°.
#[inline(always)]
pub(crate) fn half_atan(sin_half: f64, cos_half: f64) -> f64 {
    if is_atan_short(sin_half, cos_half) {
        atan_short(sin_half, cos_half)
    } else {
        atan_first_quadrant(sin_half, cos_half)
    }
}

/// Both half-differences within π/4 (an interval that turns less than 90° in inclination
/// and in azimuth: nearly every one): the sine kernel needs no reduction there, and
/// `cos² = 1 − sin²` loses nothing because sin² ≤ 1/2.
#[inline(always)]
pub(crate) fn is_small_turn(d1: &Direction, d2: &Direction) -> bool {
    use std::f64::consts::FRAC_PI_4;
    ((0.5 * (d2.inc - d1.inc)).abs() <= FRAC_PI_4) & ((0.5 * (d2.azi - d1.azi)).abs() <= FRAC_PI_4)
}

/// sin(β/2), cos(β/2) for a small turn: two sine kernels instead of two reduced sines and
/// cosines.
#[inline(always)]
pub(crate) fn half_sines_small(d1: &Direction, d2: &Direction) -> (f64, f64) {
    let s_di = kernel_sin(0.5 * (d2.inc - d1.inc));
    let s_da = kernel_sin(0.5 * (d2.azi - d1.azi));
    let (u, v) = (s_di * s_di, s_da * s_da);
    half_sines(d1, d2, u, 1.0 - u, v, 1.0 - v)
}

/// sin(β/2), cos(β/2) for any turn.
#[inline(always)]
pub(crate) fn half_sines_any(d1: &Direction, d2: &Direction) -> (f64, f64) {
    let (s_di, c_di) = sin_cos(0.5 * (d2.inc - d1.inc));
    let (s_da, c_da) = sin_cos(0.5 * (d2.azi - d1.azi));
    half_sines(d1, d2, s_di * s_di, c_di * c_di, s_da * s_da, c_da * c_da)
}

/// sin(β/2) and cos(β/2) from sin² and cos² of ΔI/2 and of ΔA/2.
#[inline(always)]
fn half_sines(
    d1: &Direction,
    d2: &Direction,
    sdi2: f64,
    cdi2: f64,
    sda2: f64,
    cda2: f64,
) -> (f64, f64) {
    let sines = d1.sin_inc * d2.sin_inc;
    let sin_half = (sdi2 + sines * sda2).sqrt();
    let cos_sum2 = (cdi2 - sines).max(0.0);
    (sin_half, (cdi2 * cda2 + cos_sum2 * sda2).sqrt())
}

/// The ratio factor `RF = (2/β) tan(β/2) = sin(β/2) / (cos(β/2) · β/2)`, and its series
/// `1 + β²/12 + β⁴/120` for small β (never 0/0 on a straight leg).
#[inline(always)]
pub(crate) fn ratio_factor(d: &Dogleg) -> f64 {
    let b2 = d.beta * d.beta;
    let series = 1.0 + b2 / 12.0 + b2 * b2 / 120.0;
    let exact = d.sin_half / (d.cos_half * 0.5 * d.beta);
    if d.beta < 1e-4 { series } else { exact }
}

/// A reversal (β = π) has no arc: the tangents are opposite.
#[inline(always)]
pub(crate) fn is_reversal(beta: f64) -> bool {
    PI - beta < 1e-9
}

/// sin(x)/x, with its series near zero.
#[inline]
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        sin_cos(x).0 / x
    }
}

/// The short way from a to b, in [-π, π).
#[inline]
pub(crate) fn angle_step(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(2.0 * PI);
    if d >= PI { d - 2.0 * PI } else { d }
}

/// `ΔMD/2 · RF · (t1 + t2)`: the minimum-curvature (or, with RF = 1, the balanced
/// tangential) step of docs/model.md#minimum-curvature.
#[inline(always)]
pub(crate) fn arc_step(dmd: f64, rf: f64, d1: &Direction, d2: &Direction) -> [f64; 3] {
    let k = 0.5 * dmd * rf;
    [
        k * (d1.sin_inc * d1.cos_azi + d2.sin_inc * d2.cos_azi),
        k * (d1.sin_inc * d1.sin_azi + d2.sin_inc * d2.sin_azi),
        k * (d1.cos_inc + d2.cos_inc),
    ]
}

/// (ΔN, ΔE, ΔTVD) over a course length `dmd` from d1 to d2, and the dogleg β.
#[inline(always)]
pub(crate) fn increment(
    method: Method,
    dmd: f64,
    d1: &Direction,
    d2: &Direction,
) -> ([f64; 3], f64) {
    let dl = dogleg(d1, d2);
    let delta = match method {
        Method::MinimumCurvature | Method::BalancedTangential => {
            let rf = if method == Method::MinimumCurvature {
                ratio_factor(&dl)
            } else {
                1.0
            };
            arc_step(dmd, rf, d1, d2)
        }
        Method::Tangential => {
            let t = d2.tangent();
            [dmd * t[0], dmd * t[1], dmd * t[2]]
        }
        Method::AverageAngle => {
            let inc = 0.5 * (d1.inc + d2.inc);
            let azi = d1.azi + 0.5 * angle_step(d1.azi, d2.azi);
            let (si, ci) = sin_cos(inc);
            let (sa, ca) = sin_cos(azi);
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
            let (smi, cmi) = sin_cos(mi);
            let (sma, cma) = sin_cos(ma);
            let horizontal = dmd * smi * sinc(hi);
            [
                horizontal * cma * sinc(ha),
                horizontal * sma * sinc(ha),
                dmd * cmi * sinc(hi),
            ]
        }
    };
    (delta, dl.beta)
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
        let beta = dogleg(&a, &b).beta;
        assert!((beta - cos_beta.acos()).abs() < 1e-14);
    }

    #[test]
    fn tiny_doglegs_keep_their_digits() {
        let a = dir(30.0, 40.0);
        let b = Direction::new(a.inc + 1e-9, a.azi);
        let beta = dogleg(&a, &b).beta;
        let exact = (a.inc + 1e-9) - a.inc; // the representable step
        assert!((beta / exact - 1.0).abs() < 1e-15, "{beta:e} {exact:e}");
    }

    #[test]
    fn both_forms_of_the_dogleg_agree_on_small_turns() {
        let mut worst: f64 = 0.0;
        for k in 0..20_000 {
            let x = k as f64;
            let a = dir((x * 0.37) % 180.0, (x * 1.13) % 360.0);
            let b = dir(
                (a.inc.to_degrees() + ((x * 0.71) % 80.0) - 40.0).clamp(0.0, 180.0),
                a.azi.to_degrees() + ((x * 0.53) % 170.0) - 85.0,
            );
            if !is_small_turn(&a, &b) {
                continue;
            }
            let ((ss, sc), (gs, gc)) = (half_sines_small(&a, &b), half_sines_any(&a, &b));
            let (s, g) = (half_atan(ss, sc), half_atan(gs, gc));
            worst = worst.max((s - g).abs() / g.max(1e-300));
            assert!((sc - gc).abs() < 4e-16, "{k}");
        }
        assert!(worst < 4e-15, "{worst:e}");
    }

    #[test]
    fn large_doglegs_keep_their_digits() {
        // In the horizontal plane the dogleg is the change of azimuth.
        for da in [90.0, 170.0, 179.9, 179.999] {
            let beta = dogleg(&dir(90.0, 10.0), &dir(90.0, 10.0 + da)).beta;
            let exact = (10.0f64 + da).to_radians() - 10f64.to_radians();
            assert!((beta - exact).abs() < 2e-15, "{da}: {:e}", beta - exact);
        }
    }

    #[test]
    fn ratio_factor_is_continuous_at_the_series_switch() {
        let f = |beta: f64| {
            ratio_factor(&Dogleg {
                sin_half: (0.5 * beta).sin(),
                cos_half: (0.5 * beta).cos(),
                beta,
            })
        };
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
