//! Calibration from a stand run (docs/model.md#sensor-model-and-calibration): the probe's sensor model from many still
//! orientations in a clean, known field.
//!
//! Three invariants hold at every still: `|g| = G`, `|m| = B` and `g·m = G·B·sin ν`. The
//! accelerometer is fitted first, as `g = T (raw − b)` with T upper-triangular (so the
//! body frame is the accelerometer's: any rotation of it would fit as well); then the
//! fluxgates, as `m = M (raw − c)` with M a full 3×3, against |m| = B and the dip seen
//! from the calibrated gravity. Both start from an algebraic ellipsoid fit and are refined
//! by Levenberg-Marquardt, written here over nalgebra's dynamic matrices (a dozen
//! parameters and a few hundred residuals need no sparse solver; a numerical Jacobian by
//! central differences is exact enough at these sizes and keeps the residuals readable).

use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, Vector3};
use thiserror::Error;

use boresight_types::calibration::CalibrationUncertainty;

use crate::{ModelError, ProbeModel, TriadModel};

/// One still of the stand: the averaged raw readings (g, nT).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Still {
    /// Accelerometers, g.
    pub accel: Vector3<f64>,
    /// Fluxgates, nT.
    pub mag: Vector3<f64>,
}

/// The stand's reference field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// g.
    pub gravity: f64,
    /// nT.
    pub b_total: f64,
    /// Radians, positive down.
    pub dip: f64,
}

#[derive(Debug, Clone, PartialEq, Error)]
/// Why a stand run could not be fitted.
pub enum CalibrationError {
    #[error("{found} stills found; a calibration needs at least {needed} orientations")]
    /// Too few stills to determine the model.
    TooFewStills {
        /// Stills found.
        found: usize,
        /// Orientations needed.
        needed: usize,
    },
    #[error("the ellipsoid fit failed: the orientations do not span the sphere ({0})")]
    /// The orientations do not span the sphere.
    Degenerate(String),
    #[error("the fitted model is unusable: {0}")]
    /// The fitted model is not usable.
    Model(#[from] ModelError),
}

/// How well the fit went.
#[derive(Debug, Clone, PartialEq)]
pub struct Residuals {
    /// RMS and worst of |g| − G (g), |m| − B (nT) and dip − ν (radians).
    pub gravity: (f64, f64),
    /// RMS and worst of |m| − B, nT.
    pub field: (f64, f64),
    /// RMS and worst of dip − ν, radians.
    pub dip: (f64, f64),
}

/// A fitted parameter with its standard error.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// The parameter's name (`bias_x`, `T[0][1]`, ...).
    pub name: String,
    /// Its fitted value.
    pub value: f64,
    /// Its standard error, scaled by the residuals' scatter.
    pub std_error: f64,
}

#[derive(Debug, Clone, PartialEq)]
/// A fitted stand run: the probe model, the residuals before and after, every parameter with its standard error, the strong correlations.
pub struct Calibration {
    /// The fitted probe.
    pub model: ProbeModel,
    /// Residuals of the starting model (the ellipsoid fit).
    pub before: Residuals,
    /// Residuals of the fitted model.
    pub after: Residuals,
    /// Every parameter with its standard error.
    pub parameters: Vec<Parameter>,
    /// The strongest correlations between parameters, |ρ| ≥ 0.9, strongest first.
    /// (Parameters: the inverse maps `g = T (raw − bias)`, `m = M (raw − bias)`, in g and nT.)
    pub correlations: Vec<(String, String, f64)>,
    /// Parameters the orientations leave undetermined, and other doubts.
    pub warnings: Vec<String>,
    /// The covariance of all the parameters together, when the stills determine them all
    /// (docs/model.md#the-probes-own-uncertainty).
    pub uncertainty: Option<CalibrationUncertainty>,
}

