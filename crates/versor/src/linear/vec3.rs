//! [`Vec3`]: a 3-vector, used both for points and for directions.

use core::ops::{
    Add, AddAssign, Div, DivAssign, Index, IndexMut, Mul, MulAssign, Neg, Sub, SubAssign,
};

use crate::{Error, Real};

/// A 3-vector `(x, y, z)`.
///
/// The same type stands for points and for directions; which one a value means shows in the
/// function that consumes it ([`Mat4::transform_point`](crate::Mat4::transform_point) versus
/// [`Mat4::transform_vector`](crate::Mat4::transform_vector)). Coordinates are in a right-handed
/// frame: `X.cross(Y) == Z`.
///
/// ```
/// use versor::Vec3;
/// let a = Vec3::new(1.0, 2.0, 3.0);
/// let b = Vec3::new(-2.0, 0.5, 1.0);
/// assert_eq!(a + b, Vec3::new(-1.0, 2.5, 4.0));
/// assert_eq!(a.dot(b), 2.0);
/// assert_eq!(Vec3::<f64>::X.cross(Vec3::Y), Vec3::Z);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Vec3<T> {
    /// The x coordinate.
    pub x: T,
    /// The y coordinate.
    pub y: T,
    /// The z coordinate.
    pub z: T,
}

impl<T: Real> Vec3<T> {
    /// The zero vector (also the origin).
    pub const ZERO: Self = Self::new(T::ZERO, T::ZERO, T::ZERO);
    /// The unit x axis `(1, 0, 0)`.
    pub const X: Self = Self::new(T::ONE, T::ZERO, T::ZERO);
    /// The unit y axis `(0, 1, 0)`.
    pub const Y: Self = Self::new(T::ZERO, T::ONE, T::ZERO);
    /// The unit z axis `(0, 0, 1)`.
    pub const Z: Self = Self::new(T::ZERO, T::ZERO, T::ONE);

    /// Creates a vector from its coordinates.
    #[inline]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }

    /// A vector with all three coordinates equal to `v`.
    #[inline]
    pub const fn splat(v: T) -> Self {
        Self::new(v, v, v)
    }

    /// Creates a vector from an array `[x, y, z]`.
    #[inline]
    pub const fn from_array(a: [T; 3]) -> Self {
        Self::new(a[0], a[1], a[2])
    }

    /// The coordinates as an array `[x, y, z]`.
    #[inline]
    pub const fn to_array(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }

    /// The unit vector along axis `i` (0 = x, 1 = y, 2 = z). Any other `i` gives z.
    #[inline]
    pub fn unit(i: usize) -> Self {
        match i {
            0 => Self::X,
            1 => Self::Y,
            _ => Self::Z,
        }
    }

