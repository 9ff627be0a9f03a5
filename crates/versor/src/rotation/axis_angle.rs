//! [`AxisAngle`]: a unit axis and an angle in [0, pi].

use crate::kernels::trig::{self, Precision};
use crate::{Error, Quat, Real, RotationMatrix, Vec3};

/// A rotation by `angle` radians about the unit vector `axis` (right-hand rule), kept in the
/// canonical range `angle` in [0, pi].
///
/// Construction normalises the axis and maps any angle into [0, pi] by wrapping it into
/// [-pi, pi] and, if negative, flipping the axis. At angle 0 the axis carries no information;
/// conversions then return the x axis `(1, 0, 0)`. At angle pi, `axis` and `-axis` are the same
/// rotation; conversions return the axis of the canonical quaternion (first non-zero component
/// positive).
///
/// ```
/// use versor::{AxisAngle, Vec3};
/// let a = AxisAngle::new(Vec3::new(0.0, 0.0, 2.0), -1.0).unwrap();
/// assert_eq!(a.axis(), Vec3::new(0.0, 0.0, -1.0));
/// assert_eq!(a.angle(), 1.0);
/// assert!(AxisAngle::new(Vec3::ZERO, 0.5).is_err());
/// assert_eq!(AxisAngle::new(Vec3::ZERO, 0.0).unwrap().axis(), Vec3::X);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle<T> {
    axis: Vec3<T>,
    angle: T,
}

