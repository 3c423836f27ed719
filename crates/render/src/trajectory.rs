//! The trajectory's table (docs/reference/columns.md),
//! its metadata and its summary line: degrees and DLS per course length at this edge.

use boresight_formats::{Table, Values};
use boresight_survey::{AngleUnit, Columns, Point, TieIn, Trajectory};
use boresight_types::Units;
use rayon::prelude::*;

/// Rows below which the per-row conversion stays on one thread: a rayon split wakes the
/// other thread for a few µs of work.
const MIN_PARALLEL: usize = 8192;

/// The trajectory table of some rows: `md, inc, azi, tvd, north, east, dls, vsec`.
pub fn trajectory_table(points: &[Point], units: Units) -> Table {
    let col = |f: &dyn Fn(&Point) -> f64| Values::F64(points.iter().map(f).collect());
    let course = units.dls_course();
    let mut t = Table::default();
    t.push("md", col(&|p| p.md));
    t.push("inc", col(&|p| p.inc.to_degrees()));
    t.push("azi", col(&|p| p.azi.to_degrees()));
    t.push("tvd", col(&|p| p.tvd));
    t.push("north", col(&|p| p.north));
    t.push("east", col(&|p| p.east));
    t.push("dls", col(&|p| (p.dls * course).to_degrees()));
    t.push("vsec", col(&|p| p.vsec));
    t
}

/// The station rows of a trajectory, with md, inc and azi exactly as the survey gave them
/// (they were never converted; an azimuth of 360 reads 0), the tie-in row first when it was
/// inserted. The trajectory's columns are moved into the table, not copied.
pub fn station_rows(t: Trajectory) -> Table {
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
        units,
    } = t.into_columns();
    if angle_unit == AngleUnit::Radians {
        for v in inc.iter_mut().chain(azi.iter_mut()) {
            *v = v.to_degrees();
        }
    }
    let course = units.dls_course();
    dls.par_iter_mut()
        .with_min_len(MIN_PARALLEL)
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

/// What the rows of a trajectory are, for formats that type their stations (WITSML's
/// `typeTrajStation`): how many tie-in rows come first, and the kind of the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowKinds {
    /// Rows before the first station (an inserted tie-in).
    pub tie_in_rows: usize,
    /// A WITSML `TrajStationType` (`magnetic multi-shot` for a probe's stations,
    /// `unknown` for a station list of unknown origin or interpolated rows).
    pub station_type: &'static str,
}

/// The metadata of a trajectory: tool, input, units, method, VS azimuth, tie-in, DLS
/// course, and what its rows are.
pub fn trajectory_metadata(
    t: &Trajectory,
    tie_in: &TieIn,
    input: &str,
    rows: RowKinds,
) -> Vec<(String, String)> {
    let units = t.units();
    vec![
        ("tie_in_rows".into(), rows.tie_in_rows.to_string()),
        ("station_type".into(), rows.station_type.into()),
        ("tool".into(), boresight_formats::tool()),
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

/// The summary line of a trajectory: points, TD, TVD, closure.
pub fn trajectory_summary(t: &Trajectory) -> String {
    let u = t.units().name();
    match t.last() {
        Some(p) => {
            let c = t.closure();
            format!(
                "{} points, TD {:.2} {u} MD, TVD {:.2} {u}, closure {:.2} {u} at {:.2}°, VS \
                 azimuth {:.2}°",
                t.len(),
                p.md,
                p.tvd,
                c.distance,
                c.azimuth.to_degrees(),
                t.vs_azimuth().to_degrees()
            )
        }
        None => "no points".into(),
    }
}
