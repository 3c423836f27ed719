//! `boresight process`, `simulate` and `inspect` on the bundled demo logs.

use crate::util::{Csv, boresight, circular, fixture, fixtures};

fn process(log: &str, extra: &[&str]) -> (Csv, String) {
    let out = boresight()
        .args([
            "process",
            log,
            "--calibration",
            &fixture("solve/probe.toml"),
        ])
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
    let o = out.get_output();
    (
        Csv::parse(&String::from_utf8_lossy(&o.stdout)),
        String::from_utf8_lossy(&o.stderr).to_string(),
    )
}

/// The tolerances of the process issue, against the truth the log was simulated from.
fn assert_meets_truth(got: &Csv, truth: &Csv) {
    assert_eq!(got.rows.len(), truth.rows.len(), "station count");
    let (md, tmd) = (got.col("md"), truth.col("md"));
    let (inc, tinc) = (got.col("inc"), truth.col("inc"));
    let (azi, tazi) = (got.col("azi"), truth.col("azi"));
    for i in 0..md.len() {
        assert!((md[i] - tmd[i]).abs() <= 0.05, "MD {} vs {}", md[i], tmd[i]);
        assert!(
            (inc[i] - tinc[i]).abs() <= 0.01,
            "inc at {}: {} vs {}",
            md[i],
            inc[i],
            tinc[i]
        );
        if tinc[i] > 5.0 {
            assert!(
                circular(azi[i], tazi[i]) <= 0.03,
                "azi at {}: {} vs {}",
                md[i],
                azi[i],
                tazi[i]
            );
        }
    }
    let (dip, tdip) = (got.text("dip"), truth.text("dip"));
    for (a, b) in dip.iter().zip(&tdip).filter(|(a, _)| !a.is_empty()) {
        let (a, b): (f64, f64) = (a.parse().expect("dip"), b.parse().expect("dip"));
        assert!((a - b).abs() <= 0.02, "dip {a} vs {b}");
    }
    for c in ["tvd", "north", "east"] {
        for (a, b) in got.col(c).iter().zip(truth.col(c)) {
            assert!((a - b).abs() <= 0.5, "{c}: {a} vs {b}");
        }
    }
}

#[test]
fn every_format_meets_the_truth() {
    for (log, truth) in [
        ("logs/demo.csv", "logs/demo.truth.csv"),
        ("logs/demo_json.mcap", "logs/demo_json.truth.csv"),
        ("logs/demo_ros2.mcap", "logs/demo_ros2.truth.csv"),
    ] {
        let (got, stderr) = process(&fixture(log), &[]);
        assert_eq!(
            got.header,
            [
                "md", "inc", "azi", "tvd", "north", "east", "dls", "vsec", "toolface", "azi_mag",
                "dip", "g_total", "b_total", "temp", "samples", "qc"
            ]
        );
        assert_meets_truth(&got, &Csv::read(&fixtures().join(truth)));
        assert!(stderr.contains("40 stations"), "{stderr}");
        // Vertical stations (inc < 0.5°) are flagged, the rest pass.
        let qc = got.text("qc");
        let inc = got.col("inc");
        for (q, i) in qc.iter().zip(&inc).skip(1) {
            assert_eq!(q == "LOWINC", *i < 0.5, "{q} at inc {i}");
        }
    }
}

#[test]
fn a_log_cut_at_60_percent_gives_its_complete_stations() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bytes = std::fs::read(fixtures().join("logs/demo_ros2.mcap")).expect("log");
    let cut = dir.path().join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() * 6 / 10]).expect("write");
    let (got, stderr) = process(&cut.display().to_string(), &[]);
    assert!(
        stderr.contains("warning") && stderr.contains("cut short"),
        "{stderr}"
    );
    let truth = Csv::read(&fixtures().join("logs/demo_ros2.truth.csv"));
    let n = got.rows.len();
    assert!(n > 10 && n < truth.rows.len(), "{n}");
    // Every complete station is there and right; the last may be flagged TRUNCATED.
    for (a, b) in got.col("md").iter().zip(truth.col("md")) {
        assert!((a - b).abs() <= 0.05);
    }
    let qc = got.text("qc");
    assert!(qc[..n - 1].iter().all(|q| !q.contains("TRUNCATED")));
}

#[test]
fn several_logs_go_to_a_folder_and_a_bad_one_does_not_stop_the_others() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "time_s,gx\n0,1\n").expect("write");
    let out = dir.path().join("out");
    let assert = boresight()
        .args([
            "process",
            &fixture("logs/demo.csv"),
            &fixture("logs/demo_json.mcap"),
        ])
        .arg(&bad)
        .args([
            "--calibration",
            &fixture("solve/probe.toml"),
            "--declination",
            "3.5",
            "--format",
            "parquet",
            "-o",
        ])
        .arg(&out)
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert!(
        stderr.contains("bad.csv") && stderr.contains("1 of 3 logs failed"),
        "{stderr}"
    );
    assert!(out.join("demo.parquet").exists() && out.join("demo_json.parquet").exists());
    assert!(!out.join("bad.parquet").exists());
}

