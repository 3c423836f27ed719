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
    pub library_id: String,
    #[serde(default)]
    pub uuid: Option<String>,
    #[serde(default)]
    pub requires: Vec<String>,
    pub weighting_functions: BTreeMap<String, WeightingFunctionFile>,
    pub terms: BTreeMap<String, LibraryTermFile>,
    #[serde(default)]
    pub hash_value: Option<String>,
}

/// A weighting function: formula strings for the depth, inclination and azimuth weights,
/// and, for terms singular at vertical, the north/east/vertical limit forms.
#[derive(Debug, Clone, Deserialize)]
pub struct WeightingFunctionFile {
    pub depth: String,
    pub inclination: String,
    pub azimuth: String,
    #[serde(default)]
    pub singularity_north: Option<String>,
    #[serde(default)]
    pub singularity_east: Option<String>,
    #[serde(default)]
    pub singularity_vertical: Option<String>,
}

/// A library term: its unit, propagation and weighting function.
#[derive(Debug, Clone, Deserialize)]
pub struct LibraryTermFile {
    #[serde(default)]
    pub description: String,
    pub units: String,
    pub propagation: String,
    pub weighting_function: String,
    #[serde(default)]
    pub requires: Vec<String>,
    /// Gyro survey mode ("stationary", "continuous") of gyro terms.
    #[serde(default)]
    pub mode: Option<String>,
}

/// A model (an OWSG tool code): the libraries it draws on, its parameters, and the terms
/// it picks with their magnitudes (in the library term's unit).
#[derive(Debug, Clone, Deserialize)]
pub struct ModelFile {
    pub metadata: ModelMetadata,
    pub libraries: Vec<LibraryRef>,
    #[serde(default)]
    pub parameters: BTreeMap<String, ParameterFile>,
    pub terms: Vec<ModelTermFile>,
    /// Gyro tools' survey modes and running speeds: not evaluated (refused by name).
    #[serde(default)]
    pub gyro: Option<serde_json::Value>,
    #[serde(default)]
    pub hash_value: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ModelMetadata {
    pub model_id: String,
    #[serde(default)]
    pub short_name: String,
    #[serde(default)]
    pub long_name: String,
    #[serde(default)]
    pub revision: String,
    #[serde(default)]
    pub tool_type: String,
    /// `ISCWSA Rev5`, ...
    #[serde(default)]
    pub framework: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct LibraryRef {
    pub id: String,
    #[serde(default)]
    pub uuid: Option<String>,
    #[serde(default)]
    pub hash_value: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ParameterFile {
    pub value: serde_json::Value,
    #[serde(default)]
    pub unit: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ModelTermFile {
    pub term: String,
    pub magnitude: f64,
    /// A library other than the model's first, when the model names it.
    #[serde(default)]
    pub library: Option<String>,
}
