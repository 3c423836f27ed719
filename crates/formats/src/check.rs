//! Regression check of a result against a golden table, row by row (matched by MD),
//! within position and angle tolerances: what `boresight check` reports. Pure: no I/O.

use crate::table::{Table, Values};

/// Columns compared as positions (tolerance --tol-pos).
const POSITIONS: [&str; 4] = ["tvd", "north", "east", "vsec"];
/// Columns compared as angles (tolerance --tol-angle); the circular ones wrap at 360.
const ANGLES: [(&str, bool); 6] = [
    ("inc", false),
    ("azi", true),
    ("dls", false),
    ("toolface", true),
    ("azi_mag", true),
    ("dip", false),
];

/// Columns compared as covariances (units²), when both files have them: within an
/// absolute or a relative tolerance, the ISCWSA conformance rule (5e-5 m² or 1e-4). A
/// golden file may name them in capitals (the ISCWSA workbooks' `NN`, `HH`, ...).
const COVARIANCES: [&str; 12] = [
    "nn", "ee", "vv", "ne", "nv", "ev", "hh", "ll", "aa", "hl", "ha", "la",
];

/// The covariance tolerances: a difference passes within either.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CovarianceTolerance {
    /// Passes when |out − golden| is within this, in the column's units².
    pub absolute: f64,
    /// Passes when |out − golden| is within this fraction of |golden|.
    pub relative: f64,
}

impl Default for CovarianceTolerance {
    fn default() -> Self {
        CovarianceTolerance {
            absolute: 5e-5,
            relative: 1e-4,
        }
    }
}

/// One difference between the two files.
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    /// The row's MD (the golden file's).
    pub md: f64,
    /// The column that differs (`qc`, `row` for a row in one file only).
    pub column: String,
    /// |out − golden| (NaN for a missing row or a qc mismatch).
    pub delta: f64,
    /// The tolerance the difference is held to.
    pub tolerance: f64,
    /// The two values, as the report prints them.
    pub detail: String,
}

impl Difference {
    /// How far beyond tolerance, for ranking: ∞ for missing rows and flag changes.
    fn excess(&self) -> f64 {
        if self.delta.is_nan() {
            f64::INFINITY
        } else {
            self.delta / self.tolerance
        }
    }

    /// Whether the difference is beyond tolerance (a missing row or a changed flag always is).
    pub fn is_failure(&self) -> bool {
        self.delta.is_nan() || self.delta > self.tolerance
    }
}

/// The comparison: every difference (within tolerance or not), and the rows compared.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Comparison {
    /// Rows compared (matched by MD).
    pub rows: usize,
    /// Every difference found, within tolerance or not.
    pub differences: Vec<Difference>,
}

fn numbers(t: &Table, name: &str) -> Option<Vec<f64>> {
    t.column(name).and_then(|c| c.as_f64())
}

/// Compares `out` with `golden`. Pure: no I/O.
pub fn compare(
    out: &Table,
    golden: &Table,
    tol_pos: f64,
    tol_angle: f64,
    min_inc_azi: f64,
) -> Result<Comparison, String> {
    compare_with(
        out,
        golden,
        tol_pos,
        tol_angle,
        min_inc_azi,
        CovarianceTolerance::default(),
    )
}

