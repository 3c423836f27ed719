//! Regression tests of the defects found trying the tool as users would (each named by its
//! number in that list): every one failed before its fix.

use std::path::Path;

use crate::util::{Csv, boresight, fixture};

fn stderr_of(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).to_string()
}

fn column(csv: &Csv, name: &str) -> Vec<f64> {
    let k = csv.header.iter().position(|h| h == name).expect("column"); // ok: test
    csv.rows
        .iter()
        .map(|r| r[k].parse().expect("number")) // ok: test
        .collect()
}

/// Defect 5: A well whose file is in feet, run in metres: its slot converts with its MDs (it was
/// left in feet, placing the well 228 m off).
#[test]
fn d05_a_slot_converts_with_the_mds() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let offset = Csv::read(Path::new(&fixture("clearance/offset_01_well.csv")));
    let (md, inc, azi) = (
        column(&offset, "md"),
        column(&offset, "inc"),
        column(&offset, "azi"),
    );
    let ft = 0.3048;
    let mut text = String::from("md,inc,azi\n");
    for k in 0..md.len() {
        text.push_str(&format!("{},{},{}\n", md[k] / ft, inc[k], azi[k]));
    }
    let in_feet = dir.path().join("offset_ft.csv");
    std::fs::write(&in_feet, text).expect("write"); // ok: test
    // The same well in feet, as WITSML (whose lengths say their unit), slot 100 m east.
    let witsml = dir.path().join("offset_01_well.xml");
    boresight()
        .args([
            "trajectory",
            &in_feet.display().to_string(),
            "--units",
            "ft",
        ])
        .args(["--tie-in", &format!("0,0,0,0,0,{}", 100.0 / ft)])
        .args(["-o", &witsml.display().to_string()])
        .assert()
        .success();
    let run = |off: &str| {
        let out = boresight()
            .args(["clearance", &fixture("clearance/reference_well.csv")])
            .args(["--offset", off, "--error-model", "iscwsa-mwd-rev4"])
            .args([
                "--ref-b-total",
                "50000",
                "--ref-dip",
                "70",
                "--declination",
                "0",
            ])
            .args(["-o", "-"])
            .output()
            .expect("run"); // ok: test
        assert!(out.status.success(), "{}", stderr_of(&out));
        Csv::parse(&String::from_utf8_lossy(&out.stdout))
    };
    let metres = run(&fixture("clearance/offset_01_well.csv"));
    let feet = run(&witsml.display().to_string());
    let (a, b) = (column(&metres, "cc_dist"), column(&feet, "cc_dist"));
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-6,
        "centre-to-centre distances differ by {worst} m"
    );
}

/// Defect 8: Several logs: a failure in one log's error-model outputs fails that log alone (the
/// covariance and metadata steps ended the whole batch).
#[test]
fn d08_one_logs_error_model_failure_does_not_stop_the_others() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let out_dir = dir.path().join("out");
    let sources = dir.path().join("sources");
    // Where the first log's per-source table would go, a folder is in the way.
    std::fs::create_dir_all(sources.join("demo.csv")).expect("mkdir"); // ok: test
    let out = boresight()
        .args([
            "process",
            &fixture("logs/demo.csv"),
            &fixture("logs/demo_json.mcap"),
        ])
        .args(["--calibration", &fixture("solve/probe.toml")])
        .args([
            "--declination",
            "3.5",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
        ])
        .args(["--error-model", "A001Mc"])
        .args([
            "--error-sources",
            &sources.join("x.csv").display().to_string(),
        ])
        .args(["-o", &out_dir.display().to_string()])
        .output()
        .expect("run"); // ok: test
    let stderr = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("1 of 2 logs failed"), "{stderr}");
    assert!(out_dir.join("demo_json.csv").exists(), "{stderr}");
    assert!(sources.join("demo_json.csv").exists(), "{stderr}");
}

/// Defect 11: The reference dip is range-checked for every use of it: the error model's and the
/// stand's too (they took 200°).
#[test]
fn d11_the_dip_is_checked_wherever_it_is_used() {
    let out = boresight()
        .args(["trajectory", &fixture("clearance/reference_well.csv")])
        .args(["--error-model", "A001Mc", "--ref-b-total", "50000"])
        .args(["--ref-dip", "200", "--declination", "0", "-o", "-"])
        .output()
        .expect("run"); // ok: test
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr_of(&out).contains("--ref-dip 200: a dip lies within [-90, 90] degrees"),
        "{}",
        stderr_of(&out)
    );
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let stand = dir.path().join("stand.csv");
    boresight()
        .args([
            "simulate",
            "--stand",
            "24",
            "-o",
            &stand.display().to_string(),
        ])
        .assert()
        .success();
    let out = boresight()
        .args(["calibrate", &stand.display().to_string()])
        .args(["--ref-b-total", "50000", "--ref-dip", "200"])
        .args(["-o", &dir.path().join("p.toml").display().to_string()])
        .output()
        .expect("run"); // ok: test
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr_of(&out).contains("--ref-dip 200"),
        "{}",
        stderr_of(&out)
    );
}

