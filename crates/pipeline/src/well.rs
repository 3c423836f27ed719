//! A wellbore's survey program (docs/model.md#survey-legs): the well file's legs read (station
//! lists, or raw logs processed as `process` would, in parallel), each leg's definitive
//! stations, joined into one trajectory from the slot (a sidetrack: its parent's program
//! down to the kick-off, then its own legs), and the position uncertainty across the legs.

use std::ops::Range;
use std::path::{Path, PathBuf};

use boresight_formats::{LegSource, WellField, WellFile, WellLeg, read_survey, read_well_file};
use boresight_solver::{QcLimits, SolveModel, Solver};
use boresight_survey::{Method, Stations, TieIn, Trajectory};
use boresight_types::{Share, Units};
use boresight_uncertainty::{Covariance, ErrorModel, LoadOptions};
use rayon::prelude::*;

use crate::setup::{FieldValues, ReferenceField, Site, UncertaintyOptions};
use crate::uncertainty::{EngineSurvey, Toolface, UncertaintySettings};
use crate::well_model::WellModel;
use crate::well_overlap::{LegAsRead, OverlapRow, overlaps};
use crate::{
    Log, PipelineError, Settings, StationMode, load_probe, position_uncertainty, process_log,
};

/// How a well's program is composed and evaluated.
#[derive(Debug, Clone)]
pub struct WellOptions {
    /// How the path between stations is modelled.
    pub method: Method,
    /// Vertical-section azimuth, rad; `None`: the closure azimuth at TD.
    pub vs_azimuth: Option<f64>,
    /// How the legs' tools are read.
    pub load: LoadOptions,
    /// The evaluation's options (gravity, latitude, ellipse σ).
    pub uncertainty: UncertaintyOptions,
    /// Overlap limits at this many σ of the two legs' difference.
    pub overlap_k: f64,
}

/// The overlap limits' default: 2σ of the difference (about 95 % of good runs within it,
/// were the tools' errors as large as their models say).
pub const DEFAULT_OVERLAP_K: f64 = 2.0;

impl Default for WellOptions {
    fn default() -> Self {
        WellOptions {
            method: Method::MinimumCurvature,
            vs_azimuth: None,
            load: LoadOptions::default(),
            uncertainty: UncertaintyOptions::default(),
            overlap_k: DEFAULT_OVERLAP_K,
        }
    }
}

/// One leg of a definitive survey: where it came from and which rows it gives.
#[derive(Debug, Clone)]
pub struct DefinitiveLeg {
    /// 1-based, down the whole program (a sidetrack's parent legs first).
    pub number: usize,
    /// The well file that lists it, and its number and line there.
    pub file: PathBuf,
    /// Its number in that file.
    pub number_in_file: usize,
    /// The line of its `[[leg]]`.
    pub line: usize,
    /// The name of the well of that file.
    pub well: String,
    /// Its stations' file (a station list or a raw log).
    pub source: PathBuf,
    /// Whether that file is a raw log (processed), not a station list.
    pub from_log: bool,
    /// Its tool, as the file names it.
    pub tool: Option<String>,
    /// Its run.
    pub run: Option<String>,
    /// Its tie to the leg above.
    pub share: Share,
    /// The trajectory rows it gives.
    pub rows: Range<usize>,
    /// Its tool's model and the field it is evaluated in, when the legs name tools.
    pub uncertainty: Option<UncertaintySettings>,
}

/// A wellbore's definitive survey: its trajectory, the leg of every row, the covariance of
/// every row when its legs name tools.
#[derive(Debug)]
pub struct WellSurvey {
    /// The well's name.
    pub name: String,
    /// Its well file.
    pub file: PathBuf,
    /// The joined trajectory, in the file's units.
    pub trajectory: Trajectory,
    /// Where it is tied in: the slot at the first station (the top well's, for a sidetrack).
    pub tie_in: TieIn,
    /// Rows of the trajectory before the first station (an inserted tie-in; part of leg 1).
    pub tie_in_rows: usize,
    /// The legs, shallow first.
    pub legs: Vec<DefinitiveLeg>,
    /// The field of the well file.
    pub reference: ReferenceField,
    /// The covariance of every row, in the file's units², when the legs name tools.
    pub covariances: Option<Vec<Covariance>>,
    /// The 1σ inclination and azimuth of every row (rad) under its leg's tool, when the
    /// legs name tools; an azimuth σ is NaN where the azimuth is undefined (vertical).
    pub angle_sigmas: Option<Vec<[f64; 2]>>,
    /// Every overlap station: a leg's own stations above its start against the leg above.
    pub overlaps: Vec<OverlapRow>,
    /// The well and its ancestors, nearest first, each with the MD (in this well's units)
    /// down to which this well's path is that ancestor's: the well itself first (at
    /// infinity), then its parent at the kick-off, the parent's parent at the parent's
    /// kick-off, ... Files are named by their canonical paths.
    pub lineage: Vec<(PathBuf, f64)>,
}

