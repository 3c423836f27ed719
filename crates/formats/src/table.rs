//! Tables of named columns: what every command writes (CSV, JSON, Parquet) and what
//! `check` reads back. No maths here: the numbers come from the library crates.

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

use boresight_reader::delimited::Delimited;

use crate::error::{FormatError, Result};

/// One column's values.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    F64(Vec<f64>),
    /// A number that may be missing (written empty / null).
    OptF64(Vec<Option<f64>>),
    U32(Vec<u32>),
    Str(Vec<String>),
}

impl Values {
    pub fn len(&self) -> usize {
        match self {
            Values::F64(v) => v.len(),
            Values::OptF64(v) => v.len(),
            Values::U32(v) => v.len(),
            Values::Str(v) => v.len(),
        }
    }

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
    fn text(&self, i: usize, precision: Option<usize>) -> String {
        let number = |x: f64| match precision {
            _ if !x.is_finite() => {
                if x.is_nan() {
                    "NaN".to_string()
                } else {
                    x.to_string()
                }
            }
            Some(p) => format!("{x:.p$}"),
            None => ryu::Buffer::new().format_finite(x).to_string(),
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
    pub columns: Vec<(String, Values)>,
    pub metadata: Vec<(String, String)>,
    /// Columns that only a format with a place for them writes (WITSML's `rawData`: the
    /// raw sensor means `gx .. bz` of `process`); not columns of the CSV, JSON or Parquet
    /// contract.
    pub extra: Vec<(String, Values)>,
}

/// Output formats, from the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Csv,
    Json,
    Parquet,
    /// WITSML 1.4.1.1 (`.xml`): a `trajectorys` document.
    Witsml,
    /// LAS 2.0 (`.las`), written only.
    Las,
}

impl Format {
    pub fn from_path(path: &Path) -> Result<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("csv") => Ok(Format::Csv),
            Some("json") => Ok(Format::Json),
            Some("parquet") | Some("pq") => Ok(Format::Parquet),
            Some("xml") => Ok(Format::Witsml),
            Some("las") => Ok(Format::Las),
            _ => Err(FormatError::invalid(
                path,
                "unknown output format (use a .csv, .json, .parquet, .xml (WITSML) or .las file name, or - for CSV on standard output)",
            )),
        }
    }
}

impl Table {
    pub fn push(&mut self, name: &str, values: Values) {
        self.columns.push((name.to_string(), values));
    }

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

    pub fn column(&self, name: &str) -> Option<&Values> {
        self.columns
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name))
            .map(|(_, v)| v)
    }

    /// CSV with a header; numbers at full precision unless `precision` says otherwise.
    pub fn write_csv(&self, out: &mut dyn Write, precision: Option<usize>) -> std::io::Result<()> {
        let mut line = String::with_capacity(256);
        let names: Vec<&str> = self.columns.iter().map(|(n, _)| n.as_str()).collect();
        writeln!(out, "{}", names.join(","))?;
        for i in 0..self.rows() {
            line.clear();
            for (k, (_, values)) in self.columns.iter().enumerate() {
                if k > 0 {
                    line.push(',');
                }
                match values {
                    Values::F64(v) if precision.is_none() && v[i].is_finite() => {
                        line.push_str(ryu::Buffer::new().format_finite(v[i]));
                    }
                    Values::Str(v) => push_csv_text(&mut line, &v[i]),
                    _ => line.push_str(&values.text(i, precision)),
                }
            }
            line.push('\n');
            out.write_all(line.as_bytes())?;
        }
        Ok(())
    }

    /// A JSON list of records; a missing or non-finite number is `null`.
    pub fn write_json(&self, out: &mut dyn Write, precision: Option<usize>) -> std::io::Result<()> {
        let mut line = String::with_capacity(256);
        out.write_all(b"[")?;
        for i in 0..self.rows() {
            line.clear();
            line.push_str(if i == 0 { "\n  {" } else { ",\n  {" });
            for (k, (name, values)) in self.columns.iter().enumerate() {
                if k > 0 {
                    line.push_str(", ");
                }
                let _ = write!(line, "{}: ", json_string(name));
                let number = |x: Option<f64>| match x {
                    Some(x) if x.is_finite() => match precision {
                        Some(p) => format!("{x:.p$}"),
                        None => ryu::Buffer::new().format_finite(x).to_string(),
                    },
                    _ => "null".to_string(),
                };
                match values {
                    Values::F64(v) => line.push_str(&number(Some(v[i]))),
                    Values::OptF64(v) => line.push_str(&number(v[i])),
                    Values::U32(v) => {
                        let _ = write!(line, "{}", v[i]);
                    }
                    Values::Str(v) => line.push_str(&json_string(&v[i])),
                }
            }
            line.push('}');
            out.write_all(line.as_bytes())?;
        }
        out.write_all(if self.rows() == 0 { b"]\n" } else { b"\n]\n" })?;
        Ok(())
    }
}

