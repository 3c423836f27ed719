//! Reading a station list (md, inc, azi) for `trajectory` (interface.md, "Survey input").
//!
//! CSV takes a fast path (the whole file in memory, fields split by hand, numbers parsed
//! with fast-float) because a million-station survey should read in tens of milliseconds;
//! a file with quoted fields goes through the `csv` crate. Parquet and JSON go through the
//! table reader.

use std::path::Path;

use anyhow::{Result, anyhow, bail};

use crate::table::{Format, Values, read_table};

/// The three columns, in degrees and the file's length unit.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SurveyColumns {
    pub md: Vec<f64>,
    pub inc: Vec<f64>,
    pub azi: Vec<f64>,
    /// The 1-based line of the file each row came from (for CSV; row order otherwise).
    pub lines: Vec<usize>,
}

const ROLES: [(&str, &[&str]); 3] = [
    ("md", &["md", "depth", "measured_depth"]),
    ("inc", &["inc", "incl", "inclination", "devi"]),
    ("azi", &["azi", "az", "azimuth", "azim"]),
];

/// A header name reduced to compare with the aliases: lower case, units in brackets and a
/// `_deg`/`_m`/`_ft` or `_true`/`_grid` suffix removed (`Measured Depth ( ft )` ->
/// `measured_depth`, `azi_true_deg` -> `azi`).
fn normalized(name: &str) -> String {
    let mut out = String::new();
    let mut depth = 0;
    for c in name.chars() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth = (depth - 1).max(0),
            _ if depth == 0 => out.push(c.to_ascii_lowercase()),
            _ => {}
        }
    }
    let mut s = out.split_whitespace().collect::<Vec<_>>().join("_");
    for suffix in ["_deg", "_m", "_ft"] {
        if let Some(t) = s.strip_suffix(suffix) {
            s = t.to_string();
        }
    }
    for suffix in ["_true", "_grid", "_magnetic"] {
        if let Some(t) = s.strip_suffix(suffix) {
            s = t.to_string();
        }
    }
    s
}

/// The index of each role's column: an exact alias first, else a normalized one.
fn find_columns(path: &Path, names: &[String]) -> Result<[usize; 3]> {
    let mut found = [0usize; 3];
    for (k, (role, aliases)) in ROLES.iter().enumerate() {
        let exact: Vec<usize> = (0..names.len())
            .filter(|&i| {
                aliases
                    .iter()
                    .any(|a| names[i].trim().eq_ignore_ascii_case(a))
            })
            .collect();
        let loose: Vec<usize> = (0..names.len())
            .filter(|&i| aliases.contains(&normalized(&names[i]).as_str()))
            .collect();
        found[k] = match (exact.as_slice(), loose.as_slice()) {
            ([i, ..], _) => *i,
            ([], [i]) => *i,
            ([], [a, b, ..]) => bail!(
                "{}: both '{}' and '{}' could be the {role} column; rename one",
                path.display(),
                names[*a],
                names[*b]
            ),
            ([], []) => bail!(
                "{}: no {role} column (looked for {}; the header has: {})",
                path.display(),
                aliases.join(", "),
                names.join(", ")
            ),
        };
    }
    Ok(found)
}

pub fn read_survey(path: &Path) -> Result<SurveyColumns> {
    match Format::from_path(path).map_err(|_| {
        anyhow!(
            "{}: unknown survey format (a .csv, .parquet or .json file)",
            path.display()
        )
    })? {
        Format::Csv => {
            let bytes = std::fs::read(path).map_err(|e| anyhow!("{}: {e}", path.display()))?;
            if bytes.contains(&b'"') {
                read_via_table(path)
            } else {
                parse_csv(path, &bytes)
            }
        }
        _ => read_via_table(path),
    }
}

fn read_via_table(path: &Path) -> Result<SurveyColumns> {
    let table = read_table(path)?;
    let names: Vec<String> = table.columns.iter().map(|(n, _)| n.clone()).collect();
    let idx = find_columns(path, &names)?;
    let column = |k: usize| -> Result<Vec<f64>> {
        let (name, values) = &table.columns[idx[k]];
        let v = values
            .as_f64()
            .ok_or_else(|| anyhow!("{}: column '{name}' is not numeric", path.display()))?;
        if let Some(row) = v.iter().position(|x| x.is_nan())
            && matches!(values, Values::OptF64(_) | Values::F64(_))
        {
            bail!(
                "{}: row {}: column '{name}' is empty or not a number",
                path.display(),
                row + 1
            );
        }
        Ok(v)
    };
    let md = column(0)?;
    Ok(SurveyColumns {
        lines: (1..=md.len()).collect(),
        inc: column(1)?,
        azi: column(2)?,
        md,
    })
}