impl WellSurvey {
    /// The MD down to which this well and `other` follow one path (a common ancestor's):
    /// `None` when they have none in common.
    pub fn shared_path_md(&self, other: &WellSurvey) -> Option<f64> {
        crate::clearance::shared_path_md(&self.lineage, &other.lineage)
    }

    /// The leg that gives trajectory row `row`.
    pub fn leg_of_row(&self, row: usize) -> Option<&DefinitiveLeg> {
        self.legs.iter().find(|l| l.rows.contains(&row))
    }
}

/// A leg's definitive stations: MD in the top well's units, angles in degrees.
#[derive(Debug, Clone)]
struct LegStations {
    meta: DefinitiveLeg,
    md: Vec<f64>,
    inc: Vec<f64>,
    azi: Vec<f64>,
    /// Each station's measured toolface, rad: a processed log's solved φ, NaN where there
    /// is none (a station list, a kick-off station put on the parent's arc).
    toolface: Vec<f64>,
    /// All its stations, as read.
    read: LegAsRead,
}

/// A program read: its legs' definitive stations, its slot, its units, its lineage
/// ([`WellSurvey::lineage`]).
struct Program {
    legs: Vec<LegStations>,
    slot: [f64; 3],
    units: Units,
    lineage: Vec<(PathBuf, f64)>,
}

/// Composes the well file at `path` into its definitive survey, and evaluates its legs'
/// tools across the legs when they name them.
pub fn well_survey(path: &Path, options: &WellOptions) -> Result<WellSurvey, PipelineError> {
    let file = read_well_file(path)?;
    let reference = well_reference(&file)?;
    let mut chain = Vec::new();
    let program = program(&file, options, &mut chain)?;
    let units = program.units;
    let lineage = program.lineage.clone();
    let (mut md, mut inc, mut azi) = (Vec::new(), Vec::new(), Vec::new());
    let mut measured = Vec::new();
    let mut legs = Vec::with_capacity(program.legs.len());
    let mut as_read = Vec::with_capacity(program.legs.len());
    for (i, mut leg) in program.legs.into_iter().enumerate() {
        let start = md.len();
        md.append(&mut leg.md);
        inc.append(&mut leg.inc);
        azi.append(&mut leg.azi);
        leg.toolface.resize(md.len() - start, f64::NAN);
        measured.append(&mut leg.toolface);
        leg.meta.number = i + 1;
        leg.meta.rows = start..md.len();
        legs.push(leg.meta);
        as_read.push(leg.read);
    }
    let well_error = |message: String| PipelineError::Well {
        file: path.to_path_buf(),
        leg: None,
        message,
    };
    let (Some(&md0), Some(&inc0), Some(&azi0)) = (md.first(), inc.first(), azi.first()) else {
        return Err(well_error("no stations".into()));
    };
    let tie_in = TieIn {
        md: md0,
        inc: inc0.to_radians(),
        azi: azi0.to_radians(),
        tvd: program.slot[0],
        north: program.slot[1],
        east: program.slot[2],
    };
    let stations = Stations::from_degrees(md, inc, azi)
        .map_err(|e| well_error(e.to_string()))?
        .in_units(units);
    let mut trajectory = Trajectory::compute(stations, &tie_in, options.method)
        .map_err(|e| well_error(e.to_string()))?;
    trajectory.set_vs_azimuth(options.vs_azimuth);
    // Rows before the first station (none: the slot is at the first station).
    let shift = trajectory.len() - legs.last().map_or(0, |l| l.rows.end);
    for l in &mut legs {
        l.rows = if l.number == 1 {
            0..l.rows.end + shift
        } else {
            l.rows.start + shift..l.rows.end + shift
        };
    }
    let covariances = if legs.iter().all(|l| l.tool.is_some()) {
        // The file's latitude where the options give none (gyro terms).
        let mut evaluation = options.uncertainty;
        evaluation.latitude_deg = evaluation.latitude_deg.or(file.field.latitude_deg);
        for leg in &mut legs {
            leg.uncertainty = Some(leg_settings(leg, &reference, &options.load, &evaluation)?);
        }
        measured_toolface(&mut legs, &trajectory, &measured, shift)?;
        true
    } else {
        false
    };
    let field = legs
        .first()
        .and_then(|l| l.uncertainty.as_ref())
        .map(|u| u.field);
    let angle_sigmas = match &field {
        Some(field) => Some(row_angle_sigmas(&trajectory, &legs, field, path)?),
        None => None,
    };
    let pairs: Vec<(&DefinitiveLeg, &LegAsRead)> = legs.iter().zip(&as_read).collect();
    let overlaps = overlaps(
        &pairs,
        &trajectory,
        field.as_ref(),
        options.overlap_k,
        options.method,
        1.0 / units.per_metre(),
    )?;
    let mut well = WellSurvey {
        name: file.name,
        file: path.to_path_buf(),
        trajectory,
        tie_in,
        tie_in_rows: shift,
        legs,
        reference,
        covariances: None,
        angle_sigmas,
        overlaps,
        lineage,
    };
    if covariances {
        let in_file = |e: PipelineError| PipelineError::Well {
            file: path.to_path_buf(),
            leg: None,
            message: e.to_string(),
        };
        well.covariances = match WellModel::of_well(&well) {
            Some(WellModel::One(settings)) => Some(
                position_uncertainty(&well.trajectory, &settings)
                    .map_err(in_file)?
                    .covariances,
            ),
            Some(WellModel::Legs(legs)) => Some(
                WellModel::walk_legs(&legs, &well.trajectory, &[])
                    .map_err(in_file)?
                    .0,
            ),
            None => None,
        };
    }
    Ok(well)
}

