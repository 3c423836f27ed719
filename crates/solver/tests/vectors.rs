//! Every row of the exact test vectors in `fixtures/vectors/` to 1e-9°.
//!
//! The readings are printed to 12 significant digits (accelerometer) and 1e-9 nT
//! (fluxgates): that limits the recoverable angles to about 1e-10°, so 1e-9° is the
//! tightest tolerance these files support.

use boresight_solver::{
    MountingAngles, NorthReference, ProbeModel, SolveModel, Solver, TriadModel, Vector3,
};

use crate::common::{NumberTable, angle_diff_deg, fixtures};

const TOL_DEG: f64 = 1e-9;

fn check_rows(table: &NumberTable, solver: &Solver, mag_cols: [&str; 3]) {
    let [gx, gy, gz] = ["gx", "gy", "gz"].map(|c| table.col(c));
    let [mx, my, mz] = mag_cols.map(|c| table.col(c));
    let [inc, azi, tf, dip] = ["inc", "azi_mag", "toolface", "dip"].map(|c| table.col(c));
    assert!(table.rows.len() >= 17);
    for (i, r) in table.rows.iter().enumerate() {
        let s = solver.solve(
            &Vector3::new(r[gx], r[gy], r[gz]),
            &Vector3::new(r[mx], r[my], r[mz]),
        );
        let a = s.angles;
        let d_inc = (a.inclination.to_degrees() - r[inc]).abs();
        let d_azi = angle_diff_deg(a.azimuth_mag, r[azi]);
        let d_tf = angle_diff_deg(a.toolface, r[tf]);
        let d_dip = (a.dip.to_degrees() - r[dip]).abs();
        assert!(
            d_inc < TOL_DEG && d_azi < TOL_DEG && d_tf < TOL_DEG && d_dip < TOL_DEG,
            "row {i}: d_inc {d_inc:e} d_azi {d_azi:e} d_tf {d_tf:e} d_dip {d_dip:e}"
        );
        assert!((a.g_total - 1.0).abs() < 1e-11, "row {i}: G {}", a.g_total);
        assert!(
            (a.b_total - 50_000.0).abs() < 1e-6,
            "row {i}: B {}",
            a.b_total
        );
    }
}

#[test]
fn orthogonal_probe_vectors() {
    let table = NumberTable::read(&fixtures().join("vectors/orthogonal.csv"));
    let solver = Solver::new(
        ProbeModel::ideal(),
        SolveModel::Exact,
        NorthReference::default(),
    )
    .expect("ideal probe");
    check_rows(&table, &solver, ["bx", "by", "bz"]);
}

/// The mounting angles from the file's own comment line.
fn mounting_from_comment(comment: &str) -> MountingAngles {
    let value = |key: &str| -> f64 {
        let start = comment
            .find(&format!("{key}="))
            .unwrap_or_else(|| panic!("{key} in {comment}"))
            + key.len()
            + 1;
        let rest = &comment[start..];
        let end = rest.find([' ', '(']).unwrap_or(rest.len());
        rest[..end].parse::<f64>().expect("number").to_radians()
    };
    MountingAngles {
        beta1: value("beta1"),
        delta_beta1: value("delta_beta1"),
        delta_x: value("delta_x"),
        beta2: value("beta2"),
        delta_beta2: value("delta_beta2"),
        delta_y: value("delta_y"),
        lambda: value("lambda"),
        epsilon: value("epsilon"),
    }
}

#[test]
fn tilted_fluxgate_vectors() {
    let table = NumberTable::read(&fixtures().join("vectors/tilted_fluxgates.csv"));
    let mounting = mounting_from_comment(&table.comments[0]);
    assert!((mounting.beta1.to_degrees() - 25.0).abs() < 1e-12);
    let probe = ProbeModel {
        magnetometer: TriadModel::from_mounting(
            "magnetometer",
            mounting,
            Vector3::zeros(),
            Vector3::repeat(1.0),
        )
        .expect("valid mounting"),
        ..ProbeModel::ideal()
    };
    let solver =
        Solver::new(probe, SolveModel::Exact, NorthReference::default()).expect("valid model");
    check_rows(&table, &solver, ["Mx", "My", "Mz"]);
}
