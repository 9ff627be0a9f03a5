//! The Lie group SE(3) of rigid transforms: [`Twist`] (its tangent vectors), and on
//! [`RigidTransform`] the exponential and logarithm, plus and minus, the adjoint and screw
//! interpolation.
//!
//! Sola, Deray & Atchuthan 2018, "A micro Lie theory for state estimation in robotics",
//! arXiv:1812.01537v4, appendix D; right (local) plus and minus as for SO(3).

use core::ops::{Add, Mul, Neg, Sub};

use crate::{Mat3, Mat4, Real, RigidTransform, RotationVector, Vec3};

/// A tangent vector of SE(3) (a twist, or exponential coordinates of a rigid motion):
/// `tau = (rho, theta)`, linear part first, as in Sola et al. 2018 (arXiv:1812.01537v4,
/// eq. 169) and manif.
///
/// `theta` is a rotation vector (axis times angle, radians). `rho` is *not* the translation of
/// `Exp(tau)` unless `theta = 0`: the translation is `V(theta) rho`
/// ([`RigidTransform::exp`]). The motion `t -> Exp(t tau)` is a screw: a rotation about a
/// fixed line at constant speed combined with a proportional slide along it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Twist<T> {
    /// The linear part `rho`.
    pub linear: Vec3<T>,
    /// The angular part `theta` (a rotation vector).
    pub angular: Vec3<T>,
}

impl<T: Real> Twist<T> {
    /// The zero twist (its exponential is the identity).
    pub const ZERO: Self = Self::new(Vec3::ZERO, Vec3::ZERO);

    /// A twist from its linear part `rho` and angular part `theta`.
    #[inline]
    pub const fn new(linear: Vec3<T>, angular: Vec3<T>) -> Self {
        Self { linear, angular }
    }

    /// `[rho_x, rho_y, rho_z, theta_x, theta_y, theta_z]`, the order of Sola et al. and manif.
    #[inline]
    pub fn to_array(self) -> [T; 6] {
        let (l, a) = (self.linear, self.angular);
        [l.x, l.y, l.z, a.x, a.y, a.z]
    }

    /// The twist of `[rho, theta]` (as [`to_array`](Self::to_array)).
    #[inline]
    pub fn from_array(v: [T; 6]) -> Self {
        Self::new(Vec3::new(v[0], v[1], v[2]), Vec3::new(v[3], v[4], v[5]))
    }

    /// The hat operator of se(3) (Sola et al. eq. 169): the 4x4 matrix `[[theta]x rho; 0 0]`.
    #[inline]
    pub fn hat(self) -> Mat4<T> {
        let mut m = Mat4::from_mat3_translation(Mat3::skew(self.angular), self.linear);
        m.cols[3].w = T::ZERO;
        m
    }

    /// The vee operator, inverse of [`hat`](Self::hat): `rho` from the last column, `theta`
    /// from the skew part of the top-left block (see [`RotationVector::vee`]). The bottom row
    /// is ignored.
    #[inline]
    pub fn vee(m: &Mat4<T>) -> Self {
        Self::new(m.translation(), RotationVector::vee(&m.linear()).r)
    }

    /// Whether every number is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.linear.is_finite() && self.angular.is_finite()
    }

    /// The largest coordinate difference `max_i |self_i - o_i|` over the six coordinates.
    #[inline]
    pub fn max_abs_diff(self, o: Self) -> T {
        self.linear
            .max_abs_diff(o.linear)
            .max(self.angular.max_abs_diff(o.angular))
    }
}

impl<T: Real> Add for Twist<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.linear + o.linear, self.angular + o.angular)
    }
}

impl<T: Real> Sub for Twist<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.linear - o.linear, self.angular - o.angular)
    }
}

impl<T: Real> Neg for Twist<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.linear, -self.angular)
    }
}

impl<T: Real> Mul<T> for Twist<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.linear * s, self.angular * s)
    }
}

impl<T: Real> RigidTransform<T> {
    /// The exponential map of SE(3) (Sola et al. 2018, arXiv:1812.01537v4, eqs. 172-174):
    ///
    /// ```text
    /// Exp(rho, theta) = [ Exp(theta)   V(theta) rho ]     V(theta) = Jl(theta)
    ///                   [ 0            1            ]       = I + (1 - cos t)/t^2 [theta]x
    ///                                                           + (t - sin t)/t^3 [theta]x^2
    /// ```
    ///
    /// with `t = |theta|` and `V` the left Jacobian of SO(3)
    /// ([`RotationVector::left_jacobian`], whose small-angle series make this accurate to a few
    /// ulps for every `theta`, including 0, where `Exp(rho, 0)` is the translation `rho`).
    /// Non-finite input gives NaN.
    ///
    /// ```
    /// use versor::{RigidTransform, Twist, Vec3};
    /// use core::f64::consts::PI;
    /// // Half a turn about z while moving 1 along z: a screw.
    /// let x = RigidTransform::exp(Twist::new(Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, PI)));
    /// assert!(x.translation.max_abs_diff(Vec3::new(0.0, 0.0, 1.0)) < 1e-15);
    /// assert!(x.log().max_abs_diff(Twist::new(Vec3::Z, Vec3::Z * PI)) < 1e-15);
    /// ```
    pub fn exp(tau: Twist<T>) -> Self {
        let theta = RotationVector::new(tau.angular);
        Self::new(theta.to_quat(), theta.left_jacobian() * tau.linear)
    }

