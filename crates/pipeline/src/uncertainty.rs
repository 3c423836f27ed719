//! Position uncertainty of a computed trajectory (docs/model.md#position-uncertainty): the
//! survey's stations in the engine's units (metres, radians), the covariances back in the
//! trajectory's own units².

use boresight_survey::Trajectory;
use boresight_types::STANDARD_GRAVITY;
use boresight_uncertainty::{Covariance, ErrorModel, Field, RunVar, StationVar, Virtual};

use crate::PipelineError;
use crate::own_uncertainty::{OwnModel, OwnUncertainty};
use crate::setup::{ReferenceField, SetupError, UncertaintyOptions};

/// What to evaluate: the model, the reference field it is evaluated in, whether to keep
/// every source's share (the ISCWSA diagnostics' per-source covariances), and the σ of the
/// ellipses reported. Made by [`UncertaintySettings::new`] from the run's reference field.
#[derive(Debug, Clone)]
pub struct UncertaintySettings {
    /// The error model.
    pub model: ErrorModel,
    /// The field and frame it is evaluated in.
    pub field: Field,
    /// Keep every source's share at every station.
    pub per_source: bool,
    /// The horizontal ellipse is reported at this many σ.
    pub ellipse_sigma: f64,
    /// The probe's own terms, built for each run's stations (alone, or replacing the
    /// model's sensor terms): docs/model.md#the-probes-own-uncertainty.
    pub own: Option<OwnUncertainty>,
    /// The toolface the Rev 0-2 sensor terms read.
    pub toolface: Toolface,
}

/// The toolface the Rev 0-2 sensor terms read at each station
/// (docs/model.md#the-toolface-of-the-rev-0-2-terms).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Toolface {
    /// The input has none: a model that needs one is refused, naming its terms.
    #[default]
    Absent,
    /// The borehole's own: the toolface of the hole's curvature at each station (SPE 67616
    /// Appendix B, as its Table 3 states).
    Borehole,
    /// The tool's, measured: one per trajectory row, rad.
    Measured(Vec<f64>),
}

impl UncertaintySettings {
    /// The probe's own terms alone (`calibration` as the model's name): a model of no
    /// library terms, to which each run's are added.
    pub fn own_alone(
        own: OwnUncertainty,
        reference: &ReferenceField,
        options: &UncertaintyOptions,
    ) -> Result<Self, SetupError> {
        let empty =
            ErrorModel::from_terms("calibration", "the probe's own", Vec::new(), Vec::new());
        let mut settings = Self::new(empty, reference, options)?;
        settings.own = Some(own);
        Ok(settings)
    }

    /// The model the settings evaluate on one run: theirs, or with the probe's own terms
    /// built for that run's stations.
    pub fn for_run(
        &self,
        solver: &boresight_solver::Solver,
        stations: &[crate::SolvedStation],
        tie_in_rows: usize,
        msa: Option<&boresight_solver::msa::MsaFit>,
    ) -> Result<Option<OwnModel>, PipelineError> {
        match &self.own {
            None => Ok(None),
            Some(own) => Ok(Some(crate::own_model(
                own,
                &self.model,
                solver,
                stations,
                tie_in_rows,
                msa,
            )?)),
        }
    }

    /// A model and the field it is evaluated in, refused when the model's formulas use a
    /// reference value the run does not have (the magnetic field, a declination).
    pub fn new(
        model: ErrorModel,
        reference: &ReferenceField,
        options: &UncertaintyOptions,
    ) -> Result<Self, SetupError> {
        let uses = model.run_vars();
        let needs_field = uses.contains(&RunVar::BField) || uses.contains(&RunVar::Dip);
        let (b_total, dip) = match (reference.b_total, reference.dip) {
            (Some(b), Some(d)) => (b, d),
            _ if needs_field => {
                return Err(SetupError::ModelNeedsField { model: model.id });
            }
            _ => (0.0, 0.0),
        };
        if model.uses_magnetic_azimuth() && !reference.declination_known() {
            return Err(SetupError::ModelNeedsDeclination { model: model.id });
        }
        let gravity = options
            .gravity_mps2
            .unwrap_or(reference.gravity * STANDARD_GRAVITY);
        let north = reference.north();
        let field = Field {
            declination: north.declination,
            convergence: north.grid_convergence,
            latitude: options
                .latitude_deg
                .map(f64::to_radians)
                .or(reference.latitude()),
            first_station_allowance: options.first_station_allowance,
            ..Field::new(gravity, b_total, dip)
        };
        Ok(UncertaintySettings {
            model,
            field,
            per_source: options.per_source,
            ellipse_sigma: options.ellipse_sigma,
            own: None,
            toolface: if options.borehole_toolface {
                Toolface::Borehole
            } else {
                Toolface::Absent
            },
        })
    }
}

/// One source's covariance at one station, in the run's units².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SourceShare {
    /// The trajectory's row.
    pub row: usize,
    /// Index into the model's terms.
    pub term: usize,
    /// NN, EE, VV, NE, NV, EV.
    pub nev: [f64; 6],
}

