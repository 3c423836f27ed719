//! Tables as Parquet, through polars' own Parquet crate (`polars-parquet`, with the Arrow
//! arrays of `polars-arrow`): the trajectory's f64 columns with the page writer of
//! `parquet.rs`, any other table as Arrow arrays through its row-group writer; reading
//! column chunk by column chunk into Arrow arrays. Behind the `parquet` feature (on by
//! default): the fuzz targets build the crate without it.
//!
//! Why not the `polars` crate's `ParquetReader`/`ParquetWriter`: they are the same code
//! behind a `DataFrame`, and the `DataFrame` (polars-core, polars-ops, polars-io) was 16 of
//! the release build's 18 minutes on 2 cores, for tables of a few columns that never need
//! a query engine. The files are byte for byte what polars-parquet writes either way.

use std::io::{Cursor, Write};
use std::path::Path;
use std::sync::Arc;

use polars_arrow::array::{
    Array, BinaryViewArray, BooleanArray, DictionaryArray, PrimitiveArray, Utf8Array, Utf8ViewArray,
};
use polars_arrow::bitmap::Bitmap;
use polars_arrow::datatypes::{ArrowDataType, ArrowSchema, Field, IntegerType};
use polars_arrow::record_batch::RecordBatchT;
use polars_buffer::Buffer;
use polars_parquet::parquet::metadata::KeyValue;
use polars_parquet::parquet::page::FormatEncoding;
use polars_parquet::read::{BasicDecompressor, PageReader, column_iter_to_arrays, infer_schema};
use polars_parquet::write::{
    CompressionOptions, Encoding, FileWriter, StatisticsOptions, Version, WriteOptions,
    row_group_iter,
};

use crate::decoder_guard::guarded;
use crate::error::{FormatError, Result};
use crate::table::{Table, Values};

/// Rows per row group of a table with text or missing values (tables of that kind are
/// clearance and station listings: thousands of rows, so most are one group).
const ROW_GROUP: usize = 1 << 17;

/// Parquet: f64, u32 and utf8 columns, the metadata as file key-value metadata.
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
    } else {
        write_arrays(table, &mut buffered).map_err(|e| failed(&e))?;
    }
    buffered.flush().map_err(|e| failed(&e))?;
    Ok(())
}

/// A table of mixed columns as Arrow arrays, PLAIN-encoded, snappy-compressed, with
/// statistics; missing numbers as nulls. No `ARROW:schema` key is added: the Parquet types
/// say all there is (as the f64 writer's files do).
fn write_arrays(
    table: Table,
    out: &mut impl Write,
) -> std::result::Result<(), polars_error::PolarsError> {
    let rows = table.rows();
    let mut fields = Vec::with_capacity(table.columns.len());
    let mut arrays: Vec<Box<dyn Array>> = Vec::with_capacity(table.columns.len());
    for (name, values) in table.columns {
        let (dtype, nullable, array): (_, _, Box<dyn Array>) = match values {
            Values::F64(v) => (
                ArrowDataType::Float64,
                false,
                PrimitiveArray::from_vec(v).boxed(),
            ),
            Values::OptF64(v) => {
                let validity: Bitmap = v.iter().map(Option::is_some).collect();
                let values: Vec<f64> = v.into_iter().map(|x| x.unwrap_or(0.0)).collect();
                let array = PrimitiveArray::from_vec(values).with_validity(Some(validity));
                (ArrowDataType::Float64, true, array.boxed())
            }
            Values::U32(v) => (
                ArrowDataType::UInt32,
                false,
                PrimitiveArray::from_vec(v).boxed(),
            ),
            Values::Str(v) => (
                ArrowDataType::Utf8View,
                false,
                Utf8ViewArray::from_slice_values(&v).boxed(),
            ),
        };
        fields.push(Field::new(name.as_str().into(), dtype, nullable));
        arrays.push(array);
    }
    let schema: ArrowSchema = fields.into_iter().collect();
    let options = WriteOptions {
        statistics: StatisticsOptions::default(),
        version: Version::V1,
        compression: CompressionOptions::Snappy,
        data_page_size: None,
    };
    let encodings: Buffer<Vec<Encoding>> = schema
        .iter_values()
        .map(|_| vec![Encoding::Plain])
        .collect::<Vec<_>>()
        .into();
    let mut writer = FileWriter::try_new(out, schema.clone(), options)?;
    let parquet_fields = writer.parquet_schema().fields().to_vec();
    let schema = Arc::new(schema);
    for start in (0..rows.max(1)).step_by(ROW_GROUP) {
        let end = (start + ROW_GROUP).min(rows);
        let chunk: Vec<Box<dyn Array>> = arrays
            .iter()
            .map(|a| a.sliced(start, end - start))
            .collect();
        let batch = RecordBatchT::try_new(end - start, schema.clone(), chunk)?;
        let group = row_group_iter(batch, encodings.clone(), parquet_fields.clone(), options);
        writer.write((end - start) as u64, group)?;
    }
    let key_values = table
        .metadata
        .into_iter()
        .map(|(key, value)| KeyValue {
            key,
            value: Some(value),
        })
        .collect();
    writer.end(Some(key_values))?;
    Ok(())
}

