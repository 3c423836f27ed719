//! Each term's weighting functions bound to the run's field (constants folded) and
//! evaluated over a block of stations, one formula node over the whole block
//! (docs/model.md#position-uncertainty).

use boresight_types::angle::{wrap_pi_upper, wrap_tau};
use rayon::prelude::*;

use crate::UncertaintyError;
use crate::expr::{Expr, Fun1, Fun2};
use crate::field::Field;
use crate::model::{ErrorModel, Propagation, RunVar, StationVar, Var};
use crate::survey::{Survey, Virtual};

/// Stations evaluated per block of weights.
pub(crate) const BLOCK: usize = 2048;

/// Earth's rotation rate, 15.041 °/h, in rad/h (the gyro terms' `EarthRate`).
pub(crate) const EARTH_RATE: f64 = 15.041_067 * std::f64::consts::PI / 180.0;

/// The inclination a position-direct term is evaluated at on a vertical station: its
/// weight's limit there (the libraries' singular text for XCLA is marked unreliable, and
/// the ISCWSA workbooks follow the limit: XCLA east, XCLH north at azimuth 0).
pub(crate) const POSITION_DIRECT_VERTICAL_INC: f64 = 1e-12;

/// The block's columns: one per [`StationVar`] (at `StationVar as usize`), then
/// [`INC_NEAR_VERTICAL`].
const INC_NEAR_VERTICAL: usize = 10;
const _: () = assert!(StationVar::Tf as usize + 1 == INC_NEAR_VERTICAL);

const COLUMNS: usize = 11;

/// Columns with the sine, cosine and tangent of each station column after them: the
/// formulas take `Sin(Inc)`, `Cos(AzM)`, ... dozens of times over, and each is worked out
/// once per block.
pub(crate) const ALL_COLUMNS: usize = COLUMNS * 4;

/// The column holding `f` of station column `c`.
fn derived(c: usize, f: Fun1) -> Option<usize> {
    if c >= COLUMNS {
        return None; // a given column: no derived columns kept
    }
    let k = match f {
        Fun1::Sin => 0,
        Fun1::Cos => 1,
        Fun1::Tan => 2,
        _ => return None,
    };
    Some(COLUMNS + 3 * c + k)
}

/// A formula bound to a run: only station values remain.
#[derive(Debug, Clone)]
pub(crate) enum Node {
    Num(f64),
    /// A station column or a derived one (index into the block's columns).
    Col(usize),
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
                    // 1 at a station; a term held from an initialisation is evaluated
                    // apart (crate::gyro_weights).
                    RunVar::NoiseReduction => 1.0,
                    // Taken out of the formula when the model is read.
                    RunVar::Accumulator(..) => {
                        missing = Some("a gyro accumulator");
                        f64::NAN
                    }
                    RunVar::Lat => match field.latitude {
                        Some(l) => l,
                        None => {
                            missing = Some("latitude");
                            f64::NAN
                        }
                    },
                }),
                Var::Given(i) => Expr::Leaf(ALL_COLUMNS + i),
                Var::Station(s) => Expr::Leaf(match s {
                    // Inc, with vertical stations moved to POSITION_DIRECT_VERTICAL_INC.
                    StationVar::Inc if near_vertical => INC_NEAR_VERTICAL,
                    s => s as usize,
                }),
            })
            .folded();
        if let Some(m) = missing {
            return Err(m);
        }
        Ok(Node::from_expr(&bound))
    }

    fn from_expr(e: &Expr<usize>) -> Node {
        match e {
            Expr::Num(x) => Node::Num(*x),
            Expr::Leaf(c) => Node::Col(*c),
            Expr::Call1(f, a) => {
                if let Expr::Leaf(c) = &**a
                    && let Some(d) = derived(*c, *f)
                {
                    return Node::Col(d);
                }
                Node::Call1(*f, Box::new(Node::from_expr(a)))
            }
            Expr::Call2(f, a, b) => Node::Call2(
                *f,
                Box::new(Node::from_expr(a)),
                Box::new(Node::from_expr(b)),
            ),
        }
    }

    /// The columns this formula reads.
    pub(crate) fn columns(&self, used: &mut [bool; ALL_COLUMNS]) {
        match self {
            Node::Num(_) => {}
            Node::Col(c) => {
                if let Some(u) = used.get_mut(*c) {
                    *u = true;
                }
            }
            Node::Call1(_, a) => a.columns(used),
            Node::Call2(_, a, b) => {
                a.columns(used);
                b.columns(used);
            }
        }
    }

    /// Evaluates over a block: `out[j]` for row j of `cols`. `pool` lends scratch buffers.
    pub(crate) fn eval(&self, cols: &[Vec<f64>], out: &mut [f64], pool: &mut Vec<Vec<f64>>) {
        match self {
            Node::Num(x) => out.fill(*x),
            Node::Col(c) => out.copy_from_slice(&cols[*c][..out.len()]),
            Node::Call1(f, a) => {
                a.eval(cols, out, pool);
                map1(*f, out);
            }
            Node::Call2(f, a, b) => {
                a.eval(cols, out, pool);
                match &**b {
                    Node::Num(y) => map2(*f, out, |_| *y),
                    Node::Col(c) => {
                        let col = &cols[*c];
                        map2(*f, out, |j| col[j]);
                    }
                    b => {
                        let mut tmp = pool.pop().unwrap_or_default();
                        tmp.resize(out.len(), 0.0);
                        b.eval(cols, &mut tmp, pool);
                        map2(*f, out, |j| tmp[j]);
                        pool.push(tmp);
                    }
                }
            }
        }
    }
}

