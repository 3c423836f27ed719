//! CSV tables: written with a header and numbers in the shortest form that reads back to
//! the same f64; read through the project's one delimited-text reader, each column typed as
//! numbers when every cell reads as one.

use std::io::Write;
use std::path::Path;

use boresight_reader::delimited::Delimited;
use rayon::prelude::*;

use crate::column_units::{TextOptions, column_unit};
use crate::error::{FormatError, Result};
use crate::table::{Table, Values};

impl Table {
    /// CSV with a header; numbers at full precision unless `precision` says otherwise.
    pub fn write_csv(&self, out: &mut dyn Write, precision: Option<usize>) -> std::io::Result<()> {
        self.write_csv_with(
            out,
            &TextOptions {
                precision,
                units_row: false,
            },
        )
    }

    /// CSV as [`Table::write_csv`], with a units row under the header when `options` ask
    /// for one (the length unit from the `units` metadata, metres when it has none).
    pub fn write_csv_with(
        &self,
        out: &mut dyn Write,
        options: &TextOptions,
    ) -> std::io::Result<()> {
        let precision = options.precision;
        let names: Vec<&str> = self.columns.iter().map(|(n, _)| n.as_str()).collect();
        writeln!(out, "{}", names.join(","))?;
        if options.units_row {
            let feet = self.meta("units") == Some("ft");
            let units: Vec<&str> = names.iter().map(|n| column_unit(n, feet)).collect();
            writeln!(out, "{}", units.join(","))?;
        }
        // Rows are formatted in parallel, a few blocks at a time, and written in order:
        // shortest-form numbers are most of a large table's time (26 columns × 100 k rows
        // of an error-model trajectory), and a wave of blocks bounds the text held at once.
        let rows = self.rows();
        let mut start = 0;
        while start < rows {
            let wave: Vec<std::ops::Range<usize>> = (0..WAVE)
                .map(|b| start + b * BLOCK_ROWS)
                .take_while(|&from| from < rows)
                .map(|from| from..(from + BLOCK_ROWS).min(rows))
                .collect();
            let texts: Vec<String> = wave
                .par_iter()
                .map(|range| {
                    let mut text = String::with_capacity(range.len() * 16 * self.columns.len());
                    for i in range.clone() {
                        self.push_csv_row(&mut text, i, precision);
                    }
                    text
                })
                .collect();
            for text in &texts {
                out.write_all(text.as_bytes())?;
            }
            start = wave.last().map_or(rows, |r| r.end);
        }
        Ok(())
    }

    /// Row `i` as a CSV line, its newline included.
    fn push_csv_row(&self, line: &mut String, i: usize, precision: Option<usize>) {
        for (k, (_, values)) in self.columns.iter().enumerate() {
            if k > 0 {
                line.push(',');
            }
            match values {
                Values::F64(v) if precision.is_none() && v[i].is_finite() => {
                    crate::shortest::push_shortest(line, v[i]);
                }
                Values::Str(v) => push_csv_text(line, &v[i]),
                _ => line.push_str(&values.text(i, precision)),
            }
        }
        line.push('\n');
    }
}

/// Rows formatted by one task, and tasks in one wave (see `write_csv_with`).
const BLOCK_ROWS: usize = 4096;
const WAVE: usize = 4;

fn push_csv_text(line: &mut String, text: &str) {
    if text.contains([',', '"', '\n', '\r']) {
        line.push('"');
        line.push_str(&text.replace('"', "\"\""));
        line.push('"');
    } else {
        line.push_str(text);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows formatted in parallel blocks come out in order, each once, over several waves
    /// and a ragged last block.
    #[test]
    fn rows_of_many_blocks_are_written_in_order() {
        let rows = 2 * WAVE * BLOCK_ROWS + 17;
        let mut table = Table::default();
        table.push("i", Values::F64((0..rows).map(|i| i as f64).collect()));
        table.push(
            "name",
            Values::Str((0..rows).map(|i| format!("w{i}")).collect()),
        );
        let mut out = Vec::new();
        table.write_csv(&mut out, None).expect("write"); // ok: test
        let text = String::from_utf8(out).expect("utf-8"); // ok: test
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), rows + 1);
        assert_eq!(lines[0], "i,name");
        for (i, line) in lines[1..].iter().enumerate() {
            assert_eq!(*line, format!("{}.0,w{i}", i), "row {i}");
        }
    }
}
