//! [`Squad`]: Shoemake's spherical quadrangle interpolation through keyframes.

use alloc::vec::Vec;

use crate::interpolation::numdiff::motion_segments;
use crate::{Error, KeyframeTrack, Motion, Quat, Real, RotationVector};

/// Spherical quadrangle interpolation (Shoemake 1987, "Animating rotation with quaternion
/// calculus", SIGGRAPH course notes): a C1 curve through every keyframe.
///
/// On segment `i` with local parameter `u` in [0, 1]:
///
/// ```text
/// squad(u) = slerp(slerp(q_i, q_i+1, u), slerp(s_i, s_i+1, u), 2u(1 - u))
/// s_i = q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4)
/// ```
///
/// with quaternion `log`/`exp` (half the rotation vector); at the two ends `s = q`. Squad
/// ignores the spacing of the key times (each segment is traversed as if it had unit length),
/// so with uneven times the angular speed jumps at keys more than a time-aware spline's.
/// Derivatives are computed numerically (central differences with Richardson extrapolation,
/// about 1e-10 relative in f64); at a key time they are those of the segment that starts there.
///
/// ```
/// use versor::{KeyframeTrack, Quat, Squad};
/// let keys = vec![Quat::IDENTITY, Quat::from_rotation_x(1.0), Quat::from_rotation_y(1.0)];
/// let squad = Squad::new(KeyframeTrack::new(vec![0.0, 1.0, 2.0], keys).unwrap());
/// assert!(squad.eval(1.0).unwrap().eq_rotation(Quat::from_rotation_x(1.0), 1e-15));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Squad<T> {
    track: KeyframeTrack<T>,
    inner: Vec<Quat<T>>,
}

impl<T: Real> Squad<T> {
    /// Builds the inner quadrangle points `s_i = q_i exp(-(log(q_i^-1 q_i+1) +
    /// log(q_i^-1 q_i-1)) / 4)` (Shoemake 1987; see the type's docs) for the keyframes, with
    /// `s = q` at the first and last key, each on the sheet of its key. Any track is valid: one
    /// key gives the constant curve, two keys give slerp.
    pub fn new(track: KeyframeTrack<T>) -> Self {
        let q = track.rotations();
        let n = q.len();
        let mut inner = Vec::with_capacity(n);
        for i in 0..n {
            if i == 0 || i + 1 == n {
                inner.push(q[i]);
                continue;
            }
            let c = q[i].conjugate();
            let next = RotationVector::from_quat(c * q[i + 1]).r;
            let prev = RotationVector::from_quat(c * q[i - 1]).r;
            let s = q[i] * RotationVector::new((next + prev) * T::from_f64(-0.25)).to_quat();
            inner.push(if s.dot(q[i]) < T::ZERO { -s } else { s });
        }
        Self { track, inner }
    }

    /// The keyframes.
    #[inline]
    pub fn track(&self) -> &KeyframeTrack<T> {
        &self.track
    }

    fn segment_eval(&self, i: usize, u: T) -> Quat<T> {
        let q = self.track.rotations();
        let a = q[i].slerp_long(q[i + 1], u);
        let b = self.inner[i].slerp_long(self.inner[i + 1], u);
        a.slerp_long(b, T::TWO * u * (T::ONE - u))
    }

    /// The rotation at time `t` (exactly the keyframe at a key time).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside the keys' times, [`Error::NonFinite`] for a non-finite `t`.
    pub fn eval(&self, t: T) -> Result<Quat<T>, Error> {
        self.track
            .on_segments(t, |q| q, |i, u| self.segment_eval(i, u))
    }

    /// The rotation with its angular velocity and acceleration at time `t` (numerical; see the
    /// type's docs).
    ///
    /// # Errors
    /// As [`eval`](Self::eval).
    pub fn motion(&self, t: T) -> Result<Motion<T>, Error> {
        motion_segments(&self.track, t, |i, u| self.segment_eval(i, u))
    }
}
