//! The shapes of the outputs (interface.md, "Output columns"): results of the pipeline to
//! tables of named columns, degrees and DLS per course length at this edge, and the
//! key-value metadata that goes with them. Pure: no I/O.

use std::fmt::Write as _;
use std::path::Path;

use boresight_pipeline::{
    ClearanceRow, Covariance, ErrorModel, Field, NoiseFloor, OffsetClearance, PositionUncertainty,
    Processed, SolvedReading, SolvedStation,
};
use boresight_sim::SurveyRun;
use boresight_solver::forward::Attitude;
use boresight_solver::msa::{Exclusion, MsaFit};
use boresight_solver::{QcLimits, Solver};
use boresight_survey::{AngleUnit, Columns, Point, TieIn, Trajectory};
use boresight_types::Units;
use rayon::prelude::*;

use crate::table::{Table, Values};

/// The trajectory table of some rows: `md, inc, azi, tvd, north, east, dls, vsec`.
pub fn trajectory_table(points: &[Point], units: Units) -> Table {
    let col = |f: &dyn Fn(&Point) -> f64| Values::F64(points.iter().map(f).collect());
    let course = units.dls_course();
    let mut t = Table::default();
    t.push("md", col(&|p| p.md));
    t.push("inc", col(&|p| p.inc.to_degrees()));
    t.push("azi", col(&|p| p.azi.to_degrees()));
    t.push("tvd", col(&|p| p.tvd));
    t.push("north", col(&|p| p.north));
    t.push("east", col(&|p| p.east));
    t.push("dls", col(&|p| (p.dls * course).to_degrees()));
    t.push("vsec", col(&|p| p.vsec));
    t
}

/// The station rows of a trajectory, with md, inc and azi exactly as the survey gave them
/// (they were never converted; an azimuth of 360 reads 0), the tie-in row first when it was
/// inserted. The trajectory's columns are moved into the table, not copied.
pub fn station_rows(t: Trajectory, units: Units) -> Table {
    let vsec = t.vertical_section();
    let Columns {
        md,
        mut inc,
        mut azi,
        angle_unit,
        tvd,
        north,
        east,
        mut dls,
    } = t.into_columns();
    if angle_unit == AngleUnit::Radians {
        for v in inc.iter_mut().chain(azi.iter_mut()) {
            *v = v.to_degrees();
        }
    }
    let course = units.dls_course();
    dls.par_iter_mut()
        .for_each(|d| *d = (*d * course).to_degrees());
    let mut table = Table::default();
    for (name, column) in [
        ("md", md),
        ("inc", inc),
        ("azi", azi),
        ("tvd", tvd),
        ("north", north),
        ("east", east),
        ("dls", dls),
        ("vsec", vsec),
    ] {
        table.push(name, Values::F64(column));
    }
    table
}

/// What the rows of a trajectory are, for formats that type their stations (WITSML's
/// `typeTrajStation`): how many tie-in rows come first, and the kind of the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowKinds {
    pub tie_in_rows: usize,
    /// A WITSML `TrajStationType` (`magnetic multi-shot` for a probe's stations,
    /// `unknown` for a station list of unknown origin or interpolated rows).
    pub station_type: &'static str,
}

/// The metadata of a trajectory: tool, input, units, method, VS azimuth, tie-in, DLS
/// course, and what its rows are.
pub fn trajectory_metadata(
    t: &Trajectory,
    units: Units,
    tie_in: &TieIn,
    input: &str,
    rows: RowKinds,
) -> Vec<(String, String)> {
    vec![
        ("tie_in_rows".into(), rows.tie_in_rows.to_string()),
        ("station_type".into(), rows.station_type.into()),
        ("tool".into(), tool()),
        ("input".into(), input.into()),
        ("units".into(), units.name().into()),
        ("method".into(), t.method().name().into()),
        (
            "vs_azimuth_deg".into(),
            t.vs_azimuth().to_degrees().to_string(),
        ),
        (
            "tie_in".into(),
            format!(
                "{},{},{},{},{},{}",
                tie_in.md,
                tie_in.inc.to_degrees(),
                tie_in.azi.to_degrees(),
                tie_in.tvd,
                tie_in.north,
                tie_in.east
            ),
        ),
        (
            "dls_per".into(),
            format!("{} {}", units.dls_course(), units.name()),
        ),
    ]
}

