use std::path::PathBuf;

use thiserror::Error;

/// A log that cannot be read. Every variant names the file and the place at fault: the
/// line and column of a CSV, the byte offset of an MCAP record, or the topic.
#[derive(Debug, Error)]
pub enum ReadError {
    #[error("{path}: {source}")]
    /// The file could not be opened or read.
    Io {
        /// The log.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    #[error("{path}: the file is empty")]
    /// The file holds no bytes.
    Empty {
        /// The log.
        path: PathBuf,
    },
    #[error("{path}: not a probe log (neither MCAP nor CSV with a header)")]
    /// Neither MCAP nor a CSV with a header.
    UnknownFormat {
        /// The log.
        path: PathBuf,
    },
    #[error("{path}: line {line}{}: {message}", column.as_ref().map(|c| format!(", column '{c}'")).unwrap_or_default())]
    /// A CSV log's line at fault.
    Csv {
        /// The log.
        path: PathBuf,
        /// The 1-based line.
        line: usize,
        /// The column, when one is at fault.
        column: Option<String>,
        /// What is wrong.
        message: String,
    },
    #[error("{path}: byte {offset}: {message}")]
    /// An MCAP record at fault.
    Mcap {
        /// The log.
        path: PathBuf,
        /// The record's byte offset.
        offset: u64,
        /// What is wrong.
        message: String,
    },
    #[error(
        "{path}: chunk at byte {offset}: CRC mismatch (stored {stored:#010x}, computed {computed:#010x}); a read that skips corrupt chunks goes on without it"
    )]
    /// A chunk whose CRC does not match its content; a read that skips corrupt chunks (`ReadOptions::skip_corrupt`) goes on without it.
    Crc {
        /// The log.
        path: PathBuf,
        /// The chunk's byte offset.
        offset: u64,
        /// The CRC the chunk records.
        stored: u32,
        /// The CRC of its content.
        computed: u32,
    },
    #[error("{path}: topic {topic}: {message}")]
    /// A channel that cannot be used.
    Topic {
        /// The log.
        path: PathBuf,
        /// The channel's topic.
        topic: String,
        /// What is wrong.
        message: String,
    },
    #[error("{path}: topic {topic}, message at byte {offset}: {message}")]
    /// A message that cannot be decoded.
    Message {
        /// The log.
        path: PathBuf,
        /// Its channel's topic.
        topic: String,
        /// The message's byte offset.
        offset: u64,
        /// What is wrong.
        message: String,
    },
    #[error("{path}: no {what} channel{}", if available.is_empty() { String::new() } else { format!(" (topics: {})", available.join(", ")) })]
    /// A channel the run needs is not in the log.
    MissingChannel {
        /// The log.
        path: PathBuf,
        /// Which channel: accelerometer, fluxgate, ...
        what: &'static str,
        /// The topics the log has.
        available: Vec<String>,
    },
    /// A chunk that cannot be decompressed or parsed; a read that skips corrupt chunks
    /// (`ReadOptions::skip_corrupt`) goes on without it.
    #[error(
        "{path}: byte {offset}: {message} (a read that skips corrupt chunks goes on without it)"
    )]
    Corrupt {
        /// The log.
        path: PathBuf,
        /// The chunk's byte offset.
        offset: u64,
        /// What is wrong with it.
        message: String,
    },
    #[error("{path}: {message}")]
    /// Anything else wrong with the log.
    Other {
        /// The log.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}
