//! `boresight scan REF --field PATH... --error-model M -o OUT`: anti-collision of a
//! reference well against every well of a field near it (`--all`: every pair of the
//! field's wells) (docs/guide/clearance.md#the-field-scan,
//! docs/model.md#field-scans).

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use boresight_formats::{
    FieldSurvey, HeaderField, Table, is_well_file, read_field, write_bytes, write_table_with,
};
use boresight_pipeline::{
    AlarmRule, DEFAULT_RADIUS_M, OffsetWell, ReferenceField, Status, Units, WellAlarm, WellModel,
    WellSurvey, alarms, scan, scan_pairs, scan_with, slot_tie_in,
};
use boresight_render::{
    ClearanceRun, ScanRun, pairs_output, pairs_report, pairs_summary_table, scan_output,
    scan_report, scan_summary_table,
};
use rayon::prelude::*;

use super::clearance::{
    ClearanceReference, ModelArgs, ReferenceArgs, check_outputs, clearance_reference, run_model,
    well_file,
};
use crate::args::{
    ErrorModelArgs, FieldArgs, NorthArgs, SeparationArgs, SurveyArgs, TextArgs, parse_alarm_rule,
    positive, stem,
};
use crate::plot::{Bands, ClearancePlot, CylinderArgs, OffsetSeries, Trace, render};
use crate::{Outcome, survey_input};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The reference well: a survey (CSV, Parquet, JSON, WITSML or LAS 2.0), tied in as for
    /// clearance, or a well file (.toml) under its own legs' tools (none with --all).
    #[arg(
        value_name = "REF",
        required_unless_present = "all",
        conflicts_with = "all"
    )]
    pub reference: Option<PathBuf>,
    /// Every pair of the field's wells within the radius, each once, instead of one
    /// reference against the field: a pad's or a field's review. A pair's reference is the
    /// well that starts shallower (a sidetrack's parent).
    #[arg(long)]
    pub all: bool,
    /// The field: a folder of surveys (its sub-folders too, a pad per folder), a survey file,
    /// or a table of wells (Parquet, JSON or CSV with a `well` column); repeat for several.
    #[arg(long = "field", value_name = "PATH", required = true)]
    pub fields: Vec<PathBuf>,
    /// Output: clearance's rows for every well within the radius (.csv, .json, .parquet; -
    /// for CSV on standard output).
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    /// The alarm report: one row per well within the radius (well, min_sf, ref_md,
    /// offset_md, cc_dist, status, ref_point).
    #[arg(long, value_name = "FILE")]
    pub summary: Option<PathBuf>,
    /// Scan radius, m: wells whose centre line comes no nearer the reference's are left out.
    #[arg(long, value_name = "M", value_parser = positive, default_value_t = DEFAULT_RADIUS_M)]
    pub radius: f64,
    /// The alarm rule: a well's status is stop below the first SF, review below the second.
    #[arg(long, value_name = "stop=SF,review=SF", value_parser = parse_alarm_rule, default_value = "stop=1.0,review=1.5")]
    pub rule: AlarmRule,
    /// Go on without the field's survey files that cannot be read (each named on stderr);
    /// without it such a file is an error, since a well left out is a well not checked.
    #[arg(long)]
    pub skip_unreadable: bool,
    /// Exit with status 3 when a well's status is stop.
    #[arg(long)]
    pub strict: bool,
    #[command(flatten)]
    pub survey: SurveyArgs,
    #[command(flatten)]
    pub error_model: ErrorModelArgs,
    #[command(flatten)]
    pub field: FieldArgs,
    #[command(flatten)]
    pub north: NorthArgs,
    #[command(flatten)]
    pub separation: SeparationArgs,
    #[command(flatten)]
    pub text: TextArgs,
    /// Also draw the scan as an SVG: the spider around the reference's slot, the
    /// travelling cylinder, the ladder and the separation factor of the wells within the
    /// radius (the 30 of least SF, when there are more), shaded by --rule. With --all: the
    /// well in the pair of least SF, against the wells it is the reference of.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub cylinder: CylinderArgs,
}

/// At most this many wells are drawn by `--plot` (those of least SF): a legend of more is
/// not read.
const PLOTTED_WELLS: usize = 30;

