//! What an error model is evaluated on: the survey's stations, and points between them.

/// The stations to evaluate: MD and TVD in metres, inclination and azimuth (in the
/// survey's own north reference) in radians. The first row is the tie-in: its position is
/// known exactly, and errors start at the second.
#[derive(Debug, Clone, Copy)]
pub struct Survey<'a> {
    /// MDs, m.
    pub md: &'a [f64],
    /// Inclinations, rad.
    pub inc: &'a [f64],
    /// Azimuths in the survey's own north, rad.
    pub azi: &'a [f64],
    /// TVDs, m.
    pub tvd: &'a [f64],
    /// The gravity toolface at each station, rad, where the Rev 0-2 sensor terms need
    /// one: the tool's measured toolface, or the borehole's ([`crate::borehole_toolface`],
    /// docs/model.md#the-toolface-of-the-rev-0-2-terms). A model that needs it is refused
    /// on a survey without it.
    pub toolface: Option<&'a [f64]>,
}

impl<'a> Survey<'a> {
    /// A survey of these columns, without a toolface.
    pub fn new(md: &'a [f64], inc: &'a [f64], azi: &'a [f64], tvd: &'a [f64]) -> Self {
        Self {
            md,
            inc,
            azi,
            tvd,
            toolface: None,
        }
    }

    /// The same survey with `toolface` at its stations.
    pub fn with_toolface(self, toolface: &'a [f64]) -> Self {
        Self {
            toolface: Some(toolface),
            ..self
        }
    }
}

/// A point between two stations of the survey (the closest approach of an offset well):
/// in interval `interval` (from that station to the next), at `md`, with the direction
/// and TVD of the minimum-curvature arc there. Its covariance is that of a survey station
/// there: the station above sees its next leg end at the point, and the point's own
/// errors act on the leg from the station above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Virtual {
    /// The interval: from station `interval` to the next.
    pub interval: usize,
    /// The point's MD, m.
    pub md: f64,
    /// Inclination of the arc there, rad.
    pub inc: f64,
    /// Azimuth of the arc there, rad.
    pub azi: f64,
    /// TVD there, m.
    pub tvd: f64,
}
