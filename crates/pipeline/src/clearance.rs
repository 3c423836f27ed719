//! Anti-collision (docs/model.md#clearance): a reference well against offset wells, each with its
//! position uncertainty from the same error model; the closest approach, pedal-curve radii
//! and separation factor at every reference station.

use boresight_survey::{Station, Stations, TieIn, Trajectory};
use boresight_types::{M_PER_IN, Units};
use boresight_uncertainty::Covariance;
use boresight_uncertainty::clearance::{
    Approach, OffsetIndex, SeparationRule, Well, approach, closest,
};
use boresight_uncertainty::{TieOn, Virtual};
use rayon::prelude::*;

use crate::clearance_between::{Offset, Reference, minima_between};
use crate::kept_uncertainty::keep_uncertainty;
use crate::well_model::WellModel;
use crate::{PipelineError, UncertaintySettings};

/// The separation factor's terms as people give them, whatever the wells' unit: k, the
/// project-ahead uncertainty and the surface margin in metres, the hole diameters in inches
/// (docs/model.md#clearance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClearanceSettings {
    /// k, the scaling factor.
    pub k: f64,
    /// σ_pa, the project-ahead uncertainty, m.
    pub sigma_pa_m: f64,
    /// S_m, the surface margin, m.
    pub surface_margin_m: f64,
    /// The reference well's hole diameter, inches.
    pub ref_hole_in: f64,
    /// The offset wells' hole diameter, inches.
    pub offset_hole_in: f64,
}

impl Default for ClearanceSettings {
    /// The ISCWSA separation rule (SPE 187073): k = 3.5, σ_pa = 0.5 m, S_m = 0.3 m; hole
    /// diameters 0 until given.
    fn default() -> Self {
        Self {
            k: 3.5,
            sigma_pa_m: 0.5,
            surface_margin_m: 0.3,
            ref_hole_in: 0.0,
            offset_hole_in: 0.0,
        }
    }
}

impl ClearanceSettings {
    /// The rule in the wells' length unit: the one conversion of these lengths.
    pub fn rule(&self, units: Units) -> SeparationRule {
        let per_m = units.per_metre();
        SeparationRule {
            k: self.k,
            sigma_pa: self.sigma_pa_m * per_m,
            surface_margin: self.surface_margin_m * per_m,
            hole_radii: 0.5 * (self.ref_hole_in + self.offset_hole_in) * M_PER_IN * per_m,
        }
    }
}

/// An offset well: its name (for the output's `offset` column) and its trajectory, tied in
/// at its own slot; its own uncertainty model when it has one (a well file's program), and
/// the kick-off when it is known to be a sidetrack of the reference.
#[derive(Debug, Clone)]
pub struct OffsetWell {
    /// The well's name.
    pub name: String,
    /// Its trajectory, in the reference's length unit.
    pub trajectory: Trajectory,
    /// How its uncertainty is evaluated; `None`: the run's model.
    pub model: Option<WellModel>,
    /// It leaves the reference at this MD: its stations above are the reference's and are
    /// not compared. `None`: found from the two wells' lineages, else a sidetrack is
    /// recognised by a first station on the reference's path.
    pub kick_off: Option<f64>,
    /// The well and its ancestors with the MDs down to which it follows each
    /// ([`crate::WellSurvey::lineage`]); empty for a survey.
    pub lineage: Vec<(std::path::PathBuf, f64)>,
}

/// The MD down to which two wells of these lineages follow one path (a common ancestor's),
/// `None` when they have none in common ([`crate::WellSurvey::lineage`]).
pub fn shared_path_md(
    a: &[(std::path::PathBuf, f64)],
    b: &[(std::path::PathBuf, f64)],
) -> Option<f64> {
    a.iter().find_map(|(file, mine)| {
        let (_, theirs) = b.iter().find(|(f, _)| f == file)?;
        let md = mine.min(*theirs);
        md.is_finite().then_some(md)
    })
}

impl OffsetWell {
    /// A survey under the run's model, a sidetrack recognised by its first station.
    pub fn survey(name: String, trajectory: Trajectory) -> Self {
        OffsetWell {
            name,
            trajectory,
            model: None,
            kick_off: None,
            lineage: Vec::new(),
        }
    }
}

/// The clearance of one offset: a row per reference station (below the kick-off, for a
/// sidetrack of the reference), and a row at each minimum of the SF between stations.
#[derive(Debug, Clone)]
pub struct OffsetClearance {
    /// The offset's name.
    pub name: String,
    /// A sidetrack of the reference: the MD where it leaves it. Both wells' uncertainty is
    /// taken as zero there, and reference stations above it are not compared.
    pub kick_off: Option<f64>,
    /// One per reference station compared, and the minima between them, in MD order.
    pub rows: Vec<ClearanceRow>,
}

