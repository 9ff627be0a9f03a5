//! [`DualQuat`]: unit dual quaternions for rigid transforms, and their screw interpolation
//! (ScLERP).

use core::ops::{Mul, Neg};

use crate::{Error, Quat, Real, RigidTransform, Vec3};

/// A dual quaternion `q = r + eps d` (`eps^2 = 0`) with real part `r` and dual part `d`.
///
/// A *unit* dual quaternion (`|r| = 1`, `r . d = 0`) represents the rigid transform "rotate by
/// `r`, then translate by `t`" as `r + eps (t r) / 2`, with `t` taken as the pure quaternion
/// `(t, 0)` and Hamilton products (Clifford 1873; Kavan, Collins, Zara & O'Sullivan 2008,
/// "Geometric skinning with approximate dual quaternion blending", ACM Trans. Graph. 27(4)).
/// Products compose like the transforms, `a * b` is "first `b`, then `a`", and `q` and `-q`
/// are the same transform (the double cover, as for quaternions).
///
/// ```
/// use versor::{DualQuat, Quat, RigidTransform, Vec3};
/// let x = RigidTransform::new(Quat::from_rotation_z(0.5), Vec3::new(1.0, 2.0, 3.0));
/// let q = DualQuat::from_rigid(&x);
/// let p = Vec3::new(0.3, -0.2, 0.7);
/// assert!(q.transform_point(p).max_abs_diff(x.transform_point(p)) < 1e-15);
/// assert!(q.to_rigid().max_abs_diff(&x) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DualQuat<T> {
    /// The real part `r`: the rotation.
    pub real: Quat<T>,
    /// The dual part `d = t r / 2`: the translation, mixed with the rotation.
    pub dual: Quat<T>,
}

impl<T: Real> DualQuat<T> {
    /// The identity `1 + eps 0`.
    pub const IDENTITY: Self = Self::new(
        Quat::IDENTITY,
        Quat::new(T::ZERO, T::ZERO, T::ZERO, T::ZERO),
    );

    /// A dual quaternion from its parts, as given.
    #[inline]
    pub const fn new(real: Quat<T>, dual: Quat<T>) -> Self {
        Self { real, dual }
    }

    /// The unit dual quaternion of "rotate by the unit quaternion `r`, then translate by `t`":
    /// `r + eps (t r) / 2` (Kavan et al. 2008, sec. 2). `r` is used as given (not normalised);
    /// the dual part is within a few ulps of `|t| / 2` per coefficient.
    #[inline]
    pub fn from_rotation_translation(r: Quat<T>, t: Vec3<T>) -> Self {
        Self::new(r, Quat::from_vector(t) * r * T::HALF)
    }

    /// The unit dual quaternion of a rigid transform, as
    /// [`from_rotation_translation`](Self::from_rotation_translation).
    #[inline]
    pub fn from_rigid(x: &RigidTransform<T>) -> Self {
        Self::from_rotation_translation(x.rotation, x.translation)
    }

    /// The rigid transform of a unit dual quaternion: rotation `r` (as stored, not
    /// renormalised), translation `t = 2 d r*` (vector part, see
    /// [`translation`](Self::translation)).
    #[inline]
    pub fn to_rigid(&self) -> RigidTransform<T> {
        RigidTransform::new(self.real, self.translation())
    }

    /// The rotation (the real part).
    #[inline]
    pub fn rotation(&self) -> Quat<T> {
        self.real
    }

    /// The translation `t = 2 d r*` (vector part; its scalar part is `-2 r . d`, zero for a
    /// unit dual quaternion).
    #[inline]
    pub fn translation(&self) -> Vec3<T> {
        (self.dual * self.real.conjugate()).vector() * T::TWO
    }

    /// The quaternion conjugate of both parts, `r* + eps d*`: for a unit dual quaternion, the
    /// inverse transform.
    #[inline]
    pub fn conjugate(&self) -> Self {
        Self::new(self.real.conjugate(), self.dual.conjugate())
    }

    /// Transforms a point: `r p r* + t`, with `t` from [`translation`](Self::translation); for
    /// a unit dual quaternion within a few ulps of [`RigidTransform::transform_point`].
    #[inline]
    pub fn transform_point(&self, p: Vec3<T>) -> Vec3<T> {
        self.real.rotate(p) + self.translation()
    }

    /// The nearest unit dual quaternion: both parts divided by `|r|`, then the component of `d`
    /// along `r` removed, so that `|r| = 1` and `r . d = 0` (to rounding). The transform it
    /// represents is unchanged for an input that was unit up to rounding.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite coefficient; [`Error::ZeroNorm`] if the real
    /// part is zero (no rotation).
    pub fn try_normalize(&self) -> Result<Self, Error> {
        if !self.dual.is_finite() {
            return Err(Error::NonFinite);
        }
        let n = self.real.length();
        let r = self.real.try_normalize()?;
        let d = self.dual * (T::ONE / n);
        Ok(Self::new(r, d - r * r.dot(d)))
    }

