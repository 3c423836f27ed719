//! Every file format boresight reads and writes, in one place (as ripgrep's `printer` owns
//! every output format): tables of named columns ([`Table`]) as CSV, JSON and Parquet,
//! written whole or not at all ([`write_table`]); surveys and station readings read through
//! the project's one delimited-text reader (`boresight_reader::delimited`); the shapes of
//! the commands' outputs ([`render`]), the regression check of a result against a golden
//! one ([`check`]), the inspect report and the calibration file.
//!
//! Polars lives here (Parquet) and nowhere else but the binary; the maths crates know
//! nothing of it.

pub mod calibration;
pub mod check;
mod error;
pub mod inspect;
mod output;
mod parquet;
mod readings;
pub mod render;
mod survey;
mod table;

pub use error::{FormatError, Result};
pub use output::{persist, temp_beside, write_bytes, write_table};
pub use readings::{read_station_readings, station_readings};
pub use survey::{RowSource, SurveyColumns, read_survey};
pub use table::{Format, Table, Values, csv_table, read_table};
