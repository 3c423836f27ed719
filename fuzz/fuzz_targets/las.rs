//! LAS 2.0 surveys: the table reader and the survey reader over any bytes.
#![no_main]

use boresight_formats::{survey_from_bytes, table_from_bytes};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = table_from_bytes("fuzz.las".as_ref(), data.to_vec());
    let _ = survey_from_bytes("fuzz.las".as_ref(), data.to_vec());
});
