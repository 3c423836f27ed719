//! The field scan's outputs (docs/reference/columns.md#scan-summary): the clearance table of
//! the wells within the radius (`clearance`'s), the alarm report one row per well, and the
//! lines a person reads.

use std::fmt::Write as _;

use boresight_formats::{Table, Values};
use boresight_pipeline::{AlarmRule, FieldPairs, FieldScan, Status, WellAlarm};

use crate::clearance::{ClearanceRun, clearance_metadata, clearance_table};

/// What a scan run was, for its outputs' metadata.
#[derive(Debug, Clone, Copy)]
pub struct ScanRun<'a> {
    /// The clearance part: reference, unit, separation rule, error model.
    pub clearance: ClearanceRun<'a>,
    /// The scan radius, m.
    pub radius_m: f64,
    /// The alarm rule.
    pub alarm: &'a AlarmRule,
    /// Wells in the field.
    pub field: usize,
}

/// The scan's metadata: the clearance run's, the radius, the rule, the field's size.
pub fn scan_metadata(run: &ScanRun<'_>) -> Vec<(String, String)> {
    let mut m = clearance_metadata(&run.clearance);
    m.extend([
        ("radius_m".into(), run.radius_m.to_string()),
        ("rule_stop".into(), run.alarm.stop.to_string()),
        ("rule_review".into(), run.alarm.review.to_string()),
        ("field_wells".into(), run.field.to_string()),
    ]);
    m
}

/// The clearance table of the wells within the radius, with the scan's metadata.
pub fn scan_output(scan: &FieldScan, run: &ScanRun<'_>) -> Table {
    let mut table = clearance_table(&scan.wells);
    table.metadata = scan_metadata(run);
    table
}

/// The alarm report (docs/reference/columns.md#scan-summary): `well, min_sf, ref_md,
/// offset_md, cc_dist, status`, then `ref_point` (station or between); empty numbers for a
/// well with nothing to compare.
pub fn scan_summary_table(alarms: &[WellAlarm], run: &ScanRun<'_>) -> Table {
    let col = |f: &dyn Fn(&boresight_pipeline::ClearanceRow) -> f64| {
        Values::OptF64(alarms.iter().map(|a| a.minimum.as_ref().map(f)).collect())
    };
    let mut t = Table::default();
    t.push(
        "well",
        Values::Str(alarms.iter().map(|a| a.name.clone()).collect()),
    );
    t.push("min_sf", col(&|r| r.approach.sf));
    t.push("ref_md", col(&|r| r.ref_md));
    t.push("offset_md", col(&|r| r.approach.offset_md));
    t.push("cc_dist", col(&|r| r.approach.distance));
    t.push(
        "status",
        Values::Str(alarms.iter().map(|a| a.status.name().to_string()).collect()),
    );
    t.push(
        "ref_point",
        Values::Str(
            alarms
                .iter()
                .map(|a| match &a.minimum {
                    Some(r) if r.between => "between".to_string(),
                    Some(_) => "station".to_string(),
                    None => String::new(),
                })
                .collect(),
        ),
    );
    t.metadata = scan_metadata(run);
    t
}

/// `scan --all`'s clearance table: clearance's columns after a `reference` column, one
/// block of rows per pair, with the scan's metadata.
pub fn pairs_output(pairs: &FieldPairs, run: &ScanRun<'_>) -> Table {
    let mut table = with_references(clearance_table(&pairs.clearances), pairs, |o| o.rows.len());
    table.metadata = scan_metadata(run);
    table
}

/// `scan --all`'s alarm report: the summary's columns after a `reference` column, one row
/// per pair (`alarms` of [`FieldPairs::clearances`], in their order).
pub fn pairs_summary_table(alarms: &[WellAlarm], pairs: &FieldPairs, run: &ScanRun<'_>) -> Table {
    with_references(scan_summary_table(alarms, run), pairs, |_| 1)
}

/// `table` with a first column naming each pair's reference, `rows_of` rows per pair.
fn with_references(
    table: Table,
    pairs: &FieldPairs,
    rows_of: impl Fn(&boresight_pipeline::OffsetClearance) -> usize,
) -> Table {
    let names: Vec<String> = pairs
        .references
        .iter()
        .zip(&pairs.clearances)
        .flat_map(|(r, o)| std::iter::repeat_n(r.clone(), rows_of(o)))
        .collect();
    let mut out = Table {
        columns: vec![("reference".to_string(), Values::Str(names))],
        ..Table::default()
    };
    out.columns.extend(table.columns);
    out.metadata = table.metadata;
    out
}

/// The scan's lines for stderr: what the index left, then one line per well that is not
/// `ok` (the worst first), then the count by status.
pub fn scan_report(scan: &FieldScan, alarms: &[WellAlarm], run: &ScanRun<'_>) -> String {
    let mut out = format!(
        "scan: {} wells in the field ({} boxes); {} near the reference by the index, {} within {} m\n",
        scan.field,
        scan.boxes,
        scan.candidates,
        scan.wells.len(),
        run.radius_m
    );
    out.push_str(&alarm_lines(alarms, None, run));
    out
}

/// `scan --all`'s lines for stderr, as [`scan_report`]'s, each pair named by both wells.
pub fn pairs_report(pairs: &FieldPairs, alarms: &[WellAlarm], run: &ScanRun<'_>) -> String {
    let mut out = format!(
        "scan: {} wells in the field ({} boxes); {} pairs near each other by the index, {} within {} m\n",
        pairs.field,
        pairs.boxes,
        pairs.candidates,
        pairs.clearances.len(),
        run.radius_m
    );
    out.push_str(&alarm_lines(alarms, Some(&pairs.references), run));
    out
}

/// One line per alarm that is not `ok`, the worst first (the pair's reference named where
/// `references` gives one per alarm), then the count by status.
fn alarm_lines(alarms: &[WellAlarm], references: Option<&[String]>, run: &ScanRun<'_>) -> String {
    let u = run.clearance.units.name();
    let mut out = String::new();
    let mut flagged: Vec<(usize, &WellAlarm)> = alarms
        .iter()
        .enumerate()
        .filter(|(_, a)| a.status != Status::Ok)
        .collect();
    flagged.sort_by(|(_, a), (_, b)| {
        let sf = |w: &WellAlarm| w.minimum.map_or(f64::NEG_INFINITY, |r| r.approach.sf);
        b.status.cmp(&a.status).then(sf(a).total_cmp(&sf(b)))
    });
    for (i, a) in flagged {
        let name = match references.and_then(|r| r.get(i)) {
            Some(r) => format!("{r} and {}", a.name),
            None => a.name.clone(),
        };
        let _ = match &a.minimum {
            Some(r) => writeln!(
                out,
                "scan: {}: {}: SF {:.3} at reference MD {:.2} {u}{} (offset MD {:.2} {u}, {:.2} {u} centre to centre)",
                a.status.name(),
                name,
                r.approach.sf,
                r.ref_md,
                if r.between { ", between stations" } else { "" },
                r.approach.offset_md,
                r.approach.distance
            ),
            None => writeln!(
                out,
                "scan: {}: {}: no stations to compare",
                a.status.name(),
                name
            ),
        };
    }
    let count = |s: Status| alarms.iter().filter(|a| a.status == s).count();
    let _ = writeln!(
        out,
        "scan: {} stop (SF < {}), {} review (SF < {}), {} ok",
        count(Status::Stop),
        run.alarm.stop,
        count(Status::Review),
        run.alarm.review,
        count(Status::Ok)
    );
    out
}
