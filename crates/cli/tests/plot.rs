//! `boresight plot` and `process --plot`: the SVG parses and holds every panel.

use crate::util::{boresight, fixture};

fn texts(doc: &roxmltree::Document<'_>) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect()
}

#[test]
fn a_processed_run_is_drawn_with_labelled_axes_and_qc() {
    let dir = tempfile::tempdir().expect("tempdir");
    let svg_path = dir.path().join("run.svg");
    boresight()
        .args([
            "process",
            &fixture("logs/demo_json.mcap"),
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
            "-o",
            "-",
            "--plot",
        ])
        .arg(&svg_path)
        .assert()
        .success();
    let svg = std::fs::read_to_string(&svg_path).expect("svg");
    let doc = roxmltree::Document::parse(&svg).expect("the SVG parses");
    let t = texts(&doc);
    for label in [
        "Plan view",
        "Vertical section",
        "East (m)",
        "North (m)",
        "TVD (m)",
        "G total (g)",
        "B total (nT)",
        "Dip (°)",
        "MD (m)",
    ] {
        assert!(t.iter().any(|x| x == label), "{label} in {t:?}");
    }
    // The plan and section lines hold every point of the trajectory (41 rows).
    let lines: Vec<usize> = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .filter_map(|n| n.attribute("points"))
        .map(|p| p.split_whitespace().count())
        .collect();
    assert!(lines.iter().filter(|n| **n == 41).count() >= 2, "{lines:?}");
    // 40 stations in each QC panel, the 10 flagged ones crossed.
    let circles = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .count();
    assert_eq!(circles, 3 * 40);
}

#[test]
fn several_trajectories_overlay_with_a_legend() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("two.svg");
    boresight()
        .args([
            "plot",
            &fixture("golden/iscwsa1.csv"),
            &fixture("golden/clearance-reference.csv"),
        ])
        .arg("-o")
        .arg(&out)
        .assert()
        .code(2); // the ISCWSA golden has no north/east columns: named in the error
    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    for (src, dst) in [
        ("reference/iscwsa1_mwd_rev5_wellpath_cov.csv", &a),
        ("reference/clearance_set_reference_well.csv", &b),
    ] {
        boresight()
            .args(["trajectory", &fixture(src), "-o"])
            .arg(dst)
            .assert()
            .success();
    }
    boresight()
        .arg("plot")
        .arg(&a)
        .arg(&b)
        .arg("-o")
        .arg(&out)
        .assert()
        .success();
    let svg = std::fs::read_to_string(&out).expect("svg");
    let doc = roxmltree::Document::parse(&svg).expect("parses");
    let t = texts(&doc);
    assert!(
        t.iter().any(|x| x == "a") && t.iter().any(|x| x == "b"),
        "{t:?}"
    );
    assert!(
        !t.iter().any(|x| x == "G total (g)"),
        "no QC panels without QC columns"
    );
}
