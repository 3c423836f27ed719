use thiserror::Error;

/// A sensor model that cannot be used. `key` names the parameter as the calibration file
/// spells it (`magnetometer.bias`, `accelerometer.axes`, ...).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// NaN or infinite parameter.
    #[error("{key} is not a finite number")]
    NonFinite {
        /// The parameter, as the calibration file names it.
        key: String,
    },
    /// A scale factor of zero would divide the reading by zero.
    #[error("{key}[{axis}] is zero: a scale factor must be non-zero")]
    ZeroScale {
        /// The parameter.
        key: String,
        /// The axis (0 x, 1 y, 2 z).
        axis: usize,
    },
    /// The sensitivity axes are (nearly) linearly dependent: S⁻¹ would amplify noise.
    #[error(
        "{key} is singular or ill-conditioned (condition number {condition:.3e}, at most {limit:.0e} allowed)"
    )]
    IllConditioned {
        /// The parameter.
        key: String,
        /// The matrix's condition number.
        condition: f64,
        /// The largest allowed.
        limit: f64,
    },
    /// Both the paper's angles and an explicit axes matrix were given.
    #[error("{section}: give either the mounting angles or `axes`, not both")]
    AnglesAndAxes {
        /// The calibration file's section.
        section: String,
    },
    /// The paper's eq. 10 divides by the diagonal of S.
    #[error(
        "{key}: the paper's eq. 10 divides by the diagonal of the axes matrix, and element [{index}][{index}] is {value}"
    )]
    Eq10Diagonal {
        /// The parameter.
        key: String,
        /// The diagonal element's index.
        index: usize,
        /// Its value.
        value: f64,
    },
}
