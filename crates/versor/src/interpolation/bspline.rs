//! [`CumulativeBSpline`]: the cumulative cubic B-spline on SO(3) of Kim, Kim & Shin 1995.

use alloc::vec::Vec;

use crate::{Error, KeyframeTrack, Motion, Quat, Real, RotationVector, Vec3};

/// A C2 cubic B-spline on the rotations, in the cumulative form of Kim, Kim & Shin 1995
/// ("A general construction scheme for unit quaternion curves with simple high order
/// derivatives", SIGGRAPH), with analytic derivatives (Sommer, Usenko, Schubert, Demmel &
/// Cremers 2020, "Efficient derivative computation for cumulative B-splines on Lie groups",
/// CVPR, section 4).
///
/// The keyframes are the *control points*: the curve is smooth (C2: continuous angular
/// acceleration) but does not pass through them, except at the two ends. On segment `i`
/// (between key times `t_i` and `t_i+1`, local `u` in [0, 1]):
///
/// ```text
/// q(u) = q_i-1 exp(B1(u) w_i) exp(B2(u) w_i+1) exp(B3(u) w_i+2),   w_k = log(q_k-1^-1 q_k)
/// B1 = (5 + 3u - 3u^2 + u^3) / 6,  B2 = (1 + 3u + 3u^2 - 2u^3) / 6,  B3 = u^3 / 6
/// ```
///
/// (rotation-vector `log`/`exp`). Phantom control points are added beyond both ends by
/// reflection (`q_-1 = q_0 exp(-w_1)`, and likewise at the end) so that the curve starts at the
/// first key and ends at the last. The basis assumes uniformly spaced keys; with uneven times
/// each segment is still traversed in its own time, so the curve stays C2 in the parameter but
/// its time derivatives jump at keys in proportion to the change of spacing.
///
/// Angular velocity, body frame, by the recursion `w^(1) = 0`,
/// `w^(j+1) = A_j^T w^(j) + B_j'(u) w_k` and acceleration
/// `a^(j+1) = A_j^T a^(j) + B_j''(u) w_k + w^(j+1) x (B_j'(u) w_k)` with
/// `A_j = exp(B_j(u) w_k)`, then divided by `dt` and `dt^2`.
///
/// ```
/// use versor::{CumulativeBSpline, KeyframeTrack, Quat};
/// let keys = vec![Quat::IDENTITY, Quat::from_rotation_x(1.0), Quat::from_rotation_y(1.0)];
/// let s = CumulativeBSpline::new(KeyframeTrack::new(vec![0.0, 1.0, 2.0], keys).unwrap());
/// assert!(s.eval(0.0).unwrap().eq_rotation(Quat::IDENTITY, 1e-15));
/// assert!(s.eval(2.0).unwrap().eq_rotation(Quat::from_rotation_y(1.0), 1e-15));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct CumulativeBSpline<T> {
    track: KeyframeTrack<T>,
    /// Control points with the two phantoms: `ctrl[k + 1]` is key `k`.
    ctrl: Vec<Quat<T>>,
    /// `deltas[k] = log(ctrl[k-1]^-1 ctrl[k])` for `k >= 1` (index 0 unused).
    deltas: Vec<Vec3<T>>,
}

/// The cumulative basis and its first two derivatives at `u`.
fn basis<T: Real>(u: T) -> [[T; 3]; 3] {
    let six = T::from_f64(6.0);
    let three = T::from_f64(3.0);
    let (u2, u3) = (u * u, u * u * u);
    let b = [
        (T::from_f64(5.0) + three * u - three * u2 + u3) / six,
        (T::ONE + three * u + three * u2 - T::TWO * u3) / six,
        u3 / six,
    ];
    let d = [
        (three - six * u + three * u2) / six,
        (three + six * u - six * u2) / six,
        three * u2 / six,
    ];
    let dd = [
        (six * u - six) / six,
        (six - T::from_f64(12.0) * u) / six,
        u,
    ];
    [b, d, dd]
}

impl<T: Real> CumulativeBSpline<T> {
    /// The spline with the keyframes as control points, plus the two phantom control points
    /// `q_-1 = q_0 exp(-w_1)` and `q_n = q_n-1 exp(w_n-1)` that make it start at the first key
    /// and end at the last (see the type's docs). One key gives the constant curve.
    pub fn new(track: KeyframeTrack<T>) -> Self {
        let q = track.rotations();
        let n = q.len();
        let log = |a: Quat<T>, b: Quat<T>| RotationVector::from_quat(a.conjugate() * b).r;
        let exp = |r: Vec3<T>| RotationVector::new(r).to_quat();
        let mut ctrl = Vec::with_capacity(n + 2);
        let first = if n > 1 {
            q[0] * exp(-log(q[0], q[1]))
        } else {
            q[0]
        };
        let last = if n > 1 {
            q[n - 1] * exp(log(q[n - 2], q[n - 1]))
        } else {
            q[0]
        };
        ctrl.push(first);
        ctrl.extend_from_slice(q);
        ctrl.push(last);
        let mut deltas = Vec::with_capacity(ctrl.len());
        deltas.push(Vec3::ZERO);
        for k in 1..ctrl.len() {
            deltas.push(log(ctrl[k - 1], ctrl[k]));
        }
        Self {
            track,
            ctrl,
            deltas,
        }
    }

    /// The keyframes (control points).
    #[inline]
    pub fn track(&self) -> &KeyframeTrack<T> {
        &self.track
    }

    /// Segment `i` at `u`: rotation and body rates per unit `u`.
    fn segment(&self, i: usize, u: T) -> (Quat<T>, Vec3<T>, Vec3<T>) {
        let [b, d, dd] = basis(u);
        let mut q = self.ctrl[i];
        let mut w = Vec3::ZERO;
        let mut a = Vec3::ZERO;
        for j in 0..3 {
            let wk = self.deltas[i + j + 1];
            let step = RotationVector::new(wk * b[j]).to_quat();
            let inv = step.conjugate();
            let vel = wk * d[j];
            w = inv.rotate(w) + vel;
            a = inv.rotate(a) + wk * dd[j] + w.cross(vel);
            q = q * step;
        }
        (q, w, a)
    }

    /// The rotation at time `t`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside the keys' times, [`Error::NonFinite`] for a non-finite `t`.
    pub fn eval(&self, t: T) -> Result<Quat<T>, Error> {
        Ok(self.motion(t)?.rotation)
    }

    /// The rotation with its angular velocity and acceleration at time `t` (analytic).
    ///
    /// # Errors
    /// As [`eval`](Self::eval).
    pub fn motion(&self, t: T) -> Result<Motion<T>, Error> {
        self.track.on_segments(t, Motion::at_rest, |i, u| {
            let (q, w, a) = self.segment(i, u);
            let dt = self.track.times()[i + 1] - self.track.times()[i];
            Motion::from_body_per_u(q, w, a, dt)
        })
    }
}
