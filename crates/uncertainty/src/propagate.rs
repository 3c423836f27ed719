//! The propagation of an error model along a survey (docs/model.md#position-uncertainty;
//! SPE 67616 Appendix A).
//!
//! Each term's weighting functions are bound to the run's reference field (constants folded)
//! and evaluated a block of stations at a time (`weights`): the hot loop here is the
//! propagation, which only reads the weights. Blocks keep memory bounded: a million stations
//! need the output and a few blocks of weights, never terms × stations.

use crate::UncertaintyError;
use crate::covariance::{Covariance, SixTerms, add_to, outer, to_matrix};
use crate::field::{DepthAt, Field, TieOn};
use crate::gyro_weights::GyroWeights;
use crate::model::ErrorModel;
use crate::survey::{Survey, Virtual};
use crate::weights::{
    ALL_COLUMNS, BLOCK, BlockWeights, Bound, POSITION_DIRECT_VERTICAL_INC, WEIGHT_FIELDS, bind,
    fill_virtual_columns,
};

/// A callback given each term's covariance at each station.
pub type PerSource<'a> = &'a mut (dyn FnMut(usize, usize, &Covariance) + Send);

/// The running state of one term along the well.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Running {
    /// Random: Σ e eᵀ over the stations above. A systematic term restarted at a leg
    /// boundary (`closed`) keeps here Σ s sᵀ of the sums s of its closed legs.
    pub(crate) random_sum: SixTerms,
    /// Systematic, per well, global: Σ e over the stations above (in this leg).
    pub(crate) systematic_sum: [f64; 3],
    /// The tie-in station's own error when it is carried uncorrelated ([`TieOn`]).
    pub(crate) tie: SixTerms,
    /// A systematic term restarted at a leg boundary: `random_sum` holds its closed legs.
    pub(crate) closed: bool,
}

impl Running {
    /// A station's error vectors `e*` (the station as the last) and `e` (on both legs)
    /// taken into the term's sums: the term's contribution at the station, and the sums
    /// moved past it (SPE 67616 Appendix A). `random` as the term propagates there; `tie`
    /// adds the tie-in's own error carried uncorrelated ([`TieOn::Uncorrelated`]).
    #[inline(always)]
    pub(crate) fn step(
        &mut self,
        random: bool,
        (e_star, e): ([f64; 3], [f64; 3]),
        tie: bool,
    ) -> SixTerms {
        let mut c = if random {
            let mut c = outer(&e_star);
            add_to(&mut c, &self.random_sum);
            add_to(&mut self.random_sum, &outer(&e));
            c
        } else {
            let s: [f64; 3] = std::array::from_fn(|i| self.systematic_sum[i] + e_star[i]);
            for (sum, x) in self.systematic_sum.iter_mut().zip(e) {
                *sum += x;
            }
            let mut c = outer(&s);
            if self.closed {
                add_to(&mut c, &self.random_sum);
            }
            c
        };
        if tie {
            add_to(&mut c, &self.tie);
        }
        c
    }

    /// The term's covariance at a point that adds no error of its own (a station of a leg
    /// whose model does not have the term).
    pub(crate) fn carried(&self, random: bool) -> SixTerms {
        let mut c = self.tie;
        if random || self.closed {
            add_to(&mut c, &self.random_sum);
        }
        if !random {
            add_to(&mut c, &outer(&self.systematic_sum));
        }
        c
    }

    /// Restarts a systematic sum: what it summed becomes independent of what follows.
    pub(crate) fn restart(&mut self) {
        let closed = outer(&self.systematic_sum);
        add_to(&mut self.random_sum, &closed);
        self.systematic_sum = [0.0; 3];
        self.closed = true;
    }
}

/// Evaluates `model` on `survey`: the NEV covariance at every station. `per_source`, when
/// given, is called for every station and term with that term's contribution (the ISCWSA
/// diagnostics' per-source covariance).
///
/// The weights of the next block of stations are evaluated on another thread while this
/// block is propagated (the propagation runs down the well, one station after another).
pub fn propagate(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    per_source: Option<PerSource<'_>>,
) -> Result<Vec<Covariance>, UncertaintyError> {
    propagate_with(model, field, survey, per_source, &[]).map(|(stations, _)| stations)
}

/// [`propagate`], and the covariance at each of `points` between the stations (in the
/// order given).
pub fn propagate_with(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    per_source: Option<PerSource<'_>>,
    points: &[Virtual],
) -> Result<(Vec<Covariance>, Vec<Covariance>), UncertaintyError> {
    walk_down(model, field, survey, per_source, points, false, false).map(|w| (w.0, w.1))
}

/// [`propagate`] (which refuses a model with bias terms, as every walk that applies no bias
/// does), and the survey bias at every station: the sum of the model's bias terms
/// (SPE 67616 Eqs. ), north, east and vertical in metres, from the survey to the
/// most likely position. Zero at every station for a model without bias terms.
pub fn propagate_biased(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    per_source: Option<PerSource<'_>>,
) -> Result<(Vec<Covariance>, Vec<[f64; 3]>), UncertaintyError> {
    walk_down(model, field, survey, per_source, &[], false, true).map(|w| (w.0, w.3))
}

/// [`propagate_with`], keeping what later points need ([`Kept`]) when `keep` is set: every
/// station's state on a short well, every few stations' on a long one (at most
/// [`KEEP_LIMIT`] states in all); `None` under a gyro model with continuous ranges (its
/// points are walked again).
#[allow(clippy::type_complexity)] // the three results of one walk
pub fn propagate_kept(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    per_source: Option<PerSource<'_>>,
    points: &[Virtual],
    keep: bool,
) -> Result<(Vec<Covariance>, Vec<Covariance>, Option<Kept>), UncertaintyError> {
    walk_down(model, field, survey, per_source, points, keep, false).map(|w| (w.0, w.1, w.2))
}

/// Stations × terms kept at most by [`propagate_kept`] (176 bytes each: 23 MB). A longer
/// well keeps a checkpoint every few stations instead, and a point walks on from the one
/// above it.
pub const KEEP_LIMIT: usize = 1 << 17;

