//! The scalar layer: [`Real`], implemented for `f32` and `f64` only.
//!
//! Every type in versor is generic over one scalar `T: Real`. The trait is *sealed*: it cannot be
//! implemented outside this crate, so adding a method to it is never a breaking change and every
//! algorithm knows exactly which two number types it must be correct for. We chose one small
//! generic trait over two concrete copies of every type (as glam generates) so that each
//! algorithm is written, documented and tested once; monomorphisation makes the generic code as
//! fast as a concrete one.
//!
//! The transcendental functions come from `std` when the `std` feature is on (the default) and
//! from the [`libm`](https://docs.rs/libm) crate otherwise, so the crate also builds for
//! `no_std` targets with `--no-default-features --features libm`.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, Sub, SubAssign};

/// The seal of [`Real`], and the hidden kernel hooks.
///
/// `Sealed` is public but lives in a private module, so no other crate can implement it (and
/// with it [`Real`]) or name its methods. Its methods are the hooks through which the generic
/// code reaches the kernels of each precision (`kernels::backend`, the fastest this target
/// has, bit-identical on every target). Arguments and results are plain arrays (a quaternion
/// `[x, y, z, w]`, a matrix as its columns), so the hooks know nothing of the public types and
/// cost nothing to call; the 4x4 transpose and product borrow their columns and write the
/// result through `out`, so that the kernels move whole columns (see `Mat4::cols_ref`).
pub(crate) mod sealed {
    use crate::kernels::Cols4;

    /// Implemented for `f32` and `f64` only; see the [module](self).
    pub trait Sealed: Sized {
        /// The Hamilton product `q p` of `[x, y, z, w]` quaternions (`Quat * Quat`).
        fn quat_mul(q: [Self; 4], p: [Self; 4]) -> [Self; 4];
        /// The same product by the portable kernel on every target, for loops over many
        /// products, which the compiler vectorises across products.
        fn quat_mul_portable(q: [Self; 4], p: [Self; 4]) -> [Self; 4];
        /// The transpose of `m`, written to `out` (`Mat4::transpose`).
        fn mat4_transpose(m: &Cols4<Self>, out: &mut Cols4<Self>);
        /// Matrix times vector (`Mat4::mul_vec4`).
        fn mat4_mul_vec4(m: Cols4<Self>, v: [Self; 4]) -> [Self; 4];
        /// The matrix product `a b`, written to `out` (`Mat4 * Mat4`).
        fn mat4_mul(a: &Cols4<Self>, b: &Cols4<Self>, out: &mut Cols4<Self>);
        /// The determinant (`Mat4::determinant`).
        fn mat4_determinant(m: Cols4<Self>) -> Self;
        /// The 4x4 inverse (`Mat4::inverse`), with its errors.
        fn mat4_inverse(m: Cols4<Self>) -> Result<Cols4<Self>, crate::Error>;
        /// Matrix product (`Mat3 * Mat3`), the matrices as columns.
        fn mat3_mul(a: [[Self; 3]; 3], b: [[Self; 3]; 3]) -> [[Self; 3]; 3];
        /// The 3x3 inverse (`Mat3::inverse`), with its errors.
        fn mat3_inverse(m: [[Self; 3]; 3]) -> Result<[[Self; 3]; 3], crate::Error>;
    }

    /// The hooks of one precision, each the backend's kernel of that name.
    macro_rules! hooks {
        ($t:ident) => {
            impl Sealed for $t {
                #[inline(always)]
                fn quat_mul(q: [$t; 4], p: [$t; 4]) -> [$t; 4] {
                    crate::kernels::backend::$t::quat_mul(q, p)
                }
                #[inline(always)]
                fn quat_mul_portable(q: [$t; 4], p: [$t; 4]) -> [$t; 4] {
                    crate::kernels::portable::$t::quat_mul(q, p)
                }
                #[inline(always)]
                fn mat4_transpose(m: &Cols4<$t>, out: &mut Cols4<$t>) {
                    crate::kernels::backend::$t::mat4_transpose(m, out)
                }
                #[inline(always)]
                fn mat4_mul_vec4(m: Cols4<$t>, v: [$t; 4]) -> [$t; 4] {
                    crate::kernels::backend::$t::mat4_mul_vec4(m, v)
                }
                #[inline(always)]
                fn mat4_mul(a: &Cols4<$t>, b: &Cols4<$t>, out: &mut Cols4<$t>) {
                    crate::kernels::backend::$t::mat4_mul(a, b, out)
                }
                #[inline(always)]
                fn mat4_determinant(m: Cols4<$t>) -> $t {
                    crate::kernels::backend::$t::mat4_determinant(m)
                }
                #[inline(always)]
                fn mat4_inverse(m: Cols4<$t>) -> Result<Cols4<$t>, crate::Error> {
                    crate::kernels::backend::$t::mat4_inverse(m)
                }
                #[inline(always)]
                fn mat3_mul(a: [[$t; 3]; 3], b: [[$t; 3]; 3]) -> [[$t; 3]; 3] {
                    crate::kernels::backend::$t::mat3_mul(a, b)
                }
                #[inline(always)]
                fn mat3_inverse(m: [[$t; 3]; 3]) -> Result<[[$t; 3]; 3], crate::Error> {
                    crate::kernels::backend::$t::mat3_inverse(m)
                }
            }
        };
    }

