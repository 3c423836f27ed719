//! What a log reader hands the station detector: one instant of the probe.

use nalgebra::Vector3;

/// The probe's readings at one instant, in the tool's units: accelerations in g (gravity
/// convention: +1 g on an axis pointing down), fields in nT, depth in m. Raw: the sensor
/// model has not been applied yet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Nanoseconds on the log's clock.
    pub t_ns: i64,
    pub accel: Vector3<f64>,
    pub mag: Vector3<f64>,
    /// Measured depth, when the log has it (a stand run has none).
    pub md: Option<f64>,
    pub temp: Option<f64>,
}
