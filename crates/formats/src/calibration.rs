//! The calibration file (docs/reference/formats.md#calibration-file): TOML in degrees, g and
//! nT, read into the plain [`CalibrationSpec`] and written from one. The sensor maths (the
//! axes of the paper's angles) is the solver's.

use std::fmt::Write as _;
use std::path::Path;

use boresight_types::calibration::{CalibrationSpec, Mounting, MountingAngles, TriadSpec};
use serde::Deserialize;

use crate::error::{FormatError, Result};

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
    /// The section as plain values: angles to radians, absent keys at their identity.
    fn into_spec(self) -> TriadSpec {
        let angles = [
            self.beta1,
            self.delta_beta1,
            self.delta_x,
            self.beta2,
            self.delta_beta2,
            self.delta_y,
            self.lambda,
            self.epsilon,
        ];
        let rad = |v: Option<f64>| v.unwrap_or(0.0).to_radians();
        let mounting = angles.iter().any(Option::is_some).then(|| {
            Mounting::Given(MountingAngles {
                beta1: rad(self.beta1),
                delta_beta1: rad(self.delta_beta1),
                delta_x: rad(self.delta_x),
                beta2: rad(self.beta2),
                delta_beta2: rad(self.delta_beta2),
                delta_y: rad(self.delta_y),
                lambda: rad(self.lambda),
                epsilon: rad(self.epsilon),
            })
        });
        TriadSpec {
            axes: self.axes,
            mounting,
            bias: self.bias.unwrap_or([0.0; 3]),
            scale: self.scale.unwrap_or([1.0; 3]),
        }
    }
}

/// Reads a calibration file.
pub fn read_calibration(path: &Path) -> Result<CalibrationSpec> {
    let text = std::fs::read_to_string(path).map_err(|e| FormatError::io(path, e))?;
    calibration_from_toml(&text, path)
}

/// Parses the text of a calibration file; `origin` names it in errors. No I/O: what the
/// fuzz targets call.
pub fn calibration_from_toml(text: &str, origin: &Path) -> Result<CalibrationSpec> {
    let layout: FileLayout =
        toml::from_str(text).map_err(|e| FormatError::invalid(origin, one_line(&e, text)))?;
    Ok(CalibrationSpec {
        magnetometer: layout.magnetometer.unwrap_or_default().into_spec(),
        accelerometer: layout.accelerometer.unwrap_or_default().into_spec(),
    })
}

/// The calibration file of `spec` (what `calibrate` writes): each triad's `axes` (the
/// identity where none are given), with the paper's angles beside them as comments, bias
/// and scale. Numbers are written in the shortest form that reads back to the same f64.
pub fn calibration_toml(spec: &CalibrationSpec) -> String {
    let mut out = String::from(
        "# boresight probe model: raw = scale * (axes . true) + bias; accelerations in g, fields in nT\n",
    );
    for (name, unit, triad) in [
        ("magnetometer", "nT", &spec.magnetometer),
        ("accelerometer", "g", &spec.accelerometer),
    ] {
        let _ = writeln!(out, "\n[{name}]");
        match &triad.mounting {
            Some(Mounting::Given(m)) => {
                let _ = writeln!(out, "# from the paper's mounting angles (degrees):");
                for (key, value) in m.named() {
                    let _ = writeln!(out, "# {key} = {:?}", value.to_degrees());
                }
            }
            Some(Mounting::FromAxes(m)) => {
                // Every unit row has the paper's form: the same axes as its angles (β holds
                // the design tilt and its error together).
                let _ = writeln!(out, "# the same axes as the paper's angles (degrees):");
                for (key, value) in m.named() {
                    let _ = writeln!(out, "# {key} = {:.6}", value.to_degrees());
                }
            }
            None => {}
        }
        let a = triad
            .axes
            .unwrap_or([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        let _ = writeln!(out, "axes = [");
        for row in a {
            let _ = writeln!(out, "    [{:?}, {:?}, {:?}],", row[0], row[1], row[2]);
        }
        let _ = writeln!(out, "]");
        let [bx, by, bz] = triad.bias;
        let _ = writeln!(out, "bias = [{bx:?}, {by:?}, {bz:?}] # {unit}");
        let [sx, sy, sz] = triad.scale;
        let _ = writeln!(out, "scale = [{sx:?}, {sy:?}, {sz:?}]");
    }
    out
}

/// toml's messages span several lines (a snippet of the file); keep the first line and the
/// explanation, so that an error is one line.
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

    const EXAMPLE: &str = r#"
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
    fn reads_the_documented_example() {
        let spec = calibration_from_toml(EXAMPLE, origin()).expect("valid"); // ok: test
        let Some(Mounting::Given(m)) = spec.magnetometer.mounting else {
            panic!("angles expected: {spec:?}");
        };
        assert_eq!(m.beta1, 25f64.to_radians());
        assert_eq!(m.delta_x, (-0.2f64).to_radians());
        assert_eq!(spec.magnetometer.axes, None);
        assert_eq!(spec.magnetometer.bias, [120.0, -80.0, 40.0]);
        assert_eq!(spec.accelerometer.mounting, None);
        assert_eq!(spec.accelerometer.scale, [1.001, 0.999, 1.0005]);
        assert_eq!(
            calibration_from_toml("", origin()).expect("valid"), // ok: test
            CalibrationSpec::default()
        );
    }

    #[test]
    fn written_files_read_back_exactly() {
        let mut spec = calibration_from_toml(EXAMPLE, origin()).expect("valid"); // ok: test
        spec.magnetometer.axes = Some([[0.1, 0.2, 0.3], [1.0 / 3.0, 0.5, 0.6], [0.7, 0.8, 0.9]]);
        let text = calibration_toml(&spec);
        assert!(text.contains("# beta1 = 25.0"), "{text}");
        let back = calibration_from_toml(&text, origin()).expect("reads back"); // ok: test
        // The angles were a comment; the axes, bias and scale are the same bits.
        assert_eq!(back.magnetometer.axes, spec.magnetometer.axes);
        assert_eq!(back.magnetometer.mounting, None);
        assert_eq!(back.magnetometer.bias, spec.magnetometer.bias);
        assert_eq!(
            back.accelerometer.axes,
            Some([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
        );
        assert_eq!(back.accelerometer.scale, spec.accelerometer.scale);
    }

    fn error_of(text: &str) -> String {
        calibration_from_toml(text, origin())
            .expect_err("must be refused")
            .to_string()
    }

    #[test]
    fn bad_files_name_the_file_line_and_key() {
        let e = error_of("[magnetometer]\nbeta3 = 1.0\n");
        assert!(
            e.starts_with("probe.toml: line 2, column 1: ") && e.contains("beta3"),
            "{e}"
        );
        let e = error_of("[gyro]\n");
        assert!(e.contains("gyro"), "{e}");
        let e = error_of("[magnetometer]\nbias = [1.0, 2.0]\n");
        assert!(e.contains("bias") || e.contains('3'), "{e}");
        let e = error_of("[magnetometer]\nbeta1 = \"25\"\n");
        assert!(e.contains("beta1") || e.contains("string"), "{e}");
        let e = error_of("[magnetometer\n");
        assert!(e.starts_with("probe.toml: "), "{e}");
        assert!(!e.contains('\n'), "one line: {e}");
    }
}
