//! The separation factor's minimum between reference stations (docs/model.md#clearance):
//! where a station's SF is a local minimum, the reference intervals on either side are
//! searched along the reference's arc, each point with its covariance as at a survey
//! station there and the offset's closest approach to it. Two wells passing each other
//! between stations 30 m apart can come far closer than at either station; the rows at the
//! stations alone miss it.

use boresight_survey::Trajectory;
use boresight_uncertainty::clearance::{
    Closest, OffsetIndex, SeparationRule, Well, approach_at, closest_to,
};
use boresight_uncertainty::{Covariance, Virtual};

use crate::PipelineError;
use crate::clearance::ClearanceRow;
use crate::kept_uncertainty::KeptUncertainty;
use crate::well_model::WellModel;

/// Points evaluated across each bracket first (its ends included): the grid that finds
/// the valley the minimum lies in (a tenth of the interval apart).
const GRID: usize = 11;
/// Brent's method then narrows the valley to [`TOLERANCE`] of the interval (3 mm of a
/// 30 m interval), in at most this many further points per bracket.
const ITERATIONS: usize = 24;
/// The search's resolution, as a fraction of the interval searched.
const TOLERANCE: f64 = 1e-4;
/// Brent's golden step, (3 − √5) / 2.
const GOLDEN: f64 = 0.381_966_011_250_105_2;
/// The batched grid of wells too long to keep: points across a bracket in each round (its
/// ends included), and rounds.
const POINTS: usize = 31;
const ROUNDS: usize = 3;

/// The reference as the search reads it: its trajectory, how its covariance is evaluated, and its propagation kept for points.
pub(crate) struct Reference<'a> {
    pub(crate) trajectory: &'a Trajectory,
    pub(crate) model: &'a WellModel,
    pub(crate) kept: &'a KeptUncertainty,
}

/// The offset: its trajectory, its geometry and index for closest approaches, its
/// settings and its propagation kept for points (its stations' covariances with it).
pub(crate) struct Offset<'a> {
    pub(crate) trajectory: &'a Trajectory,
    pub(crate) well: &'a Well<'a>,
    pub(crate) index: &'a OffsetIndex,
    pub(crate) model: &'a WellModel,
    pub(crate) kept: &'a KeptUncertainty,
}

/// The rows of least SF between stations, one per local minimum of the station rows where
/// the search finds a lower SF than the station's (`between` set); the station rows are
/// in the reference's MD order.
pub(crate) fn minima_between(
    stations: &[ClearanceRow],
    reference: &Reference<'_>,
    offset: &Offset<'_>,
    rule: &SeparationRule,
) -> Result<Vec<ClearanceRow>, PipelineError> {
    let md = reference.trajectory.stations().md();
    let sf: Vec<f64> = stations.iter().map(|r| r.approach.sf).collect();
    // Brackets [lo, hi] of reference MD next to each local minimum, with its row.
    let mut brackets: Vec<(usize, f64, f64)> = Vec::new();
    for (i, row) in stations.iter().enumerate() {
        let here = sf[i];
        // A neighbour that is not lower (or none): `here` is a local minimum between them.
        let not_lower = |j: Option<usize>| j.is_none_or(|j| sf[j] >= here || sf[j].is_nan());
        let next = Some(i + 1).filter(|&j| j < sf.len());
        if !here.is_finite() || !not_lower(i.checked_sub(1)) || !not_lower(next) {
            continue;
        }
        let r = row.approach.ref_row;
        if r > 0 {
            brackets.push((i, md[r - 1], md[r]));
        }
        if r + 1 < md.len() {
            brackets.push((i, md[r], md[r + 1]));
        }
    }
    if brackets.is_empty() {
        return Ok(Vec::new());
    }
    let spans: Vec<(f64, f64)> = brackets.iter().map(|&(_, lo, hi)| (lo, hi)).collect();
    // Brent's points one at a time cost nothing but their own terms (or a few stations'
    // from a checkpoint) when both walks are kept; a well that is not (a program of several
    // legs, a continuous gyro) is walked again for every round, and then the fewer rounds
    // of the batched grid cost less.
    let best = if reference.kept.is_kept() && offset.kept.is_kept() {
        by_brent(&spans, reference, offset, rule)?
    } else {
        by_grid(&spans, reference, offset, rule)?
    };
    // One row per minimum: the lower of its two sides, when below the station's SF and
    // not at the station itself.
    let found: Vec<(usize, Option<ClearanceRow>)> =
        brackets.iter().map(|b| b.0).zip(best).collect();
    let mut out: Vec<ClearanceRow> = Vec::new();
    for sides in found.chunk_by(|a, b| a.0 == b.0) {
        let station = &stations[sides[0].0];
        let Some(row) = sides
            .iter()
            .filter_map(|s| s.1)
            .min_by(|a, b| a.approach.sf.total_cmp(&b.approach.sf))
        else {
            continue;
        };
        let apart = (row.ref_md - station.ref_md).abs() > 1e-6 * (1.0 + station.ref_md.abs());
        let repeated = out
            .last()
            .is_some_and(|l| (l.ref_md - row.ref_md).abs() <= 1e-9);
        if apart && !repeated && row.approach.sf < station.approach.sf {
            out.push(row);
        }
    }
    Ok(out)
}

