//! Probe logs to time-ordered samples (docs/reference/formats.md#probe-logs-process-inspect-calibrate).
//!
//! One streaming API whatever the format: [`Log::open`] maps the file ([`Log::from_bytes`]
//! takes bytes already in memory: the reading is over a byte slice, no I/O), [`Log::read`] hands
//! every sample to a callback in time order and returns a [`ReadReport`] (channels, counts,
//! spans, warnings). Units are converted here, at the edge: ROS specific force to gravity
//! (g = −f / 9.80665), tesla to nT, m/s² to g where asked. The slower channels (depth,
//! temperature, and fluxgates at their own rate) are interpolated to the accelerometer's
//! timestamps. Memory stays flat: samples are not collected.
//!
//! Every delimited text the project reads (logs here, and the surveys, station tables and
//! golden files of `boresight-formats`) goes through one reader, [`delimited`].
//!
//! ```
//! use boresight_reader::{Log, ReadOptions};
//!
//! // A CSV log of two samples, read from memory.
//! let text = "time_s,gx,gy,gz,bx,by,bz,md_m\n0,0,0,1,20000,0,45000,100\n0.02,0,0,1,20000,0,45000,100\n";
//! let log = Log::from_bytes("two.csv", text.as_bytes().to_vec())?;
//! let mut count = 0;
//! let report = log.read(&ReadOptions::default(), &mut |s| {
//!     assert_eq!((s.accel, s.md), ([0.0, 0.0, 1.0], Some(100.0)));
//!     count += 1;
//! })?;
//! assert_eq!((count, report.samples), (2, 2));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod assemble;
pub mod cdr;
mod csv_log;
pub mod delimited;
mod error;
mod json;
mod mcap_log;
mod mcap_records;

use std::collections::VecDeque;
use std::path::{Path, PathBuf};

pub use boresight_types::Sample;

pub use assemble::{Assembler, Reading};
pub use error::ReadError;
pub use mcap_log::{ChannelInfo, Role, STANDARD_GRAVITY};

/// Choices that change how a log is read.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadOptions {
    /// The accelerometer channel's topic (default: found by schema, then `/probe/accel`).
    pub accel_topic: Option<String>,
    /// The fluxgate channel's topic (default: by schema, then `/probe/mag`).
    pub mag_topic: Option<String>,
    /// The depth channel's topic (default: `/depth`, then `/probe/depth`).
    pub depth_topic: Option<String>,
    /// The temperature channel's topic (default: by schema, then `/probe/temperature`).
    pub temp_topic: Option<String>,
    /// Factor from the log's accelerometer unit to g for JSON and CSV logs (1, or
    /// 1/9.80665 for m/s²). ROS 2 logs are always m/s² of specific force.
    pub accel_to_g: f64,
    /// Go on past a chunk whose CRC or compression is bad, with a warning.
    pub skip_corrupt: bool,
    /// How far readings may arrive out of time order and still be put back in order.
    pub reorder_window_ns: i64,
}

impl Default for ReadOptions {
    fn default() -> Self {
        Self {
            accel_topic: None,
            mag_topic: None,
            depth_topic: None,
            temp_topic: None,
            accel_to_g: 1.0,
            skip_corrupt: false,
            reorder_window_ns: 1_000_000_000,
        }
    }
}

/// Counts and times of one channel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChannelStats {
    /// Messages read.
    pub count: u64,
    /// Time of the first, ns on the log's clock.
    pub first_ns: Option<i64>,
    /// Time of the last, ns.
    pub last_ns: Option<i64>,
}

impl ChannelStats {
    /// Counts a message at time `t` (ns).
    pub fn add(&mut self, t: i64) {
        self.count += 1;
        self.first_ns = Some(self.first_ns.map_or(t, |f| f.min(t)));
        self.last_ns = Some(self.last_ns.map_or(t, |l| l.max(t)));
    }

