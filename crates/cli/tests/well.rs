//! `boresight well`: survey programs of several legs (docs/guide/wells.md).

use std::path::Path;

use crate::util::{Csv, boresight, circular, fixture, fixtures};

/// The demo well: three legs joined in MD order, each leg's stations where its `to` says,
/// the probe legs' angles those the logs were simulated from (within the acceptance
/// tolerance of `process`, 0.03°).
#[test]
fn the_demo_well_joins_its_three_legs() {
    let out = boresight()
        .args(["well", &fixture("well/D-1.toml"), "-o", "-"])
        .assert()
        .success();
    let csv = Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout));
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        stderr.contains("leg 3 (A001Mc, run mwd-2): 20 stations, MD 1230 to 1800"),
        "{stderr}"
    );
    let md = csv.col("md");
    let legs = csv.text("leg");
    let tools = csv.text("tool");
    for (k, m) in md.iter().enumerate() {
        let want = if *m <= 600.0 {
            ("1", "B021Ga")
        } else if *m <= 1200.0 {
            ("2", "A001Mc")
        } else {
            ("3", "A001Mc")
        };
        assert_eq!((legs[k].as_str(), tools[k].as_str()), want, "MD {m}");
    }
    assert!(md.windows(2).all(|w| w[1] > w[0]));
    assert_eq!(md.len(), 61);
    let (inc, azi) = (csv.col("inc"), csv.col("azi"));
    let mut compared = 0;
    for run in ["run1", "run2"] {
        let truth = Csv::read(&fixtures().join(format!("well/{run}.truth.csv")));
        let (tm, ti, ta) = (truth.col("md"), truth.col("inc"), truth.col("azi"));
        for (j, m) in tm.iter().enumerate().skip(1) {
            if let Some(k) = md.iter().position(|x| (x - m).abs() < 1e-9)
                && legs[k] != "1"
                && (run == "run1") == (legs[k] == "2")
            {
                assert!(
                    (inc[k] - ti[j]).abs() < 0.03,
                    "{run} MD {m}: inc {} vs {}",
                    inc[k],
                    ti[j]
                );
                assert!(
                    circular(azi[k], ta[j]) < 0.03,
                    "{run} MD {m}: azi {} vs {}",
                    azi[k],
                    ta[j]
                );
                compared += 1;
            }
        }
    }
    assert_eq!(compared, 40);
    // Uncertainty grows down the well and every covariance is finite.
    let nn = csv.col("nn");
    assert!(nn.iter().all(|v| v.is_finite() && *v >= 0.0));
    assert!(nn[60] > nn[40] && nn[40] > nn[20] && nn[20] > 0.0);
    // WITSML: each station's kind and tool, and its leg and run.
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let xml = dir.path().join("d1.xml");
    boresight()
        .args(["well", &fixture("well/D-1.toml"), "-o"])
        .arg(&xml)
        .assert()
        .success();
    let xml = std::fs::read_to_string(&xml).expect("written"); // ok: test
    assert_eq!(
        xml.matches("<typeTrajStation>gyro inertial</typeTrajStation>")
            .count(),
        21
    );
    assert_eq!(
        xml.matches("<typeTrajStation>magnetic multi-shot</typeTrajStation>")
            .count(),
        40
    );
    assert_eq!(
        xml.matches("<iscwsaToolErrorModel>A001Mc</iscwsaToolErrorModel>")
            .count(),
        40
    );
    assert!(
        xml.contains("<comments>leg 3; run mwd-2</comments>"),
        "{xml}"
    );
}

/// Writes a station list of the plan's stations between `from` and `to` (inclusive).
fn stations(path: &Path, from: f64, to: f64) {
    let plan = Csv::read(&fixtures().join("golden/well-D-1.csv"));
    let (md, inc, azi) = (plan.col("md"), plan.col("inc"), plan.col("azi"));
    let mut text = String::from("md,inc,azi\n");
    for k in 0..md.len() {
        if md[k] >= from && md[k] <= to {
            text.push_str(&format!("{},{},{}\n", md[k], inc[k], azi[k]));
        }
    }
    std::fs::write(path, text).expect("written"); // ok: test
}

const FIELD: &str = "[field]\nb_total = 50000.0\ndip = 65.0\ndeclination = 3.5\nlatitude = 58.4\n";

fn leg(survey: &str, tool: &str, run: &str, to: Option<f64>, share: Option<&str>) -> String {
    let mut s = format!("\n[[leg]]\nsurvey = \"{survey}\"\ntool = \"{tool}\"\nrun = \"{run}\"\n");
    if let Some(to) = to {
        s.push_str(&format!("to = {to:?}\n"));
    }
    if let Some(share) = share {
        s.push_str(&format!("share = \"{share}\"\n"));
    }
    s
}

