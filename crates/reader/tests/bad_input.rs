//! Bad logs are errors that name the file and the place at fault; none panics.

use std::collections::BTreeMap;
use std::io::Cursor;

use boresight_formats::log_writer::{LogFormat, McapOptions};
use boresight_reader::ReadOptions;
use proptest::prelude::*;

use crate::common::{Dir, read, samples, write_log};

/// An MCAP of JSON messages, one channel per topic, in the order given (log times 1, 2, ...).
fn json_log(messages: &[(&str, &[u8])]) -> Vec<u8> {
    let mut w = mcap::WriteOptions::new()
        .create(Cursor::new(Vec::new()))
        .expect("writer");
    let schema = w.add_schema("a", "jsonschema", b"{}").expect("schema");
    let mut ids = BTreeMap::new();
    for (k, (topic, data)) in messages.iter().enumerate() {
        let id = match ids.get(topic) {
            Some(id) => *id,
            None => {
                let id = w
                    .add_channel(schema, topic, "json", &BTreeMap::new())
                    .expect("channel");
                ids.insert(*topic, id);
                id
            }
        };
        let t = k as u64 + 1;
        let header = mcap::records::MessageHeader {
            channel_id: id,
            sequence: 0,
            log_time: t,
            publish_time: t,
        };
        w.write_to_known_channel(&header, data).expect("message");
    }
    w.finish().expect("finish");
    w.into_inner().into_inner()
}

