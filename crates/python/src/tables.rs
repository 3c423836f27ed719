//! The codecs from Python: a table file read into Arrow, an Arrow table written in any of
//! the text and exchange formats (CSV, JSON, WITSML 1.4.1.1, LAS 2.0). Parquet is
//! pyarrow's, in the Python layer: this package builds without polars.

use std::path::Path;

use boresight_formats::{TableFormat, TextOptions, read_table as read_file, write_table_with};
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::arrow::{from_arrow, to_arrow};
use crate::errors;

/// Refuses Parquet here: the Python layer reads and writes it with pyarrow.
fn not_parquet(path: &Path) -> PyResult<()> {
    match TableFormat::from_path(path) {
        Ok(TableFormat::Parquet) => Err(errors::input(format!(
            "{}: Parquet is read and written by pyarrow (boresight.read_table does so)",
            path.display()
        ))),
        Ok(_) => Ok(()),
        Err(e) => Err(errors::format(e)),
    }
}

/// A table file as an Arrow table, its metadata the schema's.
pub fn read(py: Python<'_>, path: &str) -> PyResult<PyTable> {
    let path = Path::new(path);
    not_parquet(path)?;
    let table = py.detach(|| read_file(path)).map_err(errors::format)?;
    to_arrow(table)
}

/// An Arrow table written whole (or not at all) in the format of `path`'s extension.
pub fn write(
    py: Python<'_>,
    table: PyTable,
    path: &str,
    precision: Option<usize>,
    units_row: bool,
) -> PyResult<()> {
    let path = Path::new(path);
    not_parquet(path)?;
    let table = from_arrow(table, &path.display().to_string())?;
    let options = TextOptions {
        precision,
        units_row,
    };
    py.detach(|| write_table_with(table, path, &options))
        .map_err(errors::format)
}
