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

use crate::clearance::ClearanceRow;
use crate::{PipelineError, UncertaintySettings, position_uncertainty_at, uncertainty_at_points};

/// Points evaluated across a bracket in each round (its ends included).
const POINTS: usize = 31;
/// Rounds of narrowing: each keeps two of the thirty steps, the last step 1/30 · 1/15 ·
/// 1/15 = 1/6750 of the interval (4 mm of a 30 m interval). Each round propagates both
/// wells once, and the points cost less than the walk: three rounds of 31 are finer than
/// five of 11 for less (a scan of 10 wells: 165 M against 169 M instructions).
const ROUNDS: usize = 3;

/// The reference as the search reads it: its trajectory and the settings its covariance
/// is evaluated with.
pub(crate) struct Reference<'a> {
    pub(crate) trajectory: &'a Trajectory,
    pub(crate) settings: &'a UncertaintySettings,
}

/// The offset: its trajectory, its geometry and index for closest approaches, its
/// settings and its stations' covariances.
pub(crate) struct Offset<'a> {
    pub(crate) trajectory: &'a Trajectory,
    pub(crate) well: &'a Well<'a>,
    pub(crate) index: &'a OffsetIndex,
    pub(crate) settings: &'a UncertaintySettings,
    pub(crate) covariances: &'a [Covariance],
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
    let mut best: Vec<Option<ClearanceRow>> = vec![None; brackets.len()];
    let mut spans: Vec<(f64, f64)> = brackets.iter().map(|&(_, lo, hi)| (lo, hi)).collect();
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
    let (_, ref_cov) = uncertainty_at_points(r, reference.settings, &points)?;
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
    let (_, at_points) = position_uncertainty_at(offset.trajectory, offset.settings, &virtuals)?;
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
            let oc = at.or_else(|| offset.covariances.get(c.station()?).copied())?;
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
