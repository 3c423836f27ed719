//! `boresight process LOG... -o OUT`: raw probe log(s) -> stations -> angles -> QC ->
//! trajectory (docs/guide/process.md), by `boresight_pipeline::process_log`, one streaming
//! pass per log, shaped by `boresight_render::process_output`. Several logs run in
//! parallel, one output each in the `-o` folder; one bad log is reported and the others
//! still finish. This module wires options, progress and files.

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use boresight_formats::{TableFormat, write_bytes, write_table_with};
use boresight_pipeline::{
    Log, OwnTerms, Processed, ReadProgress, Settings, UncertaintySettings, probe_terms,
    process_log, summarize,
};
use boresight_render::{
    error_sources_table, msa_report, process_output, stations_table, trajectory_summary,
};
use boresight_solver::{QcFlags, Solver};
use rayon::prelude::*;

use crate::Outcome;
use crate::args::{
    DetectArgs, ErrorModelArgs, LogArgs, NorthArgs, QcArgs, SensorArgs, SurveyArgs, TextArgs,
    unique_stems,
};
use crate::plot::{Bands, Trace};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FormatArg {
    Csv,
    Json,
    Parquet,
    /// WITSML 1.4.1.1.
    Xml,
    /// LAS 2.0.
    Las,
}

impl FormatArg {
    fn extension(self) -> &'static str {
        match self {
            FormatArg::Csv => "csv",
            FormatArg::Json => "json",
            FormatArg::Parquet => "parquet",
            FormatArg::Xml => "xml",
            FormatArg::Las => "las",
        }
    }
}

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Raw probe logs: MCAP (JSON or ROS 2) or CSV.
    #[arg(value_name = "LOG", required = true)]
    pub logs: Vec<PathBuf>,
    /// Output file (.csv, .json, .parquet, .xml for WITSML 1.4.1.1, .las for LAS 2.0, - for
    /// CSV on stdout); a folder with several logs.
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
    #[command(flatten)]
    pub text: TextArgs,
    /// Correct the azimuths for drill-string magnetisation by multi-station analysis
    /// against the reference field (--ref-b-total/--ref-dip or --site/--date): the axial
    /// term, and cross-axial biases and scales where the toolfaces determine them. Adds
    /// azi_raw (the uncorrected azimuth).
    #[arg(long)]
    pub msa: bool,
    #[command(flatten)]
    pub error_model: ErrorModelArgs,
    /// With --error-model BASE: replace BASE's accelerometer and magnetometer terms
    /// (biases, scale factors, misalignments) by the probe's own, from the --calibration
    /// file's [uncertainty] section and the stations' noise.
    #[arg(long, requires = "error_model", requires = "calibration")]
    pub calibration_errors: bool,
}

/// The pipeline's settings from the options, the run's set-up resolved once (degrees to
/// radians here, at the edge).
fn settings(args: &Args) -> Result<Settings> {
    let probe = args.sensor.probe()?;
    let reference = args.qc.reference(&args.north)?;
    let limits = args.qc.limits(&reference);
    let solver = Solver::new(probe, args.sensor.model.into(), reference.north())?;
    Ok(Settings {
        solver,
        reference,
        calibration: args.sensor.calibration.clone(),
        limits,
        read: args.log.options(args.sensor.accel_unit),
        detect: args.detect.config(),
        mode: args.detect.stations,
        tie_in: args.survey.tie_in.unwrap_or_default(),
        vs_azimuth: args.survey.vs_azimuth.map(f64::to_radians),
        units: args.survey.units.into(),
        method: args.survey.method.into(),
        msa: args.msa,
        uncertainty: uncertainty(args, &reference)?,
    })
}

/// The error model: a named one, the probe's own (`--error-model calibration`), or a named
/// one with its sensor terms replaced by the probe's (`--calibration-errors`).
fn uncertainty(
    args: &Args,
    reference: &boresight_pipeline::ReferenceField,
) -> Result<Option<UncertaintySettings>> {
    let own = args.error_model.is_own();
    if !own && !args.calibration_errors {
        return args.error_model.settings(reference);
    }
    if own && args.calibration_errors {
        bail!(
            "--calibration-errors replaces a base model's sensor terms: --error-model calibration is the probe's own terms already"
        );
    }
    if args.sensor.calibration.is_none() {
        bail!(
            "--error-model calibration and --calibration-errors need the probe's --calibration file (its [uncertainty] section)"
        );
    }
    let terms = if own {
        OwnTerms::Alone
    } else {
        OwnTerms::ReplacingSensorTerms
    };
    let own_terms = probe_terms(args.sensor.calibration.as_deref(), terms)?;
    if own {
        let settings =
            UncertaintySettings::own_alone(own_terms, reference, &args.error_model.options())
                .map_err(|e| crate::args::setup_error(e, Some("calibration")))?;
        return Ok(Some(settings));
    }
    let mut settings = args.error_model.settings(reference)?;
    if let Some(s) = settings.as_mut() {
        s.own = Some(own_terms);
    }
    Ok(settings)
}

