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
/// code reaches the platform's fastest kernel for each precision: each has the portable scalar
/// kernel as its default, and on `x86_64` `f32` overrides all of them and `f64` the 4x4 and
/// 3x3 inverses with the SSE2 kernels of `simd.rs` (bit-identical to the scalar ones; see there).
/// Arguments and results are plain arrays (a quaternion `[x, y, z, w]`, a matrix as its
/// columns), so the hooks know nothing of the public types and cost nothing to call; the 4x4
/// transpose and product borrow their columns and write the result through `out`, so that
/// the `f32` kernels move whole columns (see `Mat4::cols_ref`).
pub(crate) mod sealed {
    use super::Real;
    use crate::linear::mat4::scalar as mat4;

    /// A 4x4 matrix as its four columns.
    pub type Cols4<T> = [[T; 4]; 4];

    /// Implemented for `f32` and `f64` only; see the [module](self).
    pub trait Sealed: Sized {
        /// The Hamilton product `q p` of `[x, y, z, w]` quaternions (`Quat * Quat`).
        #[inline(always)]
        fn quat_mul(q: [Self; 4], p: [Self; 4]) -> [Self; 4]
        where
            Self: Real,
        {
            super::scalar_quat_mul(q, p)
        }
        /// The transpose of `m`, written to `out` (`Mat4::transpose`).
        #[inline(always)]
        fn mat4_transpose(m: &Cols4<Self>, out: &mut Cols4<Self>)
        where
            Self: Real,
        {
            *out = mat4::transpose(*m)
        }
        /// Matrix times vector (`Mat4::mul_vec4`).
        #[inline(always)]
        fn mat4_mul_vec4(m: Cols4<Self>, v: [Self; 4]) -> [Self; 4]
        where
            Self: Real,
        {
            mat4::mul_vec4(m, v)
        }
        /// The matrix product `a b`, written to `out` (`Mat4 * Mat4`).
        #[inline(always)]
        fn mat4_mul(a: &Cols4<Self>, b: &Cols4<Self>, out: &mut Cols4<Self>)
        where
            Self: Real,
        {
            *out = mat4::mul(*a, *b)
        }
        /// The determinant (`Mat4::determinant`).
        #[inline(always)]
        fn mat4_determinant(m: Cols4<Self>) -> Self
        where
            Self: Real,
        {
            mat4::determinant(m)
        }
        /// The 4x4 inverse (`Mat4::inverse`): the kernel, and where its test refuses, the
        /// slow path `mat4::inverse_slow` (its errors, or the equilibrated inverse).
        #[inline(always)]
        fn mat4_inverse(m: Cols4<Self>) -> Result<Cols4<Self>, crate::Error>
        where
            Self: Real,
        {
            match mat4::inverse(m) {
                Some(inv) => Ok(inv),
                None => crate::linear::mat4::inverse_slow(m),
            }
        }
        /// Matrix product (`Mat3 * Mat3`), the matrices as columns.
        #[inline(always)]
        fn mat3_mul(a: [[Self; 3]; 3], b: [[Self; 3]; 3]) -> [[Self; 3]; 3]
        where
            Self: Real,
        {
            crate::linear::mat3::scalar_mul(a, b)
        }
        /// The 3x3 inverse (`Mat3::inverse`): the kernel, and where its quick test refuses,
        /// the slow path `mat3::inverse_slow` (its errors, or the equilibrated inverse).
        #[inline(always)]
        fn mat3_inverse(m: [[Self; 3]; 3]) -> Result<[[Self; 3]; 3], crate::Error>
        where
            Self: Real,
        {
            match crate::linear::mat3::scalar_inverse(m) {
                Some(inv) => Ok(inv),
                None => crate::linear::mat3::inverse_slow(m),
            }
        }
    }

    /// `f32` takes the SSE2 kernels where the target has SSE2 (all of x86_64).
    impl Sealed for f32 {
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn quat_mul(q: [f32; 4], p: [f32; 4]) -> [f32; 4] {
            crate::kernels::sse2::quat_mul(q, p)
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat4_transpose(m: &Cols4<f32>, out: &mut Cols4<f32>) {
            crate::kernels::sse2::mat4_transpose(m, out)
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat4_mul_vec4(m: Cols4<f32>, v: [f32; 4]) -> [f32; 4] {
            crate::kernels::sse2::mat4_mul_vec4(m, v)
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat4_mul(a: &Cols4<f32>, b: &Cols4<f32>, out: &mut Cols4<f32>) {
            crate::kernels::sse2::mat4_mul(a, b, out)
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat4_determinant(m: Cols4<f32>) -> f32 {
            crate::kernels::sse2::mat4_determinant(m)
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat4_inverse(m: Cols4<f32>) -> Result<Cols4<f32>, crate::Error> {
            crate::kernels::sse2::mat4_inverse(m)
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat3_mul(a: [[f32; 3]; 3], b: [[f32; 3]; 3]) -> [[f32; 3]; 3] {
            crate::kernels::sse2::mat3_mul(a, b)
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
            crate::kernels::sse2::mat3_inverse(m)
        }
    }

    /// `f64` takes the SSE2 kernels of the 4x4 and 3x3 inverses (two lanes to a register;
    /// the 3x3 one arranges its work around the division as the `f32` one does). Its other
    /// operations stay scalar: the compiler vectorises those about as well (a hand-written
    /// two-lane determinant measured slower than the compiler's code for the scalar one).
    impl Sealed for f64 {
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat4_inverse(m: Cols4<f64>) -> Result<Cols4<f64>, crate::Error> {
            match crate::kernels::sse2::mat4_inverse_f64(m) {
                Some(inv) => Ok(inv),
                None => crate::linear::mat4::inverse_slow(m),
            }
        }
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        #[inline(always)]
        fn mat3_inverse(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
            crate::kernels::sse2::mat3_inverse_f64(m)
        }
    }
}

/// The scalar Hamilton product `q p` of `[x, y, z, w]` quaternions, the default of the
/// quaternion-product hook (see [`sealed`]):
///
/// ```text
/// q p = (s_q z_p + s_p z_q + z_q x z_p,  s_q s_p - z_q . z_p)
/// ```
///
/// written out per coefficient and summed left to right; the SSE2 kernel keeps this order.
#[inline(always)]
pub(crate) fn scalar_quat_mul<T: Real>(q: [T; 4], p: [T; 4]) -> [T; 4] {
    let [qx, qy, qz, qw] = q;
    let [px, py, pz, pw] = p;
    [
        qw * px + qx * pw + qy * pz - qz * py,
        qw * py - qx * pz + qy * pw + qz * px,
        qw * pz + qx * py - qy * px + qz * pw,
        qw * pw - qx * px - qy * py - qz * pz,
    ]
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
    /// Computed as `self - TAU * round(self / TAU)`, which is exact for |self| <= 2 pi up to
    /// the rounding of `TAU` itself. Non-finite input gives NaN.
    #[inline]
    fn wrap_angle(self) -> Self {
        if self.abs() <= Self::PI {
            return self;
        }
        self - Self::TAU * (self / Self::TAU).round()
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
    }

    #[test]
    fn constants_match_core() {
        assert_eq!(<f64 as Real>::TAU, 2.0 * core::f64::consts::PI);
        assert_eq!(<f32 as Real>::EPSILON, f32::EPSILON);
        assert_eq!(<f32 as Real>::from_f64(0.1), 0.1f32);
    }
}
