//! Stations to positions (domain.md §8).

use std::f64::consts::TAU;

use rayon::prelude::*;

use crate::SurveyError;
use crate::method::{Direction, Method, increment, is_reversal};

/// Stations per unit of parallel work. Fixed, so results are the same on any machine.
const CHUNK: usize = 1 << 16;

/// Fills `out` with the stations of `slice` (rows from `first_row`), their DLS and their
/// positions relative to the station before the slice (`prev_md`, `prev_dir`); returns the
/// slice's total displacement (north, east, TVD).
fn chunk_increments(
    method: Method,
    mut prev_md: f64,
    mut prev_dir: Direction,
    slice: &[Station],
    first_row: usize,
    out: &mut [Point],
) -> Result<[f64; 3], SurveyError> {
    let (mut north, mut east, mut tvd) = (0.0, 0.0, 0.0);
    for (k, (station, p)) in slice.iter().zip(out.iter_mut()).enumerate() {
        let row = first_row + k;
        let s = checked(row, station, Some(prev_md))?;
        let next = Direction::new(s.inc, s.azi);
        let dmd = s.md - prev_md;
        let (d, beta) = increment(method, dmd, &prev_dir, &next);
        if is_reversal(beta) {
            return Err(SurveyError::Reversal {
                row,
                md_from: prev_md,
                md_to: s.md,
            });
        }
        north += d[0];
        east += d[1];
        tvd += d[2];
        *p = Point {
            md: s.md,
            inc: s.inc,
            azi: s.azi,
            tvd,
            north,
            east,
            dls: beta / dmd,
            vsec: 0.0,
        };
        prev_md = s.md;
        prev_dir = next;
    }
    Ok([north, east, tvd])
}

/// One survey station: measured depth and direction (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    pub md: f64,
    /// Inclination, [0, π].
    pub inc: f64,
    /// Azimuth, [0, 2π] (2π is read as 0).
    pub azi: f64,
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
/// station, with positions, DLS and vertical section.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub(crate) points: Vec<Point>,
    pub(crate) method: Method,
    pub(crate) vs_azimuth: f64,
}

impl Trajectory {
    /// Computes positions from a tie-in. Fails, naming the station, on a non-finite
    /// number, an inclination outside [0, π], an azimuth outside [0, 2π], an MD that does
    /// not increase, or a 180° reversal within one interval. The vertical section is on
    /// the closure azimuth at TD until [`Trajectory::set_vs_azimuth`] says otherwise.
    pub fn compute(
        stations: &[Station],
        tie_in: &TieIn,
        method: Method,
    ) -> Result<Self, SurveyError> {
        let first = stations.first().ok_or(SurveyError::Empty)?;
        check_tie_in(tie_in)?;
        if tie_in.md > first.md {
            return Err(SurveyError::TieInBelowFirstStation {
                tie_in: tie_in.md,
                first: first.md,
            });
        }
        let tie_point = Point {
            md: tie_in.md,
            inc: tie_in.inc,
            azi: tie_in.azi,
            tvd: tie_in.tvd,
            north: tie_in.north,
            east: tie_in.east,
            dls: 0.0,
            vsec: 0.0,
        };
        let head = if tie_in.md < first.md {
            tie_point
        } else {
            // The tie-in is the first station: its position, the station's direction.
            let s = checked(0, first, None)?;
            Point {
                inc: s.inc,
                azi: s.azi,
                ..tie_point
            }
        };
        let skip = usize::from(tie_in.md == first.md);
        let rest = &stations[skip..];
        let mut points = vec![head; rest.len() + 1];
        // Chunks of a fixed size, so that the result does not depend on the thread count:
        // each chunk sums its own increments from zero, then the chunks are shifted by
        // the running total of those before them.
        let outcome: Vec<Result<[f64; 3], SurveyError>> = points[1..]
            .par_chunks_mut(CHUNK)
            .enumerate()
            .map(|(k, out)| {
                let start = k * CHUNK;
                let (prev_md, prev_dir) = match start.checked_sub(1).map(|i| &rest[i]) {
                    Some(p) => (p.md, Direction::new(p.inc, p.azi)),
                    None => (head.md, Direction::new(head.inc, head.azi)),
                };
                let slice = &rest[start..start + out.len()];
                chunk_increments(method, prev_md, prev_dir, slice, skip + start, out)
            })
            .collect();
        let mut offset = [head.north, head.east, head.tvd];
        let mut offsets = Vec::with_capacity(outcome.len());
        for total in outcome {
            let total = total?;
            offsets.push(offset);
            offset = std::array::from_fn(|k| offset[k] + total[k]);
        }
        points[1..]
            .par_chunks_mut(CHUNK)
            .zip(offsets)
            .for_each(|(out, o)| {
                for p in out {
                    p.north += o[0];
                    p.east += o[1];
                    p.tvd += o[2];
                }
            });
        let mut trajectory = Self {
            points,
            method,
            vs_azimuth: 0.0,
        };
        trajectory.set_vs_azimuth(None);
        Ok(trajectory)
    }

    /// The computed points, tie-in first.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    pub fn method(&self) -> Method {
        self.method
    }

    /// The vertical-section azimuth in use, radians.
    pub fn vs_azimuth(&self) -> f64 {
        self.vs_azimuth
    }

    /// Projects every point on `azimuth` (radians), or on the closure azimuth at TD.
    pub fn set_vs_azimuth(&mut self, azimuth: Option<f64>) {
        let azimuth = azimuth.unwrap_or_else(|| self.closure().azimuth);
        self.vs_azimuth = azimuth;
        let (s, c) = azimuth.sin_cos();
        for p in &mut self.points {
            p.vsec = p.north * c + p.east * s;
        }
    }

    /// Distance and azimuth from the origin to the last point (TD).
    pub fn closure(&self) -> Closure {
        self.points.last().map(closure_of).unwrap_or(Closure {
            distance: 0.0,
            azimuth: 0.0,
        })
    }
}

/// Distance and azimuth from the origin to `p`.
pub(crate) fn closure_of(p: &Point) -> Closure {
    let azimuth = p.east.atan2(p.north).rem_euclid(TAU);
    Closure {
        distance: p.north.hypot(p.east),
        azimuth: if azimuth >= TAU { 0.0 } else { azimuth },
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
    if !(0.0..=std::f64::consts::PI).contains(&s.inc) {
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
        azi: if s.azi == TAU { 0.0 } else { s.azi },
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
