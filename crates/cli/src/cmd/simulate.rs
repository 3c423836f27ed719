//! `boresight simulate ... -o LOG`: a synthetic probe log from a well plan and a sensor
//! model, with the truth beside it (`<LOG>.truth.csv`, the columns of `process`, so that
//! `check` compares a processed log with it directly). Deterministic with `--seed`.

use std::io::BufWriter;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use boresight_formats::log_writer::{LogFormat, LogWriter, McapOptions};
use boresight_formats::{persist, read_survey, temp_beside, write_table};
use boresight_pipeline::{Sample, Units, load_probe};
use boresight_render::{plan_truth_table, stand_truth_table, survey_truth_table};
use boresight_sim::simulate::{RunShape, StandShape, stand_run};
use boresight_sim::{demo_plan, survey_run};
use boresight_solver::{EarthField, ProbeModel};
use boresight_survey::Station;

use crate::Outcome;
use crate::args::{finite, positive, stem};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LogFormatArg {
    /// CSV (time_s, gx..bz, md_m, temp_c).
    Csv,
    /// MCAP with JSON messages on /probe/* (jsonschema schemas).
    Json,
    /// MCAP as a ROS 2 recorder writes it (sensor_msgs Imu, MagneticField; std_msgs Float64).
    Ros2,
}

/// `--interference AXIAL[,X,Y]` (nT, body frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interference {
    pub axial: f64,
    pub x: f64,
    pub y: f64,
}

fn parse_interference(text: &str) -> Result<Interference, String> {
    let v: Vec<f64> = text
        .split(',')
        .map(crate::args::finite)
        .collect::<Result<_, _>>()?;
    match v.as_slice() {
        [axial] => Ok(Interference {
            axial: *axial,
            x: 0.0,
            y: 0.0,
        }),
        [axial, x, y] => Ok(Interference {
            axial: *axial,
            x: *x,
            y: *y,
        }),
        _ => Err("AXIAL or AXIAL,X,Y (nT)".into()),
    }
}

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Well plan: CSV (or Parquet) of md, inc, azi (true north), metres. Default: a demo
    /// well (vertical to 300 m, build 3°/30 m to 45° on 60°, hold to 1200 m).
    #[arg(long, value_name = "PLAN")]
    pub plan: Option<PathBuf>,
    /// The simulated probe's sensor model (TOML); absent = an ideal orthogonal probe.
    #[arg(long, value_name = "PROBE.toml")]
    pub calibration: Option<PathBuf>,
    /// Total field, nT.
    #[arg(long, value_name = "NT", value_parser = positive, default_value = "50000")]
    pub b_total: f64,
    /// Dip, degrees (positive down).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true, default_value = "65")]
    pub dip: f64,
    /// Declination, degrees east: the log's magnetic azimuth is the plan's true azimuth less it.
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true, default_value = "0")]
    pub declination: f64,
    /// Stop every M of MD for a survey station.
    #[arg(long, value_name = "M", value_parser = positive, default_value = "30")]
    pub stop_every: f64,
    /// Seconds the winch stands at each station.
    #[arg(long, value_name = "S", value_parser = positive, default_value = "12")]
    pub stop_seconds: f64,
    /// Winch speed, m/s.
    #[arg(long, value_name = "M/S", value_parser = positive, default_value = "1.5")]
    pub speed: f64,
    /// Sensor sample rate, Hz.
    #[arg(long, value_name = "HZ", value_parser = positive, default_value = "50")]
    pub rate: f64,
    /// Depth and temperature are written every N sensor samples (MCAP).
    #[arg(long, value_name = "N", default_value_t = 5)]
    pub slow_every: u64,
    /// Accelerometer noise, g (1σ).
    #[arg(long, value_name = "G", value_parser = finite, default_value = "0.0002")]
    pub noise_g: f64,
    /// Fluxgate noise, nT (1σ).
    #[arg(long, value_name = "NT", value_parser = finite, default_value = "5")]
    pub noise_nt: f64,
    /// Extra accelerometer scatter while moving, g (1σ).
    #[arg(long, value_name = "G", value_parser = finite, default_value = "0.002")]
    pub vibration_g: f64,
    /// Toolface turn while moving, degrees per second.
    #[arg(long, value_name = "DEG/S", value_parser = finite, allow_hyphen_values = true, default_value = "10")]
    pub toolface_rate: f64,
    /// A stand run for calibration instead: this many still orientations, no depth.
    #[arg(long, value_name = "N")]
    pub stand: Option<usize>,
    /// Extra fluxgate noise while the tool moves, 1σ nT.
    #[arg(long, value_name = "NT", value_parser = finite, default_value = "0")]
    pub moving_noise_nt: f64,
    /// Write the truth every M of MD (at the centres of `process --stations every:M`'s
    /// bins, from the plan the probe followed) instead of at the stops: for continuous logs.
    #[arg(long, value_name = "M", value_parser = positive)]
    pub truth_every: Option<f64>,
    /// A field that moves with the tool (a magnetised drill string), nT in the body frame:
    /// along the axis, and optionally cross-axial x and y.
    #[arg(long, value_name = "AXIAL[,X,Y]", value_parser = parse_interference, allow_hyphen_values = true)]
    pub interference: Option<Interference>,
    /// Seed of the noise and toolfaces.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Log format: csv for a .csv output; json (the default) or ros2 for a .mcap one. A
    /// format that the extension contradicts is refused.
    #[arg(long, value_enum)]
    pub format: Option<LogFormatArg>,
    /// Leave out the MCAP summary and index (as a recorder that lost power).
    #[arg(long)]
    pub no_summary: bool,
    /// The log to write: .csv or .mcap.
    #[arg(short, long, value_name = "LOG")]
    pub output: PathBuf,
}

