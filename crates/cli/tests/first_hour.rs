//! A user's first hour (issue 29): what a survey engineer new to the tool met, item by
//! item. Each test is named by its item's number and failed before the change it covers.

use std::path::Path;

use crate::util::{Csv, boresight, fixture};

fn stderr_of(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).to_string()
}

fn stdout_of(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stdout).to_string()
}

/// `process` of the demo log with `extra` options, into `dir/name`; its output.
fn process(dir: &Path, name: &str, extra: &[&str]) -> std::process::Output {
    boresight()
        .args(["process", &fixture("logs/demo_ros2.mcap"), "-o"])
        .arg(dir.join(name))
        .args(extra)
        .output()
        .expect("ran") // ok: test
}

/// Item 1: No declination and no site: said, with the options that give one; `--declination 0`
/// says it on purpose.
#[test]
fn i01_a_declination_taken_as_zero_is_said() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let calibrated = ["--calibration", &fixture("solve/probe.toml")];
    let out = process(dir.path(), "a.csv", &calibrated);
    assert!(out.status.success());
    let err = stderr_of(&out);
    assert!(
        err.contains("warning: no declination given: taken as 0, so azimuths are magnetic")
            && err.contains("--declination"),
        "{err}"
    );
    let mut on_purpose = calibrated.to_vec();
    on_purpose.extend(["--declination", "0"]);
    let err = stderr_of(&process(dir.path(), "b.csv", &on_purpose));
    assert!(!err.contains("no declination"), "{err}");
}

/// Item 2: No calibration: said; and B_total and dip are checked without a reference field,
/// against the run's median, so that a tilted probe solved as orthogonal is flagged.
#[test]
fn i02_an_ideal_probe_and_no_reference_field_are_said_and_checked() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let out = process(dir.path(), "ideal.csv", &["--declination", "3.5"]);
    assert!(out.status.success());
    let err = stderr_of(&out);
    assert!(err.contains("solved as an ideal orthogonal probe"), "{err}");
    assert!(
        err.contains("no reference field: checked against the run's own median"),
        "{err}"
    );
    // Before: "10 flagged (LOWINC 10)", a wrong well that passed.
    assert!(
        err.contains("40 stations, 40 flagged (B 37, DIP 40, LOWINC 10)"),
        "{err}"
    );
    let qc = Csv::read(&dir.path().join("ideal.csv")).text("qc");
    assert_eq!(qc.iter().filter(|q| q.contains("DIP")).count(), 40);
    // The probe's calibration: its field is consistent, nothing but LOWINC flagged.
    let calibrated = [
        "--declination",
        "3.5",
        "--calibration",
        &fixture("solve/probe.toml"),
    ];
    let err = stderr_of(&process(dir.path(), "cal.csv", &calibrated));
    assert!(err.contains("40 stations, 10 flagged (LOWINC 10)"), "{err}");
    assert!(
        err.contains("B_total 50000 nT, dip 65.00°, of 40 stations"),
        "{err}"
    );
}

/// Item 3: A header that names its unit is honoured: the wellpathpy listing in feet.
#[test]
fn i03_a_headers_units_are_honoured() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let survey = fixture("reference/wellpathpy_well-9H_full.csv");
    let run = |units: &str| {
        let out = boresight()
            .args(["trajectory", &survey, "--units", units, "-o"])
            .arg(dir.path().join(format!("{units}.csv")))
            .output()
            .expect("ran"); // ok: test
        assert!(out.status.success());
        stderr_of(&out)
    };
    let metres = run("m");
    assert!(
        metres.contains("depths in ft, converted to m") && metres.contains("TD 2414.63 m MD"),
        "{metres}"
    );
    let feet = run("ft");
    assert!(feet.contains("TD 7922.00 ft MD"), "{feet}");
    let md = Csv::read(&dir.path().join("m.csv")).col("md");
    let last = md.last().copied().unwrap_or(f64::NAN);
    assert!((last - 7922.0 * 0.3048).abs() < 1e-9, "{last}");
}

/// Item 4: A survey in radians read as degrees is warned of; one whose header says radians is
/// converted.
#[test]
fn i04_radians_are_warned_of_or_read_as_the_header_says() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let rows = "0,0,0\n500,0.3,1.2\n1000,0.8,1.5\n";
    let bare = dir.path().join("bare.csv");
    std::fs::write(&bare, format!("md,inc,azi\n{rows}")).expect("write"); // ok: test
    let out = boresight()
        .args(["trajectory"])
        .arg(&bare)
        .arg("-o")
        .arg(dir.path().join("bare_out.csv"))
        .output()
        .expect("ran"); // ok: test
    assert!(out.status.success());
    let err = stderr_of(&out);
    assert!(
        err.contains("warning") && err.contains("inc (rad)"),
        "{err}"
    );
    let said = dir.path().join("said.csv");
    std::fs::write(&said, format!("md,inc (rad),azi (rad)\n{rows}")).expect("write"); // ok: test
    let out = boresight()
        .args(["trajectory"])
        .arg(&said)
        .arg("-o")
        .arg(dir.path().join("said_out.csv"))
        .output()
        .expect("ran"); // ok: test
    assert!(!stderr_of(&out).contains("warning"), "{}", stderr_of(&out));
    let inc = Csv::read(&dir.path().join("said_out.csv")).col("inc");
    assert!((inc[2] - 0.8_f64.to_degrees()).abs() < 1e-12, "{inc:?}");
}

