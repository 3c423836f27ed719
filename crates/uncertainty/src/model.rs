//! An error model read and checked: every term the model picks, resolved in its library,
//! with its magnitude in SI units (radians for angles) and its weighting function parsed
//! (docs/model.md#position-uncertainty). Anything the engine cannot evaluate is refused here, by name, before a
//! single station is touched.

use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use crate::ModelError;
use crate::bundled_files::{LIBRARIES, MODELS};
use crate::expr::{self, Expr, Fun1, Fun2};
use crate::files::{LibraryFile, LibraryRef, ModelFile, WeightingFunctionFile};
use crate::gyro::{GyroAxes, GyroModes, GyroRole};

/// How the errors of one source at different stations relate (docs/model.md#position-uncertainty).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Propagation {
    /// Independent from station to station.
    Random,
    /// The same error at every station of the survey leg.
    Systematic,
    /// The same at every station of the well.
    Well,
    /// The same in every well.
    Global,
    /// A survey bias (SPE 67616 Eqs. A-17 to A-19): the magnitude is the error's mean, and
    /// the term moves the most likely position instead of adding covariance. Summed as a
    /// systematic term is.
    Bias,
}

impl Propagation {
    fn parse(text: &str) -> Option<Self> {
        Some(match text.to_ascii_lowercase().as_str() {
            "random" => Propagation::Random,
            "systematic" => Propagation::Systematic,
            "well" | "per well" => Propagation::Well,
            "global" => Propagation::Global,
            "bias" => Propagation::Bias,
            _ => return None,
        })
    }

    /// The propagation's name in the library (`random`, `systematic`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Propagation::Random => "random",
            Propagation::Systematic => "systematic",
            Propagation::Well => "well",
            Propagation::Global => "global",
            Propagation::Bias => "bias",
        }
    }
}

/// A name in a formula that takes its value per station (the engine keeps them in columns
/// in this order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StationVar {
    /// Inclination (rad).
    Inc,
    /// True azimuth (rad).
    AzT,
    /// Magnetic azimuth: true minus declination (rad).
    AzM,
    /// The azimuth of the survey's own north reference, the one north and east are
    /// reckoned in (the singular forms' `Az`).
    Az,
    /// Measured depth (m).
    Md,
    /// True vertical depth (m).
    Tvd,
    /// The previous station's MD (m).
    MdPrev,
    /// The previous station's inclination (rad).
    IncPrev,
    /// The previous station's true azimuth, turned by whole turns to within half a turn of
    /// this station's, so that `AzT - AzPrev` is the change of azimuth (the libraries'
    /// "Az difference < 180 deg").
    AzPrev,
    /// The gravity toolface (rad) of the Rev 0-2 sensor terms: the survey's own
    /// ([`crate::Survey::toolface`]), measured by the tool or the borehole's
    /// (docs/model.md#the-toolface-of-the-rev-0-2-terms).
    Tf,
}

/// A name in a formula that holds one value for the run (the reference field).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RunVar {
    /// Magnetic dip (rad).
    Dip,
    /// Gravity (m/s²).
    GField,
    /// Total magnetic field (nT).
    BField,
    /// Latitude (rad).
    Lat,
    /// Earth's rotation rate (rad/h, the unit of the gyro terms' magnitudes).
    EarthRate,
    /// The gyro stationary terms' noise reduction factor: 1 at a station in stationary
    /// mode, the model's `init_factor` where a term is held from an initialisation
    /// (docs/model.md#gyro-survey-modes).
    NoiseReduction,
    /// A continuous gyro term's own value at the previous station (`XY_Gyro_Drift`, ...):
    /// only read while the term is loaded, which takes it out of the formula
    /// ([`GyroRole::Continuous`]).
    Accumulator(GyroAxes, bool),
}

/// What a name in a formula is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Var {
    /// A value of the station (or of the one before).
    Station(StationVar),
    /// A value of the run (field, gravity, latitude).
    Run(RunVar),
    /// Column `i` of [`ErrorModel::given`]: a value the caller worked out for each station
    /// (the probe's own terms, docs/model.md#the-probes-own-uncertainty).
    Given(usize),
}

/// The three weights of a term (docs/model.md#position-uncertainty: ∂D, ∂I, ∂A per unit error) and, for a term
/// singular at vertical, the north/east/vertical forms that replace the inclination and
/// azimuth parts there.
#[derive(Debug, Clone)]
pub struct Weights {
    /// ∂D per unit error.
    pub depth: Expr<Var>,
    /// ∂I per unit error.
    pub inclination: Expr<Var>,
    /// ∂A per unit error.
    pub azimuth: Expr<Var>,
    /// The north, east and vertical limit forms at vertical, when the term has them.
    pub singular: Option<[Expr<Var>; 3]>,
}

impl Weights {
    /// Every name the weights read (the singular forms' too), in order.
    pub fn leaves(&self, out: &mut Vec<Var>) {
        self.depth.leaves(out);
        self.inclination.leaves(out);
        self.azimuth.leaves(out);
        if let Some(s) = &self.singular {
            s.iter().for_each(|e| e.leaves(out));
        }
    }
}

/// One error source of a model, ready to evaluate.
#[derive(Debug, Clone)]
pub struct Term {
    /// The library's code: `DRFR`, `ABXY-TI1S`, ...
    pub name: String,
    /// The library's description of the term.
    pub description: String,
    /// How its errors combine between stations.
    pub propagation: Propagation,
    /// 1σ in SI units: radians for `deg`, rad·nT for `deg.nT`, else the library's unit.
    pub magnitude: f64,
    /// The magnitude as the model file gives it, and its unit.
    pub magnitude_as_given: f64,
    /// The unit of `magnitude_as_given`.
    pub unit: String,
    /// The weighting functions, parsed.
    pub weights: Weights,
    /// The formula texts (depth, inclination, azimuth), for messages.
    pub formulas: [String; 3],
    /// XCLA/XCLH: the weights act on the survey leg's position directly (a tangential
    /// step), not through the leg derivatives of two legs.
    pub position_direct: bool,
    /// What the term is in a gyro model's survey modes (docs/model.md#gyro-survey-modes);
    /// `None` for a term evaluated the same at every station.
    pub gyro: Option<GyroRole>,
    /// In a gyro model, the arguments of the cosines its weights divide by and of its
    /// tangents: the term has no value where one of them reaches 90° (SPE 90408 Tables
    /// E1-E3 print none there; docs/model.md#gyro-survey-modes).
    pub poles: Vec<Expr<Var>>,
}

