//! `boresight.process_log`: a raw probe log through the whole pipeline, as `boresight
//! process` runs it, the table `process_output` shapes; what the run assumed raised as
//! Python warnings.

use std::path::PathBuf;

use boresight_pipeline::{
    Log, OwnTerms, PipelineError, ReadOptions, ReadProgress, ReferenceField, Settings, StationMode,
    UncertaintySettings, load_probe, probe_terms, process_log,
};
use boresight_render::process_output;
use boresight_solver::{ProbeModel, SolveModel, Solver};
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::arrow::to_arrow;
use crate::settings::{self, FieldArgs};
use crate::{errors, warn};

/// The arguments of `process_log`, gathered.
pub struct ProcessArgs {
    pub path: PathBuf,
    pub calibration: Option<PathBuf>,
    pub field: FieldArgs,
    pub accel_unit: String,
    pub stations: Option<f64>,
    pub units: String,
    pub method: String,
    pub tie_in: Option<Vec<f64>>,
    pub vs_azimuth: Option<f64>,
    pub msa: bool,
    pub error_model: Option<String>,
    /// The probe's own terms in place of the model's sensor terms.
    pub calibration_errors: bool,
    pub latitude: Option<f64>,
    pub sigma: Option<f64>,
    pub skip_corrupt: bool,
    /// Called with the fraction of the log read (0..1) every 65 536 samples, when the log
    /// says its time span.
    pub progress: Option<Py<PyAny>>,
}

/// The pipeline's settings from the arguments.
fn settings(a: &ProcessArgs) -> PyResult<Settings> {
    let probe = match &a.calibration {
        Some(p) => load_probe(p).map_err(errors::pipeline)?,
        None => ProbeModel::ideal(),
    };
    let reference = a.field.resolve()?;
    let solver = Solver::new(probe, SolveModel::Exact, reference.north())
        .map_err(|e| errors::input(e.to_string()))?;
    let accel_to_g = crate::readings::accel_to_g(&a.accel_unit)?;
    let mode = match a.stations {
        None => StationMode::Stops,
        Some(bin) if bin.is_finite() && bin > 0.0 => StationMode::Every(bin),
        Some(bin) => {
            return Err(errors::argument(format!(
                "stations={bin}: a bin length in metres above 0, or None for the stops"
            )));
        }
    };
    let mut s = Settings::new(solver);
    s.reference = reference;
    s.calibration = a.calibration.clone();
    s.limits = settings::qc_limits(&reference, None, None, None);
    s.read = ReadOptions {
        accel_to_g,
        skip_corrupt: a.skip_corrupt,
        ..ReadOptions::default()
    };
    s.mode = mode;
    s.tie_in = settings::tie_in(a.tie_in.clone())?.unwrap_or_default();
    s.vs_azimuth = a.vs_azimuth.map(f64::to_radians);
    s.units = settings::units(&a.units)?;
    s.method = settings::method(&a.method)?;
    s.msa = a.msa;
    s.uncertainty = uncertainty(a, &reference)?;
    Ok(s)
}

/// The error model: named, the probe's own (`"calibration"`), or named with the probe's
/// own sensor terms (`calibration_errors`), set up by the pipeline as the command's is.
fn uncertainty(
    a: &ProcessArgs,
    reference: &ReferenceField,
) -> PyResult<Option<UncertaintySettings>> {
    let own = a
        .error_model
        .as_deref()
        .is_some_and(|n| n.eq_ignore_ascii_case(settings::OWN_MODEL));
    if !own && !a.calibration_errors {
        return settings::uncertainty(a.error_model.as_deref(), reference, a.latitude, a.sigma);
    }
    if own && a.calibration_errors {
        return Err(errors::argument(
            "calibration_errors replaces a named model's sensor terms: error_model='calibration' is the probe's own terms already",
        ));
    }
    if a.error_model.is_none() {
        return Err(errors::argument(
            "calibration_errors needs an error_model whose sensor terms it replaces",
        ));
    }
    let terms = if own {
        OwnTerms::Alone
    } else {
        OwnTerms::ReplacingSensorTerms
    };
    let own_terms = probe_terms(a.calibration.as_deref(), terms).map_err(errors::pipeline)?;
    if own {
        let options = settings::options(a.latitude, a.sigma);
        return UncertaintySettings::own_alone(own_terms, reference, &options)
            .map(Some)
            .map_err(errors::setup);
    }
    let mut s = settings::uncertainty(a.error_model.as_deref(), reference, a.latitude, a.sigma)?;
    if let Some(s) = s.as_mut() {
        s.own = Some(own_terms);
    }
    Ok(s)
}

/// Runs the pipeline on one log with the GIL released (taken back only to call
/// `progress`).
pub fn run(py: Python<'_>, a: &ProcessArgs) -> PyResult<PyTable> {
    let settings = settings(a)?;
    let path = a.path.clone();
    let mut failed: Option<PyErr> = None;
    let (table, warnings) = py
        .detach(|| {
            let log = Log::open(&path)?;
            let span = log.time_span().filter(|(start, end)| end > start);
            let mut tick = |r: ReadProgress| {
                if let (Some(callback), Some((start, end)), None) = (&a.progress, span, &failed) {
                    let done = (r.t_ns - start) as f64 / (end - start) as f64;
                    let fraction = done.clamp(0.0, 1.0);
                    if let Err(e) = Python::attach(|py| callback.call1(py, (fraction,))) {
                        failed = Some(e);
                    }
                }
            };
            let p = process_log(&log, &settings, &mut tick)?;
            let mut warnings: Vec<String> = settings
                .assumptions()
                .iter()
                .map(|a| a.to_string())
                .collect();
            warnings.extend(p.assumptions(&settings).iter().map(|a| a.to_string()));
            warnings.extend(p.report.truncation_warning());
            warnings.extend(p.report.warnings.iter().cloned());
            Ok::<_, PipelineError>((process_output(&p, &settings, &path), warnings))
        })
        .map_err(errors::pipeline)?;
    if let Some(e) = failed {
        return Err(e);
    }
    for w in warnings {
        warn(py, &format!("{}: {w}", a.path.display()))?;
    }
    to_arrow(table)
}