#[test]
fn stations_out_reads_back_through_solve() {
    let dir = tempfile::tempdir().expect("tempdir");
    let stations = dir.path().join("stations.csv");
    let (got, _) = process(
        &fixture("logs/demo_json.mcap"),
        &["--stations-out", &stations.display().to_string()],
    );
    let out = boresight()
        .args(["solve"])
        .arg(&stations)
        .args([
            "--calibration",
            &fixture("solve/probe.toml"),
            "--declination",
            "3.5",
            "-o",
            "-",
        ])
        .assert()
        .success();
    let solved = Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout));
    // process inserts the tie-in row; the stations are the rest, with the same angles.
    assert_eq!(solved.rows.len() + 1, got.rows.len());
    for (a, b) in solved.col("azi").iter().zip(&got.col("azi")[1..]) {
        assert!(circular(*a, *b) < 1e-9);
    }
}

#[test]
fn simulate_is_deterministic_and_inspect_describes_the_log() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = |name: &str| {
        let p = dir.path().join(name);
        boresight()
            .args([
                "simulate",
                "--stop-every",
                "100",
                "--rate",
                "10",
                "--speed",
                "5",
                "--format",
                "ros2",
                "--seed",
                "3",
                "-o",
            ])
            .arg(&p)
            .assert()
            .success();
        std::fs::read(&p).expect("log")
    };
    let (a, b) = (run("a.mcap"), run("b.mcap"));
    assert_eq!(a, b);
    assert!(dir.path().join("a.truth.csv").exists());
    let out = boresight()
        .args(["inspect"])
        .arg(dir.path().join("a.mcap"))
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    for needle in [
        "MCAP",
        "/imu",
        "sensor_msgs/msg/Imu",
        "10.00 Hz",
        "-> depth",
        "stills found: 12",
    ] {
        assert!(text.contains(needle), "{needle} in {text}");
    }
    let out = boresight()
        .args(["inspect", "--json"])
        .arg(dir.path().join("a.mcap"))
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
    assert_eq!(v["format"], "mcap");
    assert_eq!(v["stills"].as_array().map(Vec::len), Some(12));
    assert_eq!(v["md_max"], 1200.0);
}

#[test]
fn parquet_output_of_process_has_the_columns_and_settings() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("demo.parquet");
    boresight()
        .args([
            "process",
            &fixture("logs/demo.csv"),
            "--calibration",
            &fixture("solve/probe.toml"),
        ])
        .args(["--declination", "3.5", "-o"])
        .arg(&out)
        .assert()
        .success();
    let bytes = std::fs::read(&out).expect("parquet");
    let text = String::from_utf8_lossy(&bytes);
    for key in [
        "declination_deg",
        "model",
        "exact",
        "units",
        "calibration",
        "samples",
        "qc",
    ] {
        assert!(text.contains(key), "{key}");
    }
    // The same numbers as the CSV output, to the last bit.
    let csv = dir.path().join("demo.csv");
    boresight()
        .args([
            "process",
            &fixture("logs/demo.csv"),
            "--calibration",
            &fixture("solve/probe.toml"),
        ])
        .args(["--declination", "3.5", "-o"])
        .arg(&csv)
        .assert()
        .success();
    crate::util::assert_same_numbers(&out, &csv);
}

/// Logs written by the official Python MCAP writers: three stations, exact readings.
#[test]
fn logs_from_the_official_python_writers() {
    let truth = Csv::read(&fixtures().join("interop/truth.csv"));
    for log in ["interop/python_json.mcap", "interop/python_ros2.mcap"] {
        let out = boresight()
            .args(["process", &fixture(log), "--min-still", "4", "-o", "-"])
            .assert()
            .success();
        let got = Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout));
        // The tie-in row, then the three stations.
        assert_eq!(got.rows.len(), 4, "{log}");
        for (name, wrap) in [
            ("md", false),
            ("inc", false),
            ("azi_mag", true),
            ("toolface", true),
        ] {
            let g: Vec<f64> = got.text(name)[1..]
                .iter()
                .map(|v| v.parse().expect("number"))
                .collect();
            for (a, b) in g.iter().zip(truth.col(name)) {
                let d = if wrap { circular(*a, b) } else { (a - b).abs() };
                assert!(d < 1e-9, "{log} {name}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn continuous_mode_gives_one_station_per_depth_bin() {
    let (got, _) = process(&fixture("logs/demo.csv"), &["--stations", "every:100"]);
    // 0-1200 m in 100 m bins: 12 bins (the last holds only TD), the tie-in row first.
    let md = got.col("md");
    assert!((12..=14).contains(&md.len()), "{md:?}");
    assert!(md.windows(2).all(|w| w[1] - w[0] > 50.0), "{md:?}");
}

/// `-o - | head`: a reader that stops after a few lines is not an error (it was: "standard
/// output: Broken pipe", exit 2).
#[test]
fn a_reader_that_stops_early_is_not_an_error() {
    use std::io::Read;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_boresight"))
        .args([
            "trajectory",
            &fixture("reference/wellpathpy_well-9H_full.csv"),
            "--units",
            "ft",
            "--step",
            "0.5",
            "-o",
            "-",
        ])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn"); // ok: test
    let mut first = [0u8; 64];
    child
        .stdout
        .take()
        .expect("stdout") // ok: test
        .read_exact(&mut first)
        .expect("the header"); // ok: test
    // The pipe is closed here, with most of the 16 000 rows unwritten.
    let out = child.wait_with_output().expect("wait"); // ok: test
    assert!(first.starts_with(b"md,inc,azi"));
    assert!(
        out.status.success(),
        "{}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}
