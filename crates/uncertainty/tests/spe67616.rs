//! SPE 67616 Table 3, all seven cases (fixtures/reference/error-model-vectors/
//! spe67616_table3.json): the Rev 0 MWD models on the ISCWSA test wells, the sigma and
//! correlations along the high side, lateral and along-hole axes at the printed MDs, within
//! the vector file's own tolerance (docs/validation.md#the-published-test-vectors): each
//! sigma and bias within max(0.5 % of the printed value, 0.002), each correlation within
//! 0.01.
//!
//! The inputs are the file's: the slot is no error source (`tie_on: zero_uncertainty`, the
//! engine's exact tie-in) and the toolface is the borehole's (`toolface: borehole`).

use std::path::PathBuf;

use boresight_uncertainty::{
    Covariance, DepthAt, ErrorModel, Leg, Share, Survey, borehole_toolface, propagate_biased,
    propagate_legs,
};
use serde_json::Value;

use crate::workbooks::workbook;

fn vectors() -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/reference/error-model-vectors/spe67616_table3.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A case's sigma (m or ft, as printed) and correlations along H, L, A, and its bias there.
struct Hla {
    sigma: [f64; 3],
    corr: [f64; 3],
    bias: [f64; 3],
}

fn hla(c: &Covariance, bias: [f64; 3], inc: f64, azi: f64, scale: f64) -> Hla {
    let [hh, ll, aa, hl, ha, la] = c.hla_terms(inc, azi);
    let sigma = [hh.sqrt(), ll.sqrt(), aa.sqrt()];
    let corr = [
        hl / (sigma[0] * sigma[1]),
        ha / (sigma[0] * sigma[2]),
        la / (sigma[1] * sigma[2]),
    ];
    // The bias rotated into the same frame (SPE 67616 Eq. A-27).
    let (si, ci) = inc.sin_cos();
    let (sa, ca) = azi.sin_cos();
    let [n, e, v] = bias;
    let b = [
        ci * ca * n + ci * sa * e - si * v,
        -sa * n + ca * e,
        si * ca * n + si * sa * e + ci * v,
    ];
    Hla {
        sigma: sigma.map(|s| s / scale),
        corr,
        bias: b.map(|x| x / scale),
    }
}

/// Runs one case; the lines that miss the tolerance, and every line for the report.
fn run_case(case: &Value) -> (Vec<String>, Vec<String>) {
    let well = case["well"].as_u64().unwrap() as u32;
    let w = workbook(well);
    let scale = if w.feet { 0.3048 } else { 1.0 };
    let mut field = w.field;
    field.depth_at = match case["depth"].as_str() {
        Some("assigned") => DepthAt::Assigned,
        _ => DepthAt::Survey,
    };
    let toolface = borehole_toolface(&w.inc, &w.azi);
    let survey = Survey::new(&w.md, &w.inc, &w.azi, &w.tvd).with_toolface(&toolface);
    let legs_json = case["legs"].as_array().unwrap();
    let models: Vec<ErrorModel> = legs_json
        .iter()
        .map(|l| {
            let id = l["model"].as_str().unwrap();
            ErrorModel::bundled(id).unwrap_or_else(|e| panic!("{id}: {e}"))
        })
        .collect();
    let (covariances, bias) = if models.len() == 1 {
        propagate_biased(&models[0], &field, &survey, None).unwrap()
    } else {
        // Each leg from the station after the last MD of the leg above.
        let mut start = 0;
        let mut legs = Vec::new();
        for (l, model) in legs_json.iter().zip(&models) {
            legs.push(Leg {
                model,
                start,
                share: Share::GlobalsShared,
            });
            let to = l["to_md"].as_f64().unwrap() * scale;
            start =
                w.md.iter()
                    .position(|&m| m > to + 1e-6)
                    .unwrap_or(w.md.len());
        }
        let (c, _) = propagate_legs(&legs, &field, &survey, &[]).unwrap();
        let n = c.len();
        (c, vec![[0.0; 3]; n])
    };
    let mut misses = Vec::new();
    let mut report = Vec::new();
    for result in case["results"].as_array().unwrap() {
        let md = result["md"].as_f64().unwrap() * scale;
        let k =
            w.md.iter()
                .position(|&m| (m - md).abs() < 1e-6)
                .expect("a printed MD is a station");
        let got = hla(&covariances[k], bias[k], w.inc[k], w.azi[k], scale);
        let want = |key: &str| -> Option<[f64; 3]> {
            let a = result.get(key)?.as_array()?;
            Some(std::array::from_fn(|i| a[i].as_f64().unwrap()))
        };
        let mut check = |what: &str, have: [f64; 3], want: [f64; 3], correlation: bool| {
            for i in 0..3 {
                let tol = if correlation {
                    0.01
                } else {
                    (0.005 * want[i].abs()).max(0.002)
                };
                let line = format!(
                    "case {} md {} {what}[{}]: {:.4} vs {:.4} (tolerance {tol:.4})",
                    case["case"],
                    result["md"],
                    "HLA".as_bytes()[i] as char,
                    have[i],
                    want[i]
                );
                if (have[i] - want[i]).abs() > tol {
                    misses.push(line.clone());
                }
                report.push(line);
            }
        };
        check("sigma", got.sigma, want("sigma_hla").unwrap(), false);
        check("corr", got.corr, want("corr_hl_ha_la").unwrap(), true);
        if let Some(b) = want("bias_hla") {
            check("bias", got.bias, b, false);
        }
    }
    (misses, report)
}

fn check_case(n: u64) {
    let v = vectors();
    let case = v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["case"].as_u64() == Some(n))
        .unwrap();
    let (misses, report) = run_case(case);
    eprintln!("{}", report.join("\n"));
    assert!(misses.is_empty(), "{}", misses.join("\n"));
}

#[test]
fn table_3_case_1_basic_mwd_well_1() {
    check_case(1);
}

#[test]
fn table_3_case_2_axial_correction_well_1() {
    check_case(2);
}

#[test]
fn table_3_case_3_basic_mwd_well_2() {
    check_case(3);
}

#[test]
fn table_3_case_4_assigned_depth_well_2() {
    check_case(4);
}

#[test]
fn table_3_case_5_survey_bias_well_2() {
    check_case(5);
}

#[test]
fn table_3_case_6_bias_at_assigned_depth_well_2() {
    check_case(6);
}

#[test]
fn table_3_case_7_three_legs_well_3() {
    check_case(7);
}

#[test]
fn the_file_has_the_seven_cases() {
    let v = vectors();
    let cases: Vec<u64> = v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["case"].as_u64().unwrap())
        .collect();
    assert_eq!(cases, (1..=7).collect::<Vec<_>>());
    assert_eq!(v["inputs"]["tie_on"], "zero_uncertainty");
    assert_eq!(v["inputs"]["toolface"], "borehole");
}
