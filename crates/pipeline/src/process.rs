//! A probe log to a trajectory: samples -> stations -> angles -> QC -> minimum curvature
//! -> (optionally) position uncertainty.

use std::path::{Path, PathBuf};

use boresight_reader::{Log, ReadOptions, ReadReport};
use boresight_solver::msa::{MsaFit, MsaStation};
use boresight_solver::{QcFlag, QcFlags, QcLimits, Solver, StationSolution};
use boresight_stations::{
    DepthBinner, RawStation, StationConfig, StationFinder, StillDetector, WindowEstimator,
};

use crate::solve::solve_bodies;
use crate::window::ToolfaceFree;
use boresight_survey::{Method, Station, Stations, TieIn, Trajectory};
use boresight_types::{Sample, Units};

use crate::PipelineError;
use crate::own_uncertainty::OwnModel;
use crate::run_median::{RunMedian, with_run_median};
use crate::setup::ReferenceField;
use crate::uncertainty::{
    PositionUncertainty, Toolface, UncertaintySettings, position_uncertainty,
};

/// Where stations come from (docs/model.md#stations).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum StationMode {
    /// Where the tool stood still.
    #[default]
    Stops,
    /// One per this many metres of depth while the tool moves.
    Every(f64),
}

impl StationMode {
    /// `stops` or `every:M` (M metres of depth, positive), as a front end spells it.
    pub fn parse(text: &str) -> Result<StationMode, String> {
        match text.trim() {
            "stops" => Ok(StationMode::Stops),
            t => match t.strip_prefix("every:").map(|m| m.trim().parse::<f64>()) {
                Some(Ok(m)) if m.is_finite() && m > 0.0 => Ok(StationMode::Every(m)),
                Some(_) => Err(format!(
                    "'{t}': the bin length M of every:M must be positive"
                )),
                None => Err("expected 'stops' or 'every:M' (M metres of depth)".into()),
            },
        }
    }
}

/// Everything that is the same for every log of a run. Angles in radians.
#[derive(Debug, Clone)]
pub struct Settings {
    /// The sensor model and north reference.
    pub solver: Solver,
    /// The reference field the run was set up with (the solver's north and the limits'
    /// values come from it), for saying where each value came from.
    pub reference: ReferenceField,
    /// Where the probe model came from (its calibration file), for the outputs' metadata;
    /// `None`: an ideal orthogonal probe.
    pub calibration: Option<PathBuf>,
    /// QC: the reference field and tolerances.
    pub limits: QcLimits,
    /// How the log is read.
    pub read: ReadOptions,
    /// How stills are found.
    pub detect: StationConfig,
    /// Stills or depth bins.
    pub mode: StationMode,
    /// The known point the trajectory starts from.
    pub tie_in: TieIn,
    /// Vertical-section azimuth; None: the closure azimuth at TD.
    pub vs_azimuth: Option<f64>,
    /// The length unit of MDs and positions.
    pub units: Units,
    /// How the path between stations is modelled.
    pub method: Method,
    /// Correct the field by multi-station analysis (docs/model.md#multi-station-analysis)
    /// against the reference of `limits`.
    pub msa: bool,
    /// Evaluate an error model along the trajectory.
    pub uncertainty: Option<UncertaintySettings>,
}

impl Settings {
    /// The defaults of `boresight process` around a solver: stations at stops, QC against
    /// 1 g only, minimum curvature from the origin, metres.
    pub fn new(solver: Solver) -> Settings {
        Settings {
            solver,
            reference: ReferenceField::unknown(),
            calibration: None,
            limits: QcLimits::default(),
            read: ReadOptions::default(),
            detect: StationConfig::default(),
            mode: StationMode::Stops,
            tie_in: TieIn::default(),
            vs_azimuth: None,
            units: Units::M,
            method: Method::MinimumCurvature,
            msa: false,
            uncertainty: None,
        }
    }
}

/// A station with its solution and its QC flags.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolvedStation {
    /// The averaged raw readings.
    pub raw: RawStation,
    /// What QC flagged.
    pub flags: QcFlags,
    /// The solution of the corrected field when multi-station analysis is on.
    pub solution: StationSolution,
    /// The solution before the multi-station correction (`azi_raw`), when it is on.
    pub uncorrected: Option<StationSolution>,
}

/// A processed log. The trajectory is in the settings' units; its first row is the tie-in
/// when that was inserted above the first station (it then has no station).
#[derive(Debug)]
pub struct Processed {
    /// The stations, in MD order.
    pub stations: Vec<SolvedStation>,
    /// Their trajectory (the tie-in first when it was inserted).
    pub trajectory: Trajectory,
    /// What the read found besides the samples.
    pub report: ReadReport,
    /// The multi-station fit, when `Settings::msa` asked for one.
    pub msa: Option<MsaFit>,
    /// The covariance of every row of the trajectory, when `Settings::uncertainty` asked
    /// for an error model.
    pub uncertainty: Option<PositionUncertainty>,
    /// What B_total and dip were checked against where the reference field gave no value.
    pub run_median: Option<RunMedian>,
}

