//! Reading a table by its file's extension: CSV, JSON, Parquet or WITSML.

use std::path::Path;

use crate::error::{FormatError, Result};
use crate::table::{Table, TableFormat};

/// Reads a table written by this tool or by a user: CSV, JSON (a list of records) or
/// Parquet, by extension. CSV columns that all parse as numbers (empty = missing) are
/// numbers, the others text.
pub fn read_table(path: &Path) -> Result<Table> {
    let format = table_format(path)?;
    let bytes = std::fs::read(path).map_err(|e| FormatError::io(path, e))?;
    parse_table(path, format, bytes)
}

/// The table held in `bytes`, in the format that `path`'s extension names (`path` names
/// it in errors). No I/O: what the fuzz targets call.
pub fn table_from_bytes(path: &Path, bytes: Vec<u8>) -> Result<Table> {
    parse_table(path, table_format(path)?, bytes)
}

fn table_format(path: &Path) -> Result<TableFormat> {
    TableFormat::from_path(path).map_err(|_| {
        FormatError::invalid(
            path,
            "cannot read: unknown format (a .csv, .json, .parquet, .xml (WITSML) or .las file)",
        )
    })
}

fn parse_table(path: &Path, format: TableFormat, bytes: Vec<u8>) -> Result<Table> {
    match format {
        TableFormat::Csv => crate::csv::csv_table(path, &bytes),
        TableFormat::Json => crate::json::json_table(path, &bytes),
        TableFormat::Parquet => crate::parquet_table::read_table(path, bytes),
        TableFormat::Witsml => crate::witsml::witsml_table(path, &bytes),
        TableFormat::Las => crate::las_read::las_table(path, &bytes),
    }
}