/// Three legs that name the same tool and run are one survey: bit for bit what
/// `trajectory` gives the joined stations under that one model.
#[test]
fn legs_of_one_tool_and_run_are_the_one_leg_result_bit_for_bit() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    stations(&d("all.csv"), 0.0, 1800.0);
    stations(&d("a.csv"), 0.0, 600.0);
    stations(&d("b.csv"), 450.0, 1200.0);
    stations(&d("c.csv"), 1050.0, 1800.0);
    let text = format!(
        "name = \"W\"\n{FIELD}{}{}{}",
        leg("a.csv", "A001Mc", "r", Some(600.0), None),
        leg("b.csv", "A001Mc", "r", Some(1200.0), None),
        leg("c.csv", "A001Mc", "r", None, None)
    );
    std::fs::write(d("w.toml"), text).expect("written"); // ok: test
    boresight()
        .arg("well")
        .arg(d("w.toml"))
        .arg("-o")
        .arg(d("w.csv"))
        .assert()
        .success();
    boresight()
        .arg("trajectory")
        .arg(d("all.csv"))
        .args([
            "--error-model",
            "A001Mc",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
        ])
        .args(["--declination", "3.5", "--latitude", "58.4", "-o"])
        .arg(d("one.csv"))
        .assert()
        .success();
    let (w, one) = (Csv::read(&d("w.csv")), Csv::read(&d("one.csv")));
    assert_eq!(w.rows.len(), one.rows.len());
    for name in &one.header {
        assert_eq!(w.text(name), one.text(name), "column {name}");
    }
}

/// The tie's share: above the first tie every mode is the same; below it restarting more
/// terms gives less covariance here (the legs' errors no longer add coherently), and
/// sharing everything is the one-survey result of the same tools.
#[test]
fn each_share_mode_restarts_what_it_says() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    stations(&d("a.csv"), 0.0, 900.0);
    stations(&d("b.csv"), 900.0, 1800.0);
    let mut nn = Vec::new();
    for share in [
        "all_independent",
        "globals_shared",
        "globals_and_systematic_shared",
    ] {
        let text = format!(
            "name = \"W\"\n{FIELD}{}{}",
            leg("a.csv", "A001Mc", "r1", Some(900.0), None),
            leg("b.csv", "A001Mc", "r2", None, Some(share))
        );
        std::fs::write(d("w.toml"), text).expect("written"); // ok: test
        let out = boresight()
            .arg("well")
            .arg(d("w.toml"))
            .args(["-o", "-"])
            .assert()
            .success();
        let csv = Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout));
        nn.push(csv.col("nn"));
    }
    let td = nn[0].len() - 1;
    let tie = 30; // MD 900
    assert_eq!(nn[0][..=tie], nn[1][..=tie]);
    assert_eq!(nn[1][..=tie], nn[2][..=tie]);
    assert!(
        nn[0][td] < nn[1][td] && nn[1][td] < nn[2][td],
        "{} {} {}",
        nn[0][td],
        nn[1][td],
        nn[2][td]
    );
}

/// A sidetrack is its parent's program down to the kick-off (a station there on the
/// parent's arc), then its own legs: above the kick-off the rows are the parent's.
#[test]
fn a_sidetrack_follows_its_parent_to_the_kick_off() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    stations(&d("a.csv"), 0.0, 1800.0);
    std::fs::write(
        d("p.toml"),
        format!(
            "name = \"P\"\n{FIELD}{}",
            leg("a.csv", "A001Mc", "r1", None, None)
        ),
    )
    .expect("written"); // ok: test
    // The sidetrack turns away below 915 m.
    let mut text = String::from("md,inc,azi\n");
    for k in 0..30 {
        let m = 930.0 + 30.0 * f64::from(k);
        text.push_str(&format!(
            "{m},{},{}\n",
            38.0 + f64::from(k) * 0.5,
            60.0 + f64::from(k)
        ));
    }
    std::fs::write(d("s.csv"), text).expect("written"); // ok: test
    std::fs::write(
        d("s.toml"),
        format!(
            "name = \"S\"\nparent = \"p.toml\"\nkick_off = 915.0\n{FIELD}{}",
            leg("s.csv", "A001Mc", "r2", None, Some("globals_shared"))
        ),
    )
    .expect("written"); // ok: test
    for (name, file) in [("p", "p.csv"), ("s", "s_out.csv")] {
        boresight()
            .arg("well")
            .arg(d(&format!("{name}.toml")))
            .args(["-o"])
            .arg(d(file))
            .assert()
            .success();
    }
    let (p, s) = (Csv::read(&d("p.csv")), Csv::read(&d("s_out.csv")));
    let (pm, sm) = (p.col("md"), s.col("md"));
    assert!(sm.contains(&915.0) && !pm.contains(&915.0));
    let above = sm.iter().filter(|m| **m < 915.0).count();
    assert_eq!(above, 31);
    for name in ["md", "inc", "azi", "tvd", "north", "east", "nn", "ee", "vv"] {
        assert_eq!(
            p.text(name)[..above],
            s.text(name)[..above],
            "column {name}"
        );
    }
    assert_eq!(s.text("leg")[above + 1], "2");
}