/// The scan's plot: the reference and the wells of least SF, with their clearance panels.
fn draw(
    path: &Path,
    reference: (&str, &boresight_survey::Trajectory),
    wells: &[OffsetWell],
    found: &[boresight_pipeline::OffsetClearance],
    args: &Args,
    units: Units,
) -> Result<()> {
    let least = |o: &boresight_pipeline::OffsetClearance| {
        o.minimum().map_or(f64::NEG_INFINITY, |r| {
            if r.approach.sf.is_nan() {
                f64::NEG_INFINITY
            } else {
                r.approach.sf
            }
        })
    };
    let mut picked: Vec<&boresight_pipeline::OffsetClearance> = found.iter().collect();
    picked.sort_by(|a, b| least(a).total_cmp(&least(b)));
    picked.truncate(PLOTTED_WELLS);
    // In the field's order again, so that colours follow the report's rows.
    picked.sort_by_key(|o| found.iter().position(|f| f.name == o.name));
    if found.len() > picked.len() {
        eprintln!(
            "scan: the plot draws the {} wells of least SF of {} within the radius",
            picked.len(),
            found.len()
        );
    }
    let mut traces = vec![Trace::from_trajectory(reference.0, reference.1)];
    for o in &picked {
        if let Some(w) = wells.iter().find(|w| w.name == o.name) {
            traces.push(Trace::from_trajectory(&w.name, &w.trajectory));
        }
    }
    let plot = ClearancePlot {
        offsets: OffsetSeries::of_results(picked),
        rule: args.rule,
        north_up: args.cylinder.tc_north_up,
        radius: args.cylinder.tc_radius,
    };
    let svg = render(&traces, units.name(), &Bands::default(), Some(&plot))?;
    write_bytes(path, svg.as_bytes())?;
    Ok(())
}

/// `scan --all --plot`: the clearance plots of the well in the pair of least SF, as the
/// reference it is in its pairs (each pair is computed once, with one of its wells as
/// the reference), against the wells it is paired with there.
fn draw_worst_pair(
    path: &Path,
    wells: &[OffsetWell],
    pairs: &boresight_pipeline::FieldPairs,
    args: &Args,
    units: Units,
) -> Result<()> {
    let least = |o: &boresight_pipeline::OffsetClearance| {
        o.minimum().map_or(f64::INFINITY, |r| {
            if r.approach.sf.is_nan() {
                f64::INFINITY
            } else {
                r.approach.sf
            }
        })
    };
    let Some(worst) = (0..pairs.clearances.len())
        .min_by(|&a, &b| least(&pairs.clearances[a]).total_cmp(&least(&pairs.clearances[b])))
    else {
        eprintln!("scan: no pair within the radius: no plot drawn");
        return Ok(());
    };
    let name = &pairs.references[worst];
    let Some(reference) = wells.iter().find(|w| &w.name == name) else {
        bail!("scan: the well {name} of the pair of least SF is not in the field");
    };
    let found: Vec<boresight_pipeline::OffsetClearance> = pairs
        .references
        .iter()
        .zip(&pairs.clearances)
        .filter(|(r, _)| *r == name)
        .map(|(_, c)| c.clone())
        .collect();
    eprintln!(
        "scan: the plot draws {name} (in the pair of least SF, with {}) against the {} well(s) it is the reference of",
        pairs.clearances[worst].name,
        found.len()
    );
    draw(
        path,
        (name, &reference.trajectory),
        wells,
        &found,
        args,
        units,
    )
}

/// A field well as computed: its trajectory, and what was assumed of its file.
struct Computed {
    well: OffsetWell,
    /// Its depths were in this unit, converted to the run's.
    converted: Option<Units>,
    /// Its angles all fit radians but were read as degrees.
    radians: bool,
}

/// A field well's trajectory, in the run's unit, tied in at its slot; `Err` says why not.
fn field_trajectory(well: FieldSurvey, units: Units, args: &SurveyArgs) -> Result<Computed> {
    let source = format!("{} (well {})", well.source.display(), well.name);
    let mut survey = well.survey;
    if survey.md.is_empty() {
        bail!("{source}: no stations");
    }
    let converted = survey.convert_to(units);
    let radians = survey_input::radians_warning(&survey, &source).is_some();
    let tie_in = slot_tie_in(&survey).unwrap_or(args.tie_in.unwrap_or_default());
    let trajectory = survey_input::compute(&mut survey, &source, &tie_in, args)?;
    Ok(Computed {
        well: OffsetWell::survey(well.name, trajectory),
        converted,
        radians,
    })
}

