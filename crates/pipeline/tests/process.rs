//! The pipeline called as a library, on a bundled log: the golden file's numbers within
//! its regression tolerance (1e-9, scripts/regress.sh; the golden was written by an earlier
//! minimum-curvature kernel, 1 ulp off in places), and the same bits whether the log is a
//! file or bytes.

use std::path::PathBuf;

use boresight_pipeline::{Log, Settings, process_log};
use boresight_reader::delimited::Delimited;
use boresight_solver::{NorthReference, QcLimits, SolveModel, Solver};

fn fixture(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

fn settings() -> Settings {
    let probe =
        boresight_pipeline::load_probe(&fixture("fixtures/solve/probe.toml")).expect("probe"); // ok: test
    let north = NorthReference::new(3.5_f64.to_radians(), 0.0);
    let mut s = Settings::new(Solver::new(probe, SolveModel::Exact, north).expect("solver")); // ok: test
    s.limits = QcLimits {
        b_total: Some(50_000.0),
        dip: Some(65_f64.to_radians()),
        ..QcLimits::default()
    };
    s
}

/// The golden rows' md, inc, azi, tvd, north, east (as `process` wrote them).
fn golden(name: &str) -> Vec<[f64; 6]> {
    let bytes = std::fs::read(fixture(name)).expect("golden"); // ok: test
    let d = Delimited::new(&bytes).expect("header").expect("rows"); // ok: test
    let idx: Vec<usize> = ["md", "inc", "azi", "tvd", "north", "east"]
        .iter()
        .map(|c| d.find(c).expect("column")) // ok: test
        .collect();
    let mut rows = Vec::new();
    d.for_each_row(&mut |row| {
        let mut r = [0.0; 6];
        for (v, &i) in r.iter_mut().zip(&idx) {
            *v = row.number(i)?;
        }
        rows.push(r);
        Ok(())
    })
    .expect("numbers"); // ok: test
    rows
}

#[test]
fn a_bundled_log_gives_the_golden_trajectory_from_a_file_and_from_bytes() {
    let path = fixture("fixtures/logs/demo_ros2.mcap");
    let settings = settings();
    let from_file = process_log(&Log::open(&path).expect("log"), &settings, &mut |_| {}) // ok: test
        .expect("processed"); // ok: test
    let bytes = std::fs::read(&path).expect("bytes"); // ok: test
    let log = Log::from_bytes("demo_ros2.mcap", bytes).expect("log"); // ok: test
    let from_bytes = process_log(&log, &settings, &mut |_| {}).expect("processed"); // ok: test
    assert_eq!(from_file.stations, from_bytes.stations);
    assert_eq!(from_file.stations.len(), 40);
    let want = golden("fixtures/golden/demo_ros2.csv");
    let points = from_file.trajectory.points();
    assert_eq!(points.len(), want.len());
    for (p, w) in points.iter().zip(&want) {
        let got = [
            p.md,
            p.inc.to_degrees(),
            p.azi.to_degrees(),
            p.tvd,
            p.north,
            p.east,
        ];
        for (g, w) in got.iter().zip(w) {
            assert!((g - w).abs() <= 1e-9, "MD {}: {got:?} against {w:?}", p.md);
        }
    }
}

#[test]
fn a_log_without_stations_or_depth_is_refused_naming_it() {
    let settings = settings();
    // A stand run has stills but no depth.
    let text = "time_s,gx,gy,gz,bx,by,bz\n".to_string()
        + &(0..200)
            .map(|i| format!("{},0,0,1,20000,0,40000\n", f64::from(i) * 0.1))
            .collect::<String>();
    let log = Log::from_bytes("stand.csv", text.into_bytes()).expect("log"); // ok: test
    let e = process_log(&log, &settings, &mut |_| {}).expect_err("no depth");
    assert!(
        e.to_string().starts_with("stand.csv: the log has no depth"),
        "{e}"
    );
    let log = Log::from_bytes(
        "short.csv",
        b"time_s,gx,gy,gz,bx,by,bz,md_m\n0,0,0,1,1,1,1,5\n".to_vec(),
    )
    .expect("log"); // ok: test
    let e = process_log(&log, &settings, &mut |_| {}).expect_err("no stations");
    assert!(
        e.to_string().starts_with("short.csv: no stations found"),
        "{e}"
    );
}