    /// Dot product `x1 x2 + y1 y2 + z1 z2`.
    #[inline]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product `self x o`, right-handed: `X.cross(Y) == Z`.
    ///
    /// `(a x b) = (a_y b_z - a_z b_y, a_z b_x - a_x b_z, a_x b_y - a_y b_x)`; it equals the
    /// cross-product matrix [`Mat3::skew`](crate::Mat3::skew)`(a)` times `b`.
    #[inline]
    pub fn cross(self, o: Self) -> Self {
        Self::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// The cross product with each component accurate to about an ulp of its exact value, even
    /// when `self` and `o` are nearly parallel and the plain [`cross`](Self::cross) cancels.
    ///
    /// Each component `a b - c d` is computed by Kahan's difference of products with fused
    /// multiply-adds (`w = c d; e = fma(-c, d, w); f = fma(a, b, -w); f + e`), which is within
    /// 2 ulps of the exact value (Jeannerod, Louvet & Muller 2013, "Further analysis of Kahan's
    /// algorithm for the accurate computation of 2x2 determinants", Math. Comp. 82). Use it
    /// where the direction of a tiny cross product matters (the axis between nearly
    /// (anti)parallel vectors); elsewhere [`cross`](Self::cross) is enough.
    #[inline]
    pub fn cross_precise(self, o: Self) -> Self {
        #[inline]
        fn dop<T: Real>(a: T, b: T, c: T, d: T) -> T {
            let w = c * d;
            let e = (-c).mul_add(d, w);
            let f = a.mul_add(b, -w);
            f + e
        }
        Self::new(
            dop(self.y, o.z, self.z, o.y),
            dop(self.z, o.x, self.x, o.z),
            dop(self.x, o.y, self.y, o.x),
        )
    }

    /// Squared Euclidean length `x^2 + y^2 + z^2`, within about an ulp. Overflows to infinity
    /// for `|v|` above about `1e154` (f64) or `1e19` (f32); [`length`](Self::length) rescales.
    #[inline]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// Euclidean length.
    ///
    /// Computed as `sqrt(x^2 + y^2 + z^2)` when that neither overflows nor underflows, and with
    /// a rescaling by the largest coordinate otherwise, so `Vec3::new(1e-200, 0, 0).length()`
    /// is `1e-200` and `Vec3::splat(1e300).length()` is finite. Relative error about one ulp.
    #[inline]
    pub fn length(self) -> T {
        crate::scalar::scaled_length(self.to_array())
    }

    /// The largest absolute coordinate `max(|x|, |y|, |z|)` (the infinity norm).
    #[inline]
    pub fn max_abs_element(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// The unit vector in the direction of `self`.
    ///
    /// Exact in direction up to rounding (relative error a few ulps) for any finite non-zero
    /// input, including tiny and huge ones.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a coordinate is NaN or infinite, [`Error::ZeroNorm`] if the vector
    /// is zero.
    ///
    /// See also [`normalize`](Self::normalize), which returns NaN instead of an error.
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        let m = self.max_abs_element();
        if m == T::ZERO {
            return Err(Error::ZeroNorm);
        }
        let s = self.length_squared();
        if s.is_finite() && s >= T::MIN_POSITIVE {
            return Ok(self / s.sqrt());
        }
        let v = self / m;
        Ok(v / v.length_squared().sqrt())
    }

    /// The unit vector in the direction of `self`, or all-NaN for a zero or non-finite input.
    ///
    /// This is the infallible form of [`try_normalize`](Self::try_normalize); the NaN result on
    /// bad input is deliberate and documented so it propagates visibly.
    #[inline]
    pub fn normalize(self) -> Self {
        self.try_normalize().unwrap_or(Self::splat(T::NAN))
    }

    /// Whether `|length - 1| <= tol`, tested without a square root as
    /// `|length_squared - 1| <= 2 tol` (the same to first order in `tol`). False for NaN.
    #[inline]
    pub fn is_normalized(self, tol: T) -> bool {
        (self.length_squared() - T::ONE).abs() <= T::TWO * tol
    }

    /// Whether every coordinate is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// Whether any coordinate is NaN.
    #[inline]
    pub fn is_nan(self) -> bool {
        self.x.is_nan() || self.y.is_nan() || self.z.is_nan()
    }

    /// Component-wise product `(x1 x2, y1 y2, z1 z2)`.
    #[inline]
    pub fn mul_elementwise(self, o: Self) -> Self {
        Self::new(self.x * o.x, self.y * o.y, self.z * o.z)
    }

    /// Component-wise absolute value.
    #[inline]
    pub fn abs(self) -> Self {
        Self::new(self.x.abs(), self.y.abs(), self.z.abs())
    }

    /// Linear interpolation `self + (o - self) t`; exact at `t = 0` and `t = 1`.
    #[inline]
    pub fn lerp(self, o: Self, t: T) -> Self {
        if t == T::ONE {
            return o;
        }
        self + (o - self) * t
    }

    /// Euclidean distance `|self - o|`.
    #[inline]
    pub fn distance(self, o: Self) -> T {
        (self - o).length()
    }

    /// A unit vector perpendicular to `self` (which should be unit length).
    ///
    /// Uses the branch-free construction of Duff et al. 2017, "Building an Orthonormal Basis,
    /// Revisited" (JCGT 6(1)), listing 3: continuous except across `z = 0`, exact to a few ulps.
    /// For a non-unit input the result is perpendicular but not unit length.
    #[inline]
    pub fn any_orthonormal(self) -> Self {
        let sign = T::ONE.copysign(self.z);
        let a = -T::ONE / (sign + self.z);
        let b = self.x * self.y * a;
        Self::new(
            T::ONE + sign * self.x * self.x * a,
            sign * b,
            -sign * self.x,
        )
    }

    /// The largest absolute coordinate difference `max_i |self_i - o_i|`.
    ///
    /// This is the distance the accuracy tests use.
    #[inline]
    pub fn max_abs_diff(self, o: Self) -> T {
        (self - o).max_abs_element()
    }

    /// Converts each coordinate to another precision (rounding to nearest for f64 to f32).
    #[inline]
    pub fn cast<U: Real>(self) -> Vec3<U> {
        Vec3::new(
            U::from_f64(self.x.to_f64()),
            U::from_f64(self.y.to_f64()),
            U::from_f64(self.z.to_f64()),
        )
    }
}

impl<T: Real> Add for Vec3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Real> Sub for Vec3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real> Neg for Vec3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<T: Real> Mul<T> for Vec3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

impl<T: Real> Div<T> for Vec3<T> {
    type Output = Self;
    #[inline]
    fn div(self, s: T) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}

impl<T: Real> AddAssign for Vec3<T> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<T: Real> SubAssign for Vec3<T> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<T: Real> MulAssign<T> for Vec3<T> {
    #[inline]
    fn mul_assign(&mut self, s: T) {
        *self = *self * s;
    }
}

impl<T: Real> DivAssign<T> for Vec3<T> {
    #[inline]
    fn div_assign(&mut self, s: T) {
        *self = *self / s;
    }
}

impl<T> Index<usize> for Vec3<T> {
    type Output = T;
    /// Coordinate `i` (0 = x, 1 = y, 2 = z).
    ///
    /// # Panics
    /// If `i > 2` (a programming error, not bad data).
    #[inline]
    fn index(&self, i: usize) -> &T {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            _ => panic!("Vec3 index {i} out of range 0..3"),
        }
    }
}

