//! Properties of minimum curvature that any correct implementation has.

use boresight_survey::{Method, Station, TieIn, Trajectory};
use proptest::prelude::*;

fn mc(stations: &[Station]) -> Trajectory {
    Trajectory::compute(stations, &TieIn::default(), Method::MinimumCurvature).expect("valid")
}

fn unit(inc: f64, azi: f64) -> [f64; 3] {
    [inc.sin() * azi.cos(), inc.sin() * azi.sin(), inc.cos()]
}

prop_compose! {
    /// A random well: 2 to 60 stations, course lengths 1 to 200, any direction but a
    /// near-reversal within one interval.
    fn well()(n in 2usize..60)(
        steps in prop::collection::vec(1.0..200.0f64, n),
        incs in prop::collection::vec(0.0..180.0f64, n),
        azis in prop::collection::vec(0.0..360.0f64, n),
    ) -> Vec<Station> {
        let mut md = 0.0;
        let mut out: Vec<Station> = Vec::new();
        for i in 0..steps.len() {
            md += if i == 0 { 0.0 } else { steps[i] };
            let mut s = Station { md, inc: incs[i].to_radians(), azi: azis[i].to_radians() };
            // Keep doglegs below 170° so the ratio factor stays moderate.
            if let Some(p) = out.last() {
                let (a, b) = (unit(p.inc, p.azi), unit(s.inc, s.azi));
                let dot: f64 = (0..3).map(|k| a[k] * b[k]).sum();
                if dot < (170f64).to_radians().cos() {
                    s.inc = p.inc;
                    s.azi = p.azi;
                }
            }
            out.push(s);
        }
        out
    }
}