/// What a point between stations needs from the walk down the well, kept per station:
/// each term's running sums as they stood when the walk reached the station (before the
/// station's own errors) and the station's weights. [`Kept::points`] evaluates points
/// from them without walking the well again, with the same arithmetic as the walk: the
/// covariances are bit for bit those of [`propagate_with`].
#[derive(Debug)]
pub struct Kept {
    bound: Vec<Bound>,
    used: [bool; ALL_COLUMNS],
    surface_allowance: bool,
    stations: usize,
    /// Stations between checkpoints: 1 keeps every station (and its weights).
    stride: usize,
    /// The model's id, and whether its terms read the toolface.
    model_id: String,
    reads_toolface: bool,
    /// `running[(k / stride) * terms + t]`: term t at station k, for every k a multiple of
    /// the stride.
    running: Vec<Running>,
    /// With a stride of 1, `weights[k * terms + t]`: term t's weights at station k.
    weights: Vec<[f64; 6]>,
}

impl Kept {
    /// The covariance at each of `points` (in the order given), of the same model, field
    /// and survey as the walk that kept this.
    pub fn points(
        &self,
        model: &ErrorModel,
        field: &Field,
        survey: &Survey<'_>,
        points: &[Virtual],
    ) -> Result<Vec<Covariance>, UncertaintyError> {
        if survey.md.len() != self.stations || model.terms.len() != self.bound.len() {
            return Err(UncertaintyError::Lengths);
        }
        let known = (model.id == self.model_id).then_some(self.reads_toolface);
        check_with(model, field, survey, points, known)?;
        let mut at_points = vec![Covariance::default(); points.len()];
        if self.stations < 2 || points.is_empty() {
            return Ok(at_points);
        }
        let terms = self.bound.len();
        if self.stride > 1 {
            return self.points_from_checkpoints(model, field, survey, points);
        }
        let (order, sorted, point_weights) =
            point_weights(&self.bound, &self.used, model, field, survey, points);
        let mut walk = self.walk(
            (model, field, survey),
            &sorted,
            &point_weights,
            vec![Running::default(); terms],
        );
        while let Some(v) = sorted.get(walk.next_point) {
            let k = v.interval;
            let at = k * terms..(k + 1) * terms;
            walk.running.copy_from_slice(&self.running[at.clone()]);
            let weights = &self.weights[at];
            walk.points_in(k, &|t| weights[t])?;
        }
        for (j, &i) in order.iter().enumerate() {
            at_points[i] = walk.at_points[j];
        }
        drop(walk);
        give_back(point_weights);
        Ok(at_points)
    }
}

impl Kept {
    /// A walk over this kept model's terms, from the running sums `running`, for `points`
    /// (in interval order) and their weights.
    fn walk<'a>(
        &'a self,
        (model, field, survey): (&'a ErrorModel, &'a Field, &'a Survey<'a>),
        points: &'a [Virtual],
        point_weights: &'a BlockWeights,
        running: Vec<Running>,
    ) -> Walk<'a> {
        Walk {
            model,
            bound: &self.bound,
            survey,
            field,
            surface_allowance: self.surface_allowance,
            running,
            carried: None,
            points,
            point_weights,
            next_point: 0,
            at_points: vec![Covariance::default(); points.len()],
            kept: None,
            bias: None,
        }
    }

    /// [`Kept::points`] from checkpoints: the points of each interval from a walk that
    /// starts at the checkpoint above it, with the arithmetic of the whole walk (the same
    /// covariances, bit for bit).
    fn points_from_checkpoints(
        &self,
        model: &ErrorModel,
        field: &Field,
        survey: &Survey<'_>,
        points: &[Virtual],
    ) -> Result<Vec<Covariance>, UncertaintyError> {
        let terms = self.bound.len();
        let mut order: Vec<usize> = (0..points.len()).collect();
        order.sort_by_key(|&i| points[i].interval);
        let mut at_points = vec![Covariance::default(); points.len()];
        // The covariances of the stations walked again: from a checkpoint to the point's
        // interval, at most a stride of them.
        let mut scratch = vec![Covariance::default(); self.stride];
        let mut from = 0;
        while from < order.len() {
            let k = points[order[from]].interval;
            let to = from
                + order[from..]
                    .iter()
                    .take_while(|&&i| points[i].interval == k)
                    .count();
            let group: Vec<Virtual> = order[from..to].iter().map(|&i| points[i]).collect();
            let (_, sorted, point_weights) =
                point_weights(&self.bound, &self.used, model, field, survey, &group);
            let c = k - k % self.stride;
            let at = (c / self.stride) * terms..(c / self.stride + 1) * terms;
            let mut walk = self.walk(
                (model, field, survey),
                &sorted,
                &point_weights,
                self.running[at].to_vec(),
            );
            walk.rows(&self.used, c..k + 1, &mut scratch[..k + 1 - c], &mut None)?;
            for (j, &i) in order[from..to].iter().enumerate() {
                at_points[i] = walk.at_points[j];
            }
            drop(walk);
            give_back(point_weights);
            from = to;
        }
        Ok(at_points)
    }
}

/// The points in interval order (with where each came from) and their weights, in a
/// scratch block of this thread's ([`SCRATCH`]): give it back with [`give_back`].
pub(crate) fn point_weights(
    bound: &[Bound],
    used: &[bool; ALL_COLUMNS],
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    points: &[Virtual],
) -> (Vec<usize>, Vec<Virtual>, BlockWeights) {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by_key(|&i| points[i].interval);
    let sorted: Vec<Virtual> = order.iter().map(|&i| points[i]).collect();
    let mut weights = scratch_block(bound.len(), model.given.len());
    fill_virtual_columns(&mut weights.cols, survey, field, &model.given, &sorted);
    weights.weights(bound, used, sorted.len());
    (order, sorted, weights)
}

