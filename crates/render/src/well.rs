//! The table of a well's definitive survey (docs/reference/commands.md#boresight-well-welltoml--o-out): the
//! trajectory's columns, the covariance columns when the legs name tools, and each row's
//! `leg`, `tool` and `run`; the metadata lists the legs.

use boresight_formats::{Table, Values};
use boresight_pipeline::{DefinitiveLeg, OverlapRow, WellSurvey};

use crate::output::{RowUncertainty, Rows, trajectory_output};

/// The definitive survey as a table; `input` names the well file in the metadata.
pub fn well_output(w: WellSurvey, input: &str) -> Table {
    let WellSurvey {
        name,
        trajectory,
        tie_in,
        tie_in_rows,
        legs,
        covariances,
        angle_sigmas,
        ..
    } = w;
    let rows = trajectory.len();
    let first = legs.first().and_then(|l| l.uncertainty.as_ref());
    let uncertainty = first
        .zip(covariances.as_deref())
        .map(|(settings, covariances)| RowUncertainty {
            settings,
            covariances,
            bias: None,
        });
    let mut table = trajectory_output(
        trajectory,
        Rows::Stations { tie_in_rows },
        &tie_in,
        input,
        uncertainty,
    );
    let mut leg = Vec::with_capacity(rows);
    let mut tool = Vec::with_capacity(rows);
    let mut run = Vec::with_capacity(rows);
    let mut kind = Vec::with_capacity(rows);
    for l in &legs {
        for _ in l.rows.clone() {
            leg.push(l.number as u32);
            tool.push(l.tool.clone().unwrap_or_default());
            run.push(l.run.clone().unwrap_or_default());
            kind.push(station_type(l).to_string());
        }
    }
    if let Some(sigmas) = &angle_sigmas {
        let degrees = |x: f64| x.is_finite().then(|| x.to_degrees());
        table.push(
            "sigma_inc",
            Values::OptF64(sigmas.iter().map(|s| degrees(s[0])).collect()),
        );
        table.push(
            "sigma_azi",
            Values::OptF64(sigmas.iter().map(|s| degrees(s[1])).collect()),
        );
    }
    table.push("leg", Values::U32(leg));
    table.push("tool", Values::Str(tool));
    table.push("run", Values::Str(run));
    table.push("station_type", Values::Str(kind));
    let listing: Vec<String> = legs
        .iter()
        .map(|l| {
            let (model, hash) = l.uncertainty.as_ref().map_or_else(Default::default, |u| {
                (
                    u.model.id.clone(),
                    u.model.declared_hash.clone().unwrap_or_default(),
                )
            });
            format!(
                "{} {} tool={} model={} hash={} run={} share={} rows={}..{} from {}",
                l.number,
                l.well,
                l.tool.as_deref().unwrap_or(""),
                model,
                hash,
                l.run.as_deref().unwrap_or(""),
                l.share.name(),
                l.rows.start,
                l.rows.end,
                l.source.display()
            )
        })
        .collect();
    // The error model of the whole survey is its legs' models, in order.
    if uncertainty.is_some() {
        let ids: Vec<String> = legs
            .iter()
            .filter_map(|l| l.uncertainty.as_ref().map(|u| u.model.id.clone()))
            .collect();
        let names: Vec<String> = legs
            .iter()
            .filter_map(|l| l.uncertainty.as_ref().map(|u| u.model.short_name.clone()))
            .collect();
        let one_model = ids.iter().all(|id| *id == ids[0]);
        // Of several models, the per-model keys would describe the first alone: each
        // leg's model and hash are in `legs` instead.
        table.metadata.retain(|(key, _)| {
            one_model
                || !matches!(
                    key.as_str(),
                    "error_model_revision"
                        | "error_model_library"
                        | "error_model_hash"
                        | "error_model_file_sha256"
                        | "error_model_origin"
                )
        });
        for (key, value) in &mut table.metadata {
            match key.as_str() {
                "error_model" => *value = ids.join(", "),
                "error_model_name" => *value = names.join(", "),
                _ => {}
            }
        }
    }
    table.metadata.push(("well".into(), name));
    table.metadata.push(("legs".into(), listing.join("; ")));
    table
}

