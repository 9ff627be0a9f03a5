//! Conversions to and from [mint](https://docs.rs/mint) (feature `mint`), the interchange
//! types many graphics crates accept.
//!
//! | versor | mint |
//! | --- | --- |
//! | `Vec3<T>` | `Vector3<T>`, `Point3<T>` |
//! | `Vec4<T>` | `Vector4<T>` |
//! | `Quat<T>` | `Quaternion<T>` (`v` = vector part, `s` = scalar: the lecture's `(z, s)`) |
//! | `Mat3<T>`, `RotationMatrix<T>` | `ColumnMatrix3<T>` (and `RowMatrix3<T>`) |
//! | `Mat4<T>` | `ColumnMatrix4<T>` (and `RowMatrix4<T>`) |
//!
//! All are lossless copies. mint matrices into `RotationMatrix` go through `Mat3` and the
//! checked [`RotationMatrix::from_mat3`].

use crate::{Mat3, Mat4, Quat, Real, RotationMatrix, Vec3, Vec4};

impl<T: Real> From<mint::Vector3<T>> for Vec3<T> {
    #[inline]
    fn from(v: mint::Vector3<T>) -> Self {
        Vec3::new(v.x, v.y, v.z)
    }
}
impl<T: Real> From<Vec3<T>> for mint::Vector3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        mint::Vector3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}
impl<T: Real> From<mint::Point3<T>> for Vec3<T> {
    #[inline]
    fn from(v: mint::Point3<T>) -> Self {
        Vec3::new(v.x, v.y, v.z)
    }
}
impl<T: Real> From<Vec3<T>> for mint::Point3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        mint::Point3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}
impl<T: Real> From<mint::Vector4<T>> for Vec4<T> {
    #[inline]
    fn from(v: mint::Vector4<T>) -> Self {
        Vec4::new(v.x, v.y, v.z, v.w)
    }
}
impl<T: Real> From<Vec4<T>> for mint::Vector4<T> {
    #[inline]
    fn from(v: Vec4<T>) -> Self {
        mint::Vector4 {
            x: v.x,
            y: v.y,
            z: v.z,
            w: v.w,
        }
    }
}
impl<T: Real> From<mint::Quaternion<T>> for Quat<T> {
    #[inline]
    fn from(q: mint::Quaternion<T>) -> Self {
        Quat::from_parts(q.v.into(), q.s)
    }
}
impl<T: Real> From<Quat<T>> for mint::Quaternion<T> {
    #[inline]
    fn from(q: Quat<T>) -> Self {
        mint::Quaternion {
            v: q.vector().into(),
            s: q.w,
        }
    }
}
impl<T: Real> From<mint::ColumnMatrix3<T>> for Mat3<T> {
    #[inline]
    fn from(m: mint::ColumnMatrix3<T>) -> Self {
        Mat3::from_cols(m.x.into(), m.y.into(), m.z.into())
    }
}
impl<T: Real> From<Mat3<T>> for mint::ColumnMatrix3<T> {
    #[inline]
    fn from(m: Mat3<T>) -> Self {
        mint::ColumnMatrix3 {
            x: m.cols[0].into(),
            y: m.cols[1].into(),
            z: m.cols[2].into(),
        }
    }
}
impl<T: Real> From<mint::RowMatrix3<T>> for Mat3<T> {
    #[inline]
    fn from(m: mint::RowMatrix3<T>) -> Self {
        Mat3::from_rows(m.x.into(), m.y.into(), m.z.into())
    }
}
impl<T: Real> From<Mat3<T>> for mint::RowMatrix3<T> {
    #[inline]
    fn from(m: Mat3<T>) -> Self {
        mint::RowMatrix3 {
            x: m.row(0).into(),
            y: m.row(1).into(),
            z: m.row(2).into(),
        }
    }
}
impl<T: Real> From<RotationMatrix<T>> for mint::ColumnMatrix3<T> {
    #[inline]
    fn from(r: RotationMatrix<T>) -> Self {
        r.to_mat3().into()
    }
}
impl<T: Real> From<mint::ColumnMatrix4<T>> for Mat4<T> {
    #[inline]
    fn from(m: mint::ColumnMatrix4<T>) -> Self {
        Mat4::from_cols(m.x.into(), m.y.into(), m.z.into(), m.w.into())
    }
}
impl<T: Real> From<Mat4<T>> for mint::ColumnMatrix4<T> {
    #[inline]
    fn from(m: Mat4<T>) -> Self {
        mint::ColumnMatrix4 {
            x: m.cols[0].into(),
            y: m.cols[1].into(),
            z: m.cols[2].into(),
            w: m.cols[3].into(),
        }
    }
}
impl<T: Real> From<mint::RowMatrix4<T>> for Mat4<T> {
    #[inline]
    fn from(m: mint::RowMatrix4<T>) -> Self {
        Mat4::from_cols(m.x.into(), m.y.into(), m.z.into(), m.w.into()).transpose()
    }
}
impl<T: Real> From<Mat4<T>> for mint::RowMatrix4<T> {
    #[inline]
    fn from(m: Mat4<T>) -> Self {
        let t = m.transpose();
        mint::RowMatrix4 {
            x: t.cols[0].into(),
            y: t.cols[1].into(),
            z: t.cols[2].into(),
            w: t.cols[3].into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        let q = Quat::new(0.1, -0.2, 0.3, 0.9f64);
        let m: mint::Quaternion<f64> = q.into();
        assert_eq!((m.v.x, m.s), (0.1, 0.9));
        assert_eq!(Quat::from(m), q);
        let a = Mat3::from_rows_array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0f32]]);
        let c: mint::ColumnMatrix3<f32> = a.into();
        assert_eq!(c.x.y, 4.0); // column 0, row 1
        let r: mint::RowMatrix3<f32> = a.into();
        assert_eq!(r.x.y, 2.0); // row 0, column 1
        assert_eq!(Mat3::from(c), a);
        assert_eq!(Mat3::from(r), a);
        let m4 = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0f64));
        assert_eq!(Mat4::from(mint::ColumnMatrix4::from(m4)), m4);
        assert_eq!(Mat4::from(mint::RowMatrix4::from(m4)), m4);
        assert_eq!(mint::RowMatrix4::from(m4).x.w, 1.0);
        let v = Vec4::new(1.0, 2.0, 3.0, 4.0f32);
        assert_eq!(Vec4::from(mint::Vector4::from(v)), v);
        let p = Vec3::new(1.0, 2.0, 3.0f64);
        assert_eq!(Vec3::from(mint::Point3::from(p)), p);
    }
}
