//! `boresight clearance REF --offset OFF... --error-model M -o OUT`: anti-collision of a
//! reference well against offset wells (docs/guide/clearance.md, docs/model.md#clearance).

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use boresight_formats::{
    HeaderField, SurveyColumns, TableFormat, is_well_file, write_bytes, write_table_with,
};
use boresight_pipeline::{
    LoadOptions, OffsetClearance, OffsetWell, ReferenceField, UncertaintySettings, Units,
    WellModel, WellOptions, WellSurvey, clearance, clearance_with, well_survey,
};
use boresight_render::{ClearanceRun, clearance_output, clearance_summary};
use boresight_survey::Trajectory;

use crate::args::{
    ErrorModelArgs, FieldArgs, NorthArgs, SeparationArgs, SurveyArgs, TextArgs, finite,
    unique_stems,
};
use crate::plot::{Bands, ClearancePlot, CylinderArgs, OffsetSeries, Trace, render};
use crate::{Outcome, survey_input};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The reference well: a survey (CSV, Parquet, JSON, WITSML or LAS 2.0; a first row with
    /// tvd, north and east ties it in there, its slot, else at --tie-in), or a well file
    /// (.toml) evaluated under its own legs' tools.
    #[arg(value_name = "REF")]
    pub reference: PathBuf,
    /// An offset well, a survey or a well file as the reference (repeat for several).
    #[arg(long = "offset", value_name = "OFF", required = true)]
    pub offsets: Vec<PathBuf>,
    /// Output: one row per reference station per offset (.csv, .json, .parquet; - for CSV
    /// on standard output).
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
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
    /// Report every offset whose separation factor falls below S (exit 3 with --strict).
    #[arg(long, value_name = "S", value_parser = finite, allow_hyphen_values = true)]
    pub min_sf: Option<f64>,
    /// Exit with status 3 when a separation factor is below --min-sf.
    #[arg(long, requires = "min_sf")]
    pub strict: bool,
    #[command(flatten)]
    pub text: TextArgs,
    /// Also draw the clearance as an SVG: the wells around the slot (spider) and in
    /// section, the travelling cylinder, the ladder and the separation factor against MD.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub cylinder: CylinderArgs,
}

/// A survey file to its trajectory, tied in at its first row's position when it has one.
fn well(path: &Path, units: Units, args: &SurveyArgs) -> Result<Trajectory> {
    well_of(path, survey_input::read(path, units)?, args)
}

/// The trajectory of a survey read from `path`.
pub(crate) fn well_of(
    path: &Path,
    mut survey: SurveyColumns,
    args: &SurveyArgs,
) -> Result<Trajectory> {
    let source = path.display().to_string();
    let tie_in =
        boresight_pipeline::slot_tie_in(&survey).unwrap_or(args.tie_in.unwrap_or_default());
    let radians = survey_input::radians_warning(&survey, &source);
    let t = survey_input::compute(&mut survey, &source, &tie_in, args)?;
    if let Some(w) = radians {
        eprintln!("{w}");
    }
    Ok(t)
}

/// The reference well of `clearance` and `scan`, with the field and error model its run
/// evaluates both wells' uncertainty in.
pub(crate) struct ClearanceReference {
    pub trajectory: Trajectory,
    pub field: ReferenceField,
    pub uncertainty: UncertaintySettings,
}

/// The options a reference is read and evaluated with.
pub(crate) struct ReferenceArgs<'a> {
    pub path: &'a Path,
    pub survey: &'a SurveyArgs,
    pub error_model: &'a ErrorModelArgs,
    pub field: &'a FieldArgs,
    pub north: &'a NorthArgs,
}

/// Reads the reference and sets up the run's error model: the reference's file may say the
/// field it was surveyed in (a LAS header), used where no option gives it, and said. Refuses
/// a run without `--error-model` and one with `--error-sources`, and an output that is not
/// a table of approaches.
pub(crate) fn clearance_reference(
    command: &str,
    args: &ReferenceArgs<'_>,
    outputs: &[&Path],
) -> Result<ClearanceReference> {
    check_outputs(command, args.error_model, outputs)?;
    let units: Units = args.survey.units.into();
    let reference_survey = survey_input::read(args.path, units)?;
    let (field, uncertainty) = run_model(
        command,
        &ModelArgs {
            error_model: args.error_model,
            field: args.field,
            north: args.north,
        },
        &reference_survey.field,
        &args.path.display().to_string(),
    )?;
    let trajectory = well_of(args.path, reference_survey, args.survey)?;
    Ok(ClearanceReference {
        trajectory,
        field,
        uncertainty,
    })
}

/// The options the wells' error model and field are set up from.
pub(crate) struct ModelArgs<'a> {
    pub error_model: &'a ErrorModelArgs,
    pub field: &'a FieldArgs,
    pub north: &'a NorthArgs,
}