/// The Rev 0-2 tools' toolface in a well (docs/model.md#the-toolface-of-the-rev-0-2-terms):
/// unless the borehole's is asked for, a log leg's stations read their measured toolface
/// (`measured`, one per station row, NaN where there is none). A leg whose tool reads the
/// toolface and whose stations have none (a station list) is refused, naming it. The
/// other rows (read by no tool) take the borehole's.
fn measured_toolface(
    legs: &mut [DefinitiveLeg],
    trajectory: &Trajectory,
    measured: &[f64],
    tie_in_rows: usize,
) -> Result<(), PipelineError> {
    let reads = |l: &DefinitiveLeg| {
        l.uncertainty.as_ref().is_some_and(|u| {
            u.toolface == Toolface::Absent
                && !u
                    .model
                    .terms_using(boresight_uncertainty::StationVar::Tf)
                    .is_empty()
        })
    };
    if !legs.iter().any(reads) {
        return Ok(());
    }
    for leg in legs.iter().filter(|l| reads(l)) {
        let rows = leg.rows.start.max(tie_in_rows) - tie_in_rows..leg.rows.end - tie_in_rows;
        if measured[rows].iter().any(|t| !t.is_finite()) {
            let model = &leg.uncertainty.as_ref().map(|u| &u.model);
            let (id, terms) = model.map_or((String::new(), Vec::new()), |m| {
                (
                    m.id.clone(),
                    m.terms_using(boresight_uncertainty::StationVar::Tf),
                )
            });
            return Err(PipelineError::WellLeg {
                file: leg.file.clone(),
                leg: leg.number_in_file,
                line: leg.line,
                source: Box::new(PipelineError::Uncertainty(
                    boresight_uncertainty::UncertaintyError::NoToolface { model: id, terms },
                )),
            });
        }
    }
    let stations = trajectory.stations();
    let borehole = boresight_uncertainty::borehole_toolface(
        &stations.inc_radians()[tie_in_rows..],
        &stations.azi_radians()[tie_in_rows..],
    );
    let column: Vec<f64> = measured
        .iter()
        .zip(&borehole)
        .map(|(m, b)| if m.is_finite() { *m } else { *b })
        .collect();
    for leg in legs.iter_mut() {
        if let Some(u) = leg.uncertainty.as_mut()
            && u.toolface == Toolface::Absent
        {
            u.toolface = Toolface::Measured(column.clone());
        }
    }
    Ok(())
}

