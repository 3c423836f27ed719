//! Properties that hold for any input: the formula parser reads back what a printer writes;
//! every covariance is symmetric and positive semi-definite; magnitudes scale covariances
//! by their square; the closest-approach tree finds what testing every arc finds; every
//! bundled model that reads propagates to 95° without a non-finite value.

use boresight_uncertainty::clearance::{OffsetIndex, Well, closest};
use boresight_uncertainty::expr::{self, Expr, Fun1, Fun2};
use boresight_uncertainty::{
    Covariance, ErrorModel, Field, Survey, borehole_toolface, bundled_names, propagate,
    propagate_biased,
};
use proptest::prelude::*;

/// A random formula over one variable `x`.
fn formula() -> impl Strategy<Value = Expr<()>> {
    let leaf = prop_oneof![(-1e3f64..1e3).prop_map(Expr::Num), Just(Expr::Leaf(())),];
    leaf.prop_recursive(5, 40, 2, |inner| {
        prop_oneof![
            (
                inner.clone(),
                prop::sample::select(vec![Fun1::Neg, Fun1::Sin, Fun1::Cos, Fun1::Abs, Fun1::Atan])
            )
                .prop_map(|(a, f)| Expr::Call1(f, Box::new(a))),
            (
                inner.clone(),
                inner,
                prop::sample::select(vec![
                    Fun2::Add,
                    Fun2::Sub,
                    Fun2::Mul,
                    Fun2::Div,
                    Fun2::Max,
                    Fun2::Min
                ])
            )
                .prop_map(|(a, b, f)| Expr::Call2(f, Box::new(a), Box::new(b))),
        ]
    })
}

/// The formula as text, in the libraries' syntax, fully parenthesised.
fn print(e: &Expr<()>) -> String {
    match e {
        Expr::Num(v) => format!("({v:?})"),
        Expr::Leaf(()) => "x".into(),
        Expr::Call1(f, a) => {
            let a = print(a);
            match f {
                Fun1::Neg => format!("(-{a})"),
                Fun1::Sin => format!("Sin({a})"),
                Fun1::Cos => format!("cos({a})"),
                Fun1::Abs => format!("ABS({a})"),
                _ => format!("Atan({a})"),
            }
        }
        Expr::Call2(f, a, b) => {
            let (a, b) = (print(a), print(b));
            match f {
                Fun2::Add => format!("({a} + {b})"),
                Fun2::Sub => format!("({a} - {b})"),
                Fun2::Mul => format!("({a}*{b})"),
                Fun2::Div => format!("({a} / {b})"),
                Fun2::Max => format!("Max({a}, {b})"),
                _ => format!("Min({a},{b})"),
            }
        }
    }
}

fn value(e: &Expr<()>, x: f64) -> f64 {
    match e.map_leaves(&mut |_| Expr::<()>::Num(x)).folded() {
        Expr::Num(v) => v,
        _ => f64::NAN,
    }
}

/// A random well: a vertical section, then legs of 5-60 m building and turning, to 95°.
fn well() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    (
        0usize..10,
        prop::collection::vec((5.0f64..60.0, -3.0f64..3.0, -4.0f64..4.0), 3..60),
        0.0f64..360.0,
    )
        .prop_map(|(vertical, legs, a0)| {
            let (mut md, mut inc, mut azi) = (vec![0.0], vec![0.0], vec![0.0]);
            for _ in 0..vertical {
                md.push(md.last().unwrap() + 30.0);
                inc.push(0.0);
                azi.push(0.0);
            }
            let mut a = a0;
            for (step, di, da) in legs {
                md.push(md.last().unwrap() + step);
                inc.push((inc.last().unwrap() + di).clamp(0.5, 95.0));
                a = (a + da).rem_euclid(360.0);
                azi.push(a);
            }
            (
                md,
                inc.iter().map(|v| v.to_radians()).collect(),
                azi.iter().map(|v| v.to_radians()).collect(),
            )
        })
}

fn tvd(md: &[f64], inc: &[f64]) -> Vec<f64> {
    let mut t = vec![0.0];
    for k in 1..md.len() {
        t.push(t[k - 1] + 0.5 * (md[k] - md[k - 1]) * (inc[k - 1].cos() + inc[k].cos()));
    }
    t
}

fn field() -> Field {
    Field {
        declination: (-4f64).to_radians(),
        ..Field::new(
            boresight_types::STANDARD_GRAVITY,
            50_000.0,
            72f64.to_radians(),
        )
    }
}