    /// Adds another pass's counts (a chunk read in parallel).
    pub fn merge(&mut self, o: &ChannelStats) {
        self.count += o.count;
        for t in [o.first_ns, o.last_ns].into_iter().flatten() {
            self.first_ns = Some(self.first_ns.map_or(t, |f| f.min(t)));
            self.last_ns = Some(self.last_ns.map_or(t, |l| l.max(t)));
        }
    }

    /// Messages per second over the channel's span.
    pub fn rate_hz(&self) -> Option<f64> {
        match (self.first_ns, self.last_ns) {
            (Some(a), Some(b)) if b > a && self.count > 1 => {
                Some((self.count - 1) as f64 / ((b - a) as f64 * 1e-9))
            }
            _ => None,
        }
    }
}

/// The two kinds of log.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogKind {
    /// An MCAP file.
    Mcap,
    /// A CSV table of samples.
    Csv,
}

/// A channel of an MCAP log and what was read from it.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelSummary {
    /// The channel.
    pub info: ChannelInfo,
    /// What was read from it.
    pub stats: ChannelStats,
}

/// Where a log was cut short.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Truncation {
    /// Byte offset of the record the file ends inside (or the file length).
    pub record_offset: u64,
    /// The file's length.
    pub file_len: u64,
    /// Whether the file ends exactly at a record boundary (nothing lost but the summary).
    pub clean: bool,
}

/// What a read found besides the samples.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReadReport {
    /// The kind of log.
    pub format: Option<LogKind>,
    /// The MCAP channels and what was read from each.
    pub channels: Vec<ChannelSummary>,
    /// CSV column names.
    pub columns: Vec<String>,
    /// Samples handed on.
    pub samples: u64,
    /// Time of the first sample, ns.
    pub first_ns: Option<i64>,
    /// Time of the last sample, ns.
    pub last_ns: Option<i64>,
    /// Readings older than ones already handed on (time going backward), dropped.
    pub out_of_order: u64,
    /// Where the file was cut short, when it was.
    pub truncation: Option<Truncation>,
    /// What was recovered or skipped, for the user.
    pub warnings: Vec<String>,
    /// Whether the log has a depth channel.
    pub has_depth: bool,
    /// Whether the log has a temperature channel.
    pub has_temperature: bool,
}

impl ReadReport {
    /// One line for a log cut short: what was recovered and where the cut is.
    pub fn truncation_warning(&self) -> Option<String> {
        let t = self.truncation?;
        let span = match (self.first_ns, self.last_ns) {
            (Some(a), Some(b)) => format!(", {:.3} s of data", (b - a) as f64 * 1e-9),
            _ => String::new(),
        };
        let messages: u64 = self.channels.iter().map(|c| c.stats.count).sum();
        let place = if t.clean {
            format!("at byte {} (no summary or footer)", t.file_len)
        } else {
            format!(
                "at byte {} inside the record at byte {}",
                t.file_len, t.record_offset
            )
        };
        Some(format!(
            "log cut short {place}: recovered {messages} complete messages, {} samples{span}",
            self.samples
        ))
    }
}

/// Reads a whole file into memory. Read, not mapped: another program that truncates the
/// file meanwhile makes this an error naming the file (a mapped page past the new end
/// would kill the process with SIGBUS), at the cost of memory the size of the file.
pub fn read_file(path: &Path) -> Result<Vec<u8>, ReadError> {
    use std::io::Read;
    let io = |source| ReadError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut file = std::fs::File::open(path).map_err(io)?;
    let len = file.metadata().map_err(io)?.len();
    let mut bytes = Vec::with_capacity(usize::try_from(len).unwrap_or(0));
    file.read_to_end(&mut bytes).map_err(io)?;
    if (bytes.len() as u64) < len {
        return Err(ReadError::Other {
            path: path.to_path_buf(),
            message: format!(
                "the file shrank from {len} to {} bytes while it was read: another program is changing it",
                bytes.len()
            ),
        });
    }
    Ok(bytes)
}

