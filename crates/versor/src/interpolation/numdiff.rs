//! Numerical angular velocity and acceleration of a smooth quaternion curve (crate-internal).
//!
//! Used by the curves whose derivatives have no convenient closed form (squad and the Bezier
//! family, built from nested slerps). Central differences of the quaternion with one step of
//! Richardson extrapolation (truncation error O(h^4)); the body-frame rates come from
//! `omega_b = 2 vec(q* q')` and `alpha_b = 2 vec(q* q'')` (the scalar part of `q'* q'` drops
//! out of the vector part), where `'` is the derivative in the curve parameter.

use crate::{Error, KeyframeTrack, Motion, Quat, Real, Vec3};

/// The curve parameter step: `eps^(1/6)` balances the O(h^4) truncation of the extrapolated
/// second difference against its O(eps / h^2) rounding: about 2.5e-3 in f64 (errors near
/// 1e-10 relative) and 7e-2 in f32 (near 1e-4).
fn step<T: Real>() -> T {
    if T::EPSILON.to_f64() < 1e-10 {
        T::from_f64(2.460_783_300_575_925e-3) // (2^-52)^(1/6)
    } else {
        T::from_f64(7.015_387e-2) // (2^-23)^(1/6)
    }
}

/// Body-frame angular velocity and acceleration of `f` at parameter `u`, per unit of `u` and
/// per unit of `u` squared. `f` must be smooth around `u` (it is evaluated at `u +- h` and
/// `u +- 2h`, beyond the segment if need be, where the segment's own formula extends it).
pub(crate) fn body_rates<T: Real>(f: impl Fn(T) -> Quat<T>, u: T) -> (Vec3<T>, Vec3<T>) {
    let h = step::<T>();
    let q0 = f(u);
    let (p1, m1) = (f(u + h), f(u - h));
    let (p2, m2) = (f(u + h * T::TWO), f(u - h * T::TWO));
    let three = T::from_f64(3.0);
    let four = T::from_f64(4.0);
    // First derivative: D(h) = (q(u+h) - q(u-h)) / 2h, extrapolated (4 D(h) - D(2h)) / 3.
    let d1 = (p1 - m1) * (T::ONE / (T::TWO * h));
    let d2 = (p2 - m2) * (T::ONE / (four * h));
    let dq = (d1 * four - d2) * (T::ONE / three);
    // Second derivative: S(h) = (q(u+h) - 2 q(u) + q(u-h)) / h^2, extrapolated likewise.
    let s1 = (p1 + m1 - q0 * T::TWO) * (T::ONE / (h * h));
    let s2 = (p2 + m2 - q0 * T::TWO) * (T::ONE / (four * h * h));
    let ddq = (s1 * four - s2) * (T::ONE / three);
    let c = q0.conjugate();
    ((c * dq).vector() * T::TWO, (c * ddq).vector() * T::TWO)
}

/// The motion at time `t` of a curve defined per segment by the rotation `seg(i, u)` over
/// `track` ([`KeyframeTrack::on_segments`]), with numerical derivatives ([`body_rates`]) in
/// the segment's own parameter, converted to time.
pub(crate) fn motion_segments<T: Real>(
    track: &KeyframeTrack<T>,
    t: T,
    seg: impl Fn(usize, T) -> Quat<T>,
) -> Result<Motion<T>, Error> {
    track.on_segments(t, Motion::at_rest, |i, u| {
        let (w, a) = body_rates(|x| seg(i, x), u);
        let dt = track.times()[i + 1] - track.times()[i];
        Motion::from_body_per_u(seg(i, u), w, a, dt)
    })
}
