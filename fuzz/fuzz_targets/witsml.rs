//! The WITSML 1.4.1.1 reader (any command that reads a survey or a golden file): a document
//! that reads must write back to one that reads to the same table.
#![no_main]

use boresight_formats::{survey_from_bytes, witsml_table, write_witsml};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("fuzz.xml");
    let _ = survey_from_bytes(path, data.to_vec());
    let Ok(table) = witsml_table(path, data) else {
        return;
    };
    let mut out = Vec::new();
    assert!(write_witsml(&table, &mut out, path).is_ok());
    let again = witsml_table(path, &out);
    assert!(
        again.as_ref().is_ok_and(|t| t.columns == table.columns),
        "a document read and written again does not read back the same: {again:?}"
    );
});
