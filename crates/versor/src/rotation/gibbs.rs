//! [`GibbsVector`]: the Gibbs vector (classical Rodrigues parameters), `g = axis tan(theta/2)`.

use crate::{Error, Quat, Real, RotationMatrix, Vec3};

/// The Gibbs vector, or classical Rodrigues parameters: the rotation by `theta` about the unit
/// `axis` as `g = axis tan(theta/2)` (Shuster 1993, "A survey of attitude representations",
/// J. Astronautical Sciences 41(4), its section on the Gibbs vector).
///
/// # Formula
///
/// From the unit quaternion `q = (v, w)`, the gnomonic projection, and back (Shuster 1993):
///
/// ```text
/// g = v / w            q = (g, 1) / sqrt(1 + |g|^2)
/// ```
///
/// # Range and the half turn
///
/// Every finite vector is a rotation with angle `2 atan |g|` in `[0, pi)`, and `q` and `-q`
/// give the same `g`, so there is no sign to choose. The half turn (`w = 0`) has no Gibbs
/// vector: `|g|` is infinite there. [`from_quat`](Self::from_quat) returns
/// [`Error::HalfTurn`] for it, and also when `v / w` overflows (`w` within about `1e-308` of
/// zero in f64), instead of printing an infinity. Near the half turn `g` is large but exact
/// to a few ulps relative.
///
/// ```
/// use versor::{Error, GibbsVector, Quat, Vec3};
/// use core::f64::consts::FRAC_PI_2;
/// let g = GibbsVector::from_quat(Quat::from_rotation_x(FRAC_PI_2)).unwrap();
/// assert!(g.g.max_abs_diff(Vec3::X) < 1e-15); // tan(pi/4) = 1
/// assert_eq!(GibbsVector::from_quat(Quat::new(0.0, 0.0, 1.0, 0.0)), Err(Error::HalfTurn));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GibbsVector<T> {
    /// The vector `g = axis tan(theta/2)`.
    pub g: Vec3<T>,
}

impl<T: Real> GibbsVector<T> {
    /// The identity, `g = 0`.
    pub const IDENTITY: Self = Self { g: Vec3::ZERO };

    /// Wraps a vector (every finite vector is a valid Gibbs vector).
    #[inline]
    pub const fn new(g: Vec3<T>) -> Self {
        Self { g }
    }

    /// The Gibbs vector `v / w` of the quaternion `q = (v, w)` (of either sign; any non-zero
    /// norm, since the ratio does not depend on it).
    ///
    /// # Errors
    /// [`Error::HalfTurn`] if `w = 0` or `v / w` overflows; [`Error::NonFinite`] for
    /// non-finite input; [`Error::ZeroNorm`] for the zero quaternion.
    #[inline]
    pub fn from_quat(q: Quat<T>) -> Result<Self, Error> {
        if !q.is_finite() {
            return Err(Error::NonFinite);
        }
        if q.w == T::ZERO {
            return Err(if q.vector().max_abs_element() == T::ZERO {
                Error::ZeroNorm
            } else {
                Error::HalfTurn
            });
        }
        // Three divisions rather than a reciprocal: correctly rounded, and no overflow of
        // 1 / w for a subnormal w.
        let g = Vec3::new(q.x / q.w, q.y / q.w, q.z / q.w);
        if g.is_finite() {
            Ok(Self::new(g))
        } else {
            Err(Error::HalfTurn)
        }
    }

    /// The canonical (`w > 0`) unit quaternion `(g, 1) / sqrt(1 + |g|^2)`, for any finite `g`
    /// (normalised without overflow, so even `|g|` near the largest float works).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if `g` is not finite.
    #[inline]
    pub fn to_quat(&self) -> Result<Quat<T>, Error> {
        Quat::from_parts(self.g, T::ONE).try_normalize()
    }

    /// The Gibbs vector of a rotation matrix (through [`RotationMatrix::to_quat`]).
    ///
    /// # Errors
    /// [`Error::HalfTurn`] for a half turn, as [`from_quat`](Self::from_quat).
    #[inline]
    pub fn from_rotation_matrix(m: &RotationMatrix<T>) -> Result<Self, Error> {
        Self::from_quat(m.to_quat())
    }

