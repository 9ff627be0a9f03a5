//! Spherical linear interpolation of quaternions ([`Quat::slerp`]) and its relatives.

use crate::kernels::trig;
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
    /// circle. Inputs should be unit quaternions; the result is unit to a few ulps. The
    /// `atan2` and the two sines are versor's own polynomial kernels (`trig.rs`: about an ulp
    /// in `f64`, worst measured 1.34 ulp for `atan2` and 0.79 for `sin`; library calls only for
    /// sines beyond `pi/2`, i.e. extrapolation). In `f32` the whole formula is evaluated in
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
    /// ```
    /// use versor::{Quat, Vec3};
    /// let a = Quat::IDENTITY;
    /// let b = Quat::from_rotation_z(core::f64::consts::FRAC_PI_2);
    /// let mid = a.slerp(b, 0.5);
    /// assert!(mid.eq_rotation(Quat::from_rotation_z(core::f64::consts::FRAC_PI_4), 1e-15));
    /// ```
    #[inline]
    pub fn slerp(self, other: Self, t: T) -> Self {
        // The fast path for the usual case, 0 < t < 1 and chords whose squares neither
        // vanish, overflow nor are NaN: every special case is decided by these two
        // predictable tests (the first on t, which is available early), which establish the
        // domains of the unchecked kernels. Everything else (identical or antipodal inputs,
        // the endpoints, extrapolation, non-finite or badly scaled input) goes to the general
        // code, out of line (for either precision behind the C calling convention, so that the
        // operands stay in registers). Both compute the same values in the same order.
        let (a64, b64, t64) = (wide(self), wide(other), t.to_f64());
        let [d2, m2] = chord_squares(a64, b64);
        let [n2, x2] = trig::sorted_pair(d2, m2);
        // f32: the weights from the squares (`trig::slerp_weights_for_f32`: no square
        // roots, one division), the choice of -b as the sign of its weight, and the general
        // code behind the C calling convention (operands kept in registers). Measured 1.20x
        // -> about 0.9x glam's time; callgrind 156 -> 128 instructions.
        if trig::is_f32::<T>() {
            if !(t > T::ZERO && t < T::ONE && f32_kernel_domain(n2, x2)) {
                return self.slerp_general_c(other, t);
            }
            // The end of the shorter arc as the sign of b's weight.
            let [wa, wb] = trig::slerp_weights_for_f32(d2, m2, n2, x2, t64);
            return narrow(a64 * wa + b64 * wb);
        }
        let usual = t > T::ZERO && t < T::ONE && n2 >= f64::MIN_POSITIVE && x2 <= 0.5 * f64::MAX;
        if !usual {
            // The coefficients as scalars, in registers (callgrind 225 -> 214 instructions per
            // slerp, about 5% faster measured back to back).
            return narrow(slerp_general_f64_c(
                a64.x, a64.y, a64.z, a64.w, b64.x, b64.y, b64.z, b64.w, t64,
            ));
        }
        // The end chosen (b or -b), negated off the critical path.
        let b64 = negate_if_less(b64, m2, d2);
        let (n, x) = (n2.sqrt(), x2.sqrt());
        // 1 / sin(phi) = 2 / (|a - b'| |a + b'|), while the atan2 runs.
        let inv_s = 2.0 / (n * x);
        // n2 >= MIN_POSITIVE and x2 <= MAX / 2 put sqrt(x2) within [TINY, HUGE], and n <= x.
        let half = trig::atan2_first_octant_unchecked::<T>(n, x, n2, x2);
        // 0 < t < 1 and half <= pi/4 (to within its rounding) put both in [0, 1.5708].
        let [sa, sb] =
            trig::sin2_first_quadrant_wide::<T>([(2.0 - 2.0 * t64) * half, (2.0 * t64) * half]);
        narrow(combine::<T>(a64, b64, sa, sb, inv_s))
    }

    /// [`slerp`](Self::slerp)'s general code (every input) for `f32`, out of line so that the
    /// fast path stays small enough to be inlined, with the C calling convention: a
    /// `#[repr(C)]` quaternion of four `f32` goes in (and comes back in) two SSE registers on
    /// x86_64 instead of through memory, so the fast path keeps its operands in registers
    /// (with the Rust convention they were stored to the stack for this call and the fast
    /// path read them back from there, a store forwarding at the head of its chain).
    #[cold]
    #[inline(never)]
    extern "C" fn slerp_general_c(self, other: Self, t: T) -> Self {
        self.slerp_arc(other, t, true)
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
        self.slerp_arc(other, t, false)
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

    /// The slerp formula between `self` and `b`; with `shortest`, between `self` and `-b`
    /// when that is the shorter arc. `f32` quaternions are interpolated in `f64` (exact
    /// conversions, one rounding at the end).
    ///
    /// The shorter arc is the one with the shorter chord: `-b` when `|a + b| < |a - b|`, which
    /// in exact arithmetic is `a . b < 0` (`|a + b|^2 - |a - b|^2 = 4 a . b` for any `a`, `b`)
    /// and only differs within rounding of `a . b = 0`, where both arcs have the same length.
    /// Deciding on the chords the formula needs anyway, by swapping them and flipping the sign
    /// of `b`'s weight without a branch, keeps the dot product and a mispredicted branch
    /// (random for random inputs) off the critical path.
    #[inline]
    fn slerp_arc(self, b: Self, t: T, shortest: bool) -> Self {
        let (a64, b64, t64) = (wide(self), wide(b), t.to_f64());
        let [d2, m2] = chord_squares(a64, b64);
        let flip = shortest && m2 < d2;
        // Chords from self to the chosen end (b or -b) and to its opposite: the smaller and
        // the larger square (`trig::sorted_pair`: minpd / maxpd, without the detour of the flag
        // through an integer register into a mask; with a NaN square one of the two stays NaN).
        let [d2, m2] = if shortest {
            trig::sorted_pair(d2, m2)
        } else {
            [d2, m2]
        };
        let (d, m, d2, m2) = if trig::is_f32::<T>()
            || (d2 >= f64::MIN_POSITIVE && m2 >= f64::MIN_POSITIVE && d2 + m2 <= f64::MAX)
        {
            // f32 operands cannot overflow or underflow these squares in f64.
            (d2.sqrt(), m2.sqrt(), d2, m2)
        } else {
            let (diff, sum) = (a64 - b64, a64 + b64);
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
        let b64 = if flip { -b64 } else { b64 };
        if trig::is_f32::<T>() && shortest && t > T::ZERO && t < T::ONE && f32_kernel_domain(d2, m2)
        {
            // slerp's own fast path, for the same values.
            // (d2 <= m2 here, so no sign on the weight: b64 is already the chosen end.)
            let [wa, wb] = trig::slerp_weights_for_f32(d2, m2, d2, m2, t64);
            return narrow(a64 * wa + b64 * wb);
        }
        let (sa, sb, inv_s) = arc_weights::<T>([d, m, d2, m2], t64, shortest);
        narrow(combine::<T>(a64, b64, sa, sb, inv_s))
    }
}

/// [`Quat::slerp`]'s general code for `f64` (`T` is `f64` there, so `wide` and `narrow` are
/// the identity), out of line with the C calling convention and the coefficients as nine
/// scalars: on x86_64 the first eight go in `xmm0` to `xmm7` (and `t` on the stack), so the
/// fast path keeps the quaternions it loaded in registers. With the Rust convention (two
/// quaternions by reference) the fast path stored both to the stack for this call and read
/// them back from there, a store forwarding at the head of its chain.
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
extern "C" fn slerp_general_f64_c(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    t: f64,
) -> Quat<f64> {
    Quat::new(ax, ay, az, aw).slerp_arc(Quat::new(bx, by, bz, bw), t, true)
}

/// `q` converted to `f64` (exactly). On x86_64 an `f32` quaternion is converted explicitly
/// as one vector, two `cvtps2pd` of its halves: left to itself the compiler has also
/// produced four `cvtss2sd` (which keep a false dependency on their destination register
/// from one call to the next) from loads straddling the caller's store of the quaternion
/// (a failed store forwarding), which measured 25 -> 62 ns per slerp.
#[inline(always)]
fn wide<T: Real>(q: Quat<T>) -> Quat<f64> {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    if trig::is_f32::<T>() {
        use safe_arch::{convert_to_m128d_from_lower2_m128, m128, move_high_low_m128};
        // Exact: the values are f32 already (f32 -> f64 -> f32 is the identity).
        let v = m128::from_array([q.x, q.y, q.z, q.w].map(|c| c.to_f64() as f32));
        let [x, y] = convert_to_m128d_from_lower2_m128(v).to_array();
        let [z, w] = convert_to_m128d_from_lower2_m128(move_high_low_m128(v, v)).to_array();
        return Quat::new(x, y, z, w);
    }
    Quat::new(q.x.to_f64(), q.y.to_f64(), q.z.to_f64(), q.w.to_f64())
}

/// `q` rounded to `T` (once, for `f32`; the identity for `f64`).
#[inline(always)]
fn narrow<T: Real>(q: Quat<f64>) -> Quat<T> {
    Quat::new(
        T::from_f64(q.x),
        T::from_f64(q.y),
        T::from_f64(q.z),
        T::from_f64(q.w),
    )
}

/// The squared chords `[|a - b|^2, |a + b|^2]`, each summed pairwise as
/// `(x^2 + y^2) + (z^2 + w^2)` (two adds deep instead of three; the order `slerp` has always
/// used in `f64`, so its `f64` results are unchanged bit for bit).
/// On x86_64 in SSE2 lanes, `(x, y)` and `(z, w)` of a quaternion in one register each: two
/// `subpd`, two `addpd`, four `mulpd`, then the pairs transposed (`[dx^2, sx^2] + [dy^2,
/// sy^2]`, the same for `z`, `w`) and added, ending with both squares in one register, as
/// [`trig::sorted_pair`] and the square roots take them (the compiler's lane-by-lane code
/// took about 40 instructions); elsewhere the same operations on scalars.
#[inline(always)]
fn chord_squares(a: Quat<f64>, b: Quat<f64>) -> [f64; 2] {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    {
        use safe_arch::{
            add_m128d, m128d, mul_m128d, sub_m128d, unpack_high_m128d, unpack_low_m128d,
        };
        let lo = |q: Quat<f64>| m128d::from_array([q.x, q.y]);
        let hi = |q: Quat<f64>| m128d::from_array([q.z, q.w]);
        let (dl, dh) = (sub_m128d(lo(a), lo(b)), sub_m128d(hi(a), hi(b)));
        let (sl, sh) = (add_m128d(lo(a), lo(b)), add_m128d(hi(a), hi(b)));
        let (dl, dh, sl, sh) = (
            mul_m128d(dl, dl),
            mul_m128d(dh, dh),
            mul_m128d(sl, sl),
            mul_m128d(sh, sh),
        );
        // [dx^2 + dy^2, sx^2 + sy^2] and [dz^2 + dw^2, sz^2 + sw^2].
        let l = add_m128d(unpack_low_m128d(dl, sl), unpack_high_m128d(dl, sl));
        let h = add_m128d(unpack_low_m128d(dh, sh), unpack_high_m128d(dh, sh));
        add_m128d(l, h).to_array()
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    {
        let sq = |q: Quat<f64>| (q.x * q.x + q.y * q.y) + (q.z * q.z + q.w * q.w);
        [sq(a - b), sq(a + b)]
    }
}

/// `-b` if `m2 < d2`, else `b`: slerp's choice of the end of the shorter arc from the squared
/// chords `d2 = |a - b|^2`, `m2 = |a + b|^2` (see `slerp_arc`). On x86_64 by a lane mask
/// (`cmpltsd`, `andpd` with the sign bit, two `xorpd`) instead of a flag in an integer
/// register, off the critical path: it is ready long before the weights.
#[inline(always)]
fn negate_if_less(b: Quat<f64>, m2: f64, d2: f64) -> Quat<f64> {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    {
        use safe_arch::{
            bitand_m128d, bitxor_m128d, cmp_lt_mask_m128d, m128d, set_splat_m128d,
            shuffle_abi_f64_all_m128d,
        };
        // [m2, d2] < [d2, m2] (the swapped pair is `trig::sorted_pair`'s too), lane 0 spread.
        let lt = cmp_lt_mask_m128d(m128d::from_array([m2, d2]), m128d::from_array([d2, m2]));
        let mask = bitand_m128d(
            shuffle_abi_f64_all_m128d::<0b00>(lt, lt),
            set_splat_m128d(-0.0),
        );
        let [x, y] = bitxor_m128d(m128d::from_array([b.x, b.y]), mask).to_array();
        let [z, w] = bitxor_m128d(m128d::from_array([b.z, b.w]), mask).to_array();
        Quat::new(x, y, z, w)
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    {
        if m2 < d2 {
            -b
        } else {
            b
        }
    }
}

/// `a sin_a / sin(phi) + b sin_b / sin(phi)` from the sines and `inv_s = 1 / sin(phi)`, in the
/// order that measured fastest for each precision. `f32`: the weights, then the sum (scaling
/// the quaternions first measured no faster here and costs instructions). `f64`: `1 / sin(phi)`
/// goes on the quaternions while the sines are evaluated, so only a multiplication and an add
/// follow them. On x86_64 the `f64` form is written in SSE2 lanes, `(x, y)` and `(z, w)` of
/// each quaternion times the broadcast factors (three `unpcklpd` / `pshufd`, eight `mulpd`,
/// two `addpd`): the same operations on the same values as the scalar form, which the
/// compiler had packed with the two quaternions transposed (`[a.x, b.y]`, `[b.x, a.y]`
/// against `[s_a, s_b]` and its swap, eight shuffles instead of three); callgrind 214 -> 207
/// instructions per slerp.
#[inline(always)]
fn combine<T: Real>(a: Quat<f64>, b: Quat<f64>, sa: f64, sb: f64, inv_s: f64) -> Quat<f64> {
    if trig::is_f32::<T>() {
        return a * (sa * inv_s) + b * (sb * inv_s);
    }
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    {
        use safe_arch::{add_m128d, m128d, mul_m128d, set_splat_m128d};
        let (s, wa, wb) = (
            set_splat_m128d(inv_s),
            set_splat_m128d(sa),
            set_splat_m128d(sb),
        );
        let half = |x: [f64; 2], y: [f64; 2]| {
            let (x, y) = (m128d::from_array(x), m128d::from_array(y));
            add_m128d(
                mul_m128d(mul_m128d(x, s), wa),
                mul_m128d(mul_m128d(y, s), wb),
            )
            .to_array()
        };
        let [x, y] = half([a.x, a.y], [b.x, b.y]);
        let [z, w] = half([a.z, a.w], [b.z, b.w]);
        Quat::new(x, y, z, w)
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    {
        (a * inv_s) * sa + (b * inv_s) * sb
    }
}

/// Whether [`trig::slerp_weights_for_f32`] takes the squared chords `n2 <= x2` (when `f32`
/// slerp uses it): `n2` positive and normal (not identical inputs), `x2` within
/// [`trig::SLERP_F32_X2_RANGE`]; false for NaN.
#[inline(always)]
fn f32_kernel_domain(n2: f64, x2: f64) -> bool {
    let (lo, hi) = trig::SLERP_F32_X2_RANGE;
    n2 >= f64::MIN_POSITIVE && x2 >= lo && x2 <= hi
}

/// The slerp weights `(sin((1 - t) phi) / sin(phi), sin(t phi) / sin(phi))` for the arc with
/// chord lengths `d = |a - b|` and `m = |a + b|` (both positive) and their squares `d2`, `m2`
/// (`[d, m, d2, m2]`): `phi = 2 atan2(d, m)`, and
/// `sin(phi) = 2 sin(phi/2) cos(phi/2) = d m / 2` for unit `a`, `b`, which stays accurate near
/// `phi = pi` where `sin(fl(phi))` would lose everything.
/// The kernels are those for the precision `T` ([`trig::atan2_first_octant_wide`] when `d <=
/// m` is known, [`trig::atan2_sqrt_wide`], both choosing their reduction on the squares while
/// the square roots run, and [`trig::sin2_wide`]).
/// Returned as `(sin((1 - t) phi), sin(t phi), 1 / sin(phi))`, for the caller to apply the
/// last factor where it is off the critical path.
#[inline(always)]
fn arc_weights<T: Real>(chords: [f64; 4], t: f64, d_le_m: bool) -> (f64, f64, f64) {
    let [d, m, d2, m2] = chords;
    // 1 / sin(phi), computed while the atan2 runs (a division off the critical path; one
    // more rounding than dividing the sines by sin(phi)).
    let inv_s = 2.0 / (d * m);
    let half = if d_le_m {
        trig::atan2_first_octant_wide::<T>(d, m, d2, m2)
    } else {
        trig::atan2_sqrt_wide::<T>(d, m, d2, m2)
    };
    // phi = 2 half; the factor 2 goes on (1 - t) and t (exact), off the critical path.
    let [sa, sb] = trig::sin2_wide::<T>([(2.0 - 2.0 * t) * half, (2.0 * t) * half]);
    (sa, sb, inv_s)
}

#[cfg(test)]
mod tests {
    extern crate std;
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

    /// The f32 slerp (the fast path of `slerp`, and the kernels it replaced, for comparison)
    /// against the f64 library formula of the same f32 inputs (about 1e-16 from exact, far
    /// below an f32 ulp): random pairs, close pairs (angles down to 1e-7 rad), nearly
    /// antipodal ones (the shorter arc is then as short), pairs near a quarter turn apart on
    /// the sphere (`a . b` near 0, the longest shorter arcs), and `t` near 0, near 1 and
    /// between. Returns the worst error in units of `f32::EPSILON` (the spacing at 1) and in
    /// ulps of the components of size at least 1/8 (smaller ones come from cancellation
    /// between the two terms, whose relative errors of about 3e-11, the sine polynomial's in
    /// either kernel, are then up to a few of their ulps).
    fn worst_f32(old_kernels: bool) -> (f64, f64) {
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
            let got = wide(if old_kernels {
                old_fast_path(a32, b32, t)
            } else {
                a32.slerp(b32, t)
            });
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

    /// The f32 fast path before the rational kernel (`atan2` with reduction, two sine
    /// polynomials, `1 / sin(phi)` by division), for the comparison in `f32_accuracy`.
    fn old_fast_path(a: Quat<f32>, b: Quat<f32>, t: f32) -> Quat<f32> {
        let (a64, b64, t64) = (wide(a), wide(b), t as f64);
        let [d2, m2] = chord_squares(a64, b64);
        let [n2, x2] = trig::sorted_pair(d2, m2);
        let b64 = negate_if_less(b64, m2, d2);
        let (n, x) = (n2.sqrt(), x2.sqrt());
        let inv_s = 2.0 / (n * x);
        let half = trig::atan2_first_octant_unchecked::<f32>(n, x, n2, x2);
        let [sa, sb] =
            trig::sin2_first_quadrant_wide::<f32>([(2.0 - 2.0 * t64) * half, (2.0 * t64) * half]);
        narrow(combine::<f32>(a64, b64, sa, sb, inv_s))
    }

    #[test]
    fn f32_accuracy() {
        // Measured (200 000 cases): 0.25015 eps and 0.50034 ulp (old kernels: 0.25023 eps,
        // 0.50058 ulp): the f32 results are the correctly rounded values of the f64 formula
        // except within about 3e-11 (relative) of a tie.
        let (abs, ulps) = worst_f32(false);
        let (abs_old, ulps_old) = worst_f32(true);
        std::println!(
            "f32 slerp: {abs} eps, {ulps} ulp (old kernels {abs_old} eps, {ulps_old} ulp)"
        );
        assert!(abs <= 0.2505 && ulps <= 0.5005, "{abs} eps, {ulps} ulp");
    }

    fn bits64(q: Quat<f64>) -> [u64; 4] {
        [q.x, q.y, q.z, q.w].map(f64::to_bits)
    }

    fn bits32(q: Quat<f32>) -> [u32; 4] {
        [q.x, q.y, q.z, q.w].map(f32::to_bits)
    }

    /// `slerp`'s fast path (packed chords, the unchecked kernels) gives the bits of the
    /// general code (`slerp_arc`, the checked kernels) wherever it is taken, in both
    /// precisions: random, close, nearly antipodal and badly scaled pairs, `t` in (0, 1).
    #[test]
    fn fast_path_matches_general_code() {
        let mut next = uniform(5);
        let n = |q: Quat<f64>| Quat::new(q.x as f32, q.y as f32, q.z as f32, q.w as f32);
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
                bits64(a.slerp_arc(b, t, true)),
                "{a:?} {b:?} {t}"
            );
            let (a32, b32, t32) = (n(a), n(b), t as f32);
            assert_eq!(
                bits32(a32.slerp(b32, t32)),
                bits32(a32.slerp_arc(b32, t32, true)),
                "{a32:?} {b32:?} {t32}"
            );
        }
    }

    /// The unchecked kernels of the fast path give the bits of the checked ones on their
    /// domains (`0 <= y <= x`, `x` within [TINY, HUGE]; sine arguments in [0, 1.5708]).
    #[test]
    fn unchecked_kernels_match_the_checked_ones() {
        let mut next = uniform(17);
        for k in 0..100000 {
            let x = 10f64.powf(40.0 * next());
            let y = x * if k % 3 == 0 {
                10f64.powf(-20.0 * next().abs())
            } else {
                next().abs()
            };
            let (y2, x2) = (y * y, x * x);
            assert_eq!(
                trig::atan2_first_octant_unchecked::<f64>(y, x, y2, x2).to_bits(),
                trig::atan2_first_octant_wide::<f64>(y, x, y2, x2).to_bits()
            );
            assert_eq!(
                trig::atan2_first_octant_unchecked::<f32>(y, x, y2, x2).to_bits(),
                trig::atan2_first_octant_wide::<f32>(y, x, y2, x2).to_bits()
            );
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
            assert_eq!(
                trig::sin2_first_quadrant_wide::<f64>(s).map(f64::to_bits),
                trig::sin2_wide::<f64>(s).map(f64::to_bits)
            );
            assert_eq!(
                trig::sin2_first_quadrant_wide::<f32>(s).map(f64::to_bits),
                trig::sin2_wide::<f32>(s).map(f64::to_bits)
            );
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
            let [d2, m2] = chord_squares(a, b);
            assert_eq!(d2.to_bits(), sq(a - b).to_bits());
            assert_eq!(m2.to_bits(), sq(a + b).to_bits());
            let want = if m2 < d2 { -b } else { b };
            assert_eq!(bits64(negate_if_less(b, m2, d2)), bits64(want));
        }
        let b = Quat::new(1.0, -2.0, 0.0, -0.0);
        assert_eq!(bits64(negate_if_less(b, 1.0, 2.0)), bits64(-b));
        assert_eq!(bits64(negate_if_less(b, 2.0, 2.0)), bits64(b));
        assert_eq!(bits64(negate_if_less(b, f64::NAN, 2.0)), bits64(b));
        assert_eq!(bits64(negate_if_less(b, 1.0, f64::NAN)), bits64(b));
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
