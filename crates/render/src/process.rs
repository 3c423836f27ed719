//! The tables of `process` and `solve` (docs/reference/columns.md): the trajectory's
//! columns and what each station measured, and the averaged raw stations.

use boresight_formats::{Table, Values};
use boresight_pipeline::{NoiseFloor, Processed, SolvedReading, SolvedStation};

use crate::trajectory::trajectory_table;

/// Per-station columns after the trajectory's, with empty cells on the tie-in rows.
pub(crate) fn padded(offset: usize, values: impl Iterator<Item = Option<f64>>) -> Values {
    let mut out = vec![None; offset];
    out.extend(values);
    Values::OptF64(out)
}

/// The `process` table: the trajectory columns, then toolface, azi_mag, dip, g_total,
/// b_total, temp, samples, qc (empty on an inserted tie-in row).
pub fn process_table(p: &Processed) -> Table {
    let mut table = trajectory_table(&p.trajectory.points(), p.trajectory.units());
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
        // Stations estimated sample by sample (docs/model.md#stations-while-moving): samples left out, and the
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
        // The azimuth before the multi-station correction (docs/reference/columns.md).
        table.push(
            "azi_raw",
            col(&|x| x.uncorrected.map(|u| u.azimuth.to_degrees())),
        );
    }
    table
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
