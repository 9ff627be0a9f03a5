//! Polynomial kernels for `atan2`, `sin` and `cos`, the transcendental functions of
//! `Quat::slerp`, `Quat::to_euler` and the rotation-vector conversions, on `f64` operands.
//!
//! The platform's `atan2` and `sin` are general (any argument, correctly handled special
//! values, sometimes a slow path) and are not inlined; these are short branch-free
//! polynomials for the arguments those functions actually produce, inlined, with the library
//! functions kept as the fallback for everything else (zero by zero, subnormal and huge
//! operands, infinities, NaN, `sin` beyond `pi/2`), so special values behave exactly as the
//! library's.
//!
//! Method (Muller, "Elementary Functions: Algorithms and Implementation", 3rd ed. 2016, ch. 11;
//! Cody & Waite, "Software Manual for the Elementary Functions", 1980): an additive argument
//! reduction to a small interval, then `f(u) = u + u z Q(z)` with `z = u^2` and a polynomial
//! `Q` fitted to the remainder, so that the polynomial's own rounding errors are scaled down by
//! the small `z Q(z)`. The coefficients are in `coefficients.rs`, written by
//! `crates/versor/tools/trig_coefficients.py` (mpmath, Chebyshev interpolation refined by
//! weighted least squares with the coefficients rounded to `f64` one at a time).
//!
//! Each kernel exists in two strengths, chosen by a [`Precision`] argument that the callers
//! pass as a constant: [`Precision::F64`], accurate to about an ulp, and the shorter
//! [`Precision::F32`], evaluated in `f64` with relative errors near `1e-10` before the
//! caller's single rounding to `f32` (an `f32` ulp is `6e-8` relative, so the `f32` results
//! are the correctly rounded values except within `1e-10` of a tie). The worst errors are
//! asserted by the tests (`tests.rs`) against a double-double reference.
//!
//! The `f32` slerp has a kernel of its own, [`slerp_weights_for_f32`]: a rational `atan`
//! without reduction, in homogeneous form on the squared chords, and the sine polynomial as
//! `sin(x) / x`, which needs neither square roots nor a reduction table.
//!
//! Two arguments at once go through the lanes of the backend's [`F64x2`]
//! (`kernels/sse2/f64x2.rs` or `kernels/portable/f64x2.rs`); every lane operation is the
//! scalar IEEE operation, so a lane gives the bits of the scalar kernel.

mod coefficients;
pub(crate) mod poly;
#[cfg(test)]
mod tests;

use crate::kernels::backend::f64x2::{first_octant_interval_code, F64x2};
use coefficients::{
    ATAN_F32, ATAN_F64, ATAN_PQ_F32, C, COS_F64, K_HI, K_LO, PIO2_LO, SIN_F32, SIN_F64, T,
};
use poly::estrin;

/// The precision a kernel evaluates to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Precision {
    /// Results to be rounded to `f32` by the caller: the short polynomials, relative errors
    /// near `1e-10`.
    F32,
    /// `f64` results to about an ulp.
    F64,
}

impl Precision {
    /// The precision of a floating-point type with machine epsilon `epsilon` (the caller's
    /// `T::EPSILON`, a constant): [`F32`](Self::F32) for `f32`'s `2^-23`,
    /// [`F64`](Self::F64) for `f64`'s `2^-52`.
    #[inline(always)]
    pub(crate) fn for_epsilon(epsilon: f64) -> Self {
        if epsilon > 1e-10 {
            Precision::F32
        } else {
            Precision::F64
        }
    }
}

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
pub(crate) const SIN_RANGE: f64 = 1.5708;

/// `pi/2 = PIO2_HI + PIO2_LO` to about 107 bits (Cody and Waite's reduction constant).
const PIO2_HI: f64 = core::f64::consts::FRAC_PI_2;

/// [`T`] squared, for deciding the interval on squared operands.
const T2: [f64; 3] = [T[0] * T[0], T[1] * T[1], T[2] * T[2]];

/// Operands below this (`2^-1000`) or above [`HUGE`] go to the library `atan2` (so that
/// `c x` and `x + c y` below cannot underflow or overflow); so do zero, infinite and NaN ones.
const TINY: f64 = 9.332636185032189e-302;
/// `2^1000`; see [`TINY`].
const HUGE: f64 = 1.0715086071862673e301;

/// The library `atan2` (`std`, or `libm` without it), out of line: the kernels' fallback,
/// kept off their fast path.
#[cold]
#[inline(never)]
fn atan2_library(y: f64, x: f64) -> f64 {
    #[cfg(feature = "std")]
    return f64::atan2(y, x);
    #[cfg(not(feature = "std"))]
    return libm::atan2(y, x);
}

/// The library `sin`, out of line (the fallback beyond `pi/2`).
#[cold]
#[inline(never)]
fn sin_library(x: f64) -> f64 {
    #[cfg(feature = "std")]
    return f64::sin(x);
    #[cfg(not(feature = "std"))]
    return libm::sin(x);
}

/// The library `sin` and `cos`, out of line (the fallback beyond `pi/2`).
#[cold]
#[inline(never)]
fn sin_cos_library(x: f64) -> (f64, f64) {
    #[cfg(feature = "std")]
    return (f64::sin(x), f64::cos(x));
    #[cfg(not(feature = "std"))]
    return (libm::sin(x), libm::cos(x));
}

