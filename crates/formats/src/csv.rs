//! CSV tables: written with a header and numbers in the shortest form that reads back to
//! the same f64; read through the project's one delimited-text reader, each column typed as
//! numbers when every cell reads as one.

use std::io::Write;
use std::path::Path;

use boresight_reader::delimited::Delimited;
use rayon::prelude::*;

use crate::column_units::{TextOptions, column_unit};
use crate::error::{FormatError, Result};
use crate::shortest::SHORTEST_MAX;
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
        // Rows are formatted in parallel, a wave of blocks at a time, and written in order
        // while the next wave is formatted: shortest-form numbers are most of a large
        // table's time (26 columns × 100 k rows of an error-model trajectory), and a wave
        // bounds the text held at once. Formatting a wave and then writing it left the
        // formatting threads waiting while the main thread wrote (8 % of a 100 k-station
        // run's CPU samples).
        let blocks: Vec<std::ops::Range<usize>> = (0..self.rows())
            .step_by(BLOCK_ROWS)
            .map(|from| from..(from + BLOCK_ROWS).min(self.rows()))
            .collect();
        let mut waves = blocks.chunks(WAVE);
        let mut spare: Vec<Text> = Vec::new();
        let mut ready = match waves.next() {
            Some(wave) => self.format_wave(wave, precision, Vec::new()),
            None => return Ok(()),
        };
        for wave in waves {
            let mut next = Vec::new();
            let mut written = Ok(());
            let (next_slot, pool) = (&mut next, std::mem::take(&mut spare));
            rayon::in_place_scope(|scope| {
                scope.spawn(move |_| *next_slot = self.format_wave(wave, precision, pool));
                written = write_texts(out, &ready);
            });
            written?;
            spare.append(&mut ready);
            ready = next;
        }
        write_texts(out, &ready)
    }

    /// The CSV text of each block of `wave`, formatted in parallel, each into a buffer of
    /// `spare` where one is left (their pages already mapped).
    fn format_wave(
        &self,
        wave: &[std::ops::Range<usize>],
        precision: Option<usize>,
        mut spare: Vec<Text>,
    ) -> Vec<Text> {
        let buffers: Vec<Text> = wave
            .iter()
            .map(|_| spare.pop().unwrap_or_default())
            .collect();
        wave.par_iter()
            .zip(buffers)
            .map(|(range, mut text)| {
                text.clear();
                for i in range.clone() {
                    self.push_csv_row(&mut text, i, precision);
                }
                text
            })
            .collect()
    }

    /// Row `i` as a CSV line, its newline included.
    fn push_csv_row(&self, line: &mut Text, i: usize, precision: Option<usize>) {
        for (k, (_, values)) in self.columns.iter().enumerate() {
            if k > 0 {
                line.push_byte(b',');
            }
            match values {
                Values::F64(v) if precision.is_none() && v[i].is_finite() => {
                    line.push_shortest(v[i]);
                }
                Values::Str(v) => push_csv_text(line, &v[i]),
                _ => line.push(values.text(i, precision).as_bytes()),
            }
        }
        line.push_byte(b'\n');
    }
}

/// Writes each text of a wave, in order.
fn write_texts(out: &mut dyn Write, texts: &[Text]) -> std::io::Result<()> {
    texts.iter().try_for_each(|t| out.write_all(t.as_bytes()))
}

/// Rows formatted by one task, and tasks in one wave (see `write_csv_with`): a wave of
/// 8 k rows of 26 numbers is about 4 MB.
const BLOCK_ROWS: usize = 1024;
const WAVE: usize = 8;

/// A block's CSV text: the bytes written so far and room after them, grown as needed, so
/// that a number is put straight into place ([`crate::shortest::put_shortest`]).
#[derive(Debug, Default)]
struct Text {
    bytes: Vec<u8>,
    end: usize,
}

impl Text {
    /// Empties the text, its room kept.
    fn clear(&mut self) {
        self.end = 0;
    }

    /// What has been written.
    fn as_bytes(&self) -> &[u8] {
        &self.bytes[..self.end]
    }

    /// At least `n` bytes of room after the text.
    #[inline]
    fn room(&mut self, n: usize) -> &mut [u8] {
        if self.bytes.len() < self.end + n {
            let grown = (self.end + n).max(2 * self.bytes.len()).max(1 << 16);
            self.bytes.resize(grown, 0);
        }
        &mut self.bytes[self.end..]
    }

    fn push(&mut self, text: &[u8]) {
        self.room(text.len())[..text.len()].copy_from_slice(text);
        self.end += text.len();
    }

    #[inline]
    fn push_byte(&mut self, byte: u8) {
        self.room(1)[0] = byte;
        self.end += 1;
    }

    #[inline]
    fn push_shortest(&mut self, x: f64) {
        let n = crate::shortest::put_shortest(self.room(SHORTEST_MAX), x);
        self.end += n;
    }
}

fn push_csv_text(line: &mut Text, text: &str) {
    if text.contains([',', '"', '\n', '\r']) {
        line.push_byte(b'"');
        line.push(text.replace('"', "\"\"").as_bytes());
        line.push_byte(b'"');
    } else {
        line.push(text.as_bytes());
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

    /// A writer that takes `room` bytes and then fails.
    struct FailsAfter {
        room: usize,
    }

    impl Write for FailsAfter {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            if self.room == 0 {
                return Err(std::io::Error::other("disk full"));
            }
            let n = buf.len().min(self.room);
            self.room -= n;
            Ok(n)
        }

        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    /// A write that fails in any wave, the first or one written while the next is being
    /// formatted, is the writer's error.
    #[test]
    fn a_failed_write_is_the_error() {
        let rows = 3 * WAVE * BLOCK_ROWS;
        let mut table = Table::default();
        table.push(
            "x",
            Values::F64((0..rows).map(|i| i as f64 * 0.1).collect()),
        );
        let mut whole = Vec::new();
        table.write_csv(&mut whole, None).expect("write"); // ok: test
        for room in [0, 100, whole.len() / 2, whole.len() - 1] {
            let failed = table.write_csv(&mut FailsAfter { room }, None);
            assert_eq!(
                failed.map_err(|e| e.to_string()),
                Err("disk full".to_string()),
                "room {room}"
            );
        }
        assert!(
            table
                .write_csv(&mut FailsAfter { room: whole.len() }, None)
                .is_ok()
        );
    }

    /// Text among numbers, a missing number, non-finite ones and a number with a positive
    /// exponent come out as each cell's own text.
    #[test]
    fn a_row_of_many_kinds_of_cell() {
        let mut table = Table::default();
        for k in 0..19 {
            table.push(&format!("c{k}"), Values::F64(vec![k as f64 + 0.5, 1e16]));
        }
        table.push("name", Values::Str(vec!["a,b".into(), "c".into()]));
        table.push("opt", Values::OptF64(vec![None, Some(2.5)]));
        table.push("bad", Values::F64(vec![f64::NAN, f64::NEG_INFINITY]));
        let mut out = Vec::new();
        table.write_csv(&mut out, None).expect("write"); // ok: test
        let text = String::from_utf8(out).expect("utf-8"); // ok: test
        let lines: Vec<&str> = text.lines().collect();
        let numbers: Vec<String> = (0..19).map(|k| format!("{}", k as f64 + 0.5)).collect();
        assert_eq!(lines[1], format!("{},\"a,b\",,NaN", numbers.join(",")));
        let big = vec!["1e16"; 19].join(",");
        assert_eq!(lines[2], format!("{big},c,2.5,-inf"));
    }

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
