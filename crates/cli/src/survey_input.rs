//! Reading a station list (md, inc, azi) for `trajectory` (interface.md, "Survey input").
//!
//! CSV takes a fast path (the whole file in memory, fields split by hand, numbers parsed
//! with fast-float) because a million-station survey should read in tens of milliseconds;
//! a file with quoted fields goes through the `csv` crate. Parquet and JSON go through the
//! table reader. The separator is the header's: a comma, else a tab or a semicolon
//! ([`crate::table::csv_separator`]); a UTF-8 byte-order mark before it is skipped.

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use rayon::prelude::*;

use crate::table::{Format, Values, csv_header, csv_separator, read_table};

/// The three columns, in degrees and the file's length unit.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SurveyColumns {
    pub md: Vec<f64>,
    pub inc: Vec<f64>,
    pub azi: Vec<f64>,
    /// Where the rows came from, to name a row's line in an error.
    pub rows: RowSource,
}

/// How row numbers map to lines of the file, worked out only when an error needs it
/// (a million-row survey should not carry a million line numbers).
#[derive(Debug, Clone, Default, PartialEq)]
pub enum RowSource {
    /// Row r is the r-th data line after the header of this CSV file.
    Csv(PathBuf),
    /// Row r is record r + 1 (Parquet, JSON).
    #[default]
    Records,
}

impl SurveyColumns {
    /// "line N" (CSV) or "record N" of row `r`.
    pub fn place_of_row(&self, r: usize) -> String {
        match &self.rows {
            RowSource::Records => format!("record {}", r + 1),
            RowSource::Csv(path) => match std::fs::read(path) {
                Ok(bytes) => data_lines(&bytes).nth(r).map_or_else(
                    || format!("row {}", r + 1),
                    |(line, _)| format!("line {line}"),
                ),
                Err(_) => format!("row {}", r + 1),
            },
        }
    }
}

