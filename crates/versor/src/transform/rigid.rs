//! [`RigidTransform`]: a rotation followed by a translation, an element of SE(3).

use core::ops::Mul;

use crate::{Affine3, Error, Mat4, Quat, Real, RotationMatrix, Vec3};

/// A rigid (proper Euclidean) transform `p' = R p + t`: first the rotation `R` (a unit
/// quaternion), then the translation `t`. It preserves distances and handedness: an element of
/// SE(3).
///
/// As a 4x4 matrix it is `[R t; 0 1]` ([`to_mat4`](Self::to_mat4)); `a * b` is "first `b`, then
/// `a`", as for matrices, and a body pose is `world_from_body`: `p_world = world_from_body *
/// p_body`. Composition and inversion are exact up to rounding and keep the rotation a unit
/// quaternion (to a few ulps). The Lie-group operations (exp, log, plus, minus, adjoint, screw
/// interpolation) are in [`RigidTransform::exp`] and its neighbours.
///
/// ```
/// use versor::{Quat, RigidTransform, Vec3};
/// use core::f64::consts::FRAC_PI_2;
/// let a = RigidTransform::new(Quat::from_rotation_z(FRAC_PI_2), Vec3::new(1.0, 0.0, 0.0));
/// assert!(a.transform_point(Vec3::X).max_abs_diff(Vec3::new(1.0, 1.0, 0.0)) < 1e-15);
/// let back = a.inverse() * a;
/// assert!(back.max_abs_diff(&RigidTransform::IDENTITY) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RigidTransform<T> {
    /// The rotation `R`, a unit quaternion (applied first).
    pub rotation: Quat<T>,
    /// The translation `t` (applied after the rotation).
    pub translation: Vec3<T>,
}

impl<T: Real> RigidTransform<T> {
    /// The identity: no rotation, no translation.
    pub const IDENTITY: Self = Self::new(Quat::IDENTITY, Vec3::ZERO);