fn err(bytes: &[u8], name: &str) -> String {
    let dir = Dir::new();
    let p = dir.file(name, bytes);
    match read(&p, &ReadOptions::default()) {
        Ok((s, r)) => panic!("{name}: read {} samples: {r:?}", s.len()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn empty_and_foreign_files() {
    assert!(err(b"", "empty.mcap").ends_with("empty.mcap: the file is empty"));
    assert!(err(b"PK\x03\x04 zip", "x.mcap").contains("not a probe log"));
    assert!(err(b"\x00\x01\x02binary", "x.bin").contains("not a probe log"));
}

/// A JSON log with one broken message on the mag topic.
#[test]
fn broken_json_names_the_topic_and_offset() {
    let bytes = json_log(&[
        ("/probe/accel", br#"{"x":0,"y":0,"z":1}"#),
        ("/probe/mag", br#"{"x":1,"y":2,"z""#),
    ]);
    let e = err(&bytes, "broken.mcap");
    assert!(
        e.contains("broken.mcap")
            && e.contains("/probe/mag")
            && e.contains("byte")
            && e.contains("JSON"),
        "{e}"
    );
}

#[test]
fn missing_channels_and_wrong_schemas() {
    let bytes = json_log(&[("/probe/accel", br#"{"x":0,"y":0,"z":1}"#)]);
    let e = err(&bytes, "nomag.mcap");
    assert!(
        e.contains("no magnetometer channel") && e.contains("/probe/accel"),
        "{e}"
    );

    let mut w = mcap::WriteOptions::new()
        .create(Cursor::new(Vec::new()))
        .expect("writer");
    let s = w
        .add_schema("sensor_msgs/msg/Imu", "ros2msg", b"int32 nothing\n")
        .expect("schema");
    w.add_channel(s, "/imu", "cdr", &BTreeMap::new())
        .expect("ch");
    w.finish().expect("finish");
    let e = err(&w.into_inner().into_inner(), "badschema.mcap");
    assert!(e.contains("/imu") && e.contains("schema"), "{e}");
}

#[test]
fn nan_values_are_refused() {
    let e = err(
        b"time_s,gx,gy,gz,bx,by,bz\n0,0,0,1,1,2,3\n1,0,0,inf,1,2,3\n",
        "nan.csv",
    );
    assert!(e.contains("nan.csv: line 3, column 'gz'"), "{e}");
    let bytes = json_log(&[("/probe/accel", br#"{"x":0,"y":0,"z":1e999}"#)]);
    let e = err(&bytes, "inf.mcap");
    assert!(e.contains("/probe/accel"), "{e}");
}

#[test]
fn time_going_backward_is_dropped_with_a_warning() {
    let dir = Dir::new();
    let p = dir.file(
        "back.csv",
        b"time_s,gx,gy,gz,bx,by,bz\n0,0,0,1,1,2,3\n1,0,0,1,1,2,3\n0.5,0,0,1,1,2,3\n2,0,0,1,1,2,3\n",
    );
    let (got, report) = read(&p, &ReadOptions::default()).expect("read");
    assert_eq!(got.len(), 3);
    assert_eq!(report.out_of_order, 1);
    assert!(report.warnings.iter().any(|w| w.contains("backward")));
    // In MCAP, readings out of order within the window are put back in order.
    let mut s = samples(50);
    s.swap(10, 11);
    let bytes = write_log(&s, LogFormat::McapJson, &McapOptions::default(), 1);
    let p = dir.file("swapped.mcap", &bytes);
    let (got, report) = read(&p, &ReadOptions::default()).expect("read");
    assert_eq!(got.len(), 50);
    assert_eq!(report.out_of_order, 0);
    assert!(got.windows(2).all(|w| w[0].t_ns <= w[1].t_ns));
}

#[test]
fn a_bad_crc_names_the_chunk_unless_skipped() {
    let s = samples(300);
    let mut bytes = write_log(
        &s,
        LogFormat::McapJson,
        &McapOptions {
            compression: "",
            ..McapOptions::default()
        },
        1,
    );
    // Flip a digit inside the first message payload of the first chunk.
    let at = bytes
        .windows(4)
        .position(|w| w == b"\"x\":")
        .expect("payload")
        + 4;
    bytes[at] = if bytes[at] == b'1' { b'2' } else { b'1' };
    let e = err(&bytes, "crc.mcap");
    assert!(
        e.contains("crc.mcap: chunk at byte") && e.contains("CRC"),
        "{e}"
    );
    let dir = Dir::new();
    let p = dir.file("crc.mcap", &bytes);
    let opts = ReadOptions {
        skip_corrupt: true,
        ..ReadOptions::default()
    };
    let (_, report) = read(&p, &opts).expect("skipped");
    assert!(
        report.warnings.iter().any(|w| w.contains("CRC")),
        "{report:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Random byte flips anywhere: an error or a read, never a panic.
    #[test]
    fn random_flips_never_panic(flips in prop::collection::vec((0usize..100_000, any::<u8>()), 1..8)) {
        let s = samples(120);
        let mut bytes = write_log(&s, LogFormat::McapRos2, &McapOptions { chunk_size: Some(3000), ..McapOptions::default() }, 5);
        for (at, v) in flips {
            let n = bytes.len();
            bytes[at % n] ^= v | 1;
        }
        let dir = Dir::new();
        let p = dir.file("flip.mcap", &bytes);
        let _ = read(&p, &ReadOptions::default());
        let _ = read(&p, &ReadOptions { skip_corrupt: true, ..ReadOptions::default() });
    }
}

/// A chunkless MCAP (no CRC to catch it) whose first message record is cut to 16 bytes:
/// longer than the channel id and log time, shorter than the 22 bytes of a message's fixed
/// fields. An error naming the record's offset, not a slice past the end.
#[test]
fn a_message_shorter_than_its_fixed_fields_is_an_error() {
    let options = McapOptions {
        chunk_size: None,
        compression: "",
        summary: false,
    };
    let mut bytes = write_log(&samples(50), LogFormat::McapJson, &options, 5);
    let mut pos = 8; // after the magic
    let message = loop {
        let op = bytes[pos];
        let len = u64::from_le_bytes(bytes[pos + 1..pos + 9].try_into().expect("8 bytes"));
        if op == 0x05 {
            break pos;
        }
        pos += 9 + usize::try_from(len).expect("length");
    };
    bytes[message + 1..message + 9].copy_from_slice(&16u64.to_le_bytes());
    let log = boresight_reader::Log::from_bytes("short.mcap", bytes).expect("an MCAP");
    let e = log
        .read(&ReadOptions::default(), &mut |_| {})
        .expect_err("short message");
    let text = e.to_string();
    assert!(
        text.starts_with(&format!("short.mcap: byte {message}:")) && text.contains("shorter"),
        "{text}"
    );
}