/// The summary line of a processed log.
fn summary(p: &Processed) -> String {
    let flags: Vec<QcFlags> = p.stations.iter().map(|s| s.flags).collect();
    format!(
        "{}; {}",
        summarize(&flags, None).line(),
        trajectory_summary(&p.trajectory)
    )
}

/// Steps of the progress bar per log: each log's share is the fraction of its time span
/// read (`Log::time_span`), or all of it at its end when it has none.
const PER_LOG: u64 = 1000;

/// The steps of one log done when the read is at `t_ns` of the span `(start, end)`.
fn steps_at(t_ns: i64, (start, end): (i64, i64)) -> u64 {
    if end <= start {
        return 0;
    }
    let fraction = (t_ns.saturating_sub(start)) as f64 / (end - start) as f64;
    (fraction.clamp(0.0, 1.0) * PER_LOG as f64) as u64
}

/// A file written beside each log's output (`--stations-out`, `--error-sources`): the
/// path given, or with several logs, the log's name with that path's extension; where that
/// would be a file this log already writes (its output in the same folder, its other side
/// file), the log's name and the file's `kind` (`run.stations.csv`).
fn side_file(given: &Path, name: &str, several: bool, kind: &str, taken: &[&Path]) -> PathBuf {
    if !several {
        return given.to_path_buf();
    }
    let ext = given.extension().and_then(|e| e.to_str()).unwrap_or("csv");
    let plain = given.with_file_name(format!("{name}.{ext}"));
    if taken.iter().any(|t| *t == plain) {
        given.with_file_name(format!("{name}.{kind}.{ext}"))
    } else {
        plain
    }
}

/// With one log, the paths given for its files must differ: the last write would replace
/// the others.
fn check_distinct(args: &Args) -> Result<()> {
    let given = [
        Some(("-o", args.output.as_path())),
        args.stations_out.as_deref().map(|p| ("--stations-out", p)),
        args.error_model
            .error_sources
            .as_deref()
            .map(|p| ("--error-sources", p)),
        args.plot.as_deref().map(|p| ("--plot", p)),
    ];
    let given: Vec<(&str, &Path)> = given.into_iter().flatten().collect();
    for (i, (a, pa)) in given.iter().enumerate() {
        for (b, pb) in &given[i + 1..] {
            if pa == pb && *pa != Path::new("-") {
                bail!("{a} and {b} name the same file, {}", pa.display());
            }
        }
    }
    Ok(())
}

/// With several logs `-o` is a folder: a name that reads as one output file (`multi.csv`,
/// `-`) is refused rather than made a folder of that name.
fn check_folder(args: &Args) -> Result<()> {
    let out = &args.output;
    let n = args.logs.len();
    if out == Path::new("-") {
        bail!("{n} logs write one output each, into a folder: -o - (stdout) takes one log");
    }
    if out.is_dir() {
        return Ok(());
    }
    if let Some(ext) = out.extension().and_then(|e| e.to_str())
        && TableFormat::from_path(out).is_ok()
    {
        bail!(
            "{n} logs write one output each, into a folder, but -o {} names a .{ext} file: \
             give a folder (and --format for its files' extension)",
            out.display()
        );
    }
    Ok(())
}

