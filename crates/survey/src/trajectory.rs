//! Stations to positions (docs/model.md#minimum-curvature).
//!
//! The trajectory is kept as columns (one vector per quantity), the way it is read from a
//! CSV or Parquet file and written back: a million-station survey moves through the tool
//! without being copied into rows and out again.

use std::f64::consts::TAU;

use boresight_types::Units;
use rayon::prelude::*;

use crate::SurveyError;
use crate::kernel::{CHUNK, ChunkOut, ChunkTotal, Kernel};
use crate::method::Method;
use crate::stations::{AngleUnit, Station, Stations, TieIn};
use crate::validate::{check_tie_in, checked};

/// Rows below which a cheap per-row pass stays on one thread: a rayon split wakes the
/// other thread for a few µs of work (a short well's pass is done before it is up).
const MIN_PARALLEL: usize = 8192;

/// A point of the trajectory: a station or a position between stations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Measured depth.
    pub md: f64,
    /// Inclination, rad.
    pub inc: f64,
    /// Azimuth, rad.
    pub azi: f64,
    /// True vertical depth.
    pub tvd: f64,
    /// North coordinate.
    pub north: f64,
    /// East coordinate.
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
    /// Horizontal distance.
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
    /// MDs.
    pub md: Vec<f64>,
    /// Inclinations, in `angle_unit`.
    pub inc: Vec<f64>,
    /// Azimuths, in `angle_unit`.
    pub azi: Vec<f64>,
    /// The unit the angle columns are in.
    pub angle_unit: AngleUnit,
    /// TVDs.
    pub tvd: Vec<f64>,
    /// North coordinates.
    pub north: Vec<f64>,
    /// East coordinates.
    pub east: Vec<f64>,
    /// DLS of the interval ending at each row, radians per unit length.
    pub dls: Vec<f64>,
    /// The length unit of `md` and the positions.
    pub units: Units,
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
        // A short well's on this thread: handing 4 small allocations to the other cost more
        // than they do (the join's wake-up, measured on walks of 81 stations).
        let ((mut tvd, mut north), (mut east, mut dls)) = if n < CHUNK {
            ((zeros(), zeros()), (zeros(), zeros()))
        } else {
            rayon::join(|| rayon::join(zeros, zeros), || rayon::join(zeros, zeros))
        };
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

    /// TVD of every point.
    pub fn tvd(&self) -> &[f64] {
        &self.tvd
    }

    /// North coordinate of every point.
    pub fn north(&self) -> &[f64] {
        &self.north
    }

    /// East coordinate of every point.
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
            .with_min_len(MIN_PARALLEL)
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
            units: self.stations.units,
            tvd: self.tvd,
            north: self.north,
            east: self.east,
            dls: self.dls,
        }
    }

    /// How the path between stations is modelled.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The length unit of the MDs, positions and vertical section (DLS is per unit
    /// length of it).
    pub fn units(&self) -> Units {
        self.stations.units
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

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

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
