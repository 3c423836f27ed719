//! CSV probe logs (interface.md, "Raw probe logs: CSV"): one row per sample, read in place
//! from the memory map, one pass, every field parsed by fast-float.

use std::path::Path;

use boresight_solver::{Sample, Vector3};

use crate::ReadError;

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
    /// The 1-based line of the header.
    pub header_line: usize,
    /// Byte offset of the first data line.
    body: usize,
}

impl CsvLayout {
    pub fn has_depth(&self) -> bool {
        self.md.is_some()
    }

    pub fn has_temperature(&self) -> bool {
        self.temp.is_some()
    }
}

fn line_at(bytes: &[u8], pos: usize) -> (&[u8], usize) {
    let rest = &bytes[pos..];
    let (line, next) = match memchr::memchr(b'\n', rest) {
        Some(i) => (&rest[..i], pos + i + 1),
        None => (rest, bytes.len()),
    };
    (line.strip_suffix(b"\r").unwrap_or(line), next)
}

/// Finds the header (after `#` comment lines) and the columns.
pub fn layout(path: &Path, bytes: &[u8]) -> Result<CsvLayout, ReadError> {
    let mut pos = 0;
    let mut line_no = 0;
    let header = loop {
        if pos >= bytes.len() {
            return Err(ReadError::Csv {
                path: path.to_path_buf(),
                line: line_no.max(1),
                column: None,
                message: "no header line".into(),
            });
        }
        let (line, next) = line_at(bytes, pos);
        line_no += 1;
        pos = next;
        if !line.trim_ascii().is_empty() && line[0] != b'#' {
            break line;
        }
    };
    let bad = |message: String| ReadError::Csv {
        path: path.to_path_buf(),
        line: line_no,
        column: None,
        message,
    };
    let header = std::str::from_utf8(header).map_err(|_| bad("the header is not UTF-8".into()))?;
    let names: Vec<String> = header.split(',').map(|s| s.trim().to_string()).collect();
    let find = |n: &str| names.iter().position(|h| h.eq_ignore_ascii_case(n));
    let need = |n: &str| {
        find(n).ok_or_else(|| {
            bad(format!(
                "no column '{n}' (the header has: {})",
                names.join(", ")
            ))
        })
    };
    let time = match (find("time_s"), find("timestamp_ns")) {
        (Some(i), _) => (i, false),
        (None, Some(i)) => (i, true),
        (None, None) => {
            return Err(bad(format!(
                "no column 'time_s' or 'timestamp_ns' (the header has: {})",
                names.join(", ")
            )));
        }
    };
    Ok(CsvLayout {
        time,
        accel: [need("gx")?, need("gy")?, need("gz")?],
        mag: [need("bx")?, need("by")?, need("bz")?],
        md: find("md_m"),
        temp: find("temp_c"),
        names,
        header_line: line_no,
        body: pos,
    })
}

/// Reads every row as a sample; `accel_to_g` scales the accelerometer columns.
/// Returns the number of rows.
pub fn read(
    path: &Path,
    bytes: &[u8],
    layout: &CsvLayout,
    accel_to_g: f64,
    release: &dyn Fn(usize, usize),
    sink: &mut dyn FnMut(Sample, usize),
) -> Result<u64, ReadError> {
    let mut released = 0;
    let width = layout.names.len();
    let mut fields: Vec<&[u8]> = Vec::with_capacity(width);
    let mut pos = layout.body;
    let mut line_no = layout.header_line;
    let mut rows = 0;
    while pos < bytes.len() {
        let (line, next) = line_at(bytes, pos);
        if pos - released > 16 << 20 {
            release(released, pos);
            released = pos;
        }
        pos = next;
        line_no += 1;
        if line.is_empty() || line[0] == b'#' {
            continue;
        }
        fields.clear();
        fields.extend(line.split(|b| *b == b','));
        let error = |column: Option<usize>, message: String| ReadError::Csv {
            path: path.to_path_buf(),
            line: line_no,
            column: column.map(|c| layout.names[c].clone()),
            message,
        };
        if fields.len() < width {
            return Err(error(
                None,
                format!("{} fields where the header has {width}", fields.len()),
            ));
        }
        let number = |i: usize| -> Result<f64, ReadError> {
            let cell = fields[i].trim_ascii();
            match fast_float2::parse::<f64, _>(cell) {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(error(
                    Some(i),
                    format!("'{}' is not a finite number", String::from_utf8_lossy(cell)),
                )),
            }
        };
        let optional = |i: Option<usize>| -> Result<Option<f64>, ReadError> {
            match i {
                Some(i) if !fields[i].trim_ascii().is_empty() => number(i).map(Some),
                _ => Ok(None),
            }
        };
        let (ti, ns) = layout.time;
        let t_ns = if ns {
            let cell = fields[ti].trim_ascii();
            std::str::from_utf8(cell)
                .ok()
                .and_then(|s| s.parse::<i64>().ok())
                .ok_or_else(|| {
                    error(
                        Some(ti),
                        format!(
                            "'{}' is not a whole number of ns",
                            String::from_utf8_lossy(cell)
                        ),
                    )
                })?
        } else {
            let s = number(ti)?;
            (s * 1e9).round() as i64
        };
        let [ax, ay, az] = layout.accel;
        let [mx, my, mz] = layout.mag;
        let sample = Sample {
            t_ns,
            accel: Vector3::new(number(ax)?, number(ay)?, number(az)?) * accel_to_g,
            mag: Vector3::new(number(mx)?, number(my)?, number(mz)?),
            md: optional(layout.md)?,
            temp: optional(layout.temp)?,
        };
        sink(sample, line_no);
        rows += 1;
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_all(text: &str) -> Result<Vec<Sample>, ReadError> {
        let p = Path::new("log.csv");
        let l = layout(p, text.as_bytes())?;
        let mut out = Vec::new();
        read(p, text.as_bytes(), &l, 1.0, &|_, _| {}, &mut |s, _| {
            out.push(s)
        })?;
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
