//! The 6D representation of Zhou et al. (2019): two columns (or, PyTorch3D's layout, two rows)
//! of the rotation matrix, and Gram-Schmidt back.

use crate::{Error, Mat3, Quat, Real, RotationMatrix, Vec3};

/// Gram-Schmidt of Zhou et al. (2019, section 4.2): `b1 = N(a1)`, `b2 = N(a2 - (b1 . a2) b1)`,
/// `b3 = b1 x b2`.
fn gram_schmidt<T: Real>(a1: Vec3<T>, a2: Vec3<T>) -> Result<[Vec3<T>; 3], Error> {
    if !(a1.is_finite() && a2.is_finite()) {
        return Err(Error::NonFinite);
    }
    let b1 = a1.try_normalize().map_err(|_| Error::ParallelVectors)?;
    // a2 normalised first, so that a subnormal or huge a2 keeps its digits in the projection.
    let a2 = a2.try_normalize().map_err(|_| Error::ParallelVectors)?;
    let u = a2 - b1 * b1.dot(a2);
    // |u| = sin(angle between a1 and a2).
    if u.length() <= RotationMatrix::<T>::six_d_tolerance() {
        return Err(Error::ParallelVectors);
    }
    let b2 = u.try_normalize().map_err(|_| Error::ParallelVectors)?;
    Ok([b1, b2, b1.cross(b2)])
}

impl<T: Real> RotationMatrix<T> {
    /// The smallest sine of the angle between the two vectors of a 6D representation that
    /// [`from_6d`](Self::from_6d) accepts: `sqrt(eps)`, about `1.5e-8` in f64 and `3.5e-4` in
    /// f32. Below it the second axis would keep fewer than half the digits (its error grows
    /// as `eps / sin`), and at zero it is undefined.
    #[inline]
    pub fn six_d_tolerance() -> T {
        T::EPSILON.sqrt()
    }

    /// The 6D representation of Zhou, Barnes, Lu, Yang and Li (CVPR 2019, "On the Continuity
    /// of Rotation Representations in Neural Networks", section 4.2): the first two
    /// **columns** of the matrix, `[c0x, c0y, c0z, c1x, c1y, c1z]` (the images of x and of y).
    ///
    /// It is continuous on all of SO(3) and has no singular rotation; the cost is redundancy
    /// (6 numbers, 3 degrees of freedom). PyTorch3D's `matrix_to_rotation_6d` stores the first
    /// two **rows** instead: see [`to_6d_rows`](Self::to_6d_rows).
    ///
    /// ```
    /// use versor::RotationMatrix;
    /// let r = RotationMatrix::rotation_z(core::f64::consts::FRAC_PI_2);
    /// let v = r.to_6d(); // x -> y, y -> -x
    /// assert!(v.iter().zip([0.0, 1.0, 0.0, -1.0, 0.0, 0.0]).all(|(a, b)| (a - b).abs() < 1e-16));
    /// assert!(RotationMatrix::from_6d(v).unwrap().max_abs_diff(&r) < 1e-16);
    /// ```
    #[inline]
    pub fn to_6d(&self) -> [T; 6] {
        let (c0, c1) = (self.as_mat3().col(0), self.as_mat3().col(1));
        [c0.x, c0.y, c0.z, c1.x, c1.y, c1.z]
    }

    /// The rotation of a 6D vector `[a1, a2]` read as two columns (Zhou et al. 2019), by
    /// Gram-Schmidt (their section 4.2):
    ///
    /// ```text
    /// b1 = a1 / |a1|,   b2 = N(a2 - (b1 . a2) b1),   b3 = b1 x b2,   R = [b1 | b2 | b3]
    /// ```
    ///
    /// Any two non-parallel vectors are accepted (a network's raw output); their lengths do not
    /// matter, `a1`'s direction is kept exactly and `a2` only fixes the plane. For the columns
    /// of a rotation the result is that rotation to a few ulps.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN or infinite input; [`Error::ParallelVectors`] if `a1` is
    /// zero, or the sine of the angle between `a1` and `a2` is at most
    /// [`six_d_tolerance`](Self::six_d_tolerance) (including `a2 = 0`).
    #[inline]
    pub fn from_6d(v: [T; 6]) -> Result<Self, Error> {
        let a1 = Vec3::new(v[0], v[1], v[2]);
        let a2 = Vec3::new(v[3], v[4], v[5]);
        let [b1, b2, b3] = gram_schmidt(a1, a2)?;
        Ok(Self::from_orthonormal_unchecked(Mat3::from_cols(
            b1, b2, b3,
        )))
    }