/// Every readable well of the fields, named uniquely; what could not be read, one line each.
fn read_wells(
    args: &Args,
    units: Units,
    reference: Option<&str>,
) -> Result<(Vec<OffsetWell>, Vec<String>)> {
    let mut surveys: Vec<FieldSurvey> = Vec::new();
    let mut faults: Vec<String> = Vec::new();
    let mut not_surveys: Vec<PathBuf> = Vec::new();
    let mut well_files: Vec<PathBuf> = Vec::new();
    for path in &args.fields {
        let listing = read_field(path)?;
        surveys.extend(listing.wells);
        faults.extend(listing.unreadable.iter().map(ToString::to_string));
        not_surveys.extend(listing.not_surveys);
        well_files.extend(listing.well_files);
    }
    // The well files' programs, composed in parallel; the files their legs name are parts
    // of those wells, not wells of their own.
    let programs: Vec<Result<WellSurvey>> = well_files
        .par_iter()
        .map(|p| well_file(p, &args.survey, &args.error_model))
        .collect();
    let mut programs_read = Vec::new();
    for p in programs {
        match p {
            Ok(w) => programs_read.push(w),
            Err(e) => faults.push(crate::one_line(&e)),
        }
    }
    let canonical = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    let legs: std::collections::HashSet<PathBuf> = programs_read
        .iter()
        .flat_map(|w| w.legs.iter().map(|l| canonical(&l.source)))
        .collect();
    surveys.retain(|s| !legs.contains(&canonical(&s.source)));
    not_surveys.retain(|p| !legs.contains(&canonical(p)));
    if !not_surveys.is_empty() {
        let shown: Vec<String> = not_surveys
            .iter()
            .take(5)
            .map(|p| p.display().to_string())
            .collect();
        let more = not_surveys.len().saturating_sub(shown.len());
        eprintln!(
            "scan: {} files left out, not surveys by their extension: {}{}",
            not_surveys.len(),
            shown.join(", "),
            if more > 0 {
                format!(" and {more} more")
            } else {
                String::new()
            }
        );
    }
    // Two wells of one name would be one name in every report: which is which cannot be
    // told, so the scan does not go on.
    let mut seen: std::collections::HashMap<&str, &Path> = std::collections::HashMap::new();
    let named = surveys
        .iter()
        .map(|s| (s.name.as_str(), s.source.as_path()))
        .chain(
            programs_read
                .iter()
                .map(|w| (w.name.as_str(), w.file.as_path())),
        );
    for (name, source) in named {
        if let Some(first) = seen.insert(name, source) {
            bail!(
                "two wells named '{}' in the field: {} and {} (rename one: the reports name wells by name)",
                name,
                first.display(),
                source.display()
            );
        }
    }
    let (own, others): (Vec<FieldSurvey>, Vec<FieldSurvey>) = surveys
        .into_iter()
        .partition(|s| Some(s.name.as_str()) == reference);
    for s in &own {
        eprintln!(
            "scan: {} (well {}) has the reference's name: taken to be the reference itself, left out",
            s.source.display(),
            s.name
        );
    }
    let computed: Vec<Result<Computed>> = others
        .into_par_iter()
        .map(|s| field_trajectory(s, units, &args.survey))
        .collect();
    let mut wells = Vec::with_capacity(computed.len() + programs_read.len());
    for w in programs_read {
        if Some(w.name.as_str()) == reference {
            eprintln!(
                "scan: {} (well {}) has the reference's name: taken to be the reference itself, left out",
                w.file.display(),
                w.name
            );
            continue;
        }
        let model = WellModel::of_well(&w);
        wells.push(OffsetWell {
            name: w.name,
            trajectory: w.trajectory,
            model,
            kick_off: None,
            lineage: w.lineage,
        });
    }
    let (mut converted, mut radians) = (Vec::new(), Vec::new());
    for w in computed {
        match w {
            Ok(c) => {
                if let Some(from) = c.converted {
                    converted.push((c.well.name.clone(), from));
                }
                if c.radians {
                    radians.push(c.well.name.clone());
                }
                wells.push(c.well);
            }
            Err(e) => faults.push(crate::one_line(&e)),
        }
    }
    if let Some((_, from)) = converted.first() {
        eprintln!(
            "scan: {} wells' depths in {}, converted to {} (--units)",
            converted.len(),
            from.name(),
            units.name()
        );
    }
    if !radians.is_empty() {
        eprintln!(
            "boresight: warning: {} field wells ({}{}) have every inclination within 0..π and every azimuth within 0..2π, and no angle unit in their headers: read as degrees",
            radians.len(),
            radians
                .iter()
                .take(5)
                .cloned()
                .collect::<Vec<_>>()
                .join(", "),
            if radians.len() > 5 { ", ..." } else { "" }
        );
    }
    Ok((wells, faults))
}

