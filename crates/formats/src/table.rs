//! Tables of named columns: what every command writes and what `check` reads back, and the
//! table formats named by a file's extension. No maths here: the numbers come from the
//! library crates.

use std::path::Path;

use crate::error::{FormatError, Result};

/// One column's values.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Numbers, all present.
    F64(Vec<f64>),
    /// A number that may be missing (written empty / null).
    OptF64(Vec<Option<f64>>),
    /// Counts.
    U32(Vec<u32>),
    /// Text.
    Str(Vec<String>),
}

impl Values {
    /// Rows.
    pub fn len(&self) -> usize {
        match self {
            Values::F64(v) => v.len(),
            Values::OptF64(v) => v.len(),
            Values::U32(v) => v.len(),
            Values::Str(v) => v.len(),
        }
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column as numbers (missing = NaN), or None for text.
    pub fn as_f64(&self) -> Option<Vec<f64>> {
        match self {
            Values::F64(v) => Some(v.clone()),
            Values::OptF64(v) => Some(v.iter().map(|x| x.unwrap_or(f64::NAN)).collect()),
            Values::U32(v) => Some(v.iter().map(|x| f64::from(*x)).collect()),
            Values::Str(_) => None,
        }
    }

    /// Every row as text, as CSV writes it.
    pub fn as_strings(&self) -> Vec<String> {
        (0..self.len()).map(|i| self.text(i, None)).collect()
    }

    /// The number at row `i`, if there is a finite one (text columns have none).
    pub fn number(&self, i: usize) -> Option<f64> {
        let v = match self {
            Values::F64(v) => v.get(i).copied(),
            Values::OptF64(v) => v.get(i).copied().flatten(),
            Values::U32(v) => v.get(i).map(|x| f64::from(*x)),
            Values::Str(_) => None,
        };
        v.filter(|x| x.is_finite())
    }

    /// The value of row `i` as CSV text: shortest round-trip form, or `precision` decimals.
    pub(crate) fn text(&self, i: usize, precision: Option<usize>) -> String {
        let number = |x: f64| match precision {
            _ if !x.is_finite() => {
                if x.is_nan() {
                    "NaN".to_string()
                } else {
                    x.to_string()
                }
            }
            Some(p) => {
                let text = format!("{x:.p$}");
                // A small negative rounds to "-0.000": a sign that says nothing.
                match text.strip_prefix('-') {
                    Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
                    _ => text,
                }
            }
            None => crate::shortest::shortest(x),
        };
        match self {
            Values::F64(v) => number(v[i]),
            Values::OptF64(v) => v[i].map(number).unwrap_or_default(),
            Values::U32(v) => v[i].to_string(),
            Values::Str(v) => v[i].clone(),
        }
    }
}

/// Named columns of equal length, and key-value metadata for Parquet.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// The columns in output order, each with its name.
    pub columns: Vec<(String, Values)>,
    /// Key-value metadata: the run's settings (Parquet key-value metadata, LAS `~Parameter`, WITSML elements).
    pub metadata: Vec<(String, String)>,
    /// Columns that only a format with a place for them writes (WITSML's `rawData`: the
    /// raw sensor means `gx .. bz` of `process`); not columns of the CSV, JSON or Parquet
    /// contract.
    pub extra: Vec<(String, Values)>,
}

/// Output formats, from the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableFormat {
    /// Comma-separated values with a header row.
    Csv,
    /// A JSON list of records.
    Json,
    /// Apache Parquet.
    Parquet,
    /// WITSML 1.4.1.1 (`.xml`): a `trajectorys` document.
    Witsml,
    /// LAS 2.0 (`.las`), written only.
    Las,
}

impl TableFormat {
    /// The format a file's extension names (any case; `.pq` is Parquet).
    pub fn from_path(path: &Path) -> Result<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("csv") => Ok(TableFormat::Csv),
            Some("json") => Ok(TableFormat::Json),
            Some("parquet") | Some("pq") => Ok(TableFormat::Parquet),
            Some("xml") => Ok(TableFormat::Witsml),
            Some("las") => Ok(TableFormat::Las),
            _ => Err(FormatError::invalid(
                path,
                "unknown output format (use a .csv, .json, .parquet, .xml (WITSML) or .las file name, or - for CSV on standard output)",
            )),
        }
    }
}

impl Table {
    /// Appends a column.
    pub fn push(&mut self, name: &str, values: Values) {
        self.columns.push((name.to_string(), values));
    }

    /// Rows (the length of the first column).
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, |(_, v)| v.len())
    }

    /// The metadata value of `key`.
    pub fn meta(&self, key: &str) -> Option<&str> {
        self.metadata
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The rows `rows` of every column (and of the extra columns), in that order, with the
    /// same metadata: one well of a table of wells.
    pub fn select_rows(&self, rows: &[usize]) -> Table {
        let pick = |(name, values): &(String, Values)| {
            let values = match values {
                Values::F64(v) => Values::F64(rows.iter().map(|&i| v[i]).collect()),
                Values::OptF64(v) => Values::OptF64(rows.iter().map(|&i| v[i]).collect()),
                Values::U32(v) => Values::U32(rows.iter().map(|&i| v[i]).collect()),
                Values::Str(v) => Values::Str(rows.iter().map(|&i| v[i].clone()).collect()),
            };
            (name.clone(), values)
        };
        Table {
            columns: self.columns.iter().map(pick).collect(),
            metadata: self.metadata.clone(),
            extra: self.extra.iter().map(pick).collect(),
        }
    }

    /// The column named `name`, in any case.
    pub fn column(&self, name: &str) -> Option<&Values> {
        self.columns
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name))
            .map(|(_, v)| v)
    }
}
