//! How a well's position uncertainty is evaluated: one error model along the whole survey,
//! or a survey program's legs, each under its own tool (docs/model.md#survey-legs). What
//! clearance and the field scan hold per well.

use boresight_survey::Trajectory;
use boresight_types::Share;
use boresight_uncertainty::{Covariance, Leg, TieOn, Virtual};

use crate::uncertainty::{EngineSurvey, UncertaintySettings};
use crate::{PipelineError, WellSurvey};

/// One leg of a program as the evaluation reads it.
#[derive(Debug, Clone)]
pub struct ProgramLeg {
    /// Its first trajectory row.
    pub start: usize,
    /// Its tool's model and field.
    pub settings: UncertaintySettings,
    /// Its tie to the leg above.
    pub share: Share,
}

/// How a well's uncertainty is evaluated.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // a few per run, moved rarely: boxing buys nothing
pub enum WellModel {
    /// One model at every station.
    One(UncertaintySettings),
    /// A model per leg, legs of the same tool and run already merged (the first starting
    /// at row 0).
    Legs(Vec<ProgramLeg>),
}

impl WellModel {
    /// The program of a well's definitive survey, when its legs name tools.
    pub fn of_well(well: &WellSurvey) -> Option<WellModel> {
        let mut legs: Vec<ProgramLeg> = Vec::new();
        for (i, leg) in well.legs.iter().enumerate() {
            let settings = leg.uncertainty.clone()?;
            let same =
                i > 0 && well.legs[i - 1].tool == leg.tool && well.legs[i - 1].run == leg.run;
            if same || leg.rows.is_empty() {
                continue;
            }
            legs.push(ProgramLeg {
                start: leg.rows.start,
                settings,
                share: leg.share,
            });
        }
        match legs.len() {
            0 => None,
            1 => legs.pop().map(|l| WellModel::One(l.settings)),
            _ => Some(WellModel::Legs(legs)),
        }
    }

    /// The settings of its first (or only) model: what the outputs' metadata names.
    pub fn first(&self) -> &UncertaintySettings {
        match self {
            WellModel::One(s) => s,
            WellModel::Legs(legs) => &legs[0].settings,
        }
    }

    /// The same with every model's tie-on set to `tie_on` (a well cut at a kick-off).
    pub(crate) fn with_tie_on(&self, tie_on: TieOn) -> WellModel {
        let tied = |s: &UncertaintySettings| UncertaintySettings {
            field: boresight_uncertainty::Field { tie_on, ..s.field },
            ..s.clone()
        };
        match self {
            WellModel::One(s) => WellModel::One(tied(s)),
            WellModel::Legs(legs) => WellModel::Legs(
                legs.iter()
                    .map(|l| ProgramLeg {
                        settings: tied(&l.settings),
                        ..l.clone()
                    })
                    .collect(),
            ),
        }
    }

    /// The program of `below`, the part of `whole` from a kick-off down (its first row at
    /// the kick-off, then `whole`'s stations below it): each row keeps the leg its MD lies
    /// in on `whole`.
    pub(crate) fn below(&self, whole: &Trajectory, below: &Trajectory) -> WellModel {
        let WellModel::Legs(legs) = self else {
            return self.clone();
        };
        let md = whole.stations().md();
        let leg_of = |m: f64| {
            let row = md.partition_point(|&x| x <= m).saturating_sub(1);
            legs.iter().rposition(|l| l.start <= row).unwrap_or(0)
        };
        let mut out: Vec<ProgramLeg> = Vec::new();
        let mut last = None;
        for (row, &m) in below.stations().md().iter().enumerate() {
            let l = leg_of(m);
            if last != Some(l) {
                out.push(ProgramLeg {
                    start: row,
                    ..legs[l].clone()
                });
                last = Some(l);
            }
        }
        // A first leg of the kick-off row alone adds no error of its own (the tie-on's is
        // carried apart, `TieOn`), so under the next leg's very model and field it is that
        // leg: one survey, whose walk can be kept for the search between stations.
        if out.len() > 1
            && out[1].start == 1
            && out[0].settings.model.id == out[1].settings.model.id
            && out[0].settings.field == out[1].settings.field
        {
            out.remove(0);
            out[0].start = 0;
        }
        match out.len() {
            1 => WellModel::One(out.remove(0).settings),
            _ => WellModel::Legs(out),
        }
    }

    /// The covariance at every row of `trajectory` and at `points` between its rows (MD and
    /// TVD in its units), in its units².
    pub(crate) fn walk_legs(
        legs: &[ProgramLeg],
        trajectory: &Trajectory,
        points: &[Virtual],
    ) -> Result<(Vec<Covariance>, Vec<Covariance>), PipelineError> {
        let engine = EngineSurvey::for_legs(trajectory, legs.iter().map(|l| &l.settings))?;
        let engine_legs: Vec<Leg<'_>> = legs
            .iter()
            .map(|l| Leg {
                model: &l.settings.model,
                start: l.start,
                share: l.share,
            })
            .collect();
        let (mut stations, mut at_points) = boresight_uncertainty::propagate_legs(
            &engine_legs,
            &legs[0].settings.field,
            &engine.survey(),
            &engine.in_metres(points),
        )
        .map_err(PipelineError::Uncertainty)?;
        engine.to_units(&mut stations);
        engine.to_units(&mut at_points);
        Ok((stations, at_points))
    }
}
