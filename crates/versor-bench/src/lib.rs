//! Accuracy and speed comparisons of versor against other Rust math crates.
//!
//! The accuracy report (`ACCURACY.md` at the repository root) is written by
//! `cargo run --release -p versor-bench --bin accuracy`; its pieces live here:
//! double-double arithmetic ([`dd`]), reference rotations ([`reference`](mod@reference)), the seeded
//! generator ([`rng`]), the input sets ([`inputs`]), the libraries behind one interface
//! ([`libraries`]), the measurement ([`accuracy`]) and the Markdown ([`report`]).
//!
//! The speed report (`BENCHMARKS.md`) is written by
//! `cargo run --release -p versor-bench --bin bench-report -- --quick` (or `--full`) from the
//! kernels of [`speed`], which the criterion benchmarks (`cargo bench -p versor-bench`) time
//! too.

pub mod accuracy;
pub mod cargo_lock;
pub mod dd;
pub mod document;
pub mod inputs;
pub mod libraries;
pub mod precision;
pub mod reference;
pub mod report;
pub mod rng;
pub mod speed;
