//! Positions between stations: on the arc for minimum curvature (docs/model.md#minimum-curvature: "positions
//! between stations lie on the circular arc, not on a straight line").

use std::f64::consts::{PI, TAU};

use crate::method::{Direction, Method, angle_step, dogleg, increment};
use crate::trajectory::Point;
use crate::{SurveyError, Trajectory};

/// `sin(xβ)/sin β`, the weight of the slerp, with its series for small β.
fn slerp_weight(x: f64, beta: f64) -> f64 {
    if beta < 1e-4 {
        x * (1.0 + (1.0 - x * x) * beta * beta / 6.0)
    } else {
        (x * beta).sin() / beta.sin()
    }
}

impl Trajectory {
    /// The point at `md`, which must lie within the trajectory. At a station it is the
    /// station itself; between stations, minimum curvature puts it on the arc (its
    /// direction turned by the same fraction of the dogleg), the other methods use their
    /// own model of the interval with inclination and azimuth interpolated linearly.
    pub fn at_md(&self, md: f64) -> Result<Point, SurveyError> {
        let mds = self.stations.md();
        let (first, last) = match (mds.first(), mds.last()) {
            (Some(f), Some(l)) => (*f, *l),
            _ => return Err(SurveyError::Empty),
        };
        let outside = SurveyError::OutsideTrajectory { md, first, last };
        if md.is_nan() || md < first || md > last {
            return Err(outside);
        }
        // First point with p.md >= md.
        let i = mds.partition_point(|m| *m < md);
        let upper = self.point(i).ok_or(outside.clone())?;
        if upper.md == md {
            return Ok(upper);
        }
        let lower = i
            .checked_sub(1)
            .and_then(|k| self.point(k))
            .ok_or(outside)?;
        Ok(self.between(&lower, &upper, md))
    }

    /// Point at `md` strictly inside the interval (a, b).
    fn between(&self, a: &Point, b: &Point, md: f64) -> Point {
        let da = Direction::new(a.inc, a.azi);
        let db = Direction::new(b.inc, b.azi);
        let x = (md - a.md) / (b.md - a.md);
        let (inc, azi) = match self.method {
            Method::MinimumCurvature => {
                let beta = dogleg(&da, &db).beta;
                let (wa, wb) = (slerp_weight(1.0 - x, beta), slerp_weight(x, beta));
                let (ta, tb) = (da.tangent(), db.tangent());
                let t: [f64; 3] = std::array::from_fn(|k| wa * ta[k] + wb * tb[k]);
                let horizontal = t[0].hypot(t[1]);
                let azi = if horizontal > 0.0 {
                    t[1].atan2(t[0]).rem_euclid(TAU)
                } else {
                    a.azi
                };
                (horizontal.atan2(t[2]), if azi >= TAU { 0.0 } else { azi })
            }
            _ => {
                let azi = (a.azi + x * angle_step(a.azi, b.azi)).rem_euclid(TAU);
                (
                    a.inc + x * (b.inc - a.inc),
                    if azi >= TAU { 0.0 } else { azi },
                )
            }
        };
        let (d, _) = increment(self.method, md - a.md, &da, &Direction::new(inc, azi));
        let (s, c) = self.vs_azimuth.sin_cos();
        let (north, east) = (a.north + d[0], a.east + d[1]);
        Point {
            md,
            inc,
            azi,
            tvd: a.tvd + d[2],
            north,
            east,
            dls: b.dls,
            vsec: north * c + east * s,
        }
    }

    /// Points at exactly these MDs.
    pub fn at_mds(&self, mds: &[f64]) -> Result<Vec<Point>, SurveyError> {
        mds.iter().map(|md| self.at_md(*md)).collect()
    }

    /// The stations plus a point every `step` along hole from the first point.
    pub fn with_step(&self, step: f64) -> Result<Vec<Point>, SurveyError> {
        if !step.is_finite() || step <= 0.0 {
            return Err(SurveyError::Step(step));
        }
        let points = self.points();
        let (first, last) = match (points.first(), points.last()) {
            (Some(f), Some(l)) => (f.md, l.md),
            _ => return Err(SurveyError::Empty),
        };
        let mut out = Vec::with_capacity(points.len() + ((last - first) / step) as usize);
        let mut k = 1.0;
        for (i, p) in points.iter().enumerate() {
            if i > 0 {
                let a = &points[i - 1];
                loop {
                    let md = first + k * step;
                    if md >= p.md {
                        break;
                    }
                    if md > a.md {
                        out.push(self.between(a, p, md));
                    }
                    k += 1.0;
                }
                if first + k * step == p.md {
                    k += 1.0;
                }
            }
            out.push(*p);
        }
        Ok(out)
    }

    /// Every MD at which the path reaches `tvd`, in order (a path that turns upward can
    /// cross a TVD several times). On a minimum-curvature arc the vertical position is
    /// `v(x) = v1 + R (t1z sin x + nz (1 − cos x))` for the turned angle x in [0, β],
    /// solved in closed form; the other methods are solved by bisection.
    pub fn mds_at_tvd(&self, tvd: f64) -> Vec<f64> {
        let mut out = Vec::new();
        let points = self.points();
        if let Some(p) = points.first()
            && p.tvd == tvd
        {
            out.push(p.md);
        }
        for w in points.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let mut found = match self.method {
                Method::MinimumCurvature => arc_crossings(a, b, tvd),
                _ => self.bisect_crossings(a, b, tvd),
            };
            // Each interval reports crossings in (a.md, b.md]: none counted twice.
            found.retain(|md| *md > a.md && *md <= b.md);
            found.sort_by(f64::total_cmp);
            out.extend(found);
        }
        out.dedup();
        out
    }

    fn bisect_crossings(&self, a: &Point, b: &Point, tvd: f64) -> Vec<f64> {
        const PIECES: usize = 32;
        let mut out = Vec::new();
        let at = |md: f64| {
            if md >= b.md {
                *b
            } else if md <= a.md {
                *a
            } else {
                self.between(a, b, md)
            }
        };
        let mds: Vec<f64> = (0..=PIECES)
            .map(|k| a.md + (b.md - a.md) * k as f64 / PIECES as f64)
            .collect();
        for w in mds.windows(2) {
            let (mut lo, mut hi) = (w[0], w[1]);
            let (flo, fhi) = (at(lo).tvd - tvd, at(hi).tvd - tvd);
            if fhi == 0.0 {
                out.push(hi);
                continue;
            }
            if flo * fhi > 0.0 || flo == 0.0 {
                continue;
            }
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if (at(mid).tvd - tvd) * flo > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push(0.5 * (lo + hi));
        }
        out
    }
}