impl OffsetClearance {
    /// The row of least separation factor.
    pub fn minimum(&self) -> Option<&ClearanceRow> {
        self.rows
            .iter()
            .min_by(|a, b| a.approach.sf.total_cmp(&b.approach.sf))
    }
}

/// One reference station against one offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClearanceRow {
    /// The reference station's MD.
    pub ref_md: f64,
    /// Its TVD.
    pub ref_tvd: f64,
    /// Its north coordinate.
    pub ref_north: f64,
    /// Its east coordinate.
    pub ref_east: f64,
    /// The closest approach of the offset to it, and the separation factor there.
    pub approach: Approach,
    /// A point between reference stations (the SF's minimum there), not a station: its
    /// MD and position are on the reference's arc, its covariance as at a station there.
    pub between: bool,
}

/// An offset whose first station lies on the reference at the same MD, within this
/// distance (in the run's units), is a sidetrack of it.
const ON_THE_REFERENCE: f64 = 0.01;

/// The trajectory's columns as the clearance reads them (angles in radians).
struct Columns {
    md: Vec<f64>,
    inc: Vec<f64>,
    azi: Vec<f64>,
    covariance: Vec<Covariance>,
}

impl Columns {
    fn of(t: &Trajectory, covariance: Vec<Covariance>) -> Self {
        let s = t.stations();
        Columns {
            md: s.md().to_vec(),
            inc: s.inc_radians(),
            azi: s.azi_radians(),
            covariance,
        }
    }

    fn well<'a>(&'a self, t: &'a Trajectory) -> Well<'a> {
        Well {
            md: &self.md,
            inc: &self.inc,
            azi: &self.azi,
            north: t.north(),
            east: t.east(),
            tvd: t.tvd(),
            covariance: &self.covariance,
        }
    }
}

/// The reference from `kick_off` down, tied in there (its position and direction on the
/// reference's arc), so that its uncertainty starts from zero at the kick-off.
fn below(reference: &Trajectory, kick_off: f64) -> Result<Trajectory, PipelineError> {
    let survey = |source| PipelineError::Survey {
        path: "reference".into(),
        source,
    };
    let at = reference.at_md(kick_off).map_err(survey)?;
    let s = reference.stations();
    let below: Vec<Station> = (0..s.len())
        .filter_map(|k| s.get(k))
        .filter(|st| st.md > kick_off)
        .collect();
    let stations = Stations::from(below).in_units(reference.units());
    let tie_in = TieIn {
        md: at.md,
        inc: at.inc,
        azi: at.azi,
        tvd: at.tvd,
        north: at.north,
        east: at.east,
    };
    Trajectory::compute(stations, &tie_in, reference.method()).map_err(survey)
}

/// The clearance of every offset from the reference, offsets and stations in parallel.
/// Every well is in the reference's length unit (refused otherwise), and so are the rule's
/// lengths; covariances are in that unit².
pub fn clearance(
    reference: &Trajectory,
    offsets: &[OffsetWell],
    uncertainty: &UncertaintySettings,
    rule: &SeparationRule,
) -> Result<Vec<OffsetClearance>, PipelineError> {
    let offsets: Vec<&OffsetWell> = offsets.iter().collect();
    let model = WellModel::One(uncertainty.clone());
    clearance_of(reference, (&model, &[]), &offsets, &model, rule)
}

/// [`clearance`] of wells each with its own model where it has one (a well file's
/// program): the reference (an [`OffsetWell`] for its model and lineage) under its model,
/// an offset without a model of its own under `run_model`; two wells whose lineages share
/// a path compared from where they part.
pub fn clearance_with(
    reference: &OffsetWell,
    offsets: &[OffsetWell],
    run_model: &WellModel,
    rule: &SeparationRule,
) -> Result<Vec<OffsetClearance>, PipelineError> {
    let offsets: Vec<&OffsetWell> = offsets.iter().collect();
    let model = reference.model.as_ref().unwrap_or(run_model);
    clearance_of(
        &reference.trajectory,
        (model, &reference.lineage),
        &offsets,
        run_model,
        rule,
    )
}