/// A model read, resolved against its library and checked.
#[derive(Debug, Clone)]
pub struct ErrorModel {
    /// `generic_iscwsa:A001Mc`, ...
    pub id: String,
    /// `MWD+SRGM`, ...
    pub short_name: String,
    /// The long name.
    pub long_name: String,
    /// The tool's kind as the file's metadata gives it: `Magnetic`, `Gyro`, `Utility`,
    /// ... (empty for a model built from terms).
    pub tool_type: String,
    /// The model's revision.
    pub revision: String,
    /// The `hash_value` the file declares (SHA-256 of its canonical JSON), when it has one.
    pub declared_hash: Option<String>,
    /// SHA-256 of the file's bytes: names exactly the file that was used.
    pub file_sha256: String,
    /// What the recomputed content hash said of the declared one.
    pub hash_check: HashCheck,
    /// The library the terms came from (`iscwsa:rev5`).
    pub library: String,
    /// Where the model came from: `bundled` or the path given.
    pub origin: String,
    /// The terms, in the model's order.
    pub terms: Vec<Term>,
    /// The model is of ISCWSA Rev 5 or later, whose surveys from the surface carry the
    /// slot allowance (Definition §4.7.1.1): from its `framework`.
    pub surface_allowance: bool,
    /// Values given per station, one column per [`Var::Given`] index, each as long as the
    /// survey it is evaluated on: the weights of terms worked out for one survey (the
    /// probe's own). Empty for a library model. At a point between stations a column is
    /// interpolated linearly in MD.
    pub given: Vec<Vec<f64>>,
    /// Parameters the model's formulas use that its file does not give, taken from the
    /// loading options ([`LoadOptions::defaults`]): to be said wherever the model is used.
    pub assumed: Vec<AssumedParameter>,
    /// A gyro model's survey modes (its `gyro` block), when its terms use them.
    pub gyro: Option<GyroModes>,
}

/// A parameter a model's formulas use that the file does not give, and the value taken.
#[derive(Debug, Clone, PartialEq)]
pub struct AssumedParameter {
    /// Its name in the formulas (`XCLTortuosity`).
    pub name: String,
    /// The value taken, in `unit`.
    pub value: f64,
    /// Its unit, as the model files write units (`deg/100ft`).
    pub unit: String,
}

impl std::fmt::Display for AssumedParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}={} {}", self.name, self.value, self.unit)
    }
}

/// How model files are read: whether a file whose content does not match its declared
/// hash is taken, and the parameters taken where a model uses one its file does not give.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadOptions {
    /// Take a file edited by hand (recorded in [`ErrorModel::hash_check`]).
    pub accept_modified: bool,
    /// (name, value, unit) of parameters for models that do not give them; each one used is
    /// recorded in [`ErrorModel::assumed`].
    pub defaults: Vec<(String, f64, String)>,
}

/// The tortuosity of the survey-interval terms XCLA and XCLH (1 deg/100ft), for the models
/// that use them without giving it (the inclination-only `A027Ub`, `A028Ub`): every
/// published model that gives it gives this value (`every_given_tortuosity_is_the_default`).
pub const XCL_TORTUOSITY_DEG_PER_100FT: f64 = 1.0;

impl Default for LoadOptions {
    fn default() -> Self {
        Self::with_xcl_tortuosity(false, XCL_TORTUOSITY_DEG_PER_100FT)
    }
}

impl LoadOptions {
    /// `accept_modified`, and `deg_per_100ft` as the XCLA/XCLH tortuosity of the models
    /// that do not give one.
    pub fn with_xcl_tortuosity(accept_modified: bool, deg_per_100ft: f64) -> Self {
        Self {
            accept_modified,
            defaults: vec![("XCLTortuosity".into(), deg_per_100ft, "deg/100ft".into())],
        }
    }

    /// The default options, `accept_modified` as given.
    pub fn accepting_modified(accept_modified: bool) -> Self {
        Self {
            accept_modified,
            ..Self::default()
        }
    }
}

/// What the content hash recomputed from a file (its RFC 8785 canonical JSON) said of the
/// hash it declares.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum HashCheck {
    /// The declared hash is the content's: the file is the published one.
    Verified,
    /// The file declares no hash (a model of one's own).
    NotDeclared,
    /// The content is not what the declared hash says (edited by hand), and the caller
    /// accepted it.
    MismatchAccepted {
        /// The hash the file declares.
        declared: String,
        /// The hash of its content.
        computed: String,
    },
}

impl HashCheck {
    /// The check as the outputs' metadata records it.
    pub fn describe(&self) -> String {
        match self {
            HashCheck::Verified => "verified".into(),
            HashCheck::NotDeclared => "not declared".into(),
            HashCheck::MismatchAccepted { declared, computed } => {
                format!("mismatch accepted: declared {declared}, content {computed}")
            }
        }
    }
}

/// Library capabilities the engine evaluates (a term's `requires`).
const SUPPORTED_CAPABILITIES: &[&str] = &["xcl_position_direct", "bias_terms", "gyro_modes"];

impl Term {
    /// Whether the term's weights are given per station ([`Term::given`]) rather than by
    /// the library's formulas.
    pub fn is_given(&self) -> bool {
        let mut leaves = Vec::new();
        self.weights.inclination.leaves(&mut leaves);
        self.weights.azimuth.leaves(&mut leaves);
        leaves.iter().any(|v| matches!(v, Var::Given(_)))
    }

    /// A term whose weights are given per station (columns of [`ErrorModel::given`]):
    /// `columns` holds the inclination and azimuth weights' columns and the north, east and
    /// vertical ones of the direction's change (∂t), which replace them at vertical
    /// stations. No depth part. `magnitude` multiplies the weights (1σ, in their unit).
    pub fn given(
        name: String,
        description: String,
        propagation: Propagation,
        magnitude: f64,
        columns: [usize; 5],
    ) -> Term {
        let leaf = |c: usize| Expr::Leaf(Var::Given(c));
        Term {
            formulas: [
                "0".into(),
                format!("given[{}]", columns[0]),
                format!("given[{}]", columns[1]),
            ],
            name,
            description,
            propagation,
            magnitude,
            magnitude_as_given: magnitude,
            unit: "-".into(),
            weights: Weights {
                depth: Expr::Num(0.0),
                inclination: leaf(columns[0]),
                azimuth: leaf(columns[1]),
                singular: Some([leaf(columns[2]), leaf(columns[3]), leaf(columns[4])]),
            },
            position_direct: false,
            gyro: None,
            poles: Vec::new(),
        }
    }
}