/// Closed-form crossings of a TVD on the minimum-curvature arc from a to b.
fn arc_crossings(a: &Point, b: &Point, tvd: f64) -> Vec<f64> {
    let (da, db) = (Direction::new(a.inc, a.azi), Direction::new(b.inc, b.azi));
    let beta = dogleg(&da, &db).beta;
    let dmd = b.md - a.md;
    let c = tvd - a.tvd;
    let (ta, tb) = (da.tangent(), db.tangent());
    if beta < 1e-9 {
        // Straight: v = v1 + s·t1z.
        return if ta[2] != 0.0 {
            vec![a.md + c / ta[2]]
        } else {
            Vec::new()
        };
    }
    let r = dmd / beta;
    let nz = (tb[2] - ta[2] * beta.cos()) / beta.sin();
    // A sin x − B cos x = c − B, with A = R t1z, B = R nz:  hyp·sin(x − φ) = c − B.
    let (big_a, big_b) = (r * ta[2], r * nz);
    let hyp = big_a.hypot(big_b);
    if hyp == 0.0 {
        return Vec::new();
    }
    let q = (c - big_b) / hyp;
    if !(-1.0..=1.0).contains(&q) {
        return Vec::new();
    }
    let phi = big_b.atan2(big_a);
    let y = q.asin();
    let mut out = Vec::new();
    for base in [phi + y, phi + PI - y] {
        for k in -2..=2 {
            let x = base + k as f64 * TAU;
            if (-1e-12..=beta + 1e-12).contains(&x) {
                out.push(a.md + r * x.clamp(0.0, beta));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::{Method, Station, TieIn, Trajectory};

    fn st(md: f64, inc: f64, azi: f64) -> Station {
        Station {
            md,
            inc: inc.to_radians(),
            azi: azi.to_radians(),
        }
    }

    fn build_and_turn() -> Trajectory {
        Trajectory::compute(
            &[
                st(0.0, 0.0, 0.0),
                st(500.0, 0.0, 0.0),
                st(1500.0, 120.0, 45.0),
                st(2000.0, 120.0, 45.0),
            ],
            &TieIn::default(),
            Method::MinimumCurvature,
        )
        .expect("valid") // ok: test
    }

    #[test]
    fn interpolation_at_a_station_returns_the_station() {
        let t = build_and_turn();
        for p in t.points() {
            assert_eq!(t.at_md(p.md).expect("inside"), p); // ok: test
        }
        assert!(t.at_md(-1.0).is_err() && t.at_md(2000.5).is_err() && t.at_md(f64::NAN).is_err());
    }

    #[test]
    fn a_path_that_turns_upward_crosses_a_tvd_twice() {
        let t = build_and_turn();
        let max_tvd = t
            .with_step(1.0)
            .expect("step") // ok: test
            .iter()
            .map(|p| p.tvd)
            .fold(f64::MIN, f64::max);
        let target = t.points()[2].tvd + 1.0;
        assert!(target < max_tvd);
        let mds = t.mds_at_tvd(target);
        assert_eq!(mds.len(), 2, "{mds:?}");
        for md in &mds {
            assert!((t.at_md(*md).expect("inside").tvd - target).abs() < 1e-9); // ok: test
        }
        assert_eq!(t.mds_at_tvd(250.0), vec![250.0]);
        assert!(t.mds_at_tvd(max_tvd + 1.0).is_empty());
    }

    #[test]
    fn other_methods_cross_by_bisection() {
        let t0 = build_and_turn();
        let pts: Vec<Station> = t0
            .points()
            .iter()
            .map(|p| Station {
                md: p.md,
                inc: p.inc,
                azi: p.azi,
            })
            .collect();
        let t =
            Trajectory::compute(&pts, &TieIn::default(), Method::RadiusOfCurvature).expect("valid"); // ok: test
        // Down through 700 in the build, and up through it again in the last leg.
        let target = 700.0;
        let mds = t.mds_at_tvd(target);
        assert_eq!(mds.len(), 2, "{mds:?}");
        assert!(
            mds[0] > 500.0 && mds[0] < 1500.0 && mds[1] > 1500.0,
            "{mds:?}"
        );
        for md in mds {
            assert!((t.at_md(md).expect("inside").tvd - target).abs() < 1e-8); // ok: test
        }
    }

    #[test]
    fn step_keeps_the_stations_and_adds_regular_points() {
        let t = build_and_turn();
        let pts = t.with_step(300.0).expect("step"); // ok: test
        let mds: Vec<f64> = pts.iter().map(|p| p.md).collect();
        assert_eq!(
            mds,
            vec![
                0.0, 300.0, 500.0, 600.0, 900.0, 1200.0, 1500.0, 1800.0, 2000.0
            ]
        );
        assert!(t.with_step(0.0).is_err());
    }
}
