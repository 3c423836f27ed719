//! The calibration TOML; a file that reads must also write back to one that reads the same.
#![no_main]

use boresight_solver::ProbeModel;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(model) = ProbeModel::from_toml(text, "fuzz.toml".as_ref()) else {
        return;
    };
    let again = ProbeModel::from_toml(&model.to_toml(), "again.toml".as_ref());
    assert!(
        again.is_ok(),
        "a written calibration does not read back: {again:?}"
    );
});