/// Values the kernels can be evaluated on: one `f64`, or the two lanes of an [`F64x2`]
/// holding two independent arguments. Every operation is the IEEE operation lane by lane, so
/// both give the same bits for the same argument.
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
    /// Per lane `if self < o { self } else { o }` (`o` for a NaN).
    fn min_or_second(self, o: Self) -> Self;
    /// Whether [`min_or_second`](Self::min_or_second) is one instruction, cheaper than a
    /// select after a comparison already made (the SSE2 pair's `minpd`; not for scalars).
    const MIN_IS_ONE_INSTRUCTION: bool;
}

impl Lanes for f64 {
    const MIN_IS_ONE_INSTRUCTION: bool = false;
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

impl core::ops::Add for F64x2 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        F64x2::add(self, o)
    }
}

impl core::ops::Mul for F64x2 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        F64x2::mul(self, o)
    }
}

impl Lanes for F64x2 {
    const MIN_IS_ONE_INSTRUCTION: bool = F64x2::MIN_IS_ONE_INSTRUCTION;
    #[inline(always)]
    fn splat(c: f64) -> Self {
        F64x2::splat(c)
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        F64x2::sub(self, o)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F64x2::abs(self)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        F64x2::copysign(self, sign)
    }
    #[inline(always)]
    fn gt_mask(self, c: f64) -> Self {
        F64x2::gt_mask(self, c)
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        F64x2::select(mask, a, b)
    }
    #[inline(always)]
    fn min_or_second(self, o: Self) -> Self {
        F64x2::min_or_second(self, o)
    }
}

/// `sum c[k] z^k` ([`estrin`]) with the `f64` coefficients `c` in every lane.
#[inline(always)]
fn poly<V: Lanes, const N: usize>(z: V, c: &[f64; N]) -> V {
    estrin::<V, N>(z, |k| V::splat(c[k]))
}

/// What the two-argument `atan2` kernel may assume of its operands (a constant at every call,
/// so that the compiler drops the work it makes unnecessary).
#[derive(Clone, Copy)]
enum Operands {
    /// Any signs: the four quadrants.
    Signed,
    /// `+0`, positive or NaN (lengths): no sign handling.
    NonNegative,
    /// Non-negative, and `y = sqrt(y2)`, `x = sqrt(x2)`: the swap of the operands and the
    /// reduction interval are decided on the squares, while the square roots run.
    Roots {
        /// The square of `y`.
        y2: f64,
        /// The square of `x`.
        x2: f64,
    },
}

/// How the quadrant constant `K = K_hi + K_lo` is added to `s atan(u)`.
#[derive(Clone, Copy)]
enum FinalSum {
    /// `K_hi + (s u + p)`: enough for results to be rounded to `f32`.
    Rounded,
    /// `K_hi + s u` summed exactly (Dekker's fast two-sum) and `K_lo` and the sum's error
    /// added to it, so that the result is rounded once at its own scale (the `f64` kernels).
    TwoSum,
}

/// The polynomial and the final sum of each [`Precision`].
macro_rules! by_precision {
    ($p:expr, |$q:ident, $sum:ident| $body:expr) => {
        match $p {
            Precision::F32 => {
                let ($q, $sum) = (&ATAN_F32, FinalSum::Rounded);
                $body
            }
            Precision::F64 => {
                let ($q, $sum) = (&ATAN_F64, FinalSum::TwoSum);
                $body
            }
        }
    };
}

