//! Propagation across the legs of a survey program (docs/model.md#survey-legs; SPE 67616,
//! convention C27): each leg's stations under its own tool's model, the running sums of
//! every term carried from leg to leg as its propagation mode and the tie's share say.

use crate::UncertaintyError;
use crate::covariance::{Covariance, add_to};
use crate::field::Field;
use crate::model::{ErrorModel, Propagation};
use crate::propagate::{Running, Walk, check, give_back, point_weights, used_columns};
use crate::survey::{Survey, Virtual};
use crate::weights::bind;

pub use boresight_types::Share;

/// Whether a term of `propagation` restarts at a tie of `share` (a new, independent draw
/// below it); random terms are independent at every station anyway and do not.
pub fn restarts(share: Share, propagation: Propagation) -> bool {
    match (share, propagation) {
        (_, Propagation::Random) | (Share::GlobalsAndSystematicShared, _) => false,
        (Share::AllIndependent, _) => true,
        (Share::GlobalsShared, p) => matches!(p, Propagation::Systematic | Propagation::Bias),
    }
}

/// One leg of a survey: the survey's rows from `start` to the next leg's start (to the end
/// for the last), surveyed by the tool `model` describes. `share` is how its tie to the leg
/// above shares errors (the first leg has none).
#[derive(Debug, Clone, Copy)]
pub struct Leg<'a> {
    /// The tool's error model.
    pub model: &'a ErrorModel,
    /// The survey row of its first station.
    pub start: usize,
    /// Its tie to the leg above.
    pub share: Share,
}

/// One error source of a survey of several legs: a term name is one source in every leg
/// that has it (C27).
#[derive(Debug, Clone, PartialEq)]
pub struct LegTerm {
    /// The term's name.
    pub name: String,
    /// Its propagation, the same in every leg.
    pub propagation: Propagation,
}