/// `out[j] = f(out[j])`, the function chosen once for the block (a loop per function, so
/// that each one compiles to its own tight loop).
fn map1(f: Fun1, out: &mut [f64]) {
    macro_rules! each {
        ($g:expr) => {
            out.iter_mut().for_each(|x| *x = $g(*x))
        };
    }
    match f {
        Fun1::Neg => each!(|x: f64| -x),
        Fun1::Abs => each!(f64::abs),
        Fun1::Sqrt => each!(f64::sqrt),
        f => each!(|x| f.apply(x)),
    }
}

/// `out[j] = f(out[j], y(j))`, the function chosen once for the block.
fn map2(f: Fun2, out: &mut [f64], y: impl Fn(usize) -> f64) {
    macro_rules! each {
        ($g:expr) => {
            out.iter_mut()
                .enumerate()
                .for_each(|(j, x)| *x = $g(*x, y(j)))
        };
    }
    match f {
        Fun2::Add => each!(|a, b| a + b),
        Fun2::Sub => each!(|a, b| a - b),
        Fun2::Mul => each!(|a, b| a * b),
        Fun2::Div => each!(|a, b| a / b),
        f => each!(|a, b| f.apply(a, b)),
    }
}

/// One term bound to a run.
#[derive(Debug)]
pub(crate) struct Bound {
    /// 1σ, or the mean of a bias term.
    pub(crate) sigma: f64,
    pub(crate) random: bool,
    /// A bias term: summed as a systematic one, adding no covariance.
    pub(crate) bias: bool,
    pub(crate) position_direct: bool,
    pub(crate) weights: [Node; 3],
    pub(crate) singular: Option<[Node; 3]>,
    /// A gyro model's term: the angles at which it has no value ([`crate::Term::poles`]).
    pub(crate) poles: Vec<Node>,
}

/// The field names of a term's weights, for messages.
pub(crate) const WEIGHT_FIELDS: [&str; 3] = ["depth", "inclination", "azimuth"];

/// One block of stations' weights: `w[t][f]` for term t, field f (0..3 the depth,
/// inclination and azimuth weights, 3..6 the singular forms), and the columns and scratch
/// buffers they were evaluated from.
pub(crate) struct BlockWeights {
    pub(crate) cols: Vec<Vec<f64>>,
    pub(crate) w: Vec<[Vec<f64>; 6]>,
    pub(crate) pool: Vec<Vec<f64>>,
}

impl BlockWeights {
    /// Room for `terms` terms' weights and `given` given columns. The columns grow to the
    /// rows evaluated (at most a block): zeroing a whole block per term up front cost a
    /// clearance of 10 short wells 87 % of its instructions (three blocks of 6 × 2,048
    /// weights per term per propagation, for wells of 80 stations).
    pub(crate) fn new(terms: usize, given: usize) -> Self {
        Self {
            cols: (0..ALL_COLUMNS + given).map(|_| Vec::new()).collect(),
            w: (0..terms)
                .map(|_| std::array::from_fn(|_| Vec::new()))
                .collect(),
            pool: Vec::new(),
        }
    }

    /// The most rows any of its columns (weights, inputs, scratch) holds room for.
    pub(crate) fn rows_held(&self) -> usize {
        self.w
            .iter()
            .flatten()
            .chain(&self.cols)
            .chain(&self.pool)
            .map(Vec::capacity)
            .max()
            .unwrap_or(0)
    }

    /// Whether this block has the shape of [`BlockWeights::new`]`(terms, given)`.
    pub(crate) fn fits(&self, terms: usize, given: usize) -> bool {
        self.w.len() == terms && self.cols.len() == ALL_COLUMNS + given
    }

