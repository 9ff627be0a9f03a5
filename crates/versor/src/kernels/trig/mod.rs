//! Polynomial kernels for `atan2` and `sin`, the transcendental functions of
//! [`Quat::slerp`](crate::Quat::slerp) and [`Quat::to_euler`](crate::Quat::to_euler).
//!
//! The platform's `atan2` and `sin` are general (any argument, correctly handled special
//! values, sometimes a slow path) and are not inlined; these are short branch-free
//! polynomials for the arguments those two functions actually produce, inlined, with the
//! library functions kept as the fallback for everything else (zero by zero, subnormal and
//! huge ratios' operands, infinities, NaN, `sin` beyond `pi/2`), so special values behave
//! exactly as before.
//!
//! Method (Muller, "Elementary Functions: Algorithms and Implementation", 3rd ed. 2016, ch. 11;
//! Cody & Waite, "Software Manual for the Elementary Functions", 1980): an additive argument
//! reduction to a small interval, then `f(u) = u + u z Q(z)` with `z = u^2` and a polynomial
//! `Q` fitted to the remainder, so that the polynomial's own rounding errors are scaled down by
//! the small `z Q(z)`. The coefficients are in `coefficients.rs`, written by
//! `crates/versor/tools/trig_coefficients.py` (mpmath, Chebyshev interpolation refined by
//! weighted least squares with the coefficients rounded to `f64` one at a time).
//!
//! Each kernel exists in two strengths: `f64` ones accurate to about an ulp, and shorter `f32`
//! ones, evaluated in `f64` with relative errors near `1e-10` before the single rounding to
//! `f32` (an `f32` ulp is `6e-8` relative, so the `f32` results are the correctly rounded
//! values except within `1e-10` of a tie). The measured worst errors are asserted by the
//! tests (`tests.rs`) against a double-double reference.
//!
//! The `f32` slerp has a kernel of its own, [`slerp_weights_for_f32`]: a rational `atan`
//! without reduction, in homogeneous form on the squared chords, and the sine polynomial as
//! `sin(x) / x`, which needs neither square roots nor a reduction table.

use crate::Real;

mod coefficients;
use coefficients::{
    ATAN_F32, ATAN_F64, ATAN_PQ_F32, C, COS_F64, K_HI, K_LO, PIO2_LO, SIN_F32, SIN_F64, T,
};

/// `sin(x) / x = 1 + z Q(z)` (`z = x^2`, `|x| <= 1.5708`) with [`SIN_F32`]'s `Q`: the same
/// polynomial as `sin(x) = x + x z Q(z)`, so the same relative error, 2.46e-11.
const SINC_F32: [f64; 6] = [
    1.0, SIN_F32[0], SIN_F32[1], SIN_F32[2], SIN_F32[3], SIN_F32[4],
];

/// [`SINC_F32`] for the argument `4 z`: `c_k / 4^k` (exact scalings), so that
/// `S4(4 z) = S(z)` with the same roundings.
const SINC4_F32: [f64; 6] = {
    let mut c = SINC_F32;
    let mut k = 1;
    let mut scale = 1.0;
    while k < 6 {
        scale *= 0.25;
        c[k] *= scale;
        k += 1;
    }
    c
};

/// The range of the `sin` polynomials: `pi/2` rounded up a little (slerp's angles are at most
/// `pi/2`).
#[allow(clippy::approx_constant)] // pi/2 rounded up, not pi/2
const SIN_RANGE: f64 = 1.5708;

/// `pi/2 = PIO2_HI + PIO2_LO` to about 107 bits (Cody and Waite's reduction constant).
const PIO2_HI: f64 = core::f64::consts::FRAC_PI_2;

/// [`T`] squared, for deciding the interval on squared operands.
const T2: [f64; 3] = [T[0] * T[0], T[1] * T[1], T[2] * T[2]];

/// Operands below this (`2^-1000`) or above [`HUGE`] go to the library `atan2` (so that
/// `c x` and `x + c y` below cannot underflow or overflow); so do zero, infinite and NaN ones.
const TINY: f64 = 9.332636185032189e-302;
/// `2^1000`; see [`TINY`].
const HUGE: f64 = 1.0715086071862673e301;

/// The library `atan2`, out of line: the kernels' fallback, kept off their fast path.
#[cold]
#[inline(never)]
fn atan2_library(y: f64, x: f64) -> f64 {
    Real::atan2(y, x)
}

/// The library `sin`, out of line (the fallback beyond `pi/2`).
#[cold]
#[inline(never)]
fn sin_library(x: f64) -> f64 {
    Real::sin(x)
}

/// Whether `T` is `f32` (a constant after monomorphisation).
#[inline(always)]
pub(crate) fn is_f32<T: Real>() -> bool {
    core::mem::size_of::<T>() == 4
}

/// Values the kernels can be evaluated on: one `f64`, or two `f64` lanes ([`F2`]) holding
/// two independent arguments. Every operation is the IEEE operation lane by lane, so both
/// give the same bits for the same argument.
trait Lanes: Copy + core::ops::Add<Output = Self> + core::ops::Mul<Output = Self> {
    /// Every lane `c`.
    fn splat(c: f64) -> Self;
    /// `self - o`, lane by lane.
    fn sub(self, o: Self) -> Self;
    /// `|self|`, lane by lane (the sign bit cleared).
    fn abs(self) -> Self;
    /// `self` with the sign bits of `sign`, lane by lane.
    fn copysign(self, sign: Self) -> Self;
    /// Per lane: all ones where `self > c`, zero elsewhere (false for NaN).
    fn gt_mask(self, c: f64) -> Self;
    /// Per lane: `a` where `mask` is all ones, `b` where it is zero.
    fn select(mask: Self, a: Self, b: Self) -> Self;
    /// Per lane `if self < o { self } else { o }` (`minsd` / `minpd`: `o` for a NaN).
    fn min_or_second(self, o: Self) -> Self;
    /// Whether [`min_or_second`](Self::min_or_second) is one instruction that beats a select
    /// after a comparison already made: true for the SSE2 pairs (`minpd`); false for scalars,
    /// where the select measured 3 instructions and about 5% of `Quat::from_rotation_vector`
    /// cheaper in `f64`.
    const MIN_IS_CHEAP: bool;
}

impl Lanes for f64 {
    const MIN_IS_CHEAP: bool = false;
    #[inline(always)]
    fn splat(c: f64) -> Self {
        c
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self - o
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn gt_mask(self, c: f64) -> Self {
        f64::from_bits(((self > c) as u64).wrapping_neg())
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        let m = mask.to_bits();
        f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
    }
    #[inline(always)]
    fn min_or_second(self, o: Self) -> Self {
        if self < o {
            self
        } else {
            o
        }
    }
}

/// Two `f64` lanes in one SSE2 register (`safe_arch`'s wrappers of `addpd`, `mulpd`, `andpd`,
/// ...), so that two polynomials are evaluated for the price of one.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[derive(Clone, Copy)]
struct F2(safe_arch::m128d);

/// Two `f64` lanes as an array: the portable fallback of the SSE2 [`F2`], the same values.
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
#[derive(Clone, Copy)]
struct F2([f64; 2]);

#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
impl F2 {
    /// `[a, b]` (`a` in the low lane).
    #[inline(always)]
    fn new(a: f64, b: f64) -> Self {
        F2(safe_arch::set_reversed_m128d(a, b))
    }
    /// The two lanes, low first.
    #[inline(always)]
    fn to_array(self) -> [f64; 2] {
        self.0.to_array()
    }
}

#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
impl core::ops::Add for F2 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        F2(safe_arch::add_m128d(self.0, o.0))
    }
}

