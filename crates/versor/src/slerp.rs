//! Spherical linear interpolation of quaternions ([`Quat::slerp`]) and its relatives.

use crate::{Error, Quat, Real};

impl<T: Real> Quat<T> {
    /// Spherical linear interpolation along the shortest arc: the rotation a fraction `t` of the
    /// way from `self` (at `t = 0`) to `other` (at `t = 1`), at constant angular speed.
    ///
    /// Shoemake 1985, "Animating rotation with quaternion curves" (SIGGRAPH), eq. for Slerp:
    /// `slerp(a, b; t) = a sin((1 - t) phi) / sin(phi) + b sin(t phi) / sin(phi)`, with `phi`
    /// the angle between `a` and `b` on the unit 3-sphere (half the rotation angle between them).
    /// `other` is first negated if `a . b < 0`, so the path is the shorter of the two arcs
    /// between the rotations (`phi <= pi/2`).
    ///
    /// Precision: `phi` is computed as `2 atan2(|a - b|, |a + b|)`, accurate to an ulp for
    /// tiny and large angles alike (the usual `acos(a . b)` loses half the digits near 0), so
    /// the weights are accurate without any small-angle threshold. Identical inputs (`phi = 0`)
    /// return `self`; antipodal inputs (`b = -a`, the same rotation) also return `self`.
    /// `t = 0` gives `self` and `t = 1` gives `other` (possibly negated) exactly. `t` outside
    /// [0, 1] extrapolates along the same great circle. Inputs should be unit quaternions; the
    /// result is unit to a few ulps. In `f32` the `atan2` and the two sines are evaluated in
    /// `f64` by polynomials (errors below 1e-13) and rounded once, which is both faster and at
    /// least as accurate as the `f32` library calls (see `fast` in the source). Non-finite input or `t` gives NaN; see
    /// [`try_slerp`](Self::try_slerp).
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let a = Quat::IDENTITY;
    /// let b = Quat::from_rotation_z(core::f64::consts::FRAC_PI_2);
    /// let mid = a.slerp(b, 0.5);
    /// assert!(mid.eq_rotation(Quat::from_rotation_z(core::f64::consts::FRAC_PI_4), 1e-15));
    /// ```
    pub fn slerp(self, other: Self, t: T) -> Self {
        let b = if self.dot(other) < T::ZERO {
            -other
        } else {
            other
        };
        self.slerp_arc(b, t)
    }

    /// [`slerp`](Self::slerp) that reports bad input instead of returning NaN.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if `t` or a coefficient is NaN or infinite; [`Error::ZeroNorm`] if
    /// either quaternion is zero.
    pub fn try_slerp(self, other: Self, t: T) -> Result<Self, Error> {
        if !t.is_finite() {
            return Err(Error::NonFinite);
        }
        let a = self.try_normalize()?;
        let b = other.try_normalize()?;
        Ok(a.slerp(b, t))
    }

    /// Slerp along the great circle from `self` to `other` exactly as given, without the sign
    /// flip: when `self . other < 0` this is the *long way* round (a rotation by more than
    /// half a turn). Antipodal inputs (`other = -self`: a full turn, whose plane is undefined)
    /// return `self` for every `t`; nearly antipodal ones are ill-conditioned (the plane of the
    /// turn is barely determined) and lose accuracy in proportion to `1 / |self + other|`.
    pub fn slerp_long(self, other: Self, t: T) -> Self {
        self.slerp_arc(other, t)
    }

    /// Linear interpolation of the coefficients, `(1 - t) a + t b`, *not* normalised: the
    /// chord through the 4D sphere. Its norm dips below one in the middle (to `cos(phi/2)` for
    /// the 4D angle `phi`), so use [`nlerp`](Self::nlerp) or [`slerp`](Self::slerp) for
    /// rotations. Exact at `t = 0` and `t = 1`; no sign flip.
    #[inline]
    pub fn lerp(self, other: Self, t: T) -> Self {
        if t == T::ONE {
            return other;
        }
        self + (other - self) * t
    }

    /// Normalised lerp along the shorter arc: `(a (1 - t) + b' t) / |...|` with `b' = +-b`
    /// chosen so `a . b' >= 0`.
    ///
    /// The same path as slerp but not at constant speed: it moves fastest in the middle, by up
    /// to a factor `1 / cos(phi/2)` (about 1.17 for a quarter turn, 2 for a half turn). Cheap
    /// (no trigonometry) and exact at the endpoints; the midpoint is the same as slerp's. Never
    /// NaN for unit inputs: the chord between `a` and `b'` never passes through zero.
    #[inline]
    pub fn nlerp(self, other: Self, t: T) -> Self {
        let b = if self.dot(other) < T::ZERO {
            -other
        } else {
            other
        };
        if t == T::ZERO {
            return self;
        }
        if t == T::ONE {
            return b;
        }
        self.lerp(b, t).normalize()
    }

