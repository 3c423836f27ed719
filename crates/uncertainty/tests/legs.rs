//! Surveys of several legs (docs/model.md#survey-legs): the propagation across legs checked
//! against identities that single-leg walks give independently.

use boresight_uncertainty::{
    Covariance, ErrorModel, Field, Leg, Propagation, Share, Survey, UncertaintyError, Virtual,
    leg_terms, propagate_legs, propagate_with,
};

/// A well built up at 2°/30 m from 300 m to 60°, turning east, to 3,000 m.
fn well() -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let md: Vec<f64> = (0..=100).map(|k| 30.0 * f64::from(k)).collect();
    let inc: Vec<f64> = md
        .iter()
        .map(|&m| ((m - 300.0).max(0.0) / 30.0 * 2.0).min(60.0).to_radians())
        .collect();
    let azi: Vec<f64> = md.iter().map(|&m| (20.0 + m / 60.0).to_radians()).collect();
    let mut tvd = vec![0.0];
    for k in 1..md.len() {
        tvd.push(tvd[k - 1] + 0.5 * (md[k] - md[k - 1]) * (inc[k - 1].cos() + inc[k].cos()));
    }
    (md, inc, azi, tvd)
}

fn field() -> Field {
    Field {
        declination: (-4f64).to_radians(),
        latitude: Some(58f64.to_radians()),
        ..Field::new(9.80665, 50_000.0, 72f64.to_radians())
    }
}

fn model(name: &str) -> ErrorModel {
    ErrorModel::find(name).expect("bundled model") // ok: test
}

/// The model's terms of the propagation modes `keep` only.
fn only(model: &ErrorModel, keep: &[Propagation]) -> ErrorModel {
    let mut m = model.clone();
    m.terms.retain(|t| keep.contains(&t.propagation));
    m
}

fn empty() -> ErrorModel {
    ErrorModel::from_terms("empty", "no terms", Vec::new(), Vec::new())
}

fn legs<'a>(models: &[&'a ErrorModel], starts: &[usize], share: Share) -> Vec<Leg<'a>> {
    models
        .iter()
        .zip(starts)
        .map(|(&model, &start)| Leg {
            model,
            start,
            share,
        })
        .collect()
}

/// Points a third and two thirds down every fifth interval.
fn points(md: &[f64], inc: &[f64], azi: &[f64], tvd: &[f64]) -> Vec<Virtual> {
    let mut p = Vec::new();
    for k in (0..md.len() - 1).step_by(5) {
        for f in [1.0 / 3.0, 2.0 / 3.0] {
            let at = |v: &[f64]| v[k] + f * (v[k + 1] - v[k]);
            p.push(Virtual {
                interval: k,
                md: at(md),
                inc: at(inc),
                azi: at(azi),
                tvd: at(tvd),
            });
        }
    }
    p
}

fn assert_bits(a: &[Covariance], b: &[Covariance]) {
    assert_eq!(a.len(), b.len());
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(x.nev_terms(), y.nev_terms(), "row {k}");
    }
}

/// `a` = `b` + `c` at every row, to 1e-12 of the largest term (exact but for rounding).
fn assert_sum(a: &[Covariance], b: &[Covariance], c: &[Covariance]) {
    for (k, ((x, y), z)) in a.iter().zip(b).zip(c).enumerate() {
        let (x, y, z) = (x.nev_terms(), y.nev_terms(), z.nev_terms());
        let scale = x.iter().fold(1e-9_f64, |m, v| m.max(v.abs()));
        for i in 0..6 {
            assert!(
                (x[i] - y[i] - z[i]).abs() <= 1e-12 * scale,
                "row {k} term {i}: {} vs {} + {}",
                x[i],
                y[i],
                z[i]
            );
        }
    }
}

/// Two legs of the same model that share everything are one survey: bit for bit the
/// single walk, at the stations and between them, under MWD and gyro-free models alike.
#[test]
fn legs_of_one_tool_sharing_everything_are_one_survey() {
    let (md, inc, azi, tvd) = well();
    let survey = Survey {
        md: &md,
        inc: &inc,
        azi: &azi,
        tvd: &tvd,
        toolface: None,
    };
    let pts = points(&md, &inc, &azi, &tvd);
    for name in ["A001Mc", "A013Mc", "MWD+SRGM+AX", "iscwsa-mwd-rev4"] {
        let m = model(name);
        let (want, want_points) = propagate_with(&m, &field(), &survey, None, &pts).expect("walks"); // ok: test
        for starts in [vec![0, 40], vec![0, 1, 2, 99], vec![0, 37, 70]] {
            let models = vec![&m; starts.len()];
            let (got, got_points) = propagate_legs(
                &legs(&models, &starts, Share::GlobalsAndSystematicShared),
                &field(),
                &survey,
                &pts,
            )
            .expect("walks"); // ok: test
            assert_bits(&got, &want);
            assert_bits(&got_points, &want_points);
        }
    }
}