/// Refuses `--error-sources` and an output that is not a table of approaches.
pub(crate) fn check_outputs(
    command: &str,
    error_model: &ErrorModelArgs,
    outputs: &[&Path],
) -> Result<()> {
    for out in outputs.iter().filter(|o| **o != Path::new("-")) {
        // The extension read as every command reads it (any case, `.pq`); the trajectory
        // formats have no place for a table of approaches.
        match TableFormat::from_path(out) {
            Ok(TableFormat::Csv | TableFormat::Json | TableFormat::Parquet) => {}
            _ => bail!(
                "{}: {command} writes .csv, .json or .parquet (a table of approaches, not a \
                 trajectory)",
                out.display()
            ),
        }
    }
    if error_model.error_sources.is_some() {
        bail!("--error-sources is for trajectory and process, not {command}");
    }
    Ok(())
}

/// The run's field (the options', else what the reference's file header says, `source`
/// naming it) and error model; refuses a run without `--error-model`.
pub(crate) fn run_model(
    command: &str,
    args: &ModelArgs<'_>,
    header: &HeaderField,
    source: &str,
) -> Result<(ReferenceField, UncertaintySettings)> {
    let (field, latitude) =
        args.field
            .reference_with_header(args.north, args.error_model.latitude, header, source)?;
    let mut error_model = args.error_model.clone();
    error_model.latitude = latitude;
    let Some(uncertainty) = error_model.settings(&field)? else {
        bail!("{command} needs --error-model (the wells' position uncertainty)");
    };
    Ok((field, uncertainty))
}

/// A well file's definitive survey, evaluated as `well` would with this run's options; its
/// lengths must be in the run's unit.
pub(crate) fn well_file(
    path: &Path,
    survey: &SurveyArgs,
    error_model: &ErrorModelArgs,
) -> Result<WellSurvey> {
    let options = WellOptions {
        method: survey.method.into(),
        vs_azimuth: survey.vs_azimuth.map(f64::to_radians),
        load: LoadOptions::with_xcl_tortuosity(
            error_model.accept_modified_model,
            error_model.xcl_tortuosity,
        ),
        uncertainty: error_model.options(),
        ..WellOptions::default()
    };
    let well = well_survey(path, &options)?;
    let (found, wanted) = (well.trajectory.units(), Units::from(survey.units));
    if found != wanted {
        bail!(
            "{}: its lengths are in {}, the run's in {} (--units {})",
            path.display(),
            found.name(),
            wanted.name(),
            found.name()
        );
    }
    Ok(well)
}

pub fn run(args: &Args) -> Result<Outcome> {
    if is_well_file(&args.reference) || args.offsets.iter().any(|p| is_well_file(p)) {
        return run_with_wells(args);
    }
    let units: Units = args.survey.units.into();
    let ClearanceReference {
        trajectory: reference,
        field: reference_field,
        uncertainty,
    } = clearance_reference(
        "clearance",
        &ReferenceArgs {
            path: &args.reference,
            survey: &args.survey,
            error_model: &args.error_model,
            field: &args.field,
            north: &args.north,
        },
        &[&args.output],
    )?;
    // Wells that share a file stem keep names of their own (`A-2`, `A-2-2`): in the
    // output's `offset` column and on the plot.
    let mut files = vec![args.reference.clone()];
    files.extend(args.offsets.iter().cloned());
    let names = unique_stems(&files);
    let offsets = args
        .offsets
        .iter()
        .zip(names.iter().skip(1).cloned())
        .map(|(path, name)| Ok(OffsetWell::survey(name, well(path, units, &args.survey)?)))
        .collect::<Result<Vec<_>>>()?;
    let settings = args.separation.settings();
    let results = clearance(&reference, &offsets, &uncertainty, &settings.rule(units))?;
    write_outputs(
        args,
        (&names[0], &reference),
        &offsets,
        &results,
        (&settings, &uncertainty),
    )?;
    if reference_field.site.is_some() {
        eprintln!("clearance: field: {}", reference_field.describe());
    }
    eprint!("{}", clearance_summary(&results, units));
    args.separation.hole_note("clearance");
    report_min_sf(args, &results)
}