/// The least SF in each of `spans` (reference MDs): an 11-point grid, then Brent's method in
/// the valley of the lowest, every bracket's point of a round evaluated together.
fn by_brent(
    spans: &[(f64, f64)],
    reference: &Reference<'_>,
    offset: &Offset<'_>,
    rule: &SeparationRule,
) -> Result<Vec<Option<ClearanceRow>>, PipelineError> {
    // The grid across every bracket, in one evaluation of both wells.
    let mds: Vec<f64> = spans
        .iter()
        .flat_map(|&(lo, hi)| (0..GRID).map(move |j| lo + (hi - lo) * j as f64 / (GRID - 1) as f64))
        .collect();
    let rows = evaluate(&mds, reference, offset, rule)?;
    let mut searches: Vec<Option<Brent>> = spans
        .iter()
        .enumerate()
        .map(|(b, &(lo, hi))| {
            Brent::from_grid(
                lo,
                hi,
                &mds[b * GRID..(b + 1) * GRID],
                &rows[b * GRID..(b + 1) * GRID],
            )
        })
        .collect();
    // Then one point per bracket still narrowing, all brackets in one evaluation a round.
    for _ in 0..ITERATIONS {
        let asked: Vec<(usize, f64)> = searches
            .iter()
            .enumerate()
            .filter_map(|(b, s)| s.as_ref()?.next().map(|md| (b, md)))
            .collect();
        if asked.is_empty() {
            break;
        }
        let mds: Vec<f64> = asked.iter().map(|&(_, md)| md).collect();
        let rows = evaluate(&mds, reference, offset, rule)?;
        for (&(b, md), row) in asked.iter().zip(rows) {
            if let Some(s) = searches[b].as_mut() {
                s.tell(md, row);
            }
        }
    }
    Ok(searches.into_iter().map(|s| s.map(|s| s.best)).collect())
}

