//! A field's table of wells (what `scan --field` reads from each file): the same bytes as
//! CSV and JSON, split by their `well` column when they have one.
#![no_main]

use boresight_formats::field_wells_from_bytes;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    for name in ["fuzz.csv", "fuzz.json"] {
        if let Ok(wells) = field_wells_from_bytes(name.as_ref(), data.to_vec()) {
            for w in &wells {
                let rows = w.survey.md.len();
                assert!(w.survey.inc.len() == rows && w.survey.azi.len() == rows);
                assert!(!w.name.trim().is_empty());
            }
        }
    }
});