/// [`compare`], with the covariance columns' tolerance.
pub fn compare_with(
    out: &Table,
    golden: &Table,
    tol_pos: f64,
    tol_angle: f64,
    min_inc_azi: f64,
    tol_cov: CovarianceTolerance,
) -> Result<Comparison, String> {
    let out_md =
        numbers(out, "md").ok_or_else(|| "the result has no numeric md column".to_string())?;
    let gold_md = numbers(golden, "md")
        .ok_or_else(|| "the golden file has no numeric md column".to_string())?;
    let mut order: Vec<usize> = (0..out_md.len()).collect();
    order.sort_by(|a, b| out_md[*a].total_cmp(&out_md[*b]));
    let nearest = |md: f64| -> Option<usize> {
        let k = order.partition_point(|&i| out_md[i] < md);
        [k.checked_sub(1), Some(k)]
            .into_iter()
            .flatten()
            .filter_map(|k| order.get(k).copied())
            .min_by(|a, b| (out_md[*a] - md).abs().total_cmp(&(out_md[*b] - md).abs()))
            .filter(|&i| (out_md[i] - md).abs() <= tol_pos)
    };
    let mut cmp = Comparison::default();
    let mut matched = vec![false; out_md.len()];
    // (result's column, golden's column, tolerance, wraps at 360, relative tolerance).
    let golden_name = |c: &str| -> Option<String> {
        golden
            .columns
            .iter()
            .map(|(n, _)| n)
            .find(|n| n.as_str() == c)
            .or_else(|| {
                golden
                    .columns
                    .iter()
                    .map(|(n, _)| n)
                    .find(|n| n.eq_ignore_ascii_case(c))
            })
            .cloned()
    };
    let columns: Vec<(&str, String, f64, bool, f64)> = POSITIONS
        .iter()
        .map(|c| (*c, tol_pos, false, 0.0))
        .chain(ANGLES.iter().map(|(c, wrap)| (*c, tol_angle, *wrap, 0.0)))
        .chain(
            COVARIANCES
                .iter()
                .map(|c| (*c, tol_cov.absolute, false, tol_cov.relative)),
        )
        .filter(|(c, ..)| out.column(c).is_some())
        .filter_map(|(c, tol, wrap, rel)| {
            let exact = golden.column(c).is_some();
            let g = if exact || COVARIANCES.contains(&c) {
                golden_name(c)?
            } else {
                return None;
            };
            Some((c, g, tol, wrap, rel))
        })
        .collect();
    // A compared column must be numbers in both files: text in one is an error that names
    // it, never a column dropped or an index past the end.
    let numeric = |t: &Table, c: &str, which: &str| -> Result<Vec<f64>, String> {
        match t.column(c) {
            Some(Values::Str(cells)) => {
                let (row, cell) = cells
                    .iter()
                    .enumerate()
                    .find(|(_, v)| !v.is_empty() && v.parse::<f64>().is_err())
                    .map_or((0, ""), |(r, v)| (r, v.as_str()));
                Err(format!(
                    "{which} column '{c}' is not numeric (row {}: '{cell}')",
                    row + 1
                ))
            }
            Some(v) => Ok(v.as_f64().unwrap_or_default()),
            None => Ok(Vec::new()),
        }
    };
    let mut values: Vec<(Vec<f64>, Vec<f64>)> = Vec::with_capacity(columns.len());
    for (c, g, ..) in &columns {
        let (a, b) = (
            numeric(out, c, "the result's")?,
            numeric(golden, g, "the golden file's")?,
        );
        if a.len() != out_md.len() || b.len() != gold_md.len() {
            return Err(format!("column '{c}' is shorter than md"));
        }
        values.push((a, b));
    }
    let golden_inc = numbers(golden, "inc");
    let qc = match (out.column("qc"), golden.column("qc")) {
        (Some(a), Some(b)) => Some((a.as_strings(), b.as_strings())),
        _ => None,
    };
    for (g, &md) in gold_md.iter().enumerate() {
        let Some(o) = nearest(md) else {
            cmp.differences.push(Difference {
                md,
                column: "md".into(),
                delta: f64::NAN,
                tolerance: tol_pos,
                detail: "row of the golden file missing from the result".into(),
            });
            continue;
        };
        matched[o] = true;
        cmp.rows += 1;
        let dmd = (out_md[o] - md).abs();
        cmp.differences.push(Difference {
            md,
            column: "md".into(),
            delta: dmd,
            tolerance: tol_pos,
            detail: format!("{} vs {}", out_md[o], md),
        });
        let near_vertical = golden_inc.as_ref().is_some_and(|inc| inc[g] < min_inc_azi);
        for ((name, _, tol, wrap, rel), (a, b)) in columns.iter().zip(&values) {
            if *wrap && near_vertical {
                continue;
            }
            let (x, y) = (a[o], b[g]);
            let mut delta = (x - y).abs();
            if *wrap {
                delta = delta.rem_euclid(360.0);
                delta = delta.min(360.0 - delta);
            }
            if x.is_nan() && y.is_nan() {
                delta = 0.0;
            }
            cmp.differences.push(Difference {
                md,
                column: (*name).into(),
                delta,
                tolerance: tol.max(rel * y.abs()),
                detail: format!("{x} vs {y}"),
            });
        }
        if let Some((a, b)) = &qc
            && flag_set(&a[o]) != flag_set(&b[g])
        {
            cmp.differences.push(Difference {
                md,
                column: "qc".into(),
                delta: f64::NAN,
                tolerance: 0.0,
                detail: format!("'{}' vs '{}'", a[o], b[g]),
            });
        }
    }
    for (o, m) in matched.iter().enumerate() {
        if !m {
            cmp.differences.push(Difference {
                md: out_md[o],
                column: "md".into(),
                delta: f64::NAN,
                tolerance: tol_pos,
                detail: "row of the result not in the golden file".into(),
            });
        }
    }
    Ok(cmp)
}

