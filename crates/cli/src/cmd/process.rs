//! `boresight process LOG... -o OUT`: raw probe log(s) -> stations -> angles -> QC ->
//! trajectory, in one streaming pass per log (interface.md). Several logs run in parallel,
//! one output each in the `-o` folder; one bad log is reported and the others still finish.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{Result, anyhow, bail};
use boresight_reader::{Log, ReadOptions, ReadReport};
use boresight_solver::stations::{
    DepthBinner, RawStation, StationConfig, StationFinder, StillDetector,
};
use boresight_solver::{QcFlag, QcFlags, QcLimits, Sample, Solver, StationSolution};
use boresight_survey::{Method, Station, TieIn, Trajectory};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::Outcome;
use crate::args::{DetectArgs, LogArgs, NorthArgs, QcArgs, SensorArgs, StationMode, Units};
use crate::cmd::trajectory::SurveyArgs;
use crate::output::write_table;
use crate::table::{Format, Table, Values};

/// Feet per metre: logs record MD in metres; `--units ft` reports feet.
const M_PER_FT: f64 = 0.3048;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FormatArg {
    Csv,
    Json,
    Parquet,
}

impl FormatArg {
    fn extension(self) -> &'static str {
        match self {
            FormatArg::Csv => "csv",
            FormatArg::Json => "json",
            FormatArg::Parquet => "parquet",
        }
    }
}

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Raw probe logs: MCAP (JSON or ROS 2) or CSV.
    #[arg(value_name = "LOG", required = true)]
    pub logs: Vec<PathBuf>,
    /// Output file (.csv, .json, .parquet, - for CSV on stdout); a folder with several logs.
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    /// Extension of the files written in the -o folder (several logs).
    #[arg(long, value_enum, default_value_t = FormatArg::Csv)]
    pub format: FormatArg,
    #[command(flatten)]
    pub sensor: SensorArgs,
    #[command(flatten)]
    pub north: NorthArgs,
    #[command(flatten)]
    pub qc: QcArgs,
    #[command(flatten)]
    pub log: LogArgs,
    #[command(flatten)]
    pub detect: DetectArgs,
    #[command(flatten)]
    pub survey: SurveyArgs,
    /// Also write the averaged raw stations (md, gx..bz, temp_c: `solve` reads them back).
    #[arg(long, value_name = "FILE")]
    pub stations_out: Option<PathBuf>,
    /// Also draw the run as an SVG (plan view, vertical section, QC against MD); with
    /// several logs, all of them on one plot.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Decimals in CSV and JSON (default: the shortest form that reads back exactly).
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
}

/// Everything that is the same for every log of a run.
#[derive(Debug)]
pub struct Settings {
    pub solver: Solver,
    pub limits: QcLimits,
    pub read: ReadOptions,
    pub detect: StationConfig,
    pub mode: StationMode,
    pub tie_in: TieIn,
    pub vs_azimuth: Option<f64>,
    pub units: Units,
    pub method: Method,
}

/// A station with its solution and its QC flags.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolvedStation {
    pub raw: RawStation,
    pub flags: QcFlags,
    pub solution: StationSolution,
}

/// A processed log.
#[derive(Debug)]
pub struct Processed {
    pub stations: Vec<SolvedStation>,
    pub trajectory: Trajectory,
    pub table: Table,
    pub report: ReadReport,
}

/// Streams a log through a station finder; `each` sees every sample on the way (for
/// progress, spans and gaps). Shared by process, calibrate and inspect.
pub fn find_stations(
    log: &Log,
    read: &ReadOptions,
    mut finder: StationFinder,
    each: &mut dyn FnMut(&Sample),
) -> Result<(Vec<RawStation>, ReadReport)> {
    let mut found = Vec::new();
    let report = log.read(read, &mut |s| {
        each(&s);
        finder.push(s, &mut |st| found.push(st));
    })?;
    finder.finish(report.truncation.is_some(), &mut |st| found.push(st));
    Ok((found, report))
}