/// A bad well file exits 2 with one line naming the file, the leg and the fault.
#[test]
fn bad_well_files_name_the_file_leg_and_fault() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    stations(&d("a.csv"), 0.0, 600.0);
    stations(&d("b.csv"), 600.0, 1800.0);
    let good_top = leg("a.csv", "A001Mc", "r1", Some(600.0), None);
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        (
            "missing.toml",
            format!(
                "name = \"W\"\n{FIELD}{good_top}{}",
                leg("gone.csv", "A001Mc", "r2", None, None)
            ),
            vec!["missing.toml: leg 2 (line 14)", "gone.csv"],
        ),
        (
            "order.toml",
            format!(
                "name = \"W\"\n{FIELD}{}{}",
                leg("b.csv", "A001Mc", "r1", Some(1800.0), None),
                leg("a.csv", "A001Mc", "r2", None, None)
            ),
            vec!["order.toml: leg 2 (line 14)", "legs go shallow first"],
        ),
        (
            "to.toml",
            format!(
                "name = \"W\"\n{FIELD}{good_top}{}{}",
                leg("b.csv", "A001Mc", "r2", Some(500.0), None),
                leg("b.csv", "A001Mc", "r3", None, None)
            ),
            vec!["to.toml: line 18, leg 2, `to`: 500 is not below leg 1's `to` (600)"],
        ),
        (
            "tool.toml",
            format!(
                "name = \"W\"\n{FIELD}{}",
                leg("a.csv", "NO-SUCH-TOOL", "r1", None, None)
            ),
            vec!["tool.toml: leg 1 (line 8)", "NO-SUCH-TOOL"],
        ),
        (
            "self.toml",
            format!("name = \"W\"\nparent = \"self.toml\"\nkick_off = 100.0\n{FIELD}{good_top}"),
            vec!["self.toml: line 2, `parent`: the well file itself"],
        ),
        (
            "x.toml",
            format!("name = \"X\"\nparent = \"y.toml\"\nkick_off = 100.0\n{FIELD}{good_top}"),
            vec!["a cycle of parents", "x.toml", "y.toml"],
        ),
    ];
    std::fs::write(
        d("y.toml"),
        format!("name = \"Y\"\nparent = \"x.toml\"\nkick_off = 100.0\n{FIELD}{good_top}"),
    )
    .expect("written"); // ok: test
    for (file, text, wanted) in cases {
        std::fs::write(d(file), text).expect("written"); // ok: test
        let out = boresight()
            .arg("well")
            .arg(d(file))
            .args(["-o"])
            .arg(d("out.csv"))
            .assert()
            .code(2);
        let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert_eq!(stderr.lines().count(), 1, "{file}: {stderr}");
        assert!(stderr.starts_with("boresight: error: "), "{stderr}");
        for want in wanted {
            assert!(stderr.contains(want), "{file}: {want:?} not in {stderr}");
        }
        assert!(!d("out.csv").exists());
    }
}

/// Writes the plan's stations between `from` and `to` with `bias` degrees added to every
/// azimuth (a run whose azimuths are off: a wrong reference, a misaligned tool).
fn biased_stations(path: &Path, from: f64, to: f64, bias: f64) {
    stations(path, from, to);
    let csv = Csv::read(path);
    let (md, inc, azi) = (csv.col("md"), csv.col("inc"), csv.col("azi"));
    let mut text = String::from("md,inc,azi\n");
    for k in 0..md.len() {
        text.push_str(&format!("{},{},{}\n", md[k], inc[k], azi[k] + bias));
    }
    std::fs::write(path, text).expect("written"); // ok: test
}

