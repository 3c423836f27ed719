//! Stations to positions (domain.md §8).
//!
//! The trajectory is kept as columns (one vector per quantity), the way it is read from a
//! CSV or Parquet file and written back: a million-station survey moves through the tool
//! without being copied into rows and out again.

use std::f64::consts::{PI, TAU};

use boresight_trig::{atan_short, is_atan_short};
use rayon::prelude::*;

use crate::SurveyError;
use crate::method::{
    Direction, Dogleg, Method, arc_step, half_atan, half_sines_any, half_sines_small, increment,
    is_reversal, is_small_turn, ratio_factor,
};

/// Rows per unit of parallel work. Fixed, so results are the same on any machine.
const CHUNK: usize = 1 << 16;

/// Rows per block of the kernel: the block's directions and increments stay in L1, and
/// its loops carry no dependency from row to row (the running sum comes after).
const BLOCK: usize = 64;

/// One survey station: measured depth and direction (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    pub md: f64,
    /// Inclination, [0, π].
    pub inc: f64,
    /// Azimuth, [0, 2π] (2π is read as 0).
    pub azi: f64,
}

/// The unit a column of angles is kept in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AngleUnit {
    #[default]
    Radians,
    Degrees,
}

impl AngleUnit {
    /// Radians per unit: multiplying by it is what `f64::to_radians` does, to the bit.
    #[inline(always)]
    fn radians_per_unit(self) -> f64 {
        match self {
            AngleUnit::Radians => 1.0,
            AngleUnit::Degrees => PI / 180.0,
        }
    }

    /// A value in this unit, from radians.
    fn of_radians(self, x: f64) -> f64 {
        match self {
            AngleUnit::Radians => x,
            AngleUnit::Degrees => x.to_degrees(),
        }
    }
}

/// Stations as three columns of equal length. The angles may be kept in degrees, as a
/// survey file gives them: the kernel converts each value as it reads it (the same
/// multiplication as `to_radians`), so a million-station survey needs no radian copy,
/// and the columns written back out are the numbers that were read.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Stations {
    md: Vec<f64>,
    inc: Vec<f64>,
    azi: Vec<f64>,
    unit: AngleUnit,
}

impl Stations {
    /// The columns as given, angles in radians; fails when their lengths differ.
    pub fn new(md: Vec<f64>, inc: Vec<f64>, azi: Vec<f64>) -> Result<Self, SurveyError> {
        Self::with_unit(md, inc, azi, AngleUnit::Radians)
    }

    /// The columns as given, angles in degrees; fails when their lengths differ.
    pub fn from_degrees(md: Vec<f64>, inc: Vec<f64>, azi: Vec<f64>) -> Result<Self, SurveyError> {
        Self::with_unit(md, inc, azi, AngleUnit::Degrees)
    }

    fn with_unit(
        md: Vec<f64>,
        inc: Vec<f64>,
        azi: Vec<f64>,
        unit: AngleUnit,
    ) -> Result<Self, SurveyError> {
        if md.len() != inc.len() || md.len() != azi.len() {
            return Err(SurveyError::ColumnLengths {
                md: md.len(),
                inc: inc.len(),
                azi: azi.len(),
            });
        }
        Ok(Self { md, inc, azi, unit })
    }

    pub fn with_capacity(n: usize) -> Self {
        Self {
            md: Vec::with_capacity(n),
            inc: Vec::with_capacity(n),
            azi: Vec::with_capacity(n),
            unit: AngleUnit::Radians,
        }
    }

    /// Appends a station given in radians.
    pub fn push(&mut self, s: Station) {
        self.md.push(s.md);
        self.inc.push(self.unit.of_radians(s.inc));
        self.azi.push(self.unit.of_radians(s.azi));
    }

    pub fn len(&self) -> usize {
        self.md.len()
    }

    pub fn is_empty(&self) -> bool {
        self.md.is_empty()
    }

    /// Station `i`, angles in radians.
    pub fn get(&self, i: usize) -> Option<Station> {
        let k = self.unit.radians_per_unit();
        Some(Station {
            md: *self.md.get(i)?,
            inc: *self.inc.get(i)? * k,
            azi: *self.azi.get(i)? * k,
        })
    }

    /// The unit of [`Stations::inc`] and [`Stations::azi`].
    pub fn unit(&self) -> AngleUnit {
        self.unit
    }

    pub fn md(&self) -> &[f64] {
        &self.md
    }

    /// Inclinations in [`Stations::unit`].
    pub fn inc(&self) -> &[f64] {
        &self.inc
    }