/// Item 5: With --site/--date the field used is in the summary, and the VS azimuth always.
#[test]
fn i05_the_field_used_and_the_vs_azimuth_are_in_the_summary() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let out = process(
        dir.path(),
        "site.csv",
        &[
            "--calibration",
            &fixture("solve/probe.toml"),
            "--site",
            "57,2",
            "--date",
            "2026-06-01",
        ],
    );
    assert!(out.status.success());
    let err = stderr_of(&out);
    assert!(
        err.contains("process: field: declination 1.53° ±0.42° (WMM), dip 70.75° (WMM), B_total 50606 nT (WMM); WMM2025 at 57.0000°, 2.0000°, 0 m on 2026-06-01"),
        "{err}"
    );
    assert!(err.contains("VS azimuth 58.03°"), "{err}");
    // The field an error model is evaluated in, for a listing.
    let out = boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "--error-model",
            "A001Mc",
            "--site",
            "57,2",
            "--date",
            "2026-01-01",
            "-o",
        ])
        .arg(dir.path().join("t.csv"))
        .output()
        .expect("ran"); // ok: test
    let err = stderr_of(&out);
    assert!(
        err.contains("trajectory: field: declination 1.45° ±0.42° (WMM)"),
        "{err}"
    );
}

/// Item 6: Usage errors keep clap's content: what is missing, suggestions, possible values; a
/// bare `boresight` prints the help. Status 2.
#[test]
fn i06_usage_errors_say_what_clap_knows() {
    let cases: [(&[&str], &str); 3] = [
        (
            &["trajectory", "well1.csv"],
            "--output <OUT>\n\nUsage: boresight trajectory --output <OUT> <SURVEY>",
        ),
        (&["proces"], "a similar subcommand exists: 'process'"),
        (
            &["trajectory", "w.csv", "-o", "x.csv", "--units", "feet"],
            "[possible values: m, ft]",
        ),
    ];
    for (args, wanted) in cases {
        let out = boresight().args(args).output().expect("ran"); // ok: test
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = stderr_of(&out);
        assert!(err.starts_with("boresight: error: "), "{err}");
        assert!(err.contains(wanted), "{args:?}: {err}");
        assert!(err.contains("try '--help'"), "{err}");
    }
    let out = boresight().output().expect("ran"); // ok: test
    assert_eq!(out.status.code(), Some(2));
    let err = stderr_of(&out);
    assert!(
        err.contains("Commands:") && err.contains("process"),
        "{err}"
    );
    assert!(!err.contains("error: Borehole"), "{err}");
}

