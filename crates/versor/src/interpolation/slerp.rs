//! Spherical linear interpolation of quaternions ([`Quat::slerp`]) and its relatives.

use crate::kernels::backend::slerp::{chord_squares, combine, negate_if_less, sorted_pair, widen};
use crate::kernels::trig::{self, Precision};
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
    /// tiny and large angles alike (the usual `acos(a . b)` loses half the digits near 0), and
    /// `sin(phi)` as `|a - b| |a + b| / 2`, so the weights are accurate without any small-angle
    /// threshold. Identical inputs (`phi = 0`) return `self`; antipodal inputs (`b = -a`, the
    /// same rotation) also return `self`. `t = 0` gives `self` and `t = 1` gives `other`
    /// (possibly negated) exactly. `t` outside [0, 1] extrapolates along the same great
    /// circle, normalised: the angles `(1 - t) phi` and `t phi` are rounded separately, so the
    /// rotation's angle is off by about `eps |t phi|` (for `|t|` beyond about `1e15` it is not
    /// determined at all), which would otherwise show in the norm too. From `|t| = MAX / phi`
    /// on, where `t phi` overflows (only for `phi > 1`, rotations by more than two radians),
    /// the result is NaN ([`try_slerp`](Self::try_slerp) reports it). Inputs should be unit
    /// quaternions; the result is unit to a few ulps. The
    /// `atan2` and the two sines are versor's own polynomial kernels (`kernels/trig`: about an
    /// ulp in `f64`, worst measured 1.34 ulp for `atan2` and 0.79 for `sin`; library calls only
    /// for sines beyond `pi/2`, i.e. extrapolation). In `f32` the whole formula is evaluated in
    /// `f64` and each coefficient is rounded once, which is both faster and more accurate
    /// than `f32` arithmetic. For `0 < t < 1` and well-scaled inputs (the larger squared
    /// chord between `2^-100` and `2^100`) the `f32` weights come from the squared chords
    /// alone, by a rational `atan` of degree 4 over 4 without reduction and the sine
    /// polynomial as `sin(x) / x` (`trig::slerp_weights_for_f32`: no square root, no table,
    /// one division; relative error of the weights at most 2.6e-11, measured against
    /// double-double); elsewhere by the shorter `f32` polynomials of the kernels above
    /// (relative errors near `1e-10`).
    /// Either way the `f32` results are the correctly rounded values of the formula except
    /// within about `1e-10` of a tie (measured: at most 0.2502 `f32::EPSILON` from the `f64`
    /// formula, against 0.25 for exact rounding). Non-finite input or `t` gives NaN; see
    /// [`try_slerp`](Self::try_slerp).
    ///
    /// Computed as `SlerpArc::new(self, other).at(t)`: for many `t` between the same two
    /// rotations, make the [`SlerpArc`] once (the chords, the angle and its sine are then
    /// computed once) and call [`SlerpArc::at`] for each.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let a = Quat::IDENTITY;
    /// let b = Quat::from_rotation_z(core::f64::consts::FRAC_PI_2);
    /// let mid = a.slerp(b, 0.5);
    /// assert!(mid.eq_rotation(Quat::from_rotation_z(core::f64::consts::FRAC_PI_4), 1e-15));
    /// ```
    #[inline]
    pub fn slerp(self, other: Self, t: T) -> Self {
        SlerpArc::new(self, other).at(t)
    }

    /// [`slerp`](Self::slerp) that reports bad input instead of returning NaN.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if `t` or a coefficient is NaN or infinite, or `|t|` is so large
    /// that the angle `t phi` overflows (see [`slerp`](Self::slerp)); [`Error::ZeroNorm`] if
    /// either quaternion is zero.
    pub fn try_slerp(self, other: Self, t: T) -> Result<Self, Error> {
        if !t.is_finite() {
            return Err(Error::NonFinite);
        }
        let a = self.try_normalize()?;
        let b = other.try_normalize()?;
        let q = a.slerp(b, t);
        if q.is_finite() {
            Ok(q)
        } else {
            Err(Error::NonFinite)
        }
    }

    /// Slerp along the great circle from `self` to `other` exactly as given, without the sign
    /// flip: when `self . other < 0` this is the *long way* round (a rotation by more than
    /// half a turn). Antipodal inputs (`other = -self`: a full turn, whose plane is undefined)
    /// return `self` for every `t`; nearly antipodal ones are ill-conditioned (the plane of the
    /// turn is barely determined) and lose accuracy in proportion to `1 / |self + other|`.
    pub fn slerp_long(self, other: Self, t: T) -> Self {
        self.slerp_arc(other, t, Arc::AsGiven)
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

    /// The slerp formula between `self` and `b` for every input (see [`Arc`] for which arc),
    /// with the kernels that fall back to the library functions: `f32` quaternions are
    /// interpolated in `f64` (exact conversions, one rounding at the end).
    ///
    /// The shorter arc is the one with the shorter chord: `-b` when `|a + b| < |a - b|`, which
    /// in exact arithmetic is `a . b < 0` (`|a + b|^2 - |a - b|^2 = 4 a . b` for any `a`, `b`)
    /// and only differs within rounding of `a . b = 0`, where both arcs have the same length.
    /// With chords `d = |a - b'|`, `m = |a + b'|` to the chosen end `b'`: `phi = 2 atan2(d,
    /// m)`, and `sin(phi) = 2 sin(phi/2) cos(phi/2) = d m / 2` for unit `a`, `b`, which stays
    /// accurate near `phi = pi` where `sin(fl(phi))` would lose everything.
    #[inline]
    fn slerp_arc(self, b: Self, t: T, arc: Arc) -> Self {
        let precision = precision::<T>();
        let shortest = arc == Arc::Shorter;
        let (a64, b64, t64) = (to_f64(self), to_f64(b), t.to_f64());
        let [d2, m2] = chord_squares(a64, b64);
        let flip = shortest && m2 < d2;
        // Chords from self to the chosen end (b or -b) and to its opposite: the smaller and
        // the larger square, with a NaN square kept in one of the two.
        let [d2, m2] = if shortest {
            sorted_pair(d2, m2)
        } else {
            [d2, m2]
        };
        let (d, m, d2, m2) = if precision == Precision::F32
            || (d2 >= f64::MIN_POSITIVE && m2 >= f64::MIN_POSITIVE && d2 + m2 <= f64::MAX)
        {
            // f32 operands cannot overflow or underflow these squares in f64.
            (d2.sqrt(), m2.sqrt(), d2, m2)
        } else {
            let (a, b) = (Quat::from_array(a64), Quat::from_array(b64));
            let (diff, sum) = (a - b, a + b);
            let (d, m) = if flip {
                (sum.length(), diff.length())
            } else {
                (diff.length(), sum.length())
            };
            // Squares with the same ratio that neither underflow nor overflow, for the atan2
            // kernel's interval choice (used only when both lengths are positive and finite).
            let sc = 1.0 / d.max(m);
            (d, m, (d * sc) * (d * sc), (m * sc) * (m * sc))
        };
        if d == 0.0 || m == 0.0 {
            // Identical (the arc is empty) or antipodal (the great circle is undefined): self
            // is the answer for every t.
            return self;
        }
        if t == T::ZERO {
            return self;
        }
        if t == T::ONE {
            return if flip { -b } else { b };
        }
        let b64 = if flip { b64.map(|c| -c) } else { b64 };
        let q = if d < TINY_ANGLE * m {
            // phi below 2^-500 (chords only the interior formula's `n2 >= MIN_POSITIVE`
            // excludes, e.g. a subnormal difference): sin(s phi) / sin(phi) = s to within
            // phi^2 / 6, far below an ulp, while 1 / sin(phi) would overflow and the sines
            // be subnormal.
            core::array::from_fn(|k| a64[k] * (1.0 - t64) + b64[k] * t64)
        } else {
            Self::shoemake_weights(a64, b64, [d, m, d2, m2], t64, shortest)
        };
        if t64 > 0.0 && t64 < 1.0 {
            return from_f64(q);
        }
        // Extrapolation: the two angles are rounded separately, each off by about
        // `eps |t phi|`, which leaves the norm off by as much (1e-4 at `t = 4e11`); the
        // direction is kept and the norm restored.
        let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        if n > 0.0 && n.is_finite() {
            from_f64(q.map(|c| c / n))
        } else {
            from_f64(q)
        }
    }

    /// Shoemake's `a sin((1 - t) phi) / sin(phi) + b sin(t phi) / sin(phi)` in `f64` from
    /// the chords `d = |a - b|`, `m = |a + b|` and their squares (`phi / 2 = atan2(d, m)`,
    /// `sin(phi) = d m / 2`), on the shorter arc's octant when `shortest`.
    fn shoemake_weights(
        a64: [f64; 4],
        b64: [f64; 4],
        [d, m, d2, m2]: [f64; 4],
        t64: f64,
        shortest: bool,
    ) -> [f64; 4] {
        let precision = precision::<T>();
        let inv_s = 2.0 / (d * m);
        let half = if shortest {
            trig::atan2_first_octant_of_roots(d, m, d2, m2, precision)
        } else {
            trig::atan2_of_roots(d, m, d2, m2, precision)
        };
        // phi = 2 half; the factor 2 is applied last (exact), so that the angles overflow
        // only where (1 - t) phi or t phi does.
        let [sa, sb] = trig::sin_pair([2.0 * ((1.0 - t64) * half), 2.0 * (t64 * half)], precision);
        match precision {
            Precision::F32 => {
                core::array::from_fn(|k| a64[k] * (sa * inv_s) + b64[k] * (sb * inv_s))
            }
            Precision::F64 => combine(a64, b64, sa, sb, inv_s),
        }
    }
}

