//! [`Mat4`]: a homogeneous 4x4 transform.

use core::ops::{Index, Mul};

use crate::{Error, Mat3, Real, Shear, Vec3, Vec4};

/// A 4x4 homogeneous matrix, stored column-major and applied to column vectors: `v' = M v`.
///
/// An affine transform has the block form
///
/// ```text
///     [ A  t ]     A: 3x3 linear part (rotation, scale, shear)
/// M = [ 0  1 ]     t: translation
/// ```
///
/// so a point `(p, 1)` maps to `(A p + t, 1)` and a direction `(d, 0)` to `(A d, 0)`.
/// `cols[j]` is column `j`; `m[(i, j)]` is row `i`, column `j`. Constructors that read like
/// printed matrices take rows ([`Mat4::from_rows_array`]). `A * B` means "first `B`, then `A`".
///
/// ```
/// use versor::{Mat4, Vec3};
/// let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)) * Mat4::from_scale(Vec3::splat(2.0));
/// assert_eq!(m.transform_point(Vec3::new(1.0, 1.0, 1.0)), Vec3::new(3.0, 4.0, 5.0));
/// assert_eq!(m.transform_vector(Vec3::new(1.0, 1.0, 1.0)), Vec3::new(2.0, 2.0, 2.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Mat4<T> {
    /// The four columns.
    pub cols: [Vec4<T>; 4],
}

impl<T: Real> Mat4<T> {
    /// The identity matrix.
    pub const IDENTITY: Self = Self::from_cols(
        Vec4::new(T::ONE, T::ZERO, T::ZERO, T::ZERO),
        Vec4::new(T::ZERO, T::ONE, T::ZERO, T::ZERO),
        Vec4::new(T::ZERO, T::ZERO, T::ONE, T::ZERO),
        Vec4::new(T::ZERO, T::ZERO, T::ZERO, T::ONE),
    );

    /// Creates a matrix from its four columns.
    #[inline]
    pub const fn from_cols(c0: Vec4<T>, c1: Vec4<T>, c2: Vec4<T>, c3: Vec4<T>) -> Self {
        Self {
            cols: [c0, c1, c2, c3],
        }
    }

    /// Creates a matrix from a row-major array, as printed: `a[i][j]` is row `i`, column `j`.
    #[inline]
    pub const fn from_rows_array(a: [[T; 4]; 4]) -> Self {
        Self::from_cols(
            Vec4::new(a[0][0], a[1][0], a[2][0], a[3][0]),
            Vec4::new(a[0][1], a[1][1], a[2][1], a[3][1]),
            Vec4::new(a[0][2], a[1][2], a[2][2], a[3][2]),
            Vec4::new(a[0][3], a[1][3], a[2][3], a[3][3]),
        )
    }

    /// The matrix as a row-major array: `a[i][j]` is row `i`, column `j`.
    #[inline]
    pub fn to_rows_array(&self) -> [[T; 4]; 4] {
        [
            self.row(0).to_array(),
            self.row(1).to_array(),
            self.row(2).to_array(),
            self.row(3).to_array(),
        ]
    }

    /// The affine matrix with linear part `a` and translation `t`.
    #[inline]
    pub const fn from_mat3_translation(a: Mat3<T>, t: Vec3<T>) -> Self {
        let [c0, c1, c2] = a.cols;
        Self::from_cols(
            Vec4::from_vector(c0),
            Vec4::from_vector(c1),
            Vec4::from_vector(c2),
            Vec4::from_point(t),
        )
    }

    /// The affine matrix with linear part `a` and no translation.
    #[inline]
    pub const fn from_mat3(a: Mat3<T>) -> Self {
        Self::from_mat3_translation(a, Vec3::ZERO)
    }

    /// A translation by `t`: points move by `t`, directions do not.
    #[inline]
    pub const fn from_translation(t: Vec3<T>) -> Self {
        Self::from_mat3_translation(Mat3::IDENTITY, t)
    }

    /// A non-uniform scale `diag(s.x, s.y, s.z, 1)`.
    #[inline]
    pub const fn from_scale(s: Vec3<T>) -> Self {
        Self::from_mat3(Mat3::from_scale(s))
    }

