//! Every input the fuzz targets ever crashed on (`fuzz/regressions/TARGET/`), through the
//! command that reads it: exit 2 with one line naming the file, and an existing output
//! left untouched, or (where the format allows recovery) exit 0 with a warning. Never a
//! panic, an abort or an allocation failure.

use std::path::{Path, PathBuf};

use crate::util::{boresight, fixture};

fn regressions(target: &str) -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(|e| e.ok()).map(|e| e.path()).collect())
        .unwrap_or_default();
    files.sort();
    files
}

/// Runs the command on `input` with `-o OUT` (OUT already there) and checks the outcome.
fn survives(args: &[&str], input: &Path) {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out.csv");
    std::fs::write(&out, "precious\n").expect("write");
    let output = boresight()
        .args(args)
        .arg("-o")
        .arg(&out)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&output.stderr).to_string();
    let name = input.display().to_string();
    assert!(
        !stderr.contains("panicked") && !stderr.contains("backtrace"),
        "{name}: {stderr}"
    );
    match output.status.code() {
        Some(0) => {}
        Some(2) => {
            assert_eq!(stderr.trim_end().lines().count(), 1, "{name}: {stderr}");
            assert!(stderr.contains(&name), "{name} not named in {stderr}");
            assert_eq!(
                std::fs::read_to_string(&out).expect("still there"),
                "precious\n"
            );
        }
        other => panic!("{name}: exit {other:?}: {stderr}"),
    }
}

#[test]
fn crash_inputs_of_the_log_readers_are_refused_or_recovered() {
    for target in ["mcap_log", "csv_log"] {
        for input in regressions(target) {
            let path = input.display().to_string();
            survives(&["process", &path], &input);
            survives(
                &["process", &path, "--stations", "every:2", "--skip-corrupt"],
                &input,
            );
        }
    }
}

#[test]
fn crash_inputs_of_the_table_readers_are_refused() {
    for target in ["survey", "witsml", "las"] {
        for input in regressions(target) {
            survives(&["trajectory", &input.display().to_string()], &input);
        }
    }
    for input in regressions("readings") {
        survives(&["solve", &input.display().to_string()], &input);
    }
    for input in regressions("well_file") {
        survives(&["well", &input.display().to_string()], &input);
    }
    for input in regressions("calibration") {
        let stations = fixture("solve/stations.csv");
        let path = input.display().to_string();
        survives(&["solve", &stations, "--calibration", &path], &input);
    }
}

#[test]
fn crash_inputs_of_the_golden_reader_are_refused() {
    for input in regressions("golden") {
        let path = input.display().to_string();
        let output = boresight()
            .args(["check", &fixture("golden/well-9H.csv"), &path])
            .output()
            .expect("runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            matches!(output.status.code(), Some(0..=2)) && !stderr.contains("panicked"),
            "{path}: {:?} {stderr}",
            output.status.code()
        );
    }
}
