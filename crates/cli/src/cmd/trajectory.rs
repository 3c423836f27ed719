//! `boresight trajectory SURVEY -o OUT`: a station list -> positions (interface.md).

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};
use boresight_survey::{
    AngleUnit, Columns, Method, Point, Stations, SurveyError, TieIn, Trajectory,
};
use clap::ValueEnum;
use rayon::prelude::*;

use crate::Outcome;
use crate::args::{Units, finite, positive};
use crate::output::write_table;
use crate::survey_input::{SurveyColumns, read_survey};
use crate::table::{Table, Values};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum MethodArg {
    #[default]
    MinimumCurvature,
    Tangential,
    BalancedTangential,
    AverageAngle,
    RadiusOfCurvature,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::MinimumCurvature => Method::MinimumCurvature,
            MethodArg::Tangential => Method::Tangential,
            MethodArg::BalancedTangential => Method::BalancedTangential,
            MethodArg::AverageAngle => Method::AverageAngle,
            MethodArg::RadiusOfCurvature => Method::RadiusOfCurvature,
        }
    }
}

/// `MD,INC,AZI,TVD,NORTH,EAST`, angles in degrees.
pub fn parse_tie_in(text: &str) -> Result<TieIn, String> {
    let v: Vec<f64> = text.split(',').map(finite).collect::<Result<_, _>>()?;
    match v.as_slice() {
        [md, inc, azi, tvd, north, east] => Ok(TieIn {
            md: *md,
            inc: inc.to_radians(),
            azi: azi.to_radians(),
            tvd: *tvd,
            north: *north,
            east: *east,
        }),
        _ => Err("expected MD,INC,AZI,TVD,NORTH,EAST (six numbers)".into()),
    }
}

/// A comma-separated list of MDs (one clap value, not several).
#[derive(Debug, Clone, PartialEq)]
pub struct MdList(pub Vec<f64>);

fn parse_mds(text: &str) -> Result<MdList, String> {
    text.split(',')
        .map(finite)
        .collect::<Result<_, _>>()
        .map(MdList)
}

/// The options of the trajectory that `trajectory` and `process` share.
#[derive(Debug, Clone, clap::Args)]
pub struct SurveyArgs {
    /// The known point the survey starts from (MD in --units, angles in degrees); inserted
    /// as the first row when its MD is above the first station.
    #[arg(long, value_name = "MD,INC,AZI,TVD,NORTH,EAST", value_parser = parse_tie_in, allow_hyphen_values = true)]
    pub tie_in: Option<TieIn>,
    /// Vertical-section azimuth in degrees (default: the closure azimuth at TD).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub vs_azimuth: Option<f64>,
    /// Depth and position unit; DLS per 30 m or per 100 ft.
    #[arg(long, value_enum, default_value_t = Units::M)]
    pub units: Units,
    /// How the path between stations is modelled.
    #[arg(long, value_enum, default_value_t = MethodArg::MinimumCurvature)]
    pub method: MethodArg,
}

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Station list: CSV, Parquet or JSON with md, inc, azi (aliases accepted).
    #[arg(value_name = "SURVEY")]
    pub survey: PathBuf,
    /// Output: .csv, .json or .parquet; - for CSV on standard output.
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
}

/// Which rows to output.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Rows {
    #[default]
    Stations,
    At(Vec<f64>),
    Step(f64),
}

/// Survey columns (degrees) to stations: moved, not copied or converted (the survey crate
/// reads degrees as it goes). `survey` keeps where its rows came from, for errors.
pub fn stations(survey: &mut SurveyColumns) -> Result<Stations> {
    let take = std::mem::take;
    Ok(Stations::from_degrees(
        take(&mut survey.md),
        take(&mut survey.inc),
        take(&mut survey.azi),
    )?)
}

/// The trajectory table: `md, inc, azi, tvd, north, east, dls, vsec`, degrees and DLS per
/// the unit's course length. Pure: no I/O.
pub fn render(points: &[Point], units: Units) -> Table {
    let col = |f: &dyn Fn(&Point) -> f64| Values::F64(points.iter().map(f).collect());
    let mut t = Table::default();
    t.push("md", col(&|p| p.md));
    t.push("inc", col(&|p| p.inc.to_degrees()));
    t.push("azi", col(&|p| p.azi.to_degrees()));
    push_positions(&mut t, points, units);
    t
}

/// tvd, north, east, dls, vsec of rows.
fn push_positions(t: &mut Table, points: &[Point], units: Units) {
    let course = units.dls_course();
    let col = |f: &dyn Fn(&Point) -> f64| Values::F64(points.iter().map(f).collect());
    t.push("tvd", col(&|p| p.tvd));
    t.push("north", col(&|p| p.north));
    t.push("east", col(&|p| p.east));
    t.push("dls", col(&|p| (p.dls * course).to_degrees()));
    t.push("vsec", col(&|p| p.vsec));
}