/// Overlap QC: two gyro runs (B021Ga, 0.08° azimuth σ each at 45°) whose overlap agrees
/// pass; the same second run 0.5° off in azimuth fails (the limit, 2σ of their difference,
/// is under 0.4° at 30-45° inclination), and `--strict` exits 3. The demo well's probe runs
/// pass.
#[test]
fn an_overlap_with_an_azimuth_bias_fails_and_a_good_one_passes() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    stations(&d("top.csv"), 0.0, 900.0);
    for (bias, passes) in [(0.0, true), (0.5, false)] {
        biased_stations(&d("second.csv"), 600.0, 1800.0, bias);
        std::fs::write(
            d("w.toml"),
            format!(
                "name = \"G\"\n{FIELD}{}{}",
                leg("top.csv", "B021Ga", "g1", Some(900.0), None),
                leg("second.csv", "B021Ga", "g2", None, None)
            ),
        )
        .expect("written"); // ok: test
        let out = boresight()
            .arg("well")
            .arg(d("w.toml"))
            .args(["-o"])
            .arg(d("w.csv"))
            .arg("--overlaps")
            .arg(d("overlaps.csv"))
            .arg("--strict")
            .assert()
            .code(if passes { 0 } else { 3 });
        let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        let overlaps = Csv::read(&d("overlaps.csv"));
        // Stations 600 to 900 of the second run lie above its start (below 900: the top's).
        assert_eq!(
            overlaps.col("md"),
            (20..=30).map(|k| 30.0 * f64::from(k)).collect::<Vec<_>>()
        );
        let ok = overlaps.text("ok");
        let d_azi = overlaps.col("d_azi");
        let lim_azi = overlaps.col("lim_azi");
        for k in 0..ok.len() {
            assert!((d_azi[k] - bias).abs() < 1e-9, "{}", d_azi[k]);
            assert!(lim_azi[k] > 0.1 && lim_azi[k] < 0.4, "{}", lim_azi[k]);
            assert_eq!(ok[k], if passes { "true" } else { "false" }, "row {k}");
        }
        let verdict = if passes {
            ": ok"
        } else {
            "FAILED at 11 of 11 stations"
        };
        assert!(stderr.contains(verdict), "{stderr}");
    }
    let out = boresight()
        .args(["well", &fixture("well/D-1.toml"), "-o"])
        .arg(d("d1.csv"))
        .arg("--overlaps")
        .arg(d("d1-overlaps.csv"))
        .arg("--strict")
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert_eq!(stderr.matches(": ok").count(), 2, "{stderr}");
    assert_eq!(Csv::read(&d("d1-overlaps.csv")).rows.len(), 10);
}

/// The rows of one offset of a clearance output, its name column left out.
fn offset_rows(csv: &Csv, name: &str) -> Vec<Vec<String>> {
    csv.rows
        .iter()
        .filter(|r| r[0] == name)
        .map(|r| r[1..].to_vec())
        .collect()
}

fn run_clearance(dir: &Path, args: &[&str], out: &str) -> Csv {
    boresight()
        .current_dir(dir)
        .arg("clearance")
        .args(args)
        .args(["-o", out])
        .assert()
        .success();
    Csv::read(&dir.join(out))
}

