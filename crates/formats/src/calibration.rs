//! The calibration file (docs/reference/formats.md#calibration-file): TOML in degrees, g and
//! nT, read into the plain [`CalibrationSpec`] and written from one. The sensor maths (the
//! axes of the paper's angles) is the solver's.

use std::fmt::Write as _;
use std::path::Path;

use boresight_types::calibration::{
    CalibrationSpec, CalibrationUncertainty, Mounting, MountingAngles, TriadSpec,
};
use serde::Deserialize;

use crate::error::{FormatError, Result};

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileLayout {
    magnetometer: Option<TriadSection>,
    accelerometer: Option<TriadSection>,
    uncertainty: Option<UncertaintySection>,
}

/// The `[uncertainty]` section: the stand fit's parameter covariance
/// (docs/reference/formats.md#calibration-file).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct UncertaintySection {
    parameters: Vec<String>,
    values: Vec<f64>,
    covariance: Vec<Vec<f64>>,
    stills: usize,
    gravity_rms: f64,
    field_rms: f64,
    dip_rms: f64,
}

impl UncertaintySection {
    /// The section checked (as many values and covariance rows as parameters, finite, the
    /// covariance symmetric with a non-negative diagonal) as plain values; dip to radians.
    fn into_plain(self, origin: &Path) -> Result<CalibrationUncertainty> {
        let bad = |what: String| FormatError::invalid(origin, format!("[uncertainty]: {what}"));
        let n = self.parameters.len();
        if n == 0 || n > CalibrationUncertainty::MAX_PARAMETERS {
            return Err(bad(format!(
                "parameters names {n}; a fit has 1 to {}",
                CalibrationUncertainty::MAX_PARAMETERS
            )));
        }
        if self.values.len() != n {
            return Err(bad(format!(
                "values has {} entries for {n} parameters",
                self.values.len()
            )));
        }
        if self.covariance.len() != n {
            return Err(bad(format!(
                "covariance has {} rows for {n} parameters",
                self.covariance.len()
            )));
        }
        for (i, row) in self.covariance.iter().enumerate() {
            if row.len() != n {
                return Err(bad(format!(
                    "covariance row {} has {} entries for {n} parameters",
                    i + 1,
                    row.len()
                )));
            }
        }
        for (i, name) in self.parameters.iter().enumerate() {
            if self.parameters[..i].contains(name) {
                return Err(bad(format!("parameter {name} is named twice")));
            }
            let value = self.values[i];
            if !value.is_finite() {
                return Err(bad(format!("the value of {name} is {value}")));
            }
            let variance = self.covariance[i][i];
            if !variance.is_finite() || variance < 0.0 {
                return Err(bad(format!("the variance of {name} is {variance}")));
            }
            for (j, other) in self.parameters.iter().enumerate().take(i) {
                let (a, b) = (self.covariance[i][j], self.covariance[j][i]);
                let scale = (variance * self.covariance[j][j]).sqrt();
                if !a.is_finite() || (a - b).abs() > 1e-9 * scale.max(f64::MIN_POSITIVE) {
                    return Err(bad(format!(
                        "the covariance of {name} and {other} is {a} one way and {b} the other"
                    )));
                }
            }
        }
        let residual_rms = [self.gravity_rms, self.field_rms, self.dip_rms.to_radians()];
        if let Some(r) = residual_rms.iter().find(|r| !r.is_finite() || **r < 0.0) {
            return Err(bad(format!("a residual is {r}")));
        }
        Ok(CalibrationUncertainty {
            parameters: self.parameters,
            values: self.values,
            covariance: self.covariance,
            stills: self.stills,
            residual_rms,
        })
    }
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
        uncertainty: layout
            .uncertainty
            .map(|u| u.into_plain(origin))
            .transpose()?,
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
    if let Some(u) = &spec.uncertainty {
        write_uncertainty(&mut out, u);
    }
    out
}