#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
impl core::ops::Mul for F2 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        F2(safe_arch::mul_m128d(self.0, o.0))
    }
}

#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
impl Lanes for F2 {
    const MIN_IS_CHEAP: bool = true;
    #[inline(always)]
    fn splat(c: f64) -> Self {
        F2(safe_arch::set_splat_m128d(c))
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        F2(safe_arch::sub_m128d(self.0, o.0))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F2(safe_arch::bitandnot_m128d(
            safe_arch::set_splat_m128d(-0.0),
            self.0,
        ))
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        let s = safe_arch::set_splat_m128d(-0.0);
        F2(safe_arch::bitor_m128d(
            safe_arch::bitandnot_m128d(s, self.0),
            safe_arch::bitand_m128d(s, sign.0),
        ))
    }
    #[inline(always)]
    fn gt_mask(self, c: f64) -> Self {
        F2(safe_arch::cmp_gt_mask_m128d(
            self.0,
            safe_arch::set_splat_m128d(c),
        ))
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        F2(safe_arch::bitor_m128d(
            safe_arch::bitand_m128d(mask.0, a.0),
            safe_arch::bitandnot_m128d(mask.0, b.0),
        ))
    }
    #[inline(always)]
    fn min_or_second(self, o: Self) -> Self {
        F2(safe_arch::min_m128d(self.0, o.0))
    }
}

#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
impl F2 {
    /// `[a, b]`.
    #[inline(always)]
    fn new(a: f64, b: f64) -> Self {
        F2([a, b])
    }
    /// The two lanes.
    #[inline(always)]
    fn to_array(self) -> [f64; 2] {
        self.0
    }
    /// `f` lane by lane.
    #[inline(always)]
    fn map2(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        F2([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
    }
}

#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
impl core::ops::Add for F2 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.map2(o, |a, b| a + b)
    }
}

#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
impl core::ops::Mul for F2 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.map2(o, |a, b| a * b)
    }
}

#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
impl Lanes for F2 {
    const MIN_IS_CHEAP: bool = false;
    #[inline(always)]
    fn splat(c: f64) -> Self {
        F2([c, c])
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.map2(o, |a, b| a - b)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map2(self, |a, _| a.abs())
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        self.map2(sign, f64::copysign)
    }
    #[inline(always)]
    fn gt_mask(self, c: f64) -> Self {
        self.map2(self, |a, _| a.gt_mask(c))
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        F2([
            <f64 as Lanes>::select(mask.0[0], a.0[0], b.0[0]),
            <f64 as Lanes>::select(mask.0[1], a.0[1], b.0[1]),
        ])
    }
    #[inline(always)]
    fn min_or_second(self, o: Self) -> Self {
        self.map2(o, <f64 as Lanes>::min_or_second)
    }
}

