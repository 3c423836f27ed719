//! The probe's own uncertainty (docs/model.md#the-probes-own-uncertainty): the error
//! sources of this probe's calibration and of its stations' noise, as terms of an error
//! model built for one run's stations, propagated by the same engine as the ISCWSA models.
//!
//! - The calibration's parameter covariance Σ_p becomes independent systematic sources:
//!   with D the parameters' standard deviations and R = D⁻¹ Σ_p D⁻¹ = Σ μ u uᵀ their
//!   correlation matrix, source i has magnitude √μ_i and, at station k, the weights
//!   `J_k D u_i` (J_k = ∂(I, A)/∂p there). Σ_i of their covariances is J Σ_p Jᵀ exactly:
//!   the parameters' correlations are kept. (The correlation matrix rather than Σ_p itself
//!   is decomposed because the parameters' variances span twenty orders of magnitude.)
//! - Under multi-station analysis, the fit's covariance enters the same way (sources
//!   `MSA01`..., the rates through the corrected field), and the calibration's and the
//!   noise's rates are taken through the correction too. The fit absorbs part of the
//!   calibration's fluxgate errors (a body-frame bias is what both estimate); taking the two
//!   as independent overstates the sum by at most that shared part.
//! - Each station's noise is random: for a still, each raw axis's standard error of the
//!   mean (σ/√n) through the station's ∂(I, A)/∂reading; for a window estimated sample by
//!   sample, its noise floor (`inc_floor`, `azi_floor`).

use boresight_solver::Solver;
use boresight_solver::msa::MsaFit;
use boresight_solver::sensitivity::{
    AngleRates, CalibrationParameter, InverseMaps, correction_rates, parameter_rates, reading_rates,
};
use boresight_types::angle::wrap_pi;
use boresight_types::calibration::CalibrationUncertainty;
use boresight_uncertainty::{ErrorModel, Propagation, Term};
use nalgebra::{DMatrix, SymmetricEigen};
use rayon::prelude::*;

use crate::process::SolvedStation;

/// How the probe's own terms enter a run's error model.
#[derive(Debug, Clone, PartialEq)]
pub enum OwnTerms {
    /// The probe's terms alone (`--error-model calibration`).
    Alone,
    /// The base model's other terms, its accelerometer and magnetometer terms replaced.
    ReplacingSensorTerms,
}

/// The probe's own uncertainty as the run was set up with it: the calibration's
/// covariance, its parameters parsed, and how it enters the model.
#[derive(Debug, Clone, PartialEq)]
pub struct OwnUncertainty {
    /// The calibration file's `[uncertainty]` section.
    pub calibration: CalibrationUncertainty,
    /// Its parameters, in its order.
    pub parameters: Vec<CalibrationParameter>,
    /// Alone, or replacing the base model's sensor terms.
    pub terms: OwnTerms,
}

/// Why the probe's own uncertainty cannot be set up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OwnUncertaintyError {
    /// The calibration file has no `[uncertainty]` section.
    #[error(
        "{file} has no [uncertainty] section, the stand fit's covariance that the probe's own uncertainty is built from: calibrate writes it; recalibrate from the stand run"
    )]
    NoSection {
        /// The calibration file.
        file: String,
    },
    /// No calibration file was given.
    #[error("the probe's own uncertainty needs its calibration file")]
    NoCalibration,
    /// A parameter the sensitivity does not know.
    #[error("{file}: [uncertainty] names {name}, which is no parameter of the inverse maps")]
    UnknownParameter {
        /// The calibration file.
        file: String,
        /// The name.
        name: String,
    },
    /// The base model has no sensor terms to replace.
    #[error("{model} has no accelerometer or magnetometer terms for the probe's own to replace")]
    NothingToReplace {
        /// The base model's id.
        model: String,
    },
}

/// The probe's own terms of a run from its calibration file (its `[uncertainty]` section):
/// refused, saying why, without a file or without the section.
pub fn probe_terms(
    calibration: Option<&std::path::Path>,
    terms: OwnTerms,
) -> Result<OwnUncertainty, crate::PipelineError> {
    let path = calibration.ok_or(OwnUncertaintyError::NoCalibration)?;
    let (_, section) = crate::load_calibration(path)?;
    Ok(OwnUncertainty::new(
        &path.display().to_string(),
        section,
        terms,
    )?)
}

