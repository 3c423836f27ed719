//! Continuous logging (`--stations every:M`, docs/model.md#stations-while-moving) of a tool that moves, spins
//! and shakes: logs of the Rust simulator (two seeds) and of an independent Python one
//! (scripts/make_continuous_fixture.py) against the truth, per bin.

use std::path::Path;

use crate::util::{Csv, boresight, circular, fixture, fixtures};

fn process(log: &str) -> (Csv, String) {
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
        .args(["--stations", "every:10", "-o", "-"])
        .assert()
        .success();
    let o = out.get_output();
    (
        Csv::parse(&String::from_utf8_lossy(&o.stdout)),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// A truth column linearly interpolated at `md` (the truth is dense and smooth).
fn at(truth: &Csv, name: &str, md: f64) -> f64 {
    let mds = truth.col("md");
    // Empty cells (the tie-in row's dip) read as NaN, which `f64::max` passes over.
    let v: Vec<f64> = truth
        .text(name)
        .iter()
        .map(|c| c.parse().unwrap_or(f64::NAN))
        .collect();
    let k = mds.partition_point(|m| *m <= md).clamp(1, mds.len() - 1);
    let f = (md - mds[k - 1]) / (mds[k] - mds[k - 1]);
    if name == "azi" {
        let d = (v[k] - v[k - 1] + 540.0).rem_euclid(360.0) - 180.0;
        return v[k - 1] + f * d;
    }
    v[k - 1] + f * (v[k] - v[k - 1])
}

/// Worst inclination (above 5°), azimuth (above 10°), dip and position errors, and the
/// largest noise floors of inclination and dip.
fn errors(got: &Csv, truth: &Csv) -> [f64; 6] {
    let mut w = [0.0f64; 6];
    let md = got.col("md");
    let text = |name: &str| got.text(name);
    let (inc, azi, dip) = (text("inc"), text("azi"), text("dip"));
    let (tvd, north, east) = (got.col("tvd"), got.col("north"), got.col("east"));
    let (fi, fd) = (text("inc_floor"), text("dip_floor"));
    for k in 1..md.len() {
        let t_inc = at(truth, "inc", md[k]);
        let num = |s: &str| s.parse::<f64>().unwrap_or(f64::NAN);
        if t_inc > 5.0 {
            w[0] = w[0].max((num(&inc[k]) - t_inc).abs());
        }
        if t_inc > 10.0 {
            w[1] = w[1].max(circular(num(&azi[k]), at(truth, "azi", md[k])));
        }
        w[2] = w[2].max((num(&dip[k]) - at(truth, "dip", md[k])).abs());
        let d = [
            tvd[k] - at(truth, "tvd", md[k]),
            north[k] - at(truth, "north", md[k]),
            east[k] - at(truth, "east", md[k]),
        ];
        w[3] = w[3].max((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt());
        w[4] = w[4].max(num(&fi[k]));
        w[5] = w[5].max(num(&fd[k]));
    }
    w
}

fn check_bounds(name: &str, w: [f64; 6]) {
    let [inc, azi, dip, pos, floor_inc, floor_dip] = w;
    assert!(
        inc < 0.15 && azi < 0.3 && dip < 0.1 && pos < 1.5,
        "{name}: inc {inc}°, azi {azi}°, dip {dip}°, position {pos} m"
    );
    // And the errors are those of the bins' own noise (a few floors at most).
    assert!(
        inc < 6.0 * floor_inc && dip < 6.0 * floor_dip,
        "{name}: {w:?}"
    );
}

#[test]
fn a_spinning_shaking_tool_is_surveyed_to_its_noise_floor() {
    // The bundled log, and one more seed of the same run.
    let dir = tempfile::tempdir().expect("tempdir");
    let log2 = dir.path().join("seed9.mcap");
    boresight()
        .args([
            "simulate",
            "--plan",
            &fixture("logs/demo_continuous.plan.csv"),
        ])
        .args([
            "--calibration",
            &fixture("solve/probe.toml"),
            "--declination",
            "3.5",
        ])
        .args([
            "--stop-every",
            "100000",
            "--speed",
            "0.5",
            "--toolface-rate",
            "3",
        ])
        .args([
            "--vibration-g",
            "0.01",
            "--moving-noise-nt",
            "40",
            "--rate",
            "25",
        ])
        .args([
            "--truth-every",
            "10",
            "--format",
            "ros2",
            "--seed",
            "9",
            "-o",
        ])
        .arg(&log2)
        .assert()
        .success();
    for (log, truth) in [
        (
            fixture("logs/demo_continuous.mcap"),
            fixtures().join("logs/demo_continuous.truth.csv"),
        ),
        (
            log2.display().to_string(),
            dir.path().join("seed9.truth.csv"),
        ),
    ] {
        let (got, stderr) = process(&log);
        assert_eq!(got.rows.len(), 61, "{stderr}");
        for col in ["rejected", "inc_floor", "azi_floor", "dip_floor"] {
            assert!(got.header.contains(&col.to_string()), "{:?}", got.header);
        }
        // No station fails gravity, field or dip: the spin no longer shrinks the vectors.
        for flags in got.text("qc") {
            assert!(
                !flags.split(';').any(|f| ["G", "B", "DIP"].contains(&f)),
                "{flags}"
            );
        }
        check_bounds(&log, errors(&got, &Csv::read(Path::new(&truth))));
    }
}

#[test]
fn an_independent_log_with_winch_jerks_meets_its_truth() {
    let (got, stderr) = process(&fixture("logs/continuous_py.csv"));
    let truth = Csv::read(&fixtures().join("logs/continuous_py.truth.csv"));
    check_bounds("continuous_py", errors(&got, &truth));
    // The 2 s jerks every 50 s are left out (100 samples of a bin); the 8 s jerk at MD
    // 200-204 leaves its bin MOVING, its MD the mean of the samples it kept.
    let (md, rejected, qc) = (got.col("md"), got.col("rejected"), got.text("qc"));
    let moving: Vec<usize> = (0..md.len())
        .filter(|&k| qc[k].contains("MOVING"))
        .collect();
    assert_eq!(moving.len(), 1, "{qc:?}\n{stderr}");
    let k = moving[0];
    assert!(
        (md[k] - 206.7).abs() < 0.5 && rejected[k] > 300.0,
        "{} {}",
        md[k],
        rejected[k]
    );
    let jerked = (0..md.len())
        .filter(|&k| (80.0..=100.0).contains(&rejected[k]))
        .count();
    assert!(jerked >= 8, "{rejected:?}");
}
