//! The portable backend: plain Rust kernels for every target, generic over the two
//! precisions, and the reference that the SSE2 kernels reproduce bit for bit.
//!
//! The kernels of each precision are also listed in the modules `f32` and `f64`, by the names
//! the SSE2 backend's modules of the same names give them.

mod mat3;
mod mat4;
mod prefetch;
mod quat;

pub(crate) use mat3::{
    mat3_inverse, mat3_inverse_direct, mat3_inverse_exact, mat3_inverse_fallback, mat3_mul,
};
pub(crate) use mat4::{
    mat4_determinant, mat4_inverse, mat4_inverse_direct, mat4_inverse_fallback, mat4_mul,
    mat4_mul_vec4, mat4_transpose,
};
pub(crate) use prefetch::{prefetch_read, prefetch_write};
pub(crate) use quat::quat_mul;

/// The `f32` kernels.
pub(crate) mod f32 {
    pub(crate) use super::{
        mat3_inverse, mat3_mul, mat4_determinant, mat4_inverse, mat4_mul, mat4_mul_vec4,
        mat4_transpose, quat_mul,
    };
}

/// The `f64` kernels.
pub(crate) mod f64 {
    pub(crate) use super::{
        mat3_inverse, mat3_mul, mat4_determinant, mat4_inverse, mat4_mul, mat4_mul_vec4,
        mat4_transpose, quat_mul,
    };
}
