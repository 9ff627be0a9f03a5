//! [`Motion`]: a rotation with its angular velocity and acceleration, as curves report them.

#[cfg(feature = "alloc")]
use crate::Real;
use crate::{Quat, Vec3};

/// The state of an orientation curve at one time: the rotation and its first two derivatives.
///
/// With `R(t)` the rotation (active, world_from_body):
///
/// - world-frame angular velocity `omega` satisfies `dR/dt = [omega]x R`, i.e.
///   `dq/dt = (omega, 0) q / 2`: the axis and rate of turning, seen from the fixed frame;
/// - body-frame angular velocity `omega_body = R^T omega` satisfies `dR/dt = R [omega_body]x`
///   (what a gyroscope strapped to the body measures);
/// - accelerations are their time derivatives, and `alpha = R alpha_body` (the `omega x omega`
///   term vanishes).
///
/// Units: radians per unit of the curve's time, and per unit of time squared. On a segment
/// between keys closer than about `1 / sqrt(T::MAX)` (`5e-20` in `f32`, `7e-155` in `f64`)
/// a non-zero rate can overflow: the velocity and acceleration are then infinite or NaN (the
/// rotation stays exact). The acceleration contains the squared velocity, so it can also
/// overflow wherever `|omega|` exceeds about `sqrt(T::MAX)` (a [`RotationSpline`] can reach
/// that on a segment next to a short fast one). A zero rate stays zero.
///
/// [`RotationSpline`]: crate::RotationSpline
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion<T> {
    /// The rotation at this time (unit quaternion).
    pub rotation: Quat<T>,
    /// Angular velocity in the world (fixed) frame.
    pub angular_velocity: Vec3<T>,
    /// Angular velocity in the body (moving) frame.
    pub angular_velocity_body: Vec3<T>,
    /// Angular acceleration in the world frame.
    pub angular_acceleration: Vec3<T>,
    /// Angular acceleration in the body frame.
    pub angular_acceleration_body: Vec3<T>,
}

// Constructors for the curves, which all need `alloc`.
#[cfg(feature = "alloc")]
impl<T: Real> Motion<T> {
    /// From body-frame rates per unit of a segment parameter `u = (t - t_i) / dt`:
    /// divides by `dt` (velocity) and `dt^2` (acceleration) and rotates into the world frame.
    /// The acceleration is divided by `dt` twice, not by `dt * dt`, so that a zero acceleration
    /// stays zero when `dt^2` underflows (the fuzzers' `0 / 0`).
    #[inline]
    pub(crate) fn from_body_per_u(q: Quat<T>, omega_u: Vec3<T>, alpha_u: Vec3<T>, dt: T) -> Self {
        let wb = omega_u / dt;
        let ab = alpha_u / dt / dt;
        Self {
            rotation: q,
            angular_velocity: q.rotate(wb),
            angular_velocity_body: wb,
            angular_acceleration: q.rotate(ab),
            angular_acceleration_body: ab,
        }
    }

    /// A rotation at rest.
    #[inline]
    pub(crate) fn at_rest(q: Quat<T>) -> Self {
        Self {
            rotation: q,
            angular_velocity: Vec3::ZERO,
            angular_velocity_body: Vec3::ZERO,
            angular_acceleration: Vec3::ZERO,
            angular_acceleration_body: Vec3::ZERO,
        }
    }
}