    hooks!(f32);
    hooks!(f64);
}

/// `v_0^2 + v_1^2 + ... + v_(N-1)^2`, summed from the left: the sum whose square root is
/// [`scaled_length`] when [`is_normal_sum_of_squares`] holds.
#[inline(always)]
pub(crate) fn sum_of_squares<T: Real, const N: usize>(v: [T; N]) -> T {
    v[1..].iter().fold(v[0] * v[0], |s, &x| s + x * x)
}

/// Whether a [`sum_of_squares`] is finite and normal (neither overflowed nor near
/// underflow), so that its square root is [`scaled_length`]'s result (false for NaN).
#[inline(always)]
pub(crate) fn is_normal_sum_of_squares<T: Real>(s: T) -> bool {
    s.is_finite() && s >= T::MIN_POSITIVE
}

/// The Euclidean length `sqrt(v_0^2 + ... + v_(N-1)^2)` of the coordinates `v` (a vector's or
/// a quaternion's), without overflow or underflow: the plain formula when the sum of squares is
/// finite and normal, otherwise the coordinates are divided by the largest `|v_i|` first and
/// the result scaled back, so tiny (subnormal) and huge inputs keep about one ulp of relative
/// error. Returns 0 for all zeros, infinity when a coordinate is infinite (and none NaN), and
/// NaN when one is NaN.
#[inline]
pub(crate) fn scaled_length<T: Real, const N: usize>(v: [T; N]) -> T {
    let s = sum_of_squares(v);
    if is_normal_sum_of_squares(s) {
        return s.sqrt();
    }
    let m = v[1..].iter().fold(v[0].abs(), |m, &x| m.max(x.abs()));
    if m == T::ZERO || !m.is_finite() {
        return if v.iter().any(|x| x.is_nan()) {
            T::NAN
        } else {
            m
        };
    }
    m * sum_of_squares(v.map(|x| x / m)).sqrt()
}