    /// The lecture's homogeneous shear matrix: [`Mat3::from_shear`] in the upper-left block.
    ///
    /// ```
    /// use versor::{Mat4, Shear, Vec3};
    /// let h = Mat4::from_shear(Shear { zy: 2.0, ..Shear::IDENTITY }); // shears y into z
    /// assert_eq!(h.transform_point(Vec3::new(0.0, 1.0, 0.0)), Vec3::new(0.0, 1.0, 2.0));
    /// ```
    #[inline]
    pub const fn from_shear(h: Shear<T>) -> Self {
        Self::from_mat3(Mat3::from_shear(h))
    }

    /// Rotation by `theta` radians about the x axis ([`Mat3::rotation_x`] as a 4x4).
    #[inline]
    pub fn rotation_x(theta: T) -> Self {
        Self::from_mat3(Mat3::rotation_x(theta))
    }

    /// Rotation by `theta` radians about the y axis ([`Mat3::rotation_y`] as a 4x4).
    #[inline]
    pub fn rotation_y(theta: T) -> Self {
        Self::from_mat3(Mat3::rotation_y(theta))
    }

    /// Rotation by `theta` radians about the z axis ([`Mat3::rotation_z`] as a 4x4).
    #[inline]
    pub fn rotation_z(theta: T) -> Self {
        Self::from_mat3(Mat3::rotation_z(theta))
    }

    /// Column `j` (0 to 3).
    ///
    /// # Panics
    /// If `j > 3`.
    #[inline]
    pub fn col(&self, j: usize) -> Vec4<T> {
        self.cols[j]
    }

    /// Row `i` (0 to 3).
    ///
    /// # Panics
    /// If `i > 3`.
    #[inline]
    pub fn row(&self, i: usize) -> Vec4<T> {
        Vec4::new(
            self.cols[0][i],
            self.cols[1][i],
            self.cols[2][i],
            self.cols[3][i],
        )
    }

