//! The sensor model of one triad and of the whole probe (docs/model.md#tilted-fluxgates).

use nalgebra::{Matrix3, Vector3};

pub use boresight_types::calibration::MountingAngles;

use crate::ModelError;
use crate::rotation::{rot_x, rot_y, rot_z};

/// Largest condition number of an axes matrix that the tool accepts. A probe whose
/// sensitivity axes come this close to linear dependence turns 1 nT of noise into a
/// thousand: no calibration rescues that.
pub const MAX_CONDITION: f64 = 1e3;

/// The sensitivity axes as rows of S (the paper's k, l, n coefficients):
/// Fx = row 1 of `Ay(β1+Δβ1)·Az(δx)`, Fy = row 2 of `Ax(β2+Δβ2)·Az(δy)`,
/// Fz = row 3 of `Ax(λ)·Ay(ε)` (docs/model.md#tilted-fluxgates).
pub fn mounting_axes(m: &MountingAngles) -> Matrix3<f64> {
    let fx = rot_y(m.beta1 + m.delta_beta1) * rot_z(m.delta_x);
    let fy = rot_x(m.beta2 + m.delta_beta2) * rot_z(m.delta_y);
    let fz = rot_x(m.lambda) * rot_y(m.epsilon);
    Matrix3::from_rows(&[
        fx.row(0).clone_owned(),
        fy.row(1).clone_owned(),
        fz.row(2).clone_owned(),
    ])
}

/// The paper's angles of an axes matrix whose rows are unit vectors (every unit row has
/// that form): the design tilt and its error are not separable, so β carries both and Δβ
/// is 0. Inverse of [`mounting_axes`] up to that split.
pub fn mounting_from_axes(axes: &Matrix3<f64>) -> MountingAngles {
    let row = |r: usize| axes.row(r).transpose().normalize();
    let (fx, fy, fz) = (row(0), row(1), row(2));
    MountingAngles {
        beta1: (-fx.z).clamp(-1.0, 1.0).asin(),
        delta_beta1: 0.0,
        delta_x: fx.y.atan2(fx.x),
        beta2: fy.z.clamp(-1.0, 1.0).asin(),
        delta_beta2: 0.0,
        delta_y: (-fy.x).atan2(fy.y),
        lambda: (-fz.y).clamp(-1.0, 1.0).asin(),
        epsilon: fz.x.atan2(fz.z),
    }
}

/// One triad (three accelerometers or three fluxgates):
/// `raw = scale ⊙ (S · true) + bias`, so `true = S⁻¹ · ((raw − bias) ⊘ scale)` (docs/model.md#sensor-model-and-calibration).
///
/// S⁻¹ is computed once, when the model is built, so that a solve costs a 3×3 product.
#[derive(Debug, Clone, PartialEq)]
pub struct TriadModel {
    axes: Matrix3<f64>,
    inverse_axes: Matrix3<f64>,
    bias: Vector3<f64>,
    scale: Vector3<f64>,
    mounting: Option<MountingAngles>,
}

impl Default for TriadModel {
    fn default() -> Self {
        Self::ideal()
    }
}

impl TriadModel {
    /// Orthogonal axes along the body frame, no bias, unit scale.
    pub fn ideal() -> Self {
        Self {
            axes: Matrix3::identity(),
            inverse_axes: Matrix3::identity(),
            bias: Vector3::zeros(),
            scale: Vector3::repeat(1.0),
            mounting: None,
        }
    }

