//! `boresight trajectory` and `boresight check` on the reference listings.

use crate::util::{Csv, boresight, fixture};

fn run(args: &[&str]) -> Csv {
    let out = boresight()
        .arg("trajectory")
        .args(args)
        .args(["-o", "-"])
        .assert()
        .success();
    Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout))
}

#[test]
fn vendor_report_well_9h_to_the_last_digit() {
    // Column names as the report prints them ("Measured Depth ( ft )", ...).
    let got = run(&[
        &fixture("reference/wellpathpy_well-9H_full.csv"),
        "--units",
        "ft",
        "--vs-azimuth",
        "177.43",
    ]);
    assert_eq!(
        got.header,
        ["md", "inc", "azi", "tvd", "north", "east", "dls", "vsec"]
    );
    let listing = std::fs::read_to_string(
        crate::util::fixtures().join("reference/wellpathpy_well-9H_full.csv"),
    )
    .expect("listing");
    let listed: Vec<Vec<f64>> = listing
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("Comments"))
        .map(|l| {
            l.split(',')
                .skip(1)
                .take(8)
                .map(|c| c.parse().expect("number"))
                .collect()
        })
        .collect();
    assert_eq!(got.rows.len(), listed.len());
    // md, inc, azi, tvd, vs, ns, ew, dls in the report's order.
    for (name, k) in [
        ("tvd", 3),
        ("vsec", 4),
        ("north", 5),
        ("east", 6),
        ("dls", 7),
    ] {
        for (a, row) in got.col(name).iter().zip(&listed) {
            assert!((a - row[k]).abs() < 1e-6, "{name}: {a} vs {}", row[k]);
        }
    }
}

#[test]
fn at_returns_rows_at_exactly_those_mds_on_the_arc() {
    let file = fixture("reference/clearance_set_reference_well.csv");
    let stations = run(&[&file]);
    let at = run(&[&file, "--at", "1050,1080,1234.5"]);
    assert_eq!(at.col("md"), vec![1050.0, 1080.0, 1234.5]);
    // At a station the row is the station's.
    let md = stations.col("md");
    let i = md.iter().position(|m| *m == 1080.0).expect("station 1080");
    assert_eq!(at.rows[1], stations.rows[i]);
    // Between stations the inclination is turned by the same fraction of the build.
    let inc = at.col("inc")[2];
    assert!(
        inc > stations.col("inc")[i + 5] && inc < stations.col("inc")[i + 6],
        "{inc}"
    );
}

#[test]
fn step_adds_rows_between_stations() {
    let file = fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv");
    let stations = run(&[&file]);
    let stepped = run(&[&file, "--step", "10"]);
    assert!(stepped.rows.len() > 2 * stations.rows.len());
    let md = stepped.col("md");
    assert!(md.windows(2).all(|w| w[1] > w[0]));
    for m in stations.col("md") {
        assert!(md.contains(&m));
    }
}

#[test]
fn feet_and_metres_differ_only_in_dls_course() {
    let file = fixture("reference/iscwsa2_mwd_rev5_wellpath_cov.csv");
    let ft = run(&[&file, "--units", "ft"]);
    let m = run(&[&file]);
    assert_eq!(ft.col("tvd"), m.col("tvd"));
    for (a, b) in ft.col("dls").iter().zip(m.col("dls")) {
        assert!((a - b * 100.0 / 30.0).abs() < 1e-9 * a.abs().max(1.0));
    }
}

#[test]
fn iscwsa_listings_within_their_rounding() {
    for (file, tol, units) in [
        ("iscwsa1_mwd_rev5_wellpath_cov.csv", 0.01, "m"),
        ("iscwsa2_mwd_rev5_wellpath_cov.csv", 0.04, "ft"),
        ("iscwsa3_mwd_rev5_wellpath_cov.csv", 0.04, "m"),
    ] {
        let path = fixture(&format!("reference/{file}"));
        let got = run(&[&path, "--units", units]);
        let listed = Csv::read(std::path::Path::new(&path));
        for (a, b) in got.col("tvd").iter().zip(listed.col("tvd_expected")) {
            assert!((a - b).abs() < tol, "{file}: {a} vs {b}");
        }
    }
}

#[test]
fn parquet_carries_the_columns_and_the_settings() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("t.parquet");
    boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
        ])
        .args(["--tie-in", "0,0,0,0,0,0", "--vs-azimuth", "45", "-o"])
        .arg(&out)
        .assert()
        .success();
    let bytes = std::fs::read(&out).expect("parquet");
    assert_eq!(&bytes[..4], b"PAR1");
    let text = String::from_utf8_lossy(&bytes);
    for key in [
        "units",
        "tie_in",
        "method",
        "vs_azimuth_deg",
        "input",
        "tool",
        "minimum-curvature",
    ] {
        assert!(text.contains(key), "metadata {key}");
    }
    // Parquet reads back to the CSV's numbers exactly.
    let csv = dir.path().join("t.csv");
    boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "--vs-azimuth",
            "45",
            "-o",
        ])
        .arg(&csv)
        .assert()
        .success();
    crate::util::assert_same_numbers(&out, &csv);
}