    /// The logarithm map of SE(3) (Sola et al. eq. 173): `theta = Log(R)` (`|theta| <= pi`, see
    /// [`Quat::log`](crate::Quat::log)) and `rho = V(theta)^-1 t = Jl^-1(theta) t`
    /// ([`RotationVector::left_jacobian_inverse`], with its series below 1 radian).
    ///
    /// Accurate to a few ulps (relative to `|t|`) everywhere in the ball `|theta| <= pi`. At
    /// exactly a half turn the rotation has two logarithms; the one of [`Quat::log`](crate::Quat::log) is used.
    /// The rotation should be a unit quaternion; a zero or non-finite one gives NaN (as
    /// [`Quat::log`](crate::Quat::log)).
    pub fn log(&self) -> Twist<T> {
        let theta = RotationVector::new(self.rotation.log());
        Twist::new(theta.left_jacobian_inverse() * self.translation, theta.r)
    }

    /// Right plus (Sola et al. eq. 25): `self (+) tau = self Exp(tau)`, a perturbation in the
    /// local (body) frame. The rotation is renormalised, so repeated updates do not drift from
    /// unit length. Precision: that of [`exp`](Self::exp) and one composition; every finite
    /// `tau` is valid (its rotation may exceed half a turn); non-finite input gives NaN.
    #[inline]
    pub fn plus(&self, tau: Twist<T>) -> Self {
        let x = *self * Self::exp(tau);
        Self::new(x.rotation.normalize(), x.translation)
    }

    /// Right minus (Sola et al. eq. 26): `self (-) other = Log(other^-1 self)`, the local twist
    /// taking `other` to `self` (`other.plus(self.minus(other))` is `self`), with an angular
    /// part of length at most pi. At a relative half turn the angular part's sign is chosen by
    /// [`Quat::log`](crate::Quat::log). Precision: that of [`log`](Self::log) and one
    /// composition.
    #[inline]
    pub fn minus(&self, other: &Self) -> Twist<T> {
        (other.inverse() * *self).log()
    }

    /// The adjoint matrix of SE(3) (Sola et al. eq. 175), acting on `(rho, theta)`:
    ///
    /// ```text
    /// Ad = [ R   [t]x R ]
    ///      [ 0   R      ]
    /// ```
    ///
    /// as a row-major `[[T; 6]; 6]` (row `i`, column `j` is `ad[i][j]`), so that
    /// `X Exp(tau) = Exp(Ad_X tau) X`. See [`adjoint_apply`](Self::adjoint_apply) for the
    /// product with a twist without forming the matrix.
    pub fn adjoint(&self) -> [[T; 6]; 6] {
        let r = self.rotation_matrix().to_mat3();
        let tr = Mat3::skew(self.translation) * r;
        let mut ad = [[T::ZERO; 6]; 6];
        for i in 0..3 {
            for j in 0..3 {
                ad[i][j] = r.get(i, j);
                ad[i][j + 3] = tr.get(i, j);
                ad[i + 3][j + 3] = r.get(i, j);
            }
        }
        ad
    }

    /// The adjoint acting on a twist, `Ad_X tau = (R rho + t x (R theta), R theta)` (Sola et
    /// al. eq. 175): the product of [`adjoint`](Self::adjoint) with `tau` without forming the
    /// 6x6 matrix, so that `X Exp(tau) = Exp(Ad_X tau) X`. Two rotations and a cross product:
    /// each coordinate within a few ulps of `|t| |theta| + |rho|`. Defined for every finite
    /// input.
    #[inline]
    pub fn adjoint_apply(&self, tau: Twist<T>) -> Twist<T> {
        let rw = self.rotation.rotate(tau.angular);
        Twist::new(
            self.rotation.rotate(tau.linear) + self.translation.cross(rw),
            rw,
        )
    }

    /// Screw interpolation, the SE(3) geodesic: `self (+) (s (other (-) self))`, which moves
    /// from `self` (at `s = 0`) to `other` (at `s = 1`) along a screw (constant rotation about
    /// one fixed line with a proportional slide along it).
    ///
    /// This is the interpolation of unit dual quaternions by ScLERP (Kavan et al. 2008; see
    /// [`DualQuat::sclerp`](crate::DualQuat::sclerp)), written with the SE(3) exponential. The
    /// relative rotation takes the short way (at most half a turn). `s = 0` returns `self`
    /// exactly; identical inputs return `self` for every `s`; `s` outside [0, 1] extrapolates
    /// along the same screw. Precision: that of [`exp`](Self::exp) and [`log`](Self::log).
    ///
    /// ```
    /// use versor::{Quat, RigidTransform, Vec3};
    /// let a = RigidTransform::IDENTITY;
    /// let b = RigidTransform::new(Quat::from_rotation_z(1.0), Vec3::new(0.0, 0.0, 2.0));
    /// let mid = a.screw_interpolate(&b, 0.5);
    /// assert!(mid.rotation.eq_rotation(Quat::from_rotation_z(0.5), 1e-15));
    /// assert!(mid.translation.max_abs_diff(Vec3::new(0.0, 0.0, 1.0)) < 1e-15);
    /// ```
    pub fn screw_interpolate(&self, other: &Self, s: T) -> Self {
        if s == T::ZERO {
            return *self;
        }
        self.plus(other.minus(self) * s)
    }
}
