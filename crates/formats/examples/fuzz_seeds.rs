//! Writes the seed corpora of the fuzz targets (`fuzz/seeds/<target>/`): small logs in
//! every layout the reader takes (MCAP JSON and ROS 2; chunked with zstd, lz4 or no
//! compression, unchunked; with and without summary and index, as a recorder that lost
//! power leaves it; CSV), CDR payloads, WITSML documents, and the heads of the fixtures'
//! tables. Small on
//! purpose: a fuzzer mutates a 3 KB log thousands of times faster than the 2 MB fixtures.
//!
//! ```sh
//! cargo run -p boresight-formats --example fuzz_seeds -- fuzz/seeds
//! ```

use std::io::Cursor;
use std::path::{Path, PathBuf};

use boresight_formats::log_writer::{
    LogFormat, LogWriter, McapOptions, float64_cdr, imu_cdr, magnetic_field_cdr, temperature_cdr,
};
use boresight_types::Sample;

/// Two stills joined by a move: enough for the station finder to find something.
fn samples() -> Vec<Sample> {
    (0..80)
        .map(|k| {
            let moving = (30..50).contains(&k);
            let md = if k < 30 {
                100.0
            } else if moving {
                100.0 + f64::from(k - 29)
            } else {
                120.0
            };
            let wobble = if moving { 0.01 * f64::from(k % 3) } else { 0.0 };
            Sample {
                t_ns: i64::from(k) * 100_000_000,
                accel: [0.05 + wobble, -0.1, 0.99],
                mag: [21000.0, -3000.0, 44000.0 + 10.0 * f64::from(k % 2)],
                md: Some(md),
                temp: Some(40.0),
            }
        })
        .collect()
}

fn log(format: LogFormat, options: &McapOptions) -> Result<Vec<u8>, Box<dyn std::error::Error>> {
    let mut w = LogWriter::new(Cursor::new(Vec::new()), format, options, true, true, 5)?;
    for s in samples() {
        w.write(&s)?;
    }
    Ok(w.finish()?.into_inner())
}

/// The first `lines` lines of a fixture.
fn head(path: &Path, lines: usize) -> Result<Vec<u8>, Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(path)?;
    let mut out: String = text.lines().take(lines).collect::<Vec<_>>().join("\n");
    out.push('\n');
    Ok(out.into_bytes())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(std::env::args().nth(1).unwrap_or("fuzz/seeds".into()));
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let put = |target: &str, name: &str, bytes: &[u8]| -> std::io::Result<()> {
        let dir = root.join(target);
        std::fs::create_dir_all(&dir)?;
        std::fs::write(dir.join(name), bytes)
    };

    let layouts = [
        ("zstd", Some(4096), "zstd", true),
        ("lz4", Some(4096), "lz4", true),
        ("plain", Some(4096), "", true),
        ("unchunked", None, "", true),
        ("linear", Some(4096), "", false),
        ("linear-unchunked", None, "", false),
    ];
    for (format, fname) in [(LogFormat::McapJson, "json"), (LogFormat::McapRos2, "ros2")] {
        for (name, chunk_size, compression, summary) in layouts {
            let options = McapOptions {
                chunk_size,
                compression,
                summary,
            };
            put(
                "mcap_log",
                &format!("{fname}-{name}.mcap"),
                &log(format, &options)?,
            )?;
        }
    }
    let csv = log(LogFormat::Csv, &McapOptions::default())?;
    put("csv_log", "time_s.csv", &csv)?;
    let text = String::from_utf8(csv)?;
    put(
        "csv_log",
        "semicolon.csv",
        text.replace(',', ";").as_bytes(),
    )?;
    let ns: String = text
        .lines()
        .enumerate()
        .map(|(k, l)| match (k, l.split_once(',')) {
            (0, Some((_, rest))) => format!("timestamp_ns,{rest}\n"),
            (_, Some((t, rest))) => {
                let t: f64 = t.parse().unwrap_or(0.0);
                format!("{},{rest}\n", (t * 1e9).round() as i64)
            }
            _ => format!("{l}\n"),
        })
        .collect();
    put("csv_log", "timestamp_ns.csv", ns.as_bytes())?;
    put(
        "csv_log",
        "demo-head.csv",
        &head(&fixtures.join("logs/demo.csv"), 40)?,
    )?;

    put("cdr", "imu", &imu_cdr(1_500_000_000, [0.1, 0.2, 9.7]))?;
    put("cdr", "mag", &magnetic_field_cdr(7, [2.1e-5, 0.0, 4.4e-5]))?;
    put("cdr", "float64", &float64_cdr(1234.5))?;
    put("cdr", "temperature", &temperature_cdr(9, 41.0))?;

    put(
        "calibration",
        "probe.toml",
        &std::fs::read(fixtures.join("solve/probe.toml"))?,
    )?;

    for (target, file, lines) in [
        ("survey", "golden/well-9H.csv", 12),
        ("survey", "reference/wellpathpy_well-9H_full.csv", 12),
        ("survey", "golden/demo.csv", 8),
        ("golden", "golden/demo.csv", 8),
        ("golden", "golden/iscwsa1.csv", 6),
        ("readings", "solve/stations.csv", 8),
    ] {
        let name = Path::new(file)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        put(target, &name, &head(&fixtures.join(file), lines)?)?;
    }
    // WITSML: a station list's trajectory (metres, with a tie-in row) and a process run's
    // (feet, with the reference field, the raw sensor means and QC flags).
    let survey = boresight_formats::survey_from_bytes(
        Path::new("s.csv"),
        head(&fixtures.join("golden/well-9H.csv"), 6)?,
    )?;
    let mut table = boresight_formats::Table::default();
    for (name, column) in [
        ("md", &survey.md),
        ("inc", &survey.inc),
        ("azi", &survey.azi),
    ] {
        table.push(name, boresight_formats::Values::F64(column.clone()));
    }
    table.metadata = vec![
        ("units".into(), "m".into()),
        ("tie_in_rows".into(), "1".into()),
    ];
    let mut xml = Vec::new();
    boresight_formats::write_witsml(&table, &mut xml, Path::new("seed.xml"))?;
    put("witsml", "survey-m.xml", &xml)?;
    table.metadata = vec![
        ("units".into(), "ft".into()),
        ("station_type".into(), "magnetic multi-shot".into()),
        ("ref_gravity_g".into(), "1".into()),
        ("ref_b_total_nt".into(), "50000".into()),
        ("ref_dip_deg".into(), "65".into()),
    ];
    let n = survey.md.len();
    for name in [
        "g_total", "b_total", "dip", "nn", "ne", "nv", "ee", "ev", "vv",
    ] {
        table.push(name, boresight_formats::Values::F64(vec![1.5; n]));
    }
    table.push("qc", boresight_formats::Values::Str(vec!["G;B".into(); n]));
    table
        .extra
        .push(("gx".into(), boresight_formats::Values::F64(vec![0.01; n])));
    let mut xml = Vec::new();
    boresight_formats::write_witsml(&table, &mut xml, Path::new("seed.xml"))?;
    put("witsml", "process-ft.xml", &xml)?;
    put("golden", "process-ft.xml", &xml)?;

    let json = br#"[{"md":0,"inc":0,"azi":0},{"md":100,"inc":2.5,"azi":45,"qc":""},{"md":200,"inc":5,"azi":null,"qc":"G"}]"#;
    put("survey", "records.json", json)?;
    put("golden", "records.json", json)?;
    Ok(())
}