/// The least SF in each of `spans`: [`ROUNDS`] rounds of [`POINTS`] points across each
/// span, each round narrowed to two steps around the lowest (1/6750 of the interval at
/// the end), every bracket's points of a round evaluated together.
fn by_grid(
    spans: &[(f64, f64)],
    reference: &Reference<'_>,
    offset: &Offset<'_>,
    rule: &SeparationRule,
) -> Result<Vec<Option<ClearanceRow>>, PipelineError> {
    let mut best: Vec<Option<ClearanceRow>> = vec![None; spans.len()];
    let mut spans = spans.to_vec();
    for _ in 0..ROUNDS {
        let mds: Vec<f64> = spans
            .iter()
            .flat_map(|&(lo, hi)| {
                (0..POINTS).map(move |j| lo + (hi - lo) * j as f64 / (POINTS - 1) as f64)
            })
            .collect();
        let rows = evaluate(&mds, reference, offset, rule)?;
        for (b, span) in spans.iter_mut().enumerate() {
            let chunk = &rows[b * POINTS..(b + 1) * POINTS];
            let Some((j, row)) = chunk
                .iter()
                .enumerate()
                .filter_map(|(j, r)| r.map(|r| (j, r)))
                .min_by(|a, b| a.1.approach.sf.total_cmp(&b.1.approach.sf))
            else {
                continue;
            };
            if best[b].is_none_or(|o| row.approach.sf < o.approach.sf) {
                best[b] = Some(row);
            }
            let step = (span.1 - span.0) / (POINTS - 1) as f64;
            let centre = span.0 + step * j as f64;
            *span = ((centre - step).max(span.0), (centre + step).min(span.1));
        }
    }
    Ok(best)
}

/// Brent's minimisation (golden sections and parabolic steps, R. P. Brent, *Algorithms
/// for Minimization without Derivatives*, 1973, ch. 5) of the SF along one bracket, asked
/// one point at a time so that every bracket's point of a round is evaluated together.
/// A point with no approach counts as an infinite SF.
#[derive(Debug, Clone, Copy)]
struct Brent {
    /// The valley: the minimum lies in [a, b].
    a: f64,
    b: f64,
    /// The best point so far, the second best, the one before it; their SFs.
    x: f64,
    w: f64,
    v: f64,
    fx: f64,
    fw: f64,
    fv: f64,
    /// The last step, and the one before it.
    d: f64,
    e: f64,
    /// The absolute resolution.
    tol: f64,
    /// The row at x.
    best: ClearanceRow,
}

impl Brent {
    /// The search in the grid's valley: between the neighbours of its least point, that
    /// point the best, its neighbours the two others. `None` when no grid point has an
    /// approach.
    fn from_grid(lo: f64, hi: f64, mds: &[f64], rows: &[Option<ClearanceRow>]) -> Option<Self> {
        let sf = |j: usize| rows[j].map_or(f64::INFINITY, |r| finite_or_inf(r.approach.sf));
        let (j, best) = rows
            .iter()
            .enumerate()
            .filter_map(|(j, r)| r.map(|r| (j, r)))
            .min_by(|p, q| sf(p.0).total_cmp(&sf(q.0)))?;
        let left = j.saturating_sub(1);
        let right = (j + 1).min(mds.len() - 1);
        let (w, v) = if sf(left) <= sf(right) {
            (left, right)
        } else {
            (right, left)
        };
        Some(Brent {
            a: mds[left],
            b: mds[right],
            x: mds[j],
            w: mds[w],
            v: mds[v],
            fx: sf(j),
            fw: sf(w),
            fv: sf(v),
            d: 0.0,
            e: 0.0,
            tol: TOLERANCE * (hi - lo),
            best,
        })
    }

    /// The next MD to evaluate, `None` once the valley is narrower than the resolution.
    /// Takes the parabolic step through x, w and v when it falls inside the valley and
    /// is less than half the step before last; a golden section of the larger side of x
    /// otherwise.
    fn next(&self) -> Option<f64> {
        let Brent {
            a,
            b,
            x,
            w,
            v,
            fx,
            fw,
            fv,
            tol,
            ..
        } = *self;
        let middle = 0.5 * (a + b);
        if (x - middle).abs() <= 2.0 * tol - 0.5 * (b - a) || !fx.is_finite() {
            return None;
        }
        let golden = || if x >= middle { a - x } else { b - x };
        let mut step = GOLDEN * golden();
        if self.e.abs() > tol && fw.is_finite() && fv.is_finite() {
            let r = (x - w) * (fx - fv);
            let q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            let mut q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let inside = p > q * (a - x) && p < q * (b - x);
            if p.abs() < (0.5 * q * self.e).abs() && inside {
                step = p / q;
                let u = x + step;
                if u - a < 2.0 * tol || b - u < 2.0 * tol {
                    step = tol.copysign(middle - x);
                }
            }
        }
        let u = if step.abs() >= tol {
            x + step
        } else {
            x + tol.copysign(step)
        };
        Some(u.clamp(a, b))
    }

