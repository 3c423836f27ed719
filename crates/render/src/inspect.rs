//! What `boresight inspect` says of a log: readable text, or JSON for scripts. Pure.

use std::fmt::Write as _;

use boresight_pipeline::Inspection;
use boresight_reader::LogKind;
use serde_json::json;

fn seconds(ns: Option<i64>) -> Option<f64> {
    ns.map(|t| t as f64 * 1e-9)
}

/// Nanoseconds since 1970-01-01 UTC as ISO 8601 (`2025-12-06T05:46:40.000Z`), for times
/// after 1990 only: an earlier one is a log's own clock from its start, not a date.
pub fn iso_time(ns: i64) -> Option<String> {
    const SINCE_1990_S: i64 = 631_152_000;
    let secs = ns.div_euclid(1_000_000_000);
    if secs < SINCE_1990_S {
        return None;
    }
    let millis = ns.rem_euclid(1_000_000_000) / 1_000_000;
    let (days, rest) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Days to a civil date (H. Hinnant's `civil_from_days`).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    Some(format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}.{millis:03}Z",
        rest / 3600,
        rest % 3600 / 60,
        rest % 60
    ))
}

/// The readable report. Pure.
pub fn inspect_text(path: &str, inspection: &Inspection) -> String {
    let (report, span) = (&inspection.report, &inspection.span);
    let mut s = String::new();
    let format = match report.format {
        Some(LogKind::Mcap) => "MCAP",
        Some(LogKind::Csv) => "CSV",
        None => "?",
    };
    let _ = writeln!(s, "{path}: {format} probe log");
    if report.format == Some(LogKind::Mcap) {
        let _ = writeln!(s, "channels:");
        for c in &report.channels {
            let role = c.info.role.map_or("-", |r| r.name());
            let rate = c
                .stats
                .rate_hz()
                .map_or("-".into(), |r| format!("{r:.2} Hz"));
            let _ = writeln!(
                s,
                "  {:<22} {:<32} {:<5} {:>9} msgs  {:>10}  -> {role}",
                c.info.topic, c.info.schema_name, c.info.message_encoding, c.stats.count, rate
            );
        }
    } else {
        let _ = writeln!(s, "columns: {}", report.columns.join(", "));
    }
    let _ = writeln!(s, "samples: {}", report.samples);
    if let (Some(a), Some(b)) = (seconds(report.first_ns), seconds(report.last_ns)) {
        let rate = if b > a && report.samples > 1 {
            format!(", {:.2} Hz", (report.samples - 1) as f64 / (b - a))
        } else {
            String::new()
        };
        let _ = writeln!(s, "time: {a:.3} s to {b:.3} s ({:.3} s{rate})", b - a);
        if let (Some(from), Some(to)) = (
            report.first_ns.and_then(iso_time),
            report.last_ns.and_then(iso_time),
        ) {
            let _ = writeln!(s, "      {from} to {to}");
        }
    }
    match (span.md_min, span.md_max) {
        (Some(a), Some(b)) => {
            let _ = writeln!(s, "depth: {a:.3} m to {b:.3} m");
        }
        _ => {
            let _ = writeln!(s, "depth: none (a stand run)");
        }
    }
    if let Some((gap, at)) = span.longest_gap {
        let _ = writeln!(s, "longest gap: {gap:.3} s at {at:.3} s");
    }
    let _ = writeln!(s, "stills found: {}", span.stills.len());
    for st in span.stills.iter().take(200) {
        let md = st.md.map_or("-".into(), |m| format!("{m:.3} m"));
        let _ = writeln!(
            s,
            "  {md:>12}  {:.1} s to {:.1} s, {} samples{}",
            st.t_start_ns as f64 * 1e-9,
            st.t_end_ns as f64 * 1e-9,
            st.samples,
            if st.noisy { ", NOISY" } else { "" }
        );
    }
    if span.stills.len() > 200 {
        let _ = writeln!(s, "  ... and {} more", span.stills.len() - 200);
    }
    for w in report.truncation_warning().iter().chain(&report.warnings) {
        let _ = writeln!(s, "warning: {w}");
    }
    s
}

/// The `--json` report. Pure.
pub fn inspect_json(path: &str, inspection: &Inspection) -> serde_json::Value {
    let (report, span) = (&inspection.report, &inspection.span);
    json!({
        "file": path,
        "format": match report.format { Some(LogKind::Mcap) => "mcap", Some(LogKind::Csv) => "csv", None => "unknown" },
        "channels": report.channels.iter().map(|c| json!({
            "topic": c.info.topic,
            "schema": c.info.schema_name,
            "schema_encoding": c.info.schema_encoding,
            "message_encoding": c.info.message_encoding,
            "role": c.info.role.map(|r| r.name()),
            "messages": c.stats.count,
            "rate_hz": c.stats.rate_hz(),
            "first_s": seconds(c.stats.first_ns),
            "last_s": seconds(c.stats.last_ns),
        })).collect::<Vec<_>>(),
        "columns": report.columns,
        "samples": report.samples,
        "first_s": seconds(report.first_ns),
        "last_s": seconds(report.last_ns),
        "first_utc": report.first_ns.and_then(iso_time),
        "last_utc": report.last_ns.and_then(iso_time),
        "md_min": span.md_min,
        "md_max": span.md_max,
        "longest_gap_s": span.longest_gap.map(|g| g.0),
        "stills": span.stills.iter().map(|s| json!({
            "md": s.md, "t_start_s": s.t_start_ns as f64 * 1e-9, "t_end_s": s.t_end_ns as f64 * 1e-9,
            "samples": s.samples, "noisy": s.noisy, "truncated": s.truncated,
        })).collect::<Vec<_>>(),
        "truncated": report.truncation.is_some(),
        "warnings": report.truncation_warning().into_iter().chain(report.warnings.iter().cloned()).collect::<Vec<_>>(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn epoch_nanoseconds_read_as_iso_time() {
        assert_eq!(
            iso_time(1_765_000_000_050_000_000).as_deref(),
            Some("2025-12-06T05:46:40.050Z")
        );
        assert_eq!(
            iso_time(951_782_400_000_000_000).as_deref(),
            Some("2000-02-29T00:00:00.000Z")
        );
        assert_eq!(iso_time(500_000_000), None, "a log's own clock");
    }
}
