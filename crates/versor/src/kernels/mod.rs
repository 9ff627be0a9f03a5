//! Layer 0, the kernels: concrete `f32` / `f64` array code that knows no crate type (arrays in,
//! arrays out), and the one place that knows about SSE2.
//!
//! - `trig`: versor's polynomial `atan2` / `sin` / `cos` kernels and their coefficient tables.
//! - `equilibrate`: the exact (scaled) fallback of the 3x3 and 4x4 inverses.
//! - `sse2`: the `x86_64` SSE2 kernels, bit-identical to the portable code they replace.

pub(crate) mod equilibrate;
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
pub(crate) mod sse2;
pub(crate) mod trig;