impl ErrorModel {
    /// A model built by the caller for one survey (the probe's own,
    /// docs/model.md#the-probes-own-uncertainty): its terms and the per-station columns
    /// their [`Var::Given`] weights read. Evaluated as a Rev 5 model would be, without the
    /// slot allowance (a probe's own terms say nothing of the slot).
    pub fn from_terms(
        id: &str,
        long_name: &str,
        terms: Vec<Term>,
        given: Vec<Vec<f64>>,
    ) -> ErrorModel {
        ErrorModel {
            id: id.to_string(),
            short_name: id.to_string(),
            long_name: long_name.to_string(),
            tool_type: String::new(),
            revision: String::new(),
            declared_hash: None,
            file_sha256: String::new(),
            hash_check: HashCheck::NotDeclared,
            library: "boresight:own".to_string(),
            origin: "computed".to_string(),
            terms,
            surface_allowance: false,
            given,
            assumed: Vec::new(),
            gyro: None,
        }
    }

    /// A model bundled with the tool, by id (`A001Mc`, `generic_iscwsa:A001Mc`) or short
    /// name (`MWD+SRGM`, any case), or `iscwsa-mwd-rev4`.
    pub fn bundled(name: &str) -> Result<Self, ModelError> {
        Self::bundled_with(name, false)
    }

    /// [`ErrorModel::bundled`]; `accept_modified` takes a file whose content does not match
    /// its declared hash (recorded in [`ErrorModel::hash_check`]) instead of refusing it.
    pub fn bundled_with(name: &str, accept_modified: bool) -> Result<Self, ModelError> {
        Self::bundled_with_options(name, &LoadOptions::accepting_modified(accept_modified))
    }

    /// [`ErrorModel::bundled`] read with `options`.
    pub fn bundled_with_options(name: &str, options: &LoadOptions) -> Result<Self, ModelError> {
        let wanted = name.trim();
        let found = MODELS.iter().find(|(stem, text)| {
            stem.eq_ignore_ascii_case(wanted)
                || serde_json::from_str::<ModelFile>(text).is_ok_and(|m| {
                    m.metadata.model_id.eq_ignore_ascii_case(wanted)
                        || m.metadata.short_name.eq_ignore_ascii_case(wanted)
                })
        });
        let Some((stem, text)) = found else {
            return Err(ModelError::UnknownModel {
                name: wanted.to_string(),
                known: bundled_names()
                    .into_iter()
                    .map(|(id, short)| {
                        if short.is_empty() || short.eq_ignore_ascii_case(&id) {
                            id
                        } else {
                            format!("{id} ({short})")
                        }
                    })
                    .collect(),
            });
        };
        Self::from_json_with_options(text, &format!("bundled:{stem}"), "bundled", None, options)
    }

    /// A model file by path; its libraries are the bundled ones, or found in the ISCWSA
    /// repository layout above the file (`library/<namespace>/<name>.json`).
    pub fn from_path(path: &Path) -> Result<Self, ModelError> {
        Self::from_path_with(path, false)
    }

    /// [`ErrorModel::from_path`], `accept_modified` as for [`ErrorModel::bundled_with`].
    pub fn from_path_with(path: &Path, accept_modified: bool) -> Result<Self, ModelError> {
        Self::from_path_with_options(path, &LoadOptions::accepting_modified(accept_modified))
    }

