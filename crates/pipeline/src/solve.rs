//! Station readings already averaged (md, accelerometers, fluxgates) to angles and QC.

use boresight_solver::msa::{self, MsaError, MsaFit, MsaSettings, MsaStation};
use boresight_solver::{QcFlag, QcFlags, QcLimits, SolveModel, Solver, StationSolution, Vector3};
use boresight_types::StationReading;

use crate::run_median::{RunMedian, with_run_median};

/// A reading with its solution and flags.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolvedReading {
    /// The readings solved.
    pub reading: StationReading,
    /// The solution of the corrected field when multi-station analysis is on.
    pub solution: StationSolution,
    /// What QC flagged.
    pub flags: QcFlags,
    /// The solution before the multi-station correction, when it is on.
    pub uncorrected: Option<StationSolution>,
}

/// What a run found, for the summary line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct QcSummary {
    /// Stations solved.
    pub stations: usize,
    /// Stations with at least one flag.
    pub flagged: usize,
    /// How many stations carry each flag, by the flag's name.
    pub per_flag: Vec<(&'static str, usize)>,
    /// Largest |azimuth difference| of the chosen model from the exact solve (radians) and
    /// the MD where it occurs; only for `paper-eq10`.
    pub worst_model_difference: Option<(f64, f64)>,
    /// What B_total and dip were checked against where the reference field gave no value.
    pub run_median: Option<RunMedian>,
}

/// Solves every reading and counts the flags; with `msa`, corrects the field by one
/// multi-station fit over all the readings first (docs/model.md#multi-station-analysis).
pub fn solve_readings(
    readings: &[StationReading],
    solver: &Solver,
    limits: &QcLimits,
    msa: bool,
) -> Result<(Vec<SolvedReading>, QcSummary, Option<MsaFit>), MsaError> {
    let body: Vec<MsaStation> = readings
        .iter()
        .map(|r| {
            let (g, m) = solver.body_vectors(&Vector3::from(r.accel), &Vector3::from(r.mag));
            MsaStation { g, m, skip: false }
        })
        .collect();
    let (fit, solutions) = solve_bodies(&body, solver, limits, msa)?;
    let (limits, run_median) = with_run_median(limits, solutions.iter().map(|(s, _)| &s.angles));
    let mut worst: Option<(f64, f64)> = None;
    let solved: Vec<SolvedReading> = readings
        .iter()
        .zip(solutions)
        .map(|(r, (solution, uncorrected))| {
            if solver.model() != SolveModel::Exact {
                let d = solver
                    .azimuth_error_vs_exact(&Vector3::from(r.accel), &Vector3::from(r.mag))
                    .abs();
                if worst.is_none_or(|(w, _)| d > w) {
                    worst = Some((d, r.md));
                }
            }
            SolvedReading {
                reading: *r,
                solution,
                flags: limits.check(&solution.angles),
                uncorrected,
            }
        })
        .collect();
    let flags: Vec<QcFlags> = solved.iter().map(|s| s.flags).collect();
    let summary = QcSummary {
        run_median,
        ..summarize(&flags, worst)
    };
    Ok((solved, summary, fit))
}

/// A station's solution, and the one before the multi-station correction when there is one.
pub(crate) type Solutions = (StationSolution, Option<StationSolution>);

/// Solves stations from their body vectors; with `msa`, fits one multi-station correction
/// over them first (docs/model.md#multi-station-analysis) and solves the corrected field, keeping the uncorrected
/// solution beside it. Shared by `solve_readings` and `process`'s `solve_and_survey`.
pub(crate) fn solve_bodies(
    body: &[MsaStation],
    solver: &Solver,
    limits: &QcLimits,
    msa: bool,
) -> Result<(Option<MsaFit>, Vec<Solutions>), MsaError> {
    let fit = if msa {
        Some(msa::fit(body, &MsaSettings::from_limits(limits)?)?)
    } else {
        None
    };
    let solutions = body
        .iter()
        .map(|b| {
            let uncorrected = solver.solve_body(&b.g, &b.m);
            match &fit {
                Some(f) => (
                    solver.solve_body(&b.g, &f.correction.apply(&b.m)),
                    Some(uncorrected),
                ),
                None => (uncorrected, None),
            }
        })
        .collect();
    Ok((fit, solutions))
}

/// The flag counts of a run.
pub fn summarize(flags: &[QcFlags], worst: Option<(f64, f64)>) -> QcSummary {
    QcSummary {
        stations: flags.len(),
        flagged: flags.iter().filter(|f| !f.is_empty()).count(),
        per_flag: QcFlag::ALL
            .iter()
            .map(|f| (f.name(), flags.iter().filter(|x| x.contains(*f)).count()))
            .filter(|(_, n)| *n > 0)
            .collect(),
        worst_model_difference: worst,
        run_median: None,
    }
}

impl QcSummary {
    /// "40 stations, all pass QC" or "40 stations, 3 flagged (B 2, DIP 1)", with the eq. 10
    /// difference when there is one.
    pub fn line(&self) -> String {
        let mut s = format!("{} stations", self.stations);
        if self.flagged == 0 {
            s.push_str(", all pass QC");
        } else {
            let detail: Vec<String> = self
                .per_flag
                .iter()
                .map(|(f, n)| format!("{f} {n}"))
                .collect();
            s.push_str(&format!(
                ", {} flagged ({})",
                self.flagged,
                detail.join(", ")
            ));
        }
        if let Some((d, md)) = self.worst_model_difference {
            s.push_str(&format!(
                "; paper-eq10 azimuth differs from the exact solve by up to {:.4}° (MD {md})",
                d.to_degrees()
            ));
        }
        s
    }
}
