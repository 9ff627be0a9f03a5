//! [`Mat4`]: a homogeneous 4x4 transform.

use core::ops::{Index, Mul};

use crate::kernels::Cols4;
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

    /// The columns as arrays, the form the kernels take.
    #[inline(always)]
    fn to_cols(self) -> Cols4<T> {
        let [a, b, c, d] = self.cols;
        [a.to_array(), b.to_array(), c.to_array(), d.to_array()]
    }

    /// Compile-time check of the layout facts [`cols_ref`](Self::cols_ref) and
    /// [`cols_mut`](Self::cols_mut) rely on: `Mat4<T>` has the size of `[[T; 4]; 4]` (no
    /// padding) and an alignment at least as strict.
    const SAME_LAYOUT_AS_COLS: () = assert!(
        core::mem::size_of::<Self>() == core::mem::size_of::<Cols4<T>>()
            && core::mem::align_of::<Self>() >= core::mem::align_of::<Cols4<T>>()
    );

    /// The columns as arrays, borrowed where they are (no copy).
    ///
    /// With [`cols_mut`](Self::cols_mut) this is versor's only `unsafe` code outside the
    /// `bytemuck` feature's `Pod` impls: a reference cast, so that the kernels of
    /// `Mat4::transpose` and `Mat4 * Mat4` can read and write each column with one 16-byte load
    /// or store. Through a copy (`to_cols`, arrays by value) LLVM's scalar replacement splits
    /// the matrix into its sixteen fields, and no safe formulation kept the columns whole
    /// (see the speed analysis in `BENCHMARKS.md`).
    #[inline(always)]
    #[allow(unsafe_code)]
    fn cols_ref(&self) -> &Cols4<T> {
        let () = Self::SAME_LAYOUT_AS_COLS;
        // SAFETY: `Mat4<T>` is `#[repr(C)]` with the one field `cols: [Vec4<T>; 4]`, and
        // `Vec4<T>` is `#[repr(C, align(16))]` with the fields `x, y, z, w: T` in that order,
        // so for `T = f32` (16 bytes) and `f64` (32 bytes) a column is laid out as `[T; 4]`
        // with no padding (the size is checked at compile time above). So `Cols4<T> =
        // [[T; 4]; 4]` has the same size and the same offsets, and its alignment is no
        // stricter; every bit pattern is a valid `T`, and the shared borrow has `self`'s
        // lifetime.
        unsafe { &*(self as *const Self).cast::<Cols4<T>>() }
    }

    /// The columns as arrays, borrowed mutably where they are; see [`cols_ref`](Self::cols_ref).
    #[inline(always)]
    #[allow(unsafe_code)]
    fn cols_mut(&mut self) -> &mut Cols4<T> {
        let () = Self::SAME_LAYOUT_AS_COLS;
        // SAFETY: as in `cols_ref`, the layouts agree; in addition every bit pattern of
        // `Cols4<T>` is a valid `Mat4<T>` (plain `T` fields, no invariant), so writes through
        // the borrow, which is exclusive and has `self`'s lifetime, keep `self` valid.
        unsafe { &mut *(self as *mut Self).cast::<Cols4<T>>() }
    }

    /// The matrix with columns given as arrays.
    #[inline(always)]
    fn from_cols_arrays(c: Cols4<T>) -> Self {
        let [a, b, c, d] = c;
        Self::from_cols(
            Vec4::from_array(a),
            Vec4::from_array(b),
            Vec4::from_array(c),
            Vec4::from_array(d),
        )
    }

    /// The transpose. Exact (the columns are read and written in place).
    #[inline]
    pub fn transpose(&self) -> Self {
        let mut t = Self::default();
        T::mat4_transpose(self.cols_ref(), t.cols_mut());
        t
    }

    /// The determinant, by the Laplace expansion along the first two columns: with the 2x2
    /// minors `s_n` of columns 0 and 1 and `k_n` of columns 2 and 3 (row pairs
    /// `(0,1) (0,2) (0,3) (1,2) (1,3) (2,3)` for `n = 0..6`), each paired with its
    /// complementary minor,
    ///
    /// ```text
    /// det M = ((s0 k5 + s5 k0) - (s1 k4 + s4 k1)) + (s2 k3 + s3 k2)
    /// ```
    ///
    /// summed in that order: a tree of depth three, so given the minors the rounding error of
    /// this sum is at most about `4 eps` times the sum of the six `|s_n k_m|` (each minor
    /// carries its own error of at most about `2 eps (|a_p b_q| + |a_q b_p|)`), bit-identical
    /// on every target (every kernel keeps this order). A matrix with two equal
    /// columns among 0 and 1 (or 2 and 3) has every minor of that pair exactly zero, so its
    /// determinant is exactly zero.
    #[inline]
    pub fn determinant(&self) -> T {
        T::mat4_determinant(self.to_cols())
    }

    /// The general inverse `adj(M) / det(M)`, for any invertible 4x4 (projective too).
    ///
    /// The adjugate is assembled from the same 2x2 minors as [`determinant`](Self::determinant)
    /// (Laplace expansion by complementary minors): each cofactor is a sum of three products
    /// of an element of `M` and a minor, `(e1 m1 - e2 m2) + e3 m3`, and each element of the
    /// result is the cofactor times `1 / det` (sign included). Accuracy is that of Cramer's
    /// rule: fine for well-conditioned matrices, degrading with the condition number. The
    /// operations and their order are the same on every target, so is the result, bit for bit.
    ///
    /// Scale: when `det` or `1 / det` is not a normal number (elements whose fourth powers
    /// overflow or underflow, such as `1e10 I` in `f32`, whose `1 / det` would be zero), the
    /// inverse is computed instead from the matrix with each column scaled by a power of two
    /// (column equilibration in `f64`, Higham 2002, "Accuracy and Stability of Numerical
    /// Algorithms", sec. 7.3), so every finite matrix whose inverse is representable gets it.
    /// That separate path serves only this domain, non-finite input and singular matrices;
    /// the direct formula serves every other matrix.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an element is NaN or infinite; [`Error::Singular`] if the
    /// matrix is singular to working precision (also after equilibration its determinant is
    /// zero or subnormal) or the inverse overflows.
    ///
    /// See also [`Affine3::inverse`](crate::Affine3::inverse), the cheaper inverse of an affine
    /// transform.
    ///
    /// ```
    /// use versor::{Mat4, Vec3};
    /// // det = 2^135 overflows f32, yet the inverse is representable:
    /// let big = Mat4::from_scale(Vec3::splat(2f32.powi(45)));
    /// assert_eq!(big.inverse(), Ok(Mat4::from_scale(Vec3::splat(2f32.powi(-45)))));
    /// ```
    #[inline]
    pub fn inverse(&self) -> Result<Self, Error> {
        // One quick test covers every failure (made inside the kernel): a zero, subnormal or
        // huge determinant is refused there, and a NaN or infinite element reaches some
        // element of the adjugate, so it leaves a non-finite element in the inverse. Only then
        // does the kernel look for the cause, off the fast path.
        Ok(Self::from_cols_arrays(T::mat4_inverse(self.to_cols())?))
    }

    /// Matrix times homogeneous vector `M v = c0 v_x + c1 v_y + c2 v_z + c3 v_w`, summed left
    /// to right (bit-identical on every target).
    #[inline]
    pub fn mul_vec4(&self, v: Vec4<T>) -> Vec4<T> {
        Vec4::from_array(T::mat4_mul_vec4(self.to_cols(), v.to_array()))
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
    ///
    /// Column `j` is `self * o.cols[j]` ([`Mat4::mul_vec4`]), bit-identical on every target.
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut p = Self::default();
        T::mat4_mul(self.cols_ref(), o.cols_ref(), p.cols_mut());
        p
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

    /// The transpose and the product read and write the columns in place (`cols_ref`,
    /// `cols_mut`, the `unsafe` casts); checked element by element against the definitions in
    /// both precisions, and run under Miri (`cargo +nightly miri test -p versor --lib
    /// columns_in_place`) to check the casts themselves.
    #[test]
    fn columns_in_place() {
        fn check<T: Real>() {
            let v = |i: usize| T::from_f64(i as f64 * 0.75 - 5.0);
            let a = Mat4::from_rows_array(core::array::from_fn(|i| {
                core::array::from_fn(|j| v(4 * i + j))
            }));
            let b = Mat4::from_rows_array(core::array::from_fn(|i| {
                core::array::from_fn(|j| v(3 * j + i + 1))
            }));
            let (t, p) = (a.transpose(), a * b);
            for i in 0..4 {
                for j in 0..4 {
                    assert_eq!(t.get(i, j), a.get(j, i));
                    let dot = ((a.get(i, 0) * b.get(0, j) + a.get(i, 1) * b.get(1, j))
                        + a.get(i, 2) * b.get(2, j))
                        + a.get(i, 3) * b.get(3, j);
                    assert_eq!(p.get(i, j), dot);
                }
            }
            assert_eq!(t.transpose(), a);
        }
        check::<f32>();
        check::<f64>();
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

    /// Like the Mat3 test: the inverse has huge but finite elements whose sum overflows (the
    /// kernel's quick test fails, its exact test must accept); one more and it overflows.
    #[test]
    fn inverse_with_huge_finite_elements() {
        fn check<T: Real>() {
            let t = T::MAX * T::from_f64(0.6);
            let (o, z) = (T::ONE, T::ZERO);
            let m =
                Mat4::from_rows_array([[o, -t, -t, z], [z, o, z, z], [z, z, o, z], [z, z, z, o]]);
            let e = Mat4::from_rows_array([[o, t, t, z], [z, o, z, z], [z, z, o, z], [z, z, z, o]]);
            assert_eq!(m.inverse(), Ok(e));
            let h = T::from_f64(0.5);
            let big = Mat4::from_rows_array([
                [o, -T::MAX, z, z],
                [z, h, z, z],
                [z, z, o, z],
                [z, z, z, o],
            ]);
            assert_eq!(big.inverse(), Err(Error::Singular));
        }
        check::<f32>();
        check::<f64>();
    }
}
