//! `boresight well WELL.toml -o OUT`: a wellbore's survey program -> its definitive survey,
//! with the uncertainty across its legs (docs/reference/commands.md#boresight-well-welltoml--o-out).

use std::path::PathBuf;

use anyhow::Result;
use boresight_formats::write_table_with;
use boresight_pipeline::{
    DEFAULT_OVERLAP_K, LoadOptions, UncertaintyOptions, WellOptions, well_survey,
};
use boresight_render::{overlap_summary, overlaps_table, trajectory_summary, well_output};

use crate::Outcome;
use crate::args::{MethodArg, TextArgs, ToolfaceArg, finite, non_negative, positive};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The well file (TOML): its name, slot or parent, field and legs.
    #[arg(value_name = "WELL.toml")]
    pub well: PathBuf,
    /// Output: .csv, .json, .parquet, .xml (WITSML 1.4.1.1) or .las (LAS 2.0); - for CSV on
    /// standard output.
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    /// Vertical-section azimuth in degrees (default: the closure azimuth at TD).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub vs_azimuth: Option<f64>,
    /// How the path between stations is modelled.
    #[arg(long, value_enum, default_value_t = MethodArg::MinimumCurvature)]
    pub method: MethodArg,
    /// The ellipse columns at K σ.
    #[arg(long, value_name = "K", value_parser = positive, default_value_t = UncertaintyOptions::default().ellipse_sigma)]
    pub sigma: f64,
    /// Gravity in m/s² for the error models (default: the well file's, else 1 g).
    #[arg(long, value_name = "MPS2", value_parser = positive)]
    pub gravity_mps2: Option<f64>,
    /// Use a tool's model file whose content does not match its declared hash.
    #[arg(long)]
    pub accept_modified_model: bool,
    /// The tortuosity of XCLA and XCLH, in °/100 ft, for a tool's model that uses them
    /// without giving it (as `trajectory --xcl-tortuosity`).
    #[arg(long, value_name = "DEG/100FT", value_parser = non_negative,
          default_value_t = boresight_pipeline::XCL_TORTUOSITY_DEG_PER_100FT)]
    pub xcl_tortuosity: f64,
    /// The toolface a Rev 0-2 tool's sensor terms read: measured = a log leg's stations'
    /// solved toolface (a station-list leg under such a tool is refused); borehole = the
    /// toolface of the hole's own curvature at every station (as `trajectory --toolface`).
    #[arg(long, value_enum, default_value_t = ToolfaceArg::Measured)]
    pub toolface: ToolfaceArg,
    /// Write the overlap QC (each leg's own stations above its start against the leg
    /// above): leg, md, d_inc, d_azi, lim_inc, lim_azi, ok.
    #[arg(long, value_name = "FILE")]
    pub overlaps: Option<PathBuf>,
    /// Overlap limits at K σ of the difference of the two legs' angles.
    #[arg(long, value_name = "K", value_parser = positive, default_value_t = DEFAULT_OVERLAP_K)]
    pub k: f64,
    /// Exit 3 when an overlap fails its limits.
    #[arg(long)]
    pub strict: bool,
    #[command(flatten)]
    pub text: TextArgs,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let options = WellOptions {
        method: args.method.into(),
        vs_azimuth: args.vs_azimuth.map(f64::to_radians),
        load: LoadOptions::with_xcl_tortuosity(args.accept_modified_model, args.xcl_tortuosity),
        uncertainty: UncertaintyOptions {
            gravity_mps2: args.gravity_mps2,
            ellipse_sigma: args.sigma,
            borehole_toolface: args.toolface == ToolfaceArg::Borehole,
            ..UncertaintyOptions::default()
        },
        overlap_k: args.k,
    };
    let failed = write_well(
        &args.well,
        &options,
        &args.output,
        args.overlaps.as_deref(),
        &args.text,
    )?;
    Ok(if args.strict && failed {
        Outcome::Flagged
    } else {
        Outcome::Success
    })
}

/// The definitive survey of the well file at `path` written to `output` (and its overlap
/// QC to `overlaps`), the legs, overlaps and summary on stderr: whether an overlap failed.
/// Shared by `well` and `trajectory WELL.toml`.
pub fn write_well(
    path: &std::path::Path,
    options: &WellOptions,
    output: &std::path::Path,
    overlaps_to: Option<&std::path::Path>,
    text: &TextArgs,
) -> Result<bool> {
    let mut well = well_survey(path, options)?;
    let summary = trajectory_summary(&well.trajectory);
    let legs: Vec<String> = well
        .legs
        .iter()
        .map(|l| {
            let md = well.trajectory.stations().md();
            let (top, bottom) = (md[l.rows.start], md[l.rows.end - 1]);
            format!(
                "leg {} ({}{}): {} stations, MD {top} to {bottom}",
                l.number,
                l.tool.as_deref().unwrap_or("no tool"),
                l.run
                    .as_deref()
                    .map_or(String::new(), |r| format!(", run {r}")),
                l.rows.len()
            )
        })
        .collect();
    let name = well.name.clone();
    let with_uncertainty = well.covariances.is_some();
    let overlaps = std::mem::take(&mut well.overlaps);
    let table = well_output(well, &path.display().to_string());
    if let Some(to) = overlaps_to {
        write_table_with(overlaps_table(&overlaps), to, &text.options())?;
    }
    write_table_with(table, output, &text.options())?;
    for l in &legs {
        eprintln!("well {name}: {l}");
    }
    for line in overlap_summary(&overlaps) {
        eprintln!("well {name}: {line}");
    }
    if !with_uncertainty {
        eprintln!("well {name}: no covariance columns (the legs name no tool)");
    }
    eprintln!("well {name}: {summary}");
    Ok(overlaps.iter().any(|r| r.ok == Some(false)))
}
