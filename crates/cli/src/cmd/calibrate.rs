//! `boresight calibrate LOG -o PROBE.toml`: a stand run -> the probe's sensor model
//! (docs/guide/calibrate.md, docs/model.md#sensor-model-and-calibration). Finds the stills by itself, fits, writes the calibration file in the
//! `axes` form, and prints the residuals before and after and how well each parameter was
//! determined.

use std::path::PathBuf;

use anyhow::Result;
use boresight_formats::write_bytes;
use boresight_pipeline::{Log, calibrate_log};
use boresight_render::{calibration_file, calibration_report};

use crate::Outcome;
use crate::args::{AccelUnit, DetectArgs, FieldArgs, LogArgs, NorthArgs, setup_error};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The stand run: a log of many still orientations (MCAP or CSV; depth not needed).
    #[arg(value_name = "LOG")]
    pub log: PathBuf,
    /// The calibration file to write.
    #[arg(short, long, value_name = "PROBE.toml")]
    pub output: PathBuf,
    /// The stand's field (or --site/--date for WMM).
    #[command(flatten)]
    pub field: FieldArgs,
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
    let field = args.field.reference(&args.north)?;
    let reference = field.stand().map_err(|e| setup_error(e, None))?;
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
    if field.site.is_some() {
        eprintln!("calibrate: field: {}", field.describe());
    }
    print!("{}", calibration_report(run.stills, &run.calibration));
    Ok(Outcome::Success)
}
