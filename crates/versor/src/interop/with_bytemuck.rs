//! [bytemuck](https://docs.rs/bytemuck) `Pod` and `Zeroable` for the plain types (feature
//! `bytemuck`), for GPU buffers and zero-copy I/O.
//!
//! `Vec3<T>`, `Vec4<T>`, `Quat<T>`, `Mat3<T>`, `Mat4<T>`, `Affine3<T>` and `Shear<T>` are
//! `#[repr(C)]` structs of 3 to 16 values of one float type, with no padding (`Vec4` and with
//! it `Mat4` are aligned to 16 bytes, which four `f32` or `f64` fill exactly), and every bit
//! pattern is a valid value of them (any quaternion is a quaternion), so they are `Pod`.
//! Types with invariants (`RotationMatrix`, `AxisAngle`, `EulerConvention`) are not: a cast
//! from bytes could make a matrix that is not a rotation.
//!
//! # Unsafe code
//!
//! The `unsafe impl` lines below assert the layout facts above (bytemuck's derive would
//! expand to the same impls). The workspace lint is `unsafe_code = "deny"`; this module allows
//! it, and so do the two layout casts of `Mat4` (`linear/mat4.rs`, for the column kernels).
#![allow(unsafe_code)]

use bytemuck::{Pod, Zeroable};

use crate::{Affine3, Mat3, Mat4, Quat, Real, Shear, Vec3, Vec4};

// SAFETY (all impls): each type is #[repr(C)] and consists only of fields of type T (or of
// such types), so it has no padding (Vec4's align(16) adds none: T is f32 or f64, the sealed
// Real types, so four of them are 16 or 32 bytes; the size test below checks) and no invalid bit patterns when T: Pod; all-zero bits
// are a valid value (zero).
unsafe impl<T: Real + Zeroable> Zeroable for Vec3<T> {}
unsafe impl<T: Real + Pod> Pod for Vec3<T> {}
unsafe impl<T: Real + Zeroable> Zeroable for Vec4<T> {}
unsafe impl<T: Real + Pod> Pod for Vec4<T> {}
unsafe impl<T: Real + Zeroable> Zeroable for Quat<T> {}
unsafe impl<T: Real + Pod> Pod for Quat<T> {}
unsafe impl<T: Real + Zeroable> Zeroable for Mat3<T> {}
unsafe impl<T: Real + Pod> Pod for Mat3<T> {}
unsafe impl<T: Real + Zeroable> Zeroable for Mat4<T> {}
unsafe impl<T: Real + Pod> Pod for Mat4<T> {}
unsafe impl<T: Real + Zeroable> Zeroable for Affine3<T> {}
unsafe impl<T: Real + Pod> Pod for Affine3<T> {}
unsafe impl<T: Real + Zeroable> Zeroable for Shear<T> {}
unsafe impl<T: Real + Pod> Pod for Shear<T> {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layouts_cast_as_expected() {
        let q = [
            Quat::new(1.0f32, 2.0, 3.0, 4.0),
            Quat::new(5.0, 6.0, 7.0, 8.0),
        ];
        let flat: &[f32] = bytemuck::cast_slice(&q);
        assert_eq!(flat, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
        let m = Mat3::from_rows_array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0f64]]);
        let cols: [f64; 9] = bytemuck::cast(m);
        assert_eq!(cols, [1.0, 4.0, 7.0, 2.0, 5.0, 8.0, 3.0, 6.0, 9.0]); // column-major
        assert_eq!(core::mem::size_of::<Mat4<f32>>(), 64);
        assert_eq!(core::mem::size_of::<Mat4<f64>>(), 128);
        assert_eq!(core::mem::size_of::<Vec4<f32>>(), 16);
        assert_eq!(core::mem::size_of::<Vec4<f64>>(), 32);
        assert_eq!(core::mem::align_of::<Vec4<f32>>(), 16);
        assert_eq!(core::mem::align_of::<Mat4<f64>>(), 16);
        assert_eq!(core::mem::size_of::<Affine3<f64>>(), 96);
        let a: Affine3<f32> = bytemuck::Zeroable::zeroed();
        assert_eq!(a.linear, Mat3::ZERO);
        let v: Vec3<f64> = bytemuck::cast([1.0f64, 2.0, 3.0]);
        assert_eq!(v, Vec3::new(1.0, 2.0, 3.0));
        let s: [f32; 6] = bytemuck::cast(Shear::upper(1.0f32, 2.0, 3.0));
        assert_eq!(s, [1.0, 2.0, 0.0, 3.0, 0.0, 0.0]);
        let w: [f32; 4] = bytemuck::cast(Vec4::new(1.0f32, 2.0, 3.0, 4.0));
        assert_eq!(w, [1.0, 2.0, 3.0, 4.0]);
    }
}
