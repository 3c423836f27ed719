//! Tables of named columns: what every command writes (CSV, JSON, Parquet) and what
//! `check` reads back. No maths here: the numbers come from the library crates.

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

use polars::prelude::{
    Column, DataFrame, DataType, Float64Chunked, IntoColumn, KeyValueMetadata, ParquetCompression,
    ParquetReader, ParquetWriter, PlSmallStr, SerReader,
};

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
}

/// Output formats, from the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Csv,
    Json,
    Parquet,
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
            _ => Err(FormatError::invalid(
                path,
                "unknown output format (use a .csv, .json or .parquet file name, or - for CSV on standard output)",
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

    /// Parquet: f64, u32 and utf8 columns, the metadata as file key-value metadata. The f64
    /// vectors become polars' buffers as they are (no copy).
    pub fn into_parquet(self, out: &mut std::fs::File, path: &Path) -> Result<()> {
        let failed =
            |e: &dyn std::fmt::Display| FormatError::invalid(path, format!("writing parquet: {e}"));
        // Page headers and the footer go out in small pieces: buffer them.
        let mut buffered = std::io::BufWriter::with_capacity(1 << 20, out);
        if self
            .columns
            .iter()
            .all(|(_, v)| matches!(v, Values::F64(_)))
        {
            let columns: Vec<(String, Vec<f64>)> = self
                .columns
                .into_iter()
                .filter_map(|(name, values)| match values {
                    Values::F64(v) => Some((name, v)),
                    _ => None,
                })
                .collect();
            crate::parquet::write_f64_columns(&columns, &self.metadata, &mut buffered)
                .map_err(|e| failed(&e))?;
            buffered.flush().map_err(|e| failed(&e))?;
            return Ok(());
        }
        let rows = self.rows();
        let columns: Vec<Column> = self
            .columns
            .into_iter()
            .map(|(name, values)| {
                let name = PlSmallStr::from(name.as_str());
                match values {
                    Values::F64(v) => Float64Chunked::from_vec(name, v).into_column(),
                    Values::OptF64(v) => Column::new(name, v),
                    Values::U32(v) => Column::new(name, v),
                    Values::Str(v) => Column::new(name, v),
                }
            })
            .collect();
        let mut df = DataFrame::new(rows, columns).map_err(|e| failed(&e))?;
        let metadata = KeyValueMetadata::from_static(self.metadata);
        ParquetWriter::new(&mut buffered)
            .with_compression(ParquetCompression::Snappy)
            .with_key_value_metadata(Some(metadata))
            .finish(&mut df)
            .map_err(|e| failed(&e))?;
        buffered.flush().map_err(|e| failed(&e))?;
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
    let format = Format::from_path(path).map_err(|_| {
        FormatError::invalid(
            path,
            "cannot read: unknown format (a .csv, .json or .parquet file)",
        )
    })?;
    match format {
        Format::Csv => read_csv_table(path),
        Format::Json => read_json_table(path),
        Format::Parquet => read_parquet_table(path),
    }
}

/// A CSV table through the project's one delimited-text reader.
fn read_csv_table(path: &Path) -> Result<Table> {
    let bytes = std::fs::read(path).map_err(|e| FormatError::io(path, e))?;
    csv_table(path, &bytes)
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

fn read_json_table(path: &Path) -> Result<Table> {
    let text = std::fs::read_to_string(path).map_err(|e| FormatError::io(path, e))?;
    let records: Vec<serde_json::Map<String, serde_json::Value>> = serde_json::from_str(&text)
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

fn read_parquet_table(path: &Path) -> Result<Table> {
    let file = std::fs::File::open(path).map_err(|e| FormatError::io(path, e))?;
    let mut reader = ParquetReader::new(file);
    let metadata = reader
        .get_metadata()
        .map(|m| {
            m.key_value_metadata()
                .iter()
                .flatten()
                .map(|kv| (kv.key.clone(), kv.value.clone().unwrap_or_default()))
                .collect::<Vec<_>>()
        })
        .unwrap_or_default();
    let df = reader
        .finish()
        .map_err(|e| FormatError::invalid(path, format!("not a readable parquet file: {e}")))?;
    let mut table = Table {
        metadata,
        ..Table::default()
    };
    for column in df.columns() {
        let name = column.name().to_string();
        let bad = |e: polars::prelude::PolarsError| {
            FormatError::invalid(path, format!("column {name}: {e}"))
        };
        let values = if column.dtype().is_primitive_numeric() {
            let c = column.cast(&DataType::Float64).map_err(bad)?;
            Values::OptF64(c.f64().map_err(bad)?.iter().collect())
        } else {
            let c = column.cast(&DataType::String).map_err(bad)?;
            Values::Str(
                c.str()
                    .map_err(bad)?
                    .iter()
                    .map(|s| s.unwrap_or("").to_string())
                    .collect(),
            )
        };
        table.push(&name, values);
    }
    Ok(table)
}