/// `[if b < a { b } else { a }, if b < a { a } else { b }]`: the smaller and the larger of
/// `a`, `b`, with a NaN kept in one of the two (the first if `a` is NaN, the second if `b`
/// is). On x86_64 one `minpd` and one `maxpd` of the pair against itself swapped, so that a
/// pair the compiler holds in one register is not sorted through a flag in an integer
/// register and a mask (about ten cycles on slerp's critical path); elsewhere the two
/// comparisons, the same values.
#[inline(always)]
pub(crate) fn sorted_pair(a: f64, b: f64) -> [f64; 2] {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    {
        use safe_arch::{copy_replace_low_f64_m128d, max_m128d, min_m128d};
        let v = safe_arch::set_reversed_m128d(a, b);
        let s = safe_arch::shuffle_abi_f64_all_m128d::<0b01>(v, v);
        // Lane 0: b < a ? b : a; lane 1: a > b ? a : b (minpd / maxpd return the second
        // operand when the comparison fails, NaN included).
        copy_replace_low_f64_m128d(max_m128d(s, v), min_m128d(s, v)).to_array()
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    {
        if b < a {
            [b, a]
        } else {
            [a, b]
        }
    }
}

/// The polynomial `sum c[k] z^k` by Estrin's scheme (pairs, then pairs of pairs, with `z^2`,
/// `z^4`, `z^8`): the same terms as Horner's rule in about half the dependent steps, which is
/// what bounds a call's latency. For `N <= 12`.
#[inline(always)]
fn poly<V: Lanes, const N: usize>(z: V, c: &[f64; N]) -> V {
    let z2 = z * z;
    let z4 = z2 * z2;
    let pair = |k: usize| {
        if k + 1 < N {
            V::splat(c[k]) + V::splat(c[k + 1]) * z
        } else if k < N {
            V::splat(c[k])
        } else {
            V::splat(0.0)
        }
    };
    let quad = |k: usize| {
        if k + 2 < N {
            pair(k) + pair(k + 2) * z2
        } else {
            pair(k)
        }
    };
    if N > 8 {
        (quad(0) + quad(4) * z4) + quad(8) * (z4 * z4)
    } else if N > 4 {
        quad(0) + quad(4) * z4
    } else {
        quad(0)
    }
}

/// Four-quadrant `atan2(y, x)` with the polynomial `q`; the library function for the operands
/// it must handle (see [`TINY`]).
///
/// With `n <= d` the smaller and larger of `|y|, |x|`, the interval `i` of `n / d` picks `c`
/// and `u = (n - c d) / (d + c n)`, so `atan(n / d) = atan(c) + atan(u)` with `|u| <= 0.2166`
/// (Muller, ch. 11; the classic additive reduction of fdlibm's `atan`, with other breakpoints).
/// `n - c d` is exact (`c` is 0 or a power of two, and Sterbenz's lemma applies in each
/// interval), so `u` carries two roundings. The quadrant is folded into the constant:
/// `atan2 = +-(K + s atan(u))` with `s = +-1` and `K = K_hi + K_lo` from [`K_HI`] and
/// [`K_LO`]; with `EXACT`, `K_hi + s atan(u)` is summed exactly (Dekker's fast two-sum) and
/// `K_lo` and the sum's error are added to it, so the result is rounded once at its own scale.
/// `NONNEG` skips the sign handling (operands `+0`, positive or NaN) and `OCTANT` the swap
/// (`y <= x` as well).
///
/// Error: the rounding of `u` (one or two roundings, up to an ulp of `u`) and of the final sum;
/// the polynomial's own error is below 1e-18. The worst case, 1.34 ulp, is for ratios just
/// above a power of two `2^-k` in the first interval, where `atan(r)` is just below `2^-k` and
/// so has ulps half as large as those of `r`. Removing it would need the exact remainder of
/// the division (an FMA, which plain x86_64 SSE2 lacks, or Dekker's product).
///
/// With `SQ`, `sq = (y2, x2)` are the squares the non-negative `y`, `x` are the square roots of
/// (`y = sqrt(y2)`), and the swap and the interval are decided on them (with the thresholds
/// squared, [`T2`]): those comparisons then run beside the square roots instead of after them,
/// which takes them and the load of `c` off the critical path. (Thresholds a rounding away
/// from [`T`] make no difference: the reduction is valid, and `n - c d` exact, a little
/// beyond each interval.)
#[inline(always)]
fn atan2_poly<
    const N: usize,
    const EXACT: bool,
    const NONNEG: bool,
    const OCTANT: bool,
    const SQ: bool,
>(
    y: f64,
    x: f64,
    sq: (f64, f64),
    q: &[f64; N],
) -> f64 {
    let (ax, ay) = if NONNEG { (x, y) } else { (x.abs(), y.abs()) };
    let swap = !OCTANT && if SQ { sq.1 < sq.0 } else { ax < ay };
    // minsd / maxsd; with a NaN operand n = ay and d = ax, caught just below.
    let n = if swap { ax } else { ay };
    let d = if swap { ay } else { ax };
    // Also false for NaN operands (n <= d fails for a NaN y, the range test for a NaN x).
    if !((TINY..=HUGE).contains(&d) && n <= d) {
        return atan2_library(y, x);
    }
    let i = if SQ {
        let (n2, d2) = if swap { (sq.1, sq.0) } else { sq };
        (n2 > T2[0] * d2) as usize + (n2 > T2[1] * d2) as usize + (n2 > T2[2] * d2) as usize
    } else {
        (n > T[0] * d) as usize + (n > T[1] * d) as usize + (n > T[2] * d) as usize
    };
    let c = C[i];
    let u = (n - c * d) / (d + c * n);
    let z = u * u;
    let xneg = !NONNEG && x.is_sign_negative();
    let k = i + 4 * swap as usize + 8 * xneg as usize;
    // Negated (without a branch) when exactly one of swap and xneg holds.
    let flip = ((swap != xneg) as u64) << 63;
    let su = f64::from_bits(u.to_bits() ^ flip);
    // The correction s u z Q(z) of atan(u) = u + u z Q(z); u z is formed beside Q(z).
    let p = f64::from_bits(((u * z) * poly::<f64, N>(z, q)).to_bits() ^ flip);
    let r = if EXACT {
        // K_hi + s u as an exact sum `h + e` (Dekker's fast two-sum: |K_hi| >= atan(1/4) >
        // 0.2166 >= |u| unless K_hi = 0, where it is exact too), formed while Q(z) is still
        // being evaluated; then the small parts, and one rounding at the result's scale.
        let kh = K_HI[k];
        let h = kh + su;
        let e = (kh - h) + su;
        h + ((e + K_LO[k]) + p)
    } else {
        K_HI[k] + (su + p)
    };
    if NONNEG {
        r
    } else {
        r.copysign(y)
    }
}

/// `atan2(y, x)` in `f64` to about an ulp (worst measured 1.34 ulp over 20 million operand
/// pairs, 1.0 over the default 200 000 of the tests; see `atan2_poly` for where), with the
/// library's results for zero by zero, subnormal or huge operands, infinities and NaN.
#[inline(always)]
pub(crate) fn atan2_f64(y: f64, x: f64) -> f64 {
    atan2_poly::<8, true, false, false, false>(y, x, (0.0, 0.0), &ATAN_F64)
}

/// `atan2(y, x)` for results to be rounded to `f32`: evaluated in `f64` with the short
/// polynomial (relative error about `1e-10`), the `f64` library function for special operands.
#[inline(always)]
pub(crate) fn atan2_for_f32(y: f64, x: f64) -> f64 {
    atan2_poly::<4, false, false, false, false>(y, x, (0.0, 0.0), &ATAN_F32)
}

/// [`atan2_wide`] for operands known to be `+0`, positive or NaN (lengths, square roots):
/// the same values without the sign handling.
#[inline(always)]
pub(crate) fn atan2_nonneg_wide<T: Real>(y: f64, x: f64) -> f64 {
    if is_f32::<T>() {
        atan2_poly::<4, false, true, false, false>(y, x, (0.0, 0.0), &ATAN_F32)
    } else {
        atan2_poly::<8, true, true, false, false>(y, x, (0.0, 0.0), &ATAN_F64)
    }
}

/// `atan2(sqrt(y2), sqrt(x2))` for `y2`, `x2` non-negative or NaN, given also `y =
/// sqrt(y2)` and `x = sqrt(x2)`: the values of [`atan2_nonneg_wide`]`(y, x)` (but for the
/// interval chosen on either side of a threshold's rounding, which changes a result by at
/// most its rounding), with the swap and the reduction interval decided on the squares, in
/// parallel with the square roots. The squares must not have underflowed or overflowed
/// where the ratio matters (callers rescale those rare operands).
#[inline(always)]
pub(crate) fn atan2_sqrt_wide<T: Real>(y: f64, x: f64, y2: f64, x2: f64) -> f64 {
    if is_f32::<T>() {
        atan2_poly::<4, false, true, false, true>(y, x, (y2, x2), &ATAN_F32)
    } else {
        atan2_poly::<8, true, true, false, true>(y, x, (y2, x2), &ATAN_F64)
    }
}

/// [`atan2_sqrt_wide`] for `0 <= y <= x` (the first octant, results in [0, pi/4]), such as
/// slerp's chords: no swap of the operands. (If `y > x` after all, the fallback check `n <= d`
/// sends it to the library function, so the result is still right.)
#[inline(always)]
pub(crate) fn atan2_first_octant_wide<T: Real>(y: f64, x: f64, y2: f64, x2: f64) -> f64 {
    if is_f32::<T>() {
        atan2_poly::<4, false, true, true, true>(y, x, (y2, x2), &ATAN_F32)
    } else {
        atan2_poly::<8, true, true, true, true>(y, x, (y2, x2), &ATAN_F64)
    }
}

/// `atan2(y, x)` rounded to `f32` through [`atan2_for_f32`] (what `to_euler`'s `f32` angles
/// get before their rounding; tested here).
#[cfg(test)]
fn atan2_f32(y: f32, x: f32) -> f32 {
    atan2_for_f32(y as f64, x as f64) as f32
}

/// `atan2(y, x)` in `f64` to the precision `T` needs: [`atan2_f64`] for `f64`,
/// [`atan2_for_f32`] (to be rounded to `f32` by the caller) for `f32`.
#[inline(always)]
pub(crate) fn atan2_wide<T: Real>(y: f64, x: f64) -> f64 {
    if is_f32::<T>() {
        atan2_for_f32(y, x)
    } else {
        atan2_f64(y, x)
    }
}

/// `[K_HI[k], K_LO[k]]` side by side, so that the two-lane `atan2` loads both parts of a
/// lane's constant with one 16-byte load.
const K_PAIRS: [[f64; 2]; 16] = {
    let mut t = [[0.0; 2]; 16];
    let mut k = 0;
    while k < 16 {
        t[k] = [K_HI[k], K_LO[k]];
        k += 1;
    }
    t
};

/// The lane operations of the two-lane `atan2` ([`atan2_poly2`]) beyond [`Lanes`]: SSE2's
/// `divpd`, `maxpd` (`minpd` is [`Lanes::min_or_second`]), comparisons, bit operations,
/// `movmskpd` and the per-lane table index.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
impl F2 {
    /// `self / o`, lane by lane.
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        F2(safe_arch::div_m128d(self.0, o.0))
    }
    /// Per lane `if self > o { self } else { o }` (`maxpd`: `o` for a NaN).
    #[inline(always)]
    fn max_or_second(self, o: Self) -> Self {
        F2(safe_arch::max_m128d(self.0, o.0))
    }
    /// Per lane: all ones where `self < o`, zero elsewhere (false for NaN).
    #[inline(always)]
    fn lt_mask(self, o: Self) -> Self {
        F2(safe_arch::cmp_lt_mask_m128d(self.0, o.0))
    }
    /// Per lane: all ones where `self <= o` fails (`self > o` or either is NaN), zero
    /// elsewhere.
    #[inline(always)]
    fn nle_mask(self, o: Self) -> Self {
        F2(safe_arch::cmp_nle_mask_m128d(self.0, o.0))
    }
    /// Bitwise or.
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        F2(safe_arch::bitor_m128d(self.0, o.0))
    }
    /// Bitwise and.
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        F2(safe_arch::bitand_m128d(self.0, o.0))
    }
    /// Bitwise exclusive or.
    #[inline(always)]
    fn xor(self, o: Self) -> Self {
        F2(safe_arch::bitxor_m128d(self.0, o.0))
    }
    /// The sign bits: bit `l` set where lane `l`'s sign bit is set (`movmskpd`).
    #[inline(always)]
    fn sign_bits(self) -> u32 {
        safe_arch::move_mask_m128d(self.0) as u32
    }
    /// `[a[0], b[0]]`: the low lanes of `a` and `b` (`unpcklpd`).
    #[inline(always)]
    fn low_lanes(a: Self, b: Self) -> Self {
        F2(safe_arch::unpack_low_m128d(a.0, b.0))
    }
    /// `[a[1], b[1]]`: the high lanes of `a` and `b` (`unpckhpd`).
    #[inline(always)]
    fn high_lanes(a: Self, b: Self) -> Self {
        F2(safe_arch::unpack_high_m128d(a.0, b.0))
    }
    /// The pair `p` as one 16-byte load.
    #[inline(always)]
    fn load(p: &[f64; 2]) -> Self {
        F2(safe_arch::load_unaligned_m128d(p))
    }
    /// Per lane `i + 4 swap + 8 xneg` (the `K_HI` index of [`atan2_poly`]) from the masks
    /// `m0, m1, m2` of the three thresholds (all ones or zero; their sum is `-i` as 64-bit
    /// integers), the mask `swap` and the sign bit of `x`, in the integer lanes; each
    /// index then moved to a general register (`movq`).
    #[inline(always)]
    fn k_index(m: [Self; 3], swap: Self, x: Self) -> [usize; 2] {
        use safe_arch::{
            add_i64_m128i, bitand_m128i, cast_to_m128i_from_m128d as int, get_i64_from_m128i_s,
            set_splat_i64_m128i, shl_imm_u64_m128i, shr_imm_u64_m128i, sub_i64_m128i,
            unpack_high_i64_m128i,
        };
        let four = bitand_m128i(int(swap.0), set_splat_i64_m128i(4));
        let eight = shl_imm_u64_m128i::<3>(shr_imm_u64_m128i::<63>(int(x.0)));
        let k = sub_i64_m128i(add_i64_m128i(four, eight), int(m[0].0));
        let k = sub_i64_m128i(sub_i64_m128i(k, int(m[1].0)), int(m[2].0));
        let lo = get_i64_from_m128i_s(k) as usize;
        let hi = get_i64_from_m128i_s(unpack_high_i64_m128i(k, k)) as usize;
        [lo & 15, hi & 15]
    }
}

