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
#[cfg(feature = "parquet")]
mod parquet;
#[cfg(feature = "parquet")]
mod parquet_table;
#[cfg(not(feature = "parquet"))]
mod parquet_table {
    //! Without the `parquet` feature a Parquet file is refused, saying why.
    use std::path::Path;

    use crate::error::{FormatError, Result};
    use crate::table::Table;

    const NONE: &str = "this build of boresight has no Parquet support (feature `parquet`)";

    pub(crate) fn write_table(
        _: Table,
        _: &mut (dyn std::io::Write + Send),
        path: &Path,
    ) -> Result<()> {
        Err(FormatError::invalid(path, NONE))
    }

    pub(crate) fn read_table(path: &Path, _: Vec<u8>) -> Result<Table> {
        Err(FormatError::invalid(path, NONE))
    }
}
mod las;
mod readings;
pub mod render;
mod survey;
mod table;
mod witsml;

pub use error::{FormatError, Result};
pub use las::write_las;
pub use output::{persist, temp_beside, write_bytes, write_table};
pub use readings::{read_station_readings, station_readings};
pub use survey::{RowSource, SurveyColumns, read_slot, read_survey, survey_from_bytes};
pub use table::{Format, Table, Values, csv_table, read_table, table_from_bytes};
pub use witsml::{witsml_table, write_witsml};