/// The covariance of every row of a trajectory, in the run's units² (a feet survey gets
/// ft²), and, when asked for, every source's share.
#[derive(Debug, Clone)]
pub struct PositionUncertainty {
    /// One per row of the trajectory.
    pub covariances: Vec<Covariance>,
    /// Every source's share at every row, when asked for.
    pub sources: Vec<SourceShare>,
    /// The model evaluated when it was built for this run (the probe's own terms); `None`:
    /// the settings' model.
    pub own: Option<OwnModel>,
    /// The survey bias at every row (north, east, vertical, in the trajectory's units),
    /// when the model has bias terms: from the survey to the most likely position (SPE
    /// 67616 Eqs. ).
    pub bias: Option<Vec<[f64; 3]>>,
}

/// Evaluates the model along the trajectory's rows (the tie-in first: its position is
/// exact, errors start below it).
pub fn position_uncertainty(
    trajectory: &Trajectory,
    settings: &UncertaintySettings,
) -> Result<PositionUncertainty, PipelineError> {
    position_uncertainty_at(trajectory, settings, &[]).map(|(u, _)| u)
}

/// [`position_uncertainty`], and the covariance at points between the rows (MD and TVD in
/// the trajectory's units, angles in radians), as at a survey station there.
pub fn position_uncertainty_at(
    trajectory: &Trajectory,
    settings: &UncertaintySettings,
    points: &[Virtual],
) -> Result<(PositionUncertainty, Vec<Covariance>), PipelineError> {
    walk(trajectory, settings, points, false).map(|(u, p, _)| (u, p))
}

/// A trajectory's stations as the engine reads them: metres and radians, and the factors
/// back to the trajectory's units.
#[derive(Debug, Clone)]
pub(crate) struct EngineSurvey {
    pub(crate) md: Vec<f64>,
    pub(crate) inc: Vec<f64>,
    pub(crate) azi: Vec<f64>,
    pub(crate) tvd: Vec<f64>,
    /// The toolface at each row, rad, where a model reads one.
    pub(crate) toolface: Option<Vec<f64>>,
    /// Metres per unit of the trajectory.
    pub(crate) to_m: f64,
    /// The trajectory's units² per m².
    pub(crate) area: f64,
}

impl EngineSurvey {
    pub(crate) fn of(trajectory: &Trajectory) -> Self {
        let stations = trajectory.stations();
        let units = trajectory.units();
        let to_m = 1.0 / units.per_metre();
        EngineSurvey {
            md: stations.md().iter().map(|v| v * to_m).collect(),
            tvd: trajectory.tvd().iter().map(|v| v * to_m).collect(),
            inc: stations.inc_radians(),
            azi: stations.azi_radians(),
            toolface: None,
            to_m,
            area: units.per_metre() * units.per_metre(),
        }
    }

    /// The survey with `toolface` where one of `models` reads it: the borehole's, or the
    /// measured one (the rows without one, a tie-in, take the borehole's). A measured
    /// toolface of another length than the rows is refused.
    pub(crate) fn with_toolface<'m>(
        mut self,
        toolface: &Toolface,
        models: impl IntoIterator<Item = &'m ErrorModel>,
    ) -> Result<Self, PipelineError> {
        let needed = models
            .into_iter()
            .any(|m| !m.terms_using(StationVar::Tf).is_empty());
        if !needed {
            return Ok(self);
        }
        let borehole = || boresight_uncertainty::borehole_toolface(&self.inc, &self.azi);
        self.toolface = match toolface {
            Toolface::Absent => None,
            Toolface::Borehole => Some(borehole()),
            Toolface::Measured(tf) => {
                let n = self.md.len();
                if tf.len() > n {
                    return Err(PipelineError::Uncertainty(
                        boresight_uncertainty::UncertaintyError::Lengths,
                    ));
                }
                // The measured toolfaces are the last rows' (the stations below the tie-in).
                let mut all = borehole();
                all[n - tf.len()..].copy_from_slice(tf);
                Some(all)
            }
        };
        Ok(self)
    }

    /// The survey of a well under several tools' settings: the borehole's toolface where
    /// one of them asks for it, else the well's measured one where they carry it (a log
    /// leg's stations, the borehole's at the others' rows).
    pub(crate) fn for_legs<'s>(
        trajectory: &Trajectory,
        settings: impl Iterator<Item = &'s UncertaintySettings> + Clone,
    ) -> Result<Self, PipelineError> {
        let toolface = if settings.clone().any(|u| u.toolface == Toolface::Borehole) {
            Toolface::Borehole
        } else {
            settings
                .clone()
                .find_map(|u| match &u.toolface {
                    Toolface::Measured(tf) => Some(Toolface::Measured(tf.clone())),
                    _ => None,
                })
                .unwrap_or(Toolface::Absent)
        };
        Self::of(trajectory).with_toolface(&toolface, settings.map(|u| &u.model))
    }

    pub(crate) fn survey(&self) -> boresight_uncertainty::Survey<'_> {
        boresight_uncertainty::Survey {
            md: &self.md,
            inc: &self.inc,
            azi: &self.azi,
            tvd: &self.tvd,
            toolface: self.toolface.as_deref(),
        }
    }

    /// Points in the trajectory's units, in metres.
    pub(crate) fn in_metres(&self, points: &[Virtual]) -> Vec<Virtual> {
        points
            .iter()
            .map(|p| Virtual {
                md: p.md * self.to_m,
                tvd: p.tvd * self.to_m,
                ..*p
            })
            .collect()
    }

    /// Covariances in m², in the trajectory's units².
    pub(crate) fn to_units(&self, covariances: &mut [Covariance]) {
        if self.area != 1.0 {
            for c in covariances {
                c.nev *= self.area;
            }
        }
    }
}

