//! [`RotationMatrix`]: a 3x3 matrix known to be a rotation.

use core::ops::{Index, Mul};

use crate::linear::eigen::{quat_k_matrix, top_eigenvector4};
use crate::{Error, Mat3, Quat, Real, Vec3};

/// A 3x3 rotation matrix: orthonormal columns and determinant +1.
///
/// The columns are the images of the x, y and z axes ("direction cosines"), so
/// `R = [R x̂ | R ŷ | R ẑ]`; it acts on column vectors, `v' = R v`, and `R1 * R2` is "first
/// `R2`, then `R1`". The only ways to make one are the rotation constructors (exact up to
/// rounding) and the checked ones, so every value is a rotation to within the documented
/// tolerance:
///
/// - [`from_mat3`](Self::from_mat3): accepts a 3x3 within a tolerance of orthonormal, refuses
///   non-finite input, non-orthonormal matrices and reflections with named errors;
/// - [`from_mat3_nearest`](Self::from_mat3_nearest): the nearest rotation to any 3x3 (polar
///   decomposition), for noisy input.
///
/// ```
/// use versor::{Error, Mat3, RotationMatrix, Vec3};
/// let r = RotationMatrix::rotation_z(core::f64::consts::FRAC_PI_2);
/// assert!((r * Vec3::X).max_abs_diff(Vec3::Y) < 1e-16);
/// assert_eq!(
///     RotationMatrix::from_mat3(Mat3::from_scale(Vec3::new(1.0, 1.0, -1.0))),
///     Err(Error::Reflection)
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotationMatrix<T> {
    m: Mat3<T>,
}

impl<T: Real> Default for RotationMatrix<T> {
    /// The identity.
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> RotationMatrix<T> {
    /// The identity rotation.
    pub const IDENTITY: Self = Self { m: Mat3::IDENTITY };

    /// The tolerance of [`from_mat3`](Self::from_mat3): `1e-6` in f64, `1.2e-5` (100 ulps of
    /// one) in f32, on the largest element of `|R^T R - I|`.
    #[inline]
    pub fn default_tolerance() -> T {
        T::from_f64(1e-6).max(T::from_f64(100.0) * T::EPSILON)
    }

    /// Wraps a matrix the caller knows to be a rotation. Crate-internal: every public path
    /// checks or constructs.
    #[inline]
    pub(crate) const fn from_orthonormal_unchecked(m: Mat3<T>) -> Self {
        Self { m }
    }

    /// Checks that `m` is a rotation and wraps it, with the
    /// [`default_tolerance`](Self::default_tolerance).
    ///
    /// The matrix is stored as given (it is not re-orthonormalised); conversions from it are
    /// exact for an exact rotation and project onto the rotations otherwise.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite element; [`Error::NotOrthonormal`] (with the
    /// measured deviation) when the largest element of `|m^T m - I|` exceeds the tolerance;
    /// [`Error::Reflection`] when `m` is orthonormal with determinant -1.
    #[inline]
    pub fn from_mat3(m: Mat3<T>) -> Result<Self, Error> {
        Self::from_mat3_with_tolerance(m, Self::default_tolerance())
    }

    /// [`from_mat3`](Self::from_mat3) with an explicit tolerance on the largest element of
    /// `|m^T m - I|`. A tolerance below 1/3 keeps `m^T m` positive definite; from 1/3 on, a
    /// matrix far from every rotation can be accepted (even a singular one: the zero matrix
    /// at tolerance one), and its conversions ([`to_quat`](Self::to_quat)) are then not
    /// defined (the quaternion can be zero or NaN).
    ///
    /// An infinite `tol` accepts every finite matrix that is not a reflection without
    /// measuring its deviation: for callers that have checked orthonormality their own way
    /// (Python's `from_matrix` applies scipy's test to `m m^T`), so that the check is made
    /// once. [`to_quat`](Self::to_quat) of such a matrix is that of a nearby rotation only
    /// as far as the caller's check vouches for it (of a matrix far from any rotation it can
    /// be anything, NaN included).
    ///
    /// # Errors
    /// As [`from_mat3`](Self::from_mat3).
    #[inline]
    pub fn from_mat3_with_tolerance(m: Mat3<T>, tol: T) -> Result<Self, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        // Only an infinite tolerance exceeds MAX (NaN does not, and is refused below).
        let accepts_all = tol > T::MAX;
        if !accepts_all {
            let deviation = m.orthonormality_error();
            if deviation > tol || deviation.is_nan() || tol.is_nan() {
                return Err(Error::NotOrthonormal {
                    deviation: deviation.to_f64(),
                });
            }
        }
        if m.determinant() < T::ZERO {
            return Err(Error::Reflection);
        }
        Ok(Self { m })
    }