/// Each row's 1σ inclination and azimuth under its leg's tool.
fn row_angle_sigmas(
    trajectory: &Trajectory,
    legs: &[DefinitiveLeg],
    field: &boresight_uncertainty::Field,
    path: &Path,
) -> Result<Vec<[f64; 2]>, PipelineError> {
    let engine = EngineSurvey::for_legs(
        trajectory,
        legs.iter().filter_map(|l| l.uncertainty.as_ref()),
    )?;
    let mut sigmas = vec![[0.0; 2]; trajectory.len()];
    for leg in legs {
        let (Some(settings), false) = (&leg.uncertainty, leg.rows.is_empty()) else {
            continue;
        };
        // The whole survey (each station's interval above is its own), its rows kept.
        let errors = boresight_uncertainty::angle_errors(&settings.model, field, &engine.survey())
            .map_err(|e| PipelineError::Well {
                file: path.to_path_buf(),
                leg: Some((leg.number, leg.line)),
                message: format!("error model: {e}"),
            })?;
        let r = leg.rows.clone();
        let rows: Vec<usize> = r.clone().collect();
        sigmas[r].copy_from_slice(&errors.rows(&rows).sigmas());
    }
    Ok(sigmas)
}

/// The reference field of a well file's `[field]`.
fn well_reference(file: &WellFile) -> Result<ReferenceField, PipelineError> {
    let f: &WellField = &file.field;
    let site = match (f.site, f.date) {
        (Some([lat, lon, alt]), Some(date)) => Some(Site {
            latitude_deg: lat,
            longitude_deg: lon,
            altitude_m: alt,
            date,
        }),
        (None, None) => None,
        _ => {
            return Err(PipelineError::Well {
                file: file.path.clone(),
                leg: None,
                message: "`field.site` and `field.date` go together (the WMM field needs both)"
                    .into(),
            });
        }
    };
    let values = FieldValues {
        gravity_g: f
            .gravity_mps2
            .map(|g| g / boresight_types::STANDARD_GRAVITY),
        b_total_nt: f.b_total_nt,
        dip_deg: f.dip_deg,
        declination_deg: f.declination_deg,
        grid_convergence_deg: f.grid_convergence_deg,
        site,
    };
    let reference = ReferenceField::resolve(&values).map_err(|e| PipelineError::Well {
        file: file.path.clone(),
        leg: None,
        message: format!("[field]: {e}"),
    })?;
    Ok(reference)
}

/// A leg's tool and the field it is evaluated in.
fn leg_settings(
    leg: &DefinitiveLeg,
    reference: &ReferenceField,
    load: &LoadOptions,
    evaluation: &UncertaintyOptions,
) -> Result<UncertaintySettings, PipelineError> {
    let in_leg = |source: PipelineError| PipelineError::WellLeg {
        file: leg.file.clone(),
        leg: leg.number_in_file,
        line: leg.line,
        source: Box::new(source),
    };
    let tool = leg.tool.as_deref().unwrap_or_default();
    // A tool that names a file is relative to the well file, as every path in it.
    let beside = leg.file.parent().map(|d| d.join(tool));
    let name = match &beside {
        Some(p) if p.is_file() => p.to_string_lossy().into_owned(),
        _ => tool.to_string(),
    };
    let model = ErrorModel::find_with_options(&name, load)
        .map_err(|e| in_leg(PipelineError::ErrorModel(e)))?;
    UncertaintySettings::new(model, reference, evaluation)
        .map_err(|e| in_leg(PipelineError::Setup(e)))
}

