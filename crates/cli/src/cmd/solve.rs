//! `boresight solve RAW -o OUT`: station readings -> angles and QC (interface.md).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use boresight_solver::{QcFlag, QcFlags, QcLimits, Solver, Vector3};

use crate::Outcome;
use crate::args::{NorthArgs, QcArgs, SensorArgs};
use crate::output::write_table;
use crate::table::{Table, Values, csv_error};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Station readings: CSV with md, gx, gy, gz (g), bx, by, bz (nT), optional temp_c.
    #[arg(value_name = "RAW")]
    pub raw: PathBuf,
    /// Output: .csv, .json or .parquet; - for CSV on standard output.
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    #[command(flatten)]
    pub sensor: SensorArgs,
    #[command(flatten)]
    pub north: NorthArgs,
    #[command(flatten)]
    pub qc: QcArgs,
    /// Decimals in CSV and JSON (default: the shortest form that reads back exactly).
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
}

/// One row of the input: the averaged raw readings of a station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawStation {
    pub md: f64,
    /// g.
    pub accel: Vector3<f64>,
    /// nT.
    pub mag: Vector3<f64>,
    pub temp: Option<f64>,
}

/// Reads the station readings; the accelerometer columns are multiplied by `accel_to_g`.
pub fn read_raw_stations(path: &Path, accel_to_g: f64) -> Result<Vec<RawStation>> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| anyhow!("{}: {e}", path.display()))?;
    let header = reader.headers().map_err(|e| csv_error(path, &e))?.clone();
    let find = |name: &str| header.iter().position(|h| h.eq_ignore_ascii_case(name));
    let mut idx = [0usize; 7];
    for (k, name) in ["md", "gx", "gy", "gz", "bx", "by", "bz"]
        .iter()
        .enumerate()
    {
        idx[k] = find(name).ok_or_else(|| {
            anyhow!(
                "{}: no column '{name}' (the header has: {})",
                path.display(),
                header.iter().collect::<Vec<_>>().join(", ")
            )
        })?;
    }
    let temp = find("temp_c");
    let mut stations = Vec::new();
    let mut record = csv::StringRecord::new();
    loop {
        match reader.read_record(&mut record) {
            Ok(true) => {}
            Ok(false) => break,
            Err(e) => return Err(csv_error(path, &e)),
        }
        let line = record.position().map_or(0, |p| p.line());
        let cell = |i: usize| -> Result<f64> {
            let text = record.get(i).unwrap_or("");
            match text.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => bail!(
                    "{}: line {line}, column '{}': '{text}' is not a finite number",
                    path.display(),
                    &header[i]
                ),
            }
        };
        let mut v = [0.0; 7];
        for (slot, i) in v.iter_mut().zip(idx) {
            *slot = cell(i)?;
        }
        let [md, gx, gy, gz, bx, by, bz] = v;
        let temp = match temp {
            Some(i) if !record.get(i).unwrap_or("").is_empty() => Some(cell(i)?),
            _ => None,
        };
        stations.push(RawStation {
            md,
            accel: Vector3::new(gx, gy, gz) * accel_to_g,
            mag: Vector3::new(bx, by, bz),
            temp,
        });
    }
    if stations.is_empty() {
        bail!("{}: no station rows", path.display());
    }
    Ok(stations)
}

/// What the run found, for the summary line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    pub stations: usize,
    pub flagged: usize,
    pub per_flag: Vec<(&'static str, usize)>,
    /// Largest |azimuth difference| of the chosen model from the exact solve (degrees) and
    /// the MD where it occurs; only for `paper-eq10`.
    pub worst_model_difference: Option<(f64, f64)>,
}

