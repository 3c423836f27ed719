use thiserror::Error;

/// A station list that cannot be turned into a trajectory. `row` is the station's index in
/// the list as given (0-based): [`SurveyError::row`] lets a caller name the line of its
/// file, so the message itself does not repeat it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SurveyError {
    #[error("{column} is not a finite number")]
    NonFinite { row: usize, column: &'static str },
    #[error("inclination {value}° is outside [0, 180]")]
    Inclination { row: usize, value: f64 },
    #[error("azimuth {value}° is outside [0, 360]")]
    Azimuth { row: usize, value: f64 },
    #[error("MD {md} does not increase (previous station at {previous})")]
    MdNotIncreasing { row: usize, md: f64, previous: f64 },
    #[error(
        "the hole turns through 180° between MD {md_from} and {md_to}: minimum curvature is undefined for a reversal"
    )]
    Reversal {
        row: usize,
        md_from: f64,
        md_to: f64,
    },
    #[error("the tie-in MD {tie_in} is below the first station's MD {first}")]
    TieInBelowFirstStation { tie_in: f64, first: f64 },
    #[error("MD {md} is outside the trajectory ({first} to {last})")]
    OutsideTrajectory { md: f64, first: f64, last: f64 },
    #[error("the station columns differ in length (md {md}, inc {inc}, azi {azi})")]
    ColumnLengths { md: usize, inc: usize, azi: usize },
    #[error("no stations")]
    Empty,
    #[error("the step must be a positive length, not {0}")]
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
