//! How a station's solved angles move with the probe's calibration parameters and with its
//! own readings (docs/model.md#the-probes-own-uncertainty): the weights of the probe's own
//! error sources.
//!
//! The derivatives are numerical (central differences through the exact inverse of
//! docs/model.md#tilted-fluxgates, at the station's own readings, so toolface and attitude
//! enter as they are rather than averaged as the OWSG terms must). They are checked against
//! the ISCWSA `ABZ` and `MBZ` weighting functions, which are the same derivatives in closed
//! form for an orthogonal probe (`tests` below).

use nalgebra::{Matrix3, Vector3};

use crate::ProbeModel;
use crate::angle::wrap_pi;
use crate::msa::{MsaCorrection, MsaTerm};
use crate::solve::angles_from_body;

/// The probe's two inverse maps, `g = K_a (raw − b_a)` and `m = K_m (raw − b_m)` (g, nT):
/// the form the calibration's parameters are fitted in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InverseMaps {
    /// K_a.
    pub accel: Matrix3<f64>,
    /// b_a, g.
    pub accel_bias: Vector3<f64>,
    /// K_m.
    pub mag: Matrix3<f64>,
    /// b_m, nT.
    pub mag_bias: Vector3<f64>,
    /// The multi-station correction applied to the calibrated field, when the run had one
    /// (docs/model.md#multi-station-analysis).
    pub correction: Option<MsaCorrection>,
}

impl InverseMaps {
    /// The maps of a probe model: `K = S⁻¹ diag(1/scale)`, as its exact inverse applies them.
    pub fn of(probe: &ProbeModel) -> Self {
        let k = |t: &crate::TriadModel| {
            t.inverse_axes() * Matrix3::from_diagonal(&t.scale().map(|s| 1.0 / s))
        };
        Self {
            accel: k(&probe.accelerometer),
            accel_bias: *probe.accelerometer.bias(),
            mag: k(&probe.magnetometer),
            mag_bias: *probe.magnetometer.bias(),
            correction: None,
        }
    }

    /// The same maps with a multi-station correction after them.
    pub fn with_correction(self, correction: Option<MsaCorrection>) -> Self {
        Self { correction, ..self }
    }

    /// Inclination, magnetic azimuth and the direction in the magnetic frame of the readings.
    fn solve(&self, accel: &Vector3<f64>, mag: &Vector3<f64>) -> (f64, f64, Vector3<f64>) {
        let g = self.accel * (accel - self.accel_bias);
        let mut m = self.mag * (mag - self.mag_bias);
        if let Some(c) = &self.correction {
            m = c.apply(&m);
        }
        let a = angles_from_body(&g, &m);
        (
            a.inclination,
            a.azimuth_mag,
            direction(a.inclination, a.azimuth_mag),
        )
    }
}

/// The unit vector along hole (north, east, down) at inclination `inc`, azimuth `azi`.
fn direction(inc: f64, azi: f64) -> Vector3<f64> {
    let (si, ci) = inc.sin_cos();
    let (sa, ca) = azi.sin_cos();
    Vector3::new(si * ca, si * sa, ci)
}

/// Which triad a parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Triad {
    /// The accelerometers.
    Accelerometer,
    /// The fluxgates.
    Magnetometer,
}

/// One parameter of the inverse maps, as the calibration file names it
/// (`accelerometer.T01`, `magnetometer.bias_z`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CalibrationParameter {
    /// Entry (row, column) of K.
    Map(Triad, usize, usize),
    /// Component of the bias.
    Bias(Triad, usize),
}

impl CalibrationParameter {
    /// The parameter of a name, `None` when it names none.
    pub fn parse(name: &str) -> Option<Self> {
        let (triad, rest) = name.split_once('.')?;
        let triad = match triad {
            "accelerometer" => Triad::Accelerometer,
            "magnetometer" => Triad::Magnetometer,
            _ => return None,
        };
        if let Some(axis) = rest.strip_prefix("bias_") {
            let axis = ["x", "y", "z"].iter().position(|a| *a == axis)?;
            return Some(CalibrationParameter::Bias(triad, axis));
        }
        let digits = rest.strip_prefix('T').or_else(|| rest.strip_prefix('M'))?;
        let mut chars = digits.chars();
        let (r, c) = (chars.next()?.to_digit(10)?, chars.next()?.to_digit(10)?);
        if chars.next().is_some() || r > 2 || c > 2 {
            return None;
        }
        Some(CalibrationParameter::Map(triad, r as usize, c as usize))
    }

    /// The maps with this parameter moved by `h`.
    fn moved(self, maps: &InverseMaps, h: f64) -> InverseMaps {
        let mut m = *maps;
        match self {
            CalibrationParameter::Map(Triad::Accelerometer, r, c) => m.accel[(r, c)] += h,
            CalibrationParameter::Map(Triad::Magnetometer, r, c) => m.mag[(r, c)] += h,
            CalibrationParameter::Bias(Triad::Accelerometer, a) => m.accel_bias[a] += h,
            CalibrationParameter::Bias(Triad::Magnetometer, a) => m.mag_bias[a] += h,
        }
        m
    }