/// The plot, when asked for, and the table of approaches.
fn write_outputs(
    args: &Args,
    (name, reference): (&str, &Trajectory),
    offsets: &[OffsetWell],
    results: &[OffsetClearance],
    (settings, uncertainty): (&boresight_pipeline::ClearanceSettings, &UncertaintySettings),
) -> Result<()> {
    let units: Units = args.survey.units.into();
    if let Some(path) = &args.plot {
        let mut traces = vec![Trace::from_trajectory(name, reference)];
        traces.extend(
            offsets
                .iter()
                .map(|o| Trace::from_trajectory(&o.name, &o.trajectory)),
        );
        let plot = ClearancePlot {
            offsets: OffsetSeries::of_results(results),
            rule: boresight_pipeline::AlarmRule::default(),
            north_up: args.cylinder.tc_north_up,
            radius: args.cylinder.tc_radius,
        };
        let svg = render(&traces, units.name(), &Bands::default(), Some(&plot))?;
        write_bytes(path, svg.as_bytes())?;
    }
    let table = clearance_output(
        results,
        &ClearanceRun {
            reference: &args.reference.display().to_string(),
            units,
            settings,
            uncertainty,
        },
    );
    write_table_with(table, &args.output, &args.text.options())?;
    Ok(())
}

/// The offsets below `--min-sf`, said on stderr; status 3 under `--strict`.
fn report_min_sf(args: &Args, results: &[OffsetClearance]) -> Result<Outcome> {
    let below: Vec<&str> = match args.min_sf {
        Some(limit) => results
            .iter()
            .filter(|o| o.minimum().is_some_and(|r| r.approach.sf < limit))
            .map(|o| o.name.as_str())
            .collect(),
        None => Vec::new(),
    };
    if let Some(limit) = args.min_sf
        && !below.is_empty()
    {
        eprintln!(
            "clearance: separation factor below {limit}: {}",
            below.join(", ")
        );
        if args.strict {
            return Ok(Outcome::Flagged);
        }
    }
    Ok(Outcome::Success)
}

/// `clearance` where some wells are well files: each such well evaluated under its own
/// program (its legs' tools), the others under `--error-model`; a well file that descends
/// from another of the run's wells (its sidetrack, or a sibling) compared from where their
/// paths part.
fn run_with_wells(args: &Args) -> Result<Outcome> {
    check_outputs("clearance", &args.error_model, &[&args.output])?;
    let units: Units = args.survey.units.into();
    let mut files = vec![args.reference.clone()];
    files.extend(args.offsets.iter().cloned());
    let names = unique_stems(&files);
    // The run's model, for the wells that are surveys (or well files without tools).
    let header = HeaderField::default();
    let run_model = match &args.error_model.error_model {
        Some(_) => Some(
            run_model(
                "clearance",
                &ModelArgs {
                    error_model: &args.error_model,
                    field: &args.field,
                    north: &args.north,
                },
                &header,
                &args.reference.display().to_string(),
            )?
            .1,
        ),
        None => None,
    };
    let needs_model = |path: &Path| -> Result<WellModel> {
        match &run_model {
            Some(settings) => Ok(WellModel::One(settings.clone())),
            None => bail!(
                "{}: a survey, or a well file whose legs name no tool: give --error-model for it",
                path.display()
            ),
        }
    };
    struct Read {
        trajectory: Trajectory,
        model: WellModel,
        well: Option<WellSurvey>,
    }
    let read = |path: &Path| -> Result<Read> {
        if is_well_file(path) {
            let mut w = well_file(path, &args.survey, &args.error_model)?;
            let model = match WellModel::of_well(&w) {
                Some(m) => m,
                None => needs_model(path)?,
            };
            let trajectory = w.trajectory.clone();
            w.covariances = None;
            Ok(Read {
                trajectory,
                model,
                well: Some(w),
            })
        } else {
            Ok(Read {
                trajectory: well(path, units, &args.survey)?,
                model: needs_model(path)?,
                well: None,
            })
        }
    };
    let into_well = |name: String, r: Read| OffsetWell {
        name,
        trajectory: r.trajectory,
        model: Some(r.model),
        kick_off: None,
        lineage: r.well.map(|w| w.lineage).unwrap_or_default(),
    };
    let reference = into_well(names[0].clone(), read(&args.reference)?);
    let mut offsets = Vec::with_capacity(args.offsets.len());
    for (path, name) in args.offsets.iter().zip(names.iter().skip(1)) {
        offsets.push(into_well(name.clone(), read(path)?));
    }
    let settings = args.separation.settings();
    // Every well read has a model of its own; the run's, when given, is named in the
    // output's metadata for the surveys.
    let run = run_model
        .clone()
        .map(WellModel::One)
        .or_else(|| reference.model.clone())
        .ok_or_else(|| anyhow::anyhow!("clearance needs --error-model"))?;
    let results = clearance_with(&reference, &offsets, &run, &settings.rule(units))?;
    write_outputs(
        args,
        (&names[0], &reference.trajectory),
        &offsets,
        &results,
        (&settings, reference.model.as_ref().unwrap_or(&run).first()),
    )?;
    eprint!("{}", clearance_summary(&results, units));
    args.separation.hole_note("clearance");
    report_min_sf(args, &results)
}
