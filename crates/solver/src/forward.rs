//! The forward model: attitude and site -> ideal body readings (docs/model.md#frames-and-angles).
//! Used by the tests now and by `simulate`.

use nalgebra::Vector3;

use crate::rotation::body_from_earth;

/// The tool's attitude, radians. `azimuth` is measured from the north of the field it is
/// used with (magnetic north for [`ideal_body_vectors`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attitude {
    /// θ, zenith angle: 0 vertical down, π/2 horizontal.
    pub inclination: f64,
    /// α, clockwise from north.
    pub azimuth: f64,
    /// φ, rotation about the tool's own axis.
    pub toolface: f64,
}

/// Gravity and geomagnetic field at the site.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthField {
    /// |G| in g (1.0 = standard gravity).
    pub gravity: f64,
    /// |B| in nT.
    pub b_total: f64,
    /// ν, magnetic dip, radians, positive down.
    pub dip: f64,
}

impl EarthField {
    /// Gravity in the earth frame: `G0 = |G|·(0, 0, 1)`.
    pub fn gravity_ned(&self) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, self.gravity)
    }

    /// Field in the earth frame (magnetic north): `M0 = |B|·(cos ν, 0, sin ν)`.
    pub fn field_ned(&self) -> Vector3<f64> {
        let (s, c) = self.dip.sin_cos();
        Vector3::new(self.b_total * c, 0.0, self.b_total * s)
    }
}

/// What an ideal orthogonal probe reads: `g = C·G0`, `m = C·M0` (paper eq. 1-3).
pub fn ideal_body_vectors(attitude: &Attitude, field: &EarthField) -> (Vector3<f64>, Vector3<f64>) {
    let c = body_from_earth(attitude.inclination, attitude.azimuth, attitude.toolface);
    (c * field.gravity_ned(), c * field.field_ned())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed forms of docs/model.md#the-orthogonal-probe (with the paper's my misprint corrected) agree with
    /// the matrix product.
    #[test]
    fn matrix_product_matches_the_closed_forms() {
        let (t, a, f, nu) = (0.7_f64, 2.3_f64, -1.2_f64, 1.1_f64);
        let (g, m) = ideal_body_vectors(
            &Attitude {
                inclination: t,
                azimuth: a,
                toolface: f,
            },
            &EarthField {
                gravity: 1.0,
                b_total: 1.0,
                dip: nu,
            },
        );
        let gx = -f.cos() * t.sin();
        let gy = f.sin() * t.sin();
        let gz = t.cos();
        let mx = nu.cos() * (a.cos() * t.cos() * f.cos() - a.sin() * f.sin())
            - nu.sin() * t.sin() * f.cos();
        let my = -nu.cos() * (a.cos() * t.cos() * f.sin() + a.sin() * f.cos())
            + nu.sin() * t.sin() * f.sin();
        let mz = nu.cos() * a.cos() * t.sin() + nu.sin() * t.cos();
        assert!((g - Vector3::new(gx, gy, gz)).abs().max() < 1e-15);
        assert!((m - Vector3::new(mx, my, mz)).abs().max() < 1e-15);
    }
}
