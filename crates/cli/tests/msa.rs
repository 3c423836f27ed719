//! Multi-station analysis (`--msa`, docs/model.md#multi-station-analysis) on readings made by an independent
//! implementation (scripts/make_msa_fixture.py, pure Python) and on a simulated log: a
//! drill string's axial and cross-axial field is fitted out to the noise, stations near
//! east-west are left out and flagged, an outlier is left out and named, and runs that
//! cannot determine the axial term are refused.

use std::path::Path;

use crate::util::{Csv, boresight, circular, fixture, fixtures};

const REFERENCE: [&str; 6] = [
    "--declination",
    "3.5",
    "--ref-b-total",
    "50000",
    "--ref-dip",
    "65",
];

/// `solve` on a fixture of fixtures/msa, and its stderr.
fn solve(file: &str, extra: &[&str]) -> (Csv, String) {
    let out = boresight()
        .args(["solve", &fixture(&format!("msa/{file}"))])
        .args(["--calibration", &fixture("solve/probe.toml")])
        .args(REFERENCE)
        .args(extra)
        .args(["-o", "-"])
        .assert()
        .success();
    let o = out.get_output();
    (
        Csv::parse(&String::from_utf8_lossy(&o.stdout)),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// Positions of the solved stations by `trajectory`.
fn positions(solved: &Csv, dir: &Path) -> Csv {
    let input = dir.join("solved.csv");
    let mut text = solved.header.join(",") + "\n";
    for r in &solved.rows {
        text += &(r.join(",") + "\n");
    }
    std::fs::write(&input, text).expect("write");
    let out = boresight()
        .arg("trajectory")
        .arg(&input)
        .args(["-o", "-"])
        .assert()
        .success();
    Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout))
}

/// Largest azimuth error (above 5° inclination, leaving out `skip_md`), dip error and
/// position error against the truth.
fn errors(solved: &Csv, traj: &Csv, truth: &Csv, skip_md: f64) -> (f64, f64, f64) {
    let (t_inc, t_azi, t_dip) = (truth.col("inc"), truth.col("azi"), truth.col("dip"));
    let (azi, dip, md) = (solved.col("azi"), solved.col("dip"), solved.col("md"));
    let (mut wa, mut wd) = (0.0f64, 0.0f64);
    for k in 0..md.len() {
        if md[k] == skip_md {
            continue;
        }
        if t_inc[k] > 5.0 {
            wa = wa.max(circular(azi[k], t_azi[k]));
        }
        wd = wd.max((dip[k] - t_dip[k]).abs());
    }
    // The trajectory's first row is the tie-in at MD 0.
    let (tvd, n, e) = (traj.col("tvd"), traj.col("north"), traj.col("east"));
    let (tt, tn, te) = (truth.col("tvd"), truth.col("north"), truth.col("east"));
    let wp = (0..tt.len())
        .map(|k| {
            let d = [tvd[k + 1] - tt[k], n[k + 1] - tn[k], e[k + 1] - te[k]];
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
        })
        .fold(0.0, f64::max);
    (wa, wd, wp)
}

#[test]
fn msa_on_independent_readings_corrects_the_azimuth_to_the_noise() {
    let dir = tempfile::tempdir().expect("tempdir");
    let truth = Csv::read(&fixtures().join("msa/truth.csv"));
    let (raw, raw_log) = solve("stations.csv", &[]);
    let (msa, log) = solve("stations.csv", &["--msa"]);
    // Without --msa: flagged, and the azimuths off by up to a degree.
    assert!(raw_log.contains("flagged (B "), "{raw_log}");
    let (wa, _, wp) = errors(&raw, &positions(&raw, dir.path()), &truth, -1.0);
    assert!(wa > 0.9 && wp > 20.0, "uncorrected: {wa}° {wp} m");
    // With it: the injected 350 nT axial and (25, -40) nT cross-axial field, within a
    // few standard errors, and the truth within 0.05° and 0.5 m at 2.5 km.
    for (term, want) in [("bz", 350.0), ("bx", 25.0), ("by", -40.0)] {
        let line = log
            .lines()
            .find(|l| {
                l.trim_start_matches("msa:")
                    .trim()
                    .starts_with(&format!("{term} ="))
            })
            .unwrap_or_else(|| panic!("{term} not in {log}"));
        let numbers: Vec<f64> = line
            .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
            .filter_map(|w| w.parse().ok())
            .collect();
        let (value, se) = (numbers[0], numbers[1]);
        assert!((value - want).abs() < 4.0 * se + 0.5, "{line}");
    }
    let (wa, wd, wp) = errors(&msa, &positions(&msa, dir.path()), &truth, -1.0);
    assert!(wa < 0.05 && wd < 0.05 && wp < 0.5, "{wa}° {wd}° {wp} m");
    // azi_raw keeps the uncorrected azimuth; QC now flags only the east-west stations.
    assert_eq!(msa.col("azi_raw"), raw.col("azi"));
    let qc = msa.text("qc");
    assert!(qc.iter().all(|f| f.is_empty() || f == "EW"), "{qc:?}");
    assert_eq!(qc.iter().filter(|f| *f == "EW").count(), 13);
    assert!(
        log.contains("left out MD 2500.00: near magnetic east-west"),
        "{log}"
    );
}

