//! The walk down a well term by term (where nothing needs every term's state at each
//! station) against the walk station by station (which a per-source breakdown forces): the
//! same covariances bit for bit, and the same error where one fails.

use boresight_uncertainty::{
    Covariance, DepthAt, ErrorModel, Field, Survey, TieOn, UncertaintyError, propagate,
};

/// 5,000 stations 3 m apart (three blocks of weights): vertical to 300 m, built at
/// 3°/30 m to 85°, turning east all along.
fn well() -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let md: Vec<f64> = (0..5000).map(|k| 3.0 * f64::from(k)).collect();
    let inc: Vec<f64> = md
        .iter()
        .map(|&m| ((m - 300.0).max(0.0) * 0.1).min(85.0).to_radians())
        .collect();
    let azi: Vec<f64> = md
        .iter()
        .map(|&m| (10.0 + m / 100.0).to_radians())
        .collect();
    let mut tvd = vec![0.0];
    for k in 1..md.len() {
        tvd.push(tvd[k - 1] + 0.5 * (md[k] - md[k - 1]) * (inc[k - 1].cos() + inc[k].cos()));
    }
    (md, inc, azi, tvd)
}

fn field(tie_on: TieOn, depth_at: DepthAt) -> Field {
    Field {
        declination: (-4f64).to_radians(),
        latitude: Some(58f64.to_radians()),
        tie_on,
        depth_at,
        ..Field::new(9.80665, 50_000.0, 72f64.to_radians())
    }
}

/// Both walks of `model`: term by term (no breakdown asked) and station by station.
fn both(
    model: &ErrorModel,
    field: &Field,
) -> (
    Result<Vec<Covariance>, UncertaintyError>,
    Result<Vec<Covariance>, UncertaintyError>,
) {
    let (md, inc, azi, tvd) = well();
    let survey = Survey::new(&md, &inc, &azi, &tvd);
    let mut sink = |_: usize, _: usize, _: &Covariance| {};
    (
        propagate(model, field, &survey, None),
        propagate(model, field, &survey, Some(&mut sink)),
    )
}

#[test]
fn term_by_term_is_station_by_station_bit_for_bit() {
    for id in ["A001Mc", "A005Mc", "A009Mc"] {
        let model = ErrorModel::find(id).expect("bundled model"); // ok: test
        for tie_on in [TieOn::Exact, TieOn::Station, TieOn::Uncorrelated] {
            for depth_at in [DepthAt::Survey, DepthAt::Assigned] {
                let (by_term, by_station) = both(&model, &field(tie_on, depth_at));
                let (a, b) = (by_term.expect("walks"), by_station.expect("walks")); // ok: test
                assert_eq!(a.len(), b.len());
                for (k, (x, y)) in a.iter().zip(&b).enumerate() {
                    assert_eq!(
                        x.nev_terms().map(f64::to_bits),
                        y.nev_terms().map(f64::to_bits),
                        "{id} {tie_on:?} {depth_at:?} row {k}"
                    );
                }
                assert!(a[4999].nev_terms()[0] > 0.0, "{id}: the walk added errors");
            }
        }
    }
}

#[test]
fn a_walk_that_overflows_names_the_same_station_and_term_either_way() {
    let mut model = ErrorModel::find("A001Mc").expect("bundled model"); // ok: test
    // A magnitude whose square overflows once multiplied by a few metres of lever.
    let t = model.terms.len() / 2;
    model.terms[t].magnitude = 1e160;
    let (by_term, by_station) = both(&model, &field(TieOn::Exact, DepthAt::Survey));
    let (a, b) = (
        by_term.expect_err("overflows"),
        by_station.expect_err("overflows"),
    ); // ok: test
    assert_eq!(a.to_string(), b.to_string());
}