/// Residuals of a model over the stills.
pub fn residuals(model: &ProbeModel, stills: &[Still], reference: &Reference) -> Residuals {
    let mut g = Vec::new();
    let mut b = Vec::new();
    let mut d = Vec::new();
    for s in stills {
        let gv = model.accelerometer.true_from_raw(&s.accel);
        let mv = model.magnetometer.true_from_raw(&s.mag);
        g.push(gv.norm() - reference.gravity);
        b.push(mv.norm() - reference.b_total);
        let sin_dip = (gv.dot(&mv) / (gv.norm() * mv.norm())).clamp(-1.0, 1.0);
        d.push(sin_dip.asin() - reference.dip);
    }
    let stat = |v: &[f64]| {
        let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt();
        (rms, v.iter().fold(0.0f64, |m, x| m.max(x.abs())))
    };
    Residuals {
        gravity: stat(&g),
        field: stat(&b),
        dip: stat(&d),
    }
}

/// Result of a least-squares fit.
struct Fit {
    x: DVector<f64>,
    /// Covariance of the parameters (σ² (JᵀJ)⁻¹), when JᵀJ is invertible.
    cov: Option<DMatrix<f64>>,
    /// σ², the residuals' variance: RSS / (m − n).
    sigma2: f64,
    /// Condition number of JᵀJ (scaled).
    condition: f64,
}

fn jacobian(f: &dyn Fn(&DVector<f64>) -> DVector<f64>, x: &DVector<f64>, m: usize) -> DMatrix<f64> {
    let n = x.len();
    let mut j = DMatrix::zeros(m, n);
    for k in 0..n {
        let h = 1e-6 * x[k].abs().max(1e-3);
        let mut xp = x.clone();
        let mut xm = x.clone();
        xp[k] += h;
        xm[k] -= h;
        let d = (f(&xp) - f(&xm)) / (2.0 * h);
        j.set_column(k, &d);
    }
    j
}