/// `boresight <version>`.
pub fn tool() -> String {
    format!("boresight {}", env!("CARGO_PKG_VERSION"))
}

/// The reference field QC checked against (`ref_gravity_g`, `ref_b_total_nt`,
/// `ref_dip_deg`), for the metadata and WITSML's `...FieldReference` elements.
pub fn reference_metadata(limits: &QcLimits) -> Vec<(String, String)> {
    let mut m = vec![("ref_gravity_g".to_string(), limits.gravity.to_string())];
    if let Some(b) = limits.b_total {
        m.push(("ref_b_total_nt".into(), b.to_string()));
    }
    if let Some(dip) = limits.dip {
        m.push(("ref_dip_deg".into(), dip.to_degrees().to_string()));
    }
    m
}

/// The settings of a solve: model, declination, grid convergence, calibration file.
pub fn solver_metadata(solver: &Solver, calibration: Option<&Path>) -> Vec<(String, String)> {
    let north = solver.north();
    vec![
        ("model".into(), solver.model().name().into()),
        (
            "declination_deg".into(),
            north.declination.to_degrees().to_string(),
        ),
        (
            "grid_convergence_deg".into(),
            north.grid_convergence.to_degrees().to_string(),
        ),
        (
            "calibration".into(),
            calibration.map_or_else(|| "ideal".into(), |p| p.display().to_string()),
        ),
    ]
}

/// Per-station columns after the trajectory's, with empty cells on the tie-in rows.
fn padded(offset: usize, values: impl Iterator<Item = Option<f64>>) -> Values {
    let mut out = vec![None; offset];
    out.extend(values);
    Values::OptF64(out)
}

/// The `process` table: the trajectory columns, then toolface, azi_mag, dip, g_total,
/// b_total, temp, samples, qc (empty on an inserted tie-in row).
pub fn process_table(p: &Processed, units: Units) -> Table {
    let mut table = trajectory_table(&p.trajectory.points(), units);
    let offset = p.tie_in_rows();
    // The raw sensor means, for WITSML's rawData (g and nT, as the log gave them).
    for (name, k) in [("gx", 0), ("gy", 1), ("gz", 2)] {
        let v = padded(offset, p.stations.iter().map(|x| Some(x.raw.accel[k])));
        table.extra.push((name.into(), v));
    }
    for (name, k) in [("bx", 0), ("by", 1), ("bz", 2)] {
        let v = padded(offset, p.stations.iter().map(|x| Some(x.raw.mag[k])));
        table.extra.push((name.into(), v));
    }
    let col = |f: &dyn Fn(&SolvedStation) -> Option<f64>| padded(offset, p.stations.iter().map(f));
    table.push(
        "toolface",
        col(&|x| Some(x.solution.angles.toolface.to_degrees())),
    );
    table.push(
        "azi_mag",
        col(&|x| Some(x.solution.angles.azimuth_mag.to_degrees())),
    );
    table.push("dip", col(&|x| Some(x.solution.angles.dip.to_degrees())));
    table.push("g_total", col(&|x| Some(x.solution.angles.g_total)));
    table.push("b_total", col(&|x| Some(x.solution.angles.b_total)));
    table.push("temp", col(&|x| x.raw.temp));
    let mut samples = vec![0u32; offset];
    samples.extend(p.stations.iter().map(|x| x.raw.samples));
    table.push("samples", Values::U32(samples));
    let mut qc = vec![String::new(); offset];
    qc.extend(p.stations.iter().map(|x| x.flags.to_string()));
    table.push("qc", Values::Str(qc));
    if p.stations.iter().any(|x| x.raw.floor.is_some()) {
        // Stations estimated sample by sample (domain.md §7a): samples left out, and the
        // noise floor (1σ/√n) of inclination, azimuth and dip, degrees.
        let mut rejected = vec![0u32; offset];
        rejected.extend(p.stations.iter().map(|x| x.raw.rejected));
        table.push("rejected", Values::U32(rejected));
        for (name, f) in [
            (
                "inc_floor",
                (|n: &NoiseFloor| n.inclination) as fn(&NoiseFloor) -> f64,
            ),
            ("azi_floor", |n| n.azimuth),
            ("dip_floor", |n| n.dip),
        ] {
            table.push(
                name,
                col(&|x| x.raw.floor.as_ref().map(|n| f(n).to_degrees())),
            );
        }
    }
    if p.msa.is_some() {
        // The azimuth before the multi-station correction (interface.md, `--msa`).
        table.push(
            "azi_raw",
            col(&|x| x.uncorrected.map(|u| u.azimuth.to_degrees())),
        );
    }
    table
}