/// Names the field's unreadable files; an error unless `--skip-unreadable`.
fn faults_said(faults: &[String], args: &Args) -> Result<()> {
    if faults.is_empty() {
        return Ok(());
    }
    for f in faults {
        eprintln!("scan: cannot read: {f}");
    }
    if !args.skip_unreadable {
        bail!(
            "{} of the field's survey files could not be read (above); a well left out is a well not checked (--skip-unreadable goes on without them)",
            faults.len()
        );
    }
    eprintln!(
        "scan: going on without {} unreadable file(s): the scan does not cover them",
        faults.len()
    );
    Ok(())
}

/// `scan --all`: every pair of the field's wells within the radius.
fn run_all(args: &Args, units: Units, outputs: &[&Path]) -> Result<Outcome> {
    check_outputs("scan", &args.error_model, outputs)?;
    let (field, uncertainty) = run_model(
        "scan",
        &ModelArgs {
            error_model: &args.error_model,
            field: &args.field,
            north: &args.north,
        },
        &HeaderField::default(),
        "",
    )?;
    let (wells, faults) = read_wells(args, units, None)?;
    faults_said(&faults, args)?;
    let settings = args.separation.settings();
    let pairs = scan_pairs(
        &wells,
        &uncertainty,
        &settings.rule(units),
        args.radius * units.per_metre(),
    )?;
    let report = alarms(&pairs.clearances, &args.rule);
    if let Some(path) = &args.plot {
        draw_worst_pair(path, &wells, &pairs, args, units)?;
    }
    let run = ScanRun {
        clearance: ClearanceRun {
            reference: "every well of the field",
            units,
            settings: &settings,
            uncertainty: &uncertainty,
        },
        radius_m: args.radius,
        alarm: &args.rule,
        field: pairs.field,
    };
    finish(
        args,
        pairs_output(&pairs, &run),
        pairs_summary_table(&report, &pairs, &run),
        &pairs_report(&pairs, &report, &run),
        (&field, &report),
    )
}

/// Writes the rows and the summary, says the field and the report, and gives the exit
/// status (3 on a stop under --strict).
fn finish(
    args: &Args,
    rows: Table,
    summary: Table,
    report: &str,
    (field, alarms): (&ReferenceField, &[WellAlarm]),
) -> Result<Outcome> {
    // The two files at once: each waits for the disk (fsync) for a few ms.
    let options = args.text.options();
    let (rows_written, summary_written) = std::thread::scope(|s| {
        let summary = args
            .summary
            .as_ref()
            .map(|path| s.spawn(|| write_table_with(summary, path, &options)));
        let rows = write_table_with(rows, &args.output, &options);
        (rows, summary.map(|job| job.join()))
    });
    rows_written?;
    match summary_written {
        Some(Ok(written)) => written?,
        Some(Err(_)) => anyhow::bail!("writing the summary stopped"),
        None => {}
    }
    if field.site.is_some() {
        eprintln!("scan: field: {}", field.describe());
    }
    eprint!("{report}");
    args.separation.hole_note("scan");
    if args.strict && alarms.iter().any(|a| a.status == Status::Stop) {
        return Ok(Outcome::Flagged);
    }
    Ok(Outcome::Success)
}