impl Processed {
    /// Whether any station was flagged.
    pub fn flagged(&self) -> bool {
        self.stations.iter().any(|s| !s.flags.is_empty())
    }

    /// Rows of the trajectory before the first station (the inserted tie-in).
    pub fn tie_in_rows(&self) -> usize {
        self.trajectory.len() - self.stations.len()
    }
}

/// Streams a log through a station finder; `each` sees every sample on the way (for
/// progress, spans and gaps). Shared by process, calibrate and inspect.
pub fn find_stations(
    log: &Log,
    read: &ReadOptions,
    mut finder: StationFinder,
    each: &mut dyn FnMut(&Sample),
) -> Result<(Vec<RawStation>, ReadReport), PipelineError> {
    let mut found = Vec::new();
    let report = log.read(read, &mut |s| {
        each(&s);
        finder.push(s, &mut |st| found.push(st));
    })?;
    finder.finish(report.truncation.is_some(), &mut |st| found.push(st));
    Ok((found, report))
}

/// How far the read of a log has got: told every [`ReadProgress::EVERY`] samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadProgress {
    /// Samples read since the last report.
    pub samples: u64,
    /// The time of the latest sample, ns: against [`Log::time_span`], the fraction done.
    pub t_ns: i64,
}

impl ReadProgress {
    /// Samples between two reports.
    pub const EVERY: u64 = 65_536;
}

/// Finds the stations of a log the way the settings say; `progress` is told every
/// [`ReadProgress::EVERY`] samples how many more were read and where in time the read is.
pub fn detect_stations(
    log: &Log,
    settings: &Settings,
    progress: &mut dyn FnMut(ReadProgress),
) -> Result<(Vec<RawStation>, ReadReport), PipelineError> {
    // Stations that do not depend on toolface (docs/model.md#stations-while-moving): every depth bin, and a still
    // in which the tool turned.
    let estimator: std::sync::Arc<dyn WindowEstimator> =
        std::sync::Arc::new(ToolfaceFree::new(settings.solver.clone()));
    let finder = match settings.mode {
        StationMode::Stops => {
            StationFinder::Stills(StillDetector::with_estimator(settings.detect, estimator))
        }
        StationMode::Every(bin) => {
            StationFinder::DepthBins(DepthBinner::with_estimator(bin, settings.detect, estimator))
        }
    };
    let mut count = 0u64;
    find_stations(log, &settings.read, finder, &mut |sample| {
        count += 1;
        if count.is_multiple_of(ReadProgress::EVERY) {
            progress(ReadProgress {
                samples: ReadProgress::EVERY,
                t_ns: sample.t_ns,
            });
        }
    })
}

/// The stations of a run, solved and flagged, and their trajectory.
#[derive(Debug)]
pub struct Surveyed {
    /// The stations, in MD order.
    pub stations: Vec<SolvedStation>,
    /// Their trajectory.
    pub trajectory: Trajectory,
    /// The multi-station fit, when asked for.
    pub msa: Option<MsaFit>,
    /// What B_total and dip were checked against where the reference field gave no value.
    pub run_median: Option<RunMedian>,
}