/// The multi-station fit as metadata: `msa` (`off`, or the terms with their standard
/// errors), the stations used and left out, the residuals before and after.
pub fn msa_metadata(fit: Option<&MsaFit>) -> Vec<(String, String)> {
    let Some(f) = fit else {
        return vec![("msa".into(), "off".into())];
    };
    let terms: Vec<String> = f
        .terms
        .iter()
        .zip(f.values.iter().zip(&f.std_errors))
        .map(|(t, (v, e))| {
            format!(
                "{}={}±{} {}",
                t.name(),
                t.reported(*v),
                t.reported(*e),
                t.unit()
            )
        })
        .collect();
    vec![
        ("msa".into(), terms.join("; ")),
        ("msa_stations_used".into(), f.used.len().to_string()),
        ("msa_stations_left_out".into(), f.excluded.len().to_string()),
        (
            "msa_residual_rms_before".into(),
            format!("{} nT, {} deg", f.before.b_total, f.before.dip.to_degrees()),
        ),
        (
            "msa_residual_rms_after".into(),
            format!("{} nT, {} deg", f.after.b_total, f.after.dip.to_degrees()),
        ),
    ]
}

/// The multi-station fit for a person: terms ± standard error and their correlations, the
/// residuals before and after, the stations used (and the toolface spread), and each
/// station left out with the reason. `mds` are the stations' MDs (in `units`, or as the
/// input gave them).
pub fn msa_report(fit: &MsaFit, mds: &[f64], units: Option<Units>) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "msa: {} of {} stations used (toolface spread {:.2}, second harmonic {:.2}), {} Gauss-Newton steps",
        fit.used.len(),
        mds.len(),
        fit.toolface_spread.0,
        fit.toolface_spread.1,
        fit.iterations
    );
    for (k, t) in fit.terms.iter().enumerate() {
        let _ = writeln!(
            out,
            "msa:   {} = {:.3} ± {:.3} {}",
            t.name(),
            t.reported(fit.values[k]),
            t.reported(fit.std_errors[k]),
            t.unit()
        );
    }
    let n = fit.terms.len();
    if n > 1 {
        let names: Vec<&str> = fit.terms.iter().map(|t| t.name()).collect();
        let _ = writeln!(out, "msa:   correlations {}", names.join(" "));
        for (name, row) in names.iter().zip(fit.correlations.chunks(n)) {
            let row: Vec<String> = row.iter().map(|c| format!("{c:+.2}")).collect();
            let _ = writeln!(out, "msa:     {name:<3} {}", row.join(" "));
        }
    }
    if let Some(note) = &fit.cross_axial_note {
        let _ = writeln!(out, "msa:   {note}");
    }
    let _ = writeln!(
        out,
        "msa:   residuals (RMS over the stations used) B {:.1} nT, dip {:.4}° before; B {:.1} nT, dip {:.4}° after",
        fit.before.b_total,
        fit.before.dip.to_degrees(),
        fit.after.b_total,
        fit.after.dip.to_degrees()
    );
    for (i, why) in &fit.excluded {
        let md = mds.get(*i).copied().unwrap_or(f64::NAN);
        let reason = match why {
            Exclusion::EastWest => {
                "near magnetic east-west (EW): the axial term is unobservable there".to_string()
            }
            Exclusion::Outlier {
                b_residual,
                dip_residual,
            } => format!(
                "outlier: B {b_residual:+.0} nT, dip {:+.3}° from the reference after the fit",
                dip_residual.to_degrees()
            ),
            Exclusion::Given => "truncated".to_string(),
        };
        let unit = units.map_or(String::new(), |u| format!(" {}", u.name()));
        let _ = writeln!(out, "msa:   left out MD {md:.2}{unit}: {reason}");
    }
    out
}

