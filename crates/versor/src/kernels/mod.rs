//! Layer 0, the kernels: concrete `f32` / `f64` array code that knows no crate type (arrays in,
//! arrays out), and the one place that knows about SSE2.
//!
//! - `float`: the private trait `Float`, the operations of `f32` and `f64` the generic
//!   kernels use.
//! - `trig`: versor's polynomial `atan2` / `sin` / `cos` kernels and their coefficient tables.
//! - `equilibrate`: the exact (scaled) fallback of the 3x3 and 4x4 inverses.
//! - `portable`: plain Rust kernels for every target.
//! - `sse2`: the `x86_64` SSE2 kernels, bit-identical to the portable code they replace.
//!
//! Each backend has one module per concept: `quat`, `mat3`, `mat4` (products, determinants,
//! inverses), `slerp` and `euler` (the lane work of those two algorithms) and `f64x2` (a
//! two-lane `f64` pair for the trig kernels).
//!
//! `backend` is the one switch between the two: `sse2` where the target has SSE2 (all of
//! `x86_64`), `portable` elsewhere. Both offer the same functions with the same signatures:
//! the kernels of each precision in their modules `f32` and `f64`, and the precision-free
//! ones (the prefetch hints) at the top.

pub(crate) mod equilibrate;
pub(crate) mod float;
// On SSE2 targets the `sse2` backend replaces some portable kernels (tested against them).
#[cfg_attr(
    all(target_arch = "x86_64", target_feature = "sse2"),
    allow(dead_code, unused_imports)
)]
pub(crate) mod portable;
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
pub(crate) mod sse2;
pub(crate) mod trig;

/// A 4x4 matrix as its four columns.
pub(crate) type Cols4<F> = [[F; 4]; 4];

/// The backend of this target: `sse2` on `x86_64`, `portable` elsewhere.
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
pub(crate) use portable as backend;
/// The backend of this target: `sse2` on `x86_64`, `portable` elsewhere.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
pub(crate) use sse2 as backend;
