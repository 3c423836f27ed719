//! The propagation of an error model along a survey (domain.md §10; SPE 67616 Appendix A).
//!
//! Each term's weighting functions are bound to the run's reference field (constants folded)
//! and evaluated a block of stations at a time, one formula node over the whole block: the
//! hot loop is the propagation, which only reads the weights. Blocks keep memory bounded:
//! a million stations need the output and a few blocks of weights, never terms × stations.

use nalgebra::{Matrix3, Vector3};

use crate::UncertaintyError;
use crate::expr::{Expr, Fun1, Fun2};
use crate::model::{ErrorModel, Propagation, RunVar, StationVar, Var};

/// Stations evaluated per block of weights.
const BLOCK: usize = 512;

/// Earth's rotation rate, 15.041 °/h, in rad/h (the gyro terms' `EarthRate`).
const EARTH_RATE: f64 = 15.041_067 * std::f64::consts::PI / 180.0;

/// The inclination a position-direct term is evaluated at on a vertical station: its
/// weight's limit there (the libraries' singular text for XCLA is marked unreliable, and
/// the ISCWSA workbooks follow the limit: XCLA east, XCLH north at azimuth 0).
const POSITION_DIRECT_VERTICAL_INC: f64 = 1e-12;

/// The reference field and frame a model is evaluated in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// Gravity, m/s².
    pub gravity: f64,
    /// Total magnetic field, nT.
    pub b_total: f64,
    /// Magnetic dip, rad.
    pub dip: f64,
    /// Declination, rad, east positive: true azimuth = magnetic + declination.
    pub declination: f64,
    /// Grid convergence, rad: a survey in grid azimuths has true = grid + convergence.
    pub convergence: f64,
    /// Latitude, rad (gyro terms).
    pub latitude: Option<f64>,
    /// Stations with an inclination below this (rad) are vertical: terms with singular
    /// forms use them (ISCWSA workbooks: 0.0001°).
    pub vertical_inc_limit: f64,
}

impl Default for Field {
    fn default() -> Self {
        Self {
            gravity: boresight_types::STANDARD_GRAVITY,
            b_total: 50_000.0,
            dip: 72f64.to_radians(),
            declination: 0.0,
            convergence: 0.0,
            latitude: None,
            vertical_inc_limit: 0.0001f64.to_radians(),
        }
    }
}

/// The stations to evaluate: MD and TVD in metres, inclination and azimuth (in the
/// survey's own north reference) in radians. The first row is the tie-in: its position is
/// known exactly, and errors start at the second.
#[derive(Debug, Clone, Copy)]
pub struct Survey<'a> {
    pub md: &'a [f64],
    pub inc: &'a [f64],
    pub azi: &'a [f64],
    pub tvd: &'a [f64],
}

/// A position covariance in the NEV frame (north, east, vertical down), m².
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Covariance {
    pub nev: Matrix3<f64>,
}

/// The six distinct terms of a symmetric 3×3: (xx, yy, zz, xy, xz, yz).
pub type SixTerms = [f64; 6];

fn six(m: &Matrix3<f64>) -> SixTerms {
    [
        m[(0, 0)],
        m[(1, 1)],
        m[(2, 2)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 2)],
    ]
}

impl Covariance {
    /// (NN, EE, VV, NE, NV, EV).
    pub fn nev_terms(&self) -> SixTerms {
        six(&self.nev)
    }

    /// (HH, LL, AA, HL, HA, LA): the covariance in the hole frame at a station of
    /// inclination `inc` and azimuth `azi` (domain.md §10: H high side, L lateral, A along
    /// hole).
    pub fn hla_terms(&self, inc: f64, azi: f64) -> SixTerms {
        let (si, ci) = inc.sin_cos();
        let (sa, ca) = azi.sin_cos();
        #[rustfmt::skip]
        let r = Matrix3::new(
            ci * ca, ci * sa, -si,
            -sa,     ca,      0.0,
            si * ca, si * sa, ci,
        );
        six(&(r * self.nev * r.transpose()))
    }