/// The demo plan: vertical to 300 m, build at 3°/30 m to 45° on azimuth 60°, hold to 1200 m.
fn plan(args: &Args) -> Result<Vec<Station>> {
    match &args.plan {
        None => Ok(demo_plan()),
        Some(p) => {
            // The simulator works in metres: a plan that declares another unit (WITSML, a
            // Parquet file of this tool) is converted, MDs and all.
            let mut s = read_survey(p)?;
            if let Some(declared) = s.convert_to(Units::M) {
                eprintln!(
                    "{}: depths in {}, converted to m",
                    p.display(),
                    declared.name()
                );
            }
            Ok((0..s.md.len())
                .map(|i| Station {
                    md: s.md[i],
                    inc: s.inc[i].to_radians(),
                    azi: s.azi[i].to_radians(),
                })
                .collect())
        }
    }
}

fn log_format(args: &Args) -> Result<LogFormat> {
    match args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("csv") => match args.format {
            None | Some(LogFormatArg::Csv) => Ok(LogFormat::Csv),
            Some(f) => bail!(
                "--format {} writes MCAP but -o {} names a .csv file: give a .mcap name, or \
                 --format csv",
                format_name(f),
                args.output.display()
            ),
        },
        Some("mcap") => match args.format {
            None | Some(LogFormatArg::Json) => Ok(LogFormat::McapJson),
            Some(LogFormatArg::Ros2) => Ok(LogFormat::McapRos2),
            Some(LogFormatArg::Csv) => bail!(
                "--format csv writes CSV but -o {} names a .mcap file: give a .csv name, or \
                 --format json or ros2",
                args.output.display()
            ),
        },
        _ => bail!("{}: the log is .csv or .mcap", args.output.display()),
    }
}

/// Steps of the progress bar.
const PROGRESS_STEPS: u64 = 1000;

/// The steps done at `fraction` of the run (clamped: an estimate may overshoot).
fn progress_steps(fraction: f64) -> u64 {
    if fraction.is_finite() {
        (fraction.clamp(0.0, 1.0) * PROGRESS_STEPS as f64) as u64
    } else {
        0
    }
}

/// The option's spelling of a log format, for messages.
fn format_name(f: LogFormatArg) -> &'static str {
    match f {
        LogFormatArg::Csv => "csv",
        LogFormatArg::Json => "json",
        LogFormatArg::Ros2 => "ros2",
    }
}

