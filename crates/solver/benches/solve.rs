//! Exact solve throughput on one core: raw readings of a tilted, biased probe -> angles.

use std::hint::black_box;

use boresight_solver::forward::ideal_body_vectors;
use boresight_solver::{
    Attitude, EarthField, MountingAngles, NorthReference, ProbeModel, SolveModel, Solver,
    TriadModel, Vector3,
};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn readings(probe: &ProbeModel, n: usize) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    let field = EarthField {
        gravity: 1.0,
        b_total: 50_000.0,
        dip: 1.2,
    };
    (0..n)
        .map(|i| {
            let t = i as f64;
            let att = Attitude {
                inclination: 0.05 + (t * 0.37) % 3.0,
                azimuth: (t * 1.7) % std::f64::consts::TAU,
                toolface: (t * 2.3) % std::f64::consts::TAU,
            };
            let (g, m) = ideal_body_vectors(&att, &field);
            probe.raw_from_true(&g, &m)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let d = f64::to_radians;
    let mounting = MountingAngles {
        beta1: d(25.0),
        delta_beta1: d(0.35),
        delta_x: d(-0.2),
        beta2: d(25.0),
        delta_beta2: d(-0.25),
        delta_y: d(0.15),
        lambda: d(0.3),
        epsilon: d(-0.2),
    };
    let probe = ProbeModel {
        magnetometer: TriadModel::from_mounting(
            "magnetometer",
            mounting,
            Vector3::new(120.0, -80.0, 40.0),
            Vector3::new(1.002, 0.998, 1.001),
        )
        .expect("valid"),
        accelerometer: TriadModel::new(
            "accelerometer",
            boresight_solver::Matrix3::identity(),
            Vector3::new(0.0015, -0.001, 0.0005),
            Vector3::new(1.001, 0.999, 1.0005),
        )
        .expect("valid"),
    };
    let data = readings(&probe, 4096);
    let mut group = c.benchmark_group("solve");
    group.throughput(Throughput::Elements(data.len() as u64));
    for model in [SolveModel::Exact, SolveModel::PaperEq10] {
        let solver =
            Solver::new(probe.clone(), model, NorthReference::new(0.05, 0.0)).expect("valid");
        group.bench_function(model.name(), |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for (g, m) in &data {
                    let s = solver.solve(black_box(g), black_box(m));
                    acc += s.azimuth + s.angles.inclination + s.angles.dip + s.angles.toolface;
                }
                acc
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
