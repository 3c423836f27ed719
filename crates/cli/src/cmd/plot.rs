//! `boresight plot TRAJ... -o FILE.svg`: plan view, vertical section and QC against MD of
//! trajectories, as SVG (drawn by [`crate::plot`]).

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use boresight_formats::{read_table, write_bytes};
use boresight_pipeline::Units;

use crate::Outcome;
use crate::args::UnitsArg;
use crate::args::parse_alarm_rule;
use crate::plot::{Bands, ClearancePlot, CylinderArgs, Trace, offset_series, render};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Trajectories (the output of process or trajectory: CSV, Parquet or JSON), or well
    /// files (.toml), each drawn as its definitive survey.
    #[arg(value_name = "TRAJ", required = true)]
    pub trajectories: Vec<PathBuf>,
    /// The SVG to write.
    #[arg(short, long, value_name = "FILE.svg")]
    pub output: PathBuf,
    /// Unit of the depths and positions, for the axis labels (default: the file's metadata, else m).
    #[arg(long, value_enum)]
    pub units: Option<UnitsArg>,
    #[command(flatten)]
    pub bands: Bands,
    /// A `clearance` or `scan` output: adds the travelling cylinder, the ladder and the
    /// separation factor against MD. Give the reference first and the offsets after it
    /// to draw them all on the plan, as a spider around the reference's slot.
    #[arg(long, value_name = "CLEARANCE")]
    pub clearance: Option<PathBuf>,
    /// The alarm rule that shades the separation factor (default: the file's, a scan's
    /// --rule, else stop=1.0,review=1.5).
    #[arg(long, value_name = "stop=SF,review=SF", value_parser = parse_alarm_rule, requires = "clearance")]
    pub rule: Option<boresight_pipeline::AlarmRule>,
    #[command(flatten)]
    pub cylinder: CylinderArgs,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut traces = Vec::new();
    let mut units = args.units.map(|u| Units::from(u).name().to_string());
    for path in &args.trajectories {
        // A well file is drawn as its definitive survey (as `well` writes it).
        let (table, well_name) = if boresight_formats::is_well_file(path) {
            let well =
                boresight_pipeline::well_survey(path, &boresight_pipeline::WellOptions::default())?;
            let name = well.name.clone();
            (
                boresight_render::well_output(well, &path.display().to_string()),
                Some(name),
            )
        } else {
            (read_table(path)?, None)
        };
        if units.is_none() {
            units = table
                .metadata
                .iter()
                .find(|(k, _)| k == "units")
                .map(|(_, v)| v.clone());
        }
        let name = well_name.unwrap_or_else(|| {
            path.file_stem().map_or_else(
                || path.display().to_string(),
                |s| s.to_string_lossy().to_string(),
            )
        });
        traces.push(
            Trace::from_table(&name, &table).map_err(|e| anyhow!("{}: {e}", path.display()))?,
        );
    }
    let clearance = match &args.clearance {
        Some(path) => {
            let table = read_table(path)?;
            let offsets = offset_series(&table).map_err(|e| anyhow!("{}: {e}", path.display()))?;
            let from_file = |key: &str| {
                table
                    .metadata
                    .iter()
                    .find(|(k, _)| k == key)
                    .and_then(|(_, v)| v.parse::<f64>().ok())
            };
            let mut rule = boresight_pipeline::AlarmRule::default();
            if let (Some(stop), Some(review)) = (from_file("rule_stop"), from_file("rule_review"))
                && stop.is_finite()
                && stop > 0.0
                && review.is_finite()
                && review >= stop
            {
                rule = boresight_pipeline::AlarmRule { stop, review };
            }
            Some(ClearancePlot {
                offsets,
                rule: args.rule.unwrap_or(rule),
                north_up: args.cylinder.tc_north_up,
                radius: args.cylinder.tc_radius,
            })
        }
        None => None,
    };
    let svg = render(
        &traces,
        units.as_deref().unwrap_or("m"),
        &args.bands,
        clearance.as_ref(),
    )?;
    write_bytes(&args.output, svg.as_bytes())?;
    eprintln!(
        "plot: {} ({} trajectories)",
        args.output.display(),
        traces.len()
    );
    Ok(Outcome::Success)
}
