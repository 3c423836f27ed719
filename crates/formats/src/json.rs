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
                        None => crate::shortest::shortest(x),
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

/// One record with its members in the file's order (serde_json's map would sort them).
struct Record(Vec<(String, serde_json::Value)>);

impl<'de> serde::Deserialize<'de> for Record {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Members;
        impl<'de> serde::de::Visitor<'de> for Members {
            type Value = Record;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a record (an object of column names and values)")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<Record, A::Error> {
                let mut members = Vec::with_capacity(map.size_hint().unwrap_or(0).min(256));
                while let Some(member) = map.next_entry()? {
                    members.push(member);
                }
                Ok(Record(members))
            }
        }
        deserializer.deserialize_map(Members)
    }
}

/// A JSON table: a list of records, one object per row. The columns are every name that
/// any record has, in the order they first appear; a record without one has it missing.
pub(crate) fn json_table(path: &Path, bytes: &[u8]) -> Result<Table> {
    let records: Vec<Record> = serde_json::from_slice(bytes).map_err(|e| {
        FormatError::invalid(
            path,
            format!("line {}, column {}: {e}", e.line(), e.column()),
        )
    })?;
    let mut names: Vec<&str> = Vec::new();
    let mut index = std::collections::HashMap::new();
    for record in &records {
        for (name, _) in &record.0 {
            index.entry(name.as_str()).or_insert_with(|| {
                names.push(name.as_str());
                names.len() - 1
            });
        }
    }
    let null = serde_json::Value::Null;
    let mut cells: Vec<Vec<&serde_json::Value>> = vec![vec![&null; records.len()]; names.len()];
    for (row, record) in records.iter().enumerate() {
        for (name, value) in &record.0 {
            cells[index[name.as_str()]][row] = value;
        }
    }
    let mut table = Table::default();
    for (name, cells) in names.iter().zip(cells) {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_keep_the_files_order_and_every_records_names() {
        let text =
            br#"[{"md": 0, "inc": 1, "azi": 2}, {"md": 30, "inc": 3, "azi": 4, "tvd": 29.9}]"#;
        let t = json_table(Path::new("s.json"), text).expect("table"); // ok: test
        let names: Vec<&str> = t.columns.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["md", "inc", "azi", "tvd"]);
        assert_eq!(
            t.column("tvd"),
            Some(&Values::OptF64(vec![None, Some(29.9)]))
        );
    }
}
