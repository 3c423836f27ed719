//! `boresight trajectory SURVEY -o OUT`: a station list -> positions
//! (docs/reference/commands.md).

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use boresight_formats::write_table_with;
use boresight_pipeline::{Units, position_uncertainty, uncertainty_at_points};
use boresight_render::{
    RowUncertainty, Rows, error_sources_table, trajectory_output, trajectory_summary,
};

use crate::args::{ErrorModelArgs, FieldArgs, NorthArgs, SurveyArgs, TextArgs, finite, positive};
use crate::{Outcome, survey_input};

/// A comma-separated list of MDs (one clap value, not several).
#[derive(Debug, Clone, PartialEq)]
pub struct MdList(pub Vec<f64>);

fn parse_mds(text: &str) -> Result<MdList, String> {
    text.split(',')
        .map(finite)
        .collect::<Result<_, _>>()
        .map(MdList)
}

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Station list: CSV, Parquet, JSON, WITSML 1.4.1.1 or LAS 2.0 with md, inc, azi (aliases accepted).
    #[arg(value_name = "SURVEY")]
    pub survey: PathBuf,
    /// Output: .csv, .json, .parquet, .xml (WITSML 1.4.1.1) or .las (LAS 2.0); - for CSV on
    /// standard output.
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    #[command(flatten)]
    pub survey_args: SurveyArgs,
    /// Output rows at exactly these MDs (interpolated on the arc) instead of the stations.
    #[arg(long, value_name = "MD[,MD...]", value_parser = parse_mds, conflicts_with = "step")]
    pub at: Option<MdList>,
    /// The stations plus a row every M along hole.
    #[arg(long, value_name = "M", value_parser = positive)]
    pub step: Option<f64>,
    #[command(flatten)]
    pub text: TextArgs,
    #[command(flatten)]
    pub error_model: ErrorModelArgs,
    #[command(flatten)]
    pub field: FieldArgs,
    #[command(flatten)]
    pub north: NorthArgs,
}

pub fn run(args: &Args) -> Result<Outcome> {
    if boresight_formats::is_well_file(&args.survey) {
        return of_well(args);
    }
    let source = args.survey.display().to_string();
    let units: Units = args.survey_args.units.into();
    let mut survey = survey_input::read(&args.survey, units)?;
    // A survey that lists its first row's position is tied in there (a trajectory this
    // tool wrote, a WITSML listing), unless --tie-in says otherwise.
    let tie_in = args
        .survey_args
        .tie_in
        .or_else(|| boresight_pipeline::slot_tie_in(&survey))
        .unwrap_or_default();
    let stations = survey.md.len();
    if stations >= crate::pages::LARGE_SURVEY {
        crate::pages::huge();
    }
    let radians = survey_input::radians_warning(&survey, &source);
    let t = survey_input::compute(&mut survey, &source, &tie_in, &args.survey_args)?;
    let mut summary = trajectory_summary(&t);
    // A survey file's header (LAS `MFLD`, `MDEC`, ...) gives the error model's field where
    // the options do not; an option always wins.
    let header = match args.error_model.error_model {
        Some(_) => survey.field,
        None => Default::default(),
    };
    let (reference, latitude) = args.field.reference_with_header(
        &args.north,
        args.error_model.latitude,
        &header,
        &source,
    )?;
    let mut error_model = args.error_model.clone();
    error_model.latitude = latitude;
    let uncertainty = error_model.settings(&reference)?;
    let points = match (&args.at, args.step) {
        (Some(mds), _) => Some(t.at_mds(&mds.0).map_err(|e| anyhow!("--at: {e}"))?),
        (None, Some(step)) => Some(t.with_step(step).map_err(|e| anyhow!("--step: {e}"))?),
        (None, None) => None,
    };
    // Each row's covariance: at a station the station's, between two that of a survey
    // station there.
    let covariance = match (&uncertainty, &points) {
        (Some(u), Some(points)) => Some(uncertainty_at_points(&t, u, points)?),
        (Some(u), None) => {
            let all = position_uncertainty(&t, u)?;
            Some((all, Vec::new()))
        }
        (None, _) => None,
    };
    if let (Some(path), Some(u), Some((all, _))) =
        (&args.error_model.error_sources, &uncertainty, &covariance)
    {
        write_table_with(
            error_sources_table(&t, all, &u.model),
            path,
            &args.text.options(),
        )?;
    }
    if let Some(points) = &points {
        let what = if args.at.is_some() {
            "at the MDs given"
        } else {
            "with the steps"
        };
        summary = format!("{} rows {what}, of {summary}", points.len());
    }
    let rows = match &points {
        Some(points) => Rows::Points(points),
        None => Rows::Stations {
            tie_in_rows: t.len() - stations,
        },
    };
    let row_uncertainty =
        uncertainty
            .as_ref()
            .zip(covariance.as_ref())
            .map(|(settings, (all, at_rows))| RowUncertainty {
                settings,
                covariances: match points {
                    Some(_) => at_rows.as_slice(),
                    None => all.covariances.as_slice(),
                },
                bias: all.bias.as_deref(),
            });
    let table = trajectory_output(t, rows, &tie_in, &source, row_uncertainty);
    write_table_with(table, &args.output, &args.text.options())?;
    if let Some(w) = radians {
        eprintln!("{w}");
    }
    if reference.site.is_some() && uncertainty.is_some() {
        eprintln!("trajectory: field: {}", reference.describe());
    }
    eprintln!("trajectory: {summary}");
    Ok(Outcome::Success)
}

/// `trajectory WELL.toml`: the well's definitive survey, as `well` writes it, with the
/// options of `trajectory` that apply to a well. Those that do not (the well file names
/// each leg's tool, its field and its slot) are refused, naming the option.
fn of_well(args: &Args) -> Result<Outcome> {
    let e = &args.error_model;
    let refused = [
        ("--error-model", e.error_model.is_some()),
        ("--error-sources", e.error_sources.is_some()),
        ("--latitude", e.latitude.is_some()),
        ("--at", args.at.is_some()),
        ("--step", args.step.is_some()),
        ("--tie-in", args.survey_args.tie_in.is_some()),
        ("--ref-b-total", args.field.ref_b_total.is_some()),
        ("--ref-dip", args.field.ref_dip.is_some()),
        (
            "--units",
            args.survey_args.units != crate::args::UnitsArg::M,
        ),
    ];
    if let Some((option, _)) = refused.iter().find(|(_, given)| *given) {
        return Err(anyhow!(
            "{}: a well file names its own tools, field, slot and units: {option} is not taken with one (run `boresight well` for its overlap QC)",
            args.survey.display()
        ));
    }
    let options = boresight_pipeline::WellOptions {
        method: args.survey_args.method.into(),
        vs_azimuth: args.survey_args.vs_azimuth.map(f64::to_radians),
        load: boresight_pipeline::LoadOptions::with_xcl_tortuosity(
            e.accept_modified_model,
            e.xcl_tortuosity,
        ),
        uncertainty: boresight_pipeline::UncertaintyOptions {
            gravity_mps2: e.gravity_mps2,
            ellipse_sigma: e.sigma,
            borehole_toolface: e.toolface == crate::args::ToolfaceArg::Borehole,
            ..boresight_pipeline::UncertaintyOptions::default()
        },
        overlap_k: boresight_pipeline::DEFAULT_OVERLAP_K,
    };
    super::well::write_well(&args.survey, &options, &args.output, None, &args.text)?;
    Ok(Outcome::Success)
}
