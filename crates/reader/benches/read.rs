//! Reader throughput on one core: MCAP ROS 2 CDR and JSON (messages per second) and CSV
//! (MB per second), from a memory-mapped file through to samples.

use std::io::Cursor;

use boresight_formats::log_writer::{LogFormat, LogWriter, McapOptions};
use boresight_reader::Sample;
use boresight_reader::{Log, ReadOptions};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn samples(n: usize) -> Vec<Sample> {
    (0..n)
        .map(|i| {
            let t = i as f64 * 0.01;
            Sample {
                t_ns: i as i64 * 10_000_000,
                accel: [0.1 * (t * 0.3).sin(), 0.2 * (t * 0.2).cos(), 0.97],
                mag: [20_000.0 + 10.0 * t, -3_000.0 + t.sin(), 44_000.5],
                md: Some(100.0 + 0.5 * t),
                temp: Some(40.0 + 0.01 * t),
            }
        })
        .collect()
}

fn write(format: LogFormat, n: usize) -> Vec<u8> {
    let mut w = LogWriter::new(
        Cursor::new(Vec::new()),
        format,
        &McapOptions::default(),
        true,
        true,
        10,
    )
    .expect("writer");
    for s in samples(n) {
        w.write(&s).expect("write");
    }
    w.finish().expect("finish").into_inner()
}

fn bench(c: &mut Criterion) {
    // One core, as the targets are quoted (the indexed reader would use every core).
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    let dir = tempfile::tempdir().expect("tempdir");
    let mut group = c.benchmark_group("read");
    group.sample_size(10);
    for (name, format) in [
        ("ros2_cdr", LogFormat::McapRos2),
        ("json", LogFormat::McapJson),
        ("csv", LogFormat::Csv),
    ] {
        let n = 200_000;
        let bytes = write(format, n);
        let path = dir.path().join(format!("{name}.log"));
        std::fs::write(&path, &bytes).expect("write");
        let log = Log::open(&path).expect("open");
        let opts = ReadOptions::default();
        let mut messages = 0u64;
        let report = log.read(&opts, &mut |_| {}).expect("read");
        for ch in &report.channels {
            messages += ch.stats.count;
        }
        if format == LogFormat::Csv {
            group.throughput(Throughput::Bytes(bytes.len() as u64));
        } else {
            group.throughput(Throughput::Elements(messages));
        }
        group.bench_function(name, |b| {
            b.iter(|| {
                pool.install(|| {
                    let mut count = 0u64;
                    log.read(&opts, &mut |_| count += 1).expect("read");
                    count
                })
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