    /// The slerp formula between `self` and `b` as given.
    #[inline]
    fn slerp_arc(self, b: Self, t: T) -> Self {
        let (d, m) = ((self - b).length(), (self + b).length());
        if d == T::ZERO || m == T::ZERO {
            // Identical (the arc is empty) or antipodal (the great circle is undefined): self
            // is the answer for every t.
            return self;
        }
        let phi = T::TWO * fast::atan2_t(d, m);
        // sin(phi) = 2 sin(phi/2) cos(phi/2) = |a - b| |a + b| / 2 (for unit a, b): accurate
        // also near phi = pi, where sin(fl(phi)) would lose everything.
        let s = d * m * T::HALF;
        if t == T::ZERO {
            return self;
        }
        if t == T::ONE {
            return b;
        }
        let wa = fast::sin_t((T::ONE - t) * phi) / s;
        let wb = fast::sin_t(t * phi) / s;
        self * wa + b * wb
    }
}

/// Polynomial kernels for the `f32` transcendental functions of [`Quat::slerp`].
///
/// In `f32`, slerp evaluates its `atan2` and its two sines in `f64` with the polynomials below
/// and rounds once to `f32`, instead of calling the platform's `atan2f` and `sinf` (which
/// dominate its time). The polynomials are least-squares fits on Chebyshev nodes (made with
/// numpy and checked with mpmath at 40 digits): relative errors below 3e-14 (`atan`) and
/// 1.2e-13 (`sin`), a million times smaller than an `f32` ulp, so the `f32` results are the
/// correctly rounded values up to rare ties, at least as accurate as the library calls.
/// Arguments outside the polynomials' ranges (`|x| > pi/2` for `sin`), and non-finite or
/// zero-by-zero ones for `atan2`, go to the library functions. `f64` always uses the library
/// functions. (The same kernels measured no faster than glibc's `atan2f` in
/// [`Quat::to_euler`] and slower than its `sincosf` in `EulerAngles::to_quat`, so those keep
/// the library calls; `BENCHMARKS.md`.)
pub(crate) mod fast {
    use crate::Real;

    /// `atan(u) / u` as a polynomial in `u^2`, for `|u| <= tan(pi/8)`.
    const ATAN: [f64; 9] = [
        0.9999999999999735,
        -0.33333333330819787,
        0.19999999606829072,
        -0.1428569051190934,
        0.11110387018202482,
        -0.09078416096726594,
        0.0756386587809759,
        -0.05875077223165205,
        0.030670622051765205,
    ];
    /// `sin(x) / x` as a polynomial in `x^2`, for `|x| <= pi/2`.
    const SIN: [f64; 7] = [
        0.9999999999999397,
        -0.16666666666431704,
        0.008333333318731508,
        -0.0001984126640639748,
        2.755693145431038e-06,
        -2.5029506042926483e-08,
        1.5401177134735924e-10,
    ];
    /// The range of the `sin` polynomial (pi/2 rounded up a little).
    const HALF_PI_RANGE: f64 = 1.5709;

    /// The polynomial `sum c[k] z^k` by Estrin's scheme (pairs, then pairs of pairs, with
    /// `z^2`, `z^4`, `z^8`): the same terms as Horner's rule in about half the dependent
    /// steps, which is what bounds a call's latency.
    #[inline(always)]
    fn horner<const N: usize>(z: f64, c: &[f64; N]) -> f64 {
        let z2 = z * z;
        let z4 = z2 * z2;
        let pair = |k: usize| {
            if k + 1 < N {
                c[k] + c[k + 1] * z
            } else if k < N {
                c[k]
            } else {
                0.0
            }
        };
        let quad = |k: usize| pair(k) + pair(k + 2) * z2;
        let low = quad(0) + quad(4) * z4;
        if N > 8 {
            low + quad(8) * (z4 * z4)
        } else {
            low
        }
    }

    /// Whether `T` is `f32` (a constant after monomorphisation).
    #[inline(always)]
    pub(crate) fn is_f32<T: Real>() -> bool {
        core::mem::size_of::<T>() == 4
    }

    /// Four-quadrant `atan2(y, x)` in `f64` with the `atan` polynomial: `r = min / max` of
    /// `|y|, |x|` in [0, 1], reduced to `|u| <= tan(pi/8)` by `atan(r) = pi/4 + atan((n - d) /
    /// (n + d))`, then reflected into the quadrant. Zero by zero and non-finite ratios go to
    /// the library function (so signed zeros, infinities and NaN behave as specified there).
    #[inline]
    pub(crate) fn atan2(y: f64, x: f64) -> f64 {
        let (ax, ay) = (x.abs(), y.abs());
        let swap = ay > ax;
        let (n, d) = if swap { (ax, ay) } else { (ay, ax) };
        const TAN_PI_8: f64 = 0.41421356237309503;
        let big = n > TAN_PI_8 * d;
        let u = if big { (n - d) / (n + d) } else { n / d };
        if u.is_nan() {
            return Real::atan2(y, x);
        }
        let a = u * horner(u * u, &ATAN);
        let mut a = if big {
            core::f64::consts::FRAC_PI_4 + a
        } else {
            a
        };
        if swap {
            a = core::f64::consts::FRAC_PI_2 - a;
        }
        if x.is_sign_negative() {
            a = core::f64::consts::PI - a;
        }
        a.copysign(y)
    }