/// Four-quadrant `atan2(y, x)` with the polynomial `q`; the library function for the operands
/// it must not take (see [`TINY`]).
///
/// With `n <= d` the smaller and larger of `|y|, |x|`, the interval `i` of `n / d` picks `c`
/// and `u = (n - c d) / (d + c n)`, so `atan(n / d) = atan(c) + atan(u)` with `|u| <= 0.2166`
/// (Muller, ch. 11; the classic additive reduction of fdlibm's `atan`, with other breakpoints).
/// `n - c d` is exact (`c` is 0 or a power of two, and Sterbenz's lemma applies in each
/// interval), so `u` carries two roundings. The quadrant is folded into the constant:
/// `atan2 = +-(K + s atan(u))` with `s = +-1` and `K = K_hi + K_lo` from [`K_HI`] and
/// [`K_LO`], added as `sum` says.
///
/// Error: the rounding of `u` (one or two roundings, up to an ulp of `u`) and of the final sum;
/// the polynomial's own error is below 1e-18. The worst case, 1.34 ulp, is for ratios just
/// above a power of two `2^-k` in the first interval, where `atan(r)` is just below `2^-k` and
/// so has ulps half as large as those of `r`. Removing it would need the exact remainder of
/// the division (an FMA, which plain x86_64 SSE2 lacks, or Dekker's product).
///
/// With [`Operands::Roots`] the swap and the interval are decided on the squares with the
/// thresholds squared, [`T2`]. (Thresholds a rounding away from [`T`] make no difference: the
/// reduction is valid, and `n - c d` exact, a little beyond each interval.)
#[inline(always)]
fn atan2_reduced<const N: usize>(
    y: f64,
    x: f64,
    operands: Operands,
    q: &[f64; N],
    sum: FinalSum,
) -> f64 {
    let nonneg = !matches!(operands, Operands::Signed);
    let squares = match operands {
        Operands::Roots { y2, x2 } => Some((y2, x2)),
        _ => None,
    };
    let (ax, ay) = if nonneg { (x, y) } else { (x.abs(), y.abs()) };
    let swap = match squares {
        Some((y2, x2)) => x2 < y2,
        None => ax < ay,
    };
    // With a NaN operand n = ay and d = ax, caught just below.
    let n = if swap { ax } else { ay };
    let d = if swap { ay } else { ax };
    // Also false for NaN operands (n <= d fails for a NaN y, the range test for a NaN x).
    if !((TINY..=HUGE).contains(&d) && n <= d) {
        return atan2_library(y, x);
    }
    let i = match squares {
        Some((y2, x2)) => {
            let (n2, d2) = if swap { (x2, y2) } else { (y2, x2) };
            (n2 > T2[0] * d2) as usize + (n2 > T2[1] * d2) as usize + (n2 > T2[2] * d2) as usize
        }
        None => (n > T[0] * d) as usize + (n > T[1] * d) as usize + (n > T[2] * d) as usize,
    };
    let c = C[i];
    let u = (n - c * d) / (d + c * n);
    let z = u * u;
    let xneg = !nonneg && x.is_sign_negative();
    let k = i + 4 * swap as usize + 8 * xneg as usize;
    // Negated (without a branch) when exactly one of swap and xneg holds.
    let flip = ((swap != xneg) as u64) << 63;
    let su = f64::from_bits(u.to_bits() ^ flip);
    // The correction s u z Q(z) of atan(u) = u + u z Q(z); u z is formed beside Q(z).
    let p = f64::from_bits(((u * z) * poly(z, q)).to_bits() ^ flip);
    let r = match sum {
        FinalSum::TwoSum => {
            // K_hi + s u as an exact sum `h + e` (Dekker's fast two-sum: |K_hi| >= atan(1/4)
            // > 0.2166 >= |u| unless K_hi = 0, where it is exact too); then the small parts,
            // and one rounding at the result's scale.
            let kh = K_HI[k];
            let h = kh + su;
            let e = (kh - h) + su;
            h + ((e + K_LO[k]) + p)
        }
        FinalSum::Rounded => K_HI[k] + (su + p),
    };
    if nonneg {
        r
    } else {
        r.copysign(y)
    }
}

/// `atan2(y, x)` to `precision` (`F64`: worst measured 1.34 ulp over 20 million operand
/// pairs, see [`atan2_reduced`] for where; `F32`: relative error about `1e-10`), with the
/// library's results for zero by zero, subnormal or huge operands, infinities and NaN.
#[inline(always)]
pub(crate) fn atan2(y: f64, x: f64, precision: Precision) -> f64 {
    by_precision!(precision, |q, sum| atan2_reduced(
        y,
        x,
        Operands::Signed,
        q,
        sum
    ))
}

/// [`atan2`] for operands known to be `+0`, positive or NaN (lengths, square roots): the same
/// values without the sign handling.
#[inline(always)]
pub(crate) fn atan2_nonnegative(y: f64, x: f64, precision: Precision) -> f64 {
    by_precision!(precision, |q, sum| {
        atan2_reduced(y, x, Operands::NonNegative, q, sum)
    })
}

/// `atan2(sqrt(y2), sqrt(x2))` for `y2`, `x2` non-negative or NaN, given also `y = sqrt(y2)`
/// and `x = sqrt(x2)`: the values of [`atan2_nonnegative`]`(y, x)` (but for the interval
/// chosen on either side of a threshold's rounding, which changes a result by at most its
/// rounding), with the swap and the reduction interval decided on the squares, in parallel
/// with the square roots. The squares must not have underflowed or overflowed where the
/// ratio matters (callers rescale those rare operands).
#[inline(always)]
pub(crate) fn atan2_of_roots(y: f64, x: f64, y2: f64, x2: f64, precision: Precision) -> f64 {
    by_precision!(precision, |q, sum| {
        atan2_reduced(y, x, Operands::Roots { y2, x2 }, q, sum)
    })
}

/// [`atan2_of_roots`] for `0 <= y <= x` (the first octant, results in `[0, pi/4]`), such as
/// slerp's chords: [`atan2_first_octant_in_range`] where `x` is within `[TINY, HUGE]` and
/// `y <= x`, the library function elsewhere (zero, tiny, huge, NaN; or `y > x` after all).
#[inline(always)]
pub(crate) fn atan2_first_octant_of_roots(
    y: f64,
    x: f64,
    y2: f64,
    x2: f64,
    precision: Precision,
) -> f64 {
    if !((TINY..=HUGE).contains(&x) && y <= x) {
        return atan2_library(y, x);
    }
    atan2_first_octant_in_range(y, x, y2, x2, precision)
}