/// The averaged raw stations: md, times, samples, means and scatter, temperature, qc
/// (`boresight solve` reads them back).
pub fn stations_table(stations: &[SolvedStation]) -> Table {
    let mut t = Table::default();
    let f = |g: &dyn Fn(&SolvedStation) -> f64| Values::F64(stations.iter().map(g).collect());
    t.push(
        "md",
        Values::OptF64(stations.iter().map(|s| s.raw.md).collect()),
    );
    t.push("t_start_s", f(&|s| s.raw.t_start_ns as f64 * 1e-9));
    t.push("t_end_s", f(&|s| s.raw.t_end_ns as f64 * 1e-9));
    t.push(
        "samples",
        Values::U32(stations.iter().map(|s| s.raw.samples).collect()),
    );
    for (name, k) in [("gx", 0), ("gy", 1), ("gz", 2)] {
        t.push(name, f(&|s| s.raw.accel[k]));
    }
    for (name, k) in [("bx", 0), ("by", 1), ("bz", 2)] {
        t.push(name, f(&|s| s.raw.mag[k]));
    }
    for (name, k) in [("gx_std", 0), ("gy_std", 1), ("gz_std", 2)] {
        t.push(name, f(&|s| s.raw.accel_std[k]));
    }
    for (name, k) in [("bx_std", 0), ("by_std", 1), ("bz_std", 2)] {
        t.push(name, f(&|s| s.raw.mag_std[k]));
    }
    t.push(
        "temp_c",
        Values::OptF64(stations.iter().map(|s| s.raw.temp).collect()),
    );
    t.push(
        "qc",
        Values::Str(stations.iter().map(|s| s.flags.to_string()).collect()),
    );
    t
}

/// The `solve` table: md, inc, azi, toolface, azi_mag, dip, g_total, b_total, temp, qc.
pub fn solve_table(solved: &[SolvedReading]) -> Table {
    let col = |f: &dyn Fn(&SolvedReading) -> f64| Values::F64(solved.iter().map(f).collect());
    let mut table = Table::default();
    table.push("md", col(&|s| s.reading.md));
    table.push("inc", col(&|s| s.solution.angles.inclination.to_degrees()));
    table.push("azi", col(&|s| s.solution.azimuth.to_degrees()));
    table.push(
        "toolface",
        col(&|s| s.solution.angles.toolface.to_degrees()),
    );
    table.push(
        "azi_mag",
        col(&|s| s.solution.angles.azimuth_mag.to_degrees()),
    );
    table.push("dip", col(&|s| s.solution.angles.dip.to_degrees()));
    table.push("g_total", col(&|s| s.solution.angles.g_total));
    table.push("b_total", col(&|s| s.solution.angles.b_total));
    table.push(
        "temp",
        Values::OptF64(solved.iter().map(|s| s.reading.temp).collect()),
    );
    table.push(
        "qc",
        Values::Str(solved.iter().map(|s| s.flags.to_string()).collect()),
    );
    if solved.iter().any(|s| s.uncorrected.is_some()) {
        table.push(
            "azi_raw",
            Values::OptF64(
                solved
                    .iter()
                    .map(|s| s.uncorrected.map(|u| u.azimuth.to_degrees()))
                    .collect(),
            ),
        );
    }
    table
}

/// The truth of a simulated survey run in `process`'s columns, so that `check` compares a
/// processed log with it directly. `dip_deg` and `b_total` are the field simulated.
pub fn survey_truth_table(run: &SurveyRun, dip_deg: f64, b_total: f64) -> Table {
    let mut truth = trajectory_table(&run.trajectory.points(), Units::M);
    let offset = run.trajectory.len() - run.truths.len();
    let col = |g: &dyn Fn(&boresight_sim::simulate::TruthStation) -> f64| {
        padded(offset, run.truths.iter().map(|s| Some(g(s))))
    };
    truth.push("toolface", col(&|s| s.toolface.to_degrees()));
    truth.push("azi_mag", col(&|s| s.azimuth_mag.to_degrees()));
    truth.push("dip", col(&|_| dip_deg));
    truth.push("g_total", col(&|_| 1.0));
    truth.push("b_total", col(&|_| b_total));
    truth.push("temp", col(&|s| s.temp));
    truth
}

