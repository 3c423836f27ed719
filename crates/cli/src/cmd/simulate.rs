//! `boresight simulate ... -o LOG`: a synthetic probe log from a well plan and a sensor
//! model, with the truth beside it (`<LOG>.truth.csv`, the columns of `process`, so that
//! `check` compares a processed log with it directly). Deterministic with `--seed`.

use std::io::BufWriter;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use boresight_reader::write::{LogFormat, LogWriter, McapOptions};
use boresight_solver::simulate::{RunShape, StandShape, simulate_run, stand_run};
use boresight_solver::{EarthField, ProbeModel};
use boresight_survey::{Method, Station, TieIn, Trajectory};

use crate::Outcome;
use crate::args::{finite, positive};
use crate::output::write_table;
use crate::survey_input::read_survey;
use crate::table::{Table, Values};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LogFormatArg {
    /// CSV (time_s, gx..bz, md_m, temp_c).
    Csv,
    /// MCAP with JSON messages on /probe/* (jsonschema schemas).
    Json,
    /// MCAP as a ROS 2 recorder writes it (sensor_msgs Imu, MagneticField; std_msgs Float64).
    Ros2,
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
    /// Seed of the noise and toolfaces.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Log format for a .mcap output.
    #[arg(long, value_enum, default_value_t = LogFormatArg::Json)]
    pub format: LogFormatArg,
    /// Leave out the MCAP summary and index (as a recorder that lost power).
    #[arg(long)]
    pub no_summary: bool,
    /// The log to write: .csv or .mcap.
    #[arg(short, long, value_name = "LOG")]
    pub output: PathBuf,
}

/// The demo plan: vertical to 300 m, build at 3°/30 m to 45° on azimuth 60°, hold to 1200 m.
fn demo_plan() -> Vec<Station> {
    let mut out = vec![
        Station {
            md: 0.0,
            inc: 0.0,
            azi: 60f64.to_radians(),
        },
        Station {
            md: 300.0,
            inc: 0.0,
            azi: 60f64.to_radians(),
        },
    ];
    out.push(Station {
        md: 750.0,
        inc: 45f64.to_radians(),
        azi: 60f64.to_radians(),
    });
    out.push(Station {
        md: 1200.0,
        inc: 45f64.to_radians(),
        azi: 60f64.to_radians(),
    });
    out
}

fn plan(args: &Args) -> Result<Vec<Station>> {
    match &args.plan {
        None => Ok(demo_plan()),
        Some(p) => {
            let s = read_survey(p)?;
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
        Some("csv") => Ok(LogFormat::Csv),
        Some("mcap") => Ok(match args.format {
            LogFormatArg::Ros2 => LogFormat::McapRos2,
            _ => LogFormat::McapJson,
        }),
        _ => bail!("{}: the log is .csv or .mcap", args.output.display()),
    }
}

/// `<LOG stem>.truth.csv` beside the log.
pub fn truth_path(log: &Path) -> PathBuf {
    let stem = log
        .file_stem()
        .map_or_else(|| "log".into(), |s| s.to_string_lossy().to_string());
    log.with_file_name(format!("{stem}.truth.csv"))
}

pub fn run(args: &Args) -> Result<Outcome> {
    let probe = match &args.calibration {
        Some(p) => ProbeModel::load(p)?,
        None => ProbeModel::ideal(),
    };
    let field = EarthField {
        gravity: 1.0,
        b_total: args.b_total,
        dip: args.dip.to_radians(),
    };
    let format = log_format(args)?;
    let declination = args.declination.to_radians();
    let tmp = crate::output::temp_beside(&args.output)?;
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
    let mut write_error = None;
    let mut emit = |s: boresight_solver::Sample| {
        if write_error.is_none()
            && let Err(e) = writer.write(&s)
        {
            write_error = Some(e);
        }
    };
    let mut truth = Table::default();
    if let Some(count) = args.stand {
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
        let attitudes = stand_run(&shape, &probe, &field, args.seed, &mut emit);
        let f = |g: &dyn Fn(&boresight_solver::Attitude) -> f64| {
            Values::F64(attitudes.iter().map(g).collect())
        };
        truth.push("inc", f(&|a| a.inclination.to_degrees()));
        truth.push("azi_mag", f(&|a| a.azimuth.to_degrees()));
        truth.push("toolface", f(&|a| a.toolface.to_degrees()));
    } else {
        let plan = plan(args)?;
        let t = Trajectory::compute(
            &plan,
            &TieIn {
                inc: plan[0].inc,
                azi: plan[0].azi,
                md: plan[0].md,
                ..TieIn::default()
            },
            Method::MinimumCurvature,
        )
        .map_err(|e| anyhow!("--plan: {e}"))?;
        let (first, last) = (plan[0].md, plan[plan.len() - 1].md);
        let mut stops = Vec::new();
        let mut md = first + args.stop_every;
        while md <= last + 1e-9 {
            stops.push(md.min(last));
            md += args.stop_every;
        }
        let shape = RunShape {
            start_md: first,
            end_md: last,
            stops,
            stop_seconds: args.stop_seconds,
            speed: args.speed,
            rate_hz: args.rate,
            noise_accel: args.noise_g,
            noise_mag: args.noise_nt,
            vibration: args.vibration_g,
            toolface_rate: args.toolface_rate.to_radians(),
            ..RunShape::default()
        };
        let direction = |md: f64| {
            t.at_md(md.clamp(first, last))
                .map(|p| (p.inc, p.azi))
                .unwrap_or((0.0, 0.0))
        };
        let truths = simulate_run(
            &shape,
            &probe,
            &field,
            declination,
            &direction,
            args.seed,
            &mut emit,
        );
        // The truth in process's columns: the true stations by minimum curvature.
        let stations: Vec<Station> = truths
            .iter()
            .map(|s| Station {
                md: s.md,
                inc: s.inclination,
                azi: s.azimuth,
            })
            .collect();
        let tt = Trajectory::compute(&stations, &TieIn::default(), Method::MinimumCurvature)
            .map_err(|e| anyhow!("truth: {e}"))?;
        truth = crate::cmd::trajectory::render(&tt.points(), crate::args::Units::M);
        let offset = tt.len() - truths.len();
        let pad = |v: Vec<f64>| {
            let mut out = vec![None; offset];
            out.extend(v.into_iter().map(Some));
            Values::OptF64(out)
        };
        let col = |g: &dyn Fn(&boresight_solver::simulate::TruthStation) -> f64| {
            pad(truths.iter().map(g).collect())
        };
        truth.push("toolface", col(&|s| s.toolface.to_degrees()));
        truth.push("azi_mag", col(&|s| s.azimuth_mag.to_degrees()));
        truth.push("dip", col(&|_| args.dip));
        truth.push("g_total", col(&|_| 1.0));
        truth.push("b_total", col(&|_| args.b_total));
        truth.push("temp", col(&|s| s.temp));
    }
    if let Some(e) = write_error {
        bail!("{}: {e}", args.output.display());
    }
    writer
        .finish()
        .map_err(|e| anyhow!("{}: {e}", args.output.display()))?;
    crate::output::persist(tmp, &args.output)?;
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