impl OwnUncertainty {
    /// Checks a calibration's section: every parameter one the sensitivity knows.
    pub fn new(
        file: &str,
        calibration: Option<CalibrationUncertainty>,
        terms: OwnTerms,
    ) -> Result<Self, OwnUncertaintyError> {
        let calibration = calibration.ok_or_else(|| OwnUncertaintyError::NoSection {
            file: file.to_string(),
        })?;
        let parameters = calibration
            .parameters
            .iter()
            .map(|name| {
                CalibrationParameter::parse(name).ok_or_else(|| {
                    OwnUncertaintyError::UnknownParameter {
                        file: file.to_string(),
                        name: name.clone(),
                    }
                })
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            calibration,
            parameters,
            terms,
        })
    }
}

/// Whether an ISCWSA term is one of the sensor terms a calibration determines: the
/// accelerometer and magnetometer biases, scale factors and misalignments (`ABXY-TI1S`,
/// `ABZ`, `ASZ`, `MBXY-TI2S`, `MSZ`, their axial-interference-corrected forms `ABIXY-..`,
/// `MSIX`, .., and the accelerometer terms of the gyro and inclination-only models,
/// `AXY-..`, `AXYZ-MIS`, ..). The tool-in-hole misalignments (`XYM1`.., `MX`, `MY`) and
/// sag stay: they are the probe's axis against the hole's, which no stand run sees.
pub fn is_sensor_term(name: &str) -> bool {
    ["AB", "AS", "MB", "MS", "AXY-", "AXYZ-"]
        .iter()
        .any(|p| name.starts_with(p))
}

/// An error model built for one run's stations.
#[derive(Debug, Clone)]
pub struct OwnModel {
    /// The model evaluated: the probe's terms (and the base's others).
    pub model: ErrorModel,
    /// The base model's terms the probe's replaced.
    pub replaced: Vec<String>,
}

/// The weights of one source at every row: ∂I, ∂A and ∂t (north, east, down).
struct Columns([Vec<f64>; 5]);

impl Columns {
    fn new(rows: usize, tie_in_rows: usize) -> Self {
        let mut c = Columns(std::array::from_fn(|_| Vec::with_capacity(rows)));
        for _ in 0..tie_in_rows {
            c.push(
                &AngleRates {
                    inclination: 0.0,
                    azimuth: 0.0,
                    direction: nalgebra::Vector3::zeros(),
                },
                0.0,
            );
        }
        c
    }

    fn push(&mut self, r: &AngleRates, scale: f64) {
        self.0[0].push(r.inclination * scale);
        self.0[1].push(r.azimuth * scale);
        for (i, x) in r.direction.iter().enumerate() {
            self.0[2 + i].push(x * scale);
        }
    }
}

