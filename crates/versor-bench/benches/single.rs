//! Criterion benchmarks of the single-value operations (mathbench-rs's list), versor beside
//! glam, nalgebra, cgmath and ultraviolet, in `f32` and `f64`: the kernels of
//! `versor_bench::speed::single`, each a batch of 256 independent calls over random inputs.
//! Run with `cargo bench -p versor-bench --bench single` (add a filter such as `slerp`); the
//! interleaved report that writes `BENCHMARKS.md` is the `bench-report` binary.

use criterion::{criterion_main, Criterion, Throughput};
use versor_bench::speed::single;

fn bench(c: &mut Criterion) {
    for mut case in single::cases() {
        let mut g = c.benchmark_group(format!("{}/{}", case.name, case.precision));
        for k in &mut case.kernels {
            g.throughput(Throughput::Elements(k.ops));
            g.bench_function(k.library, |b| b.iter(|| (k.run)(1)));
        }
        g.finish();
    }
}

// criterion_group! expands to an undocumented `pub fn benches`.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::bench);
}
use group::benches;
criterion_main!(benches);
