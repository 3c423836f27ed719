//! The survey reader (what `trajectory` reads): the same bytes as CSV, JSON and WITSML
//! (Parquet is polars' reader, outside these targets: see fuzz/README.md).
#![no_main]

use boresight_formats::survey_from_bytes;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    for name in ["fuzz.csv", "fuzz.json", "fuzz.xml"] {
        if let Ok(survey) = survey_from_bytes(name.as_ref(), data.to_vec()) {
            let rows = survey.md.len();
            assert!(survey.inc.len() == rows && survey.azi.len() == rows);
            let _ = survey.place_of_row(rows.saturating_sub(1));
        }
    }
});
