//! A probe log to a trajectory through the library, without the CLI:
//!
//! ```sh
//! cargo run -p boresight-pipeline --example process_log -- fixtures/logs/demo_ros2.mcap fixtures/solve/probe.toml 3.5
//! ```

use std::io::Write;

use boresight_pipeline::{Log, Settings, load_probe, process_log};
use boresight_solver::{NorthReference, SolveModel, Solver};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let log = args.next().unwrap_or("fixtures/logs/demo_ros2.mcap".into());
    let probe = args.next().unwrap_or("fixtures/solve/probe.toml".into());
    let declination: f64 = args.next().map_or(Ok(3.5), |d| d.parse())?;

    let solver = Solver::new(
        load_probe(probe.as_ref())?,
        SolveModel::Exact,
        NorthReference::new(declination.to_radians(), 0.0),
    )?;
    let run = process_log(
        &Log::open(log.as_ref())?,
        &Settings::new(solver),
        &mut |_| {},
    )?;

    let mut out = std::io::stdout().lock();
    writeln!(out, "md,inc,azi,tvd,north,east,qc")?;
    let offset = run.tie_in_rows();
    for (k, p) in run.trajectory.points().iter().enumerate() {
        let qc = k
            .checked_sub(offset)
            .map(|i| run.stations[i].flags.to_string());
        writeln!(
            out,
            "{:.2},{:.3},{:.3},{:.2},{:.2},{:.2},{}",
            p.md,
            p.inc.to_degrees(),
            p.azi.to_degrees(),
            p.tvd,
            p.north,
            p.east,
            qc.unwrap_or_default()
        )?;
    }
    Ok(())
}
