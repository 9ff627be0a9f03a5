//! Inverting badly scaled matrices: the fallback of the 3x3 and 4x4 inverse kernels
//! (`Mat3::inverse`, `Mat4::inverse`) when the direct kernel's result cannot be used.
//!
//! The direct kernels form `adj(M) / det(M)`. Their intermediate products grow like the
//! `n`-th power of the elements, so a matrix whose inverse is perfectly representable can
//! still overflow or underflow the determinant: `1e10 I` in `f32` 4x4 has `det = 1e40`
//! (beyond `f32::MAX`), and then `1 / det` is zero. The kernels therefore accept a result
//! only when `|det|` is a normal number whose reciprocal is normal too
//! ([`det_is_usable`]), and the public functions send every other finite matrix here.
//!
//! Method (column equilibration, e.g. Higham 2002, "Accuracy and Stability of Numerical
//! Algorithms", 2nd ed., sec. 7.3): write `M = N S^-1` with `S = diag(s_j)` and each `s_j` a
//! power of two chosen so that column `j` of `N = M S` has its largest element in `[1, 2)`.
//! Scaling by a power of two is exact, and the elements of `N` are bounded, so its adjugate
//! and determinant cannot overflow; `det(N)` underflows only when `N` is singular to working
//! precision (its condition number beyond `1e300`). Then `M^-1 = S N^-1`: row `j` of `N^-1`
//! times `s_j`, exact again unless the true inverse itself overflows or underflows. All of
//! it runs in `f64`, also for `f32` matrices (converted exactly, the result rounded once).

use super::float::Float;

/// Whether `1 / det` can scale an adjugate without losing precision: `|det|` and `1 / |det|`
/// both normal numbers (`MIN_POSITIVE <= |det| <= 1 / MIN_POSITIVE`). False for zero,
/// subnormal, huge, infinite and NaN determinants.
#[inline(always)]
pub(crate) fn det_is_usable<T: Float>(det: T) -> bool {
    let a = det.abs();
    a >= T::MIN_POSITIVE && a <= T::ONE / T::MIN_POSITIVE
}

/// [`det_is_usable`] for `f64` on the bits: `MIN_POSITIVE <= |det| <= 2^1022` as one
/// unsigned range test of the bits without the sign (zero, subnormals, huge numbers,
/// infinities and NaNs fall outside). Integer instructions, which leave the vector units to
/// the kernels.
// Used by the SSE2 kernels; tested on every target.
#[cfg_attr(
    not(all(target_arch = "x86_64", target_feature = "sse2")),
    allow(dead_code)
)]
#[inline(always)]
pub(crate) fn det_bits_usable_f64(det: f64) -> bool {
    const LO: u64 = f64::MIN_POSITIVE.to_bits() << 1;
    const HI: u64 = (1.0 / f64::MIN_POSITIVE).to_bits() << 1;
    (det.to_bits() << 1).wrapping_sub(LO) <= HI - LO
}

/// [`det_bits_usable_f64`] for `f32`.
// Used by the SSE2 kernels; tested on every target.
#[cfg_attr(
    not(all(target_arch = "x86_64", target_feature = "sse2")),
    allow(dead_code)
)]
#[inline(always)]
pub(crate) fn det_bits_usable_f32(det: f32) -> bool {
    const LO: u32 = f32::MIN_POSITIVE.to_bits() << 1;
    const HI: u32 = (1.0 / f32::MIN_POSITIVE).to_bits() << 1;
    (det.to_bits() << 1).wrapping_sub(LO) <= HI - LO
}

/// The determinant's term of the kernels' quick test, `4 (det + 1 / det)`: finite only when
/// `|det|` and `1 / |det|` are both below `2^(emax - 1)` (`det` and `1 / det` have the same
/// sign, so the sum is at least either), hence normal numbers, which is what
/// [`det_is_usable`] asks; NaN or infinite for zero, subnormal, huge, infinite and NaN
/// determinants. Added to the quick test's sum of the result's elements, one finiteness test
/// then covers both (it refuses a little more than [`det_is_usable`] within a factor 4 of
/// the limits; the slow path settles those).
#[inline(always)]
pub(crate) fn det_guard<T: Float>(det: T, inv_det: T) -> T {
    (det + inv_det) * T::from_f64(4.0)
}

/// `2^-e` for the binary exponent `e` of a positive finite `x` (`2^e <= x < 2^(e+1)`), with
/// `e` clamped to `[-1022, 1022]` so that the scale and its reciprocal are normal numbers
/// (`x` subnormal gets `2^1022`).
#[inline]
fn inverse_power_of_two(x: f64) -> f64 {
    let biased = ((x.to_bits() >> 52) & 0x7ff) as i64;
    // Biased exponent 0 is a subnormal x: the largest allowed scale.
    let e = (biased - 1023).clamp(-1022, 1022);
    f64::from_bits(((1023 - e) as u64) << 52)
}

/// The inverse of the finite `N x N` matrix with columns `cols`, by column equilibration and
/// the direct `kernel` (see the module documentation), or `None` if the matrix is singular to
/// working precision or its inverse overflows `f64`.
#[cold]
#[inline(never)]
pub(crate) fn inverse<const N: usize>(
    cols: [[f64; N]; N],
    kernel: impl Fn([[f64; N]; N]) -> Option<[[f64; N]; N]>,
) -> Option<[[f64; N]; N]> {
    let mut scales = [0.0; N];
    let mut n = cols;
    for (col, s) in n.iter_mut().zip(scales.iter_mut()) {
        let max = col.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if max == 0.0 {
            // A zero column: singular.
            return None;
        }
        *s = inverse_power_of_two(max);
        for x in col.iter_mut() {
            *x *= *s;
        }
    }
    let mut inv = kernel(n)?;
    // M^-1 = S N^-1: row j (element j of every column) times s_j.
    for col in inv.iter_mut() {
        for (x, s) in col.iter_mut().zip(scales) {
            *x *= s;
        }
    }
    inv.iter().flatten().all(|x| x.is_finite()).then_some(inv)
}