    /// PyTorch3D's 6D layout (`pytorch3d.transforms.matrix_to_rotation_6d`): the first two
    /// **rows** of the matrix, `[r0x, r0y, r0z, r1x, r1y, r1z]`. It is the column layout of the
    /// transpose (the inverse rotation): `R.to_6d_rows() == R.inverse().to_6d()`.
    ///
    /// ```
    /// use versor::RotationMatrix;
    /// let r = RotationMatrix::rotation_x(0.3);
    /// assert_eq!(r.to_6d_rows(), r.inverse().to_6d());
    /// ```
    #[inline]
    pub fn to_6d_rows(&self) -> [T; 6] {
        let (r0, r1) = (self.as_mat3().row(0), self.as_mat3().row(1));
        [r0.x, r0.y, r0.z, r1.x, r1.y, r1.z]
    }

    /// The rotation of a 6D vector in PyTorch3D's row layout
    /// (`pytorch3d.transforms.rotation_6d_to_matrix`): the same Gram-Schmidt as
    /// [`from_6d`](Self::from_6d), with `b1, b2, b3` as the **rows** of the matrix.
    ///
    /// # Errors
    /// As [`from_6d`](Self::from_6d).
    #[inline]
    pub fn from_6d_rows(v: [T; 6]) -> Result<Self, Error> {
        let a1 = Vec3::new(v[0], v[1], v[2]);
        let a2 = Vec3::new(v[3], v[4], v[5]);
        let [b1, b2, b3] = gram_schmidt(a1, a2)?;
        Ok(Self::from_orthonormal_unchecked(Mat3::from_rows(
            b1, b2, b3,
        )))
    }
}

impl<T: Real> Quat<T> {
    /// The 6D representation (two columns of the matrix, Zhou et al. 2019) of this unit
    /// quaternion; see [`RotationMatrix::to_6d`].
    #[inline]
    pub fn to_6d(self) -> [T; 6] {
        self.to_rotation_matrix().to_6d()
    }