    /// `y.atan2(x)`; in `f32` through [`atan2`] in `f64`.
    #[inline]
    pub(crate) fn atan2_t<T: Real>(y: T, x: T) -> T {
        if is_f32::<T>() {
            T::from_f64(atan2(y.to_f64(), x.to_f64()))
        } else {
            y.atan2(x)
        }
    }

    /// `x.sin()`; in `f32` through the `sin` polynomial in `f64` where `|x| <= pi/2`.
    #[inline]
    pub(crate) fn sin_t<T: Real>(x: T) -> T {
        let v = x.to_f64();
        if is_f32::<T>() && v.abs() <= HALF_PI_RANGE {
            T::from_f64(v * horner(v * v, &SIN))
        } else {
            x.sin()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vec3;

    #[test]
    fn endpoints_exact_and_constant_speed() {
        let a = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0f64), 0.4).unwrap();
        let b = Quat::from_axis_angle(Vec3::new(-1.0, 0.5, 0.0), 2.0).unwrap();
        assert_eq!(a.slerp(b, 0.0), a);
        assert_eq!(a.slerp(b, 1.0), b);
        let total = a.angle_to(b);
        for k in 1..10 {
            let t = k as f64 / 10.0;
            let q = a.slerp(b, t);
            assert!((q.length() - 1.0).abs() < 4e-16);
            assert!((a.angle_to(q) - t * total).abs() < 1e-14, "{t}");
        }
    }

    #[test]
    fn degenerate_inputs_are_nan_free() {
        let a = Quat::from_rotation_x(0.7f64);
        assert_eq!(a.slerp(a, 0.3), a);
        assert_eq!(a.slerp(-a, 0.3), a);
        assert_eq!(a.slerp_long(-a, 0.3), a);
        let near = Quat::from_rotation_x(0.7 + 1e-12);
        let q = a.slerp(near, 0.5);
        assert!((q.angle_to(a) - 0.5e-12).abs() < 1e-16, "{q:?}");
        let q = a.slerp(-near, 0.5);
        assert!(!q.is_nan());
        assert_eq!(a.try_slerp(a, f64::NAN), Err(Error::NonFinite));
        assert_eq!(
            a.try_slerp(Quat::new(0.0, 0.0, 0.0, 0.0), 0.5),
            Err(Error::ZeroNorm)
        );
    }

    #[test]
    fn fast_kernels_match_the_library() {
        use super::fast;
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..20000 {
            let (y, x) = (next() * 3.0, next() * 3.0);
            let (y, x) = (y * 10f64.powf(next() * 8.0), x * 10f64.powf(next() * 8.0));
            let (got, want) = (fast::atan2(y, x), y.atan2(x));
            // The polynomial is good to about 3e-14 relative: far below an f32 ulp.
            assert!((got - want).abs() <= 5e-14 * want.abs(), "{y} {x}");
            // The f32 result is the f64 library value rounded, up to a rare tie.
            let (y32, x32) = (y as f32, x as f32);
            let want32 = (y32 as f64).atan2(x32 as f64);
            let got32 = fast::atan2_t(y32, x32) as f64;
            assert!((got32 - want32).abs() <= 0.51 * want32.abs() * f32::EPSILON as f64);
            let v = next() * core::f64::consts::FRAC_PI_2;
            let s = fast::sin_t(v as f32);
            let ws = (v as f32 as f64).sin();
            assert!((s as f64 - ws).abs() <= 0.51 * f32::EPSILON as f64 * ws.abs().max(1e-30));
        }
        // Quadrants, signed zeros, infinities and NaN as the library function.
        for (y, x) in [
            (0.0, 1.0),
            (-0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (1.0, -0.0),
            (-1.0, 0.0),
            (0.0, 0.0),
            (-0.0, -0.0),
            (f64::INFINITY, 1.0),
            (1.0, f64::NEG_INFINITY),
            (f64::INFINITY, f64::INFINITY),
            (f64::NAN, 1.0),
            (1.0, f64::NAN),
            (2.0, 2.0),
            (-3.0, -3.0),
        ] {
            let (got, want) = (fast::atan2(y, x), y.atan2(x));
            assert!(
                got == want || (got.is_nan() && want.is_nan()) || (got - want).abs() < 1e-15,
                "{y} {x}: {got} {want}"
            );
            assert_eq!(got.is_sign_negative(), want.is_sign_negative(), "{y} {x}");
        }
        // Outside pi/2 the library function is used.
        assert_eq!(fast::sin_t(3.0f32), 3.0f32.sin());
        assert_eq!(fast::sin_t(0.5f64), 0.5f64.sin());
    }

    #[test]
    fn long_way_goes_round() {
        let a = Quat::IDENTITY;
        let b = -Quat::from_rotation_z(0.5f64); // same rotation as +0.5, opposite sheet
        let short = a.slerp(b, 0.5);
        let long = a.slerp_long(b, 0.5);
        assert!((short.angle() - 0.25).abs() < 1e-15);
        assert!(
            (long.angle() - (core::f64::consts::PI - 0.25)).abs() < 1e-14,
            "{long:?}"
        );
    }
}
