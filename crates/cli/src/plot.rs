//! Drawing trajectories as SVG with plotters' SVG backend: plan view (east against north,
//! equal aspect), vertical section (VS against TVD, TVD growing downward) and, where the
//! columns exist, QC against MD (G_total, B_total, dip with their tolerance bands, flagged
//! stations marked). Several trajectories overlay with a legend. With a clearance, the
//! plan view becomes the spider around the reference's slot and the clearance panels
//! follow ([`clearance`]). Used by `plot`, `process --plot`, `clearance --plot` and
//! `scan --plot`.

use anyhow::{Result, anyhow, bail};
use boresight_formats::Table;
use boresight_pipeline::ReferenceField;
use boresight_solver::QcLimits;
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::args::positive;

mod clearance;

pub use clearance::{ClearancePlot, OffsetSeries, offset_series};

/// The QC references and tolerances drawn as bands.
#[derive(Debug, Clone, clap::Args)]
pub struct Bands {
    /// Reference gravity, g (band ± --tol-g).
    #[arg(long = "plot-ref-gravity", value_name = "G", value_parser = positive, default_value_t = ReferenceField::DEFAULT_GRAVITY_G)]
    pub ref_gravity: f64,
    /// Reference total field, nT (band ± --tol-b).
    #[arg(long = "plot-ref-b-total", value_name = "NT", value_parser = positive)]
    pub ref_b_total: Option<f64>,
    /// Reference dip, degrees (band ± --tol-dip).
    #[arg(long = "plot-ref-dip", value_name = "DEG", value_parser = crate::args::finite, allow_hyphen_values = true)]
    pub ref_dip: Option<f64>,
    #[arg(long = "plot-tol-g", value_name = "G", value_parser = positive, default_value_t = QcLimits::DEFAULT_TOL_GRAVITY_G)]
    pub tol_g: f64,
    #[arg(long = "plot-tol-b", value_name = "NT", value_parser = positive, default_value_t = QcLimits::DEFAULT_TOL_B_TOTAL_NT)]
    pub tol_b: f64,
    #[arg(long = "plot-tol-dip", value_name = "DEG", value_parser = positive, default_value_t = QcLimits::DEFAULT_TOL_DIP_DEG)]
    pub tol_dip: f64,
}

/// How the travelling cylinder is drawn (docs/model.md#clearance-plots).
#[derive(Debug, Clone, Copy, Default, clap::Args)]
pub struct CylinderArgs {
    /// Draw the travelling cylinder north up (the horizontal bearing), not high side up.
    #[arg(long)]
    pub tc_north_up: bool,
    /// The travelling cylinder's radius and the ladder's top, in the wells' unit (default:
    /// one that shows the wells near the rule).
    #[arg(long, value_name = "R", value_parser = positive)]
    pub tc_radius: Option<f64>,
}

/// One trajectory to draw.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trace {
    pub name: String,
    pub md: Vec<f64>,
    pub tvd: Vec<f64>,
    pub north: Vec<f64>,
    pub east: Vec<f64>,
    pub vsec: Vec<f64>,
    /// (md, value) per QC quantity, where the file has it.
    pub g_total: Vec<(f64, f64)>,
    pub b_total: Vec<(f64, f64)>,
    pub dip: Vec<(f64, f64)>,
    /// Flagged stations: MD and the `qc` column's flags.
    pub flagged: Vec<(f64, String)>,
    /// Horizontal error ellipses (east, north, semi-major, semi-minor, azimuth of the
    /// major axis in degrees), where the file has the ellipse columns of --error-model.
    pub ellipses: Vec<[f64; 5]>,
    /// The σ multiple of the ellipses (the file's `ellipse_sigma`), for the legend.
    pub ellipse_sigma: Option<f64>,
}

impl Trace {
    /// A trace of a computed trajectory (no QC, no ellipses).
    pub fn from_trajectory(name: &str, t: &boresight_survey::Trajectory) -> Trace {
        Trace {
            name: name.to_string(),
            md: t.stations().md().to_vec(),
            tvd: t.tvd().to_vec(),
            north: t.north().to_vec(),
            east: t.east().to_vec(),
            vsec: t.vertical_section(),
            ..Trace::default()
        }
    }
}