    /// The difference step: a ten-millionth of a unit map entry or of a g, a thousandth of
    /// an nT (the truncation error, O(h²), and the rounding, O(ε/h), both far below the
    /// parameters' standard errors).
    fn step(self) -> f64 {
        match self {
            CalibrationParameter::Bias(Triad::Magnetometer, _) => 1e-3,
            _ => 1e-7,
        }
    }
}

/// How a station's solution changes per unit of one parameter or reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleRates {
    /// ∂I, radians per unit.
    pub inclination: f64,
    /// ∂A, radians per unit.
    pub azimuth: f64,
    /// ∂t, the direction along hole (north, east, down) per unit, in the survey's north:
    /// defined at vertical too, where ∂A is not.
    pub direction: Vector3<f64>,
}

impl AngleRates {
    /// The rates of a change `d_inc`, `d_azi` of the angles at a station of inclination
    /// `inc` and azimuth `azi` (the survey's): the direction's change through ∂t/∂I and ∂t/∂A.
    pub fn of_angles(d_inc: f64, d_azi: f64, inc: f64, azi: f64) -> Self {
        let (si, ci) = inc.sin_cos();
        let (sa, ca) = azi.sin_cos();
        AngleRates {
            inclination: d_inc,
            azimuth: d_azi,
            direction: Vector3::new(ci * ca, ci * sa, -si) * d_inc
                + Vector3::new(-si * sa, si * ca, 0.0) * d_azi,
        }
    }
}

/// Central difference of the solution between two sets of maps and readings.
fn rates(
    plus: (f64, f64, Vector3<f64>),
    minus: (f64, f64, Vector3<f64>),
    h: f64,
    azimuth_offset: f64,
) -> AngleRates {
    let dt = (plus.2 - minus.2) / (2.0 * h);
    let (s, c) = azimuth_offset.sin_cos();
    AngleRates {
        inclination: (plus.0 - minus.0) / (2.0 * h),
        azimuth: wrap_pi(plus.1 - minus.1) / (2.0 * h),
        direction: Vector3::new(c * dt.x - s * dt.y, s * dt.x + c * dt.y, dt.z),
    }
}

/// ∂(I, A, t)/∂p for each parameter, at a station's averaged raw readings (g, nT).
/// `azimuth_offset`: the survey's azimuth less the magnetic one (declination less grid
/// convergence), which turns the direction into the survey's north.
pub fn parameter_rates(
    maps: &InverseMaps,
    parameters: &[CalibrationParameter],
    accel: &Vector3<f64>,
    mag: &Vector3<f64>,
    azimuth_offset: f64,
) -> Vec<AngleRates> {
    parameters
        .iter()
        .map(|p| {
            let h = p.step();
            rates(
                p.moved(maps, h).solve(accel, mag),
                p.moved(maps, -h).solve(accel, mag),
                h,
                azimuth_offset,
            )
        })
        .collect()
}

/// ∂(I, A, t) per unit of each multi-station term (nT, or per unit scale), at a station's
/// raw readings; `maps` must hold the run's correction.
pub fn correction_rates(
    maps: &InverseMaps,
    terms: &[MsaTerm],
    accel: &Vector3<f64>,
    mag: &Vector3<f64>,
    azimuth_offset: f64,
) -> Vec<AngleRates> {
    let base = maps.correction.unwrap_or_default();
    terms
        .iter()
        .map(|&t| {
            let h = match t {
                MsaTerm::ScaleX | MsaTerm::ScaleY => 1e-7,
                _ => 1e-3,
            };
            let plus = maps.with_correction(Some(base.moved(t, h)));
            let minus = maps.with_correction(Some(base.moved(t, -h)));
            rates(
                plus.solve(accel, mag),
                minus.solve(accel, mag),
                h,
                azimuth_offset,
            )
        })
        .collect()
}

