//! The portable backend: plain Rust kernels for every target, generic over the two
//! precisions, and the reference that the SSE2 kernels reproduce bit for bit.
//!
//! The kernels sit in one module per concept (`quat`, `mat3`, `mat4`, and the lane kernels of
//! `slerp` and `euler` over the two-lane `f64x2`); the modules `f32` and
//! `f64` list those of each precision that the scalar trait calls, by the names
//! the SSE2 backend's modules of the same names give them.

pub(crate) mod euler;
pub(crate) mod f64x2;
pub(crate) mod mat3;
pub(crate) mod mat4;
mod prefetch;
pub(crate) mod quat;
pub(crate) mod slerp;

pub(crate) use prefetch::{prefetch_read, prefetch_write};

/// The `f32` kernels.
pub(crate) mod f32 {
    pub(crate) use super::mat3::{mat3_inverse, mat3_mul};
    pub(crate) use super::mat4::{
        mat4_determinant, mat4_inverse, mat4_mul, mat4_mul_vec4, mat4_transpose,
    };
    pub(crate) use super::quat::quat_mul;
}

/// The `f64` kernels.
pub(crate) mod f64 {
    pub(crate) use super::mat3::{mat3_inverse, mat3_mul};
    pub(crate) use super::mat4::{
        mat4_determinant, mat4_inverse, mat4_mul, mat4_mul_vec4, mat4_transpose,
    };
    pub(crate) use super::quat::quat_mul;
}