impl Default for Bands {
    fn default() -> Self {
        Bands {
            ref_gravity: ReferenceField::DEFAULT_GRAVITY_G,
            ref_b_total: None,
            ref_dip: None,
            tol_g: QcLimits::DEFAULT_TOL_GRAVITY_G,
            tol_b: QcLimits::DEFAULT_TOL_B_TOTAL_NT,
            tol_dip: QcLimits::DEFAULT_TOL_DIP_DEG,
        }
    }
}

impl Trace {
    /// A trace from a trajectory table (process or trajectory output).
    pub fn from_table(name: &str, t: &Table) -> Result<Trace> {
        let col = |c: &str| -> Result<Vec<f64>> {
            t.column(c).and_then(|v| v.as_f64()).ok_or_else(|| {
                let positions = ["tvd", "north", "east"];
                if positions.contains(&c) {
                    anyhow!(
                        "{name}: no numeric column '{c}': a station list (md, inc, azi) has no \
                         positions; run `boresight trajectory` on it first and plot its output"
                    )
                } else {
                    anyhow!("{name}: no numeric column '{c}'")
                }
            })
        };
        // A table without positions is a station list, whatever it calls its MD.
        if t.column("north").is_none() {
            col("north")?;
        }
        let md = col("md")?;
        let pairs = |c: &str| -> Vec<(f64, f64)> {
            t.column(c)
                .and_then(|v| v.as_f64())
                .map(|v| {
                    md.iter()
                        .zip(v)
                        .filter(|(_, y)| y.is_finite())
                        .map(|(m, y)| (*m, y))
                        .collect()
                })
                .unwrap_or_default()
        };
        let flagged = t
            .column("qc")
            .map(|q| {
                q.as_strings()
                    .iter()
                    .zip(&md)
                    .filter(|(q, _)| !q.is_empty())
                    .map(|(q, m)| (*m, q.clone()))
                    .collect()
            })
            .unwrap_or_default();
        let (north, east) = (col("north")?, col("east")?);
        // A listing without a vertical section gets one on its closure azimuth.
        let vsec = col("vsec").unwrap_or_else(|_| {
            let (n, e) = (north.last().copied(), east.last().copied());
            let a = match (n, e) {
                (Some(n), Some(e)) => e.atan2(n),
                _ => 0.0,
            };
            let (sa, ca) = a.sin_cos();
            north
                .iter()
                .zip(&east)
                .map(|(n, e)| n * ca + e * sa)
                .collect()
        });
        Ok(Trace {
            name: name.to_string(),
            tvd: col("tvd")?,
            north,
            east,
            vsec,
            g_total: pairs("g_total"),
            b_total: pairs("b_total"),
            dip: pairs("dip"),
            flagged,
            ellipses: ellipses(t),
            ellipse_sigma: t
                .metadata
                .iter()
                .find(|(k, _)| k == "ellipse_sigma")
                .and_then(|(_, v)| v.parse().ok())
                .or_else(|| boresight_render::ellipse_sigma_of(t)),
            md,
        })
    }
}

/// The ellipse columns of a table, when it has them all.
fn ellipses(t: &Table) -> Vec<[f64; 5]> {
    let cols: Option<Vec<Vec<f64>>> = [
        "east",
        "north",
        "ellipse_major",
        "ellipse_minor",
        "ellipse_azi",
    ]
    .iter()
    .map(|c| t.column(c).and_then(|v| v.as_f64()))
    .collect();
    let Some(c) = cols else {
        return Vec::new();
    };
    (0..c[0].len())
        .map(|i| [c[0][i], c[1][i], c[2][i], c[3][i], c[4][i]])
        .filter(|e| e.iter().all(|x| x.is_finite()) && e[2] > 0.0)
        .collect()
}

/// At most this many ellipses per trace are drawn (evenly spaced), so that a dense survey
/// stays readable.
const MAX_ELLIPSES: usize = 60;

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];