    /// [`ErrorModel::from_path`] read with `options`.
    pub fn from_path_with_options(path: &Path, options: &LoadOptions) -> Result<Self, ModelError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Read {
            file: file.clone(),
            message: e.to_string(),
        })?;
        Self::from_json_with_options(&text, &file, &file, path.parent(), options)
    }

    /// A name (bundled) or a path: a name that is a file on disk, or ends in `.json`, is a
    /// path.
    pub fn find(name_or_path: &str) -> Result<Self, ModelError> {
        Self::find_with(name_or_path, false)
    }

    /// [`ErrorModel::find`], `accept_modified` as for [`ErrorModel::bundled_with`].
    pub fn find_with(name_or_path: &str, accept_modified: bool) -> Result<Self, ModelError> {
        Self::find_with_options(
            name_or_path,
            &LoadOptions::accepting_modified(accept_modified),
        )
    }

    /// [`ErrorModel::find`] read with `options`.
    pub fn find_with_options(
        name_or_path: &str,
        options: &LoadOptions,
    ) -> Result<Self, ModelError> {
        let path = Path::new(name_or_path);
        if path.is_file() || name_or_path.ends_with(".json") {
            Self::from_path_with_options(path, options)
        } else {
            Self::bundled_with_options(name_or_path, options)
        }
    }

    /// A model from its JSON text. `file` names it in messages; `near` is the folder to
    /// look for libraries in when they are not bundled.
    pub fn from_json(
        text: &str,
        file: &str,
        origin: &str,
        near: Option<&Path>,
    ) -> Result<Self, ModelError> {
        Self::from_json_with(text, file, origin, near, false)
    }

    /// [`ErrorModel::from_json`], `accept_modified` as for [`ErrorModel::bundled_with`]: a
    /// model or library whose content does not match its declared hash is refused unless
    /// it is true.
    pub fn from_json_with(
        text: &str,
        file: &str,
        origin: &str,
        near: Option<&Path>,
        accept_modified: bool,
    ) -> Result<Self, ModelError> {
        Self::from_json_with_options(
            text,
            file,
            origin,
            near,
            &LoadOptions::accepting_modified(accept_modified),
        )
    }

    /// [`ErrorModel::from_json`] read with `options`.
    pub fn from_json_with_options(
        text: &str,
        file: &str,
        origin: &str,
        near: Option<&Path>,
        options: &LoadOptions,
    ) -> Result<Self, ModelError> {
        let accept_modified = options.accept_modified;
        let model: ModelFile = serde_json::from_str(text).map_err(|e| ModelError::Json {
            file: file.to_string(),
            message: e.to_string(),
        })?;
        let libraries = model
            .libraries
            .iter()
            .map(|r| load_library(r, file, near, accept_modified))
            .collect::<Result<Vec<_>, _>>()?;
        let Some(first) = libraries.first() else {
            return Err(ModelError::Json {
                file: file.to_string(),
                message: "the model names no library".into(),
            });
        };
        let library_id = first.library_id.clone();
        let gyro = match &model.gyro {
            Some(g) if !g.is_null() => Some(GyroModes::from_json(g, file)?),
            _ => None,
        };
        let mut terms = Vec::with_capacity(model.terms.len());
        let assumed_names = std::cell::RefCell::new(std::collections::BTreeSet::new());
        let mut seen = std::collections::HashSet::new();
        for picked in &model.terms {
            // A term listed twice would be counted twice: refused, naming it.
            if !seen.insert((picked.library.as_deref(), picked.term.as_str())) {
                return Err(ModelError::DuplicateTerm {
                    file: file.to_string(),
                    term: picked.term.clone(),
                });
            }
            let library = match &picked.library {
                Some(id) => libraries
                    .iter()
                    .find(|l| &l.library_id == id)
                    .ok_or_else(|| ModelError::UnknownLibrary {
                        file: file.to_string(),
                        id: id.clone(),
                    })?,
                // A term without its library is the first library's that has it (the SPE
                // 90408 example models name `iscwsa:rev5` first and take most terms from
                // `iscwsa:spe90408`); the first library's own refusal names it otherwise.
                None => libraries
                    .iter()
                    .find(|l| l.terms.contains_key(&picked.term))
                    .unwrap_or(first),
            };
            terms.push(resolve_term(
                file,
                library,
                &picked.term,
                picked.magnitude,
                (&model, &options.defaults, &assumed_names, gyro.as_ref()),
            )?);
        }
        if gyro.is_none()
            && let Some(t) = terms.iter().find(|t| t.gyro.is_some())
        {
            return Err(ModelError::Unsupported {
                file: file.to_string(),
                term: t.name.clone(),
                what: "gyro survey modes, and the model has no gyro block".into(),
            });
        }
        let file_sha256 = Sha256::digest(text.as_bytes())
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        let hash_check = check_hash(file, text, model.hash_value.as_deref(), accept_modified)?;
        Ok(Self {
            id: model.metadata.model_id.clone(),
            short_name: model.metadata.short_name.clone(),
            long_name: model.metadata.long_name.clone(),
            tool_type: model.metadata.tool_type.clone(),
            revision: model.metadata.revision.clone(),
            declared_hash: model.hash_value.clone(),
            file_sha256,
            hash_check,
            library: library_id,
            origin: origin.to_string(),
            terms,
            surface_allowance: framework_revision(&model.metadata.framework)
                .is_some_and(|r| r >= 5.0),
            given: Vec::new(),
            assumed: options
                .defaults
                .iter()
                .filter(|(name, _, _)| assumed_names.borrow().contains(name))
                .map(|(name, value, unit)| AssumedParameter {
                    name: name.clone(),
                    value: *value,
                    unit: unit.clone(),
                })
                .collect(),
            gyro,
        })
    }

    /// Whether a formula uses the magnetic azimuth (so the declination matters).
    pub fn uses_magnetic_azimuth(&self) -> bool {
        !self.terms_using(StationVar::AzM).is_empty()
    }

    /// The names of the model's bias terms (propagation [`Propagation::Bias`]).
    pub fn bias_terms(&self) -> Vec<String> {
        self.terms
            .iter()
            .filter(|t| t.propagation == Propagation::Bias)
            .map(|t| t.name.clone())
            .collect()
    }

    /// The names of the terms whose weights read `var` (`TF`: the terms that need a
    /// toolface).
    pub fn terms_using(&self, var: StationVar) -> Vec<String> {
        let wanted = |v: &Var| *v == Var::Station(var);
        self.terms
            .iter()
            .filter(|t| {
                let w = &t.weights;
                w.depth.any_leaf(&wanted)
                    || w.inclination.any_leaf(&wanted)
                    || w.azimuth.any_leaf(&wanted)
                    || w.singular.iter().flatten().any(|e| e.any_leaf(&wanted))
            })
            .map(|t| t.name.clone())
            .collect()
    }

    /// The names of the run values the model's formulas use (so a caller can say which
    /// reference it lacks).
    pub fn run_vars(&self) -> Vec<RunVar> {
        let mut leaves = Vec::new();
        for t in &self.terms {
            t.weights.leaves(&mut leaves);
        }
        let mut out: Vec<RunVar> = Vec::new();
        for v in leaves {
            if let Var::Run(r) = v
                && !out.contains(&r)
            {
                out.push(r);
            }
        }
        out
    }
}

/// The revision in a framework name such as `ISCWSA Rev5`.
fn framework_revision(framework: &str) -> Option<f64> {
    let lower = framework.to_ascii_lowercase();
    let rest = lower.strip_prefix("iscwsa")?.trim_start();
    let number = rest.strip_prefix("rev")?.trim_start();
    let end = number
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(number.len());
    number[..end].parse().ok()
}

/// A bundled model's identity, for listing what `bundled` accepts.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BundledModel {
    /// The id without its namespace (`A001Mc`), or the file's stem where it has none.
    pub id: String,
    /// `MWD+SRGM`, ...; empty when the file gives none.
    pub short_name: String,
    /// The long name.
    pub long_name: String,
    /// `magnetic`, `gyro`, ...
    pub tool_type: String,
    /// The model's revision.
    pub revision: String,
}

/// Every bundled model, in the library's order.
pub fn bundled_models() -> Vec<BundledModel> {
    MODELS
        .iter()
        .filter_map(|(stem, text)| {
            let m: ModelFile = serde_json::from_str(text).ok()?;
            let id = match m.metadata.model_id.split_once(':') {
                Some((_, id)) => id.to_string(),
                None => stem.to_string(),
            };
            Some(BundledModel {
                id,
                short_name: m.metadata.short_name,
                long_name: m.metadata.long_name,
                tool_type: m.metadata.tool_type,
                revision: m.metadata.revision,
            })
        })
        .collect()
}

/// Every bundled model: (id, short name).
pub fn bundled_names() -> Vec<(String, String)> {
    bundled_models()
        .into_iter()
        .map(|m| (m.id, m.short_name))
        .collect()
}

