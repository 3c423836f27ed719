//! `boresight calibrate LOG -o PROBE.toml`: a stand run -> the probe's sensor model
//! (domain.md §4). Finds the stills by itself, fits, writes the calibration file in the
//! `axes` form, and prints the residuals before and after and how well each parameter was
//! determined.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Result, anyhow};
use boresight_reader::Log;
use boresight_solver::calibrate::{Calibration, Reference, Residuals, Still, calibrate};
use boresight_solver::stations::{StationFinder, StillDetector};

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

fn residual_lines(label: &str, r: &Residuals) -> String {
    format!(
        "  {label:<7} |g| - G: rms {:.3} mg, worst {:.3} mg   |B| - B: rms {:.2} nT, worst {:.2} nT   dip: rms {:.4}°, worst {:.4}°\n",
        r.gravity.0 * 1e3,
        r.gravity.1 * 1e3,
        r.field.0,
        r.field.1,
        r.dip.0.to_degrees(),
        r.dip.1.to_degrees()
    )
}

/// The report printed after a fit. Pure.
pub fn render(stills: usize, cal: &Calibration) -> String {
    let mut s = format!("calibrate: {stills} stills\nresiduals:\n");
    s.push_str(&residual_lines("before", &cal.before));
    s.push_str(&residual_lines("after", &cal.after));
    s.push_str("parameters (g = T (raw - bias), m = M (raw - bias)), value ± standard error:\n");
    for p in &cal.parameters {
        let _ = writeln!(
            s,
            "  {:<28} {:>16.9} ± {:.3e}",
            p.name, p.value, p.std_error
        );
    }
    if cal.correlations.is_empty() {
        s.push_str("correlations: none above 0.9\n");
    } else {
        s.push_str("worst correlations:\n");
        for (a, b, rho) in cal.correlations.iter().take(8) {
            let _ = writeln!(s, "  {a} ~ {b}: {rho:+.3}");
        }
    }
    for w in &cal.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    s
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
    let finder = StationFinder::Stills(StillDetector::new(args.detect.config()));
    let (stills, report) = crate::cmd::process::find_stations(
        &log,
        &args.read.options(args.accel_unit),
        finder,
        &mut |_| {},
    )?;
    for w in report.truncation_warning().iter().chain(&report.warnings) {
        eprintln!("boresight: warning: {}: {w}", args.log.display());
    }
    let points: Vec<Still> = stills
        .iter()
        .map(|s| Still {
            accel: s.accel,
            mag: s.mag,
        })
        .collect();
    let mut cal =
        calibrate(&points, &reference).map_err(|e| anyhow!("{}: {e}", args.log.display()))?;
    // A fit that cannot meet the invariants says the reference or the stills are wrong.
    if cal.after.field.0 > 100.0 || cal.after.dip.0.to_degrees() > 0.5 {
        cal.warnings.push(format!(
            "the fit leaves {:.0} nT and {:.2}° rms: check --ref-b-total and --ref-dip, and that the stills are still",
            cal.after.field.0,
            cal.after.dip.0.to_degrees()
        ));
    }
    let text = format!(
        "# boresight calibrate {} ({} stills; reference G {} g, B {} nT, dip {}°)\n{}",
        args.log.display(),
        points.len(),
        reference.gravity,
        reference.b_total,
        reference.dip.to_degrees(),
        cal.model.to_toml()
    );
    crate::output::write_bytes(&args.output, text.as_bytes())?;
    print!("{}", render(points.len(), &cal));
    Ok(Outcome::Success)
}