/// `atan(y / x)` in `[0, pi/4]` for `0 <= y <= x`, `TINY <= x <= HUGE` ([`TINY`],
/// [`HUGE`]), `y2`, `x2` their squares: the reduction of [`atan2_reduced`] with `n = y`,
/// `d = x` and the interval decided on the squares, with no operand test (the callers
/// establish the domain once, with their other special cases). About an ulp with
/// [`Precision::F64`], relative errors near `1e-10` with [`Precision::F32`]. Outside the
/// domain the result is unspecified (but no UB).
#[inline(always)]
pub(crate) fn atan2_first_octant_in_range(
    y: f64,
    x: f64,
    y2: f64,
    x2: f64,
    precision: Precision,
) -> f64 {
    /// [`C`], [`K_HI`] and [`K_LO`] (first octant) by [`first_octant_interval_code`]: codes
    /// `0, 1, 3, 4` for intervals `0, 1, 2, 3`; codes 2 and 5 to 7 do not occur (they repeat
    /// intervals 2 and 3), the table is 8 long so that `& 7` bounds the index.
    const fn by_code(t: [f64; 4]) -> [f64; 8] {
        [t[0], t[1], t[2], t[2], t[3], t[3], t[3], t[3]]
    }
    const C_BY_CODE: [f64; 8] = by_code(C);
    const K_HI_BY_CODE: [f64; 8] = by_code([K_HI[0], K_HI[1], K_HI[2], K_HI[3]]);
    const K_LO_BY_CODE: [f64; 8] = by_code([K_LO[0], K_LO[1], K_LO[2], K_LO[3]]);
    let (n, d) = (y, x);
    let j = first_octant_interval_code(y2, x2, T2);
    let c = C_BY_CODE[j];
    let u = (n - c * d) / (d + c * n);
    let z = u * u;
    by_precision!(precision, |q, sum| {
        let p = (u * z) * poly(z, q);
        match sum {
            FinalSum::TwoSum => {
                // Dekker's fast two-sum of K_hi + u, as in `atan2_reduced`.
                let kh = K_HI_BY_CODE[j];
                let h = kh + u;
                let e = (kh - h) + u;
                h + ((e + K_LO_BY_CODE[j]) + p)
            }
            FinalSum::Rounded => K_HI_BY_CODE[j] + (u + p),
        }
    })
}

/// [`atan2_of_roots`] for operands the polynomial is known to take, without the operand test
/// and the library fallback: `y`, `x` finite and non-negative with `max(y, x)` in
/// `[2^-1000, 2^1000]` (such as the lengths of two vectors whose squared lengths sum to
/// between `1e-30` and `1e30`), and `y2`, `x2` their squares as computed (so that the swap
/// decided on the squares agrees with `y <= x`: `sqrt` is monotone). The same values as
/// [`atan2_of_roots`] there; outside, unspecified (not unsafe).
///
/// The same floating-point operations as [`atan2_reduced`], with the selections written as
/// minima and maxima: `n = min(x, y)`, `d = max(x, y)`, and `n2`, `d2` likewise (with `swap =
/// x2 < y2` these are the kernel's `n = swap ? x : y`, ..., since `sqrt` is monotone); `c =
/// C[i]` as `0.25 m0 + 0.25 m1 + 0.5 m2` from the nested threshold masks; and the interval
/// `i` from the exponent of `c` (`0, 0.25, 0.5, 1` have biased exponents `0, 1021, 1022,
/// 1023`, which are `0, 1, 2, 3` modulo 4).
#[inline(always)]
pub(crate) fn atan2_of_roots_in_range(
    y: f64,
    x: f64,
    y2: f64,
    x2: f64,
    precision: Precision,
) -> f64 {
    let swap = x2 < y2;
    let (n, d) = (if x < y { x } else { y }, if y > x { y } else { x });
    let (n2, d2) = (if x2 < y2 { x2 } else { y2 }, if y2 > x2 { y2 } else { x2 });
    let part = |t: f64, c: f64| if n2 > t * d2 { c } else { 0.0 };
    let c = (part(T2[0], C[1]) + part(T2[1], C[1])) + part(T2[2], C[2]);
    let i = ((c.to_bits() >> 52) & 3) as usize;
    let u = (n - c * d) / (d + c * n);
    let z = u * u;
    let k = i + 4 * swap as usize;
    let flip = (swap as u64) << 63;
    let su = f64::from_bits(u.to_bits() ^ flip);
    by_precision!(precision, |q, sum| {
        let p = f64::from_bits(((u * z) * poly(z, q)).to_bits() ^ flip);
        match sum {
            FinalSum::TwoSum => {
                let kh = K_HI[k];
                let h = kh + su;
                let e = (kh - h) + su;
                h + ((e + K_LO[k]) + p)
            }
            FinalSum::Rounded => K_HI[k] + (su + p),
        }
    })
}

