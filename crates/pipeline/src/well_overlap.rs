//! Overlap QC of a survey program (docs/model.md#survey-legs): where a leg's own stations
//! run above its start, its inclination and azimuth there against the leg above's at the
//! same MDs (on that leg's arcs), within `k` times the σ of their difference. The σ comes
//! from the two tools' terms: a term the tie carries across (the same source in both legs)
//! counts by the difference of its two errors, which cancels for the same tool; every other
//! term counts in full, once for each leg that has it.

use boresight_survey::{Method, Stations, TieIn, Trajectory};
use boresight_types::angle::wrap_pi_upper;
use boresight_uncertainty::{
    AngleErrors, Field, Survey, Virtual, angle_errors, angle_errors_at, restarts,
};

use crate::PipelineError;
use crate::well::DefinitiveLeg;

/// One station of an overlap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OverlapRow {
    /// The leg whose station it is (1-based); compared with the leg above.
    pub leg: usize,
    /// Its MD, in the well's units.
    pub md: f64,
    /// Its inclination less the leg above's there, rad.
    pub d_inc: f64,
    /// Its azimuth less the leg above's there, rad, within ±π.
    pub d_azi: f64,
    /// The limit of |d_inc|, rad, when the legs name tools.
    pub lim_inc: Option<f64>,
    /// The limit of |d_azi|, rad, when the legs name tools and the azimuth is defined.
    pub lim_azi: Option<f64>,
    /// Within both limits; `None` without tools.
    pub ok: Option<bool>,
}

/// A leg's stations as read, before the definitive ones were taken: MD in the well's
/// units, angles in degrees.
#[derive(Debug, Clone, Default)]
pub(crate) struct LegAsRead {
    pub(crate) md: Vec<f64>,
    pub(crate) inc: Vec<f64>,
    pub(crate) azi: Vec<f64>,
    /// Each station's measured toolface, rad (NaN where none: a station list).
    pub(crate) toolface: Vec<f64>,
}

/// The overlap rows of every leg with the leg above. `joined`: the definitive trajectory
/// (its TVD at each MD); `field`: the legs' field, when they name tools; `to_m`: metres
/// per unit of the well.
pub(crate) fn overlaps(
    legs: &[(&DefinitiveLeg, &LegAsRead)],
    joined: &Trajectory,
    field: Option<&Field>,
    k: f64,
    method: Method,
    to_m: f64,
) -> Result<Vec<OverlapRow>, PipelineError> {
    let mut rows = Vec::new();
    for pair in legs.windows(2) {
        let (above, above_read) = pair[0];
        let (leg, read) = pair[1];
        let Some(start) = leg.rows.clone().next().map(|r| joined.stations().md()[r]) else {
            continue;
        };
        let (Some(&top), Some(&bottom)) = (above_read.md.first(), above_read.md.last()) else {
            continue;
        };
        let in_overlap: Vec<usize> = (0..read.md.len())
            .filter(|&i| read.md[i] < start && read.md[i] >= top && read.md[i] <= bottom)
            .collect();
        if in_overlap.is_empty() {
            continue;
        }
        let fault = |message: String| PipelineError::Well {
            file: leg.file.clone(),
            leg: Some((leg.number_in_file, leg.line)),
            message,
        };
        let tvd_of = |md: f64| joined.at_md(md).map_or(0.0, |p| p.tvd) * to_m;
        let above_arcs =
            arcs(above_read, method).map_err(|e| fault(format!("the leg above: {e}")))?;
        // The measured toolface, unless the legs' tools take the borehole's.
        let measured = |l: &DefinitiveLeg| {
            l.uncertainty
                .as_ref()
                .is_none_or(|u| u.toolface != crate::uncertainty::Toolface::Borehole)
        };
        let above_rows = Angles::of(above_read, &tvd_of, to_m, measured(above));
        let own_rows = Angles::of(read, &tvd_of, to_m, measured(leg));
        let mut here = Angles::default();
        let mut there = Angles::default();
        // Where each overlap MD lies on the leg above: at one of its stations, or a point
        // between two of them.
        let mut on_station = Vec::with_capacity(in_overlap.len());
        let mut between = Vec::new();
        for &i in &in_overlap {
            let md = read.md[i];
            let p = above_arcs
                .at_md(md)
                .map_err(|e| fault(format!("the leg above at MD {md}: {e}")))?;
            here.push(md * to_m, own_rows.inc[i], own_rows.azi[i], own_rows.tvd[i]);
            there.push(md * to_m, p.inc, p.azi, tvd_of(md));
            let at = above_read
                .md
                .iter()
                .position(|m| (m - md).abs() <= 1e-9 * md.abs().max(1.0));
            if at.is_none() {
                let interval = above_read.md.iter().rposition(|m| *m < md).unwrap_or(0);
                between.push(Virtual {
                    interval,
                    md: md * to_m,
                    inc: p.inc,
                    azi: p.azi,
                    tvd: tvd_of(md),
                });
            }
            on_station.push(at);
        }
        let limits = match (field, &leg.uncertainty, &above.uncertainty) {
            (Some(field), Some(mine), Some(theirs)) => {
                let model_fault =
                    |e: boresight_uncertainty::UncertaintyError| fault(format!("error model: {e}"));
                let own =
                    angle_errors(&mine.model, field, &own_rows.survey()).map_err(model_fault)?;
                let above_stations = angle_errors(&theirs.model, field, &above_rows.survey())
                    .map_err(model_fault)?;
                let above_points =
                    angle_errors_at(&theirs.model, field, &above_rows.survey(), &between)
                        .map_err(model_fault)?;
                let a = own.rows(&in_overlap);
                let mut next_point = 0;
                let b = above_stations.compose(on_station.iter().map(|at| match at {
                    Some(s) => (&above_stations, *s),
                    None => {
                        next_point += 1;
                        (&above_points, next_point - 1)
                    }
                }));
                let same_survey = above.tool == leg.tool && above.run == leg.run;
                Some(difference_sigmas(&a, &b, leg.share, same_survey))
            }
            _ => None,
        };
        for (j, &i) in in_overlap.iter().enumerate() {
            let d_inc = here.inc[j] - there.inc[j];
            let d_azi = wrap_pi_upper(here.azi[j] - there.azi[j]);
            let (lim_inc, lim_azi) = match &limits {
                Some(s) => (
                    s[j][0].is_finite().then(|| k * s[j][0]),
                    s[j][1].is_finite().then(|| k * s[j][1]),
                ),
                None => (None, None),
            };
            let ok =
                lim_inc.map(|li| d_inc.abs() <= li && lim_azi.is_none_or(|la| d_azi.abs() <= la));
            rows.push(OverlapRow {
                leg: leg.number,
                md: read.md[i],
                d_inc,
                d_azi,
                lim_inc,
                lim_azi,
                ok,
            });
        }
    }
    Ok(rows)
}

