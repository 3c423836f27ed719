//! `--error-model` (docs/guide/error-model.md) end to end: the ISCWSA workbook
//! #3 through `trajectory` in metres and in feet, per-source covariances that add up to the
//! total, the Parquet metadata, `process` with a model, and the refusals (exit 2 naming the
//! file, the term and the formula).

use std::path::Path;

use crate::util::{Csv, boresight, fixture};

/// The ISCWSA workbook #3 listing (Rev 5.1, A001Mc): md, inc, azi and the covariances.
fn workbook_3() -> (String, Csv) {
    let text =
        std::fs::read_to_string(fixture("reference/iscwsa3_mwd_rev5_wellpath_cov.csv")).unwrap();
    let body: String = text.lines().skip(1).collect::<Vec<_>>().join("\n");
    (body.clone(), Csv::parse(&body))
}

/// Its field: lat -40, G 9.80665, B 61000 nT, dip -70°, declination 13°.
const FIELD_3: [&str; 6] = [
    "--ref-b-total",
    "61000",
    "--ref-dip",
    "-70",
    "--declination",
    "13",
];

const COV: [&str; 12] = [
    "nn", "ee", "vv", "ne", "nv", "ev", "hh", "ll", "aa", "hl", "ha", "la",
];

fn survey_file(dir: &Path, listing: &Csv, md_scale: f64) -> String {
    let md = listing.col("md");
    let inc = listing.col("inc_deg");
    let azi = listing.col("azi_true_deg");
    let mut text = String::from("md,inc,azi\n");
    for k in 0..md.len() {
        text += &format!("{},{},{}\n", md[k] * md_scale, inc[k], azi[k]);
    }
    let path = dir.join("survey.csv");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// ISCWSA conformance: 5e-5 m² absolute or 1e-4 relative.
fn assert_conforms(got: &Csv, listing: &Csv, area: f64) {
    let mut checked = 0;
    for (i, name) in COV.iter().enumerate() {
        let have = got.col(name);
        let want = listing.col(&name.to_uppercase());
        assert_eq!(have.len(), want.len());
        for k in 0..want.len() {
            let h = have[k] * area;
            let d = (h - want[k]).abs();
            assert!(
                d <= 5e-5 || d <= 1e-4 * want[k].abs(),
                "row {k} {name} ({i}): {h} vs {}",
                want[k]
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 12 * 142);
}

#[test]
fn workbook_3_through_trajectory_in_metres_and_feet() {
    let dir = tempfile::tempdir().unwrap();
    let (_, listing) = workbook_3();
    let survey = survey_file(dir.path(), &listing, 1.0);
    let out = dir.path().join("out.csv");
    boresight()
        .args(["trajectory", &survey, "-o"])
        .arg(&out)
        .args(["--error-model", "A001Mc"])
        .args(FIELD_3)
        .assert()
        .success();
    let got = Csv::read(&out);
    assert_conforms(&got, &listing, 1.0);
    // sigma and the ellipse follow from the covariance.
    let (hh, sh) = (got.col("hh"), got.col("sigma_h"));
    let (major, minor) = (got.col("ellipse_major"), got.col("ellipse_minor"));
    let (nn, ee) = (got.col("nn"), got.col("ee"));
    for k in 0..hh.len() {
        assert!((sh[k] * sh[k] - hh[k]).abs() <= 1e-12 * hh[k].max(1.0));
        let trace = major[k] * major[k] + minor[k] * minor[k];
        assert!(
            (trace - (nn[k] + ee[k])).abs() <= 1e-9 * trace.max(1.0),
            "row {k}"
        );
    }

    // The same well in feet: covariances in ft², the same in m² (the engine works in m).
    let feet = dir.path().join("feet");
    std::fs::create_dir(&feet).unwrap();
    let survey_ft = survey_file(&feet, &listing, 1.0 / 0.3048);
    let out_ft = feet.join("out.csv");
    boresight()
        .args(["trajectory", &survey_ft, "--units", "ft", "-o"])
        .arg(&out_ft)
        .args(["--error-model", "MWD+SRGM", "--sigma", "2"])
        .args(FIELD_3)
        .assert()
        .success();
    let got_ft = Csv::read(&out_ft);
    assert_conforms(&got_ft, &listing, 0.3048 * 0.3048);
    let (m1, m2) = (got.col("ellipse_major"), got_ft.col("ellipse_major"));
    for k in 0..m1.len() {
        // 2σ in ft against 1σ in m.
        assert!((m2[k] * 0.3048 - 2.0 * m1[k]).abs() <= 1e-9 * m1[k].max(1.0));
    }
}

#[test]
fn per_source_covariances_add_up_to_the_total() {
    let dir = tempfile::tempdir().unwrap();
    let (_, listing) = workbook_3();
    let survey = survey_file(dir.path(), &listing, 1.0);
    let out = dir.path().join("out.csv");
    let sources = dir.path().join("sources.csv");
    boresight()
        .args(["trajectory", &survey, "-o"])
        .arg(&out)
        .args(["--error-model", "A001Mc", "--error-sources"])
        .arg(&sources)
        .args(FIELD_3)
        .assert()
        .success();
    let total = Csv::read(&out);
    let per = Csv::read(&sources);
    let names = per.text("source");
    assert_eq!(
        names.len(),
        141 * 35,
        "every station below the tie-in, every term"
    );
    assert!(names.contains(&"XCLA".to_string()) && names.contains(&"DEC-OH".to_string()));
    let md = per.col("md");
    let tmd = total.col("md");
    for name in ["nn", "ee", "vv", "ne", "nv", "ev"] {
        let values = per.col(name);
        let want = total.col(name);
        for (k, m) in tmd.iter().enumerate().skip(1) {
            let sum: f64 = md
                .iter()
                .zip(&values)
                .filter(|(x, _)| *x == m)
                .map(|(_, v)| v)
                .sum();
            assert!(
                (sum - want[k]).abs() <= 1e-9 * want[k].abs().max(1.0),
                "{name} at {m}"
            );
        }
    }
}

#[test]
fn parquet_names_the_model_and_process_takes_one() {
    let dir = tempfile::tempdir().unwrap();
    let (out, csv) = (dir.path().join("run.parquet"), dir.path().join("run.csv"));
    for path in [&out, &csv] {
        boresight()
            .args(["process", &fixture("logs/demo_ros2.mcap")])
            .args(["--calibration", &fixture("solve/probe.toml")])
            .args([
                "--declination",
                "3.5",
                "--ref-b-total",
                "48000",
                "--ref-dip",
                "67",
            ])
            .args(["--error-model", "A001Mc", "-o"])
            .arg(path)
            .assert()
            .success();
    }
    let table = Csv::read(&csv);
    let sigma_l = table.col("sigma_l");
    assert_eq!(sigma_l[0], 0.0, "the tie-in is exact");
    assert!(
        sigma_l.windows(2).all(|w| w[1] >= w[0]),
        "lateral σ grows with depth"
    );
    // Metadata through the Parquet reader the `check` command uses.
    let bytes = std::fs::read(&out).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    for needle in [
        "generic_iscwsa:A001Mc",
        "error_model_revision",
        "47d555e11f9860bbae67e282f4bb20a08b1f95a121653345f58633fe3d655e06",
        "error_model_file_sha256",
    ] {
        assert!(text.contains(needle), "{needle}");
    }
}

/// A model file, and the library beside it in the ISCWSA repository layout.
fn model_with_library(dir: &Path, formula: &str) -> String {
    std::fs::create_dir_all(dir.join("library/test")).unwrap();
    let library = format!(
        r#"{{"library_id":"test:lib","weighting_functions":{{"W":{{"depth":"0","inclination":"{formula}","azimuth":"0"}}}},
        "terms":{{"T1":{{"units":"deg","propagation":"Systematic","weighting_function":"W"}}}}}}"#
    );
    std::fs::write(dir.join("library/test/lib.json"), library).unwrap();
    let model = r#"{"metadata":{"model_id":"test:m"},"libraries":[{"id":"test:lib"}],"terms":[{"term":"T1","magnitude":0.1}]}"#;
    let path = dir.join("models/m.json");
    std::fs::create_dir_all(dir.join("models")).unwrap();
    std::fs::write(&path, model).unwrap();
    path.display().to_string()
}

#[test]
fn refusals_name_the_file_the_term_and_the_formula() {
    let dir = tempfile::tempdir().unwrap();
    let (_, listing) = workbook_3();
    let survey = survey_file(dir.path(), &listing, 1.0);
    let out = dir.path().join("out.csv");
    let refused = |model: &str, extra: &[&str]| -> String {
        let o = boresight()
            .args(["trajectory", &survey, "-o"])
            .arg(&out)
            .args(["--error-model", model])
            .args(extra)
            .assert()
            .code(2);
        String::from_utf8_lossy(&o.get_output().stderr).into_owned()
    };
    let e = refused(&model_with_library(&dir.path().join("a"), "Foo(Inc)"), &[]);
    assert!(
        e.contains("m.json")
            && e.contains("'T1'")
            && e.contains("Foo(Inc)")
            && e.contains("unsupported function 'Foo'"),
        "{e}"
    );
    // A term of the toolface on a station list: refused, naming the term and the option.
    let e = refused(&model_with_library(&dir.path().join("b"), "Cos(TF)"), &[]);
    assert!(
        e.contains("T1") && e.contains("toolface") && e.contains("--toolface borehole"),
        "{e}"
    );
    let e = refused(
        &model_with_library(&dir.path().join("c"), "1 / Sin(Inc)"),
        &[],
    );
    assert!(
        e.contains("'T1'")
            && e.contains("1 / Sin(Inc)")
            && e.contains("not a finite number at MD 30 m"),
        "{e}"
    );
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, "{\"metadata\": ").unwrap();
    let e = refused(&bad.display().to_string(), &[]);
    assert!(
        e.contains("bad.json") && e.contains("not an error-model file"),
        "{e}"
    );
    let e = refused("A019Gb", &[]);
    // A gyro model reads; without the latitude its gyrocompass terms cannot be evaluated.
    assert!(e.contains("A019Gb") && e.contains("latitude"), "{e}");
    let e = refused("NOT-A-MODEL", &[]);
    assert!(
        e.contains("no bundled error model 'NOT-A-MODEL'") && e.contains("A001Mc"),
        "{e}"
    );
    let e = refused("A001Mc", &["--declination", "13"]);
    assert!(e.contains("--ref-b-total"), "{e}");
    assert!(!out.exists(), "nothing written on a refusal");
}

