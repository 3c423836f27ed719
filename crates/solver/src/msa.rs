//! Multi-station analysis (docs/model.md#multi-station-analysis): the field of a magnetised drill string moves
//! with the tool, mostly along its axis. Over a run's stations, fit the body-frame
//! corrections that make every corrected station's B_total and dip match the reference,
//! weighted by their tolerances: least squares (Gauss-Newton with the analytic Jacobian),
//! the terms' covariance from the normal matrix, outliers left out and named.
//!
//! The fit works on the body-frame field after the sensor model's `S⁻¹` (docs/model.md#tilted-fluxgates), so
//! it composes with any calibration: `m_c = (1 + s) ⊙ m − b`, with `b_z` (the axial term)
//! always, the cross-axial biases `b_x, b_y` when the run's toolfaces spread enough to tell
//! a body-fixed field from the Earth's, and the cross-axial scales `s_x, s_y` when their
//! second harmonic spreads too. Stations near horizontal magnetic east-west, where the
//! axial term is unobservable (`1 − sin²I·sin²Am → 0`), are left out of the fit.

use nalgebra::{DMatrix, DVector, Vector3};

use crate::qc::near_east_west;
use crate::solve::angles_from_body;

/// One fitted term of the correction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MsaTerm {
    /// Axial bias `b_z`, nT.
    AxialBias,
    /// Cross-axial biases `b_x`, `b_y`, nT.
    BiasX,
    /// Cross-axial bias `b_y`, nT.
    BiasY,
    /// Cross-axial scale errors `s_x`, `s_y` (dimensionless; reported in ppm).
    ScaleX,
    /// Cross-axial scale error `s_y`.
    ScaleY,
}

impl MsaTerm {
    /// The term's symbol in reports (`bz`, `bx`, ...).
    pub fn name(self) -> &'static str {
        match self {
            MsaTerm::AxialBias => "bz",
            MsaTerm::BiasX => "bx",
            MsaTerm::BiasY => "by",
            MsaTerm::ScaleX => "sx",
            MsaTerm::ScaleY => "sy",
        }
    }

    /// The unit of the value as reported ([`MsaTerm::reported`]).
    pub fn unit(self) -> &'static str {
        match self {
            MsaTerm::ScaleX | MsaTerm::ScaleY => "ppm",
            _ => "nT",
        }
    }

    /// The value in its reported unit (scales in ppm).
    pub fn reported(self, value: f64) -> f64 {
        match self {
            MsaTerm::ScaleX | MsaTerm::ScaleY => value * 1e6,
            _ => value,
        }
    }
}

/// The body-frame correction the fit found: `m_c = (1 + scale) ⊙ m − bias`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MsaCorrection {
    /// `b`, nT.
    pub bias: Vector3<f64>,
    /// `s`, dimensionless.
    pub scale: Vector3<f64>,
}

impl MsaCorrection {
    #[inline]
    /// The corrected field of a station.
    pub fn apply(&self, m: &Vector3<f64>) -> Vector3<f64> {
        (m + m.component_mul(&self.scale)) - self.bias
    }

    /// The correction with one term moved by `delta` (its unit: nT, or dimensionless for
    /// scales): what the probe's own uncertainty differentiates
    /// (docs/model.md#the-probes-own-uncertainty).
    pub fn moved(&self, term: MsaTerm, delta: f64) -> Self {
        let mut c = *self;
        match term {
            MsaTerm::AxialBias => c.bias.z += delta,
            MsaTerm::BiasX => c.bias.x += delta,
            MsaTerm::BiasY => c.bias.y += delta,
            MsaTerm::ScaleX => c.scale.x += delta,
            MsaTerm::ScaleY => c.scale.y += delta,
        }
        c
    }

    fn from_parameters(terms: &[MsaTerm], p: &DVector<f64>) -> Self {
        let mut c = Self::default();
        for (term, v) in terms.iter().zip(p.iter()) {
            match term {
                MsaTerm::AxialBias => c.bias.z = *v,
                MsaTerm::BiasX => c.bias.x = *v,
                MsaTerm::BiasY => c.bias.y = *v,
                MsaTerm::ScaleX => c.scale.x = *v,
                MsaTerm::ScaleY => c.scale.y = *v,
            }
        }
        c
    }
}