/// The declared hash of `text` against its content's; a mismatch is refused unless
/// `accept_modified`. A file compiled into the binary is not hashed again at every run
/// (the canonical JSON and its SHA-256 were a tenth of a short clearance's instructions):
/// the test `every_bundled_file_is_what_its_hash_declares` holds every bundled file to its
/// declared hash, and the bundled texts are those very bytes.
fn check_hash(
    file: &str,
    text: &str,
    declared: Option<&str>,
    accept_modified: bool,
) -> Result<HashCheck, ModelError> {
    if declared.is_some() && is_bundled(text) {
        return Ok(HashCheck::Verified);
    }
    check_content_hash(file, text, declared, accept_modified)
}

/// Whether `text` is one of the bundled files itself (the same bytes in the binary, not a
/// copy that could have been edited).
fn is_bundled(text: &str) -> bool {
    MODELS
        .iter()
        .chain(LIBRARIES)
        .any(|(_, t)| std::ptr::eq(t.as_ptr(), text.as_ptr()) && t.len() == text.len())
}

/// [`check_hash`], always recomputing the content's hash.
fn check_content_hash(
    file: &str,
    text: &str,
    declared: Option<&str>,
    accept_modified: bool,
) -> Result<HashCheck, ModelError> {
    let Some(declared) = declared else {
        return Ok(HashCheck::NotDeclared);
    };
    let computed = crate::canonical::content_hash(text).unwrap_or_default();
    if computed.eq_ignore_ascii_case(declared) {
        Ok(HashCheck::Verified)
    } else if accept_modified {
        Ok(HashCheck::MismatchAccepted {
            declared: declared.to_string(),
            computed,
        })
    } else {
        Err(ModelError::HashMismatch {
            file: file.to_string(),
            declared: declared.to_string(),
            computed,
        })
    }
}

fn load_library(
    reference: &LibraryRef,
    file: &str,
    near: Option<&Path>,
    accept_modified: bool,
) -> Result<LibraryFile, ModelError> {
    let text: std::borrow::Cow<'static, str> =
        match LIBRARIES.iter().find(|(id, _)| *id == reference.id) {
            Some((_, text)) => std::borrow::Cow::Borrowed(text),
            None => {
                let path = near
                    .and_then(|dir| library_beside(dir, &reference.id))
                    .ok_or_else(|| ModelError::UnknownLibrary {
                        file: file.to_string(),
                        id: reference.id.clone(),
                    })?;
                std::borrow::Cow::Owned(std::fs::read_to_string(&path).map_err(|e| {
                    ModelError::Read {
                        file: path.display().to_string(),
                        message: e.to_string(),
                    }
                })?)
            }
        };
    let library: LibraryFile = serde_json::from_str(&text).map_err(|e| ModelError::Json {
        file: format!("library {}", reference.id),
        message: e.to_string(),
    })?;
    check_hash(
        &format!("library {}", reference.id),
        &text,
        library.hash_value.as_deref(),
        accept_modified,
    )?;
    if let (Some(want), Some(have)) = (&reference.hash_value, &library.hash_value)
        && want != have
    {
        return Err(ModelError::LibraryMismatch {
            file: file.to_string(),
            id: reference.id.clone(),
            wanted: want.clone(),
            found: have.clone(),
        });
    }
    Ok(library)
}

/// `library/<namespace>/<name>.json` in `dir` or a folder above it.
fn library_beside(dir: &Path, id: &str) -> Option<PathBuf> {
    let (namespace, name) = id.split_once(':')?;
    if namespace.contains(['/', '\\', '.']) || name.contains(['/', '\\']) || name.starts_with('.') {
        return None;
    }
    dir.ancestors()
        .map(|d| {
            d.join("library")
                .join(namespace)
                .join(format!("{name}.json"))
        })
        .find(|p| p.is_file())
}

/// The parameters a formula's names resolve against: the model file's, the defaults for
/// those it lacks, and the names of the defaults taken.
type Parameters<'a> = (
    &'a ModelFile,
    &'a [(String, f64, String)],
    &'a std::cell::RefCell<std::collections::BTreeSet<String>>,
    Option<&'a GyroModes>,
);

fn resolve_term(
    file: &str,
    library: &LibraryFile,
    name: &str,
    magnitude: f64,
    parameters: Parameters<'_>,
) -> Result<Term, ModelError> {
    let (model, defaults, assumed, gyro) = parameters;
    let unknown = || ModelError::UnknownTerm {
        file: file.to_string(),
        term: name.to_string(),
        library: library.library_id.clone(),
    };
    let def = library.terms.get(name).ok_or_else(unknown)?;
    for capability in &def.requires {
        if !SUPPORTED_CAPABILITIES.contains(&capability.as_str()) {
            return Err(ModelError::Unsupported {
                file: file.to_string(),
                term: name.to_string(),
                what: format!("library capability '{capability}'"),
            });
        }
    }
    let propagation =
        Propagation::parse(&def.propagation).ok_or_else(|| ModelError::Unsupported {
            file: file.to_string(),
            term: name.to_string(),
            what: format!("propagation '{}'", def.propagation),
        })?;
    if !(magnitude.is_finite() && magnitude >= 0.0) {
        return Err(ModelError::Magnitude {
            file: file.to_string(),
            term: name.to_string(),
            value: magnitude,
        });
    }
    let scale = unit_to_si(&def.units).ok_or_else(|| ModelError::Unsupported {
        file: file.to_string(),
        term: name.to_string(),
        what: format!("magnitude unit '{}'", def.units),
    })?;
    let wf: &WeightingFunctionFile = library
        .weighting_functions
        .get(&def.weighting_function)
        .ok_or_else(|| ModelError::UnknownWeightingFunction {
            file: file.to_string(),
            term: name.to_string(),
            function: def.weighting_function.clone(),
        })?;
    let position_direct = def.requires.iter().any(|r| r == "xcl_position_direct");
    let parse = |field: &str, formula: &str| -> Result<Expr<Var>, ModelError> {
        expr::parse(formula, &mut |n| {
            resolve_name(n, model, defaults, gyro).map(|(e, default)| {
                if default {
                    assumed.borrow_mut().insert(n.to_string());
                }
                e
            })
        })
        .map(|e| e.map_leaves(&mut |l: &Expr<Var>| l.clone()).folded())
        .map_err(|e| ModelError::Formula {
            file: file.to_string(),
            term: name.to_string(),
            field: field.to_string(),
            formula: formula.to_string(),
            message: e.to_string(),
        })
    };
    let depth = parse("depth", &wf.depth)?;
    let inclination = parse("inclination", &wf.inclination)?;
    let mut azimuth = parse("azimuth", &wf.azimuth)?;
    let unsupported = |what: String| ModelError::Unsupported {
        file: file.to_string(),
        term: name.to_string(),
        what,
    };
    let role = match def.mode.as_deref() {
        None => None,
        Some("stationary") => Some(GyroRole::Stationary {
            init: def.init.unwrap_or(true),
        }),
        Some("continuous") => {
            let (axes, walk, increment) = continuous_increment(&azimuth).ok_or_else(|| {
                unsupported(format!(
                    "a continuous gyro formula not of the form 'Acc + x' or \
                     'Sqrt(Acc ^ 2 + x)' (azimuth '{}')",
                    wf.azimuth
                ))
            })?;
            if !(depth.is_zero() && inclination.is_zero()) {
                return Err(unsupported(
                    "a continuous gyro term with a depth or inclination weight".into(),
                ));
            }
            azimuth = increment;
            Some(GyroRole::Continuous { axes, walk })
        }
        Some(other) => return Err(unsupported(format!("gyro mode '{other}'"))),
    };
    let mut leaves = Vec::new();
    for e in [&depth, &inclination, &azimuth] {
        e.leaves(&mut leaves);
    }
    if leaves
        .iter()
        .any(|v| matches!(v, Var::Run(RunVar::Accumulator(..))))
    {
        return Err(unsupported(
            "a continuous gyro accumulator outside a continuous term's azimuth".into(),
        ));
    }
    let mut poles = Vec::new();
    if gyro.is_some() {
        for e in [&depth, &inclination, &azimuth] {
            collect_poles(e, false, &mut poles);
        }
    }
    if role.is_some() && gyro.is_none() {
        return Err(unsupported(
            "gyro survey modes, and the model has no gyro block".into(),
        ));
    }
    let singular = match (
        &wf.singularity_north,
        &wf.singularity_east,
        &wf.singularity_vertical,
    ) {
        (None, None, None) => None,
        (n, e, v) => {
            let or_zero = |s: &Option<String>| s.clone().unwrap_or_else(|| "0".into());
            Some([
                parse("singularity_north", &or_zero(n))?,
                parse("singularity_east", &or_zero(e))?,
                parse("singularity_vertical", &or_zero(v))?,
            ])
        }
    };
    Ok(Term {
        name: name.to_string(),
        description: def.description.clone(),
        propagation,
        magnitude: magnitude * scale,
        magnitude_as_given: magnitude,
        unit: def.units.clone(),
        weights: Weights {
            depth,
            inclination,
            azimuth,
            singular,
        },
        formulas: [wf.depth.clone(), wf.inclination.clone(), wf.azimuth.clone()],
        position_direct,
        gyro: role,
        poles,
    })
}

