//! The error-model engine per station per term: A001Mc (35 terms) and iscwsa-mwd-rev4 (27
//! terms) along a 100,000-station deviated well (1 m course lengths, vertical to 500 m, a
//! 3°/30 m build to 90°, then a slow turn), and the formula evaluation alone.
//!
//! `cargo bench -p boresight-uncertainty`; the per-station-per-term cost is the reported
//! time divided by stations × terms.

use std::hint::black_box;

use boresight_uncertainty::{ErrorModel, Field, Survey, propagate};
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
    group.finish();
    c.bench_function("load A001Mc (parse, resolve, compile)", |b| {
        b.iter(|| ErrorModel::bundled(black_box("A001Mc")))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
