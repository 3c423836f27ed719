//! What can go wrong reading a model or evaluating it: each error names the file, the term
//! and the formula (or the station) at fault.

use thiserror::Error;

/// A model file that cannot be used.
#[derive(Debug, Error)]
pub enum ModelError {
    #[error("{file}: cannot read: {message}")]
    Read { file: String, message: String },
    #[error("{file}: not an error-model file: {message}")]
    Json { file: String, message: String },
    #[error("no bundled error model '{name}' (bundled: {})", known.join(", "))]
    UnknownModel { name: String, known: Vec<String> },
    #[error(
        "{file}: library '{id}' is not bundled and is not at library/<namespace>/<name>.json above the model"
    )]
    UnknownLibrary { file: String, id: String },
    #[error("{file}: library '{id}' has hash {found}, the model wants {wanted}")]
    LibraryMismatch {
        file: String,
        id: String,
        wanted: String,
        found: String,
    },
    #[error("{file}: term '{term}' is not in library '{library}'")]
    UnknownTerm {
        file: String,
        term: String,
        library: String,
    },
    #[error("{file}: term '{term}': weighting function '{function}' is not in the library")]
    UnknownWeightingFunction {
        file: String,
        term: String,
        function: String,
    },
    #[error("{file}: term '{term}', {field} formula '{formula}': {message}")]
    Formula {
        file: String,
        term: String,
        field: String,
        formula: String,
        message: String,
    },
    #[error("{file}: term '{term}' uses {what}, which boresight cannot evaluate")]
    Unsupported {
        file: String,
        term: String,
        what: String,
    },
    #[error("{file}: term '{term}': magnitude {value} is not a finite number >= 0")]
    Magnitude {
        file: String,
        term: String,
        value: f64,
    },
}

/// A survey the model cannot be evaluated on.
#[derive(Debug, Error)]
pub enum UncertaintyError {
    #[error("the survey's columns have different lengths")]
    Lengths,
    /// A run value the formulas use (the latitude) was not given.
    #[error("model {model}: its formulas use {what}, and the run does not give it")]
    MissingRunValue {
        /// The model's id.
        model: String,
        /// The value: `latitude`.
        what: &'static str,
    },
    #[error("{what} is not a finite number ({value})")]
    Field { what: &'static str, value: f64 },
    #[error(
        "model {model}, term '{term}', {field} formula '{formula}': not a finite number at MD {md} m (row {row})"
    )]
    NonFinite {
        model: String,
        term: String,
        field: &'static str,
        formula: String,
        md: f64,
        row: usize,
    },
    #[error("a point at MD {md} m is not inside the survey interval it names")]
    PointOutside { md: f64 },
    #[error("row {row}: MD {md} m does not increase from the row before")]
    MdNotIncreasing { row: usize, md: f64 },
}
