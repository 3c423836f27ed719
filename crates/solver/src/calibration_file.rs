//! The calibration file (interface.md, "Calibration file"): TOML, degrees, g and nT.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;
use thiserror::Error;

use crate::{ModelError, MountingAngles, ProbeModel, TriadModel};

/// A calibration file that cannot be used; always names the file.
#[derive(Debug, Error)]
pub enum CalibrationFileError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// Syntax, an unknown key, a wrong type: toml's message names the key, line and column.
    #[error("{path}: {message}")]
    Toml { path: PathBuf, message: String },
    #[error("{path}: {source}")]
    Model { path: PathBuf, source: ModelError },
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileLayout {
    magnetometer: Option<TriadSection>,
    accelerometer: Option<TriadSection>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct TriadSection {
    beta1: Option<f64>,
    delta_beta1: Option<f64>,
    delta_x: Option<f64>,
    beta2: Option<f64>,
    delta_beta2: Option<f64>,
    delta_y: Option<f64>,
    lambda: Option<f64>,
    epsilon: Option<f64>,
    axes: Option<[[f64; 3]; 3]>,
    bias: Option<[f64; 3]>,
    scale: Option<[f64; 3]>,
}

impl TriadSection {
    fn has_angles(&self) -> bool {
        [
            self.beta1,
            self.delta_beta1,
            self.delta_x,
            self.beta2,
            self.delta_beta2,
            self.delta_y,
            self.lambda,
            self.epsilon,
        ]
        .iter()
        .any(Option::is_some)
    }

    fn into_model(self, key: &str) -> Result<TriadModel, ModelError> {
        let bias = Vector3::from(self.bias.unwrap_or([0.0; 3]));
        let scale = Vector3::from(self.scale.unwrap_or([1.0; 3]));
        match (self.has_angles(), self.axes) {
            (true, Some(_)) => Err(ModelError::AnglesAndAxes {
                section: key.to_string(),
            }),
            (false, Some(rows)) => {
                let axes = Matrix3::from_fn(|r, c| rows[r][c]);
                TriadModel::new(key, axes, bias, scale)
            }
            (true, None) => {
                let rad = |v: Option<f64>| v.unwrap_or(0.0).to_radians();
                let mounting = MountingAngles {
                    beta1: rad(self.beta1),
                    delta_beta1: rad(self.delta_beta1),
                    delta_x: rad(self.delta_x),
                    beta2: rad(self.beta2),
                    delta_beta2: rad(self.delta_beta2),
                    delta_y: rad(self.delta_y),
                    lambda: rad(self.lambda),
                    epsilon: rad(self.epsilon),
                };
                TriadModel::from_mounting(key, mounting, bias, scale)
            }
            (false, None) => TriadModel::new(key, Matrix3::identity(), bias, scale),
        }
    }
}

impl ProbeModel {
    /// Reads a calibration file.
    pub fn load(path: &Path) -> Result<Self, CalibrationFileError> {
        let text = std::fs::read_to_string(path).map_err(|source| CalibrationFileError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_toml(&text, path)
    }

    /// Parses the text of a calibration file; `origin` names it in errors.
    pub fn from_toml(text: &str, origin: &Path) -> Result<Self, CalibrationFileError> {
        let layout: FileLayout = toml::from_str(text).map_err(|e| CalibrationFileError::Toml {
            path: origin.to_path_buf(),
            message: one_line(&e, text),
        })?;
        let model = |section: Option<TriadSection>, key: &str| {
            section
                .unwrap_or_default()
                .into_model(key)
                .map_err(|source| CalibrationFileError::Model {
                    path: origin.to_path_buf(),
                    source,
                })
        };
        Ok(Self {
            magnetometer: model(layout.magnetometer, "magnetometer")?,
            accelerometer: model(layout.accelerometer, "accelerometer")?,
        })
    }

    /// The calibration file in the `axes` form (what `calibrate` writes). When a triad was
    /// built from the paper's angles, they are kept beside it as comments. Numbers are
    /// written in the shortest form that reads back to the same f64.
    pub fn to_toml(&self) -> String {
        let mut out = String::from(
            "# boresight probe model: raw = scale * (axes . true) + bias; accelerations in g, fields in nT\n",
        );
        for (name, unit, triad) in [
            ("magnetometer", "nT", &self.magnetometer),
            ("accelerometer", "g", &self.accelerometer),
        ] {
            let _ = writeln!(out, "\n[{name}]");
            match triad.mounting() {
                Some(m) => {
                    let _ = writeln!(out, "# from the paper's mounting angles (degrees):");
                    for (key, value) in m.named() {
                        let _ = writeln!(out, "# {key} = {:?}", value.to_degrees());
                    }
                }
                None if name == "magnetometer" && triad.axes() != &Matrix3::identity() => {
                    // Every unit row has the paper's form: the same axes as its angles
                    // (β holds the design tilt and its error together).
                    let m = MountingAngles::from_axes(triad.axes());
                    let _ = writeln!(out, "# the same axes as the paper's angles (degrees):");
                    for (key, value) in m.named() {
                        let _ = writeln!(out, "# {key} = {:.6}", value.to_degrees());
                    }
                }
                None => {}
            }
            let a = triad.axes();
            let _ = writeln!(out, "axes = [");
            for r in 0..3 {
                let _ = writeln!(
                    out,
                    "    [{:?}, {:?}, {:?}],",
                    a[(r, 0)],
                    a[(r, 1)],
                    a[(r, 2)]
                );
            }
            let _ = writeln!(out, "]");
            let b = triad.bias();
            let _ = writeln!(out, "bias = [{:?}, {:?}, {:?}] # {unit}", b.x, b.y, b.z);
            let s = triad.scale();
            let _ = writeln!(out, "scale = [{:?}, {:?}, {:?}]", s.x, s.y, s.z);
        }
        out
    }
}

/// toml's messages span several lines (a snippet of the file); keep the first line and the
/// explanation, so that the CLI prints one line.
fn one_line(e: &toml::de::Error, text: &str) -> String {
    let message = e.message().trim().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let before = text.get(..span.start).unwrap_or(text);
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            format!("line {line}, column {column}: {message}")
        }
        None => message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const INTERFACE_EXAMPLE: &str = r#"
[magnetometer]
beta1 = 25.0
delta_beta1 = 0.35
delta_x = -0.2
beta2 = 25.0
delta_beta2 = -0.25
delta_y = 0.15
lambda = 0.3
epsilon = -0.2
bias = [120.0, -80.0, 40.0]     # nT
scale = [1.002, 0.998, 1.001]

[accelerometer]
bias = [0.0015, -0.001, 0.0005] # g
scale = [1.001, 0.999, 1.0005]
"#;

    fn origin() -> &'static Path {
        Path::new("probe.toml")
    }

    #[test]
    fn reads_the_interface_example() {
        let p = ProbeModel::from_toml(INTERFACE_EXAMPLE, origin()).expect("valid"); // ok: test
        // The axes rows printed in shared/vectors/tilted_fluxgates.csv for these angles.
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
        assert_eq!(p.accelerometer.scale(), &Vector3::new(1.001, 0.999, 1.0005));
    }

    #[test]
    fn round_trips_through_the_axes_form() {
        let p = ProbeModel::from_toml(INTERFACE_EXAMPLE, origin()).expect("valid"); // ok: test
        let text = p.to_toml();
        let q = ProbeModel::from_toml(&text, origin()).expect("own output reads back"); // ok: test
        assert_eq!(p.magnetometer.axes(), q.magnetometer.axes());
        assert_eq!(p.magnetometer.bias(), q.magnetometer.bias());
        assert_eq!(p.magnetometer.scale(), q.magnetometer.scale());
        assert_eq!(p.accelerometer, q.accelerometer);
    }

    #[test]
    fn empty_file_is_the_ideal_probe() {
        assert_eq!(
            ProbeModel::from_toml("", origin()).expect("valid"), // ok: test
            ProbeModel::ideal()
        );
    }

    fn error_of(text: &str) -> String {
        ProbeModel::from_toml(text, origin())
            .expect_err("must be refused")
            .to_string()
    }

    #[test]
    fn bad_files_name_the_file_and_key() {
        let e = error_of("[magnetometer]\nbeta3 = 1.0\n");
        assert!(
            e.starts_with("probe.toml: line 2, column 1: ") && e.contains("beta3"),
            "{e}"
        );
        let e = error_of("[gyro]\n");
        assert!(e.contains("gyro"), "{e}");
        let e = error_of("[magnetometer]\nbias = [1.0, nan, 0.0]\n");
        assert_eq!(e, "probe.toml: magnetometer.bias is not a finite number");
        let e = error_of("[accelerometer]\nscale = [1.0, 0.0, 1.0]\n");
        assert!(e.contains("accelerometer.scale[1]"), "{e}");
        let e = error_of("[magnetometer]\naxes = [[1,0,0],[1,0,0],[0,0,1]]\n");
        assert!(
            e.contains("magnetometer.axes") && e.contains("ill-conditioned"),
            "{e}"
        );
        let e = error_of("[magnetometer]\nbeta1 = 20.0\naxes = [[1,0,0],[0,1,0],[0,0,1]]\n");
        assert!(e.contains("either"), "{e}");
        let e = error_of("[magnetometer]\nbias = [1.0, 2.0]\n");
        assert!(e.contains("bias") || e.contains("3"), "{e}");
        let e = error_of("[magnetometer]\nbeta1 = \"25\"\n");
        assert!(e.contains("beta1") || e.contains("string"), "{e}");
        let e = error_of("[magnetometer\n");
        assert!(e.starts_with("probe.toml: "), "{e}");
        assert!(!e.contains('\n'), "one line: {e}");
    }
}
