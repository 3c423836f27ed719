//! CSV probe logs (docs/reference/formats.md#probe-logs-process-inspect-calibrate): one row per sample, read in place
//! from the memory map in one pass, through the project's one delimited-text reader
//! ([`crate::delimited`]), every number parsed by fast-float.

use std::path::Path;

use boresight_types::Sample;

use crate::ReadError;
use crate::delimited::{Delimited, DelimitedError};

/// Where each column is.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvLayout {
    pub names: Vec<String>,
    /// (index, true when the column is `timestamp_ns`, false for `time_s`).
    time: (usize, bool),
    accel: [usize; 3],
    mag: [usize; 3],
    md: Option<usize>,
    temp: Option<usize>,
}

impl CsvLayout {
    pub fn has_depth(&self) -> bool {
        self.md.is_some()
    }

    pub fn has_temperature(&self) -> bool {
        self.temp.is_some()
    }
}

fn csv_error(path: &Path, e: DelimitedError) -> ReadError {
    ReadError::Csv {
        path: path.to_path_buf(),
        line: e.line,
        column: e.column,
        message: e.message,
    }
}

/// Reads the header (after `#` comment lines) and finds the columns.
pub fn layout<'a>(path: &Path, bytes: &'a [u8]) -> Result<(Delimited<'a>, CsvLayout), ReadError> {
    let table = Delimited::new(bytes)
        .map_err(|e| csv_error(path, e))?
        .ok_or_else(|| ReadError::Csv {
            path: path.to_path_buf(),
            line: 1,
            column: None,
            message: "no header line".into(),
        })?;
    let bad = |message: String| ReadError::Csv {
        path: path.to_path_buf(),
        line: table.header_line(),
        column: None,
        message,
    };
    let names = table.names().to_vec();
    let need = |n: &str| {
        table.find(n).ok_or_else(|| {
            bad(format!(
                "no column '{n}' (the header has: {})",
                names.join(", ")
            ))
        })
    };
    let time = match (table.find("time_s"), table.find("timestamp_ns")) {
        (Some(i), _) => (i, false),
        (None, Some(i)) => (i, true),
        (None, None) => {
            return Err(bad(format!(
                "no column 'time_s' or 'timestamp_ns' (the header has: {})",
                names.join(", ")
            )));
        }
    };
    let layout = CsvLayout {
        time,
        accel: [need("gx")?, need("gy")?, need("gz")?],
        mag: [need("bx")?, need("by")?, need("bz")?],
        md: table.find("md_m"),
        temp: table.find("temp_c"),
        names,
    };
    Ok((table, layout))
}

/// The times of the first and last rows, ns, read without walking the file (the first
/// data row, and the last line from the end): what a progress bar measures against.
/// `None` when either does not read as a time.
pub fn time_span(path: &Path, bytes: &[u8]) -> Option<(i64, i64)> {
    let (table, layout) = layout(path, bytes).ok()?;
    let (ti, ns) = layout.time;
    let parse = |cell: &[u8]| -> Option<i64> {
        let text = std::str::from_utf8(cell).ok()?.trim();
        if ns {
            text.parse().ok()
        } else {
            let s: f64 = text.parse().ok()?;
            (s.is_finite() && s.abs() < 9.2e9).then(|| (s * 1e9).round() as i64)
        }
    };
    let mut first = None;
    let _ = table.for_each_row(&mut |row| {
        first = parse(row.cell(ti));
        Err(row.error(None, "first row read"))
    });
    let last_line = bytes
        .split(|b| *b == b'\n')
        .rev()
        .map(|l| l.strip_suffix(b"\r").unwrap_or(l))
        .find(|l| !l.trim_ascii().is_empty())?;
    let last = parse(last_line.split(|b| *b == table.separator()).nth(ti)?)?;
    Some((first?, last))
}

/// Reads every row as a sample; `accel_to_g` scales the accelerometer columns. Returns the
/// number of rows.
pub fn read(
    path: &Path,
    table: &Delimited<'_>,
    layout: &CsvLayout,
    accel_to_g: f64,
    sink: &mut dyn FnMut(Sample, usize),
) -> Result<u64, ReadError> {
    let mut rows = 0;
    table
        .for_each_row(&mut |row| {
            let (ti, ns) = layout.time;
            let t_ns = if ns {
                let cell = row.cell(ti);
                std::str::from_utf8(cell)
                    .ok()
                    .and_then(|s| s.parse::<i64>().ok())
                    .ok_or_else(|| {
                        row.error(
                            Some(ti),
                            format!(
                                "'{}' is not a whole number of ns",
                                String::from_utf8_lossy(cell)
                            ),
                        )
                    })?
            } else {
                (row.number(ti)? * 1e9).round() as i64
            };
            let [ax, ay, az] = layout.accel;
            let [mx, my, mz] = layout.mag;
            let optional = |i: Option<usize>| i.map_or(Ok(None), |i| row.optional_number(i));
            let sample = Sample {
                t_ns,
                accel: [
                    row.number(ax)? * accel_to_g,
                    row.number(ay)? * accel_to_g,
                    row.number(az)? * accel_to_g,
                ],
                mag: [row.number(mx)?, row.number(my)?, row.number(mz)?],
                md: optional(layout.md)?,
                temp: optional(layout.temp)?,
            };
            sink(sample, row.line());
            rows += 1;
            Ok(())
        })
        .map_err(|e| csv_error(path, e))?;
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_all(text: &str) -> Result<Vec<Sample>, ReadError> {
        let p = Path::new("log.csv");
        let (table, l) = layout(p, text.as_bytes())?;
        let mut out = Vec::new();
        read(p, &table, &l, 1.0, &mut |s, _| out.push(s))?;
        Ok(out)
    }

    #[test]
    fn reads_rows_and_optional_columns() {
        let s = read_all("# probe 7\ntime_s,gx,gy,gz,bx,by,bz,md_m,temp_c\n0.5,0,0,1,20000,0,40000,100.25,\n1.0,0,0.1,1,20000,1,40000,100.5,40\n")
            .expect("valid"); // ok: test
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].t_ns, 500_000_000);
        assert_eq!(s[0].md, Some(100.25));
        assert_eq!(s[0].temp, None);
        assert_eq!(s[1].temp, Some(40.0));
        let s = read_all("timestamp_ns,gx,gy,gz,bx,by,bz\n1700000000123456789,0,0,1,1,2,3\n")
            .expect("ns"); // ok: test
        assert_eq!(s[0].t_ns, 1_700_000_000_123_456_789);
        assert_eq!(s[0].md, None);
    }

    #[test]
    fn names_the_line_and_column() {
        let e =
            read_all("time_s,gx,gy,gz,bx,by,bz\n0,0,0,1,1,2,3\n1,0,0,1,1,x,3\n").expect_err("bad");
        assert_eq!(
            e.to_string(),
            "log.csv: line 3, column 'by': 'x' is not a finite number"
        );
        let e = read_all("time_s,gx,gy,gz,bx,by,bz\n0,0,0,1,1,2\n").expect_err("short");
        assert_eq!(
            e.to_string(),
            "log.csv: line 2: 6 fields where the header has 7"
        );
        let e = read_all("time_s,gx,gy,gz,bx,by\n").expect_err("missing");
        assert!(e.to_string().contains("no column 'bz'"), "{e}");
        let e = read_all("time_s,gx,gy,gz,bx,by,bz\n0,nan,0,1,1,2,3\n").expect_err("nan");
        assert!(e.to_string().contains("column 'gx'"), "{e}");
    }
}