    #[allow(clippy::too_many_arguments)] // the block, and what it is evaluated from
    pub(crate) fn evaluate(
        &mut self,
        bound: &[Bound],
        given: &[Vec<f64>],
        used: &[bool; ALL_COLUMNS],
        survey: &Survey<'_>,
        field: &Field,
        start: usize,
        end: usize,
    ) {
        fill_columns(&mut self.cols, survey, field, start, end);
        for (col, given) in self.cols[ALL_COLUMNS..].iter_mut().zip(given) {
            col.clear();
            col.extend_from_slice(&given[start..end]);
        }
        self.weights(bound, used, end - start);
    }

    /// The weights of the rows now in the columns.
    pub(crate) fn weights(&mut self, bound: &[Bound], used: &[bool; ALL_COLUMNS], len: usize) {
        for (d, _) in used.iter().enumerate().skip(COLUMNS).filter(|(_, u)| **u) {
            let (base, f) = ((d - COLUMNS) / 3, (d - COLUMNS) % 3);
            let (head, tail) = self.cols.split_at_mut(COLUMNS);
            let out = &mut tail[d - COLUMNS];
            out.clear();
            match f {
                0 => out.extend(head[base].iter().map(|x| x.sin())),
                1 => out.extend(head[base].iter().map(|x| x.cos())),
                _ => out.extend(head[base].iter().map(|x| x.tan())),
            }
        }
        let cols = &self.cols;
        if len < PARALLEL_ROWS {
            for (b, w) in bound.iter().zip(self.w.iter_mut()) {
                term_weights(b, w, cols, len, &mut self.pool);
            }
            return;
        }
        // A long well's next block is evaluated while the walk propagates this one: split
        // over the terms, the walk's thread takes its share once its own block is done.
        bound
            .par_iter()
            .zip(self.w.par_iter_mut())
            .with_min_len(TERMS_PER_TASK)
            .for_each_init(Vec::new, |pool, (b, w)| term_weights(b, w, cols, len, pool));
    }
}

/// Rows of a block from which its terms' weights are evaluated in parallel.
const PARALLEL_ROWS: usize = 512;

/// Terms evaluated by one task of a block's weights.
const TERMS_PER_TASK: usize = 4;

/// One term's weights (and singular forms) over the `len` rows of `cols`.
fn term_weights(
    b: &Bound,
    w: &mut [Vec<f64>; 6],
    cols: &[Vec<f64>],
    len: usize,
    pool: &mut Vec<Vec<f64>>,
) {
    for column in w.iter_mut() {
        if column.len() < len {
            column.resize(len, 0.0);
        }
    }
    let (weights, singular) = w.split_at_mut(3);
    for (node, out) in b.weights.iter().zip(weights) {
        node.eval(cols, &mut out[..len], pool);
    }
    if let Some(s) = &b.singular {
        for (node, out) in s.iter().zip(singular) {
            node.eval(cols, &mut out[..len], pool);
        }
    }
}

