//! The probe model from the calibration file's plain values and back
//! (docs/reference/formats.md#calibration-file). Reading and writing the TOML is the codecs'
//! (`boresight-formats`); this is the sensor maths of it: the axes from the paper's angles,
//! and the angles equivalent to a matrix.

use boresight_types::calibration::{CalibrationSpec, Mounting, TriadSpec};
use nalgebra::{Matrix3, Vector3};

use crate::sensor::mounting_from_axes;
use crate::{ModelError, ProbeModel, TriadModel};

impl ProbeModel {
    /// The probe a calibration file describes; `Err` names the parameter at fault as the
    /// file spells it (`magnetometer.bias`, ...).
    pub fn from_spec(spec: &CalibrationSpec) -> Result<Self, ModelError> {
        Ok(Self {
            magnetometer: triad(&spec.magnetometer, "magnetometer")?,
            accelerometer: triad(&spec.accelerometer, "accelerometer")?,
        })
    }

    /// The calibration file of this probe in the `axes` form (what `calibrate` writes).
    /// When a triad was built from the paper's angles they go beside the axes; a non-identity
    /// magnetometer gets the equivalent angles (every unit row has the paper's form).
    pub fn to_spec(&self) -> CalibrationSpec {
        let spec = |triad: &TriadModel, magnetometer: bool| {
            let mounting = match triad.mounting() {
                Some(m) => Some(Mounting::Given(*m)),
                None if magnetometer && triad.axes() != &Matrix3::identity() => {
                    Some(Mounting::FromAxes(mounting_from_axes(triad.axes())))
                }
                None => None,
            };
            let a = triad.axes();
            TriadSpec {
                axes: Some(std::array::from_fn(|r| std::array::from_fn(|c| a[(r, c)]))),
                mounting,
                bias: (*triad.bias()).into(),
                scale: (*triad.scale()).into(),
            }
        };
        CalibrationSpec {
            magnetometer: spec(&self.magnetometer, true),
            accelerometer: spec(&self.accelerometer, false),
            uncertainty: None,
        }
    }
}

fn triad(spec: &TriadSpec, key: &str) -> Result<TriadModel, ModelError> {
    let bias = Vector3::from(spec.bias);
    let scale = Vector3::from(spec.scale);
    match (spec.mounting, spec.axes) {
        (Some(Mounting::Given(_)), Some(_)) => Err(ModelError::AnglesAndAxes {
            section: key.to_string(),
        }),
        (Some(Mounting::Given(m)), None) => TriadModel::from_mounting(key, m, bias, scale),
        // Angles noted beside a matrix describe it; the matrix defines the triad.
        (_, Some(rows)) => TriadModel::new(key, Matrix3::from_fn(|r, c| rows[r][c]), bias, scale),
        (_, None) => TriadModel::new(key, Matrix3::identity(), bias, scale),
    }
}

#[cfg(test)]
mod tests {
    use boresight_types::calibration::MountingAngles;

    use super::*;

    fn tilted() -> CalibrationSpec {
        let d = f64::to_radians;
        CalibrationSpec {
            magnetometer: TriadSpec {
                axes: None,
                mounting: Some(Mounting::Given(MountingAngles {
                    beta1: d(25.0),
                    delta_beta1: d(0.35),
                    delta_x: d(-0.2),
                    beta2: d(25.0),
                    delta_beta2: d(-0.25),
                    delta_y: d(0.15),
                    lambda: d(0.3),
                    epsilon: d(-0.2),
                })),
                bias: [120.0, -80.0, 40.0],
                scale: [1.002, 0.998, 1.001],
            },
            accelerometer: TriadSpec {
                bias: [0.0015, -0.001, 0.0005],
                scale: [1.001, 0.999, 1.0005],
                ..TriadSpec::default()
            },
            uncertainty: None,
        }
    }

    #[test]
    fn the_paper_angles_give_the_published_axes() {
        let p = ProbeModel::from_spec(&tilted()).expect("valid"); // ok: test
        // The axes rows printed in fixtures/vectors/tilted_fluxgates.csv for these angles.
        let expected = Matrix3::new(
            0.903703759663,
            -0.003154534026,
            -0.428146661421,
            -0.002377510554,
            0.908140061669,
            0.418659737537,
            -0.003490603566,
            -0.005235963831,
            0.999980199989,
        );
        assert!((p.magnetometer.axes() - expected).abs().max() < 5e-13);
        assert_eq!(p.magnetometer.bias(), &Vector3::new(120.0, -80.0, 40.0));
        assert_eq!(p.accelerometer.axes(), &Matrix3::identity());
    }

    #[test]
    fn the_spec_round_trips_through_the_axes_form() {
        let p = ProbeModel::from_spec(&tilted()).expect("valid"); // ok: test
        let mut written = p.to_spec();
        assert!(matches!(
            written.magnetometer.mounting,
            Some(Mounting::Given(_))
        ));
        // What a reader of the written file sees: the axes, the angles only as a comment.
        written.magnetometer.mounting = None;
        let q = ProbeModel::from_spec(&written).expect("own output reads back"); // ok: test
        assert_eq!(p.magnetometer.axes(), q.magnetometer.axes());
        assert_eq!(p.accelerometer, q.accelerometer);
        assert_eq!(
            ProbeModel::from_spec(&CalibrationSpec::default()),
            Ok(ProbeModel::ideal())
        );
    }

    #[test]
    fn bad_values_name_the_key() {
        let mut spec = tilted();
        spec.magnetometer.axes = Some([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        let e = ProbeModel::from_spec(&spec).expect_err("both").to_string(); // ok: test
        assert!(e.contains("either"), "{e}");
        let mut spec = tilted();
        spec.magnetometer.bias[1] = f64::NAN;
        let e = ProbeModel::from_spec(&spec).expect_err("nan").to_string(); // ok: test
        assert_eq!(e, "magnetometer.bias is not a finite number");
        let mut spec = tilted();
        spec.accelerometer.scale[1] = 0.0;
        let e = ProbeModel::from_spec(&spec).expect_err("zero").to_string(); // ok: test
        assert!(e.contains("accelerometer.scale[1]"), "{e}");
        let mut spec = CalibrationSpec::default();
        spec.magnetometer.axes = Some([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        let e = ProbeModel::from_spec(&spec)
            .expect_err("singular")
            .to_string(); // ok: test
        assert!(
            e.contains("magnetometer.axes") && e.contains("ill-conditioned"),
            "{e}"
        );
    }
}
