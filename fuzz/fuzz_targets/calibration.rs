//! The calibration TOML: whatever reads must build a probe or be refused by name, a
//! probe that builds must write back to a file that reads and builds the same, and an
//! `[uncertainty]` section that reads must write back to the same numbers.
#![no_main]

use boresight_formats::{calibration_from_toml, calibration_toml};
use boresight_solver::ProbeModel;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(spec) = calibration_from_toml(text, "fuzz.toml".as_ref()) else {
        return;
    };
    if let Some(u) = &spec.uncertainty {
        let mut only = model_free(&spec);
        only.uncertainty = Some(u.clone());
        let back = calibration_from_toml(&calibration_toml(&only), "section.toml".as_ref())
            .map(|s| s.uncertainty);
        let same = match &back {
            Ok(Some(b)) => {
                b.parameters == u.parameters
                    && b.covariance == u.covariance
                    && b.values == u.values
                    && b.stills == u.stills
            }
            _ => false,
        };
        assert!(same, "an [uncertainty] section does not read back: {back:?}");
    }
    let Ok(model) = ProbeModel::from_spec(&spec) else {
        return;
    };
    let written = calibration_toml(&model.to_spec());
    let again = calibration_from_toml(&written, "again.toml".as_ref())
        .map_err(|e| e.to_string())
        .and_then(|s| ProbeModel::from_spec(&s).map_err(|e| e.to_string()));
    assert!(
        again.is_ok(),
        "a written calibration does not read back: {again:?}\n{written}"
    );
});

/// The spec's triads as read, without the section.
fn model_free(spec: &boresight_types::calibration::CalibrationSpec) -> boresight_types::calibration::CalibrationSpec {
    boresight_types::calibration::CalibrationSpec {
        uncertainty: None,
        ..spec.clone()
    }
}