/// Solves the stations (ordered by MD: a run out of the hole surveys upward), corrects
/// their field by multi-station analysis when asked (docs/model.md#multi-station-analysis: one fit over the run,
/// applied to every station, flagged ones too), flags them, and computes the trajectory
/// in the settings' units. `path` names the log in errors.
pub fn solve_and_survey(
    path: &Path,
    mut raw: Vec<RawStation>,
    settings: &Settings,
) -> Result<Surveyed, PipelineError> {
    let path_buf = || path.to_path_buf();
    if raw.is_empty() {
        return Err(PipelineError::NoStations { path: path_buf() });
    }
    if raw.iter().any(|s| s.md.is_none()) {
        return Err(PipelineError::NoDepth {
            path: path_buf(),
            columns: Vec::new(),
        });
    }
    let md_of = |s: &RawStation| s.md.unwrap_or(f64::NAN);
    raw.sort_by(|a, b| md_of(a).total_cmp(&md_of(b)));
    let body: Vec<MsaStation> = raw
        .iter()
        .map(|s| {
            let (g, m) = settings.solver.body_vectors(&s.accel, &s.mag);
            MsaStation {
                g,
                m,
                skip: s.truncated,
            }
        })
        .collect();
    let (msa, solutions) = solve_bodies(&body, &settings.solver, &settings.limits, settings.msa)
        .map_err(|source| PipelineError::Msa {
            path: path_buf(),
            source,
        })?;
    let (limits, run_median) =
        with_run_median(&settings.limits, solutions.iter().map(|(s, _)| &s.angles));
    let scale = settings.units.per_metre();
    let mut solved = Vec::with_capacity(raw.len());
    let mut survey = Vec::with_capacity(raw.len());
    for (s, (sol, uncorrected)) in raw.into_iter().zip(solutions) {
        let mut flags = limits.check(&sol.angles);
        if s.noisy {
            flags.insert(QcFlag::Noisy);
        }
        if s.truncated {
            flags.insert(QcFlag::Truncated);
        }
        if s.moving {
            flags.insert(QcFlag::Moving);
        }
        let md = md_of(&s) * scale;
        if let Some(last) = survey.last().map(|p: &Station| p.md)
            && md - last < 1e-6
        {
            return Err(PipelineError::DuplicateMd {
                path: path_buf(),
                md,
                t_s: s.t_start_ns as f64 * 1e-9,
            });
        }
        survey.push(Station {
            md,
            inc: sol.angles.inclination,
            azi: sol.azimuth,
        });
        solved.push(SolvedStation {
            raw: s,
            flags,
            solution: sol,
            uncorrected,
        });
    }
    let stations = Stations::from(survey).in_units(settings.units);
    let mut t =
        Trajectory::compute(stations, &settings.tie_in, settings.method).map_err(|source| {
            PipelineError::Survey {
                path: path_buf(),
                source,
            }
        })?;
    t.set_vs_azimuth(settings.vs_azimuth);
    Ok(Surveyed {
        stations: solved,
        trajectory: t,
        msa,
        run_median,
    })
}

/// The position uncertainty of a surveyed run: the settings' model, or one built for the
/// run's stations (the probe's own terms).
fn run_uncertainty(
    surveyed: &Surveyed,
    u: &UncertaintySettings,
    settings: &Settings,
) -> Result<PositionUncertainty, PipelineError> {
    let tie_in_rows = surveyed.trajectory.len() - surveyed.stations.len();
    // The Rev 0-2 sensor terms read each station's measured toolface, unless the settings
    // take the borehole's.
    let needs_toolface = !u
        .model
        .terms_using(boresight_uncertainty::StationVar::Tf)
        .is_empty();
    let toolface = match &u.toolface {
        Toolface::Absent if needs_toolface => Toolface::Measured(
            surveyed
                .stations
                .iter()
                .map(|s| s.solution.angles.toolface)
                .collect(),
        ),
        other => other.clone(),
    };
    match u.for_run(
        &settings.solver,
        &surveyed.stations,
        tie_in_rows,
        surveyed.msa.as_ref(),
    )? {
        None if !needs_toolface => position_uncertainty(&surveyed.trajectory, u),
        None => {
            let run = UncertaintySettings {
                toolface,
                ..u.clone()
            };
            position_uncertainty(&surveyed.trajectory, &run)
        }
        Some(OwnModel { model, replaced }) => {
            // The run's model moves into its settings and back: its given columns (five
            // per source per station) are not copied.
            let run = UncertaintySettings {
                model,
                own: None,
                toolface,
                ..u.clone()
            };
            let mut result = position_uncertainty(&surveyed.trajectory, &run)?;
            result.own = Some(OwnModel {
                model: run.model,
                replaced,
            });
            Ok(result)
        }
    }
}

/// One log through the whole pipeline, the error model too when the settings name one.
pub fn process_log(
    log: &Log,
    settings: &Settings,
    progress: &mut dyn FnMut(ReadProgress),
) -> Result<Processed, PipelineError> {
    let (raw, report) = detect_stations(log, settings, progress)?;
    let surveyed = solve_and_survey(log.path(), raw, settings).map_err(|e| match e {
        PipelineError::NoDepth { path, .. } => PipelineError::NoDepth {
            path,
            columns: report.columns.clone(),
        },
        e => e,
    })?;
    let uncertainty = match &settings.uncertainty {
        Some(u) => Some(
            run_uncertainty(&surveyed, u, settings).map_err(|e| match e {
                PipelineError::Uncertainty(source) => PipelineError::LogUncertainty {
                    path: log.path().to_path_buf(),
                    source: Box::new(source),
                },
                e => e,
            })?,
        ),
        None => None,
    };
    Ok(Processed {
        stations: surveyed.stations,
        trajectory: surveyed.trajectory,
        report,
        msa: surveyed.msa,
        uncertainty,
        run_median: surveyed.run_median,
    })
}