fn push_csv_text(line: &mut String, text: &str) {
    if text.contains([',', '"', '\n', '\r']) {
        line.push('"');
        line.push_str(&text.replace('"', "\"\""));
        line.push('"');
    } else {
        line.push_str(text);
    }
}

fn json_string(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".to_string())
}

/// Reads a table written by this tool or by a user: CSV, JSON (a list of records) or
/// Parquet, by extension. CSV columns that all parse as numbers (empty = missing) are
/// numbers, the others text.
pub fn read_table(path: &Path) -> Result<Table> {
    let format = table_format(path)?;
    let bytes = std::fs::read(path).map_err(|e| FormatError::io(path, e))?;
    parse_table(path, format, bytes)
}

/// The table held in `bytes`, in the format that `path`'s extension names (`path` names
/// it in errors). No I/O: what the fuzz targets call.
pub fn table_from_bytes(path: &Path, bytes: Vec<u8>) -> Result<Table> {
    parse_table(path, table_format(path)?, bytes)
}

fn table_format(path: &Path) -> Result<Format> {
    Format::from_path(path).map_err(|_| {
        FormatError::invalid(
            path,
            "cannot read: unknown format (a .csv, .json, .parquet or .xml (WITSML) file)",
        )
    })
}

fn parse_table(path: &Path, format: Format, bytes: Vec<u8>) -> Result<Table> {
    match format {
        Format::Csv => csv_table(path, &bytes),
        Format::Json => json_table(path, &bytes),
        Format::Parquet => crate::parquet_table::read_table(path, bytes),
        Format::Witsml => crate::witsml::witsml_table(path, &bytes),
        Format::Las => Err(FormatError::invalid(
            path,
            "LAS files are written, not read (a .csv, .json, .parquet or .xml (WITSML) file)",
        )),
    }
}

/// The cells of a CSV text, each column typed as numbers when every cell reads as one.
pub fn csv_table(path: &Path, bytes: &[u8]) -> Result<Table> {
    let text = |e| FormatError::text(path, e);
    let Some(reader) = Delimited::new(bytes).map_err(text)? else {
        return Err(FormatError::invalid(path, "empty file (no header)"));
    };
    let names = reader.names().to_vec();
    let mut cells: Vec<Vec<String>> = vec![Vec::new(); names.len()];
    reader
        .for_each_row(&mut |row| {
            for (k, cell) in cells.iter_mut().enumerate() {
                cell.push(row.text(k)?.to_string());
            }
            Ok(())
        })
        .map_err(text)?;
    let mut table = Table::default();
    for (name, column) in names.into_iter().zip(cells) {
        let numbers: Option<Vec<Option<f64>>> = column
            .iter()
            .map(|c| {
                if c.is_empty() {
                    Some(None)
                } else {
                    c.parse().ok().map(Some)
                }
            })
            .collect();
        let values = match numbers {
            Some(v) if v.iter().all(Option::is_some) => {
                Values::F64(v.into_iter().flatten().collect())
            }
            Some(v) if v.iter().any(Option::is_some) => Values::OptF64(v),
            _ => Values::Str(column),
        };
        table.push(&name, values);
    }
    Ok(table)
}

/// A JSON table: a list of records, one object per row.
fn json_table(path: &Path, bytes: &[u8]) -> Result<Table> {
    let records: Vec<serde_json::Map<String, serde_json::Value>> = serde_json::from_slice(bytes)
        .map_err(|e| {
            FormatError::invalid(
                path,
                format!("line {}, column {}: {e}", e.line(), e.column()),
            )
        })?;
    let mut table = Table::default();
    let Some(first) = records.first() else {
        return Ok(table);
    };
    for name in first.keys() {
        let cells: Vec<&serde_json::Value> = records
            .iter()
            .map(|r| r.get(name).unwrap_or(&serde_json::Value::Null))
            .collect();
        let values = if cells.iter().all(|c| c.is_number() || c.is_null()) {
            Values::OptF64(cells.iter().map(|c| c.as_f64()).collect())
        } else {
            Values::Str(
                cells
                    .iter()
                    .map(|c| c.as_str().map_or_else(|| c.to_string(), str::to_string))
                    .collect(),
            )
        };
        table.push(name, values);
    }
    Ok(table)
}