/// The program of a well file: a sidetrack's parent's down to the kick-off, then its own
/// legs' definitive stations. `chain`: the files above it, to refuse a cycle of parents.
fn program(
    file: &WellFile,
    options: &WellOptions,
    chain: &mut Vec<PathBuf>,
) -> Result<Program, PipelineError> {
    let me = std::fs::canonicalize(&file.path).unwrap_or_else(|_| file.path.clone());
    if chain.contains(&me) {
        let names: Vec<String> = chain.iter().map(|p| p.display().to_string()).collect();
        return Err(PipelineError::Well {
            file: file.path.clone(),
            leg: None,
            message: format!(
                "a cycle of parents: {} -> {}",
                names.join(" -> "),
                me.display()
            ),
        });
    }
    chain.push(me.clone());
    let mut lineage = vec![(me, f64::INFINITY)];
    let (mut legs, slot, from) = match &file.parent {
        None => (Vec::new(), file.slot, None),
        Some(sidetrack) => {
            let parent = read_well_file(&sidetrack.file).map_err(|e| PipelineError::Well {
                file: file.path.clone(),
                leg: None,
                message: format!("parent (line {}): {e}", sidetrack.line),
            })?;
            let above = program(&parent, options, chain)?;
            let factor = above.units.factor_to(file.units);
            for (i, (ancestor, md)) in above.lineage.iter().enumerate() {
                let md = if i == 0 {
                    sidetrack.kick_off
                } else {
                    md * factor
                };
                lineage.push((ancestor.clone(), md));
            }
            let (legs, slot) = cut_at_kick_off(above, file, sidetrack.kick_off, options)?;
            (legs, slot, Some(sidetrack.kick_off))
        }
    };
    chain.pop();
    let read: Vec<Result<LegStations, PipelineError>> = file
        .legs
        .par_iter()
        .map(|leg| read_leg(file, leg))
        .collect();
    let mut above_to = from;
    for (leg, stations) in file.legs.iter().zip(read) {
        let mut stations = stations?;
        let fault = |message: String| PipelineError::Well {
            file: file.path.clone(),
            leg: Some((leg.number, leg.line)),
            message,
        };
        let last = stations.md.last().copied().unwrap_or(f64::NAN);
        let to = leg.to.unwrap_or(last);
        let keep: Vec<usize> = (0..stations.md.len())
            .filter(|&k| {
                let m = stations.md[k];
                m <= to && above_to.is_none_or(|a| m > a)
            })
            .collect();
        if keep.is_empty() {
            let first = stations.md.first().copied().unwrap_or(f64::NAN);
            return Err(fault(match above_to {
                Some(a) if last <= a => format!(
                    "its stations end at MD {last}, above {a} where the leg above ends: legs go shallow first"
                ),
                Some(a) => format!(
                    "no station between MD {a} (exclusive) and {to}: its stations run {first} to {last}"
                ),
                None => format!("no station above its `to` ({to}): its stations start at {first}"),
            }));
        }
        stations.read = LegAsRead {
            md: stations.md.clone(),
            inc: stations.inc.clone(),
            azi: stations.azi.clone(),
            toolface: stations.toolface.clone(),
        };
        for column in [
            &mut stations.md,
            &mut stations.inc,
            &mut stations.azi,
            &mut stations.toolface,
        ] {
            *column = keep
                .iter()
                .map(|&k| column.get(k).copied().unwrap_or(f64::NAN))
                .collect();
        }
        above_to = Some(to);
        legs.push(stations);
    }
    Ok(Program {
        legs,
        slot,
        units: file.units,
        lineage,
    })
}

/// A parent's program in the sidetrack's units, cut at the kick-off: its stations above
/// it, and a station at the kick-off on its arc (in the parent's last leg there).
fn cut_at_kick_off(
    above: Program,
    file: &WellFile,
    kick_off: f64,
    options: &WellOptions,
) -> Result<(Vec<LegStations>, [f64; 3]), PipelineError> {
    let factor = above.units.factor_to(file.units);
    let fault = |message: String| PipelineError::Well {
        file: file.path.clone(),
        leg: None,
        message,
    };
    let mut legs = above.legs;
    for leg in &mut legs {
        for m in leg.md.iter_mut().chain(&mut leg.read.md) {
            *m *= factor;
        }
    }
    let slot = above.slot.map(|v| v * factor);
    let md: Vec<f64> = legs.iter().flat_map(|l| l.md.iter().copied()).collect();
    let inc: Vec<f64> = legs.iter().flat_map(|l| l.inc.iter().copied()).collect();
    let azi: Vec<f64> = legs.iter().flat_map(|l| l.azi.iter().copied()).collect();
    let (Some(&top), Some(&td)) = (md.first(), md.last()) else {
        return Err(fault("the parent has no stations".into()));
    };
    if !(top..=td).contains(&kick_off) {
        return Err(fault(format!(
            "kick-off at MD {kick_off} is not on the parent (its stations run {top} to {td})"
        )));
    }
    let tie = TieIn {
        md: top,
        inc: inc[0].to_radians(),
        azi: azi[0].to_radians(),
        tvd: slot[0],
        north: slot[1],
        east: slot[2],
    };
    let stations = Stations::from_degrees(md, inc, azi)
        .map_err(|e| fault(format!("parent: {e}")))?
        .in_units(file.units);
    let parent = Trajectory::compute(stations, &tie, options.method)
        .map_err(|e| fault(format!("parent: {e}")))?;
    let at = parent
        .at_md(kick_off)
        .map_err(|e| fault(format!("parent at the kick-off: {e}")))?;
    for leg in &mut legs {
        let keep = leg.md.iter().take_while(|&&m| m < kick_off).count();
        leg.md.truncate(keep);
        leg.inc.truncate(keep);
        leg.azi.truncate(keep);
        leg.toolface.truncate(keep);
    }
    legs.retain(|l| !l.md.is_empty());
    match legs.last_mut() {
        Some(last) => {
            last.md.push(kick_off);
            last.inc.push(at.inc.to_degrees());
            last.azi.push(at.azi.to_degrees());
            last.toolface.push(f64::NAN);
        }
        None => return Err(fault("the kick-off is the parent's first station".into())),
    }
    Ok((legs, slot))
}