/// Defect 15: Numbers in messages in the shortest form that says them (a 1e300 MD was written
/// as 301 digits).
#[test]
fn d15_numbers_in_messages_are_short() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let survey = dir.path().join("s.csv");
    std::fs::write(&survey, "md,inc,azi\n0,0,0\n1e300,1,1\n10,2,2\n").expect("write"); // ok: test
    let out = boresight()
        .args(["trajectory", &survey.display().to_string(), "-o", "-"])
        .output()
        .expect("run"); // ok: test
    let stderr = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("MD 10 does not increase (previous station at 1e300)"),
        "{stderr}"
    );
    assert!(stderr.len() < 200, "{stderr}");
}

/// A copy of a bundled model file with `edit` applied, written into `dir`.
fn edited_model(dir: &Path, name: &str, edit: impl Fn(&mut serde_json::Value)) -> String {
    let bundled = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../uncertainty/models/generic_iscwsa/A001Mc.json");
    let mut model: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(bundled).expect("model")) // ok: test
            .expect("json"); // ok: test
    edit(&mut model);
    let path = dir.join(name);
    std::fs::write(&path, model.to_string()).expect("write"); // ok: test
    path.display().to_string()
}

fn trajectory_with_model(model: &str, extra: &[&str]) -> std::process::Output {
    boresight()
        .args(["trajectory", &fixture("clearance/reference_well.csv")])
        .args([
            "--error-model",
            model,
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
        ])
        .args(["--declination", "0"])
        .args(extra)
        .args(["-o", "-"])
        .output()
        .expect("run") // ok: test
}

/// Defect 1: A magnitude that overflows is an error naming the term and the station (it gave
/// `inf`/`NaN` covariances, sigmas of 0.0, and exit 0).
#[test]
fn d01_a_covariance_that_overflows_is_an_error() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let model = edited_model(dir.path(), "huge.json", |m| {
        for t in m["terms"].as_array_mut().expect("terms") {
            // ok: test
            if t["term"] == "DRFR" {
                t["magnitude"] = serde_json::json!(1e308);
            }
        }
    });
    let out = trajectory_with_model(&model, &["--accept-modified-model"]);
    let stderr = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("term 'DRFR': the covariance is not a finite number at MD 1 m"),
        "{stderr}"
    );
    assert!(out.stdout.is_empty());
}

/// Defect 2: A model that lists a term twice is refused, naming it.
#[test]
fn d02_a_term_listed_twice_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let model = edited_model(dir.path(), "twice.json", |m| {
        let terms = m["terms"].as_array_mut().expect("terms"); // ok: test
        let first = terms[0].clone();
        terms.push(first);
    });
    let out = trajectory_with_model(&model, &["--accept-modified-model"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr_of(&out).contains("term 'DRFR' is listed twice"),
        "{}",
        stderr_of(&out)
    );
}

/// Defect 3: A model edited by hand (its content no longer what its hash_value says) is refused,
/// or used when asked for, and then the metadata says so.
#[test]
fn d03_a_model_whose_hash_does_not_match_is_refused_or_recorded() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let model = edited_model(dir.path(), "edited.json", |m| {
        m["terms"][0]["magnitude"] = serde_json::json!(0.5);
    });
    let out = trajectory_with_model(&model, &[]);
    let stderr = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("does not match its hash_value")
            && stderr.contains("--accept-modified-model"),
        "{stderr}"
    );
    // The bundled file itself, byte for byte, is verified and runs.
    assert!(trajectory_with_model("A001Mc", &[]).status.success());
    // Accepted: the Parquet metadata records it.
    let parquet = dir.path().join("t.parquet");
    boresight()
        .args(["trajectory", &fixture("clearance/reference_well.csv")])
        .args(["--error-model", &model, "--accept-modified-model"])
        .args([
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
            "--declination",
            "0",
        ])
        .args(["-o", &parquet.display().to_string()])
        .assert()
        .success();
    let bytes = std::fs::read(&parquet).expect("read"); // ok: test
    let text = String::from_utf8_lossy(&bytes);
    assert!(
        text.contains("error_model_hash_check"),
        "no hash check in the metadata"
    );
    assert!(text.contains("mismatch accepted"));
}

