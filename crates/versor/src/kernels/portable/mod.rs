//! The portable backend: plain Rust kernels for every target, and the reference that the
//! SSE2 kernels reproduce bit for bit.

// On x86_64 the SSE2 backend is used and these are the reference of its tests.
#[cfg_attr(all(target_arch = "x86_64", target_feature = "sse2"), allow(dead_code))]
pub(crate) mod euler;
#[cfg_attr(all(target_arch = "x86_64", target_feature = "sse2"), allow(dead_code))]
pub(crate) mod f64x2;
#[cfg_attr(all(target_arch = "x86_64", target_feature = "sse2"), allow(dead_code))]
pub(crate) mod slerp;
