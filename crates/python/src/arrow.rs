//! Tables across the boundary as Arrow, through pyo3-arrow's PyCapsule interface: a
//! finished table of the engine goes out as one record batch (its metadata as the schema's,
//! as in the Parquet files), and any Arrow table coming in (pyarrow, polars, DuckDB, pandas
//! through pyarrow) is read column by column into the codecs' plain `Table`.

use std::collections::HashMap;
use std::sync::Arc;

use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, Float64Type, Int32Type, Int64Type, UInt32Type};
use arrow_array::{ArrayRef, Float64Array, RecordBatch, StringArray, UInt32Array};
use arrow_schema::{DataType, Field, Schema};
use boresight_formats::{Table, Values};
use pyo3::prelude::*;
use pyo3_arrow::PyTable;

use crate::errors;

/// The engine's table as an Arrow table (f64, u32 and utf8 columns; a missing number as
/// null), its metadata the schema's.
pub fn to_arrow(table: Table) -> PyResult<PyTable> {
    let mut fields = Vec::with_capacity(table.columns.len());
    let mut arrays: Vec<ArrayRef> = Vec::with_capacity(table.columns.len());
    for (name, values) in table.columns {
        let (data_type, nullable, array): (DataType, bool, ArrayRef) = match values {
            Values::F64(v) => (DataType::Float64, false, Arc::new(Float64Array::from(v))),
            Values::OptF64(v) => (DataType::Float64, true, Arc::new(Float64Array::from(v))),
            Values::U32(v) => (DataType::UInt32, false, Arc::new(UInt32Array::from(v))),
            Values::Str(v) => (DataType::Utf8, false, Arc::new(StringArray::from(v))),
        };
        fields.push(Field::new(name, data_type, nullable));
        arrays.push(array);
    }
    let metadata: HashMap<String, String> = table.metadata.into_iter().collect();
    let schema = Arc::new(Schema::new_with_metadata(fields, metadata));
    let batch = RecordBatch::try_new(schema.clone(), arrays)
        .map_err(|e| errors::argument(format!("building the Arrow table: {e}")))?;
    PyTable::try_new(vec![batch], schema)
}

/// An Arrow table as the engine's: numeric columns (floats, integers) as f64, text as text;
/// a null number as missing. `what` names the table in errors.
pub fn from_arrow(table: PyTable, what: &str) -> PyResult<Table> {
    let (batches, schema) = table.into_inner();
    let mut out = Table::default();
    for (k, field) in schema.fields().iter().enumerate() {
        let name = field.name();
        let values = match field.data_type() {
            DataType::Utf8 | DataType::LargeUtf8 | DataType::Utf8View => {
                let mut v = Vec::new();
                for b in &batches {
                    let column = arrow_cast_to_strings(b.column(k));
                    v.extend(column);
                }
                Values::Str(v)
            }
            t if t.is_numeric() => {
                let mut v: Vec<Option<f64>> = Vec::new();
                for b in &batches {
                    v.extend(numbers(b.column(k)).ok_or_else(|| {
                        errors::input(format!(
                            "{what}: column '{name}' has type {t}, not a number"
                        ))
                    })?);
                }
                if v.iter().all(Option::is_some) {
                    Values::F64(v.into_iter().flatten().collect())
                } else {
                    Values::OptF64(v)
                }
            }
            t => {
                return Err(errors::input(format!(
                    "{what}: column '{name}' has type {t}: numbers or text only"
                )));
            }
        };
        out.push(name, values);
    }
    out.metadata = schema
        .metadata()
        .iter()
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect();
    Ok(out)
}

/// A numeric column as optional f64s; `None` for a type read neither way.
fn numbers(column: &ArrayRef) -> Option<Vec<Option<f64>>> {
    let v: Vec<Option<f64>> = match column.data_type() {
        DataType::Float64 => column.as_primitive::<Float64Type>().iter().collect(),
        DataType::Float32 => column
            .as_primitive::<Float32Type>()
            .iter()
            .map(|x| x.map(f64::from))
            .collect(),
        DataType::Int64 => column
            .as_primitive::<Int64Type>()
            .iter()
            .map(|x| x.map(|i| i as f64))
            .collect(),
        DataType::Int32 => column
            .as_primitive::<Int32Type>()
            .iter()
            .map(|x| x.map(f64::from))
            .collect(),
        DataType::UInt32 => column
            .as_primitive::<UInt32Type>()
            .iter()
            .map(|x| x.map(f64::from))
            .collect(),
        _ => return None,
    };
    Some(v)
}

/// A text column's values (a null as empty).
fn arrow_cast_to_strings(column: &ArrayRef) -> Vec<String> {
    match column.data_type() {
        DataType::Utf8 => column
            .as_string::<i32>()
            .iter()
            .map(|s| s.unwrap_or_default().to_string())
            .collect(),
        DataType::LargeUtf8 => column
            .as_string::<i64>()
            .iter()
            .map(|s| s.unwrap_or_default().to_string())
            .collect(),
        _ => column
            .as_string_view()
            .iter()
            .map(|s| s.unwrap_or_default().to_string())
            .collect(),
    }
}
