//! [`Affine3`]: a linear 3x3 map plus a translation, and its decomposition.

use core::ops::Mul;

use crate::{Error, Mat3, Mat4, Real, RotationMatrix, Shear, Vec3};

/// An affine transform `p' = A p + t`: a linear part `A` (any invertible or singular 3x3) and a
/// translation `t`.
///
/// It is the 4x4 matrix `[A t; 0 1]` without the constant bottom row, so it composes and inverts
/// more cheaply than a general [`Mat4`]. `a * b` is "first `b`, then `a`".
///
/// ```
/// use versor::{Affine3, Vec3};
/// let t = Affine3::from_translation(Vec3::new(1.0, 0.0, 0.0));
/// let s = Affine3::from_scale(Vec3::new(2.0, 3.0, 4.0));
/// let m = t * s; // scale first, then translate
/// assert_eq!(m.transform_point(Vec3::new(1.0, 1.0, 1.0)), Vec3::new(3.0, 3.0, 4.0));
/// assert_eq!(m.transform_vector(Vec3::new(1.0, 1.0, 1.0)), Vec3::new(2.0, 3.0, 4.0));
/// let back = m.inverse().unwrap().transform_point(Vec3::new(3.0, 3.0, 4.0));
/// assert!(back.max_abs_diff(Vec3::new(1.0, 1.0, 1.0)) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Affine3<T> {
    /// The linear part `A`.
    pub linear: Mat3<T>,
    /// The translation `t`.
    pub translation: Vec3<T>,
}

/// An affine transform split into simple factors: `M = T * R * S * H`.
///
/// Applied to a point, the factors act right to left: first the shear `H` (upper-triangular:
/// `x' = x + h_xy y + h_xz z`, `y' = y + h_yz z`), then the non-uniform scale `S`, then the
/// rotation `R`, then the translation `T`. This is the factorisation of Thomas 1991
/// ("Decomposing a matrix into simple transformations", Graphics Gems II), the same one
/// transforms3d's `decompose44` returns as `T, R, Z, S`.
///
/// ```
/// use versor::{Affine3, Mat3, Shear, Vec3};
/// let m = Affine3::from_translation(Vec3::new(1.0, 2.0, 3.0))
///     * Affine3::from_mat3(Mat3::rotation_z(0.5))
///     * Affine3::from_scale(Vec3::new(2.0, 3.0, 4.0))
///     * Affine3::from_shear(Shear::upper(0.1, 0.2, 0.3));
/// let d = m.decompose().unwrap();
/// assert!(d.scale.max_abs_diff(Vec3::new(2.0, 3.0, 4.0)) < 1e-14);
/// assert!((d.shear.xy - 0.1f64).abs() < 1e-14 && (d.shear.yz - 0.3f64).abs() < 1e-14);
/// assert!(d.to_affine().linear.max_abs_diff(&m.linear) < 1e-14);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decomposition<T> {
    /// The translation `T`.
    pub translation: Vec3<T>,
    /// The rotation `R` (proper: determinant +1).
    pub rotation: RotationMatrix<T>,
    /// The scale factors `S = diag(scale)`. `x` is negative when the input was a reflection;
    /// `y` and `z` are always positive.
    pub scale: Vec3<T>,
    /// The shear `H`, upper-triangular: only `xy`, `xz` and `yz` can be non-zero.
    pub shear: Shear<T>,
}

impl<T: Real> Decomposition<T> {
    /// Composes the factors back: `T * R * S * H`.
    #[inline]
    pub fn to_affine(&self) -> Affine3<T> {
        let linear =
            *self.rotation.as_mat3() * Mat3::from_scale(self.scale) * Mat3::from_shear(self.shear);
        Affine3::new(linear, self.translation)
    }
}

impl<T: Real> Affine3<T> {
    /// The identity transform.
    pub const IDENTITY: Self = Self::new(Mat3::IDENTITY, Vec3::ZERO);

    /// Creates a transform from its linear part and translation.
    #[inline]
    pub const fn new(linear: Mat3<T>, translation: Vec3<T>) -> Self {
        Self {
            linear,
            translation,
        }
    }

    /// A pure linear map (no translation).
    #[inline]
    pub const fn from_mat3(linear: Mat3<T>) -> Self {
        Self::new(linear, Vec3::ZERO)
    }

