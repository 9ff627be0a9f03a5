//! The Markdown of `BENCHMARKS.md`.
