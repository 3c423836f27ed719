//! What the log targets share: the whole pipeline on a log held in memory, as `process`
//! and `inspect` run it, so that a damaged log is followed past the reader into the
//! station finder and the solver.

use boresight_pipeline::{Log, Settings, StationConfig, StationMode, inspect_log, process_log};
use boresight_formats::calibration_from_toml;
use boresight_solver::{NorthReference, ProbeModel, SolveModel, Solver};

pub fn run_log(name: &str, data: &[u8]) {
    let Ok(log) = Log::from_bytes(name, data.to_vec()) else {
        return;
    };
    // What the progress bar asks of a log before it is read.
    let _ = log.time_span();
    let Ok(spec) = calibration_from_toml(
        include_str!("../../fixtures/solve/probe.toml"),
        "probe.toml".as_ref(),
    ) else {
        return;
    };
    let Ok(probe) = ProbeModel::from_spec(&spec) else {
        return;
    };
    let Ok(solver) = Solver::new(probe, SolveModel::Exact, NorthReference::new(0.06, 0.0)) else {
        return;
    };
    let mut settings = Settings::new(solver);
    for (mode, skip_corrupt) in [(StationMode::Stops, false), (StationMode::Every(2.0), true)] {
        settings.mode = mode;
        settings.read.skip_corrupt = skip_corrupt;
        if let Ok(p) = process_log(&log, &settings, &mut |_| {}) {
            let _ = p.assumptions(&settings);
        }
    }
    let _ = inspect_log(&log, &settings.read, StationConfig::default());
}
