//! Synthetic probe logs, for fixtures, tests and demos: a survey run along a well plan
//! ([`survey_run`]) or a stand run of many still orientations ([`simulate::stand_run`]),
//! through the forward sensor model of `boresight-solver`, with the truth of each. The
//! samples are written as a log by `boresight_formats::log_writer`; nothing here reads or
//! writes a file.
//!
//! ```
//! use boresight_sim::simulate::RunShape;
//! use boresight_sim::{demo_plan, survey_run};
//! use boresight_solver::{EarthField, ProbeModel};
//!
//! let field = EarthField { gravity: 1.0, b_total: 50_000.0, dip: 65f64.to_radians() };
//! let mut samples = 0;
//! let run = survey_run(&demo_plan(), 100.0, RunShape::default(), &ProbeModel::ideal(), &field, 0.0, 1, &mut |_| samples += 1)?;
//! // A stop every 100 m of the 1200 m demo well, and at its end.
//! assert_eq!(run.truths.len(), 12);
//! assert!(samples > 10_000);
//! let td = run.trajectory.last().ok_or("no stations")?;
//! assert!((td.md - 1200.0).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

pub mod simulate;

use boresight_solver::{EarthField, ProbeModel};
use boresight_survey::{Method, Station, SurveyError, TieIn, Trajectory};
use boresight_types::Sample;

use crate::simulate::{RunShape, TruthStation, simulate_run};

/// What went wrong making a run.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("the plan: {0}")]
    /// The plan could not be computed.
    Plan(SurveyError),
    #[error("the truth: {0}")]
    /// The truth could not be computed along the plan.
    Truth(SurveyError),
    #[error("the plan needs at least two stations")]
    /// A plan of fewer than two stations.
    ShortPlan,
}

/// The built-in demo plan: vertical to 300 m, a build to 45° at 750 m, held to 1200 m,
/// all on azimuth 60°.
pub fn demo_plan() -> Vec<Station> {
    let azi = 60f64.to_radians();
    [(0.0, 0.0), (300.0, 0.0), (750.0, 45.0), (1200.0, 45.0)]
        .into_iter()
        .map(|(md, inc): (f64, f64)| Station {
            md,
            inc: inc.to_radians(),
            azi,
        })
        .collect()
}

/// A simulated survey run and its truth.
#[derive(Debug)]
pub struct SurveyRun {
    /// The stations where the winch stopped, with the attitude there.
    pub truths: Vec<TruthStation>,
    /// The true stations by minimum curvature from the origin: what `process` should find.
    pub trajectory: Trajectory,
    /// The plan the probe followed (minimum curvature between its stations): the truth of
    /// a continuous log at any MD.
    pub plan: Trajectory,
}

/// Runs the probe along `plan` (minimum curvature between its stations, from its first),
/// stopping every `stop_every` metres and at the end; `shape` gives the rest of the run
/// (its start, end and stops are set here). Every sample goes to `emit`.
#[allow(clippy::too_many_arguments)]
pub fn survey_run(
    plan: &[Station],
    stop_every: f64,
    shape: RunShape,
    probe: &ProbeModel,
    field: &EarthField,
    declination: f64,
    seed: u64,
    emit: &mut dyn FnMut(Sample),
) -> Result<SurveyRun, SimError> {
    let (Some(first), Some(last)) = (plan.first(), plan.last()) else {
        return Err(SimError::ShortPlan);
    };
    let t = Trajectory::compute(
        plan,
        &TieIn {
            inc: first.inc,
            azi: first.azi,
            md: first.md,
            ..TieIn::default()
        },
        Method::MinimumCurvature,
    )
    .map_err(SimError::Plan)?;
    let (first, last) = (first.md, last.md);
    let mut stops = Vec::new();
    let mut md = first + stop_every;
    while md <= last + 1e-9 {
        stops.push(md.min(last));
        md += stop_every;
    }
    let shape = RunShape {
        start_md: first,
        end_md: last,
        stops,
        ..shape
    };
    let direction = |md: f64| {
        t.at_md(md.clamp(first, last))
            .map(|p| (p.inc, p.azi))
            .unwrap_or((0.0, 0.0))
    };
    let truths = simulate_run(&shape, probe, field, declination, &direction, seed, emit);
    let stations: Vec<Station> = truths
        .iter()
        .map(|s| Station {
            md: s.md,
            inc: s.inclination,
            azi: s.azimuth,
        })
        .collect();
    // A continuous run (no stops) has no station truth: the plan is its truth.
    let trajectory = if stations.is_empty() {
        t.clone()
    } else {
        Trajectory::compute(&stations, &TieIn::default(), Method::MinimumCurvature)
            .map_err(SimError::Truth)?
    };
    Ok(SurveyRun {
        truths,
        trajectory,
        plan: t,
    })
}
