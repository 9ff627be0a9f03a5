//! [`Vec4`]: a homogeneous 4-vector.

use core::ops::{Add, Index, IndexMut, Mul, Neg, Sub};

use crate::{Error, Real, Vec3};

/// A homogeneous 4-vector `(x, y, z, w)`.
///
/// A point `p` is `(p, 1)`, a direction `d` is `(d, 0)`: a 4x4 transform moves points by its
/// translation but leaves directions unmoved. Any `(x, y, z, w)` with `w != 0` stands for the
/// Cartesian point `(x/w, y/w, z/w)`, the *homogeneous divide* ([`Vec4::to_point`]).
///
/// ```
/// use versor::{Vec3, Vec4};
/// let p = Vec4::from_point(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(p, Vec4::new(1.0, 2.0, 3.0, 1.0));
/// assert_eq!(Vec4::new(2.0, 4.0, 6.0, 2.0).to_point(), Ok(Vec3::new(1.0, 2.0, 3.0)));
/// ```
///
/// Layout: `#[repr(C)]`, the four values in order, aligned to 16 bytes (as glam's `Vec4`), so
/// a `Vec4<f32>` and each column of a [`Mat4<f32>`](crate::Mat4) is one aligned SSE register
/// load; the size is exactly four values (no padding, 16 bytes for `f32`, 32 for `f64`).
/// Reinterpreting a `&[f32]` as vectors (with the `bytemuck` feature) therefore needs
/// 16-byte-aligned data.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(16))]
pub struct Vec4<T> {
    /// The x coordinate.
    pub x: T,
    /// The y coordinate.
    pub y: T,
    /// The z coordinate.
    pub z: T,
    /// The homogeneous coordinate: 1 for points, 0 for directions.
    pub w: T,
}

impl<T: Real> Vec4<T> {
    /// The zero vector.
    pub const ZERO: Self = Self::new(T::ZERO, T::ZERO, T::ZERO, T::ZERO);

    /// Creates a vector from its coordinates.
    #[inline]
    pub const fn new(x: T, y: T, z: T, w: T) -> Self {
        Self { x, y, z, w }
    }

    /// The homogeneous form `(p, 1)` of a point.
    #[inline]
    pub const fn from_point(p: Vec3<T>) -> Self {
        Self::new(p.x, p.y, p.z, T::ONE)
    }

    /// The homogeneous form `(d, 0)` of a direction.
    #[inline]
    pub const fn from_vector(d: Vec3<T>) -> Self {
        Self::new(d.x, d.y, d.z, T::ZERO)
    }

    /// Creates a vector from an array `[x, y, z, w]`.
    #[inline]
    pub const fn from_array(a: [T; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }

    /// The coordinates as an array `[x, y, z, w]`.
    #[inline]
    pub const fn to_array(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// The first three coordinates `(x, y, z)`, ignoring `w`.
    #[inline]
    pub const fn xyz(self) -> Vec3<T> {
        Vec3::new(self.x, self.y, self.z)
    }

    /// The homogeneous divide: the Cartesian point `(x/w, y/w, z/w)`.
    ///
    /// # Errors
    /// [`Error::PointAtInfinity`] if `w == 0` (a direction, or a point projected to infinity),
    /// [`Error::NonFinite`] if a coordinate is NaN or infinite.
    #[inline]
    pub fn to_point(self) -> Result<Vec3<T>, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        if self.w == T::ZERO {
            return Err(Error::PointAtInfinity);
        }
        if self.w == T::ONE {
            return Ok(self.xyz());
        }
        Ok(self.xyz() / self.w)
    }

    /// Dot product of all four coordinates, `x1 x2 + y1 y2 + z1 z2 + w1 w2`.
    #[inline]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z + self.w * o.w
    }

    /// Euclidean length of all four coordinates, `sqrt(x^2 + y^2 + z^2 + w^2)`, without
    /// rescaling: within about an ulp, but it overflows to infinity above about `1e154` (f64)
    /// or `1e19` (f32) and loses precision below about `1e-154` (f64) or `1e-19` (f32), where
    /// the squares underflow ([`Vec3::length`](crate::Vec3::length) rescales).
    #[inline]
    pub fn length(self) -> T {
        self.dot(self).sqrt()
    }

    /// Whether every coordinate is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }

    /// The largest absolute coordinate difference `max_i |self_i - o_i|`.
    #[inline]
    pub fn max_abs_diff(self, o: Self) -> T {
        (self.x - o.x)
            .abs()
            .max((self.y - o.y).abs())
            .max((self.z - o.z).abs())
            .max((self.w - o.w).abs())
    }
}

impl<T: Real> Add for Vec4<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z, self.w + o.w)
    }
}

impl<T: Real> Sub for Vec4<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z, self.w - o.w)
    }
}

impl<T: Real> Neg for Vec4<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z, -self.w)
    }
}

impl<T: Real> Mul<T> for Vec4<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s, self.w * s)
    }
}

impl<T> Index<usize> for Vec4<T> {
    type Output = T;
    /// Coordinate `i` (0 = x, 1 = y, 2 = z, 3 = w).
    ///
    /// # Panics
    /// If `i > 3` (a programming error, not bad data).
    #[inline]
    fn index(&self, i: usize) -> &T {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            3 => &self.w,
            _ => panic!("Vec4 index {i} out of range 0..4"),
        }
    }
}

impl<T> IndexMut<usize> for Vec4<T> {
    /// Coordinate `i` (0 = x, 1 = y, 2 = z, 3 = w).
    ///
    /// # Panics
    /// If `i > 3` (a programming error, not bad data).
    #[inline]
    fn index_mut(&mut self, i: usize) -> &mut T {
        match i {
            0 => &mut self.x,
            1 => &mut self.y,
            2 => &mut self.z,
            3 => &mut self.w,
            _ => panic!("Vec4 index {i} out of range 0..4"),
        }
    }
}

impl<T: Real> From<[T; 4]> for Vec4<T> {
    #[inline]
    fn from(a: [T; 4]) -> Self {
        Self::from_array(a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn homogeneous_divide() {
        assert_eq!(
            Vec4::new(1.0, 2.0, 3.0, 0.0).to_point(),
            Err(Error::PointAtInfinity)
        );
        assert_eq!(
            Vec4::new(f64::NAN, 2.0, 3.0, 1.0).to_point(),
            Err(Error::NonFinite)
        );
        assert_eq!(
            Vec4::new(-1.0, 2.0, 3.0, -0.5f32).to_point(),
            Ok(Vec3::new(2.0, -4.0, -6.0))
        );
    }
}