/// An independent minimum curvature: the acos form of the dogleg and the plain ratio
/// factor (docs/model.md#minimum-curvature, first form), for comparison.
fn naive(stations: &[Station]) -> Vec<[f64; 3]> {
    let mut pos = vec![[0.0; 3]];
    for w in stations.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let cos_beta =
            (b.inc - a.inc).cos() - a.inc.sin() * b.inc.sin() * (1.0 - (b.azi - a.azi).cos());
        let beta = cos_beta.clamp(-1.0, 1.0).acos();
        let rf = if beta > 1e-6 {
            2.0 / beta * (beta / 2.0).tan()
        } else {
            1.0 + beta * beta / 12.0
        };
        let (ta, tb) = (unit(a.inc, a.azi), unit(b.inc, b.azi));
        let last = pos[pos.len() - 1];
        let d = b.md - a.md;
        pos.push(std::array::from_fn(|k| {
            last[k] + d / 2.0 * (ta[k] + tb[k]) * rf
        }));
    }
    pos
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn agrees_with_an_independent_implementation(w in well()) {
        let t = mc(&w);
        let reference = naive(&w);
        let length = w[w.len() - 1].md.max(1.0);
        for (p, r) in t.points().iter().zip(&reference) {
            // 1e-9 per unit of length: far inside the brief's 1e-6 m per km... of
            // f64 rounding the acos form alone loses up to ~1e-8 relative near β = 0.
            let tol = 1e-9 * length;
            prop_assert!((p.north - r[0]).abs() < tol, "{} vs {}", p.north, r[0]);
            prop_assert!((p.east - r[1]).abs() < tol);
            prop_assert!((p.tvd - r[2]).abs() < tol);
        }
    }

    #[test]
    fn a_straight_leg_is_linear(inc in 0.0..180.0f64, azi in 0.0..360.0f64,
                                mds in prop::collection::vec(0.1..500.0f64, 1..20)) {
        let (i, a) = (inc.to_radians(), azi.to_radians());
        let mut md = 0.0;
        let mut st = vec![Station { md, inc: i, azi: a }];
        for d in mds { md += d; st.push(Station { md, inc: i, azi: a }); }
        let tie = TieIn { inc: i, azi: a, ..TieIn::default() };
        let t = Trajectory::compute(&st, &tie, Method::MinimumCurvature).expect("valid");
        let u = unit(i, a);
        for p in t.points() {
            prop_assert!((p.north - p.md * u[0]).abs() < 1e-9 * p.md.max(1.0));
            prop_assert!((p.east - p.md * u[1]).abs() < 1e-9 * p.md.max(1.0));
            prop_assert!((p.tvd - p.md * u[2]).abs() < 1e-9 * p.md.max(1.0));
            prop_assert_eq!(p.dls, 0.0);
        }
    }

    /// Stations on one circle (radius R, in a random plane through a random start
    /// direction): minimum curvature puts every station on the circle.
    #[test]
    fn a_circular_arc_is_reproduced(inc0 in 5.0..175.0f64, azi0 in 0.0..360.0f64,
                                    roll in 0.0..360.0f64, radius in 50.0..5000.0f64,
                                    n in 2usize..40, turn in 1.0..170.0f64) {
        let t1 = unit(inc0.to_radians(), azi0.to_radians());
        // A unit normal to t1, rolled about it by `roll`.
        let helper = if t1[2].abs() < 0.9 { [0.0, 0.0, 1.0] } else { [1.0, 0.0, 0.0] };
        let cross = |a: [f64; 3], b: [f64; 3]| [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]];
        let norm = |a: [f64; 3]| { let l = (a[0]*a[0]+a[1]*a[1]+a[2]*a[2]).sqrt(); a.map(|x| x / l) };
        let e1 = norm(cross(t1, helper));
        let e2 = cross(t1, e1);
        let (sr, cr) = roll.to_radians().sin_cos();
        let nrm: [f64; 3] = std::array::from_fn(|k| cr * e1[k] + sr * e2[k]);
        let total = turn.to_radians();
        let mut stations = Vec::new();
        let mut truth = Vec::new();
        for j in 0..=n {
            let x = total * j as f64 / n as f64;
            let t: [f64; 3] = std::array::from_fn(|k| x.cos() * t1[k] + x.sin() * nrm[k]);
            let p: [f64; 3] = std::array::from_fn(|k| radius * (x.sin() * t1[k] + (1.0 - x.cos()) * nrm[k]));
            let inc = (t[0].hypot(t[1])).atan2(t[2]);
            let azi = t[1].atan2(t[0]).rem_euclid(std::f64::consts::TAU);
            stations.push(Station { md: radius * x, inc, azi });
            truth.push(p);
        }
        let tie = TieIn { inc: stations[0].inc, azi: stations[0].azi, ..TieIn::default() };
        let t = Trajectory::compute(&stations, &tie, Method::MinimumCurvature).expect("valid");
        for (p, q) in t.points().iter().zip(&truth) {
            let tol = 1e-9 * radius;
            prop_assert!((p.north - q[0]).abs() < tol && (p.east - q[1]).abs() < tol && (p.tvd - q[2]).abs() < tol,
                "{:?} vs {:?}", (p.north, p.east, p.tvd), q);
            if p.md > 0.0 {
                prop_assert!((p.dls * radius - 1.0).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn interpolation_at_a_station_returns_the_station(w in well()) {
        let t = mc(&w);
        for p in t.points() {
            prop_assert_eq!(t.at_md(p.md).expect("inside"), p);
        }
    }

    /// Splitting an interval at interpolated points and recomputing gives the same end.
    #[test]
    fn positions_do_not_depend_on_how_an_arc_is_split(w in well(), cuts in prop::collection::vec(0.0..1.0f64, 1..6)) {
        let t = mc(&w);
        let (first, last) = (w[0].md, w[w.len() - 1].md);
        let mut mds: Vec<f64> = cuts.iter().map(|c| first + c * (last - first)).collect();
        mds.extend(w.iter().map(|s| s.md));
        mds.sort_by(f64::total_cmp);
        mds.dedup();
        let extra: Vec<Station> = t.at_mds(&mds).expect("inside").iter()
            .map(|p| Station { md: p.md, inc: p.inc, azi: p.azi }).collect();
        let t2 = mc(&extra);
        let length = last.max(1.0);
        for p in t.points() {
            let q = t2.at_md(p.md).expect("inside");
            prop_assert!((p.north - q.north).abs() < 1e-9 * length);
            prop_assert!((p.east - q.east).abs() < 1e-9 * length);
            prop_assert!((p.tvd - q.tvd).abs() < 1e-9 * length);
        }
    }
}