pub fn run(args: &Args) -> Result<Outcome> {
    let units: Units = args.survey.units.into();
    if args.summary.as_deref() == Some(Path::new("-")) && args.output == Path::new("-") {
        bail!("the clearance rows and the summary cannot both go to standard output");
    }
    let mut outputs = vec![args.output.as_path()];
    outputs.extend(args.summary.as_deref());
    let Some(reference_path) = &args.reference else {
        return run_all(args, units, &outputs);
    };
    if is_well_file(reference_path) {
        return run_well_reference(args, reference_path, units, &outputs);
    }
    let ClearanceReference {
        trajectory: reference,
        field: reference_field,
        uncertainty,
    } = clearance_reference(
        "scan",
        &ReferenceArgs {
            path: reference_path,
            survey: &args.survey,
            error_model: &args.error_model,
            field: &args.field,
            north: &args.north,
        },
        &outputs,
    )?;
    let (wells, faults) = read_wells(args, units, Some(&stem(reference_path)))?;
    faults_said(&faults, args)?;
    let settings = args.separation.settings();
    let radius = args.radius * units.per_metre();
    let found = scan(
        &reference,
        &wells,
        &uncertainty,
        &settings.rule(units),
        radius,
    )?;
    report_scan(
        args,
        (reference_path, (&stem(reference_path), &reference)),
        (&wells, &found),
        (&settings, &uncertainty),
        &reference_field,
    )
}

/// `scan REF.toml`: the reference under its own program; the field's surveys (and well
/// files without tools) under `--error-model`, which is then needed only for them; a field
/// well file that shares the reference's path (its sidetrack, a sibling) compared from where
/// they part.
fn run_well_reference(
    args: &Args,
    reference_path: &Path,
    units: Units,
    outputs: &[&Path],
) -> Result<Outcome> {
    check_outputs("scan", &args.error_model, outputs)?;
    let reference = well_file(reference_path, &args.survey, &args.error_model)?;
    let Some(reference_model) = WellModel::of_well(&reference) else {
        bail!(
            "{}: its legs name no tool: scan needs the reference's uncertainty",
            reference_path.display()
        );
    };
    let run_model = match &args.error_model.error_model {
        Some(_) => Some(
            run_model(
                "scan",
                &ModelArgs {
                    error_model: &args.error_model,
                    field: &args.field,
                    north: &args.north,
                },
                &HeaderField::default(),
                "",
            )?
            .1,
        ),
        None => None,
    };
    let (wells, faults) = read_wells(args, units, Some(&reference.name))?;
    faults_said(&faults, args)?;
    let run_model = match run_model {
        Some(settings) => WellModel::One(settings),
        None => match wells.iter().find(|w| w.model.is_none()) {
            Some(w) => bail!(
                "field well {}: a survey (or a well file whose legs name no tool): give --error-model for it",
                w.name
            ),
            None => reference_model.clone(),
        },
    };
    let settings = args.separation.settings();
    let reference_well = OffsetWell {
        name: reference.name.clone(),
        trajectory: reference.trajectory.clone(),
        model: Some(reference_model.clone()),
        kick_off: None,
        lineage: reference.lineage.clone(),
    };
    let found = scan_with(
        &reference_well,
        &wells,
        &run_model,
        &settings.rule(units),
        args.radius * units.per_metre(),
    )?;
    report_scan(
        args,
        (reference_path, (&reference.name, &reference.trajectory)),
        (&wells, &found),
        (&settings, reference_model.first()),
        &reference.reference,
    )
}

/// The alarm report of one reference's scan: the plot when asked for, the rows and the
/// summary written, the report said.
fn report_scan(
    args: &Args,
    (reference_path, (name, reference)): (&Path, (&str, &boresight_survey::Trajectory)),
    (wells, found): (&[OffsetWell], &boresight_pipeline::FieldScan),
    (settings, uncertainty): (
        &boresight_pipeline::ClearanceSettings,
        &boresight_pipeline::UncertaintySettings,
    ),
    reference_field: &ReferenceField,
) -> Result<Outcome> {
    let units: Units = args.survey.units.into();
    let report = alarms(&found.wells, &args.rule);
    let reference_name = reference_path.display().to_string();
    let run = ScanRun {
        clearance: ClearanceRun {
            reference: &reference_name,
            units,
            settings,
            uncertainty,
        },
        radius_m: args.radius,
        alarm: &args.rule,
        field: found.field,
    };
    if let Some(path) = &args.plot {
        draw(path, (name, reference), wells, &found.wells, args, units)?;
    }
    finish(
        args,
        scan_output(found, &run),
        scan_summary_table(&report, &run),
        &scan_report(found, &report, &run),
        (reference_field, &report),
    )
}