/// The model for one run: the probe's calibration sources (systematic) and its stations'
/// noise (random), alone or with `base`'s other terms. `stations` are the run's, in the
/// trajectory's order below its `tie_in_rows` inserted rows.
pub fn own_model(
    own: &OwnUncertainty,
    base: &ErrorModel,
    solver: &Solver,
    stations: &[SolvedStation],
    tie_in_rows: usize,
    msa: Option<&MsaFit>,
) -> Result<OwnModel, OwnUncertaintyError> {
    let rows = tie_in_rows + stations.len();
    let maps = InverseMaps::of(solver.probe()).with_correction(msa.map(|f| f.correction));
    let (sources, described) = calibration_sources(
        &own.calibration.parameters,
        &own.calibration.covariance,
        "calibration",
    );
    let mut given: Vec<Vec<f64>> = Vec::new();
    let mut terms = Vec::new();
    let mut add = |name: String, description: String, propagation, magnitude, c: Columns| {
        let first = given.len();
        given.extend(c.0);
        terms.push(Term::given(
            name,
            description,
            propagation,
            magnitude,
            std::array::from_fn(|i| first + i),
        ));
    };
    // Each station's rates for every parameter, once.
    let offsets: Vec<f64> = stations
        .iter()
        .map(|s| wrap_pi(s.solution.azimuth - s.solution.angles.azimuth_mag))
        .collect();
    // Stations are independent: their rates are worked out in parallel (rayon).
    let rates: Vec<Vec<AngleRates>> = stations
        .par_iter()
        .zip(&offsets)
        .map(|(s, &off)| parameter_rates(&maps, &own.parameters, &s.raw.accel, &s.raw.mag, off))
        .collect();
    for (i, ((magnitude, vector), description)) in sources.iter().zip(described).enumerate() {
        let mut c = Columns::new(rows, tie_in_rows);
        for r in &rates {
            let combined = combine(r, vector);
            c.push(&combined, 1.0);
        }
        add(
            format!("CAL{:02}", i + 1),
            description,
            Propagation::Systematic,
            *magnitude,
            c,
        );
    }
    if let Some(fit) = msa {
        let names: Vec<String> = fit
            .terms
            .iter()
            .map(|t| format!("msa.{}", t.name()))
            .collect();
        let n = fit.terms.len();
        let covariance: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| fit.correlations[i * n + j] * fit.std_errors[i] * fit.std_errors[j])
                    .collect()
            })
            .collect();
        let (sources, described) = calibration_sources(&names, &covariance, "multi-station fit");
        let rates: Vec<Vec<AngleRates>> = stations
            .iter()
            .zip(&offsets)
            .map(|(s, &off)| correction_rates(&maps, &fit.terms, &s.raw.accel, &s.raw.mag, off))
            .collect();
        for (i, ((magnitude, vector), description)) in sources.iter().zip(described).enumerate() {
            let mut c = Columns::new(rows, tie_in_rows);
            for r in &rates {
                c.push(&combine(r, vector), 1.0);
            }
            add(
                format!("MSA{:02}", i + 1),
                description,
                Propagation::Systematic,
                *magnitude,
                c,
            );
        }
    }
    // The stations' noise: six raw axes for stills, the floor for sample-by-sample windows.
    let readings: Vec<[AngleRates; 6]> = stations
        .par_iter()
        .zip(&offsets)
        .map(|(s, &off)| reading_rates(&maps, &s.raw.accel, &s.raw.mag, off))
        .collect();
    for (axis, name) in [
        "NOISE-AX", "NOISE-AY", "NOISE-AZ", "NOISE-MX", "NOISE-MY", "NOISE-MZ",
    ]
    .into_iter()
    .enumerate()
    {
        let mut c = Columns::new(rows, tie_in_rows);
        for (s, r) in stations.iter().zip(&readings) {
            let std = if axis < 3 {
                s.raw.accel_std[axis]
            } else {
                s.raw.mag_std[axis - 3]
            };
            let n = f64::from(s.raw.samples);
            let se = if s.raw.floor.is_some() || n < 2.0 || !std.is_finite() {
                0.0
            } else {
                std / n.sqrt()
            };
            c.push(&r[axis], se);
        }
        add(
            name.into(),
            format!(
                "station noise: the mean's standard error on raw axis {}",
                &name[6..]
            ),
            Propagation::Random,
            1.0,
            c,
        );
    }
    if stations.iter().any(|s| s.raw.floor.is_some()) {
        for (which, name) in [(0, "NOISE-INC"), (1, "NOISE-AZI")] {
            let mut c = Columns::new(rows, tie_in_rows);
            for s in stations {
                let (i, a) = (s.solution.angles.inclination, s.solution.azimuth);
                let floor = s
                    .raw
                    .floor
                    .map_or(0.0, |f| if which == 0 { f.inclination } else { f.azimuth });
                let floor = if floor.is_finite() { floor } else { 0.0 };
                let r = if which == 0 {
                    AngleRates::of_angles(1.0, 0.0, i, a)
                } else {
                    AngleRates::of_angles(0.0, 1.0, i, a)
                };
                c.push(&r, floor);
            }
            add(
                name.into(),
                "station noise floor of a sample-by-sample estimate".into(),
                Propagation::Random,
                1.0,
                c,
            );
        }
    }
    let (mut all, replaced, id, long) = match own.terms {
        OwnTerms::Alone => (
            Vec::new(),
            Vec::new(),
            "calibration".to_string(),
            "the probe's own: its calibration's covariance and its stations' noise".to_string(),
        ),
        OwnTerms::ReplacingSensorTerms => {
            let (replaced, kept): (Vec<Term>, Vec<Term>) = base
                .terms
                .iter()
                .cloned()
                .partition(|t| is_sensor_term(&t.name));
            if replaced.is_empty() {
                return Err(OwnUncertaintyError::NothingToReplace {
                    model: base.id.clone(),
                });
            }
            (
                kept,
                replaced.into_iter().map(|t| t.name).collect(),
                format!("{}+calibration", base.id),
                format!(
                    "{}, its sensor terms replaced by the probe's own",
                    base.long_name
                ),
            )
        }
    };
    // The base's terms read no given columns: theirs come first, the probe's after.
    all.extend(terms);
    let mut model = ErrorModel::from_terms(&id, &long, all, given);
    if own.terms == OwnTerms::ReplacingSensorTerms {
        model.short_name = format!("{}+calibration", base.short_name);
        model.revision = base.revision.clone();
        model.library = format!("{} + boresight:own", base.library);
        model.surface_allowance = base.surface_allowance;
    }
    Ok(OwnModel { model, replaced })
}

