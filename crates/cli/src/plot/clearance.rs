//! The clearance engineer's pictures of a clearance table (docs/model.md#clearance-plots):
//! the travelling cylinder (high side or north up), the ladder (centre-to-centre distance
//! against reference MD with the distance at SF 1) and the separation factor against MD,
//! shaded by the alarm rule. Each offset keeps the colour it has on the plan view.

use anyhow::{Result, anyhow};
use boresight_formats::Table;
use boresight_pipeline::{AlarmRule, OffsetClearance, Status};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{DrawResult, colour, legend, span};

/// One row of a clearance table, as the plots read it (angles in degrees, as in the file).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClearancePoint {
    /// The reference's MD.
    pub ref_md: f64,
    /// The separation factor.
    pub sf: f64,
    /// The centre-to-centre distance.
    pub cc_dist: f64,
    /// The distance at which the SF would be 1 (NaN in a file without `sf1_dist`).
    pub sf1_dist: f64,
    /// The travelling cylinder's angle from the high side, degrees (NaN without `tc_angle`).
    pub tc_angle: f64,
    /// The horizontal bearing to the offset's point, degrees.
    pub bearing: f64,
}

/// One offset's rows, in the reference's MD order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct OffsetSeries {
    /// The offset's name.
    pub name: String,
    /// Its rows.
    pub points: Vec<ClearancePoint>,
}

impl OffsetSeries {
    /// The series of each offset of a clearance run.
    pub fn of_results<'a>(
        results: impl IntoIterator<Item = &'a OffsetClearance>,
    ) -> Vec<OffsetSeries> {
        results
            .into_iter()
            .map(|o| OffsetSeries {
                name: o.name.clone(),
                points: o
                    .rows
                    .iter()
                    .map(|r| ClearancePoint {
                        ref_md: r.ref_md,
                        sf: r.approach.sf,
                        cc_dist: r.approach.distance,
                        sf1_dist: r.approach.sf_one_distance,
                        tc_angle: r.approach.highside.to_degrees(),
                        bearing: r.approach.bearing.to_degrees(),
                    })
                    .collect(),
            })
            .collect()
    }

    /// The least separation factor (NaN first: a factor that cannot be computed is the
    /// worst).
    fn minimum(&self) -> Option<f64> {
        self.points
            .iter()
            .map(|p| p.sf)
            .min_by(|a, b| match (a.is_nan(), b.is_nan()) {
                (true, _) => std::cmp::Ordering::Less,
                (_, true) => std::cmp::Ordering::Greater,
                _ => a.total_cmp(b),
            })
    }
}

/// What the clearance panels draw: the offsets, the rule that colours them, and whether
/// the travelling cylinder is drawn north up instead of high side up.
#[derive(Debug, Clone, PartialEq)]
pub struct ClearancePlot {
    /// Each offset's rows; offset k is drawn in trace k + 1's colour (the reference is
    /// the first trace).
    pub offsets: Vec<OffsetSeries>,
    /// The stop and review limits.
    pub rule: AlarmRule,
    /// North up (the horizontal bearing) instead of high side up.
    pub north_up: bool,
    /// The travelling cylinder's radius (and the ladder's top), in the wells' unit; `None`
    /// chooses one that shows the wells near the rule.
    pub radius: Option<f64>,
}

/// The offsets of a clearance table (`offset`, `ref_md`, `sf`, `cc_dist`, and where the
/// file has them `sf1_dist`, `tc_angle`, `bearing`), per offset in the file's order.
pub fn offset_series(t: &Table) -> Result<Vec<OffsetSeries>> {
    let names = t
        .column("offset")
        .map(|c| c.as_strings())
        .ok_or_else(|| anyhow!("no column 'offset' (not a clearance table)"))?;
    let col = |c: &str| {
        t.column(c)
            .and_then(|v| v.as_f64())
            .ok_or_else(|| anyhow!("no numeric column '{c}'"))
    };
    // Files written before a column existed still plot what they have.
    let optional = |c: &str| col(c).unwrap_or_else(|_| vec![f64::NAN; names.len()]);
    let (md, sf, cc) = (col("ref_md")?, col("sf")?, col("cc_dist")?);
    let (sf1, tc, bearing) = (
        optional("sf1_dist"),
        optional("tc_angle"),
        optional("bearing"),
    );
    let mut out: Vec<OffsetSeries> = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let p = ClearancePoint {
            ref_md: md[i],
            sf: sf[i],
            cc_dist: cc[i],
            sf1_dist: sf1[i],
            tc_angle: tc[i],
            bearing: bearing[i],
        };
        match out.iter_mut().find(|s| &s.name == name) {
            Some(s) => s.points.push(p),
            None => out.push(OffsetSeries {
                name: name.clone(),
                points: vec![p],
            }),
        }
    }
    Ok(out)
}