    /// A triad from a full axes matrix (rows = sensitivity axes in body coordinates).
    /// `key` is the parameter's name in error messages (`magnetometer`).
    pub fn new(
        key: &str,
        axes: Matrix3<f64>,
        bias: Vector3<f64>,
        scale: Vector3<f64>,
    ) -> Result<Self, ModelError> {
        check_finite(&format!("{key}.axes"), axes.iter())?;
        check_finite(&format!("{key}.bias"), bias.iter())?;
        check_finite(&format!("{key}.scale"), scale.iter())?;
        if let Some(axis) = scale.iter().position(|s| *s == 0.0) {
            return Err(ModelError::ZeroScale {
                key: format!("{key}.scale"),
                axis,
            });
        }
        let condition = condition_number(&axes);
        let inverse_axes = match axes.lu().try_inverse() {
            Some(inv) if condition <= MAX_CONDITION => inv,
            _ => {
                return Err(ModelError::IllConditioned {
                    key: format!("{key}.axes"),
                    condition,
                    limit: MAX_CONDITION,
                });
            }
        };
        Ok(Self {
            axes,
            inverse_axes,
            bias,
            scale,
            mounting: None,
        })
    }

    /// A triad from the paper's mounting angles (docs/model.md#tilted-fluxgates).
    pub fn from_mounting(
        key: &str,
        mounting: MountingAngles,
        bias: Vector3<f64>,
        scale: Vector3<f64>,
    ) -> Result<Self, ModelError> {
        for (name, value) in mounting.named() {
            check_finite(&format!("{key}.{name}"), [value].iter())?;
        }
        let mut triad = Self::new(key, mounting_axes(&mounting), bias, scale)?;
        triad.mounting = Some(mounting);
        Ok(triad)
    }

    /// The sensitivity axes S (rows, body coordinates).
    pub fn axes(&self) -> &Matrix3<f64> {
        &self.axes
    }

    /// S⁻¹, computed once.
    pub fn inverse_axes(&self) -> &Matrix3<f64> {
        &self.inverse_axes
    }

    /// The per-axis bias, in the triad's unit.
    pub fn bias(&self) -> &Vector3<f64> {
        &self.bias
    }

    /// The per-axis scale factor.
    pub fn scale(&self) -> &Vector3<f64> {
        &self.scale
    }

    /// The paper's angles, when the model was built from them.
    pub fn mounting(&self) -> Option<&MountingAngles> {
        self.mounting.as_ref()
    }

    /// Forward model: what the triad reads for a true body vector.
    pub fn raw_from_true(&self, body: &Vector3<f64>) -> Vector3<f64> {
        self.scale.component_mul(&(self.axes * body)) + self.bias
    }

    /// The projections on the sensitivity axes, `S · true`: the reading less bias and scale.
    #[inline]
    pub fn projections(&self, raw: &Vector3<f64>) -> Vector3<f64> {
        (raw - self.bias).component_div(&self.scale)
    }

    /// The exact inverse: `S⁻¹ · ((raw − bias) ⊘ scale)`.
    #[inline]
    pub fn true_from_raw(&self, raw: &Vector3<f64>) -> Vector3<f64> {
        self.inverse_axes * self.projections(raw)
    }
}

/// The probe's two triads.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ProbeModel {
    /// The accelerometer triad (g).
    pub accelerometer: TriadModel,
    /// The fluxgate triad (nT).
    pub magnetometer: TriadModel,
}

impl ProbeModel {
    /// An ideal orthogonal probe: what `process` assumes without `--calibration`.
    pub fn ideal() -> Self {
        Self::default()
    }

    /// Forward model: the raw readings of this probe for true body vectors (g in g, m in nT).
    pub fn raw_from_true(
        &self,
        gravity: &Vector3<f64>,
        field: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        (
            self.accelerometer.raw_from_true(gravity),
            self.magnetometer.raw_from_true(field),
        )
    }
}

fn check_finite<'a>(key: &str, values: impl Iterator<Item = &'a f64>) -> Result<(), ModelError> {
    let mut values = values;
    if values.any(|v| !v.is_finite()) {
        return Err(ModelError::NonFinite {
            key: key.to_string(),
        });
    }
    Ok(())
}