    /// Azimuths in [`Stations::unit`].
    pub fn azi(&self) -> &[f64] {
        &self.azi
    }

    /// Inclinations in radians (a copy, converted as [`Stations::get`] converts).
    pub fn inc_radians(&self) -> Vec<f64> {
        self.radians(&self.inc)
    }

    /// Azimuths in radians (a copy, converted as [`Stations::get`] converts).
    pub fn azi_radians(&self) -> Vec<f64> {
        self.radians(&self.azi)
    }

    fn radians(&self, column: &[f64]) -> Vec<f64> {
        match self.unit {
            AngleUnit::Radians => column.to_vec(),
            AngleUnit::Degrees => {
                let k = self.unit.radians_per_unit();
                column.iter().map(|v| v * k).collect()
            }
        }
    }

    /// Puts a station (radians) in front.
    fn insert_first(&mut self, s: Station) {
        self.md.insert(0, s.md);
        self.inc.insert(0, self.unit.of_radians(s.inc));
        self.azi.insert(0, self.unit.of_radians(s.azi));
    }

    /// Rewrites every azimuth of a full turn (2π, 360°) as 0.
    fn full_turns_to_zero(&mut self) {
        let k = self.unit.radians_per_unit();
        self.azi
            .par_iter_mut()
            .filter(|a| **a * k == TAU)
            .for_each(|a| *a = 0.0);
    }
}

impl FromIterator<Station> for Stations {
    fn from_iter<I: IntoIterator<Item = Station>>(iter: I) -> Self {
        let iter = iter.into_iter();
        let mut out = Stations::with_capacity(iter.size_hint().0);
        for s in iter {
            out.push(s);
        }
        out
    }
}

impl From<&[Station]> for Stations {
    fn from(rows: &[Station]) -> Self {
        rows.iter().copied().collect()
    }
}

impl From<&Vec<Station>> for Stations {
    fn from(rows: &Vec<Station>) -> Self {
        rows.iter().copied().collect()
    }
}

impl From<Vec<Station>> for Stations {
    fn from(rows: Vec<Station>) -> Self {
        rows.into_iter().collect()
    }
}

impl<const N: usize> From<&[Station; N]> for Stations {
    fn from(rows: &[Station; N]) -> Self {
        rows.iter().copied().collect()
    }
}

/// The known point the survey starts from.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TieIn {
    pub md: f64,
    pub inc: f64,
    pub azi: f64,
    pub tvd: f64,
    pub north: f64,
    pub east: f64,
}

/// A point of the trajectory: a station or a position between stations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub md: f64,
    pub inc: f64,
    pub azi: f64,
    pub tvd: f64,
    pub north: f64,
    pub east: f64,
    /// Dogleg severity of the interval that ends here, radians per unit length
    /// (0 at the first point). Multiply by 30 (m) or 100 (ft) and convert to degrees.
    pub dls: f64,
    /// Horizontal displacement projected on the trajectory's vertical-section azimuth.
    pub vsec: f64,
}

/// Horizontal distance and azimuth from the origin (N = E = 0) to a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closure {
    pub distance: f64,
    /// [0, 2π).
    pub azimuth: f64,
}

/// A computed trajectory: the tie-in (when it lies above the first station) and every
/// station, with positions and DLS; the vertical section is worked out when asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub(crate) stations: Stations,
    pub(crate) tvd: Vec<f64>,
    pub(crate) north: Vec<f64>,
    pub(crate) east: Vec<f64>,
    pub(crate) dls: Vec<f64>,
    pub(crate) method: Method,
    pub(crate) vs_azimuth: f64,
}

/// A trajectory taken apart into its columns: inc and azi in `angle_unit` (the stations'
/// own), DLS in radians per unit length.
#[derive(Debug, Clone, PartialEq)]
pub struct Columns {
    pub md: Vec<f64>,
    pub inc: Vec<f64>,
    pub azi: Vec<f64>,
    pub angle_unit: AngleUnit,
    pub tvd: Vec<f64>,
    pub north: Vec<f64>,
    pub east: Vec<f64>,
    pub dls: Vec<f64>,
}

/// One chunk's output columns.
struct ChunkOut<'a> {
    tvd: &'a mut [f64],
    north: &'a mut [f64],
    east: &'a mut [f64],
    dls: &'a mut [f64],
}

impl Trajectory {
    /// Computes positions from a tie-in. Fails, naming the station, on a non-finite
    /// number, an inclination outside [0, π], an azimuth outside [0, 2π], an MD that does
    /// not increase, or a 180° reversal within one interval. The vertical section is on
    /// the closure azimuth at TD until [`Trajectory::set_vs_azimuth`] says otherwise.
    /// The stations are taken, not copied: pass a [`Stations`] to keep its columns.
    pub fn compute(
        stations: impl Into<Stations>,
        tie_in: &TieIn,
        method: Method,
    ) -> Result<Self, SurveyError> {
        Self::compute_on(stations.into(), tie_in, method, Kernel::fastest())
    }