pub fn run(args: &Args) -> Result<Outcome> {
    let settings = settings(args)?;
    if args.logs.len() == 1 {
        check_distinct(args)?;
    }
    let several = args.logs.len() > 1;
    if several {
        check_folder(args)?;
        std::fs::create_dir_all(&args.output)
            .map_err(|e| anyhow!("{}: {e}", args.output.display()))?;
    } else if args.output != Path::new("-") {
        TableFormat::from_path(&args.output)?;
    }
    // Several logs share the bar in equal parts, each by the fraction of its time read.
    let progress = crate::progress::delayed_bar(PER_LOG * args.logs.len() as u64, "reading");
    let single = args.logs.len() == 1;
    let results: Vec<(PathBuf, Result<Processed>)> = args
        .logs
        .par_iter()
        .map(|path| {
            let processed = Log::open(path)
                .map_err(anyhow::Error::from)
                .and_then(|log| {
                    let span = log.time_span();
                    let counting = single && span.is_none();
                    if counting {
                        progress.unset_length();
                        progress.set_style(crate::progress::counting_style("samples"));
                    }
                    let mut done = 0;
                    let mut tick = |p: ReadProgress| match span {
                        _ if counting => progress.inc(p.samples),
                        Some(span) => {
                            let now = steps_at(p.t_ns, span).max(done);
                            progress.inc(now - done);
                            done = now;
                        }
                        None => {}
                    };
                    let processed = process_log(&log, &settings, &mut tick);
                    if !counting {
                        progress.inc(PER_LOG.saturating_sub(done));
                    }
                    Ok(processed?)
                });
            (path.clone(), processed)
        })
        .collect();
    progress.finish_and_clear();
    let mut failed = 0;
    let mut flagged = false;
    // What the run assumed, said with its first result (a run that fails has nothing that
    // the assumptions would qualify).
    let mut run_said = false;
    let mut traces = Vec::new();
    let stems = unique_stems(&args.logs);
    for ((path, result), name) in results.into_iter().zip(&stems) {
        let p = match result {
            Ok(p) => p,
            Err(e) if !several => return Err(e),
            Err(e) => {
                failed += 1;
                eprintln!("boresight: error: {}", crate::one_line(&e));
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
        flagged |= p.flagged();
        let out = if several {
            args.output
                .join(format!("{name}.{}", args.format.extension()))
        } else {
            args.output.clone()
        };
        let table = process_output(&p, &settings, &path);
        let stations_target = args
            .stations_out
            .as_deref()
            .map(|s| side_file(s, name, several, "stations", &[&out]));
        if let (Some(sources), Some(u), Some(covariance)) = (
            &args.error_model.error_sources,
            &settings.uncertainty,
            &p.uncertainty,
        ) {
            let mut taken = vec![out.as_path()];
            taken.extend(stations_target.as_deref());
            let target = side_file(sources, name, several, "sources", &taken);
            let model = covariance.own.as_ref().map_or(&u.model, |o| &o.model);
            let sources = error_sources_table(&p.trajectory, covariance, model);
            if let Err(e) = write_table_with(sources, &target, &args.text.options()) {
                if !several {
                    return Err(e.into());
                }
                failed += 1;
                eprintln!("boresight: error: {}", crate::one_line(&e.into()));
                continue;
            }
        }
        if args.plot.is_some() {
            traces.push(Trace::from_table(name, &table)?);
        }
        if let Some(target) = &stations_target {
            // A failed write fails this log alone.
            if let Err(e) =
                write_table_with(stations_table(&p.stations), target, &args.text.options())
            {
                if !several {
                    return Err(e.into());
                }
                failed += 1;
                eprintln!("boresight: error: {}", crate::one_line(&e.into()));
                continue;
            }
        }
        if let Err(e) = write_table_with(table, &out, &args.text.options()) {
            if !several {
                return Err(e.into());
            }
            failed += 1;
            eprintln!("boresight: error: {}", crate::one_line(&e.into()));
            continue;
        }
        // Said once the files are written: a summary above an error would read as success.
        if !run_said {
            run_said = true;
            for a in settings.assumptions() {
                eprintln!("boresight: warning: {}", crate::hints::assumption(&a));
            }
            if settings.reference.site.is_some() {
                eprintln!("process: field: {}", settings.reference.describe());
            }
        }
        for a in p.assumptions(&settings) {
            let warning = crate::hints::assumption(&a);
            eprintln!("boresight: warning: {}: {warning}", path.display());
        }
        eprintln!("process: {}: {}", path.display(), summary(&p));
        if let Some(fit) = &p.msa {
            let offset = p.tie_in_rows();
            let mds: Vec<f64> = p.trajectory.stations().md()[offset..].to_vec();
            eprint!("{}", msa_report(fit, &mds, Some(settings.units)));
        }
    }
    if let Some(plot) = &args.plot
        && !traces.is_empty()
    {
        let l = &settings.limits;
        let bands = Bands {
            ref_gravity: l.gravity,
            ref_b_total: l.b_total,
            ref_dip: l.dip.map(f64::to_degrees),
            tol_g: l.tol_gravity,
            tol_b: l.tol_b_total,
            tol_dip: l.tol_dip.to_degrees(),
        };
        let svg = crate::plot::render(&traces, settings.units.name(), &bands, None)?;
        write_bytes(plot, svg.as_bytes())?;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logs_sharing_a_stem_get_names_of_their_own() {
        let logs: Vec<PathBuf> = [
            "a/run.mcap",
            "b/run.mcap",
            "run.csv",
            "c/other.mcap",
            "run-2.csv",
        ]
        .iter()
        .map(PathBuf::from)
        .collect();
        assert_eq!(
            unique_stems(&logs),
            vec!["run", "run-2", "run-3", "other", "run-2-2"]
        );
    }
}
