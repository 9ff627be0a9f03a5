//! The SSE2 backend: for `f32` the quaternion product, the 4x4 matrix operations and the 3x3
//! product and inverse, for `f64` the 4x4 and 3x3 inverses (two `f64` lanes to a register);
//! every other kernel is the portable one, re-exported.
//!
//! Compiled only for `x86_64` with `sse2` (every x86_64 CPU has it, so this is the default
//! target). The modules `f32` and `f64` list the kernels of each precision under the names of
//! the portable backend's modules of the same names.
//!
//! The intrinsics come from [`safe_arch`], whose wrappers are safe functions (the workspace
//! denies `unsafe_code`). A `[f32; 4]` becomes an [`m128`] with
//! `m128::from_array` and back with `to_array`; matrices are arrays of columns. The 4x4
//! transpose and product take the columns by reference instead and move them with
//! `load_unaligned_m128` and `store_unaligned_m128`, one 16-byte access each (arrays by value
//! are split into scalars by LLVM there).
//!
//! # Exactness
//!
//! Every kernel performs, in each lane, exactly the IEEE operations of the portable kernel it
//! replaces, in the same order: a lane computes `((t0 + t1) + t2) + t3` where the portable code
//! computes `t0 + t1 + t2 + t3`, a subtraction `a - b` is kept as `sub`, and a sign change is an
//! exact flip of the sign bit (`xor` with `-0.0`) or a multiplication by `-r` where the portable
//! code multiplies `-x` by `r` (`(-x) r = x (-r)` exactly, rounding to nearest being symmetric).
//! So the results are bit-identical to the portable kernels (NaN payloads aside), which the
//! tests (`tests.rs`) check at random and at edge inputs.

use safe_arch::m128;

/// The `shufps` immediate selecting lanes `[a[i0], a[i1], b[i2], b[i3]]` from `(a, b)`.
const fn sel(i0: i32, i1: i32, i2: i32, i3: i32) -> i32 {
    i0 | (i1 << 2) | (i2 << 4) | (i3 << 6)
}

/// `[a[i0], a[i1], b[i2], b[i3]]`: one `shufps`.
macro_rules! shuf {
    ($a:expr, $b:expr, [$i0:literal, $i1:literal, $i2:literal, $i3:literal]) => {
        safe_arch::shuffle_abi_f32_all_m128::<{ $crate::kernels::sse2::sel($i0, $i1, $i2, $i3) }>(
            $a, $b,
        )
    };
}

/// A vector whose lanes are `+0.0` (no change) or `-0.0` (sign flip) for `bitxor_m128`.
#[inline(always)]
fn signs(s0: bool, s1: bool, s2: bool, s3: bool) -> m128 {
    let f = |s: bool| if s { -0.0 } else { 0.0 };
    m128::from_array([f(s0), f(s1), f(s2), f(s3)])
}

pub(crate) mod euler;
pub(crate) mod f64x2;
mod mat3;
mod mat4;
mod prefetch;
mod quat;
pub(crate) mod slerp;
#[cfg(test)]
mod tests;

pub(crate) use prefetch::{prefetch_read, prefetch_write};

/// The `f32` kernels: all of them SSE2.
pub(crate) mod f32 {
    pub(crate) use super::mat3::{mat3_inverse, mat3_mul};
    pub(crate) use super::mat4::{
        mat4_determinant, mat4_inverse, mat4_mul, mat4_mul_vec4, mat4_transpose,
    };
    pub(crate) use super::quat::quat_mul;
}

/// The `f64` kernels: the inverses SSE2, the others portable (the compiler vectorises those
/// itself).
pub(crate) mod f64 {
    pub(crate) use super::mat3::mat3_inverse_f64 as mat3_inverse;
    pub(crate) use super::mat4::mat4_inverse_f64 as mat4_inverse;
    pub(crate) use crate::kernels::portable::f64::{
        mat3_mul, mat4_determinant, mat4_mul, mat4_mul_vec4, mat4_transpose, quat_mul,
    };
}
