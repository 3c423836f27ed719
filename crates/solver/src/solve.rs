//! The inverse: readings -> inclination, toolface, azimuth, dip (docs/model.md#the-orthogonal-probe).

use nalgebra::{Matrix3, Vector3};

use crate::angle::{atan2, wrap_pi, wrap_tau};
use crate::{ModelError, NorthReference, ProbeModel, TriadModel};

/// How the fluxgate readings are turned into orthogonal body components (docs/model.md#tilted-fluxgates).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SolveModel {
    /// `m = S⁻¹·M`, solved exactly (LU, once per model).
    #[default]
    Exact,
    /// The paper's eq. 10 exactly as printed: a first-order approximation, offered only as
    /// a comparison with reports made by it. It errs by about 1.2° of azimuth at 30°
    /// mounting angles with 0.3° misalignments.
    PaperEq10,
}

impl SolveModel {
    /// The name used on the command line and in file metadata.
    pub fn name(self) -> &'static str {
        match self {
            SolveModel::Exact => "exact",
            SolveModel::PaperEq10 => "paper-eq10",
        }
    }
}

/// Angles of one station from its body vectors (radians, g, nT).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyAngles {
    /// θ in [0, π].
    pub inclination: f64,
    /// φ in [0, 2π); 0 when the tool is exactly vertical (then undefined).
    pub toolface: f64,
    /// α from magnetic north, [0, 2π).
    pub azimuth_mag: f64,
    /// ν, positive down, [-π/2, π/2].
    pub dip: f64,
    /// |g|.
    pub g_total: f64,
    /// |m|.
    pub b_total: f64,
}

/// The inverse of docs/model.md#the-orthogonal-probe for orthogonal body vectors `g` (any unit) and `m`.
///
/// Trig-free where it can be: cos φ, sin φ, cos θ, sin θ come from ratios of the gravity
/// components, so one solve costs four `atan2` ([`crate::angle::atan2`]) and three square
/// roots.
pub fn angles_from_body(g: &Vector3<f64>, m: &Vector3<f64>) -> BodyAngles {
    let (gx, gy, gz) = (g.x, g.y, g.z);
    let rho = (gx * gx + gy * gy).sqrt();
    let g_total = (rho * rho + gz * gz).sqrt();
    let inclination = atan2(rho, gz);
    // At θ = 0 the toolface is undefined: take φ = 0, so that the azimuth becomes the
    // magnetic toolface of the vertical tool (and stays continuous with the vectors).
    let (sin_tf, cos_tf, toolface) = if rho > 0.0 {
        let k = rho.recip();
        (gy * k, -gx * k, wrap_tau(atan2(gy, -gx)))
    } else {
        (0.0, 1.0, 0.0)
    };
    let (sin_inc, cos_inc) = if g_total > 0.0 {
        let k = g_total.recip();
        (rho * k, gz * k)
    } else {
        (0.0, 1.0)
    };
    let (mx, my, mz) = (m.x, m.y, m.z);
    let x_prime = mx * cos_tf - my * sin_tf;
    let east = -(mx * sin_tf + my * cos_tf);
    let north = x_prime * cos_inc + mz * sin_inc;
    let down = mz * cos_inc - x_prime * sin_inc;
    let horizontal = (north * north + east * east).sqrt();
    BodyAngles {
        inclination,
        toolface,
        azimuth_mag: wrap_tau(atan2(east, north)),
        dip: atan2(down, horizontal),
        g_total,
        b_total: (mx * mx + my * my + mz * mz).sqrt(),
    }
}

/// The paper's eq. 10 exactly as printed: orthogonal components from the projections `p`
/// on axes whose rows are (k, l, n). It divides by the diagonal and uses readings where
/// the true components belong, so it is exact only when the sole couplings are the
/// design tilts β1, β2 (then it is eq. 7).
pub fn paper_eq10(axes: &Matrix3<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    let (kx, lx, nx) = (axes[(0, 0)], axes[(0, 1)], axes[(0, 2)]);
    let (ky, ly, ny) = (axes[(1, 0)], axes[(1, 1)], axes[(1, 2)]);
    let (kz, lz, nz) = (axes[(2, 0)], axes[(2, 1)], axes[(2, 2)]);
    let (mx, my, mz) = (p.x, p.y, p.z);
    Vector3::new(
        (mx - lx / ly * my - nx / nz * mz) / kx,
        (my - ky / kx * mx - ny / nz * mz) / ly,
        (mz - lz / ly * my - kz / kx * mx) / nz,
    )
}

/// The solution of one station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationSolution {
    /// Inclination, toolface, magnetic azimuth, dip and the totals.
    pub angles: BodyAngles,
    /// Azimuth on the chosen north reference (true, or grid with a convergence), [0, 2π).
    pub azimuth: f64,
}

/// Everything a solve needs that does not change from station to station.
#[derive(Debug, Clone, PartialEq)]
pub struct Solver {
    probe: ProbeModel,
    model: SolveModel,
    north: NorthReference,
}