/// What the fit compares with, and how hard it tries. Angles in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MsaSettings {
    /// The reference total field, nT.
    pub b_total: f64,
    /// The reference dip, rad.
    pub dip: f64,
    /// The weights: a residual of one tolerance counts one.
    pub tol_b_total: f64,
    /// The dip tolerance, rad.
    pub tol_dip: f64,
    /// Stations within this angle of horizontal magnetic east-west are left out.
    pub east_west: f64,
    /// A station whose residual after the fit exceeds this many robust standard
    /// deviations of all residuals (and a third of its tolerance) is left out.
    pub outlier_sigmas: f64,
    /// Fewest stations the axial term is fitted from.
    pub min_stations: usize,
    /// Fewest stations the cross-axial terms are fitted from.
    pub min_stations_cross: usize,
}

impl MsaSettings {
    /// The settings of a reference and its QC tolerances, with the default limits for east-west, outliers and station counts.
    pub fn new(b_total: f64, dip: f64, tol_b_total: f64, tol_dip: f64) -> Self {
        Self {
            b_total,
            dip,
            tol_b_total,
            tol_dip,
            east_west: 15f64.to_radians(),
            outlier_sigmas: 4.0,
            min_stations: 5,
            min_stations_cross: 10,
        }
    }
}

/// Why a station was left out of the fit.
#[derive(Debug, Clone, PartialEq)]
pub enum Exclusion {
    /// Within the east-west limit: the axial term is unobservable there.
    EastWest,
    /// Its residual after the fit (B in nT, dip in radians) was an outlier's.
    /// Its residual after the fit (B in nT, dip in radians) was an outlier's.
    Outlier {
        /// B residual, nT.
        b_residual: f64,
        /// Dip residual, rad.
        dip_residual: f64,
    },
    /// The caller left it out (a truncated station, say).
    Given,
}

/// RMS of the B_total (nT) and dip (radians) residuals over the stations used.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Residuals {
    /// B_total, nT.
    pub b_total: f64,
    /// Dip, rad.
    pub dip: f64,
}

/// The fit: terms with their standard errors and correlations, what it used and left out.
#[derive(Debug, Clone, PartialEq)]
pub struct MsaFit {
    /// The terms fitted.
    pub terms: Vec<MsaTerm>,
    /// Their values (nT, or dimensionless for scales).
    pub values: Vec<f64>,
    /// Standard errors, scaled by the residuals' own scatter (a posteriori).
    pub std_errors: Vec<f64>,
    /// Correlations of the terms, row-major `terms.len()²`.
    pub correlations: Vec<f64>,
    /// The correction as one body-frame bias and scale.
    pub correction: MsaCorrection,
    /// Indexes of the stations the fit used.
    pub used: Vec<usize>,
    /// The stations left out, with why.
    pub excluded: Vec<(usize, Exclusion)>,
    /// Spread of the used stations' toolfaces: `1 − |mean e^{iφ}|` (0 all alike, 1 spread
    /// evenly) and the same of `e^{2iφ}`.
    pub toolface_spread: (f64, f64),
    /// Why the cross-axial terms were not fitted, when they were not.
    pub cross_axial_note: Option<String>,
    /// Residuals before the correction.
    pub before: Residuals,
    /// Residuals after it.
    pub after: Residuals,
    /// Gauss-Newton steps taken.
    pub iterations: usize,
}