fn flag_set(text: &str) -> Vec<&str> {
    let mut v: Vec<&str> = text
        .split(';')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    v.sort_unstable();
    v
}

/// The report: a verdict line, then the worst rows. Pure.
pub fn report(cmp: &Comparison, out: &str, golden: &str, show: usize) -> String {
    let failures: Vec<&Difference> = cmp.differences.iter().filter(|d| d.is_failure()).collect();
    let mut ranked: Vec<&Difference> = cmp.differences.iter().collect();
    ranked.sort_by(|a, b| b.excess().total_cmp(&a.excess()));
    let worst_of = |cols: &[&str]| {
        cmp.differences
            .iter()
            .filter(|d| cols.contains(&d.column.as_str()) && !d.delta.is_nan())
            .max_by(|a, b| a.delta.total_cmp(&b.delta))
    };
    let mut s = String::new();
    let verdict = if failures.is_empty() { "OK" } else { "FAILED" };
    s.push_str(&format!(
        "check {verdict}: {out} against {golden}: {} rows compared, {} differences beyond tolerance\n",
        cmp.rows,
        failures.len()
    ));
    let mut position_cols: Vec<&str> = POSITIONS.to_vec();
    position_cols.push("md");
    let angle_cols: Vec<&str> = ANGLES.iter().map(|(c, _)| *c).collect();
    for (label, cols) in [("position", &position_cols), ("angle", &angle_cols)] {
        if let Some(d) = worst_of(cols) {
            s.push_str(&format!(
                "  worst {label} difference {:.3e} ({} at MD {}; tolerance {})\n",
                d.delta, d.column, d.md, d.tolerance
            ));
        }
    }
    if !failures.is_empty() {
        s.push_str("  worst rows:\n");
        for d in ranked.iter().filter(|d| d.is_failure()).take(show) {
            let delta = if d.delta.is_nan() {
                String::new()
            } else {
                format!(" by {:.6} (tolerance {})", d.delta, d.tolerance)
            };
            s.push_str(&format!(
                "    MD {}: {}{delta}: {}\n",
                d.md, d.column, d.detail
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(columns: Vec<(&str, Values)>) -> Table {
        let mut t = Table::default();
        for (name, v) in columns {
            t.push(name, v);
        }
        t
    }

    #[test]
    fn text_in_a_numeric_column_is_named_not_indexed_past() {
        let out = table(vec![
            ("md", Values::F64(vec![0.0, 10.0])),
            ("tvd", Values::F64(vec![0.0, 10.0])),
        ]);
        let golden = table(vec![
            ("md", Values::F64(vec![0.0, 10.0])),
            ("tvd", Values::Str(vec!["0".into(), "n/a".into()])),
        ]);
        let e = compare(&out, &golden, 0.01, 0.01, 0.5).expect_err("text");
        assert_eq!(
            e,
            "the golden file's column 'tvd' is not numeric (row 2: 'n/a')"
        );
        let same = compare(&out, &out, 0.01, 0.01, 0.5).expect("numbers"); // ok: test
        assert!(same.differences.iter().all(|d| !d.is_failure()));
    }

    #[test]
    fn covariances_pass_within_either_tolerance_and_match_capitals() {
        let out = table(vec![
            ("md", Values::F64(vec![0.0, 10.0, 20.0])),
            ("nn", Values::F64(vec![0.0, 1000.05, 0.00012])),
        ]);
        let golden = table(vec![
            ("md", Values::F64(vec![0.0, 10.0, 20.0])),
            ("NN", Values::F64(vec![0.0, 1000.0, 0.0])),
        ]);
        let cmp = compare(&out, &golden, 0.01, 0.01, 0.5).expect("numbers"); // ok: test
        let failed: Vec<f64> = cmp
            .differences
            .iter()
            .filter(|d| d.is_failure())
            .map(|d| d.md)
            .collect();
        // 0.05 in 1000 is within 1e-4 relative; 1.2e-4 on 0 is beyond 5e-5 absolute.
        assert_eq!(failed, vec![20.0]);
    }
}