    /// [`Trajectory::compute`] with the kernel chosen (tests compare the two).
    pub(crate) fn compute_on(
        mut stations: Stations,
        tie_in: &TieIn,
        method: Method,
        kernel: Kernel,
    ) -> Result<Self, SurveyError> {
        let first = stations.get(0).ok_or(SurveyError::Empty)?;
        check_tie_in(tie_in)?;
        if tie_in.md > first.md {
            return Err(SurveyError::TieInBelowFirstStation {
                tie_in: tie_in.md,
                first: first.md,
            });
        }
        // Row r of the columns is station r − 1 of the input when the tie-in is inserted.
        let inserted = tie_in.md < first.md;
        if inserted {
            stations.insert_first(Station {
                md: tie_in.md,
                inc: tie_in.inc,
                azi: tie_in.azi,
            });
        } else {
            // The tie-in is the first station: its position, the station's direction.
            checked(0, &first, None)?;
        }
        let n = stations.len();
        // The four columns zeroed on both threads at once (memory that the allocator
        // hands back for reuse has to be cleared, 32 MB for a million stations).
        let zeros = || vec![0.0; n];
        let ((mut tvd, mut north), (mut east, mut dls)) =
            rayon::join(|| rayon::join(zeros, zeros), || rayon::join(zeros, zeros));
        (tvd[0], north[0], east[0]) = (tie_in.tvd, tie_in.north, tie_in.east);
        // Chunks of a fixed size, so that the result does not depend on the thread count:
        // each chunk sums its own increments from zero, then the chunks are shifted by
        // the running total of those before them.
        let outcome: Vec<Result<ChunkTotal, SurveyError>> = tvd[1..]
            .par_chunks_mut(CHUNK)
            .zip(north[1..].par_chunks_mut(CHUNK))
            .zip(east[1..].par_chunks_mut(CHUNK))
            .zip(dls[1..].par_chunks_mut(CHUNK))
            .enumerate()
            .map(|(k, (((tvd, north), east), dls))| {
                let out = ChunkOut {
                    tvd,
                    north,
                    east,
                    dls,
                };
                kernel.run(method, &stations, 1 + k * CHUNK, inserted, out)
            })
            .collect();
        let mut offset = [north[0], east[0], tvd[0]];
        let mut offsets = Vec::with_capacity(outcome.len());
        let mut full_turn = false;
        for total in outcome {
            let total = total?;
            offsets.push(offset);
            offset = std::array::from_fn(|k| offset[k] + total.displacement[k]);
            full_turn |= total.full_turn;
        }
        tvd[1..]
            .par_chunks_mut(CHUNK)
            .zip(north[1..].par_chunks_mut(CHUNK))
            .zip(east[1..].par_chunks_mut(CHUNK))
            .zip(offsets)
            .for_each(|(((tvd, north), east), o)| {
                north.iter_mut().for_each(|v| *v += o[0]);
                east.iter_mut().for_each(|v| *v += o[1]);
                tvd.iter_mut().for_each(|v| *v += o[2]);
            });
        // An azimuth of 2π is north: kept as 0 (the kernel read it so).
        if full_turn || stations.get(0).is_some_and(|s| s.azi == TAU) {
            stations.full_turns_to_zero();
        }
        let mut trajectory = Self {
            stations,
            tvd,
            north,
            east,
            dls,
            method,
            vs_azimuth: 0.0,
        };
        trajectory.set_vs_azimuth(None);
        Ok(trajectory)
    }

    /// Number of points (the stations, and the tie-in when it was inserted).
    pub fn len(&self) -> usize {
        self.stations.len()
    }

    /// Never true for a computed trajectory; here for completeness.
    pub fn is_empty(&self) -> bool {
        self.stations.is_empty()
    }

    /// Point `i`, tie-in first, or None past the end.
    pub fn point(&self, i: usize) -> Option<Point> {
        let s = self.stations.get(i)?;
        let (sin, cos) = self.vs_azimuth.sin_cos();
        let (north, east) = (self.north[i], self.east[i]);
        Some(Point {
            md: s.md,
            inc: s.inc,
            azi: s.azi,
            tvd: self.tvd[i],
            north,
            east,
            dls: self.dls[i],
            vsec: north * cos + east * sin,
        })
    }