/// Rows read per row group, at most: a bound on what a damaged row count can make the
/// decoder allocate (a million-station trajectory is 2^20 rows, a field of 2,000 wells of
/// 1,000 stations 2^21).
const MAX_ROWS: usize = 1 << 26;

/// Bytes of one page, at most, compressed or (a data page) not: writers cut pages at about
/// 1 MiB (ours at 512 KiB), so a larger size is a damaged header, not a page to allocate.
const MAX_PAGE: usize = 64 << 20;

/// The table of a Parquet file held in memory: every top-level column, numbers (of any
/// width) as f64 with their nulls, text and anything else as text.
///
/// The headers of every page are checked before it is decoded; what polars-parquet still
/// asserts on (a damaged footer, a page body that does not hold what its header says) is
/// caught by [`guarded`] and is an error like any other.
pub(crate) fn read_table(path: &Path, bytes: Vec<u8>) -> Result<Table> {
    guarded(|| read_unguarded(path, bytes)).unwrap_or_else(|panic| {
        Err(FormatError::invalid(
            path,
            format!("not a readable parquet file: {panic}"),
        ))
    })
}

fn read_unguarded(path: &Path, bytes: Vec<u8>) -> Result<Table> {
    let unreadable = |e: &dyn std::fmt::Display| {
        FormatError::invalid(path, format!("not a readable parquet file: {e}"))
    };
    let metadata = polars_parquet::read::read_metadata(&mut Cursor::new(bytes.as_slice()))
        .map_err(|e| unreadable(&e))?;
    let schema = infer_schema(&metadata).map_err(|e| unreadable(&e))?;
    let key_values = metadata
        .key_value_metadata()
        .iter()
        .flatten()
        .map(|kv| (kv.key.clone(), kv.value.clone().unwrap_or_default()))
        .collect();
    let mut table = Table {
        metadata: key_values,
        ..Table::default()
    };
    let file = Buffer::from(bytes);
    for field in schema.iter_values() {
        let name = field.name.to_string();
        let bad =
            |e: &dyn std::fmt::Display| FormatError::invalid(path, format!("column {name}: {e}"));
        if is_nested(field.dtype()) {
            return Err(bad(&format!(
                "a nested column ({:?}): boresight reads flat columns only",
                field.dtype()
            )));
        }
        let mut arrays = Vec::new();
        for group in &metadata.row_groups {
            if group.num_rows() > MAX_ROWS {
                return Err(bad(&format!(
                    "a row group of {} rows (at most {MAX_ROWS} are read)",
                    group.num_rows()
                )));
            }
            let chunks = group
                .columns_under_root_iter(&name)
                .ok_or_else(|| bad(&"missing from a row group"))?;
            let mut columns = Vec::new();
            let mut types = Vec::new();
            for chunk in chunks {
                let range = chunk.byte_range();
                let (start, end) = (range.start as usize, range.end as usize);
                if start > end || end > file.len() {
                    return Err(bad(&format!(
                        "its column chunk (bytes {start}..{end}) runs past the file's {} bytes",
                        file.len()
                    )));
                }
                let pages = || {
                    PageReader::new(
                        Cursor::new(file.clone().sliced(start..end)),
                        chunk,
                        vec![],
                        MAX_PAGE,
                    )
                };
                check_pages(pages(), group.num_rows()).map_err(|e| bad(&e))?;
                columns.push(BasicDecompressor::new(pages(), vec![]));
                types.push(&chunk.descriptor().descriptor.primitive_type);
            }
            let (decoded, _) =
                column_iter_to_arrays(columns, types, field.clone(), None).map_err(|e| bad(&e))?;
            arrays.extend(decoded);
        }
        let values = values_of(field.dtype(), &arrays).ok_or_else(|| {
            bad(&format!(
                "its arrays do not have the schema's type {:?}",
                field.dtype()
            ))
        })?;
        if values.len() != metadata.num_rows {
            return Err(bad(&format!(
                "{} values where the file has {} rows",
                values.len(),
                metadata.num_rows
            )));
        }
        table.push(&name, values);
    }
    Ok(table)
}

