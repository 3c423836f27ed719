//! The probe's own uncertainty per station (docs/model.md#the-probes-own-uncertainty):
//! building its terms (the rates of 21 calibration parameters and 6 readings at each
//! station, by central differences through the exact inverse) and propagating them, on a
//! 10,000-station well of the tilted fixture probe. The propagation is measured first: the
//! terms' parallel build leaves rayon's workers awake, which a 2-core machine feels.
//!
//! `cargo bench -p boresight-pipeline`; per station: the reported time / 10,000.

use std::hint::black_box;

use boresight_pipeline::{
    OwnTerms, OwnUncertainty, RawStation, SolvedStation, UncertaintyOptions, UncertaintySettings,
    own_model, position_uncertainty,
};
use boresight_solver::forward::{Attitude, EarthField, ideal_body_vectors};
use boresight_solver::{NorthReference, ProbeModel, QcFlags, SolveModel, Solver, Vector3};
use boresight_survey::{Method, Station, Stations, TieIn, Trajectory};
use boresight_types::calibration::CalibrationUncertainty;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

const N: usize = 10_000;

fn probe() -> ProbeModel {
    let text = include_str!("../../../fixtures/solve/probe.toml");
    let spec = boresight_formats::calibration_from_toml(text, "probe.toml".as_ref())
        .expect("the fixture reads"); // ok: bench
    ProbeModel::from_spec(&spec).expect("the fixture builds") // ok: bench
}

/// A covariance of the 21 parameters' size: each its standard error squared, a
/// correlation between neighbours.
fn calibration() -> CalibrationUncertainty {
    let mut parameters: Vec<String> = [
        "T00", "T01", "T02", "T11", "T12", "T22", "bias_x", "bias_y", "bias_z",
    ]
    .iter()
    .map(|p| format!("accelerometer.{p}"))
    .collect();
    parameters.extend((0..9).map(|k| format!("magnetometer.M{}{}", k / 3, k % 3)));
    parameters.extend(["bias_x", "bias_y", "bias_z"].map(|p| format!("magnetometer.{p}")));
    let sd: Vec<f64> = (0..21).map(|i| if i >= 18 { 0.04 } else { 3e-6 }).collect();
    let covariance = (0..21usize)
        .map(|i| {
            (0..21)
                .map(|j| match i.abs_diff(j) {
                    0 => sd[i] * sd[i],
                    1 => 0.3 * sd[i] * sd[j],
                    _ => 0.0,
                })
                .collect()
        })
        .collect();
    CalibrationUncertainty {
        parameters,
        values: vec![0.0; 21],
        covariance,
        stills: 72,
        residual_rms: [0.0; 3],
    }
}

fn stations(solver: &Solver) -> Vec<SolvedStation> {
    let field = EarthField {
        gravity: 1.0,
        b_total: 50_000.0,
        dip: 65f64.to_radians(),
    };
    (1..=N)
        .map(|k| {
            let md = k as f64 * 0.12;
            let inc = ((md - 300.0).max(0.0) * 0.1).min(45.0).to_radians();
            let attitude = Attitude {
                inclination: inc,
                azimuth: 60f64.to_radians(),
                toolface: (k as f64 * 0.7) % std::f64::consts::TAU,
            };
            let (g, m) = ideal_body_vectors(&attitude, &field);
            let accel = solver.probe().accelerometer.raw_from_true(&g);
            let mag = solver.probe().magnetometer.raw_from_true(&m);
            SolvedStation {
                raw: RawStation {
                    md: Some(md),
                    t_start_ns: 0,
                    t_end_ns: 0,
                    samples: 600,
                    accel,
                    mag,
                    accel_std: Vector3::repeat(2e-4),
                    mag_std: Vector3::repeat(5.0),
                    md_std: None,
                    temp: None,
                    noisy: false,
                    truncated: false,
                    rejected: 0,
                    moving: false,
                    floor: None,
                },
                flags: QcFlags::empty(),
                solution: solver.solve(&accel, &mag),
                uncorrected: None,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let solver = Solver::new(probe(), SolveModel::Exact, NorthReference::new(0.0, 0.0))
        .expect("the fixture probe solves"); // ok: bench
    let stations = stations(&solver);
    let own = OwnUncertainty::new("bench.toml", Some(calibration()), OwnTerms::Alone)
        .expect("known parameters"); // ok: bench
    let survey: Vec<Station> = stations
        .iter()
        .map(|s| Station {
            md: s.raw.md.unwrap_or(0.0),
            inc: s.solution.angles.inclination,
            azi: s.solution.azimuth,
        })
        .collect();
    let trajectory = Trajectory::compute(
        Stations::from(survey),
        &TieIn::default(),
        Method::MinimumCurvature,
    )
    .expect("a valid well"); // ok: bench
    let tie_in_rows = trajectory.len() - stations.len();
    let empty =
        boresight_pipeline::ErrorModel::from_terms("calibration", "", Vec::new(), Vec::new());
    let mut group = c.benchmark_group("own_uncertainty");
    group.sample_size(10);
    group.throughput(Throughput::Elements(N as u64));
    let built = own_model(&own, &empty, &solver, &stations, tie_in_rows, None).expect("builds"); // ok: bench
    let reference = boresight_pipeline::ReferenceField::unknown();
    let settings =
        UncertaintySettings::new(built.model, &reference, &UncertaintyOptions::default())
            .expect("no field needed"); // ok: bench
    group.bench_function("propagation of 10k stations", |b| {
        b.iter(|| position_uncertainty(black_box(&trajectory), &settings))
    });
    group.bench_function("terms of 10k stations", |b| {
        b.iter(|| {
            own_model(
                black_box(&own),
                &empty,
                &solver,
                black_box(&stations),
                tie_in_rows,
                None,
            )
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
