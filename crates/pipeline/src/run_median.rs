//! QC of B_total and dip without a reference field: against the run's own median
//! (docs/model.md#quality-control). A probe solved with the wrong sensor model (a tilted
//! probe solved as orthogonal, say) scatters its B_total and dip with toolface; a station
//! far from the rest of its run is suspect whatever the true field is, so it is flagged B
//! or DIP even when no reference was given.

use boresight_solver::{BodyAngles, QcLimits};

/// The values a run's B_total and dip were checked against, where no reference gave them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunMedian {
    /// The median B_total of the run, nT, when no reference B_total was given.
    pub b_total: Option<f64>,
    /// The median dip of the run, rad, when no reference dip was given.
    pub dip: Option<f64>,
    /// The stations the medians are of.
    pub stations: usize,
}

impl RunMedian {
    /// Fewest stations for a median to stand for the run (with two, each is as far from the
    /// median as the other).
    pub const MIN_STATIONS: usize = 3;
}

/// `limits` with the run's median in place of each missing reference value, and those
/// medians; `limits` unchanged (and `None`) when the reference gives both, or the run has
/// fewer than [`RunMedian::MIN_STATIONS`] stations with finite values.
pub fn with_run_median<'a>(
    limits: &QcLimits,
    angles: impl Iterator<Item = &'a BodyAngles> + Clone,
) -> (QcLimits, Option<RunMedian>) {
    if limits.b_total.is_some() && limits.dip.is_some() {
        return (*limits, None);
    }
    let b_total = median(angles.clone().map(|a| a.b_total));
    let dip = median(angles.map(|a| a.dip));
    let (Some((b_median, n)), Some((dip_median, _))) = (b_total, dip) else {
        return (*limits, None);
    };
    if n < RunMedian::MIN_STATIONS {
        return (*limits, None);
    }
    let median = RunMedian {
        b_total: limits.b_total.is_none().then_some(b_median),
        dip: limits.dip.is_none().then_some(dip_median),
        stations: n,
    };
    let checked = QcLimits {
        b_total: limits.b_total.or(median.b_total),
        dip: limits.dip.or(median.dip),
        ..*limits
    };
    (checked, Some(median))
}

/// The median of the finite values and how many there were; `None` when there are none.
pub(crate) fn median(values: impl Iterator<Item = f64>) -> Option<(f64, usize)> {
    let mut v: Vec<f64> = values.filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let m = if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    };
    Some((m, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn angles(b: f64, dip_deg: f64) -> BodyAngles {
        BodyAngles {
            inclination: 0.5,
            toolface: 0.0,
            azimuth_mag: 0.0,
            dip: dip_deg.to_radians(),
            g_total: 1.0,
            b_total: b,
        }
    }

    #[test]
    fn a_station_far_from_its_runs_median_is_flagged_without_a_reference() {
        let run: Vec<BodyAngles> = [
            (50_000.0, 65.0),
            (50_100.0, 65.1),
            (49_950.0, 64.95),
            (51_000.0, 66.0),
            (50_020.0, 65.02),
        ]
        .iter()
        .map(|&(b, d)| angles(b, d))
        .collect();
        let (limits, median) = with_run_median(&QcLimits::default(), run.iter());
        let median = median.expect("five stations"); // ok: test
        assert_eq!(median.b_total, Some(50_020.0));
        assert!((median.dip.expect("dip") - 65.02_f64.to_radians()).abs() < 1e-12); // ok: test
        assert_eq!(median.stations, 5);
        let flagged: Vec<String> = run.iter().map(|a| limits.check(a).to_string()).collect();
        assert_eq!(flagged, ["", "", "", "B;DIP", ""]);
    }

    #[test]
    fn a_given_reference_wins_and_short_runs_are_left_alone() {
        let run = [angles(50_000.0, 65.0), angles(52_000.0, 70.0)];
        let (limits, median) = with_run_median(&QcLimits::default(), run.iter());
        assert_eq!((limits, median), (QcLimits::default(), None));
        let given = QcLimits {
            b_total: Some(1.0),
            dip: Some(0.1),
            ..QcLimits::default()
        };
        let three = [run[0], run[1], run[0]];
        assert_eq!(with_run_median(&given, three.iter()), (given, None));
        let half = QcLimits {
            b_total: Some(50_000.0),
            ..QcLimits::default()
        };
        let (limits, median) = with_run_median(&half, three.iter());
        let median = median.expect("three stations"); // ok: test
        assert_eq!((median.b_total, limits.b_total), (None, Some(50_000.0)));
        assert_eq!(limits.dip, Some(65.0_f64.to_radians()));
    }
}