/// Finds the stations of a log the way the settings say.
pub fn detect_stations(
    log: &Log,
    settings: &Settings,
    progress: &ProgressBar,
) -> Result<(Vec<RawStation>, ReadReport)> {
    let finder = match settings.mode {
        StationMode::Stops => StationFinder::Stills(StillDetector::new(settings.detect)),
        StationMode::Every(bin) => StationFinder::DepthBins(DepthBinner::new(bin, settings.detect)),
    };
    let mut count = 0u64;
    find_stations(log, &settings.read, finder, &mut |_| {
        count += 1;
        if count.is_multiple_of(65_536) {
            progress.inc(65_536);
        }
    })
}

/// Solves the stations and computes the trajectory: the output table of interface.md
/// (trajectory columns, then toolface, azi_mag, dip, g_total, b_total, temp, samples, qc).
pub fn solve_and_survey(
    path: &Path,
    mut raw: Vec<RawStation>,
    settings: &Settings,
) -> Result<(Vec<SolvedStation>, Trajectory, Table)> {
    if raw.is_empty() {
        bail!(
            "{}: no stations found (no still of at least the --min-still duration)",
            path.display()
        );
    }
    if raw.iter().any(|s| s.md.is_none()) {
        bail!(
            "{}: the log has no depth, so its stations have no MD (a stand run? see `boresight calibrate`)",
            path.display()
        );
    }
    let md_of = |s: &RawStation| s.md.unwrap_or(f64::NAN);
    // A run out of the hole surveys upward: order by MD.
    raw.sort_by(|a, b| md_of(a).total_cmp(&md_of(b)));
    let scale = match settings.units {
        Units::M => 1.0,
        Units::Ft => 1.0 / M_PER_FT,
    };
    let mut solved = Vec::with_capacity(raw.len());
    let mut survey = Vec::with_capacity(raw.len());
    for s in raw {
        let sol = settings.solver.solve(&s.accel, &s.mag);
        let mut flags = settings.limits.check(&sol.angles);
        if s.noisy {
            flags.insert(QcFlag::Noisy);
        }
        if s.truncated {
            flags.insert(QcFlag::Truncated);
        }
        let md = md_of(&s) * scale;
        if let Some(last) = survey.last().map(|p: &Station| p.md)
            && md - last < 1e-6
        {
            bail!(
                "{}: two stations at MD {md:.3} (the second from t = {:.3} s): survey each depth once",
                path.display(),
                s.t_start_ns as f64 * 1e-9
            );
        }
        survey.push(Station {
            md,
            inc: sol.angles.inclination,
            azi: sol.azimuth,
        });
        solved.push(SolvedStation {
            raw: s,
            flags,
            solution: sol,
        });
    }
    let mut t = Trajectory::compute(&survey, &settings.tie_in, settings.method)
        .map_err(|e| anyhow!("{}: {e}", path.display()))?;
    t.set_vs_azimuth(settings.vs_azimuth.map(f64::to_radians));
    let mut table = crate::cmd::trajectory::render(&t.points(), settings.units);
    // The tie-in row, when inserted, has no readings.
    let offset = t.len() - solved.len();
    let pad = |v: Vec<Option<f64>>| {
        let mut out = vec![None; offset];
        out.extend(v);
        Values::OptF64(out)
    };
    let col = |f: &dyn Fn(&SolvedStation) -> Option<f64>| pad(solved.iter().map(f).collect());
    table.push(
        "toolface",
        col(&|x| Some(x.solution.angles.toolface.to_degrees())),
    );
    table.push(
        "azi_mag",
        col(&|x| Some(x.solution.angles.azimuth_mag.to_degrees())),
    );
    table.push("dip", col(&|x| Some(x.solution.angles.dip.to_degrees())));
    table.push("g_total", col(&|x| Some(x.solution.angles.g_total)));
    table.push("b_total", col(&|x| Some(x.solution.angles.b_total)));
    table.push("temp", col(&|x| x.raw.temp));
    let mut samples = vec![0u32; offset];
    samples.extend(solved.iter().map(|x| x.raw.samples));
    table.push("samples", Values::U32(samples));
    let mut qc = vec![String::new(); offset];
    qc.extend(solved.iter().map(|x| x.flags.to_string()));
    table.push("qc", Values::Str(qc));
    Ok((solved, t, table))
}

