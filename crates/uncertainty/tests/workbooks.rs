//! The three ISCWSA example workbooks (fixtures/reference/iscwsa*_cov.csv, with
//! their provenance in fixtures/reference/SOURCES.md), reproduced at every station in NEV and
//! HLA within the ISCWSA conformance tolerance: 5e-5 m² absolute or 1e-4 relative.

use std::collections::BTreeMap;
use std::path::PathBuf;

use boresight_uncertainty::{Covariance, ErrorModel, Field, Survey, propagate};

const ABS_TOL: f64 = 5e-5;
const REL_TOL: f64 = 1e-4;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/reference")
        .join(name)
}

/// A workbook listing: its header field and rows.
pub(crate) struct Workbook {
    pub(crate) field: Field,
    pub(crate) feet: bool,
    pub(crate) md: Vec<f64>,
    pub(crate) inc: Vec<f64>,
    pub(crate) azi: Vec<f64>,
    pub(crate) tvd: Vec<f64>,
    /// NN EE VV NE NV EV HH LL AA HL HA LA, m².
    pub(crate) expected: Vec<[f64; 12]>,
}

fn header_value(header: &str, key: &str) -> f64 {
    let at = header
        .find(&format!("\"{key}\""))
        .unwrap_or_else(|| panic!("{key}"));
    let rest = &header[at + key.len() + 3..];
    let end = rest.find([',', '}']).unwrap();
    rest[..end]
        .trim()
        .trim_matches('"')
        .parse()
        .unwrap_or(f64::NAN)
}

pub(crate) fn workbook(n: u32) -> Workbook {
    let text =
        std::fs::read_to_string(fixture(&format!("iscwsa{n}_mwd_rev5_wellpath_cov.csv"))).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    let feet = header.contains("\"Depth Units\": \"ft\"");
    let field = Field {
        declination: header_value(header, "Declination (deg)").to_radians(),
        convergence: header_value(header, "Convergence (deg)").to_radians(),
        latitude: Some(header_value(header, "Latitude (deg)").to_radians()),
        vertical_inc_limit: header_value(header, "Vertical Inc Limit (deg)").to_radians(),
        ..Field::new(
            header_value(header, "G (m/s2)"),
            header_value(header, "Btotal (nT)"),
            header_value(header, "Dip (deg)").to_radians(),
        )
    };
    lines.next();
    let mut w = Workbook {
        field,
        feet,
        md: vec![],
        inc: vec![],
        azi: vec![],
        tvd: vec![],
        expected: vec![],
    };
    let scale = if feet { 0.3048 } else { 1.0 };
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        w.md.push(v[0] * scale);
        w.inc.push(v[1].to_radians());
        w.azi.push(v[2].to_radians());
        w.tvd.push(v[3] * scale);
        w.expected.push(std::array::from_fn(|i| v[4 + i]));
    }
    w
}

fn within(got: f64, want: f64) -> bool {
    (got - want).abs() <= ABS_TOL || (got - want).abs() <= REL_TOL * want.abs()
}

const NAMES: [&str; 12] = [
    "NN", "EE", "VV", "NE", "NV", "EV", "HH", "LL", "AA", "HL", "HA", "LA",
];

fn compute(w: &Workbook, model: &ErrorModel) -> Vec<Covariance> {
    let survey = Survey {
        md: &w.md,
        inc: &w.inc,
        azi: &w.azi,
        tvd: &w.tvd,
        toolface: None,
    };
    propagate(model, &w.field, &survey, None).unwrap()
}

/// Which revision of A001Mc a sheet was made with (docs/model.md#position-uncertainty, and measured here).
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Revision {
    /// Rev 5.1 as published: DEC-OH 0.21°, XCLA's azimuth change through Sin(Abs(ΔAz)).
    Rev51,
    /// The Rev 5.0 sheets: DEC-OH 0.20° and XCLA on Abs(ΔAz) itself. Workbooks #1 and #2
    /// and the three per-source sheets. (Workbook #2 is the one that shows the XCLA form:
    /// its 5°/100 ft turn fails 1e-4 on NE and HL with Sin and passes with Abs, 3e-7
    /// worst; workbook #3 fails with Abs and passes with Sin.)
    Rev50,
}