    /// The element in row `i`, column `j`.
    ///
    /// # Panics
    /// If `i > 3` or `j > 3`.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> T {
        self.cols[j][i]
    }

    /// The upper-left 3x3 block (the linear part of an affine matrix).
    #[inline]
    pub fn linear(&self) -> Mat3<T> {
        Mat3::from_cols(self.cols[0].xyz(), self.cols[1].xyz(), self.cols[2].xyz())
    }

    /// The first three elements of the last column (the translation of an affine matrix).
    #[inline]
    pub fn translation(&self) -> Vec3<T> {
        self.cols[3].xyz()
    }

    /// Whether the bottom row is exactly `[0, 0, 0, 1]`.
    #[inline]
    pub fn is_affine(&self) -> bool {
        self.row(3) == Vec4::new(T::ZERO, T::ZERO, T::ZERO, T::ONE)
    }

    /// The transpose.
    #[inline]
    pub fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2), self.row(3))
    }

    /// The twelve 2x2 minors of the column pairs (0,1) and (2,3), shared by the determinant
    /// and the inverse (Laplace expansion along the first two columns).
    #[inline]
    fn minors(&self) -> ([T; 6], [T; 6]) {
        let [a, b, c, d] = self.cols;
        let s = [
            a.x * b.y - a.y * b.x,
            a.x * b.z - a.z * b.x,
            a.x * b.w - a.w * b.x,
            a.y * b.z - a.z * b.y,
            a.y * b.w - a.w * b.y,
            a.z * b.w - a.w * b.z,
        ];
        let k = [
            c.x * d.y - c.y * d.x,
            c.x * d.z - c.z * d.x,
            c.x * d.w - c.w * d.x,
            c.y * d.z - c.z * d.y,
            c.y * d.w - c.w * d.y,
            c.z * d.w - c.w * d.z,
        ];
        (s, k)
    }

    /// The determinant, by the Laplace expansion in 2x2 minors of column pairs.
    #[inline]
    pub fn determinant(&self) -> T {
        let (s, k) = self.minors();
        s[0] * k[5] - s[1] * k[4] + s[2] * k[3] + s[3] * k[2] - s[4] * k[1] + s[5] * k[0]
    }

    /// The general inverse `adj(M) / det(M)`, for any invertible 4x4 (projective too).
    ///
    /// The adjugate is assembled from the same 2x2 minors as [`determinant`](Self::determinant)
    /// (Laplace expansion theorem). Accuracy is that of Cramer's rule: fine for
    /// well-conditioned matrices, degrading with the condition number.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an element is NaN or infinite; [`Error::Singular`] if the
    /// determinant is zero or the inverse overflows.
    ///
    /// See also [`Affine3::inverse`](crate::Affine3::inverse), the cheaper inverse of an affine
    /// transform.
    pub fn inverse(&self) -> Result<Self, Error> {
        let [a, b, c, d] = self.cols;
        let (s, k) = self.minors();
        let det = s[0] * k[5] - s[1] * k[4] + s[2] * k[3] + s[3] * k[2] - s[4] * k[1] + s[5] * k[0];
        // Rows of the adjugate; row i of adj(M) is orthogonal to every column j != i.
        let r0 = Vec4::new(
            b.y * k[5] - b.z * k[4] + b.w * k[3],
            -(b.x * k[5] - b.z * k[2] + b.w * k[1]),
            b.x * k[4] - b.y * k[2] + b.w * k[0],
            -(b.x * k[3] - b.y * k[1] + b.z * k[0]),
        );
        let r1 = Vec4::new(
            -(a.y * k[5] - a.z * k[4] + a.w * k[3]),
            a.x * k[5] - a.z * k[2] + a.w * k[1],
            -(a.x * k[4] - a.y * k[2] + a.w * k[0]),
            a.x * k[3] - a.y * k[1] + a.z * k[0],
        );
        let r2 = Vec4::new(
            d.y * s[5] - d.z * s[4] + d.w * s[3],
            -(d.x * s[5] - d.z * s[2] + d.w * s[1]),
            d.x * s[4] - d.y * s[2] + d.w * s[0],
            -(d.x * s[3] - d.y * s[1] + d.z * s[0]),
        );
        let r3 = Vec4::new(
            -(c.y * s[5] - c.z * s[4] + c.w * s[3]),
            c.x * s[5] - c.z * s[2] + c.w * s[1],
            -(c.x * s[4] - c.y * s[2] + c.w * s[0]),
            c.x * s[3] - c.y * s[1] + c.z * s[0],
        );
        let inv_det = T::ONE / det;
        let rows = [r0 * inv_det, r1 * inv_det, r2 * inv_det, r3 * inv_det];
        let inv = Self::from_rows_array([
            rows[0].to_array(),
            rows[1].to_array(),
            rows[2].to_array(),
            rows[3].to_array(),
        ]);
        // One test on the result covers every failure: a zero determinant makes `1 / det`
        // infinite, and a NaN or infinite element reaches some element of the adjugate, so
        // either leaves a non-finite element in `inv`. Only then is the cause looked for.
        if inv.is_finite() {
            Ok(inv)
        } else if !self.is_finite() {
            Err(Error::NonFinite)
        } else {
            Err(Error::Singular)
        }
    }

    /// Matrix times homogeneous vector `M v`.
    #[inline]
    pub fn mul_vec4(&self, v: Vec4<T>) -> Vec4<T> {
        self.cols[0] * v.x + self.cols[1] * v.y + self.cols[2] * v.z + self.cols[3] * v.w
    }

    /// Transforms a point (w = 1): `A p + t`, taking the matrix as affine.
    ///
    /// The bottom row is not used; for a projective matrix use
    /// [`project_point`](Self::project_point), which performs the homogeneous divide.
    #[inline]
    pub fn transform_point(&self, p: Vec3<T>) -> Vec3<T> {
        self.linear() * p + self.translation()
    }

    /// Transforms a direction (w = 0): `A d`. Translation does not move directions.
    #[inline]
    pub fn transform_vector(&self, d: Vec3<T>) -> Vec3<T> {
        self.linear() * d
    }

    /// Transforms a point with the full matrix and divides by the resulting `w`
    /// (the homogeneous divide): for perspective projections.
    ///
    /// # Errors
    /// [`Error::PointAtInfinity`] if the transformed `w` is zero, [`Error::NonFinite`] if a
    /// coordinate is not finite.
    #[inline]
    pub fn project_point(&self, p: Vec3<T>) -> Result<Vec3<T>, Error> {
        self.mul_vec4(Vec4::from_point(p)).to_point()
    }

    /// Whether every element is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.cols.iter().all(|c| c.is_finite())
    }

    /// The largest element difference `max_ij |m_ij - o_ij|`.
    #[inline]
    pub fn max_abs_diff(&self, o: &Self) -> T {
        (0..4).fold(T::ZERO, |m, j| m.max(self.cols[j].max_abs_diff(o.cols[j])))
    }
}

