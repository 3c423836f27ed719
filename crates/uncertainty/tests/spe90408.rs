//! SPE 90408 Appendix E, Tables E1-E3 (fixtures/reference/error-model-vectors/
//! spe90408_appendix_e.json): the six example gyro models on the ISCWSA test wells, the
//! total NEV covariance at the printed MDs, each element within the paper's own criterion
//! (docs/validation.md#the-published-test-vectors): within 2 where the printed value is
//! below 200 in size, else within 1 %. The file's one known miss is reported, not hidden.
//!
//! The inputs are the file's: the station lists' azimuths are UTM grid azimuths (the true
//! azimuth the terms read is the grid one plus the first-order grid convergence of the
//! well's longitude and zone), and the depth reference's 0.5 m is added to VV as its
//! square.

use std::path::PathBuf;

use boresight_uncertainty::{ErrorModel, Survey, propagate};
use serde_json::Value;

use crate::workbooks::workbook;

fn vectors() -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/reference/error-model-vectors/spe90408_appendix_e.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// One case: the lines that miss (known misses apart), the known misses, every line.
fn run_case(v: &Value, case: &Value) -> (Vec<String>, Vec<String>, Vec<String>) {
    let well = case["well"].as_u64().unwrap() as u32;
    let model_id = case["model"].as_str().unwrap();
    let w = workbook(well);
    let scale = if w.feet { 0.3048 } else { 1.0 };
    let inputs = &v["inputs"];
    let location = &inputs["wells"][well.to_string()];
    let lon = location["lon"].as_f64().unwrap();
    let zone = location["zone"].as_f64().unwrap();
    let lat = w.field.latitude.unwrap();
    let mut field = w.field;
    // The first-order grid convergence: true = grid + (lon - central meridian) sin(lat).
    field.convergence = ((lon - (6.0 * zone - 183.0)) * lat.sin()).to_radians();
    // The file states no tie-on: the slot is an error source, as in the ISCWSA Rev 5
    // diagnostics (the first station's attitude error over the whole first leg). Without
    // it the vertical tops of wells 1 and 2 come out 5 % low (well 2 at 2000 ft: NN 50.2
    // against 53).
    field.first_station_allowance = Some(true);
    let vertical_reference = inputs["vertical_reference"]["sigma"]["value"]
        .as_f64()
        .unwrap();
    let model = ErrorModel::bundled(model_id).unwrap_or_else(|e| panic!("{model_id}: {e}"));
    let known: Vec<(u64, String)> = v["known_misses"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["model"] == case["model"] && m["well"] == case["well"])
        .map(|m| {
            (
                m["md"].as_u64().unwrap(),
                m["element"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let (mut misses, mut known_misses, mut report) = (vec![], vec![], vec![]);
    for result in case["results"].as_array().unwrap() {
        let md = result["md"].as_f64().unwrap() * scale;
        // The paper prints whole MDs: well 2's 7102.16 ft and 9398.5 ft are 7102 and 9398.
        let k =
            w.md.iter()
                .position(|&m| (m - md).abs() < 0.6 * scale)
                .expect("a printed MD is a station");
        // The survey down to the station: the covariance there does not depend on the
        // stations below, and the paper prints nothing where a later one is undefined.
        let survey = Survey::new(&w.md[..=k], &w.inc[..=k], &w.azi[..=k], &w.tvd[..=k]);
        let c = propagate(&model, &field, &survey, None)
            .unwrap_or_else(|e| panic!("{model_id} well {well} md {md}: {e}"));
        let [nn, ee, vv, ne, nv, ev] = c[k].nev_terms();
        let vv = vv + vertical_reference * vertical_reference;
        let got = [nn, ne, nv, ee, ev, vv].map(|x| x / (scale * scale));
        let want = result["nev"].as_array().unwrap();
        for (i, name) in ["NN", "NE", "NV", "EE", "EV", "VV"].iter().enumerate() {
            let want = want[i].as_f64().unwrap();
            let tol = if want.abs() < 200.0 {
                2.0
            } else {
                0.01 * want.abs()
            };
            let line = format!(
                "{model_id} well {well} md {} {name}: {:.2} vs {want} (tolerance {tol:.1})",
                result["md"], got[i]
            );
            if (got[i] - want).abs() > tol {
                if known.contains(&(result["md"].as_u64().unwrap(), name.to_string())) {
                    known_misses.push(line.clone());
                } else {
                    misses.push(line.clone());
                }
            }
            report.push(line);
        }
    }
    (misses, known_misses, report)
}

/// Every case of example model `n`: (values, misses, known misses).
fn model_cases(n: u32) -> (usize, Vec<String>, Vec<String>) {
    let v = vectors();
    let id = format!("iscwsa:SPE90408_Ex{n}");
    let (mut misses, mut known, mut count) = (vec![], vec![], 0);
    for case in v["cases"].as_array().unwrap() {
        if case["model"].as_str() != Some(id.as_str()) {
            continue;
        }
        let (m, k, report) = run_case(&v, case);
        eprintln!("{}", report.join("\n"));
        count += report.len();
        misses.extend(m);
        known.extend(k);
    }
    eprintln!(
        "{id}: {count} values, {} missed, known misses: {known:?}",
        misses.len()
    );
    (count, misses, known)
}

fn check_model(n: u32) {
    let (count, misses, _) = model_cases(n);
    assert!(count > 0);
    assert!(misses.is_empty(), "{}", misses.join("\n"));
}

/// The file's one known miss (example model #1, well 3, 3000 m, NN) is still missed, by
/// what the reference calculation gives (123.0 against the printed 118): reported, not
/// tolerated silently. And the six models make 492 printed values.
#[test]
fn appendix_e_the_known_miss_is_reported_and_every_value_counted() {
    let (_, _, known) = model_cases(1);
    assert_eq!(known.len(), 1, "{known:?}");
    assert!(known[0].contains("md 3000 NN: 123.00 vs 118"), "{known:?}");
    let total: usize = (1..=6).map(|n| model_cases(n).0).sum();
    assert_eq!(total, 492);
}

#[test]
fn appendix_e_example_model_1_stationary_xy() {
    check_model(1);
}

#[test]
fn appendix_e_example_model_2_continuous_z_from_surface() {
    check_model(2);
}

#[test]
fn appendix_e_example_model_3_stationary_then_continuous_xy() {
    check_model(3);
}

#[test]
fn appendix_e_example_model_4_continuous_z_then_xy_canted() {
    check_model(4);
}

#[test]
fn appendix_e_example_model_5_continuous_xyz_from_surface() {
    check_model(5);
}

#[test]
fn appendix_e_example_model_6_stationary_xyz() {
    check_model(6);
}

/// Under a gyro model with continuous ranges a point between stations is a station there:
/// its covariance is, bit for bit, that of the survey with the point put in as a station
/// (the stations above it unchanged), on test well 3 under example #4 (z then xy
/// continuous, re-initialised at 2520 m), at points in the vertical stretch, across the
/// change of mode and past the re-initialisation; and each station keeps its covariance.
#[test]
fn a_point_under_a_continuous_gyro_is_a_station_there() {
    use boresight_uncertainty::{Virtual, propagate_with};
    let w = workbook(3);
    let model = ErrorModel::bundled("SPE90408_Ex4").unwrap();
    let mut field = w.field;
    field.first_station_allowance = Some(true);
    let n = w.md.iter().position(|&m| m > 3000.0).unwrap();
    let survey = Survey::new(&w.md[..n], &w.inc[..n], &w.azi[..n], &w.tvd[..n]);
    let stations = propagate(&model, &field, &survey, None).unwrap();
    for md in [1000.0, 2500.0, 2535.0, 2895.0, 2925.0] {
        let k = w.md.iter().rposition(|&m| m < md).unwrap();
        // A point on the arc: the direction of the station above (a straight arc's).
        let f = (md - w.md[k]) / (w.md[k + 1] - w.md[k]);
        let v = Virtual {
            interval: k,
            md,
            inc: w.inc[k] + f * (w.inc[k + 1] - w.inc[k]),
            azi: w.azi[k + 1],
            tvd: w.tvd[k] + f * (w.tvd[k + 1] - w.tvd[k]),
        };
        let (at_stations, at_points) = propagate_with(&model, &field, &survey, None, &[v]).unwrap();
        assert_eq!(at_stations.len(), stations.len());
        for (a, b) in at_stations.iter().zip(&stations) {
            assert_eq!(a.nev, b.nev);
        }
        let put = |c: &[f64], x: f64| -> Vec<f64> {
            c[..=k]
                .iter()
                .copied()
                .chain([x])
                .chain(c[k + 1..n].iter().copied())
                .collect()
        };
        let (md2, inc2, azi2, tvd2) = (
            put(&w.md, v.md),
            put(&w.inc, v.inc),
            put(&w.azi, v.azi),
            put(&w.tvd, v.tvd),
        );
        let with_station = propagate(
            &model,
            &field,
            &Survey::new(&md2, &inc2, &azi2, &tvd2),
            None,
        )
        .unwrap();
        assert_eq!(at_points[0].nev, with_station[k + 1].nev, "md {md}");
    }
}
