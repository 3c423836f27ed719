//! LAS 2.0 surveys read wherever a survey is read (fixtures/las, made with their expected
//! trajectories by wellpathpy on the curves lasio reads: scripts/make_las_fixtures.py).

use std::path::Path;

use crate::util::{Csv, boresight, fixture};

fn column(csv: &Csv, name: &str) -> Vec<f64> {
    let k = csv.header.iter().position(|h| h == name).expect("column"); // ok: test
    csv.rows
        .iter()
        .map(|r| r[k].parse().unwrap_or(f64::NAN))
        .collect()
}

fn worst(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn trajectory(las: &str, extra: &[&str]) -> (Csv, String) {
    let out = boresight()
        .args(["trajectory", &fixture(las)])
        .args(extra)
        .args(["-o", "-"])
        .output()
        .expect("run"); // ok: test
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{stderr}");
    (Csv::parse(&String::from_utf8_lossy(&out.stdout)), stderr)
}

/// A vendor's survey in feet gives back its own listed TVD, northing and easting within
/// the listing's rounding (0.01 ft), and wellpathpy's within 1e-6 ft.
#[test]
fn a_vendor_survey_in_feet_gives_back_its_own_positions() {
    let (ours, _) = trajectory("las/vendor_ft.las", &["--units", "ft"]);
    let listed = Csv::read(Path::new(&fixture("las/vendor_ft.listing.csv")));
    let peer = Csv::read(Path::new(&fixture("las/vendor_ft.expected.csv")));
    for name in ["tvd", "north", "east"] {
        let to_listing = worst(&column(&ours, name), &column(&listed, name));
        assert!(
            to_listing <= 0.005 + 1e-9,
            "{name}: {to_listing} ft from the listing"
        );
        let to_peer = worst(&column(&ours, name), &column(&peer, name));
        assert!(to_peer < 1e-6, "{name}: {to_peer} ft from wellpathpy");
    }
}

/// A wrapped file in metres with radians: the same as wellpathpy.
#[test]
fn a_wrapped_survey_in_metres_and_radians() {
    let (ours, _) = trajectory("las/wrapped_m.las", &[]);
    let peer = Csv::read(Path::new(&fixture("las/wrapped_m.expected.csv")));
    for name in ["md", "tvd", "north", "east"] {
        let d = worst(&column(&ours, name), &column(&peer, name));
        assert!(d < 1e-9, "{name}: {d} m from wellpathpy");
    }
}

/// The header's field is used where no option gives it, and said; an option wins.
#[test]
fn the_headers_field_is_used_when_no_option_gives_it() {
    let model = ["--units", "ft", "--error-model", "A001Mc"];
    let (from_header, said) = trajectory("las/vendor_ft.las", &model);
    assert!(
        said.contains("declination (°) -1.8 from its header (MDEC)"),
        "{said}"
    );
    assert!(
        said.contains("total field (nT) 32150 from its header (MFLD)"),
        "{said}"
    );
    assert!(
        said.contains("dip (°) -12.5 from its header (MDIP)"),
        "{said}"
    );
    let mut explicit = model.to_vec();
    explicit.extend([
        "--declination",
        "-1.8",
        "--ref-b-total",
        "32150",
        "--ref-dip",
        "-12.5",
    ]);
    explicit.extend(["--grid-convergence", "0.42", "--latitude", "4.36179"]);
    let (given, quiet) = trajectory("las/vendor_ft.las", &explicit);
    assert!(!quiet.contains("from its header"), "{quiet}");
    assert_eq!(column(&from_header, "nn"), column(&given, "nn"));
    // Without an error model the field is not needed, and nothing is said.
    let (_, plain) = trajectory("las/vendor_ft.las", &["--units", "ft"]);
    assert!(!plain.contains("from its header"), "{plain}");
}

/// `check` takes a LAS golden file (its curves under the tool's names, in degrees).
#[test]
fn a_las_listing_is_a_golden_file() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    let out = dir.path().join("t.csv");
    boresight()
        .args(["trajectory", &fixture("las/wrapped_m.las")])
        .args(["-o", &out.display().to_string()])
        .assert()
        .success();
    boresight()
        .args([
            "check",
            &out.display().to_string(),
            &fixture("las/wrapped_m.las"),
        ])
        .args(["--tol-pos", "1e-9", "--tol-angle", "1e-9"])
        .assert()
        .success();
}

/// Bad files exit 2 with one line naming the line at fault.
#[test]
fn bad_las_files_name_the_line() {
    let dir = tempfile::tempdir().expect("tempdir"); // ok: test
    for (text, says) in [
        (
            "~V\n VERS. 2.0 :\n~W\n NULL. -999.25 :\n",
            "no ~Curve section",
        ),
        (
            "~C\n DEPT.F :\n INC.DEG :\n AZI.DEG :\n~A\n0 0 0\n200 1 1\n100 2 2\n",
            "line 8: MD 100 does not increase",
        ),
        (
            "~C\n DEPT.F :\n INC.DEG :\n AZI.DEG :\n~A\n0 0 0\n100 one 1\n",
            "line 7: 'one' is not a number (curve INC)",
        ),
        (
            "~C\n DEPT.LEAGUE :\n INC.DEG :\n AZI.DEG :\n~A\n0 0 0\n",
            "line 2: unknown unit 'LEAGUE'",
        ),
    ] {
        let path = dir.path().join("bad.las");
        std::fs::write(&path, text).expect("write"); // ok: test
        let out = boresight()
            .args([
                "trajectory",
                &path.display().to_string(),
                "--units",
                "ft",
                "-o",
                "-",
            ])
            .output()
            .expect("run"); // ok: test
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(says), "{says}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
}

/// `clearance` takes LAS wells, the reference's header field used as `trajectory` uses it.
#[test]
fn clearance_takes_las_wells_and_the_references_field() {
    let out = boresight()
        .args(["clearance", &fixture("las/vendor_ft.las"), "--units", "ft"])
        .args(["--offset", &fixture("las/vendor_ft.las")])
        .args(["--error-model", "A001Mc", "-o", "-"])
        .output()
        .expect("run"); // ok: test
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("declination (°) -1.8 from its header (MDEC)"),
        "{stderr}"
    );
    let rows = Csv::parse(&String::from_utf8_lossy(&out.stdout));
    assert!(!rows.rows.is_empty());
}