/// The arguments of the cosines `e` divides by and of its tangents (`below`: `e` is in a
/// denominator).
fn collect_poles(e: &Expr<Var>, below: bool, out: &mut Vec<Expr<Var>>) {
    match e {
        Expr::Num(_) | Expr::Leaf(_) => {}
        Expr::Call1(Fun1::Tan, a) => {
            out.push((**a).clone());
            collect_poles(a, below, out);
        }
        Expr::Call1(Fun1::Cos, a) => {
            if below {
                out.push((**a).clone());
            }
            collect_poles(a, below, out);
        }
        Expr::Call1(_, a) => collect_poles(a, below, out),
        Expr::Call2(Fun2::Div, a, b) => {
            collect_poles(a, below, out);
            collect_poles(b, true, out);
        }
        Expr::Call2(Fun2::Pow, a, b) => {
            collect_poles(a, below, out);
            collect_poles(b, false, out);
        }
        Expr::Call2(_, a, b) => {
            collect_poles(a, below, out);
            collect_poles(b, below, out);
        }
    }
}

/// A continuous gyro term's azimuth formula split into its accumulator and the interval's
/// increment x: `Acc + x` (a drift) or `Sqrt(Acc ^ 2 + x)` (a random walk), x free of the
/// accumulator (the published forms, SPE 90408 Tables 6-8).
fn continuous_increment(e: &Expr<Var>) -> Option<(GyroAxes, bool, Expr<Var>)> {
    let acc = |e: &Expr<Var>| match e {
        Expr::Leaf(Var::Run(RunVar::Accumulator(axes, walk))) => Some((*axes, *walk)),
        _ => None,
    };
    let free = |e: &Expr<Var>| {
        let mut leaves = Vec::new();
        e.leaves(&mut leaves);
        !leaves
            .iter()
            .any(|v| matches!(v, Var::Run(RunVar::Accumulator(..))))
    };
    match e {
        Expr::Call2(Fun2::Add, a, x) => {
            let (axes, walk) = acc(a)?;
            (!walk && free(x)).then(|| (axes, false, (**x).clone()))
        }
        Expr::Call1(Fun1::Sqrt, inner) => match &**inner {
            Expr::Call2(Fun2::Add, sq, x) => match &**sq {
                Expr::Call2(Fun2::Pow, a, two) if **two == Expr::Num(2.0) => {
                    let (axes, walk) = acc(a)?;
                    (walk && free(x)).then(|| (axes, true, (**x).clone()))
                }
                _ => None,
            },
            _ => None,
        },
        _ => None,
    }
}

/// Factor from a term's magnitude unit to the SI unit the formulas work in.
fn unit_to_si(unit: &str) -> Option<f64> {
    Some(match unit {
        // The gyro rates stay per hour: `EarthRate` is in rad/h.
        "deg" | "deg.nT" | "deg/hr" | "deg/sqr(hr)" => std::f64::consts::PI / 180.0,
        "-" | "m" | "1/m" | "nT" | "m/s2" => 1.0,
        _ => return None,
    })
}

/// A name of a formula: a station value, a run value, a constant, or a model parameter
/// (converted to the unit the formulas assume: radians per metre for a tortuosity), from
/// the model file or else from `defaults` (then `true`).
fn resolve_name(
    name: &str,
    model: &ModelFile,
    defaults: &[(String, f64, String)],
    gyro: Option<&GyroModes>,
) -> Result<(Expr<Var>, bool), String> {
    let default = defaults.iter().find(|(n, _, _)| n == name);
    match default {
        // Only for a parameter the file does not give: its own value, good or bad, stands.
        Some((_, value, unit)) if !model.parameters.contains_key(name) => {
            let scale = parameter_to_si(unit)
                .ok_or_else(|| format!("parameter '{name}': unit '{unit}' is not known"))?;
            Ok((Expr::Num(value * scale), true))
        }
        _ => resolve_in_file(name, model, gyro).map(|e| (e, false)),
    }
}

