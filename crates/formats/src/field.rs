//! A field of wells as `scan` reads it (docs/reference/formats.md#fields): a folder of
//! survey files (walked into its sub-folders, a pad per folder as fields are usually kept),
//! a survey file, or a table whose `well` column names each row's well (a Parquet dataset:
//! one file or a folder of part files). Every survey file is read in parallel; what could
//! not be read is kept with its error, so that the caller decides whether the scan may go
//! on without it.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::error::{FormatError, Result};
use crate::read::table_from_bytes;
use crate::survey::{SurveyColumns, from_table, survey_from_bytes};
use crate::table::{Table, TableFormat, Values};

/// Sub-folders deeper than this are not walked (a field is a folder of pads, not a tree of
/// arbitrary depth; a loop of links cannot make the walk endless).
const MAX_DEPTH: usize = 16;

/// One well of a field, as read.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldSurvey {
    /// The well's name: its `well` value in a table of wells, else its file's stem.
    pub name: String,
    /// The file it came from.
    pub source: PathBuf,
    /// Its stations (possibly none: the caller says so).
    pub survey: SurveyColumns,
}

/// What a field's files held.
#[derive(Debug, Default)]
pub struct FieldListing {
    /// The wells read, in the order of their files (names compared as people sort them:
    /// `part.2` before `part.10`), and of first appearance within a table of wells.
    pub wells: Vec<FieldSurvey>,
    /// Survey files that could not be read, with why.
    pub unreadable: Vec<FormatError>,
    /// Files in a field folder that are not surveys by their extension (left out).
    pub not_surveys: Vec<PathBuf>,
    /// Well files (`.toml`: survey programs) of the field, for the caller to compose: they
    /// need the pipeline (their legs' logs and tools), not a table reader.
    pub well_files: Vec<PathBuf>,
}

/// Whether `path` names a well file (a survey program, `.toml`) by its extension.
pub fn is_well_file(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
}

/// Reads every well of the field at `path`: a folder (walked), or one file. A folder or
/// file that cannot be listed at all is an error; a survey file that cannot be read is in
/// [`FieldListing::unreadable`].
pub fn read_field(path: &Path) -> Result<FieldListing> {
    let meta = std::fs::metadata(path).map_err(|e| FormatError::io(path, e))?;
    let mut files = Vec::new();
    let mut listing = FieldListing::default();
    if meta.is_dir() {
        walk(path, 0, &mut files, &mut listing.not_surveys)?;
        let (wells, others): (Vec<PathBuf>, Vec<PathBuf>) =
            std::mem::take(&mut listing.not_surveys)
                .into_iter()
                .partition(|p| is_well_file(p));
        listing.well_files = wells;
        listing.not_surveys = others;
    } else if is_well_file(path) {
        listing.well_files.push(path.to_path_buf());
    } else {
        // A file named on its own must be a survey: nothing to leave out silently.
        TableFormat::from_path(path).map_err(|_| {
            FormatError::invalid(
                path,
                "not a survey file (a .csv, .parquet, .json, .xml (WITSML) or .las file, a well file (.toml), or a folder of them)",
            )
        })?;
        files.push(path.to_path_buf());
    }
    let read: Vec<Result<Vec<FieldSurvey>>> = files.par_iter().map(|f| wells_of(f)).collect();
    for r in read {
        match r {
            Ok(wells) => listing.wells.extend(wells),
            Err(e) => listing.unreadable.push(e),
        }
    }
    Ok(listing)
}

/// The survey files under `dir`, depth first, each folder's entries in natural order.
fn walk(
    dir: &Path,
    depth: usize,
    files: &mut Vec<PathBuf>,
    not_surveys: &mut Vec<PathBuf>,
) -> Result<()> {
    let mut entries = std::fs::read_dir(dir)
        .map_err(|e| FormatError::io(dir, e))?
        .map(|e| e.map(|e| e.path()))
        .collect::<std::io::Result<Vec<_>>>()
        .map_err(|e| FormatError::io(dir, e))?;
    entries.sort_by(|a, b| natural_order(&a.to_string_lossy(), &b.to_string_lossy()));
    for entry in entries {
        if entry.is_dir() {
            if depth + 1 < MAX_DEPTH {
                walk(&entry, depth + 1, files, not_surveys)?;
            }
        } else if TableFormat::from_path(&entry).is_ok() {
            files.push(entry);
        } else {
            not_surveys.push(entry);
        }
    }
    Ok(())
}

/// The wells of one survey file.
fn wells_of(path: &Path) -> Result<Vec<FieldSurvey>> {
    let bytes = std::fs::read(path).map_err(|e| FormatError::io(path, e))?;
    field_wells_from_bytes(path, bytes)
}

/// The wells held in `bytes`, in the format `path`'s extension names: one, named by the
/// file's stem, or one per value of its `well` column. No I/O: what the fuzz target calls.
pub fn field_wells_from_bytes(path: &Path, bytes: Vec<u8>) -> Result<Vec<FieldSurvey>> {
    let stem = || {
        path.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| path.display().to_string())
    };
    let format = TableFormat::from_path(path)?;
    // CSV has its fast reader; only a CSV whose header names a `well` column is read as
    // a general table.
    if format == TableFormat::Csv && !csv_names_a_well_column(&bytes) {
        return Ok(vec![FieldSurvey {
            name: stem(),
            source: path.to_path_buf(),
            survey: survey_from_bytes(path, bytes)?,
        }]);
    }
    let table = table_from_bytes(path, bytes)?;
    let Some(well) = table.column("well") else {
        return Ok(vec![FieldSurvey {
            name: stem(),
            source: path.to_path_buf(),
            survey: from_table(path, table)?,
        }]);
    };
    // Wells numbered rather than named: `7`, not the `7.0` a number column would print.
    let names = match well {
        Values::Str(v) => v.clone(),
        Values::F64(v) if v.iter().all(|x| x.fract() == 0.0 && x.abs() < 1e15) => {
            v.iter().map(|x| format!("{x:.0}")).collect()
        }
        other => other.as_strings(),
    };
    split_by_well(path, &table, &names)
}

