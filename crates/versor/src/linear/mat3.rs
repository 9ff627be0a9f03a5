//! [`Mat3`]: a general 3x3 matrix.

use core::ops::{Add, Index, Mul, Neg, Sub};

use crate::{Error, Real, Shear, Vec3};

/// A 3x3 matrix, stored column-major and applied to column vectors: `v' = M v`.
///
/// `cols[j]` is column `j`, so `m.cols[j][i]` is the element in row `i`, column `j`, also
/// reachable as `m[(i, j)]` or [`m.get(i, j)`](Mat3::get). Storage is column-major like glam,
/// nalgebra and GPU APIs; constructors that read like printed matrices take *rows*
/// ([`Mat3::from_rows`], [`Mat3::from_rows_array`]).
///
/// The product `A * B` is the transform "first `B`, then `A`": `(A * B) v = A (B v)`.
///
/// ```
/// use versor::{Mat3, Vec3};
/// let m = Mat3::from_rows_array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]);
/// assert_eq!(m[(0, 1)], 2.0); // row 0, column 1
/// assert_eq!(m * Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, 4.0, 7.0)); // first column
/// assert_eq!(m.determinant(), -3.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Mat3<T> {
    /// The three columns.
    pub cols: [Vec3<T>; 3],
}

impl<T: Real> Mat3<T> {
    /// The zero matrix.
    pub const ZERO: Self = Self::from_cols(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO);
    /// The identity matrix.
    pub const IDENTITY: Self = Self::from_cols(Vec3::X, Vec3::Y, Vec3::Z);

    /// Creates a matrix from its three columns.
    #[inline]
    pub const fn from_cols(c0: Vec3<T>, c1: Vec3<T>, c2: Vec3<T>) -> Self {
        Self { cols: [c0, c1, c2] }
    }

    /// Creates a matrix from its three rows.
    #[inline]
    pub const fn from_rows(r0: Vec3<T>, r1: Vec3<T>, r2: Vec3<T>) -> Self {
        Self::from_cols(
            Vec3::new(r0.x, r1.x, r2.x),
            Vec3::new(r0.y, r1.y, r2.y),
            Vec3::new(r0.z, r1.z, r2.z),
        )
    }

    /// Creates a matrix from a row-major array, written as the matrix is printed:
    /// `a[i][j]` is row `i`, column `j`.
    #[inline]
    pub const fn from_rows_array(a: [[T; 3]; 3]) -> Self {
        Self::from_rows(
            Vec3::from_array(a[0]),
            Vec3::from_array(a[1]),
            Vec3::from_array(a[2]),
        )
    }

    /// The matrix as a row-major array: `a[i][j]` is row `i`, column `j`.
    #[inline]
    pub fn to_rows_array(&self) -> [[T; 3]; 3] {
        [
            self.row(0).to_array(),
            self.row(1).to_array(),
            self.row(2).to_array(),
        ]
    }

    /// A diagonal matrix `diag(d.x, d.y, d.z)`.
    #[inline]
    pub const fn from_diagonal(d: Vec3<T>) -> Self {
        Self::from_cols(
            Vec3::new(d.x, T::ZERO, T::ZERO),
            Vec3::new(T::ZERO, d.y, T::ZERO),
            Vec3::new(T::ZERO, T::ZERO, d.z),
        )
    }

    /// A non-uniform scale `diag(s.x, s.y, s.z)`: `x' = s_x x`, and so on.
    #[inline]
    pub const fn from_scale(s: Vec3<T>) -> Self {
        Self::from_diagonal(s)
    }

    /// The lecture's shear matrix, each factor `h_ab` in row `a`, column `b` (see [`Shear`]).
    #[inline]
    pub const fn from_shear(h: Shear<T>) -> Self {
        Self::from_rows_array([
            [T::ONE, h.xy, h.xz],
            [h.yx, T::ONE, h.yz],
            [h.zx, h.zy, T::ONE],
        ])
    }