/// A systematic term restarted at a tie is independent on the two sides: its covariance is
/// that of the term acting on the first leg alone (carried below it) plus that of the term
/// acting on the second alone, each a walk of its own; well and global terms carry on
/// under `globals_shared` (their part is the single walk's) and restart under
/// `all_independent`.
#[test]
fn a_restarted_term_is_the_sum_of_its_legs_alone() {
    let (md, inc, azi, tvd) = well();
    let survey = Survey {
        md: &md,
        inc: &inc,
        azi: &azi,
        tvd: &tvd,
        toolface: None,
    };
    let pts = points(&md, &inc, &azi, &tvd);
    let full = model("A001Mc");
    let none = empty();
    let walk = |models: &[&ErrorModel], share| {
        propagate_legs(&legs(models, &[0, 45], share), &field(), &survey, &pts).expect("walks") // ok: test
    };
    use Propagation::{Global, Random, Systematic, Well};
    let systematic = only(&full, &[Systematic]);
    let shared = only(&full, &[Random, Well, Global]);
    let (s_rest, p_rest) = propagate_with(&shared, &field(), &survey, None, &pts).expect("walks"); // ok: test
    let (s_top, p_top) = walk(&[&systematic, &none], Share::GlobalsAndSystematicShared);
    let (s_bottom, p_bottom) = walk(&[&none, &systematic], Share::GlobalsAndSystematicShared);
    let (s_two, p_two) = walk(&[&full, &full], Share::GlobalsShared);
    let (s_sys, p_sys) = walk(&[&systematic, &systematic], Share::GlobalsShared);
    assert_sum(&s_sys, &s_top, &s_bottom);
    assert_sum(&p_sys, &p_top, &p_bottom);
    assert_sum(&s_two, &s_rest, &s_sys);
    assert_sum(&p_two, &p_rest, &p_sys);
    // Above the tie nothing differs from the single walk.
    let (single, _) = propagate_with(&full, &field(), &survey, None, &[]).expect("walks"); // ok: test
    assert_bits(&s_two[..45], &single[..45]);
    // The restart lowers the covariance below the tie (the two legs' errors no longer add
    // coherently) for this well, where the sums of both legs point the same way.
    assert!(s_two[100].nev_terms()[0] < single[100].nev_terms()[0]);
    // All independent: the well and global terms restart as well.
    let random = only(&full, &[Random]);
    let lasting = only(&full, &[Systematic, Well, Global]);
    let (r, _) = propagate_with(&random, &field(), &survey, None, &[]).expect("walks"); // ok: test
    let (top, _) = walk(&[&lasting, &none], Share::GlobalsAndSystematicShared);
    let (bottom, _) = walk(&[&none, &lasting], Share::GlobalsAndSystematicShared);
    let (apart, _) = walk(&[&full, &full], Share::AllIndependent);
    let mut parts = top.clone();
    for (p, b) in parts.iter_mut().zip(&bottom) {
        p.nev += b.nev;
    }
    assert_sum(&apart, &r, &parts);
}

/// A term of the first leg that the second leg's model lacks keeps what it summed: at every
/// station below the tie its covariance stays as it was at the tie (the first leg's errors
/// carried down, nothing added).
#[test]
fn a_term_absent_below_keeps_its_sum() {
    let (md, inc, azi, tvd) = well();
    let survey = Survey {
        md: &md,
        inc: &inc,
        azi: &azi,
        tvd: &tvd,
        toolface: None,
    };
    let top = model("A001Mc");
    let none = empty();
    let mut only_depth = top.clone();
    only_depth.terms.retain(|t| t.name == "DSFS");
    assert_eq!(only_depth.terms.len(), 1);
    let (s, _) = propagate_legs(
        &legs(&[&only_depth, &none], &[0, 50], Share::GlobalsShared),
        &field(),
        &survey,
        &[],
    )
    .expect("walks"); // ok: test
    // DSFS, a systematic depth scale: the first leg is the single walk's, and below the
    // tie the sum of its stations' errors is carried unchanged.
    let (single, _) = propagate_with(&only_depth, &field(), &survey, None, &[]).expect("walks"); // ok: test
    assert_bits(&s[..50], &single[..50]);
    for k in 51..md.len() {
        assert_eq!(s[k].nev_terms(), s[50].nev_terms(), "row {k}");
    }
    assert!(s[50].nev_terms()[0] > 0.0);
}

#[test]
fn a_name_with_two_modes_and_legs_out_of_order_are_refused() {
    let (md, inc, azi, tvd) = well();
    let survey = Survey {
        md: &md,
        inc: &inc,
        azi: &azi,
        tvd: &tvd,
        toolface: None,
    };
    let a = model("A001Mc");
    let mut b = a.clone();
    let name = b.terms[0].name.clone();
    b.terms[0].propagation = match b.terms[0].propagation {
        Propagation::Random => Propagation::Systematic,
        _ => Propagation::Random,
    };
    let err = leg_terms(&legs(&[&a, &b], &[0, 10], Share::GlobalsShared)).unwrap_err(); // ok: test
    assert!(
        matches!(&err, UncertaintyError::TwoModes { term, .. } if *term == name),
        "{err}"
    );
    let err = propagate_legs(
        &legs(&[&a, &b], &[0, 10], Share::GlobalsShared),
        &field(),
        &survey,
        &[],
    )
    .unwrap_err(); // ok: test
    assert!(err.to_string().contains(&name), "{err}");
    for starts in [vec![1, 10], vec![0, 10, 10], vec![0, 20, 10], vec![0, 101]] {
        let models = vec![&a; starts.len()];
        let err = propagate_legs(
            &legs(&models, &starts, Share::GlobalsShared),
            &field(),
            &survey,
            &[],
        )
        .unwrap_err(); // ok: test
        assert!(
            matches!(err, UncertaintyError::LegStart { .. }),
            "{starts:?}: {err}"
        );
    }
}
