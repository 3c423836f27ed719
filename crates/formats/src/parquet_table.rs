//! Tables as Parquet, through polars: the trajectory's f64 columns with the page writer of
//! `parquet.rs`, any other table with polars' `ParquetWriter`; reading with
//! `ParquetReader`. Behind the `parquet` feature (on by default): the fuzz targets build
//! the crate without it, as polars is most of the build and none of our parsing.

use std::io::Write;
use std::path::Path;

use polars::prelude::{
    Column, DataFrame, DataType, Float64Chunked, IntoColumn, KeyValueMetadata, ParquetCompression,
    ParquetReader, ParquetWriter, PlSmallStr, SerReader,
};

use crate::error::{FormatError, Result};
use crate::table::{Table, Values};

/// Parquet: f64, u32 and utf8 columns, the metadata as file key-value metadata. The f64
/// vectors become polars' buffers as they are (no copy).
pub(crate) fn write_table(table: Table, out: &mut (dyn Write + Send), path: &Path) -> Result<()> {
    let failed =
        |e: &dyn std::fmt::Display| FormatError::invalid(path, format!("writing parquet: {e}"));
    // Page headers and the footer go out in small pieces: buffer them.
    let mut buffered = std::io::BufWriter::with_capacity(1 << 20, out);
    if table
        .columns
        .iter()
        .all(|(_, v)| matches!(v, Values::F64(_)))
    {
        let columns: Vec<(String, Vec<f64>)> = table
            .columns
            .into_iter()
            .filter_map(|(name, values)| match values {
                Values::F64(v) => Some((name, v)),
                _ => None,
            })
            .collect();
        crate::parquet::write_f64_columns(&columns, &table.metadata, &mut buffered)
            .map_err(|e| failed(&e))?;
        buffered.flush().map_err(|e| failed(&e))?;
        return Ok(());
    }
    let rows = table.rows();
    let columns: Vec<Column> = table
        .columns
        .into_iter()
        .map(|(name, values)| {
            let name = PlSmallStr::from(name.as_str());
            match values {
                Values::F64(v) => Float64Chunked::from_vec(name, v).into_column(),
                Values::OptF64(v) => Column::new(name, v),
                Values::U32(v) => Column::new(name, v),
                Values::Str(v) => Column::new(name, v),
            }
        })
        .collect();
    let mut df = DataFrame::new(rows, columns).map_err(|e| failed(&e))?;
    let metadata = KeyValueMetadata::from_static(table.metadata);
    ParquetWriter::new(&mut buffered)
        .with_compression(ParquetCompression::Snappy)
        .with_key_value_metadata(Some(metadata))
        .finish(&mut df)
        .map_err(|e| failed(&e))?;
    buffered.flush().map_err(|e| failed(&e))?;
    Ok(())
}

/// The table of a Parquet file held in memory.
pub(crate) fn read_table(path: &Path, bytes: Vec<u8>) -> Result<Table> {
    let mut reader = ParquetReader::new(std::io::Cursor::new(bytes));
    let metadata = reader
        .get_metadata()
        .map(|m| {
            m.key_value_metadata()
                .iter()
                .flatten()
                .map(|kv| (kv.key.clone(), kv.value.clone().unwrap_or_default()))
                .collect::<Vec<_>>()
        })
        .unwrap_or_default();
    let df = reader
        .finish()
        .map_err(|e| FormatError::invalid(path, format!("not a readable parquet file: {e}")))?;
    let mut table = Table {
        metadata,
        ..Table::default()
    };
    for column in df.columns() {
        let name = column.name().to_string();
        let bad = |e: polars::prelude::PolarsError| {
            FormatError::invalid(path, format!("column {name}: {e}"))
        };
        let values = if column.dtype().is_primitive_numeric() {
            let c = column.cast(&DataType::Float64).map_err(bad)?;
            Values::OptF64(c.f64().map_err(bad)?.iter().collect())
        } else {
            let c = column.cast(&DataType::String).map_err(bad)?;
            Values::Str(
                c.str()
                    .map_err(bad)?
                    .iter()
                    .map(|s| s.unwrap_or("").to_string())
                    .collect(),
            )
        };
        table.push(&name, values);
    }
    Ok(table)
}