/// A001Mc at a revision. Rev 5.0 is built as a model file and a library file written to
/// a temporary folder in the ISCWSA repository layout, so it also exercises reading a
/// model by path with its library beside it.
pub(crate) fn model_at(revision: Revision) -> ErrorModel {
    if revision == Revision::Rev51 {
        return ErrorModel::bundled("A001Mc").unwrap();
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("models");
    let read = |p: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(root.join(p)).unwrap()).unwrap()
    };
    let mut library = read("library/iscwsa/rev5.json");
    library["library_id"] = "test:rev5-0".into();
    library.as_object_mut().unwrap().remove("hash_value");
    let xcla = &mut library["weighting_functions"]["XCLA"]["azimuth"];
    let form = xcla
        .as_str()
        .unwrap()
        .replace("Sin(Abs(AzT - AzPrev))", "Abs(AzT - AzPrev)");
    assert_ne!(form, xcla.as_str().unwrap());
    *xcla = form.into();
    let mut model = read("generic_iscwsa/A001Mc.json");
    // A model of its own: it declares no hash (the published one's would not match).
    model.as_object_mut().unwrap().remove("hash_value");
    model["libraries"] = serde_json::json!([{"id": "test:rev5-0"}]);
    for t in model["terms"].as_array_mut().unwrap() {
        if t["term"] == "DEC-OH" {
            t["magnitude"] = 0.20.into();
        }
    }
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("library/test")).unwrap();
    std::fs::write(
        dir.path().join("library/test/rev5-0.json"),
        library.to_string(),
    )
    .unwrap();
    let path = dir.path().join("models/A001Mc-rev5.0.json");
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(&path, model.to_string()).unwrap();
    ErrorModel::from_path(&path).unwrap()
}

fn check_workbook(n: u32) {
    let w = workbook(n);
    let model = model_at(if n == 3 {
        Revision::Rev51
    } else {
        Revision::Rev50
    });
    let got = compute(&w, &model);
    let mut failures = Vec::new();
    let mut worst = 0.0f64;
    for (k, (c, want)) in got.iter().zip(&w.expected).enumerate() {
        let mut have = [0.0; 12];
        have[..6].copy_from_slice(&c.nev_terms());
        have[6..].copy_from_slice(&c.hla_terms(w.inc[k], w.azi[k]));
        for i in 0..12 {
            let excess = ((have[i] - want[i]).abs() - ABS_TOL)
                .min((have[i] - want[i]).abs() - REL_TOL * want[i].abs());
            worst = worst.max((have[i] - want[i]).abs() / want[i].abs().max(1.0));
            if !within(have[i], want[i]) {
                failures.push(format!(
                    "md {} {}: {} vs {} ({excess:e})",
                    w.md[k], NAMES[i], have[i], want[i]
                ));
            }
        }
    }
    eprintln!(
        "well #{n}: {} stations, worst scaled difference {worst:e}",
        got.len()
    );
    assert!(
        failures.is_empty(),
        "well #{n}: {} failures:\n{}",
        failures.len(),
        failures[..failures.len().min(30)].join("\n")
    );
}

#[test]
fn iscwsa_well_1_every_station() {
    check_workbook(1);
}

#[test]
fn iscwsa_well_2_every_station() {
    check_workbook(2);
}

#[test]
fn iscwsa_well_3_every_station() {
    check_workbook(3);
}

/// The per-source sheets: (md, source) -> NN..EV.
fn per_source_sheet(n: u32) -> BTreeMap<(u64, String), [f64; 6]> {
    let text = std::fs::read_to_string(fixture(&format!(
        "iscwsa{n}_mwd_rev5_validation_copsegrove.csv"
    )))
    .unwrap();
    let mut out = BTreeMap::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let md: f64 = f[0].parse().unwrap();
        let v: Vec<f64> = f[2..8].iter().map(|x| x.parse().unwrap()).collect();
        out.insert(
            (md.to_bits(), f[1].to_string()),
            std::array::from_fn(|i| v[i]),
        );
    }
    out
}