/// Trace `k`'s colour: the palette's six, then hues a golden angle apart (at the palette's
/// saturation and lightness), so that no two wells of a plot share one however many there
/// are (a field's scan draws dozens).
fn colour(k: usize) -> RGBColor {
    if let Some(c) = PALETTE.get(k) {
        return *c;
    }
    let hue = ((k - PALETTE.len()) as f64 * 137.507_764).rem_euclid(360.0);
    // HSL to RGB, saturation 0.65, lightness 0.42 (dark enough on white).
    let (s, l) = (0.65, 0.42);
    let c = (1.0 - (2.0 * l - 1.0_f64).abs()) * s;
    let h = hue / 60.0;
    let x = c * (1.0 - (h.rem_euclid(2.0) - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    let byte = |v: f64| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    RGBColor(byte(r), byte(g), byte(b))
}

fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05)
        .max(1e-9)
        .max(hi.abs().max(lo.abs()) * 1e-6);
    (lo - pad, hi + pad)
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// A chart of the SVG with numeric axes.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The chart's legend, in every panel's one style.
fn legend<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, position: SeriesLabelPosition) -> DrawResult {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// The east and north ranges of the plan view: every point and every ellipse's reach (its
/// semi-major axis around its centre), so that the ellipse at TD is not cut off.
fn plan_extent(traces: &[Trace]) -> ((f64, f64), (f64, f64)) {
    let reach = |t: &Trace, i: usize| -> Vec<f64> {
        t.ellipses
            .iter()
            .flat_map(|e| [e[i] - e[2], e[i] + e[2]])
            .collect()
    };
    let east = span(traces.iter().flat_map(|t| {
        let mut v = t.east.clone();
        v.extend(reach(t, 0));
        v
    }));
    let north = span(traces.iter().flat_map(|t| {
        let mut v = t.north.clone();
        v.extend(reach(t, 1));
        v
    }));
    (east, north)
}

/// The plan view; as a spider (`spider`), every well's slot marked and the reference's
/// (the first trace's) with a cross.
fn plan_view(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    traces: &[Trace],
    u: &str,
    spider: bool,
) -> DrawResult {
    let ((e0, e1), (n0, n1)) = plan_extent(traces);
    // Equal aspect: one metre is as long east as north.
    let (w, h) = area.dim_in_pixel();
    let (pw, ph) = ((w as f64 - 90.0).max(1.0), (h as f64 - 80.0).max(1.0));
    let scale = ((e1 - e0) / pw).max((n1 - n0) / ph);
    let (ec, nc) = ((e0 + e1) / 2.0, (n0 + n1) / 2.0);
    let (e0, e1) = (ec - scale * pw / 2.0, ec + scale * pw / 2.0);
    let (n0, n1) = (nc - scale * ph / 2.0, nc + scale * ph / 2.0);
    let caption = if spider {
        "Spider: plan around the slot"
    } else {
        "Plan view"
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(55)
        .build_cartesian_2d(e0..e1, n0..n1)?;
    chart
        .configure_mesh()
        .x_desc(format!("East ({u})"))
        .y_desc(format!("North ({u})"))
        .draw()?;
    for (k, t) in traces.iter().enumerate() {
        let color = colour(k);
        chart
            .draw_series(LineSeries::new(
                t.east.iter().copied().zip(t.north.iter().copied()),
                color.stroke_width(2),
            ))?
            .label(t.name.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
            });
    }
    if spider {
        for (k, t) in traces.iter().enumerate() {
            if let (Some(&e), Some(&n)) = (t.east.first(), t.north.first()) {
                if k == 0 {
                    chart.draw_series(std::iter::once(Cross::new(
                        (e, n),
                        6,
                        BLACK.stroke_width(2),
                    )))?;
                } else {
                    chart.draw_series(std::iter::once(Circle::new(
                        (e, n),
                        3,
                        colour(k).filled(),
                    )))?;
                }
            }
        }
    }
    let mut labelled = false;
    for (k, t) in traces.iter().enumerate() {
        let color = colour(k);
        let step = t.ellipses.len().div_ceil(MAX_ELLIPSES).max(1);
        // The last ellipse (at TD) always, the others evenly spaced.
        let last = t.ellipses.len().checked_sub(1);
        let picked = t
            .ellipses
            .iter()
            .enumerate()
            .filter(|(i, _)| i % step == 0 || Some(*i) == last)
            .map(|(_, e)| e);
        for (j, e) in picked.enumerate() {
            let [east, north, major, minor, azi] = *e;
            let (sa, ca) = azi.to_radians().sin_cos();
            // The major axis at `azi` from north: north = major cos, east = major sin.
            let outline: Vec<(f64, f64)> = (0..=48)
                .map(|i| {
                    let th = std::f64::consts::TAU * i as f64 / 48.0;
                    let (a, b) = (major * th.cos(), minor * th.sin());
                    (east + a * sa + b * ca, north + a * ca - b * sa)
                })
                .collect();
            let series =
                chart.draw_series(std::iter::once(PathElement::new(outline, color.mix(0.6))))?;
            if j == 0 && !labelled {
                labelled = true;
                let sigma = t
                    .ellipse_sigma
                    .map_or_else(|| "?".into(), |s| boresight_types::Shortest(s).to_string());
                series
                    .label(format!("error ellipse, {sigma} σ"))
                    .legend(move |(x, y)| Circle::new((x + 8, y), 5, color.mix(0.6)));
            }
        }
    }
    if traces.len() > 1 || labelled {
        legend(&mut chart, SeriesLabelPosition::MiddleRight)?;
    }
    Ok(())
}

fn section_view(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    traces: &[Trace],
    u: &str,
) -> DrawResult {
    let (v0, v1) = span(traces.iter().flat_map(|t| t.vsec.iter().copied()));
    let (d0, d1) = span(traces.iter().flat_map(|t| t.tvd.iter().copied()));
    let mut chart = ChartBuilder::on(area)
        .caption("Vertical section", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(55)
        // TVD grows downward.
        .build_cartesian_2d(v0..v1, d1..d0)?;
    chart
        .configure_mesh()
        .x_desc(format!("Vertical section ({u})"))
        .y_desc(format!("TVD ({u})"))
        .draw()?;
    for (k, t) in traces.iter().enumerate() {
        let color = colour(k);
        chart.draw_series(LineSeries::new(
            t.vsec.iter().copied().zip(t.tvd.iter().copied()),
            color.stroke_width(2),
        ))?;
    }
    Ok(())
}

/// A QC quantity against MD, with its band and the stations that failed this check (its
/// `flag` in the `qc` column) marked; a legend says which is which.
fn qc_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    traces: &[Trace],
    (title, flag): (&str, &str),
    values: &dyn Fn(&Trace) -> &[(f64, f64)],
    band: Option<(f64, f64)>,
    u: &str,
) -> DrawResult {
    let (m0, m1) = span(traces.iter().flat_map(|t| values(t).iter().map(|p| p.0)));
    let mut ys: Vec<f64> = traces
        .iter()
        .flat_map(|t| values(t).iter().map(|p| p.1))
        .collect();
    if let Some((r, tol)) = band {
        ys.extend([r - 1.5 * tol, r + 1.5 * tol]);
    }
    let (y0, y1) = span(ys.into_iter());
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 14))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(70)
        .build_cartesian_2d(m0..m1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(format!("MD ({u})"))
        .y_desc(title)
        .draw()?;
    let band_color = RGBColor(44, 160, 44);
    if let Some((r, tol)) = band {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(m0, r - tol), (m1, r + tol)],
                band_color.mix(0.15).filled(),
            )))?
            .label("reference ± tolerance")
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - 4), (x + 16, y + 4)], band_color.mix(0.3).filled())
            });
        chart.draw_series(LineSeries::new(
            [(m0, r), (m1, r)],
            band_color.stroke_width(1),
        ))?;
    }
    let mut any_flagged = false;
    for (k, t) in traces.iter().enumerate() {
        let color = colour(k);
        let v = values(t);
        chart.draw_series(v.iter().map(|p| Circle::new(*p, 2, color.filled())))?;
        let failed = |md: f64| {
            t.flagged
                .iter()
                .any(|(m, q)| *m == md && q.split(';').any(|f| f == flag))
        };
        let flagged: Vec<(f64, f64)> = v.iter().copied().filter(|p| failed(p.0)).collect();
        if flagged.is_empty() {
            continue;
        }
        let series = chart.draw_series(
            flagged
                .iter()
                .map(|p| Cross::new(*p, 5, RED.stroke_width(2))),
        )?;
        if !any_flagged {
            any_flagged = true;
            series
                .label(format!("flagged {flag}"))
                .legend(|(x, y)| Cross::new((x + 8, y), 5, RED.stroke_width(2)));
        }
    }
    if band.is_some() || any_flagged {
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    }
    Ok(())
}

