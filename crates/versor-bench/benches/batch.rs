//! Criterion benchmarks of the batch functions (`Quat::rotate_slice`, `Quat::rotate_each`,
//! ...) beside per-element loops of the other libraries and, for ten million points, beside a
//! plain copy of the same bytes: the kernels of `versor_bench::speed::batch`. Run with
//! `cargo bench -p versor-bench --bench batch`.

use criterion::{criterion_main, Criterion, Throughput};
use versor_bench::speed::batch;

fn bench(c: &mut Criterion) {
    for mut case in batch::cases() {
        let mut g = c.benchmark_group(format!("{}/{}", case.name, case.precision));
        if case.name.contains("10M") {
            g.sample_size(10);
        }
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
