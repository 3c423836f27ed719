//! LAS 2.0 (CWLS Log ASCII Standard, version 2.0) out: `~Version`, `~Well` (STRT, STOP,
//! STEP, NULL and the well items), `~Curve` with a mnemonic and unit per column, MD as the
//! index curve, `~Parameter` with the run's settings, `~ASCII` one line per row. Numbers
//! are written in the shortest form that reads back to the same f64 (full precision);
//! a missing value is the NULL value. LAS 2.0 data are numbers only: text columns (`qc`)
//! are left out, and `~Other` says so. Written by hand: a line format this small needs no
//! crate, and the crates.io LAS crates read only.

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

use crate::table::{Table, Values};

/// The NULL value of the `~Well` section (the usual one of LAS files).
pub const NULL: f64 = -999.25;

/// A column's unit in LAS spelling, from its name and the run's length unit.
fn unit(column: &str, feet: bool) -> &'static str {
    let length = if feet { "F" } else { "M" };
    match column {
        "md" | "tvd" | "north" | "east" | "vsec" | "sigma_h" | "sigma_l" | "sigma_a"
        | "ellipse_major" | "ellipse_minor" => length,
        "inc" | "azi" | "toolface" | "azi_mag" | "dip" | "ellipse_azi" | "azi_raw" => "DEG",
        "dls" if feet => "DEG/100F",
        "dls" => "DEG/30M",
        "g_total" => "G",
        "b_total" => "NT",
        "temp" => "DEGC",
        "nn" | "ee" | "vv" | "ne" | "nv" | "ev" | "hh" | "ll" | "aa" | "hl" | "ha" | "la" => {
            if feet { "F2" } else { "M2" }
        }
        _ => "",
    }
}

fn description(column: &str) -> &str {
    match column {
        "md" => "Measured depth",
        "inc" => "Inclination",
        "azi" => "Azimuth",
        "tvd" => "True vertical depth",
        "north" => "North displacement",
        "east" => "East displacement",
        "dls" => "Dog-leg severity",
        "vsec" => "Vertical section",
        "toolface" => "Gravity toolface",
        "azi_mag" => "Magnetic azimuth",
        "dip" => "Magnetic dip (measured)",
        "g_total" => "Total gravity (measured)",
        "b_total" => "Total magnetic field (measured)",
        "temp" => "Tool temperature",
        "samples" => "Samples averaged",
        other => other,
    }
}

fn number(x: f64) -> String {
    if x.is_finite() {
        crate::shortest::shortest(x)
    } else {
        crate::shortest::shortest(NULL)
    }
}

/// The value of a numeric column at row `i` (NULL when missing).
fn value(values: &Values, i: usize) -> f64 {
    values.number(i).unwrap_or(NULL)
}

/// A mnemonic: the column name in upper case, with the characters LAS reserves (`.`, `:`,
/// space) replaced.
fn mnemonic(name: &str) -> String {
    name.chars()
        .map(|c| match c {
            '.' | ':' | ' ' | '~' => '_',
            c => c.to_ascii_uppercase(),
        })
        .collect()
}

/// One header line: `MNEM.UNIT  DATA : DESCRIPTION`. The line's last colon ends the data
/// (readers split there, LAS 2.0 §5.3), so neither part may hold one: they are replaced.
fn line(out: &mut String, mnem: &str, unit: &str, data: &str, desc: &str) {
    let data = data.replace(':', ";");
    let desc = desc.replace(':', ";");
    let _ = writeln!(
        out,
        " {:<10} {:<28} : {}",
        format!("{mnem}.{unit}"),
        data,
        desc
    );
}