/// The truth of a simulated continuous run: the plan the probe followed at its first MD and
/// the centres of depth bins of `every` m, in `process`'s columns (no toolface: the tool
/// spins; no DLS: the plan's curvature at a point is not the dog-leg between bins).
pub fn plan_truth_table(
    run: &SurveyRun,
    every: f64,
    dip_deg: f64,
    b_total: f64,
) -> Result<Table, boresight_survey::SurveyError> {
    let (first, last) = match (run.plan.point(0), run.plan.last()) {
        (Some(a), Some(b)) => (a.md, b.md),
        _ => (0.0, 0.0),
    };
    // The tie-in (the first MD) and the bins' centres.
    let mut mds = vec![first];
    let mut k = (first / every).floor();
    while (k + 1.0) * every <= last + 1e-9 {
        let md = (k + 0.5) * every;
        if md > first {
            mds.push(md);
        }
        k += 1.0;
    }
    let points = run.plan.at_mds(&mds)?;
    let mut truth = trajectory_table(&points, Units::M);
    // The plan's own curvature at a point is not the dog-leg between bins: left out.
    truth.columns.retain(|(name, _)| name != "dls");
    // The tie-in row measured nothing (as `process` writes it).
    let measured = |v: f64| padded(1, (1..points.len()).map(|_| Some(v)));
    truth.push("dip", measured(dip_deg));
    truth.push("g_total", measured(1.0));
    truth.push("b_total", measured(b_total));
    Ok(truth)
}

/// The truth of a simulated stand run: the attitude of each orientation.
pub fn stand_truth_table(attitudes: &[Attitude]) -> Table {
    let f = |g: &dyn Fn(&Attitude) -> f64| Values::F64(attitudes.iter().map(g).collect());
    let mut truth = Table::default();
    truth.push("inc", f(&|a| a.inclination.to_degrees()));
    truth.push("azi_mag", f(&|a| a.azimuth.to_degrees()));
    truth.push("toolface", f(&|a| a.toolface.to_degrees()));
    truth
}

/// The summary line of a trajectory: points, TD, TVD, closure.
pub fn trajectory_summary(t: &Trajectory, units: Units) -> String {
    let u = units.name();
    match t.last() {
        Some(p) => {
            let c = t.closure();
            format!(
                "{} points, TD {:.2} {u} MD, TVD {:.2} {u}, closure {:.2} {u} at {:.2}°",
                t.len(),
                p.md,
                p.tvd,
                c.distance,
                c.azimuth.to_degrees()
            )
        }
        None => "no points".into(),
    }
}

/// The covariance columns of interface.md ("Position uncertainty"), one row per row of the
/// trajectory, to append to its table: `nn ee vv ne nv ev` (NEV), `hh ll aa hl ha la`
/// (hole frame), `sigma_h sigma_l sigma_a` (1σ) and the horizontal ellipse at `sigma` σ
/// (`ellipse_azi` in degrees from the survey's north).
pub fn uncertainty_columns(t: &Trajectory, u: &PositionUncertainty, sigma: f64) -> Table {
    let stations = t.stations();
    covariance_columns(
        &u.covariances,
        &stations.inc_radians(),
        &stations.azi_radians(),
        sigma,
    )
}

/// [`uncertainty_columns`] for any rows: their covariances and directions (radians).
pub fn covariance_columns(
    covariances: &[Covariance],
    inc: &[f64],
    azi: &[f64],
    sigma: f64,
) -> Table {
    let mut table = Table::default();
    let hla: Vec<[f64; 6]> = covariances
        .iter()
        .enumerate()
        .map(|(k, c)| c.hla_terms(inc[k], azi[k]))
        .collect();
    let nev: Vec<[f64; 6]> = covariances.iter().map(|c| c.nev_terms()).collect();
    for (i, name) in ["nn", "ee", "vv", "ne", "nv", "ev"].into_iter().enumerate() {
        table.push(name, Values::F64(nev.iter().map(|v| v[i]).collect()));
    }
    for (i, name) in ["hh", "ll", "aa", "hl", "ha", "la"].into_iter().enumerate() {
        table.push(name, Values::F64(hla.iter().map(|v| v[i]).collect()));
    }
    for (i, name) in ["sigma_h", "sigma_l", "sigma_a"].into_iter().enumerate() {
        table.push(
            name,
            Values::F64(hla.iter().map(|v| v[i].max(0.0).sqrt()).collect()),
        );
    }
    let ellipses: Vec<(f64, f64, f64)> = covariances
        .iter()
        .map(|c| c.horizontal_ellipse(sigma))
        .collect();
    table.push(
        "ellipse_major",
        Values::F64(ellipses.iter().map(|e| e.0).collect()),
    );
    table.push(
        "ellipse_minor",
        Values::F64(ellipses.iter().map(|e| e.1).collect()),
    );
    table.push(
        "ellipse_azi",
        Values::F64(ellipses.iter().map(|e| e.2.to_degrees()).collect()),
    );
    table
}

