//! The well file: whatever reads is a program that can be composed in order (at least one
//! leg, each leg one source, every `to` finite and below the one before, every leg but the
//! last with its `to`, tools on every leg or none), and anything else is refused by an
//! error naming the file.
#![no_main]

use boresight_formats::well_from_toml;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let origin = std::path::Path::new("fuzz/W.toml");
    let well = match well_from_toml(text, origin) {
        Ok(well) => well,
        Err(e) => {
            assert!(e.to_string().starts_with("fuzz/W.toml"), "{e}");
            return;
        }
    };
    assert!(!well.legs.is_empty());
    assert!(!well.name.is_empty());
    assert!(well.slot.iter().all(|v| v.is_finite()));
    let tos: Vec<f64> = well.legs.iter().filter_map(|l| l.to).collect();
    assert!(tos.iter().all(|t| t.is_finite() && *t >= 0.0));
    assert!(tos.windows(2).all(|w| w[1] > w[0]), "{tos:?}");
    assert!(well.legs[..well.legs.len() - 1].iter().all(|l| l.to.is_some()));
    let named = well.legs.iter().filter(|l| l.tool.is_some()).count();
    assert!(named == 0 || named == well.legs.len());
    if let Some(p) = &well.parent {
        assert!(p.kick_off.is_finite() && p.kick_off >= 0.0 && p.file != origin);
    }
});