    /// The last point (TD).
    pub fn last(&self) -> Option<Point> {
        self.len().checked_sub(1).and_then(|i| self.point(i))
    }

    /// Every point as a row, tie-in first (a copy: for a large survey use the columns).
    pub fn points(&self) -> Vec<Point> {
        (0..self.len()).filter_map(|i| self.point(i)).collect()
    }

    /// The stations (with the tie-in row when it was inserted), azimuth 2π read as 0.
    pub fn stations(&self) -> &Stations {
        &self.stations
    }

    pub fn tvd(&self) -> &[f64] {
        &self.tvd
    }

    pub fn north(&self) -> &[f64] {
        &self.north
    }

    pub fn east(&self) -> &[f64] {
        &self.east
    }

    /// DLS of the interval ending at each point, radians per unit length.
    pub fn dls(&self) -> &[f64] {
        &self.dls
    }

    /// The horizontal displacement of every point projected on the vertical-section
    /// azimuth.
    pub fn vertical_section(&self) -> Vec<f64> {
        let (sin, cos) = self.vs_azimuth.sin_cos();
        self.north
            .par_iter()
            .zip(&self.east)
            .map(|(n, e)| n * cos + e * sin)
            .collect()
    }

    /// The columns, moved out.
    pub fn into_columns(self) -> Columns {
        Columns {
            md: self.stations.md,
            inc: self.stations.inc,
            azi: self.stations.azi,
            angle_unit: self.stations.unit,
            tvd: self.tvd,
            north: self.north,
            east: self.east,
            dls: self.dls,
        }
    }

    pub fn method(&self) -> Method {
        self.method
    }

    /// The vertical-section azimuth in use, radians.
    pub fn vs_azimuth(&self) -> f64 {
        self.vs_azimuth
    }

    /// Projects on `azimuth` (radians), or on the closure azimuth at TD.
    pub fn set_vs_azimuth(&mut self, azimuth: Option<f64>) {
        self.vs_azimuth = azimuth.unwrap_or_else(|| self.closure().azimuth);
    }

    /// Distance and azimuth from the origin to the last point (TD).
    pub fn closure(&self) -> Closure {
        match (self.north.last(), self.east.last()) {
            (Some(n), Some(e)) => closure_of(*n, *e),
            _ => Closure {
                distance: 0.0,
                azimuth: 0.0,
            },
        }
    }
}

/// Distance and azimuth from the origin to (north, east).
pub(crate) fn closure_of(north: f64, east: f64) -> Closure {
    let azimuth = east.atan2(north).rem_euclid(TAU);
    Closure {
        distance: north.hypot(east),
        azimuth: if azimuth >= TAU { 0.0 } else { azimuth },
    }
}

/// An azimuth of 2π is north.
#[inline(always)]
fn north_is_zero(azi: f64) -> f64 {
    if azi == TAU { 0.0 } else { azi }
}

/// What a chunk hands back besides its columns.
struct ChunkTotal {
    /// North, east, TVD from the row before the chunk to its last row.
    displacement: [f64; 3],
    /// Some azimuth of the chunk reads 2π (stored as 0 afterwards).
    full_turn: bool,
}

/// The build of the kernel to run: the portable one, or the same code compiled for AVX2
/// (four lanes instead of two; no FMA, so every result is the same to the bit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kernel {
    Portable,
    #[cfg(target_arch = "x86_64")]
    Avx2,
}

impl Kernel {
    pub(crate) fn fastest() -> Self {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            return Kernel::Avx2;
        }
        Kernel::Portable
    }

    fn run(
        self,
        method: Method,
        st: &Stations,
        start: usize,
        inserted: bool,
        out: ChunkOut<'_>,
    ) -> Result<ChunkTotal, SurveyError> {
        match (self, method) {
            #[cfg(target_arch = "x86_64")]
            #[allow(unsafe_code)]
            // SAFETY: `Kernel::Avx2` is only chosen after the CPU was seen to have AVX2.
            (Kernel::Avx2, _) => unsafe { chunk_avx2(method, st, start, inserted, out) },
            (Kernel::Portable, _) => chunk_specialised(method, st, start, inserted, out),
        }
    }
}

/// [`chunk`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn chunk_avx2(
    method: Method,
    st: &Stations,
    start: usize,
    inserted: bool,
    out: ChunkOut<'_>,
) -> Result<ChunkTotal, SurveyError> {
    chunk_specialised(method, st, start, inserted, out)
}