    /// The rotation nearest to any 3x3 matrix `m` in the Frobenius norm, `argmax tr(m^T R)`
    /// over proper rotations `R`.
    ///
    /// For `det m > 0` this is the orthogonal factor of the polar decomposition `m = R P`; for
    /// `det m < 0` it is the best proper rotation (the special orthogonal Procrustes solution,
    /// as SVD with the sign correction gives). Method: Bar-Itzhack 2000, "New method for
    /// extracting the quaternion from a rotation matrix" (J. Guidance, Control, and Dynamics
    /// 23(6)): the rotation is the unit eigenvector of the largest eigenvalue of a symmetric 4x4
    /// matrix built from `m` (Horn 1987 uses the same matrix), found here by a Jacobi iteration
    /// with a fixed cap on its sweeps. It always terminates. A scaled rotation `c R` (`c > 0`)
    /// gives `R` exactly up to rounding. When the answer is not unique (rank-deficient `m`),
    /// one of the nearest rotations is returned.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite element; [`Error::ZeroNorm`] for the zero
    /// matrix (every rotation is equally near).
    ///
    /// ```
    /// use versor::{Mat3, RotationMatrix, Vec3};
    /// let noisy = Mat3::rotation_x(0.3) * 2.0 + Mat3::from_scale(Vec3::splat(1e-9));
    /// let r = RotationMatrix::from_mat3_nearest(noisy).unwrap();
    /// assert!(r.as_mat3().max_abs_diff(&Mat3::rotation_x(0.3)) < 1e-9);
    /// ```
    pub fn from_mat3_nearest(m: Mat3<T>) -> Result<Self, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        let scale = m.cols[0]
            .max_abs_element()
            .max(m.cols[1].max_abs_element())
            .max(m.cols[2].max_abs_element());
        if scale == T::ZERO {
            return Err(Error::ZeroNorm);
        }
        // Divide (a reciprocal of a subnormal scale would overflow).
        let a = Mat3::from_cols(m.cols[0] / scale, m.cols[1] / scale, m.cols[2] / scale);
        let k = quat_k_matrix(&a);
        let (v, _) = top_eigenvector4(k);
        let q = Quat::from_array(v).try_normalize()?;
        Ok(q.to_rotation_matrix())
    }

    /// Rotation by `theta` about the x axis ([`Mat3::rotation_x`]).
    #[inline]
    pub fn rotation_x(theta: T) -> Self {
        Self::from_orthonormal_unchecked(Mat3::rotation_x(theta))
    }

    /// Rotation by `theta` about the y axis ([`Mat3::rotation_y`]).
    #[inline]
    pub fn rotation_y(theta: T) -> Self {
        Self::from_orthonormal_unchecked(Mat3::rotation_y(theta))
    }

    /// Rotation by `theta` about the z axis ([`Mat3::rotation_z`]).
    #[inline]
    pub fn rotation_z(theta: T) -> Self {
        Self::from_orthonormal_unchecked(Mat3::rotation_z(theta))
    }

    /// The matrix.
    #[inline]
    pub const fn as_mat3(&self) -> &Mat3<T> {
        &self.m
    }

    /// The matrix, by value.
    #[inline]
    pub const fn to_mat3(self) -> Mat3<T> {
        self.m
    }

    /// The inverse rotation: the transpose (exact, no arithmetic).
    #[inline]
    pub fn inverse(&self) -> Self {
        Self::from_orthonormal_unchecked(self.m.transpose())
    }

    /// The element in row `i`, column `j`.
    ///
    /// # Panics
    /// If `i > 2` or `j > 2`.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> T {
        self.m.get(i, j)
    }

    /// Rotates a vector: `R v`.
    #[inline]
    pub fn rotate(&self, v: Vec3<T>) -> Vec3<T> {
        self.m * v
    }

    /// The rotation angle in [0, pi], via [`to_quat`](Self::to_quat) and [`Quat::angle`]:
    /// accurate to an ulp at small angles and at half turns alike (unlike `acos((tr - 1) / 2)`,
    /// which loses half the digits near 0 and near pi).
    #[inline]
    pub fn angle(&self) -> T {
        self.to_quat().angle()
    }

    /// The unit quaternion of the rotation, with `w >= 0`.
    ///
    /// Shepperd's method (Shepperd 1978, "Quaternion from rotation matrix", J. Guidance and
    /// Control 1(3)) with the choice of DirectXMath's `XMQuaternionRotationMatrix`: of the four
    /// squared components `4w^2 = 1 + tr`, `4x^2 = 1 + m00 - m11 - m22`, ..., one that is at
    /// least 1/4 is found from two signs (`m22 <= 0` exactly when `x^2 + y^2 >= z^2 + w^2`;
    /// then `m11 - m00 <= 0` when `x^2 >= y^2`, or `m00 + m11 <= 0` when `z^2 >= w^2`), and the
    /// quaternion scaled by four times that component is built from the diagonal and from
    /// off-diagonal sums and differences: for the `w` case `p = (m21 - m12, m02 - m20,
    /// m10 - m01, 1 + tr) = 4w q`. The chosen component is at least 1/2, so `|p| >= 1` and no
    /// small number is ever divided by or square-rooted; `q = p / |p|` (one square root and one
    /// division) is accurate to a few ulps everywhere, including half turns. Dividing by `|p|`
    /// rather than by `4w` also normalises, so a matrix accepted within a tolerance gives the
    /// quaternion of a nearby exact rotation. The four candidates are permutations of the same
    /// ten sums and differences. The sign is chosen so that `w >= 0` ([`Quat::canonical`]),
    /// folded into the scale: `q = p (+-1 / |p|)`, the sign that of `p.w` (in the `w` case
    /// `p.w > 1`, nothing to choose); only a tie `p.w == 0` (a half turn) takes `canonical`'s
    /// rule, out of line. The case is chosen by branches, as glam and nalgebra do, so each case
    /// computes only its own candidate and sign.
    #[inline]
    pub fn to_quat(&self) -> Quat<T> {
        let m = &self.m;
        let [c0, c1, c2] = m.cols;
        let (m00, m11, m22) = (c0.x, c1.y, c2.z);
        let one = T::ONE;
        // Off-diagonal differences m21 - m12, m02 - m20, m10 - m01 and sums.
        let (d21, d02, d10) = (c1.z - c2.y, c2.x - c0.z, c0.y - c1.x);
        let (s01, s02, s12) = (c1.x + c0.y, c2.x + c0.z, c2.y + c1.z);
        let (omm22, opm22) = (one - m22, one + m22);
        let (dif10, sum10) = (m11 - m00, m11 + m00);
        // The case: DirectXMath's sign tests, as branches (each case needs only its own
        // candidate and sign handling).
        let (p, num) = if m22 <= T::ZERO {
            let p = if dif10 <= T::ZERO {
                Quat::new(omm22 - dif10, s01, s02, d21)
            } else {
                Quat::new(s01, omm22 + dif10, s12, d02)
            };
            (p, Self::sign_for(p))
        } else if sum10 <= T::ZERO {
            let p = Quat::new(s02, s12, opm22 - sum10, d10);
            (p, Self::sign_for(p))
        } else {
            // p.w = (1 + m22) + (m11 + m00) > 1: no sign to choose.
            (Quat::new(d21, d02, d10, opm22 + sum10), one)
        };
        // |p| >= 1: no overflow, underflow or zero division. `num` carries the sign that
        // makes w >= 0: (+-1) / |p| is exactly +-(1 / |p|).
        p * (num / p.length_squared().sqrt())
    }

    /// The sign (`+-1`) of the result of [`to_quat`](Self::to_quat) for the candidate `p`:
    /// that of `p.w`, or, when `p.w == 0` (a half turn), `canonical`'s tie rule.
    #[inline(always)]
    fn sign_for(p: Quat<T>) -> T {
        if p.w == T::ZERO {
            Self::tie_sign(p)
        } else {
            T::ONE.copysign(p.w)
        }
    }

    /// `canonical`'s tie rule for `p / |p|` with `p.w == 0`, as a sign `+-1`; out of line.
    #[cold]
    #[inline(never)]
    fn tie_sign(p: Quat<T>) -> T {
        let q = p * (T::ONE / p.length_squared().sqrt());
        if q.canonical() == q {
            T::ONE
        } else {
            -T::ONE
        }
    }

    /// The rotation matrix of a quaternion; see [`Quat::to_rotation_matrix`].
    #[inline]
    pub fn from_quat(q: Quat<T>) -> Self {
        q.to_rotation_matrix()
    }

    /// The largest element difference `max_ij |r_ij - o_ij|` (the accuracy measure).
    #[inline]
    pub fn max_abs_diff(&self, o: &Self) -> T {
        self.m.max_abs_diff(&o.m)
    }
}