/// The solve table (columns of interface.md) and its summary. Pure: no I/O.
pub fn render(stations: &[RawStation], solver: &Solver, limits: &QcLimits) -> (Table, Summary) {
    let n = stations.len();
    let mut cols: [Vec<f64>; 8] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut temp = Vec::with_capacity(n);
    let mut qc = Vec::with_capacity(n);
    let mut all_flags = Vec::with_capacity(n);
    let mut worst: Option<(f64, f64)> = None;
    for s in stations {
        let sol = solver.solve(&s.accel, &s.mag);
        let a = sol.angles;
        let flags = limits.check(&a);
        for (c, v) in cols.iter_mut().zip([
            s.md,
            a.inclination.to_degrees(),
            sol.azimuth.to_degrees(),
            a.toolface.to_degrees(),
            a.azimuth_mag.to_degrees(),
            a.dip.to_degrees(),
            a.g_total,
            a.b_total,
        ]) {
            c.push(v);
        }
        temp.push(s.temp);
        qc.push(flags.to_string());
        all_flags.push(flags);
        if solver.model() != boresight_solver::SolveModel::Exact {
            let d = solver
                .azimuth_error_vs_exact(&s.accel, &s.mag)
                .to_degrees()
                .abs();
            if worst.is_none_or(|(w, _)| d > w) {
                worst = Some((d, s.md));
            }
        }
    }
    let mut table = Table::default();
    let [md, inc, azi, toolface, azi_mag, dip, g_total, b_total] = cols;
    for (name, v) in [
        ("md", md),
        ("inc", inc),
        ("azi", azi),
        ("toolface", toolface),
        ("azi_mag", azi_mag),
        ("dip", dip),
        ("g_total", g_total),
        ("b_total", b_total),
    ] {
        table.push(name, Values::F64(v));
    }
    table.push("temp", Values::OptF64(temp));
    table.push("qc", Values::Str(qc));
    let summary = summarize(&all_flags, worst);
    (table, summary)
}

pub fn summarize(flags: &[QcFlags], worst: Option<(f64, f64)>) -> Summary {
    Summary {
        stations: flags.len(),
        flagged: flags.iter().filter(|f| !f.is_empty()).count(),
        per_flag: QcFlag::ALL
            .iter()
            .map(|f| (f.name(), flags.iter().filter(|x| x.contains(*f)).count()))
            .filter(|(_, n)| *n > 0)
            .collect(),
        worst_model_difference: worst,
    }
}

impl Summary {
    pub fn line(&self) -> String {
        let mut s = format!("{} stations", self.stations);
        if self.flagged == 0 {
            s.push_str(", all pass QC");
        } else {
            let detail: Vec<String> = self
                .per_flag
                .iter()
                .map(|(f, n)| format!("{f} {n}"))
                .collect();
            s.push_str(&format!(
                ", {} flagged ({})",
                self.flagged,
                detail.join(", ")
            ));
        }
        if let Some((d, md)) = self.worst_model_difference {
            s.push_str(&format!(
                "; paper-eq10 azimuth differs from the exact solve by up to {d:.4}° (MD {md})"
            ));
        }
        s
    }
}

pub fn run(args: &Args) -> Result<Outcome> {
    let probe = args.sensor.probe()?;
    let site = args.north.site_field()?;
    let north = args.north.north(site.as_ref());
    let limits = args.qc.limits(site.as_ref())?;
    let solver =
        Solver::new(probe, args.sensor.model.into(), north).with_context(|| {
            match &args.sensor.calibration {
                Some(p) => p.display().to_string(),
                None => "--model".to_string(),
            }
        })?;
    let stations = read_raw_stations(&args.raw, args.sensor.accel_unit.to_g())?;
    let (mut table, summary) = render(&stations, &solver, &limits);
    table.metadata = vec![
        (
            "tool".into(),
            format!("boresight {}", env!("CARGO_PKG_VERSION")),
        ),
        ("input".into(), args.raw.display().to_string()),
    ];
    table.metadata.extend(args.sensor.metadata(&solver));
    write_table(table, &args.output, args.precision)?;
    eprintln!("solve: {}", summary.line());
    Ok(if args.qc.strict && summary.flagged > 0 {
        Outcome::Flagged
    } else {
        Outcome::Success
    })
}
