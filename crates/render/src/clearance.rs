//! The clearance table (docs/reference/columns.md#clearance) and its summary.

use std::fmt::Write as _;

use boresight_formats::{Table, Values};
use boresight_pipeline::{ClearanceRow, ClearanceSettings, OffsetClearance, UncertaintySettings};

use crate::uncertainty::uncertainty_metadata;
use boresight_types::Units;

/// The clearance table (docs/reference/columns.md#clearance): one row per reference station per
/// offset and one at each minimum of the SF between stations (`ref_point` says which);
/// bearing and the travelling cylinder's angle in degrees.
pub fn clearance_table(results: &[OffsetClearance]) -> Table {
    let rows = || {
        results
            .iter()
            .flat_map(|o| o.rows.iter().map(move |r| (o, r)))
    };
    let col = |f: &dyn Fn(&ClearanceRow) -> f64| Values::F64(rows().map(|(_, r)| f(r)).collect());
    let mut t = Table::default();
    t.push(
        "offset",
        Values::Str(rows().map(|(o, _)| o.name.clone()).collect()),
    );
    t.push("ref_md", col(&|r| r.ref_md));
    t.push("ref_tvd", col(&|r| r.ref_tvd));
    t.push("ref_north", col(&|r| r.ref_north));
    t.push("ref_east", col(&|r| r.ref_east));
    t.push("offset_md", col(&|r| r.approach.offset_md));
    t.push("offset_tvd", col(&|r| r.approach.offset_point[2]));
    t.push("offset_north", col(&|r| r.approach.offset_point[0]));
    t.push("offset_east", col(&|r| r.approach.offset_point[1]));
    t.push("bearing", col(&|r| r.approach.bearing.to_degrees()));
    t.push("cc_dist", col(&|r| r.approach.distance));
    t.push("ref_pcr", col(&|r| r.approach.ref_pcr));
    t.push("offset_pcr", col(&|r| r.approach.offset_pcr));
    t.push("sf", col(&|r| r.approach.sf));
    t.push(
        "ref_point",
        Values::Str(
            rows()
                .map(|(_, r)| if r.between { "between" } else { "station" }.to_string())
                .collect(),
        ),
    );
    t.push("tc_angle", col(&|r| r.approach.highside.to_degrees()));
    t.push("sf1_dist", col(&|r| r.approach.sf_one_distance));
    t
}

/// One line per offset: its least separation factor and where it falls.
pub fn clearance_summary(results: &[OffsetClearance], units: Units) -> String {
    let u = units.name();
    let mut out = String::new();
    for o in results {
        let _ = match o.minimum() {
            Some(r) => write!(
                out,
                "clearance: {}: minimum SF {:.2} at reference MD {:.2} {u}{} (offset MD {:.2} {u}, {:.2} {u} centre to centre)",
                o.name,
                r.approach.sf,
                r.ref_md,
                if r.between { ", between stations" } else { "" },
                r.approach.offset_md,
                r.approach.distance
            ),
            None => write!(out, "clearance: {}: no stations to compare", o.name),
        };
        if let Some(kop) = o.kick_off {
            let _ = write!(out, "; a sidetrack of the reference from MD {kop:.2} {u}");
        }
        out.push('\n');
    }
    out
}

/// What a clearance run compared, for its output's metadata.
#[derive(Debug, Clone, Copy)]
pub struct ClearanceRun<'a> {
    /// The reference well, as the run names it.
    pub reference: &'a str,
    /// The wells' length unit.
    pub units: Units,
    /// The separation rule as given.
    pub settings: &'a ClearanceSettings,
    /// The error model of the wells.
    pub uncertainty: &'a UncertaintySettings,
}

/// The clearance run's metadata: the reference, the unit, the separation rule as given,
/// and the error model.
pub fn clearance_metadata(run: &ClearanceRun<'_>) -> Vec<(String, String)> {
    let s = run.settings;
    let mut m = vec![
        ("tool".into(), boresight_formats::tool()),
        ("reference".into(), run.reference.to_string()),
        ("units".into(), run.units.name().into()),
        ("k".into(), s.k.to_string()),
        ("sigma_pa_m".into(), s.sigma_pa_m.to_string()),
        ("surface_margin_m".into(), s.surface_margin_m.to_string()),
        ("ref_hole_in".into(), s.ref_hole_in.to_string()),
        ("offset_hole_in".into(), s.offset_hole_in.to_string()),
    ];
    m.extend(uncertainty_metadata(
        &run.uncertainty.model,
        &run.uncertainty.field,
        1.0,
    ));
    m
}

/// `clearance`'s finished table: one row per reference station per offset, with the run's
/// metadata.
pub fn clearance_output(results: &[OffsetClearance], run: &ClearanceRun<'_>) -> Table {
    let mut table = clearance_table(results);
    table.metadata = clearance_metadata(run);
    table
}
