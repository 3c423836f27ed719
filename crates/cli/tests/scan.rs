//! `scan`: a reference against a field: every well within the radius found (checked by brute
//! force), the alarm report, tables of wells, and the field's bad files named.

use std::path::Path;

use boresight_survey::{Method, Stations, TieIn, Trajectory};

use crate::util::{Csv, boresight};

/// A deterministic generator (a 64-bit LCG): the field is the same on every run.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A well's stations: vertical to its kick-off, building at `build` °/30 m to `hold`°
/// towards `azi`, to `td`, every 30 m.
fn stations(kick_off: f64, build: f64, hold: f64, azi: f64, td: f64) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::new();
    let mut md = 0.0;
    while md <= td + 1e-9 {
        let inc = ((md - kick_off).max(0.0) * build / 30.0).min(hold);
        out.push((md, inc, azi));
        md += 30.0;
    }
    out
}

/// The survey's CSV, its first row giving the slot.
fn survey_csv(slot: (f64, f64), s: &[(f64, f64, f64)]) -> String {
    let mut text = String::from("md,inc,azi,tvd,north,east\n");
    for (k, (md, inc, azi)) in s.iter().enumerate() {
        if k == 0 {
            text.push_str(&format!("{md},{inc},{azi},0,{},{}\n", slot.0, slot.1));
        } else {
            text.push_str(&format!("{md},{inc},{azi},,,\n"));
        }
    }
    text
}

fn trajectory(slot: (f64, f64), s: &[(f64, f64, f64)]) -> Trajectory {
    let stations = Stations::from_degrees(
        s.iter().map(|x| x.0).collect(),
        s.iter().map(|x| x.1).collect(),
        s.iter().map(|x| x.2).collect(),
    )
    .expect("stations"); // ok: test
    let tie = TieIn {
        north: slot.0,
        east: slot.1,
        ..TieIn::default()
    };
    Trajectory::compute(stations, &tie, Method::MinimumCurvature).expect("trajectory") // ok: test
}

/// The least distance between two wells by brute force: both sampled every metre of MD.
fn brute_force_distance(a: &Trajectory, b: &Trajectory) -> f64 {
    let sample = |t: &Trajectory| -> Vec<[f64; 3]> {
        let td = *t.stations().md().last().expect("stations"); // ok: test
        (0..=td as usize)
            .map(|m| {
                let p = t.at_md(m as f64).expect("on the well"); // ok: test
                [p.north, p.east, p.tvd]
            })
            .collect()
    };
    let (pa, pb) = (sample(a), sample(b));
    let mut best = f64::INFINITY;
    for p in &pa {
        for q in &pb {
            let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
            best = best.min(d);
        }
    }
    best
}

const MODEL: [&str; 8] = [
    "--error-model",
    "A001Mc",
    "--ref-b-total",
    "50000",
    "--ref-dip",
    "65",
    "--declination",
    "0",
];

