//! A position covariance and its views: NEV, the hole frame, the horizontal ellipse
//! (docs/model.md#position-uncertainty); and the sums of symmetric 3×3s the propagation
//! keeps as their six distinct terms.

use nalgebra::Matrix3;

/// A position covariance in the NEV frame (north, east, vertical down), m².
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Covariance {
    /// The covariance as a symmetric matrix (north, east, vertical down), m² or the trajectory's units².
    pub nev: Matrix3<f64>,
}

/// The six distinct terms of a symmetric 3×3: (xx, yy, zz, xy, xz, yz).
pub type SixTerms = [f64; 6];

fn six(m: &Matrix3<f64>) -> SixTerms {
    [
        m[(0, 0)],
        m[(1, 1)],
        m[(2, 2)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 2)],
    ]
}

impl Covariance {
    /// (NN, EE, VV, NE, NV, EV).
    pub fn nev_terms(&self) -> SixTerms {
        six(&self.nev)
    }

    /// (HH, LL, AA, HL, HA, LA): the covariance in the hole frame at a station of
    /// inclination `inc` and azimuth `azi` (docs/model.md#position-uncertainty: H high side, L lateral, A along
    /// hole).
    pub fn hla_terms(&self, inc: f64, azi: f64) -> SixTerms {
        let (si, ci) = inc.sin_cos();
        let (sa, ca) = azi.sin_cos();
        #[rustfmt::skip]
        let r = Matrix3::new(
            ci * ca, ci * sa, -si,
            -sa,     ca,      0.0,
            si * ca, si * sa, ci,
        );
        six(&(r * self.nev * r.transpose()))
    }

    /// The horizontal (north-east) error ellipse at `k` σ: semi-major and semi-minor axes
    /// (units of the covariance's square root) and the major axis's azimuth, [0, π).
    pub fn horizontal_ellipse(&self, k: f64) -> (f64, f64, f64) {
        let (nn, ee, ne) = (self.nev[(0, 0)], self.nev[(1, 1)], self.nev[(0, 1)]);
        let mean = 0.5 * (nn + ee);
        let half = (0.5 * (nn - ee)).hypot(ne);
        let major = (mean + half).max(0.0).sqrt() * k;
        let minor = (mean - half).max(0.0).sqrt() * k;
        let mut azi = 0.5 * (2.0 * ne).atan2(nn - ee);
        if azi < 0.0 {
            azi += std::f64::consts::PI;
        }
        if azi >= std::f64::consts::PI {
            azi -= std::f64::consts::PI;
        }
        (major, minor, azi)
    }
}

#[inline(always)]
pub(crate) fn outer(e: &[f64; 3]) -> SixTerms {
    [
        e[0] * e[0],
        e[1] * e[1],
        e[2] * e[2],
        e[0] * e[1],
        e[0] * e[2],
        e[1] * e[2],
    ]
}

#[inline(always)]
pub(crate) fn add_to(acc: &mut SixTerms, x: &SixTerms) {
    for i in 0..6 {
        acc[i] += x[i];
    }
}

pub(crate) fn to_matrix(m: &SixTerms) -> Matrix3<f64> {
    Matrix3::new(m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2])
}