/// `atan2(y, x)` rounded to `f32` through [`atan2`] (what `to_euler`'s `f32` angles get before
/// their rounding; tested here).
#[cfg(test)]
fn atan2_f32(y: f32, x: f32) -> f32 {
    atan2(y as f64, x as f64, Precision::F32) as f32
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

/// Two independent four-quadrant `atan2(y[l], x[l])` at once, in the two lanes of an
/// [`F64x2`]: bit for bit the values of [`atan2_reduced`] with [`Operands::Signed`] on each
/// lane, or `None` where it would take the library function for either lane.
///
/// The same method written with lane operations, each the scalar kernel's IEEE operation:
/// `n`, `d` as minima and maxima (which also give the scalar `n = |y|`, `d = |x|` for a NaN);
/// the operand test of both lanes merged into one mask and one branch; the reduction
/// constant `c = C[i]` as `0.25 m0 + 0.25 m1 + 0.5 m2` from the three threshold masks
/// (nested, since rounding is monotone: `m2` implies `m1` implies `m0`); the sign flip from
/// the masks' sign bits; and the quadrant constant of each lane from its index
/// `i + 4 swap + 8 xneg` as one 16-byte load of [`K_PAIRS`].
#[inline(always)]
fn atan2_reduced_pair<const N: usize>(
    y: [f64; 2],
    x: [f64; 2],
    q: &[f64; N],
    sum: FinalSum,
) -> Option<[f64; 2]> {
    let (yv, xv) = (F64x2::new(y[0], y[1]), F64x2::new(x[0], x[1]));
    let (ax, ay) = (xv.abs(), yv.abs());
    let swap = ax.lt_mask(ay);
    let n = ax.min_or_second(ay);
    let d = ay.max_or_second(ax);
    // TINY <= d <= HUGE and n <= d in both lanes (all false for NaN operands): the lanes
    // where one of them fails, as one mask.
    let fail = F64x2::splat(TINY)
        .nle_mask(d)
        .or(d.nle_mask(F64x2::splat(HUGE)))
        .or(n.nle_mask(d));
    if fail.sign_bits() != 0 {
        return None;
    }
    let m = [
        (F64x2::splat(T[0]) * d).lt_mask(n),
        (F64x2::splat(T[1]) * d).lt_mask(n),
        (F64x2::splat(T[2]) * d).lt_mask(n),
    ];
    let c = (m[0].and(F64x2::splat(C[1])) + m[1].and(F64x2::splat(C[1])))
        + m[2].and(F64x2::splat(C[2]));
    let u = (n.sub(c * d)).div(d + c * n);
    let z = u * u;
    // Negated where exactly one of swap and xneg holds: the sign bit of swap xor x.
    let flip = swap.xor(xv).and(F64x2::splat(-0.0));
    let su = u.xor(flip);
    let p = ((u * z) * poly(z, q)).xor(flip);
    let [k0, k1] = F64x2::atan2_table_index(m, swap, xv);
    let (pair0, pair1) = (F64x2::load(&K_PAIRS[k0]), F64x2::load(&K_PAIRS[k1]));
    let kh = F64x2::low_lanes(pair0, pair1);
    let r = match sum {
        FinalSum::TwoSum => {
            let h = kh + su;
            let e = (kh.sub(h)) + su;
            h + ((e + F64x2::high_lanes(pair0, pair1)) + p)
        }
        FinalSum::Rounded => kh + (su + p),
    };
    Some(r.copysign(yv).to_array())
}

/// `[atan2(y[0], x[0]), atan2(y[1], x[1])]` to `precision`, both evaluated at once
/// ([`atan2_reduced_pair`]): the values of [`atan2`] on each lane, bit for bit, or `None`
/// where either lane has operands the polynomial does not take (the larger of `|y|`, `|x|`
/// zero or outside `[2^-1000, 2^1000]`, infinities, NaN), for callers with a path of their
/// own for those (there is no fallback to the library function here).
#[inline(always)]
pub(crate) fn atan2_pair(y: [f64; 2], x: [f64; 2], precision: Precision) -> Option<[f64; 2]> {
    by_precision!(precision, |q, sum| atan2_reduced_pair(y, x, q, sum))
}

/// `sin(x)` for `|x| <= 1.5708` as `x + x z Q(z)`, on the signed `x`: every operation is odd
/// in `x` (round to nearest is symmetric), so `sin(-x) = -sin(x)` bit for bit; only the sign
/// of `sin(-0)` needs the final `copysign` (`-0 + (+0)` is `+0`).
#[inline(always)]
fn sin_poly<V: Lanes, const N: usize>(x: V, q: &[f64; N]) -> V {
    let z = x * x;
    (x + x * (z * poly(z, q))).copysign(x)
}

/// `sin(x)` in `f64` to about an ulp (worst measured 0.79 ulp over 20 million arguments) for
/// `|x| <= 1.5708`, the library function beyond (and for infinities and NaN); see
/// [`sin_cos_parts`] for the method.
#[cfg(test)]
fn sin_f64(x: f64) -> f64 {
    let ax = x.abs();
    if ax > SIN_RANGE || ax.is_nan() {
        return sin_library(x);
    }
    sin_kernel_f64::<f64>(x)
}

/// Whether [`sin_cos_parts`]'s sine `s` includes the low part of `pi/2`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum SineLowPart {
    /// Included: `s` serves as the cosine above `pi/4`.
    Included,
    /// Left out: `s` serves only as the sine below `pi/4`, where the low part is zero.
    LeftOut,
}

