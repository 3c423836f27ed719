//! A trajectory's propagation kept for points asked later (the engine's
//! `boresight_uncertainty::Kept`): the search for clearance minima between stations asks
//! each well for the covariance at points round after round, and each round would
//! otherwise walk both wells down again (docs/model.md#clearance).

use boresight_survey::{Point, Trajectory};
use boresight_uncertainty::{Covariance, Kept, Virtual};

use crate::uncertainty::{EngineSurvey, arc_points, walk};
use crate::well_model::WellModel;
use crate::{PipelineError, PositionUncertainty};

/// A trajectory's position uncertainty at its stations, and what the covariance at any
/// point of its arc needs without a new walk (every station's state, or on a long well a
/// checkpoint every few stations: `boresight_uncertainty::KEEP_LIMIT`; a program of several
/// legs or a continuous gyro keeps none, and each question walks the well).
#[derive(Debug)]
pub(crate) struct KeptUncertainty {
    /// The stations' covariances, in the trajectory's units².
    pub(crate) stations: Vec<Covariance>,
    kept: Option<(EngineSurvey, Kept)>,
}

/// The walk down `trajectory` with `points` (each as a station there), keeping it (a
/// program of several legs is walked again for later points).
pub(crate) fn keep_uncertainty(
    trajectory: &Trajectory,
    model: &WellModel,
    points: &[Virtual],
) -> Result<(KeptUncertainty, Vec<Covariance>), PipelineError> {
    let settings = match model {
        WellModel::One(settings) => settings,
        WellModel::Legs(legs) => {
            let (stations, at_points) = WellModel::walk_legs(legs, trajectory, points)?;
            return Ok((
                KeptUncertainty {
                    stations,
                    kept: None,
                },
                at_points,
            ));
        }
    };
    let (PositionUncertainty { covariances, .. }, at_points, kept) =
        walk(trajectory, settings, points, true)?;
    Ok((
        KeptUncertainty {
            stations: covariances,
            kept,
        },
        at_points,
    ))
}

impl KeptUncertainty {
    /// Whether the walk is kept (points cost no new walk).
    pub(crate) fn is_kept(&self) -> bool {
        self.kept.is_some()
    }

    /// The covariance at each of `points` between stations (MD and TVD in the trajectory's
    /// units), as at a survey station there: bit for bit what a walk given them finds.
    pub(crate) fn between(
        &self,
        trajectory: &Trajectory,
        model: &WellModel,
        points: &[Virtual],
    ) -> Result<Vec<Covariance>, PipelineError> {
        let settings = match model {
            WellModel::One(settings) => settings,
            WellModel::Legs(legs) => {
                return WellModel::walk_legs(legs, trajectory, points).map(|(_, at)| at);
            }
        };
        let Some((engine, kept)) = &self.kept else {
            return walk(trajectory, settings, points, false).map(|(_, at, _)| at);
        };
        let mut at = kept
            .points(
                &settings.model,
                &settings.field,
                &engine.survey(),
                &engine.in_metres(points),
            )
            .map_err(PipelineError::Uncertainty)?;
        engine.to_units(&mut at);
        Ok(at)
    }

    /// The covariance at each point of the trajectory's arc (`Trajectory::at_mds`): at a
    /// station, the station's; between two, that of a survey station there.
    pub(crate) fn on_arc(
        &self,
        trajectory: &Trajectory,
        model: &WellModel,
        points: &[Point],
    ) -> Result<Vec<Covariance>, PipelineError> {
        let (at, between) = arc_points(trajectory, points);
        let at_points = self.between(trajectory, model, &between)?;
        Ok(at
            .iter()
            .map(|r| match r {
                Ok(i) => at_points[*i],
                Err(k) => self.stations[*k],
            })
            .collect())
    }
}