/// The shorter arc from one rotation to another, prepared for [`Quat::slerp`] at many
/// parameters: `SlerpArc::new(a, b).at(t)` is `a.slerp(b, t)`, bit for bit (it is how
/// `slerp` is computed).
///
/// [`new`](Self::new) does the work that depends only on the pair: the squared chords
/// `|a - b|^2` and `|a + b|^2`, which choose the end `b' = +-b` of the shorter arc, and in
/// `f64` the half angle `phi / 2 = atan2(|a - b'|, |a + b'|)` and `1 / sin(phi) =
/// 2 / (|a - b'| |a + b'|)`; [`at`](Self::at) then costs the two sines of Shoemake's formula
/// `a sin((1 - t) phi) / sin(phi) + b' sin(t phi) / sin(phi)` and the sum. (In `f32` the
/// weights come from the squared chords and `t` together, so `new` keeps the chords.) Pairs
/// and parameters outside slerp's interior domain (identical or antipodal ends, badly scaled
/// or non-finite input, `t` not in (0, 1)) take slerp's general formula in `at`. Precision,
/// edge cases and conventions: those of [`Quat::slerp`].
///
/// ```
/// use versor::{Quat, SlerpArc};
/// let (a, b) = (Quat::from_rotation_x(0.3), Quat::from_rotation_y(2.0));
/// let arc = SlerpArc::new(a, b);
/// for t in [0.0, 0.25, 0.5, 1.0, 1.5] {
///     assert_eq!(arc.at(t), a.slerp(b, t));
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlerpArc<T> {
    /// The ends as given, for the general formula.
    a: Quat<T>,
    b: Quat<T>,
    /// What the interior formula needs of the pair; `None` outside its domain.
    interior: Option<Interior>,
}