/// Writes `table` as LAS 2.0, with MD (the `md` column) as the index curve.
pub fn write_las(table: &Table, out: &mut dyn Write, path: &Path) -> std::io::Result<()> {
    let feet = table.meta("units") == Some("ft");
    let curves: Vec<&(String, Values)> = table
        .columns
        .iter()
        .filter(|(_, v)| !matches!(v, Values::Str(_)))
        .collect();
    let Some(md_at) = curves.iter().position(|(n, _)| n == "md") else {
        return Err(std::io::Error::other(
            "a LAS file needs an md column (its index)",
        ));
    };
    // The index first, the other curves in their table order.
    let mut order: Vec<usize> = vec![md_at];
    order.extend((0..curves.len()).filter(|&k| k != md_at));
    let rows = table.rows();
    let md: Vec<f64> = (0..rows).map(|i| value(&curves[md_at].1, i)).collect();
    let (start, stop) = (
        md.first().copied().unwrap_or(NULL),
        md.last().copied().unwrap_or(NULL),
    );
    let step = match md
        .windows(2)
        .map(|w| w[1] - w[0])
        .collect::<Vec<_>>()
        .as_slice()
    {
        [] => 0.0,
        [first, rest @ ..] => {
            let regular = rest
                .iter()
                .all(|d| (d - first).abs() <= 1e-9 * first.abs().max(1.0));
            if regular { *first } else { 0.0 }
        }
    };
    let length = unit("md", feet);
    let name = table
        .meta("input")
        .map(Path::new)
        .unwrap_or(path)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let well = table.meta("well").map_or(name, str::to_string);

    let mut h = String::new();
    h.push_str("~Version Information\n");
    line(
        &mut h,
        "VERS",
        "",
        "2.0",
        "CWLS LOG ASCII STANDARD - VERSION 2.0",
    );
    line(&mut h, "WRAP", "", "NO", "ONE LINE PER DEPTH STEP");
    h.push_str("~Well Information\n");
    line(&mut h, "STRT", length, &number(start), "START DEPTH");
    line(&mut h, "STOP", length, &number(stop), "STOP DEPTH");
    line(
        &mut h,
        "STEP",
        length,
        &number(step),
        "STEP (0 = irregular)",
    );
    line(&mut h, "NULL", "", &number(NULL), "NULL VALUE");
    line(&mut h, "COMP", "", "", "COMPANY");
    line(&mut h, "WELL", "", &well, "WELL");
    line(&mut h, "FLD", "", "", "FIELD");
    line(&mut h, "LOC", "", "", "LOCATION");
    line(&mut h, "CTRY", "", "", "COUNTRY");
    line(&mut h, "SRVC", "", &crate::tool(), "SERVICE COMPANY");
    line(&mut h, "DATE", "", "", "LOG DATE");
    line(&mut h, "UWI", "", "", "UNIQUE WELL ID");
    h.push_str("~Curve Information\n");
    for &k in &order {
        let (name, _) = curves[k];
        line(
            &mut h,
            &mnemonic(name),
            unit(name, feet),
            "",
            description(name),
        );
    }
    if !table.metadata.is_empty() {
        h.push_str("~Parameter Information\n");
        for (key, value) in &table.metadata {
            line(&mut h, &mnemonic(key), "", value, key);
        }
    }
    let text: Vec<&str> = table
        .columns
        .iter()
        .filter(|(_, v)| matches!(v, Values::Str(_)))
        .map(|(n, _)| n.as_str())
        .collect();
    if !text.is_empty() {
        h.push_str("~Other Information\n");
        let _ = writeln!(
            h,
            "Text columns left out (LAS 2.0 data are numbers): {}. The CSV, JSON, Parquet and WITSML outputs carry them.",
            text.join(", ")
        );
    }
    h.push_str("~ASCII\n");
    out.write_all(h.as_bytes())?;
    let mut row = String::with_capacity(32 * order.len());
    for i in 0..rows {
        row.clear();
        for (j, &k) in order.iter().enumerate() {
            if j > 0 {
                row.push(' ');
            }
            row.push_str(&number(value(&curves[k].1, i)));
        }
        row.push('\n');
        out.write_all(row.as_bytes())?;
    }
    Ok(())
}