    /// The rotation matrix of `g` (through [`to_quat`](Self::to_quat)).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if `g` is not finite.
    #[inline]
    pub fn to_rotation_matrix(&self) -> Result<RotationMatrix<T>, Error> {
        Ok(self.to_quat()?.to_rotation_matrix_unit())
    }

    /// The rotation angle `2 atan |g|`, in `[0, pi)`.
    #[inline]
    pub fn angle(&self) -> T {
        T::TWO * self.g.length().atan2(T::ONE)
    }

    /// The inverse rotation, `-g`.
    #[inline]
    pub fn inverse(&self) -> Self {
        Self::new(-self.g)
    }

    /// The composition `self * other`: first `other`, then `self` (Hamilton product, active
    /// rotations), by the Hamilton product of `(g1, 1)` and `(g2, 1)` divided by its scalar:
    ///
    /// ```text
    /// g = (g1 + g2 + g1 x g2) / (1 - g1 . g2)
    /// ```
    ///
    /// (Shuster 1993 gives the passive form, with the opposite sign on the cross product.)
    ///
    /// # Errors
    /// [`Error::HalfTurn`] if the product is a half turn (`g1 . g2 = 1`, or so close that the
    /// result overflows); [`Error::NonFinite`] if the inputs are so long that the products
    /// overflow.
    ///
    /// ```
    /// use versor::{GibbsVector, Quat};
    /// let a = Quat::new(0.1, -0.2, 0.3, 0.9).normalize();
    /// let b = Quat::new(-0.4, 0.1, 0.2, 0.5).normalize();
    /// let ga = GibbsVector::from_quat(a).unwrap();
    /// let gb = GibbsVector::from_quat(b).unwrap();
    /// let g = ga.compose(&gb).unwrap();
    /// assert!(g.g.max_abs_diff(GibbsVector::from_quat(a * b).unwrap().g) < 1e-14);
    /// ```
    #[inline]
    pub fn compose(&self, other: &Self) -> Result<Self, Error> {
        let (g1, g2) = (self.g, other.g);
        let n = g1 + g2 + g1.cross(g2);
        let d = T::ONE - g1.dot(g2);
        Self::from_quat(Quat::from_parts(n, d))
    }

    /// Converts the precision.
    #[inline]
    pub fn cast<U: Real>(self) -> GibbsVector<U> {
        GibbsVector::new(self.g.cast())
    }
}

