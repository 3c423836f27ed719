//! Every file format boresight reads and writes, as codecs on plain types (as ripgrep's
//! `printer` owns every output format, and the mcap crate is a core over bytes):
//!
//! - tables of named columns ([`Table`]) as CSV, JSON, Parquet, WITSML 1.4.1.1 and LAS 2.0,
//!   written whole or not at all ([`write_table`], [`write_bytes`]) and read back
//!   ([`read_table`]);
//! - surveys ([`read_survey`]) and station readings ([`read_station_readings`]) through the
//!   project's one delimited-text reader (`boresight_reader::delimited`);
//! - the calibration file ([`read_calibration`], [`calibration_toml`]) and the well file
//!   ([`read_well_file`]);
//! - probe logs written in the three formats the reader reads ([`log_writer`]);
//! - the regression comparison of two tables ([`check`]).
//!
//! It depends on `boresight-types` and the reader's delimited text only: no pipeline, no
//! maths. Polars lives here (Parquet, behind the default `parquet` feature) and nowhere
//! else but the binary; the fuzz targets build without it.
//!
//! ```
//! use boresight_formats::{Table, Values};
//!
//! let mut table = Table::default();
//! table.push("md", Values::F64(vec![0.0, 30.0]));
//! table.push("qc", Values::Str(vec![String::new(), "LOWINC".into()]));
//! let mut csv = Vec::new();
//! table.write_csv(&mut csv, None)?;
//! assert_eq!(String::from_utf8(csv)?, "md,qc\n0.0,\n30.0,LOWINC\n");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod calibration;
pub mod check;
mod column_units;
mod csv;
#[cfg(feature = "parquet")]
mod decoder_guard;
mod durable;
mod error;
mod field;
mod json;
mod las;
mod las_read;
pub mod log_writer;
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
mod read;
mod readings;
mod shortest;
mod survey;
mod table;
mod well_file;
mod witsml;

pub use calibration::{calibration_from_toml, calibration_toml, read_calibration};
pub use column_units::{TextOptions, column_unit};
pub use csv::csv_table;
pub use durable::{persist, temp_beside, write_bytes};
pub use error::{FormatError, Result};
pub use field::{FieldListing, FieldSurvey, field_wells_from_bytes, is_well_file, read_field};
pub use las::write_las;
pub use output::{write_table, write_table_with};
pub use read::{read_table, table_from_bytes};
pub use readings::{read_station_readings, station_readings};
pub use survey::{
    HeaderField, RowSource, SurveyColumns, read_survey, survey_from_bytes, survey_from_table,
};
pub use table::{Table, TableFormat, Values};
pub use well_file::{
    LegSource, Sidetrack, WellField, WellFile, WellLeg, read_well_file, well_from_toml,
};
pub use witsml::{witsml_table, write_witsml};

/// `boresight <version>`: what the exchange formats name as the program that wrote them
/// (WITSML's `sourceName`, LAS's `SRVC`), and the `tool` key of every output's metadata.
pub fn tool() -> String {
    format!("boresight {}", env!("CARGO_PKG_VERSION"))
}