/// Why no correction could be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MsaError {
    #[error(
        "multi-station analysis needs at least {needed} stations away from magnetic east-west; this run has {usable} ({east_west} within {limit_deg:.0}° of east-west, {given} left out otherwise)"
    )]
    /// Too few stations away from magnetic east-west.
    TooFewStations {
        /// Stations usable.
        usable: usize,
        /// Stations needed.
        needed: usize,
        /// Stations left out near east-west.
        east_west: usize,
        /// Stations the caller left out.
        given: usize,
        /// The east-west limit, degrees.
        limit_deg: f64,
    },
    #[error(
        "the run's geometry does not determine the axial term: from these stations it is known only to ±{sigma:.0} nT at the tolerances, more than the {tol:.0} nT B tolerance (attitudes too alike)"
    )]
    /// The attitudes do not determine the axial term within the B tolerance.
    AxialUndetermined {
        /// Its standard error at the tolerances, nT.
        sigma: f64,
        /// The B tolerance, nT.
        tol: f64,
    },
    #[error("the fit did not converge ({0})")]
    /// The fit diverged or stalled.
    NoConvergence(String),
    #[error("multi-station analysis needs the reference field (total field and dip)")]
    /// The run has no reference total field and dip.
    NoReference,
}

impl MsaSettings {
    /// The settings of a QC run's reference and tolerances; none without a reference.
    pub fn from_limits(limits: &crate::QcLimits) -> Result<Self, MsaError> {
        let (Some(b_total), Some(dip)) = (limits.b_total, limits.dip) else {
            return Err(MsaError::NoReference);
        };
        let mut s = Self::new(b_total, dip, limits.tol_b_total, limits.tol_dip);
        s.east_west = limits.east_west;
        Ok(s)
    }
}

/// One station's body vectors: gravity (any unit) and the field after `S⁻¹` (nT).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MsaStation {
    /// Gravity in the body frame, any unit.
    pub g: Vector3<f64>,
    /// The field in the body frame after the sensor model, nT.
    pub m: Vector3<f64>,
    /// Left out by the caller.
    pub skip: bool,
}

/// Residuals (normalised by the tolerances) and their Jacobian rows for one station.
fn station_rows(
    s: &MsaStation,
    c: &MsaCorrection,
    terms: &[MsaTerm],
    set: &MsaSettings,
) -> ([f64; 2], [[f64; 5]; 2], f64, f64) {
    let mc = c.apply(&s.m);
    let b = mc.norm();
    let down = s.g / s.g.norm();
    let mhat = mc / b;
    let u = down.dot(&mhat).clamp(-1.0, 1.0);
    let dip = u.asin();
    let (rb, rd) = (b - set.b_total, dip - set.dip);
    // d|m_c|/dm_c = m̂; d dip/dm_c = (ĝ − u m̂) / (|m_c| cos dip).
    let d_b = mhat;
    let d_dip = (down - mhat * u) / (b * dip.cos().max(1e-12));
    let mut rows = [[0.0; 5]; 2];
    for (k, term) in terms.iter().enumerate() {
        // ∂m_c/∂p: −e_k for a bias, m_k e_k for a scale.
        let dm = match term {
            MsaTerm::AxialBias => Vector3::new(0.0, 0.0, -1.0),
            MsaTerm::BiasX => Vector3::new(-1.0, 0.0, 0.0),
            MsaTerm::BiasY => Vector3::new(0.0, -1.0, 0.0),
            MsaTerm::ScaleX => Vector3::new(s.m.x, 0.0, 0.0),
            MsaTerm::ScaleY => Vector3::new(0.0, s.m.y, 0.0),
        };
        rows[0][k] = d_b.dot(&dm) / set.tol_b_total;
        rows[1][k] = d_dip.dot(&dm) / set.tol_dip;
    }
    ([rb / set.tol_b_total, rd / set.tol_dip], rows, rb, rd)
}