#[test]
fn check_exits_1_on_a_half_metre_difference_and_0_on_equal_files() {
    let dir = tempfile::tempdir().expect("tempdir");
    let golden = dir.path().join("golden.csv");
    boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "-o",
        ])
        .arg(&golden)
        .assert()
        .success();
    boresight()
        .arg("check")
        .arg(&golden)
        .arg(&golden)
        .assert()
        .success();
    // Move one station's TVD by 0.5 m.
    let text = std::fs::read_to_string(&golden).expect("golden");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut cells: Vec<String> = lines[100].split(',').map(str::to_string).collect();
    let tvd: f64 = cells[3].parse().expect("tvd");
    cells[3] = (tvd + 0.5).to_string();
    lines[100] = cells.join(",");
    let changed = dir.path().join("changed.csv");
    std::fs::write(&changed, lines.join("\n") + "\n").expect("write");
    boresight()
        .arg("check")
        .arg(&changed)
        .arg(&golden)
        .assert()
        .code(1)
        .stdout(predicates::str::contains("FAILED"))
        .stdout(predicates::str::contains("tvd by 0.5"));
    // A missing row is a difference too.
    lines.remove(50);
    std::fs::write(&changed, lines.join("\n") + "\n").expect("write");
    boresight()
        .arg("check")
        .arg(&changed)
        .arg(&golden)
        .assert()
        .code(1);
}

#[test]
fn witsml_and_las_carry_the_trajectory_and_witsml_reads_back() {
    let dir = tempfile::tempdir().expect("tempdir");
    let listing = fixture("reference/wellpathpy_well-9H_full.csv");
    let args = ["--units", "ft", "--vs-azimuth", "177.43"];
    let csv = run(&[&listing, args[0], args[1], args[2], args[3]]);
    for ext in ["xml", "las"] {
        let out = dir.path().join(format!("t.{ext}"));
        boresight()
            .args(["trajectory", &listing])
            .args(args)
            .arg("-o")
            .arg(&out)
            .assert()
            .success();
        let text = std::fs::read_to_string(&out).expect("written");
        if ext == "xml" {
            assert!(text.contains(
                r#"<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">"#
            ));
            assert!(text.contains(r#"<dls uom="dega/100ft">"#));
            assert!(text.contains(r#"<md uom="ft">"#));
        } else {
            assert!(text.starts_with("~Version Information\n VERS."));
            assert!(text.contains(" STRT.F"));
            assert!(text.contains(" DLS.DEG/100F"));
            // The data lines: the CSV's numbers, shortest round-trip text, MD first.
            let data: Vec<Vec<f64>> = text
                .lines()
                .skip_while(|l| !l.starts_with("~ASCII"))
                .skip(1)
                .map(|l| l.split(' ').map(|c| c.parse().expect("number")).collect())
                .collect();
            assert_eq!(data.len(), csv.rows.len());
            for (k, name) in csv.header.iter().enumerate() {
                let col: Vec<f64> = data.iter().map(|r| r[k]).collect();
                assert_eq!(col, csv.col(name), "{name}");
            }
        }
    }
    // The WITSML file as a survey: the same trajectory, within the 1e-9 of recomputing
    // positions from the degrees (the stations' md, inc and azi are bit for bit).
    let xml = dir.path().join("t.xml").display().to_string();
    let back = run(&[&xml, args[0], args[1], args[2], args[3]]);
    assert_eq!(back.header, csv.header);
    for name in ["md", "inc", "azi"] {
        assert_eq!(back.col(name), csv.col(name), "{name}");
    }
    for name in ["tvd", "north", "east", "dls", "vsec"] {
        for (a, b) in back.col(name).iter().zip(csv.col(name)) {
            assert!((a - b).abs() <= 1e-9, "{name}: {a} {b}");
        }
    }
    // Read with the default units (m), a feet document is converted and says so.
    let out = boresight()
        .args(["trajectory", &xml, "-o", "-"])
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&out.get_output().stderr);
    assert!(stderr.contains("depths in ft, converted to m"), "{stderr}");
    let metres = Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout));
    let (m, ft) = (metres.col("md"), csv.col("md"));
    assert!((m[10] - ft[10] * 0.3048).abs() < 1e-9);
}