    /// The unit quaternion of a 6D vector (two columns); see [`RotationMatrix::from_6d`].
    ///
    /// # Errors
    /// As [`RotationMatrix::from_6d`].
    #[inline]
    pub fn from_6d(v: [T; 6]) -> Result<Self, Error> {
        Ok(RotationMatrix::from_6d(v)?.to_quat())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::rng::Lcg;

    fn random_rotation(g: &mut Lcg) -> RotationMatrix<f64> {
        Quat::new(g.signed(), g.signed(), g.signed(), g.signed())
            .normalize()
            .to_rotation_matrix()
    }

    #[test]
    fn columns_and_rows_round_trip() {
        let mut g = Lcg(66);
        let mut worst = 0.0f64;
        let mut worst32 = 0.0f64;
        for _ in 0..10000 {
            let r = random_rotation(&mut g);
            let c = r.to_6d();
            assert_eq!(Vec3::new(c[0], c[1], c[2]), r.as_mat3().col(0));
            assert_eq!(Vec3::new(c[3], c[4], c[5]), r.as_mat3().col(1));
            worst = worst.max(RotationMatrix::from_6d(c).unwrap().max_abs_diff(&r));
            let rows = r.to_6d_rows();
            assert_eq!(Vec3::new(rows[0], rows[1], rows[2]), r.as_mat3().row(0));
            worst = worst.max(RotationMatrix::from_6d_rows(rows).unwrap().max_abs_diff(&r));
            let r32 = RotationMatrix::from_orthonormal_unchecked(r.as_mat3().cast::<f32>());
            let back = RotationMatrix::from_6d(r32.to_6d()).unwrap();
            worst32 = worst32.max(back.as_mat3().cast::<f64>().max_abs_diff(r.as_mat3()));
        }
        assert!(worst <= 2e-15, "{worst}");
        assert!(worst32 <= 2e-7, "{worst32}");
    }

    #[test]
    fn gram_schmidt_of_scaled_and_sheared_columns() {
        // a1 = 2^i c0 and a2 = 2^j c1 + t c0: Gram-Schmidt gives back [c0 | c1 | c2] in exact
        // arithmetic, so the rotation itself is the reference.
        let mut g = Lcg(67);
        let mut worst = 0.0f64;
        for k in 0..10000 {
            let r = random_rotation(&mut g);
            let (c0, c1) = (r.as_mat3().col(0), r.as_mat3().col(1));
            let s1 = 2f64.powi((k % 41) - 20);
            let s2 = 2f64.powi((k % 37) - 18);
            let t = 3.0 * g.signed();
            let a1 = c0 * s1;
            let a2 = c1 * s2 + c0 * t;
            let got = RotationMatrix::from_6d([a1.x, a1.y, a1.z, a2.x, a2.y, a2.z]).unwrap();
            // The shear t c0 is removed to rounding relative to |a2|, which is at most
            // (1 + |t| / s2) times the part kept.
            let scale = 1.0 + t.abs() / s2;
            worst = worst.max(got.max_abs_diff(&r) / scale);
        }
        assert!(worst <= 4e-15, "{worst}");
    }

    #[test]
    fn parallel_zero_and_non_finite_are_named_errors() {
        let e = RotationMatrix::<f64>::from_6d;
        assert_eq!(e([0.0; 6]), Err(Error::ParallelVectors));
        assert_eq!(
            e([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
            Err(Error::ParallelVectors)
        );
        assert_eq!(
            e([0.0, 0.0, 0.0, 0.0, 1.0, 0.0]),
            Err(Error::ParallelVectors)
        );
        assert_eq!(
            e([1.0, 2.0, 3.0, -2.0, -4.0, -6.0]),
            Err(Error::ParallelVectors)
        );
        // Just inside and just outside the tolerance (sine 1.5e-8).
        assert_eq!(
            e([1.0, 0.0, 0.0, 1.0, 1e-8, 0.0]),
            Err(Error::ParallelVectors)
        );
        let r = e([1.0, 0.0, 0.0, 1.0, 1e-7, 0.0]).unwrap();
        assert!(r.max_abs_diff(&RotationMatrix::IDENTITY) < 1e-16);
        assert_eq!(
            e([f64::NAN, 0.0, 0.0, 0.0, 1.0, 0.0]),
            Err(Error::NonFinite)
        );
        assert_eq!(
            RotationMatrix::<f64>::from_6d_rows([1.0, 0.0, 0.0, 2.0, 0.0, 0.0]),
            Err(Error::ParallelVectors)
        );
        // The quaternion shortcuts.
        let q = Quat::new(0.2, -0.1, 0.4, 0.8).normalize();
        assert!(Quat::from_6d(q.to_6d()).unwrap().eq_rotation(q, 1e-15));
    }

    /// Found by the `constructors` fuzzer: a subnormal second vector lost its digits in the
    /// projection `a2 - b1 (b1 . a2)`, and the matrix was orthonormal only to 1e-12 (`f64`)
    /// or 8e-4 (`f32`).
    #[test]
    fn regression_fuzz_from_6d_of_a_subnormal_second_vector() {
        let v = [
            5.964208835435795e-212,
            5.964381072545035e-212,
            5.964208835435843e-212,
            6.50121e-318,
            5.43224025742e-312,
            4.7e-322,
        ];
        let m = RotationMatrix::from_6d(v).unwrap();
        assert!(m.as_mat3().orthonormality_error() < 1e-15);
        // The same directions at unit scale give the same rotation.
        let scaled =
            RotationMatrix::from_6d([1.0, 1.0000288786, 1.0, 1.1967e-6, 1.0, 8.652e-11]).unwrap();
        assert!(m.max_abs_diff(&scaled) < 1e-5);
        let m = RotationMatrix::from_6d([
            -1.3256497e-18f32,
            -2.4012642e-18,
            -1.0952618e-18,
            5.84e-43,
            0.0,
            0.0,
        ])
        .unwrap();
        assert!(m.as_mat3().orthonormality_error() < 1e-6);
    }
}
