//! The reader on logs written in memory by `boresight_reader::write` (and by hand where a
//! log must be wrong).

mod bad_input;
mod common;
mod formats;
mod interop;
mod truncation;
