//! Conversions to and from [glam](https://docs.rs/glam) (feature `glam`).
//!
//! glam uses the same conventions as versor: column vectors, column-major matrices
//! (`Mat3::from_cols`), quaternions `(x, y, z, w)` with Hamilton's product, so every conversion
//! is a plain copy of the numbers, lossless both ways, and means the same rotation.
//!
//! | versor | glam (f32) | glam (f64) |
//! | --- | --- | --- |
//! | `Vec3<T>` | `Vec3` | `DVec3` |
//! | `Vec4<T>` | `Vec4` | `DVec4` |
//! | `Mat3<T>` | `Mat3` | `DMat3` |
//! | `Mat4<T>` | `Mat4` | `DMat4` |
//! | `Quat<T>` | `Quat` | `DQuat` |
//! | `Affine3<T>` | `Affine3A` | `DAffine3` |
//! | `RotationMatrix<T>` | `Mat3` (`TryFrom` back, checked) | `DMat3` |
//!
//! glam's `Quat` is meant to be unit length; a non-unit versor `Quat` converts as it is.

use crate::{Affine3, Error, Mat3, Mat4, Quat, RotationMatrix, Vec3, Vec4};

macro_rules! glam_interop {
    ($t:ty, $v3:ty, $v4:ty, $m3:ty, $m4:ty, $q:ty, $aff:ty, $m3aff:ty, $v3aff:ty) => {
        impl From<$v3> for Vec3<$t> {
            #[inline]
            fn from(v: $v3) -> Self {
                Vec3::new(v.x, v.y, v.z)
            }
        }
        impl From<Vec3<$t>> for $v3 {
            #[inline]
            fn from(v: Vec3<$t>) -> Self {
                <$v3>::new(v.x, v.y, v.z)
            }
        }
        impl From<$v4> for Vec4<$t> {
            #[inline]
            fn from(v: $v4) -> Self {
                Vec4::new(v.x, v.y, v.z, v.w)
            }
        }
        impl From<Vec4<$t>> for $v4 {
            #[inline]
            fn from(v: Vec4<$t>) -> Self {
                <$v4>::new(v.x, v.y, v.z, v.w)
            }
        }
        impl From<$m3> for Mat3<$t> {
            #[inline]
            fn from(m: $m3) -> Self {
                Mat3::from_cols(m.x_axis.into(), m.y_axis.into(), m.z_axis.into())
            }
        }
        impl From<Mat3<$t>> for $m3 {
            #[inline]
            fn from(m: Mat3<$t>) -> Self {
                <$m3>::from_cols(m.cols[0].into(), m.cols[1].into(), m.cols[2].into())
            }
        }
        impl From<$m4> for Mat4<$t> {
            #[inline]
            fn from(m: $m4) -> Self {
                Mat4::from_cols(
                    m.x_axis.into(),
                    m.y_axis.into(),
                    m.z_axis.into(),
                    m.w_axis.into(),
                )
            }
        }
        impl From<Mat4<$t>> for $m4 {
            #[inline]
            fn from(m: Mat4<$t>) -> Self {
                <$m4>::from_cols(
                    m.cols[0].into(),
                    m.cols[1].into(),
                    m.cols[2].into(),
                    m.cols[3].into(),
                )
            }
        }
        impl From<$q> for Quat<$t> {
            #[inline]
            fn from(q: $q) -> Self {
                Quat::from_array(q.to_array())
            }
        }
        impl From<Quat<$t>> for $q {
            #[inline]
            fn from(q: Quat<$t>) -> Self {
                <$q>::from_array(q.to_array())
            }
        }
        impl From<RotationMatrix<$t>> for $m3 {
            #[inline]
            fn from(r: RotationMatrix<$t>) -> Self {
                r.to_mat3().into()
            }
        }
        impl TryFrom<$m3> for RotationMatrix<$t> {
            type Error = Error;
            /// [`RotationMatrix::from_mat3`]: checked (non-finite, not orthonormal, reflection).
            #[inline]
            fn try_from(m: $m3) -> Result<Self, Error> {
                RotationMatrix::from_mat3(m.into())
            }
        }
        impl From<$aff> for Affine3<$t> {
            #[inline]
            fn from(a: $aff) -> Self {
                let m: $m3 = a.matrix3.into();
                let t: $v3 = a.translation.into();
                Affine3::new(m.into(), t.into())
            }
        }
        impl From<Affine3<$t>> for $aff {
            #[inline]
            fn from(a: Affine3<$t>) -> Self {
                let m: $m3 = a.linear.into();
                let t: $v3 = a.translation.into();
                <$aff>::from_mat3_translation(<$m3aff>::from(m).into(), <$v3aff>::from(t).into())
            }
        }
    };
}

glam_interop!(
    f32,
    glam::Vec3,
    glam::Vec4,
    glam::Mat3,
    glam::Mat4,
    glam::Quat,
    glam::Affine3A,
    glam::Mat3,
    glam::Vec3
);
glam_interop!(
    f64,
    glam::DVec3,
    glam::DVec4,
    glam::DMat3,
    glam::DMat4,
    glam::DQuat,
    glam::DAffine3,
    glam::DMat3,
    glam::DVec3
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::EulerConvention;

    #[test]
    fn round_trips_are_lossless_and_mean_the_same() {
        let q = Quat::from_euler(EulerConvention::INTRINSIC_ZYX, [0.3, -1.1, 2.0f64]);
        let g: glam::DQuat = q.into();
        assert_eq!(Quat::from(g), q);
        let v = Vec3::new(1.0, -2.0, 0.5);
        // The same rotation of the same vector, to rounding.
        let ours = q.rotate(v);
        let theirs = Vec3::from(g * glam::DVec3::from(v));
        assert!(ours.max_abs_diff(theirs) < 4e-15);
        let m = *q.to_rotation_matrix().as_mat3();
        let gm: glam::DMat3 = m.into();
        assert_eq!(Mat3::from(gm), m);
        assert!(Vec3::from(gm * glam::DVec3::from(v)).max_abs_diff(ours) < 4e-15);
        assert!(
            Vec3::from(glam::DMat3::from_quat(g) * glam::DVec3::from(v)).max_abs_diff(ours) < 4e-15
        );
        let a = Affine3::new(m * 2.0, Vec3::new(1.0, 2.0, 3.0));
        let ga: glam::DAffine3 = a.into();
        assert_eq!(Affine3::from(ga), a);
        assert!(
            Vec3::from(ga.transform_point3(v.into())).max_abs_diff(a.transform_point(v)) < 1e-14
        );
        let m4 = a.to_mat4();
        assert_eq!(Mat4::from(glam::DMat4::from(m4)), m4);
        let r = q.to_rotation_matrix();
        assert_eq!(RotationMatrix::try_from(glam::DMat3::from(r)), Ok(r));
        assert_eq!(
            RotationMatrix::try_from(glam::DMat3::from_diagonal(glam::DVec3::new(1.0, 1.0, -1.0))),
            Err(Error::Reflection)
        );
        // f32 too.
        let q32 = q.cast::<f32>();
        assert_eq!(Quat::from(glam::Quat::from(q32)), q32);
        let a32 = Affine3::new(m.cast::<f32>(), Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(Affine3::from(glam::Affine3A::from(a32)), a32);
        let v4 = Vec4::new(1.0f32, 2.0, 3.0, 4.0);
        assert_eq!(Vec4::from(glam::Vec4::from(v4)), v4);
    }
}