thread_local! {
    /// Blocks of weights kept between walks on this thread: the search between stations
    /// asks for a few points at a time, round after round, and a field scan walks one short
    /// well after another; allocating a block's 6 columns per term each time was a third
    /// of the points' cost, and the walk's own two blocks 12 % of a scan of 10 wells.
    static SCRATCH: std::cell::RefCell<Vec<BlockWeights>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Blocks kept per thread: a walk's two (the block walked and the next) and its points'.
const SCRATCH_BLOCKS: usize = 3;

/// Rows of the largest block kept: a long walk's blocks (2,048 rows, 3 MB under a model
/// of 35 terms) cost little to allocate beside their work, and are not held after it.
const SCRATCH_ROWS: usize = 512;

/// A block of weights of the shape of `BlockWeights::new(terms, given)`, from this
/// thread's [`SCRATCH`] when it has one: give it back with [`give_back`].
pub(crate) fn scratch_block(terms: usize, given: usize) -> BlockWeights {
    SCRATCH
        .with(|s| {
            let mut s = s.borrow_mut();
            let i = s.iter().position(|w| w.fits(terms, given))?;
            Some(s.swap_remove(i))
        })
        .unwrap_or_else(|| BlockWeights::new(terms, given))
}

/// Returns a block of weights to this thread's [`SCRATCH`] (a small one, while it has
/// room).
pub(crate) fn give_back(weights: BlockWeights) {
    if weights.rows_held() > SCRATCH_ROWS {
        return;
    }
    SCRATCH.with(|s| {
        let mut s = s.borrow_mut();
        if s.len() < SCRATCH_BLOCKS {
            s.push(weights);
        }
    });
}

/// The survey, field and points a walk can take: lengths that agree, a finite field, MDs
/// that increase, points inside the survey.
pub(crate) fn check(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    points: &[Virtual],
) -> Result<(), UncertaintyError> {
    check_with(model, field, survey, points, None)
}

/// [`check`], told whether the model's terms read the toolface when that is known (a kept
/// walk knows it: asking the terms again was 4 % of a short field scan).
fn check_with(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    points: &[Virtual],
    reads_toolface: Option<bool>,
) -> Result<(), UncertaintyError> {
    let n = survey.md.len();
    if survey.inc.len() != n || survey.azi.len() != n || survey.tvd.len() != n {
        return Err(UncertaintyError::Lengths);
    }
    match survey.toolface {
        Some(tf) if tf.len() != n => return Err(UncertaintyError::Lengths),
        Some(tf) => {
            if let Some(row) = tf.iter().position(|t| !t.is_finite()) {
                return Err(UncertaintyError::Toolface { row });
            }
        }
        None if reads_toolface != Some(false) => {
            let terms = model.terms_using(crate::StationVar::Tf);
            if !terms.is_empty() {
                return Err(UncertaintyError::NoToolface {
                    model: model.id.clone(),
                    terms,
                });
            }
        }
        None => {}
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
        // Also a NaN fails: it does not increase.
        if survey.md[k]
            .partial_cmp(&survey.md[k - 1])
            .is_none_or(|o| o.is_lt())
        {
            return Err(UncertaintyError::MdNotIncreasing {
                row: k,
                md: survey.md[k],
            });
        }
    }
    for v in points {
        let inside = v.interval + 1 < n
            && v.md >= survey.md[v.interval]
            && v.md <= survey.md[v.interval + 1]
            && v.inc.is_finite()
            && v.azi.is_finite()
            && v.tvd.is_finite();
        if !inside {
            return Err(UncertaintyError::PointOutside { md: v.md });
        }
    }
    if model.given.iter().any(|c| c.len() != n) {
        return Err(UncertaintyError::Lengths);
    }
    Ok(())
}

/// What one walk down the well gives: the covariances at the stations and the points, what
/// later points need ([`Kept`]), and the bias at the stations (when asked).
type Walked = (
    Vec<Covariance>,
    Vec<Covariance>,
    Option<Kept>,
    Vec<[f64; 3]>,
);

/// The walk down the well, keeping [`Kept`] when asked and short enough, and summing the
/// bias terms when `bias`.
fn walk_down(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    mut per_source: Option<PerSource<'_>>,
    points: &[Virtual],
    keep: bool,
    bias: bool,
) -> Result<Walked, UncertaintyError> {
    let n = survey.md.len();
    check(model, field, survey, points)?;
    if !bias {
        refuse_bias(model)?;
    }
    if !points.is_empty() && GyroWeights::has_continuous(model) {
        // The points of a gyro model with continuous ranges, each as the last station of
        // the survey cut there (its terms accumulate along the stations above).
        let at_points = at_points_as_stations(survey, points, |sub| {
            walk_down(model, field, sub, None, &[], false, false).map(|w| w.0)
        })?;
        let (stations, _, _, biases) =
            walk_down(model, field, survey, per_source, &[], false, bias)?;
        return Ok((stations, at_points, None, biases));
    }
    let keep = keep && !GyroWeights::has_continuous(model);
    let bound = bind(model, field)?;
    let surface_allowance = field
        .first_station_allowance
        .unwrap_or(model.surface_allowance)
        && survey.md.first() == Some(&0.0);
    let mut out = vec![Covariance::default(); n];
    let mut at_points = vec![Covariance::default(); points.len()];
    if n < 2 {
        return Ok((out, at_points, None, vec![[0.0; 3]; n]));
    }
    let used = used_columns(&bound);
    let (order, sorted, point_weights) = point_weights(&bound, &used, model, field, survey, points);
    // Every station's state when the well is short enough, else every stride-th's.
    let stride = n.saturating_mul(bound.len()).div_ceil(KEEP_LIMIT).max(1);
    let mut walk = Walk {
        model,
        bound: &bound,
        survey,
        field,
        surface_allowance,
        running: vec![Running::default(); bound.len()],
        carried: None,
        points: &sorted,
        point_weights: &point_weights,
        next_point: 0,
        at_points: vec![Covariance::default(); sorted.len()],
        kept: keep.then(|| {
            (
                Vec::with_capacity(n.div_ceil(stride) * bound.len()),
                Vec::with_capacity(if stride == 1 { n * bound.len() } else { 0 }),
                stride,
            )
        }),
        bias: bias.then(|| vec![[0.0; 3]; n]),
    };
    walk.rows(&used, 0..n, &mut out, &mut per_source)?;
    for (j, &i) in order.iter().enumerate() {
        at_points[i] = walk.at_points[j];
    }
    let kept = walk.kept.take();
    let biases = walk.bias.take().unwrap_or_default();
    drop(walk); // its borrow of `bound`
    give_back(point_weights);
    let kept = kept.map(|(running, weights, stride)| Kept {
        bound,
        used,
        surface_allowance,
        stations: n,
        stride,
        model_id: model.id.clone(),
        reads_toolface: !model.terms_using(crate::StationVar::Tf).is_empty(),
        running,
        weights,
    });
    Ok((out, at_points, kept, biases))
}

/// A model with bias terms is refused where its bias is not applied.
pub(crate) fn refuse_bias(model: &ErrorModel) -> Result<(), UncertaintyError> {
    let terms = model.bias_terms();
    if terms.is_empty() {
        return Ok(());
    }
    Err(UncertaintyError::BiasNotApplied {
        model: model.id.clone(),
        terms,
    })
}

/// The covariance at each of `points` evaluated as the last station of the survey cut
/// there: the stations down to the point's interval, then the point (docs/model.md#gyro-survey-modes).
/// `walk` gives the covariances of a survey. For the models whose terms at a point depend
/// on how the run came there (the gyro models with continuous ranges: an initialisation can
/// happen at the point, the accumulated terms carry on from the station above).
pub(crate) fn at_points_as_stations<T: Send>(
    survey: &Survey<'_>,
    points: &[Virtual],
    walk: impl Fn(&Survey<'_>) -> Result<Vec<T>, UncertaintyError> + Sync,
) -> Result<Vec<T>, UncertaintyError> {
    use rayon::prelude::*;
    points
        .par_iter()
        .map(|v| {
            let k = v.interval;
            let cut = |column: &[f64], at: f64| -> Vec<f64> {
                column[..=k].iter().copied().chain([at]).collect()
            };
            let md = cut(survey.md, v.md);
            let inc = cut(survey.inc, v.inc);
            let azi = cut(survey.azi, v.azi);
            let tvd = cut(survey.tvd, v.tvd);
            let toolface = survey
                .toolface
                .zip(crate::weights::toolface_at(survey, v))
                .map(|(t, at)| cut(t, at));
            let sub = Survey {
                md: &md,
                inc: &inc,
                azi: &azi,
                tvd: &tvd,
                toolface: toolface.as_deref(),
            };
            let mut rows = walk(&sub)?;
            rows.pop().ok_or(UncertaintyError::Lengths)
        })
        .collect()
}

/// The columns the terms' weights read.
pub(crate) fn used_columns(bound: &[Bound]) -> [bool; ALL_COLUMNS] {
    let mut used = [false; ALL_COLUMNS];
    for b in bound {
        // A gyro term's poles are evaluated over the block too (crate::gyro_weights).
        b.weights
            .iter()
            .chain(b.singular.iter().flatten())
            .chain(&b.poles)
            .for_each(|n| n.columns(&mut used));
    }
    used
}

/// The propagation down the well (or one leg of it): the running sums of every term.
pub(crate) struct Walk<'a> {
    pub(crate) model: &'a ErrorModel,
    pub(crate) bound: &'a [Bound],
    pub(crate) survey: &'a Survey<'a>,
    pub(crate) field: &'a Field,
    pub(crate) surface_allowance: bool,
    pub(crate) running: Vec<Running>,
    /// What the terms of other legs, absent from this leg's model, add at every station
    /// of it ([`Running::carried`]); `None` on a survey of one leg.
    pub(crate) carried: Option<SixTerms>,
    /// Points between stations, in interval order, their weights, the next one to do.
    pub(crate) points: &'a [Virtual],
    pub(crate) point_weights: &'a BlockWeights,
    pub(crate) next_point: usize,
    pub(crate) at_points: Vec<Covariance>,
    /// When kept ([`Kept`]): the running sums of every term at every stride-th station
    /// reached so far, the weights too with a stride of 1, and the stride.
    pub(crate) kept: Option<(Vec<Running>, Vec<[f64; 6]>, usize)>,
    /// When asked: the bias terms' sum at every station of the survey.
    pub(crate) bias: Option<Vec<[f64; 3]>>,
}

/// The leg derivatives at a station (SPE 67616 Appendix A): what multiplies a term's
/// weights there.
#[derive(Debug, Clone, Copy)]
struct Levers {
    /// ∂Δr/∂D of the leg that ends here, and of both legs (this and the next).
    a_depth: [f64; 3],
    ab_depth: [f64; 3],
    /// ∂t/∂I and ∂t/∂A here.
    dt_di: [f64; 3],
    dt_da: [f64; 3],
    /// The same at a vertical station, for the position-direct terms (their limit).
    near_vertical: ([f64; 3], [f64; 3]),
    /// Half the lever of the leg that ends here, and of both legs.
    half_arm: f64,
    half_both: f64,
    /// The leg that ends here.
    d_md: f64,
    vertical: bool,
    /// The along-hole direction here, and whether this station's uncertainty is at its
    /// assigned depth ([`DepthAt::Assigned`]: its own depth error then does not count).
    t_here: [f64; 3],
    assigned: bool,
}

/// The along-hole direction at (inc, azi) and its derivatives by inclination and azimuth.
type Direction = ([f64; 3], [f64; 3], [f64; 3]);

fn direction(inc: f64, azi: f64) -> Direction {
    let (si, ci) = inc.sin_cos();
    let (sa, ca) = azi.sin_cos();
    (
        [si * ca, si * sa, ci],
        [ci * ca, ci * sa, -si],
        [-si * sa, si * ca, 0.0],
    )
}

impl Levers {
    /// The tie-in's levers for its own error (domain of [`TieOn`]): its attitude error
    /// over a leg of `leg`, without a depth part, and nothing for the position-direct terms
    /// (no leg of its own).
    fn tie(field: &Field, inc: f64, azi: f64, leg: f64) -> Levers {
        let (_, dt_di, dt_da) = direction(inc, azi);
        Levers {
            a_depth: [0.0; 3],
            ab_depth: [0.0; 3],
            dt_di,
            dt_da,
            near_vertical: (dt_di, dt_da),
            half_arm: 0.5 * leg,
            half_both: 0.5 * leg,
            d_md: 0.0,
            vertical: inc < field.vertical_inc_limit,
            t_here: [0.0; 3],
            assigned: false,
        }
    }

    /// A station at (`md`, `inc`, `azi`) whose leg starts at `prev` (md, inc, azi) and
    /// whose next leg, if any, ends at `next`. `first`: the first station below a tie-in
    /// at the surface, which gets the slot allowance.
    fn new(
        field: &Field,
        prev: [f64; 3],
        here: [f64; 3],
        next: Option<[f64; 3]>,
        first: bool,
    ) -> Levers {
        let next = next.map(|nx| (nx[0], direction(nx[1], nx[2]).0));
        Levers::of_directions(
            field,
            (prev[0], direction(prev[1], prev[2]).0),
            (here, direction(here[1], here[2])),
            next,
            first,
        )
    }

    /// [`Levers::new`] from the directions worked out already: the MD and along-hole
    /// direction of the station above, this station and its direction triple, and the MD
    /// and direction of the next (a block's stations share each direction with their
    /// neighbours: three `sin_cos` pairs per station became one, [`block_levers`]).
    fn of_directions(
        field: &Field,
        (prev_md, t_prev): (f64, [f64; 3]),
        (here, (t_here, dt_di, dt_da)): ([f64; 3], Direction),
        next: Option<(f64, [f64; 3])>,
        first: bool,
    ) -> Levers {
        let d_md = here[0] - prev_md;
        let a_depth: [f64; 3] = std::array::from_fn(|i| 0.5 * (t_prev[i] + t_here[i]));
        let (ab_depth, d_md_next) = match next {
            None => (a_depth, 0.0),
            Some((next_md, t_next)) => (
                std::array::from_fn(|i| 0.5 * (t_prev[i] - t_next[i])),
                next_md - here[0],
            ),
        };
        let vertical = here[1] < field.vertical_inc_limit;
        // The Rev 5 slot allowance (ISCWSA Error Model Definition §4.7.1.1, eq. 32): a
        // survey from the surface gives its first station's attitude error the lever arm
        // of the whole first leg, doubling that leg's ∂Δr/∂I and ∂Δr/∂A.
        let arm = if first { 2.0 * d_md } else { d_md };
        let near_vertical = if vertical {
            let (_, di, da) = direction(POSITION_DIRECT_VERTICAL_INC, here[2]);
            (di, da)
        } else {
            (dt_di, dt_da)
        };
        Levers {
            a_depth,
            ab_depth,
            dt_di,
            dt_da,
            near_vertical,
            half_arm: 0.5 * arm,
            half_both: 0.5 * (arm + d_md_next),
            d_md,
            vertical,
            t_here,
            assigned: field.depth_at == DepthAt::Assigned,
        }
    }
}

/// The levers of stations `from..to` of `survey` (`from` at least 1: the tie-in has its
/// own, [`Levers::tie`]), each station's direction worked out once and shared with its
/// neighbours' levers. The same numbers as [`Levers::new`] station by station.
fn block_levers(
    field: &Field,
    survey: &Survey<'_>,
    surface_allowance: bool,
    from: usize,
    to: usize,
) -> Vec<Levers> {
    let n = survey.md.len();
    // Directions of the stations from..=to (the one after the block too, where there is
    // one) and the one above the block.
    let last = to.min(n - 1);
    let dirs: Vec<Direction> = (from - 1..=last)
        .map(|k| direction(survey.inc[k], survey.azi[k]))
        .collect();
    (from..to)
        .map(|k| {
            let d = k + 1 - from; // this station's index in `dirs`
            let here = [survey.md[k], survey.inc[k], survey.azi[k]];
            let next = (k + 1 < n).then(|| (survey.md[k + 1], dirs[d + 1].0));
            Levers::of_directions(
                field,
                (survey.md[k - 1], dirs[d - 1].0),
                (here, dirs[d]),
                next,
                k == 1 && surface_allowance,
            )
        })
        .collect()
}

/// Which weight of a term failed.
enum Bad {
    Field(usize),
    Singular,
}

/// A term's error vectors at a station: `e*` (this station as the last) and `e` (its
/// effect on both legs). `w` holds the weights (and singular forms) at the station.
#[inline(always)]
fn error_vectors(b: &Bound, w: [f64; 6], l: &Levers) -> Result<([f64; 3], [f64; 3]), Bad> {
    let [wd, wi, wa, ..] = w;
    // On a vertical station the singular forms replace the inclination and azimuth
    // weights (which divide by sin I there).
    let replaced = l.vertical && b.singular.is_some() && !b.position_direct;
    if !wd.is_finite() {
        return Err(Bad::Field(0));
    }
    if !replaced && !wi.is_finite() {
        return Err(Bad::Field(1));
    }
    if !replaced && !wa.is_finite() {
        return Err(Bad::Field(2));
    }
    if b.position_direct {
        let (di, da) = &l.near_vertical;
        let v: [f64; 3] = std::array::from_fn(|i| b.sigma * l.d_md * (wi * di[i] + wa * da[i]));
        return Ok((v, v));
    }
    let turn: [f64; 3] = if replaced {
        let s = [w[3], w[4], w[5]];
        if !s.iter().all(|x| x.is_finite()) {
            return Err(Bad::Singular);
        }
        s
    } else {
        std::array::from_fn(|i| wi * l.dt_di[i] + wa * l.dt_da[i])
    };
    let sd = b.sigma * wd;
    // At an assigned depth the station's own depth error is not along the hole.
    let own_depth = if l.assigned { sd } else { 0.0 };
    let e_star = std::array::from_fn(|i| {
        sd * l.a_depth[i] + b.sigma * l.half_arm * turn[i] - own_depth * l.t_here[i]
    });
    let e = std::array::from_fn(|i| sd * l.ab_depth[i] + b.sigma * l.half_both * turn[i]);
    Ok((e_star, e))
}

impl Walk<'_> {
    /// Walks the stations `rows` into `out` (`out[0]` for the first of `rows`), the weights
    /// of the next block evaluated on another thread while this block is propagated.
    pub(crate) fn rows(
        &mut self,
        used: &[bool; ALL_COLUMNS],
        rows: std::ops::Range<usize>,
        out: &mut [Covariance],
        per_source: &mut Option<PerSource<'_>>,
    ) -> Result<(), UncertaintyError> {
        let (bound, given, survey, field) =
            (self.bound, &self.model.given, self.survey, self.field);
        let mut here = scratch_block(bound.len(), given.len());
        let mut next = scratch_block(bound.len(), given.len());
        let n = rows.end;
        let mut start = rows.start;
        // A gyro model's run: its modes, held terms and accumulators (crate::gyro_weights).
        let gyro = GyroWeights::new(self.model, field, survey, rows.clone())?;
        let mut acc = gyro.as_ref().map(GyroWeights::start);
        let first_end = (start + BLOCK).min(n);
        // The levers of a block walked term by term are worked out beside its weights
        // (the walk's own thread is the longer of the two).
        let by_term = self.by_term(per_source.is_some(), gyro.is_some());
        let surface_allowance = self.surface_allowance;
        let levers_of = move |from: usize, to| {
            if by_term {
                block_levers(field, survey, surface_allowance, from.max(1), to)
            } else {
                Vec::new()
            }
        };
        here.evaluate(bound, given, used, survey, field, start, first_end);
        if let (Some(g), Some(a)) = (&gyro, acc.as_mut()) {
            g.apply(bound, &mut here, survey, start, first_end, a);
        }
        let mut levers = levers_of(start, first_end);
        while start < n {
            let end = (start + BLOCK).min(n);
            let block_rows = &mut out[start - rows.start..end - rows.start];
            if end == n {
                // The last block (a short well's only one): nothing to evaluate beside it.
                self.block(&here, &levers, start, block_rows, per_source, gyro.as_ref())?;
                break;
            }
            let (walked, next_levers) = rayon::join(
                || self.block(&here, &levers, start, block_rows, per_source, gyro.as_ref()),
                || {
                    let next_end = (end + BLOCK).min(n);
                    next.evaluate(bound, given, used, survey, field, end, next_end);
                    if let (Some(g), Some(a)) = (&gyro, acc.as_mut()) {
                        g.apply(bound, &mut next, survey, end, next_end, a);
                    }
                    levers_of(end, next_end)
                },
            );
            walked?;
            std::mem::swap(&mut here, &mut next);
            levers = next_levers;
            start = end;
        }
        give_back(here);
        give_back(next);
        Ok(())
    }

    fn fail(&self, t: usize, bad: Bad, md: f64, row: usize) -> UncertaintyError {
        let term = &self.model.terms[t];
        // A gyro term at or past its pole (docs/model.md#gyro-survey-modes).
        let inc = self.survey.inc.get(row).copied().unwrap_or(f64::NAN);
        if !term.poles.is_empty() && inc >= std::f64::consts::FRAC_PI_2 - 1e-9 {
            return UncertaintyError::GyroPole {
                model: self.model.id.clone(),
                term: term.name.clone(),
                md,
                row,
                inc,
            };
        }
        let (field, formula) = match bad {
            Bad::Field(f) => (WEIGHT_FIELDS[f], term.formulas[f].clone()),
            Bad::Singular => ("singularity", "(singular forms)".to_string()),
        };
        UncertaintyError::NonFinite {
            model: self.model.id.clone(),
            term: term.name.clone(),
            field,
            formula,
            md,
            row,
        }
    }

    fn station(&self, k: usize) -> [f64; 3] {
        [self.survey.md[k], self.survey.inc[k], self.survey.azi[k]]
    }

    /// Whether the walk's blocks go term by term ([`Walk::block_by_term`]): nothing needs
    /// every term's state at each station (no per-source breakdown, kept walk, gyro modes
    /// or bias). A block with points between its stations still goes station by station.
    fn by_term(&self, per_source: bool, gyro: bool) -> bool {
        !per_source && !gyro && self.kept.is_none() && self.bias.is_none()
    }

    /// The levers of station `k` (not the tie-in) between its two legs.
    fn levers_at(&self, k: usize) -> Levers {
        let next = (k + 1 < self.survey.md.len()).then(|| self.station(k + 1));
        Levers::new(
            self.field,
            self.station(k - 1),
            self.station(k),
            next,
            k == 1 && self.surface_allowance,
        )
    }

    /// The covariance at every point of interval `k`, from the running sums before
    /// station `k`'s errors are added. `w_k` are station k's weights.
    fn points_in(
        &mut self,
        k: usize,
        w_k: &dyn Fn(usize) -> [f64; 6],
    ) -> Result<(), UncertaintyError> {
        // The walk reaches each station here once, before the station's own errors.
        if let Some((running, weights, stride)) = self.kept.as_mut()
            && k.is_multiple_of(*stride)
        {
            running.extend_from_slice(&self.running);
            if *stride == 1 {
                weights.extend((0..self.bound.len()).map(w_k));
            }
        }
        while self.next_point < self.points.len() && self.points[self.next_point].interval == k {
            let j = self.next_point;
            let v = self.points[j];
            let here = [v.md, v.inc, v.azi];
            // Station k, with its next leg ending at the point.
            let station_k = (k > 0).then(|| {
                let prev = self.station(k - 1);
                Levers::new(
                    self.field,
                    prev,
                    self.station(k),
                    Some(here),
                    k == 1 && self.surface_allowance,
                )
            });
            let at_v = Levers::new(
                self.field,
                self.station(k),
                here,
                None,
                k == 0 && self.surface_allowance,
            );
            let mut total = [0.0; 6];
            for (t, b) in self.bound.iter().enumerate() {
                if b.bias {
                    continue; // a bias, not an error
                }
                let r = &self.running[t];
                let pw = &self.point_weights.w[t];
                let wv = std::array::from_fn(|f| pw[f][j]);
                let (ev_star, _) =
                    error_vectors(b, wv, &at_v).map_err(|bad| self.fail(t, bad, v.md, k))?;
                let e_k = match &station_k {
                    Some(l) => {
                        error_vectors(b, w_k(t), l)
                            .map_err(|bad| self.fail(t, bad, self.survey.md[k], k))?
                            .1
                    }
                    // The tie-in as a station: its error over the leg to the point.
                    None if self.field.tie_on == TieOn::Station => self
                        .tie_vector(b, w_k(t), v.md - self.survey.md[0])
                        .map_err(|bad| self.fail(t, bad, self.survey.md[0], 0))?,
                    None => [0.0; 3],
                };
                if b.random {
                    let mut c = outer(&ev_star);
                    add_to(&mut c, &r.random_sum);
                    add_to(&mut c, &outer(&e_k));
                    add_to(&mut total, &c);
                } else {
                    let s: [f64; 3] =
                        std::array::from_fn(|i| r.systematic_sum[i] + e_k[i] + ev_star[i]);
                    add_to(&mut total, &outer(&s));
                    if r.closed {
                        add_to(&mut total, &r.random_sum);
                    }
                }
                add_to(&mut total, &r.tie);
            }
            if let Some(carried) = &self.carried {
                add_to(&mut total, carried);
            }
            if !total.iter().all(|x| x.is_finite()) {
                return Err(self.overflow(v.md, k));
            }
            self.at_points[j] = Covariance {
                nev: to_matrix(&total),
            };
            self.next_point += 1;
        }
        Ok(())
    }

    /// The tie-in station's attitude error over a leg of `leg` below it (no depth part:
    /// depth errors are carried from the datum), from its weights `w`.
    fn tie_vector(&self, b: &Bound, w: [f64; 6], leg: f64) -> Result<[f64; 3], Bad> {
        let levers = Levers::tie(self.field, self.survey.inc[0], self.survey.azi[0], leg);
        error_vectors(b, w, &levers).map(|(e_star, _)| e_star)
    }

    /// The tie-in's own error ([`TieOn`]), added once to the running sums.
    fn tie(&mut self, w0: &dyn Fn(usize) -> [f64; 6]) -> Result<(), UncertaintyError> {
        let n = self.survey.md.len();
        if self.field.tie_on == TieOn::Exact || n < 2 {
            return Ok(());
        }
        let leg = self.survey.md[1] - self.survey.md[0];
        for (t, b) in self.bound.iter().enumerate() {
            let e0 = self
                .tie_vector(b, w0(t), leg)
                .map_err(|bad| self.fail(t, bad, self.survey.md[0], 0))?;
            let r = &mut self.running[t];
            match self.field.tie_on {
                TieOn::Station if b.random => add_to(&mut r.random_sum, &outer(&e0)),
                TieOn::Station => {
                    for (sum, x) in r.systematic_sum.iter_mut().zip(e0) {
                        *sum += x;
                    }
                }
                TieOn::Uncorrelated => r.tie = outer(&e0),
                TieOn::Exact => {}
            }
        }
        Ok(())
    }

    /// The stations `start..start + rows.len()`, from their block's weights: term by term
    /// where nothing needs the terms' states station by station, else station by station.
    fn block(
        &mut self,
        weights: &BlockWeights,
        levers: &[Levers],
        start: usize,
        rows: &mut [Covariance],
        per_source: &mut Option<PerSource<'_>>,
        gyro: Option<&GyroWeights>,
    ) -> Result<(), UncertaintyError> {
        let no_points = self
            .points
            .get(self.next_point)
            .is_none_or(|v| v.interval >= start + rows.len());
        let plain = self.by_term(per_source.is_some(), gyro.is_some()) && no_points;
        if !plain || rows.len() < 2 {
            return self.block_by_station(weights, start, rows, per_source, gyro);
        }
        // The tie-in station as always; the rest term by term.
        let before = self.running.clone();
        let first = usize::from(start == 0);
        if first == 1 {
            self.block_by_station(weights, 0, &mut rows[..1], per_source, None)?;
        }
        if self.block_by_term(weights, levers, first, rows).is_none() {
            // A weight or a sum that failed: the block walked again station by station,
            // which names the first station and term at fault as it always has.
            self.running = before;
            return self.block_by_station(weights, start, rows, per_source, None);
        }
        Ok(())
    }

    /// The block's stations from `first` on, one term at a time down all of them: each
    /// term's six weight columns and the stations' levers read in order, where station by
    /// station reads 6 columns of every term at each station (210 streams under A001Mc).
    /// Each station's total is still the sum over the terms in their order, so the
    /// covariances are the same bit for bit. `None` where a weight or a total is not finite
    /// (the caller walks the block again to name it). `levers` are the block's stations'
    /// from its `first` on, worked out beside its weights ([`block_levers`]).
    fn block_by_term(
        &mut self,
        weights: &BlockWeights,
        levers: &[Levers],
        first: usize,
        rows: &mut [Covariance],
    ) -> Option<()> {
        if levers.len() != rows.len() - first {
            return None; // not this block's levers: the caller walks it station by station
        }
        let uncorrelated_tie = self.field.tie_on == TieOn::Uncorrelated;
        let mut totals = vec![[0.0; 6]; levers.len()];
        for ((b, w), r) in self
            .bound
            .iter()
            .zip(&weights.w)
            .zip(self.running.iter_mut())
        {
            for (i, (l, total)) in levers.iter().zip(totals.iter_mut()).enumerate() {
                let j = first + i;
                let w_j = [w[0][j], w[1][j], w[2][j], w[3][j], w[4][j], w[5][j]];
                let (e_star, e) = error_vectors(b, w_j, l).ok()?;
                if b.bias {
                    for (sum, x) in r.systematic_sum.iter_mut().zip(e) {
                        *sum += x;
                    }
                    continue;
                }
                add_to(total, &r.step(b.random, (e_star, e), uncorrelated_tie));
            }
        }
        for (row, mut total) in rows[first..].iter_mut().zip(totals) {
            if let Some(carried) = &self.carried {
                add_to(&mut total, carried);
            }
            if !total.iter().all(|x| x.is_finite()) {
                return None;
            }
            *row = Covariance {
                nev: to_matrix(&total),
            };
        }
        Some(())
    }

    /// The stations `start..start + rows.len()`, from their block's weights, one station
    /// at a time (every term at it).
    fn block_by_station(
        &mut self,
        weights: &BlockWeights,
        start: usize,
        rows: &mut [Covariance],
        per_source: &mut Option<PerSource<'_>>,
        gyro: Option<&GyroWeights>,
    ) -> Result<(), UncertaintyError> {
        for (j, row) in rows.iter_mut().enumerate() {
            let k = start + j;
            let w_k = |t: usize| -> [f64; 6] { std::array::from_fn(|f| weights.w[t][f][j]) };
            if k == 0 {
                // Points above the first station see the tie-in's error over their own leg
                // (TieOn::Station); then the tie-in's error over the first leg is added.
                if self.field.tie_on == TieOn::Uncorrelated {
                    self.tie(&w_k)?;
                    self.points_in(0, &w_k)?;
                } else {
                    self.points_in(0, &w_k)?;
                    self.tie(&w_k)?;
                }
                continue;
            }
            self.points_in(k, &w_k)?;
            let l = self.levers_at(k);
            let uncorrelated_tie = self.field.tie_on == TieOn::Uncorrelated;
            let mut total = [0.0; 6];
            for (t, b) in self.bound.iter().enumerate() {
                let (e_star, e) = error_vectors(b, w_k(t), &l)
                    .map_err(|bad| self.fail(t, bad, self.survey.md[k], k))?;
                let r = &mut self.running[t];
                let random = match gyro {
                    Some(g) => {
                        if g.restarts(t, k) {
                            r.restart();
                        }
                        g.random(t, k)
                    }
                    None => b.random,
                };
                if b.bias {
                    let s: [f64; 3] = std::array::from_fn(|i| r.systematic_sum[i] + e_star[i]);
                    for (sum, x) in r.systematic_sum.iter_mut().zip(e) {
                        *sum += x;
                    }
                    if let Some(bias) = self.bias.as_mut() {
                        for (sum, x) in bias[k].iter_mut().zip(s) {
                            *sum += x;
                        }
                    }
                    continue;
                }
                let contribution = r.step(random, (e_star, e), uncorrelated_tie);
                add_to(&mut total, &contribution);
                if let Some(cb) = per_source.as_mut() {
                    cb(
                        k,
                        t,
                        &Covariance {
                            nev: to_matrix(&contribution),
                        },
                    );
                }
            }
            if let Some(carried) = &self.carried {
                add_to(&mut total, carried);
            }
            // A magnitude or weight large enough to overflow is an error naming the term,
            // never an infinite covariance written out (checked once per station; the term
            // is looked for only when the station fails).
            if !total.iter().all(|x| x.is_finite()) {
                return Err(self.overflow(self.survey.md[k], k));
            }
            *row = Covariance {
                nev: to_matrix(&total),
            };
        }
        Ok(())
    }

    /// The error of a covariance that overflowed at a station: the first term whose
    /// running sums did.
    fn overflow(&self, md: f64, row: usize) -> UncertaintyError {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let t = self
            .running
            .iter()
            .position(|r| {
                !(finite(&r.random_sum) && finite(&outer(&r.systematic_sum)) && finite(&r.tie))
            })
            .unwrap_or(0);
        UncertaintyError::NonFiniteCovariance {
            model: self.model.id.clone(),
            term: b_name(self.model, t),
            md,
            row,
        }
    }
}

