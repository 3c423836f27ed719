//! `boresight solve` against readings made by an independent implementation
//! (scripts/make_solve_fixture.py, pure Python).

use crate::util::{Csv, boresight, circular, fixture};

fn solve(extra: &[&str]) -> Csv {
    let out = boresight()
        .args(["solve", &fixture("solve/stations.csv")])
        .args(["--calibration", &fixture("solve/probe.toml")])
        .args([
            "--declination",
            "3.5",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
        ])
        .args(extra)
        .args(["-o", "-"])
        .assert()
        .success();
    Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout))
}

#[test]
fn exact_solve_recovers_the_attitudes_of_a_tilted_misaligned_probe() {
    let got = solve(&[]);
    let truth = Csv::read(&crate::util::fixtures().join("solve/truth.csv"));
    assert_eq!(
        got.header,
        [
            "md", "inc", "azi", "toolface", "azi_mag", "dip", "g_total", "b_total", "temp", "qc"
        ]
    );
    assert_eq!(got.rows.len(), truth.rows.len());
    // Readings printed at full f64 precision: angles come back to ~1e-12°; 1e-9° holds.
    for (name, wrap) in [
        ("inc", false),
        ("azi", true),
        ("toolface", true),
        ("azi_mag", true),
        ("dip", false),
    ] {
        for (a, b) in got.col(name).iter().zip(truth.col(name)) {
            let d = if wrap { circular(*a, b) } else { (a - b).abs() };
            assert!(d < 1e-9, "{name}: {a} vs {b}");
        }
    }
    for (a, b) in got.col("b_total").iter().zip(truth.col("b_total")) {
        assert!((a - b).abs() < 1e-6);
    }
    assert_eq!(got.col("md"), truth.col("md"));
    assert_eq!(got.col("temp")[1], 40.9);
    // Every station passes but those whose axis lies within 15° of horizontal magnetic
    // east-west (`EW`: 1 - sin²I·sin²Am < sin²15°), the last seven of this well.
    let (inc, azi_mag) = (truth.col("inc"), truth.col("azi_mag"));
    for (k, flags) in got.text("qc").iter().enumerate() {
        let s = inc[k].to_radians().sin() * azi_mag[k].to_radians().sin();
        let ew = 1.0 - s * s < 15f64.to_radians().sin().powi(2);
        assert_eq!(flags, if ew { "EW" } else { "" }, "station {k}");
    }
    assert_eq!(got.text("qc").iter().filter(|f| *f == "EW").count(), 7);
}

#[test]
fn paper_eq10_reproduces_the_printed_formula() {
    let got = solve(&["--model", "paper-eq10"]);
    let truth = Csv::read(&crate::util::fixtures().join("solve/truth.csv"));
    for (a, b) in got.col("azi_mag").iter().zip(truth.col("azi_mag_eq10")) {
        assert!(circular(*a, b) < 1e-9, "{a} vs {b}");
    }
    for (a, b) in got.col("dip").iter().zip(truth.col("dip_eq10")) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
}

#[test]
fn paper_eq10_reports_its_difference_from_the_exact_solve() {
    boresight()
        .args(["solve", &fixture("solve/stations.csv")])
        .args([
            "--calibration",
            &fixture("solve/probe.toml"),
            "--model",
            "paper-eq10",
            "-o",
            "-",
        ])
        .assert()
        .success()
        .stderr(predicates::str::contains(
            "paper-eq10 azimuth differs from the exact solve by up to",
        ));
}

#[test]
fn qc_flags_and_strict() {
    // A wrong reference field: every station fails B and DIP; --strict exits 3.
    let out = boresight()
        .args(["solve", &fixture("solve/stations.csv")])
        .args(["--calibration", &fixture("solve/probe.toml")])
        .args([
            "--ref-b-total",
            "48000",
            "--ref-dip",
            "60",
            "--low-inc",
            "1.0",
            "-o",
            "-",
        ])
        .assert()
        .success();
    let csv = Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout));
    let qc = csv.text("qc");
    assert_eq!(qc[0], "B;DIP;LOWINC");
    assert!(
        qc[1..].iter().all(|q| q == "B;DIP" || q == "B;DIP;EW"),
        "{qc:?}"
    );
    boresight()
        .args([
            "solve",
            &fixture("solve/stations.csv"),
            "--strict",
            "--ref-b-total",
            "48000",
            "-o",
            "-",
        ])
        .assert()
        .code(3);
}

#[test]
fn ideal_probe_without_calibration_is_off_by_the_misalignment() {
    // Without the probe's model the same readings give a visibly wrong azimuth.
    let got = solve(&[]);
    let out = boresight()
        .args([
            "solve",
            &fixture("solve/stations.csv"),
            "--declination",
            "3.5",
            "-o",
            "-",
        ])
        .assert()
        .success();
    let ideal = Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout));
    let worst = got
        .col("azi")
        .iter()
        .zip(ideal.col("azi"))
        .map(|(a, b)| circular(*a, b))
        .fold(0.0, f64::max);
    assert!(worst > 5.0, "{worst}");
}

#[test]
fn writes_json_and_parquet() {
    let dir = tempfile::tempdir().expect("tempdir");
    for ext in ["json", "parquet", "csv"] {
        let path = dir.path().join(format!("out.{ext}"));
        boresight()
            .args(["solve", &fixture("solve/stations.csv")])
            .args(["--calibration", &fixture("solve/probe.toml"), "-o"])
            .arg(&path)
            .assert()
            .success();
        assert!(std::fs::metadata(&path).expect("written").len() > 100);
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("out.json")).expect("json"))
            .expect("valid JSON");
    let records = json.as_array().expect("a list of records");
    assert_eq!(records.len(), 40);
    assert!(records[0]["inc"].is_f64() && records[0]["qc"].is_string());
    // The three files carry the same numbers: check reads each against the CSV.
    for ext in ["json", "parquet"] {
        crate::util::assert_same_numbers(
            &dir.path().join(format!("out.{ext}")),
            &dir.path().join("out.csv"),
        );
    }
}
