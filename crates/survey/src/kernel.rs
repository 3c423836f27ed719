//! The minimum-curvature kernel over blocks of rows (docs/model.md#minimum-curvature): one
//! vectorised loop per column, own fdlibm-kernel trigonometry, an AVX2 build chosen at run
//! time that gives the same bits as the portable one.

use std::f64::consts::{PI, TAU};

use boresight_trig::{atan_short, is_atan_short};

use crate::SurveyError;
use crate::method::{
    Direction, Dogleg, Method, arc_step, half_atan, half_sines_any, half_sines_small, increment,
    is_reversal, is_small_turn, ratio_factor,
};
use crate::stations::{Stations, north_is_zero};
use crate::validate::checked;

/// Rows per unit of parallel work. Fixed, so results are the same on any machine.
pub(crate) const CHUNK: usize = 1 << 16;

/// Rows per block of the kernel: the block's directions and increments stay in L1, and
/// its loops carry no dependency from row to row (the running sum comes after).
const BLOCK: usize = 64;

/// One chunk's output columns.
pub(crate) struct ChunkOut<'a> {
    pub(crate) tvd: &'a mut [f64],
    pub(crate) north: &'a mut [f64],
    pub(crate) east: &'a mut [f64],
    pub(crate) dls: &'a mut [f64],
}

/// What a chunk hands back besides its columns.
pub(crate) struct ChunkTotal {
    /// North, east, TVD from the row before the chunk to its last row.
    pub(crate) displacement: [f64; 3],
    /// Some azimuth of the chunk reads 2π (stored as 0 afterwards).
    pub(crate) full_turn: bool,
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

    pub(crate) fn run(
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