/// [`resolve_name`] from the file alone.
fn resolve_in_file(
    name: &str,
    model: &ModelFile,
    gyro: Option<&GyroModes>,
) -> Result<Expr<Var>, String> {
    use StationVar as S;
    let station = |v| Ok(Expr::Leaf(Var::Station(v)));
    let run = |v| Ok(Expr::Leaf(Var::Run(v)));
    match name {
        "Inc" => station(S::Inc),
        "AzT" => station(S::AzT),
        "AzM" => station(S::AzM),
        "Az" => station(S::Az),
        "MD" => station(S::Md),
        "TVD" => station(S::Tvd),
        "MDPrev" => station(S::MdPrev),
        "IncPrev" => station(S::IncPrev),
        "AzPrev" => station(S::AzPrev),
        "Dip" => run(RunVar::Dip),
        "GField" => run(RunVar::GField),
        "BField" => run(RunVar::BField),
        "Lat" => run(RunVar::Lat),
        "EarthRate" => run(RunVar::EarthRate),
        "Pi" => Ok(Expr::Num(std::f64::consts::PI)),
        "RAD" => Ok(Expr::Num(std::f64::consts::PI / 180.0)),
        "TF" => station(S::Tf),
        "NoiseReductionFactor" => run(RunVar::NoiseReduction),
        "XY_Gyro_Drift" => run(RunVar::Accumulator(GyroAxes::Xy, false)),
        "XY_Gyro_Random_Walk" => run(RunVar::Accumulator(GyroAxes::Xy, true)),
        "Z_Gyro_Drift" => run(RunVar::Accumulator(GyroAxes::Z, false)),
        "Z_Gyro_Random_Walk" => run(RunVar::Accumulator(GyroAxes::Z, true)),
        "XYZ_Gyro_Drift" => run(RunVar::Accumulator(GyroAxes::Xyz, false)),
        "XYZ_Gyro_Random_Walk" => run(RunVar::Accumulator(GyroAxes::Xyz, true)),
        "GXYRunningSpeed" | "GZRunningSpeed" | "GXYZRunningSpeed" => {
            let axes = match name {
                "GXYRunningSpeed" => GyroAxes::Xy,
                "GZRunningSpeed" => GyroAxes::Z,
                _ => GyroAxes::Xyz,
            };
            gyro.and_then(|g| g.speed(axes))
                .map(Expr::Num)
                .ok_or_else(|| {
                    format!(
                        "'{name}': the model has no continuous gyro range on the {} axes",
                        axes.name()
                    )
                })
        }
        // SPE 90408 Table 2: Inc - k Cant, k = -1 beyond 90° on a tool that turns.
        "IncCant" => Ok(match gyro.and_then(|g| g.cant) {
            None => Expr::Leaf(Var::Station(S::Inc)),
            Some((cant, false)) => Expr::Call2(
                Fun2::Sub,
                Box::new(Expr::Leaf(Var::Station(S::Inc))),
                Box::new(Expr::Num(cant)),
            ),
            Some((cant, true)) => Expr::Call2(
                Fun2::Sub,
                Box::new(Expr::Leaf(Var::Station(S::Inc))),
                Box::new(Expr::Call2(
                    Fun2::Mul,
                    Box::new(Expr::Num(cant)),
                    Box::new(Expr::Call1(
                        Fun1::TurnSign,
                        Box::new(Expr::Leaf(Var::Station(S::Inc))),
                    )),
                )),
            ),
        }),
        _ => match model.parameters.get(name) {
            Some(p) => {
                let value = p
                    .value
                    .as_f64()
                    .ok_or_else(|| format!("parameter '{name}' is not a number ({})", p.value))?;
                let unit = p.unit.as_deref().unwrap_or("-");
                let scale = parameter_to_si(unit)
                    .ok_or_else(|| format!("parameter '{name}': unit '{unit}' is not known"))?;
                Ok(Expr::Num(value * scale))
            }
            None => Err(format!(
                "unknown variable '{name}' (not a station or field value, and not a parameter of the model)"
            )),
        },
    }
}

