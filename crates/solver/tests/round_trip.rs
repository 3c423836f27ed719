//! Forward model -> raw readings of a misaligned, biased probe -> exact solve: the angles
//! come back to 1e-9°. The worst case is the azimuth of a nearly vertical tool, whose
//! error grows as 1/sin θ; inclinations stay above 1° so that f64 keeps 1e-9° there.

use boresight_solver::forward::ideal_body_vectors;
use boresight_solver::{
    Attitude, EarthField, MountingAngles, NorthReference, ProbeModel, SolveModel, Solver,
    TriadModel, Vector3,
};
use proptest::prelude::*;

use crate::common::angle_diff_deg;

fn deg(range: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    range.prop_map(f64::to_radians)
}

prop_compose! {
    /// Fluxgates tilted up to 45° by design, every error angle up to 1°.
    fn mounting(max_beta: f64)(
        beta1 in deg(-max_beta..max_beta), beta2 in deg(-max_beta..max_beta),
        delta_beta1 in deg(-1.0..1.0), delta_beta2 in deg(-1.0..1.0),
        delta_x in deg(-1.0..1.0), delta_y in deg(-1.0..1.0),
        lambda in deg(-1.0..1.0), epsilon in deg(-1.0..1.0),
    ) -> MountingAngles {
        MountingAngles { beta1, delta_beta1, delta_x, beta2, delta_beta2, delta_y, lambda, epsilon }
    }
}

prop_compose! {
    fn probe()(
        mag in mounting(45.0),
        acc in mounting(1.0),
        mag_bias in prop::array::uniform3(-500.0..500.0f64),
        mag_scale in prop::array::uniform3(0.97..1.03f64),
        acc_bias in prop::array::uniform3(-0.01..0.01f64),
        acc_scale in prop::array::uniform3(0.99..1.01f64),
    ) -> ProbeModel {
        ProbeModel {
            magnetometer: TriadModel::from_mounting(
                "magnetometer", mag, mag_bias.into(), mag_scale.into()).expect("well-conditioned"),
            accelerometer: TriadModel::from_mounting(
                "accelerometer", acc, acc_bias.into(), acc_scale.into()).expect("well-conditioned"),
        }
    }
}

prop_compose! {
    fn attitude()(
        inclination in deg(1.0..179.0),
        azimuth in deg(0.0..360.0),
        toolface in deg(0.0..360.0),
    ) -> Attitude {
        Attitude { inclination, azimuth, toolface }
    }
}

prop_compose! {
    fn site()(
        gravity in 0.98..1.02f64,
        b_total in 20_000.0..70_000.0f64,
        dip in deg(-89.0..89.0),
    ) -> EarthField {
        EarthField { gravity, b_total, dip }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn exact_solve_inverts_the_forward_model(
        probe in probe(), att in attitude(), field in site(), declination in deg(-30.0..30.0),
    ) {
        let (g, m) = ideal_body_vectors(&att, &field);
        let (raw_g, raw_m) = probe.raw_from_true(&g, &m);
        let solver = Solver::new(probe, SolveModel::Exact, NorthReference::new(declination, 0.0))
            .expect("valid");
        let s = solver.solve(&raw_g, &raw_m);
        let a = s.angles;
        prop_assert!((a.inclination - att.inclination).abs().to_degrees() < 1e-9);
        prop_assert!(angle_diff_deg(a.azimuth_mag, att.azimuth.to_degrees()) < 1e-9);
        prop_assert!(angle_diff_deg(a.toolface, att.toolface.to_degrees()) < 1e-9);
        prop_assert!((a.dip - field.dip).abs().to_degrees() < 1e-9);
        prop_assert!((a.g_total / field.gravity - 1.0).abs() < 1e-12);
        prop_assert!((a.b_total / field.b_total - 1.0).abs() < 1e-12);
        prop_assert!(
            angle_diff_deg(s.azimuth, (att.azimuth + declination).to_degrees()) < 1e-9
        );
    }

    /// The azimuth does not depend on the dip (the site's latitude), nor the dip on the
    /// attitude: the invariances the paper notes under eq. 5.
    #[test]
    fn azimuth_is_invariant_to_dip(att in attitude(), d1 in deg(-80.0..80.0), d2 in deg(-80.0..80.0)) {
        let f = |dip| EarthField { gravity: 1.0, b_total: 50_000.0, dip };
        let solve = |dip| {
            let (g, m) = ideal_body_vectors(&att, &f(dip));
            boresight_solver::angles_from_body(&g, &m)
        };
        let (a1, a2) = (solve(d1), solve(d2));
        prop_assert!(angle_diff_deg(a1.azimuth_mag, a2.azimuth_mag.to_degrees()) < 1e-9);
        prop_assert!((a1.dip - d1).abs().to_degrees() < 1e-9);
    }
}

/// Exactly vertical and exactly horizontal tools solve without NaN.
#[test]
fn vertical_and_horizontal_tools() {
    let field = EarthField {
        gravity: 1.0,
        b_total: 48_000.0,
        dip: 60f64.to_radians(),
    };
    for inc in [0.0, 90.0, 180.0] {
        let att = Attitude {
            inclination: f64::to_radians(inc),
            azimuth: 0.7,
            toolface: 0.0,
        };
        let (g, m) = ideal_body_vectors(&att, &field);
        let a = boresight_solver::angles_from_body(&g, &m);
        assert!((a.inclination.to_degrees() - inc).abs() < 1e-12);
        assert!(a.azimuth_mag.is_finite() && a.dip.is_finite() && a.toolface.is_finite());
        assert!((a.dip - field.dip).abs() < 1e-12);
    }
    let zero = boresight_solver::angles_from_body(&Vector3::zeros(), &Vector3::zeros());
    assert_eq!(zero.inclination, 0.0);
    assert_eq!(zero.azimuth_mag, 0.0);
}
