//! The paper's eq. 10 as printed against the exact solve (docs/model.md#tilted-fluxgates).

use boresight_solver::forward::ideal_body_vectors;
use boresight_solver::{
    Attitude, EarthField, MountingAngles, NorthReference, ProbeModel, SolveModel, Solver,
    TriadModel, Vector3,
};

/// A small deterministic generator (SplitMix64), so the sweep is the same every run.
struct SplitMix(u64);
impl SplitMix {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

fn tilted_probe(beta_deg: f64, misalign_deg: f64) -> ProbeModel {
    let b = beta_deg.to_radians();
    let e = misalign_deg.to_radians();
    let mounting = MountingAngles {
        beta1: b,
        delta_beta1: e,
        delta_x: e,
        beta2: b,
        delta_beta2: -e,
        delta_y: e,
        lambda: e,
        epsilon: -e,
    };
    ProbeModel {
        magnetometer: TriadModel::from_mounting(
            "magnetometer",
            mounting,
            Vector3::zeros(),
            Vector3::repeat(1.0),
        )
        .expect("valid"),
        ..ProbeModel::ideal()
    }
}

/// Largest |azimuth error| in degrees of the solver over a fixed sweep of random attitudes.
fn worst_azimuth_error(probe: &ProbeModel, model: SolveModel) -> f64 {
    let solver = Solver::new(probe.clone(), model, NorthReference::default()).expect("valid");
    let mut rng = SplitMix(7);
    let mut worst: f64 = 0.0;
    for _ in 0..5000 {
        let att = Attitude {
            inclination: rng.range(5.0, 175.0).to_radians(),
            azimuth: rng.range(0.0, 360.0).to_radians(),
            toolface: rng.range(0.0, 360.0).to_radians(),
        };
        let field = EarthField {
            gravity: 1.0,
            b_total: 50_000.0,
            dip: rng.range(-80.0, 80.0).to_radians(),
        };
        let (g, m) = ideal_body_vectors(&att, &field);
        let (rg, rm) = probe.raw_from_true(&g, &m);
        let s = solver.solve(&rg, &rm);
        let err = boresight_solver::angle::wrap_pi(s.angles.azimuth_mag - att.azimuth);
        worst = worst.max(err.to_degrees().abs());
    }
    worst
}

#[test]
fn eq10_errs_by_more_than_half_a_degree_at_30_degrees_and_exact_does_not() {
    let probe = tilted_probe(30.0, 0.3);
    let eq10 = worst_azimuth_error(&probe, SolveModel::PaperEq10);
    let exact = worst_azimuth_error(&probe, SolveModel::Exact);
    assert!(eq10 > 0.5, "eq. 10 worst azimuth error {eq10}°");
    assert!(
        eq10 < 2.0,
        "eq. 10 worst azimuth error {eq10}° (docs/model.md#tilted-fluxgates: about 1.2°)"
    );
    assert!(exact < 1e-9, "exact worst azimuth error {exact}°");
}

#[test]
fn eq10_error_grows_with_the_mounting_angle() {
    let errors: Vec<f64> = [0.0, 10.0, 20.0, 30.0, 45.0]
        .iter()
        .map(|b| worst_azimuth_error(&tilted_probe(*b, 0.3), SolveModel::PaperEq10))
        .collect();
    assert!(errors.windows(2).all(|w| w[0] < w[1]), "{errors:?}");
    assert!(errors[0] < 0.05, "{errors:?}");
}

#[test]
fn eq10_is_exact_without_misalignment() {
    let probe = tilted_probe(30.0, 0.0);
    assert!(worst_azimuth_error(&probe, SolveModel::PaperEq10) < 1e-9);
}

#[test]
fn azimuth_error_vs_exact_reports_the_difference() {
    let probe = tilted_probe(30.0, 0.3);
    let solver = Solver::new(
        probe.clone(),
        SolveModel::PaperEq10,
        NorthReference::default(),
    )
    .expect("valid");
    let att = Attitude {
        inclination: 1.0,
        azimuth: 2.0,
        toolface: 0.5,
    };
    let field = EarthField {
        gravity: 1.0,
        b_total: 50_000.0,
        dip: 1.1,
    };
    let (g, m) = ideal_body_vectors(&att, &field);
    let (rg, rm) = probe.raw_from_true(&g, &m);
    let d = solver.azimuth_error_vs_exact(&rg, &rm);
    let s = solver.solve(&rg, &rm);
    let expected = boresight_solver::angle::wrap_pi(s.angles.azimuth_mag - att.azimuth);
    assert!((d - expected).abs() < 1e-12);
    assert!(d.abs() > 1e-4);
}