    /// Rotation by `theta` radians about the x axis (a "direction cosine" matrix):
    ///
    /// ```text
    ///        [ 1  0   0 ]
    /// R_x =  [ 0  c  -s ]     c = cos(theta), s = sin(theta)
    ///        [ 0  s   c ]
    /// ```
    ///
    /// Right-hand rule: a positive angle turns y towards z.
    ///
    /// ```
    /// use versor::{Mat3, Vec3};
    /// let r = Mat3::rotation_x(core::f64::consts::FRAC_PI_2);
    /// assert!((r * Vec3::Y).max_abs_diff(Vec3::Z) < 1e-16);
    /// ```
    #[inline]
    pub fn rotation_x(theta: T) -> Self {
        let (s, c) = theta.sin_cos();
        Self::from_rows_array([
            [T::ONE, T::ZERO, T::ZERO],
            [T::ZERO, c, -s],
            [T::ZERO, s, c],
        ])
    }

    /// Rotation by `theta` radians about the y axis:
    ///
    /// ```text
    ///        [  c  0  s ]
    /// R_y =  [  0  1  0 ]
    ///        [ -s  0  c ]
    /// ```
    ///
    /// Right-hand rule: a positive angle turns z towards x.
    #[inline]
    pub fn rotation_y(theta: T) -> Self {
        let (s, c) = theta.sin_cos();
        Self::from_rows_array([
            [c, T::ZERO, s],
            [T::ZERO, T::ONE, T::ZERO],
            [-s, T::ZERO, c],
        ])
    }

    /// Rotation by `theta` radians about the z axis:
    ///
    /// ```text
    ///        [ c  -s  0 ]
    /// R_z =  [ s   c  0 ]
    ///        [ 0   0  1 ]
    /// ```
    ///
    /// Right-hand rule: a positive angle turns x towards y.
    #[inline]
    pub fn rotation_z(theta: T) -> Self {
        let (s, c) = theta.sin_cos();
        Self::from_rows_array([
            [c, -s, T::ZERO],
            [s, c, T::ZERO],
            [T::ZERO, T::ZERO, T::ONE],
        ])
    }

    /// The cross-product (skew-symmetric) matrix `[v]x`, with `[v]x b = v x b`:
    ///
    /// ```text
    ///         [  0   -v_z   v_y ]
    /// [v]x =  [  v_z   0   -v_x ]
    ///         [ -v_y  v_x    0  ]
    /// ```
    #[inline]
    pub fn skew(v: Vec3<T>) -> Self {
        Self::from_rows_array([
            [T::ZERO, -v.z, v.y],
            [v.z, T::ZERO, -v.x],
            [-v.y, v.x, T::ZERO],
        ])
    }

    /// The outer product `a b^T` (element `(i, j)` is `a_i b_j`).
    #[inline]
    pub fn outer(a: Vec3<T>, b: Vec3<T>) -> Self {
        Self::from_cols(a * b.x, a * b.y, a * b.z)
    }

    /// Column `j` (0, 1 or 2).
    ///
    /// # Panics
    /// If `j > 2`.
    #[inline]
    pub fn col(&self, j: usize) -> Vec3<T> {
        self.cols[j]
    }

    /// Row `i` (0, 1 or 2).
    ///
    /// # Panics
    /// If `i > 2`.
    #[inline]
    pub fn row(&self, i: usize) -> Vec3<T> {
        Vec3::new(self.cols[0][i], self.cols[1][i], self.cols[2][i])
    }