/// Clearance takes well files: wells of one tool each give, row for row, what their
/// surveys give under `--error-model`; a sidetrack named by its `parent` and `kick_off` is
/// compared from the kick-off down exactly as a survey that starts there on the reference
/// (no row above it); a reference of three legs is evaluated under its own tools.
#[test]
fn clearance_takes_well_files_each_under_its_own_program() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    stations(&d("ref.csv"), 0.0, 1800.0);
    // A neighbour from a slot 15 m east, 3° more azimuth.
    let plan = Csv::read(&d("ref.csv"));
    let (md, inc, azi) = (plan.col("md"), plan.col("inc"), plan.col("azi"));
    let mut text = String::from("md,inc,azi,tvd,north,east\n");
    for k in 0..md.len() {
        let slot = if k == 0 { "0,0,15" } else { ",," };
        text.push_str(&format!("{},{},{},{slot}\n", md[k], inc[k], azi[k] + 3.0));
    }
    std::fs::write(d("nb.csv"), text).expect("written"); // ok: test
    let mut text = String::from("md,inc,azi\n");
    for k in 0..30 {
        let m = 930.0 + 30.0 * f64::from(k);
        text.push_str(&format!(
            "{m},{},{}\n",
            38.0 + f64::from(k) * 0.5,
            60.0 + f64::from(k)
        ));
    }
    std::fs::write(d("st.csv"), &text).expect("written"); // ok: test
    let write = |file: &str, head: &str, body: String| {
        std::fs::write(d(file), format!("{head}{FIELD}{body}")).expect("written"); // ok: test
    };
    write(
        "r.toml",
        "name = \"R\"\n",
        leg("ref.csv", "A001Mc", "r", None, None),
    );
    write(
        "n.toml",
        "name = \"N\"\nslot = { north = 0.0, east = 15.0 }\n",
        leg("nb.csv", "A001Mc", "n", None, None),
    );
    write(
        "s.toml",
        "name = \"S\"\nparent = \"r.toml\"\nkick_off = 915.0\n",
        leg("st.csv", "A001Mc", "s", None, None),
    );
    let wells = run_clearance(
        dir.path(),
        &["r.toml", "--offset", "n.toml", "--offset", "s.toml"],
        "wells.csv",
    );
    let model = [
        "--error-model",
        "A001Mc",
        "--ref-b-total",
        "50000",
        "--ref-dip",
        "65",
    ];
    let field = ["--declination", "3.5", "--latitude", "58.4"];
    let mut args = vec!["ref.csv", "--offset", "nb.csv"];
    args.extend(model);
    args.extend(field);
    let surveys = run_clearance(dir.path(), &args, "surveys.csv");
    assert_eq!(offset_rows(&wells, "n"), offset_rows(&surveys, "nb"));
    assert!(offset_rows(&wells, "n").len() > 60);
    // The sidetrack as a survey that starts at the kick-off on the reference's arc.
    let s = Csv::parse(&String::from_utf8_lossy(
        &boresight()
            .current_dir(dir.path())
            .args(["well", "s.toml", "-o", "-"])
            .output()
            .expect("runs") // ok: test
            .stdout,
    ));
    let k = s
        .col("md")
        .iter()
        .position(|m| *m == 915.0)
        .expect("a row at the kick-off"); // ok: test
    let at = |c: &str| s.text(c)[k].clone();
    let mut plain = format!(
        "md,inc,azi,tvd,north,east\n915.0,{},{},{},{},{}\n",
        at("inc"),
        at("azi"),
        at("tvd"),
        at("north"),
        at("east")
    );
    for line in text.lines().skip(1) {
        plain.push_str(&format!("{line},,,\n"));
    }
    std::fs::write(d("st_plain.csv"), plain).expect("written"); // ok: test
    let mut args = vec!["ref.csv", "--offset", "st_plain.csv"];
    args.extend(model);
    args.extend(field);
    let guessed = run_clearance(dir.path(), &args, "guessed.csv");
    let named = offset_rows(&wells, "s");
    assert_eq!(named, offset_rows(&guessed, "st_plain"));
    assert!(
        named
            .iter()
            .all(|r| r[0].parse::<f64>().is_ok_and(|m| m >= 915.0))
    );
    // The demo well of three legs as the reference: its own tools, not one model.
    let demo = fixture("well/D-1.toml");
    let three = run_clearance(dir.path(), &[&demo, "--offset", "n.toml"], "three.csv");
    let sf = |c: &Csv, name: &str| -> Vec<f64> {
        let i = c.header.iter().position(|h| h == "sf").expect("sf"); // ok: test
        c.rows
            .iter()
            .filter(|r| r[0] == name)
            .map(|r| r[i].parse().expect("number"))
            .collect() // ok: test
    };
    let (legs, one) = (sf(&three, "n"), sf(&wells, "n"));
    assert!(legs.iter().all(|v| v.is_finite()));
    let lowest = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        lowest(&legs) != lowest(&one),
        "{} {}",
        lowest(&legs),
        lowest(&one)
    );
}