/// The pair's part of [`Quat::slerp`]'s interior formula, in `f64`, by the precision of the
/// quaternions.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Interior {
    /// `a`, the end of the shorter arc `b'`, `phi / 2` and `1 / sin(phi)`.
    F64 {
        a: [f64; 4],
        b: [f64; 4],
        half: f64,
        inv_s: f64,
    },
    /// `a`, `b` as given, the squared chords to `b` and `-b` (`d2`, `m2`) and the smaller and
    /// larger of them (`n2`, `x2`), the inputs of `trig::slerp_weights_for_f32`.
    F32 {
        a: [f64; 4],
        b: [f64; 4],
        d2: f64,
        m2: f64,
        n2: f64,
        x2: f64,
    },
}

impl<T: Real> SlerpArc<T> {
    /// The shorter arc from `a` (at `t = 0`) to `b` (at `t = 1`, possibly negated); see
    /// [`Quat::slerp`]. Never fails: pairs outside the interior formula's domain are kept
    /// for the general one.
    #[inline]
    pub fn new(a: Quat<T>, b: Quat<T>) -> Self {
        let precision = precision::<T>();
        let (a64, b64) = (to_f64(a), to_f64(b));
        // Squared chords to b and to -b; the shorter one leads to the end of the shorter arc.
        let [d2, m2] = chord_squares(a64, b64);
        let [n2, x2] = sorted_pair(d2, m2);
        // The interior pairs: n2 positive and normal (not identical inputs), and x2 small
        // enough that nothing overflows (f64) or within the f32 kernel's range; false for
        // NaN.
        let in_range = n2 >= f64::MIN_POSITIVE
            && match precision {
                Precision::F32 => {
                    let (lo, hi) = trig::SLERP_F32_X2_RANGE;
                    x2 >= lo && x2 <= hi
                }
                Precision::F64 => x2 <= 0.5 * f64::MAX,
            };
        let interior = in_range.then(|| match precision {
            Precision::F32 => Interior::F32 {
                a: a64,
                b: b64,
                d2,
                m2,
                n2,
                x2,
            },
            Precision::F64 => {
                let b = negate_if_less(b64, m2, d2);
                let (n, x) = (n2.sqrt(), x2.sqrt());
                Interior::F64 {
                    a: a64,
                    b,
                    // 1 / sin(phi) = 2 / (|a - b'| |a + b'|), independent of the atan2.
                    inv_s: 2.0 / (n * x),
                    half: trig::atan2_first_octant_in_range(n, x, n2, x2, precision),
                }
            }
        });
        Self { a, b, interior }
    }