/// Whether a CSV's first line (within its first 64 KiB) has a `well` column, any case.
fn csv_names_a_well_column(bytes: &[u8]) -> bool {
    let head = &bytes[..bytes.len().min(65_536)];
    let line = head.split(|&b| b == b'\n').next().unwrap_or_default();
    String::from_utf8_lossy(line)
        .trim_start_matches('\u{feff}')
        .split(',')
        .any(|n| n.trim().trim_matches('"').eq_ignore_ascii_case("well"))
}

/// The table's rows grouped by their well, each group a survey of its own (in the order
/// the wells first appear), read as a file's survey is.
fn split_by_well(path: &Path, table: &Table, names: &[String]) -> Result<Vec<FieldSurvey>> {
    let mut order: Vec<&str> = Vec::new();
    let mut rows: HashMap<&str, Vec<usize>> = HashMap::new();
    for (i, name) in names.iter().enumerate() {
        if name.trim().is_empty() {
            return Err(FormatError::invalid(
                path,
                format!("row {}: column 'well' is empty", i + 1),
            ));
        }
        rows.entry(name.as_str())
            .or_insert_with(|| {
                order.push(name.as_str());
                Vec::new()
            })
            .push(i);
    }
    order
        .into_iter()
        .map(|name| {
            let part = table.select_rows(&rows[name]);
            let survey = from_table(path, part).map_err(|e| match e {
                FormatError::Invalid { path, message } => FormatError::Invalid {
                    path,
                    message: format!("well '{name}': {message}"),
                },
                other => other,
            })?;
            Ok(FieldSurvey {
                name: name.to_string(),
                source: path.to_path_buf(),
                survey,
            })
        })
        .collect()
}

/// Names compared as people sort them: runs of digits by their value (`part.2` before
/// `part.10`), the rest by character.
fn natural_order(a: &str, b: &str) -> std::cmp::Ordering {
    let (mut x, mut y) = (a.as_bytes(), b.as_bytes());
    loop {
        match (x.first(), y.first()) {
            (None, None) => return std::cmp::Ordering::Equal,
            (None, Some(_)) => return std::cmp::Ordering::Less,
            (Some(_), None) => return std::cmp::Ordering::Greater,
            (Some(p), Some(q)) if p.is_ascii_digit() && q.is_ascii_digit() => {
                let run = |s: &[u8]| s.iter().take_while(|c| c.is_ascii_digit()).count();
                let (n, m) = (run(x), run(y));
                let (dx, dy) = (&x[..n], &y[..m]);
                // Leading zeros aside, a longer run is a larger number.
                let strip = |d: &[u8]| {
                    let z = d.iter().take_while(|&&c| c == b'0').count();
                    d[z..].to_vec()
                };
                let (sx, sy) = (strip(dx), strip(dy));
                let order = sx.len().cmp(&sy.len()).then_with(|| sx.cmp(&sy));
                if order != std::cmp::Ordering::Equal {
                    return order;
                }
                x = &x[n..];
                y = &y[m..];
            }
            (Some(p), Some(q)) => {
                if p != q {
                    return p.cmp(q);
                }
                x = &x[1..];
                y = &y[1..];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_sort_as_people_sort_them() {
        let mut v = vec!["part.10", "part.2", "part.1", "pad02", "pad1", "a"];
        v.sort_by(|a, b| natural_order(a, b));
        assert_eq!(v, ["a", "pad1", "pad02", "part.1", "part.2", "part.10"]);
    }

    #[test]
    fn a_folder_of_pads_is_walked_and_a_table_of_wells_split() {
        let dir = tempfile::tempdir().unwrap(); // ok: test
        let pad = dir.path().join("pad1");
        std::fs::create_dir(&pad).unwrap(); // ok: test
        std::fs::write(pad.join("A-1.csv"), "md,inc,azi\n0,0,0\n100,1,10\n").unwrap(); // ok: test
        std::fs::write(
            dir.path().join("wells.csv"),
            "well,md,inc,azi\nB-1,0,0,0\nB-2,0,0,0\nB-1,100,2,20\nB-2,100,3,30\n",
        )
        .unwrap(); // ok: test
        std::fs::write(dir.path().join("notes.txt"), "not a survey").unwrap(); // ok: test
        std::fs::write(dir.path().join("broken.csv"), "md,inc\n0,0\n").unwrap(); // ok: test
        let listing = read_field(dir.path()).unwrap(); // ok: test
        let names: Vec<&str> = listing.wells.iter().map(|w| w.name.as_str()).collect();
        assert_eq!(names, ["A-1", "B-1", "B-2"]);
        assert_eq!(listing.wells[1].survey.md, [0.0, 100.0]);
        assert_eq!(listing.wells[2].survey.azi, [0.0, 30.0]);
        assert_eq!(listing.not_surveys, [dir.path().join("notes.txt")]);
        assert_eq!(listing.unreadable.len(), 1);
        assert!(listing.unreadable[0].to_string().contains("broken.csv"));
    }
}