const STOP: RGBColor = RGBColor(214, 39, 40);
const REVIEW: RGBColor = RGBColor(230, 159, 0);
const GREY: RGBColor = RGBColor(80, 80, 80);

fn status_colour(s: Status) -> RGBColor {
    match s {
        Status::Stop => STOP,
        Status::Review => REVIEW,
        Status::Ok => RGBColor(44, 160, 44),
    }
}

/// The travelling cylinder's radius (and the ladder's top): the one given, else what
/// shows the wells that matter. Those are the wells whose least SF is below twice the
/// review limit (all of them when none is): the radius holds three times the farthest of
/// their closest approaches and one and a half times their largest distance at SF 1, and
/// no more than every point needs. A field's far wells would otherwise shrink the near
/// ones to the centre; points beyond the radius are left out.
fn cylinder_radius(plot: &ClearancePlot) -> f64 {
    if let Some(r) = plot.radius.filter(|r| r.is_finite() && *r > 0.0) {
        return r;
    }
    let finite = |v: f64| v.is_finite().then_some(v);
    let near: Vec<&OffsetSeries> = plot
        .offsets
        .iter()
        .filter(|s| {
            s.minimum()
                .is_some_and(|m| m.is_nan() || m < 2.0 * plot.rule.review)
        })
        .collect();
    let near: Vec<&OffsetSeries> = if near.is_empty() {
        plot.offsets.iter().collect()
    } else {
        near
    };
    let all = plot
        .offsets
        .iter()
        .flat_map(|s| s.points.iter().filter_map(|p| finite(p.cc_dist)))
        .fold(0.0f64, f64::max);
    let closest = near
        .iter()
        .filter_map(|s| {
            s.points
                .iter()
                .filter_map(|p| finite(p.cc_dist))
                .min_by(f64::total_cmp)
        })
        .fold(0.0f64, f64::max);
    let allowance = near
        .iter()
        .flat_map(|s| s.points.iter().filter_map(|p| finite(p.sf1_dist)))
        .fold(0.0f64, f64::max);
    let r = all.min((3.0 * closest).max(1.5 * allowance));
    if r > 0.0 { nice_ceiling(r) } else { 1.0 }
}

/// The least of 1, 2, 2.5 or 5 times a power of ten that is at least `v` (> 0).
fn nice_ceiling(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|c| *c >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}

/// The direction a point is drawn in: clockwise from up, radians.
fn cylinder_angle(p: &ClearancePoint, north_up: bool) -> f64 {
    if north_up { p.bearing } else { p.tc_angle }.to_radians()
}

/// The travelling cylinder: each offset's closest points around the reference, at their
/// centre-to-centre distance, high side (or north) up, clockwise looking down the hole;
/// rings of distance, each offset's least SF marked in its rule colour.
pub fn travelling_cylinder(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    plot: &ClearancePlot,
    u: &str,
) -> DrawResult {
    let radius = cylinder_radius(plot);
    // Equal aspect: a ring is round.
    let (w, h) = area.dim_in_pixel();
    let (pw, ph) = ((w as f64 - 20.0).max(1.0), (h as f64 - 50.0).max(1.0));
    let scale = 2.2 * radius / pw.min(ph);
    let (xr, yr) = (scale * pw / 2.0, scale * ph / 2.0);
    let caption = if plot.north_up {
        "Travelling cylinder (north up)"
    } else {
        "Travelling cylinder (high side up)"
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 16))
        .margin(10)
        .build_cartesian_2d(-xr..xr, -yr..yr)?;
    let ring = |r: f64| -> Vec<(f64, f64)> {
        (0..=96)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 96.0;
                (r * a.sin(), r * a.cos())
            })
            .collect()
    };
    let light = RGBColor(200, 200, 200);
    for k in 1..=4 {
        let r = radius * k as f64 / 4.0;
        chart.draw_series(std::iter::once(PathElement::new(ring(r), light)))?;
        chart.draw_series(std::iter::once(Text::new(
            format!("{} {u}", boresight_types::Shortest(r)),
            (r * 45f64.to_radians().sin(), r * 45f64.to_radians().cos()),
            ("sans-serif", 11).into_font().color(&GREY),
        )))?;
    }
    let labels = if plot.north_up {
        ["N", "E", "S", "W"]
    } else {
        ["HS 0°", "90°", "180°", "270°"]
    };
    for (j, label) in labels.iter().enumerate() {
        let a = std::f64::consts::FRAC_PI_2 * j as f64;
        let (s, c) = a.sin_cos();
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (radius * s, radius * c)],
            light,
        )))?;
        chart.draw_series(std::iter::once(Text::new(
            label.to_string(),
            (1.06 * radius * s - 0.04 * radius, 1.06 * radius * c),
            ("sans-serif", 12).into_font().color(&GREY),
        )))?;
    }
    chart.draw_series(std::iter::once(Cross::new((0.0, 0.0), 5, BLACK)))?;
    for (k, s) in plot.offsets.iter().enumerate() {
        let color = colour(k + 1);
        let xy = |p: &ClearancePoint| -> Option<(f64, f64)> {
            let a = cylinder_angle(p, plot.north_up);
            (a.is_finite() && p.cc_dist.is_finite() && p.cc_dist <= radius)
                .then(|| (p.cc_dist * a.sin(), p.cc_dist * a.cos()))
        };
        // Lines join consecutive points inside the cylinder only.
        let mut run: Vec<(f64, f64)> = Vec::new();
        for p in &s.points {
            match xy(p) {
                Some(q) => run.push(q),
                None if !run.is_empty() => {
                    chart.draw_series(std::iter::once(PathElement::new(
                        std::mem::take(&mut run),
                        color.stroke_width(2),
                    )))?;
                }
                None => {}
            }
        }
        if !run.is_empty() {
            chart.draw_series(std::iter::once(PathElement::new(
                run,
                color.stroke_width(2),
            )))?;
        }
        // The least SF's point, in the colour of its status by the rule.
        let least = s
            .points
            .iter()
            .filter(|p| p.sf.is_finite())
            .min_by(|a, b| a.sf.total_cmp(&b.sf))
            .and_then(xy);
        if let (Some(at), Some(sf)) = (least, s.minimum()) {
            let c = status_colour(plot.rule.status(sf));
            chart.draw_series([
                Circle::new(at, 6, c.filled()),
                Circle::new(at, 6, color.stroke_width(2)),
            ])?;
        }
    }
    Ok(())
}