    /// The element in row `i`, column `j`.
    ///
    /// # Panics
    /// If `i > 2` or `j > 2`.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> T {
        self.cols[j][i]
    }

    /// The transpose `M^T`. For a rotation matrix this is also its inverse.
    #[inline]
    pub fn transpose(&self) -> Self {
        Self::from_rows(self.cols[0], self.cols[1], self.cols[2])
    }

    /// The determinant, as the scalar triple product `c0 . (c1 x c2)`.
    ///
    /// +1 for rotations, -1 for reflections, the volume scale factor in general.
    #[inline]
    pub fn determinant(&self) -> T {
        self.cols[0].dot(self.cols[1].cross(self.cols[2]))
    }

    /// The trace `m00 + m11 + m22` (for a rotation by theta: `1 + 2 cos theta`).
    #[inline]
    pub fn trace(&self) -> T {
        self.cols[0].x + self.cols[1].y + self.cols[2].z
    }

    /// The inverse `M^-1 = adj(M) / det(M)`, with the adjugate from cross products of columns.
    ///
    /// With columns `a, b, c`, the rows of the adjugate are `b x c`, `c x a` and `a x b`, and
    /// `det = a . (b x c)`; each element of the result is an element of the adjugate times
    /// `1 / det` (one division, then nine products).
    ///
    /// Scale: when `det` or `1 / det` is not a normal number (elements so large or small that
    /// their cubes overflow or underflow, such as `1e13 I` in `f32`), the inverse is computed
    /// instead from the matrix with each column scaled by a power of two (column equilibration
    /// in `f64`, Higham 2002, "Accuracy and Stability of Numerical Algorithms", sec. 7.3), so
    /// every finite matrix whose inverse is representable gets it. That separate path serves
    /// only this domain, non-finite input and singular matrices.
    ///
    /// Precision: that of Cramer's rule, fine for well-conditioned matrices and degrading with
    /// the condition number; bit-identical on every target (`det` summed
    /// `(a_x r0_x + a_y r0_y) + a_z r0_z`, every kernel in this order).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an element is NaN or infinite; [`Error::Singular`] if the
    /// matrix is singular to working precision (also after equilibration its determinant is
    /// zero or subnormal) or its inverse overflows.
    ///
    /// See also [`transpose`](Self::transpose), the cheap inverse of a rotation.
    ///
    /// ```
    /// use versor::{Error, Mat3, Vec3};
    /// let m = Mat3::from_diagonal(Vec3::new(2.0, 4.0, 0.5f64));
    /// assert_eq!(m.inverse(), Ok(Mat3::from_diagonal(Vec3::new(0.5, 0.25, 2.0))));
    /// // det = 2^135 overflows f32, yet the inverse is representable:
    /// let big = Mat3::from_diagonal(Vec3::splat(2f32.powi(45)));
    /// assert_eq!(big.inverse(), Ok(Mat3::from_diagonal(Vec3::splat(2f32.powi(-45)))));
    /// assert_eq!(Mat3::<f64>::ZERO.inverse(), Err(Error::Singular));
    /// ```
    #[inline]
    pub fn inverse(&self) -> Result<Self, Error> {
        // The kernel's quick test covers every failure: a zero, subnormal or huge
        // determinant is refused there, and a NaN or infinite element reaches some element of
        // the adjugate, so it leaves a non-finite element in the inverse. Only then does the
        // kernel look for the cause, off the fast path.
        let inv = T::mat3_inverse(self.to_col_arrays())?;
        Ok(Self::from_col_arrays(inv))
    }

    /// The columns as arrays, the form the kernels take.
    #[inline(always)]
    fn to_col_arrays(self) -> [[T; 3]; 3] {
        let [a, b, c] = self.cols;
        [a.to_array(), b.to_array(), c.to_array()]
    }

    /// A matrix from its columns as arrays.
    #[inline]
    fn from_col_arrays([a, b, c]: [[T; 3]; 3]) -> Self {
        Self::from_cols(
            Vec3::from_array(a),
            Vec3::from_array(b),
            Vec3::from_array(c),
        )
    }

    /// Matrix times column vector `M v`.
    #[inline]
    pub fn mul_vec3(&self, v: Vec3<T>) -> Vec3<T> {
        self.cols[0] * v.x + self.cols[1] * v.y + self.cols[2] * v.z
    }

    /// Whether every element is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.cols.iter().all(|c| c.is_finite())
    }

    /// The largest element difference `max_ij |m_ij - o_ij|`: the error measure of the accuracy
    /// tests and of `ACCURACY.md`.
    #[inline]
    pub fn max_abs_diff(&self, o: &Self) -> T {
        self.cols[0]
            .max_abs_diff(o.cols[0])
            .max(self.cols[1].max_abs_diff(o.cols[1]))
            .max(self.cols[2].max_abs_diff(o.cols[2]))
    }

    /// The largest element of `|M^T M - I|`: zero exactly when the columns are orthonormal.
    #[inline]
    pub fn orthonormality_error(&self) -> T {
        let [a, b, c] = self.cols;
        let one = T::ONE;
        (a.dot(a) - one)
            .abs()
            .max((b.dot(b) - one).abs())
            .max((c.dot(c) - one).abs())
            .max(a.dot(b).abs())
            .max(a.dot(c).abs())
            .max(b.dot(c).abs())
    }

    /// Converts each element to another precision.
    #[inline]
    pub fn cast<U: Real>(&self) -> Mat3<U> {
        Mat3::from_cols(
            self.cols[0].cast(),
            self.cols[1].cast(),
            self.cols[2].cast(),
        )
    }
}