    /// The horizontal (north-east) error ellipse at `k` σ: semi-major and semi-minor axes
    /// (units of the covariance's square root) and the major axis's azimuth, [0, π).
    pub fn horizontal_ellipse(&self, k: f64) -> (f64, f64, f64) {
        let (nn, ee, ne) = (self.nev[(0, 0)], self.nev[(1, 1)], self.nev[(0, 1)]);
        let mean = 0.5 * (nn + ee);
        let half = (0.5 * (nn - ee)).hypot(ne);
        let major = (mean + half).max(0.0).sqrt() * k;
        let minor = (mean - half).max(0.0).sqrt() * k;
        let mut azi = 0.5 * (2.0 * ne).atan2(nn - ee);
        if azi < 0.0 {
            azi += std::f64::consts::PI;
        }
        if azi >= std::f64::consts::PI {
            azi -= std::f64::consts::PI;
        }
        (major, minor, azi)
    }
}

/// A column of station values a compiled formula reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Col {
    Inc,
    /// Inc, with vertical stations moved to [`POSITION_DIRECT_VERTICAL_INC`].
    IncNearVertical,
    AzT,
    AzM,
    Az,
    Md,
    Tvd,
    MdPrev,
    IncPrev,
    AzPrev,
}

const COLUMNS: usize = 10;

/// A formula bound to a run: only station values remain.
#[derive(Debug, Clone)]
enum Node {
    Num(f64),
    Col(Col),
    Call1(Fun1, Box<Node>),
    Call2(Fun2, Box<Node>, Box<Node>),
}

impl Node {
    fn bind(e: &Expr<Var>, field: &Field, near_vertical: bool) -> Result<Node, &'static str> {
        let mut missing = None;
        let bound = e
            .map_leaves(&mut |v| match *v {
                Var::Run(r) => Expr::Num(match r {
                    RunVar::Dip => field.dip,
                    RunVar::GField => field.gravity,
                    RunVar::BField => field.b_total,
                    RunVar::EarthRate => EARTH_RATE,
                    RunVar::Lat => match field.latitude {
                        Some(l) => l,
                        None => {
                            missing = Some("latitude");
                            f64::NAN
                        }
                    },
                }),
                Var::Station(s) => Expr::Leaf(match s {
                    StationVar::Inc if near_vertical => Col::IncNearVertical,
                    StationVar::Inc => Col::Inc,
                    StationVar::AzT => Col::AzT,
                    StationVar::AzM => Col::AzM,
                    StationVar::Az => Col::Az,
                    StationVar::Md => Col::Md,
                    StationVar::Tvd => Col::Tvd,
                    StationVar::MdPrev => Col::MdPrev,
                    StationVar::IncPrev => Col::IncPrev,
                    StationVar::AzPrev => Col::AzPrev,
                }),
            })
            .folded();
        if let Some(m) = missing {
            return Err(m);
        }
        Ok(Node::from_expr(&bound))
    }

    fn from_expr(e: &Expr<Col>) -> Node {
        match e {
            Expr::Num(x) => Node::Num(*x),
            Expr::Leaf(c) => Node::Col(*c),
            Expr::Call1(f, a) => Node::Call1(*f, Box::new(Node::from_expr(a))),
            Expr::Call2(f, a, b) => Node::Call2(
                *f,
                Box::new(Node::from_expr(a)),
                Box::new(Node::from_expr(b)),
            ),
        }
    }

    /// Evaluates over a block: `out[j]` for row j of `cols`. `pool` lends scratch buffers.
    fn eval(&self, cols: &[Vec<f64>; COLUMNS], out: &mut [f64], pool: &mut Vec<Vec<f64>>) {
        match self {
            Node::Num(x) => out.fill(*x),
            Node::Col(c) => out.copy_from_slice(&cols[*c as usize][..out.len()]),
            Node::Call1(f, a) => {
                a.eval(cols, out, pool);
                let f = *f;
                out.iter_mut().for_each(|x| *x = f.apply(*x));
            }
            Node::Call2(f, a, b) => {
                let f = *f;
                a.eval(cols, out, pool);
                match &**b {
                    Node::Num(y) => {
                        let y = *y;
                        out.iter_mut().for_each(|x| *x = f.apply(*x, y));
                    }
                    Node::Col(c) => {
                        let col = &cols[*c as usize];
                        out.iter_mut()
                            .zip(col)
                            .for_each(|(x, y)| *x = f.apply(*x, *y));
                    }
                    b => {
                        let mut tmp = pool.pop().unwrap_or_default();
                        tmp.resize(out.len(), 0.0);
                        b.eval(cols, &mut tmp, pool);
                        out.iter_mut()
                            .zip(&tmp)
                            .for_each(|(x, y)| *x = f.apply(*x, *y));
                        pool.push(tmp);
                    }
                }
            }
        }
    }
}