/// Defect 4: A trajectory written with a tie-in, read back, keeps its positions (it restarted
/// from (0, 0, 0), 4.7 m off everywhere).
#[test]
fn d04_a_survey_that_lists_its_first_position_is_tied_in_there() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let xml = dir.path().join("t.xml");
    let survey = fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv");
    let first = boresight()
        .args(["trajectory", &survey, "--tie-in", "0,0,0,145.9,4.65,-0.93"])
        .args(["-o", &xml.display().to_string()])
        .assert()
        .success();
    drop(first);
    let direct = boresight()
        .args([
            "trajectory",
            &survey,
            "--tie-in",
            "0,0,0,145.9,4.65,-0.93",
            "-o",
            "-",
        ])
        .output()
        .expect("run"); // ok: test
    let again = boresight()
        .args(["trajectory", &xml.display().to_string(), "-o", "-"])
        .output()
        .expect("run"); // ok: test
    let (a, b) = (
        Csv::parse(&String::from_utf8_lossy(&direct.stdout)),
        Csv::parse(&String::from_utf8_lossy(&again.stdout)),
    );
    for name in ["md", "tvd", "north", "east"] {
        let (x, y) = (column(&a, name), column(&b, name));
        assert_eq!(x.len(), y.len(), "{name}");
        let worst = x
            .iter()
            .zip(&y)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-9, "{name} differs by {worst}");
    }
    assert_eq!(column(&b, "north")[0], 4.65);
}

/// Defect 6: `simulate --plan` honours the plan's declared unit (a plan in feet was taken as
/// metres).
#[test]
fn d06_a_plan_in_feet_is_converted() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let plan_m = dir.path().join("plan_m.csv");
    std::fs::write(&plan_m, "md,inc,azi\n0,0,0\n200,0,0\n400,20,45\n").expect("write"); // ok: test
    // The same plan in feet, as WITSML (whose lengths say their unit).
    let mut ft = String::from("md,inc,azi\n");
    for (md, inc, azi) in [(0.0, 0, 0), (200.0, 0, 0), (400.0, 20, 45)] {
        ft.push_str(&format!("{},{inc},{azi}\n", md / 0.3048));
    }
    let plan_ft_csv = dir.path().join("plan_ft.csv");
    std::fs::write(&plan_ft_csv, ft).expect("write"); // ok: test
    let plan_ft = dir.path().join("plan_ft.xml");
    boresight()
        .args([
            "trajectory",
            &plan_ft_csv.display().to_string(),
            "--units",
            "ft",
        ])
        .args(["-o", &plan_ft.display().to_string()])
        .assert()
        .success();
    let truth = |plan: &Path, log: &str| {
        let log = dir.path().join(log);
        boresight()
            .args(["simulate", "--plan", &plan.display().to_string()])
            .args(["--stop-every", "100", "-o", &log.display().to_string()])
            .assert()
            .success();
        Csv::read(&dir.path().join(format!(
            "{}.truth.csv",
            log.file_stem().and_then(|s| s.to_str()).unwrap_or("") // ok: test
        )))
    };
    let (m, f) = (truth(&plan_m, "m.csv"), truth(&plan_ft, "f.csv"));
    let (a, b) = (column(&m, "md"), column(&f, "md"));
    assert_eq!(a.len(), b.len());
    assert!((a[a.len() - 1] - 400.0).abs() < 1e-6 && (b[b.len() - 1] - 400.0).abs() < 1e-6);
}

/// Defect 9: Offsets that share a file stem keep names of their own, and `.pq` and `.PARQUET`
/// outputs are taken as every other command takes them.
#[test]
fn d09_offsets_sharing_a_stem_and_parquet_spellings() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    for sub in ["a", "b"] {
        std::fs::create_dir_all(dir.path().join(sub)).expect("mkdir"); // ok: test
    }
    let (a, b) = (dir.path().join("a/well.csv"), dir.path().join("b/well.csv"));
    std::fs::copy(fixture("clearance/offset_01_well.csv"), &a).expect("copy"); // ok: test
    std::fs::copy(fixture("clearance/offset_02_well.csv"), &b).expect("copy"); // ok: test
    for out in ["x.pq", "X.PARQUET", "-"] {
        let target = if out == "-" {
            out.to_string()
        } else {
            dir.path().join(out).display().to_string()
        };
        let run = boresight()
            .args(["clearance", &fixture("clearance/reference_well.csv")])
            .args(["--offset", &a.display().to_string()])
            .args(["--offset", &b.display().to_string()])
            .args(["--error-model", "iscwsa-mwd-rev4", "--ref-b-total", "50000"])
            .args(["--ref-dip", "70", "--declination", "0", "-o", &target])
            .output()
            .expect("run"); // ok: test
        assert!(run.status.success(), "{out}: {}", stderr_of(&run));
        if out == "-" {
            let csv = Csv::parse(&String::from_utf8_lossy(&run.stdout));
            let names: std::collections::BTreeSet<&str> =
                csv.rows.iter().map(|r| r[0].as_str()).collect();
            assert_eq!(names.into_iter().collect::<Vec<_>>(), ["well", "well-2"]);
        }
    }
}

