//! The calibration fit (docs/model.md#sensor-model-and-calibration) on stand runs made by the simulator and found by the
//! station finder: the three crates together, as `boresight calibrate` runs them.

use boresight_sim::simulate::{StandShape, stand_run};
use boresight_solver::calibrate::{CalibrationError, Reference, Still, calibrate};
use boresight_solver::forward::{Attitude, EarthField, ideal_body_vectors};
use boresight_solver::{
    Matrix3, MountingAngles, NorthReference, ProbeModel, SolveModel, Solver, TriadModel, Vector3,
};
use boresight_stations::{StationConfig, StillDetector};

fn tilted_probe() -> ProbeModel {
    let d = f64::to_radians;
    ProbeModel {
        magnetometer: TriadModel::from_mounting(
            "magnetometer",
            MountingAngles {
                beta1: d(25.0),
                delta_beta1: d(0.35),
                delta_x: d(-0.2),
                beta2: d(25.0),
                delta_beta2: d(-0.25),
                delta_y: d(0.15),
                lambda: d(0.3),
                epsilon: d(-0.2),
            },
            Vector3::new(120.0, -80.0, 40.0),
            Vector3::new(1.002, 0.998, 1.001),
        )
        .expect("valid"), // ok: test
        accelerometer: TriadModel::new(
            "accelerometer",
            Matrix3::identity(),
            Vector3::new(0.0015, -0.001, 0.0005),
            Vector3::new(1.001, 0.999, 1.0005),
        )
        .expect("valid"), // ok: test
    }
}

fn field() -> EarthField {
    EarthField {
        gravity: 1.0,
        b_total: 50_000.0,
        dip: 65f64.to_radians(),
    }
}

fn stills_of(probe: &ProbeModel, count: usize, noise: (f64, f64), seed: u64) -> Vec<Still> {
    let shape = StandShape {
        count,
        still_seconds: 6.0,
        turn_seconds: 3.0,
        rate_hz: 20.0,
        noise_accel: noise.0,
        noise_mag: noise.1,
    };
    let config = StationConfig {
        accel_tolerance: 0.01,
        mag_tolerance: 100.0,
        ..StationConfig::default()
    };
    let mut detector = StillDetector::new(config);
    let mut stills = Vec::new();
    stand_run(&shape, probe, &field(), seed, &mut |s| {
        detector.push(s, &mut |st| {
            stills.push(Still {
                accel: st.accel,
                mag: st.mag,
            })
        })
    });
    detector.finish(false, &mut |st| {
        stills.push(Still {
            accel: st.accel,
            mag: st.mag,
        })
    });
    stills
}

fn reference() -> Reference {
    let f = field();
    Reference {
        gravity: f.gravity,
        b_total: f.b_total,
        dip: f.dip,
    }
}

/// The worst azimuth error of a model on the true probe's readings over many attitudes.
fn worst_azimuth_error(truth: &ProbeModel, fitted: &ProbeModel) -> f64 {
    let solver =
        Solver::new(fitted.clone(), SolveModel::Exact, NorthReference::default()).expect("valid"); // ok: test
    let mut worst: f64 = 0.0;
    for k in 0..500 {
        let x = k as f64;
        let att = Attitude {
            inclination: (5.0 + (x * 7.3) % 80.0).to_radians(),
            azimuth: ((x * 37.1) % 360.0).to_radians(),
            toolface: ((x * 101.7) % 360.0).to_radians(),
        };
        let (g, m) = ideal_body_vectors(&att, &field());
        let (rg, rm) = truth.raw_from_true(&g, &m);
        let s = solver.solve(&rg, &rm);
        worst =
            worst.max(boresight_solver::angle::wrap_pi(s.angles.azimuth_mag - att.azimuth).abs());
    }
    worst.to_degrees()
}

#[test]
fn recovers_a_tilted_misaligned_probe_without_noise() {
    let truth = tilted_probe();
    let stills = stills_of(&truth, 72, (0.0, 0.0), 5);
    assert_eq!(stills.len(), 72);
    let cal = calibrate(&stills, &reference()).expect("fit"); // ok: test
    assert!(
        cal.after.field.1 < 1e-6 && cal.after.gravity.1 < 1e-10,
        "{:?}",
        cal.after
    );
    let (t, f) = (truth.magnetometer.bias(), cal.model.magnetometer.bias());
    assert!((t - f).amax() < 1e-5, "{t:?} {f:?}");
    for r in 0..3 {
        let cos = truth
            .magnetometer
            .axes()
            .row(r)
            .dot(&cal.model.magnetometer.axes().row(r));
        assert!(cos.min(1.0).acos().to_degrees() < 1e-6, "row {r}");
    }
    assert!(worst_azimuth_error(&truth, &cal.model) < 1e-6);
    // Before: an ideal probe's view of these readings is far off.
    assert!(cal.before.field.1 > 100.0);
}

#[test]
fn under_noise_the_model_surveys_within_the_process_tolerance() {
    let truth = tilted_probe();
    let stills = stills_of(&truth, 72, (2e-4, 5.0), 9);
    let cal = calibrate(&stills, &reference()).expect("fit"); // ok: test
    let (t, f) = (truth.magnetometer.bias(), cal.model.magnetometer.bias());
    assert!((t - f).amax() < 5.0, "bias {t:?} vs {f:?}");
    for r in 0..3 {
        let cos = truth
            .magnetometer
            .axes()
            .row(r)
            .dot(&cal.model.magnetometer.axes().row(r));
        assert!(cos.min(1.0).acos().to_degrees() < 0.01, "row {r}");
    }
    let worst = worst_azimuth_error(&truth, &cal.model);
    assert!(worst < 0.03, "{worst}");
    assert!(cal.parameters.iter().all(|p| p.std_error.is_finite()));
}

#[test]
fn too_few_stills_and_one_toolface_are_refused() {
    let truth = tilted_probe();
    let stills = stills_of(&truth, 8, (0.0, 0.0), 1);
    assert!(matches!(
        calibrate(&stills, &reference()),
        Err(CalibrationError::TooFewStills { .. })
    ));
    // Every still at one toolface and azimuth, only the inclination changes: a plane.
    let stills: Vec<Still> = (0..20)
        .map(|k| {
            let att = Attitude {
                inclination: (k as f64 * 9.0).to_radians(),
                azimuth: 0.3,
                toolface: 0.0,
            };
            let (g, m) = ideal_body_vectors(&att, &field());
            let (a, b) = truth.raw_from_true(&g, &m);
            Still { accel: a, mag: b }
        })
        .collect();
    match calibrate(&stills, &reference()) {
        Err(_) => {}
        Ok(cal) => assert!(!cal.warnings.is_empty(), "{:?}", cal.parameters),
    }
}