/// Whether a column is a list, struct or map (several Parquet leaves, or repeated).
fn is_nested(dtype: &ArrowDataType) -> bool {
    matches!(
        dtype.to_storage(),
        ArrowDataType::List(_)
            | ArrowDataType::LargeList(_)
            | ArrowDataType::FixedSizeList(_, _)
            | ArrowDataType::Struct(_)
            | ArrowDataType::Map(_, _)
    )
}

/// A column chunk's page headers before any page is decoded: every encoding one Parquet
/// knows, no negative count, data pages of at most [`MAX_PAGE`] bytes uncompressed, and
/// values for exactly the row group's rows (a flat column
/// has one value, or null, per row). polars-parquet's decoder unwraps the encodings and
/// sizes its buffers from the counts.
fn check_pages(pages: PageReader, rows: usize) -> std::result::Result<(), String> {
    use polars_parquet::parquet::page::{CompressedPage, DataPageHeader};
    let known = |e: FormatEncoding| {
        Encoding::try_from(e)
            .map(|_| ())
            .map_err(|_| format!("a page of unknown encoding {}", e.0))
    };
    let mut values = 0usize;
    for page in pages {
        let CompressedPage::Data(page) = page.map_err(|e| e.to_string())? else {
            continue;
        };
        if page.uncompressed_size() > MAX_PAGE {
            return Err(format!(
                "a page of {} bytes uncompressed (at most {MAX_PAGE} are read)",
                page.uncompressed_size()
            ));
        }
        let count = match page.header() {
            DataPageHeader::V1(h) => {
                known(h.encoding)?;
                known(h.definition_level_encoding)?;
                known(h.repetition_level_encoding)?;
                h.num_values
            }
            DataPageHeader::V2(h) => {
                known(h.encoding)?;
                if h.num_nulls < 0 || h.num_nulls > h.num_values || h.num_rows < 0 {
                    return Err("a page header with negative or inconsistent counts".into());
                }
                h.num_values
            }
        };
        let count = usize::try_from(count).map_err(|_| "a page of a negative count of values")?;
        values = values.saturating_add(count);
        if values > rows {
            break;
        }
    }
    if values != rows {
        return Err(format!(
            "pages holding {values} values in a row group of {rows} rows"
        ));
    }
    Ok(())
}

/// One column's values from its decoded arrays (one or more per row group); None when an
/// array is not of the type the schema says.
fn values_of(dtype: &ArrowDataType, arrays: &[Box<dyn Array>]) -> Option<Values> {
    use ArrowDataType as T;
    macro_rules! numbers {
        ($t:ty) => {{
            let mut out = Vec::new();
            for a in arrays {
                let a = a.as_any().downcast_ref::<PrimitiveArray<$t>>()?;
                out.extend(a.iter().map(|v| v.map(|x| *x as f64)));
            }
            Some(Values::OptF64(out))
        }};
    }
    match dtype {
        T::Float64 => numbers!(f64),
        T::Float32 => numbers!(f32),
        T::Int8 => numbers!(i8),
        T::Int16 => numbers!(i16),
        T::Int32 => numbers!(i32),
        T::Int64 => numbers!(i64),
        T::UInt8 => numbers!(u8),
        T::UInt16 => numbers!(u16),
        T::UInt32 => numbers!(u32),
        T::UInt64 => numbers!(u64),
        _ => {
            let mut out = Vec::new();
            for a in arrays {
                out.extend(texts(a.as_ref())?);
            }
            Some(Values::Str(out))
        }
    }
}