/// `<LOG stem>.truth.csv` beside the log.
pub fn truth_path(log: &Path) -> PathBuf {
    log.with_file_name(format!("{}.truth.csv", stem(log)))
}

pub fn run(args: &Args) -> Result<Outcome> {
    let probe = match &args.calibration {
        Some(p) => load_probe(p)?,
        None => ProbeModel::ideal(),
    };
    let field = EarthField {
        gravity: 1.0,
        b_total: args.b_total,
        dip: args.dip.to_radians(),
    };
    let format = log_format(args)?;
    let declination = args.declination.to_radians();
    let tmp = temp_beside(&args.output)?;
    let options = McapOptions {
        summary: !args.no_summary,
        ..McapOptions::default()
    };
    let file = tmp
        .reopen()
        .with_context(|| args.output.display().to_string())?;
    let stand = args.stand.is_some();
    let mut writer = LogWriter::new(
        BufWriter::new(file),
        format,
        &options,
        !stand,
        true,
        args.slow_every,
    )
    .map_err(|e| anyhow!("{}: {e}", args.output.display()))?;
    // Progress as the fraction of the plan's MD reached, or of a stand's samples written.
    let plan = if stand { Vec::new() } else { plan(args)? };
    let total_md = plan.last().map_or(0.0, |p| p.md);
    let stand_samples = args
        .stand
        .map(|n| n as f64 * (args.stop_seconds + 3.0) * args.rate);
    let progress = crate::progress::delayed_bar(PROGRESS_STEPS, "simulating");
    let (mut written, mut shown) = (0u64, 0u64);
    let mut write_error = None;
    let mut emit = |s: Sample| {
        if write_error.is_none()
            && let Err(e) = writer.write(&s)
        {
            write_error = Some(e);
        }
        written += 1;
        if written.is_multiple_of(4096) {
            let fraction = match stand_samples {
                Some(n) => written as f64 / n,
                None => s.md.unwrap_or(0.0) / total_md,
            };
            let now = progress_steps(fraction).max(shown);
            progress.inc(now - shown);
            shown = now;
        }
    };
    let truth = if let Some(count) = args.stand {
        if count < 1 {
            bail!("--stand needs at least one orientation");
        }
        let shape = StandShape {
            count,
            still_seconds: args.stop_seconds,
            turn_seconds: 3.0,
            rate_hz: args.rate,
            noise_accel: args.noise_g,
            noise_mag: args.noise_nt,
        };
        stand_truth_table(&stand_run(&shape, &probe, &field, args.seed, &mut emit))
    } else {
        let shape = RunShape {
            stop_seconds: args.stop_seconds,
            speed: args.speed,
            rate_hz: args.rate,
            noise_accel: args.noise_g,
            noise_mag: args.noise_nt,
            vibration: args.vibration_g,
            noise_mag_moving: args.moving_noise_nt,
            toolface_rate: args.toolface_rate.to_radians(),
            interference: args
                .interference
                .map_or_else(boresight_solver::Vector3::zeros, |i| {
                    boresight_solver::Vector3::new(i.x, i.y, i.axial)
                }),
            ..RunShape::default()
        };
        let run = survey_run(
            &plan,
            args.stop_every,
            shape,
            &probe,
            &field,
            declination,
            args.seed,
            &mut emit,
        )?;
        match args.truth_every {
            Some(every) => plan_truth_table(&run, every, args.dip, args.b_total)?,
            None => survey_truth_table(&run, args.dip, args.b_total),
        }
    };
    progress.finish_and_clear();
    if let Some(e) = write_error {
        bail!("{}: {e}", args.output.display());
    }
    writer
        .finish()
        .map_err(|e| anyhow!("{}: {e}", args.output.display()))?;
    persist(tmp, &args.output)?;
    let truth_file = truth_path(&args.output);
    let rows = truth.rows();
    write_table(truth, &truth_file, None)?;
    eprintln!(
        "simulate: {} ({} truth rows in {})",
        args.output.display(),
        rows,
        truth_file.display()
    );
    Ok(Outcome::Success)
}