/// An offset's (MD, value) lines, broken where the value is not a number or leaves
/// `(lo, hi)`; single points are left out.
fn runs(
    values: &dyn Fn(&ClearancePoint) -> f64,
    s: &OffsetSeries,
    (lo, hi): (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in &s.points {
        let v = values(p);
        if v.is_finite() && (lo..=hi).contains(&v) {
            if let Some(last) = out.last_mut() {
                last.push((p.ref_md, v));
            }
        } else if out.last().is_some_and(|l| !l.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.into_iter().filter(|r| r.len() > 1).collect()
}

/// The ladder: centre-to-centre distance against the reference's MD (solid), with the
/// distance at which the SF would be 1 (dashed, the combined uncertainty the rule allows
/// for) in the offset's colour; the distances shown up to the cylinder's radius.
pub fn ladder(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    plot: &ClearancePlot,
    u: &str,
) -> DrawResult {
    let (m0, m1) = span(
        plot.offsets
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.ref_md)),
    );
    let top = cylinder_radius(plot);
    let mut chart = ChartBuilder::on(area)
        .caption("Ladder: centre to centre", ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(55)
        .build_cartesian_2d(m0..m1, 0.0..top)?;
    chart
        .configure_mesh()
        .x_desc(format!("Reference MD ({u})"))
        .y_desc(format!("Distance ({u})"))
        .draw()?;
    for (k, s) in plot.offsets.iter().enumerate() {
        let color = colour(k + 1);
        for run in runs(&|p| p.cc_dist, s, (0.0, top)) {
            chart.draw_series(LineSeries::new(run, color.stroke_width(2)))?;
        }
        for run in runs(&|p| p.sf1_dist, s, (0.0, top)) {
            chart.draw_series(DashedLineSeries::new(run, 5, 4, color.stroke_width(1)))?;
        }
    }
    // The legend says what the two lines are; the wells' names are on the plan's.
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label("centre to centre")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK.stroke_width(2)));
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label("distance at SF 1")
        .legend(|(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (5, 0)], BLACK.stroke_width(1))
                + PathElement::new(vec![(9, 0), (14, 0)], BLACK.stroke_width(1))
        });
    legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    Ok(())
}

