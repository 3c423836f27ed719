//! JSON tables: a list of records, one object per row; a missing or non-finite number is
//! `null`.

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

use crate::error::{FormatError, Result};
use crate::table::{Table, Values};

impl Table {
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

fn json_string(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".to_string())
}

/// A JSON table: a list of records, one object per row.
pub(crate) fn json_table(path: &Path, bytes: &[u8]) -> Result<Table> {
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