impl<T: Real> Mul for Mat4<T> {
    type Output = Self;
    /// The product `self * o`: first `o`, then `self`.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::from_cols(
            self.mul_vec4(o.cols[0]),
            self.mul_vec4(o.cols[1]),
            self.mul_vec4(o.cols[2]),
            self.mul_vec4(o.cols[3]),
        )
    }
}

impl<T: Real> Mul<Vec4<T>> for Mat4<T> {
    type Output = Vec4<T>;
    #[inline]
    fn mul(self, v: Vec4<T>) -> Vec4<T> {
        self.mul_vec4(v)
    }
}

impl<T: Real> Index<(usize, usize)> for Mat4<T> {
    type Output = T;
    /// The element in row `i`, column `j`.
    ///
    /// # Panics
    /// If `i > 3` or `j > 3`.
    #[inline]
    fn index(&self, (i, j): (usize, usize)) -> &T {
        &self.cols[j][i]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Mat4<f64> {
        Mat4::from_rows_array([
            [2.0, 0.5, -1.0, 3.0],
            [0.0, 1.5, 0.25, -2.0],
            [1.0, -0.5, 3.0, 0.5],
            [0.1, 0.2, -0.3, 1.0],
        ])
    }

    #[test]
    fn general_inverse_undoes() {
        let m = sample();
        let inv = m.inverse().unwrap();
        assert!((m * inv).max_abs_diff(&Mat4::IDENTITY) < 8.0 * f64::EPSILON);
        assert!((inv * m).max_abs_diff(&Mat4::IDENTITY) < 8.0 * f64::EPSILON);
    }

    #[test]
    fn determinant_matches_cofactor_expansion() {
        // Reference value from expanding along the last row by hand with Mat3 determinants.
        let m = sample();
        let minor = |skip_col: usize| {
            let cols: [usize; 3] = match skip_col {
                0 => [1, 2, 3],
                1 => [0, 2, 3],
                2 => [0, 1, 3],
                _ => [0, 1, 2],
            };
            Mat3::from_cols(
                m.cols[cols[0]].xyz(),
                m.cols[cols[1]].xyz(),
                m.cols[cols[2]].xyz(),
            )
            .determinant()
        };
        let expected = -m.get(3, 0) * minor(0) + m.get(3, 1) * minor(1) - m.get(3, 2) * minor(2)
            + m.get(3, 3) * minor(3);
        assert!(
            (m.determinant() - expected).abs() < 1e-14,
            "{}",
            m.determinant() - expected
        );
    }

    #[test]
    fn singular_is_refused() {
        let mut m = sample();
        m.cols[1] = m.cols[0]; // two equal columns: every minor of (0, 1) is exactly zero
        assert_eq!(m.determinant(), 0.0);
        assert_eq!(m.inverse(), Err(Error::Singular));
        let mut n = Mat4::<f32>::IDENTITY;
        n.cols[3].w = f32::INFINITY;
        assert_eq!(n.inverse(), Err(Error::NonFinite));
    }

    #[test]
    fn projective_divide() {
        let mut p = Mat4::<f64>::IDENTITY;
        p.cols[2].w = 1.0; // w' = z
        p.cols[3].w = 0.0;
        assert_eq!(
            p.project_point(Vec3::new(2.0, 4.0, 2.0)),
            Ok(Vec3::new(1.0, 2.0, 1.0))
        );
        assert_eq!(
            p.project_point(Vec3::new(2.0, 4.0, 0.0)),
            Err(Error::PointAtInfinity)
        );
        assert!(!p.is_affine());
    }
}