    /// Whether every coefficient is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.real.is_finite() && self.dual.is_finite()
    }

    /// Screw linear interpolation (ScLERP, Kavan et al. 2008, sec. 3):
    /// `sclerp(a, b; s) = a (a* b)^s`, which moves from `a` (at `s = 0`) to `b` (at `s = 1`) at
    /// constant speed along the screw between them.
    ///
    /// The power `(a* b)^s` is the one-parameter subgroup through `a* b`, computed as
    /// `Exp(s Log(a* b))` with the SE(3) exponential and logarithm ([`RigidTransform::exp`],
    /// [`RigidTransform::log`]), whose small-angle series keep it accurate and NaN-free at every
    /// angle: identical inputs return `a` for every `s`, nearly identical ones interpolate
    /// the tiny motion accurately, and pure translations move in a straight line. `b` and `-b`
    /// give the same path: the relative rotation always takes the short way (at most half a
    /// turn), like [`Quat::slerp`]. `s = 0` returns `a` exactly. Inputs should be unit; the
    /// result is unit to a few ulps. Non-finite input gives NaN (see
    /// [`try_sclerp`](Self::try_sclerp)).
    ///
    /// ```
    /// use versor::{DualQuat, Quat, Vec3};
    /// let a = DualQuat::IDENTITY;
    /// let b = DualQuat::from_rotation_translation(Quat::from_rotation_z(1.0), Vec3::new(0.0, 0.0, 2.0));
    /// let mid = a.sclerp(&b, 0.5);
    /// assert!(mid.rotation().eq_rotation(Quat::from_rotation_z(0.5), 1e-15));
    /// assert!(mid.translation().max_abs_diff(Vec3::new(0.0, 0.0, 1.0)) < 1e-15);
    /// assert_eq!(a.sclerp(&a, 0.3), a);
    /// ```
    pub fn sclerp(&self, other: &Self, s: T) -> Self {
        if s == T::ZERO {
            return *self;
        }
        let rel = (self.conjugate() * *other).to_rigid();
        let step = RigidTransform::exp(rel.log() * s);
        let out = *self * Self::from_rigid(&step);
        // Keep the sheet of `self` (the log made the relative rotation canonical).
        Self::new(out.real.normalize(), out.dual)
    }

    /// [`sclerp`](Self::sclerp) that reports bad input instead of returning NaN. Both inputs
    /// are normalised first ([`try_normalize`](Self::try_normalize)).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if `s` or a coefficient is NaN or infinite; [`Error::ZeroNorm`] if a
    /// real part is zero.
    pub fn try_sclerp(&self, other: &Self, s: T) -> Result<Self, Error> {
        if !s.is_finite() {
            return Err(Error::NonFinite);
        }
        let a = self.try_normalize()?;
        let b = other.try_normalize()?;
        Ok(a.sclerp(&b, s))
    }
}

impl<T: Real> Mul for DualQuat<T> {
    type Output = Self;
    /// The dual quaternion product `(r1 + eps d1)(r2 + eps d2) = r1 r2 + eps (r1 d2 + d1 r2)`:
    /// first `o`, then `self`.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(self.real * o.real, self.real * o.dual + self.dual * o.real)
    }
}

impl<T: Real> Neg for DualQuat<T> {
    type Output = Self;
    /// `-q`: the same transform, the other sheet of the double cover.
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.real, -self.dual)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_is_composition() {
        let a = RigidTransform::new(Quat::from_rotation_x(0.7f64), Vec3::new(1.0, 0.0, -2.0));
        let b = RigidTransform::new(Quat::from_rotation_y(-0.4), Vec3::new(0.5, 3.0, 0.0));
        let q = DualQuat::from_rigid(&a) * DualQuat::from_rigid(&b);
        assert!(q.to_rigid().max_abs_diff(&(a * b)) < 1e-15);
        let id = DualQuat::from_rigid(&a) * DualQuat::from_rigid(&a).conjugate();
        assert!(id.real.max_abs_diff(Quat::IDENTITY) < 1e-15);
        assert!(id.translation().max_abs_element() < 1e-15);
    }

    #[test]
    fn sclerp_degenerate_inputs_are_nan_free() {
        let a = DualQuat::from_rotation_translation(
            Quat::from_rotation_z(0.3f64),
            Vec3::new(1.0, 2.0, 3.0),
        );
        for s in [0.0, 0.25, 0.5, 1.0, 2.0] {
            let q = a.sclerp(&a, s);
            assert!(q.is_finite());
            assert!(q.to_rigid().max_abs_diff(&a.to_rigid()) < 1e-15, "{s}");
            assert!(a.sclerp(&-a, s).to_rigid().max_abs_diff(&a.to_rigid()) < 1e-15);
        }
        assert_eq!(a.try_sclerp(&a, f64::NAN), Err(Error::NonFinite));
    }
}
