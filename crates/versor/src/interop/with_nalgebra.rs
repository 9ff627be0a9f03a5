//! Conversions to and from [nalgebra](https://docs.rs/nalgebra) (feature `nalgebra`).
//!
//! nalgebra uses the same conventions as versor (column vectors, column-major storage,
//! Hamilton quaternions), so each conversion copies the numbers and means the same rotation.
//! Mind one difference of spelling: `nalgebra::Quaternion::new(w, i, j, k)` takes the scalar
//! *first*; these conversions place it correctly.
//!
//! | versor | nalgebra |
//! | --- | --- |
//! | `Vec3<T>` / `Vec4<T>` | `Vector3<T>` / `Vector4<T>` (and `Point3<T>` from and to `Vec3<T>`) |
//! | `Mat3<T>` / `Mat4<T>` | `Matrix3<T>` / `Matrix4<T>` |
//! | `Quat<T>` | `Quaternion<T>`; from `UnitQuaternion<T>`, and `TryFrom` into it (normalised, checked) |
//! | `RotationMatrix<T>` | `Rotation3<T>` (both ways: both are rotations) |
//! | `Affine3<T>` | `Affine3<T>` (`Transform<T, TAffine, 3>`) |

use nalgebra as na;

use crate::{Affine3, Error, Mat3, Mat4, Quat, Real, RotationMatrix, Vec3, Vec4};

impl<T: Real + na::Scalar> From<na::Vector3<T>> for Vec3<T> {
    #[inline]
    fn from(v: na::Vector3<T>) -> Self {
        Vec3::new(v.x, v.y, v.z)
    }
}

impl<T: Real + na::Scalar> From<Vec3<T>> for na::Vector3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        na::Vector3::new(v.x, v.y, v.z)
    }
}

impl<T: Real + na::Scalar> From<na::Point3<T>> for Vec3<T> {
    #[inline]
    fn from(p: na::Point3<T>) -> Self {
        Vec3::new(p.x, p.y, p.z)
    }
}

impl<T: Real + na::Scalar> From<Vec3<T>> for na::Point3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        na::Point3::new(v.x, v.y, v.z)
    }
}

impl<T: Real + na::Scalar> From<na::Vector4<T>> for Vec4<T> {
    #[inline]
    fn from(v: na::Vector4<T>) -> Self {
        Vec4::new(v.x, v.y, v.z, v.w)
    }
}

impl<T: Real + na::Scalar> From<Vec4<T>> for na::Vector4<T> {
    #[inline]
    fn from(v: Vec4<T>) -> Self {
        na::Vector4::new(v.x, v.y, v.z, v.w)
    }
}

impl<T: Real + na::Scalar> From<na::Matrix3<T>> for Mat3<T> {
    #[inline]
    fn from(m: na::Matrix3<T>) -> Self {
        Mat3::from_cols(
            m.column(0).into_owned().into(),
            m.column(1).into_owned().into(),
            m.column(2).into_owned().into(),
        )
    }
}

impl<T: Real + na::Scalar> From<Mat3<T>> for na::Matrix3<T> {
    #[inline]
    fn from(m: Mat3<T>) -> Self {
        na::Matrix3::from_columns(&[m.cols[0].into(), m.cols[1].into(), m.cols[2].into()])
    }
}

impl<T: Real + na::Scalar> From<na::Matrix4<T>> for Mat4<T> {
    #[inline]
    fn from(m: na::Matrix4<T>) -> Self {
        Mat4::from_cols(
            m.column(0).into_owned().into(),
            m.column(1).into_owned().into(),
            m.column(2).into_owned().into(),
            m.column(3).into_owned().into(),
        )
    }
}

impl<T: Real + na::Scalar> From<Mat4<T>> for na::Matrix4<T> {
    #[inline]
    fn from(m: Mat4<T>) -> Self {
        na::Matrix4::from_columns(&[
            m.cols[0].into(),
            m.cols[1].into(),
            m.cols[2].into(),
            m.cols[3].into(),
        ])
    }
}

impl<T: Real + na::Scalar> From<na::Quaternion<T>> for Quat<T> {
    #[inline]
    fn from(q: na::Quaternion<T>) -> Self {
        // nalgebra stores [i, j, k, w] in `coords`.
        let c = q.coords;
        Quat::new(c.x, c.y, c.z, c.w)
    }
}

