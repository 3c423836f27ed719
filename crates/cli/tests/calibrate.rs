//! `boresight calibrate` on simulated stand runs, and the fitted model surveying as well
//! as the true one.

use crate::util::{Csv, boresight, circular, fixture};

#[test]
fn a_stand_run_gives_a_model_that_surveys_like_the_true_one() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = |n: &str| dir.path().join(n);
    // The tilted misaligned probe on a stand: 72 orientations, noise, CSV and MCAP.
    for (log, format) in [("stand.csv", "csv"), ("stand.mcap", "ros2")] {
        boresight()
            .args([
                "simulate",
                "--stand",
                "72",
                "--stop-seconds",
                "6",
                "--rate",
                "20",
                "--seed",
                "11",
            ])
            .args([
                "--calibration",
                &fixture("solve/probe.toml"),
                "--format",
                format,
                "-o",
            ])
            .arg(d(log))
            .assert()
            .success();
        let out = boresight()
            .args(["calibrate"])
            .arg(d(log))
            .args(["--ref-b-total", "50000", "--ref-dip", "65", "-o"])
            .arg(d("fitted.toml"))
            .assert()
            .success();
        let report = String::from_utf8_lossy(&out.get_output().stdout).to_string();
        assert!(
            report.contains("72 stills") && report.contains("before") && report.contains("after"),
            "{report}"
        );
        assert!(report.contains("± "), "{report}");
        let toml = std::fs::read_to_string(d("fitted.toml")).expect("written");
        assert!(
            toml.contains("axes = [") && toml.contains("# beta1 = "),
            "{toml}"
        );
        // The survey run of the same probe, processed with the fitted model.
        let processed = boresight()
            .args(["process", &fixture("logs/demo_ros2.mcap"), "--calibration"])
            .arg(d("fitted.toml"))
            .args(["--declination", "3.5", "-o", "-"])
            .assert()
            .success();
        let got = Csv::parse(&String::from_utf8_lossy(&processed.get_output().stdout));
        let truth = Csv::read(&crate::util::fixtures().join("logs/demo_ros2.truth.csv"));
        assert_eq!(got.rows.len(), truth.rows.len());
        let (inc, tinc) = (got.col("inc"), truth.col("inc"));
        let (azi, tazi) = (got.col("azi"), truth.col("azi"));
        for i in 0..inc.len() {
            assert!(
                (inc[i] - tinc[i]).abs() <= 0.01,
                "{log}: inc {} vs {}",
                inc[i],
                tinc[i]
            );
            if tinc[i] > 5.0 {
                assert!(
                    circular(azi[i], tazi[i]) <= 0.03,
                    "{log}: azi {} vs {}",
                    azi[i],
                    tazi[i]
                );
            }
        }
    }
}

#[test]
fn calibrate_needs_a_reference_and_enough_stills() {
    let dir = tempfile::tempdir().expect("tempdir");
    let log = dir.path().join("few.csv");
    boresight()
        .args([
            "simulate",
            "--stand",
            "5",
            "--stop-seconds",
            "6",
            "--rate",
            "20",
            "-o",
        ])
        .arg(&log)
        .assert()
        .success();
    let out = dir.path().join("p.toml");
    boresight()
        .args(["calibrate"])
        .arg(&log)
        .arg("-o")
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("--ref-b-total"));
    boresight()
        .args(["calibrate"])
        .arg(&log)
        .args(["--ref-b-total", "50000", "--ref-dip", "65", "-o"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("5 stills"));
    assert!(!out.exists());
}