#[test]
fn per_source_sheets() {
    let mut checked = 0;
    for n in [1, 2, 3] {
        let w = workbook(n);
        let model = model_at(Revision::Rev50);
        let survey = Survey {
            md: &w.md,
            inc: &w.inc,
            azi: &w.azi,
            tvd: &w.tvd,
            toolface: None,
        };
        let mut by_source: BTreeMap<(usize, String), [f64; 6]> = BTreeMap::new();
        let mut cb = |k: usize, t: usize, c: &Covariance| {
            by_source.insert((k, model.terms[t].name.clone()), c.nev_terms());
        };
        propagate(&model, &w.field, &survey, Some(&mut cb)).unwrap();
        let sheet = per_source_sheet(n);
        let scale = if w.feet { 0.3048 } else { 1.0 };
        let mut bad = Vec::new();
        for ((md_bits, source), want) in &sheet {
            let md = f64::from_bits(*md_bits) * scale;
            let Some(k) = w.md.iter().position(|m| (m - md).abs() < 1e-6) else {
                continue;
            };
            if source == "TOTAL" {
                continue;
            }
            let Some(have) = by_source.get(&(k, source.clone())) else {
                bad.push(format!("md {md} {source}: not in the model"));
                continue;
            };
            for i in 0..6 {
                // The sheets print 4 decimals.
                if (have[i] - want[i]).abs() > 0.5e-4 + 1e-4 * want[i].abs() {
                    bad.push(format!(
                        "well {n} md {md} {source} {}: {} vs {}",
                        NAMES[i], have[i], want[i]
                    ));
                }
            }
        }
        // Known: the #2 sheet's XYM3E/XYM4E below the first short legs (7.8 m, where the
        // Rev 5 damping Max(1, Sqrt(10 / ΔMD)) acts) differ from ours by up to 3e-4
        // relative, while the #2 listing, which includes them, agrees to 3e-7: the sheet
        // and the listing disagree there, as #3's do on DEC-OH.
        let known = |b: &String| {
            n == 2
                && (b.contains("XYM3E") || b.contains("XYM4E"))
                && (b.contains("md 2864.6628 ") || b.contains("md 3810 "))
        };
        let unexplained: Vec<&String> = bad.iter().filter(|b| !known(b)).collect();
        assert!(unexplained.is_empty(), "well {n}: {unexplained:#?}");
        checked += sheet.len();
    }
    assert!(checked > 500, "{checked}");
}

/// The point a fraction `f` of interval `k` down the workbook's well, each column
/// interpolated linearly.
fn between(w: &Workbook, k: usize, f: f64) -> boresight_uncertainty::Virtual {
    let at = |v: &[f64]| v[k] + f * (v[k + 1] - v[k]);
    boresight_uncertainty::Virtual {
        interval: k,
        md: at(&w.md),
        inc: at(&w.inc),
        azi: at(&w.azi),
        tvd: at(&w.tvd),
    }
}

/// A point between stations has the covariance of a survey station there: the same as
/// the survey cut after the station above with the point appended as its last station.
#[test]
fn a_point_between_stations_is_a_station_there() {
    let w = workbook(3);
    let model = model_at(Revision::Rev51);
    let survey = Survey {
        md: &w.md,
        inc: &w.inc,
        azi: &w.azi,
        tvd: &w.tvd,
        toolface: None,
    };
    let mut points = Vec::new();
    for k in [0usize, 1, 5, 40, 77, 120, 140] {
        let f = 0.37;
        points.push(between(&w, k, f));
    }
    let (stations, at) =
        boresight_uncertainty::propagate_with(&model, &w.field, &survey, None, &points).unwrap();
    assert_eq!(
        stations,
        compute(&w, &model),
        "the stations are not changed by the points"
    );
    for (p, c) in points.iter().zip(&at) {
        let k = p.interval;
        let mut md = w.md[..=k].to_vec();
        let mut inc = w.inc[..=k].to_vec();
        let mut azi = w.azi[..=k].to_vec();
        let mut tvd = w.tvd[..=k].to_vec();
        md.push(p.md);
        inc.push(p.inc);
        azi.push(p.azi);
        tvd.push(p.tvd);
        let cut = Survey {
            md: &md,
            inc: &inc,
            azi: &azi,
            tvd: &tvd,
            toolface: None,
        };
        let want = propagate(&model, &w.field, &cut, None).unwrap();
        let want = want.last().unwrap();
        for (a, b) in c.nev_terms().iter().zip(want.nev_terms()) {
            assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                "interval {k}: {a} vs {b}"
            );
        }
    }
}