/// Separation factor against the reference's MD, shaded by the rule: red below stop,
/// amber up to review; each offset in its own colour with a legend.
pub fn sf_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    plot: &ClearancePlot,
    u: &str,
) -> DrawResult {
    let series = &plot.offsets;
    let (m0, m1) = span(
        series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.ref_md)),
    );
    let sfs = || {
        series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.sf))
            .filter(|v| v.is_finite())
    };
    // Separation factors of far wells run to hundreds: the panel shows up to 10.
    let top = sfs()
        .fold(plot.rule.review + 0.5, f64::max)
        .min(10.0f64.max(plot.rule.review + 0.5));
    let bottom = sfs().fold(0.0f64, f64::min).max(-2.0);
    let mut chart = ChartBuilder::on(area)
        .caption("Separation factor", ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(55)
        .build_cartesian_2d(m0..m1, bottom..top)?;
    chart
        .configure_mesh()
        .x_desc(format!("Reference MD ({u})"))
        .y_desc("SF")
        .draw()?;
    let (stop, review) = (plot.rule.stop, plot.rule.review);
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(m0, bottom), (m1, stop.max(bottom))],
            STOP.mix(0.12).filled(),
        )))?
        .label("stop")
        .legend(|(x, y)| Rectangle::new([(x, y - 4), (x + 16, y + 4)], STOP.mix(0.3).filled()));
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(m0, stop.max(bottom)), (m1, review.max(bottom))],
            REVIEW.mix(0.15).filled(),
        )))?
        .label("review")
        .legend(|(x, y)| Rectangle::new([(x, y - 4), (x + 16, y + 4)], REVIEW.mix(0.35).filled()));
    // The rule's lines in colours no offset curve takes: red for stop, dashed dark grey
    // for review.
    chart
        .draw_series(LineSeries::new(
            [(m0, stop), (m1, stop)],
            STOP.stroke_width(1),
        ))?
        .label(format!("SF = {}", boresight_types::Shortest(stop)))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], STOP.stroke_width(1)));
    chart
        .draw_series(DashedLineSeries::new(
            [(m0, review), (m1, review)],
            6,
            4,
            GREY.stroke_width(1),
        ))?
        .label(format!("SF = {}", boresight_types::Shortest(review)))
        .legend(|(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (6, 0)], GREY.stroke_width(1))
                + PathElement::new(vec![(10, 0), (16, 0)], GREY.stroke_width(1))
        });
    for (k, s) in series.iter().enumerate() {
        // Offset k is trace k + 1 (the reference is the first trace).
        let color = colour(k + 1);
        // Broken where the SF leaves the panel (far wells' factors run to hundreds), so
        // that no line runs along its edge.
        for run in runs(&|p| p.sf, s, (bottom, top)) {
            chart.draw_series(LineSeries::new(run, color.stroke_width(2)))?;
        }
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
            .label(s.name.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
            });
    }
    legend(&mut chart, SeriesLabelPosition::MiddleRight)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(md: f64, cc: f64, angle: f64) -> ClearancePoint {
        ClearancePoint {
            ref_md: md,
            sf: cc / 10.0,
            cc_dist: cc,
            sf1_dist: 10.0,
            tc_angle: angle,
            bearing: angle + 90.0,
        }
    }

    #[test]
    fn nice_ceilings() {
        for (v, want) in [
            (0.7, 1.0),
            (1.0, 1.0),
            (1.2, 2.0),
            (2.2, 2.5),
            (3.0, 5.0),
            (51.0, 100.0),
        ] {
            assert_eq!(nice_ceiling(v), want, "{v}");
        }
    }

    #[test]
    fn the_cylinder_holds_each_offsets_closest_approach() {
        let plot = ClearancePlot {
            offsets: vec![
                OffsetSeries {
                    name: "near".into(),
                    points: vec![point(0.0, 30.0, 0.0), point(30.0, 4.0, 10.0)],
                },
                OffsetSeries {
                    name: "far".into(),
                    points: vec![point(0.0, 900.0, 0.0), point(30.0, 40.0, 10.0)],
                },
            ],
            rule: AlarmRule::default(),
            north_up: false,
            radius: None,
        };
        // Only "near" has its least SF (0.4) below twice the review limit: 3 × 4 = 12
        // against 1.5 × 10 = 15 → 20.
        assert_eq!(cylinder_radius(&plot), 20.0);
        let all_far = ClearancePlot {
            rule: AlarmRule {
                stop: 0.1,
                review: 0.1,
            },
            ..plot.clone()
        };
        // No well near the rule: all of them, 3 × 40 = 120 → 200, the 900 m point out.
        assert_eq!(cylinder_radius(&all_far), 200.0);
        let given = ClearancePlot {
            radius: Some(75.0),
            ..plot.clone()
        };
        assert_eq!(cylinder_radius(&given), 75.0);
        assert_eq!(plot.offsets[0].minimum(), Some(0.4));
    }

    #[test]
    fn the_plot_reads_a_table_without_the_new_columns() {
        let mut t = Table::default();
        t.push(
            "offset",
            boresight_formats::Values::Str(vec!["a".into(), "a".into()]),
        );
        t.push("ref_md", boresight_formats::Values::F64(vec![0.0, 30.0]));
        t.push("sf", boresight_formats::Values::F64(vec![3.0, 2.0]));
        t.push("cc_dist", boresight_formats::Values::F64(vec![20.0, 15.0]));
        let s = offset_series(&t).expect("read"); // ok: test
        assert_eq!(s.len(), 1);
        assert!(s[0].points[1].tc_angle.is_nan());
        assert_eq!(s[0].points[1].cc_dist, 15.0);
    }
}