/// Text values of an array: strings as they are, a dictionary through its keys, anything
/// else (booleans, dates, decimals) as polars-arrow displays it; nulls empty.
fn texts(array: &dyn Array) -> Option<Vec<String>> {
    let any = array.as_any();
    let owned = |v: Option<&str>| v.unwrap_or("").to_string();
    if let Some(a) = any.downcast_ref::<Utf8ViewArray>() {
        return Some(a.iter().map(owned).collect());
    }
    if let Some(a) = any.downcast_ref::<Utf8Array<i64>>() {
        return Some(a.iter().map(owned).collect());
    }
    if let Some(a) = any.downcast_ref::<Utf8Array<i32>>() {
        return Some(a.iter().map(owned).collect());
    }
    if let Some(a) = any.downcast_ref::<BinaryViewArray>() {
        return Some(
            a.iter()
                .map(|v| String::from_utf8_lossy(v.unwrap_or(b"")).into_owned())
                .collect(),
        );
    }
    if let Some(a) = any.downcast_ref::<BooleanArray>() {
        return Some(
            a.iter()
                .map(|v| v.map_or(String::new(), |b| b.to_string()))
                .collect(),
        );
    }
    if let ArrowDataType::Dictionary(key, _, _) = array.dtype() {
        macro_rules! dictionary {
            ($k:ty) => {{
                let a = any.downcast_ref::<DictionaryArray<$k>>()?;
                let values = texts(a.values().as_ref())?;
                return a
                    .keys()
                    .iter()
                    .map(|k| match k {
                        Some(k) => values.get(usize::try_from(*k).ok()?).cloned(),
                        None => Some(String::new()),
                    })
                    .collect();
            }};
        }
        match key {
            IntegerType::Int8 => dictionary!(i8),
            IntegerType::Int16 => dictionary!(i16),
            IntegerType::Int32 => dictionary!(i32),
            IntegerType::Int64 => dictionary!(i64),
            IntegerType::UInt8 => dictionary!(u8),
            IntegerType::UInt16 => dictionary!(u16),
            IntegerType::UInt32 => dictionary!(u32),
            IntegerType::UInt64 => dictionary!(u64),
            _ => return None,
        }
    }
    let display = polars_arrow::array::get_display::<String>(array, "");
    (0..array.len())
        .map(|row| {
            let mut s = String::new();
            // A String takes every write: an error here would be polars-arrow's own.
            display(&mut s, row).ok().map(|()| s)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mixed() -> Table {
        let mut t = Table {
            metadata: vec![("rule".into(), "iscwsa".into())],
            ..Table::default()
        };
        t.push(
            "well",
            Values::Str(vec!["A".into(), "B é".into(), String::new()]),
        );
        t.push("md", Values::F64(vec![0.0, 1.5, -0.0]));
        t.push("sf", Values::OptF64(vec![Some(1.25), None, Some(f64::NAN)]));
        t.push("n", Values::U32(vec![0, 7, u32::MAX]));
        t
    }

    #[test]
    fn a_mixed_table_reads_back_as_written() {
        let mut bytes = Vec::new();
        write_table(mixed(), &mut bytes, Path::new("t.parquet")).expect("write"); // ok: test
        let back = read_table(Path::new("t.parquet"), bytes).expect("read"); // ok: test
        assert_eq!(
            back.metadata,
            vec![("rule".to_string(), "iscwsa".to_string())]
        );
        let names: Vec<_> = back.columns.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["well", "md", "sf", "n"]);
        match &back.columns[0].1 {
            Values::Str(v) => assert_eq!(v, &["A", "B é", ""]),
            other => panic!("well read as {other:?}"),
        }
        let numbers = |i: usize| match &back.columns[i].1 {
            Values::OptF64(v) => v.clone(),
            other => panic!("column {i} read as {other:?}"),
        };
        let md = numbers(1);
        assert_eq!(md[..2], [Some(0.0), Some(1.5)]);
        assert!(md[2].is_some_and(|v| v == 0.0 && v.is_sign_negative()));
        let sf = numbers(2);
        assert_eq!(sf[..2], [Some(1.25), None]);
        assert!(sf[2].is_some_and(f64::is_nan));
        assert_eq!(
            numbers(3),
            [Some(0.0), Some(7.0), Some(f64::from(u32::MAX))]
        );
    }

    #[test]
    fn an_empty_mixed_table_is_a_file_of_no_rows() {
        let mut t = Table::default();
        t.push("well", Values::Str(vec![]));
        let mut bytes = Vec::new();
        write_table(t, &mut bytes, Path::new("e.parquet")).expect("write"); // ok: test
        let back = read_table(Path::new("e.parquet"), bytes).expect("read"); // ok: test
        assert_eq!(back.rows(), 0);
        assert_eq!(back.columns.len(), 1);
    }

    #[test]
    fn damaged_files_are_errors_never_panics() {
        let mut good = Vec::new();
        write_table(mixed(), &mut good, Path::new("t.parquet")).expect("write"); // ok: test
        let mut f64_only = Vec::new();
        let mut t = Table::default();
        t.push("md", Values::F64((0..300).map(f64::from).collect()));
        write_table(t, &mut f64_only, Path::new("f.parquet")).expect("write"); // ok: test
        for file in [good, f64_only] {
            // Every truncation, and every byte flipped in turn.
            for cut in 0..file.len() {
                assert!(read_table(Path::new("d.parquet"), file[..cut].to_vec()).is_err());
            }
            for at in 0..file.len() {
                for flip in [0x01, 0x80, 0xff] {
                    let mut damaged = file.clone();
                    damaged[at] ^= flip;
                    // read_table catches what polars-parquet would panic on: a panic
                    // escaping here fails the test.
                    if let Ok(table) = read_table(Path::new("d.parquet"), damaged) {
                        assert!(table.columns.iter().all(|(_, v)| v.len() == table.rows()));
                    }
                }
            }
        }
    }
}
