//! Published listings reproduced within their printed rounding (fixtures/reference/SOURCES.md).

use boresight_survey::{Method, Station, TieIn, Trajectory};

use crate::common::{Listing, fixtures};

fn stations(md: &[f64], inc: &[f64], azi: &[f64]) -> Vec<Station> {
    (0..md.len())
        .map(|i| Station {
            md: md[i],
            inc: inc[i].to_radians(),
            azi: azi[i].to_radians(),
        })
        .collect()
}

fn mc(stations: &[Station]) -> Trajectory {
    Trajectory::compute(stations, &TieIn::default(), Method::MinimumCurvature).expect("valid")
}

/// Largest |computed − listed| TVD of an ISCWSA example well.
fn iscwsa_worst_tvd(file: &str) -> (f64, usize) {
    let l = Listing::read(&fixtures().join("reference").join(file));
    let (md, inc, azi, tvd) = (
        l.col("md"),
        l.col("inc_deg"),
        l.col("azi_true_deg"),
        l.col("tvd_expected"),
    );
    let t = mc(&stations(&md, &inc, &azi));
    assert_eq!(t.points().len(), md.len());
    let worst = t
        .points()
        .iter()
        .zip(&tvd)
        .map(|(p, e)| (p.tvd - e).abs())
        .fold(0.0, f64::max);
    (worst, md.len())
}

#[test]
fn iscwsa_1_metres() {
    let (worst, n) = iscwsa_worst_tvd("iscwsa1_mwd_rev5_wellpath_cov.csv");
    assert!(n > 200);
    assert!(worst < 0.01, "worst TVD difference {worst} m");
}

#[test]
fn iscwsa_2_feet() {
    let (worst, _) = iscwsa_worst_tvd("iscwsa2_mwd_rev5_wellpath_cov.csv");
    assert!(worst < 0.04, "worst TVD difference {worst} ft");
}

#[test]
fn iscwsa_3_through_horizontal_and_north() {
    let l = Listing::read(&fixtures().join("reference/iscwsa3_mwd_rev5_wellpath_cov.csv"));
    assert!(l.col("inc_deg").iter().any(|i| *i > 100.0));
    let azi = l.col("azi_true_deg");
    assert!(
        azi.iter().any(|a| *a > 270.0),
        "the azimuth turns through west"
    );
    let (worst, _) = iscwsa_worst_tvd("iscwsa3_mwd_rev5_wellpath_cov.csv");
    assert!(worst < 0.04, "worst TVD difference {worst} m");
}

/// The vendor report prints unrounded numbers: TVD, NS, EW, VS (on 177.43°) and DLS per
/// 100 ft are reproduced to 1e-6 ft (and 1e-6 °/100 ft).
#[test]
fn vendor_report_well_9h() {
    let l = Listing::read(&fixtures().join("reference/wellpathpy_well-9H_full.csv"));
    let md = l.col("Measured Depth ( ft )");
    let t0 = mc(&stations(
        &md,
        &l.col("Inclination ( deg )"),
        &l.col("Azimuth Grid ( deg )"),
    ));
    let mut t = t0.clone();
    t.set_vs_azimuth(Some(177.43f64.to_radians()));
    let columns = [
        ("TVD ( ft )", 0usize),
        ("NS Grid North ( ft )", 1),
        ("EW Grid North ( ft )", 2),
        ("Vertical Section ( ft )", 3),
        ("DLS ( deg/100 ft )", 4),
    ];
    for (name, which) in columns {
        let listed = l.col(name);
        let worst = t
            .points()
            .iter()
            .zip(&listed)
            .map(|(p, e)| {
                let v = match which {
                    0 => p.tvd,
                    1 => p.north,
                    2 => p.east,
                    3 => p.vsec,
                    _ => (p.dls * 100.0).to_degrees(),
                };
                (v - e).abs()
            })
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "{name}: worst difference {worst}");
    }
}

/// The ISCWSA clearance reference well prints TVD, north and east to 0.1 m: reproduced
/// within that rounding at the stations, and at MDs between stations interpolated on the
/// arc.
#[test]
fn clearance_reference_well() {
    let l = Listing::read(&fixtures().join("reference/clearance_set_reference_well.csv"));
    let md = l.col("md");
    let t = mc(&stations(&md, &l.col("inc_deg"), &l.col("azi_grid_deg")));
    for (name, listed) in [
        ("tvd", l.col("tvd")),
        ("north", l.col("north")),
        ("east", l.col("east")),
    ] {
        for (p, e) in t.points().iter().zip(&listed) {
            let v = match name {
                "tvd" => p.tvd,
                "north" => p.north,
                _ => p.east,
            };
            assert!(
                (v - e).abs() <= 0.05 + 1e-9,
                "{name} at MD {}: {v} vs {e}",
                p.md
            );
        }
    }
    // At the listed stations, interpolation returns the stations themselves.
    let at = t.at_mds(&md).expect("inside");
    assert_eq!(at, t.points());
    // Leave one station out and interpolate at its MD with the neighbours' arc: where
    // both neighbouring intervals are one designed arc (equal DLS: a hold, or a build or
    // turn of constant curvature) the listing is reproduced within its rounding.
    let (inc, azi) = (l.col("inc_deg"), l.col("azi_grid_deg"));
    let (tvd, north, east) = (l.col("tvd"), l.col("north"), l.col("east"));
    let mut checked = 0;
    for i in 1..md.len() - 1 {
        let (d1, d2) = (t.points()[i].dls, t.points()[i + 1].dls);
        if (d1 - d2).abs() > 1e-9 * d1.max(1e-12) {
            continue;
        }
        let skip = |v: &[f64]| [&v[..i], &v[i + 1..]].concat();
        let without = mc(&stations(&skip(&md), &skip(&inc), &skip(&azi)));
        // The listing's own positions of the neighbour carry the rounding, so shift the
        // interpolated point by the neighbour's (computed − listed) offset.
        let p = without.at_md(md[i]).expect("inside");
        let q = &t.points()[i - 1];
        let offset = [
            q.tvd - tvd[i - 1],
            q.north - north[i - 1],
            q.east - east[i - 1],
        ];
        let d = [
            p.tvd - offset[0] - tvd[i],
            p.north - offset[1] - north[i],
            p.east - offset[2] - east[i],
        ];
        let worst = d.iter().map(|x| x.abs()).fold(0.0, f64::max);
        assert!(worst <= 0.1 + 1e-9, "MD {}: {worst}", md[i]);
        checked += 1;
    }
    assert!(checked > 50, "{checked}");
}