/// One term bound to a run.
#[derive(Debug)]
struct Bound {
    sigma: f64,
    random: bool,
    position_direct: bool,
    weights: [Node; 3],
    singular: Option<[Node; 3]>,
}

/// The field names of a term's weights, for messages.
const WEIGHT_FIELDS: [&str; 3] = ["depth", "inclination", "azimuth"];

/// The running state of one term along the well.
#[derive(Debug, Clone, Copy, Default)]
struct Running {
    /// Random: Σ e eᵀ over the stations above. Otherwise: Σ e.
    random_sum: Matrix3<f64>,
    systematic_sum: Vector3<f64>,
}

/// Evaluates `model` on `survey`: the NEV covariance at every station. `per_source`, when
/// given, is called for every station and term with that term's contribution (the ISCWSA
/// diagnostics' per-source covariance).
pub fn propagate(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    mut per_source: Option<&mut dyn FnMut(usize, usize, &Covariance)>,
) -> Result<Vec<Covariance>, UncertaintyError> {
    let n = survey.md.len();
    if survey.inc.len() != n || survey.azi.len() != n || survey.tvd.len() != n {
        return Err(UncertaintyError::Lengths);
    }
    for (what, value) in [
        ("gravity", field.gravity),
        ("total field", field.b_total),
        ("dip", field.dip),
        ("declination", field.declination),
        ("grid convergence", field.convergence),
    ] {
        if !value.is_finite() {
            return Err(UncertaintyError::Field { what, value });
        }
    }
    for k in 1..n {
        if !(survey.md[k] >= survey.md[k - 1]) {
            return Err(UncertaintyError::MdNotIncreasing {
                row: k,
                md: survey.md[k],
            });
        }
    }
    let bound = bind(model, field)?;
    let surface_allowance = model.surface_allowance && survey.md.first() == Some(&0.0);
    let mut out = vec![Covariance::default(); n];
    if n < 2 {
        return Ok(out);
    }
    let mut running = vec![Running::default(); bound.len()];
    let mut cols: [Vec<f64>; COLUMNS] = std::array::from_fn(|_| Vec::with_capacity(BLOCK));
    // weights[t][f] for term t, field f (0..3 weights, 3..6 singular forms).
    let mut weights: Vec<[Vec<f64>; 6]> = bound
        .iter()
        .map(|_| std::array::from_fn(|_| vec![0.0; BLOCK]))
        .collect();
    let mut pool = Vec::new();
    let tangent = |k: usize, inc: f64| {
        let (si, ci) = inc.sin_cos();
        let (sa, ca) = survey.azi[k].sin_cos();
        (
            Vector3::new(si * ca, si * sa, ci),
            Vector3::new(ci * ca, ci * sa, -si),
            Vector3::new(-si * sa, si * ca, 0.0),
        )
    };
    let mut start = 0;
    while start < n {
        let end = (start + BLOCK).min(n);
        fill_columns(&mut cols, survey, field, start, end);
        let len = end - start;
        for (b, w) in bound.iter().zip(weights.iter_mut()) {
            for f in 0..3 {
                b.weights[f].eval(&cols, &mut w[f][..len], &mut pool);
            }
            if let Some(s) = &b.singular {
                for f in 0..3 {
                    s[f].eval(&cols, &mut w[3 + f][..len], &mut pool);
                }
            }
        }
        for k in start.max(1)..end {
            let j = k - start;
            let d_md = survey.md[k] - survey.md[k - 1];
            let d_md_next = if k + 1 < n {
                survey.md[k + 1] - survey.md[k]
            } else {
                0.0
            };
            let (t_prev, _, _) = tangent(k - 1, survey.inc[k - 1]);
            let (t_here, dt_di, dt_da) = tangent(k, survey.inc[k]);
            let t_next = if k + 1 < n {
                tangent(k + 1, survey.inc[k + 1]).0
            } else {
                Vector3::zeros()
            };
            // ∂Δr/∂D of the leg that ends here, and of the next leg (which starts here).
            let a_depth = 0.5 * (t_prev + t_here);
            let b_depth = if k + 1 < n {
                -0.5 * (t_here + t_next)
            } else {
                Vector3::zeros()
            };
            let vertical = survey.inc[k] < field.vertical_inc_limit;
            // The Rev 5 slot allowance (ISCWSA Error Model Definition §4.7.1.1, eq. 32):
            // a survey from the surface gives its first station's attitude error the
            // lever arm of the whole first leg, doubling that leg's ∂Δr/∂I and ∂Δr/∂A.
            let arm = if k == 1 && surface_allowance {
                2.0 * d_md
            } else {
                d_md
            };
            let mut total = Matrix3::zeros();
            for (t, (b, w)) in bound.iter().zip(&weights).enumerate() {
                let wd = w[0][j];
                let wi = w[1][j];
                let wa = w[2][j];
                // On a vertical station the singular forms replace the inclination and
                // azimuth weights (which divide by sin I there).
                let replaced = vertical && b.singular.is_some();
                for (f, value) in [wd, wi, wa].into_iter().enumerate() {
                    if !value.is_finite() && !(replaced && f > 0) {
                        return Err(non_finite(model, t, WEIGHT_FIELDS[f], k, survey));
                    }
                }
                let (e_star, e) = if b.position_direct {
                    let (_, di, da) = if vertical {
                        tangent(k, POSITION_DIRECT_VERTICAL_INC)
                    } else {
                        (t_here, dt_di, dt_da)
                    };
                    let v = b.sigma * d_md * (wi * di + wa * da);
                    (v, v)
                } else {
                    let turn = match (&b.singular, vertical) {
                        (Some(_), true) => {
                            let s = Vector3::new(w[3][j], w[4][j], w[5][j]);
                            if !s.iter().all(|x| x.is_finite()) {
                                return Err(non_finite(model, t, "singularity", k, survey));
                            }
                            s
                        }
                        _ => wi * dt_di + wa * dt_da,
                    };
                    let e_star = b.sigma * (wd * a_depth + 0.5 * arm * turn);
                    let e = b.sigma * (wd * (a_depth + b_depth) + 0.5 * (arm + d_md_next) * turn);
                    (e_star, e)
                };
                let r = &mut running[t];
                let contribution = if b.random {
                    let c = r.random_sum + e_star * e_star.transpose();
                    r.random_sum += e * e.transpose();
                    c
                } else {
                    let s = r.systematic_sum + e_star;
                    r.systematic_sum += e;
                    s * s.transpose()
                };
                total += contribution;
                if let Some(cb) = per_source.as_mut() {
                    cb(k, t, &Covariance { nev: contribution });
                }
            }
            out[k] = Covariance { nev: total };
        }
        start = end;
    }
    Ok(out)
}

