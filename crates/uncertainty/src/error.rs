//! What can go wrong reading a model or evaluating it: each error names the file, the term
//! and the formula (or the station) at fault.

use boresight_types::Shortest;
use thiserror::Error;

/// A model file that cannot be used.
#[derive(Debug, Error)]
pub enum ModelError {
    #[error("{file}: cannot read: {message}")]
    /// The file could not be read.
    Read {
        /// The file.
        file: String,
        /// Why.
        message: String,
    },
    #[error("{file}: not an error-model file: {message}")]
    /// The file is not an error-model file.
    Json {
        /// The file.
        file: String,
        /// Where and why.
        message: String,
    },
    #[error("no bundled error model '{name}' (bundled: {})", known.join(", "))]
    /// A name that is no bundled model.
    UnknownModel {
        /// The name.
        name: String,
        /// The bundled ones.
        known: Vec<String>,
    },
    #[error(
        "{file}: library '{id}' is not bundled and is not at library/<namespace>/<name>.json above the model"
    )]
    /// A library that is neither bundled nor beside the model.
    UnknownLibrary {
        /// The model file.
        file: String,
        /// The library's id.
        id: String,
    },
    #[error("{file}: library '{id}' has hash {found}, the model wants {wanted}")]
    /// The library's hash is not the one the model names.
    LibraryMismatch {
        /// The model file.
        file: String,
        /// The library's id.
        id: String,
        /// The hash the model names.
        wanted: String,
        /// The library's own.
        found: String,
    },
    #[error("{file}: term '{term}' is not in library '{library}'")]
    /// A term that is not in the library.
    UnknownTerm {
        /// The model file.
        file: String,
        /// The term.
        term: String,
        /// The library.
        library: String,
    },
    #[error("{file}: term '{term}': weighting function '{function}' is not in the library")]
    /// A weighting function that is not in the library.
    UnknownWeightingFunction {
        /// The model file.
        file: String,
        /// The term.
        term: String,
        /// The weighting function.
        function: String,
    },
    #[error("{file}: term '{term}', {field} formula '{formula}': {message}")]
    /// A formula that does not parse or names something unknown.
    Formula {
        /// The file.
        file: String,
        /// The term.
        term: String,
        /// Which weight: depth, inclination, azimuth, singular.
        field: String,
        /// The formula's text.
        formula: String,
        /// What is wrong, with the byte.
        message: String,
    },
    #[error("{file}: term '{term}' uses {what}, which boresight cannot evaluate")]
    /// Something the engine cannot evaluate (a capability, a unit, a gyro section), refused by name.
    Unsupported {
        /// The file.
        file: String,
        /// The term.
        term: String,
        /// What it uses.
        what: String,
    },
    #[error("{file}: gyro block: {message}")]
    /// A gyro block SPE 90408 Table 11 does not allow (docs/model.md#gyro-survey-modes).
    Gyro {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    #[error("{file}: term '{term}': magnitude {} is not a finite number >= 0", Shortest(*value))]
    /// A magnitude that is not a finite number ≥ 0.
    Magnitude {
        /// The file.
        file: String,
        /// The term.
        term: String,
        /// The magnitude.
        value: f64,
    },
    /// A model that lists the same term twice.
    #[error("{file}: term '{term}' is listed twice")]
    DuplicateTerm {
        /// The model file.
        file: String,
        /// The term.
        term: String,
    },
    /// A file whose content is not what its declared hash says (edited by hand).
    #[error(
        "{file}: its content does not match its hash_value (declared {declared}, content {computed}): not the published file; accept a modified model explicitly to use it"
    )]
    HashMismatch {
        /// The file.
        file: String,
        /// The hash it declares.
        declared: String,
        /// The hash of its content (RFC 8785 canonical JSON).
        computed: String,
    },
}