    /// The rotation a fraction `t` of the way along the arc: [`Quat::slerp`] of its ends,
    /// bit for bit.
    #[inline]
    pub fn at(&self, t: T) -> Quat<T> {
        let t64 = t.to_f64();
        match self.interior {
            // 0 < t < 1 (false for NaN).
            Some(Interior::F64 { a, b, half, inv_s }) if t > T::ZERO && t < T::ONE => {
                // 0 < t < 1 and half <= pi/4 (to within its rounding) put both in
                // [0, 1.5708].
                let [sa, sb] = trig::sin_pair_first_quadrant(
                    [(2.0 - 2.0 * t64) * half, (2.0 * t64) * half],
                    Precision::F64,
                );
                from_f64(combine(a, b, sa, sb, inv_s))
            }
            Some(Interior::F32 {
                a,
                b,
                d2,
                m2,
                n2,
                x2,
            }) if t > T::ZERO && t < T::ONE => {
                // The end of the shorter arc as the sign of b's weight.
                let [wa, wb] = trig::slerp_weights_for_f32(d2, m2, n2, x2, t64);
                from_f64([
                    a[0] * wa + b[0] * wb,
                    a[1] * wa + b[1] * wb,
                    a[2] * wa + b[2] * wb,
                    a[3] * wa + b[3] * wb,
                ])
            }
            _ => {
                let [ax, ay, az, aw] = self.a.to_array();
                let [bx, by, bz, bw] = self.b.to_array();
                slerp_beyond_interior(ax, ay, az, aw, bx, by, bz, bw, t)
            }
        }
    }
}

/// [`Quat::slerp`] for the inputs outside its interior domain: `t` at or beyond the ends of
/// `[0, 1]` (the endpoints exactly, extrapolation, whose sines need the library beyond
/// `pi/2`), identical or antipodal inputs, chords whose squares underflow or overflow,
/// non-finite input. Out of line, so that `slerp` itself stays small, and with the
/// coefficients as scalars, which are passed in registers (a quaternion would be passed
/// through memory, stored by `slerp` on its path to the interior formula as well).
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn slerp_beyond_interior<T: Real>(
    ax: T,
    ay: T,
    az: T,
    aw: T,
    bx: T,
    by: T,
    bz: T,
    bw: T,
    t: T,
) -> Quat<T> {
    Quat::new(ax, ay, az, aw).slerp_arc(Quat::new(bx, by, bz, bw), t, Arc::Shorter)
}