/// A floating-point scalar: `f32` or `f64`.
///
/// Sealed: only the two IEEE binary floating-point types implement it. The methods are the
/// standard library's functions of the same name (or `libm`'s under `no_std`), with their
/// precision: correctly rounded `sqrt`, and about one ulp for the trigonometric functions.
///
/// ```
/// use versor::Real;
/// fn half_turn<T: Real>() -> T { T::PI }
/// assert_eq!(half_turn::<f64>(), core::f64::consts::PI);
/// assert_eq!(half_turn::<f32>(), core::f32::consts::PI);
/// ```
pub trait Real:
    sealed::Sealed
    + Copy
    + Default
    + PartialEq
    + PartialOrd
    + Debug
    + Display
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Rem<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
{
    /// Zero.
    const ZERO: Self;
    /// One.
    const ONE: Self;
    /// Two.
    const TWO: Self;
    /// One half.
    const HALF: Self;
    /// pi, the half turn.
    const PI: Self;
    /// pi / 2, the quarter turn.
    const FRAC_PI_2: Self;
    /// 2 pi, the full turn.
    const TAU: Self;
    /// Machine epsilon: the gap between 1 and the next larger number (2^-23 or 2^-52).
    const EPSILON: Self;
    /// The largest finite value.
    const MAX: Self;
    /// The smallest positive normal value.
    const MIN_POSITIVE: Self;
    /// Not a number.
    const NAN: Self;

    /// Converts from `f64`, rounding to nearest for `f32`.
    fn from_f64(v: f64) -> Self;
    /// Converts to `f64` (exact for both types).
    fn to_f64(self) -> f64;
    /// Square root, correctly rounded. NaN for negative input.
    fn sqrt(self) -> Self;
    /// Sine of an angle in radians.
    fn sin(self) -> Self;
    /// Cosine of an angle in radians.
    fn cos(self) -> Self;
    /// Sine and cosine together.
    fn sin_cos(self) -> (Self, Self);
    /// Tangent of an angle in radians.
    fn tan(self) -> Self;
    /// Four-quadrant arctangent of `self / x`, in [-pi, pi]; `atan2(0, 0) = 0`.
    fn atan2(self, x: Self) -> Self;
    /// Arcsine, in [-pi/2, pi/2]; NaN outside [-1, 1].
    fn asin(self) -> Self;
    /// Arccosine, in [0, pi]; NaN outside [-1, 1].
    fn acos(self) -> Self;
    /// `sqrt(self^2 + y^2)` without undue overflow or underflow.
    fn hypot(self, y: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Largest integer not greater than `self`.
    fn floor(self) -> Self;
    /// Nearest integer, halfway cases away from zero.
    fn round(self) -> Self;
    /// `self` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// Whether the value is neither infinite nor NaN.
    fn is_finite(self) -> bool;
    /// Whether the value is NaN.
    fn is_nan(self) -> bool;
    /// Whether the sign bit is set (true for -0.0).
    fn is_sign_negative(self) -> bool;
    /// The fused multiply-add `self * a + b` with a single rounding (in software where the CPU
    /// has no FMA instruction: correct but slow). Used only where the single rounding matters
    /// for accuracy, never for speed.
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// The larger of two values; if one is NaN, the other.
    fn max(self, other: Self) -> Self;
    /// The smaller of two values; if one is NaN, the other.
    fn min(self, other: Self) -> Self;
    /// Degrees to radians.
    fn to_radians(self) -> Self;
    /// Radians to degrees.
    fn to_degrees(self) -> Self;

    /// Wraps an angle into [-pi, pi] (pi stays pi; -pi stays -pi).
    ///
    /// Computed as the remainder `self % TAU` (exact: the floating-point remainder has no
    /// rounding) moved once by `TAU` into [-pi, pi] (exact too, as `TAU = 2 PI`), so the
    /// result is `self` minus an exact multiple of the rounded `TAU`, and always in range:
    /// equal to the true angle up to the rounding of `TAU` itself times the number of turns.
    /// (The former `self - TAU * round(self / TAU)` rounded the product, and for `f32` angles
    /// near `1e5` and beyond could leave `|result| > pi`: found by the serde_json fuzzer.)
    /// Non-finite input gives NaN.
    #[inline]
    fn wrap_angle(self) -> Self {
        if self.abs() <= Self::PI {
            return self;
        }
        let r = self % Self::TAU;
        if r > Self::PI {
            r - Self::TAU
        } else if r < -Self::PI {
            r + Self::TAU
        } else {
            r
        }
    }
}

macro_rules! real_impl {
    ($t:ident, $libm_sqrt:ident, $libm_sin:ident, $libm_cos:ident, $libm_tan:ident,
     $libm_atan2:ident, $libm_asin:ident, $libm_acos:ident, $libm_hypot:ident,
     $libm_floor:ident, $libm_round:ident, $libm_fma:ident) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::$t::consts::PI;
            const FRAC_PI_2: Self = core::$t::consts::FRAC_PI_2;
            const TAU: Self = core::$t::consts::TAU;
            const EPSILON: Self = $t::EPSILON;
            const MAX: Self = $t::MAX;
            const MIN_POSITIVE: Self = $t::MIN_POSITIVE;
            const NAN: Self = $t::NAN;

            #[inline]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn sqrt(self) -> Self {
                #[cfg(feature = "std")]
                return $t::sqrt(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_sqrt(self);
            }
            #[inline]
            fn sin(self) -> Self {
                #[cfg(feature = "std")]
                return $t::sin(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_sin(self);
            }
            #[inline]
            fn cos(self) -> Self {
                #[cfg(feature = "std")]
                return $t::cos(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_cos(self);
            }
            #[inline]
            fn sin_cos(self) -> (Self, Self) {
                (Real::sin(self), Real::cos(self))
            }
            #[inline]
            fn tan(self) -> Self {
                #[cfg(feature = "std")]
                return $t::tan(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_tan(self);
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                #[cfg(feature = "std")]
                return $t::atan2(self, x);
                #[cfg(not(feature = "std"))]
                return libm::$libm_atan2(self, x);
            }
            #[inline]
            fn asin(self) -> Self {
                #[cfg(feature = "std")]
                return $t::asin(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_asin(self);
            }
            #[inline]
            fn acos(self) -> Self {
                #[cfg(feature = "std")]
                return $t::acos(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_acos(self);
            }
            #[inline]
            fn hypot(self, y: Self) -> Self {
                #[cfg(feature = "std")]
                return $t::hypot(self, y);
                #[cfg(not(feature = "std"))]
                return libm::$libm_hypot(self, y);
            }
            #[inline]
            fn mul_add(self, a: Self, b: Self) -> Self {
                #[cfg(feature = "std")]
                return $t::mul_add(self, a, b);
                #[cfg(not(feature = "std"))]
                return libm::$libm_fma(self, a, b);
            }
            #[inline]
            fn abs(self) -> Self {
                $t::abs(self)
            }
            #[inline]
            fn floor(self) -> Self {
                #[cfg(feature = "std")]
                return $t::floor(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_floor(self);
            }
            #[inline]
            fn round(self) -> Self {
                #[cfg(feature = "std")]
                return $t::round(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_round(self);
            }
            #[inline]
            fn copysign(self, sign: Self) -> Self {
                $t::copysign(self, sign)
            }
            #[inline]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline]
            fn is_nan(self) -> bool {
                $t::is_nan(self)
            }
            #[inline]
            fn is_sign_negative(self) -> bool {
                $t::is_sign_negative(self)
            }
            #[inline]
            fn max(self, other: Self) -> Self {
                $t::max(self, other)
            }
            #[inline]
            fn min(self, other: Self) -> Self {
                $t::min(self, other)
            }
            #[inline]
            fn to_radians(self) -> Self {
                $t::to_radians(self)
            }
            #[inline]
            fn to_degrees(self) -> Self {
                $t::to_degrees(self)
            }
        }
    };
}

real_impl!(f32, sqrtf, sinf, cosf, tanf, atan2f, asinf, acosf, hypotf, floorf, roundf, fmaf);
real_impl!(f64, sqrt, sin, cos, tan, atan2, asin, acos, hypot, floor, round, fma);

#[cfg(test)]
mod tests {
    use super::Real;

    #[test]
    fn wrap_angle_keeps_range() {
        assert_eq!(Real::wrap_angle(3.0f64), 3.0);
        assert_eq!(Real::wrap_angle(f64::PI), f64::PI);
        assert_eq!(Real::wrap_angle(-f64::PI), -f64::PI);
        let w = Real::wrap_angle(3.0 * f64::PI / 2.0);
        assert!((w + f64::PI / 2.0).abs() < 1e-15, "{w}");
        let w = Real::wrap_angle(-7.0f32);
        assert!((w - (-7.0 + core::f32::consts::TAU)).abs() < 1e-6, "{w}");
        assert!(Real::wrap_angle(f64::INFINITY).is_nan());
        // Found by the serde_json fuzzer (an axis-angle of 131072 radians in f32 kept that
        // angle): large angles stay in range, and the remainder is the exact one.
        for x in [131072.0f32, -131072.0, 1e10, 3e38, 7.0, -9.5] {
            let w = Real::wrap_angle(x);
            assert!(w.abs() <= core::f32::consts::PI, "{x}: {w}");
            let exact = (f64::from(x) % f64::from(core::f32::consts::TAU)) as f32;
            assert!(
                w == exact || (w - exact).abs() == core::f32::consts::TAU,
                "{x}: {w} {exact}"
            );
        }
        for x in [1e300f64, -4e15, 1e6 + 0.5] {
            assert!(Real::wrap_angle(x).abs() <= f64::PI, "{x}");
        }
    }

    #[test]
    fn constants_match_core() {
        assert_eq!(<f64 as Real>::TAU, 2.0 * core::f64::consts::PI);
        assert_eq!(<f32 as Real>::EPSILON, f32::EPSILON);
        assert_eq!(<f32 as Real>::from_f64(0.1), 0.1f32);
    }
}
