//! Closest-approach search (docs/model.md#clearance): the ball tree against testing every arc, for a
//! reference of n stations against an offset of m, and how the tree scales with m.
//!
//! `cargo bench -p boresight-uncertainty --bench clearance`

use std::hint::black_box;

use boresight_uncertainty::Covariance;
use boresight_uncertainty::clearance::{OffsetIndex, Well, closest};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

/// A well of `n` 1 m stations: vertical, a build to 60° and a slow turn, from a slot
/// `(north, east)`.
struct Columns {
    md: Vec<f64>,
    inc: Vec<f64>,
    azi: Vec<f64>,
    north: Vec<f64>,
    east: Vec<f64>,
    tvd: Vec<f64>,
    cov: Vec<Covariance>,
}

fn well(n: usize, slot: (f64, f64), turn: f64) -> Columns {
    let mut c = Columns {
        md: vec![],
        inc: vec![],
        azi: vec![],
        north: vec![],
        east: vec![],
        tvd: vec![],
        cov: vec![Covariance::default(); n],
    };
    let (mut north, mut east, mut tvd) = (slot.0, slot.1, 0.0);
    for k in 0..n {
        let md = k as f64;
        let inc = if md < 300.0 {
            0.0
        } else {
            ((md - 300.0) * 0.002).min(1.05)
        };
        let azi = turn + md * 2e-5;
        if k > 0 {
            north += inc.sin() * azi.cos();
            east += inc.sin() * azi.sin();
            tvd += inc.cos();
        }
        c.md.push(md);
        c.inc.push(inc);
        c.azi.push(azi);
        c.north.push(north);
        c.east.push(east);
        c.tvd.push(tvd);
    }
    c
}

fn view(c: &Columns) -> Well<'_> {
    Well {
        md: &c.md,
        inc: &c.inc,
        azi: &c.azi,
        north: &c.north,
        east: &c.east,
        tvd: &c.tvd,
        covariance: &c.cov,
    }
}

fn bench(c: &mut Criterion) {
    let reference = well(10_000, (0.0, 0.0), 0.3);
    let r = view(&reference);
    let mut group = c.benchmark_group("closest_approach");
    group.sample_size(10);
    for m in [1_000usize, 10_000, 100_000] {
        let offset = well(m, (15.0, 40.0), 1.2);
        let o = view(&offset);
        let index = OffsetIndex::new(&o);
        group.throughput(Throughput::Elements(r.md.len() as u64));
        group.bench_with_input(
            BenchmarkId::new("tree, 10k reference stations", m),
            &m,
            |b, _| {
                b.iter(|| {
                    (0..r.md.len())
                        .filter_map(|row| closest(&r, row, &o, &index))
                        .map(|a| a.distance)
                        .sum::<f64>()
                })
            },
        );
    }
    // Every arc for every station, as a reference for the tree's cost (2k by 2k).
    let small_ref = well(2_000, (0.0, 0.0), 0.3);
    let small_off = well(2_000, (15.0, 40.0), 1.2);
    let (sr, so) = (view(&small_ref), view(&small_off));
    let index = OffsetIndex::new(&so);
    group.throughput(Throughput::Elements(2_000));
    group.bench_function("tree, 2k by 2k", |b| {
        b.iter(|| {
            (0..sr.md.len())
                .filter_map(|row| closest(&sr, row, &so, &index))
                .map(|a| a.distance)
                .sum::<f64>()
        })
    });
    group.bench_function("every arc, 2k by 2k", |b| {
        b.iter(|| {
            (0..sr.md.len())
                .map(|row| {
                    (0..so.md.len() - 1)
                        .map(|k| {
                            let one = Well {
                                md: &so.md[k..k + 2],
                                inc: &so.inc[k..k + 2],
                                azi: &so.azi[k..k + 2],
                                north: &so.north[k..k + 2],
                                east: &so.east[k..k + 2],
                                tvd: &so.tvd[k..k + 2],
                                covariance: &so.covariance[k..k + 2],
                            };
                            let idx = OffsetIndex::new(&one);
                            closest(&sr, row, &one, &idx).map_or(f64::INFINITY, |a| a.distance)
                        })
                        .fold(f64::INFINITY, f64::min)
                })
                .sum::<f64>()
        })
    });
    group.finish();
    c.bench_function("build the tree, 10k stations", |b| {
        let offset = well(10_000, (15.0, 40.0), 1.2);
        b.iter(|| OffsetIndex::new(black_box(&view(&offset))))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