/// The portable [`F2`] operations of the two-lane `atan2`: the same values lane by lane.
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
impl F2 {
    /// `self / o`, lane by lane.
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        self.map2(o, |a, b| a / b)
    }
    /// Per lane `if self > o { self } else { o }`.
    #[inline(always)]
    fn max_or_second(self, o: Self) -> Self {
        self.map2(o, |a, b| if a > b { a } else { b })
    }
    /// Per lane: all ones where `self < o`, zero elsewhere.
    #[inline(always)]
    fn lt_mask(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits(((a < b) as u64).wrapping_neg()))
    }
    /// Per lane: all ones where `self <= o` fails (`self > o` or either is NaN), zero
    /// elsewhere.
    #[inline(always)]
    fn nle_mask(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits((!(a <= b) as u64).wrapping_neg()))
    }
    /// Bitwise or.
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits(a.to_bits() | b.to_bits()))
    }
    /// Bitwise and.
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits(a.to_bits() & b.to_bits()))
    }
    /// Bitwise exclusive or.
    #[inline(always)]
    fn xor(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits(a.to_bits() ^ b.to_bits()))
    }
    /// The sign bits: bit `l` set where lane `l`'s sign bit is set.
    #[inline(always)]
    fn sign_bits(self) -> u32 {
        (self.0[0].is_sign_negative() as u32) | ((self.0[1].is_sign_negative() as u32) << 1)
    }
    /// `[a[0], b[0]]`.
    #[inline(always)]
    fn low_lanes(a: Self, b: Self) -> Self {
        F2([a.0[0], b.0[0]])
    }
    /// `[a[1], b[1]]`.
    #[inline(always)]
    fn high_lanes(a: Self, b: Self) -> Self {
        F2([a.0[1], b.0[1]])
    }
    /// The pair `p`.
    #[inline(always)]
    fn load(p: &[f64; 2]) -> Self {
        F2(*p)
    }
    /// Per lane `i + 4 swap + 8 xneg` (see the SSE2 version).
    #[inline(always)]
    fn k_index(m: [Self; 3], swap: Self, x: Self) -> [usize; 2] {
        let lane = |l: usize| {
            let set = |v: Self| (v.0[l].to_bits() != 0) as usize;
            set(m[0])
                + set(m[1])
                + set(m[2])
                + 4 * set(swap)
                + 8 * x.0[l].is_sign_negative() as usize
        };
        [lane(0), lane(1)]
    }
}

/// Two independent four-quadrant `atan2(y[l], x[l])` at once, in the two lanes of an [`F2`]:
/// bit for bit the values of [`atan2_poly`] (general operands: no `NONNEG`, `OCTANT`, `SQ`)
/// on each lane, for about the price of one (one `divpd`, one polynomial evaluation), or
/// `None` where [`atan2_poly`] would take the library function for either lane.
///
/// The same method written with lane operations, each the scalar kernel's IEEE operation:
/// `n`, `d` by `minpd` / `maxpd` (which also give the scalar `n = |y|`, `d = |x|` for a
/// NaN); the operand test of both lanes merged into one `movmskpd` and one branch (if either
/// lane fails, `None`); the reduction constant
/// `c = C[i]` as `0.25 m0 + 0.25 m1 + 0.5 m2` from the three threshold masks (nested, since
/// rounding is monotone: `m2` implies `m1` implies `m0`); the sign flip from the masks' sign
/// bits; and the quadrant constant of each lane from its index `i + 4 swap + 8 xneg`
/// ([`F2::k_index`]) as one 16-byte load of [`K_PAIRS`]. Precision: that of the scalar
/// kernel (about an ulp with [`ATAN_F64`] and `EXACT`, relative `1e-10` with [`ATAN_F32`]).
#[inline(always)]
fn atan2_poly2<const N: usize, const EXACT: bool>(
    y: [f64; 2],
    x: [f64; 2],
    q: &[f64; N],
) -> Option<[f64; 2]> {
    let (yv, xv) = (F2::new(y[0], y[1]), F2::new(x[0], x[1]));
    let (ax, ay) = (xv.abs(), yv.abs());
    let swap = ax.lt_mask(ay);
    let n = ax.min_or_second(ay);
    let d = ay.max_or_second(ax);
    // TINY <= d <= HUGE and n <= d in both lanes (all false for NaN operands): the lanes
    // where one of them fails, as one mask.
    let fail = F2::splat(TINY)
        .nle_mask(d)
        .or(d.nle_mask(F2::splat(HUGE)))
        .or(n.nle_mask(d));
    if fail.sign_bits() != 0 {
        return None;
    }
    let m = [
        (F2::splat(T[0]) * d).lt_mask(n),
        (F2::splat(T[1]) * d).lt_mask(n),
        (F2::splat(T[2]) * d).lt_mask(n),
    ];
    let c = (m[0].and(F2::splat(C[1])) + m[1].and(F2::splat(C[1]))) + m[2].and(F2::splat(C[2]));
    let u = (n.sub(c * d)).div(d + c * n);
    let z = u * u;
    // Negated where exactly one of swap and xneg holds: the sign bit of swap xor x.
    let flip = swap.xor(xv).and(F2::splat(-0.0));
    let su = u.xor(flip);
    let p = ((u * z) * poly::<F2, N>(z, q)).xor(flip);
    let [k0, k1] = F2::k_index(m, swap, xv);
    let (pair0, pair1) = (F2::load(&K_PAIRS[k0]), F2::load(&K_PAIRS[k1]));
    let kh = F2::low_lanes(pair0, pair1);
    let r = if EXACT {
        let h = kh + su;
        let e = (kh.sub(h)) + su;
        h + ((e + F2::high_lanes(pair0, pair1)) + p)
    } else {
        kh + (su + p)
    };
    Some(r.copysign(yv).to_array())
}

