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
/// with quaternion `log`/`exp` (half the rotation vector); at the two ends `s = q`. The
/// slerps between the keys and the outer blend follow their ends' signs; the one between the
/// inner points takes the shorter arc. Squad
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
        // The keys as given (the track made their signs continuous); the inner points on the
        // shorter arc, as both signs are one rotation (found by the interpolation fuzzer:
        // keys `X, I, X` with `X` a half turn put `s_i` and `s_i+1` on opposite sheets, and
        // the long way between them gave a non-unit curve). The blend follows its ends as
        // given: the shorter of its arcs could switch within the segment, a jump.
        let a = q[i].slerp_long(q[i + 1], u);
        let b = self.inner[i].slerp(self.inner[i + 1], u);
        // Near half-turn keys `a` and `b` can be nearly opposite, where the long way between
        // them loses accuracy as `1 / |a + b|`, the norm too (by 1.4e-13 on a fuzzed track):
        // normalised.
        let q = a.slerp_long(b, T::TWO * u * (T::ONE - u));
        q.try_normalize().unwrap_or(q)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Found by the `interpolation` fuzzer: the outer blend between nearly opposite points
    /// (keys `I` then a half turn about y) was off unit by `1.4e-13`.
    #[test]
    fn regression_fuzz_squad_blend_between_nearly_opposite_points() {
        let times = alloc::vec![
            -1.6504005032597696e-22,
            4.1863414742138755e-149,
            6.1638856959882966e-149,
            1.1402887557882031e-147,
            2.8394274802213807e238,
            2.8396254650911013e238,
            2.8396262443943004e238
        ];
        let (k, h) = (0.5773453277513331, core::f64::consts::FRAC_1_SQRT_2);
        let e = 9.220774401668401e-117;
        let keys = alloc::vec![
            Quat::new(k, k, 0.004137338651545356, k),
            Quat::new(h, h, -0.0, 2.4901403224541805e-239),
            Quat::new(0.5, 0.5, 0.5, 0.5),
            Quat::new(0.5, 0.5, 0.5, 0.5),
            Quat::new(0.5, 0.5, 0.5, 0.5),
            Quat::IDENTITY,
            Quat::new(e, 1.0, e, e),
        ];
        let s = Squad::new(KeyframeTrack::new(times, keys).unwrap());
        let q = s.eval(2.8396262434810545e238).unwrap();
        assert!((q.length() - 1.0).abs() < 4.0 * f64::EPSILON, "{q:?}");
    }

    /// Found by the `interpolation` fuzzer: keys `X, I, X', I, I, I` (`X`, `X'` half turns
    /// about axes within `1e-205` of x, at a dot product of about zero with `I`) put the inner
    /// points of the second segment on opposite sheets, and the curve had `|q|^2 = 2.79` at
    /// `t = 0`.
    #[test]
    fn regression_fuzz_squad_through_half_turns() {
        let id = Quat::IDENTITY;
        let x = Quat::new(
            1.0f64,
            1.6930176214030945e-205,
            0.0,
            1.6930176214030945e-205,
        );
        let e = 1.2049943806942333e-205;
        let x2 = Quat::new(1.0, e, e, e);
        let times = alloc::vec![
            -1e-8,
            -2.7049442424493675e-11,
            9.99999999999989e-9,
            core::f64::consts::TAU,
            6.283185307179591,
            3.1867926576080983e302
        ];
        let keys = alloc::vec![x, id, x2, id, id, id];
        let s = Squad::new(KeyframeTrack::new(times.clone(), keys.clone()).unwrap());
        for t in [0.0, -1e-8, -5e-9, 5e-9, 1.0, 3.0, 6.0] {
            let q = s.eval(t).unwrap();
            assert!((q.length() - 1.0).abs() < 4.0 * f64::EPSILON, "{t}: {q:?}");
            let m = s.motion(t).unwrap();
            assert!((m.rotation.length() - 1.0).abs() < 4.0 * f64::EPSILON);
        }
        for (t, q) in times.iter().zip(keys) {
            assert!(s.eval(*t).unwrap().eq_rotation(q, 1e-15));
        }
    }
}