/// The σ of the difference of two legs' angles at each overlap station, rad: a term of
/// both legs that the tie carries across counts by the difference of its two errors, every
/// other term in full. An azimuth σ is NaN where an azimuth error is.
fn difference_sigmas(
    mine: &AngleErrors,
    theirs: &AngleErrors,
    share: boresight_types::Share,
    same_survey: bool,
) -> Vec<[f64; 2]> {
    let carried = |name: &str, propagation| {
        theirs
            .terms
            .iter()
            .position(|(n, p)| n == name && *p == propagation)
            .filter(|_| {
                propagation != boresight_uncertainty::Propagation::Random
                    && (same_survey || !restarts(share, propagation))
            })
    };
    let pairs: Vec<Option<usize>> = mine
        .terms
        .iter()
        .map(|(name, p)| carried(name, *p))
        .collect();
    (0..mine.inc.len())
        .map(|k| {
            let mut var = [0.0; 2];
            let mut counted = vec![false; theirs.terms.len()];
            for (t, pair) in pairs.iter().enumerate() {
                let (a_inc, a_azi) = (mine.inc[k][t], mine.azi[k][t]);
                match pair {
                    Some(u) => {
                        counted[*u] = true;
                        var[0] += (a_inc - theirs.inc[k][*u]).powi(2);
                        var[1] += (a_azi - theirs.azi[k][*u]).powi(2);
                    }
                    None => {
                        var[0] += a_inc * a_inc;
                        var[1] += a_azi * a_azi;
                    }
                }
            }
            for (u, done) in counted.iter().enumerate() {
                if !done {
                    var[0] += theirs.inc[k][u].powi(2);
                    var[1] += theirs.azi[k][u].powi(2);
                }
            }
            [var[0].sqrt(), var[1].sqrt()]
        })
        .collect()
}

/// The arcs of a leg's own stations (positions from its first station; only the
/// directions between its stations are read from them).
fn arcs(read: &LegAsRead, method: Method) -> Result<Trajectory, boresight_survey::SurveyError> {
    let stations = Stations::from_degrees(read.md.clone(), read.inc.clone(), read.azi.clone())?;
    let tie = TieIn {
        md: read.md.first().copied().unwrap_or(0.0),
        inc: read.inc.first().copied().unwrap_or(0.0).to_radians(),
        azi: read.azi.first().copied().unwrap_or(0.0).to_radians(),
        tvd: 0.0,
        north: 0.0,
        east: 0.0,
    };
    Trajectory::compute(stations, &tie, method)
}

/// Overlap stations in the engine's units: metres and radians.
#[derive(Debug, Default)]
struct Angles {
    md: Vec<f64>,
    inc: Vec<f64>,
    azi: Vec<f64>,
    tvd: Vec<f64>,
    /// The toolface a Rev 0-2 tool reads: the measured one where the leg has it, else the
    /// borehole's (docs/model.md#the-toolface-of-the-rev-0-2-terms).
    toolface: Vec<f64>,
}

impl Angles {
    /// A leg's stations as read, in metres and radians, TVD by `tvd_of` (metres), with
    /// their measured toolface (when `measured` and the leg has one) or the borehole's.
    fn of(read: &LegAsRead, tvd_of: &dyn Fn(f64) -> f64, to_m: f64, measured: bool) -> Self {
        let mut a = Angles::default();
        for k in 0..read.md.len() {
            a.push(
                read.md[k] * to_m,
                read.inc[k].to_radians(),
                read.azi[k].to_radians(),
                tvd_of(read.md[k]),
            );
        }
        let borehole = boresight_uncertainty::borehole_toolface(&a.inc, &a.azi);
        a.toolface = borehole
            .iter()
            .enumerate()
            .map(|(k, b)| match read.toolface.get(k) {
                Some(t) if measured && t.is_finite() => *t,
                _ => *b,
            })
            .collect();
        a
    }

    fn push(&mut self, md: f64, inc: f64, azi: f64, tvd: f64) {
        self.md.push(md);
        self.inc.push(inc);
        self.azi.push(azi);
        self.tvd.push(tvd);
    }

    fn survey(&self) -> Survey<'_> {
        Survey {
            md: &self.md,
            inc: &self.inc,
            azi: &self.azi,
            tvd: &self.tvd,
            toolface: Some(&self.toolface),
        }
    }
}
