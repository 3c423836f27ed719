//! Parquet for tables of plain numbers (a trajectory is eight f64 columns), written page by
//! page with polars' own page-level writer.
//!
//! polars' DataFrame `ParquetWriter` (no longer built) probed every column for a
//! dictionary (a cardinality estimate over all values) and computed min/max with a scalar
//! loop; for a million-station
//! trajectory those and its copies were most of the run. Here each page is the column's
//! bytes as they are (PLAIN, the doubles little-endian), snappy-compressed, with min/max
//! statistics from one pass; the columns of a row group are encoded in parallel while the
//! row group before is written. Columns are REQUIRED (a trajectory has no missing values).
//! Tables with text or missing values go through polars-parquet's Arrow row-group writer
//! (`parquet_table.rs`).

use std::io::Write;

use polars_parquet::parquet::CowBuffer;
use polars_parquet::parquet::compression::{Compression, CompressionOptions, compress};
use polars_parquet::parquet::metadata::{KeyValue, SchemaDescriptor};
use polars_parquet::parquet::page::{
    CompressedDataPage, CompressedPage, DataPageHeader, DataPageHeaderV1, FormatEncoding,
};
use polars_parquet::parquet::schema::Repetition;
use polars_parquet::parquet::schema::types::{ParquetType, PhysicalType, PrimitiveType};
use polars_parquet::parquet::statistics::PrimitiveStatistics;
use polars_parquet::parquet::write::{
    DynIter, DynStreamingIterator, FileWriter, Version, WriteOptions,
};
use polars_parquet::parquet::{error::ParquetError, fallible_streaming_iterator};

type Result<T> = std::result::Result<T, ParquetError>;
use rayon::prelude::*;

/// Rows per row group and values per page (512 KiB of doubles): two row groups are in
/// memory at a time, so smaller groups mean less fresh memory (97 against 116 MB peak for
/// a million stations, at the same speed).
const ROW_GROUP: usize = 1 << 17;
const PAGE: usize = 1 << 16;

/// Writes named f64 columns of equal length, with `metadata` as key-value metadata.
pub fn write_f64_columns(
    columns: &[(String, Vec<f64>)],
    metadata: &[(String, String)],
    out: impl Write + Send,
) -> Result<()> {
    let rows = columns.first().map_or(0, |(_, v)| v.len());
    let fields = columns
        .iter()
        .map(|(name, _)| {
            let mut t = PrimitiveType::from_physical(name.as_str().into(), PhysicalType::Double);
            t.field_info.repetition = Repetition::Required;
            ParquetType::PrimitiveType(t)
        })
        .collect();
    let schema = SchemaDescriptor::new("table".into(), fields);
    let options = WriteOptions {
        write_statistics: true,
        version: Version::V1,
    };
    let descriptors: Vec<_> = schema
        .columns()
        .iter()
        .map(|c| c.descriptor.clone())
        .collect();
    let created_by = format!("boresight {}", env!("CARGO_PKG_VERSION"));
    let mut writer = FileWriter::new(out, schema, options, Some(created_by));
    let groups: Vec<std::ops::Range<usize>> = (0..rows.div_ceil(ROW_GROUP))
        .map(|g| g * ROW_GROUP..((g + 1) * ROW_GROUP).min(rows))
        .collect();
    let encode = |range: &std::ops::Range<usize>| -> Result<Vec<Vec<CompressedPage>>> {
        columns
            .par_iter()
            .zip(&descriptors)
            .map(|((_, values), descriptor)| {
                values[range.clone()]
                    .chunks(PAGE)
                    .map(|page| data_page(page, descriptor))
                    .collect()
            })
            .collect()
    };
    // Encode row group k + 1 while row group k is written.
    let mut pending = groups.first().map(encode).transpose()?;
    for k in 0..groups.len() {
        let encoded = pending
            .take()
            .ok_or_else(|| ParquetError::OutOfSpec("a row group was not encoded".into()))?;
        let (written, next) = rayon::join(
            || write_row_group(&mut writer, groups[k].len(), encoded),
            || groups.get(k + 1).map(encode).transpose(),
        );
        written?;
        pending = next?;
    }
    let key_values = metadata
        .iter()
        .map(|(key, value)| KeyValue {
            key: key.clone(),
            value: Some(value.clone()),
        })
        .collect();
    writer.end(Some(key_values))?;
    Ok(())
}

