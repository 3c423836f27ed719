use std::io::Cursor;
use std::path::{Path, PathBuf};

use boresight_formats::log_writer::{LogFormat, LogWriter, McapOptions};
use boresight_reader::Sample;
use boresight_reader::{Log, ReadError, ReadOptions, ReadReport};

/// `n` samples at 100 Hz: a slowly turning tool, depth every sample (written every
/// `slow_every`), temperature rising.
pub fn samples(n: usize) -> Vec<Sample> {
    (0..n)
        .map(|i| {
            let t = i as f64 * 0.01;
            Sample {
                t_ns: 1_000_000_000 + i as i64 * 10_000_000,
                accel: [0.1 * (t * 0.3).sin(), 0.2 * (t * 0.2).cos(), 0.97],
                mag: [20_000.0 + 10.0 * t, -3_000.0 + t.sin(), 44_000.5],
                md: Some(100.0 + 0.5 * t),
                temp: Some(40.0 + 0.01 * t),
            }
        })
        .collect()
}

pub fn write_log(
    samples: &[Sample],
    format: LogFormat,
    options: &McapOptions,
    slow_every: u64,
) -> Vec<u8> {
    let mut w = LogWriter::new(
        Cursor::new(Vec::new()),
        format,
        options,
        true,
        true,
        slow_every,
    )
    .expect("writer");
    for s in samples {
        w.write(s).expect("write");
    }
    w.finish().expect("finish").into_inner()
}

pub struct Dir(pub tempfile::TempDir);

impl Dir {
    pub fn new() -> Dir {
        Dir(tempfile::tempdir().expect("tempdir"))
    }
    pub fn file(&self, name: &str, bytes: &[u8]) -> PathBuf {
        let p = self.0.path().join(name);
        std::fs::write(&p, bytes).expect("write");
        p
    }
}

pub fn read(path: &Path, opts: &ReadOptions) -> Result<(Vec<Sample>, ReadReport), ReadError> {
    let log = Log::open(path)?;
    let mut out = Vec::new();
    let report = log.read(opts, &mut |s| out.push(s))?;
    Ok((out, report))
}
