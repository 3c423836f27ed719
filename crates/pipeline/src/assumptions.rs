//! What a run assumed because nothing said otherwise: said to the user, never silent
//! (docs/guide/process.md#what-a-run-assumes). Each is a value a wrong guess of which
//! gives a wrong answer that still looks plausible.

use std::fmt;

use boresight_solver::QcLimits;
use boresight_types::STANDARD_GRAVITY;

use crate::process::{Processed, Settings};
use crate::run_median::{RunMedian, median};

/// One assumption of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Assumption {
    /// No declination and no site: azimuths are magnetic, written as if true.
    DeclinationZero,
    /// No calibration: the probe is solved as an ideal orthogonal one.
    IdealProbe,
    /// No reference total field and/or dip: those of the run's median were checked instead.
    RunMedian(RunMedian),
    /// No reference total field or dip, and too few stations for a median: not checked.
    FieldUnchecked,
    /// The stations' median G_total (in g) is what accelerometers in another unit give:
    /// about 9.81 (m/s² read as g) or about 0.102 (g read as m/s²).
    GravityScale {
        /// The median G_total, g.
        median_g: f64,
    },
}

impl Assumption {
    /// Whether a [`Assumption::GravityScale`] says the readings are m/s² read as g (else g
    /// read as m/s²).
    pub fn reads_mps2_as_g(&self) -> bool {
        matches!(self, Assumption::GravityScale { median_g } if *median_g > 1.0)
    }
}

/// The accelerometers' unit, judged from the stations' G_total (g): a median near
/// [`STANDARD_GRAVITY`] or near its inverse says the readings were taken in the other unit
/// (every station then fails the gravity check, which would say nothing of why).
pub fn gravity_scale(g_totals: impl Iterator<Item = f64>) -> Option<Assumption> {
    let (median_g, _) = median(g_totals)?;
    let near = |x: f64, tol: f64| (median_g / x - 1.0).abs() < tol;
    (near(STANDARD_GRAVITY, 0.05) || near(1.0 / STANDARD_GRAVITY, 0.05))
        .then_some(Assumption::GravityScale { median_g })
}

impl fmt::Display for Assumption {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Assumption::DeclinationZero => {
                f.write_str("no declination given: taken as 0, so azimuths are magnetic")
            }
            Assumption::IdealProbe => {
                f.write_str("no calibration given: solved as an ideal orthogonal probe")
            }
            Assumption::RunMedian(m) => {
                let mut parts = Vec::new();
                if let Some(b) = m.b_total {
                    parts.push(format!("B_total {b:.0} nT"));
                }
                if let Some(dip) = m.dip {
                    parts.push(format!("dip {:.2}°", dip.to_degrees()));
                }
                write!(
                    f,
                    "no reference field: checked against the run's own median ({}, of {} \
                     stations)",
                    parts.join(", "),
                    m.stations
                )
            }
            Assumption::FieldUnchecked => f.write_str(
                "no reference field and too few stations for a median: B_total and dip not \
                 checked",
            ),
            Assumption::GravityScale { median_g } => {
                let (read, is) = if self.reads_mps2_as_g() {
                    ("m/s²", "g")
                } else {
                    ("g", "m/s²")
                };
                write!(
                    f,
                    "the stations' median G_total is {median_g:.4} g: the accelerometers look \
                     like {read} read as {is}"
                )
            }
        }
    }
}

impl Settings {
    /// What these settings assume for every log: the declination and the probe.
    pub fn assumptions(&self) -> Vec<Assumption> {
        let declination_zero =
            !self.reference.declination_known() && self.solver.north().declination == 0.0;
        run_assumptions(declination_zero, self.calibration.is_some())
    }
}

/// What a run assumes: the declination (when none is known and none is set), the probe
/// (when it is not calibrated).
pub fn run_assumptions(declination_zero: bool, calibrated: bool) -> Vec<Assumption> {
    let mut out = Vec::new();
    if declination_zero {
        out.push(Assumption::DeclinationZero);
    }
    if !calibrated {
        out.push(Assumption::IdealProbe);
    }
    out
}

/// What a run's stations say was assumed: the accelerometers' unit ([`gravity_scale`]) and
/// the field QC checked against ([`field_assumption`]).
pub fn station_assumptions(
    g_totals: impl Iterator<Item = f64>,
    limits: &QcLimits,
    median: Option<&RunMedian>,
) -> Vec<Assumption> {
    gravity_scale(g_totals)
        .into_iter()
        .chain(field_assumption(limits, median))
        .collect()
}

impl Processed {
    /// What this log's stations say was assumed ([`station_assumptions`]).
    pub fn assumptions(&self, settings: &Settings) -> Vec<Assumption> {
        station_assumptions(
            self.stations.iter().map(|s| s.solution.angles.g_total),
            &settings.limits,
            self.run_median.as_ref(),
        )
    }
}

/// What one run's QC assumed of the field: its median (when one was taken), or nothing
/// checked where the reference in `limits` lacks a value.
pub fn field_assumption(limits: &QcLimits, median: Option<&RunMedian>) -> Option<Assumption> {
    match median {
        Some(m) => Some(Assumption::RunMedian(*m)),
        None if limits.b_total.is_none() || limits.dip.is_none() => {
            Some(Assumption::FieldUnchecked)
        }
        None => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accelerometers_in_the_other_unit_are_recognised() {
        let mps2 = gravity_scale([9.79, 9.81, 9.83].into_iter()).expect("m/s²"); // ok: test
        assert!(mps2.reads_mps2_as_g());
        assert!(mps2.to_string().contains("m/s² read as g"), "{mps2}");
        let g = gravity_scale([0.1019, 0.1020].into_iter()).expect("g"); // ok: test
        assert!(!g.reads_mps2_as_g());
        assert_eq!(gravity_scale([1.0, 0.999, 1.002].into_iter()), None);
        assert_eq!(gravity_scale([f64::NAN].into_iter()), None);
    }
}