fn non_finite(
    model: &ErrorModel,
    t: usize,
    field: &'static str,
    k: usize,
    survey: &Survey<'_>,
) -> UncertaintyError {
    let term = &model.terms[t];
    let formula = match field {
        "depth" => term.formulas[0].clone(),
        "inclination" => term.formulas[1].clone(),
        "azimuth" => term.formulas[2].clone(),
        _ => "(singular forms)".into(),
    };
    UncertaintyError::NonFinite {
        model: model.id.clone(),
        term: term.name.clone(),
        field,
        formula,
        md: survey.md[k],
        row: k,
    }
}

fn bind(model: &ErrorModel, field: &Field) -> Result<Vec<Bound>, UncertaintyError> {
    model
        .terms
        .iter()
        .map(|t| {
            let missing = |what| UncertaintyError::MissingRunValue {
                model: model.id.clone(),
                what,
                hint: "--latitude or --site",
            };
            let w = &t.weights;
            let pd = t.position_direct;
            let weights = [
                Node::bind(&w.depth, field, pd).map_err(missing)?,
                Node::bind(&w.inclination, field, pd).map_err(missing)?,
                Node::bind(&w.azimuth, field, pd).map_err(missing)?,
            ];
            let singular = match &w.singular {
                Some(s) if !pd => Some([
                    Node::bind(&s[0], field, false).map_err(missing)?,
                    Node::bind(&s[1], field, false).map_err(missing)?,
                    Node::bind(&s[2], field, false).map_err(missing)?,
                ]),
                _ => None,
            };
            Ok(Bound {
                sigma: t.magnitude,
                random: t.propagation == Propagation::Random,
                position_direct: pd,
                weights,
                singular,
            })
        })
        .collect()
}

