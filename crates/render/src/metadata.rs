//! Metadata shared by the outputs of several commands: the solve's settings and the
//! reference field QC checked against.

use std::path::Path;

use boresight_solver::{QcLimits, Solver};

/// The reference field QC checked against (`ref_gravity_g`, `ref_b_total_nt`,
/// `ref_dip_deg`), for the metadata and WITSML's `...FieldReference` elements.
pub fn reference_metadata(limits: &QcLimits) -> Vec<(String, String)> {
    let mut m = vec![("ref_gravity_g".to_string(), limits.gravity.to_string())];
    if let Some(b) = limits.b_total {
        m.push(("ref_b_total_nt".into(), b.to_string()));
    }
    if let Some(dip) = limits.dip {
        m.push(("ref_dip_deg".into(), dip.to_degrees().to_string()));
    }
    m
}

/// The settings of a solve: model, declination, grid convergence, calibration file.
pub fn solver_metadata(solver: &Solver, calibration: Option<&Path>) -> Vec<(String, String)> {
    let north = solver.north();
    vec![
        ("model".into(), solver.model().name().into()),
        (
            "declination_deg".into(),
            north.declination.to_degrees().to_string(),
        ),
        (
            "grid_convergence_deg".into(),
            north.grid_convergence.to_degrees().to_string(),
        ),
        (
            "calibration".into(),
            calibration.map_or_else(|| "ideal".into(), |p| p.display().to_string()),
        ),
    ]
}