#[test]
fn an_outlier_is_left_out_and_named_and_does_not_move_the_fit() {
    let truth = Csv::read(&fixtures().join("msa/truth.csv"));
    let (solved, log) = solve("joint.csv", &["--msa"]);
    assert!(
        log.contains("left out MD 1300.00: outlier: B +678 nT"),
        "{log}"
    );
    let dir = tempfile::tempdir().expect("tempdir");
    let (wa, wd, _) = errors(&solved, &positions(&solved, dir.path()), &truth, 1300.0);
    assert!(wa < 0.05 && wd < 0.05, "{wa}° {wd}°");
    // The joint's own station stays flagged: its field is its own.
    let k = solved
        .col("md")
        .iter()
        .position(|m| *m == 1300.0)
        .expect("station");
    assert!(solved.text("qc")[k].contains('B'));
}

#[test]
fn runs_that_cannot_determine_the_axial_term_are_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out.csv");
    std::fs::write(&out, "precious\n").expect("write");
    let refused = |args: &[&str], needle: &str| {
        let assert = boresight().args(args).arg("-o").arg(&out).assert().code(2);
        let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(needle), "{needle:?} not in {stderr}");
        assert_eq!(std::fs::read_to_string(&out).expect("kept"), "precious\n");
    };
    let ew = fixture("msa/east_west.csv");
    let probe = fixture("solve/probe.toml");
    let mut args = vec!["solve", &ew, "--calibration", &probe, "--msa"];
    args.extend(REFERENCE);
    refused(
        &args,
        "this run has 0 (12 within 15° of east-west, 0 left out otherwise)",
    );
    let stations = fixture("msa/stations.csv");
    refused(
        &["solve", &stations, "--calibration", &probe, "--msa"],
        "needs the reference field",
    );
}

#[test]
fn process_msa_on_a_simulated_interference_run() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let plan = d.join("plan.csv");
    std::fs::write(
        &plan,
        "md,inc,azi\n0,0,0\n300,0,40\n1000,50,40\n1600,50,70\n2500,70,120\n",
    )
    .expect("plan");
    let log = d.join("run.mcap");
    let probe = fixture("solve/probe.toml");
    boresight()
        .args(["simulate", "--plan"])
        .arg(&plan)
        .args(["--calibration", &probe, "--declination", "3.5"])
        .args([
            "--interference",
            "300,-35,20",
            "--format",
            "ros2",
            "--seed",
            "11",
        ])
        .arg("-o")
        .arg(&log)
        .assert()
        .success();
    let truth = Csv::read(&d.join("run.truth.csv"));
    let run = |extra: &[&str], out: &str| -> (Csv, String) {
        let path = d.join(out);
        let o = boresight()
            .arg("process")
            .arg(&log)
            .args(["--calibration", &probe])
            .args(REFERENCE)
            .args(extra)
            .arg("-o")
            .arg(&path)
            .assert()
            .success();
        let stderr = String::from_utf8_lossy(&o.get_output().stderr).into_owned();
        if out.ends_with(".csv") {
            (Csv::read(&path), stderr)
        } else {
            let text = std::fs::read_to_string(&path).expect("written");
            (Csv::parse("x\n"), text)
        }
    };
    let (raw, raw_log) = run(&[], "raw.csv");
    let (msa, log) = run(&["--msa"], "msa.csv");
    assert!(raw_log.contains("flagged (B "), "{raw_log}");
    let worst = |got: &Csv| {
        let (inc, azi, t_azi) = (truth.col("inc"), got.col("azi"), truth.col("azi"));
        let (dip, t_dip) = (got.text("dip"), truth.text("dip"));
        let mut w = (0.0f64, 0.0f64, 0.0f64);
        for k in 1..inc.len() {
            if inc[k] > 5.0 {
                w.0 = w.0.max(circular(azi[k], t_azi[k]));
            }
            if let (Ok(t), Ok(d)) = (t_dip[k].parse::<f64>(), dip[k].parse::<f64>()) {
                w.1 = w.1.max((d - t).abs());
            }
            let p = ["tvd", "north", "east"].map(|c| got.col(c)[k] - truth.col(c)[k]);
            w.2 = w.2.max((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt());
        }
        w
    };
    let (wa, _, wp) = worst(&raw);
    assert!(wa > 0.5 && wp > 5.0, "uncorrected {wa}° {wp} m");
    let (wa, wd, wp) = worst(&msa);
    assert!(
        wa < 0.05 && wd < 0.05 && wp < 0.5,
        "{wa}° {wd}° {wp} m\n{log}"
    );
    assert!(msa.header.contains(&"azi_raw".to_string()));
    // The WITSML document says the correction was used.
    let (_, xml) = run(&["--msa"], "msa.xml");
    assert!(xml.contains("<MSACorUsed>true</MSACorUsed>"));
    assert!(xml.contains("<magDrlstrCorUsed>true</magDrlstrCorUsed>"));
}
