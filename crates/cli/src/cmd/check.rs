//! `boresight check OUT GOLDEN`: regression check of a result against a golden file,
//! row by row (matched by MD), within position, angle and covariance tolerances.

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use boresight_formats::check::{CovarianceTolerance, Difference, compare_with, report};
use boresight_formats::read_table;

use crate::Outcome;
use crate::args::positive;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The result to check (CSV, Parquet or JSON).
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// The golden file it must match.
    #[arg(value_name = "GOLDEN")]
    pub golden: PathBuf,
    /// Largest allowed difference of MD, TVD, north, east and vertical section.
    #[arg(long, value_name = "M", value_parser = positive, default_value = "0.01")]
    pub tol_pos: f64,
    /// Largest allowed difference of inc, azi, DLS, toolface, azi_mag and dip (degrees).
    #[arg(long, value_name = "DEG", value_parser = positive, default_value = "0.01")]
    pub tol_angle: f64,
    /// Azimuths and toolfaces are not compared where the golden inclination is below this
    /// (degrees): they are undefined for a vertical tool (docs/model.md#the-orthogonal-probe).
    #[arg(long, value_name = "DEG", default_value = "0.5", value_parser = crate::args::finite)]
    pub min_inc_azi: f64,
    /// Covariance columns (nn .. la, any case): a difference passes within this (units²)...
    #[arg(long, value_name = "UNITS2", value_parser = positive, default_value = "5e-5")]
    pub tol_cov: f64,
    /// ... or within this fraction of the golden value (the ISCWSA conformance rule).
    #[arg(long, value_name = "FRACTION", value_parser = positive, default_value = "1e-4")]
    pub tol_cov_rel: f64,
    /// How many of the worst differences to print.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub show: usize,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let out = read_table(&args.output)?;
    let golden = read_table(&args.golden)?;
    let (o, g) = (
        args.output.display().to_string(),
        args.golden.display().to_string(),
    );
    let cmp = compare_with(
        &out,
        &golden,
        args.tol_pos,
        args.tol_angle,
        args.min_inc_azi,
        CovarianceTolerance {
            absolute: args.tol_cov,
            relative: args.tol_cov_rel,
        },
    )
    .map_err(|e| anyhow!("{o} / {g}: {e}"))?;
    print!("{}", report(&cmp, &o, &g, args.show));
    Ok(if cmp.differences.iter().any(Difference::is_failure) {
        Outcome::Differences
    } else {
        Outcome::Success
    })
}