/// The averaged raw stations: md, times, samples, means and scatter, temperature, qc.
pub fn stations_table(stations: &[SolvedStation]) -> Table {
    let mut t = Table::default();
    let f =
        |g: &dyn Fn(&RawStation) -> f64| Values::F64(stations.iter().map(|s| g(&s.raw)).collect());
    t.push(
        "md",
        Values::OptF64(stations.iter().map(|s| s.raw.md).collect()),
    );
    t.push("t_start_s", f(&|s| s.t_start_ns as f64 * 1e-9));
    t.push("t_end_s", f(&|s| s.t_end_ns as f64 * 1e-9));
    t.push(
        "samples",
        Values::U32(stations.iter().map(|s| s.raw.samples).collect()),
    );
    for (name, k) in [("gx", 0), ("gy", 1), ("gz", 2)] {
        t.push(name, f(&|s| s.accel[k]));
    }
    for (name, k) in [("bx", 0), ("by", 1), ("bz", 2)] {
        t.push(name, f(&|s| s.mag[k]));
    }
    for (name, k) in [("gx_std", 0), ("gy_std", 1), ("gz_std", 2)] {
        t.push(name, f(&|s| s.accel_std[k]));
    }
    for (name, k) in [("bx_std", 0), ("by_std", 1), ("bz_std", 2)] {
        t.push(name, f(&|s| s.mag_std[k]));
    }
    t.push(
        "temp_c",
        Values::OptF64(stations.iter().map(|s| s.raw.temp).collect()),
    );
    t.push(
        "qc",
        Values::Str(stations.iter().map(|s| s.flags.to_string()).collect()),
    );
    t
}

/// One log from file to tables.
pub fn process_log(path: &Path, settings: &Settings, progress: &ProgressBar) -> Result<Processed> {
    let log = Log::open(path)?;
    let (raw, report) = detect_stations(&log, settings, progress)?;
    let (stations, trajectory, table) = solve_and_survey(path, raw, settings)?;
    Ok(Processed {
        stations,
        trajectory,
        table,
        report,
    })
}

fn metadata(
    args: &Args,
    settings: &Settings,
    input: &Path,
    t: &Trajectory,
) -> Vec<(String, String)> {
    let mut m = crate::cmd::trajectory::metadata(
        t,
        settings.units,
        &settings.tie_in,
        &input.display().to_string(),
    );
    m.extend(args.sensor.metadata(&settings.solver));
    m.extend([(
        "stations".into(),
        match settings.mode {
            StationMode::Stops => "stops".into(),
            StationMode::Every(m) => format!("every:{m}"),
        },
    )]);
    m
}

/// The summary line of a processed log.
pub fn summary(p: &Processed, units: Units) -> String {
    let flags: Vec<QcFlags> = p.stations.iter().map(|s| s.flags).collect();
    format!(
        "{}; {}",
        crate::cmd::solve::summarize(&flags, None).line(),
        crate::cmd::trajectory::summary(&p.trajectory, units)
    )
}