impl<T: Real> Mul for RotationMatrix<T> {
    type Output = Self;
    /// Composition: first `o`, then `self`.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::from_orthonormal_unchecked(self.m * o.m)
    }
}

impl<T: Real> Mul<Vec3<T>> for RotationMatrix<T> {
    type Output = Vec3<T>;
    #[inline]
    fn mul(self, v: Vec3<T>) -> Vec3<T> {
        self.m * v
    }
}

impl<T: Real> Index<(usize, usize)> for RotationMatrix<T> {
    type Output = T;
    /// The element in row `i`, column `j`.
    ///
    /// # Panics
    /// If `i > 2` or `j > 2`.
    #[inline]
    fn index(&self, ij: (usize, usize)) -> &T {
        &self.m[ij]
    }
}

impl<T: Real> From<Quat<T>> for RotationMatrix<T> {
    #[inline]
    fn from(q: Quat<T>) -> Self {
        q.to_rotation_matrix()
    }
}

impl<T: Real> From<RotationMatrix<T>> for Mat3<T> {
    #[inline]
    fn from(r: RotationMatrix<T>) -> Self {
        r.m
    }
}

impl<T: Real> TryFrom<Mat3<T>> for RotationMatrix<T> {
    type Error = Error;
    /// [`RotationMatrix::from_mat3`].
    #[inline]
    fn try_from(m: Mat3<T>) -> Result<Self, Error> {
        Self::from_mat3(m)
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    #[test]
    fn checked_construction_errors() {
        let mut m = Mat3::<f64>::IDENTITY;
        m.cols[0].x = f64::NAN;
        assert_eq!(RotationMatrix::from_mat3(m), Err(Error::NonFinite));
        let s = Mat3::from_scale(Vec3::new(1.0, 1.0, 1.01f64));
        match RotationMatrix::from_mat3(s) {
            Err(Error::NotOrthonormal { deviation }) => {
                assert!((deviation - 0.0201).abs() < 1e-12, "{deviation}")
            }
            other => panic!("{other:?}"),
        }
        let r = Mat3::from_scale(Vec3::new(-1.0, 1.0, 1.0f32));
        assert_eq!(RotationMatrix::from_mat3(r), Err(Error::Reflection));
        assert!(RotationMatrix::from_mat3(Mat3::rotation_y(2.0f64)).is_ok());
    }

    #[test]
    fn nearest_handles_degenerate_input() {
        assert_eq!(
            RotationMatrix::<f64>::from_mat3_nearest(Mat3::ZERO),
            Err(Error::ZeroNorm)
        );
        let mut nan = Mat3::<f64>::IDENTITY;
        nan.cols[1].y = f64::NAN;
        assert_eq!(
            RotationMatrix::from_mat3_nearest(nan),
            Err(Error::NonFinite)
        );
        // Rank one, rank two, a reflection and a huge scale all give some rotation.
        let rank1 = Mat3::outer(Vec3::new(1.0, 2.0, 3.0f64), Vec3::new(0.5, -1.0, 2.0));
        let rank2 = Mat3::from_scale(Vec3::new(2.0, 3.0, 0.0f64));
        let refl = Mat3::from_scale(Vec3::new(-1.0, 1.0, 1.0f64));
        let huge = Mat3::rotation_z(1.0f64) * 1e300;
        for m in [rank1, rank2, refl, huge] {
            let r = RotationMatrix::from_mat3_nearest(m).unwrap();
            assert!(r.as_mat3().orthonormality_error() < 1e-15, "{m:?}");
            assert!((r.as_mat3().determinant() - 1.0).abs() < 1e-15, "{m:?}");
        }
        let tiny = Mat3::from_diagonal(Vec3::splat(1e-310f64));
        let r = RotationMatrix::from_mat3_nearest(tiny).unwrap();
        assert!(r.as_mat3().max_abs_diff(&Mat3::IDENTITY) < 1e-15, "{r:?}");
        let r = RotationMatrix::from_mat3_nearest(huge).unwrap();
        assert!(r.as_mat3().max_abs_diff(&Mat3::rotation_z(1.0)) < 1e-15);
        let r = RotationMatrix::from_mat3_nearest(rank2).unwrap();
        assert!(r.as_mat3().max_abs_diff(&Mat3::IDENTITY) < 1e-15, "{r:?}");
    }

    /// `to_quat` as it was before the fast path (selects, `copysign`, `canonical` on ties):
    /// the reference for bit-identity.
    fn to_quat_reference<T: Real>(r: &RotationMatrix<T>) -> Quat<T> {
        let [c0, c1, c2] = r.m.cols;
        let (m00, m11, m22) = (c0.x, c1.y, c2.z);
        let one = T::ONE;
        let (d21, d02, d10) = (c1.z - c2.y, c2.x - c0.z, c0.y - c1.x);
        let (s01, s02, s12) = (c1.x + c0.y, c2.x + c0.z, c2.y + c1.z);
        let (omm22, opm22) = (one - m22, one + m22);
        let (dif10, sum10) = (m11 - m00, m11 + m00);
        let xy_large = m22 <= T::ZERO;
        let x_large = dif10 <= T::ZERO;
        let z_large = sum10 <= T::ZERO;
        let pick = |x: T, y: T, z: T, w: T| {
            if xy_large {
                if x_large {
                    x
                } else {
                    y
                }
            } else if z_large {
                z
            } else {
                w
            }
        };
        let p = Quat::new(
            pick(omm22 - dif10, s01, s02, d21),
            pick(s01, omm22 + dif10, s12, d02),
            pick(s02, s12, opm22 - sum10, d10),
            pick(d21, d02, d10, opm22 + sum10),
        );
        let k = one / p.length_squared().sqrt();
        if p.w == T::ZERO {
            (p * k).canonical()
        } else {
            p * k.copysign(p.w)
        }
    }

    use crate::testing::rng::uniform;

    fn bits<T: Real>(q: Quat<T>) -> [u64; 4] {
        [q.x, q.y, q.z, q.w].map(|c| c.to_f64().to_bits())
    }

    /// Test matrices in f64: random rotations, the same perturbed by up to the `from_mat3`
    /// tolerance (f64's and f32's), the 24 rotations that permute the axes with signs (every
    /// case boundary met exactly: `m22`, `m11 - m00`, `m11 + m00` zero, `p.w == 0` ties), the
    /// same with zeros of either sign, and half turns about random and diagonal axes (ties
    /// and near-ties).
    fn test_matrices() -> Vec<Mat3<f64>> {
        let mut next = uniform(11);
        let mut out = Vec::new();
        for _ in 0..20000 {
            let q = Quat::new(next(), next(), next(), next());
            if let Ok(q) = q.try_normalize() {
                out.push(*q.to_rotation_matrix().as_mat3());
            }
        }
        for k in 0..20000 {
            let mut m = out[k];
            let tol = if k % 2 == 0 { 1e-6 } else { 1.2e-5 };
            for c in &mut m.cols {
                for e in [&mut c.x, &mut c.y, &mut c.z] {
                    *e += tol * 0.3 * next();
                }
            }
            out.push(m);
        }
        let axes = [Vec3::X, Vec3::Y, Vec3::Z];
        for (i, j, k) in [
            (0, 1, 2),
            (1, 2, 0),
            (2, 0, 1),
            (0, 2, 1),
            (2, 1, 0),
            (1, 0, 2),
        ] {
            for signs in 0..8u32 {
                let s = |b: u32| if signs & (1 << b) != 0 { -1.0 } else { 1.0 };
                let m = Mat3::from_cols(axes[i] * s(0), axes[j] * s(1), axes[k] * s(2));
                if m.determinant() > 0.0 {
                    out.push(m);
                    for flip in 1..512u32 {
                        // Zeros of either sign.
                        let mut z = m;
                        let mut bit = 0;
                        for c in &mut z.cols {
                            for e in [&mut c.x, &mut c.y, &mut c.z] {
                                if *e == 0.0 && flip & (1 << bit) != 0 {
                                    *e = -0.0;
                                }
                                bit += 1;
                            }
                        }
                        out.push(z);
                    }
                }
            }
        }
        let diag = [
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(1.0, 0.0, 1.0),
            Vec3::new(0.0, 1.0, 1.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::new(-1.0, 1.0, 1.0),
            Vec3::new(1.0, 2.0, -2.0),
        ];
        for k in 0..2000 {
            let n = if k < diag.len() {
                diag[k]
            } else {
                Vec3::new(next(), next(), next())
            };
            let Ok(n) = n.try_normalize() else { continue };
            // R = 2 n n^T - I: symmetric, so the differences vanish exactly (p.w == 0).
            out.push(Mat3::outer(n, n) * 2.0 - Mat3::IDENTITY);
            out.push(
                *Quat::from_axis_angle(n, core::f64::consts::PI)
                    .unwrap()
                    .to_rotation_matrix()
                    .as_mat3(),
            );
        }
        out
    }

    /// The fast path (branches, the sign folded into the scale, ties out of line) gives the
    /// bits of the previous formula in both precisions, at random, near the tolerance, at
    /// every case boundary and at half turns.
    #[test]
    fn to_quat_matches_reference_bits() {
        let mut ties = 0;
        for m in test_matrices() {
            let r = RotationMatrix::from_orthonormal_unchecked(m);
            let q = r.to_quat();
            assert_eq!(bits(q), bits(to_quat_reference(&r)), "{m:?}");
            assert!(q.w >= 0.0, "{m:?}");
            ties += usize::from(q.w == 0.0);
            let m32 = Mat3::from_cols(
                Vec3::new(m.cols[0].x as f32, m.cols[0].y as f32, m.cols[0].z as f32),
                Vec3::new(m.cols[1].x as f32, m.cols[1].y as f32, m.cols[1].z as f32),
                Vec3::new(m.cols[2].x as f32, m.cols[2].y as f32, m.cols[2].z as f32),
            );
            let r32 = RotationMatrix::from_orthonormal_unchecked(m32);
            let q32 = r32.to_quat();
            assert_eq!(bits(q32), bits(to_quat_reference(&r32)), "{m32:?}");
            assert!(q32.w >= 0.0, "{m32:?}");
        }
        assert!(ties > 1000, "{ties}");
    }

    #[test]
    fn shepperd_at_half_turns() {
        for axis in [
            Vec3::X,
            Vec3::Y,
            Vec3::Z,
            Vec3::new(1.0, 1.0, 1.0f64).normalize(),
        ] {
            let q = Quat::from_axis_angle(axis, core::f64::consts::PI).unwrap();
            let back = q.to_rotation_matrix().to_quat();
            assert!(back.eq_rotation(q, 4.0 * f64::EPSILON), "{q:?} {back:?}");
        }
    }
}
