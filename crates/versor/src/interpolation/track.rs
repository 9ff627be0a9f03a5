//! [`KeyframeTrack`]: rotations at strictly increasing times, and piecewise slerp through them.

use alloc::vec::Vec;

use crate::{Error, Motion, Quat, Real, RotationVector};

/// Orientation keyframes: unit quaternions at strictly increasing times.
///
/// Construction checks the times (finite, strictly increasing) and the rotations (finite,
/// non-zero), normalises the quaternions and flips signs so that neighbours are on the same
/// sheet of the double cover (`q[i] . q[i+1] >= 0`): curves through the keyframes then take the
/// short way between each pair, whatever signs the input had.
///
/// ```
/// use versor::{KeyframeTrack, Quat};
/// let track = KeyframeTrack::new(
///     vec![0.0, 1.0, 3.0],
///     vec![Quat::IDENTITY, Quat::from_rotation_z(1.0), -Quat::from_rotation_z(2.0)],
/// )
/// .unwrap();
/// let q = track.slerp(2.0).unwrap(); // halfway between the second and third keys
/// assert!(q.eq_rotation(Quat::from_rotation_z(1.5), 1e-15));
/// assert!(track.slerp(3.5).is_err()); // outside the keys' time range
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct KeyframeTrack<T> {
    times: Vec<T>,
    rotations: Vec<Quat<T>>,
}

impl<T: Real> KeyframeTrack<T> {
    /// Builds a track from times and rotations (normalised here; signs made continuous).
    ///
    /// # Errors
    /// [`Error::EmptyTrack`] without keyframes; [`Error::LengthMismatch`] if the two lists
    /// differ in length; [`Error::NonFinite`] for a NaN or infinite time or coefficient, or
    /// two consecutive times whose difference overflows (`-1e308` and `1e308`: every local
    /// parameter `u` would round to 0); [`Error::ZeroNorm`] for a zero quaternion; [`Error::DuplicateTime`] or
    /// [`Error::UnsortedTimes`] (with the index of the offending key) unless the times strictly
    /// increase.
    pub fn new(times: Vec<T>, rotations: Vec<Quat<T>>) -> Result<Self, Error> {
        if times.is_empty() {
            return Err(Error::EmptyTrack);
        }
        if times.len() != rotations.len() {
            return Err(Error::LengthMismatch);
        }
        for (i, t) in times.iter().enumerate() {
            if !t.is_finite() {
                return Err(Error::NonFinite);
            }
            if i > 0 {
                if *t == times[i - 1] {
                    return Err(Error::DuplicateTime { index: i });
                }
                if *t < times[i - 1] {
                    return Err(Error::UnsortedTimes { index: i });
                }
                if !(*t - times[i - 1]).is_finite() {
                    return Err(Error::NonFinite);
                }
            }
        }
        let mut out = Vec::with_capacity(rotations.len());
        for q in rotations {
            let q = q.try_normalize()?;
            let q = match out.last() {
                Some(prev) if q.dot(*prev) < T::ZERO => -q,
                _ => q,
            };
            out.push(q);
        }
        Ok(Self {
            times,
            rotations: out,
        })
    }

    /// The key times, strictly increasing.
    #[inline]
    pub fn times(&self) -> &[T] {
        &self.times
    }

    /// The key rotations: unit, with neighbours on the same sheet (`q[i] . q[i+1] >= 0`).
    #[inline]
    pub fn rotations(&self) -> &[Quat<T>] {
        &self.rotations
    }

    /// The number of keyframes (at least one).
    #[inline]
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Always false: a track has at least one keyframe.
    #[inline]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The first key time.
    #[inline]
    pub fn start(&self) -> T {
        self.times[0]
    }

    /// The last key time.
    #[inline]
    pub fn end(&self) -> T {
        self.times[self.times.len() - 1]
    }

    /// The segment containing time `t` and the local parameter in it: `(i, u)` with
    /// `times[i] <= t <= times[i+1]` and `u = (t - times[i]) / (times[i+1] - times[i])` in
    /// [0, 1]. A one-key track has the single segment `(0, 0)` at its one time. The last key
    /// belongs to the last segment (`u = 1`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `t`; [`Error::OutOfRange`] if `t` is before the
    /// first or after the last key.
    pub fn segment(&self, t: T) -> Result<(usize, T), Error> {
        if !t.is_finite() {
            return Err(Error::NonFinite);
        }
        if t < self.start() || t > self.end() {
            return Err(Error::OutOfRange {
                t: t.to_f64(),
                start: self.start().to_f64(),
                end: self.end().to_f64(),
            });
        }
        let n = self.times.len();
        if n == 1 {
            return Ok((0, T::ZERO));
        }
        // First key strictly after t, minus one; clamp so the last key is u = 1 of the last
        // segment.
        let i = self.times.partition_point(|&k| k <= t).clamp(1, n - 1) - 1;
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        Ok((i, (t - t0) / (t1 - t0)))
    }

    /// The value at time `t` of a curve over this track defined per segment, the one plumbing
    /// every curve shares: `seg(i, u)` at the segment `i` and local parameter `u` of `t` (see
    /// [`segment`](Self::segment)), or `key(q_0)` on a one-key track, where every curve is its
    /// one key (at rest).
    ///
    /// # Errors
    /// As [`segment`](Self::segment).
    pub(crate) fn on_segments<R>(
        &self,
        t: T,
        key: impl FnOnce(Quat<T>) -> R,
        seg: impl FnOnce(usize, T) -> R,
    ) -> Result<R, Error> {
        let (i, u) = self.segment(t)?;
        if self.times.len() == 1 {
            return Ok(key(self.rotations[0]));
        }
        Ok(seg(i, u))
    }