/// The two polynomials of the `f64` sine and cosine, for `|x| <= 1.5708`: `(s, c, big)` with
/// `v = |x|` (`big` clear) or `v = pi/2 - |x|` (`big` set, `|x| > pi/4`), `s = sin(v)` and
/// `c = cos(v)` for the exact `v`.
///
/// Up to `pi/4`, `sin(v) = v + v z Q(z)` with [`SIN_F64`]; above, the reduction `v = pi/2 -
/// |x|` (Cody and Waite's two-part `pi/2`: `PIO2_HI - |x|` is exact there by Sterbenz's
/// lemma), and `cos(v) = 1 - z/2 + z^2 Q(z)` with [`COS_F64`], the `1 - z/2` rounded once
/// with its error carried (as in fdlibm's kernel cosine). The low part of `pi/2` enters both
/// to first order (`sin(v + lo) = sin(v) + lo cos(v)`, `cos(v + lo) = cos(v) - lo sin(v)`,
/// with `cos(v)` as `1 - v^2/2` and `sin(v)` as `v`). Branch-free: both are evaluated on the
/// same `z` and the caller selects, which costs less than a branch mispredicted about half
/// the time on random angles. The argument is `ax = |x|`.
///
/// Where `min` is one instruction ([`Lanes::MIN_IS_ONE_INSTRUCTION`]) `v` is `min(|x|, pi/2
/// - |x|)`: the same value, since `PIO2_HI = 2 FRAC_PI_4` exactly and `PIO2_HI - |x|` is
/// exact from `FRAC_PI_4` on (Sterbenz), so it is below `|x|` exactly when `|x| > FRAC_PI_4`,
/// equal to it at `FRAC_PI_4`, and above it below that.
#[inline(always)]
fn sin_cos_parts<V: Lanes>(ax: V, low: SineLowPart) -> (V, V, V) {
    let big = ax.gt_mask(core::f64::consts::FRAC_PI_4);
    let v = if V::MIN_IS_ONE_INSTRUCTION {
        ax.min_or_second(V::splat(PIO2_HI).sub(ax))
    } else {
        V::select(big, V::splat(PIO2_HI).sub(ax), ax)
    };
    let z = v * v;
    let lo = V::select(big, V::splat(PIO2_LO), V::splat(0.0));
    let hz = V::splat(0.5) * z;
    let w = V::splat(1.0).sub(hz);
    let s = match low {
        SineLowPart::Included => v + (v * (z * poly(z, &SIN_F64)) + lo * w),
        SineLowPart::LeftOut => v + v * (z * poly(z, &SIN_F64)),
    };
    let c = w + ((V::splat(1.0).sub(w)).sub(hz) + (z * (z * poly(z, &COS_F64))).sub(v * lo));
    (s, c, big)
}

/// The `f64` sine for `|x| <= 1.5708`: `sin(|x|)` is `s` or `c` of [`sin_cos_parts`], with
/// the sign of `x`.
#[inline(always)]
fn sin_kernel_f64<V: Lanes>(x: V) -> V {
    let (s, c, big) = sin_cos_parts(x.abs(), SineLowPart::LeftOut);
    V::select(big, c, s).copysign(x)
}

/// Two sines, `[sin(x[0]), sin(x[1])]`, to `precision` (each lane the scalar kernel); the
/// library function for both if either is beyond `pi/2` or NaN.
#[inline(always)]
pub(crate) fn sin_pair(x: [f64; 2], precision: Precision) -> [f64; 2] {
    let m = x[0].abs().max(x[1].abs());
    if m > SIN_RANGE || x[0].is_nan() || x[1].is_nan() {
        return [sin_library(x[0]), sin_library(x[1])];
    }
    match precision {
        Precision::F32 => [
            sin_poly::<f64, 5>(x[0], &SIN_F32),
            sin_poly::<f64, 5>(x[1], &SIN_F32),
        ],
        Precision::F64 => [sin_kernel_f64::<f64>(x[0]), sin_kernel_f64::<f64>(x[1])],
    }
}

/// [`sin_pair`] for arguments the caller knows to be in `[0, 1.5708]` (`+0` included; slerp's
/// `(1 - t) phi` and `t phi` for `0 < t < 1`): the same polynomials on the same values, so
/// the same results, without the range test and the sign handling (the identity on
/// non-negative arguments), both arguments in the lanes of one [`F64x2`]. Outside that range
/// the result is unspecified (but no UB).
#[inline(always)]
pub(crate) fn sin_pair_first_quadrant(x: [f64; 2], precision: Precision) -> [f64; 2] {
    let v = F64x2::new(x[0], x[1]);
    match precision {
        Precision::F32 => {
            let z = v * v;
            (v + v * (z * poly(z, &SIN_F32))).to_array()
        }
        Precision::F64 => sin_pair_first_quadrant_f64(v).to_array(),
    }
}

/// [`SIN_F64`] and [`COS_F64`] (with a zero of degree 6, which adds `+0` in Estrin's scheme
/// and so changes no value) in the lanes of an [`F64x2`], for each pair of lane flags `big`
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