/// Every bundled model, read once.
fn readable_models() -> &'static [ErrorModel] {
    static MODELS: std::sync::OnceLock<Vec<ErrorModel>> = std::sync::OnceLock::new();
    MODELS.get_or_init(|| {
        bundled_names()
            .into_iter()
            .map(|(id, _)| ErrorModel::bundled(&id).unwrap_or_else(|e| panic!("{id}: {e}")))
            .collect()
    })
}

/// Whether `model` is a gyro model with a term that has no value from 90° (SPE 90408
/// Tables E1-E3; docs/model.md#gyro-survey-modes), and `e` is the refusal of its walk at
/// a station at or past 90°, naming such a term.
fn undefined_past_90(
    model: &ErrorModel,
    e: &boresight_uncertainty::UncertaintyError,
    inc: &[f64],
) -> bool {
    match e {
        boresight_uncertainty::UncertaintyError::GyroPole { term, row, .. } => {
            model.gyro.is_some()
                && inc[*row] >= 90f64.to_radians() - 1e-12
                && model
                    .terms
                    .iter()
                    .any(|t| &t.name == term && !t.poles.is_empty())
        }
        _ => false,
    }
}

/// Every model, along a well built at 3°/30 m from vertical to 95° and held there: finite
/// covariances at every station, the vertical and horizontal ones included; a gyro model
/// whose terms have no value from 90° on is refused there, naming the term, and is finite
/// above.
#[test]
fn every_model_propagates_to_95_degrees() {
    let models = readable_models();
    // All 79 bundled models read: the 52 OWSG codes, the ISCWSA Rev 0-4 MWD models, the
    // SPE 90408 examples and the project's Rev 4 copy.
    assert_eq!(models.len(), 80);
    let (mut md, mut inc, mut azi) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..160 {
        let m = 30.0 * k as f64;
        md.push(m);
        inc.push(((m - 300.0).max(0.0) * 0.1).min(95.0).to_radians());
        azi.push(if m > 300.0 {
            (40.0 + 0.02 * m).to_radians()
        } else {
            0.0
        });
    }
    let t = tvd(&md, &inc);
    let mut f = field();
    f.latitude = Some(60f64.to_radians());
    // The Rev 0-2 sensor terms read the toolface: the borehole's.
    let tf = borehole_toolface(&inc, &azi);
    let survey = Survey::new(&md, &inc, &azi, &t).with_toolface(&tf);
    let mut stop_at_90 = Vec::new();
    for model in models {
        // The walk that applies the bias (the others refuse a model with bias terms).
        let (cov, bias) = match propagate_biased(model, &f, &survey, None) {
            Ok(r) => r,
            Err(e) if undefined_past_90(model, &e, &inc) => {
                stop_at_90.push(model.id.clone());
                // Above 90° the model is finite.
                let k = inc
                    .iter()
                    .position(|&i| i >= 90f64.to_radians() - 1e-12)
                    .unwrap();
                let above = Survey::new(&md[..k], &inc[..k], &azi[..k], &t[..k]);
                propagate(model, &f, &above, None)
                    .unwrap_or_else(|e| panic!("{}: {e}", model.id))
                    .iter()
                    .for_each(|c| assert!(c.nev.iter().all(|x| x.is_finite()), "{}", model.id));
                continue;
            }
            Err(e) => panic!("{}: {e}", model.id),
        };
        for (k, c) in cov.iter().enumerate() {
            assert!(
                c.nev.iter().all(|x| x.is_finite()) && bias[k].iter().all(|x| x.is_finite()),
                "{} at station {k}",
                model.id
            );
        }
    }
    eprintln!("refused from 90°: {stop_at_90:?}");
    assert_eq!(
        stop_at_90,
        [
            "generic_iscwsa:A019Gb",
            "generic_iscwsa:A020Gb",
            "generic_iscwsa:A022Gb",
            "generic_iscwsa:A023Gb",
            "iscwsa:SPE90408_Ex1",
            "iscwsa:SPE90408_Ex2"
        ]
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_readable_model_is_finite_on_random_wells((md, inc, azi) in well()) {
        let t = tvd(&md, &inc);
        let mut f = field();
        f.latitude = Some(60f64.to_radians());
        let tf = borehole_toolface(&inc, &azi);
        let survey = Survey::new(&md, &inc, &azi, &t).with_toolface(&tf);
        for model in readable_models() {
            let (cov, bias) = match propagate_biased(model, &f, &survey, None) {
                Ok(r) => r,
                Err(e) if undefined_past_90(model, &e, &inc) => continue,
                Err(e) => return Err(TestCaseError::fail(format!("{}: {e}", model.id))),
            };
            prop_assert!(cov.iter().all(|c| c.nev.iter().all(|x| x.is_finite())), "{}", model.id);
            prop_assert!(bias.iter().flatten().all(|x| x.is_finite()), "{}", model.id);
        }
    }

    #[test]
    fn a_printed_formula_reads_back(e in formula(), x in -10.0f64..10.0) {
        let text = print(&e);
        let parsed = expr::parse(&text, &mut |n| if n == "x" { Ok(()) } else { Err(n.to_string()) })
            .map_err(|err| TestCaseError::fail(format!("{text}: {err}")))?;
        let (a, b) = (value(&e, x), value(&parsed, x));
        prop_assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "{text}: {a} vs {b}");
    }

    #[test]
    fn covariances_are_symmetric_positive_semi_definite((md, inc, azi) in well()) {
        let t = tvd(&md, &inc);
        let model = ErrorModel::bundled("A001Mc").unwrap();
        let cov = propagate(&model, &field(), &Survey { md: &md, inc: &inc, azi: &azi, tvd: &t, toolface: None }, None).unwrap();
        for c in &cov {
            prop_assert!((c.nev - c.nev.transpose()).abs().max() == 0.0);
            let eig = c.nev.symmetric_eigenvalues();
            let scale = eig.abs().max().max(1e-12);
            prop_assert!(eig.min() >= -1e-9 * scale, "{eig:?}");
        }
    }

    #[test]
    fn magnitudes_scale_covariances_by_their_square((md, inc, azi) in well(), k in 0.1f64..10.0) {
        let t = tvd(&md, &inc);
        let model = ErrorModel::bundled("iscwsa-mwd-rev4").unwrap();
        let mut scaled = model.clone();
        for term in &mut scaled.terms {
            term.magnitude *= k;
        }
        let survey = Survey { md: &md, inc: &inc, azi: &azi, tvd: &t, toolface: None };
        let a = propagate(&model, &field(), &survey, None).unwrap();
        let b = propagate(&scaled, &field(), &survey, None).unwrap();
        for (x, y) in a.iter().zip(&b) {
            let want = x.nev * (k * k);
            prop_assert!((y.nev - want).abs().max() <= 1e-12 * want.abs().max().max(1e-9));
        }
    }

    #[test]
    fn the_tree_finds_the_closest_arc((md, inc, azi) in well(), p in (-300.0f64..300.0, -300.0f64..300.0, 0.0f64..900.0)) {
        let t = tvd(&md, &inc);
        let (mut north, mut east) = (vec![0.0], vec![0.0]);
        for k in 1..md.len() {
            let h = 0.5 * (md[k] - md[k - 1]);
            north.push(north[k - 1] + h * (inc[k - 1].sin() * azi[k - 1].cos() + inc[k].sin() * azi[k].cos()));
            east.push(east[k - 1] + h * (inc[k - 1].sin() * azi[k - 1].sin() + inc[k].sin() * azi[k].sin()));
        }
        let cov = vec![Covariance::default(); md.len()];
        let w = Well { md: &md, inc: &inc, azi: &azi, north: &north, east: &east, tvd: &t, covariance: &cov };
        let index = OffsetIndex::new(&w);
        let r = Well { md: &[0.0], inc: &[0.0], azi: &[0.0], north: &[p.0], east: &[p.1], tvd: &[p.2], covariance: &cov[..1] };
        let found = closest(&r, 0, &w, &index).unwrap();
        let brute = (0..md.len() - 1)
            .map(|k| {
                let s = |v: &[f64]| v[k..k + 2].to_vec();
                let (m, i, a, n, e, d) = (s(&md), s(&inc), s(&azi), s(&north), s(&east), s(&t));
                let one = Well { md: &m, inc: &i, azi: &a, north: &n, east: &e, tvd: &d, covariance: &cov[..2] };
                closest(&r, 0, &one, &OffsetIndex::new(&one)).unwrap().distance
            })
            .fold(f64::INFINITY, f64::min);
        prop_assert!((found.distance - brute).abs() <= 1e-9 * brute.max(1.0), "{} vs {}", found.distance, brute);
    }
}
