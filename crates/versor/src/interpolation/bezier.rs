//! [`BezierSpline`]: piecewise cubic quaternion Bezier curves through keyframes, evaluated by
//! de Casteljau's construction with slerp; control points from Shoemake's construction, or
//! from Catmull-Rom / Kochanek-Bartels tangents.

use alloc::vec::Vec;

use crate::interpolation::numdiff::motion_segments;
use crate::{Error, KeyframeTrack, Motion, Quat, Real, RotationVector, Vec3};

/// A C1 curve through every keyframe made of cubic spherical Bezier segments.
///
/// Segment `i` runs from key `q_i` to key `q_i+1` with inner control points `a_i`, `b_i`, and
/// is evaluated by de Casteljau's algorithm with slerp in place of linear interpolation
/// (Shoemake 1985, "Animating rotation with quaternion curves", SIGGRAPH): three rounds of
/// slerps between neighbouring points at the local parameter `u`. The constructors differ in
/// how they place the control points:
///
/// - [`shoemake`](Self::shoemake): Shoemake's 1985 construction in quaternion space,
///   `a_n = Bisect(Double(q_n-1, q_n), q_n+1)` (the Catmull-Rom direction; `Bisect` takes
///   the sign of its first point nearer the second, as both signs are one rotation), a third of
///   the way from `q_n`, and `b_n` its mirror image through `q_n`; uniform in the parameter
///   (key times only choose the segment);
/// - [`catmull_rom`](Self::catmull_rom) and [`kochanek_bartels`](Self::kochanek_bartels):
///   tangents in the keys' tangent spaces from rotation-vector differences, with Kochanek &
///   Bartels's tension, continuity and bias (Kochanek & Bartels 1984, "Interpolating splines
///   with local tension, continuity, and bias control", SIGGRAPH), scaled for uneven key
///   spacing as in that paper; control points `a_i = q_i exp(T_i^out / 3)` and
///   `b_i = q_i+1 exp(-T_i+1^in / 3)`.
///
/// Derivatives are computed numerically (central differences with Richardson extrapolation,
/// about 1e-10 relative in f64); at a key time they are those of the segment starting there.
///
/// ```
/// use versor::{BezierSpline, KeyframeTrack, Quat};
/// let keys = vec![Quat::IDENTITY, Quat::from_rotation_x(1.0), Quat::from_rotation_y(1.0)];
/// let track = KeyframeTrack::new(vec![0.0, 1.0, 3.0], keys).unwrap();
/// let cr = BezierSpline::catmull_rom(track);
/// assert!(cr.eval(1.0).unwrap().eq_rotation(Quat::from_rotation_x(1.0), 1e-15));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BezierSpline<T> {
    track: KeyframeTrack<T>,
    /// Per segment: the two inner control points.
    controls: Vec<[Quat<T>; 2]>,
}

/// `Double(p, q) = 2 (p . q) q - p`: `p` reflected through `q` on the 3-sphere.
fn double<T: Real>(p: Quat<T>, q: Quat<T>) -> Quat<T> {
    q * (T::TWO * p.dot(q)) - p
}

/// `Bisect(p, q) = (p + q) / |p + q|`: the midpoint on the 3-sphere, with `p` first given the
/// sign nearer `q` (`p` and `-p` are one rotation, and `p = -q` has no midpoint: found by the
/// interpolation fuzzer on the keys `I, X, I` with `X` a half turn, where `Double(I, X) = -I`).
fn bisect<T: Real>(p: Quat<T>, q: Quat<T>) -> Quat<T> {
    (align(p, q) + q).normalize()
}

/// A segment's inner control points `[a, b]` after its first key `q0`, each with the sign
/// nearer the point before it (the segment's end key then takes the sign nearer `b`, in
/// `segment_eval`), so that no slerp of de Casteljau's construction goes the long way round.
/// Aligning `b` to the end key instead agrees except where the keys are a half turn apart
/// (found by the interpolation fuzzer: keys `I, Z, I` with `Z` a half turn gave `a = -b`, one
/// rotation with both signs, and a non-unit curve between them).
fn chain<T: Real>(q0: Quat<T>, a: Quat<T>, b: Quat<T>) -> [Quat<T>; 2] {
    let a = align(a, q0);
    [a, align(b, a)]
}