/// ∂(I, A, t) per unit of each raw reading: accelerometers x, y, z (per g), then fluxgates
/// x, y, z (per nT).
pub fn reading_rates(
    maps: &InverseMaps,
    accel: &Vector3<f64>,
    mag: &Vector3<f64>,
    azimuth_offset: f64,
) -> [AngleRates; 6] {
    std::array::from_fn(|k| {
        let (h, unit) = if k < 3 { (1e-7, k) } else { (1e-3, k - 3) };
        let e = Vector3::ith(unit, h);
        let (plus, minus) = if k < 3 {
            (maps.solve(&(accel + e), mag), maps.solve(&(accel - e), mag))
        } else {
            (maps.solve(accel, &(mag + e)), maps.solve(accel, &(mag - e)))
        };
        rates(plus, minus, h, azimuth_offset)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forward::{Attitude, EarthField, ideal_body_vectors};

    fn station(inc: f64, azi: f64, toolface: f64) -> (Vector3<f64>, Vector3<f64>, EarthField) {
        let d = f64::to_radians;
        let field = EarthField {
            gravity: 1.0,
            b_total: 50_000.0,
            dip: d(65.0),
        };
        let attitude = Attitude {
            inclination: d(inc),
            azimuth: d(azi),
            toolface: d(toolface),
        };
        let (g, m) = ideal_body_vectors(&attitude, &field);
        (g, m, field)
    }

    /// For an orthogonal probe the z biases' rates are the ISCWSA weighting functions ABZ
    /// and MBZ (SPE 67616 Table 1) with the opposite sign: those are for a reading biased
    /// by +1, these for a bias of +1 subtracted.
    #[test]
    fn the_z_biases_match_the_iscwsa_weighting_functions() {
        let maps = InverseMaps::of(&ProbeModel::ideal());
        let params = [
            CalibrationParameter::parse("accelerometer.bias_z").expect("name"), // ok: test
            CalibrationParameter::parse("magnetometer.bias_z").expect("name"),  // ok: test
        ];
        for (inc, azi, tf) in [(30.0, 120.0, 45.0), (75.0, 10.0, 200.0), (5.0, 300.0, 90.0)] {
            let (g, m, field) = station(inc, azi, tf);
            let [abz, mbz] = parameter_rates(&maps, &params, &g, &m, 0.0)[..] else {
                panic!("two rates");
            };
            let (i, a) = (inc.to_radians(), azi.to_radians());
            let want_abz_inc = i.sin() / field.gravity;
            let want_abz_azi = -field.dip.tan() * i.sin() * a.sin() / field.gravity;
            let want_mbz_azi = i.sin() * a.sin() / (field.b_total * field.dip.cos());
            assert!((abz.inclination - want_abz_inc).abs() < 1e-8, "{abz:?}");
            assert!((abz.azimuth - want_abz_azi).abs() < 1e-8, "{abz:?}");
            assert!(mbz.inclination.abs() < 1e-12, "{mbz:?}");
            assert!((mbz.azimuth - want_mbz_azi).abs() < 1e-12, "{mbz:?}");
            // The direction's change is the angles' through ∂t/∂I and ∂t/∂A.
            let dt = AngleRates::of_angles(abz.inclination, abz.azimuth, i, a).direction;
            assert!((dt - abz.direction).norm() < 1e-8, "{dt:?} {abz:?}");
        }
    }

    #[test]
    fn names_parse_as_the_calibration_file_writes_them() {
        use CalibrationParameter::*;
        assert_eq!(
            CalibrationParameter::parse("accelerometer.T12"),
            Some(Map(Triad::Accelerometer, 1, 2))
        );
        assert_eq!(
            CalibrationParameter::parse("magnetometer.M20"),
            Some(Map(Triad::Magnetometer, 2, 0))
        );
        assert_eq!(
            CalibrationParameter::parse("magnetometer.bias_y"),
            Some(Bias(Triad::Magnetometer, 1))
        );
        for bad in [
            "gyro.T00",
            "accelerometer.T33",
            "accelerometer.bias_w",
            "T00",
            "magnetometer.M012",
        ] {
            assert_eq!(CalibrationParameter::parse(bad), None, "{bad}");
        }
    }

    /// A reading's rate is the parameter's rate for its bias, with the opposite sign
    /// (`raw − bias`), through a tilted, scaled probe too.
    #[test]
    fn a_reading_moves_the_solution_as_its_bias_does_the_other_way() {
        let d = f64::to_radians;
        let probe = ProbeModel {
            accelerometer: crate::TriadModel::ideal(),
            magnetometer: crate::TriadModel::from_mounting(
                "magnetometer",
                crate::MountingAngles {
                    beta1: d(25.0),
                    beta2: d(25.0),
                    delta_x: d(0.3),
                    ..Default::default()
                },
                Vector3::new(120.0, -80.0, 40.0),
                Vector3::new(1.002, 0.998, 1.001),
            )
            .expect("valid"), // ok: test
        };
        let maps = InverseMaps::of(&probe);
        let (g, m_true, _) = station(40.0, 70.0, 130.0);
        let m = probe.magnetometer.raw_from_true(&m_true);
        let names = [
            "accelerometer.bias_x",
            "accelerometer.bias_y",
            "accelerometer.bias_z",
        ]
        .into_iter()
        .chain([
            "magnetometer.bias_x",
            "magnetometer.bias_y",
            "magnetometer.bias_z",
        ]);
        let params: Vec<_> = names
            .map(|n| CalibrationParameter::parse(n).expect("name")) // ok: test
            .collect();
        let by_parameter = parameter_rates(&maps, &params, &g, &m, 0.3);
        let by_reading = reading_rates(&maps, &g, &m, 0.3);
        for (p, r) in by_parameter.iter().zip(&by_reading) {
            assert!((p.inclination + r.inclination).abs() < 1e-7, "{p:?} {r:?}");
            assert!((p.azimuth + r.azimuth).abs() < 1e-7, "{p:?} {r:?}");
            assert!((p.direction + r.direction).norm() < 1e-7, "{p:?} {r:?}");
        }
    }
}