impl<T: Real> Mul for Mat3<T> {
    type Output = Self;
    /// The product `self * o`: first `o`, then `self`. Column `j` is `self * o.cols[j]`
    /// ([`mul_vec3`](Mat3::mul_vec3)), so element `(i, j)` is
    /// `(s_i0 o_0j + s_i1 o_1j) + s_i2 o_2j`, summed in that order for both precisions and on
    /// every target (bit-identical).
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::from_col_arrays(T::mat3_mul(self.to_col_arrays(), o.to_col_arrays()))
    }
}

impl<T: Real> Mul<Vec3<T>> for Mat3<T> {
    type Output = Vec3<T>;
    #[inline]
    fn mul(self, v: Vec3<T>) -> Vec3<T> {
        self.mul_vec3(v)
    }
}

impl<T: Real> Mul<T> for Mat3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::from_cols(self.cols[0] * s, self.cols[1] * s, self.cols[2] * s)
    }
}

impl<T: Real> Add for Mat3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::from_cols(
            self.cols[0] + o.cols[0],
            self.cols[1] + o.cols[1],
            self.cols[2] + o.cols[2],
        )
    }
}

impl<T: Real> Sub for Mat3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::from_cols(
            self.cols[0] - o.cols[0],
            self.cols[1] - o.cols[1],
            self.cols[2] - o.cols[2],
        )
    }
}

impl<T: Real> Neg for Mat3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::from_cols(-self.cols[0], -self.cols[1], -self.cols[2])
    }
}