/// The terms' covariance from the stations' own residuals, station by station (the
/// cluster-robust, leverage-corrected form the calibration's covariance uses too,
/// docs/model.md#the-probes-own-uncertainty): a B and a dip residual of a station share
/// its noise, and their scatter is not the tolerances' ratio that weights the fit.
/// `inverse`: (JᵀJ)⁻¹ of the weighted fit. `None` when it cannot be formed.
fn station_covariance(
    stations: &[MsaStation],
    used: &[usize],
    c: &MsaCorrection,
    terms: &[MsaTerm],
    set: &MsaSettings,
    inverse: &DMatrix<f64>,
) -> Option<DMatrix<f64>> {
    let n = terms.len();
    let mut meat = DMatrix::<f64>::zeros(n, n);
    for &i in used {
        let (r, rows, _, _) = station_rows(&stations[i], c, terms, set);
        let j = DMatrix::from_fn(2, n, |row, k| rows[row][k]);
        let h = &j * inverse * j.transpose();
        let lift = (DMatrix::<f64>::identity(2, 2) - h).try_inverse()?;
        let score = j.transpose() * (lift * DVector::from_row_slice(&r));
        meat += &score * score.transpose();
    }
    let covariance = inverse * meat * inverse;
    covariance
        .iter()
        .all(|v| v.is_finite())
        .then_some(covariance)
}

fn rms(values: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for v in values {
        sum += v * v;
        n += 1;
    }
    if n == 0 { 0.0 } else { (sum / n as f64).sqrt() }
}

fn residuals(
    stations: &[MsaStation],
    used: &[usize],
    c: &MsaCorrection,
    set: &MsaSettings,
) -> Residuals {
    let rows: Vec<(f64, f64)> = used
        .iter()
        .map(|&i| {
            let (_, _, rb, rd) = station_rows(&stations[i], c, &[], set);
            (rb, rd)
        })
        .collect();
    Residuals {
        b_total: rms(rows.iter().map(|r| r.0)),
        dip: rms(rows.iter().map(|r| r.1)),
    }
}

/// Gauss-Newton over the used stations. Returns the parameters, the normal matrix's
/// inverse, the weighted residual sum of squares and the iterations.
fn gauss_newton(
    stations: &[MsaStation],
    used: &[usize],
    terms: &[MsaTerm],
    set: &MsaSettings,
) -> Result<(DVector<f64>, DMatrix<f64>, f64, usize), MsaError> {
    let n = terms.len();
    let mut p = DVector::<f64>::zeros(n);
    for iteration in 1..=50 {
        let c = MsaCorrection::from_parameters(terms, &p);
        let mut jtj = DMatrix::<f64>::zeros(n, n);
        let mut jtr = DVector::<f64>::zeros(n);
        for &i in used {
            let (r, rows, _, _) = station_rows(&stations[i], &c, terms, set);
            for (rk, row) in r.iter().zip(rows.iter()) {
                for a in 0..n {
                    jtr[a] += row[a] * rk;
                    for b in 0..n {
                        jtj[(a, b)] += row[a] * row[b];
                    }
                }
            }
        }
        let inverse = jtj
            .clone()
            .try_inverse()
            .ok_or_else(|| MsaError::NoConvergence("singular normal matrix".into()))?;
        let step = &inverse * &jtr;
        p -= &step;
        if !p.iter().all(|v| v.is_finite()) {
            return Err(MsaError::NoConvergence(
                "the terms ran off to infinity".into(),
            ));
        }
        // Converged when the step is far below the terms' own uncertainty.
        let small = (0..n).all(|k| step[k].abs() <= 1e-6 * inverse[(k, k)].sqrt().max(1e-12));
        if small {
            let c = MsaCorrection::from_parameters(terms, &p);
            let ss: f64 = used
                .iter()
                .map(|&i| {
                    let (r, _, _, _) = station_rows(&stations[i], &c, terms, set);
                    r[0] * r[0] + r[1] * r[1]
                })
                .sum();
            return Ok((p, inverse, ss, iteration));
        }
    }
    Err(MsaError::NoConvergence("50 Gauss-Newton steps".into()))
}

/// 1.4826 × the median absolute value: a standard deviation that outliers do not inflate.
fn robust_sigma(values: &[f64]) -> f64 {
    let mut a: Vec<f64> = values.iter().map(|v| v.abs()).collect();
    a.sort_by(f64::total_cmp);
    match a.len() {
        0 => 0.0,
        n if n % 2 == 1 => 1.4826 * a[n / 2],
        n => 1.4826 * 0.5 * (a[n / 2 - 1] + a[n / 2]),
    }
}

