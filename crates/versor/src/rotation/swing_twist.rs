//! The swing-twist decomposition of a rotation about an axis ([`Quat::swing_twist`]).

use crate::{Error, Quat, Real, Vec3};

impl<T: Real> Quat<T> {
    /// Splits the rotation into a twist about `axis` and a swing about an axis perpendicular to
    /// it: `self = swing * twist` (first the twist, then the swing).
    ///
    /// With `q = (v, w)` and the unit axis `n`, the twist is the projection of `q` onto the
    /// rotations about `n`, `twist = (n (v . n), w) / |(n (v . n), w)|`, and
    /// `swing = q twist*`; the swing's axis is perpendicular to `n` and its angle is the
    /// angle between `n` and `R n`. This is the decomposition of Dobrowolski 2015,
    /// "Swing-twist decomposition in Clifford algebra" (arXiv:1506.05481), and of Blender's
    /// `Quaternion.to_swing_twist`. The twist is canonical (`w >= 0`, angle in [0, pi]); the
    /// swing takes the sign of `self`, so `swing * twist` reproduces `self` coefficient for
    /// coefficient. The axis is normalised here; `self` should be a unit quaternion (it is
    /// normalised first).
    ///
    /// Singular case: when `self` is a half turn about an axis perpendicular to `n`
    /// (`v . n = 0` and `w = 0`), every twist works; the identity twist is returned, and the
    /// swing is `self`. Near that case the twist is ill-conditioned (it changes by a large
    /// angle for a small change of `self`), though `swing * twist` stays accurate.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`] for a non-finite or zero `self` or `axis`.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let q = Quat::from_rotation_x(0.3f64) * Quat::from_rotation_z(0.8);
    /// let (swing, twist) = q.swing_twist(Vec3::Z).unwrap();
    /// assert!(twist.eq_rotation(Quat::from_rotation_z(0.8), 1e-15));
    /// assert!(swing.eq_rotation(Quat::from_rotation_x(0.3), 1e-15));
    /// assert!((swing * twist).max_abs_diff(q) < 1e-15);
    /// ```
    pub fn swing_twist(self, axis: Vec3<T>) -> Result<(Self, Self), Error> {
        let n = axis.try_normalize()?;
        let q = self.try_normalize()?;
        let p = n * q.vector().dot(n);
        let twist = match Self::from_parts(p, q.w).try_normalize() {
            Ok(t) => t.canonical(),
            Err(_) => Self::IDENTITY,
        };
        Ok((q * twist.conjugate(), twist))
    }

    /// The signed twist angle of the rotation about `axis`, in (-pi, pi]: the angle of the twist
    /// of [`swing_twist`](Self::swing_twist), positive by the right-hand rule about `axis`.
    /// Computed as `2 atan2(v . n, w)` of the canonical `self`, accurate to an ulp; 0 in the
    /// singular case (a half turn about a perpendicular axis).
    ///
    /// # Errors
    /// As [`swing_twist`](Self::swing_twist).
    pub fn twist_angle(self, axis: Vec3<T>) -> Result<T, Error> {
        let n = axis.try_normalize()?;
        let q = self.try_normalize()?;
        let (mut a, mut w) = (q.vector().dot(n), q.w);
        if w < T::ZERO || (w == T::ZERO && a < T::ZERO) {
            a = -a;
            w = -w;
        }
        if a == T::ZERO && w == T::ZERO {
            return Ok(T::ZERO);
        }
        Ok(T::TWO * a.atan2(w))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn singular_half_turn() {
        let q = Quat::from_rotation_x(core::f64::consts::PI);
        let (swing, twist) = q.swing_twist(Vec3::Z).unwrap();
        assert_eq!(twist, Quat::IDENTITY);
        assert!(swing.max_abs_diff(q) < 1e-16);
        assert_eq!(q.twist_angle(Vec3::Z).unwrap(), 0.0);
        assert_eq!(q.swing_twist(Vec3::ZERO), Err(Error::ZeroNorm));
    }

    #[test]
    fn twist_angle_sign_and_range() {
        let q = Quat::from_rotation_z(-2.5f64);
        assert!((q.twist_angle(Vec3::Z).unwrap() + 2.5).abs() < 1e-15);
        assert!((q.twist_angle(-Vec3::Z).unwrap() - 2.5).abs() < 1e-15);
        assert!(
            (Quat::from_rotation_z(3.5f64).twist_angle(Vec3::Z).unwrap()
                - (3.5 - 2.0 * core::f64::consts::PI))
                .abs()
                < 1e-15
        );
    }
}