/// [`chunk`] with a copy of its own for the default method, the method a constant in it.
#[inline(always)]
fn chunk_specialised(
    method: Method,
    st: &Stations,
    start: usize,
    inserted: bool,
    out: ChunkOut<'_>,
) -> Result<ChunkTotal, SurveyError> {
    match method {
        Method::MinimumCurvature => chunk(Method::MinimumCurvature, st, start, inserted, out),
        other => chunk(other, st, start, inserted, out),
    }
}

/// Fills one chunk (rows `start..start + out.len()`) with DLS and positions relative to
/// row `start − 1`. Rows are
/// done in blocks: directions first, then the increments (with a validity flag that costs
/// no branch), then the running sum; the first two are loops over columns with no
/// dependency between rows, which the compiler vectorises. A block with a bad row is gone
/// through again, row by row, to name it.
#[inline(always)]
fn chunk(
    method: Method,
    st: &Stations,
    start: usize,
    inserted: bool,
    out: ChunkOut<'_>,
) -> Result<ChunkTotal, SurveyError> {
    let len = out.tvd.len();
    let mut full_turn = false;
    let (mut north, mut east, mut tvd) = (0.0, 0.0, 0.0);
    // Element 0 of each block column is the last row of the block before.
    let mut md = [0.0; BLOCK + 1];
    let mut inc = [0.0; BLOCK + 1];
    let mut azi = [0.0; BLOCK + 1];
    let mut sin_inc = [0.0; BLOCK + 1];
    let mut cos_inc = [0.0; BLOCK + 1];
    let mut sin_azi = [0.0; BLOCK + 1];
    let mut cos_azi = [0.0; BLOCK + 1];
    let (mut d_north, mut d_east, mut d_tvd) = ([0.0; BLOCK], [0.0; BLOCK], [0.0; BLOCK]);
    let mut faults = [0u8; BLOCK];
    let (mut sin_half, mut cos_half, mut beta) = ([0.0; BLOCK], [0.0; BLOCK], [0.0; BLOCK]);
    let k = st.unit.radians_per_unit();
    let before = Direction::new(st.inc[start - 1] * k, north_is_zero(st.azi[start - 1] * k));
    let mut carry = (st.md[start - 1], before);
    let mut given_azi = [0.0; BLOCK];
    for b0 in (0..len).step_by(BLOCK) {
        let m = (len - b0).min(BLOCK);
        let rows = start + b0..start + b0 + m;
        let (p_md, p) = carry;
        (md[0], inc[0], azi[0]) = (p_md, p.inc, p.azi);
        (sin_inc[0], cos_inc[0], sin_azi[0], cos_azi[0]) =
            (p.sin_inc, p.cos_inc, p.sin_azi, p.cos_azi);
        md[1..=m].copy_from_slice(&st.md[rows.clone()]);
        let raw_inc = &st.inc[rows.clone()];
        let raw_azi = &st.azi[rows];
        // Every column cut to the block's length, so that the loops below need no bounds
        // checks (an early exit would keep them from vectorising).
        let (md, inc, azi) = (&md[..=m], &mut inc[..=m], &mut azi[..=m]);
        let given_azi = &mut given_azi[..m];
        let (sin_inc, cos_inc) = (&mut sin_inc[..=m], &mut cos_inc[..=m]);
        let (sin_azi, cos_azi) = (&mut sin_azi[..=m], &mut cos_azi[..=m]);
        for j in 1..m + 1 {
            inc[j] = raw_inc[j - 1] * k;
            given_azi[j - 1] = raw_azi[j - 1] * k;
            azi[j] = north_is_zero(given_azi[j - 1]);
            let d = Direction::new(inc[j], azi[j]);
            (sin_inc[j], cos_inc[j], sin_azi[j], cos_azi[j]) =
                (d.sin_inc, d.cos_inc, d.sin_azi, d.cos_azi);
        }
        full_turn |= given_azi.contains(&TAU);
        let (inc, azi) = (&*inc, &*azi);
        let dir = |j: usize| Direction {
            inc: inc[j],
            azi: azi[j],
            sin_inc: sin_inc[j],
            cos_inc: cos_inc[j],
            sin_azi: sin_azi[j],
            cos_azi: cos_azi[j],
        };
        let dls = &mut out.dls[b0..b0 + m];
        let (d_north, d_east, d_tvd) = (&mut d_north[..m], &mut d_east[..m], &mut d_tvd[..m]);
        let faults = &mut faults[..m];
        if method == Method::MinimumCurvature {
            // Minimum curvature in two passes, each simple enough to vectorise: the
            // doglegs, then the steps (the same operations as `increment`).
            let (sin_half, cos_half) = (&mut sin_half[..m], &mut cos_half[..m]);
            let beta = &mut beta[..m];
            // A block of small turns, and then of small doglegs (nearly every block), takes
            // the short forms without a per-row test; either way each row gets what
            // `dogleg` gives it.
            if (0..m).all(|j| is_small_turn(&dir(j), &dir(j + 1))) {
                for j in 0..m {
                    (sin_half[j], cos_half[j]) = half_sines_small(&dir(j), &dir(j + 1));
                }
            } else {
                for j in 0..m {
                    (sin_half[j], cos_half[j]) = if is_small_turn(&dir(j), &dir(j + 1)) {
                        half_sines_small(&dir(j), &dir(j + 1))
                    } else {
                        half_sines_any(&dir(j), &dir(j + 1))
                    };
                }
            }
            if (0..m).all(|j| is_atan_short(sin_half[j], cos_half[j])) {
                for j in 0..m {
                    beta[j] = 2.0 * atan_short(sin_half[j], cos_half[j]);
                }
            } else {
                for j in 0..m {
                    beta[j] = 2.0 * half_atan(sin_half[j], cos_half[j]);
                }
            }
            for j in 0..m {
                let dmd = md[j + 1] - md[j];
                let rf = ratio_factor(&Dogleg {
                    sin_half: sin_half[j],
                    cos_half: cos_half[j],
                    beta: beta[j],
                });
                let d = arc_step(dmd, rf, &dir(j), &dir(j + 1));
                (d_north[j], d_east[j], d_tvd[j]) = (d[0], d[1], d[2]);
                dls[j] = beta[j] / dmd;
                faults[j] = u8::from(!row_ok(md[j + 1], dmd, inc[j + 1], given_azi[j], beta[j]));
            }
        } else {
            for j in 0..m {
                let dmd = md[j + 1] - md[j];
                let (d, beta) = increment(method, dmd, &dir(j), &dir(j + 1));
                (d_north[j], d_east[j], d_tvd[j]) = (d[0], d[1], d[2]);
                dls[j] = beta / dmd;
                faults[j] = u8::from(!row_ok(md[j + 1], dmd, inc[j + 1], given_azi[j], beta));
            }
        }
        if faults.iter().any(|f| *f != 0) {
            return Err(first_fault(method, st, start + b0, m, inserted));
        }
        for j in 0..m {
            north += d_north[j];
            east += d_east[j];
            tvd += d_tvd[j];
            out.north[b0 + j] = north;
            out.east[b0 + j] = east;
            out.tvd[b0 + j] = tvd;
        }
        carry = (md[m], dir(m));
    }
    Ok(ChunkTotal {
        displacement: [north, east, tvd],
        full_turn,
    })
}