/// `1 − |mean e^{ikφ}|` over the used stations' toolfaces.
fn spread(stations: &[MsaStation], used: &[usize], k: f64) -> f64 {
    let (mut c, mut s) = (0.0, 0.0);
    for &i in used {
        let tf = angles_from_body(&stations[i].g, &stations[i].m).toolface;
        c += (k * tf).cos();
        s += (k * tf).sin();
    }
    let n = used.len().max(1) as f64;
    1.0 - (c * c + s * s).sqrt() / n
}

/// Fits the correction over `stations` (docs/model.md#multi-station-analysis). Errors when the run cannot
/// determine the axial term; the cross-axial terms are fitted only where the toolfaces
/// determine them, and the fit says why not otherwise.
pub fn fit(stations: &[MsaStation], set: &MsaSettings) -> Result<MsaFit, MsaError> {
    let mut excluded: Vec<(usize, Exclusion)> = Vec::new();
    let mut used: Vec<usize> = Vec::new();
    for (i, s) in stations.iter().enumerate() {
        let a = angles_from_body(&s.g, &s.m);
        if s.skip || !a.b_total.is_finite() || !a.inclination.is_finite() {
            excluded.push((i, Exclusion::Given));
        } else if near_east_west(a.inclination, a.azimuth_mag, set.east_west) {
            excluded.push((i, Exclusion::EastWest));
        } else {
            used.push(i);
        }
    }
    let too_few = |used: usize, excluded: &[(usize, Exclusion)]| MsaError::TooFewStations {
        usable: used,
        needed: set.min_stations,
        east_west: excluded
            .iter()
            .filter(|(_, e)| *e == Exclusion::EastWest)
            .count(),
        given: excluded
            .iter()
            .filter(|(_, e)| *e != Exclusion::EastWest)
            .count(),
        limit_deg: set.east_west.to_degrees(),
    };
    if used.len() < set.min_stations {
        return Err(too_few(used.len(), &excluded));
    }
    let before = residuals(stations, &used, &MsaCorrection::default(), set);

    // Which terms the toolfaces determine.
    let choose = |used: &[usize]| -> (Vec<MsaTerm>, Option<String>, (f64, f64)) {
        let sp = (spread(stations, used, 1.0), spread(stations, used, 2.0));
        let mut terms = vec![MsaTerm::AxialBias];
        let note = if used.len() < set.min_stations_cross {
            Some(format!(
                "{} stations: the cross-axial terms need {}",
                used.len(),
                set.min_stations_cross
            ))
        } else if sp.0 < 0.5 {
            Some(format!(
                "toolfaces too alike (spread {:.2}, 0.5 needed): cross-axial terms not fitted",
                sp.0
            ))
        } else {
            terms.extend([MsaTerm::BiasX, MsaTerm::BiasY]);
            if sp.1 >= 0.5 {
                terms.extend([MsaTerm::ScaleX, MsaTerm::ScaleY]);
                None
            } else {
                Some(format!(
                    "toolfaces' second harmonic too alike (spread {:.2}): cross-axial scales not fitted",
                    sp.1
                ))
            }
        };
        (terms, note, sp)
    };

    // Fit, leave out outliers, fit again (at most three rounds, a fifth of the stations).
    let max_outliers = used.len() / 5;
    let mut round = 0;
    loop {
        round += 1;
        let (mut terms, mut note, sp) = choose(&used);
        let (p, inverse, ss, iterations) = loop {
            let result = gauss_newton(stations, &used, &terms, set);
            // Cross-axial terms that the geometry still cannot separate (a correlation
            // near one) are dropped, scales first.
            let degenerate = match &result {
                Ok((_, inv, _, _)) => {
                    terms.len() > 1
                        && (0..terms.len()).any(|a| {
                            (0..terms.len()).any(|b| {
                                a != b
                                    && (inv[(a, b)] / (inv[(a, a)] * inv[(b, b)]).sqrt()).abs()
                                        > 0.995
                            })
                        })
                }
                Err(_) => terms.len() > 1,
            };
            if degenerate {
                let dropped = if terms.len() == 5 { 2 } else { terms.len() - 1 };
                terms.truncate(terms.len() - dropped);
                note = Some(format!(
                    "cross-axial {} inseparable from the others in this run's attitudes: not fitted",
                    if terms.len() == 3 { "scales" } else { "terms" }
                ));
                continue;
            }
            break result?;
        };
        let sigma_axial = inverse[(0, 0)].sqrt();
        if sigma_axial > set.tol_b_total {
            return Err(MsaError::AxialUndetermined {
                sigma: sigma_axial,
                tol: set.tol_b_total,
            });
        }
        let correction = MsaCorrection::from_parameters(&terms, &p);
        // Outliers: residuals beyond `outlier_sigmas` robust sigmas and a third of the
        // tolerance.
        let rows: Vec<(usize, f64, f64)> = used
            .iter()
            .map(|&i| {
                let (_, _, rb, rd) = station_rows(&stations[i], &correction, &[], set);
                (i, rb, rd)
            })
            .collect();
        let sb = robust_sigma(&rows.iter().map(|r| r.1).collect::<Vec<_>>());
        let sd = robust_sigma(&rows.iter().map(|r| r.2).collect::<Vec<_>>());
        let limit_b = (set.outlier_sigmas * sb).max(set.tol_b_total / 3.0);
        let limit_d = (set.outlier_sigmas * sd).max(set.tol_dip / 3.0);
        let mut outliers: Vec<(usize, f64, f64)> = rows
            .iter()
            .copied()
            .filter(|(_, rb, rd)| rb.abs() > limit_b || rd.abs() > limit_d)
            .collect();
        let already = excluded
            .iter()
            .filter(|(_, e)| matches!(e, Exclusion::Outlier { .. }))
            .count();
        outliers.sort_by(|a, b| {
            (b.1.abs() / limit_b + b.2.abs() / limit_d)
                .total_cmp(&(a.1.abs() / limit_b + a.2.abs() / limit_d))
        });
        outliers.truncate(max_outliers.saturating_sub(already));
        if outliers.is_empty() || round == 3 || used.len() - outliers.len() < set.min_stations {
            let n = terms.len();
            let covariance =
                station_covariance(stations, &used, &correction, &terms, set, &inverse)
                    .unwrap_or_else(|| {
                        let dof = (2 * used.len()).saturating_sub(n).max(1);
                        &inverse * (ss / dof as f64)
                    });
            let std_errors: Vec<f64> = (0..n).map(|k| covariance[(k, k)].max(0.0).sqrt()).collect();
            let correlations = (0..n * n)
                .map(|ab| {
                    let (a, b) = (ab / n, ab % n);
                    let scale = std_errors[a] * std_errors[b];
                    match scale > 0.0 {
                        true => covariance[(a, b)] / scale,
                        false => f64::from(u8::from(a == b)),
                    }
                })
                .collect();
            let after = residuals(stations, &used, &correction, set);
            excluded.sort_by_key(|e| e.0);
            return Ok(MsaFit {
                values: p.iter().copied().collect(),
                terms,
                std_errors,
                correlations,
                correction,
                used,
                excluded,
                toolface_spread: sp,
                cross_axial_note: note,
                before,
                after,
                iterations,
            });
        }
        for (i, rb, rd) in outliers {
            used.retain(|&u| u != i);
            excluded.push((
                i,
                Exclusion::Outlier {
                    b_residual: rb,
                    dip_residual: rd,
                },
            ));
        }
        if used.len() < set.min_stations {
            return Err(too_few(used.len(), &excluded));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forward::{Attitude, EarthField, ideal_body_vectors};

    fn run(
        attitudes: &[(f64, f64, f64)],
        interference: Vector3<f64>,
        scale: Vector3<f64>,
    ) -> (Vec<MsaStation>, EarthField) {
        let field = EarthField {
            gravity: 1.0,
            b_total: 50_000.0,
            dip: 65f64.to_radians(),
        };
        let stations = attitudes
            .iter()
            .map(|&(inc, azi, tf)| {
                let att = Attitude {
                    inclination: inc.to_radians(),
                    azimuth: azi.to_radians(),
                    toolface: tf.to_radians(),
                };
                let (g, m) = ideal_body_vectors(&att, &field);
                // What a drill string adds, and a cross-axial scale error: the inverse of
                // the correction.
                let m = (m + interference).component_div(&(Vector3::repeat(1.0) + scale));
                MsaStation { g, m, skip: false }
            })
            .collect();
        (stations, field)
    }

    fn settings(field: &EarthField) -> MsaSettings {
        MsaSettings::new(field.b_total, field.dip, 300.0, 0.25f64.to_radians())
    }

    #[test]
    fn an_axial_and_cross_axial_field_is_recovered_exactly_without_noise() {
        let attitudes: Vec<(f64, f64, f64)> = (0..30)
            .map(|k| {
                let k = f64::from(k);
                (10.0 + 2.5 * k, 20.0 + 3.0 * k, (k * 47.0) % 360.0)
            })
            .collect();
        let d = Vector3::new(40.0, -25.0, 400.0);
        let (stations, field) = run(&attitudes, d, Vector3::new(0.002, -0.001, 0.0));
        let f = fit(&stations, &settings(&field)).expect("fit"); // ok: test
        assert_eq!(f.terms.len(), 5, "{:?}", f.cross_axial_note);
        // The fitted bias undoes the interference: m_c = (1+s)⊙m − b = m_true.
        assert!(
            (f.correction.bias - d).abs().max() < 1e-6,
            "{:?}",
            f.correction
        );
        assert!((f.correction.scale.x - 0.002).abs() < 1e-9);
        assert!(f.after.b_total < 1e-6 && f.after.dip < 1e-9);
        assert!(f.before.b_total > 50.0);
    }

    #[test]
    fn alike_toolfaces_fit_the_axial_term_alone_and_say_why() {
        let attitudes: Vec<(f64, f64, f64)> =
            (0..20).map(|k| (20.0 + f64::from(k), 40.0, 30.0)).collect();
        let d = Vector3::new(0.0, 0.0, -350.0);
        let (stations, field) = run(&attitudes, d, Vector3::zeros());
        let f = fit(&stations, &settings(&field)).expect("fit"); // ok: test
        assert_eq!(f.terms, vec![MsaTerm::AxialBias]);
        assert!(
            f.cross_axial_note
                .as_deref()
                .is_some_and(|n| n.contains("toolfaces"))
        );
        assert!((f.values[0] + 350.0).abs() < 1e-6);
    }

    #[test]
    fn east_west_stations_are_left_out_and_a_run_of_only_those_is_refused() {
        let attitudes: Vec<(f64, f64, f64)> = (0..12)
            .map(|k| (88.0, 85.0 + f64::from(k), f64::from(k) * 30.0))
            .collect();
        let (stations, field) = run(&attitudes, Vector3::new(0.0, 0.0, 300.0), Vector3::zeros());
        let e = fit(&stations, &settings(&field)).expect_err("all east-west"); // ok: test
        assert!(e.to_string().contains("12 within 15° of east-west"), "{e}");
    }

    #[test]
    fn an_outlier_station_is_left_out_and_named() {
        let attitudes: Vec<(f64, f64, f64)> = (0..25)
            .map(|k| {
                let k = f64::from(k);
                (15.0 + 2.0 * k, 10.0 + 4.0 * k, (k * 71.0) % 360.0)
            })
            .collect();
        let (mut stations, field) =
            run(&attitudes, Vector3::new(10.0, 5.0, 250.0), Vector3::zeros());
        stations[7].m += Vector3::new(0.0, 900.0, 0.0); // a jolt of steel nearby
        let f = fit(&stations, &settings(&field)).expect("fit"); // ok: test
        assert!(
            f.excluded
                .iter()
                .any(|(i, e)| *i == 7 && matches!(e, Exclusion::Outlier { .. })),
            "{:?}",
            f.excluded
        );
        assert!(
            (f.correction.bias.z - 250.0).abs() < 1e-3,
            "{:?}",
            f.correction
        );
    }
}