/// The walk down the trajectory, keeping what later points need when asked
/// ([`crate::kept_uncertainty`]).
#[allow(clippy::type_complexity)] // the three results of one walk
pub(crate) fn walk(
    trajectory: &Trajectory,
    settings: &UncertaintySettings,
    points: &[Virtual],
    keep: bool,
) -> Result<
    (
        PositionUncertainty,
        Vec<Covariance>,
        Option<(EngineSurvey, boresight_uncertainty::Kept)>,
    ),
    PipelineError,
> {
    let engine =
        EngineSurvey::of(trajectory).with_toolface(&settings.toolface, [&settings.model])?;
    let survey = engine.survey();
    let area = engine.area;
    let mut sources = Vec::new();
    let mut keep_source = |row: usize, term: usize, c: &Covariance| {
        sources.push(SourceShare {
            row,
            term,
            nev: c.nev_terms().map(|v| v * area),
        });
    };
    let per_source: Option<boresight_uncertainty::PerSource<'_>> = if settings.per_source {
        Some(&mut keep_source)
    } else {
        None
    };
    let points_m = engine.in_metres(points);
    // A model with bias terms: its bias at the stations too (the walks that apply none
    // refuse such a model: between stations, kept for later points).
    let biased = !settings.model.bias_terms().is_empty() && points.is_empty() && !keep;
    let (mut covariances, mut at_points, kept, bias) = if biased {
        let (covariances, bias) = boresight_uncertainty::propagate_biased(
            &settings.model,
            &settings.field,
            &survey,
            per_source,
        )
        .map_err(PipelineError::Uncertainty)?;
        let per_m = 1.0 / engine.to_m;
        let bias = bias.into_iter().map(|b| b.map(|x| x * per_m)).collect();
        (covariances, Vec::new(), None, Some(bias))
    } else {
        let (covariances, at_points, kept) = boresight_uncertainty::propagate_kept(
            &settings.model,
            &settings.field,
            &survey,
            per_source,
            &points_m,
            keep,
        )
        .map_err(PipelineError::Uncertainty)?;
        (covariances, at_points, kept, None)
    };
    engine.to_units(&mut covariances);
    engine.to_units(&mut at_points);
    Ok((
        PositionUncertainty {
            covariances,
            sources,
            own: None,
            bias,
        },
        at_points,
        kept.map(|k| (engine, k)),
    ))
}

/// Where each point of the trajectory's arc stands: `Err(k)` at station k, `Ok(i)` the
/// `i`-th of the points between stations (returned with them).
#[allow(clippy::type_complexity)] // the map and the points it maps to
pub(crate) fn arc_points(
    trajectory: &Trajectory,
    points: &[boresight_survey::Point],
) -> (Vec<Result<usize, usize>>, Vec<Virtual>) {
    let md = trajectory.stations().md();
    let mut at = Vec::with_capacity(points.len());
    let mut between = Vec::new();
    for p in points {
        // The last station at or above the point.
        let k = md.partition_point(|&m| m <= p.md).saturating_sub(1);
        if md[k] == p.md || k + 1 >= md.len() {
            at.push(Err(k));
        } else {
            at.push(Ok(between.len()));
            between.push(Virtual {
                interval: k,
                md: p.md,
                inc: p.inc,
                azi: p.azi,
                tvd: p.tvd,
            });
        }
    }
    (at, between)
}

/// The covariance at points of the trajectory's arc (`Trajectory::at_mds`,
/// `with_step`): at a station, the station's; between two, that of a survey station
/// there. Also the stations' own.
pub fn uncertainty_at_points(
    trajectory: &Trajectory,
    settings: &UncertaintySettings,
    points: &[boresight_survey::Point],
) -> Result<(PositionUncertainty, Vec<Covariance>), PipelineError> {
    let (at, between) = arc_points(trajectory, points);
    let (u, at_points) = position_uncertainty_at(trajectory, settings, &between)?;
    let rows = at
        .iter()
        .map(|r| match r {
            Ok(i) => at_points[*i],
            Err(k) => u.covariances[*k],
        })
        .collect();
    Ok((u, rows))
}
