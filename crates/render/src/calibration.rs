//! What `boresight calibrate` writes and says: the calibration file (the codecs' TOML, with
//! where it came from) and the fit's report. Pure.

use std::fmt::Write as _;

use boresight_pipeline::CalibrationRun;
use boresight_solver::calibrate::{Calibration, Reference, Residuals};

/// The calibration file's text: a comment naming the stand run and the reference, then the
/// model in the `axes` form and the fit's covariance (`[uncertainty]`).
pub fn calibration_file(source: &str, run: &CalibrationRun, reference: &Reference) -> String {
    let mut spec = run.calibration.model.to_spec();
    spec.uncertainty = run.calibration.uncertainty.clone();
    format!(
        "# boresight calibrate {source} ({} stills; reference G {} g, B {} nT, dip {}°)\n{}",
        run.stills,
        reference.gravity,
        reference.b_total,
        reference.dip.to_degrees(),
        boresight_formats::calibration_toml(&spec)
    )
}

fn residual_lines(label: &str, r: &Residuals) -> String {
    format!(
        "  {label:<7} |g| - G: rms {:.3} mg, worst {:.3} mg   |B| - B: rms {:.2} nT, worst {:.2} nT   dip: rms {:.4}°, worst {:.4}°\n",
        r.gravity.0 * 1e3,
        r.gravity.1 * 1e3,
        r.field.0,
        r.field.1,
        r.dip.0.to_degrees(),
        r.dip.1.to_degrees()
    )
}

/// The report printed after a fit. Pure.
pub fn calibration_report(stills: usize, cal: &Calibration) -> String {
    let mut s = format!("calibrate: {stills} stills\nresiduals:\n");
    s.push_str(&residual_lines("before", &cal.before));
    s.push_str(&residual_lines("after", &cal.after));
    s.push_str("parameters (g = T (raw - bias), m = M (raw - bias)), value ± standard error:\n");
    for p in &cal.parameters {
        let _ = writeln!(
            s,
            "  {:<28} {:>16.9} ± {:.3e}",
            p.name, p.value, p.std_error
        );
    }
    if cal.correlations.is_empty() {
        s.push_str("correlations: none above 0.9\n");
    } else {
        s.push_str("worst correlations:\n");
        for (a, b, rho) in cal.correlations.iter().take(8) {
            let _ = writeln!(s, "  {a} ~ {b}: {rho:+.3}");
        }
    }
    for w in &cal.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    s
}
