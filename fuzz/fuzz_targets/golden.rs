//! `check`'s golden reader and comparison: the same bytes as a CSV, JSON and WITSML table,
//! compared with itself and reported, and written again as WITSML and LAS.
#![no_main]

use boresight_formats::{check, table_from_bytes, write_las, write_witsml};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    for name in ["fuzz.csv", "fuzz.json", "fuzz.xml"] {
        let path = std::path::Path::new(name);
        let Ok(table) = table_from_bytes(path, data.to_vec()) else {
            continue;
        };
        if let Ok(cmp) = check::compare(&table, &table, 0.01, 0.01, 3.0) {
            let _ = check::report(&cmp, "out", "golden", 10);
        }
        let _ = write_witsml(&table, &mut Vec::new(), path);
        let _ = write_las(&table, &mut Vec::new(), path);
    }
});