impl Solver {
    /// Fails when `model` cannot be used with this probe (eq. 10 needs a diagonal without zeros).
    pub fn new(
        probe: ProbeModel,
        model: SolveModel,
        north: NorthReference,
    ) -> Result<Self, ModelError> {
        if model == SolveModel::PaperEq10 {
            let axes = probe.magnetometer.axes();
            if let Some(index) = (0..3).find(|&i| axes[(i, i)].abs() < 1e-6) {
                return Err(ModelError::Eq10Diagonal {
                    key: "magnetometer.axes".into(),
                    index,
                    value: axes[(index, index)],
                });
            }
        }
        Ok(Self {
            probe,
            model,
            north,
        })
    }

    /// The probe's sensor model.
    pub fn probe(&self) -> &ProbeModel {
        &self.probe
    }

    /// Exact or the paper's eq. 10.
    pub fn model(&self) -> SolveModel {
        self.model
    }

    /// The north reference.
    pub fn north(&self) -> &NorthReference {
        &self.north
    }

    /// Body vectors from raw readings (accelerometer in g, fluxgates in nT).
    #[inline]
    pub fn body_vectors(
        &self,
        accel: &Vector3<f64>,
        mag: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let g = self.probe.accelerometer.true_from_raw(accel);
        let m = match self.model {
            SolveModel::Exact => self.probe.magnetometer.true_from_raw(mag),
            SolveModel::PaperEq10 => eq10_from_raw(&self.probe.magnetometer, mag),
        };
        (g, m)
    }

    /// Solves one station from its raw readings.
    #[inline]
    pub fn solve(&self, accel: &Vector3<f64>, mag: &Vector3<f64>) -> StationSolution {
        let (g, m) = self.body_vectors(accel, mag);
        self.solve_body(&g, &m)
    }

    /// Solves one station from its body vectors (after the sensor model, and after any
    /// multi-station correction of the field).
    #[inline]
    pub fn solve_body(&self, g: &Vector3<f64>, m: &Vector3<f64>) -> StationSolution {
        let angles = angles_from_body(g, m);
        StationSolution {
            azimuth: self.north.azimuth_from_magnetic(angles.azimuth_mag),
            angles,
        }
    }

    /// How far this solver's magnetic azimuth is from the exact one, wrapped to [-π, π):
    /// zero for the exact model, eq. 10's error for `paper-eq10`.
    pub fn azimuth_error_vs_exact(&self, accel: &Vector3<f64>, mag: &Vector3<f64>) -> f64 {
        let g = self.probe.accelerometer.true_from_raw(accel);
        let exact = angles_from_body(&g, &self.probe.magnetometer.true_from_raw(mag));
        let ours = self.solve(accel, mag).angles;
        wrap_pi(ours.azimuth_mag - exact.azimuth_mag)
    }
}

fn eq10_from_raw(triad: &TriadModel, raw: &Vector3<f64>) -> Vector3<f64> {
    paper_eq10(triad.axes(), &triad.projections(raw))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MountingAngles;
    use crate::forward::{Attitude, EarthField, ideal_body_vectors};

    #[test]
    fn vertical_tool_has_zero_toolface_and_defined_azimuth() {
        let a = angles_from_body(&Vector3::new(0.0, 0.0, 1.0), &Vector3::new(1.0, 0.0, 3.0));
        assert_eq!(a.inclination, 0.0);
        assert_eq!(a.toolface, 0.0);
        assert_eq!(a.azimuth_mag, 0.0);
        assert!((a.dip - 3.0_f64.atan()).abs() < 1e-15);
    }

    #[test]
    fn eq10_is_exact_for_pure_tilts_eq7() {
        // Only β1, β2: eq. 10 reduces to eq. 7, which is exact.
        let mounting = MountingAngles {
            beta1: 30f64.to_radians(),
            beta2: 25f64.to_radians(),
            ..Default::default()
        };
        let axes = crate::mounting_axes(&mounting);
        let m = Vector3::new(20_000.0, -13_000.0, 41_000.0);
        let p = axes * m;
        let (b1, b2) = (mounting.beta1, mounting.beta2);
        let eq7 = Vector3::new(
            (p.x + p.z * b1.sin()) / b1.cos(),
            (p.y - p.z * b2.sin()) / b2.cos(),
            p.z,
        );
        assert!((paper_eq10(&axes, &p) - m).abs().max() < 1e-9);
        assert!((eq7 - m).abs().max() < 1e-9);
    }

    #[test]
    fn solver_applies_declination() {
        let north = NorthReference::new(10f64.to_radians(), 0.0);
        let solver = Solver::new(ProbeModel::ideal(), SolveModel::Exact, north).expect("ideal"); // ok: test
        let field = EarthField {
            gravity: 1.0,
            b_total: 50_000.0,
            dip: 1.0,
        };
        let att = Attitude {
            inclination: 0.5,
            azimuth: 355f64.to_radians(),
            toolface: 1.0,
        };
        let (g, m) = ideal_body_vectors(&att, &field);
        let s = solver.solve(&g, &m);
        assert!((s.azimuth.to_degrees() - 5.0).abs() < 1e-9);
        assert!((s.angles.azimuth_mag.to_degrees() - 355.0).abs() < 1e-9);
    }
}