/// A field folder may hold well files: each is a well under its own program, and the
/// files its legs name are parts of it, not wells; a well file that cannot be composed is
/// named and, as an unreadable survey, stops the scan unless `--skip-unreadable`.
#[test]
fn a_field_holds_well_files_and_their_legs_are_not_wells() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    std::fs::create_dir(d("field")).expect("folder"); // ok: test
    stations(&d("ref.csv"), 0.0, 1800.0);
    let plan = Csv::read(&d("ref.csv"));
    let (md, inc, azi) = (plan.col("md"), plan.col("inc"), plan.col("azi"));
    for (file, east) in [("field/nb.csv", 15.0), ("field/other.csv", -25.0)] {
        let mut text = String::from("md,inc,azi,tvd,north,east\n");
        for k in 0..md.len() {
            let slot = if k == 0 {
                format!("0,0,{east}")
            } else {
                ",,".into()
            };
            text.push_str(&format!("{},{},{},{slot}\n", md[k], inc[k], azi[k] + 3.0));
        }
        std::fs::write(d(file), text).expect("written"); // ok: test
    }
    std::fs::write(
        d("field/n.toml"),
        format!(
            "name = \"N\"\nslot = {{ north = 0.0, east = 15.0 }}\n{FIELD}{}",
            leg("nb.csv", "A001Mc", "n", None, None)
        ),
    )
    .expect("written"); // ok: test
    let scan = |extra: &[&str]| {
        boresight()
            .current_dir(dir.path())
            .args([
                "scan",
                "ref.csv",
                "--field",
                "field",
                "--error-model",
                "A001Mc",
            ])
            .args([
                "--ref-b-total",
                "50000",
                "--ref-dip",
                "65",
                "--declination",
                "3.5",
            ])
            .args([
                "--latitude",
                "58.4",
                "-o",
                "rows.csv",
                "--summary",
                "summary.csv",
            ])
            .args(extra)
            .assert()
    };
    scan(&[]).success();
    let summary = Csv::read(&d("summary.csv"));
    assert_eq!(summary.text("well"), vec!["N", "other"]);
    // The well file's rows are those of its one leg as a survey under the same model.
    let rows = Csv::read(&d("rows.csv"));
    let single = run_clearance(
        dir.path(),
        &[
            "ref.csv",
            "--offset",
            "field/nb.csv",
            "--error-model",
            "A001Mc",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
            "--declination",
            "3.5",
            "--latitude",
            "58.4",
        ],
        "single.csv",
    );
    assert_eq!(offset_rows(&rows, "N"), offset_rows(&single, "nb"));
    // A well file that cannot be composed.
    std::fs::write(
        d("field/bad.toml"),
        format!(
            "name = \"B\"\n{FIELD}{}",
            leg("missing.csv", "A001Mc", "b", None, None)
        ),
    )
    .expect("written"); // ok: test
    let out = scan(&[]).code(2);
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        stderr.contains("bad.toml: leg 1 (line 8)") && stderr.contains("missing.csv"),
        "{stderr}"
    );
    scan(&["--skip-unreadable"]).success();
    assert_eq!(
        Csv::read(&d("summary.csv")).text("well"),
        vec!["N", "other"]
    );
}

/// `scan REF.toml`: the reference under its own program, a field of well files needing no
/// `--error-model`; a field well that is the reference's sidetrack compared from its
/// kick-off down; a survey in the field without `--error-model` is refused by name.
#[test]
fn a_well_file_scans_its_field() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let d = |n: &str| dir.path().join(n);
    std::fs::create_dir(d("field")).expect("folder"); // ok: test
    stations(&d("ref.csv"), 0.0, 1800.0);
    std::fs::write(
        d("r.toml"),
        format!(
            "name = \"R\"\n{FIELD}{}",
            leg("ref.csv", "A001Mc", "r", None, None)
        ),
    )
    .expect("written"); // ok: test
    let mut text = String::from("md,inc,azi\n");
    for k in 0..30 {
        let m = 930.0 + 30.0 * f64::from(k);
        text.push_str(&format!(
            "{m},{},{}\n",
            38.0 + f64::from(k) * 0.5,
            60.0 + f64::from(k)
        ));
    }
    std::fs::write(d("field/st.csv"), text).expect("written"); // ok: test
    std::fs::write(
        d("field/s.toml"),
        format!(
            "name = \"S\"\nparent = \"../r.toml\"\nkick_off = 915.0\n{FIELD}{}",
            leg("st.csv", "A001Mc", "s", None, None)
        ),
    )
    .expect("written"); // ok: test
    boresight()
        .current_dir(dir.path())
        .args([
            "scan",
            "r.toml",
            "--field",
            "field",
            "-o",
            "rows.csv",
            "--summary",
            "summary.csv",
        ])
        .assert()
        .success();
    assert_eq!(Csv::read(&d("summary.csv")).text("well"), vec!["S"]);
    let rows = Csv::read(&d("rows.csv"));
    let ref_md = rows.col("ref_md");
    assert!(
        !ref_md.is_empty() && ref_md.iter().all(|m| *m >= 915.0),
        "{ref_md:?}"
    );
    // Every pair of a field of well files: the sidetrack and its parent by lineage too.
    std::fs::copy(d("ref.csv"), d("field/ref.csv")).expect("copied"); // ok: test
    std::fs::write(
        d("field/r.toml"),
        format!(
            "name = \"R\"\n{FIELD}{}",
            leg("ref.csv", "A001Mc", "r", None, None)
        ),
    )
    .expect("written"); // ok: test
    std::fs::write(
        d("field/s.toml"),
        format!(
            "name = \"S\"\nparent = \"r.toml\"\nkick_off = 915.0\n{FIELD}{}",
            leg("st.csv", "A001Mc", "s", None, None)
        ),
    )
    .expect("written"); // ok: test
    boresight()
        .current_dir(dir.path())
        .args(["scan", "--all", "--field", "field", "-o", "pairs.csv"])
        .args([
            "--error-model",
            "A001Mc",
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
            "--declination",
            "3.5",
        ])
        .assert()
        .success();
    let pairs = Csv::read(&d("pairs.csv"));
    let ref_md = pairs.col("ref_md");
    assert!(
        !ref_md.is_empty() && ref_md.iter().all(|m| *m >= 915.0),
        "{ref_md:?}"
    );
    std::fs::remove_file(d("field/r.toml")).expect("removed"); // ok: test
    std::fs::remove_file(d("field/ref.csv")).expect("removed"); // ok: test
    std::fs::write(
        d("field/s.toml"),
        format!(
            "name = \"S\"\nparent = \"../r.toml\"\nkick_off = 915.0\n{FIELD}{}",
            leg("st.csv", "A001Mc", "s", None, None)
        ),
    )
    .expect("written"); // ok: test
    stations(&d("field/plain.csv"), 0.0, 900.0);
    let out = boresight()
        .current_dir(dir.path())
        .args(["scan", "r.toml", "--field", "field", "-o", "rows.csv"])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        stderr.contains("field well plain") && stderr.contains("--error-model"),
        "{stderr}"
    );
}