impl<T: Real> Quat<T> {
    /// The Gibbs vector of this rotation; see [`GibbsVector::from_quat`].
    ///
    /// # Errors
    /// [`Error::HalfTurn`] at the half turn.
    #[inline]
    pub fn to_gibbs(self) -> Result<GibbsVector<T>, Error> {
        GibbsVector::from_quat(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::dd::div;
    use crate::testing::dd_rotation::{max_diff, quat_matrix};
    use crate::testing::rng::Lcg;

    fn mat_rows(q: Quat<f64>) -> [[f64; 3]; 3] {
        q.to_rotation_matrix().as_mat3().to_rows_array()
    }

    #[test]
    fn matches_double_double_both_ways() {
        let mut g = Lcg(17);
        let pi = core::f64::consts::PI;
        let (mut e_from, mut e_to, mut e32) = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..20000 {
            let axis = Vec3::new(g.signed(), g.signed(), g.signed()).normalize();
            let angle = match k % 4 {
                0 => pi - 10f64.powf(-12.0 * g.unit()),
                1 => 1e-9 * g.unit(),
                _ => pi * g.unit(),
            };
            let q = crate::RotationVector::new(axis * angle).to_quat();
            let q = if k % 2 == 0 { q } else { -q };
            let gv = GibbsVector::from_quat(q).unwrap();
            // Relative error of each component of v / w.
            for (c, got) in [q.x, q.y, q.z].into_iter().zip(gv.g.to_array()) {
                let want = div((c, 0.0), (q.w, 0.0));
                let want = want.0 + want.1;
                if want != 0.0 {
                    e_from = e_from.max(((got - want) / want).abs());
                }
            }
            let q_back = gv.to_quat().unwrap();
            assert!(q_back.w > 0.0);
            let r = gv.g.to_array().map(|c| (c, 0.0));
            let want = quat_matrix([r[0], r[1], r[2], (1.0, 0.0)]);
            e_to = e_to.max(max_diff(mat_rows(q_back), want));
            let g32 = gv.cast::<f32>();
            if let Ok(q32) = g32.to_quat() {
                let r = g32.g.cast::<f64>().to_array().map(|c| (c, 0.0));
                let want = quat_matrix([r[0], r[1], r[2], (1.0, 0.0)]);
                e32 = e32.max(max_diff(mat_rows(q32.cast()), want));
            }
        }
        assert!(e_from <= 2.5e-16, "from_quat relative {e_from}");
        assert!(e_to <= 4e-15, "to_quat {e_to}");
        assert!(e32 <= 2e-6, "f32 {e32}");
    }

    #[test]
    fn half_turn_and_bad_input() {
        for q in [
            Quat::new(1.0, 0.0, 0.0, 0.0),
            Quat::new(0.0, -0.6, 0.8, -0.0),
        ] {
            assert_eq!(GibbsVector::from_quat(q), Err(Error::HalfTurn));
            assert_eq!(q.to_gibbs(), Err(Error::HalfTurn));
        }
        // Subnormal w: v / w overflows.
        let q = Quat::new(1.0, 0.0, 0.0, 1e-310);
        assert_eq!(GibbsVector::from_quat(q), Err(Error::HalfTurn));
        // The smallest w that still has a finite g.
        let q = Quat::new(1e-10, 0.0, 0.0, 1e-300);
        assert_eq!(GibbsVector::from_quat(q).unwrap().g.x, 1e290);
        assert_eq!(
            GibbsVector::from_quat(Quat::new(0.0, 0.0, 0.0, 0.0)),
            Err(Error::ZeroNorm)
        );
        assert_eq!(
            GibbsVector::from_quat(Quat::new(f64::NAN, 0.0, 0.0, 1.0)),
            Err(Error::NonFinite)
        );
        // Huge g as input is nearly a half turn, finite.
        let q = GibbsVector::new(Vec3::new(1e300, 0.0, 0.0))
            .to_quat()
            .unwrap();
        assert!(q.eq_rotation(Quat::new(1.0, 0.0, 0.0, 0.0), 1e-300));
        assert_eq!(
            GibbsVector::new(Vec3::new(f64::INFINITY, 0.0, 0.0)).to_quat(),
            Err(Error::NonFinite)
        );
        assert!(GibbsVector::from_rotation_matrix(
            &Quat::new(0.0, 0.0, 1.0, 0.0).to_rotation_matrix()
        )
        .is_err());
    }

    #[test]
    fn composition_and_angle() {
        let mut g = Lcg(62);
        for _ in 0..1000 {
            let a = Quat::new(g.signed(), g.signed(), g.signed(), g.signed()).normalize();
            let b = Quat::new(g.signed(), g.signed(), g.signed(), g.signed()).normalize();
            let (Ok(ga), Ok(gb), Ok(want)) = (a.to_gibbs(), b.to_gibbs(), (a * b).to_gibbs())
            else {
                continue;
            };
            let got = ga.compose(&gb).unwrap();
            let m = max_diff(
                mat_rows(got.to_quat().unwrap()),
                mat_rows(want.to_quat().unwrap()),
            );
            assert!(m < 4e-15, "{m}");
        }
        // Two quarter turns about z: a half turn.
        let q = GibbsVector::new(Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(q.compose(&q), Err(Error::HalfTurn));
        assert!(
            (GibbsVector::from_quat(Quat::from_rotation_y(2.5))
                .unwrap()
                .angle()
                - 2.5)
                .abs()
                < 1e-15
        );
        assert!(q.inverse().compose(&q).unwrap().g.max_abs_element() == 0.0);
        let m = Quat::from_rotation_y(1.0).to_rotation_matrix();
        let gm = GibbsVector::from_rotation_matrix(&m).unwrap();
        assert!(gm.to_rotation_matrix().unwrap().max_abs_diff(&m) < 1e-15);
    }
}