impl<T: Real + na::Scalar> From<Quat<T>> for na::Quaternion<T> {
    #[inline]
    fn from(q: Quat<T>) -> Self {
        na::Quaternion::new(q.w, q.x, q.y, q.z)
    }
}

impl<T: Real + na::RealField> From<na::UnitQuaternion<T>> for Quat<T> {
    #[inline]
    fn from(q: na::UnitQuaternion<T>) -> Self {
        q.into_inner().into()
    }
}

impl<T: Real + na::RealField> TryFrom<Quat<T>> for na::UnitQuaternion<T> {
    type Error = Error;
    /// Normalises (as [`Quat::try_normalize`]) and wraps.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`].
    #[inline]
    fn try_from(q: Quat<T>) -> Result<Self, Error> {
        Ok(na::UnitQuaternion::new_unchecked(q.try_normalize()?.into()))
    }
}

impl<T: Real + na::RealField> From<na::Rotation3<T>> for RotationMatrix<T> {
    #[inline]
    fn from(r: na::Rotation3<T>) -> Self {
        RotationMatrix::from_orthonormal_unchecked(r.into_inner().into())
    }
}

impl<T: Real + na::RealField> From<RotationMatrix<T>> for na::Rotation3<T> {
    #[inline]
    fn from(r: RotationMatrix<T>) -> Self {
        na::Rotation3::from_matrix_unchecked(r.to_mat3().into())
    }
}

impl<T: Real + na::RealField> From<na::Affine3<T>> for Affine3<T> {
    #[inline]
    fn from(a: na::Affine3<T>) -> Self {
        let m: Mat4<T> = a.into_inner().into();
        Affine3::new(m.linear(), m.translation())
    }
}

impl<T: Real + na::RealField> From<Affine3<T>> for na::Affine3<T> {
    #[inline]
    fn from(a: Affine3<T>) -> Self {
        na::Affine3::from_matrix_unchecked(a.to_mat4().into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::EulerConvention;

    #[test]
    fn round_trips_are_lossless_and_mean_the_same() {
        let q = Quat::from_euler(EulerConvention::INTRINSIC_ZYX, [0.3, -1.1, 2.0f64]);
        let n: na::Quaternion<f64> = q.into();
        assert_eq!(n.scalar(), q.w); // the scalar is placed as nalgebra expects
        assert_eq!(Quat::from(n), q);
        let u = na::UnitQuaternion::try_from(q).unwrap();
        let v = Vec3::new(1.0, -2.0, 0.5);
        let theirs: Vec3<f64> = (u * na::Vector3::from(v)).into();
        assert!(q.rotate(v).max_abs_diff(theirs) < 4e-15);
        assert!(Quat::from(u).eq_rotation(q, 4e-16));
        let r = q.to_rotation_matrix();
        let nr: na::Rotation3<f64> = r.into();
        assert_eq!(RotationMatrix::from(nr), r);
        let theirs: Vec3<f64> = (nr * na::Point3::from(v)).into();
        assert!(r.rotate(v).max_abs_diff(theirs) < 4e-15);
        // nalgebra's own conversion from the quaternion agrees with ours.
        assert!(RotationMatrix::from(u.to_rotation_matrix()).max_abs_diff(&r) < 4e-16);
        let a = Affine3::new(r.to_mat3() * 2.0, Vec3::new(1.0, 2.0, 3.0));
        let na_a: na::Affine3<f64> = a.into();
        assert_eq!(Affine3::from(na_a), a);
        let p: Vec3<f64> = (na_a * na::Point3::from(v)).into();
        assert!(p.max_abs_diff(a.transform_point(v)) < 4e-15);
        let m4 = a.to_mat4();
        assert_eq!(Mat4::from(na::Matrix4::from(m4)), m4);
        assert_eq!(na::Matrix4::from(m4)[(0, 3)], 1.0); // translation in the last column
        assert_eq!(
            na::UnitQuaternion::try_from(Quat::new(0.0, 0.0, 0.0, 0.0f32)),
            Err(Error::ZeroNorm)
        );
        let v4 = Vec4::new(1.0f32, 2.0, 3.0, 4.0);
        assert_eq!(Vec4::from(na::Vector4::from(v4)), v4);
    }
}
