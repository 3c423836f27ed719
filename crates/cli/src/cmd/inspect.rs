//! `boresight inspect LOG`: what a log holds (channels or columns, schema, encoding,
//! counts, rates, time and depth span, gaps, stills found), readable or `--json`.

use std::path::PathBuf;

use anyhow::Result;
use boresight_pipeline::{Log, inspect_log};
use boresight_render::{inspect_json, inspect_text};

use crate::Outcome;
use crate::args::{AccelUnit, DetectArgs, LogArgs};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The probe log (MCAP or CSV).
    #[arg(value_name = "LOG")]
    pub log: PathBuf,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub read: LogArgs,
    #[command(flatten)]
    pub detect: DetectArgs,
    /// Unit of the accelerometer readings (JSON and CSV logs).
    #[arg(long, value_enum, default_value_t = AccelUnit::G)]
    pub accel_unit: AccelUnit,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let log = Log::open(&args.log)?;
    let inspection = inspect_log(
        &log,
        &args.read.options(args.accel_unit),
        args.detect.config(),
    )?;
    let path = args.log.display().to_string();
    if args.json {
        println!("{:#}", inspect_json(&path, &inspection));
    } else {
        print!("{}", inspect_text(&path, &inspection));
    }
    Ok(Outcome::Success)
}