/// A probe log: a file read into memory ([`Log::open`]) or bytes a program already holds
/// ([`Log::from_bytes`]); the reading is the same, over a byte slice.
#[derive(Debug)]
pub struct Log {
    path: PathBuf,
    bytes: Vec<u8>,
    format: LogKind,
}

impl Log {
    /// Opens a log file: MCAP by its magic (or a `.mcap` name), CSV otherwise.
    pub fn open(path: &Path) -> Result<Log, ReadError> {
        Log::with_bytes(path.to_path_buf(), read_file(path)?)
    }

    /// A log held in memory; `name` stands for its file in messages (and its `.mcap`
    /// extension, if any, says it must be MCAP).
    pub fn from_bytes(name: impl Into<PathBuf>, bytes: Vec<u8>) -> Result<Log, ReadError> {
        Log::with_bytes(name.into(), bytes)
    }

    fn with_bytes(path: PathBuf, bytes: Vec<u8>) -> Result<Log, ReadError> {
        let data: &[u8] = &bytes;
        if data.is_empty() {
            return Err(ReadError::Empty { path });
        }
        let magic = mcap::MAGIC;
        let n = data.len().min(magic.len());
        let is_mcap_name = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("mcap"));
        let format = if data[..n] == magic[..n] {
            LogKind::Mcap
        } else if is_mcap_name || data.iter().take(4096).any(|b| *b == 0) {
            // Named MCAP without its magic, or binary: not a log this tool reads.
            return Err(ReadError::UnknownFormat { path });
        } else {
            LogKind::Csv
        };
        Ok(Log {
            path,
            bytes,
            format,
        })
    }

    /// The file the log was read from (or the name it was given).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The kind of log.
    pub fn format(&self) -> LogKind {
        self.format
    }

    /// The log's size in bytes.
    pub fn len(&self) -> u64 {
        self.bytes().len() as u64
    }

    /// Whether the log holds no bytes.
    pub fn is_empty(&self) -> bool {
        self.bytes().is_empty()
    }

    fn bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// The times of the log's first and last messages (or rows), ns, when the file says
    /// them without being read through: an MCAP file's chunk index, a CSV file's first and
    /// last rows. For a progress bar; `None` for an MCAP file without a summary.
    pub fn time_span(&self) -> Option<(i64, i64)> {
        match self.format {
            LogKind::Csv => csv_log::time_span(&self.path, self.bytes()),
            LogKind::Mcap => {
                let summary = mcap_records::summary(self.bytes())?;
                let start = summary
                    .chunk_indexes
                    .iter()
                    .map(|c| c.message_start_time)
                    .min()?;
                let end = summary
                    .chunk_indexes
                    .iter()
                    .map(|c| c.message_end_time)
                    .max()?;
                let ns = |t: u64| i64::try_from(t).ok();
                Some((ns(start)?, ns(end)?)).filter(|(a, b)| a <= b)
            }
        }
    }

    /// Reads every sample in time order into `sink`.
    pub fn read(
        &self,
        opts: &ReadOptions,
        sink: &mut dyn FnMut(Sample),
    ) -> Result<ReadReport, ReadError> {
        let mut report = ReadReport {
            format: Some(self.format),
            ..ReadReport::default()
        };
        let mut guard = TimeGuard::default();
        let mut emit = |s: Sample| {
            if guard.admit(s.t_ns) {
                sink(s);
            }
        };
        match self.format {
            LogKind::Csv => {
                let (table, layout) = csv_log::layout(&self.path, self.bytes())?;
                report.columns = layout.names.clone();
                report.has_depth = layout.has_depth();
                report.has_temperature = layout.has_temperature();
                csv_log::read(&self.path, &table, &layout, opts.accel_to_g, &mut |s, _| {
                    emit(s)
                })?;
            }
            LogKind::Mcap => self.read_mcap(opts, &mut emit, &mut report)?,
        }
        report.samples = guard.admitted;
        report.first_ns = guard.first;
        report.last_ns = guard.last;
        report.out_of_order += guard.dropped;
        if guard.dropped > 0 {
            report.warnings.push(format!(
                "{} samples whose time went backward were dropped",
                guard.dropped
            ));
        }
        Ok(report)
    }

    fn read_mcap(
        &self,
        opts: &ReadOptions,
        emit: &mut dyn FnMut(Sample),
        report: &mut ReadReport,
    ) -> Result<(), ReadError> {
        let log = mcap_log::McapLog {
            path: &self.path,
            bytes: self.bytes(),
            opts,
        };
        let mut assembler = Assembler::new(2_000_000_000);
        let mut reorder = Reorder::new(opts.reorder_window_ns);
        let (infos, pass) = log.read(&mut |readings| {
            for r in readings {
                reorder.push(*r, &mut |r| assembler.push(r, emit));
            }
        })?;
        reorder.finish(&mut |r| assembler.push(r, emit));
        assembler.finish(emit);
        let has = |role: Role| infos.iter().any(|c| c.role == Some(role));
        let available: Vec<String> = infos.iter().map(|c| c.topic.clone()).collect();
        for (role, what) in [(Role::Accel, "accelerometer"), (Role::Mag, "magnetometer")] {
            if !has(role) && pass.cut.is_none_or(|(_, len)| len > 8) {
                return Err(ReadError::MissingChannel {
                    path: self.path.clone(),
                    what,
                    available: available.clone(),
                });
            }
        }
        report.has_depth = has(Role::Depth);
        report.has_temperature = has(Role::Temp);
        report.out_of_order += reorder.dropped;
        report.channels = infos
            .into_iter()
            .map(|info| ChannelSummary {
                stats: pass.stats.get(&info.id).copied().unwrap_or_default(),
                info,
            })
            .collect();
        report.truncation = pass.cut.map(|(offset, len)| Truncation {
            record_offset: offset as u64,
            file_len: len as u64,
            clean: offset == len,
        });
        report.warnings.extend(pass.warnings);
        if assembler.dropped_without_mag > 0 {
            report.warnings.push(format!(
                "{} accelerometer readings before the first fluxgate reading were dropped",
                assembler.dropped_without_mag
            ));
        }
        Ok(())
    }
}