/// The error sources of `legs`, in the order they first appear; a name with two
/// propagation modes in two legs is refused, naming both models.
pub fn leg_terms(legs: &[Leg<'_>]) -> Result<Vec<LegTerm>, UncertaintyError> {
    let mut terms: Vec<(LegTerm, &str)> = Vec::new();
    for leg in legs {
        for term in &leg.model.terms {
            match terms.iter().find(|(t, _)| t.name == term.name) {
                Some((t, _)) if t.propagation == term.propagation => {}
                Some((t, first)) => {
                    return Err(UncertaintyError::TwoModes {
                        term: term.name.clone(),
                        first: format!("{} in {first}", t.propagation.name()),
                        second: format!("{} in {}", term.propagation.name(), leg.model.id),
                    });
                }
                None => terms.push((
                    LegTerm {
                        name: term.name.clone(),
                        propagation: term.propagation,
                    },
                    &leg.model.id,
                )),
            }
        }
    }
    Ok(terms.into_iter().map(|(t, _)| t).collect())
}

/// Evaluates a survey of several legs: the NEV covariance at every station, and at each of
/// `points` between stations (in the order given).
///
/// Each station's errors are those of its leg's model, so the interval between the last
/// station of one leg and the first of the next takes half from each; a leg boundary is
/// no tie-on (no interval doubled). At each tie the terms its [`Share`] restarts begin a
/// new sum, independent of the one before; the others carry on. A term of an earlier leg
/// that the current leg's model lacks adds nothing new but keeps what it summed. A point
/// between two stations is evaluated under the model of the leg of the station above it.
/// One leg gives, bit for bit, [`crate::propagate_with`].
pub fn propagate_legs(
    legs: &[Leg<'_>],
    field: &Field,
    survey: &Survey<'_>,
    points: &[Virtual],
) -> Result<(Vec<Covariance>, Vec<Covariance>), UncertaintyError> {
    let n = survey.md.len();
    check_starts(legs, n)?;
    if let [leg] = legs {
        return crate::propagate_with(leg.model, field, survey, None, points);
    }
    let sources = leg_terms(legs)?;
    for leg in legs {
        check(leg.model, field, survey, points)?;
        crate::propagate::refuse_bias(leg.model)?;
    }
    if !points.is_empty()
        && legs
            .iter()
            .any(|l| crate::gyro_weights::GyroWeights::has_continuous(l.model))
    {
        // A gyro leg with continuous ranges: each point as the last station of the well cut
        // there (docs/model.md#gyro-survey-modes).
        let at_points = crate::propagate::at_points_as_stations(survey, points, |sub| {
            let rows = sub.md.len();
            let kept: Vec<Leg<'_>> = legs
                .iter()
                .filter(|l| l.start < rows - 1 || l.start == 0)
                .copied()
                .collect();
            propagate_legs(&kept, field, sub, &[]).map(|r| r.0)
        })?;
        let (stations, _) = propagate_legs(legs, field, survey, &[])?;
        return Ok((stations, at_points));
    }
    let mut out = vec![Covariance::default(); n];
    let mut at_points = vec![Covariance::default(); points.len()];
    if n < 2 {
        return Ok((out, at_points));
    }
    let mut state = vec![Running::default(); sources.len()];
    for (l, leg) in legs.iter().enumerate() {
        let end = legs.get(l + 1).map_or(n, |next| next.start);
        if l > 0 {
            for (s, source) in state.iter_mut().zip(&sources) {
                if restarts(leg.share, source.propagation) {
                    s.restart();
                }
            }
        }
        let model = leg.model;
        // The leg's terms as sources; what the others carry into its stations.
        let map: Vec<usize> = model
            .terms
            .iter()
            .map(|t| sources.iter().position(|s| s.name == t.name).unwrap_or(0))
            .collect();
        let mut carried = [0.0; 6];
        for (u, (s, source)) in state.iter().zip(&sources).enumerate() {
            // A bias term adds no covariance (its sum is a bias, not an error).
            if !map.contains(&u) && source.propagation != Propagation::Bias {
                add_to(
                    &mut carried,
                    &s.carried(source.propagation == Propagation::Random),
                );
            }
        }
        let bound = bind(model, field)?;
        let used = used_columns(&bound);
        let mine: Vec<usize> = (0..points.len())
            .filter(|&i| (leg.start..end).contains(&points[i].interval))
            .collect();
        let own: Vec<Virtual> = mine.iter().map(|&i| points[i]).collect();
        let (order, sorted, point_weights) =
            point_weights(&bound, &used, model, field, survey, &own);
        let mut walk = Walk {
            model,
            bound: &bound,
            survey,
            field,
            surface_allowance: field
                .first_station_allowance
                .unwrap_or(model.surface_allowance)
                && survey.md.first() == Some(&0.0),
            running: map.iter().map(|&u| state[u]).collect(),
            carried: Some(carried),
            points: &sorted,
            point_weights: &point_weights,
            next_point: 0,
            at_points: vec![Covariance::default(); sorted.len()],
            kept: None,
            bias: None,
        };
        walk.rows(&used, leg.start..end, &mut out[leg.start..end], &mut None)?;
        for (t, &u) in map.iter().enumerate() {
            state[u] = walk.running[t];
        }
        for (j, &i) in order.iter().enumerate() {
            at_points[mine[i]] = walk.at_points[j];
        }
        drop(walk);
        give_back(point_weights);
    }
    Ok((out, at_points))
}

/// Legs that start at the first row, each below the one before and inside the survey.
fn check_starts(legs: &[Leg<'_>], n: usize) -> Result<(), UncertaintyError> {
    let first = legs.first().map(|l| l.start);
    if first != Some(0) {
        return Err(UncertaintyError::LegStart {
            leg: 1,
            start: first.unwrap_or(0),
        });
    }
    for (l, pair) in legs.windows(2).enumerate() {
        if pair[1].start <= pair[0].start || pair[1].start >= n.max(1) {
            return Err(UncertaintyError::LegStart {
                leg: l + 2,
                start: pair[1].start,
            });
        }
    }
    Ok(())
}