/// A row the kernel can take: finite MD after the one before, angles in range, no
/// reversal. `&`, not `&&`: no branch in the loop.
#[inline(always)]
fn row_ok(md: f64, dmd: f64, inc: f64, azi: f64, beta: f64) -> bool {
    md.is_finite()
        & (dmd > 0.0)
        & (0.0..=PI).contains(&inc)
        & (0.0..=TAU).contains(&azi)
        & !is_reversal(beta)
}

/// The first bad row of the block `rows_from..rows_from + m`, as an error naming its row
/// in the input (one less than its row here when the tie-in was inserted).
#[cold]
fn first_fault(
    method: Method,
    st: &Stations,
    rows_from: usize,
    m: usize,
    inserted: bool,
) -> SurveyError {
    let input_row = |r: usize| r - usize::from(inserted);
    for r in rows_from..rows_from + m {
        let (Some(prev), Some(s)) = (st.get(r - 1), st.get(r)) else {
            break;
        };
        let s = match checked(input_row(r), &s, Some(prev.md)) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let a = Direction::new(prev.inc, north_is_zero(prev.azi));
        let (_, beta) = increment(method, s.md - prev.md, &a, &Direction::new(s.inc, s.azi));
        if is_reversal(beta) {
            return SurveyError::Reversal {
                row: input_row(r),
                md_from: prev.md,
                md_to: s.md,
            };
        }
    }
    // Not reached: the block's flag and the checks above test the same conditions.
    SurveyError::Reversal {
        row: input_row(rows_from),
        md_from: st.md[rows_from - 1],
        md_to: st.md[rows_from],
    }
}

fn check_tie_in(t: &TieIn) -> Result<(), SurveyError> {
    for (column, v) in [
        ("tie-in MD", t.md),
        ("tie-in inclination", t.inc),
        ("tie-in azimuth", t.azi),
        ("tie-in TVD", t.tvd),
        ("tie-in north", t.north),
        ("tie-in east", t.east),
    ] {
        if !v.is_finite() {
            return Err(SurveyError::NonFinite { row: 0, column });
        }
    }
    checked(
        0,
        &Station {
            md: t.md,
            inc: t.inc,
            azi: t.azi,
        },
        None,
    )
    .map(|_| ())
}

