//! Logs written by the official Python writers (`mcap`, `mcap-ros2-support`; see
//! scripts/make_interop_fixtures.py) read back to the samples the script wrote.

use std::path::PathBuf;

use boresight_reader::ReadOptions;

use crate::common::read;

fn interop(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/interop")
        .join(name)
}

/// samples.csv: timestamp_ns, gx, gy, gz, bx, by, bz, md_m.
fn expected() -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(interop("samples.csv")).expect("samples.csv");
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().expect("number")).collect())
        .collect()
}

fn check(name: &str, rel: f64) {
    let (got, report) = read(&interop(name), &ReadOptions::default()).expect("read");
    let want = expected();
    assert_eq!(got.len(), want.len(), "{name}");
    assert!(
        report.truncation.is_none() && report.warnings.is_empty(),
        "{report:?}"
    );
    for (g, w) in got.iter().zip(&want) {
        assert_eq!(g.t_ns as f64, w[0]);
        let close = |a: f64, b: f64| (a - b).abs() <= rel * b.abs().max(1.0);
        for k in 0..3 {
            assert!(close(g.accel[k], w[1 + k]), "{name}: {g:?} {w:?}");
            assert!(close(g.mag[k], w[4 + k]), "{name}: {g:?} {w:?}");
        }
        // Depth is written at a quarter of the rate and interpolated (linear in the
        // moves, constant at the stops: exact up to rounding).
        assert!(
            (g.md.expect("md") - w[7]).abs() < 1e-9,
            "{name}: {g:?} {w:?}"
        );
    }
}

#[test]
fn python_mcap_json() {
    check("python_json.mcap", 0.0);
}

#[test]
fn python_mcap_ros2() {
    // m/s² and tesla on the way in and out: a few ulps.
    check("python_ros2.mcap", 1e-15);
}
