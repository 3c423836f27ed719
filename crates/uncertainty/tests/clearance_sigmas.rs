//! `iscwsa-mwd-rev4` (the ISCWSA MWD Rev 4 basic model without bias terms, built for this
//! project from the rev4 library and the Rev 4 magnitudes) against the 1σ HLA listing of
//! every well of the ISCWSA clearance standard set (fixtures/clearance, with its
//! SOURCES.md). The sheets print σ to 4 decimals; the
//! standard asks for agreement "to the second decimal place for values greater than 0.3m".

use std::path::PathBuf;

use boresight_uncertainty::{ErrorModel, Field, Survey, TieOn, propagate};

pub(crate) struct Well {
    pub md: Vec<f64>,
    pub inc: Vec<f64>,
    pub azi: Vec<f64>,
    pub tvd: Vec<f64>,
    pub north: Vec<f64>,
    pub east: Vec<f64>,
    pub sigma: Vec<[f64; 3]>,
}

pub(crate) fn well(name: &str) -> Well {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/clearance")
        .join(name);
    let text = std::fs::read_to_string(path).unwrap();
    let mut w = Well {
        md: vec![],
        inc: vec![],
        azi: vec![],
        tvd: vec![],
        north: vec![],
        east: vec![],
        sigma: vec![],
    };
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.trim().parse().unwrap()).collect();
        w.md.push(v[0]);
        w.inc.push(v[1].to_radians());
        w.azi.push(v[2].to_radians());
        w.tvd.push(v[3]);
        w.north.push(v[4]);
        w.east.push(v[5]);
        w.sigma.push([v[6], v[7], v[8]]);
    }
    w
}

pub(crate) fn standard_set_field() -> Field {
    Field::new(9.80665, 50_000.0, 70f64.to_radians())
}

#[test]
fn rev4_sigmas_of_every_standard_set_well() {
    let model = ErrorModel::bundled("iscwsa-mwd-rev4").unwrap();
    assert!(!model.surface_allowance);
    let mut worst = 0.0f64;
    let mut worst_rel = 0.0f64;
    let mut strict = 0;
    let mut rows = 0;
    for name in [
        "reference_well.csv",
        "offset_01_well.csv",
        "offset_02_well.csv",
        "offset_03_well.csv",
        "offset_04_well.csv",
        "offset_05_well.csv",
        "offset_06_well.csv",
        "offset_10_well.csv",
    ] {
        let w = well(name);
        let survey = Survey {
            md: &w.md,
            inc: &w.inc,
            azi: &w.azi,
            tvd: &w.tvd,
            toolface: None,
        };
        // The set's convention: the slot allowance at the surface; the sidetrack's tie-on
        // (offset 10, on the reference at 900 m) carried uncorrelated.
        let field = Field {
            first_station_allowance: Some(true),
            tie_on: if name == "offset_10_well.csv" {
                TieOn::Uncorrelated
            } else {
                TieOn::Exact
            },
            ..standard_set_field()
        };
        let cov = propagate(&model, &field, &survey, None).unwrap();
        let mut bad = Vec::new();
        for (k, c) in cov.iter().enumerate() {
            let hla = c.hla_terms(w.inc[k], w.azi[k]);
            for i in 0..3 {
                let got = hla[i].max(0.0).sqrt();
                let want = w.sigma[k][i];
                let d = (got - want).abs();
                worst = worst.max(d);
                worst_rel = worst_rel.max(d / want.max(0.3));
                if d > 0.5e-4 + 1e-4 * want {
                    strict += 1;
                    if std::env::var("SHOW").is_ok() {
                        eprintln!("X {name} md {} {i}: {got} vs {want}", w.md[k]);
                    }
                }
                // The standard's own agreement: 0.01 m where σ is above 0.3 m.
                if want > 0.3 && d > 0.01 {
                    bad.push(format!(
                        "{name} md {} {}: {got} vs {want}",
                        w.md[k],
                        ["H", "L", "A"][i]
                    ));
                }
            }
            rows += 1;
        }
        assert!(bad.is_empty(), "{}", bad.join("\n"));
    }
    eprintln!(
        "rev4: {rows} stations, worst |Δσ| {worst:e} m, worst relative {worst_rel:e}; {strict} σ outside the 4-decimal print"
    );
}