#[test]
fn plot_draws_the_ellipses() {
    let dir = tempfile::tempdir().unwrap();
    let (_, listing) = workbook_3();
    let survey = survey_file(dir.path(), &listing, 1.0);
    let (plain, with) = (dir.path().join("plain.csv"), dir.path().join("with.csv"));
    boresight()
        .args(["trajectory", &survey, "-o"])
        .arg(&plain)
        .assert()
        .success();
    boresight()
        .args(["trajectory", &survey, "-o"])
        .arg(&with)
        .args(["--error-model", "A001Mc"])
        .args(FIELD_3)
        .assert()
        .success();
    let paths = |table: &Path| {
        let svg = dir.path().join("p.svg");
        boresight()
            .arg("plot")
            .arg(table)
            .arg("-o")
            .arg(&svg)
            .assert()
            .success();
        std::fs::read_to_string(&svg)
            .unwrap()
            .matches("<polyline")
            .count()
    };
    let (a, b) = (paths(&plain), paths(&with));
    assert!(
        b >= a + 40,
        "ellipses drawn: {a} polylines without, {b} with"
    );
}

/// `--at` rows carry the covariance of a survey station there: at a station, the
/// station's; between two, the same as a survey cut there with the row as its last
/// station.
#[test]
fn rows_at_chosen_mds_are_stations_there() {
    let dir = tempfile::tempdir().unwrap();
    let (_, listing) = workbook_3();
    let survey = survey_file(dir.path(), &listing, 1.0);
    let run = |survey: &str, extra: &[&str]| -> Csv {
        let out = boresight()
            .args(["trajectory", survey, "-o", "-", "--error-model", "A001Mc"])
            .args(FIELD_3)
            .args(extra)
            .assert()
            .success();
        Csv::parse(&String::from_utf8_lossy(&out.get_output().stdout))
    };
    let stations = run(&survey, &[]);
    let at = run(&survey, &["--at", "1110,2017.3"]);
    // 1110 is a station of the listing.
    let k = stations
        .col("md")
        .iter()
        .position(|m| *m == 1110.0)
        .unwrap();
    for name in COV {
        assert_eq!(
            at.col(name)[0],
            stations.col(name)[k],
            "{name} at a station"
        );
    }
    // 2017.3 is not: cut the survey there.
    let md = listing.col("md");
    let (inc, azi) = (listing.col("inc_deg"), listing.col("azi_true_deg"));
    let mut text = String::from("md,inc,azi\n");
    for i in (0..md.len()).filter(|&i| md[i] < 2017.3) {
        text += &format!("{},{},{}\n", md[i], inc[i], azi[i]);
    }
    text += &format!("2017.3,{},{}\n", at.col("inc")[1], at.col("azi")[1]);
    let cut = dir.path().join("cut.csv");
    std::fs::write(&cut, text).unwrap();
    let cut = run(&cut.display().to_string(), &[]);
    let last = cut.col("md").len() - 1;
    for name in COV {
        let (a, b) = (at.col(name)[1], cut.col(name)[last]);
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1.0),
            "{name}: {a} vs {b}"
        );
    }
}

