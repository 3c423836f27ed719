//! The CSV writer on a table shaped like a 100 k-station error-model trajectory: 26 columns
//! of numbers at full precision (2.6 M numbers in the shortest form that reads back), into
//! memory. Measures the formatting and its parallel waves, not a disk.

use std::hint::black_box;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use boresight_formats::{Table, Values};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

/// 26 columns of `rows` numbers: an MD, angles, positions and covariance-like values, each
/// with the 15-17 significant digits a computed column has.
fn table(rows: usize) -> Table {
    let mut t = Table::default();
    t.push("md", Values::F64((0..rows).map(|i| i as f64).collect()));
    for k in 1..26 {
        let scale = 10f64.powi(k % 7 - 3);
        let column = (0..rows)
            .map(|i| {
                let x = i as f64 * 1e-3 + k as f64;
                scale * (x.sin() * 1.7 + x * 0.013)
            })
            .collect();
        t.push(&format!("c{k}"), Values::F64(column));
    }
    t
}

fn bench(c: &mut Criterion) {
    let rows = 100_000;
    let t = table(rows);
    let mut out = Vec::with_capacity(64 << 20);
    let mut group = c.benchmark_group("csv_100k_rows_26_columns");
    group.sample_size(20);
    group.throughput(Throughput::Elements((rows * 26) as u64));
    group.bench_function("write_csv", |b| {
        b.iter(|| {
            out.clear();
            t.write_csv(&mut out, None).expect("in memory"); // ok: bench
            black_box(out.len())
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
