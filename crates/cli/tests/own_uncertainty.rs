//! The probe's own uncertainty (docs/guide/own-uncertainty.md): `calibrate` keeps the fit's
//! covariance, `process --error-model calibration` and `--calibration-errors` propagate it.

use std::path::Path;

use crate::util::{Csv, boresight, fixture};

/// A stand run of the fixture probe, calibrated into `probe`.
fn calibrated(dir: &Path) -> std::path::PathBuf {
    let stand = dir.join("stand.csv");
    let probe = dir.join("fitted.toml");
    boresight()
        .args([
            "simulate",
            "--stand",
            "72",
            "--stop-seconds",
            "6",
            "--rate",
            "20",
        ])
        .args([
            "--seed",
            "5",
            "--calibration",
            &fixture("solve/probe.toml"),
            "-o",
        ])
        .arg(&stand)
        .assert()
        .success();
    boresight()
        .arg("calibrate")
        .arg(&stand)
        .args(["--ref-b-total", "50000", "--ref-dip", "65", "-o"])
        .arg(&probe)
        .assert()
        .success();
    probe
}

fn process(probe: &Path, extra: &[&str], out: &Path) -> String {
    let done = boresight()
        .args(["process", &fixture("logs/demo_ros2.mcap"), "--calibration"])
        .arg(probe)
        .args([
            "--declination",
            "3.5",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
        ])
        .args(extra)
        .arg("-o")
        .arg(out)
        .assert()
        .success();
    String::from_utf8_lossy(&done.get_output().stderr).to_string()
}

#[test]
fn the_probes_own_terms_propagate_from_its_calibration() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let probe = calibrated(dir.path());
    let toml = std::fs::read_to_string(&probe).expect("written"); // ok: test
    assert!(
        toml.contains("[uncertainty]") && toml.contains("covariance = ["),
        "{toml}"
    );
    let out = dir.path().join("own.csv");
    let sources = dir.path().join("sources.csv");
    let stderr = process(
        &probe,
        &[
            "--error-model",
            "calibration",
            "--error-sources",
            &sources.display().to_string(),
        ],
        &out,
    );
    assert!(!stderr.contains("error"), "{stderr}");
    let t = Csv::read(&out);
    let (md, sh, sl) = (t.col("md"), t.col("sigma_h"), t.col("sigma_l"));
    // Finite, positive below the tie-in, growing down the well; a few mm at 1200 m for a
    // stand this good (the Monte Carlo of the guide checks the size itself).
    assert_eq!(md.last().copied(), Some(1200.0));
    for k in 1..md.len() {
        assert!(
            sh[k].is_finite() && sl[k] > 0.0,
            "row {k}: {} {}",
            sh[k],
            sl[k]
        );
        assert!(sl[k] >= sl[k - 1] - 1e-12, "row {k}");
    }
    let td = sl.last().copied().unwrap_or(f64::NAN);
    assert!(td > 5e-4 && td < 0.05, "lateral 1σ at TD {td} m");
    // The sources: the calibration's eigenvectors (21 parameters) and the noise of each raw axis.
    let s = Csv::read(&sources);
    let names = s.text("source");
    for want in ["CAL01", "CAL21", "NOISE-AX", "NOISE-MZ"] {
        assert!(names.iter().any(|n| n == want), "{want} missing");
    }
    assert!(!names.iter().any(|n| n == "CAL22" || n == "ABZ"));
}

#[test]
fn calibration_errors_replace_the_sensor_terms_of_a_base_model() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let probe = calibrated(dir.path());
    let own = dir.path().join("own.parquet");
    process(
        &probe,
        &["--error-model", "A001Mc", "--calibration-errors"],
        &own,
    );
    let text = String::from_utf8_lossy(&std::fs::read(&own).expect("read")).to_string(); // ok: test
    assert!(text.contains("error_model_replaced"), "no replaced list");
    assert!(
        text.contains("ABXY-TI1S,ABXY-TI2S,ABZ,ASXY-TI1S,ASXY-TI2S,ASXY-TI3S,ASZ,MBXY-TI1S,MBXY-TI2S,MBZ,MSXY-TI1S,MSXY-TI2S,MSXY-TI3S,MSZ"),
        "the 14 sensor terms of A001Mc"
    );
    assert!(text.contains("generic_iscwsa:A001Mc+calibration"));
    // The rest of A001Mc (declination, depth, misalignment) still dominates: the σ moves,
    // but by less than the sensor terms' share.
    let (plain, replaced) = (
        dir.path().join("plain.csv"),
        dir.path().join("replaced.csv"),
    );
    process(&probe, &["--error-model", "A001Mc"], &plain);
    process(
        &probe,
        &["--error-model", "A001Mc", "--calibration-errors"],
        &replaced,
    );
    let td = |p: &Path| {
        Csv::read(p)
            .col("sigma_l")
            .last()
            .copied()
            .unwrap_or(f64::NAN)
    };
    let (a, b) = (td(&plain), td(&replaced));
    assert!(
        b < a && b > 0.5 * a,
        "lateral 1σ at TD: A001Mc {a}, replaced {b}"
    );
}

#[test]
fn a_calibration_without_its_covariance_is_refused_saying_why() {
    let done = boresight()
        .args(["process", &fixture("logs/demo_ros2.mcap"), "--calibration"])
        .arg(fixture("solve/probe.toml"))
        .args(["--error-model", "calibration", "-o", "-"])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&done.get_output().stderr).to_string();
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("probe.toml has no [uncertainty] section")
            && stderr.contains("recalibrate"),
        "{stderr}"
    );
    // Without a calibration, and where no stations are (a station list), it says so too.
    let done = boresight()
        .args(["process", &fixture("logs/demo_ros2.mcap")])
        .args(["--error-model", "calibration", "-o", "-"])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&done.get_output().stderr).to_string();
    assert!(stderr.contains("--calibration"), "{stderr}");
    let done = boresight()
        .args(["trajectory", &fixture("golden/demo.csv")])
        .args(["--error-model", "calibration", "-o", "-"])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&done.get_output().stderr).to_string();
    assert!(stderr.contains("use it with process"), "{stderr}");
}