/// The name of term `t`.
fn b_name(model: &ErrorModel, t: usize) -> String {
    model
        .terms
        .get(t)
        .map_or_else(String::new, |term| term.name.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Term;
    use nalgebra::{Matrix3, Vector3};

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

    /// A term whose weights are given per station propagates exactly as the library term
    /// whose formulas give those values (XYM1: ∂I = |sin I| σ), vertical stations included
    /// (where the given direction change replaces the angle weights).
    #[test]
    fn given_weights_propagate_as_the_formulas_they_tabulate() {
        let mut library = ErrorModel::find("A001Mc").expect("bundled"); // ok: test
        library
            .terms
            .retain(|t| t.name == "XYM1" || t.name == "DRFR");
        let xym1 = library
            .terms
            .iter()
            .find(|t| t.name == "XYM1")
            .expect("term"); // ok: test
        let md = [0.0, 100.0, 200.0, 300.0, 400.0, 500.0];
        let d = f64::to_radians;
        let inc = [0.0, 0.0, d(5.0), d(20.0), d(40.0), d(41.0)];
        let azi = [0.0, 0.0, d(30.0), d(35.0), d(40.0), d(42.0)];
        let tvd = [0.0, 100.0, 199.9, 298.0, 390.0, 470.0];
        let survey = Survey {
            md: &md,
            inc: &inc,
            azi: &azi,
            tvd: &tvd,
            toolface: None,
        };
        let field = Field::new(9.80665, 50_000.0, d(65.0));
        // Columns: ∂I, ∂A, then ∂t (north, east, vertical) = ∂I ∂t/∂I.
        let mut given = vec![Vec::new(); 5];
        for k in 0..md.len() {
            let (_, dt_di, _) = direction(inc[k], azi[k]);
            let wi = inc[k].sin().abs();
            given[0].push(wi);
            given[1].push(0.0);
            for (c, x) in dt_di.iter().enumerate() {
                given[2 + c].push(wi * x);
            }
        }
        let own = Term::given(
            "XYM1".into(),
            String::new(),
            xym1.propagation,
            xym1.magnitude,
            [0, 1, 2, 3, 4],
        );
        let drfr = library
            .terms
            .iter()
            .find(|t| t.name == "DRFR")
            .cloned()
            .expect("term"); // ok: test
        let tabulated = ErrorModel::from_terms("own", "test", vec![drfr, own], given);
        let want = propagate(&library, &field, &survey, None).expect("propagates"); // ok: test
        let got = propagate(&tabulated, &field, &survey, None).expect("propagates"); // ok: test
        for (w, g) in want.iter().zip(&got) {
            for (a, b) in w.nev_terms().iter().zip(g.nev_terms()) {
                assert!((a - b).abs() <= 1e-15 * a.abs().max(1e-6), "{a} vs {b}");
            }
        }
        // A column of the wrong length is refused.
        let mut short = tabulated.clone();
        short.given[3].pop();
        assert!(matches!(
            propagate(&short, &field, &survey, None),
            Err(UncertaintyError::Lengths)
        ));
    }
}