/// Nine pads 500 m apart, six wells each of random kick-off, build and azimuth; a
/// reference on the middle pad. Every well that the brute-force check puts within the
/// radius is in the output, and none beyond it (within the 1 m of its sampling).
#[test]
fn the_scan_reports_every_well_within_the_radius() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let mut rng = Lcg(7);
    let mut wells = Vec::new();
    for pad in 0..9 {
        let (pn, pe) = (500.0 * f64::from(pad / 3), 500.0 * f64::from(pad % 3));
        let folder = dir.path().join(format!("pad{pad}"));
        std::fs::create_dir(&folder).expect("mkdir"); // ok: test
        for w in 0..6 {
            let slot = (pn + 3.0 * f64::from(w), pe);
            let s = stations(
                100.0 + 400.0 * rng.next(),
                1.0 + 2.0 * rng.next(),
                20.0 + 60.0 * rng.next(),
                360.0 * rng.next(),
                900.0 + 600.0 * rng.next(),
            );
            let name = format!("P{pad}-{w}");
            std::fs::write(folder.join(format!("{name}.csv")), survey_csv(slot, &s))
                .expect("write"); // ok: test
            wells.push((name, trajectory(slot, &s)));
        }
    }
    let ref_slot = (500.0 + 1.5, 500.0 + 2.0);
    let ref_stations = stations(300.0, 2.0, 60.0, 45.0, 1500.0);
    let reference = dir.path().join("new-well.csv");
    std::fs::write(&reference, survey_csv(ref_slot, &ref_stations)).expect("write"); // ok: test
    let ref_trajectory = trajectory(ref_slot, &ref_stations);
    let summary = dir.path().join("summary.csv");
    let radius = 400.0;
    let out = boresight()
        .arg("scan")
        .arg(&reference)
        .arg("--field")
        .arg(dir.path())
        .args(MODEL)
        .args(["--radius", &radius.to_string(), "-o"])
        .arg(dir.path().join("rows.csv"))
        .arg("--summary")
        .arg(&summary)
        .output()
        .expect("runs"); // ok: test
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let t = Csv::read(&summary);
    let found = t.text("well");
    let cc = t.col("cc_dist");
    let min_sf = t.col("min_sf");
    let status = t.text("status");
    let mut within = 0;
    for (name, w) in &wells {
        let d = brute_force_distance(&ref_trajectory, w);
        let reported = found.iter().position(|f| f == name);
        if d <= radius - 1.0 {
            within += 1;
            assert!(reported.is_some(), "{name} at {d:.1} m not reported");
        }
        if d > radius + 1.0 {
            assert!(reported.is_none(), "{name} at {d:.1} m reported");
        }
        if let Some(i) = reported {
            // The summary's cc_dist is at the least SF, not the least distance: never
            // below the brute force's least distance (less its 1 m sampling).
            assert!(
                cc[i] >= d - 1.0,
                "{name}: cc {} below the least distance {d}",
                cc[i]
            );
            let expected = if min_sf[i] < 1.0 {
                "stop"
            } else if min_sf[i] < 1.5 {
                "review"
            } else {
                "ok"
            };
            assert_eq!(status[i], expected, "{name}");
        }
    }
    assert!(
        within >= 10 && within < wells.len(),
        "{within} of {} within",
        wells.len()
    );
    assert!(stderr.contains("54 wells in the field"), "{stderr}");
    assert!(stderr.contains("stop (SF < 1)"), "{stderr}");
    // The clearance rows are clearance's, for the wells of the summary only.
    let rows = Csv::read(&dir.path().join("rows.csv"));
    let mut offsets = rows.text("offset");
    offsets.dedup();
    assert_eq!(offsets, found);
}

fn field_well(dir: &Path, name: &str, east: f64) {
    let s = stations(200.0, 2.0, 30.0, 90.0, 600.0);
    std::fs::write(dir.join(name), survey_csv((0.0, east), &s)).expect("write"); // ok: test
}

fn scan_of(dir: &Path, extra: &[&str]) -> std::process::Output {
    // The reference beside the field's folder, not in it.
    let root = dir.parent().expect("a parent"); // ok: test
    let reference = root.join("ref.csv");
    let s = stations(200.0, 2.0, 30.0, 270.0, 600.0);
    std::fs::write(&reference, survey_csv((0.0, 0.0), &s)).expect("write"); // ok: test
    boresight()
        .arg("scan")
        .arg(&reference)
        .arg("--field")
        .arg(dir)
        .args(MODEL)
        .args(["-o", "-", "--summary"])
        .arg(root.join("summary.csv"))
        .args(extra)
        .output()
        .expect("runs") // ok: test
}