/// The slow path of the `N x N` inverses, taken only when the direct kernel's quick test
/// refused: [`Error::NonFinite`](crate::Error::NonFinite) for non-finite input; the direct
/// result if `exact` (the kernel with the exact finiteness test) accepts it, for the quick
/// test's false alarms (finite elements whose sum overflows); else the equilibrated inverse
/// ([`inverse`], in `f64` with `exact64`) rounded to `T`, or
/// [`Error::Singular`](crate::Error::Singular) if that fails or overflows `T`.
#[cold]
#[inline(never)]
pub(crate) fn slow_inverse<T: Float, const N: usize>(
    cols: [[T; N]; N],
    exact: impl Fn([[T; N]; N]) -> Option<[[T; N]; N]>,
    exact64: impl Fn([[f64; N]; N]) -> Option<[[f64; N]; N]>,
) -> Result<[[T; N]; N], crate::Error> {
    use crate::Error;
    if !cols.iter().flatten().all(|x| x.is_finite()) {
        return Err(Error::NonFinite);
    }
    if let Some(inv) = exact(cols) {
        return Ok(inv);
    }
    let inv = inverse(cols.map(|c| c.map(T::to_f64)), exact64).ok_or(Error::Singular)?;
    let inv = inv.map(|c| c.map(T::from_f64));
    // An f32 result can overflow where the f64 one did not.
    if inv.iter().flatten().all(|x| x.is_finite()) {
        Ok(inv)
    } else {
        Err(Error::Singular)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_of_two() {
        assert_eq!(inverse_power_of_two(1.0), 1.0);
        assert_eq!(inverse_power_of_two(1.999), 1.0);
        assert_eq!(inverse_power_of_two(2.0), 0.5);
        assert_eq!(inverse_power_of_two(0.75), 2.0);
        assert_eq!(inverse_power_of_two(1e300), 2f64.powi(-996));
        assert_eq!(inverse_power_of_two(f64::MAX), 2f64.powi(-1022));
        assert_eq!(inverse_power_of_two(f64::MIN_POSITIVE), 2f64.powi(1022));
        assert_eq!(inverse_power_of_two(5e-324), 2f64.powi(1022));
    }

    #[test]
    fn guard_is_finite_only_for_usable_determinants() {
        let g = |d: f64| det_guard(d, 1.0 / d).is_finite();
        for d in [1.0, -1.0, 1e300, -1e-300, 2f64.powi(1020), 2f64.powi(-1020)] {
            assert!(g(d) && det_is_usable(d), "{d}");
        }
        for d in [
            0.0,
            -0.0,
            1e-310,
            2f64.powi(1022),
            1e308,
            f64::INFINITY,
            f64::NAN,
        ] {
            assert!(!g(d), "{d}");
        }
        let g32 = |d: f32| det_guard(d, 1.0 / d).is_finite();
        assert!(g32(1e37) && g32(-1e-37) && !g32(1e38) && !g32(1e-38) && !g32(0.0));
        // Finite only where usable.
        let mut x = 1e-320f64;
        while x < 1e308 {
            assert!(!g(x) || det_is_usable(x), "{x}");
            x *= 1.37;
        }
    }

    #[test]
    fn usable_determinant_bits() {
        let mut x = 1e-320f64;
        while x < 1e308 {
            for d in [x, -x, x.next_up(), x.next_down()] {
                assert_eq!(det_bits_usable_f64(d), det_is_usable(d), "{d}");
                let d = d as f32;
                assert_eq!(det_bits_usable_f32(d), det_is_usable(d), "{d}");
            }
            x *= 1.37;
        }
        for d in [
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::MIN_POSITIVE.next_down(),
            1.0 / f64::MIN_POSITIVE,
            -1.0 / f64::MIN_POSITIVE,
            (1.0 / f64::MIN_POSITIVE).next_up(),
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ] {
            assert_eq!(det_bits_usable_f64(d), det_is_usable(d), "{d}");
        }
        for d in [
            0.0,
            -0.0,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::MIN_POSITIVE.next_down(),
            1.0 / f32::MIN_POSITIVE,
            (1.0 / f32::MIN_POSITIVE).next_up(),
            -(1.0 / f32::MIN_POSITIVE).next_up(),
            f32::MAX,
            f32::INFINITY,
            f32::NAN,
        ] {
            assert_eq!(det_bits_usable_f32(d), det_is_usable(d), "{d}");
        }
    }

    #[test]
    fn usable_determinants() {
        assert!(det_is_usable(1.0f64));
        assert!(det_is_usable(-f64::MIN_POSITIVE));
        assert!(det_is_usable(1.0 / f64::MIN_POSITIVE));
        assert!(!det_is_usable(0.0f64));
        assert!(!det_is_usable(-0.0f64));
        assert!(!det_is_usable(f64::MIN_POSITIVE / 2.0));
        assert!(!det_is_usable(2.0 / f64::MIN_POSITIVE));
        assert!(!det_is_usable(f64::INFINITY));
        assert!(!det_is_usable(f64::NAN));
        assert!(det_is_usable(1e37f32));
        assert!(!det_is_usable(1e38f32));
        assert!(!det_is_usable(1e-39f32));
        assert!(!det_is_usable(f32::MAX));
    }
}