/// The `f64` sines of [`sin_pair_first_quadrant`]: the values of [`sin_kernel_f64`] on each
/// lane, with one polynomial evaluation instead of two. Each lane's polynomial is the sine's
/// or the cosine's, its coefficients loaded per lane from [`SIN_COS_LANES`] by the lanes'
/// `big` flags, and both results are written as `A + (B + (M (z Q(z)) - D))`: `A = v`,
/// `B = +0`, `M = v`, `D = v lo = +0` for the sine (`v + v z Q(z)`: adding and subtracting
/// `+0` changes no value, and where `v z Q(z)` is `-0`, `v` is `+0` or larger than it),
/// `A = w`, `B = (1 - w) - z/2`, `M = z`, `D = v lo` for the cosine (the expression of
/// [`sin_cos_parts`]). The same operations on the same values, so the same bits (tested
/// against [`sin_pair`]).
#[inline(always)]
fn sin_pair_first_quadrant_f64(ax: F64x2) -> F64x2 {
    let big = ax.gt_mask(core::f64::consts::FRAC_PI_4);
    let v = ax.min_or_second(F64x2::splat(PIO2_HI).sub(ax));
    let z = v * v;
    let lo = F64x2::select(big, F64x2::splat(PIO2_LO), F64x2::splat(0.0));
    let hz = F64x2::splat(0.5) * z;
    let w = F64x2::splat(1.0).sub(hz);
    let c = &SIN_COS_LANES[big.sign_bits() as usize & 3];
    let q = estrin::<F64x2, 7>(z, |k| F64x2::load(&c[k]));
    let a = F64x2::select(big, w, v);
    let b = (F64x2::splat(1.0).sub(w)).sub(hz).and(big);
    let m = F64x2::select(big, z, v);
    a + (b + (m * (z * q)).sub(v * lo))
}

/// The `f32` slerp weights from the squared chords alone, for `0 < t < 1`:
/// `[sin((1 - t) phi) / sin(phi), +-sin(t phi) / sin(phi)]`, `phi` the angle of the shorter
/// arc, with `1 / sin(phi)` taken as `2 / (n x)` (`n = sqrt(n2)`, `x = sqrt(x2)`). `d2 = |a -
/// b|^2` and `m2 = |a + b|^2` are the squared chords to `b` and to `-b`, `n2 <= x2` the same
/// two sorted. The second weight is negated when `m2 < d2`, i.e. when `-b` is the end of the
/// shorter arc: slerp's choice as a sign on a weight (exact, so the values are those of the
/// weights applied to `-b`).
///
/// Method. The half angle is `h = phi / 2 = atan(r)`, `r = n / x` in `[0, 1]`; with the
/// rational [`ATAN_PQ_F32`], `h = r P(r^2) / Q(r^2)`. Written with the homogeneous forms
/// `P~(n2, x2) = x2^4 P(n2 / x2)` and `Q~` (degree 4 in the squares), and with the sine's
/// argument `w = alpha h` (`alpha = 2 - 2t`, `2t`) and `sin(w) = w S(w^2)` ([`SINC_F32`]):
///
/// `k = w / sin(phi) = w 2 / (n x) = 2 alpha P~ / (x2 Q~)` and `w^2 = k^2 n2 x2 / 4`,
///
/// so no square root, no `atan` reduction and no separate `1 / sin(phi)` are needed: one
/// division (both lanes at once), then the sine polynomial on `w^2`, and the weight is
/// `k S(w^2)`. In the code the factor 2 of `k` sits in `alpha`, and the polynomial takes
/// `4 w^2 = k^2 n2 x2` with its coefficients scaled by powers of 4 ([`SINC4_F32`]): exact
/// scalings, which change no bit. Every quantity is non-negative and every coefficient
/// positive, so each operation adds a relative error of at most 2^-53; with the two
/// approximations (1.66e-12 for `h`, 2.46e-11 for `S`) the weights carry relative errors near
/// `3e-11` before the rounding to `f32` (measured in the tests).
///
/// Domain: `f64::MIN_POSITIVE <= n2 <= x2` and `2^-100 <= x2 <= 2^100` (so that `x2 Q~`, of
/// degree 5 in the squares, and the other products neither overflow nor underflow, with a
/// wide margin; [`SLERP_F32_X2_RANGE`]), and `0 < t < 1`; elsewhere the result is
/// unspecified (but no UB).
#[inline(always)]
pub(crate) fn slerp_weights_for_f32(d2: f64, m2: f64, n2: f64, x2: f64, t: f64) -> [f64; 2] {
    let (k, s) = slerp_weight_factors_f32(n2, x2, t);
    // Lane 1: m2 < d2 (lane 0, d2 < m2, is masked off).
    let flip = F64x2::new(d2, m2)
        .lt_mask(F64x2::new(m2, d2))
        .and(F64x2::new(0.0, -0.0));
    (k.xor(flip) * s).to_array()
}

/// `(k, s)` of [`slerp_weights_for_f32`] in lanes.
#[inline(always)]
fn slerp_weight_factors_f32(n2: f64, x2: f64, t: f64) -> (F64x2, F64x2) {
    let (u, v) = (F64x2::splat(n2), F64x2::splat(x2));
    let (uu, uv, vv) = (u * u, u * v, v * v);
    let c = |k: usize| F64x2::load(&ATAN_PQ_F32[k]);
    // [P~, Q~] in the two lanes.
    let pq = (c(0) * vv + c(1) * uv) * vv + ((c(2) * vv + c(3) * uv) + c(4) * uu) * uu;
    let [p, q] = pq.to_array();
    // 2 alpha, so that k = 2 alpha P~ / (x2 Q~) is one product and one quotient.
    let alpha2 = F64x2::new(4.0 - 4.0 * t, 4.0 * t);
    let k = (alpha2 * F64x2::splat(p)).div(F64x2::splat(x2 * q));
    // 4 w^2 = k^2 n2 x2 (w = k n x / 2, no second division) with n2 x2 from the polynomial's
    // products, and S(w^2) as S4(4 w^2); every factor of 2 or 4 is exact, so the values are
    // those of `k * (k * (n2 x2 / 4))` and `SINC_F32` bit for bit.
    let z4 = k * (k * uv);
    let s = poly(z4, &SINC4_F32);
    (k, s)
}