/// A file that is not a survey is left out with a note; an unreadable survey or a well of
/// no stations stops the scan (a well not checked) unless --skip-unreadable, each named;
/// two wells of one name stop it always, both named.
#[test]
fn a_fields_bad_files_are_named() {
    let root = tempfile::tempdir().expect("tempdir"); // ok: test
    let dir = root.path().join("field");
    std::fs::create_dir(&dir).expect("mkdir"); // ok: test
    field_well(&dir, "A-1.csv", 5.0);
    field_well(&dir, "A-2.csv", 10.0);
    std::fs::write(dir.join("README.txt"), "pad A").expect("write"); // ok: test
    let out = scan_of(&dir, &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("1 files left out, not surveys") && stderr.contains("README.txt"),
        "{stderr}"
    );

    std::fs::write(dir.join("broken.csv"), "md,inc,azi\n0,0,0\n30,x,0\n").expect("write"); // ok: test
    std::fs::write(dir.join("empty.csv"), "md,inc,azi\n").expect("write"); // ok: test
    let out = scan_of(&dir, &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("broken.csv") && stderr.contains("line 3"),
        "{stderr}"
    );
    assert!(
        stderr.contains("empty.csv") && stderr.contains("no stations"),
        "{stderr}"
    );
    assert!(
        stderr.contains("2 of the field's survey files could not be read"),
        "{stderr}"
    );

    let out = scan_of(&dir, &["--skip-unreadable"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("going on without 2 unreadable"), "{stderr}");
    let t = Csv::read(&root.path().join("summary.csv"));
    assert_eq!(t.text("well"), ["A-1", "A-2"]);

    let pad = dir.join("pad2");
    std::fs::create_dir(&pad).expect("mkdir"); // ok: test
    field_well(&pad, "A-1.csv", 15.0);
    let out = scan_of(&dir, &["--skip-unreadable"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("two wells named 'A-1'") && stderr.contains("pad2"),
        "{stderr}"
    );
}

/// A table of wells (a `well` column) is a field; the reference's own name in it is the
/// reference itself, left out; --strict exits 3 on a stop.
#[test]
fn a_table_of_wells_is_a_field() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let mut text = String::from("well,md,inc,azi,tvd,north,east\n");
    for (name, east) in [("ref", 0.0), ("B-1", 2.0), ("B-2", 30.0)] {
        for (k, (md, inc, azi)) in stations(200.0, 2.0, 30.0, 90.0, 600.0).iter().enumerate() {
            if k == 0 {
                text.push_str(&format!("{name},{md},{inc},{azi},0,0,{east}\n"));
            } else {
                text.push_str(&format!("{name},{md},{inc},{azi},,,\n"));
            }
        }
    }
    let field = dir.path().join("wells.csv");
    std::fs::write(&field, text).expect("write"); // ok: test
    let reference = dir.path().join("ref.csv");
    let s = stations(200.0, 2.0, 30.0, 90.0, 600.0);
    std::fs::write(&reference, survey_csv((0.0, 1.0), &s)).expect("write"); // ok: test
    let out = boresight()
        .arg("scan")
        .arg(&reference)
        .arg("--field")
        .arg(&field)
        .args(MODEL)
        .args(["-o", "-", "--strict", "--summary"])
        .arg(dir.path().join("s.csv"))
        .output()
        .expect("runs"); // ok: test
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("taken to be the reference itself"),
        "{stderr}"
    );
    let t = Csv::read(&dir.path().join("s.csv"));
    assert_eq!(t.text("well"), ["B-1", "B-2"]);
    assert_eq!(t.text("status")[0], "stop");
    assert!(stderr.contains("scan: stop: B-1"), "{stderr}");
}

