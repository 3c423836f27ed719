//! `boresight solve RAW -o OUT`: station readings -> angles and QC
//! (docs/reference/commands.md).

use std::path::PathBuf;

use anyhow::{Context, Result};
use boresight_formats::{read_station_readings, write_table_with};
use boresight_pipeline::{PipelineError, run_assumptions, solve_readings, station_assumptions};
use boresight_render::{msa_report, solve_output};
use boresight_solver::Solver;

use crate::Outcome;
use crate::args::{NorthArgs, QcArgs, SensorArgs, TextArgs};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Station readings: CSV with md, gx, gy, gz (g), bx, by, bz (nT), optional temp_c.
    #[arg(value_name = "RAW")]
    pub raw: PathBuf,
    /// Output: .csv, .json, .parquet, .xml (WITSML 1.4.1.1) or .las (LAS 2.0); - for CSV on
    /// standard output.
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    #[command(flatten)]
    pub sensor: SensorArgs,
    #[command(flatten)]
    pub north: NorthArgs,
    #[command(flatten)]
    pub qc: QcArgs,
    #[command(flatten)]
    pub text: TextArgs,
    /// Correct the field by multi-station analysis over all the readings (as `process
    /// --msa`); adds azi_raw.
    #[arg(long)]
    pub msa: bool,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let probe = args.sensor.probe()?;
    let reference = args.qc.reference(&args.north)?;
    let limits = args.qc.limits(&reference);
    let solver = Solver::new(probe, args.sensor.model.into(), reference.north()).with_context(
        || match &args.sensor.calibration {
            Some(p) => p.display().to_string(),
            None => "--model".to_string(),
        },
    )?;
    let readings = read_station_readings(&args.raw, args.sensor.accel_unit.to_g())?;

    let (solved, summary, fit) =
        solve_readings(&readings, &solver, &limits, args.msa).map_err(|source| {
            PipelineError::Msa {
                path: args.raw.clone(),
                source,
            }
        })?;
    let table = solve_output(
        &solved,
        fit.as_ref(),
        &solver,
        args.sensor.calibration.as_deref(),
        &args.raw,
    );
    if let Some(fit) = &fit {
        let mds: Vec<f64> = readings.iter().map(|r| r.md).collect();
        eprint!("{}", msa_report(fit, &mds, None));
    }
    write_table_with(table, &args.output, &args.text.options())?;
    let declination_zero = !reference.declination_known();
    for a in run_assumptions(declination_zero, args.sensor.calibration.is_some()) {
        eprintln!("boresight: warning: {}", crate::hints::assumption(&a));
    }
    let g_totals = solved.iter().map(|s| s.solution.angles.g_total);
    for a in station_assumptions(g_totals, &limits, summary.run_median.as_ref()) {
        let warning = crate::hints::assumption(&a);
        eprintln!("boresight: warning: {}: {warning}", args.raw.display());
    }
    if reference.site.is_some() {
        eprintln!("solve: field: {}", reference.describe());
    }
    eprintln!("solve: {}", summary.line());
    Ok(if args.qc.strict && summary.flagged > 0 {
        Outcome::Flagged
    } else {
        Outcome::Success
    })
}