/// `[atan2(y[0], x[0]), atan2(y[1], x[1])]` to the precision `T` needs, both evaluated at
/// once ([`atan2_poly2`]): the values of [`atan2_wide`] on each lane, bit for bit, or `None`
/// where either lane has operands the polynomial does not take (the larger of `|y|`, `|x|`
/// zero or outside `[2^-1000, 2^1000]`, infinities, NaN), for callers with a slow path of
/// their own (there is no fallback to the library function here).
#[inline(always)]
pub(crate) fn atan2_2_checked_wide<T: Real>(y: [f64; 2], x: [f64; 2]) -> Option<[f64; 2]> {
    if is_f32::<T>() {
        atan2_poly2::<4, false>(y, x, &ATAN_F32)
    } else {
        atan2_poly2::<8, true>(y, x, &ATAN_F64)
    }
}

/// [`atan2_sqrt_wide`] for operands the polynomial is known to take, without the operand
/// test and the library fallback: `y`, `x` finite and non-negative with `max(y, x)` in
/// `[2^-1000, 2^1000]` (such as the lengths of two vectors whose squared lengths sum to
/// between `1e-30` and `1e30`), and `y2`, `x2` their squares as computed (so that the swap
/// decided on the squares agrees with `y <= x`: `sqrt` is monotone). The same values as
/// [`atan2_sqrt_wide`] there (the same operations); outside, unspecified (not unsafe).
#[inline(always)]
pub(crate) fn atan2_sqrt_trusted_wide<T: Real>(y: f64, x: f64, y2: f64, x2: f64) -> f64 {
    if is_f32::<T>() {
        atan2_sqrt_trusted::<4, false>(y, x, (y2, x2), &ATAN_F32)
    } else {
        atan2_sqrt_trusted::<8, true>(y, x, (y2, x2), &ATAN_F64)
    }
}

/// The body of [`atan2_poly`] with `NONNEG`, `SQ` and without `OCTANT`, minus the operand
/// test: the kernel of [`atan2_sqrt_trusted_wide`], with the same floating-point operations
/// (so the same values), arranged to keep the selection in the SSE registers:
///
/// - `n = min(x, y)`, `d = max(x, y)`, `n2`, `d2` likewise (`minsd` / `maxsd`): with `swap =
///   x2 < y2` these are the kernel's `n = swap ? x : y`, ..., since `sqrt` is monotone (where
///   `x = y` although `x2 < y2`, either choice is the same value);
/// - `c = C[i]` as `0.25 m0 + 0.25 m1 + 0.5 m2` from the threshold masks (`cmpsd`, `andpd`;
///   the masks are nested, as rounding is monotone);
/// - the interval `i` from the exponent of `c`: `0, 0.25, 0.5, 1` have biased exponents `0,
///   1021, 1022, 1023`, which are `0, 1, 2, 3` modulo 4 (one `movq`, a shift and a mask
///   instead of three comparisons into integer registers).
#[inline(always)]
fn atan2_sqrt_trusted<const N: usize, const EXACT: bool>(
    y: f64,
    x: f64,
    sq: (f64, f64),
    q: &[f64; N],
) -> f64 {
    let swap = sq.1 < sq.0;
    let (n, d) = (if x < y { x } else { y }, if y > x { y } else { x });
    let (n2, d2) = (
        if sq.1 < sq.0 { sq.1 } else { sq.0 },
        if sq.0 > sq.1 { sq.0 } else { sq.1 },
    );
    let part = |t: f64, c: f64| if n2 > t * d2 { c } else { 0.0 };
    let c = (part(T2[0], C[1]) + part(T2[1], C[1])) + part(T2[2], C[2]);
    let i = ((c.to_bits() >> 52) & 3) as usize;
    let u = (n - c * d) / (d + c * n);
    let z = u * u;
    let k = i + 4 * swap as usize;
    let flip = (swap as u64) << 63;
    let su = f64::from_bits(u.to_bits() ^ flip);
    let p = f64::from_bits(((u * z) * poly::<f64, N>(z, q)).to_bits() ^ flip);
    if EXACT {
        let kh = K_HI[k];
        let h = kh + su;
        let e = (kh - h) + su;
        h + ((e + K_LO[k]) + p)
    } else {
        K_HI[k] + (su + p)
    }
}

/// `sin(x)` for `|x| <= 1.5708` as `x + x z Q(z)`, on the signed `x`: every operation is odd
/// in `x` (round to nearest is symmetric), so `sin(-x) = -sin(x)` bit for bit; only the sign
/// of `sin(-0)` needs the final `copysign` (`-0 + (+0)` is `+0`).
#[inline(always)]
fn sin_poly<V: Lanes, const N: usize>(x: V, q: &[f64; N]) -> V {
    let z = x * x;
    (x + x * (z * poly(z, q))).copysign(x)
}

/// `sin(x)` in `f64` to about an ulp for `|x| <= 1.5708` (worst measured 0.79 ulp over 20
/// million arguments); the
/// library function beyond (and for infinities and NaN).
///
/// Up to `pi/4`, `|x| + |x| z Q(z)` with [`SIN_F64`]; above, `cos(y)` with `y = pi/2 - |x|`
/// (Cody and Waite's two-part `pi/2`: `PIO2_HI - |x|` is exact there by Sterbenz's lemma) as
/// `1 - z/2 + z^2 Q(z)` with [`COS_F64`], the `1 - z/2` rounded once with its error carried
/// (as in fdlibm's kernel cosine). Both are evaluated on the same `z` and one is selected,
/// which costs less than a mispredicted branch for random angles.
#[cfg(test)]
fn sin_f64(x: f64) -> f64 {
    let ax = x.abs();
    if ax > SIN_RANGE || ax.is_nan() {
        return sin_library(x);
    }
    sin_kernel_f64::<f64>(x)
}