/// The `[uncertainty]` section, every number in the form that reads back to the same f64.
fn write_uncertainty(out: &mut String, u: &CalibrationUncertainty) {
    let _ = writeln!(
        out,
        "\n# How well the stand run determined the model (docs/model.md#the-probes-own-uncertainty):\n\
         # the parameters of the inverse maps g = T (raw - bias), m = M (raw - bias) in g and nT,\n\
         # their values and covariance, scaled by the stand's residual scatter.\n[uncertainty]"
    );
    let list = |values: &mut dyn Iterator<Item = String>| values.collect::<Vec<_>>().join(", ");
    let names = list(&mut u.parameters.iter().map(|p| format!("{p:?}")));
    let _ = writeln!(out, "parameters = [{names}]");
    let _ = writeln!(
        out,
        "values = [{}]",
        list(&mut u.values.iter().map(|v| format!("{v:?}")))
    );
    let _ = writeln!(out, "covariance = [");
    for row in &u.covariance {
        let _ = writeln!(
            out,
            "    [{}],",
            list(&mut row.iter().map(|v| format!("{v:?}")))
        );
    }
    let _ = writeln!(out, "]");
    let [g, b, dip] = u.residual_rms;
    let _ = writeln!(out, "stills = {}", u.stills);
    let _ = writeln!(out, "gravity_rms = {g:?} # g");
    let _ = writeln!(out, "field_rms = {b:?} # nT");
    let _ = writeln!(out, "dip_rms = {:?} # degrees", dip.to_degrees());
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

    fn with_uncertainty() -> CalibrationSpec {
        let mut spec = calibration_from_toml(EXAMPLE, origin()).expect("valid"); // ok: test
        spec.uncertainty = Some(CalibrationUncertainty {
            parameters: vec!["accelerometer.T00".into(), "magnetometer.bias_z".into()],
            values: vec![1.0 / 1.001, 40.000000000000014],
            covariance: vec![vec![1e-10 / 3.0, -2.5e-9], vec![-2.5e-9, 0.7]],
            stills: 72,
            residual_rms: [1.2e-5, 4.9, 1.1e-4],
        });
        spec
    }

    #[test]
    fn the_uncertainty_section_reads_back_exactly() {
        let spec = with_uncertainty();
        let text = calibration_toml(&spec);
        assert!(text.contains("[uncertainty]"), "{text}");
        let back = calibration_from_toml(&text, origin()).expect("reads back"); // ok: test
        let a = spec.uncertainty.expect("set"); // ok: test
        let b = back.uncertainty.expect("read"); // ok: test
        assert_eq!(a.parameters, b.parameters);
        assert_eq!(a.values, b.values);
        assert_eq!(a.covariance, b.covariance);
        assert_eq!(a.stills, b.stills);
        assert_eq!(a.residual_rms[..2], b.residual_rms[..2]);
        // The dip is written in degrees: back within a rounding of the conversion.
        assert!((a.residual_rms[2] - b.residual_rms[2]).abs() < 1e-18);
        // A file without the section still reads, and has none.
        let plain = calibration_from_toml(EXAMPLE, origin()).expect("valid"); // ok: test
        assert_eq!(plain.uncertainty, None);
    }

    #[test]
    fn a_damaged_uncertainty_section_is_refused_naming_what() {
        let text = calibration_toml(&with_uncertainty());
        for (from, to, says) in [
            (
                "[-2.5e-9, 0.7]",
                "[-2.5e-9]",
                "covariance row 2 has 1 entries",
            ),
            ("[-2.5e-9, 0.7]", "[-2.6e-9, 0.7]", "one way"),
            (
                "[-2.5e-9, 0.7]",
                "[-2.5e-9, -0.7]",
                "variance of magnetometer.bias_z",
            ),
            ("values = [", "values = [1.0, ", "values has 3 entries"),
            (
                "\"magnetometer.bias_z\"",
                "\"accelerometer.T00\"",
                "named twice",
            ),
        ] {
            let bad = text.replacen(from, to, 1);
            assert_ne!(bad, text, "{from}");
            let e = error_of(&bad);
            assert!(
                e.starts_with("probe.toml: [uncertainty]: ") && e.contains(says),
                "{e}"
            );
        }
    }
}