/// A leg's stations as a WITSML 1.4.1.1 `TrajStationType`: the kind of survey, from its
/// tool's model (its `tool_type` and name) and whether it was a probe run (multi-shot).
fn station_type(leg: &DefinitiveLeg) -> &'static str {
    let Some(u) = &leg.uncertainty else {
        return "unknown";
    };
    let name = format!("{} {}", u.model.short_name, u.model.long_name).to_ascii_lowercase();
    match u.model.tool_type.to_ascii_lowercase().as_str() {
        "gyro" if name.contains("finds") || name.contains("inertial") => "gyro inertial",
        "gyro" if name.contains("gyro-mwd") => "gyro MWD",
        "gyro" if name.contains("gyro-ns") => "gyro north seeking",
        "magnetic" if leg.from_log => "magnetic multi-shot",
        "magnetic" => "magnetic MWD",
        _ => "unknown",
    }
}

/// The overlap QC's rows (`--overlaps`): `leg, md, d_inc, d_azi, lim_inc, lim_azi, ok`, the
/// angles in degrees, the limits and `ok` empty where the legs name no tools (and `lim_azi`
/// where the azimuth is undefined).
pub fn overlaps_table(rows: &[OverlapRow]) -> Table {
    let mut t = Table::default();
    let deg = |f: &dyn Fn(&OverlapRow) -> f64| {
        Values::F64(rows.iter().map(|r| f(r).to_degrees()).collect())
    };
    let opt = |f: &dyn Fn(&OverlapRow) -> Option<f64>| {
        Values::OptF64(rows.iter().map(|r| f(r).map(f64::to_degrees)).collect())
    };
    t.push(
        "leg",
        Values::U32(rows.iter().map(|r| r.leg as u32).collect()),
    );
    t.push("md", Values::F64(rows.iter().map(|r| r.md).collect()));
    t.push("d_inc", deg(&|r| r.d_inc));
    t.push("d_azi", deg(&|r| r.d_azi));
    t.push("lim_inc", opt(&|r| r.lim_inc));
    t.push("lim_azi", opt(&|r| r.lim_azi));
    t.push(
        "ok",
        Values::Str(
            rows.iter()
                .map(|r| match r.ok {
                    Some(true) => "true".into(),
                    Some(false) => "false".into(),
                    None => String::new(),
                })
                .collect(),
        ),
    );
    t
}

/// One line per overlap for stderr: its stations, the worst differences against their
/// limits, and whether it passed.
pub fn overlap_summary(rows: &[OverlapRow]) -> Vec<String> {
    let mut legs: Vec<usize> = rows.iter().map(|r| r.leg).collect();
    legs.dedup();
    legs.into_iter()
        .map(|leg| {
            let of: Vec<&OverlapRow> = rows.iter().filter(|r| r.leg == leg).collect();
            let worst = |f: &dyn Fn(&OverlapRow) -> f64| {
                of.iter().map(|r| f(r).abs().to_degrees()).fold(0.0, f64::max)
            };
            let failed = of.iter().filter(|r| r.ok == Some(false)).count();
            let verdict = match of.iter().all(|r| r.ok.is_some()) {
                false => "no limits (the legs name no tools)".to_string(),
                true if failed == 0 => "ok".to_string(),
                true => format!("FAILED at {failed} of {} stations", of.len()),
            };
            let (top, bottom) = (of.first().map_or(0.0, |r| r.md), of.last().map_or(0.0, |r| r.md));
            format!(
                "overlap of leg {leg} with leg {}: {} stations, MD {top} to {bottom}, worst |d_inc| {:.3}°, |d_azi| {:.3}°: {verdict}",
                leg - 1,
                of.len(),
                worst(&|r| r.d_inc),
                worst(&|r| r.d_azi)
            )
        })
        .collect()
}