/// The two polynomials of the `f64` sine and cosine kernels, for `|x| <= 1.5708`:
/// `(s, c, big)` with `v = |x|` (`big` clear) or `v = pi/2 - |x|` (`big` set, `|x| > pi/4`),
/// `s = sin(v)` and `c = cos(v)` for the exact `v`, the low part of `pi/2` included in both
/// (`sin(v + lo) = sin(v) + lo cos(v)`, `cos(v + lo) = cos(v) - lo sin(v)`, with `cos(v)` as
/// `1 - v^2/2` and `sin(v)` as `v`, which is well within the size of `lo`). Branch-free: a
/// branch on `|x| > pi/4` would be mispredicted about half the time on random angles.
/// With `COS_LO` clear the low part is left out of `s` (when `s` serves only as a sine below
/// `pi/4`, where it is zero anyway): two operations fewer. The argument is `ax = |x|` (the
/// callers' `abs`, which slerp's non-negative arguments skip).
///
/// For the SSE2 pairs `v` is `min(|x|, pi/2 - |x|)` (one `minpd` instead of a select of
/// three operations after the comparison; scalars keep the select, see
/// [`Lanes::MIN_IS_CHEAP`]): the same value, since `PIO2_HI = 2 FRAC_PI_4` exactly and
/// `PIO2_HI - |x|` is exact from `FRAC_PI_4` on (Sterbenz), so it is below `|x|` exactly
/// when `|x| > FRAC_PI_4`, equal to it at `FRAC_PI_4`, and above it (rounded, but not below
/// `FRAC_PI_4`) below that.
#[inline(always)]
fn sin_cos_parts<V: Lanes, const COS_LO: bool>(ax: V) -> (V, V, V) {
    let big = ax.gt_mask(core::f64::consts::FRAC_PI_4);
    let v = if V::MIN_IS_CHEAP {
        ax.min_or_second(V::splat(PIO2_HI).sub(ax))
    } else {
        V::select(big, V::splat(PIO2_HI).sub(ax), ax)
    };
    let z = v * v;
    let lo = V::select(big, V::splat(PIO2_LO), V::splat(0.0));
    let hz = V::splat(0.5) * z;
    let w = V::splat(1.0).sub(hz);
    let s = if COS_LO {
        v + (v * (z * poly(z, &SIN_F64)) + lo * w)
    } else {
        v + v * (z * poly(z, &SIN_F64))
    };
    let c = w + ((V::splat(1.0).sub(w)).sub(hz) + (z * (z * poly(z, &COS_F64))).sub(v * lo));
    (s, c, big)
}

/// The `f64` sine kernel for `|x| <= 1.5708` (`sin_f64`, the tests' wrapper, adds the range
/// check): `sin(|x|)` is `s` or `c` of [`sin_cos_parts`], with the sign of `x`.
#[inline(always)]
fn sin_kernel_f64<V: Lanes>(x: V) -> V {
    let (s, c, big) = sin_cos_parts::<V, false>(x.abs());
    V::select(big, c, s).copysign(x)
}

/// Two sines at once, `[sin(x[0]), sin(x[1])]`, to the precision `T` needs (`sin_f64` or
/// `sin_for_f32` in the tests); the library function for both if either is beyond `pi/2` or
/// NaN. Written lane by lane on scalars (which the compiler itself packs into `mulpd` /
/// `addpd` where it pays): evaluating the two polynomials explicitly in the lanes of an
/// [`F2`] took fewer instructions in `f32` (212 against 222 per slerp) and a few more in `f64`
/// (301 against 299), and measured about 10% slower in the `f32` slerp, so the compiler's
/// schedule is kept.
#[inline(always)]
pub(crate) fn sin2_wide<T: Real>(x: [f64; 2]) -> [f64; 2] {
    let m = x[0].abs().max(x[1].abs());
    if m > SIN_RANGE || x[0].is_nan() || x[1].is_nan() {
        return [sin_library(x[0]), sin_library(x[1])];
    }
    if is_f32::<T>() {
        [
            sin_poly::<f64, 5>(x[0], &SIN_F32),
            sin_poly::<f64, 5>(x[1], &SIN_F32),
        ]
    } else {
        [sin_kernel_f64::<f64>(x[0]), sin_kernel_f64::<f64>(x[1])]
    }
}

/// [`atan2_first_octant_wide`] without the fallback test, for callers that have established
/// `TINY <= x <= HUGE` and `0 <= y <= x` ([`TINY`], [`HUGE`]; slerp's chords, checked once on
/// their squares together with slerp's other special cases): the same operations on the same
/// values, so the same results (`atan(y / x)` in [0, pi/4], about an ulp in `f64`, relative
/// errors near `1e-10` for `f32`; see `atan2_poly`), minus the range comparisons and the
/// branch on the critical path. Outside that domain the result is unspecified (but no UB).
#[inline(always)]
pub(crate) fn atan2_first_octant_unchecked<T: Real>(y: f64, x: f64, y2: f64, x2: f64) -> f64 {
    /// `atan2_poly`'s first-octant, squares-decided branch: `n = y`, `d = x`.
    #[inline(always)]
    fn kernel<const N: usize, const EXACT: bool>(
        n: f64,
        d: f64,
        (n2, d2): (f64, f64),
        q: &[f64; N],
    ) -> f64 {
        let j = interval_code(n2, d2);
        let c = C_BY_CODE[j];
        let u = (n - c * d) / (d + c * n);
        let z = u * u;
        let p = (u * z) * poly::<f64, N>(z, q);
        if EXACT {
            // Dekker's fast two-sum of K_hi + u, as in `atan2_poly`.
            let kh = K_HI_BY_CODE[j];
            let h = kh + u;
            let e = (kh - h) + u;
            h + ((e + K_LO_BY_CODE[j]) + p)
        } else {
            K_HI_BY_CODE[j] + (u + p)
        }
    }
    /// The interval of `n2 / d2` as `m0 + 2 m1 + m2` (`m_k = n2 > T2[k] d2`, nested: `0, 1,
    /// 3, 4` for intervals `0, 1, 2, 3`): on x86_64 the first two comparisons as one `cmpltpd`
    /// and `movmskpd`, the third as `cmpltsd` and `movmskpd`, instead of three comparisons
    /// into integer registers and their sum; the same products, so the same interval.
    #[inline(always)]
    fn interval_code(n2: f64, d2: f64) -> usize {
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        {
            use safe_arch::{
                cmp_lt_mask_m128d, cmp_lt_mask_m128d_s, m128d, move_mask_m128d, mul_m128d,
                set_splat_m128d,
            };
            let (n, d) = (set_splat_m128d(n2), set_splat_m128d(d2));
            let low = cmp_lt_mask_m128d(mul_m128d(d, m128d::from_array([T2[0], T2[1]])), n);
            // The upper lane is d2 * 0 = +0 (sign bit clear: no bit in the mask).
            let high = cmp_lt_mask_m128d_s(mul_m128d(d, m128d::from_array([T2[2], 0.0])), n);
            // At most 4; the mask tells the compiler that the tables need no bounds check.
            (move_mask_m128d(low) + move_mask_m128d(high)) as usize & 7
        }
        #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
        {
            ((n2 > T2[0] * d2) as usize
                + 2 * (n2 > T2[1] * d2) as usize
                + (n2 > T2[2] * d2) as usize)
                & 7
        }
    }
    /// [`C`], [`K_HI`] and [`K_LO`] (first octant) by [`interval_code`]: `0, 1, 3, 4` for
    /// intervals `0, 1, 2, 3`; codes 2 and 5 to 7 do not occur (they repeat intervals 2 and
    /// 3), the table is 8 long so that `& 7` bounds the index.
    const fn by_code(t: [f64; 4]) -> [f64; 8] {
        [t[0], t[1], t[2], t[2], t[3], t[3], t[3], t[3]]
    }
    const C_BY_CODE: [f64; 8] = by_code(C);
    const K_HI_BY_CODE: [f64; 8] = by_code([K_HI[0], K_HI[1], K_HI[2], K_HI[3]]);
    const K_LO_BY_CODE: [f64; 8] = by_code([K_LO[0], K_LO[1], K_LO[2], K_LO[3]]);
    if is_f32::<T>() {
        kernel::<4, false>(y, x, (y2, x2), &ATAN_F32)
    } else {
        kernel::<8, true>(y, x, (y2, x2), &ATAN_F64)
    }
}