pub(crate) fn bind(model: &ErrorModel, field: &Field) -> Result<Vec<Bound>, UncertaintyError> {
    model
        .terms
        .iter()
        .map(|t| {
            let missing = |what| UncertaintyError::MissingRunValue {
                model: model.id.clone(),
                what,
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
            let poles = t
                .poles
                .iter()
                .map(|p| Node::bind(p, field, false).map_err(missing))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(Bound {
                poles,
                sigma: t.magnitude,
                random: t.propagation == Propagation::Random,
                bias: t.propagation == Propagation::Bias,
                position_direct: pd,
                weights,
                singular,
            })
        })
        .collect()
}

/// One row of the columns: a station at (md, inc, azi, tvd, toolface) whose previous
/// station is `prev` (md, inc, azi).
fn push_row(cols: &mut [Vec<f64>], field: &Field, here: [f64; 5], prev: [f64; 3]) {
    let [md, inc, azi, tvd, tf] = here;
    cols[StationVar::Tf as usize].push(tf);
    let azt = wrap_tau(azi + field.convergence);
    let azt_prev = wrap_tau(prev[2] + field.convergence);
    cols[StationVar::Inc as usize].push(inc);
    cols[INC_NEAR_VERTICAL].push(if inc < field.vertical_inc_limit {
        POSITION_DIRECT_VERTICAL_INC
    } else {
        inc
    });
    cols[StationVar::AzT as usize].push(azt);
    cols[StationVar::AzM as usize].push(wrap_tau(azt - field.declination));
    cols[StationVar::Az as usize].push(azi);
    cols[StationVar::Md as usize].push(md);
    cols[StationVar::Tvd as usize].push(tvd);
    cols[StationVar::MdPrev as usize].push(prev[0]);
    cols[StationVar::IncPrev as usize].push(prev[1]);
    // From a vertical station the azimuth did not change: its azimuth is arbitrary.
    let turn = if prev[1] < field.vertical_inc_limit {
        0.0
    } else {
        wrap_pi_upper(azt - azt_prev)
    };
    cols[StationVar::AzPrev as usize].push(azt - turn);
}

pub(crate) fn fill_columns(
    cols: &mut [Vec<f64>],
    s: &Survey<'_>,
    field: &Field,
    start: usize,
    end: usize,
) {
    for c in cols.iter_mut().take(COLUMNS) {
        c.clear();
    }
    for k in start..end {
        let tf = s.toolface.map_or(0.0, |t| t[k]);
        push_row(
            cols,
            field,
            [s.md[k], s.inc[k], s.azi[k], s.tvd[k], tf],
            station_above(s, k),
        );
    }
}

/// The station above row `k` (md, inc, azi). The tie-in has none: its weights (used for
/// its own error, TieOn) are those of a station whose leg above is as long as the first
/// leg below, in its own direction.
fn station_above(s: &Survey<'_>, k: usize) -> [f64; 3] {
    match k {
        0 => {
            let leg = s.md.get(1).map_or(0.0, |m| m - s.md[0]);
            [s.md[0] - leg, s.inc[0], s.azi[0]]
        }
        _ => [s.md[k - 1], s.inc[k - 1], s.azi[k - 1]],
    }
}

/// Every term's six weights at station `k` of `s` evaluated at inclination `inc` instead
/// of its own, with the noise reduction factor `nrf`: a gyro initialisation's held terms
/// (docs/model.md#gyro-survey-modes), through the same binding and columns as any station.
pub(crate) fn weights_at_station(
    model: &ErrorModel,
    field: &Field,
    s: &Survey<'_>,
    (k, inc): (usize, f64),
    nrf: f64,
) -> Result<Vec<[f64; 6]>, UncertaintyError> {
    let with_nrf = |e: &Expr<Var>| {
        e.map_leaves(&mut |v| match v {
            Var::Run(RunVar::NoiseReduction) => Expr::Num(nrf),
            v => Expr::Leaf(*v),
        })
    };
    let mut at_init = model.clone();
    for t in &mut at_init.terms {
        let w = &mut t.weights;
        w.depth = with_nrf(&w.depth);
        w.inclination = with_nrf(&w.inclination);
        w.azimuth = with_nrf(&w.azimuth);
        if let Some(singular) = &mut w.singular {
            for e in singular.iter_mut() {
                *e = with_nrf(e);
            }
        }
    }
    let bound = bind(&at_init, field)?;
    let used = crate::propagate::used_columns(&bound);
    let mut block = BlockWeights::new(bound.len(), 0);
    let tf = s.toolface.map_or(0.0, |t| t[k]);
    push_row(
        &mut block.cols,
        field,
        [s.md[k], inc, s.azi[k], s.tvd[k], tf],
        station_above(s, k),
    );
    block.weights(&bound, &used, 1);
    Ok(block
        .w
        .iter()
        .map(|w| std::array::from_fn(|f| w[f][0]))
        .collect())
}

/// How far along its interval `v` lies, by MD (0 in an interval of no length).
fn fraction_along(s: &Survey<'_>, v: &Virtual) -> f64 {
    let k = v.interval;
    let span = s.md[k + 1] - s.md[k];
    if span > 0.0 {
        (v.md - s.md[k]) / span
    } else {
        0.0
    }
}

/// The survey's toolface at `v`: the shorter way round between its interval's two.
pub(crate) fn toolface_at(s: &Survey<'_>, v: &Virtual) -> Option<f64> {
    let k = v.interval;
    s.toolface
        .map(|t| t[k] + fraction_along(s, v) * wrap_pi_upper(t[k + 1] - t[k]))
}

/// The columns of points between stations: each one's previous station is the one that
/// starts its interval.
pub(crate) fn fill_virtual_columns(
    cols: &mut [Vec<f64>],
    s: &Survey<'_>,
    field: &Field,
    given: &[Vec<f64>],
    points: &[Virtual],
) {
    for c in cols.iter_mut().take(COLUMNS) {
        c.clear();
    }
    // Given columns at a point: linear in MD between the interval's stations.
    for (col, given) in cols[ALL_COLUMNS..].iter_mut().zip(given) {
        col.clear();
        col.extend(points.iter().map(|v| {
            let k = v.interval;
            given[k] + fraction_along(s, v) * (given[k + 1] - given[k])
        }));
    }
    for v in points {
        let k = v.interval;
        let tf = toolface_at(s, v).unwrap_or(0.0);
        push_row(
            cols,
            field,
            [v.md, v.inc, v.azi, v.tvd, tf],
            [s.md[k], s.inc[k], s.azi[k]],
        );
    }
}