    /// A transform from a unit quaternion and a translation, as given (no normalisation; see
    /// [`try_new`](Self::try_new)).
    #[inline]
    pub const fn new(rotation: Quat<T>, translation: Vec3<T>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// A transform from any non-zero quaternion (normalised here) and a translation.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite input; [`Error::ZeroNorm`] for a zero
    /// quaternion.
    pub fn try_new(rotation: Quat<T>, translation: Vec3<T>) -> Result<Self, Error> {
        if !translation.is_finite() {
            return Err(Error::NonFinite);
        }
        Ok(Self::new(rotation.try_normalize()?, translation))
    }

    /// A pure translation.
    #[inline]
    pub const fn from_translation(t: Vec3<T>) -> Self {
        Self::new(Quat::IDENTITY, t)
    }

    /// A pure rotation about the origin.
    #[inline]
    pub const fn from_rotation(r: Quat<T>) -> Self {
        Self::new(r, Vec3::ZERO)
    }

    /// The rotation as a matrix.
    #[inline]
    pub fn rotation_matrix(&self) -> RotationMatrix<T> {
        self.rotation.to_rotation_matrix()
    }

    /// Transforms a point: `R p + t`.
    #[inline]
    pub fn transform_point(&self, p: Vec3<T>) -> Vec3<T> {
        self.rotation.rotate(p) + self.translation
    }

    /// Transforms a direction (no translation): `R d`.
    #[inline]
    pub fn transform_vector(&self, d: Vec3<T>) -> Vec3<T> {
        self.rotation.rotate(d)
    }

    /// The inverse `p = R^T (p' - t)`: rotation `R^-1`, translation `-R^-1 t`. Exact up to
    /// rounding (the rotation is conjugated, not divided), for a unit rotation.
    #[inline]
    pub fn inverse(&self) -> Self {
        let r = self.rotation.conjugate();
        Self::new(r, -r.rotate(self.translation))
    }

    /// The 4x4 homogeneous matrix `[R t; 0 1]`.
    #[inline]
    pub fn to_mat4(&self) -> Mat4<T> {
        Mat4::from_mat3_translation(self.rotation_matrix().to_mat3(), self.translation)
    }

    /// The affine transform with linear part `R` and translation `t`.
    #[inline]
    pub fn to_affine(&self) -> Affine3<T> {
        Affine3::new(self.rotation_matrix().to_mat3(), self.translation)
    }

    /// Reads an affine transform whose linear part is a rotation (checked with
    /// [`RotationMatrix::from_mat3`] and its default tolerance; the quaternion is Shepperd's,
    /// so it is unit even when the matrix is slightly off).
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotOrthonormal`] or [`Error::Reflection`] for a linear
    /// part that is not a rotation.
    pub fn from_affine(a: &Affine3<T>) -> Result<Self, Error> {
        if !a.translation.is_finite() {
            return Err(Error::NonFinite);
        }
        let r = RotationMatrix::from_mat3(a.linear)?;
        Ok(Self::new(r.to_quat(), a.translation))
    }

    /// Reads a 4x4 matrix `[R t; 0 1]`.
    ///
    /// # Errors
    /// [`Error::Projective`] if the bottom row is not exactly `[0, 0, 0, 1]`; otherwise as
    /// [`from_affine`](Self::from_affine).
    pub fn from_mat4(m: &Mat4<T>) -> Result<Self, Error> {
        Self::from_affine(&Affine3::from_mat4(m)?)
    }

    /// Whether every number is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.rotation.is_finite() && self.translation.is_finite()
    }

    /// The larger of the rotation difference (coefficients, up to the quaternion's sign, see
    /// [`Quat::rotation_diff`]) and the largest translation difference.
    #[inline]
    pub fn max_abs_diff(&self, o: &Self) -> T {
        self.rotation
            .rotation_diff(o.rotation)
            .max(self.translation.max_abs_diff(o.translation))
    }

    /// Converts each number to another precision.
    #[inline]
    pub fn cast<U: Real>(&self) -> RigidTransform<U> {
        RigidTransform::new(self.rotation.cast(), self.translation.cast())
    }
}

impl<T: Real> Mul for RigidTransform<T> {
    type Output = Self;
    /// Composition: first `o`, then `self`: `(R1, t1)(R2, t2) = (R1 R2, R1 t2 + t1)`.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.rotation * o.rotation,
            self.rotation.rotate(o.translation) + self.translation,
        )
    }
}

impl<T: Real> Mul<Vec3<T>> for RigidTransform<T> {
    type Output = Vec3<T>;
    /// Transforms a point: [`RigidTransform::transform_point`].
    #[inline]
    fn mul(self, p: Vec3<T>) -> Vec3<T> {
        self.transform_point(p)
    }
}

impl<T: Real> From<RigidTransform<T>> for Affine3<T> {
    #[inline]
    fn from(x: RigidTransform<T>) -> Self {
        x.to_affine()
    }
}

impl<T: Real> TryFrom<Affine3<T>> for RigidTransform<T> {
    type Error = Error;
    /// [`RigidTransform::from_affine`].
    #[inline]
    fn try_from(a: Affine3<T>) -> Result<Self, Error> {
        Self::from_affine(&a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Mat3;

    #[test]
    fn compose_and_matrix_agree() {
        let a = RigidTransform::new(
            Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0f64), 0.7).unwrap(),
            Vec3::new(0.5, -1.0, 2.0),
        );
        let b = RigidTransform::new(Quat::from_rotation_y(-1.2), Vec3::new(3.0, 0.0, 1.0));
        let p = Vec3::new(0.3, 0.2, -0.9);
        let m = a.to_mat4() * b.to_mat4();
        assert!((a * b).to_mat4().max_abs_diff(&m) < 1e-15);
        assert!(((a * b) * p).max_abs_diff(a * (b * p)) < 1e-15);
        assert!((a.inverse().transform_point(a.transform_point(p))).max_abs_diff(p) < 1e-15);
    }

    #[test]
    fn checked_conversions() {
        let a = RigidTransform::new(Quat::from_rotation_x(0.3f64), Vec3::new(1.0, 2.0, 3.0));
        let back = RigidTransform::from_mat4(&a.to_mat4()).unwrap();
        assert!(back.max_abs_diff(&a) < 4e-16, "{back:?}");
        let shear = Affine3::new(Mat3::from_scale(Vec3::new(1.0, 2.0, 1.0f64)), Vec3::ZERO);
        assert!(matches!(
            RigidTransform::from_affine(&shear),
            Err(Error::NotOrthonormal { .. })
        ));
        let mut p = a.to_mat4();
        p.cols[0].w = 0.5;
        assert_eq!(RigidTransform::from_mat4(&p), Err(Error::Projective));
        assert_eq!(
            RigidTransform::try_new(Quat::new(0.0, 0.0, 0.0, 0.0), Vec3::ZERO),
            Err(Error::ZeroNorm)
        );
    }
}