/// [`sin2_wide`] for arguments the caller knows to be in `[0, 1.5708]` (`+0` included; slerp's
/// `(1 - t) phi` and `t phi` for `0 < t < 1`, checked once on `t`): the same polynomials on the
/// same values, so the same results (about an ulp in `f64`, relative errors near `1e-10` for
/// `f32`), without the range test (and its branch) on the critical path and without the
/// sign handling, which is the identity on non-negative arguments (`sin_poly`'s `copysign`
/// only fixes `-0`). Outside that range the result is unspecified (but no UB).
///
/// The two arguments are evaluated in the lanes of an [`F2`]: in slerp's fast path (which
/// has no range test and no fallback calls around it) that measured 176 -> 155 instructions
/// and about 10% faster in `f32`, and 228 -> 225 instructions at the same speed in `f64`
/// (where the compiler had already packed most of the scalar code); [`sin2_wide`]'s note
/// records the opposite result for its own, checked form. In `f64` each lane then evaluates
/// only its own polynomial, the sine's or the cosine's ([`sin2_first_quadrant_f64`]: 197 ->
/// 192 instructions per slerp, the same bits).
#[inline(always)]
pub(crate) fn sin2_first_quadrant_wide<T: Real>(x: [f64; 2]) -> [f64; 2] {
    if is_f32::<T>() {
        let v = F2::new(x[0], x[1]);
        let z = v * v;
        (v + v * (z * poly::<F2, 5>(z, &SIN_F32))).to_array()
    } else {
        // Non-negative arguments: no `abs`.
        sin2_first_quadrant_f64(F2::new(x[0], x[1])).to_array()
    }
}

/// [`SIN_F64`] and [`COS_F64`] (with a zero of degree 6, which adds `+0` in Estrin's scheme
/// and so changes no value) in the lanes of an [`F2`], for each pair of lane flags `big`
/// (bit `l` set: lane `l` takes the cosine): entry `[m][k]` is the `k`-th coefficient of
/// each lane's polynomial.
const SIN_COS_LANES: [[[f64; 2]; 7]; 4] = {
    let cos = [
        COS_F64[0], COS_F64[1], COS_F64[2], COS_F64[3], COS_F64[4], COS_F64[5], 0.0,
    ];
    let mut t = [[[0.0; 2]; 7]; 4];
    let mut m = 0;
    while m < 4 {
        let mut k = 0;
        while k < 7 {
            t[m][k] = [
                if m & 1 != 0 { cos[k] } else { SIN_F64[k] },
                if m & 2 != 0 { cos[k] } else { SIN_F64[k] },
            ];
            k += 1;
        }
        m += 1;
    }
    t
};

/// The `f64` sines of [`sin2_first_quadrant_wide`]: the values of `sin_cos_parts` and the
/// selection of `s` or `c` (`sin_kernel_f64` on each lane), with one polynomial evaluation
/// instead of two. Each lane's polynomial is the sine's or the cosine's, its coefficients
/// loaded per lane from [`SIN_COS_LANES`] by the lanes' `big` flags (`movmskpd`), and both
/// results are written as `A + (B + (M (z Q(z)) - D))`: `A = v`, `B = +0`, `M = v`, `D = v
/// lo = +0` for the sine (`v + v z Q(z)`: adding and subtracting `+0` changes no value, and
/// where `v z Q(z)` is `-0`, `v` is `+0` or larger than it), `A = w`, `B = (1 - w) - z/2`,
/// `M = z`, `D = v lo` for the cosine (the expression of `sin_cos_parts`). The same
/// operations on the same values, so the same bits (tested against [`sin2_wide`]).
#[inline(always)]
fn sin2_first_quadrant_f64(ax: F2) -> F2 {
    let big = ax.gt_mask(core::f64::consts::FRAC_PI_4);
    let v = ax.min_or_second(F2::splat(PIO2_HI).sub(ax));
    let z = v * v;
    let lo = F2::select(big, F2::splat(PIO2_LO), F2::splat(0.0));
    let hz = F2::splat(0.5) * z;
    let w = F2::splat(1.0).sub(hz);
    let c = &SIN_COS_LANES[big.sign_bits() as usize & 3];
    // `poly::<F2, 7>` with per-lane coefficients: the same operations in the same order.
    let ck = |k: usize| F2::load(&c[k]);
    let (z2, pair) = (z * z, |k: usize| ck(k) + ck(k + 1) * z);
    let z4 = z2 * z2;
    let q = (pair(0) + pair(2) * z2) + (pair(4) + ck(6) * z2) * z4;
    let a = F2::select(big, w, v);
    let b = (F2::splat(1.0).sub(w)).sub(hz).and(big);
    let m = F2::select(big, z, v);
    a + (b + (m * (z * q)).sub(v * lo))
}

