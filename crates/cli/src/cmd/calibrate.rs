//! `boresight calibrate LOG -o PROBE.toml`: a stand run -> the probe's sensor model
//! (domain.md §4). Finds the stills by itself, fits, writes the calibration file in the
//! `axes` form, and prints the residuals before and after and how well each parameter was
//! determined.

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use boresight_formats::calibration::{calibration_file, calibration_report};
use boresight_formats::write_bytes;
use boresight_pipeline::{Log, calibrate_log};
use boresight_solver::calibrate::Reference;

use crate::Outcome;
use crate::args::{AccelUnit, DetectArgs, LogArgs, NorthArgs, finite, positive};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The stand run: a log of many still orientations (MCAP or CSV; depth not needed).
    #[arg(value_name = "LOG")]
    pub log: PathBuf,
    /// The calibration file to write.
    #[arg(short, long, value_name = "PROBE.toml")]
    pub output: PathBuf,
    /// Reference gravity, g.
    #[arg(long, value_name = "G", value_parser = positive, default_value = "1.0")]
    pub ref_gravity: f64,
    /// Reference total field, nT (or --site/--date for WMM).
    #[arg(long, value_name = "NT", value_parser = positive)]
    pub ref_b_total: Option<f64>,
    /// Reference dip, degrees (or --site/--date for WMM).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub ref_dip: Option<f64>,
    #[command(flatten)]
    pub north: NorthArgs,
    #[command(flatten)]
    pub read: LogArgs,
    #[command(flatten)]
    pub detect: DetectArgs,
    /// Unit of the accelerometer readings (JSON and CSV logs).
    #[arg(long, value_enum, default_value_t = AccelUnit::G)]
    pub accel_unit: AccelUnit,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let site = args.north.site_field()?;
    let b_total = args
        .ref_b_total
        .or(site.map(|s| s.b_total))
        .ok_or_else(|| anyhow!("calibrate needs the stand's field: --ref-b-total and --ref-dip, or --site and --date"))?;
    let dip = args
        .ref_dip
        .map(f64::to_radians)
        .or(site.map(|s| s.dip))
        .ok_or_else(|| {
            anyhow!("calibrate needs the stand's dip: --ref-dip, or --site and --date")
        })?;
    let reference = Reference {
        gravity: args.ref_gravity,
        b_total,
        dip,
    };
    let log = Log::open(&args.log)?;
    let run = calibrate_log(
        &log,
        &args.read.options(args.accel_unit),
        args.detect.config(),
        &reference,
    )?;
    for w in run
        .report
        .truncation_warning()
        .iter()
        .chain(&run.report.warnings)
    {
        eprintln!("boresight: warning: {}: {w}", args.log.display());
    }
    let text = calibration_file(&args.log.display().to_string(), &run, &reference);
    write_bytes(&args.output, text.as_bytes())?;
    print!("{}", calibration_report(run.stills, &run.calibration));
    Ok(Outcome::Success)
}