/// The station, validated, with 2π read as 0.
#[inline]
fn checked(row: usize, s: &Station, previous_md: Option<f64>) -> Result<Station, SurveyError> {
    if !s.md.is_finite() {
        return Err(SurveyError::NonFinite { row, column: "md" });
    }
    if !s.inc.is_finite() {
        return Err(SurveyError::NonFinite { row, column: "inc" });
    }
    if !s.azi.is_finite() {
        return Err(SurveyError::NonFinite { row, column: "azi" });
    }
    if !(0.0..=PI).contains(&s.inc) {
        return Err(SurveyError::Inclination {
            row,
            value: s.inc.to_degrees(),
        });
    }
    if !(0.0..=TAU).contains(&s.azi) {
        return Err(SurveyError::Azimuth {
            row,
            value: s.azi.to_degrees(),
        });
    }
    if let Some(previous) = previous_md
        && s.md <= previous
    {
        return Err(SurveyError::MdNotIncreasing {
            row,
            md: s.md,
            previous,
        });
    }
    Ok(Station {
        azi: north_is_zero(s.azi),
        ..*s
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn st(md: f64, inc: f64, azi: f64) -> Station {
        Station {
            md,
            inc: inc.to_radians(),
            azi: azi.to_radians(),
        }
    }

    #[test]
    fn a_quarter_circle_is_reproduced() {
        // From vertical to horizontal due east over a quarter circle of radius R.
        let r = 1000.0;
        let md = r * std::f64::consts::FRAC_PI_2;
        let t = Trajectory::compute(
            &[st(0.0, 0.0, 90.0), st(md, 90.0, 90.0)],
            &TieIn::default(),
            Method::MinimumCurvature,
        )
        .expect("valid"); // ok: test
        let p = t.points()[1];
        assert!((p.tvd - r).abs() < 1e-9 && (p.east - r).abs() < 1e-9 && p.north.abs() < 1e-9);
        assert!((p.dls - 1.0 / r).abs() < 1e-15);
        assert!((t.closure().azimuth.to_degrees() - 90.0).abs() < 1e-12);
        assert!((p.vsec - r).abs() < 1e-9);
    }

    #[test]
    fn tie_in_is_inserted_above_the_first_station() {
        let tie = TieIn {
            md: 100.0,
            tvd: 99.0,
            north: 1.0,
            east: 2.0,
            ..TieIn::default()
        };
        let t = Trajectory::compute(&[st(150.0, 0.0, 0.0)], &tie, Method::MinimumCurvature)
            .expect("valid"); // ok: test
        assert_eq!(t.points().len(), 2);
        assert_eq!(t.points()[1].tvd, 149.0);
        let t = Trajectory::compute(&[st(100.0, 3.0, 0.0)], &tie, Method::MinimumCurvature)
            .expect("valid"); // ok: test
        assert_eq!(t.points().len(), 1);
        assert_eq!(t.points()[0].inc, 3f64.to_radians());
        let e = Trajectory::compute(&[st(50.0, 0.0, 0.0)], &tie, Method::MinimumCurvature);
        assert!(matches!(e, Err(SurveyError::TieInBelowFirstStation { .. })));
    }

    #[test]
    fn bad_stations_are_named() {
        let tie = TieIn::default();
        let mc = Method::MinimumCurvature;
        let e = Trajectory::compute(&[st(0.0, 0.0, 0.0), st(10.0, 181.0, 0.0)], &tie, mc);
        assert!(
            matches!(e, Err(SurveyError::Inclination { row: 1, .. })),
            "{e:?}"
        );
        let e = Trajectory::compute(&[st(0.0, 0.0, 0.0), st(10.0, 1.0, -1.0)], &tie, mc);
        assert!(matches!(e, Err(SurveyError::Azimuth { row: 1, .. })));
        let e = Trajectory::compute(&[st(0.0, 0.0, 0.0), st(0.0, 1.0, 1.0)], &tie, mc);
        assert!(matches!(
            e,
            Err(SurveyError::MdNotIncreasing { row: 1, .. })
        ));
        let e = Trajectory::compute(&[st(0.0, 0.0, 0.0), st(5.0, f64::NAN, 1.0)], &tie, mc);
        assert_eq!(
            e,
            Err(SurveyError::NonFinite {
                row: 1,
                column: "inc"
            })
        );
        let e = Trajectory::compute(&[st(0.0, 90.0, 0.0), st(5.0, 90.0, 180.0)], &tie, mc);
        assert!(
            matches!(e, Err(SurveyError::Reversal { row: 1, .. })),
            "{e:?}"
        );
        assert_eq!(Trajectory::compute(&[], &tie, mc), Err(SurveyError::Empty));
    }

    #[test]
    fn every_build_of_the_kernel_gives_the_same_bits() {
        // A wandering well long enough for several chunks and a ragged last block, with
        // a station at 360° and one straight leg.
        let n = 2 * CHUNK + 77;
        let mut stations: Stations = (0..n)
            .map(|i| {
                let x = i as f64;
                Station {
                    md: 0.7 * x,
                    inc: (0.1 + 1.4 * (x * 3e-4).sin().abs()).min(PI),
                    azi: (x * 7e-4).rem_euclid(TAU),
                }
            })
            .collect();
        stations.azi[1000] = TAU;
        stations.inc[2000] = stations.inc[1999];
        stations.azi[2000] = stations.azi[1999];
        let tie = TieIn {
            md: -10.0,
            ..TieIn::default()
        };
        for method in Method::ALL {
            let portable = Trajectory::compute_on(stations.clone(), &tie, method, Kernel::Portable);
            let fastest = Trajectory::compute_on(stations.clone(), &tie, method, Kernel::fastest());
            let (p, f) = (portable.expect("valid"), fastest.expect("valid")); // ok: test
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            for (a, b) in [
                (p.tvd(), f.tvd()),
                (p.north(), f.north()),
                (p.east(), f.east()),
            ] {
                assert_eq!(bits(a), bits(b), "{method:?}");
            }
            assert_eq!(bits(p.dls()), bits(f.dls()), "{method:?}");
            assert_eq!(p.stations().azi()[1001], 0.0);
        }
        // A bad row deep in the second chunk is named the same way by both.
        stations.inc[CHUNK + 100] = 4.0;
        for kernel in [Kernel::Portable, Kernel::fastest()] {
            let e =
                Trajectory::compute_on(stations.clone(), &tie, Method::MinimumCurvature, kernel);
            assert!(
                matches!(e, Err(SurveyError::Inclination { row, .. }) if row == CHUNK + 100),
                "{e:?}"
            );
        }
    }

    #[test]
    fn stations_in_degrees_give_the_bits_of_stations_in_radians() {
        let md: Vec<f64> = (0..300).map(|i| i as f64 * 10.0).collect();
        let inc: Vec<f64> = (0..300).map(|i| (i as f64 * 0.6).min(180.0)).collect();
        let mut azi: Vec<f64> = (0..300).map(|i| (i as f64 * 7.3) % 360.0).collect();
        azi[5] = 360.0;
        let rad = |v: &[f64]| v.iter().map(|d| d.to_radians()).collect::<Vec<_>>();
        let tie = TieIn::default();
        let mc = Method::MinimumCurvature;
        let degrees = Stations::from_degrees(md.clone(), inc.clone(), azi.clone());
        let radians = Stations::new(md.clone(), rad(&inc), rad(&azi));
        let d = Trajectory::compute(degrees.expect("lengths"), &tie, mc).expect("valid"); // ok: test
        let r = Trajectory::compute(radians.expect("lengths"), &tie, mc).expect("valid"); // ok: test
        assert_eq!(d.points(), r.points());
        // The columns come back in degrees, as given, with 360 read as 0.
        let columns = d.into_columns();
        assert_eq!(columns.angle_unit, AngleUnit::Degrees);
        assert_eq!(columns.inc, inc);
        azi[5] = 0.0;
        assert_eq!(columns.azi, azi);
        // Out of range is named in degrees.
        let mut bad = inc.clone();
        bad[7] = 180.5;
        let e = Trajectory::compute(
            Stations::from_degrees(md.clone(), bad, azi.clone()).expect("lengths"), // ok: test
            &tie,
            mc,
        );
        assert_eq!(
            e,
            Err(SurveyError::Inclination {
                row: 7,
                value: 180.5
            })
        );
        assert!(Stations::from_degrees(md, inc, vec![0.0]).is_err());
    }

    #[test]
    fn azimuth_360_is_north() {
        let t = Trajectory::compute(
            &[st(0.0, 0.0, 0.0), st(100.0, 10.0, 360.0)],
            &TieIn::default(),
            Method::MinimumCurvature,
        )
        .expect("valid"); // ok: test
        assert_eq!(t.points()[1].azi, 0.0);
        assert!(t.points()[1].east.abs() < 1e-12);
    }
}