/// The `f32` slerp weights from the squared chords alone, for `0 < t < 1`:
/// `[sin((1 - t) phi) / sin(phi), +-sin(t phi) / sin(phi)]`, `phi` the angle of the shorter
/// arc, with `1 / sin(phi)` taken as `2 / (n x)` (`n = sqrt(n2)`, `x = sqrt(x2)`) as in the
/// general code. `d2 = |a - b|^2` and `m2 = |a + b|^2` are the squared chords to `b` and to
/// `-b`, `n2 <= x2` the same two sorted. The second weight is negated when `m2 < d2`, i.e.
/// when `-b` is the end of the shorter arc: slerp's choice as a sign on a weight that is
/// ready early (`cmpltpd`, `andpd`, `xorpd`) rather than on the four coefficients of `b`
/// (three instructions fewer per slerp); negation is exact, so the values are those of the
/// weights applied to `-b`.
///
/// Method. The half angle is `h = phi / 2 = atan(r)`, `r = n / x` in `[0, 1]`; with the
/// rational [`ATAN_PQ_F32`], `h = r P(r^2) / Q(r^2)`. Written with the homogeneous forms
/// `P~(n2, x2) = x2^4 P(n2 / x2)` and `Q~` (degree 4 in the squares), and with the sine's
/// argument `w = alpha h` (`alpha = 2 - 2t`, `2t`) and `sin(w) = w S(w^2)` ([`SINC_F32`]):
///
/// `k = w / sin(phi) = w 2 / (n x) = 2 alpha P~ / (x2 Q~)` and `w^2 = k^2 n2 x2 / 4`,
///
/// so no square root, no `atan` reduction (no table, no comparisons) and no separate
/// `1 / sin(phi)` are needed: one division (both lanes at once), then the sine polynomial
/// on `w^2`, and the weight is `k S(w^2)`. In the code the factor 2 of `k` sits in `alpha`,
/// and the polynomial takes `4 w^2 = k^2 n2 x2` with its coefficients scaled by powers of
/// 4 ([`SINC4_F32`]): exact scalings, which save four instructions and change no bit. (A
/// second division for `w^2 = alpha^2 n2 P~^2 / (x2 Q~^2)`, beside the first, is one
/// multiplication shorter but takes more instructions, and measured the same.)
///
/// Against the general kernels (square roots, reduction, division, `atan` polynomial, sine
/// polynomials, then the scaling) the `f32` slerp goes from 156 to 128 instructions and, in
/// `llvm-mca -mcpu=alderlake`'s model of the benchmark loop, from 103 to 73 cycles per
/// call. Every quantity is non-negative and every coefficient positive, so each operation
/// adds a relative error of at most 2^-53; with the two approximations (1.66e-12 for `h`,
/// 2.46e-11 for `S`) the weights carry relative errors near `3e-11` before the rounding to
/// `f32` (measured in the tests).
///
/// Domain: `f64::MIN_POSITIVE <= n2 <= x2` and `2^-100 <= x2 <= 2^100` (so that `x2 Q~`, of
/// degree 5 in the squares, and the other products neither overflow nor underflow, with a
/// wide margin; [`SLERP_F32_X2_RANGE`]), and `0 < t < 1`; elsewhere the result is
/// unspecified (but no UB).
#[inline(always)]
pub(crate) fn slerp_weights_for_f32(d2: f64, m2: f64, n2: f64, x2: f64, t: f64) -> [f64; 2] {
    let (k, s) = slerp_weight_factors_f32(n2, x2, t);
    // Lane 1: m2 < d2 (lane 0, d2 < m2, is masked off).
    let flip = F2::new(d2, m2)
        .lt_mask(F2::new(m2, d2))
        .and(F2::new(0.0, -0.0));
    (k.xor(flip) * s).to_array()
}

/// `(k, s)` of [`slerp_weights_for_f32`] in lanes.
#[inline(always)]
fn slerp_weight_factors_f32(n2: f64, x2: f64, t: f64) -> (F2, F2) {
    let (u, v) = (F2::splat(n2), F2::splat(x2));
    let (uu, uv, vv) = (u * u, u * v, v * v);
    let c = |k: usize| F2::load(&ATAN_PQ_F32[k]);
    // [P~, Q~] in the two lanes.
    let pq = (c(0) * vv + c(1) * uv) * vv + ((c(2) * vv + c(3) * uv) + c(4) * uu) * uu;
    let [p, q] = pq.to_array();
    // 2 alpha, so that k = 2 alpha P~ / (x2 Q~) is one product and one quotient.
    let alpha2 = F2::new(4.0 - 4.0 * t, 4.0 * t);
    let k = (alpha2 * F2::splat(p)).div(F2::splat(x2 * q));
    // 4 w^2 = k^2 n2 x2 (w = k n x / 2, no second division) with n2 x2 from the polynomial's
    // products, and S(w^2) as S4(4 w^2); every factor of 2 or 4 is exact, so the values are
    // those of `k * (k * (n2 x2 / 4))` and `SINC_F32` bit for bit.
    let z4 = k * (k * uv);
    let s = poly::<F2, 6>(z4, &SINC4_F32);
    (k, s)
}

/// The range of `x2` (the larger squared chord) where [`slerp_weights_for_f32`] is valid:
/// `[2^-100, 2^100]`.
pub(crate) const SLERP_F32_X2_RANGE: (f64, f64) = (7.888609052210118e-31, 1.2676506002282294e30);

/// `(sin(x) / x, cos(x))` for results to be rounded to `f32` (the exponential map's factor
/// `sin(theta/2) / theta` is half the first), without a division: for `|x| <= 1.5708` the
/// short sine polynomial `sin(x) = x (1 + z Q(z))` ([`SIN_F32`]) gives `sin(x) / x = 1 + z
/// Q(z)` directly (exactly 1 at `x = 0`), in one lane of an [`F2`], and the cosine as
/// `sin(pi/2 - |x|)` in the other (as in [`sin_cos_wide`]); relative errors near `1e-10`.
/// Beyond, and for infinities and NaN, the library `sin_cos` and a division.
#[inline(always)]
pub(crate) fn sinc_cos_for_f32(x: f64) -> (f64, f64) {
    let ax = x.abs();
    if ax > SIN_RANGE || ax.is_nan() {
        let (s, c) = sin_cos_library(x);
        return (s / x, c);
    }
    let v = F2::new(ax, (PIO2_HI - ax) + PIO2_LO);
    let z = v * v;
    let q = z * poly(z, &SIN_F32);
    let [q0, _] = q.to_array();
    let [_, c] = (v + v * q).to_array();
    (1.0 + q0, c)
}

/// The library `sin_cos`, out of line (the fallback beyond `pi/2`).
#[cold]
#[inline(never)]
fn sin_cos_library(x: f64) -> (f64, f64) {
    Real::sin_cos(x)
}

/// `(sin(x), cos(x))` to the precision `T` needs, for `|x| <= 1.5708` by the kernels, the
/// library function beyond (and for infinities and NaN).
///
/// `f64`: one evaluation of [`sin_cos_parts`], whose `s` and `c` are the sine and the cosine
/// of `|x|` or the other way round (above `pi/4`); each about an ulp (worst measured 0.79 ulp
/// for the sine, 0.8 for the cosine, in the tests). `f32` results: the short sine polynomial
/// [`SIN_F32`] in both lanes of an [`F2`], on `x` and on `pi/2 - |x|` (`PIO2_HI - |x|`, exact
/// above `pi/4` and rounded below, where the cosine is at least `0.7`, plus `PIO2_LO`):
/// relative errors near `1e-10`.
#[inline(always)]
pub(crate) fn sin_cos_wide<T: Real>(x: f64) -> (f64, f64) {
    let ax = x.abs();
    if ax > SIN_RANGE || ax.is_nan() {
        return sin_cos_library(x);
    }
    if is_f32::<T>() {
        let [s, c] = sin_poly(F2::new(x, (PIO2_HI - ax) + PIO2_LO), &SIN_F32).to_array();
        (s, c)
    } else {
        let (s, c, big) = sin_cos_parts::<f64, true>(ax);
        let sin = <f64 as Lanes>::select(big, c, s).copysign(x);
        let cos = <f64 as Lanes>::select(big, s, c);
        (sin, cos)
    }
}

/// `sin(x)` for results to be rounded to `f32`: the short polynomial in `f64` for `|x| <=
/// 1.5708` (relative error about `3e-11`), the `f64` library function beyond.
#[cfg(test)]
fn sin_for_f32(x: f64) -> f64 {
    if x.abs() <= SIN_RANGE {
        sin_poly::<f64, 5>(x, &SIN_F32)
    } else {
        sin_library(x)
    }
}

/// `sin(x)` rounded to `f32` through [`sin_for_f32`] (what slerp's `f32` weights get before
/// their rounding; tested here).
#[cfg(test)]
fn sin_f32(x: f32) -> f32 {
    sin_for_f32(x as f64) as f32
}

#[cfg(test)]
mod tests;