/// A Rev 0 tool in a well file reads the toolface: refused without one (naming the leg and
/// the terms), and with the borehole's the well runs under it.
#[test]
fn a_rev0_tool_in_a_well_takes_the_borehole_toolface() {
    let dir = tempfile::tempdir().unwrap();
    let gyro = fixture("well/gyro_top.csv");
    let well = dir.path().join("W.toml");
    std::fs::write(
        &well,
        format!(
            "name = \"W\"\nunits = \"m\"\nslot = {{ tvd = 0.0, north = 0.0, east = 0.0 }}\n\
             [field]\nb_total = 50000.0\ndip = 65.0\ndeclination = 3.5\n\
             [[leg]]\nsurvey = {gyro:?}\ntool = \"MWD_Rev0\"\nrun = \"r1\"\n"
        ),
    )
    .unwrap();
    let out = dir.path().join("out.csv");
    let refused = boresight()
        .args(["well", well.to_str().unwrap(), "-o", out.to_str().unwrap()])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&refused.get_output().stderr).to_string();
    assert!(
        stderr.contains("leg 1") && stderr.contains("toolface") && stderr.contains("ABX"),
        "{stderr}"
    );
    boresight()
        .args(["well", well.to_str().unwrap(), "-o", out.to_str().unwrap()])
        .args(["--toolface", "borehole"])
        .assert()
        .success();
    let sigma = Csv::read(&out).col("sigma_l");
    assert!(sigma.iter().all(|s| s.is_finite()) && *sigma.last().unwrap() > 0.0);
}

/// `trajectory` and `plot` take a well file: `trajectory WELL.toml` writes what `well`
/// writes, bit for bit, and refuses the options the well file answers itself; `plot` draws
/// the well's definitive survey under its name.
#[test]
fn trajectory_and_plot_take_a_well_file() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    let demo = fixture("well/D-1.toml");
    boresight()
        .args(["well", &demo, "-o", a.to_str().unwrap()])
        .assert()
        .success();
    boresight()
        .args(["trajectory", &demo, "-o", b.to_str().unwrap()])
        .assert()
        .success();
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let refused = boresight()
        .args(["trajectory", &demo, "-o", b.to_str().unwrap()])
        .args(["--error-model", "A001Mc"])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&refused.get_output().stderr).to_string();
    assert!(
        stderr.contains("--error-model") && stderr.contains("D-1.toml"),
        "{stderr}"
    );
    let svg = dir.path().join("w.svg");
    boresight()
        .args([
            "plot",
            &demo,
            a.to_str().unwrap(),
            "-o",
            svg.to_str().unwrap(),
        ])
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("<svg") && text.contains("D-1"),
        "the well's name in the legend"
    );
}