/// The ISCWSA test well #2 (feet) as a station list.
fn well_2(dir: &Path) -> String {
    let text =
        std::fs::read_to_string(fixture("reference/iscwsa2_mwd_rev5_wellpath_cov.csv")).unwrap();
    let body: String = text.lines().skip(1).collect::<Vec<_>>().join("\n");
    survey_file(dir, &Csv::parse(&body), 1.0)
}

const FIELD_2: [&str; 8] = [
    "--units",
    "ft",
    "--ref-b-total",
    "48000",
    "--ref-dip",
    "58",
    "--declination",
    "2",
];

/// SPE 67616 Table 3 case 3 and 5 through the command line: a Rev 0 model reads the
/// toolface, which a station list has not (exit 2 naming `--toolface borehole`); with the
/// borehole's, the sigmas and the bias at 12,500 ft are the printed ones.
#[test]
fn rev0_models_take_the_borehole_toolface_and_report_the_bias() {
    let dir = tempfile::tempdir().unwrap();
    let survey = well_2(dir.path());
    let out = dir.path().join("out.csv");
    let refused = boresight()
        .args(["trajectory", &survey, "-o", out.to_str().unwrap()])
        .args(["--error-model", "MWD_Rev0"])
        .args(FIELD_2)
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&refused.get_output().stderr).to_string();
    assert!(
        stderr.contains("--toolface borehole") && stderr.contains("ABX"),
        "{stderr}"
    );
    let run = |model: &str| {
        boresight()
            .args(["trajectory", &survey, "-o", out.to_str().unwrap()])
            .args(["--error-model", model, "--toolface", "borehole"])
            .args(FIELD_2)
            .assert()
            .success();
        Csv::parse(&std::fs::read_to_string(&out).unwrap())
    };
    let last = |c: &Csv, name: &str| *c.col(name).last().unwrap();
    let within = |got: f64, want: f64| (got - want).abs() <= (0.005 * want.abs()).max(0.002);
    let basic = run("MWD_Rev0");
    for (name, want) in [
        ("sigma_h", 16.185),
        ("sigma_l", 29.551),
        ("sigma_a", 10.057),
    ] {
        assert!(
            within(last(&basic, name), want),
            "{name}: {}",
            last(&basic, name)
        );
    }
    assert!(!basic.header.iter().any(|h| h == "bias_north"));
    let biased = run("MWD_bias_Rev0");
    for (name, want) in [("sigma_h", 15.71), ("sigma_l", 27.288), ("sigma_a", 8.526)] {
        assert!(
            within(last(&biased, name), want),
            "{name}: {}",
            last(&biased, name)
        );
    }
    // The bias in the hole frame at 60°, 220°: Table 3 prints -6.788, -12.411, 11.698 ft.
    let (n, e, v) = (
        last(&biased, "bias_north"),
        last(&biased, "bias_east"),
        last(&biased, "bias_tvd"),
    );
    let (si, ci) = 60f64.to_radians().sin_cos();
    let (sa, ca) = 220f64.to_radians().sin_cos();
    let h = ci * ca * n + ci * sa * e - si * v;
    let l = -sa * n + ca * e;
    let a = si * ca * n + si * sa * e + ci * v;
    assert!(
        within(h, -6.788) && within(l, -12.411) && within(a, 11.698),
        "{h} {l} {a}"
    );
    // Between stations a bias is not applied: refused, not dropped.
    boresight()
        .args(["trajectory", &survey, "-o", out.to_str().unwrap()])
        .args(["--error-model", "MWD_bias_Rev0", "--toolface", "borehole"])
        .args(["--step", "50"])
        .args(FIELD_2)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("AMIB"));
}

/// `process` gives the Rev 0 sensor terms each station's solved toolface: the run reads,
/// every sigma is finite, and it differs from the same run under the borehole's toolface
/// (the demo probe turns at every station; the hole's curvature does not).
#[test]
fn process_gives_rev0_models_the_measured_toolface() {
    let dir = tempfile::tempdir().unwrap();
    let run = |extra: &[&str]| {
        let out = dir.path().join("run.csv");
        boresight()
            .args(["process", &fixture("logs/demo_ros2.mcap")])
            .args(["--calibration", &fixture("solve/probe.toml")])
            .args([
                "--declination",
                "3.5",
                "--ref-b-total",
                "50000",
                "--ref-dip",
                "65",
            ])
            .args(["--error-model", "MWD_Rev0", "-o", out.to_str().unwrap()])
            .args(extra)
            .assert()
            .success();
        Csv::read(&out).col("sigma_l")
    };
    let measured = run(&[]);
    let borehole = run(&["--toolface", "borehole"]);
    assert!(measured.iter().chain(&borehole).all(|s| s.is_finite()));
    let last = measured.len() - 1;
    assert!(measured[last] > 0.0 && borehole[last] > 0.0);
    assert_ne!(measured[last], borehole[last]);
}