/// The data lines of a CSV text after its header: (1-based line, text).
fn data_lines(bytes: &[u8]) -> impl Iterator<Item = (usize, &[u8])> {
    bytes
        .split(|b| *b == b'\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l.strip_suffix(b"\r").unwrap_or(l)))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with(b"#"))
        .skip(1)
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
            let map = boresight_reader::map_file_populated(path)?;
            let bytes: &[u8] = map.as_deref().unwrap_or(&[]);
            match parse_csv(path, bytes)? {
                Some(columns) => Ok(columns),
                None => read_via_table(path),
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
    Ok(SurveyColumns {
        md: column(0)?,
        inc: column(1)?,
        azi: column(2)?,
        rows: RowSource::Records,
    })
}

/// The next line of `bytes` from `pos`: (line without `\r\n`, position after it).
#[inline]
fn next_line(bytes: &[u8], pos: usize) -> (&[u8], usize) {
    let rest = &bytes[pos..];
    let (line, next) = match memchr::memchr(b'\n', rest) {
        Some(i) => (&rest[..i], pos + i + 1),
        None => (rest, bytes.len()),
    };
    (line.strip_suffix(b"\r").unwrap_or(line), next)
}

/// A column that is not md, inc or azi.
const NO_ROLE: u8 = u8::MAX;

/// The numbers of a plain line (every cell it needs a number with no space around it),
/// read in one walk: each number is parsed where it starts and must end at a separator or at
/// the line's end, so the commas need not be found first. None for any other line, which
/// the general path then reads (and names, when it is wrong); a line taken here is one the
/// general path would read to the same bits.
#[inline]
fn plain_line(line: &[u8], sep: u8, role_of: &[u8; 64], need: usize) -> Option<[f64; 3]> {
    let mut values = [0.0; 3];
    let mut pos = 0;
    for (k, role) in role_of.iter().enumerate().take(need) {
        if *role == NO_ROLE {
            pos += memchr::memchr(sep, line.get(pos..)?)? + 1;
            continue;
        }
        let (x, n) = fast_float2::parse_partial::<f64, _>(line.get(pos..)?).ok()?;
        if n == 0 || !x.is_finite() {
            return None;
        }
        pos += n;
        values[*role as usize] = x;
        match line.get(pos) {
            Some(c) if *c == sep => pos += 1,
            None if k + 1 == need => {}
            _ => return None,
        }
    }
    Some(values)
}

/// A cell that did not parse: the byte offset of its line and what went wrong.
struct CellError {
    offset: usize,
    message: String,
}

/// Parses the data lines of `body` into the three output slices (each at least as long
/// as `body` has lines); returns how many rows it wrote.
fn parse_chunk(
    body: &[u8],
    sep: u8,
    base: usize,
    idx: [usize; 3],
    names: &[String],
    out: [&mut [f64]; 3],
) -> Result<usize, CellError> {
    let need = idx.iter().copied().max().unwrap_or(0) + 1;
    let [md, inc, azi] = out;
    let mut fields: [&[u8]; 64] = [&[]; 64];
    let mut role_of = [NO_ROLE; 64];
    for (role, column) in idx.iter().enumerate() {
        role_of[*column] = role as u8;
    }
    let mut rows = 0;
    let mut pos = 0;
    while pos < body.len() {
        let start = pos;
        let (line, next) = next_line(body, pos);
        pos = next;
        if line.is_empty() || line[0] == b'#' {
            continue;
        }
        if let Some([m, i, a]) = plain_line(line, sep, &role_of, need) {
            (md[rows], inc[rows], azi[rows]) = (m, i, a);
            rows += 1;
            continue;
        }
        let mut count = 0;
        let mut rest = line;
        while count < need {
            match memchr::memchr(sep, rest) {
                Some(i) => {
                    fields[count] = &rest[..i];
                    rest = &rest[i + 1..];
                    count += 1;
                }
                None => {
                    fields[count] = rest;
                    count += 1;
                    break;
                }
            }
        }
        if count < need {
            return Err(CellError {
                offset: base + start,
                message: format!(
                    "{count} fields, but column '{}' is field {need}",
                    names[need - 1]
                ),
            });
        }
        let mut values = [0.0; 3];
        for (k, v) in values.iter_mut().enumerate() {
            let cell = fields[idx[k]].trim_ascii();
            *v = match fast_float2::parse::<f64, _>(cell) {
                Ok(x) if x.is_finite() => x,
                _ => {
                    return Err(CellError {
                        offset: base + start,
                        message: format!(
                            "column '{}': '{}' is not a finite number",
                            names[idx[k]],
                            String::from_utf8_lossy(cell)
                        ),
                    });
                }
            };
        }
        md[rows] = values[0];
        inc[rows] = values[1];
        azi[rows] = values[2];
        rows += 1;
    }
    Ok(rows)
}

/// The fast CSV path: `#` comment lines, a header, then one row per line, parsed in
/// parallel in pieces of about a megabyte cut at line ends. None when the file has a
/// quoted field (the `csv` crate reads those).
fn parse_csv(path: &Path, bytes: &[u8]) -> Result<Option<SurveyColumns>> {
    let Some((header, pos, header_line)) = csv_header(bytes) else {
        bail!("{}: empty file (no header)", path.display());
    };
    if memchr::memchr(b'"', &bytes[..pos]).is_some() {
        return Ok(None);
    }
    let header = std::str::from_utf8(header).map_err(|_| {
        anyhow!(
            "{}: line {header_line}: the header is not UTF-8",
            path.display()
        )
    })?;
    let sep = csv_separator(header.as_bytes());
    let names: Vec<String> = header
        .split(char::from(sep))
        .map(|s| s.trim().to_string())
        .collect();
    let idx = find_columns(path, &names)?;
    if idx.iter().any(|i| *i >= 64) {
        bail!(
            "{}: md, inc and azi must be among the first 64 columns",
            path.display()
        );
    }
    let body = &bytes[pos..];
    // Pieces cut after a newline; each holds at most (its newlines + 1) rows.
    let pieces = (body.len() >> 20).clamp(1, 256);
    let mut cuts = vec![0];
    for k in 1..pieces {
        let target = (k * body.len() / pieces).max(cuts[cuts.len() - 1]);
        if let Some(i) = memchr::memchr(b'\n', &body[target..]) {
            cuts.push(target + i + 1);
        }
    }
    cuts.push(body.len());
    cuts.dedup();
    // Each piece's row capacity, and whether it has a quote, in one parallel pass.
    let scans: Vec<(usize, bool)> = cuts
        .par_windows(2)
        .map(|w| {
            let piece = &body[w[0]..w[1]];
            (
                memchr::memchr_iter(b'\n', piece).count() + 1,
                memchr::memchr(b'"', piece).is_some(),
            )
        })
        .collect();
    if scans.iter().any(|(_, quoted)| *quoted) {
        return Ok(None);
    }
    let capacity: Vec<usize> = scans.iter().map(|(rows, _)| *rows).collect();
    let total: usize = capacity.iter().sum();
    let (mut md, mut inc, mut azi) = (vec![0.0; total], vec![0.0; total], vec![0.0; total]);
    let mut jobs = Vec::with_capacity(capacity.len());
    {
        let (mut m, mut i, mut a) = (&mut md[..], &mut inc[..], &mut azi[..]);
        for (w, cap) in cuts.windows(2).zip(&capacity) {
            let (m0, m1) = std::mem::take(&mut m).split_at_mut(*cap);
            let (i0, i1) = std::mem::take(&mut i).split_at_mut(*cap);
            let (a0, a1) = std::mem::take(&mut a).split_at_mut(*cap);
            jobs.push((w[0], w[1], [m0, i0, a0]));
            (m, i, a) = (m1, i1, a1);
        }
    }
    let written: Vec<Result<usize, CellError>> = jobs
        .into_par_iter()
        .map(|(from, to, out)| parse_chunk(&body[from..to], sep, from, idx, &names, out))
        .collect();
    // Close the gaps that comment or blank lines left in the pieces.
    let mut filled = 0;
    let mut start = 0;
    for (result, cap) in written.into_iter().zip(&capacity) {
        let n = result.map_err(|e| {
            let line = header_line + 1 + memchr::memchr_iter(b'\n', &body[..e.offset]).count();
            anyhow!("{}: line {line}: {}", path.display(), e.message)
        })?;
        if start != filled {
            for v in [&mut md, &mut inc, &mut azi] {
                v.copy_within(start..start + n, filled);
            }
        }
        filled += n;
        start += cap;
    }
    for v in [&mut md, &mut inc, &mut azi] {
        v.truncate(filled);
    }
    Ok(Some(SurveyColumns {
        md,
        inc,
        azi,
        rows: RowSource::Csv(path.to_path_buf()),
    }))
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
    fn plain_lines_are_read_in_one_walk_and_the_rest_left_to_the_general_path() {
        let mut role_of = [NO_ROLE; 64];
        (role_of[0], role_of[2], role_of[3]) = (0, 1, 2); // md, x, inc, azi
        let plain = |line: &str| plain_line(line.as_bytes(), b',', &role_of, 4);
        assert_eq!(plain("10.5,abc,3.25,359.5"), Some([10.5, 3.25, 359.5]));
        assert_eq!(plain("1e3,,-0.0,7,extra"), Some([1000.0, -0.0, 7.0]));
        for line in [
            " 10,x,1,2",  // a space: the general path trims it
            "10 ,x,1,2",  // likewise
            "10,x,1",     // a field short
            "10,x,1,2x",  // not a number
            "10,x,nan,2", // not finite
            "10,x,,2",    // empty
            "10",         // no comma to skip to
        ] {
            assert_eq!(plain(line), None, "{line}");
        }
        // Both paths give the same bits where both read a line.
        let text = "md,x,inc,azi\n10.5,abc,3.25,359.5\n 11 ,y, 3.5 ,0.25 \n";
        let columns = parse_csv(Path::new("m.csv"), text.as_bytes())
            .expect("ok") // ok: test
            .expect("no quotes"); // ok: test
        assert_eq!(columns.md, vec![10.5, 11.0]);
        assert_eq!(columns.inc, vec![3.25, 3.5]);
        assert_eq!(columns.azi, vec![359.5, 0.25]);
    }

    #[test]
    fn csv_fast_path_reads_and_names_bad_cells() {
        // Many pieces: a long file with a comment line inside and a bad cell near the end.
        let mut long = String::from("md,inc,azi\n");
        for i in 0..200_000 {
            long.push_str(&format!("{i},1.0,2.0\n"));
            if i == 123_456 {
                long.push_str("# a comment in the middle\n");
            }
        }
        let ok = parse_csv(Path::new("long.csv"), long.as_bytes())
            .expect("ok") // ok: test
            .expect("no quotes"); // ok: test
        assert_eq!(ok.md.len(), 200_000);
        assert!(ok.md.iter().enumerate().all(|(i, m)| *m == i as f64));
        long.push_str("200000,x,2\n");
        let e = parse_csv(Path::new("long.csv"), long.as_bytes()).expect_err("bad");
        assert!(
            e.to_string()
                .starts_with("long.csv: line 200003: column 'inc'"),
            "{e}"
        );
        let p = Path::new("s.csv");
        let ok = parse_csv(
            p,
            b"# comment\nMD,Incl,Az,other\n0,0,0,x\n# note\n\n100,1.5,359.5,y\r\n",
        )
        .expect("ok") // ok: test
        .expect("no quotes"); // ok: test
        assert_eq!(ok.md, vec![0.0, 100.0]);
        assert_eq!(ok.azi, vec![0.0, 359.5]);
        // A quoted field anywhere sends the file to the csv crate.
        let quoted = parse_csv(p, b"md,inc,azi\n0,0,0\n\"10\",1,0\n").expect("ok"); // ok: test
        assert!(quoted.is_none());
        let quoted = parse_csv(p, b"\"md\",inc,azi\n0,0,0\n").expect("ok"); // ok: test
        assert!(quoted.is_none());
        let e = parse_csv(p, b"md,inc,azi\n0,0,0\n10,abc,0\n").expect_err("bad cell");
        assert_eq!(
            e.to_string(),
            "s.csv: line 3: column 'inc': 'abc' is not a finite number"
        );
        let e = parse_csv(p, b"md,inc,azi\n0,0\n").expect_err("short row");
        assert!(e.to_string().starts_with("s.csv: line 2: 2 fields"), "{e}");
        let e = parse_csv(p, b"md,inclination\n").expect_err("no azi");
        assert!(e.to_string().contains("no azi column"), "{e}");
        let e = parse_csv(p, b"md,inc,azi\n0,nan,0\n").expect_err("nan");
        assert!(e.to_string().contains("line 2"), "{e}");
    }

    #[test]
    fn separators_and_a_byte_order_mark_are_taken_from_the_header() {
        let want = SurveyColumns {
            md: vec![0.0, 100.0],
            inc: vec![0.0, 5.5],
            azi: vec![0.0, 45.25],
            rows: RowSource::Csv("s.csv".into()),
        };
        for text in [
            "\u{feff}MD,Incl,Azim\r\n0,0,0\r\n100,5.5,45.25\r\n",
            "\u{feff}# exported\nMD;Incl;Azim;TVD\n0;0;0;0\n100;5.5;45.25;99.8\n",
            "md\tinc (deg)\tazi (deg)\n0\t0\t0\n 100 \t 5.5\t45.25\n",
        ] {
            let got = parse_csv(Path::new("s.csv"), text.as_bytes())
                .expect("ok") // ok: test
                .expect("no quotes"); // ok: test
            assert_eq!(got, want, "{text:?}");
        }
        // A decimal comma in a semicolon file is named, not misread.
        let e = parse_csv(Path::new("s.csv"), b"md;inc;azi\n0;0;0\n100;5,5;45\n")
            .expect_err("decimal comma");
        assert_eq!(
            e.to_string(),
            "s.csv: line 3: column 'inc': '5,5' is not a finite number"
        );
        // The csv crate's path (quoted fields) takes the same separator and mark.
        let dir = tempfile::tempdir().expect("temp dir"); // ok: test
        let path = dir.path().join("q.csv");
        std::fs::write(
            &path,
            "\u{feff}\"MD\";\"Inc\";\"Azi\"\n0;0;0\n100;5.5;45.25\n",
        )
        .expect("write"); // ok: test
        let got = read_survey(&path).expect("quoted survey"); // ok: test
        assert_eq!((got.md, got.inc, got.azi), (want.md, want.inc, want.azi));
    }
}