/// Factor from a model parameter's unit to the one the formulas use ("Formula for MD in
/// metres": a tortuosity in rad/m).
fn parameter_to_si(unit: &str) -> Option<f64> {
    let rad = std::f64::consts::PI / 180.0;
    Some(match unit {
        "-" | "m" | "rad/m" => 1.0,
        "deg" => rad,
        "deg/100ft" => rad / (100.0 * boresight_types::M_PER_FT),
        "deg/30m" => rad / 30.0,
        "ft" => boresight_types::M_PER_FT,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bundled_model_reads_or_is_refused_by_name() {
        for (id, short) in bundled_names() {
            match ErrorModel::bundled(&id) {
                Ok(m) => {
                    assert!(!m.terms.is_empty() || id == "A030Ua", "{id}");
                    // A short name two files share (`ISCWSA MWD Rev4`: the published
                    // model and the project's copy of it) names the first.
                    let shared = bundled_names().iter().filter(|(_, s)| *s == short).count();
                    if shared == 1 {
                        assert_eq!(ErrorModel::bundled(&short).unwrap().id, m.id); // ok: test
                    }
                }
                // Every bundled model reads: the gyro tools with their survey modes, the
                // inclination-only codes with the default tortuosity.
                Err(e) => panic!("{id}: {e}"),
            }
        }
    }

    /// The default tortuosity is no invention: every bundled model that gives one gives it.
    #[test]
    fn every_given_tortuosity_is_the_default() {
        let mut given = 0;
        for (name, text) in MODELS {
            let m: ModelFile = serde_json::from_str(text).unwrap(); // ok: test
            if let Some(p) = m.parameters.get("XCLTortuosity") {
                given += 1;
                assert_eq!(
                    p.value.as_f64(),
                    Some(XCL_TORTUOSITY_DEG_PER_100FT),
                    "{name}"
                );
                assert_eq!(p.unit.as_deref(), Some("deg/100ft"), "{name}");
            }
        }
        assert!(given >= 20, "{given} models give XCLTortuosity");
        // The two inclination-only tools read, with the default said.
        for id in ["A027Ub", "A028Ub"] {
            let m = ErrorModel::bundled(id).unwrap(); // ok: test
            let names: Vec<_> = m.assumed.iter().map(|a| a.name.as_str()).collect();
            assert_eq!(names, ["XCLTortuosity"], "{id}");
        }
        assert!(ErrorModel::bundled("A001Mc").unwrap().assumed.is_empty()); // ok: test
    }

    /// What lets `check_hash` take a bundled file as verified without hashing it again.
    #[test]
    fn every_bundled_file_is_what_its_hash_declares() {
        let mut declared = 0;
        for (name, text) in MODELS.iter().chain(LIBRARIES) {
            let value: serde_json::Value = serde_json::from_str(text).unwrap(); // ok: test
            let Some(hash) = value.get("hash_value").and_then(|h| h.as_str()) else {
                continue;
            };
            declared += 1;
            let check = check_content_hash(name, text, Some(hash), false);
            assert!(
                matches!(check, Ok(HashCheck::Verified)),
                "{name}: {check:?}"
            );
            assert!(is_bundled(text), "{name}");
            assert!(
                !is_bundled(&String::from(*text)),
                "{name}: a copy is not bundled"
            );
        }
        assert!(declared > 40, "{declared} bundled files declare a hash");
    }

    #[test]
    fn every_file_of_the_models_folder_is_bundled() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
        let mut files = Vec::new();
        for dir in ["generic_iscwsa", "iscwsa", "boresight", "library/iscwsa"] {
            let entries = std::fs::read_dir(root.join(dir)).unwrap(); // ok: test
            for entry in entries {
                let path = entry.unwrap().path(); // ok: test
                if path.extension().is_some_and(|e| e == "json") {
                    files.push(path.file_stem().unwrap().to_string_lossy().to_string()); // ok: test
                }
            }
        }
        let bundled: Vec<String> = MODELS
            .iter()
            .map(|(stem, _)| stem.to_string())
            .chain(
                LIBRARIES
                    .iter()
                    .map(|(id, _)| id.trim_start_matches("iscwsa:").to_string()),
            )
            .collect();
        files.sort();
        let mut sorted = bundled.clone();
        sorted.sort();
        assert_eq!(files, sorted);
    }

    #[test]
    fn a001mc_terms_and_units() {
        let m = ErrorModel::bundled("A001Mc").unwrap(); // ok: test
        assert_eq!(m.id, "generic_iscwsa:A001Mc");
        assert_eq!(m.terms.len(), 35);
        let dec = m.terms.iter().find(|t| t.name == "DEC-OH").unwrap(); // ok: test
        assert!((dec.magnitude - 0.21f64.to_radians()).abs() < 1e-18);
        assert_eq!(dec.propagation, Propagation::Global);
        let xcla = m.terms.iter().find(|t| t.name == "XCLA").unwrap(); // ok: test
        assert!(xcla.position_direct);
        assert_eq!(
            m.declared_hash.as_deref(),
            Some("47d555e11f9860bbae67e282f4bb20a08b1f95a121653345f58633fe3d655e06")
        );
    }

    #[test]
    fn refusals_name_the_term_and_formula() {
        let base = |terms: &str, params: &str| {
            format!(
                r#"{{"metadata":{{"model_id":"t:x"}},"libraries":[{{"id":"iscwsa:rev5"}}],
                "parameters":{{{params}}},"terms":[{terms}]}}"#
            )
        };
        let e = ErrorModel::from_json(
            &base(r#"{"term":"NOPE","magnitude":1}"#, ""),
            "m.json",
            "",
            None,
        )
        .unwrap_err();
        assert!(e.to_string().contains("NOPE"), "{e}");
        let e = ErrorModel::from_json(
            &base(r#"{"term":"GXY-B1R","magnitude":1}"#, ""),
            "m.json",
            "",
            None,
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("GXY-B1R") && e.to_string().contains("no gyro block"),
            "{e}"
        );
        // XCLA without the tortuosity parameter and no default for it: the formula names
        // what it lacks.
        let no_defaults = LoadOptions {
            defaults: Vec::new(),
            ..LoadOptions::default()
        };
        let xcla = base(r#"{"term":"XCLA","magnitude":1}"#, "");
        let e = ErrorModel::from_json_with_options(&xcla, "m.json", "", None, &no_defaults)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("XCLTortuosity") && e.contains("Max(Sin(Abs"),
            "{e}"
        );
        // With the default, it reads and says what it took; a value of the file's own
        // stands, and is not an assumption.
        let m = ErrorModel::from_json(&xcla, "m.json", "", None).unwrap(); // ok: test
        assert_eq!(m.assumed.len(), 1);
        assert_eq!(m.assumed[0].to_string(), "XCLTortuosity=1 deg/100ft");
        let own = base(
            r#"{"term":"XCLA","magnitude":1}"#,
            r#""XCLTortuosity":{"value":2,"unit":"deg/30m"}"#,
        );
        let m = ErrorModel::from_json(&own, "m.json", "", None).unwrap(); // ok: test
        assert!(m.assumed.is_empty());
        let bad_unit = base(
            r#"{"term":"XCLA","magnitude":1}"#,
            r#""XCLTortuosity":{"value":2,"unit":"furlongs"}"#,
        );
        let e = ErrorModel::from_json(&bad_unit, "m.json", "", None).unwrap_err();
        assert!(e.to_string().contains("furlongs"), "{e}");
        let e = ErrorModel::from_json("{", "bad.json", "", None)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("bad.json"), "{e}");
        // Rev 0 terms use the toolface: a survey without one is refused, naming them.
        let rev0 = r#"{"metadata":{"model_id":"t:x"},"libraries":[{"id":"iscwsa:rev0"}],"terms":[{"term":"ABX","magnitude":1},{"term":"DRFR","magnitude":1}]}"#;
        let m = ErrorModel::from_json(rev0, "r.json", "", None).unwrap(); // ok: test
        assert_eq!(m.terms_using(StationVar::Tf), vec!["ABX".to_string()]);
        let (md, inc, azi) = ([0.0, 100.0], [0.0, 0.5], [0.0, 0.5]);
        let survey = crate::Survey::new(&md, &inc, &azi, &md);
        let field = crate::Field::new(9.8, 50_000.0, 1.0);
        let e = crate::propagate(&m, &field, &survey, None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("t:x") && e.contains("ABX") && !e.contains("DRFR"),
            "{e}"
        );
        let tf = [0.0, f64::NAN];
        let e = crate::propagate(&m, &field, &survey.with_toolface(&tf), None).unwrap_err();
        assert!(e.to_string().contains("row 1"), "{e}");
    }
}