    /// Piecewise slerp: on each segment, [`Quat::slerp`] between its two keys at the local
    /// parameter. Continuous, hits every key exactly, constant angular speed within a segment
    /// (the speed jumps at keys: use a spline for smooth motion).
    ///
    /// # Errors
    /// As [`segment`](Self::segment): a time outside the keys' range, or non-finite.
    pub fn slerp(&self, t: T) -> Result<Quat<T>, Error> {
        let r = &self.rotations;
        self.on_segments(t, |q| q, |i, u| r[i].slerp(r[i + 1], u))
    }
}

impl<T: Real> KeyframeTrack<T> {
    /// Piecewise slerp with its derivatives: on segment `i` the body angular velocity is the
    /// constant `log(q_i^-1 q_i+1) / dt_i` (the same vector in the world frame: slerp turns
    /// about a fixed axis), and the angular acceleration is zero. At a key time, the segment
    /// starting there.
    ///
    /// # Errors
    /// As [`segment`](Self::segment).
    pub fn slerp_motion(&self, t: T) -> Result<Motion<T>, Error> {
        let r = &self.rotations;
        self.on_segments(t, Motion::at_rest, |i, u| {
            let q = r[i].slerp(r[i + 1], u);
            let w = RotationVector::from_quat(r[i].conjugate() * r[i + 1]).r;
            let dt = self.times[i + 1] - self.times[i];
            Motion::from_body_per_u(q, w, crate::Vec3::ZERO, dt)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;

    #[test]
    fn named_errors() {
        let q = Quat::<f64>::IDENTITY;
        assert_eq!(
            KeyframeTrack::<f64>::new(vec![], vec![]),
            Err(Error::EmptyTrack)
        );
        assert_eq!(
            KeyframeTrack::new(vec![0.0, 1.0], vec![q]),
            Err(Error::LengthMismatch)
        );
        assert_eq!(
            KeyframeTrack::new(vec![0.0, 1.0, 1.0], vec![q, q, q]),
            Err(Error::DuplicateTime { index: 2 })
        );
        assert_eq!(
            KeyframeTrack::new(vec![0.0, 2.0, 1.0], vec![q, q, q]),
            Err(Error::UnsortedTimes { index: 2 })
        );
        assert_eq!(
            KeyframeTrack::new(vec![0.0, f64::NAN], vec![q, q]),
            Err(Error::NonFinite)
        );
        assert_eq!(
            KeyframeTrack::new(vec![0.0], vec![Quat::new(0.0, 0.0, 0.0, 0.0)]),
            Err(Error::ZeroNorm)
        );
        let t = KeyframeTrack::new(vec![0.0, 1.0], vec![q, q]).unwrap();
        assert_eq!(
            t.slerp(-0.5),
            Err(Error::OutOfRange {
                t: -0.5,
                start: 0.0,
                end: 1.0
            })
        );
    }

    #[test]
    fn hits_keys_and_flips_signs() {
        let keys = vec![
            Quat::from_rotation_x(0.1f64),
            -Quat::from_rotation_x(0.5),
            Quat::from_rotation_y(1.0),
        ];
        let t = KeyframeTrack::new(vec![0.0, 0.5, 2.0], keys.clone()).unwrap();
        assert!(t.rotations()[0].dot(t.rotations()[1]) > 0.0);
        for (time, q) in [0.0, 0.5, 2.0].into_iter().zip(keys) {
            assert!(t.slerp(time).unwrap().eq_rotation(q, 4e-16), "{time}");
        }
        let one = KeyframeTrack::new(vec![3.0], vec![Quat::from_rotation_z(1.0f64)]).unwrap();
        assert!(one.slerp(3.0).is_ok());
        assert!(one.slerp(3.1).is_err());
    }

    /// Found by the `interpolation` fuzzer: keys at -MAX/2 and +MAX made the span
    /// `t1 - t0` overflow, so `u = inf / inf` was NaN at the last key and slerp returned NaN;
    /// such a track is now refused where it is made.
    #[test]
    fn regression_fuzz_span_that_overflows_is_refused() {
        let (a, b) = (Quat::IDENTITY, Quat::from_rotation_z(1.0f64));
        let t = KeyframeTrack::new(vec![-f64::MAX / 2.0, f64::MAX], vec![a, b]);
        assert_eq!(t.unwrap_err(), Error::NonFinite);
    }

    /// Found by the `interpolation` fuzzer: on keys `1e-38` apart in `f32`, `dt * dt`
    /// underflowed to zero and slerp's zero angular acceleration became `0 / 0 = NaN`.
    #[test]
    fn regression_fuzz_slerp_motion_on_keys_closer_than_sqrt_min_positive() {
        let q = Quat::<f32>::IDENTITY;
        let t = KeyframeTrack::new(vec![0.0f32, 1e-38], vec![q, q]).unwrap();
        let m = t.slerp_motion(5e-39).unwrap();
        assert_eq!(m.angular_acceleration, crate::Vec3::ZERO);
        assert_eq!(m.angular_velocity, crate::Vec3::ZERO);
        assert_eq!(m.rotation, q);
    }
}
