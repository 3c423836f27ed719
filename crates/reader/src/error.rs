use std::path::PathBuf;

use thiserror::Error;

/// A log that cannot be read. Every variant names the file and the place at fault: the
/// line and column of a CSV, the byte offset of an MCAP record, or the topic.
#[derive(Debug, Error)]
pub enum ReadError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: the file is empty")]
    Empty { path: PathBuf },
    #[error("{path}: not a probe log (neither MCAP nor CSV with a header)")]
    UnknownFormat { path: PathBuf },
    #[error("{path}: line {line}{}: {message}", column.as_ref().map(|c| format!(", column '{c}'")).unwrap_or_default())]
    Csv {
        path: PathBuf,
        line: usize,
        column: Option<String>,
        message: String,
    },
    #[error("{path}: byte {offset}: {message}")]
    Mcap {
        path: PathBuf,
        offset: u64,
        message: String,
    },
    #[error(
        "{path}: chunk at byte {offset}: CRC mismatch (stored {stored:#010x}, computed {computed:#010x}); a read that skips corrupt chunks goes on without it"
    )]
    Crc {
        path: PathBuf,
        offset: u64,
        stored: u32,
        computed: u32,
    },
    #[error("{path}: topic {topic}: {message}")]
    Topic {
        path: PathBuf,
        topic: String,
        message: String,
    },
    #[error("{path}: topic {topic}, message at byte {offset}: {message}")]
    Message {
        path: PathBuf,
        topic: String,
        offset: u64,
        message: String,
    },
    #[error("{path}: no {what} channel{}", if available.is_empty() { String::new() } else { format!(" (topics: {})", available.join(", ")) })]
    MissingChannel {
        path: PathBuf,
        what: &'static str,
        available: Vec<String>,
    },
    /// A chunk that cannot be decompressed or parsed; a read that skips corrupt chunks
    /// (`ReadOptions::skip_corrupt`) goes on without it.
    #[error("{path}: byte {offset}: {message} (a read that skips corrupt chunks goes on without it)")]
    Corrupt {
        /// The log.
        path: PathBuf,
        /// The chunk's byte offset.
        offset: u64,
        /// What is wrong with it.
        message: String,
    },
    #[error("{path}: {message}")]
    Other { path: PathBuf, message: String },
}