/// Puts readings back in time order within a window; a reading older than one already
/// handed on is dropped and counted.
#[derive(Debug)]
struct Reorder {
    buf: VecDeque<Reading>,
    window: i64,
    newest: i64,
    last_out: i64,
    dropped: u64,
}

impl Reorder {
    fn new(window: i64) -> Self {
        Self {
            buf: VecDeque::new(),
            window,
            newest: i64::MIN,
            last_out: i64::MIN,
            dropped: 0,
        }
    }

    fn push(&mut self, r: Reading, out: &mut dyn FnMut(Reading)) {
        let t = r.t_ns();
        if t < self.last_out {
            self.dropped += 1;
            return;
        }
        let mut i = self.buf.len();
        while i > 0 && self.buf[i - 1].t_ns() > t {
            i -= 1;
        }
        self.buf.insert(i, r);
        self.newest = self.newest.max(t);
        let horizon = self.newest.saturating_sub(self.window);
        while self.buf.front().is_some_and(|f| f.t_ns() <= horizon) {
            if let Some(r) = self.buf.pop_front() {
                self.last_out = r.t_ns();
                out(r);
            }
        }
    }

    fn finish(&mut self, out: &mut dyn FnMut(Reading)) {
        while let Some(r) = self.buf.pop_front() {
            out(r);
        }
    }
}

/// Drops samples whose time goes backward.
#[derive(Debug, Default)]
struct TimeGuard {
    last: Option<i64>,
    first: Option<i64>,
    admitted: u64,
    dropped: u64,
}

impl TimeGuard {
    fn admit(&mut self, t: i64) -> bool {
        if self.last.is_some_and(|l| t < l) {
            self.dropped += 1;
            return false;
        }
        self.first.get_or_insert(t);
        self.last = Some(t);
        self.admitted += 1;
        true
    }
}