impl<T: Real> Default for AxisAngle<T> {
    /// The identity: angle 0 about x.
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> AxisAngle<T> {
    /// The identity: angle 0 about the x axis.
    pub const IDENTITY: Self = Self {
        axis: Vec3::X,
        angle: T::ZERO,
    };

    /// A rotation by `angle` radians about `axis` (normalised here, unless its squared length
    /// is already within `4 eps` of one: then it is kept as given, so that rebuilding an
    /// axis-angle from its own axis and angle gives it back exactly).
    ///
    /// The angle is wrapped into [-pi, pi] (exact for |angle| <= 2 pi, else up to the rounding
    /// of `2 pi`), and a negative angle flips the axis, so the stored angle is in [0, pi].
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN or infinite input; [`Error::ZeroAxis`] if `axis` is zero
    /// and `angle` is not. A zero axis with zero angle is the identity (axis x).
    pub fn new(axis: Vec3<T>, angle: T) -> Result<Self, Error> {
        if !axis.is_finite() || !angle.is_finite() {
            return Err(Error::NonFinite);
        }
        // An axis unit to within rounding is kept as given, so that a stored axis (itself
        // normalised to within a few ulps) comes back unchanged: `new(a.axis(), a.angle())`
        // is `a`, and serde round trips are exact (found by the serde_json fuzzer).
        let unit = (axis.length_squared() - T::ONE).abs() <= T::from_f64(4.0) * T::EPSILON;
        let axis = match axis.try_normalize() {
            Ok(_) if unit => axis,
            Ok(a) => a,
            Err(_) if angle == T::ZERO => return Ok(Self::IDENTITY),
            Err(_) => return Err(Error::ZeroAxis),
        };
        let a = angle.wrap_angle();
        Ok(if a < T::ZERO {
            Self {
                axis: -axis,
                angle: -a,
            }
        } else {
            Self { axis, angle: a }
        })
    }

    /// The unit axis.
    #[inline]
    pub const fn axis(&self) -> Vec3<T> {
        self.axis
    }

    /// The angle in [0, pi], radians.
    #[inline]
    pub const fn angle(&self) -> T {
        self.angle
    }

    /// The lecture's `(r sin(theta/2), cos(theta/2))`.
    #[inline]
    pub fn to_quat(&self) -> Quat<T> {
        let (s, c) = (self.angle * T::HALF).sin_cos();
        Quat::from_parts(self.axis * s, c)
    }

    /// The axis and angle of the unit quaternion `q / |q|`.
    ///
    /// With the canonical `q` (`w >= 0`): `angle = 2 atan2(|z|, w)` (accurate everywhere,
    /// including near pi; versor's `atan2` kernel from `kernels/trig`, evaluated in `f64` and
    /// rounded once) and `axis = z / |z|`. The identity gives axis x, angle 0. A zero or
    /// non-finite quaternion gives a NaN axis and angle (use [`Quat::try_normalize`] first to
    /// get an error instead).
    pub fn from_quat(q: Quat<T>) -> Self {
        let q = q.normalize().canonical();
        let v = q.vector();
        match v.try_normalize() {
            Ok(axis) => Self {
                axis,
                angle: T::from_f64(
                    2.0 * trig::atan2_nonnegative(
                        v.length().to_f64(),
                        q.w.to_f64(),
                        Precision::for_epsilon(T::EPSILON.to_f64()),
                    ),
                ),
            },
            Err(Error::ZeroNorm) => Self::IDENTITY,
            Err(_) => Self {
                axis: Vec3::splat(T::NAN),
                angle: T::NAN,
            },
        }
    }

    /// The rotation matrix, via [`to_quat`](Self::to_quat) (each element within a few ulps).
    ///
    /// See also [`RotationVector::to_matrix_rodrigues`](crate::RotationVector::to_matrix_rodrigues)
    /// for the lecture's Rodrigues matrix formula.
    #[inline]
    pub fn to_rotation_matrix(&self) -> RotationMatrix<T> {
        self.to_quat().to_rotation_matrix()
    }

    /// The axis and angle of a rotation matrix (via Shepperd's quaternion).
    #[inline]
    pub fn from_rotation_matrix(r: &RotationMatrix<T>) -> Self {
        Self::from_quat(r.to_quat())
    }
}

impl<T: Real> Quat<T> {
    /// The axis and angle of this rotation; see [`AxisAngle::from_quat`].
    #[inline]
    pub fn to_axis_angle(self) -> AxisAngle<T> {
        AxisAngle::from_quat(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Found by the `serde_json` fuzzer: decoding `{"axis": {"x": -0.0, "y": -0.4472135954999579,
    /// "z": -0.8944271909999159}, ..}` normalised the axis again, which moved it by an ulp, so
    /// a second round trip changed the value. Rebuilding from a stored axis is now exact.
    #[test]
    fn regression_fuzz_rebuilding_from_the_stored_axis_is_exact() {
        let axis = Vec3::new(-0.0, -0.4472135954999579, -0.8944271909999159f64);
        let a = AxisAngle::new(axis, 2.2831853071795862).unwrap();
        assert_eq!(a.axis(), axis);
        assert_eq!(AxisAngle::new(a.axis(), a.angle()).unwrap(), a);
        for v in [
            Vec3::new(1.0, 2.0, 3.0f64),
            Vec3::new(-1e-200, 3e-201, 7e-200),
            Vec3::new(0.3, 0.4, 1e5),
        ] {
            let a = AxisAngle::new(v, 1.0).unwrap();
            assert!((a.axis().length() - 1.0).abs() < 4.0 * f64::EPSILON);
            assert_eq!(AxisAngle::new(a.axis(), a.angle()).unwrap(), a, "{v:?}");
        }
    }

    #[test]
    fn angle_is_canonicalised() {
        let a = AxisAngle::new(Vec3::X, 3.0 * core::f64::consts::FRAC_PI_2).unwrap();
        assert_eq!(a.axis(), -Vec3::X);
        assert!((a.angle() - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(
            AxisAngle::new(Vec3::new(f64::NAN, 0.0, 0.0), 1.0),
            Err(Error::NonFinite)
        );
        assert_eq!(
            AxisAngle::new(Vec3::X, f32::INFINITY),
            Err(Error::NonFinite)
        );
    }

    #[test]
    fn from_quat_identity_and_half_turn() {
        assert_eq!(
            AxisAngle::from_quat(Quat::<f64>::IDENTITY),
            AxisAngle::IDENTITY
        );
        let h = AxisAngle::from_quat(Quat::new(0.0, -1.0, 0.0, 0.0f64));
        assert_eq!(h.axis(), Vec3::Y);
        assert_eq!(h.angle(), core::f64::consts::PI);
        let nan = AxisAngle::from_quat(Quat::new(0.0, 0.0, 0.0, 0.0f64));
        assert!(nan.angle().is_nan());
    }
}