/// The range of `x2` (the larger squared chord) where [`slerp_weights_for_f32`] is valid:
/// `[2^-100, 2^100]`.
pub(crate) const SLERP_F32_X2_RANGE: (f64, f64) = (7.888609052210118e-31, 1.2676506002282294e30);

/// `(sin(x) / x, cos(x))` for results to be rounded to `f32` (the exponential map's factor
/// `sin(theta/2) / theta` is half the first), without a division: for `|x| <= 1.5708` the
/// short sine polynomial `sin(x) = x (1 + z Q(z))` ([`SIN_F32`]) gives `sin(x) / x = 1 + z
/// Q(z)` directly (exactly 1 at `x = 0`), in one lane of an [`F64x2`], and the cosine as
/// `sin(pi/2 - |x|)` in the other (as in [`sin_cos`]); relative errors near `1e-10`.
/// Beyond, and for infinities and NaN, the library `sin` and `cos` and a division.
#[inline(always)]
pub(crate) fn sinc_cos_for_f32(x: f64) -> (f64, f64) {
    let ax = x.abs();
    if ax > SIN_RANGE || ax.is_nan() {
        let (s, c) = sin_cos_library(x);
        return (s / x, c);
    }
    sinc_cos_for_f32_in_range(x)
}

/// Whether `x` is in the range of the `sin` and `cos` polynomials, `|x| <= 1.5708` (false for
/// NaN): where [`sin_cos`] and [`sinc_cos_for_f32`] are [`sin_cos_in_range`] and
/// [`sinc_cos_for_f32_in_range`]. (Those two keep their own form of the test, `|x| > 1.5708`
/// or NaN, the same condition, which compiles to shorter code in their callers.)
#[inline(always)]
pub(crate) fn in_sin_range(x: f64) -> bool {
    x.abs() <= SIN_RANGE
}

/// [`sinc_cos_for_f32`] for `x` [`in_sin_range`]: the polynomials alone, without the test
/// and the library fallback (for callers that test the range themselves, such as a batch
/// that evaluates a block unconditionally and redoes the rows out of range). Outside the
/// range the result is unspecified (but no UB).
#[inline(always)]
pub(crate) fn sinc_cos_for_f32_in_range(x: f64) -> (f64, f64) {
    let ax = x.abs();
    let v = F64x2::new(ax, (PIO2_HI - ax) + PIO2_LO);
    let z = v * v;
    let q = z * poly(z, &SIN_F32);
    let [q0, _] = q.to_array();
    let [_, c] = (v + v * q).to_array();
    (1.0 + q0, c)
}

/// `(sin(x), cos(x))` to `precision`, for `|x| <= 1.5708` by the kernels, the library
/// functions beyond (and for infinities and NaN).
///
/// [`Precision::F64`]: one evaluation of [`sin_cos_parts`], whose `s` and `c` are the sine
/// and the cosine of `|x|` or the other way round (above `pi/4`); each about an ulp (worst
/// measured 0.79 ulp for the sine, 0.8 for the cosine, in the tests). [`Precision::F32`]: the
/// short sine polynomial [`SIN_F32`] in both lanes of an [`F64x2`], on `x` and on `pi/2 -
/// |x|` (`PIO2_HI - |x|`, exact above `pi/4` and rounded below, where the cosine is at least
/// `0.7`, plus `PIO2_LO`): relative errors near `1e-10`.
#[inline(always)]
pub(crate) fn sin_cos(x: f64, precision: Precision) -> (f64, f64) {
    let ax = x.abs();
    if ax > SIN_RANGE || ax.is_nan() {
        return sin_cos_library(x);
    }
    sin_cos_in_range(x, precision)
}

/// [`sin_cos`] for `x` [`in_sin_range`]: the polynomials alone, as
/// [`sinc_cos_for_f32_in_range`] is for [`sinc_cos_for_f32`]. Outside the range the result is
/// unspecified (but no UB).
#[inline(always)]
pub(crate) fn sin_cos_in_range(x: f64, precision: Precision) -> (f64, f64) {
    let ax = x.abs();
    match precision {
        Precision::F32 => {
            let [s, c] = sin_poly(F64x2::new(x, (PIO2_HI - ax) + PIO2_LO), &SIN_F32).to_array();
            (s, c)
        }
        Precision::F64 => {
            let (s, c, big) = sin_cos_parts(ax, SineLowPart::Included);
            let sin = <f64 as Lanes>::select(big, c, s).copysign(x);
            let cos = <f64 as Lanes>::select(big, s, c);
            (sin, cos)
        }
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