/// Metadata naming the error model exactly (id, revision, declared hash, the SHA-256 of
/// the file used) and the field it was evaluated in.
pub fn uncertainty_metadata(
    model: &ErrorModel,
    field: &Field,
    sigma: f64,
) -> Vec<(String, String)> {
    vec![
        ("error_model".into(), model.id.clone()),
        ("error_model_name".into(), model.short_name.clone()),
        ("error_model_revision".into(), model.revision.clone()),
        ("error_model_library".into(), model.library.clone()),
        (
            "error_model_hash".into(),
            model.declared_hash.clone().unwrap_or_default(),
        ),
        ("error_model_file_sha256".into(), model.file_sha256.clone()),
        ("error_model_origin".into(), model.origin.clone()),
        ("error_gravity_mps2".into(), field.gravity.to_string()),
        ("error_b_total_nt".into(), field.b_total.to_string()),
        ("error_dip_deg".into(), field.dip.to_degrees().to_string()),
        (
            "error_declination_deg".into(),
            field.declination.to_degrees().to_string(),
        ),
        (
            "error_grid_convergence_deg".into(),
            field.convergence.to_degrees().to_string(),
        ),
        ("ellipse_sigma".into(), sigma.to_string()),
    ]
}

/// Every source's covariance at every station (`--error-sources`): `md, source, nn, ee,
/// vv, ne, nv, ev`, in the run's units².
pub fn error_sources_table(t: &Trajectory, u: &PositionUncertainty, model: &ErrorModel) -> Table {
    let md = t.stations().md();
    let mut table = Table::default();
    table.push(
        "md",
        Values::F64(u.sources.iter().map(|s| md[s.row]).collect()),
    );
    table.push(
        "source",
        Values::Str(
            u.sources
                .iter()
                .map(|s| model.terms[s.term].name.clone())
                .collect(),
        ),
    );
    for (i, name) in ["nn", "ee", "vv", "ne", "nv", "ev"].into_iter().enumerate() {
        table.push(
            name,
            Values::F64(u.sources.iter().map(|s| s.nev[i]).collect()),
        );
    }
    table
}

/// The clearance table of interface.md ("Clearance"): one row per reference station per
/// offset; bearing in degrees.
pub fn clearance_table(results: &[OffsetClearance]) -> Table {
    let rows = || {
        results
            .iter()
            .flat_map(|o| o.rows.iter().map(move |r| (o, r)))
    };
    let col = |f: &dyn Fn(&ClearanceRow) -> f64| Values::F64(rows().map(|(_, r)| f(r)).collect());
    let mut t = Table::default();
    t.push(
        "offset",
        Values::Str(rows().map(|(o, _)| o.name.clone()).collect()),
    );
    t.push("ref_md", col(&|r| r.ref_md));
    t.push("ref_tvd", col(&|r| r.ref_tvd));
    t.push("ref_north", col(&|r| r.ref_north));
    t.push("ref_east", col(&|r| r.ref_east));
    t.push("offset_md", col(&|r| r.approach.offset_md));
    t.push("offset_tvd", col(&|r| r.approach.offset_point[2]));
    t.push("offset_north", col(&|r| r.approach.offset_point[0]));
    t.push("offset_east", col(&|r| r.approach.offset_point[1]));
    t.push("bearing", col(&|r| r.approach.bearing.to_degrees()));
    t.push("cc_dist", col(&|r| r.approach.distance));
    t.push("ref_pcr", col(&|r| r.approach.ref_pcr));
    t.push("offset_pcr", col(&|r| r.approach.offset_pcr));
    t.push("sf", col(&|r| r.approach.sf));
    t
}

/// One line per offset: its least separation factor and where it falls.
pub fn clearance_summary(results: &[OffsetClearance], units: Units) -> String {
    let u = units.name();
    let mut out = String::new();
    for o in results {
        let _ = match o.minimum() {
            Some(r) => write!(
                out,
                "clearance: {}: minimum SF {:.2} at reference MD {:.2} {u} (offset MD {:.2} {u}, {:.2} {u} centre to centre)",
                o.name, r.approach.sf, r.ref_md, r.approach.offset_md, r.approach.distance
            ),
            None => write!(out, "clearance: {}: no stations to compare", o.name),
        };
        if let Some(kop) = o.kick_off {
            let _ = write!(out, "; a sidetrack of the reference from MD {kop:.2} {u}");
        }
        out.push('\n');
    }
    out
}