impl<T: Real> Index<(usize, usize)> for Mat3<T> {
    type Output = T;
    /// The element in row `i`, column `j`.
    ///
    /// # Panics
    /// If `i > 2` or `j > 2`.
    #[inline]
    fn index(&self, (i, j): (usize, usize)) -> &T {
        &self.cols[j][i]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Mat3 * Mat3` (through the hook: this target's kernel) is bit for bit
    /// the column-by-column `mul_vec3` it is documented as, at random inputs in both
    /// precisions, and sums each element in the order `(t0 + t1) + t2`.
    #[test]
    fn product_is_mul_vec3_per_column_in_order() {
        fn check<T: Real>(e: T) {
            let mut g = crate::testing::rng::uniform(0x243F_6A88_85A3_08D3);
            let mut v = || {
                let s = T::from_f64(2f64.powi((g() * 40.0) as i32));
                Vec3::new(T::from_f64(g()), T::from_f64(g()), T::from_f64(g())) * s
            };
            for _ in 0..2000 {
                let a = Mat3::from_cols(v(), v(), v());
                let b = Mat3::from_cols(v(), v(), v());
                let (p, q) = (
                    a * b,
                    Mat3::from_cols(a * b.cols[0], a * b.cols[1], a * b.cols[2]),
                );
                let bits = |m: Mat3<T>| {
                    m.cols
                        .map(|c| c.to_array().map(T::to_f64).map(f64::to_bits))
                };
                assert_eq!(bits(p), bits(q), "{a:?} * {b:?}");
            }
            // With `e` half an ulp of 1, `(1 + e) + e` is 1 (each sum a tie, rounded to
            // even) and `(e + e) + 1` is `1 + 2e`, exactly: the order shows in every element.
            for k in 0..3 {
                let mut a = Mat3::from_cols(Vec3::splat(e), Vec3::splat(e), Vec3::splat(e));
                a.cols[k] = Vec3::splat(T::ONE);
                let b = Mat3::from_cols(
                    Vec3::splat(T::ONE),
                    Vec3::splat(T::ONE),
                    Vec3::splat(T::ONE),
                );
                let want = if k == 2 { T::ONE + (e + e) } else { T::ONE };
                assert_eq!(
                    a * b,
                    Mat3::from_cols(Vec3::splat(want), Vec3::splat(want), Vec3::splat(want)),
                    "k = {k}"
                );
            }
        }
        check::<f32>(f32::EPSILON / 2.0);
        check::<f64>(f64::EPSILON / 2.0);
    }

    #[test]
    fn skew_is_cross() {
        let a = Vec3::new(1.0, -2.0, 0.5);
        let b = Vec3::new(0.25, 3.0, -1.0);
        assert_eq!(Mat3::skew(a) * b, a.cross(b));
    }

    #[test]
    fn inverse_and_singular() {
        let m = Mat3::from_rows_array([[2.0, 0.0, 1.0], [1.0, 3.0, 0.0], [0.0, 1.0, 4.0]]);
        let p = m * m.inverse().unwrap();
        assert!(
            p.max_abs_diff(&Mat3::IDENTITY) < 4.0 * f64::EPSILON,
            "{p:?}"
        );
        let s = Mat3::from_rows_array([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]]);
        assert_eq!(s.inverse(), Err(Error::Singular));
        assert_eq!(Mat3::<f32>::ZERO.inverse(), Err(Error::Singular));
        let mut n = Mat3::<f64>::IDENTITY;
        n.cols[1].z = f64::NAN;
        assert_eq!(n.inverse(), Err(Error::NonFinite));
        // det = 1e-360 underflows, but the inverse is representable (equilibrated path).
        let tiny = Mat3::from_diagonal(Vec3::splat(2f64.powi(-400)));
        assert_eq!(
            tiny.inverse(),
            Ok(Mat3::from_diagonal(Vec3::splat(2f64.powi(400))))
        );
    }

    #[test]
    fn rows_and_columns() {
        let m = Mat3::from_rows_array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0f32]]);
        assert_eq!(m.row(1), Vec3::new(4.0, 5.0, 6.0));
        assert_eq!(m.col(1), Vec3::new(2.0, 5.0, 8.0));
        assert_eq!(m.get(2, 0), 7.0);
        assert_eq!(m.transpose().get(0, 2), 7.0);
        assert_eq!(m.to_rows_array()[2], [7.0, 8.0, 9.0]);
        assert_eq!(m.trace(), 15.0);
    }

    /// The quick finiteness test of `inverse` (the sum of the elements) overflows while every
    /// element is finite: the exact test must then accept the result; and a single infinite or
    /// NaN element must be refused however the others cancel.
    #[test]
    fn inverse_with_huge_finite_elements() {
        fn check<T: Real>() {
            let t = T::MAX * T::from_f64(0.6);
            // Unipotent: det = 1, inverse = [[1, t, t], [0, 1, 0], [0, 0, 1]] exactly.
            let m = Mat3::from_rows_array([
                [T::ONE, -t, -t],
                [T::ZERO, T::ONE, T::ZERO],
                [T::ZERO, T::ZERO, T::ONE],
            ]);
            let expected = Mat3::from_rows_array([
                [T::ONE, t, t],
                [T::ZERO, T::ONE, T::ZERO],
                [T::ZERO, T::ZERO, T::ONE],
            ]);
            assert_eq!(m.inverse(), Ok(expected));
            // One element just past the range: refused as singular (overflowing inverse).
            let big = Mat3::from_rows_array([
                [T::ONE, -T::MAX, T::MAX],
                [T::ZERO, T::from_f64(0.5), T::ZERO],
                [T::ZERO, T::ZERO, T::ONE],
            ]);
            assert_eq!(big.inverse(), Err(Error::Singular));
            // Products of two elements overflow (2^140) though the inverse is modest: the
            // vector kernels' spare lanes hold such products and must not cause a refusal.
            let h = T::from_f64(2f64.powi(70));
            let m = Mat3::from_rows_array([
                [T::ONE, h, T::ZERO],
                [T::ZERO, T::ONE, T::ZERO],
                [T::ZERO, h, T::ONE],
            ]);
            let expected = Mat3::from_rows_array([
                [T::ONE, -h, T::ZERO],
                [T::ZERO, T::ONE, T::ZERO],
                [T::ZERO, -h, T::ONE],
            ]);
            assert_eq!(m.inverse(), Ok(expected));
            let mut n = Mat3::<T>::IDENTITY;
            n.cols[2].x = T::MAX * T::TWO; // +inf
            assert_eq!(n.inverse(), Err(Error::NonFinite));
        }
        check::<f32>();
        check::<f64>();
    }

    /// `inverse` agrees with the f64 inverse, for f32, to a tolerance scaled by the condition.
    #[test]
    fn f32_inverse_matches_f64() {
        let rows = [[2.0, 0.5, -1.0], [0.25, 1.5, 0.75], [1.0, -0.5, 3.0]];
        let m64 = Mat3::<f64>::from_rows_array(rows);
        let m32 = m64.cast::<f32>();
        let inv = m32.inverse().unwrap().cast::<f64>();
        let reference = m64.inverse().unwrap();
        assert!(
            inv.max_abs_diff(&reference) < 16.0 * f32::EPSILON as f64,
            "{inv:?}"
        );
    }
}