/// [`clearance_with`] of offsets held elsewhere (a field's candidates); the reference's
/// model and lineage.
pub(crate) fn clearance_of(
    reference: &Trajectory,
    (reference_model, reference_lineage): (&WellModel, &[(std::path::PathBuf, f64)]),
    offsets: &[&OffsetWell],
    run_model: &WellModel,
    rule: &SeparationRule,
) -> Result<Vec<OffsetClearance>, PipelineError> {
    for o in offsets {
        if o.trajectory.units() != reference.units() {
            return Err(PipelineError::MixedUnits {
                name: o.name.clone(),
                expected: reference.units().name(),
                found: o.trajectory.units().name(),
            });
        }
    }
    // Kept: the search between stations asks the reference for points, for every offset.
    let (ref_kept, _) = keep_uncertainty(reference, reference_model, &[])?;
    let ref_columns = Columns::of(reference, ref_kept.stations.clone());
    offsets
        .par_iter()
        .map(|offset| {
            let offset_model = offset.model.as_ref().unwrap_or(run_model);
            // Two wells known to share a path (a sidetrack and its parent, two sidetracks of
            // one parent) are compared from where they part.
            let known = offset
                .kick_off
                .or_else(|| shared_path_md(reference_lineage, &offset.lineage));
            let cut;
            let (o, o_model_whole) = match known {
                Some(kop) => {
                    cut = below(&offset.trajectory, kop)?;
                    (&cut, offset_model.below(&offset.trajectory, &cut))
                }
                None => (&offset.trajectory, offset_model.clone()),
            };
            // The geometry first: where the offset comes closest to each reference station.
            let o_geometry = Columns::of(o, Vec::new());
            let index = OffsetIndex::new(&o_geometry.well(o));
            let first = o.point(0);
            let kick_off = known.or_else(|| {
                first.and_then(|p| {
                    let r = reference.at_md(p.md).ok()?;
                    let d = ((r.north - p.north).powi(2)
                        + (r.east - p.east).powi(2)
                        + (r.tvd - p.tvd).powi(2))
                    .sqrt();
                    (p.md > ref_columns.md[0] && d <= ON_THE_REFERENCE).then_some(p.md)
                })
            });
            // A sidetrack: both wells' uncertainty starts from zero at the kick-off
            // (ISCWSA clearance standard set). The reference's station there keeps its
            // error on the leg below (re-zeroing a well of one survey); the sidetrack's
            // tie-on, surveyed by the parent's run, is carried uncorrelated.
            let offset_model = match kick_off {
                Some(_) => o_model_whole.with_tie_on(TieOn::Uncorrelated),
                None => o_model_whole,
            };
            let sub_columns;
            let sub_kept;
            let (sub, r_model) = match kick_off {
                Some(kop) => {
                    let sub = below(reference, kop)?;
                    let model = reference_model
                        .below(reference, &sub)
                        .with_tie_on(TieOn::Station);
                    (Some(sub), model)
                }
                None => (None, reference_model.clone()),
            };
            let (r_traj, r_columns, r_kept) = match &sub {
                Some(sub) => {
                    sub_kept = keep_uncertainty(sub, &r_model, &[])?.0;
                    sub_columns = Columns::of(sub, sub_kept.stations.clone());
                    (sub, &sub_columns, &sub_kept)
                }
                None => (reference, &ref_columns, &ref_kept),
            };
            let r_well = r_columns.well(r_traj);
            let o_geometry_well = o_geometry.well(o);
            let approaches: Vec<_> = (0..r_columns.md.len())
                .into_par_iter()
                .filter_map(|row| closest(&r_well, row, &o_geometry_well, &index))
                .collect();
            // Then the offset's covariance at those points, each as a survey station there.
            let between: Vec<usize> = (0..approaches.len())
                .filter(|&i| approaches[i].station().is_none())
                .collect();
            let points: Vec<Virtual> = between
                .iter()
                .map(|&i| {
                    let a = &approaches[i];
                    Virtual {
                        interval: a.interval,
                        md: a.offset_md,
                        inc: a.inc,
                        azi: a.azi,
                        tvd: a.point[2],
                    }
                })
                .collect();
            let (o_kept, at_points) = keep_uncertainty(o, &offset_model, &points)?;
            let mut point_cov = vec![None; approaches.len()];
            for (&i, c) in between.iter().zip(at_points) {
                point_cov[i] = Some(c);
            }
            let rows = approaches
                .iter()
                .zip(point_cov)
                .map(|(c, at)| {
                    let cov =
                        at.unwrap_or_else(|| o_kept.stations[c.station().unwrap_or(c.interval)]);
                    ClearanceRow {
                        ref_md: r_well.md[c.ref_row],
                        ref_tvd: r_well.tvd[c.ref_row],
                        ref_north: r_well.north[c.ref_row],
                        ref_east: r_well.east[c.ref_row],
                        approach: approach(&r_well, c, &cov, rule),
                        between: false,
                    }
                })
                .collect::<Vec<_>>();
            // The minima between reference stations, in MD order among the stations'.
            let extra = minima_between(
                &rows,
                &Reference {
                    trajectory: r_traj,
                    model: &r_model,
                    kept: r_kept,
                },
                &Offset {
                    trajectory: o,
                    well: &o_geometry_well,
                    index: &index,
                    model: &offset_model,
                    kept: &o_kept,
                },
                rule,
            )?;
            let mut rows = rows;
            rows.extend(extra);
            rows.sort_by(|a, b| a.ref_md.total_cmp(&b.ref_md));
            Ok(OffsetClearance {
                name: offset.name.clone(),
                kick_off,
                rows,
            })
        })
        .collect()
}