fn align<T: Real>(q: Quat<T>, to: Quat<T>) -> Quat<T> {
    if q.dot(to) < T::ZERO {
        -q
    } else {
        q
    }
}

impl<T: Real> BezierSpline<T> {
    /// Shoemake's 1985 control points (see the type's docs). At the first and last key the
    /// control point lies a third of the way towards the neighbouring key.
    pub fn shoemake(track: KeyframeTrack<T>) -> Self {
        let q = track.rotations();
        let n = q.len();
        let third = T::ONE / T::from_f64(3.0);
        // Outgoing control point at each key; the incoming one is its mirror image.
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let a = if n == 1 {
                q[0]
            } else if i == 0 {
                q[0].slerp_long(q[1], third)
            } else if i + 1 == n {
                // Mirror of the point a third of the way back to the previous key.
                double(q[i].slerp_long(q[i - 1], third), q[i])
            } else {
                q[i].slerp_long(bisect(double(q[i - 1], q[i]), q[i + 1]), third)
            };
            out.push(align(a, q[i]));
        }
        let controls = (0..n.saturating_sub(1))
            .map(|i| chain(q[i], out[i], double(out[i + 1], q[i + 1])))
            .collect();
        Self { track, controls }
    }

    /// Catmull-Rom tangents (Catmull & Rom 1974, "A class of local interpolating splines"):
    /// [`kochanek_bartels`](Self::kochanek_bartels) with zero tension, continuity and bias, so
    /// the tangent at an interior key is the mean `(d_in + d_out) / 2` of the rotation vectors
    /// from and to its neighbours, scaled for uneven spacing. One key gives the constant curve.
    pub fn catmull_rom(track: KeyframeTrack<T>) -> Self {
        // Zero parameters: every tangent is a rotation vector of at most pi scaled by at most
        // 2, so always finite.
        Self::with_tangents(track, T::ZERO, T::ZERO, T::ZERO)
    }

    /// Kochanek-Bartels tangents with `tension`, `continuity` and `bias` (each usually in
    /// [-1, 1]; all zero is Catmull-Rom).
    ///
    /// With `d_in = log(q_i-1^-1 q_i)` and `d_out = log(q_i^-1 q_i+1)` as rotation vectors,
    /// the outgoing and incoming tangents at key `i` are
    ///
    /// ```text
    /// T_out = (1-t)(1+c)(1+b)/2 d_in + (1-t)(1-c)(1-b)/2 d_out
    /// T_in  = (1-t)(1-c)(1+b)/2 d_in + (1-t)(1+c)(1-b)/2 d_out
    /// ```
    ///
    /// scaled by `2 dt_out / (dt_in + dt_out)` and `2 dt_in / (dt_in + dt_out)` for uneven key
    /// spacing (computed as `2 / (1 + dt_in / dt_out)` and its mirror, which neither overflow
    /// nor underflow to `0 / 0`). At the first key `T = d_out`, at the last `T = d_in` (scaled
    /// by `1 - t`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a parameter is NaN or infinite, or so large that a tangent
    /// overflows (products of three factors near `1e103` each in `f64`).
    ///
    /// ```
    /// use versor::{BezierSpline, Error, KeyframeTrack, Quat};
    /// let keys = vec![Quat::IDENTITY, Quat::from_rotation_x(1.0), Quat::from_rotation_y(1.0)];
    /// let track = KeyframeTrack::new(vec![0.0, 1.0, 3.0], keys).unwrap();
    /// let kb = BezierSpline::kochanek_bartels(track.clone(), 0.3, -0.2, 0.25).unwrap();
    /// assert!(kb.eval(2.0).unwrap().is_finite());
    /// assert_eq!(BezierSpline::kochanek_bartels(track, 1e300, 1e300, 0.0), Err(Error::NonFinite));
    /// ```
    pub fn kochanek_bartels(
        track: KeyframeTrack<T>,
        tension: T,
        continuity: T,
        bias: T,
    ) -> Result<Self, Error> {
        if !(tension.is_finite() && continuity.is_finite() && bias.is_finite()) {
            return Err(Error::NonFinite);
        }
        let s = Self::with_tangents(track, tension, continuity, bias);
        if s.controls.iter().flatten().all(|q| q.is_finite()) {
            Ok(s)
        } else {
            Err(Error::NonFinite)
        }
    }

    /// The curve with Kochanek-Bartels tangents (see
    /// [`kochanek_bartels`](Self::kochanek_bartels)), its parameters unchecked.
    fn with_tangents(track: KeyframeTrack<T>, tension: T, continuity: T, bias: T) -> Self {
        let q = track.rotations();
        let times = track.times();
        let n = q.len();
        let half = T::HALF;
        let one = T::ONE;
        let (t, c, b) = (tension, continuity, bias);
        let log = |a: Quat<T>, b: Quat<T>| RotationVector::from_quat(a.conjugate() * b).r;
        let mut t_out: Vec<Vec3<T>> = Vec::with_capacity(n);
        let mut t_in: Vec<Vec3<T>> = Vec::with_capacity(n);
        for i in 0..n {
            if n == 1 {
                t_out.push(Vec3::ZERO);
                t_in.push(Vec3::ZERO);
            } else if i == 0 {
                let d = log(q[0], q[1]) * (one - t);
                t_out.push(d);
                t_in.push(d);
            } else if i + 1 == n {
                let d = log(q[i - 1], q[i]) * (one - t);
                t_out.push(d);
                t_in.push(d);
            } else {
                let d_in = log(q[i - 1], q[i]);
                let d_out = log(q[i], q[i + 1]);
                let dt_in = times[i] - times[i - 1];
                let dt_out = times[i + 1] - times[i];
                // 2 dt_out / (dt_in + dt_out) and its mirror: the ratios are finite, infinite
                // or zero but never NaN, where the sum can overflow and halves underflow.
                let s_out = T::TWO / (one + dt_in / dt_out);
                let s_in = T::TWO / (one + dt_out / dt_in);
                let o = d_in * ((one - t) * (one + c) * (one + b) * half)
                    + d_out * ((one - t) * (one - c) * (one - b) * half);
                let n_ = d_in * ((one - t) * (one - c) * (one + b) * half)
                    + d_out * ((one - t) * (one + c) * (one - b) * half);
                t_out.push(o * s_out);
                t_in.push(n_ * s_in);
            }
        }
        let third = T::ONE / T::from_f64(3.0);
        let controls = (0..n.saturating_sub(1))
            .map(|i| {
                let a = q[i] * RotationVector::new(t_out[i] * third).to_quat();
                let b = q[i + 1] * RotationVector::new(-(t_in[i + 1] * third)).to_quat();
                chain(q[i], a, b)
            })
            .collect();
        Self { track, controls }
    }

    /// The keyframes.
    #[inline]
    pub fn track(&self) -> &KeyframeTrack<T> {
        &self.track
    }

    /// The inner control points `[a_i, b_i]` of each segment.
    #[inline]
    pub fn controls(&self) -> &[[Quat<T>; 2]] {
        &self.controls
    }

    fn segment_eval(&self, i: usize, u: T) -> Quat<T> {
        let q = self.track.rotations();
        let [a, b] = self.controls[i];
        let p = [q[i], a, b, align(q[i + 1], b)];
        let l1 = [
            p[0].slerp_long(p[1], u),
            p[1].slerp_long(p[2], u),
            p[2].slerp_long(p[3], u),
        ];
        let l2 = [l1[0].slerp_long(l1[1], u), l1[1].slerp_long(l1[2], u)];
        l2[0].slerp_long(l2[1], u)
    }

    /// The rotation at time `t` (exactly the keyframe at a key time; the sign of the
    /// quaternion can differ at the end of a segment whose control points cross a half turn,
    /// as each control point, and the end key, takes the sign nearer the point before it).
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

    /// Found by the `interpolation` fuzzer: tension, continuity and bias of 1e308 overflowed
    /// the tangents and the curve was NaN; they are now refused. Catmull-Rom on keys whose
    /// neighbouring gaps sum beyond `MAX` (the old `2 dt / (dt_in + dt_out)` was `inf / inf`)
    /// or are both the smallest subnormal stays finite.
    #[test]
    fn regression_fuzz_kochanek_bartels_parameters_that_overflow() {
        let z = |a: f64| Quat::from_rotation_z(a);
        let keys = alloc::vec![z(0.0), z(0.5), z(1.0)];
        let track = KeyframeTrack::new(alloc::vec![-1e-8, 1e-308, 0.5], keys.clone()).unwrap();
        let big = 9.999999999999805e307;
        assert_eq!(
            BezierSpline::kochanek_bartels(track.clone(), big, big, big),
            Err(Error::NonFinite)
        );
        assert_eq!(
            BezierSpline::kochanek_bartels(track, f64::NAN, 0.0, 0.0),
            Err(Error::NonFinite)
        );
        for times in [
            alloc::vec![-f64::MAX, 0.0, f64::MAX],
            alloc::vec![0.0, 5e-324, 1e-323],
        ] {
            let cr =
                BezierSpline::catmull_rom(KeyframeTrack::new(times.clone(), keys.clone()).unwrap());
            for q in cr.controls.iter().flatten() {
                assert!(q.is_finite(), "{times:?}");
            }
            assert!(cr.eval(times[1]).unwrap().eq_rotation(z(0.5), 1e-15));
        }
    }

    /// Found by the `interpolation` fuzzer: Catmull-Rom through `I, Z, I` (`Z` a half turn,
    /// at a dot product of zero with `I`) made the second segment's control points `a` and
    /// `-a`, and the curve between them was not unit (`|q|^2 = 1.125`).
    #[test]
    fn regression_fuzz_catmull_rom_control_points_on_one_hemisphere() {
        let id = Quat::IDENTITY;
        let z = Quat::new(0.0f64, 0.0, 1.0, 0.0);
        for times in [
            alloc::vec![0.0, 1.0, 2.0],
            alloc::vec![3.4e-313, 6.9e-312, 2.5e59],
        ] {
            let track = KeyframeTrack::new(times.clone(), alloc::vec![id, z, id]).unwrap();
            for s in [
                BezierSpline::catmull_rom(track.clone()),
                BezierSpline::shoemake(track),
            ] {
                for seg in &s.controls {
                    assert!(seg[0].dot(seg[1]) >= 0.0, "{seg:?}");
                }
                for k in 0..=20 {
                    let t = times[0] + (times[2] - times[0]) * (f64::from(k) / 20.0);
                    let q = s.eval(t).unwrap();
                    assert!((q.length() - 1.0).abs() < 4.0 * f64::EPSILON, "{t}: {q:?}");
                }
                for (t, q) in times.iter().zip([id, z, id]) {
                    assert!(s.eval(*t).unwrap().eq_rotation(q, 1e-15));
                }
            }
        }
    }

    /// Found by the `interpolation` fuzzer: keys `I, X, I` (`X` a half turn about x, at a dot
    /// product of zero with `I`) gave `Double(I, X) = -I`, whose bisector with `I` was `0 / 0`,
    /// so Shoemake's curve was NaN between the keys.
    #[test]
    fn regression_fuzz_shoemake_through_a_half_turn_and_back() {
        let id = Quat::IDENTITY;
        let x = Quat::new(1.0f64, 0.0, 0.0, 0.0);
        let track = KeyframeTrack::new(alloc::vec![0.0, 1.0, 2.0, 3.0], alloc::vec![id, x, id, id])
            .unwrap();
        let s = BezierSpline::shoemake(track);
        for k in 0..=30 {
            let t = f64::from(k) / 10.0;
            let q = s.eval(t).unwrap();
            assert!((q.length() - 1.0).abs() < 1e-15, "{t}: {q:?}");
            let m = s.motion(t).unwrap();
            assert!(m.angular_velocity.is_finite() && m.angular_acceleration.is_finite());
            // The curve stays in the plane of rotations about x.
            assert!(q.y.abs() < 1e-15 && q.z.abs() < 1e-15, "{t}: {q:?}");
        }
        for (t, q) in [(0.0, id), (1.0, x), (2.0, id)] {
            assert!(s.eval(t).unwrap().eq_rotation(q, 1e-15));
        }
    }
}
