//! [`AxisRotationSteps`]: the lecture's construction of the exponential map from five
//! rotations about coordinate axes ("method from text"), before Rodrigues' formula.

use crate::{Real, RotationMatrix, RotationVector};

/// The five axis rotations whose product is the matrix of a rotation vector `r = theta u`,
/// in the order they are applied, with their angles (see
/// [`RotationVector::to_rotation_matrix_by_axis_rotations`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisRotationSteps<T> {
    /// `alpha`: the angle about x that brings `u` into the x-y plane (step 1).
    pub alpha: T,
    /// `beta`: the angle about z that then turns it onto the x axis (step 2).
    pub beta: T,
    /// `theta = |r|`: the rotation itself, about x (step 3).
    pub theta: T,
    /// The factors in the order they are applied: `R_x(alpha)`, `R_z(beta)`, `R_x(theta)`,
    /// `R_z(-beta)`, `R_x(-alpha)`.
    pub factors: [RotationMatrix<T>; 5],
    /// Their product `R_x(-alpha) R_z(-beta) R_x(theta) R_z(beta) R_x(alpha)`: the rotation.
    pub product: RotationMatrix<T>,
}

impl<T: Real> RotationVector<T> {
    /// The lecture's five-step construction of the matrix of `r = theta u` (`|u| = 1`) from
    /// rotations about the coordinate axes, returning each factor so that every step can be
    /// shown:
    ///
    /// 1. rotate about x by `alpha = -atan2(u_z, u_y)`, which brings `u` into the x-y plane,
    ///    to `(u_x, d, 0)` with `d = sqrt(u_y^2 + u_z^2) >= 0`;
    /// 2. rotate about z by `beta = -atan2(d, u_x)`, which turns that onto the x axis;
    /// 3. rotate by `theta` about x, now the axis of the rotation;
    /// 4. undo step 2, `R_z(-beta)`;
    /// 5. undo step 1, `R_x(-alpha)`;
    ///
    /// ```text
    /// R = R_x(-alpha) R_z(-beta) R_x(theta) R_z(beta) R_x(alpha)
    /// ```
    ///
    /// It is a conjugation `A^-1 R_x(theta) A` with `A = R_z(beta) R_x(alpha)` mapping `u` to
    /// `x`, so it equals Rodrigues' formula ([`to_matrix_rodrigues`](Self::to_matrix_rodrigues));
    /// the product agrees with it to within 4e-15 (a few ulps per factor).
    ///
    /// # Singular cases
    ///
    /// - `r` along the x axis (`u_y = u_z = 0`): step 1 has no angle (any `alpha` keeps `u`
    ///   on x); versor takes `alpha = 0`. For `u = -x`, `beta = -pi`.
    /// - `r = 0`: there is no axis; `alpha = beta = theta = 0` and every factor is the
    ///   identity.
    /// - Non-finite `r`: `alpha = beta = 0` and the NaN or infinite `theta` makes the third
    ///   factor and the product NaN.
    ///
    /// ```
    /// use versor::{RotationVector, Vec3};
    /// let r = RotationVector::new(Vec3::new(0.3, -0.4, 1.2));
    /// let steps = r.to_rotation_matrix_by_axis_rotations();
    /// // Steps 1 and 2 take the axis onto x.
    /// let u = r.r.normalize();
    /// let on_x = steps.factors[1] * (steps.factors[0] * u);
    /// assert!(on_x.max_abs_diff(Vec3::X) < 1e-15);
    /// assert!(steps.product.as_mat3().max_abs_diff(&r.to_matrix_rodrigues()) < 4e-15);
    /// ```
    pub fn to_rotation_matrix_by_axis_rotations(&self) -> AxisRotationSteps<T> {
        let theta = self.angle();
        let (alpha, beta) = match self.r.try_normalize() {
            Ok(u) => {
                let d = u.y.hypot(u.z);
                // atan2(0, 0) = 0: along x, no rotation is needed in step 1.
                (-u.z.atan2(u.y), -d.atan2(u.x))
            }
            Err(_) => (T::ZERO, T::ZERO),
        };
        let factors = [
            RotationMatrix::rotation_x(alpha),
            RotationMatrix::rotation_z(beta),
            RotationMatrix::rotation_x(theta),
            RotationMatrix::rotation_z(-beta),
            RotationMatrix::rotation_x(-alpha),
        ];
        let product = factors[4] * factors[3] * factors[2] * factors[1] * factors[0];
        AxisRotationSteps {
            alpha,
            beta,
            theta,
            factors,
            product,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::testing::rng::Lcg;
    use crate::{RotationMatrix, RotationVector, Vec3};

    #[test]
    fn equals_rodrigues_within_4e_15() {
        let mut g = Lcg(77);
        let mut worst = 0.0f64;
        for k in 0..20000 {
            let dir = Vec3::new(g.signed(), g.signed(), g.signed());
            let scale = match k % 4 {
                0 => 1e-9,
                1 => core::f64::consts::PI - 1e-9 * g.unit(),
                _ => 3.5 * g.unit(),
            };
            let r = RotationVector::new(dir.normalize() * scale);
            let s = r.to_rotation_matrix_by_axis_rotations();
            worst = worst.max(s.product.as_mat3().max_abs_diff(&r.to_matrix_rodrigues()));
            // The first two steps take the axis onto +x.
            let on_x = s.factors[1] * (s.factors[0] * r.r.normalize());
            assert!(on_x.max_abs_diff(Vec3::X) < 1e-15, "{r:?}");
        }
        assert!(worst <= 4e-15, "{worst}");
        // f32.
        let r = RotationVector::new(Vec3::new(0.3f32, -0.4, 1.2));
        let s = r.to_rotation_matrix_by_axis_rotations();
        assert!(s.product.max_abs_diff(&r.to_rotation_matrix()) < 2e-6);
    }

    #[test]
    fn singular_cases() {
        // Along x: alpha = 0, beta = 0; along -x: beta = -pi.
        let s =
            RotationVector::new(Vec3::new(0.7, 0.0, 0.0)).to_rotation_matrix_by_axis_rotations();
        assert_eq!((s.alpha, s.beta, s.theta), (0.0, 0.0, 0.7));
        assert!(s.product.max_abs_diff(&RotationMatrix::rotation_x(0.7)) < 1e-16);
        let s =
            RotationVector::new(Vec3::new(-0.7, 0.0, 0.0)).to_rotation_matrix_by_axis_rotations();
        assert_eq!(s.alpha, 0.0);
        assert_eq!(s.beta, -core::f64::consts::PI);
        assert!(s.product.max_abs_diff(&RotationMatrix::rotation_x(-0.7)) < 1e-15);
        // Zero: every factor the identity.
        let s = RotationVector::<f64>::IDENTITY.to_rotation_matrix_by_axis_rotations();
        assert_eq!((s.alpha, s.beta, s.theta), (0.0, 0.0, 0.0));
        for f in s.factors {
            assert_eq!(f, RotationMatrix::IDENTITY);
        }
        assert_eq!(s.product, RotationMatrix::IDENTITY);
        // Along y and z (alpha = -pi/2 for z).
        let s =
            RotationVector::new(Vec3::new(0.0, 0.0, 2.0)).to_rotation_matrix_by_axis_rotations();
        assert_eq!(s.alpha, -core::f64::consts::FRAC_PI_2);
        assert!(s.product.max_abs_diff(&RotationMatrix::rotation_z(2.0)) < 1e-15);
    }
}