impl<T> IndexMut<usize> for Vec3<T> {
    /// Coordinate `i` (0 = x, 1 = y, 2 = z).
    ///
    /// # Panics
    /// If `i > 2` (a programming error, not bad data).
    #[inline]
    fn index_mut(&mut self, i: usize) -> &mut T {
        match i {
            0 => &mut self.x,
            1 => &mut self.y,
            2 => &mut self.z,
            _ => panic!("Vec3 index {i} out of range 0..3"),
        }
    }
}

impl<T: Real> From<[T; 3]> for Vec3<T> {
    #[inline]
    fn from(a: [T; 3]) -> Self {
        Self::from_array(a)
    }
}

impl<T: Real> From<Vec3<T>> for [T; 3] {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        v.to_array()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn length_is_robust_to_scale() {
        assert_eq!(Vec3::new(3.0, 4.0, 0.0).length(), 5.0);
        assert_eq!(Vec3::new(3e-200, 4e-200, 0.0).length(), 5e-200);
        let big = Vec3::new(3e300, 4e300, 0.0f64).length();
        assert!((big - 5e300).abs() <= 5e300 * 4.0 * f64::EPSILON, "{big}");
        assert_eq!(Vec3::<f64>::ZERO.length(), 0.0);
        assert!(Vec3::new(f64::NAN, 0.0, 0.0).length().is_nan());
        assert_eq!(Vec3::new(f64::INFINITY, 0.0, 1.0).length(), f64::INFINITY);
    }

    #[test]
    fn normalize_errors_and_tiny_inputs() {
        assert_eq!(Vec3::<f64>::ZERO.try_normalize(), Err(Error::ZeroNorm));
        assert_eq!(
            Vec3::new(f32::NAN, 1.0, 0.0).try_normalize(),
            Err(Error::NonFinite)
        );
        assert_eq!(
            Vec3::new(f64::INFINITY, 1.0, 0.0).try_normalize(),
            Err(Error::NonFinite)
        );
        let n = Vec3::new(1e-300, -1e-300, 0.0f64).try_normalize().unwrap();
        let h = core::f64::consts::FRAC_1_SQRT_2;
        assert!(
            n.max_abs_diff(Vec3::new(h, -h, 0.0)) <= 2.0 * f64::EPSILON,
            "{n:?}"
        );
        assert!(Vec3::<f64>::ZERO.normalize().is_nan());
    }

    #[test]
    fn orthonormal_is_perpendicular() {
        for v in [
            Vec3::X,
            Vec3::Y,
            Vec3::Z,
            -Vec3::Z,
            Vec3::new(0.6, 0.0, -0.8f64),
        ] {
            let p = v.any_orthonormal();
            assert!(p.dot(v).abs() <= 4.0 * f64::EPSILON, "{v:?} {p:?}");
            assert!(
                (p.length() - 1.0).abs() <= 4.0 * f64::EPSILON,
                "{v:?} {p:?}"
            );
        }
    }
}
