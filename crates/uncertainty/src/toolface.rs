//! The borehole toolface: the toolface of the hole's own curvature at each station, for the
//! Rev 0-2 sensor terms on a survey whose tool toolface is not known (SPE 67616 Appendix B;
//! docs/model.md#the-toolface-of-the-rev-0-2-terms).

use boresight_types::angle::wrap_tau;

/// Below this dogleg (rad) an interval is straight and gives no toolface of its own.
const STRAIGHT: f64 = 1e-9;

/// The toolface at each station of the arc that arrives there from the station above (the
/// first station: of the arc that leaves it), rad in [0, 2π); 0 (high side) where that arc
/// is straight. This reading reproduces every value of the seven cases of SPE 67616 Table 3 with
/// at most 7 % of the vector file's tolerance used (`crates/uncertainty/tests/spe67616.rs`); the toolface leaving each
/// station, or a straight arc keeping the toolface of the bend above, miss the lateral sigma
/// of wells 2 and 3 by 2.4-3.4 %.
pub fn borehole_toolface(inc: &[f64], azi: &[f64]) -> Vec<f64> {
    let n = inc.len().min(azi.len());
    (0..n)
        .map(|k| {
            let (from, to, leaving) = match k {
                0 if n > 1 => (0, 1, true),
                0 => return 0.0,
                k => (k - 1, k, false),
            };
            interval_toolface([inc[from], azi[from]], [inc[to], azi[to]], leaving).unwrap_or(0.0)
        })
        .collect()
}

/// The toolface of the arc from `a` to `b` (inclination, azimuth; rad) at its start
/// (`leaving`) or its end; `None` for a straight interval.
fn interval_toolface(a: [f64; 2], b: [f64; 2], leaving: bool) -> Option<f64> {
    let [i1, a1] = a;
    let [i2, a2] = b;
    let t1 = [i1.sin() * a1.cos(), i1.sin() * a1.sin(), i1.cos()];
    let t2 = [i2.sin() * a2.cos(), i2.sin() * a2.sin(), i2.cos()];
    let dot: f64 = t1.iter().zip(&t2).map(|(x, y)| x * y).sum();
    let cross = [
        t1[1] * t2[2] - t1[2] * t2[1],
        t1[2] * t2[0] - t1[0] * t2[2],
        t1[0] * t2[1] - t1[1] * t2[0],
    ];
    let dogleg = cross.iter().map(|x| x * x).sum::<f64>().sqrt().atan2(dot);
    if dogleg < STRAIGHT {
        return None;
    }
    let d_azi = a2 - a1;
    let (y, x) = if leaving {
        (
            i2.sin() * d_azi.sin(),
            i2.sin() * i1.cos() * d_azi.cos() - i1.sin() * i2.cos(),
        )
    } else {
        (
            i1.sin() * d_azi.sin(),
            i2.sin() * i1.cos() - i1.sin() * i2.cos() * d_azi.cos(),
        )
    };
    Some(wrap_tau(y.atan2(x)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_build_is_high_side_a_drop_low_side_a_turn_right_is_right() {
        let d = f64::to_radians;
        let build = borehole_toolface(&[d(10.0), d(12.0)], &[d(40.0), d(40.0)]);
        assert!(build.iter().all(|t| t.abs() < 1e-12), "{build:?}");
        let drop = borehole_toolface(&[d(12.0), d(10.0)], &[d(40.0), d(40.0)]);
        assert!(
            drop.iter().all(|t| (t - d(180.0)).abs() < 1e-12),
            "{drop:?}"
        );
        // A turn to the right at 90°: the toolface is 90° (right of high side).
        let turn = borehole_toolface(&[d(90.0), d(90.0)], &[d(40.0), d(45.0)]);
        assert!(turn.iter().all(|t| (t - d(90.0)).abs() < 1e-12), "{turn:?}");
    }

    #[test]
    fn a_straight_arc_is_high_side() {
        let d = f64::to_radians;
        let tf = borehole_toolface(
            &[d(20.0), d(18.0), d(18.0), d(18.0)],
            &[d(30.0), d(30.0), d(30.0), d(30.0)],
        );
        assert!((tf[0] - d(180.0)).abs() < 1e-12, "{tf:?}");
        assert!((tf[1] - d(180.0)).abs() < 1e-12, "{tf:?}");
        assert_eq!(&tf[2..], &[0.0, 0.0]);
        assert_eq!(borehole_toolface(&[d(5.0)], &[d(5.0)]), vec![0.0]);
        assert!(borehole_toolface(&[], &[]).is_empty());
    }
}