    /// A translation by `t`.
    #[inline]
    pub const fn from_translation(t: Vec3<T>) -> Self {
        Self::new(Mat3::IDENTITY, t)
    }

    /// A non-uniform scale `diag(s)`.
    #[inline]
    pub const fn from_scale(s: Vec3<T>) -> Self {
        Self::from_mat3(Mat3::from_scale(s))
    }

    /// The lecture's shear (see [`Shear`]).
    #[inline]
    pub const fn from_shear(h: Shear<T>) -> Self {
        Self::from_mat3(Mat3::from_shear(h))
    }

    /// The rotation `R` about the origin.
    #[inline]
    pub fn from_rotation(r: RotationMatrix<T>) -> Self {
        Self::from_mat3(*r.as_mat3())
    }

    /// Reads an affine 4x4 matrix.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite element; [`Error::Projective`] if the bottom
    /// row is not exactly `[0, 0, 0, 1]`.
    pub fn from_mat4(m: &Mat4<T>) -> Result<Self, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        if !m.is_affine() {
            return Err(Error::Projective);
        }
        Ok(Self::new(m.linear(), m.translation()))
    }

    /// The 4x4 matrix `[A t; 0 1]`.
    #[inline]
    pub const fn to_mat4(&self) -> Mat4<T> {
        Mat4::from_mat3_translation(self.linear, self.translation)
    }

    /// Transforms a point: `A p + t`.
    #[inline]
    pub fn transform_point(&self, p: Vec3<T>) -> Vec3<T> {
        self.linear * p + self.translation
    }

    /// Transforms a direction: `A d` (translation does not apply).
    #[inline]
    pub fn transform_vector(&self, d: Vec3<T>) -> Vec3<T> {
        self.linear * d
    }

    /// The inverse `p = A^-1 (p' - t)`, i.e. `[A^-1, -A^-1 t]`: one 3x3 inverse
    /// ([`Mat3::inverse`], with its precision) and one product, so the bottom row stays exactly
    /// `[0, 0, 0, 1]`, which a general [`Mat4::inverse`] only reproduces to rounding.
    ///
    /// # Errors
    /// As [`Mat3::inverse`]: [`Error::NonFinite`] or [`Error::Singular`]; also
    /// [`Error::NonFinite`] for a non-finite translation.
    #[inline]
    pub fn inverse(&self) -> Result<Self, Error> {
        if !self.translation.is_finite() {
            return Err(Error::NonFinite);
        }
        let inv = self.linear.inverse()?;
        Ok(Self::new(inv, -(inv * self.translation)))
    }

    /// Whether every element is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.linear.is_finite() && self.translation.is_finite()
    }

    /// The largest element difference of the two 3x4 matrices.
    #[inline]
    pub fn max_abs_diff(&self, o: &Self) -> T {
        self.linear
            .max_abs_diff(&o.linear)
            .max(self.translation.max_abs_diff(o.translation))
    }

    /// Splits the transform into translation, rotation, scale and shear:
    /// `self = T * R * S * H` (see [`Decomposition`]).
    ///
    /// Method: a QR factorisation of `A` by modified Gram-Schmidt on the columns with one
    /// re-orthogonalisation pass ("twice is enough": Giraud, Langou & Rozloznik 2005, "The loss
    /// of orthogonality in the Gram-Schmidt orthogonalization process"), so `R` is orthonormal to
    /// a few ulps however ill-conditioned `A` is. The upper-triangular factor is then split into
    /// its diagonal (the scales) and a unit upper-triangular shear. [`Decomposition::to_affine`]
    /// reproduces `self` to a few ulps of the largest element.
    ///
    /// A reflection (`det A < 0`) keeps `R` proper and shows as a negative `scale.x`, as
    /// transforms3d's `decompose44` does.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite element. [`Error::Singular`] when a column of
    /// `A` lies in the span of the previous ones to within rounding: its component orthogonal to
    /// them is at most `8 eps` times its length plus the rounding carried over from the earlier
    /// columns (`8 eps |r12| |c1| / n1` for the third column), so a zero scale is reported even
    /// when the other two columns are nearly parallel; this includes a zero column. Columns of very
    /// different lengths are fine: `diag(1, 1, 1e-20)` decomposes exactly.
    pub fn decompose(&self) -> Result<Decomposition<T>, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        let [c0, c1, c2] = self.linear.cols;
        let tiny = T::from_f64(8.0) * T::EPSILON;
        let n0 = c0.length();
        if n0 == T::ZERO {
            return Err(Error::Singular);
        }
        let q0 = c0 / n0;
        // Column 1 minus its projection on q0, twice.
        let mut r01 = q0.dot(c1);
        let mut u1 = c1 - q0 * r01;
        let d = q0.dot(u1);
        r01 += d;
        u1 -= q0 * d;
        let n1 = u1.length();
        if n1 <= tiny * c1.length() {
            return Err(Error::Singular);
        }
        let q1 = u1 / n1;
        // Column 2 minus its projections on q0 and q1, twice.
        let mut r02 = q0.dot(c2);
        let mut u2 = c2 - q0 * r02;
        let mut r12 = q1.dot(u2);
        u2 -= q1 * r12;
        let d0 = q0.dot(u2);
        u2 -= q0 * d0;
        let d1 = q1.dot(u2);
        u2 -= q1 * d1;
        r02 += d0;
        r12 += d1;
        let n2 = u2.length();
        // The rounding of q1 (tilted when c1 is nearly parallel to c0) leaves a residual of
        // about eps |r12| |c1| / n1 in u2 on top of eps |c2|: below that, c2 is in the span.
        if n2 <= tiny * (c2.length() + r12.abs() * c1.length() / n1) {
            return Err(Error::Singular);
        }
        let q2 = u2 / n2;
        let mut q = Mat3::from_cols(q0, q1, q2);
        let mut scale = Vec3::new(n0, n1, n2);
        // q is orthogonal; det(q) = sign(det A). Move a reflection into the x scale.
        if q.determinant() < T::ZERO {
            q.cols[0] = -q.cols[0];
            scale.x = -scale.x;
            r01 = -r01;
            r02 = -r02;
        }
        let shear = Shear::upper(r01 / scale.x, r02 / scale.x, r12 / n1);
        Ok(Decomposition {
            translation: self.translation,
            rotation: RotationMatrix::from_orthonormal_unchecked(q),
            scale,
            shear,
        })
    }
}

