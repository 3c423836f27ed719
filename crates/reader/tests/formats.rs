//! Every format reads back to the samples that were written.

use boresight_formats::log_writer::{LogFormat, McapOptions};
use boresight_reader::ReadOptions;
use boresight_reader::Sample;

use crate::common::{Dir, read, samples, write_log};

/// Relative tolerance for a format: exact for text (shortest round-trip decimals), a few
/// ulps for ROS 2 (m/s² and tesla are converted on the way in and out).
fn assert_same(got: &[Sample], want: &[Sample], rel: f64) {
    assert_eq!(got.len(), want.len());
    let close = |a: f64, b: f64| (a - b).abs() <= rel * b.abs().max(1.0);
    for (g, w) in got.iter().zip(want) {
        assert_eq!(g.t_ns, w.t_ns);
        for k in 0..3 {
            assert!(close(g.accel[k], w.accel[k]), "{g:?} {w:?}");
            assert!(close(g.mag[k], w.mag[k]), "{g:?} {w:?}");
        }
        assert!(close(g.md.expect("md"), w.md.expect("md")), "{g:?} {w:?}");
        assert!(close(g.temp.expect("temp"), w.temp.expect("temp")));
    }
}

#[test]
fn csv_round_trip() {
    let s = samples(500);
    let dir = Dir::new();
    let p = dir.file(
        "log.csv",
        &write_log(&s, LogFormat::Csv, &McapOptions::default(), 1),
    );
    let (got, report) = read(&p, &ReadOptions::default()).expect("read");
    // time_s is written as seconds: back to ns to within rounding of the decimal.
    assert_eq!(report.samples, 500);
    assert!(report.has_depth && report.has_temperature);
    assert_same(&got, &s, 0.0);
}

#[test]
fn mcap_json_every_layout() {
    let s = samples(800);
    let dir = Dir::new();
    for (name, options) in [
        ("zstd", McapOptions::default()),
        (
            "lz4",
            McapOptions {
                compression: "lz4",
                ..McapOptions::default()
            },
        ),
        (
            "plain",
            McapOptions {
                compression: "",
                ..McapOptions::default()
            },
        ),
        (
            "small-chunks",
            McapOptions {
                chunk_size: Some(2048),
                ..McapOptions::default()
            },
        ),
        (
            "unchunked",
            McapOptions {
                chunk_size: None,
                ..McapOptions::default()
            },
        ),
        (
            "no-summary",
            McapOptions {
                summary: false,
                ..McapOptions::default()
            },
        ),
    ] {
        let p = dir.file(
            &format!("{name}.mcap"),
            &write_log(&s, LogFormat::McapJson, &options, 1),
        );
        let (got, report) =
            read(&p, &ReadOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_same(&got, &s, 0.0);
        assert!(report.truncation.is_none(), "{name}: {report:?}");
        let accel = report
            .channels
            .iter()
            .find(|c| c.info.topic == "/probe/accel")
            .expect("accel");
        assert_eq!(accel.stats.count, 800, "{name}");
        assert!((accel.stats.rate_hz().expect("rate") - 100.0).abs() < 1e-9);
    }
}

#[test]
fn mcap_ros2_converts_specific_force_and_tesla() {
    let s = samples(600);
    let dir = Dir::new();
    let p = dir.file(
        "ros2.mcap",
        &write_log(&s, LogFormat::McapRos2, &McapOptions::default(), 1),
    );
    let (got, report) = read(&p, &ReadOptions::default()).expect("read");
    assert_same(&got, &s, 1e-15);
    let schemas: Vec<&str> = report
        .channels
        .iter()
        .map(|c| c.info.schema_name.as_str())
        .collect();
    assert!(schemas.contains(&"sensor_msgs/msg/Imu") && schemas.contains(&"std_msgs/msg/Float64"));
}

#[test]
fn slow_depth_is_interpolated_to_sensor_times() {
    // Depth written every 10th sample (10 Hz): linear in time, so interpolation is exact.
    let s = samples(1000);
    let dir = Dir::new();
    let p = dir.file(
        "slow.mcap",
        &write_log(&s, LogFormat::McapJson, &McapOptions::default(), 10),
    );
    let (got, _) = read(&p, &ReadOptions::default()).expect("read");
    assert_eq!(got.len(), 1000);
    for (g, w) in got.iter().zip(&s).take(991) {
        assert!(
            (g.md.expect("md") - w.md.expect("md")).abs() < 1e-9,
            "{g:?} {w:?}"
        );
    }
}

#[test]
fn topics_can_be_overridden() {
    let s = samples(100);
    let dir = Dir::new();
    let p = dir.file(
        "ros2.mcap",
        &write_log(&s, LogFormat::McapRos2, &McapOptions::default(), 1),
    );
    // Taking the temperature channel as depth is refused by its schema check.
    let opts = ReadOptions {
        depth_topic: Some("/temperature".into()),
        ..ReadOptions::default()
    };
    let e = crate::common::read(&p, &opts).expect_err("wrong schema for depth");
    assert!(e.to_string().contains("/temperature"), "{e}");
}