/// Item 7: Errors that say how to fix them.
#[test]
fn i07_errors_say_how_to_fix() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    // A log with `depth` for `md_m`: the columns looked for and found.
    let text = std::fs::read_to_string(fixture("logs/demo.csv")).expect("demo"); // ok: test
    let renamed = text.replacen("md_m", "depth", 1);
    let log = dir.path().join("depth.csv");
    std::fs::write(&log, renamed).expect("write"); // ok: test
    let out = boresight()
        .arg("process")
        .arg(&log)
        .arg("-o")
        .arg(dir.path().join("d.csv"))
        .output()
        .expect("ran"); // ok: test
    let err = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err.contains("looked for the column md_m") && err.contains("bz, depth, temp_c"),
        "{err}"
    );
    // Accelerations in m/s² read as g.
    let mut mps2 = String::new();
    for (k, line) in text.lines().enumerate() {
        if k == 0 {
            mps2.push_str(line);
        } else {
            let mut cells: Vec<String> = line.split(',').map(str::to_string).collect();
            for c in &mut cells[1..4] {
                *c = (c.parse::<f64>().expect("number") * 9.80665).to_string(); // ok: test
            }
            mps2.push_str(&cells.join(","));
        }
        mps2.push('\n');
    }
    let log = dir.path().join("mps2.csv");
    std::fs::write(&log, mps2).expect("write"); // ok: test
    let out = boresight()
        .arg("process")
        .arg(&log)
        .args(["--calibration", &fixture("solve/probe.toml"), "-o"])
        .arg(dir.path().join("m.csv"))
        .output()
        .expect("ran"); // ok: test
    let err = stderr_of(&out);
    assert!(
        err.contains("m/s² read as g") && err.contains("--accel-unit mps2"),
        "{err}"
    );
    // A station list plotted (its MD column named its own way): run `trajectory` first.
    let out = boresight()
        .args([
            "plot",
            &fixture("reference/wellpathpy_well-9H_full.csv"),
            "-o",
        ])
        .arg(dir.path().join("p.svg"))
        .output()
        .expect("ran"); // ok: test
    assert!(
        stderr_of(&out).contains("run `boresight trajectory` on it first"),
        "{}",
        stderr_of(&out)
    );
    // An unknown model: ids with short names, and the command that lists them.
    let out = boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "--error-model",
            "MWD+NOPE",
            "-o",
        ])
        .arg(dir.path().join("t.csv"))
        .output()
        .expect("ran"); // ok: test
    let err = stderr_of(&out);
    assert!(
        err.contains("A001Mc (MWD+SRGM)") && err.contains("`boresight models`"),
        "{err}"
    );
    let out = boresight().args(["models", "srgm"]).output().expect("ran"); // ok: test
    assert!(out.status.success());
    let list = stdout_of(&out);
    assert!(list.starts_with("id "), "{list}");
    assert!(
        list.lines()
            .any(|l| l.starts_with("A001Mc ") && l.contains("MWD+SRGM")),
        "{list}"
    );
    assert!(!list.contains("FINDS"), "filtered: {list}");
}

/// Item 8: An output name that contradicts the format is refused, naming both.
#[test]
fn i08_extension_clashes_are_refused() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let out = boresight()
        .args(["simulate", "--format", "csv", "-o"])
        .arg(dir.path().join("x.mcap"))
        .output()
        .expect("ran"); // ok: test
    assert_eq!(out.status.code(), Some(2));
    let err = stderr_of(&out);
    assert!(
        err.contains("--format csv") && err.contains("x.mcap"),
        "{err}"
    );
    assert!(!dir.path().join("x.mcap").exists());
    let log = fixture("logs/demo_ros2.mcap");
    let multi = dir.path().join("multi.csv");
    let out = boresight()
        .args(["process", &log, &log, "--declination", "0", "-o"])
        .arg(&multi)
        .output()
        .expect("ran"); // ok: test
    assert_eq!(out.status.code(), Some(2));
    let err = stderr_of(&out);
    assert!(err.contains("2 logs") && err.contains("multi.csv"), "{err}");
    assert!(!multi.exists(), "no folder named multi.csv");
}

/// Item 9: Summaries that say what was written, and only once it was.
#[test]
fn i09_summaries_tell_the_truth() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let out = boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "--at",
            "1500,2750.5",
            "-o",
        ])
        .arg(dir.path().join("at.csv"))
        .output()
        .expect("ran"); // ok: test
    let err = stderr_of(&out);
    assert!(
        err.contains("trajectory: 2 rows at the MDs given, of "),
        "{err}"
    );
    assert_eq!(Csv::read(&dir.path().join("at.csv")).rows.len(), 2);
    let target = dir.path().join("nonexist").join("x.csv");
    let out = boresight()
        .args([
            "process",
            &fixture("logs/demo_ros2.mcap"),
            "--declination",
            "0",
            "-o",
        ])
        .arg(&target)
        .output()
        .expect("ran"); // ok: test
    assert_eq!(out.status.code(), Some(2));
    let err = stderr_of(&out);
    assert!(
        !err.contains("process: "),
        "no summary of a failed write: {err}"
    );
    assert!(
        !err.contains(".boresight.tmp"),
        "the target, not the temp file: {err}"
    );
    assert!(
        err.contains("x.csv: the folder") && err.contains("does not exist"),
        "{err}"
    );
    assert_eq!(
        err.lines().filter(|l| l.contains("error")).count(),
        1,
        "{err}"
    );
}