/// The SVG of the traces, and with a clearance its panels (docs/model.md#clearance-plots):
/// the travelling cylinder beside the ladder, then the separation factor. Pure: no I/O.
pub fn render(
    traces: &[Trace],
    units: &str,
    bands: &Bands,
    clearance: Option<&ClearancePlot>,
) -> Result<String> {
    if traces.is_empty() {
        bail!("nothing to plot");
    }
    let has_qc = traces.iter().any(|t| !t.g_total.is_empty());
    let (views, qc, cylinder, sf) = (620u32, if has_qc { 530 } else { 0 }, 600u32, 360u32);
    let clearance_height = if clearance.is_some() {
        cylinder + sf
    } else {
        0
    };
    let (w, h) = (1200u32, views + qc + clearance_height);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        let draw = || -> DrawResult {
            root.fill(&WHITE)?;
            let (top, rest) = root.split_vertically(views);
            let (qc_area, rest) = rest.split_vertically(qc);
            let (left, right) = top.split_horizontally(w / 2);
            plan_view(&left, traces, units, clearance.is_some())?;
            section_view(&right, traces, units)?;
            if has_qc {
                let panels = qc_area.split_evenly((3, 1));
                qc_panel(
                    &panels[0],
                    traces,
                    ("G total (g)", "G"),
                    &|t| &t.g_total,
                    Some((bands.ref_gravity, bands.tol_g)),
                    units,
                )?;
                qc_panel(
                    &panels[1],
                    traces,
                    ("B total (nT)", "B"),
                    &|t| &t.b_total,
                    bands.ref_b_total.map(|b| (b, bands.tol_b)),
                    units,
                )?;
                qc_panel(
                    &panels[2],
                    traces,
                    ("Dip (°)", "DIP"),
                    &|t| &t.dip,
                    bands.ref_dip.map(|d| (d, bands.tol_dip)),
                    units,
                )?;
            }
            if let Some(plot) = clearance {
                let (row, sf_area) = rest.split_vertically(cylinder);
                let (tc, ladder) = row.split_horizontally(w / 2);
                clearance::travelling_cylinder(&tc, plot, units)?;
                clearance::ladder(&ladder, plot, units)?;
                clearance::sf_panel(&sf_area, plot, units)?;
            }
            root.present()?;
            Ok(())
        };
        draw().map_err(|e| anyhow!("drawing: {e}"))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_trace_of_a_plot_has_a_colour_of_its_own() {
        let colours: Vec<RGBColor> = (0..60).map(colour).collect();
        for (i, a) in colours.iter().enumerate() {
            for b in &colours[i + 1..] {
                assert_ne!(a, b, "trace {i} shares its colour");
            }
        }
        assert_eq!(colour(0), PALETTE[0]);
    }

    #[test]
    fn the_plan_view_holds_the_ellipse_at_td() {
        let t = Trace {
            name: "w".into(),
            md: vec![0.0, 1000.0],
            tvd: vec![0.0, 900.0],
            north: vec![0.0, 400.0],
            east: vec![0.0, 300.0],
            vsec: vec![0.0, 500.0],
            ellipses: vec![[300.0, 400.0, 50.0, 20.0, 30.0]],
            ..Trace::default()
        };
        let ((e0, e1), (n0, n1)) = plan_extent(std::slice::from_ref(&t));
        assert!(e1 >= 350.0 && n1 >= 450.0, "{e1} {n1}");
        assert!(e0 <= 0.0 && n0 <= 0.0);
        let svg = render(&[t], "m", &Bands::default(), None).expect("drawn"); // ok: test
        assert!(svg.contains("error ellipse, ? σ"), "an unknown σ says so");
    }
}
