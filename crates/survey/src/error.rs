use boresight_types::Shortest;
use thiserror::Error;

/// A station list that cannot be turned into a trajectory. `row` is the station's index in
/// the list as given (0-based): [`SurveyError::row`] lets a caller name the line of its
/// file, so the message itself does not repeat it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SurveyError {
    #[error("{column} is not a finite number")]
    /// A number that is NaN or infinite.
    NonFinite {
        /// The input row.
        row: usize,
        /// The column.
        column: &'static str,
    },
    #[error("inclination {}° is outside [0, 180]", Shortest(*value))]
    /// An inclination outside [0, π].
    Inclination {
        /// The input row.
        row: usize,
        /// The value, rad.
        value: f64,
    },
    #[error("azimuth {}° is outside [0, 360]", Shortest(*value))]
    /// An azimuth outside [0, 2π].
    Azimuth {
        /// The input row.
        row: usize,
        /// The value, rad.
        value: f64,
    },
    #[error("MD {} does not increase (previous station at {})", Shortest(*md), Shortest(*previous))]
    /// An MD that does not increase from the row before.
    MdNotIncreasing {
        /// The input row.
        row: usize,
        /// Its MD.
        md: f64,
        /// The MD before it.
        previous: f64,
    },
    #[error(
        "the hole turns through 180° between MD {} and {}: minimum curvature is undefined for a reversal", Shortest(*md_from), Shortest(*md_to)
    )]
    /// A turn of 180° within one interval: no arc joins the stations.
    Reversal {
        /// The input row that ends the interval.
        row: usize,
        /// The interval's first MD.
        md_from: f64,
        /// Its last MD.
        md_to: f64,
    },
    #[error("the tie-in MD {} is below the first station's MD {}", Shortest(*tie_in), Shortest(*first))]
    /// A tie-in below the first station.
    TieInBelowFirstStation {
        /// The tie-in's MD.
        tie_in: f64,
        /// The first station's MD.
        first: f64,
    },
    #[error("MD {} is outside the trajectory ({} to {})", Shortest(*md), Shortest(*first), Shortest(*last))]
    /// An MD outside the trajectory.
    OutsideTrajectory {
        /// The MD asked for.
        md: f64,
        /// The first MD.
        first: f64,
        /// The last MD.
        last: f64,
    },
    #[error("the station columns differ in length (md {md}, inc {inc}, azi {azi})")]
    /// Columns of different lengths.
    ColumnLengths {
        /// MDs.
        md: usize,
        /// Inclinations.
        inc: usize,
        /// Azimuths.
        azi: usize,
    },
    #[error("no stations")]
    /// No stations.
    Empty,
    #[error("the step must be a positive length, not {0}")]
    /// A step that is not a positive, finite length.
    Step(f64),
}

impl SurveyError {
    /// The index of the station at fault, when one is.
    pub fn row(&self) -> Option<usize> {
        match self {
            SurveyError::NonFinite { row, .. }
            | SurveyError::Inclination { row, .. }
            | SurveyError::Azimuth { row, .. }
            | SurveyError::MdNotIncreasing { row, .. }
            | SurveyError::Reversal { row, .. } => Some(*row),
            _ => None,
        }
    }
}