/// A leg's stations, in its well file's units: a station list read, or a raw log
/// processed.
fn read_leg(file: &WellFile, leg: &WellLeg) -> Result<LegStations, PipelineError> {
    let in_leg = |source: PipelineError| PipelineError::WellLeg {
        file: file.path.clone(),
        leg: leg.number,
        line: leg.line,
        source: Box::new(source),
    };
    let from_log = matches!(leg.source, LegSource::Log { .. });
    let (source, md, inc, azi, toolface) = match &leg.source {
        LegSource::Survey(path) => {
            let mut survey = read_survey(path).map_err(|e| in_leg(e.into()))?;
            survey.convert_to(file.units);
            let none = vec![f64::NAN; survey.md.len()];
            (path.clone(), survey.md, survey.inc, survey.azi, none)
        }
        LegSource::Log {
            path,
            calibration,
            stations,
            msa,
        } => {
            let settings = log_settings(file, calibration.as_deref(), stations.as_deref(), *msa)
                .map_err(in_leg)?;
            let log = Log::open(path).map_err(|e| in_leg(e.into()))?;
            let run = process_log(&log, &settings, &mut |_| {}).map_err(in_leg)?;
            let rows = run.tie_in_rows();
            let s = run.trajectory.stations();
            let degrees = |v: Vec<f64>| v.into_iter().skip(rows).map(f64::to_degrees).collect();
            (
                path.clone(),
                s.md()[rows..].to_vec(),
                degrees(s.inc_radians()),
                degrees(s.azi_radians()),
                run.stations
                    .iter()
                    .map(|s| s.solution.angles.toolface)
                    .collect(),
            )
        }
    };
    Ok(LegStations {
        meta: DefinitiveLeg {
            number: leg.number,
            file: file.path.clone(),
            number_in_file: leg.number,
            line: leg.line,
            well: file.name.clone(),
            source,
            from_log,
            tool: leg.tool.clone(),
            run: leg.run.clone(),
            share: leg.share,
            rows: 0..0,
            uncertainty: None,
        },
        md,
        inc,
        azi,
        toolface,
        read: LegAsRead::default(),
    })
}

/// The settings `process` would use on a leg's log: its probe, the well's field, its
/// station mode and multi-station analysis, the well's units.
fn log_settings(
    file: &WellFile,
    calibration: Option<&Path>,
    stations: Option<&str>,
    msa: bool,
) -> Result<Settings, PipelineError> {
    let reference = well_reference(file)?;
    let probe = match calibration {
        Some(path) => load_probe(path)?,
        None => boresight_solver::ProbeModel::ideal(),
    };
    let solver = Solver::new(probe, SolveModel::Exact, reference.north()).map_err(|source| {
        PipelineError::Probe {
            path: calibration.map(Path::to_path_buf).unwrap_or_default(),
            source,
        }
    })?;
    let mode = match stations {
        None => StationMode::Stops,
        Some(text) => StationMode::parse(text).map_err(|message| PipelineError::Well {
            file: file.path.clone(),
            leg: None,
            message: format!("`stations`: {message}"),
        })?,
    };
    let mut settings = Settings::new(solver);
    settings.limits = reference.qc_limits(QcLimits::default());
    settings.reference = reference;
    settings.calibration = calibration.map(Path::to_path_buf);
    settings.mode = mode;
    settings.msa = msa;
    settings.units = file.units;
    Ok(settings)
}