/// Below this ratio of the chords `|a - b| / |a + b|` (`phi / 2`), slerp's weights are
/// `1 - t` and `t` to within an ulp (see [`Quat::slerp_arc`]).
const TINY_ANGLE: f64 = 3.054936363499605e-151; // 2^-500

/// Which of the two arcs between the rotations [`Quat::slerp_arc`] follows.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Arc {
    /// The shorter arc: towards `b` or `-b`, whichever is nearer ([`Quat::slerp`]).
    Shorter,
    /// The arc towards `b` as given, the long way round if `a . b < 0`
    /// ([`Quat::slerp_long`]).
    AsGiven,
}

/// The precision of the kernels for `T`.
#[inline(always)]
fn precision<T: Real>() -> Precision {
    Precision::for_epsilon(T::EPSILON.to_f64())
}

/// `q` as `[x, y, z, w]` in `f64` (exact).
#[inline(always)]
fn to_f64<T: Real>(q: Quat<T>) -> [f64; 4] {
    let c = [q.x, q.y, q.z, q.w];
    match precision::<T>() {
        // The values are f32 already (f32 -> f64 -> f32 is the identity).
        Precision::F32 => widen(c.map(|c| c.to_f64() as f32)),
        Precision::F64 => [q.x.to_f64(), q.y.to_f64(), q.z.to_f64(), q.w.to_f64()],
    }
}

