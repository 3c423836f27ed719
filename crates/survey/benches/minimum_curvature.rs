//! Minimum curvature over a million stations in memory, and the other methods.
//!
//! Each iteration gets its own copy of the stations (made outside the timing), because
//! `Trajectory::compute` takes them over instead of copying them; the output columns are
//! allocated inside the timing. `minimum-curvature` hands the trajectory back, so that
//! freeing it falls outside the timing; `minimum-curvature+free` drops it inside, as the
//! peer's loop does with numpy's arrays (`scripts/bench/wellpathpy_mincurve.py mincurve`):
//! giving 56 MB back to the system is a cost of its own.

use std::hint::black_box;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use boresight_survey::{Method, Station, Stations, TieIn, Trajectory};
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};

/// A long, wandering well: 1 m course lengths, inclination and azimuth drifting smoothly.
pub fn well(n: usize) -> Stations {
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
    group.sample_size(30);
    group.throughput(Throughput::Elements(stations.len() as u64));
    for method in [Method::MinimumCurvature, Method::RadiusOfCurvature] {
        group.bench_function(method.name(), |b| {
            b.iter_batched(
                || stations.clone(),
                |s| Trajectory::compute(black_box(s), &TieIn::default(), method).expect("valid"),
                BatchSize::PerIteration,
            )
        });
    }
    group.bench_function("minimum-curvature+free", |b| {
        b.iter_batched(
            || stations.clone(),
            |s| {
                Trajectory::compute(black_box(s), &TieIn::default(), Method::MinimumCurvature)
                    .expect("valid")
                    .len()
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