/// Item 11: Plots: a panel crosses only the stations that failed its check, with a legend; the
/// SF = 1.5 line in no offset's colour; the ellipses' σ labelled.
#[test]
fn i11_plots_mark_what_they_mean() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let texts = |svg: &Path| -> (String, Vec<String>) {
        let text = std::fs::read_to_string(svg).expect("svg"); // ok: test
        let doc = roxmltree::Document::parse(&text).expect("parses"); // ok: test
        let t = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .collect();
        (text, t)
    };
    // Calibrated, with the reference field: only LOWINC flagged, so no crosses at all.
    let svg = dir.path().join("cal.svg");
    let out = process(
        dir.path(),
        "cal.csv",
        &[
            "--calibration",
            &fixture("solve/probe.toml"),
            "--declination",
            "3.5",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
            "--plot",
            &svg.display().to_string(),
        ],
    );
    assert!(out.status.success());
    let (raw, t) = texts(&svg);
    assert!(!raw.contains("#FF0000"), "LOWINC is crossed on no QC panel");
    assert!(t.iter().any(|x| x == "reference ± tolerance"), "{t:?}");
    // As an ideal probe against the reference: B and DIP crossed, each on its own panel.
    let svg = dir.path().join("ideal.svg");
    let out = process(
        dir.path(),
        "ideal.csv",
        &[
            "--declination",
            "3.5",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
            "--plot",
            &svg.display().to_string(),
        ],
    );
    assert!(out.status.success());
    let (_, t) = texts(&svg);
    assert!(t.iter().any(|x| x == "flagged B"), "{t:?}");
    assert!(t.iter().any(|x| x == "flagged DIP"), "{t:?}");
    assert!(!t.iter().any(|x| x == "flagged G"), "{t:?}");
    // Clearance: the SF lines labelled, 1.5 dashed grey.
    let svg = dir.path().join("sf.svg");
    boresight()
        .args([
            "clearance",
            &fixture("clearance/reference_well.csv"),
            "--offset",
            &fixture("clearance/offset_01_well.csv"),
            "--error-model",
            "iscwsa-mwd-rev4",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
            "--declination",
            "3",
            "-o",
        ])
        .arg(dir.path().join("c.csv"))
        .arg("--plot")
        .arg(&svg)
        .assert()
        .success();
    let (raw, t) = texts(&svg);
    assert!(t.iter().any(|x| x == "SF = 1.5") && t.iter().any(|x| x == "SF = 1"));
    assert!(raw.contains("#505050"), "the 1.5 line is dark grey");
    // Ellipses: their σ in the legend.
    let listing = dir.path().join("u.csv");
    boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "--error-model",
            "A001Mc",
            "--ref-b-total",
            "51000",
            "--ref-dip",
            "72",
            "--declination",
            "4",
            "--sigma",
            "2",
            "-o",
        ])
        .arg(&listing)
        .assert()
        .success();
    let svg = dir.path().join("u.svg");
    boresight()
        .arg("plot")
        .arg(&listing)
        .arg("-o")
        .arg(&svg)
        .assert()
        .success();
    let (_, t) = texts(&svg);
    assert!(t.iter().any(|x| x == "error ellipse, 2 σ"), "{t:?}");
}

/// Item 12: The small things: a units row, no `-0.000`, ISO time in `inspect`, completions and
/// a man page.
#[test]
fn i12_units_row_signs_times_completions_and_man() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let survey = dir.path().join("s.csv");
    std::fs::write(
        &survey,
        "md,inc,azi\n0,0,0\n100,0.0001,180\n200,0.0002,180\n",
    )
    .expect("write"); // ok: test
    let out = dir.path().join("t.csv");
    boresight()
        .arg("trajectory")
        .arg(&survey)
        .args(["--units", "ft", "--precision", "3", "--units-row", "-o"])
        .arg(&out)
        .assert()
        .success();
    let text = std::fs::read_to_string(&out).expect("read"); // ok: test
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "md,inc,azi,tvd,north,east,dls,vsec");
    assert_eq!(lines[1], "ft,deg,deg,ft,ft,ft,deg/100ft,ft");
    assert!(!text.contains("-0.000"), "{text}");
    // This tool reads its own units row back, and honours it.
    let back = dir.path().join("back.csv");
    let run = boresight()
        .arg("trajectory")
        .arg(&out)
        .arg("-o")
        .arg(&back)
        .output()
        .expect("ran"); // ok: test
    assert!(run.status.success(), "{}", stderr_of(&run));
    assert!(stderr_of(&run).contains("depths in ft, converted to m"));
    // inspect: the log's time as a date too.
    let out = boresight()
        .args(["inspect", &fixture("logs/demo.csv")])
        .output()
        .expect("ran"); // ok: test
    let text = stdout_of(&out);
    assert!(text.contains("2025-12-06T05:46:40.000Z to "), "{text}");
    // Completions and the man page, from the parser's own definition.
    let out = boresight()
        .args(["completions", "bash"])
        .output()
        .expect("ran"); // ok: test
    let script = stdout_of(&out);
    assert!(script.contains("_boresight") && script.contains("--error-model"));
    let out = boresight().args(["man"]).output().expect("ran"); // ok: test
    assert!(stdout_of(&out).contains(".TH boresight 1"));
    let pages = dir.path().join("man");
    boresight()
        .args(["man", "-o"])
        .arg(&pages)
        .assert()
        .success();
    assert!(pages.join("boresight-process.1").is_file());
}
