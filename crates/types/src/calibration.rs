//! The calibration file's content as plain values (docs/reference/formats.md#calibration-file):
//! what the codec reads and writes, and what the solver builds its sensor model from.
//! Angles in radians, accelerations in g, fields in nT.

/// A calibration file: both triads of the probe.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CalibrationSpec {
    /// The fluxgates.
    pub magnetometer: TriadSpec,
    /// The accelerometers.
    pub accelerometer: TriadSpec,
    /// How well the stand run determined the model, when the file says
    /// (docs/model.md#the-probes-own-uncertainty): files written before it was kept have none.
    pub uncertainty: Option<CalibrationUncertainty>,
}

/// The fit's parameter covariance (the calibration file's `[uncertainty]` section): the
/// parameters of the inverse maps `g = T (raw − bias)` and `m = M (raw − bias)` (g and nT),
/// their values at the solution and their covariance, and the stand run it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationUncertainty {
    /// `accelerometer.T01`, `magnetometer.bias_z`, ...: `T`/`M` entries by row and column.
    pub parameters: Vec<String>,
    /// The parameters' values at the solution.
    pub values: Vec<f64>,
    /// Their covariance, row by row (units of the parameters squared).
    pub covariance: Vec<Vec<f64>>,
    /// Stills the fit used.
    pub stills: usize,
    /// RMS residuals left by the fit: |g| − G (g), |m| − B (nT), dip (radians).
    pub residual_rms: [f64; 3],
}

impl CalibrationUncertainty {
    /// The most parameters a section may name (both triads' full maps and biases: 24).
    pub const MAX_PARAMETERS: usize = 24;
}

/// One triad: `raw = scale ⊙ (axes · true) + bias` (docs/model.md#sensor-model-and-calibration).
#[derive(Debug, Clone, PartialEq)]
pub struct TriadSpec {
    /// The sensitivity axes as rows, in body coordinates (the `axes` form); `None` with no
    /// mounting either: the body axes themselves.
    pub axes: Option<[[f64; 3]; 3]>,
    /// The paper's mounting and error angles: given in the file, or (when written) the
    /// angles equivalent to `axes`, kept beside them as a comment.
    pub mounting: Option<Mounting>,
    /// Per-axis bias, in the triad's unit (g or nT).
    pub bias: [f64; 3],
    /// Per-axis scale factor.
    pub scale: [f64; 3],
}

impl Default for TriadSpec {
    /// The ideal triad: body axes, no bias, unit scale.
    fn default() -> Self {
        Self {
            axes: None,
            mounting: None,
            bias: [0.0; 3],
            scale: [1.0; 3],
        }
    }
}

/// Where a triad's mounting angles come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mounting {
    /// The angles define the triad (read from a file, or the model was built from them).
    Given(MountingAngles),
    /// The angles that give the same axes as the matrix beside them (the design tilt and
    /// its error are not separable there): a note for the reader, not a definition.
    FromAxes(MountingAngles),
}

/// The paper's mounting angles of the three fluxgates, radians
/// (docs/model.md#tilted-fluxgates): `beta1`, `beta2` the design tilts of Fx and Fy, the
/// `delta_` angles their errors in and out of those planes, `lambda`, `epsilon` the tilt
/// of Fz about x and about y.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(missing_docs)] // the paper's symbols, named in the type's doc
pub struct MountingAngles {
    pub beta1: f64,
    pub delta_beta1: f64,
    pub delta_x: f64,
    pub beta2: f64,
    pub delta_beta2: f64,
    pub delta_y: f64,
    pub lambda: f64,
    pub epsilon: f64,
}

impl MountingAngles {
    /// The values with the names the calibration file gives them, in the file's order.
    pub fn named(&self) -> [(&'static str, f64); 8] {
        [
            ("beta1", self.beta1),
            ("delta_beta1", self.delta_beta1),
            ("delta_x", self.delta_x),
            ("beta2", self.beta2),
            ("delta_beta2", self.delta_beta2),
            ("delta_y", self.delta_y),
            ("lambda", self.lambda),
            ("epsilon", self.epsilon),
        ]
    }
}
