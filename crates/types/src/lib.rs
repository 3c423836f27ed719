//! The plain types that pass between the boresight crates, with no maths behind them: a
//! reader produces [`Sample`]s without knowing any sensor model, the station finder averages
//! them, and the solver applies the model. Plain arrays, so that a log reader needs no
//! linear-algebra crate (the maths crates turn them into `nalgebra::Vector3` where they
//! compute).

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
    #[default]
    M,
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
}