fn write_row_group<W: Write>(
    writer: &mut FileWriter<W>,
    rows: usize,
    columns: Vec<Vec<CompressedPage>>,
) -> Result<()> {
    let group = DynIter::new(columns.iter().map(|pages| {
        Ok(DynStreamingIterator::new(
            fallible_streaming_iterator::convert(pages.iter().map(Ok::<_, ParquetError>)),
        ))
    }));
    writer.write(rows as u64, group)?;
    Ok(())
}

/// One PLAIN, snappy-compressed page of doubles with its min/max.
fn data_page(
    values: &[f64],
    descriptor: &polars_parquet::parquet::metadata::Descriptor,
) -> Result<CompressedPage> {
    let plain: &[u8] = bytemuck::cast_slice(values);
    let mut compressed = Vec::new();
    compress(CompressionOptions::Snappy, plain, &mut compressed)?;
    let (min, max) = min_max(values);
    let statistics = PrimitiveStatistics::<f64> {
        primitive_type: descriptor.primitive_type.clone(),
        null_count: Some(0),
        distinct_count: None,
        min_value: min,
        max_value: max,
    };
    let header = DataPageHeaderV1 {
        num_values: values.len() as i32,
        encoding: FormatEncoding::PLAIN,
        definition_level_encoding: FormatEncoding::RLE,
        repetition_level_encoding: FormatEncoding::RLE,
        statistics: Some(statistics.serialize()),
    };
    Ok(CompressedPage::Data(CompressedDataPage::new(
        DataPageHeader::V1(header),
        CowBuffer::Owned(compressed),
        Compression::Snappy,
        plain.len(),
        descriptor.clone(),
        values.len(),
    )))
}

/// Min and max of the numbers that are not NaN (None when there are none), with a zero
/// written as −0.0 for the min and +0.0 for the max, as the Parquet spec asks.
fn min_max(values: &[f64]) -> (Option<f64>, Option<f64>) {
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
    if lo > hi {
        return (None, None); // empty, or NaN only
    }
    let lo = if lo == 0.0 { -0.0 } else { lo };
    let hi = if hi == 0.0 { 0.0 } else { hi };
    (Some(lo), Some(hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_skip_nan_and_sign_zeros() {
        assert_eq!(min_max(&[]), (None, None));
        assert_eq!(min_max(&[f64::NAN]), (None, None));
        let (lo, hi) = min_max(&[0.0, f64::NAN, -0.0]);
        assert!(lo.is_some_and(|v| v == 0.0 && v.is_sign_negative()));
        assert!(hi.is_some_and(|v| v == 0.0 && v.is_sign_positive()));
        assert_eq!(
            min_max(&[3.0, -1.0, f64::NAN, 2.0]),
            (Some(-1.0), Some(3.0))
        );
    }

    #[test]
    fn polars_reads_back_every_bit() {
        // Two row groups and a ragged last page, a NaN, both zeros, the extremes.
        let n = ROW_GROUP + PAGE + 5;
        let a: Vec<f64> = (0..n).map(|i| i as f64 * 0.1).collect();
        let mut b: Vec<f64> = (0..n).map(|i| (i as f64).sin() * 1e300).collect();
        b[7] = f64::NAN;
        b[8] = -0.0;
        b[9] = f64::MIN_POSITIVE;
        b[10] = f64::MAX;
        let columns = vec![("a".to_string(), a), ("b".to_string(), b)];
        let dir = tempfile::tempdir().expect("tempdir"); // ok: test
        let path = dir.path().join("t.parquet");
        let file = std::fs::File::create(&path).expect("create"); // ok: test
        let metadata = vec![("units".to_string(), "m".to_string())];
        write_f64_columns(&columns, &metadata, file).expect("write"); // ok: test
        let table = crate::read::read_table(&path).expect("read"); // ok: test
        assert_eq!(table.rows(), n);
        for ((name, want), (got_name, got)) in columns.iter().zip(&table.columns) {
            assert_eq!(name, got_name);
            let got = got.as_f64().expect("numbers"); // ok: test
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(want), bits(&got), "{name}");
        }
        let bytes = std::fs::read(&path).expect("read"); // ok: test
        assert!(bytes.starts_with(b"PAR1") && bytes.ends_with(b"PAR1"));
        assert!(String::from_utf8_lossy(&bytes).contains("units"));
    }
}