pub fn run(args: &Args) -> Result<Outcome> {
    let probe = args.sensor.probe()?;
    let site = args.north.site_field()?;
    let north = args.north.north(site.as_ref());
    let limits = args.qc.limits(site.as_ref())?;
    let solver = Solver::new(probe, args.sensor.model.into(), north)?;
    let settings = Settings {
        solver,
        limits,
        read: args.log.options(args.sensor.accel_unit),
        detect: args.detect.config(),
        mode: args.detect.stations,
        tie_in: args.survey.tie_in.unwrap_or_default(),
        vs_azimuth: args.survey.vs_azimuth,
        units: args.survey.units,
        method: args.survey.method.into(),
    };
    let several = args.logs.len() > 1;
    if several {
        std::fs::create_dir_all(&args.output)
            .map_err(|e| anyhow!("{}: {e}", args.output.display()))?;
    } else if args.output != Path::new("-") {
        Format::from_path(&args.output)?;
    }
    let progress = ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::hidden());
    progress.set_style(
        ProgressStyle::with_template("{spinner} {msg} {human_pos} samples, {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    progress.set_message("reading");
    // Hidden for the first second, then drawn on stderr (which indicatif leaves alone
    // when it is not a terminal). A run that ends sooner never shows it.
    let progress_handle = progress.clone();
    std::thread::spawn(move || {
        std::thread::sleep(Duration::from_secs(1));
        if !progress_handle.is_finished() {
            progress_handle.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            progress_handle.enable_steady_tick(Duration::from_millis(120));
        }
    });
    let results: Vec<(PathBuf, Result<Processed>)> = args
        .logs
        .par_iter()
        .map(|path| (path.clone(), process_log(path, &settings, &progress)))
        .collect();
    progress.finish_and_clear();
    let mut failed = 0;
    let mut flagged = false;
    let mut traces = Vec::new();
    for (path, result) in results {
        let p = match result {
            Ok(p) => p,
            Err(e) if !several => return Err(e),
            Err(e) => {
                failed += 1;
                eprintln!("boresight: error: {}", format!("{e:#}").replace('\n', " "));
                continue;
            }
        };
        for w in p
            .report
            .truncation_warning()
            .iter()
            .chain(&p.report.warnings)
        {
            eprintln!("boresight: warning: {}: {w}", path.display());
        }
        flagged |= p.stations.iter().any(|s| !s.flags.is_empty());
        let out = if several {
            let stem = path
                .file_stem()
                .map_or_else(|| "log".into(), |s| s.to_string_lossy().to_string());
            args.output
                .join(format!("{stem}.{}", args.format.extension()))
        } else {
            args.output.clone()
        };
        eprintln!(
            "process: {}: {}",
            path.display(),
            summary(&p, settings.units)
        );
        let mut table = p.table;
        table.metadata = metadata(args, &settings, &path, &p.trajectory);
        if args.plot.is_some() {
            let name = path
                .file_stem()
                .map_or_else(|| "log".into(), |s| s.to_string_lossy().to_string());
            traces.push(crate::cmd::plot::Trace::from_table(&name, &table)?);
        }
        if let Some(stations_out) = &args.stations_out {
            let target = if several {
                let stem = path
                    .file_stem()
                    .map_or_else(|| "log".into(), |s| s.to_string_lossy().to_string());
                stations_out.with_file_name(format!(
                    "{stem}.{}",
                    stations_out
                        .extension()
                        .and_then(|e| e.to_str())
                        .unwrap_or("csv")
                ))
            } else {
                stations_out.clone()
            };
            write_table(stations_table(&p.stations), &target, args.precision)?;
        }
        if let Err(e) = write_table(table, &out, args.precision) {
            failed += 1;
            eprintln!("boresight: error: {}", format!("{e:#}").replace('\n', " "));
        }
    }
    if let Some(plot) = &args.plot
        && !traces.is_empty()
    {
        let l = &settings.limits;
        let bands = crate::cmd::plot::Bands {
            ref_gravity: l.gravity,
            ref_b_total: l.b_total,
            ref_dip: l.dip.map(f64::to_degrees),
            tol_g: l.tol_gravity,
            tol_b: l.tol_b_total,
            tol_dip: l.tol_dip.to_degrees(),
        };
        let svg = crate::cmd::plot::render(&traces, settings.units.name(), &bands)?;
        crate::output::write_bytes(plot, svg.as_bytes())?;
    }
    if failed > 0 {
        bail!("{failed} of {} logs failed", args.logs.len());
    }
    Ok(if args.qc.strict && flagged {
        Outcome::Flagged
    } else {
        Outcome::Success
    })
}