/// Runs the command; its stderr is the message when it fails.
fn succeeded(cmd: &mut assert_cmd::Command) -> std::process::Output {
    let out = cmd.output().expect("runs"); // ok: test
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// `scan --all` on the bundled field: each pair once, its reference the earlier well (all
/// start at the surface), and for one well every pair it leads is what a scan of that well
/// against the field reports, row for row.
#[test]
fn every_pair_of_a_field_once_and_as_a_scan_of_each_well() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let field = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/field/wells");
    let pairs_summary = dir.path().join("pairs.csv");
    let out = boresight()
        .args(["scan", "--all", "--field"])
        .arg(&field)
        .args(MODEL)
        .args(["--radius", "500", "-o"])
        .arg(dir.path().join("rows.csv"))
        .arg("--summary")
        .arg(&pairs_summary)
        .output()
        .expect("runs"); // ok: test
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("24 wells in the field"), "{stderr}");
    let t = Csv::read(&pairs_summary);
    let (refs, wells, min_sf) = (t.text("reference"), t.text("well"), t.col("min_sf"));
    let mut seen = std::collections::HashSet::new();
    for (r, w) in refs.iter().zip(&wells) {
        assert_ne!(r, w, "a well paired with itself");
        // The wells of the bundled field are named in the field's order.
        assert!(r < w, "{r} and {w}: the reference is the earlier");
        assert!(seen.insert((r.clone(), w.clone())), "{r} and {w} twice");
    }
    assert!(seen.len() > 24, "{} pairs", seen.len());
    // The first well against the rest: the pairs it leads, exactly.
    let first = field.join("pad00/P00-W00.csv");
    let single = dir.path().join("single.csv");
    succeeded(
        boresight()
            .arg("scan")
            .arg(&first)
            .arg("--field")
            .arg(&field)
            .args(MODEL)
            .args(["--radius", "500", "-o", "-", "--summary"])
            .arg(&single),
    );
    let s = Csv::read(&single);
    let led: Vec<(String, f64)> = refs
        .iter()
        .zip(&wells)
        .zip(&min_sf)
        .filter(|((r, _), _)| r.as_str() == "P00-W00")
        .map(|((_, w), sf)| (w.clone(), *sf))
        .collect();
    let scanned: Vec<(String, f64)> = s.text("well").into_iter().zip(s.col("min_sf")).collect();
    assert_eq!(led, scanned);
    // --all --plot draws the well of the pair of least SF, against the wells it leads.
    let svg = dir.path().join("x.svg");
    let out = boresight()
        .args(["scan", "--all", "--field"])
        .arg(&field)
        .args(MODEL)
        .args(["--radius", "500", "-o"])
        .arg(dir.path().join("rows2.csv"))
        .arg("--plot")
        .arg(&svg)
        .output()
        .expect("runs"); // ok: test
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let worst = (0..min_sf.len())
        .min_by(|&a, &b| min_sf[a].total_cmp(&min_sf[b]))
        .expect("pairs"); // ok: test
    let (r, w) = (&refs[worst], &wells[worst]);
    assert!(
        stderr.contains(&format!(
            "the plot draws {r} (in the pair of least SF, with {w})"
        )),
        "{stderr}"
    );
    let text = std::fs::read_to_string(&svg).expect("svg"); // ok: test
    assert!(
        text.contains("Travelling cylinder")
            && text.contains(r.as_str())
            && text.contains(w.as_str())
    );
}

/// The scan's plot: the spider, the travelling cylinder (high side up, or north up), the
/// ladder and the SF shaded by the rule, every well in a colour of its own with a legend;
/// `plot --clearance` draws the same from the scan's output, with its rule.
#[test]
fn the_scans_plots() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/field");
    let svg = dir.path().join("scan.svg");
    let rows = dir.path().join("rows.parquet");
    let summary = dir.path().join("summary.csv");
    succeeded(
        boresight()
            .arg("scan")
            .arg(root.join("new-well.csv"))
            .arg("--field")
            .arg(root.join("wells"))
            .args(MODEL)
            .args(["--radius", "500", "--rule", "stop=1.0,review=2.0", "-o"])
            .arg(&rows)
            .arg("--summary")
            .arg(&summary)
            .arg("--plot")
            .arg(&svg),
    );
    let text = std::fs::read_to_string(&svg).expect("svg"); // ok: test
    for part in [
        "Spider: plan around the slot",
        "Travelling cylinder (high side up)",
        "HS 0°",
        "Ladder: centre to centre",
        "distance at SF 1",
        "Separation factor",
        "\nstop\n",
        "\nSF = 1\n",
        "\nSF = 2\n",
        "P00-W01",
    ] {
        assert!(text.contains(part), "no '{part}' in the plot");
    }
    // Every well of the report is in the legend.
    for well in Csv::read(&summary).text("well") {
        // plotters writes each text's content on a line of its own.
        assert!(
            text.contains(&format!("\n{well}\n")),
            "{well} not in the legend"
        );
    }
    let reference = dir.path().join("new-well.csv");
    succeeded(
        boresight()
            .arg("trajectory")
            .arg(root.join("new-well.csv"))
            .arg("-o")
            .arg(&reference),
    );
    let again = dir.path().join("again.svg");
    succeeded(
        boresight()
            .arg("plot")
            .arg(&reference)
            .arg("-o")
            .arg(&again)
            .arg("--clearance")
            .arg(&rows)
            .args(["--tc-north-up", "--tc-radius", "60"]),
    );
    let text = std::fs::read_to_string(&again).expect("svg"); // ok: test
    for part in [
        "Travelling cylinder (north up)",
        "\nN\n",
        "60 m",
        // The scan's own rule, read from its output.
        "\nSF = 2\n",
    ] {
        assert!(text.contains(part), "no '{part}' in plot --clearance's");
    }
}
