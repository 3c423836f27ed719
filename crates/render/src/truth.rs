//! The truth of a simulated run, in `process`'s columns, so that `check` compares a
//! processed log with it directly (what `simulate` writes beside its log).

use boresight_formats::{Table, Values};
use boresight_sim::SurveyRun;
use boresight_solver::forward::Attitude;
use boresight_types::Units;

use crate::process::padded;
use crate::trajectory::trajectory_table;

/// The truth of a simulated survey run in `process`'s columns, so that `check` compares a
/// processed log with it directly. `dip_deg` and `b_total` are the field simulated.
pub fn survey_truth_table(run: &SurveyRun, dip_deg: f64, b_total: f64) -> Table {
    let mut truth = trajectory_table(&run.trajectory.points(), Units::M);
    let offset = run.trajectory.len() - run.truths.len();
    let col = |g: &dyn Fn(&boresight_sim::simulate::TruthStation) -> f64| {
        padded(offset, run.truths.iter().map(|s| Some(g(s))))
    };
    truth.push("toolface", col(&|s| s.toolface.to_degrees()));
    truth.push("azi_mag", col(&|s| s.azimuth_mag.to_degrees()));
    truth.push("dip", col(&|_| dip_deg));
    truth.push("g_total", col(&|_| 1.0));
    truth.push("b_total", col(&|_| b_total));
    truth.push("temp", col(&|s| s.temp));
    truth
}

/// The truth of a simulated continuous run: the plan the probe followed at its first MD and
/// the centres of depth bins of `every` m, in `process`'s columns (no toolface: the tool
/// spins; no DLS: the plan's curvature at a point is not the dog-leg between bins).
pub fn plan_truth_table(
    run: &SurveyRun,
    every: f64,
    dip_deg: f64,
    b_total: f64,
) -> Result<Table, boresight_survey::SurveyError> {
    let (first, last) = match (run.plan.point(0), run.plan.last()) {
        (Some(a), Some(b)) => (a.md, b.md),
        _ => (0.0, 0.0),
    };
    // The tie-in (the first MD) and the bins' centres.
    let mut mds = vec![first];
    let mut k = (first / every).floor();
    while (k + 1.0) * every <= last + 1e-9 {
        let md = (k + 0.5) * every;
        if md > first {
            mds.push(md);
        }
        k += 1.0;
    }
    let points = run.plan.at_mds(&mds)?;
    let mut truth = trajectory_table(&points, Units::M);
    // The plan's own curvature at a point is not the dog-leg between bins: left out.
    truth.columns.retain(|(name, _)| name != "dls");
    // The tie-in row measured nothing (as `process` writes it).
    let measured = |v: f64| padded(1, (1..points.len()).map(|_| Some(v)));
    truth.push("dip", measured(dip_deg));
    truth.push("g_total", measured(1.0));
    truth.push("b_total", measured(b_total));
    Ok(truth)
}

/// The truth of a simulated stand run: the attitude of each orientation.
pub fn stand_truth_table(attitudes: &[Attitude]) -> Table {
    let f = |g: &dyn Fn(&Attitude) -> f64| Values::F64(attitudes.iter().map(g).collect());
    let mut truth = Table::default();
    truth.push("inc", f(&|a| a.inclination.to_degrees()));
    truth.push("azi_mag", f(&|a| a.azimuth.to_degrees()));
    truth.push("toolface", f(&|a| a.toolface.to_degrees()));
    truth
}