/// Points asked of a kept propagation (`propagate_kept`, then `Kept::points`) are, bit for
/// bit, the points of a walk given them (`propagate_with`), under every tie-on mode and in
/// every interval, the first included; and the stations are the same as without points.
#[test]
fn points_of_a_kept_propagation_are_those_of_the_walk() {
    use boresight_uncertainty::{TieOn, propagate_kept, propagate_with};
    let w = workbook(3);
    let model = model_at(Revision::Rev51);
    let survey = Survey {
        md: &w.md,
        inc: &w.inc,
        azi: &w.azi,
        tvd: &w.tvd,
        toolface: None,
    };
    let n = w.md.len();
    // Two points in every interval, given out of order.
    let mut points = Vec::new();
    for k in (0..n - 1).rev() {
        for f in [0.61, 0.2] {
            points.push(between(&w, k, f));
        }
    }
    for tie_on in [TieOn::Exact, TieOn::Station, TieOn::Uncorrelated] {
        let field = boresight_uncertainty::Field { tie_on, ..w.field };
        let (want_stations, want) = propagate_with(&model, &field, &survey, None, &points).unwrap();
        let (stations, none, kept) =
            propagate_kept(&model, &field, &survey, None, &[], true).unwrap();
        assert!(none.is_empty());
        assert_eq!(stations, want_stations, "{tie_on:?}");
        let kept = kept.expect("a well of 150 stations is kept");
        let got = kept.points(&model, &field, &survey, &points).unwrap();
        assert_eq!(got, want, "{tie_on:?}");
        // A point outside the survey is refused as by the walk.
        let mut outside = points[0];
        outside.md += 1e6;
        assert!(kept.points(&model, &field, &survey, &[outside]).is_err());
    }
}

/// A well too long to keep every station's state keeps a checkpoint every few stations:
/// its points are still, bit for bit, those of a walk given them, in every tie-on mode,
/// in the first interval, at and just after a checkpoint, and near the well's end.
#[test]
fn points_of_a_checkpointed_propagation_are_those_of_the_walk() {
    use boresight_uncertainty::{KEEP_LIMIT, TieOn, propagate_kept, propagate_with};
    let w = workbook(3);
    let model = model_at(Revision::Rev51);
    // Well 3 repeated down a longer hole: a smooth survey of more stations than the kept
    // limit allows per term (stride 3 or more).
    let base = w.md.len();
    let stations = KEEP_LIMIT / model.terms.len() * 2 + 7;
    let (mut md, mut inc, mut azi) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..stations {
        let (lap, j) = (k / base, k % base);
        md.push(w.md[j] + lap as f64 * (w.md[base - 1] + 30.0));
        inc.push(w.inc[j].min(1.4));
        azi.push(w.azi[j]);
    }
    let tvd: Vec<f64> = md.iter().zip(&inc).map(|(m, i)| m * i.cos()).collect();
    let survey = Survey::new(&md, &inc, &azi, &tvd);
    let n = md.len();
    let mut points = Vec::new();
    for k in [0, 1, 2, 3, 4, 5, 6, n / 2, n / 2 + 1, n - 3, n - 2] {
        let f = 0.37;
        points.push(boresight_uncertainty::Virtual {
            interval: k,
            md: md[k] + f * (md[k + 1] - md[k]),
            inc: inc[k] + f * (inc[k + 1] - inc[k]),
            azi: azi[k + 1],
            tvd: tvd[k] + f * (tvd[k + 1] - tvd[k]),
        });
    }
    points.swap(0, 5);
    for tie_on in [TieOn::Exact, TieOn::Station, TieOn::Uncorrelated] {
        let field = boresight_uncertainty::Field { tie_on, ..w.field };
        let (want_stations, want) = propagate_with(&model, &field, &survey, None, &points).unwrap();
        let (stations, _, kept) = propagate_kept(&model, &field, &survey, None, &[], true).unwrap();
        assert_eq!(stations, want_stations, "{tie_on:?}");
        let kept = kept.expect("a long well keeps checkpoints");
        let got = kept.points(&model, &field, &survey, &points).unwrap();
        assert_eq!(got, want, "{tie_on:?}");
    }
}