    /// The SF found at `u` (the row there, if the offset has an approach).
    fn tell(&mut self, u: f64, row: Option<ClearanceRow>) {
        let fu = row.map_or(f64::INFINITY, |r| finite_or_inf(r.approach.sf));
        // The step taken, and the one before it (what the parabola is measured against).
        self.e = self.d;
        self.d = u - self.x;
        if fu <= self.fx {
            if u >= self.x {
                self.a = self.x;
            } else {
                self.b = self.x;
            }
            (self.v, self.fv) = (self.w, self.fw);
            (self.w, self.fw) = (self.x, self.fx);
            (self.x, self.fx) = (u, fu);
            if let Some(r) = row {
                self.best = r;
            }
        } else {
            if u < self.x {
                self.a = u;
            } else {
                self.b = u;
            }
            if fu <= self.fw || self.w == self.x {
                (self.v, self.fv) = (self.w, self.fw);
                (self.w, self.fw) = (u, fu);
            } else if fu <= self.fv || self.v == self.x || self.v == self.w {
                (self.v, self.fv) = (u, fu);
            }
        }
    }
}

fn finite_or_inf(sf: f64) -> f64 {
    if sf.is_nan() { f64::INFINITY } else { sf }
}

/// The clearance row at each reference MD (`None` where the offset has no approach).
fn evaluate(
    mds: &[f64],
    reference: &Reference<'_>,
    offset: &Offset<'_>,
    rule: &SeparationRule,
) -> Result<Vec<Option<ClearanceRow>>, PipelineError> {
    let r = reference.trajectory;
    let points = r.at_mds(mds).map_err(|source| PipelineError::Survey {
        path: "reference".into(),
        source,
    })?;
    let ref_cov = reference.kept.on_arc(r, reference.model, &points)?;
    let station_md = r.stations().md();
    let approaches: Vec<Option<Closest>> = points
        .iter()
        .map(|p| {
            // Reported with the station above the point.
            let row = station_md.partition_point(|&m| m <= p.md).saturating_sub(1);
            closest_to([p.north, p.east, p.tvd], row, offset.well, offset.index)
        })
        .collect();
    // The offset's covariance at the approaches between its stations, in one evaluation.
    let between: Vec<usize> = (0..approaches.len())
        .filter(|&i| approaches[i].is_some_and(|c| c.station().is_none()))
        .collect();
    let virtuals: Vec<Virtual> = between
        .iter()
        .filter_map(|&i| approaches[i])
        .map(|a| Virtual {
            interval: a.interval,
            md: a.offset_md,
            inc: a.inc,
            azi: a.azi,
            tvd: a.point[2],
        })
        .collect();
    let at_points = offset
        .kept
        .between(offset.trajectory, offset.model, &virtuals)?;
    let mut offset_cov: Vec<Option<Covariance>> = vec![None; approaches.len()];
    for (&i, c) in between.iter().zip(at_points) {
        offset_cov[i] = Some(c);
    }
    Ok(points
        .iter()
        .zip(&approaches)
        .zip(offset_cov)
        .zip(&ref_cov)
        .map(|(((p, a), at), rc)| {
            let c = (*a)?;
            let oc = at.or_else(|| offset.kept.stations.get(c.station()?).copied())?;
            Some(ClearanceRow {
                ref_md: p.md,
                ref_tvd: p.tvd,
                ref_north: p.north,
                ref_east: p.east,
                approach: approach_at([p.north, p.east, p.tvd], (p.inc, p.azi), rc, &c, &oc, rule),
                between: true,
            })
        })
        .collect())
}
