//! The portable backend: plain Rust kernels for every target, and the reference that the
//! SSE2 kernels reproduce bit for bit.
