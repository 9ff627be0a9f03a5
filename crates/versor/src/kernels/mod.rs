//! Layer 0, the kernels: concrete `f32` / `f64` array code that knows no crate type (arrays in,
//! arrays out), and the one place that knows about SSE2.
//!
//! - `trig`: versor's polynomial `atan2` / `sin` / `cos` kernels and their coefficient tables.
//! - `equilibrate`: the exact (scaled) fallback of the 3x3 and 4x4 inverses.
//! - `portable`: plain Rust kernels for every target.
//! - `sse2`: the `x86_64` SSE2 kernels, bit-identical to the portable code they replace.
//!
//! `backend` is the one switch between the two: `sse2` where the target has SSE2 (all of
//! `x86_64`), `portable` elsewhere. Both offer the same functions with the same signatures.

pub(crate) mod equilibrate;
pub(crate) mod portable;
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
pub(crate) mod sse2;
pub(crate) mod trig;

/// The backend of this target: `sse2` on `x86_64`, `portable` elsewhere.
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
#[allow(unused_imports)]
pub(crate) use portable as backend;
/// The backend of this target: `sse2` on `x86_64`, `portable` elsewhere.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[allow(unused_imports)]
pub(crate) use sse2 as backend;
