//! Benchmark of `versor convert` on a million lines, against parsing alone and printing alone,
//! to show where the time goes. Run with `cargo bench -p versor-cli --bench convert`.

use std::hint::black_box;
use std::io::Cursor;

use criterion::{criterion_main, Criterion, Throughput};
use versor_cli::convert::{convert_stream, Transform};
use versor_cli::frames::FrameChange;
use versor_cli::lines::for_each_line;
use versor_cli::numbers::push_numbers;
use versor_cli::rep::{Options, Rep};

const LINES: usize = 1_000_000;

/// A million lines of ZYX Euler angles in radians, as a script would feed them.
fn input() -> Vec<u8> {
    let mut s = String::with_capacity(LINES * 64);
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut buf = ryu::Buffer::new();
    for _ in 0..LINES {
        let a = [
            (next() - 0.5) * 6.0,
            (next() - 0.5) * 3.0,
            (next() - 0.5) * 6.0,
        ];
        push_numbers(&mut s, &a, &mut buf);
        s.push('\n');
    }
    s.into_bytes()
}

fn bench(c: &mut Criterion) {
    let data = input();
    let mut g = c.benchmark_group("convert_1M_lines");
    g.sample_size(10);
    g.throughput(Throughput::Elements(LINES as u64));
    let zyx: Rep = "euler:ZYX".parse().unwrap();
    let opts = Options::default();
    let mut out = Vec::with_capacity(LINES * 80);
    g.bench_function("euler_ZYX_to_quat", |b| {
        b.iter(|| {
            out.clear();
            convert_stream(
                Cursor::new(&data),
                zyx,
                Rep::Quat,
                opts,
                Transform::Identity,
                FrameChange::NONE,
                &mut out,
            )
            .unwrap();
            black_box(out.len())
        })
    });
    g.bench_function("euler_ZYX_to_matrix", |b| {
        b.iter(|| {
            out.clear();
            convert_stream(
                Cursor::new(&data),
                zyx,
                Rep::Matrix,
                opts,
                Transform::Identity,
                FrameChange::NONE,
                &mut out,
            )
            .unwrap();
            black_box(out.len())
        })
    });
    g.bench_function("parse_only", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for_each_line(Cursor::new(&data), |_, v| {
                sum += v[0];
                Ok(())
            })
            .unwrap();
            black_box(sum)
        })
    });
    let quats: Vec<[f64; 4]> = (0..LINES)
        .map(|i| {
            let t = i as f64 * 1e-6;
            [t.sin() * 0.5, t.cos() * 0.5, 0.5, 0.5]
        })
        .collect();
    g.bench_function("print_only_quat", |b| {
        let mut s = String::with_capacity(LINES * 80);
        let mut buf = ryu::Buffer::new();
        b.iter(|| {
            s.clear();
            for q in &quats {
                push_numbers(&mut s, q, &mut buf);
                s.push('\n');
            }
            black_box(s.len())
        })
    });
    g.finish();
}

// criterion_group! expands to an undocumented `pub fn benches`.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::bench);
}
use group::benches;
criterion_main!(benches);