/// A survey the model cannot be evaluated on.
#[derive(Debug, Error)]
pub enum UncertaintyError {
    #[error("the survey's columns have different lengths")]
    /// The survey's columns differ in length.
    Lengths,
    /// A run value the formulas use (the latitude) was not given.
    #[error("model {model}: its formulas use {what}, and the run does not give it")]
    MissingRunValue {
        /// The model's id.
        model: String,
        /// The value: `latitude`.
        what: &'static str,
    },
    #[error("{what} is not a finite number ({})", Shortest(*value))]
    /// A field value that is not finite.
    Field {
        /// Which value.
        what: &'static str,
        /// The value.
        value: f64,
    },
    #[error(
        "model {model}, term '{term}', {field} formula '{formula}': not a finite number at MD {} m (row {row})", Shortest(*md)
    )]
    /// A weight that is not finite at a station.
    NonFinite {
        /// The model's id.
        model: String,
        /// The term.
        term: String,
        /// Which weight.
        field: &'static str,
        /// The formula's text.
        formula: String,
        /// The station's MD, m.
        md: f64,
        /// The station's row.
        row: usize,
    },
    /// A term's covariance overflows (a huge magnitude or weight).
    #[error(
        "model {model}, term '{term}': the covariance is not a finite number at MD {} m (row {row}): the term's magnitude or weights overflow", Shortest(*md)
    )]
    NonFiniteCovariance {
        /// The model's id.
        model: String,
        /// The term.
        term: String,
        /// The station's MD, m.
        md: f64,
        /// The station's row.
        row: usize,
    },
    /// A point between stations that is not on the interval it names.
    #[error("a point at MD {} m is not inside the survey interval it names", Shortest(*md))]
    PointOutside {
        /// Its MD, m.
        md: f64,
    },
    /// A term name with two propagation modes in two legs of one survey (C27: a name is
    /// one error source in every leg).
    #[error("term '{term}' is {first} and {second}: one name cannot be two error sources")]
    TwoModes {
        /// The term.
        term: String,
        /// Its mode and model in the first leg that has it.
        first: String,
        /// Its other mode and model.
        second: String,
    },
    /// A leg that does not start below the leg above (the first at the first row), or past
    /// the survey's end.
    #[error("leg {leg}: its first row {start} is not below the leg above and inside the survey")]
    LegStart {
        /// The leg, 1-based.
        leg: usize,
        /// The row it starts at.
        start: usize,
    },
    /// A station outside every survey range of a gyro model: its gyro terms are undefined
    /// there (SPE 90408 Table 11).
    #[error(
        "model {model}: row {row} (MD {} m, inclination {}°) is outside every survey range of the gyro model, where its terms are undefined", Shortest(*md), Shortest(inc.to_degrees())
    )]
    GyroOutside {
        /// The model's id.
        model: String,
        /// The row.
        row: usize,
        /// Its MD, m.
        md: f64,
        /// Its inclination, rad.
        inc: f64,
    },
    /// A gyro term with no value at or past 90° of inclination: its weight divides by the
    /// cosine of the inclination or takes its tangent (SPE 90408 Tables E1-E3 print none
    /// there; the models say "Tool model fails at 90 deg inclination").
    #[error(
        "model {model}: term '{term}' has no value at row {row} (MD {} m, inclination {}°): it divides by the cosine of the inclination or takes its tangent, and the tool model fails at 90°", Shortest(*md), Shortest(inc.to_degrees())
    )]
    GyroPole {
        /// The model's id.
        model: String,
        /// The term.
        term: String,
        /// The MD, m.
        md: f64,
        /// The row.
        row: usize,
        /// Its inclination, rad.
        inc: f64,
    },
    /// A model whose terms read the toolface, on a survey that has none.
    #[error(
        "model {model}: terms {} use the toolface (TF), and the survey has none: give each station's measured toolface, or take the borehole's (its own curvature)", terms.join(", ")
    )]
    NoToolface {
        /// The model's id.
        model: String,
        /// The terms that read it.
        terms: Vec<String>,
    },
    /// A model with bias terms where no bias is applied: a bias moves the most likely
    /// position (it is no covariance), so leaving it out would understate the error.
    #[error(
        "model {model}: terms {} are survey biases (they move the most likely position, SPE 67616 Eqs. A-17 to A-19): a bias is applied at survey stations only, not between stations, across legs or in clearance", terms.join(", ")
    )]
    BiasNotApplied {
        /// The model's id.
        model: String,
        /// Its bias terms.
        terms: Vec<String>,
    },
    /// A toolface that is not a finite number.
    #[error("row {row}: the toolface is not a finite number")]
    Toolface {
        /// The row.
        row: usize,
    },
    #[error("row {row}: MD {} m does not increase from the row before", Shortest(*md))]
    /// An MD that does not increase.
    MdNotIncreasing {
        /// The row.
        row: usize,
        /// Its MD, m.
        md: f64,
    },
}