/// Levenberg-Marquardt with Marquardt's diagonal scaling.
fn least_squares(f: &dyn Fn(&DVector<f64>) -> DVector<f64>, x0: DVector<f64>) -> Fit {
    let mut x = x0;
    let mut r = f(&x);
    let mut cost = r.norm_squared();
    let mut lambda = 1e-3;
    for _ in 0..200 {
        let j = jacobian(f, &x, r.len());
        let a = j.transpose() * &j;
        let g = j.transpose() * &r;
        let mut improved = false;
        while lambda < 1e16 {
            let mut damped = a.clone();
            for k in 0..damped.nrows() {
                damped[(k, k)] += lambda * a[(k, k)].max(1e-12);
            }
            let Some(step) = damped.cholesky().map(|c| c.solve(&(-&g))) else {
                lambda *= 10.0;
                continue;
            };
            let xn = &x + &step;
            let rn = f(&xn);
            let cn = rn.norm_squared();
            if cn.is_finite() && cn < cost {
                let converged =
                    (cost - cn) <= 1e-14 * cost || step.norm() <= 1e-13 * (1.0 + x.norm());
                x = xn;
                r = rn;
                cost = cn;
                lambda = (lambda / 3.0).max(1e-12);
                improved = true;
                if converged {
                    return finish(f, x, &r);
                }
                break;
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    finish(f, x, &r)
}

fn finish(f: &dyn Fn(&DVector<f64>) -> DVector<f64>, x: DVector<f64>, r: &DVector<f64>) -> Fit {
    let j = jacobian(f, &x, r.len());
    let a = j.transpose() * &j;
    let (m, n) = (r.len(), x.len());
    let sigma2 = r.norm_squared() / (m.saturating_sub(n).max(1)) as f64;
    // Condition of JᵀJ after scaling each parameter to unit diagonal.
    let d = DVector::from_iterator(n, (0..n).map(|k| a[(k, k)].max(1e-300).sqrt().recip()));
    let scaled = DMatrix::from_fn(n, n, |i, k| a[(i, k)] * d[i] * d[k]);
    let sv = scaled.clone().singular_values();
    let condition = if sv.min() > 0.0 {
        sv.max() / sv.min()
    } else {
        f64::INFINITY
    };
    let cov = scaled
        .try_inverse()
        .filter(|_| condition < 1e14)
        .map(|inv| DMatrix::from_fn(n, n, |i, k| inv[(i, k)] * d[i] * d[k] * sigma2));
    Fit {
        x,
        cov,
        sigma2,
        condition,
    }
}

/// Algebraic ellipsoid fit: centre c and an upper-triangular U with |U (x − c)| = radius.
fn ellipsoid(
    points: &[Vector3<f64>],
    radius: f64,
) -> Result<(Vector3<f64>, Matrix3<f64>), CalibrationError> {
    // A x² + B y² + C z² + 2D xy + 2E xz + 2F yz + 2G x + 2H y + 2I z = 1, in least squares.
    // Centred and scaled first, so that the normal equations stay well conditioned.
    let n = points.len() as f64;
    let mean = points.iter().sum::<Vector3<f64>>() / n;
    let scale = points.iter().map(|p| (p - mean).norm()).sum::<f64>() / n;
    let q: Vec<Vector3<f64>> = points.iter().map(|p| (p - mean) / scale).collect();
    let a = DMatrix::from_fn(q.len(), 9, |i, k| {
        let (x, y, z) = (q[i].x, q[i].y, q[i].z);
        [
            x * x,
            y * y,
            z * z,
            2.0 * x * y,
            2.0 * x * z,
            2.0 * y * z,
            2.0 * x,
            2.0 * y,
            2.0 * z,
        ][k]
    });
    let ones = DVector::from_element(q.len(), 1.0);
    let svd = a.svd(true, true);
    let p = svd
        .solve(&ones, 1e-12)
        .map_err(|e| CalibrationError::Degenerate(e.to_string()))?;
    let qm = Matrix3::new(p[0], p[3], p[4], p[3], p[1], p[5], p[4], p[5], p[2]);
    let lin = Vector3::new(p[6], p[7], p[8]);
    let qi = qm
        .try_inverse()
        .ok_or_else(|| CalibrationError::Degenerate("singular quadric".into()))?;
    let c = -(qi * lin);
    let k = 1.0 + c.dot(&(qm * c));
    if k.is_nan() || k <= 0.0 {
        return Err(CalibrationError::Degenerate("not an ellipsoid".into()));
    }
    let shape = qm / k;
    let chol = shape.cholesky().ok_or_else(|| {
        CalibrationError::Degenerate("not an ellipsoid (not positive definite)".into())
    })?;
    // |Lᵀ (q − c)| = 1, with q = (x − mean)/scale.
    let u = chol.l().transpose() * (radius / scale);
    Ok((mean + c * scale, u))
}

/// Upper-triangular T (row major, 6 values) and bias.
fn accel_params(t: &Matrix3<f64>, b: &Vector3<f64>) -> DVector<f64> {
    DVector::from_vec(vec![
        t[(0, 0)],
        t[(0, 1)],
        t[(0, 2)],
        t[(1, 1)],
        t[(1, 2)],
        t[(2, 2)],
        b.x,
        b.y,
        b.z,
    ])
}

fn accel_from(p: &DVector<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (
        Matrix3::new(p[0], p[1], p[2], 0.0, p[3], p[4], 0.0, 0.0, p[5]),
        Vector3::new(p[6], p[7], p[8]),
    )
}

fn mag_from(p: &DVector<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (
        Matrix3::new(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]),
        Vector3::new(p[9], p[10], p[11]),
    )
}

/// `raw = scale ⊙ (axes · true) + bias` from `true = K (raw − bias)`: axes rows are the
/// unit rows of K⁻¹, scale their lengths.
fn triad_from_inverse(
    key: &str,
    k: &Matrix3<f64>,
    bias: &Vector3<f64>,
) -> Result<TriadModel, CalibrationError> {
    let m = k
        .try_inverse()
        .ok_or_else(|| CalibrationError::Degenerate(format!("{key}: singular fit")))?;
    let scale = Vector3::new(m.row(0).norm(), m.row(1).norm(), m.row(2).norm());
    let axes = Matrix3::from_fn(|r, c| m[(r, c)] / scale[r]);
    Ok(TriadModel::new(key, axes, *bias, scale)?)
}

const ACCEL_NAMES: [&str; 9] = [
    "T00", "T01", "T02", "T11", "T12", "T22", "bias_x", "bias_y", "bias_z",
];

/// Fits the probe's sensor model to the stills.
pub fn calibrate(stills: &[Still], reference: &Reference) -> Result<Calibration, CalibrationError> {
    const NEEDED: usize = 12;
    if stills.len() < NEEDED {
        return Err(CalibrationError::TooFewStills {
            found: stills.len(),
            needed: NEEDED,
        });
    }
    let before = residuals(&ProbeModel::ideal(), stills, reference);
    // Accelerometer: |T (a − b)| = G.
    let accel: Vec<Vector3<f64>> = stills.iter().map(|s| s.accel).collect();
    let (c0, u0) = ellipsoid(&accel, reference.gravity)?;
    let f_acc = |p: &DVector<f64>| {
        let (t, b) = accel_from(p);
        DVector::from_iterator(
            accel.len(),
            accel
                .iter()
                .map(|a| (t * (a - b)).norm() - reference.gravity),
        )
    };
    let fit_a = least_squares(&f_acc, accel_params(&u0, &c0));
    let (t, b) = accel_from(&fit_a.x);
    let gravity: Vec<Vector3<f64>> = accel.iter().map(|a| t * (a - b)).collect();
    let g_hat: Vec<Vector3<f64>> = gravity.iter().map(|g| g.normalize()).collect();
    // Fluxgates: ellipsoid, then the rotation that fits the dip, then everything.
    let mag: Vec<Vector3<f64>> = stills.iter().map(|s| s.mag).collect();
    let (cm, um) = ellipsoid(&mag, reference.b_total)?;
    let sin_dip = reference.dip.sin();
    let f_rot = |p: &DVector<f64>| {
        let r = Rotation3::new(Vector3::new(p[0], p[1], p[2]));
        DVector::from_iterator(
            mag.len(),
            mag.iter()
                .zip(&g_hat)
                .map(|(m, g)| g.dot(&(r * (um * (m - cm)))) / reference.b_total - sin_dip),
        )
    };
    // The rotation is found from a spread of starts (the dip residual has local minima).
    let mut best: Option<(f64, Rotation3<f64>)> = None;
    for start in rotation_starts() {
        let fit = least_squares(&f_rot, DVector::from_vec(start.to_vec()));
        let cost = f_rot(&fit.x).norm_squared();
        if best.as_ref().is_none_or(|(c, _)| cost < *c) {
            best = Some((
                cost,
                Rotation3::new(Vector3::new(fit.x[0], fit.x[1], fit.x[2])),
            ));
        }
    }
    let rotation = best.map_or_else(Rotation3::identity, |(_, r)| r);
    let m0 = rotation.matrix() * um;
    let mut x0: Vec<f64> = m0.transpose().iter().copied().collect(); // row major
    x0.extend_from_slice(cm.as_slice());
    let f_mag = |p: &DVector<f64>| mag_residuals(&mag, &g_hat, p, reference);
    let fit_m = least_squares(&f_mag, DVector::from_vec(x0));
    let (mm, cmag) = mag_from(&fit_m.x);
    let model = ProbeModel {
        accelerometer: triad_from_inverse("accelerometer", &t, &b)?,
        magnetometer: triad_from_inverse("magnetometer", &mm, &cmag)?,
    };
    let after = residuals(&model, stills, reference);
    let joint = joint_covariance(&fit_a, &fit_m, &accel, &mag, reference);
    // Standard errors, correlations, and what the orientations leave undetermined.
    let mut parameters = Vec::new();
    let mut correlations = Vec::new();
    let mut warnings = Vec::new();
    let mag_names: Vec<String> = (0..9)
        .map(|k| format!("M{}{}", k / 3, k % 3))
        .chain(["bias_x", "bias_y", "bias_z"].map(String::from))
        .collect();
    for (triad, fit, names) in [
        (
            "accelerometer",
            &fit_a,
            ACCEL_NAMES
                .iter()
                .map(|s| s.to_string())
                .collect::<Vec<_>>(),
        ),
        ("magnetometer", &fit_m, mag_names),
    ] {
        // The standard errors of the joint covariance where there is one (the fluxgates'
        // include what the accelerometer's errors do to the gravity they are fitted against).
        let offset = if triad == "magnetometer" { 9 } else { 0 };
        let own = joint.as_ref().map(|j| {
            let n = names.len();
            j.view((offset, offset), (n, n)).into_owned()
        });
        match own.as_ref().or(fit.cov.as_ref()) {
            Some(cov) => {
                for (k, name) in names.iter().enumerate() {
                    let se = cov[(k, k)].max(0.0).sqrt();
                    parameters.push(Parameter {
                        name: format!("{triad}.{name}"),
                        value: fit.x[k],
                        std_error: se,
                    });
                    for (l, other) in names.iter().enumerate().skip(k + 1) {
                        let rho = cov[(k, l)] / (cov[(k, k)] * cov[(l, l)]).sqrt();
                        if rho.abs() >= 0.9 {
                            correlations.push((format!("{triad}.{name}"), format!("{triad}.{other}"), rho));
                        }
                    }
                }
            }
            None => warnings.push(format!(
                "{triad}: the orientations leave some parameters undetermined (condition number {:.1e}); add stills at other inclinations and toolfaces",
                fit.condition
            )),
        }
        if fit.condition > 1e8 && fit.cov.is_some() {
            warnings.push(format!(
                "{triad}: weakly determined (condition number {:.1e}): spread the orientations more",
                fit.condition
            ));
        }
    }
    correlations.sort_by(|a, b| b.2.abs().total_cmp(&a.2.abs()));
    let uncertainty = joint.map(|cov| CalibrationUncertainty {
        parameters: parameters.iter().map(|p| p.name.clone()).collect(),
        values: parameters.iter().map(|p| p.value).collect(),
        covariance: (0..cov.nrows())
            .map(|i| {
                (0..cov.ncols())
                    .map(|j| 0.5 * (cov[(i, j)] + cov[(j, i)]))
                    .collect()
            })
            .collect(),
        stills: stills.len(),
        residual_rms: [after.gravity.0, after.field.0, after.dip.0],
    });
    Ok(Calibration {
        model,
        before,
        after,
        parameters,
        correlations,
        warnings,
        uncertainty,
    })
}

/// The unit gravity directions of the stills under accelerometer parameters `p`.
fn gravity_directions(accel: &[Vector3<f64>], p: &DVector<f64>) -> Vec<Vector3<f64>> {
    let (t, b) = accel_from(p);
    accel.iter().map(|a| (t * (a - b)).normalize()).collect()
}

/// The fluxgate fit's residuals: |m|/B − 1 and g·m/B − sin ν at every still.
fn mag_residuals(
    mag: &[Vector3<f64>],
    g_hat: &[Vector3<f64>],
    p: &DVector<f64>,
    reference: &Reference,
) -> DVector<f64> {
    let (m, c) = mag_from(p);
    let sin_dip = reference.dip.sin();
    let mut out = Vec::with_capacity(2 * mag.len());
    for (raw, g) in mag.iter().zip(g_hat) {
        let v = m * (raw - c);
        out.push(v.norm() / reference.b_total - 1.0);
        out.push(g.dot(&v) / reference.b_total - sin_dip);
    }
    DVector::from_vec(out)
}

/// The covariance of the 21 parameters together (accelerometer's 9, then the fluxgates'
/// 12), by the delta method over the two stages of the fit: the fluxgates are fitted
/// against the gravity the accelerometer fit gives, so their estimate moves with it by
/// `D = −(J_mᵀ J_m)⁻¹ J_mᵀ ∂r_m/∂p_a` (the implicit function theorem at the solution),
/// and `Σ = [[Σ_a, Σ_a Dᵀ], [D Σ_a, Σ_m + D Σ_a Dᵀ]]`. Each stage's own covariance is
/// the [`sandwich`] of its residuals (docs/model.md#the-probes-own-uncertainty): the
/// stand's own scatter, not a datasheet figure. `None` when a stage is undetermined.
fn joint_covariance(
    fit_a: &Fit,
    fit_m: &Fit,
    accel: &[Vector3<f64>],
    mag: &[Vector3<f64>],
    reference: &Reference,
) -> Option<DMatrix<f64>> {
    // Both stages must be determined: their (JᵀJ)⁻¹ are the classical covariances over σ².
    let (ca, cm) = (fit_a.cov.as_ref()?, fit_m.cov.as_ref()?);
    if fit_a.sigma2 <= 0.0 || fit_m.sigma2 <= 0.0 {
        return None;
    }
    let (ia, im) = (ca / fit_a.sigma2, cm / fit_m.sigma2);
    let f_acc = |p: &DVector<f64>| {
        let (t, b) = accel_from(p);
        DVector::from_iterator(
            accel.len(),
            accel
                .iter()
                .map(|a| (t * (a - b)).norm() - reference.gravity),
        )
    };
    let ra = f_acc(&fit_a.x);
    let ja = jacobian(&f_acc, &fit_a.x, ra.len());
    let sa = sandwich(&ia, &ja, &ra, 1);
    let g_hat = gravity_directions(accel, &fit_a.x);
    let f_m = |p: &DVector<f64>| mag_residuals(mag, &g_hat, p, reference);
    let rm = f_m(&fit_m.x);
    let jm = jacobian(&f_m, &fit_m.x, rm.len());
    let sm = sandwich(&im, &jm, &rm, 2);
    let f_coupled =
        |pa: &DVector<f64>| mag_residuals(mag, &gravity_directions(accel, pa), &fit_m.x, reference);
    let jc = jacobian(&f_coupled, &fit_a.x, rm.len());
    let d = -(im * jm.transpose() * jc);
    let (na, nm) = (sa.nrows(), sm.nrows());
    let cross = &d * &sa;
    let mut joint = DMatrix::zeros(na + nm, na + nm);
    joint.view_mut((0, 0), (na, na)).copy_from(&sa);
    joint.view_mut((na, 0), (nm, na)).copy_from(&cross);
    joint
        .view_mut((0, na), (na, nm))
        .copy_from(&cross.transpose());
    joint
        .view_mut((na, na), (nm, nm))
        .copy_from(&(sm + &cross * d.transpose()));
    joint.iter().all(|v| v.is_finite()).then_some(joint)
}

/// The covariance of a least-squares estimate from its own residuals, still by still (the
/// cluster-robust, leverage-corrected "CR3" form, a jackknife):
/// `(JᵀJ)⁻¹ (Σ_s J_sᵀ ũ_s ũ_sᵀ J_s) (JᵀJ)⁻¹` with `ũ_s = (I − H_ss)⁻¹ r_s`, s running over
/// the stills (`per_still` consecutive residuals each) and `H_ss = J_s (JᵀJ)⁻¹ J_sᵀ` the
/// still's leverage. It assumes no common scatter for residuals of different kinds (the
/// fluxgates' |m| and dip residuals differ), keeps the correlation of one still's
/// residuals (they share its noise), and undoes the shrinking of the residuals of stills
/// the fit leans on. A Monte Carlo of stand runs (docs/guide/own-uncertainty.md) chose it:
/// one σ² for all residuals put the fluxgate parameters' scatter 10-45 % above their
/// standard errors; this form, within the sampling error.
fn sandwich(
    normal_inverse: &DMatrix<f64>,
    j: &DMatrix<f64>,
    r: &DVector<f64>,
    per_still: usize,
) -> DMatrix<f64> {
    let (m, n) = (j.nrows(), j.ncols());
    let mut meat = DMatrix::zeros(n, n);
    for start in (0..m).step_by(per_still) {
        let rows = per_still.min(m - start);
        let js = j.rows(start, rows);
        // The still's leverage: its residuals are smaller than its noise by (I − H_ss).
        let h = js * normal_inverse * js.transpose();
        let lift = (DMatrix::identity(rows, rows) - h)
            .try_inverse()
            .unwrap_or_else(|| DMatrix::identity(rows, rows));
        let score = js.transpose() * (lift * r.rows(start, rows));
        meat += &score * score.transpose();
    }
    normal_inverse * meat * normal_inverse
}

/// Rotation vectors to start the dip fit from: identity and quarter and half turns about
/// each axis and the diagonals.
fn rotation_starts() -> Vec<[f64; 3]> {
    let mut out = vec![[0.0, 0.0, 0.0]];
    let h = std::f64::consts::FRAC_PI_2;
    for axis in [
        [1.0f64, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
        [1.0, -1.0, 0.0],
        [0.0, 1.0, -1.0],
    ] {
        let n: f64 = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
        for angle in [h, -h, 2.0 * h] {
            out.push([
                axis[0] / n * angle,
                axis[1] / n * angle,
                axis[2] / n * angle,
            ]);
        }
    }
    out
}
