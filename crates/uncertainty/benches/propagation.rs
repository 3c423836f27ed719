//! The error-model engine per station per term: A001Mc (35 terms) and iscwsa-mwd-rev4 (27
//! terms) along a 100,000-station deviated well (1 m course lengths, vertical to 500 m, a
//! 3°/30 m build to 90°, then a slow turn), and the formula evaluation alone.
//!
//! The same well as a survey program of three legs (`propagate_legs`).
//!
//! Then points between the stations of a clearance-sized well (81 stations, 30 m apart):
//! a walk given the points against points asked of a kept walk (what the search for
//! clearance minima between stations does round after round).
//!
//! `cargo bench -p boresight-uncertainty`; the per-station-per-term cost is the reported
//! time divided by stations × terms.

use std::hint::black_box;

use boresight_uncertainty::{
    ErrorModel, Field, Leg, Share, Survey, Virtual, propagate, propagate_kept, propagate_legs,
    propagate_with,
};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

struct Well {
    md: Vec<f64>,
    inc: Vec<f64>,
    azi: Vec<f64>,
    tvd: Vec<f64>,
}

fn well(n: usize) -> Well {
    let mut w = Well {
        md: Vec::with_capacity(n),
        inc: Vec::with_capacity(n),
        azi: Vec::with_capacity(n),
        tvd: Vec::with_capacity(n),
    };
    let mut tvd = 0.0;
    for i in 0..n {
        let md = i as f64;
        let inc = if md < 500.0 {
            0.0
        } else {
            ((md - 500.0) * 0.1).min(90.0)
        };
        let azi = if inc == 0.0 {
            0.0
        } else {
            30.0 + 20.0 * (md * 1e-4).sin()
        };
        if i > 0 {
            // Balanced tangential TVD: close enough for a benchmark's weights.
            tvd += 0.5 * (w.inc[i - 1].cos() + inc.to_radians().cos());
        }
        w.md.push(md);
        w.inc.push(inc.to_radians());
        w.azi.push(azi.to_radians());
        w.tvd.push(tvd);
    }
    w
}

fn bench(c: &mut Criterion) {
    let n = 100_000;
    let w = well(n);
    let field = Field {
        declination: (-4f64).to_radians(),
        ..Field::new(
            boresight_types::STANDARD_GRAVITY,
            50_000.0,
            72f64.to_radians(),
        )
    };
    let survey = Survey {
        md: &w.md,
        inc: &w.inc,
        azi: &w.azi,
        tvd: &w.tvd,
        toolface: None,
    };
    let mut group = c.benchmark_group("propagate_100k");
    group.sample_size(10);
    for name in ["A001Mc", "iscwsa-mwd-rev4"] {
        let model = ErrorModel::bundled(name).expect("bundled");
        group.throughput(Throughput::Elements((n * model.terms.len()) as u64));
        group.bench_function(format!("{name} ({} terms)", model.terms.len()), |b| {
            b.iter(|| propagate(black_box(&model), &field, black_box(&survey), None))
        });
    }
    let model = ErrorModel::bundled("A001Mc").expect("bundled");
    group.bench_function("A001Mc with per-source shares", |b| {
        b.iter(|| {
            let mut count = 0usize;
            let mut keep = |_: usize, _: usize, c: &boresight_uncertainty::Covariance| {
                count += usize::from(c.nev[(0, 0)] > 0.0);
            };
            let r = propagate(&model, &field, &survey, Some(&mut keep));
            black_box((r.map(|v| v.len()), count))
        })
    });
    // The same well as a survey program: MWD+IFR1 to 30,000 m, then two runs of A001Mc
    // (the restarts and the terms carried between models at each tie).
    let ifr = ErrorModel::bundled("A005Mc").expect("bundled");
    let legs = [
        Leg {
            model: &ifr,
            start: 0,
            share: Share::GlobalsShared,
        },
        Leg {
            model: &model,
            start: 30_000,
            share: Share::GlobalsShared,
        },
        Leg {
            model: &model,
            start: 65_000,
            share: Share::GlobalsShared,
        },
    ];
    group.throughput(Throughput::Elements((n * model.terms.len()) as u64));
    group.bench_function("three legs (A005Mc, A001Mc, A001Mc)", |b| {
        b.iter(|| propagate_legs(black_box(&legs), &field, black_box(&survey), &[]))
    });
    group.finish();
    c.bench_function("load A001Mc (parse, resolve, compile)", |b| {
        b.iter(|| ErrorModel::bundled(black_box("A001Mc")))
    });
    points_between(c, &model, &field);
}

/// Points between stations: four points (one round of the search over four brackets) and
/// 44 (its first grid), by a new walk and from a kept one.
fn points_between(c: &mut Criterion, model: &ErrorModel, field: &Field) {
    let long = well(2431);
    // Every 30th metre: 81 stations to 2,400 m.
    let pick = |v: &[f64]| v.iter().step_by(30).copied().collect::<Vec<_>>();
    let (md, inc, azi, tvd) = (
        pick(&long.md),
        pick(&long.inc),
        pick(&long.azi),
        pick(&long.tvd),
    );
    let survey = Survey {
        md: &md,
        inc: &inc,
        azi: &azi,
        tvd: &tvd,
        toolface: None,
    };
    let point = |k: usize, f: f64| Virtual {
        interval: k,
        md: md[k] + f * (md[k + 1] - md[k]),
        inc: inc[k] + f * (inc[k + 1] - inc[k]),
        azi: azi[k] + f * (azi[k + 1] - azi[k]),
        tvd: tvd[k] + f * (tvd[k + 1] - tvd[k]),
    };
    let (_, _, kept) = propagate_kept(model, field, &survey, None, &[], true).expect("walks");
    let kept = kept.expect("81 stations are kept");
    let mut group = c.benchmark_group("points_between_81_stations");
    for n in [4usize, 44] {
        let points: Vec<Virtual> = (0..n).map(|j| point(20 + j % 40, 0.37)).collect();
        group.throughput(Throughput::Elements(n as u64));
        group.bench_function(format!("{n} points, a new walk"), |b| {
            b.iter(|| propagate_with(model, field, black_box(&survey), None, black_box(&points)))
        });
        group.bench_function(format!("{n} points, kept walk"), |b| {
            b.iter(|| kept.points(model, field, black_box(&survey), black_box(&points)))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
