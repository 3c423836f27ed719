//! The ISCWSA JSON exchange files as plain serde types (`schemas/library.json`,
//! `schemas/model.json` of the iscwsa/error-models repository). Fields the engine does not
//! use are kept where they describe the model (metadata) and ignored otherwise; a field the
//! engine would need to honour (a gyro section, a term's `requires`) is read so that it can
//! be refused by name.

use std::collections::BTreeMap;

use serde::Deserialize;

/// A term library: weighting functions and the terms built on them.
#[derive(Debug, Clone, Deserialize)]
pub struct LibraryFile {
    /// The library's id (`iscwsa:rev5`).
    pub library_id: String,
    #[serde(default)]
    /// Its UUID.
    pub uuid: Option<String>,
    #[serde(default)]
    /// Capabilities the library needs (`xcl_position_direct`, `gyro_modes`).
    pub requires: Vec<String>,
    /// Weighting functions by name.
    pub weighting_functions: BTreeMap<String, WeightingFunctionFile>,
    /// Terms by code.
    pub terms: BTreeMap<String, LibraryTermFile>,
    #[serde(default)]
    /// The SHA-256 of its canonical JSON, as it declares it.
    pub hash_value: Option<String>,
}

/// A weighting function: formula strings for the depth, inclination and azimuth weights,
/// and, for terms singular at vertical, the north/east/vertical limit forms.
#[derive(Debug, Clone, Deserialize)]
pub struct WeightingFunctionFile {
    /// The depth weight's formula.
    pub depth: String,
    /// The inclination weight's formula.
    pub inclination: String,
    /// The azimuth weight's formula.
    pub azimuth: String,
    #[serde(default)]
    /// The north limit form at vertical.
    pub singularity_north: Option<String>,
    #[serde(default)]
    /// The east limit form at vertical.
    pub singularity_east: Option<String>,
    #[serde(default)]
    /// The vertical limit form at vertical.
    pub singularity_vertical: Option<String>,
}

/// A library term: its unit, propagation and weighting function.
#[derive(Debug, Clone, Deserialize)]
pub struct LibraryTermFile {
    #[serde(default)]
    /// What the term is.
    pub description: String,
    /// The unit of its magnitude (`deg`, `m`, `nT`, ...).
    pub units: String,
    /// `random`, `systematic`, `well` or `global`.
    pub propagation: String,
    /// The weighting function's name.
    pub weighting_function: String,
    #[serde(default)]
    /// Capabilities the term needs.
    pub requires: Vec<String>,
    /// Gyro survey mode ("stationary", "continuous") of gyro terms.
    #[serde(default)]
    pub mode: Option<String>,
    /// A stationary gyro term held from an initialisation in continuous mode.
    #[serde(default)]
    pub init: Option<bool>,
}

/// A model (an OWSG tool code): the libraries it draws on, its parameters, and the terms
/// it picks with their magnitudes (in the library term's unit).
#[derive(Debug, Clone, Deserialize)]
pub struct ModelFile {
    /// Who the model is.
    pub metadata: ModelMetadata,
    /// The libraries it draws on, the first the default.
    pub libraries: Vec<LibraryRef>,
    #[serde(default)]
    /// Its parameters by name.
    pub parameters: BTreeMap<String, ParameterFile>,
    /// The terms it picks, with their magnitudes.
    pub terms: Vec<ModelTermFile>,
    /// Gyro tools' survey modes and running speeds (docs/model.md#gyro-survey-modes).
    #[serde(default)]
    pub gyro: Option<serde_json::Value>,
    #[serde(default)]
    /// The SHA-256 of its canonical JSON, as it declares it.
    pub hash_value: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
/// A model's identity.
pub struct ModelMetadata {
    /// `generic_iscwsa:A001Mc`, ...
    pub model_id: String,
    #[serde(default)]
    /// `MWD+SRGM`, ...
    pub short_name: String,
    #[serde(default)]
    /// The long name.
    pub long_name: String,
    #[serde(default)]
    /// The model's revision.
    pub revision: String,
    #[serde(default)]
    /// `magnetic`, `gyro`, ...
    pub tool_type: String,
    /// `ISCWSA Rev5`, ...
    #[serde(default)]
    pub framework: String,
}

#[derive(Debug, Clone, Deserialize)]
/// A library a model draws on.
pub struct LibraryRef {
    /// Its id.
    pub id: String,
    #[serde(default)]
    /// Its UUID.
    pub uuid: Option<String>,
    #[serde(default)]
    /// The hash the model expects of it.
    pub hash_value: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
/// A model parameter.
pub struct ParameterFile {
    /// Its value.
    pub value: serde_json::Value,
    #[serde(default)]
    /// Its unit.
    pub unit: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
/// A term a model picks.
pub struct ModelTermFile {
    /// The library's code of the term.
    pub term: String,
    /// Its 1σ magnitude, in the library term's unit.
    pub magnitude: f64,
    /// A library other than the model's first, when the model names it.
    #[serde(default)]
    pub library: Option<String>,
}