/// A north-seeking gyro leg in a well (GYRO-NS, A020Gb, whose gyrocompass terms need the
/// latitude: the well file's field gives it): its covariances are those `trajectory
/// --error-model A020Gb` gives the same stations.
#[test]
fn a_north_seeking_gyro_tops_a_well() {
    let dir = tempfile::tempdir().unwrap();
    let gyro = fixture("well/gyro_top.csv");
    let well = dir.path().join("W.toml");
    std::fs::write(
        &well,
        format!(
            "name = \"W\"\nunits = \"m\"\nslot = {{ tvd = 0.0, north = 0.0, east = 0.0 }}\n\
             [field]\nb_total = 50000.0\ndip = 65.0\ndeclination = 3.5\nlatitude = 58.4\n\
             [[leg]]\nsurvey = {gyro:?}\ntool = \"A020Gb\"\nrun = \"g1\"\n"
        ),
    )
    .unwrap();
    let (a, b) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    boresight()
        .args(["well", well.to_str().unwrap(), "-o", a.to_str().unwrap()])
        .assert()
        .success();
    boresight()
        .args(["trajectory", &gyro, "-o", b.to_str().unwrap()])
        .args(["--error-model", "A020Gb", "--latitude", "58.4"])
        .args([
            "--ref-b-total",
            "50000",
            "--ref-dip",
            "65",
            "--declination",
            "3.5",
        ])
        .assert()
        .success();
    let (w, t) = (Csv::read(&a), Csv::read(&b));
    for col in ["nn", "ee", "vv"] {
        let (x, y) = (w.col(col), t.col(col));
        assert_eq!(x.len(), y.len());
        for (p, q) in x.iter().zip(&y) {
            assert!(
                (p - q).abs() <= 1e-12 * q.abs().max(1e-9),
                "{col}: {p} vs {q}"
            );
        }
    }
    assert!(*w.col("nn").last().unwrap() > 0.0);
}

/// A Rev 0-2 tool on a log leg reads each station's measured toolface (the solved φ, as
/// `process` gives it); a station-list leg under such a tool has none and is refused,
/// naming the leg, unless the borehole's is asked for; and the two toolfaces give
/// different sigmas.
#[test]
fn a_rev0_tool_on_a_log_leg_reads_its_measured_toolface() {
    let dir = tempfile::tempdir().unwrap();
    let well = |name: &str, top_tool: &str| {
        let path = dir.path().join(name);
        std::fs::write(
            &path,
            format!(
                "name = \"W\"\nunits = \"m\"\nslot = {{ tvd = 0.0, north = 0.0, east = 0.0 }}\n\
                 [field]\nb_total = 50000.0\ndip = 65.0\ndeclination = 3.5\n\
                 [[leg]]\nsurvey = {:?}\ntool = \"{top_tool}\"\nrun = \"g\"\nto = 600.0\n\
                 [[leg]]\nlog = {:?}\ncalibration = {:?}\ntool = \"MWD_Rev0\"\nrun = \"r1\"\n",
                fixture("well/gyro_top.csv"),
                fixture("well/run1.mcap"),
                fixture("solve/probe.toml"),
            ),
        )
        .unwrap();
        path
    };
    let (measured, borehole) = (dir.path().join("m.csv"), dir.path().join("b.csv"));
    let ok = well("ok.toml", "B021Ga");
    boresight()
        .args([
            "well",
            ok.to_str().unwrap(),
            "-o",
            measured.to_str().unwrap(),
        ])
        .assert()
        .success();
    boresight()
        .args([
            "well",
            ok.to_str().unwrap(),
            "-o",
            borehole.to_str().unwrap(),
        ])
        .args(["--toolface", "borehole"])
        .assert()
        .success();
    let (m, b) = (Csv::read(&measured), Csv::read(&borehole));
    let (sm, sb) = (m.col("sigma_l"), b.col("sigma_l"));
    assert!(sm.iter().chain(&sb).all(|s| s.is_finite()));
    let (tm, tb) = (*sm.last().unwrap(), *sb.last().unwrap());
    assert!(
        (tm - tb).abs() > 1e-6 * tb,
        "measured {tm} against borehole {tb}"
    );
    // The gyro leg (B021Ga reads no toolface) is the same under both.
    let rows = m.col("md").iter().filter(|&&x| x <= 600.0).count();
    assert_eq!(sm[..rows], sb[..rows]);
    // A station list under a Rev 0 tool has no toolface of its own.
    let bad = well("bad.toml", "MWD_Rev0");
    let refused = boresight()
        .args([
            "well",
            bad.to_str().unwrap(),
            "-o",
            measured.to_str().unwrap(),
        ])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&refused.get_output().stderr).to_string();
    assert!(
        stderr.contains("leg 1") && stderr.contains("toolface") && stderr.contains("bad.toml"),
        "{stderr}"
    );
}
