//! The multi-station fit as metadata and as a report for a person
//! (docs/guide/msa.md).

use std::fmt::Write as _;

use boresight_solver::msa::{Exclusion, MsaFit};
use boresight_types::Units;

/// The multi-station fit as metadata: `msa` (`off`, or the terms with their standard
/// errors), the stations used and left out, the residuals before and after.
pub fn msa_metadata(fit: Option<&MsaFit>) -> Vec<(String, String)> {
    let Some(f) = fit else {
        return vec![("msa".into(), "off".into())];
    };
    let terms: Vec<String> = f
        .terms
        .iter()
        .zip(f.values.iter().zip(&f.std_errors))
        .map(|(t, (v, e))| {
            format!(
                "{}={}±{} {}",
                t.name(),
                t.reported(*v),
                t.reported(*e),
                t.unit()
            )
        })
        .collect();
    vec![
        ("msa".into(), terms.join("; ")),
        ("msa_stations_used".into(), f.used.len().to_string()),
        ("msa_stations_left_out".into(), f.excluded.len().to_string()),
        (
            "msa_residual_rms_before".into(),
            format!("{} nT, {} deg", f.before.b_total, f.before.dip.to_degrees()),
        ),
        (
            "msa_residual_rms_after".into(),
            format!("{} nT, {} deg", f.after.b_total, f.after.dip.to_degrees()),
        ),
    ]
}

/// The multi-station fit for a person: terms ± standard error and their correlations, the
/// residuals before and after, the stations used (and the toolface spread), and each
/// station left out with the reason. `mds` are the stations' MDs (in `units`, or as the
/// input gave them).
pub fn msa_report(fit: &MsaFit, mds: &[f64], units: Option<Units>) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "msa: {} of {} stations used (toolface spread {:.2}, second harmonic {:.2}), {} Gauss-Newton steps",
        fit.used.len(),
        mds.len(),
        fit.toolface_spread.0,
        fit.toolface_spread.1,
        fit.iterations
    );
    for (k, t) in fit.terms.iter().enumerate() {
        let _ = writeln!(
            out,
            "msa:   {} = {:.3} ± {:.3} {}",
            t.name(),
            t.reported(fit.values[k]),
            t.reported(fit.std_errors[k]),
            t.unit()
        );
    }
    let n = fit.terms.len();
    if n > 1 {
        let names: Vec<&str> = fit.terms.iter().map(|t| t.name()).collect();
        let _ = writeln!(out, "msa:   correlations {}", names.join(" "));
        for (name, row) in names.iter().zip(fit.correlations.chunks(n)) {
            let row: Vec<String> = row.iter().map(|c| format!("{c:+.2}")).collect();
            let _ = writeln!(out, "msa:     {name:<3} {}", row.join(" "));
        }
    }
    if let Some(note) = &fit.cross_axial_note {
        let _ = writeln!(out, "msa:   {note}");
    }
    let _ = writeln!(
        out,
        "msa:   residuals (RMS over the stations used) B {:.1} nT, dip {:.4}° before; B {:.1} nT, dip {:.4}° after",
        fit.before.b_total,
        fit.before.dip.to_degrees(),
        fit.after.b_total,
        fit.after.dip.to_degrees()
    );
    for (i, why) in &fit.excluded {
        let md = mds.get(*i).copied().unwrap_or(f64::NAN);
        let reason = match why {
            Exclusion::EastWest => {
                "near magnetic east-west (EW): the axial term is unobservable there".to_string()
            }
            Exclusion::Outlier {
                b_residual,
                dip_residual,
            } => format!(
                "outlier: B {b_residual:+.0} nT, dip {:+.3}° from the reference after the fit",
                dip_residual.to_degrees()
            ),
            Exclusion::Given => "truncated".to_string(),
        };
        let unit = units.map_or(String::new(), |u| format!(" {}", u.name()));
        let _ = writeln!(out, "msa:   left out MD {md:.2}{unit}: {reason}");
    }
    out
}