/// `Σ_j r_j v_j`: a source's rates from the parameters'.
fn combine(rates: &[AngleRates], vector: &[f64]) -> AngleRates {
    let mut out = AngleRates {
        inclination: 0.0,
        azimuth: 0.0,
        direction: nalgebra::Vector3::zeros(),
    };
    for (r, v) in rates.iter().zip(vector) {
        out.inclination += r.inclination * v;
        out.azimuth += r.azimuth * v;
        out.direction += r.direction * *v;
    }
    out
}

/// The independent sources of a parameter covariance: (magnitude, parameter vector) with
/// Σ_p = Σ magnitude² vector vectorᵀ, largest first, and a description of each (its
/// strongest parameters). Sources of no variance are left out.
fn calibration_sources(
    parameters: &[String],
    covariance: &[Vec<f64>],
    what: &str,
) -> (Vec<(f64, Vec<f64>)>, Vec<String>) {
    let n = parameters.len();
    let sd: Vec<f64> = (0..n).map(|i| covariance[i][i].max(0.0).sqrt()).collect();
    let correlation = DMatrix::from_fn(n, n, |i, j| {
        if sd[i] > 0.0 && sd[j] > 0.0 {
            covariance[i][j] / (sd[i] * sd[j])
        } else {
            0.0
        }
    });
    let eigen = SymmetricEigen::new(correlation);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
    let mut sources = Vec::new();
    let mut described = Vec::new();
    for k in order {
        let mu = eigen.eigenvalues[k];
        if mu.is_nan() || mu <= 1e-14 {
            continue;
        }
        let u = eigen.eigenvectors.column(k);
        let vector: Vec<f64> = (0..n).map(|i| sd[i] * u[i]).collect();
        let mut strongest: Vec<usize> = (0..n).collect();
        strongest.sort_by(|&a, &b| u[b].abs().total_cmp(&u[a].abs()));
        let names: Vec<String> = strongest
            .iter()
            .take(2)
            .filter(|&&i| u[i].abs() >= 0.3)
            .map(|&i| format!("{} {:+.2}", parameters[i], u[i]))
            .collect();
        described.push(format!("{what} eigenvector: {}", names.join(", ")));
        sources.push((mu.sqrt(), vector));
    }
    (sources, described)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sensor_terms_are_the_biases_and_scale_factors() {
        for name in [
            "ABXY-TI1S",
            "ABZ",
            "ASXY-TI3S",
            "ASZ",
            "MBXY-TI2S",
            "MBZ",
            "MSZ",
            "ABIXY-TI1S",
            "MSIX",
            "AXYZ-MIS",
            "AXY-SF",
        ] {
            assert!(is_sensor_term(name), "{name}");
        }
        for name in [
            "AMIL", "XYM1", "SAGE", "DRFR", "DEC-U", "DBH-OS", "MDI-U", "MX", "GXYZ-MIS",
            "ROT-ASXY",
        ] {
            assert!(!is_sensor_term(name), "{name}");
        }
    }

    /// The sources' outer products sum back to the covariance they came from.
    #[test]
    fn the_sources_reproduce_the_covariance() {
        let cov = vec![
            vec![4e-12, 1e-9, 0.0],
            vec![1e-9, 1e-3, -2e-4],
            vec![0.0, -2e-4, 2e-3],
        ];
        let names = ["a", "b", "c"].map(String::from);
        let (sources, described) = calibration_sources(&names, &cov, "test");
        assert_eq!(sources.len(), described.len());
        for i in 0..3 {
            for j in 0..3 {
                let sum: f64 = sources.iter().map(|(m, v)| m * m * v[i] * v[j]).sum();
                let scale = (cov[i][i] * cov[j][j]).sqrt();
                assert!(
                    (sum - cov[i][j]).abs() < 1e-12 * scale,
                    "{i},{j}: {sum} vs {}",
                    cov[i][j]
                );
            }
        }
    }
}