/// The fast CSV path: `#` comment lines, a header, then one row per line.
fn parse_csv(path: &Path, bytes: &[u8]) -> Result<SurveyColumns> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()]
            .iter()
            .filter(|b| **b == b'\n')
            .count()
            + 1;
        anyhow!("{}: line {line}: not valid UTF-8", path.display())
    })?;
    let mut lines = text.split('\n').enumerate();
    let header = loop {
        match lines.next() {
            Some((_, l)) if l.trim().is_empty() || l.starts_with('#') => continue,
            Some((_, l)) => break l,
            None => bail!("{}: empty file (no header)", path.display()),
        }
    };
    let names: Vec<String> = header
        .trim_end_matches('\r')
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let idx = find_columns(path, &names)?;
    let need = idx.iter().copied().max().unwrap_or(0) + 1;
    let estimate = bytes.len() / 24;
    let mut out = SurveyColumns {
        md: Vec::with_capacity(estimate),
        inc: Vec::with_capacity(estimate),
        azi: Vec::with_capacity(estimate),
        lines: Vec::with_capacity(estimate),
    };
    let mut fields: Vec<&str> = Vec::with_capacity(names.len());
    for (i, line) in lines {
        let line = line.strip_suffix('\r').unwrap_or(line);
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        fields.clear();
        fields.extend(line.splitn(need + 1, ',').take(need));
        if fields.len() < need {
            bail!(
                "{}: line {}: {} fields, but column '{}' is field {}",
                path.display(),
                i + 1,
                fields.len(),
                names[need - 1],
                need
            );
        }
        let value = |k: usize| -> Result<f64> {
            let cell = fields[idx[k]].trim();
            match fast_float2::parse::<f64, _>(cell) {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(anyhow!(
                    "{}: line {}, column '{}': '{}' is not a finite number",
                    path.display(),
                    i + 1,
                    names[idx[k]],
                    cell
                )),
            }
        };
        let (md, inc, azi) = (value(0)?, value(1)?, value(2)?);
        out.md.push(md);
        out.inc.push(inc);
        out.azi.push(azi);
        out.lines.push(i + 1);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_normalize_to_aliases() {
        assert_eq!(normalized("Measured Depth ( ft )"), "measured_depth");
        assert_eq!(normalized("Inclination ( deg )"), "inclination");
        assert_eq!(normalized("Azimuth Grid ( deg )"), "azimuth");
        assert_eq!(normalized("azi_true_deg"), "azi");
        assert_eq!(normalized("inc_deg"), "inc");
        assert_eq!(normalized("MD"), "md");
    }

    #[test]
    fn csv_fast_path_reads_and_names_bad_cells() {
        let p = Path::new("s.csv");
        let ok = parse_csv(
            p,
            b"# comment\nMD,Incl,Az,other\n0,0,0,x\n100,1.5,359.5,y\r\n",
        )
        .expect("ok");
        assert_eq!(ok.md, vec![0.0, 100.0]);
        assert_eq!(ok.azi, vec![0.0, 359.5]);
        assert_eq!(ok.lines, vec![3, 4]);
        let e = parse_csv(p, b"md,inc,azi\n0,0,0\n10,abc,0\n").expect_err("bad cell");
        assert_eq!(
            e.to_string(),
            "s.csv: line 3, column 'inc': 'abc' is not a finite number"
        );
        let e = parse_csv(p, b"md,inc,azi\n0,0\n").expect_err("short row");
        assert!(e.to_string().starts_with("s.csv: line 2: 2 fields"), "{e}");
        let e = parse_csv(p, b"md,inclination\n").expect_err("no azi");
        assert!(e.to_string().contains("no azi column"), "{e}");
        let e = parse_csv(p, b"md,inc,azi\n0,nan,0\n").expect_err("nan");
        assert!(e.to_string().contains("line 2"), "{e}");
    }
}