/// The station rows, with md, inc and azi exactly as the survey gave them (they were never
/// converted; an azimuth of 360 reads 0), the tie-in row first when it was inserted. The
/// trajectory's columns are moved into the table, not copied. Pure.
pub fn render_stations(t: Trajectory, units: Units) -> Table {
    let vsec = t.vertical_section();
    let Columns {
        md,
        mut inc,
        mut azi,
        angle_unit,
        tvd,
        north,
        east,
        mut dls,
    } = t.into_columns();
    if angle_unit == AngleUnit::Radians {
        for v in inc.iter_mut().chain(azi.iter_mut()) {
            *v = v.to_degrees();
        }
    }
    let course = units.dls_course();
    dls.par_iter_mut()
        .for_each(|d| *d = (*d * course).to_degrees());
    let mut table = Table::default();
    for (name, column) in [
        ("md", md),
        ("inc", inc),
        ("azi", azi),
        ("tvd", tvd),
        ("north", north),
        ("east", east),
        ("dls", dls),
        ("vsec", vsec),
    ] {
        table.push(name, Values::F64(column));
    }
    table
}

/// Computes the trajectory, naming the file's line when a station is at fault.
pub fn compute(
    survey: &mut SurveyColumns,
    source: &str,
    tie_in: &TieIn,
    method: Method,
    vs_azimuth_deg: Option<f64>,
) -> Result<Trajectory> {
    let mut t = Trajectory::compute(stations(survey)?, tie_in, method)
        .map_err(|e| survey_error(e, survey, source))?;
    t.set_vs_azimuth(vs_azimuth_deg.map(f64::to_radians));
    Ok(t)
}

fn survey_error(e: SurveyError, survey: &SurveyColumns, source: &str) -> anyhow::Error {
    match e.row() {
        Some(r) => anyhow!("{source}: {}: {e}", survey.place_of_row(r)),
        None => anyhow!("{source}: {e}"),
    }
}

/// The rows asked for.
pub fn select(t: &Trajectory, rows: &Rows) -> Result<Vec<Point>> {
    Ok(match rows {
        Rows::Stations => t.points(),
        Rows::At(mds) => t.at_mds(mds).map_err(|e| anyhow!("--at: {e}"))?,
        Rows::Step(step) => t.with_step(*step).map_err(|e| anyhow!("--step: {e}"))?,
    })
}

pub fn metadata(
    t: &Trajectory,
    units: Units,
    tie_in: &TieIn,
    input: &str,
) -> Vec<(String, String)> {
    vec![
        (
            "tool".into(),
            format!("boresight {}", env!("CARGO_PKG_VERSION")),
        ),
        ("input".into(), input.into()),
        ("units".into(), units.name().into()),
        ("method".into(), t.method().name().into()),
        (
            "vs_azimuth_deg".into(),
            t.vs_azimuth().to_degrees().to_string(),
        ),
        (
            "tie_in".into(),
            format!(
                "{},{},{},{},{},{}",
                tie_in.md,
                tie_in.inc.to_degrees(),
                tie_in.azi.to_degrees(),
                tie_in.tvd,
                tie_in.north,
                tie_in.east
            ),
        ),
        (
            "dls_per".into(),
            format!("{} {}", units.dls_course(), units.name()),
        ),
    ]
}

/// The summary line on stderr: TD, TVD, closure.
pub fn summary(t: &Trajectory, units: Units) -> String {
    let u = units.name();
    match t.last() {
        Some(p) => {
            let c = t.closure();
            format!(
                "{} points, TD {:.2} {u} MD, TVD {:.2} {u}, closure {:.2} {u} at {:.2}°",
                t.len(),
                p.md,
                p.tvd,
                c.distance,
                c.azimuth.to_degrees()
            )
        }
        None => "no points".into(),
    }
}

pub fn run(args: &Args) -> Result<Outcome> {
    let source = args.survey.display().to_string();
    let mut survey = read_survey(&args.survey)?;
    if survey.md.is_empty() {
        bail!("{source}: no stations");
    }
    let SurveyArgs {
        tie_in,
        vs_azimuth,
        units,
        method,
    } = args.survey_args.clone();
    let tie_in = tie_in.unwrap_or_default();
    let t = compute(&mut survey, &source, &tie_in, method.into(), vs_azimuth)?;
    let rows = match (&args.at, args.step) {
        (Some(mds), _) => Rows::At(mds.0.clone()),
        (None, Some(step)) => Rows::Step(step),
        (None, None) => Rows::Stations,
    };
    let metadata = metadata(&t, units, &tie_in, &source);
    let summary = summary(&t, units);
    let mut table = match rows {
        Rows::Stations => render_stations(t, units),
        _ => render(&select(&t, &rows)?, units),
    };
    table.metadata = metadata;
    write_table(table, &args.output, args.precision)?;
    eprintln!("trajectory: {summary}");
    Ok(Outcome::Success)
}