/// Ratio of the largest to the smallest singular value (infinite when singular).
fn condition_number(m: &Matrix3<f64>) -> f64 {
    let sv = m.singular_values();
    let (max, min) = (sv.max(), sv.min());
    if min > 0.0 { max / min } else { f64::INFINITY }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    #[test]
    fn mounting_rows_match_the_papers_coefficients() {
        // The k, l, n coefficients printed under eq. 10, evaluated directly.
        let m = MountingAngles {
            beta1: deg(25.0),
            delta_beta1: deg(0.35),
            delta_x: deg(-0.2),
            beta2: deg(25.0),
            delta_beta2: deg(-0.25),
            delta_y: deg(0.15),
            lambda: deg(0.3),
            epsilon: deg(-0.2),
        };
        let b1 = m.beta1 + m.delta_beta1;
        let b2 = m.beta2 + m.delta_beta2;
        let expected = Matrix3::new(
            b1.cos() * m.delta_x.cos(),
            b1.cos() * m.delta_x.sin(),
            -b1.sin(),
            -b2.cos() * m.delta_y.sin(),
            b2.cos() * m.delta_y.cos(),
            b2.sin(),
            m.lambda.cos() * m.epsilon.sin(),
            -m.lambda.sin(),
            m.lambda.cos() * m.epsilon.cos(),
        );
        assert!((mounting_axes(&m) - expected).abs().max() < 1e-15);
        // The rows are unit vectors: each is the sensitivity direction of one fluxgate.
        for r in 0..3 {
            assert!((mounting_axes(&m).row(r).norm() - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn angles_come_back_from_the_axes() {
        let m = MountingAngles {
            beta1: deg(25.35),
            delta_x: deg(-0.2),
            beta2: deg(24.75),
            delta_y: deg(0.15),
            lambda: deg(0.3),
            epsilon: deg(-0.2),
            ..Default::default()
        };
        let back = mounting_from_axes(&mounting_axes(&m));
        for ((_, a), (_, b)) in m.named().iter().zip(back.named()) {
            assert!((a - b).abs() < 1e-14, "{a} {b}");
        }
    }

    #[test]
    fn forward_then_inverse_is_identity() {
        let axes = MountingAngles {
            beta1: deg(40.0),
            beta2: deg(-35.0),
            delta_x: deg(0.8),
            lambda: deg(-0.6),
            ..Default::default()
        };
        let triad = TriadModel::from_mounting(
            "magnetometer",
            axes,
            Vector3::new(120.0, -80.0, 40.0),
            Vector3::new(1.002, 0.998, 1.001),
        )
        .expect("valid model"); // ok: test
        let v = Vector3::new(12_345.6, -23_456.7, 41_000.25);
        let back = triad.true_from_raw(&triad.raw_from_true(&v));
        assert!((back - v).abs().max() < 1e-9);
    }

    #[test]
    fn singular_axes_are_refused_with_their_key() {
        let axes = Matrix3::new(1.0, 0.0, 0.0, 1.0, 1e-9, 0.0, 0.0, 0.0, 1.0);
        let err = TriadModel::new("magnetometer", axes, Vector3::zeros(), Vector3::repeat(1.0))
            .expect_err("ill-conditioned");
        assert!(err.to_string().contains("magnetometer.axes"), "{err}");
        let zero = Matrix3::zeros();
        assert!(
            TriadModel::new(
                "accelerometer",
                zero,
                Vector3::zeros(),
                Vector3::repeat(1.0)
            )
            .is_err()
        );
    }

    #[test]
    fn bad_numbers_are_refused() {
        let e = TriadModel::new(
            "accelerometer",
            Matrix3::identity(),
            Vector3::new(0.0, f64::NAN, 0.0),
            Vector3::repeat(1.0),
        )
        .expect_err("NaN bias");
        assert_eq!(e.to_string(), "accelerometer.bias is not a finite number");
        let e = TriadModel::new(
            "accelerometer",
            Matrix3::identity(),
            Vector3::zeros(),
            Vector3::new(1.0, 0.0, 1.0),
        )
        .expect_err("zero scale");
        assert!(e.to_string().contains("accelerometer.scale[1]"));
    }
}
