//! `boresight trajectory SURVEY -o OUT`: a station list -> positions (interface.md).

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use boresight_formats::render::{
    RowKinds, covariance_columns as covariance_columns_of, error_sources_table, station_rows,
    trajectory_metadata, trajectory_summary, trajectory_table, uncertainty_columns,
    uncertainty_metadata,
};
use boresight_formats::write_table;
use boresight_pipeline::{Units, position_uncertainty, uncertainty_at_points};

use crate::args::{ErrorModelArgs, FieldArgs, NorthArgs, SurveyArgs, finite, positive};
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
    /// Station list: CSV, Parquet, JSON or WITSML 1.4.1.1 with md, inc, azi (aliases accepted).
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
    /// Decimals in CSV and JSON (default: the shortest form that reads back exactly).
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
    #[command(flatten)]
    pub error_model: ErrorModelArgs,
    #[command(flatten)]
    pub field: FieldArgs,
    #[command(flatten)]
    pub north: NorthArgs,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let source = args.survey.display().to_string();
    let units: Units = args.survey_args.units.into();
    let mut survey = survey_input::read(&args.survey, units)?;
    let tie_in = args.survey_args.tie_in.unwrap_or_default();
    let stations = survey.md.len();
    let t = survey_input::compute(&mut survey, &source, &tie_in, &args.survey_args)?;
    let interpolated = args.at.is_some() || args.step.is_some();
    let rows = RowKinds {
        tie_in_rows: if interpolated { 0 } else { t.len() - stations },
        station_type: "unknown",
    };
    let mut metadata = trajectory_metadata(&t, units, &tie_in, &source, rows);
    let summary = trajectory_summary(&t, units);
    let site = args.north.site_field()?;
    let uncertainty = args.error_model.settings(
        &args.north,
        site.as_ref(),
        args.field.ref_b_total,
        args.field.ref_dip,
        args.field.ref_gravity,
    )?;
    let points = match (&args.at, args.step) {
        (Some(mds), _) => Some(t.at_mds(&mds.0).map_err(|e| anyhow!("--at: {e}"))?),
        (None, Some(step)) => Some(t.with_step(step).map_err(|e| anyhow!("--step: {e}"))?),
        (None, None) => None,
    };
    let mut covariance_columns = None;
    if let Some(settings) = &uncertainty {
        let sigma = args.error_model.sigma;
        let columns = match &points {
            // Rows on the arc: each one's covariance as that of a station there.
            Some(points) => {
                let (u, rows) = uncertainty_at_points(&t, units, settings, points)?;
                if let Some(path) = &args.error_model.error_sources {
                    write_table(
                        error_sources_table(&t, &u, &settings.model),
                        path,
                        args.precision,
                    )?;
                }
                let inc: Vec<f64> = points.iter().map(|p| p.inc).collect();
                let azi: Vec<f64> = points.iter().map(|p| p.azi).collect();
                covariance_columns_of(&rows, &inc, &azi, sigma)
            }
            None => {
                let u = position_uncertainty(&t, units, settings)?;
                if let Some(path) = &args.error_model.error_sources {
                    write_table(
                        error_sources_table(&t, &u, &settings.model),
                        path,
                        args.precision,
                    )?;
                }
                uncertainty_columns(&t, &u, sigma)
            }
        };
        covariance_columns = Some(columns);
        metadata.extend(uncertainty_metadata(
            &settings.model,
            &settings.field,
            sigma,
        ));
    }
    let mut table = match points {
        Some(points) => trajectory_table(&points, units),
        None => station_rows(t, units),
    };
    if let Some(extra) = covariance_columns {
        table.columns.extend(extra.columns);
    }
    table.metadata = metadata;
    write_table(table, &args.output, args.precision)?;
    eprintln!("trajectory: {summary}");
    Ok(Outcome::Success)
}
