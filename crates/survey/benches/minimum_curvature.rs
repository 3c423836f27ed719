//! Minimum curvature over a million stations in memory (one core), and the other methods.

use std::hint::black_box;

use boresight_survey::{Method, Station, TieIn, Trajectory};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

/// A long, wandering well: 1 m course lengths, inclination and azimuth drifting smoothly.
pub fn well(n: usize) -> Vec<Station> {
    (0..n)
        .map(|i| {
            let x = i as f64;
            Station {
                md: x,
                inc: (0.2 + 1.2 * (x * 1e-4).sin().abs()).min(3.0),
                azi: (x * 3e-4).rem_euclid(std::f64::consts::TAU),
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let stations = well(1_000_000);
    let mut group = c.benchmark_group("trajectory_1M");
    group.sample_size(20);
    group.throughput(Throughput::Elements(stations.len() as u64));
    for method in [Method::MinimumCurvature, Method::RadiusOfCurvature] {
        group.bench_function(method.name(), |b| {
            b.iter(|| {
                Trajectory::compute(black_box(&stations), &TieIn::default(), method)
                    .expect("valid")
                    .points()
                    .len()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