/// An angle in [0, 2π).
fn wrap_turn(a: f64) -> f64 {
    let r = a.rem_euclid(std::f64::consts::TAU);
    if r >= std::f64::consts::TAU { 0.0 } else { r }
}

/// An angle in (−π, π].
fn wrap_half_turn(a: f64) -> f64 {
    let r = wrap_turn(a + std::f64::consts::PI) - std::f64::consts::PI;
    if r <= -std::f64::consts::PI {
        r + std::f64::consts::TAU
    } else {
        r
    }
}

fn fill_columns(
    cols: &mut [Vec<f64>; COLUMNS],
    s: &Survey<'_>,
    field: &Field,
    start: usize,
    end: usize,
) {
    for c in cols.iter_mut() {
        c.clear();
    }
    let true_azimuth = |k: usize| wrap_turn(s.azi[k] + field.convergence);
    for k in start..end {
        let prev = k.saturating_sub(1);
        let azt = true_azimuth(k);
        let azt_prev = true_azimuth(prev);
        let inc = s.inc[k];
        cols[Col::Inc as usize].push(inc);
        cols[Col::IncNearVertical as usize].push(if inc < field.vertical_inc_limit {
            POSITION_DIRECT_VERTICAL_INC
        } else {
            inc
        });
        cols[Col::AzT as usize].push(azt);
        cols[Col::AzM as usize].push(wrap_turn(azt - field.declination));
        cols[Col::Az as usize].push(s.azi[k]);
        cols[Col::Md as usize].push(s.md[k]);
        cols[Col::Tvd as usize].push(s.tvd[k]);
        cols[Col::MdPrev as usize].push(s.md[prev]);
        cols[Col::IncPrev as usize].push(s.inc[prev]);
        // From a vertical station the azimuth did not change: its azimuth is arbitrary.
        let turn = if s.inc[prev] < field.vertical_inc_limit {
            0.0
        } else {
            wrap_half_turn(azt - azt_prev)
        };
        cols[Col::AzPrev as usize].push(azt - turn);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps() {
        assert!(
            (wrap_half_turn(359f64.to_radians() - 1f64.to_radians()) + 2f64.to_radians()).abs()
                < 1e-12
        );
        assert_eq!(wrap_turn(-0.0), 0.0);
        assert!((wrap_turn(-1.0) - (std::f64::consts::TAU - 1.0)).abs() < 1e-15);
    }

    #[test]
    fn ellipse_of_a_rotated_covariance() {
        // 3 m along 30°, 1 m across.
        let a = 30f64.to_radians();
        let (s, c) = a.sin_cos();
        let r = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        let d = Matrix3::from_diagonal(&Vector3::new(9.0, 1.0, 4.0));
        let cov = Covariance {
            nev: r * d * r.transpose(),
        };
        let (major, minor, azi) = cov.horizontal_ellipse(2.0);
        assert!((major - 6.0).abs() < 1e-12 && (minor - 2.0).abs() < 1e-12);
        assert!((azi - a).abs() < 1e-12);
    }
}
