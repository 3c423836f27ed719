//! Writing a table: the format from the extension, `-` for CSV on standard output, and
//! never a partial file (the durable write of `durable`).

use std::io::{BufWriter, Write};
use std::path::Path;

use crate::column_units::TextOptions;
use crate::durable::{EarlySync, persist, temp_beside};
use crate::error::{FormatError, Result};
use crate::table::{Table, TableFormat};

/// Writes `table` to `path` (or CSV to standard output for `-`). Takes the table by value:
/// Parquet columns are handed to polars-parquet without a copy.
pub fn write_table(table: Table, path: &Path, precision: Option<usize>) -> Result<()> {
    let options = TextOptions {
        precision,
        units_row: false,
    };
    write_table_with(table, path, &options)
}

/// [`write_table`] with the text formats' options (decimals, a CSV units row).
pub fn write_table_with(table: Table, path: &Path, options: &TextOptions) -> Result<()> {
    let precision = options.precision;
    if path == Path::new("-") {
        let stdout = std::io::stdout();
        let mut out = BufWriter::new(stdout.lock());
        return match table
            .write_csv_with(&mut out, options)
            .and_then(|()| out.flush())
        {
            // The reader stopped reading (`| head`): what it took was written whole.
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            written => written.map_err(|e| FormatError::io("standard output", e)),
        };
    }
    let format = TableFormat::from_path(path)?;
    let mut tmp = temp_beside(path)?;
    let mut file = EarlySync::new(tmp.as_file_mut());
    match format {
        TableFormat::Csv | TableFormat::Json => {
            let mut out = BufWriter::with_capacity(1 << 20, &mut file);
            let written = if format == TableFormat::Csv {
                table.write_csv_with(&mut out, options)
            } else {
                table.write_json(&mut out, precision)
            };
            written
                .and_then(|()| out.flush())
                .map_err(|e| FormatError::io(path, e))?;
        }
        TableFormat::Parquet => crate::parquet_table::write_table(table, &mut file, path)?,
        TableFormat::Witsml | TableFormat::Las => {
            let mut out = BufWriter::with_capacity(1 << 20, &mut file);
            let written = if format == TableFormat::Witsml {
                crate::witsml::write_witsml(&table, &mut out, path)
            } else {
                crate::las::write_las(&table, &mut out, path)
            };
            written
                .and_then(|()| out.flush())
                .map_err(|e| FormatError::io(path, e))?;
        }
    }
    file.finish();
    persist(tmp, path)
}