/// Defect 10: With several logs, a `--stations-out` path inside the `-o` folder is not
/// overwritten by a log's output of the same name.
#[test]
fn d10_side_files_never_land_on_an_output() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let out = dir.path().join("out");
    boresight()
        .args([
            "process",
            &fixture("logs/demo.csv"),
            &fixture("logs/demo_json.mcap"),
        ])
        .args([
            "--calibration",
            &fixture("solve/probe.toml"),
            "--declination",
            "3.5",
        ])
        .args(["--stations-out", &out.join("s.csv").display().to_string()])
        .args(["-o", &out.display().to_string()])
        .assert()
        .success();
    let main = Csv::read(&out.join("demo.csv"));
    let stations = Csv::read(&out.join("demo.stations.csv"));
    assert!(main.header.contains(&"tvd".to_string()));
    assert!(stations.header.contains(&"gx_std".to_string()));
    // With one log, two options naming one file is refused.
    let same = dir.path().join("same.csv").display().to_string();
    let run = boresight()
        .args([
            "process",
            &fixture("logs/demo.csv"),
            "--stations-out",
            &same,
            "-o",
            &same,
        ])
        .output()
        .expect("run"); // ok: test
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr_of(&run).contains("name the same file"),
        "{}",
        stderr_of(&run)
    );
}

/// Defect 12: A killed write's temporary file is named after its target, and the next write to
/// that target removes it (80 killed runs left 58 files, 2.3 GB, beside the target).
#[test]
fn d12_a_killed_writes_temporary_file_is_removed_by_the_next() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let target = dir.path().join("t.csv");
    // What a run killed mid-write leaves: an unlocked temporary file named after the target.
    let stale = dir.path().join(".t.csv.Xk3f9a.boresight.tmp");
    std::fs::write(&stale, b"half a file").expect("write"); // ok: test
    let other = dir.path().join(".other.csv.Q1w2e3.boresight.tmp");
    std::fs::write(&other, b"another target's").expect("write"); // ok: test
    boresight()
        .args(["trajectory", &fixture("clearance/reference_well.csv")])
        .args(["-o", &target.display().to_string()])
        .assert()
        .success();
    assert!(target.exists());
    assert!(!stale.exists(), "the stale temporary file was left");
    assert!(other.exists(), "another target's file was touched");
}

/// Defect 13: A new output file gets the mode an ordinary new file gets under the umask (it got
/// 0644 whatever the umask).
#[cfg(unix)]
#[test]
fn d13_a_new_file_gets_the_umasks_mode() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    for (umask, mode) in [("077", 0o600), ("022", 0o644), ("002", 0o664)] {
        let target = dir.path().join(format!("t{umask}.csv"));
        let run = std::process::Command::new("sh")
            .arg("-c")
            .arg(format!(
                "umask {umask} && exec \"$0\" trajectory \"$1\" -o \"$2\""
            ))
            .arg(env!("CARGO_BIN_EXE_boresight"))
            .arg(fixture("clearance/reference_well.csv"))
            .arg(&target)
            .output()
            .expect("run"); // ok: test
        assert!(run.status.success(), "{}", stderr_of(&run));
        let got = std::fs::metadata(&target)
            .expect("meta")
            .permissions()
            .mode()
            & 0o777; // ok: test
        assert_eq!(got, mode, "umask {umask}: {got:o}");
    }
}

/// Defect 14: A log that another process truncates while it is read is an error naming it or a
/// complete read, never a crash (it died with SIGBUS, exit 135, in 6 runs of 6).
#[cfg(unix)]
#[test]
fn d14_a_log_truncated_while_read_never_kills_the_tool() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    for (k, delay_ms) in [0u64, 5, 20].into_iter().enumerate() {
        let log = dir.path().join(format!("log{k}.mcap"));
        std::fs::copy(fixture("logs/demo_ros2.mcap"), &log).expect("copy"); // ok: test
        let child = std::process::Command::new(env!("CARGO_BIN_EXE_boresight"))
            .arg("process")
            .arg(&log)
            .args([
                "-o",
                &dir.path().join(format!("o{k}.csv")).display().to_string(),
            ])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("spawn"); // ok: test
        std::thread::sleep(std::time::Duration::from_millis(delay_ms));
        let file = std::fs::OpenOptions::new()
            .write(true)
            .open(&log)
            .expect("open"); // ok: test
        file.set_len(1 << 20).expect("truncate"); // ok: test
        let out = child.wait_with_output().expect("wait"); // ok: test
        assert!(
            out.status.code().is_some(),
            "killed by a signal: {:?} {}",
            out.status,
            stderr_of(&out)
        );
    }
}
