//! The plain types that pass between the boresight crates, with no maths behind them: a
//! reader produces [`Sample`]s without knowing any sensor model, the station finder averages
//! them, and the solver applies the model. Plain arrays, so that a log reader needs no
//! linear-algebra crate (the maths crates turn them into `nalgebra::Vector3` where they
//! compute).
//!
//! ```
//! use boresight_types::Units;
//!
//! // A survey's MDs in feet, taken to metres along the one conversion path.
//! let to_m = Units::Ft.factor_to(Units::M);
//! assert!((1000.0 * to_m - 304.8).abs() < 1e-9);
//! assert_eq!(Units::Ft.dls_course(), 100.0);
//! ```

#![warn(missing_docs)]

pub mod angle;
pub mod calibration;
mod share;

pub use share::Share;

/// The probe's readings at one instant, in the tool's units: accelerations in g (gravity
/// convention: +1 g on an axis pointing down), fields in nT, depth in m. Raw: the sensor
/// model has not been applied yet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Nanoseconds on the log's clock.
    pub t_ns: i64,
    /// Accelerometer x, y, z (g).
    pub accel: [f64; 3],
    /// Fluxgate x, y, z (nT).
    pub mag: [f64; 3],
    /// Measured depth, when the log has it (a stand run has none).
    pub md: Option<f64>,
    /// Probe temperature, °C, when the log has it.
    pub temp: Option<f64>,
}

/// One station's averaged raw readings, as `boresight solve` reads them and `process
/// --stations-out` writes them: accelerations in g, fields in nT, the sensor model not yet
/// applied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationReading {
    /// Measured depth, in the run's length unit.
    pub md: f64,
    /// Accelerometer x, y, z (g).
    pub accel: [f64; 3],
    /// Fluxgate x, y, z (nT).
    pub mag: [f64; 3],
    /// Probe temperature, °C, when known.
    pub temp: Option<f64>,
}

/// Standard gravity, m/s² per g: ROS 2 logs carry accelerations in m/s².
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Metres per international foot: logs record MD in metres; `Units::Ft` reports feet.
pub const M_PER_FT: f64 = 0.3048;

/// Metres per inch: hole diameters are given in inches.
pub const M_PER_IN: f64 = 0.0254;

/// The length unit of depths and positions in a survey and its outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Units {
    /// Metres (the default; logs record MD in metres).
    #[default]
    M,
    /// International feet (0.3048 m).
    Ft,
}

impl Units {
    /// The course length DLS is quoted per: 30 m or 100 ft.
    pub fn dls_course(self) -> f64 {
        match self {
            Units::M => 30.0,
            Units::Ft => 100.0,
        }
    }

    /// The unit's symbol, as written in files and metadata.
    pub fn name(self) -> &'static str {
        match self {
            Units::M => "m",
            Units::Ft => "ft",
        }
    }

    /// Factor from metres (a log's depth unit) to this unit.
    pub fn per_metre(self) -> f64 {
        match self {
            Units::M => 1.0,
            Units::Ft => 1.0 / M_PER_FT,
        }
    }

    /// The factor a length in this unit is multiplied by to be in `to`: the one
    /// conversion path of depths and positions between units (a survey's MDs and its slot
    /// convert together through it).
    pub fn factor_to(self, to: Units) -> f64 {
        to.per_metre() / self.per_metre()
    }

    /// The unit of a symbol as files write it (`m`, `ft`, any case; `f`, `feet`, `metres`).
    pub fn from_symbol(symbol: &str) -> Option<Units> {
        match symbol.trim().to_ascii_lowercase().as_str() {
            "m" | "metre" | "metres" | "meter" | "meters" => Some(Units::M),
            "ft" | "f" | "feet" | "foot" => Some(Units::Ft),
            _ => None,
        }
    }
}

/// A number in a message, in the shortest form that says it: as `{}` prints it, but in
/// exponent form where that would run to many digits (`1e300`, not 301 of them; `2.5e-9`).
/// A precision (`{:.3}`) applies to the plain form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shortest(pub f64);

impl std::fmt::Display for Shortest {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = self.0;
        if x.is_finite() && x != 0.0 && !(1e-4..1e15).contains(&x.abs()) {
            write!(f, "{x:e}")
        } else if let Some(p) = f.precision() {
            write!(f, "{x:.p$}")
        } else {
            write!(f, "{x}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(Shortest(1e300).to_string(), "1e300");
        assert_eq!(format!("{:.3}", Shortest(-1.5e300)), "-1.5e300");
        assert_eq!(Shortest(2.5e-9).to_string(), "2.5e-9");
        assert_eq!(Shortest(1234.5).to_string(), "1234.5");
        assert_eq!(format!("{:.3}", Shortest(1234.5)), "1234.500");
        assert_eq!(Shortest(0.0).to_string(), "0");
        assert_eq!(Shortest(f64::NAN).to_string(), "NaN");
        assert_eq!(Shortest(f64::INFINITY).to_string(), "inf");
    }
}
