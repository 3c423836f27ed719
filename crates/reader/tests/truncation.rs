//! A log cut short at any byte yields every complete message, never a panic, and what is
//! recovered only grows with the length kept.

use boresight_formats::log_writer::{LogFormat, McapOptions};
use boresight_reader::ReadOptions;

use crate::common::{Dir, read, samples, write_log};

fn sweep(format: LogFormat, options: McapOptions, step: usize) {
    let s = samples(60);
    let full = write_log(&s, format, &options, 3);
    let dir = Dir::new();
    let mut previous = 0u64;
    let mut previous_samples = 0u64;
    for cut in (0..=full.len()).step_by(step) {
        let p = dir.file("cut.mcap", &full[..cut]);
        match read(&p, &ReadOptions::default()) {
            Ok((got, report)) => {
                let messages: u64 = report.channels.iter().map(|c| c.stats.count).sum();
                assert!(messages >= previous, "cut {cut}: {messages} < {previous}");
                assert!(report.samples >= previous_samples, "cut {cut}");
                assert_eq!(got.len() as u64, report.samples);
                if cut < full.len() {
                    assert!(
                        report.truncation.is_some() || messages == previous,
                        "cut {cut}"
                    );
                }
                previous = messages;
                previous_samples = report.samples;
            }
            Err(e) => {
                // Only before the channels are known (or an empty file) may a cut be an error.
                assert!(previous == 0, "cut {cut}: {e}");
                let text = e.to_string();
                assert!(!text.contains('\n'), "{text}");
            }
        }
    }
    assert!(
        previous_samples == 60,
        "the whole file gives every sample ({previous_samples})"
    );
}

#[test]
fn every_cut_of_a_compressed_json_log() {
    sweep(
        LogFormat::McapJson,
        McapOptions {
            chunk_size: Some(1500),
            ..McapOptions::default()
        },
        1,
    );
}

#[test]
fn every_cut_of_a_plain_ros2_log() {
    sweep(
        LogFormat::McapRos2,
        McapOptions {
            chunk_size: Some(4000),
            compression: "",
            summary: true,
        },
        3,
    );
}

#[test]
fn every_cut_of_an_unchunked_log() {
    sweep(
        LogFormat::McapJson,
        McapOptions {
            chunk_size: None,
            ..McapOptions::default()
        },
        2,
    );
}

#[test]
fn a_cut_at_60_percent_keeps_most_and_says_so() {
    let s = samples(5000);
    let full = write_log(&s, LogFormat::McapRos2, &McapOptions::default(), 10);
    let dir = Dir::new();
    let p = dir.file("cut.mcap", &full[..full.len() * 6 / 10]);
    let (got, report) = read(&p, &ReadOptions::default()).expect("recovered");
    assert!(got.len() > 2500, "{}", got.len());
    let warning = report.truncation_warning().expect("a warning");
    assert!(
        warning.contains("cut short") && warning.contains("recovered"),
        "{warning}"
    );
    assert!(got.iter().zip(&s).all(|(a, b)| a.t_ns == b.t_ns));
}