/// `q` rounded to `T` (once, for `f32`; the identity for `f64`).
#[inline(always)]
fn from_f64<T: Real>(q: [f64; 4]) -> Quat<T> {
    Quat::new(
        T::from_f64(q[0]),
        T::from_f64(q[1]),
        T::from_f64(q[2]),
        T::from_f64(q[3]),
    )
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::Vec3;

    /// Found by the `interpolation` fuzzer: `try_slerp` at `t = 1e308` returned NaN (`2 t`
    /// overflowed before the product with the angle). The angle is now `2 (t half)`, finite
    /// up to `|t| = MAX / phi`; beyond, `try_slerp` is `NonFinite`.
    #[test]
    fn regression_fuzz_try_slerp_where_the_angle_overflows() {
        let a = Quat::IDENTITY;
        let b = Quat::from_rotation_z(1.0f64); // phi = 1/2
        for t in [9.999999999999805e307, f64::MAX, -f64::MAX, 1e300] {
            assert!(a.try_slerp(b, t).unwrap().is_finite(), "{t}");
        }
        let far = Quat::from_rotation_z(3.0f64); // phi = 3/2: t phi overflows at MAX
        assert_eq!(a.try_slerp(far, f64::MAX), Err(Error::NonFinite));
        assert!(a.slerp(far, f64::MAX).x.is_nan());
    }

    /// Found by the `interpolation` fuzzer: an `f32` slerp extrapolated to `t = -3.8e11` had
    /// `|q|^2 = 0.99988` (the two angles rounded separately in `f64`); extrapolation is now
    /// normalised, in both precisions.
    #[test]
    fn regression_fuzz_extrapolation_stays_unit() {
        let a = Quat::from_rotation_x(0.3f64);
        let b = Quat::from_rotation_y(1.2f64);
        for t in [-3.8e11, -1e6, -2.5, 3.5, 1e3, 1e9, 1e14] {
            let q = a.slerp(b, t);
            assert!(
                (q.length() - 1.0).abs() < 4.0 * f64::EPSILON,
                "{t}: {}",
                q.length()
            );
            let q = Quat::<f32>::from_rotation_x(0.3).slerp(Quat::from_rotation_y(1.2), t as f32);
            assert!(
                (q.length() - 1.0).abs() < 4.0 * f32::EPSILON,
                "{t}: {}",
                q.length()
            );
        }
        // The direction is the extrapolated one: at t = 2 on one axis, twice the turn.
        let z = |a: f64| Quat::from_rotation_z(a);
        assert!(z(0.0).slerp(z(0.4), 2.0).eq_rotation(z(0.8), 1e-15));
        assert!(z(0.0).slerp(z(0.4), -3.0).eq_rotation(z(-1.2), 1e-15));
    }

    /// Found by the `interpolation` fuzzer (a Catmull-Rom control point): two rotations a
    /// subnormal `6e-313` apart, whose squared chord underflows, gave `1 / sin(phi) = inf`
    /// and a NaN slerp; below `phi = 2^-500` the weights are `1 - t` and `t`.
    #[test]
    fn regression_fuzz_slerp_across_a_subnormal_difference() {
        let a = Quat::IDENTITY;
        let b = Quat::new(-6.32129111274e-313, 0.0, 0.0, 1.0);
        for t in [7e-286, 1e-20, 0.3, 0.5, 1.0 - 1e-16, -2.0, 1e10] {
            let q = a.slerp(b, t);
            assert!((q.length() - 1.0).abs() < 4.0 * f64::EPSILON, "{t}: {q:?}");
            let want = -6.32129111274e-313 * t;
            assert!(
                (q.x - want).abs() <= 1e-15 * want.abs() + 1e-323,
                "{t}: {q:?}"
            );
        }
        assert_eq!(a.slerp(b, 1.0), b);
    }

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
        // Non-finite input or t gives NaN, in both precisions.
        let inf = Quat::new(f64::INFINITY, 0.0, 0.0, 1.0);
        assert!(a.slerp(inf, 0.5).is_nan() && a.slerp(near, f64::NAN).is_nan());
        let a32 = Quat::from_rotation_x(0.7f32);
        let inf32 = Quat::new(f32::INFINITY, 0.0, 0.0, 1.0);
        assert!(a32.slerp(inf32, 0.5).is_nan() && a32.slerp(a32 * 1.5, f32::NAN).is_nan());
        assert_eq!(a32.slerp(-a32, 0.3), a32);
        assert_eq!(a32.slerp(a32, 0.3), a32);
        assert_eq!(
            a.try_slerp(Quat::new(0.0, 0.0, 0.0, 0.0), 0.5),
            Err(Error::ZeroNorm)
        );
    }

    /// The textbook formula with the library functions, in f64, as a reference.
    fn slerp_library(a: Quat<f64>, b: Quat<f64>, t: f64) -> Quat<f64> {
        let b = if a.dot(b) < 0.0 { -b } else { b };
        let (d, m) = ((a - b).length(), (a + b).length());
        let phi = 2.0 * d.atan2(m);
        let s = d * m * 0.5;
        a * (((1.0 - t) * phi).sin() / s) + b * ((t * phi).sin() / s)
    }

    #[test]
    fn kernels_match_the_library_formula() {
        let mut next = uniform(99);
        let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
        for k in 0..20000 {
            let a = Quat::new(next(), next(), next(), next()).normalize();
            // Random pairs, and close pairs (angles down to 1e-9) for the small-angle case.
            let b = if k % 2 == 0 {
                Quat::new(next(), next(), next(), next()).normalize()
            } else {
                let e = 1e-9f64.powf(next().abs());
                (a + Quat::new(next(), next(), next(), next()) * e).normalize()
            };
            let t = (next() + 1.0) / 2.0;
            let (got, want) = (a.slerp(b, t), slerp_library(a, b, t));
            worst64 = worst64.max(got.max_abs_diff(want) / f64::EPSILON);
            // f32: the f64 formula of the f32 inputs, rounded, up to half an f32 ulp (1 eps
            // of 1) and the f64 rounding.
            let n = |q: Quat<f64>| Quat::new(q.x as f32, q.y as f32, q.z as f32, q.w as f32);
            let (a32, b32) = (n(a), n(b));
            let wide = |q: Quat<f32>| Quat::new(q.x as f64, q.y as f64, q.z as f64, q.w as f64);
            let want32 = slerp_library(wide(a32), wide(b32), t as f32 as f64);
            let got32 = wide(a32.slerp(b32, t as f32));
            worst32 = worst32.max(got32.max_abs_diff(want32) / f32::EPSILON as f64);
        }
        // Measured: 2 eps (f64: both sides round, the reference's library calls too) and 0.25
        // eps (f32: the rounding of the result, half an f32 ulp of components below 1).
        assert!(worst64 <= 2.5, "f64 {worst64} eps");
        assert!(worst32 <= 0.3, "f32 {worst32} eps");
    }

    use crate::testing::rng::uniform;

    /// The f32 slerp against the f64 library formula of the same f32 inputs (about 1e-16
    /// from exact, far below an f32 ulp): random pairs, close pairs (angles down to 1e-7 rad),
    /// nearly antipodal ones (the shorter arc is then as short), pairs near a quarter turn
    /// apart on the sphere (`a . b` near 0, the longest shorter arcs), and `t` near 0, near 1
    /// and between. Returns the worst error in units of `f32::EPSILON` (the spacing at 1) and
    /// in ulps of the components of size at least 1/8 (smaller ones come from cancellation
    /// between the two terms, whose relative errors of about 3e-11 are then up to a few of
    /// their ulps).
    fn worst_f32() -> (f64, f64) {
        let mut next = uniform(77);
        let n = |q: Quat<f64>| Quat::new(q.x as f32, q.y as f32, q.z as f32, q.w as f32);
        let wide = |q: Quat<f32>| Quat::new(q.x as f64, q.y as f64, q.z as f64, q.w as f64);
        let (mut abs, mut ulps) = (0.0f64, 0.0f64);
        for k in 0..200000 {
            let a = Quat::new(next(), next(), next(), next()).normalize();
            let r = Quat::new(next(), next(), next(), next());
            let e = 1e-7f64.powf(next().abs());
            let b = match k % 4 {
                0 => r.normalize(),
                1 => (a + r * e).normalize(),
                2 => (-a + r * e).normalize(),
                // Orthogonal to a, then tilted a little.
                _ => ((r - a * a.dot(r)).normalize() + a * (e * next())).normalize(),
            };
            let t = match k % 3 {
                0 => (next() + 1.0) / 2.0,
                1 => 2f64.powf(-30.0 * next().abs()),
                _ => 1.0 - 2f64.powf(-24.0 * next().abs()),
            } as f32;
            let (a32, b32) = (n(a), n(b));
            if !(t > 0.0 && t < 1.0) || a32.slerp(b32, 0.5) == a32 {
                continue;
            }
            let want = slerp_library(wide(a32), wide(b32), t as f64);
            let got = wide(a32.slerp(b32, t));
            abs = abs.max(got.max_abs_diff(want) / f32::EPSILON as f64);
            for (g, w) in [
                (got.x, want.x),
                (got.y, want.y),
                (got.z, want.z),
                (got.w, want.w),
            ] {
                if w.abs() >= 0.125 {
                    let ulp = f32::EPSILON as f64 * 2f64.powi(w.abs().log2().floor() as i32);
                    ulps = ulps.max((g - w).abs() / ulp);
                }
            }
        }
        (abs, ulps)
    }

    #[test]
    fn f32_accuracy() {
        // Measured (200 000 cases): 0.25015 eps and 0.50034 ulp: the f32 results are the
        // correctly rounded values of the f64 formula except within about 3e-11 (relative)
        // of a tie.
        let (abs, ulps) = worst_f32();
        assert!(abs <= 0.2505 && ulps <= 0.5005, "{abs} eps, {ulps} ulp");
    }

    fn bits64(q: Quat<f64>) -> [u64; 4] {
        [q.x, q.y, q.z, q.w].map(f64::to_bits)
    }

    /// `slerp`'s interior formula (the in-range kernels, the lane combination) gives the bits
    /// of the general formula (`slerp_arc`, the kernels with the library fallback) wherever it
    /// is taken, in `f64`: random, close, nearly antipodal and badly scaled pairs, `t` in
    /// (0, 1). (The `f32` interior formula is a different algorithm, the rational kernel;
    /// `f32_accuracy` checks it against the library formula.)
    #[test]
    fn interior_formula_matches_the_general_one() {
        let mut next = uniform(5);
        for k in 0..40000 {
            let mut rand = || Quat::new(next(), next(), next(), next());
            let a = rand().normalize();
            let r = rand();
            let e = 1e-9f64.powf(r.x.abs());
            let b = match k % 5 {
                0 | 1 => r.normalize(),
                2 => (a + rand() * e).normalize(),
                3 => (-a + rand() * e).normalize(),
                // Far from unit: the fast path's bounds on the squares (and f64 beyond them).
                _ => r * [1e-160, 1e-150, 1e150, 1e160][k / 5 % 4],
            };
            let a = if k % 5 == 4 { a * 1e-3 } else { a };
            let t = (next() + 1.0) / 2.0;
            assert_eq!(
                bits64(a.slerp(b, t)),
                bits64(a.slerp_arc(b, t, Arc::Shorter)),
                "{a:?} {b:?} {t}"
            );
        }
    }

    /// The in-range kernels of the interior formula give the bits of the general ones on their
    /// domains (`0 <= y <= x`, `x` within [TINY, HUGE]; sine arguments in [0, 1.5708]).
    #[test]
    fn in_range_kernels_match_the_general_ones() {
        let mut next = uniform(17);
        for k in 0..100000 {
            let x = 10f64.powf(40.0 * next());
            let y = x * if k % 3 == 0 {
                10f64.powf(-20.0 * next().abs())
            } else {
                next().abs()
            };
            let (y2, x2) = (y * y, x * x);
            for p in [Precision::F64, Precision::F32] {
                assert_eq!(
                    trig::atan2_first_octant_in_range(y, x, y2, x2, p).to_bits(),
                    trig::atan2_of_roots(y, x, y2, x2, p).to_bits()
                );
            }
            // The sines' range, 1.5708 (pi/2 rounded up a little).
            let top = 15708.0 / 10000.0;
            let s = [next().abs() * top, next().abs() * top];
            // The ends, and the sine / cosine boundary at pi/4 (the lanes' polynomials).
            let q = core::f64::consts::FRAC_PI_4;
            let (below, above) = (
                f64::from_bits(q.to_bits() - 1),
                f64::from_bits(q.to_bits() + 1),
            );
            let s = match k {
                0 => [0.0, top],
                1 => [q, above],
                2 => [below, q],
                3 => [above, 1e-300],
                _ => s,
            };
            for p in [Precision::F64, Precision::F32] {
                assert_eq!(
                    trig::sin_pair_first_quadrant(s, p).map(f64::to_bits),
                    trig::sin_pair(s, p).map(f64::to_bits)
                );
            }
        }
    }

    /// The SSE2 chords are the scalar pairwise sums, bit for bit; the sign choice negates
    /// exactly when `m2 < d2` (not for a NaN).
    #[test]
    fn chords_and_the_sign_choice() {
        let mut next = uniform(23);
        let sq = |q: Quat<f64>| (q.x * q.x + q.y * q.y) + (q.z * q.z + q.w * q.w);
        for _ in 0..10000 {
            let a = Quat::new(next(), next(), next(), next()) * 1e3f64.powf(next());
            let b = Quat::new(next(), next(), next(), next());
            let [d2, m2] = chord_squares(a.to_array(), b.to_array());
            assert_eq!(d2.to_bits(), sq(a - b).to_bits());
            assert_eq!(m2.to_bits(), sq(a + b).to_bits());
            let want = if m2 < d2 { -b } else { b };
            let got = Quat::from_array(negate_if_less(b.to_array(), m2, d2));
            assert_eq!(bits64(got), bits64(want));
        }
        let b = Quat::new(1.0, -2.0, 0.0, -0.0);
        let neg = |m2: f64, d2: f64| bits64(Quat::from_array(negate_if_less(b.to_array(), m2, d2)));
        assert_eq!(neg(1.0, 2.0), bits64(-b));
        assert_eq!(neg(2.0, 2.0), bits64(b));
        assert_eq!(neg(f64::NAN, 2.0), bits64(b));
        assert_eq!(neg(1.0, f64::NAN), bits64(b));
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