impl<T: Real> Mul for Affine3<T> {
    type Output = Self;
    /// Composition: `self * o` applies `o` first, then `self`.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.linear * o.linear,
            self.linear * o.translation + self.translation,
        )
    }
}

impl<T: Real> Mat4<T> {
    /// Decomposes an affine 4x4 matrix into translation, rotation, scale and shear; see
    /// [`Affine3::decompose`].
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::Projective`] (bottom row not `[0, 0, 0, 1]`) or
    /// [`Error::Singular`].
    #[inline]
    pub fn decompose(&self) -> Result<Decomposition<T>, Error> {
        Affine3::from_mat4(self)?.decompose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection_goes_to_negative_x_scale() {
        let m = Affine3::from_scale(Vec3::new(1.0, -2.0, 3.0f64));
        let d = m.decompose().unwrap();
        assert_eq!(d.scale.x, -1.0);
        assert!(d.scale.y > 0.0 && d.scale.z > 0.0);
        assert!((d.rotation.as_mat3().determinant() - 1.0).abs() < 1e-15);
        assert!(d.to_affine().max_abs_diff(&m) < 1e-15);
    }

    #[test]
    fn singular_and_projective_are_named() {
        let flat = Affine3::from_scale(Vec3::new(1.0, 1.0, 0.0f64));
        assert_eq!(flat.decompose(), Err(Error::Singular));
        let mut dup = Mat3::<f64>::IDENTITY;
        dup.cols[2] = Vec3::new(1.0, 1.0, 0.0);
        assert_eq!(Affine3::from_mat3(dup).decompose(), Err(Error::Singular));
        let mut p = Mat4::<f64>::IDENTITY;
        p.cols[0].w = 0.5;
        assert_eq!(p.decompose(), Err(Error::Projective));
        let tiny = Affine3::from_scale(Vec3::new(1.0, 1.0, 1e-20f64))
            .decompose()
            .unwrap();
        assert_eq!(tiny.scale, Vec3::new(1.0, 1.0, 1e-20));
    }
}
