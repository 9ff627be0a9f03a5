//! [`Mrp`]: modified Rodrigues parameters, `p = axis tan(theta/4)`.

use crate::{Error, Quat, Real, RotationMatrix, Vec3};

/// Modified Rodrigues parameters (MRPs): the rotation by `theta` about the unit `axis` as the
/// 3-vector `p = axis tan(theta/4)` (Shuster 1993, "A survey of attitude representations",
/// J. Astronautical Sciences 41(4), its section on the modified Rodrigues parameters).
///
/// # Formula
///
/// From the unit quaternion `q = (v, w)` (vector part `v`, scalar `w`), the stereographic
/// projection from `-1`, and back (Shuster 1993):
///
/// ```text
/// p = v / (1 + w)            q = (2 p, 1 - |p|^2) / (1 + |p|^2)
/// ```
///
/// # Range, shadow set and the half turn
///
/// `q` and `-q` give two MRPs for every rotation: `p` and its *shadow* `-p / |p|^2` (Schaub &
/// Junkins). versor's canonical set is `|p| <= 1` (angle `theta` in `[0, pi]`), the one from
/// the quaternion with `w >= 0`; every finite vector is accepted as input. The parameters are
/// finite everywhere in the canonical set: the only singularity, `p` infinite, is the full
/// turn `theta = 2 pi`, which the shadow set avoids.
///
/// At the half turn (`w = 0`, `|p| = 1`) both `p` and `-p` are canonical. The tie rule:
/// versor returns the one whose first non-zero component is positive (the sign rule of
/// [`Quat::canonical`]), so the result depends only on the rotation, never on the sign of the
/// quaternion it came from. The rule applies within rounding of the half turn, `|w| <= eps`
/// (machine epsilon), where `p = v / (1 + |w|)` and the shadow `-v / (1 - |w|)` both round to
/// unit vectors and differ from `+-v` by at most two ulps: so a half turn that went through
/// Euler angles or a rotation vector (which leave `w` near `6e-17`) prints the same as an
/// exact one. scipy 1.17's `as_mrp` instead keeps the sign of the quaternion it was given
/// when `w = 0`.
///
/// # Precision
///
/// Both directions are a handful of operations with no cancellation in the canonical set
/// (`1 + w >= 1`, `1 + |p|^2 >= 1`): a few ulps in each component.
///
/// ```
/// use versor::{Mrp, Quat, Vec3};
/// use core::f64::consts::FRAC_PI_2;
/// let q = Quat::from_rotation_z(FRAC_PI_2);
/// let p = Mrp::from_quat(q);
/// // tan(pi/8) about z.
/// assert!(p.p.max_abs_diff(Vec3::new(0.0, 0.0, (FRAC_PI_2 / 4.0).tan())) < 1e-16);
/// assert!(p.to_quat().max_abs_diff(q) < 4e-16);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Mrp<T> {
    /// The parameters `p = axis tan(theta/4)`.
    pub p: Vec3<T>,
}

impl<T: Real> Mrp<T> {
    /// The identity, `p = 0`.
    pub const IDENTITY: Self = Self { p: Vec3::ZERO };

    /// Wraps a vector (any finite vector is a valid MRP; no canonicalisation).
    #[inline]
    pub const fn new(p: Vec3<T>) -> Self {
        Self { p }
    }

    /// The canonical MRP (`|p| <= 1`) of the unit quaternion `q`: `p = v / (1 + w)` of `q` or
    /// `-q`, whichever has `w >= 0`; within rounding of the half turn (`|w| <= eps`) the tie
    /// rule of the type docs (first non-zero component positive).
    ///
    /// For a non-unit `q` it is the MRP of `q / |q|`; for zero or non-finite `q` it is NaN.
    ///
    /// ```
    /// use versor::{Mrp, Quat, Vec3};
    /// // A half turn about -x from either sign of the quaternion: p = +x.
    /// let a = Mrp::from_quat(Quat::new(-1.0, 0.0, 0.0, 0.0));
    /// let b = Mrp::from_quat(Quat::new(1.0, 0.0, 0.0, 0.0));
    /// assert_eq!(a.p, Vec3::X);
    /// assert_eq!(b.p, Vec3::X);
    /// ```
    #[inline]
    pub fn from_quat(q: Quat<T>) -> Self {
        let q = q.normalize().canonical();
        let p = Self::new(q.vector() * (T::ONE / (T::ONE + q.w)));
        if q.w <= T::EPSILON {
            p.tie()
        } else {
            p
        }
    }

    /// The unit quaternion `(2 p, 1 - |p|^2) / (1 + |p|^2)` (Shuster 1993), for any finite
    /// `p`, canonical or shadow (the result has `w < 0` for `|p| > 1`).
    ///
    /// Vectors so long that `|p|^2` overflows (`|p| > 1e154` in f64) give the quaternion of
    /// their shadow, which is then below the smallest normal number: `(p / |p|^2 * 2, -1)`,
    /// without overflow. Non-finite `p` gives NaN.
    #[inline]
    pub fn to_quat(&self) -> Quat<T> {
        let s = self.p.length_squared();
        if s.is_finite() {
            let k = T::ONE / (T::ONE + s);
            return Quat::from_parts(self.p * (T::TWO * k), (T::ONE - s) * k);
        }
        if !self.p.is_finite() {
            return Quat::new(T::NAN, T::NAN, T::NAN, T::NAN);
        }
        // |p|^2 overflowed: q = (2 p / |p|^2, -1) to far below an ulp of 1.
        let m = self.p.max_abs_element();
        let u = self.p * (T::ONE / m);
        Quat::from_parts(u * (T::TWO / (m * u.length_squared())), -T::ONE)
    }

    /// The canonical MRP of a rotation matrix (through [`RotationMatrix::to_quat`]).
    #[inline]
    pub fn from_rotation_matrix(m: &RotationMatrix<T>) -> Self {
        Self::from_quat(m.to_quat())
    }

    /// The rotation matrix of `p` (through [`to_quat`](Self::to_quat)).
    #[inline]
    pub fn to_rotation_matrix(&self) -> RotationMatrix<T> {
        self.to_quat().to_rotation_matrix_unit()
    }

    /// The shadow parameters `-p / |p|^2`: the same rotation, from the other quaternion sign
    /// (Schaub & Junkins, "Analytical Mechanics of Space Systems", section on MRPs).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for `p = 0` (its shadow is the point at infinity, the full turn),
    /// [`Error::NonFinite`] for non-finite `p`.
    #[inline]
    pub fn shadow(&self) -> Result<Self, Error> {
        if !self.p.is_finite() {
            return Err(Error::NonFinite);
        }
        let n = self.p.length();
        if n == T::ZERO {
            return Err(Error::ZeroNorm);
        }
        // Divide twice by |p| so that neither tiny nor huge vectors overflow.
        let s = (self.p * (-T::ONE / n)) * (T::ONE / n);
        if s.is_finite() {
            Ok(Self::new(s))
        } else {
            Err(Error::ZeroNorm)
        }
    }

    /// The canonical MRP of the same rotation: `p` itself if `|p| < 1`, its shadow if
    /// `|p| > 1`, and at `|p| = 1` the tie rule (first non-zero component positive).
    /// Non-finite `p` gives NaN.
    #[inline]
    pub fn canonical(&self) -> Self {
        Self::from_quat(self.to_quat())
    }

    /// The rotation angle `theta = 4 atan(|p|)`, in `[0, pi]` for canonical parameters (and
    /// up to `2 pi` for shadow ones).
    #[inline]
    pub fn angle(&self) -> T {
        T::from_f64(4.0) * self.p.length().atan2(T::ONE)
    }

    /// The inverse rotation, `-p` (canonical if `p` is, except at the half turn, where `-p`
    /// is the other member of the tie).
    #[inline]
    pub fn inverse(&self) -> Self {
        Self::new(-self.p)
    }

    /// The composition `self * other`: first `other`, then `self`, as for quaternions and
    /// matrices (Hamilton product, active rotations), returned canonical (`|p| <= 1`).
    ///
    /// Shuster (1993) writes the product of passive rotations in the other order,
    /// `p'' = [(1 - |p|^2) p' + (1 - |p'|^2) p - 2 p' x p] / (1 + |p|^2 |p'|^2 - 2 p . p')`.
    /// Substituting `q_i = (2 p_i, 1 - |p_i|^2) / (1 + |p_i|^2)` into the Hamilton product
    /// `q1 q2 = (w1 v2 + w2 v1 + v1 x v2, w1 w2 - v1 . v2)` and `p = v / (1 + w)` gives, with
    /// `s_i = |p_i|^2`, the active form with a plus sign on the cross product:
    ///
    /// ```text
    /// N = (1 - s1) p2 + (1 - s2) p1 + 2 p1 x p2
    /// p = N / D,   D = 1 + s1 s2 - 2 p1 . p2        (= k (1 + w), k = (1 + s1)(1 + s2) / 2)
    /// ```
    ///
    /// `D` vanishes when the product quaternion is `-1`. Its shadow has the denominator
    /// `k (1 - w) = s1 + s2 + 2 p1 . p2 = |p1 + p2|^2`, so versor takes `N / D` when
    /// `D >= |p1 + p2|^2` (`w >= 0`) and `-N / |p1 + p2|^2` otherwise: the larger denominator,
    /// never below `k`, so never zero, and the result is canonical. Within rounding of a half
    /// turn (`|w| = |D - E| / (D + E) <= eps`, `E = |p1 + p2|^2`) the tie rule applies. Inputs
    /// may be canonical or shadow parameters.
    ///
    /// ```
    /// use versor::{Mrp, Quat};
    /// let a = Quat::new(0.1, -0.2, 0.3, 0.9).normalize();
    /// let b = Quat::new(-0.4, 0.1, 0.2, 0.5).normalize();
    /// let p = Mrp::from_quat(a).compose(&Mrp::from_quat(b));
    /// assert!(p.p.max_abs_diff(Mrp::from_quat(a * b).p) < 1e-15);
    /// ```
    #[inline]
    pub fn compose(&self, other: &Self) -> Self {
        let (p1, p2) = (self.p, other.p);
        let (s1, s2) = (p1.length_squared(), p2.length_squared());
        let n = p2 * (T::ONE - s1) + p1 * (T::ONE - s2) + p1.cross(p2) * T::TWO;
        let d = T::ONE + s1 * s2 - T::TWO * p1.dot(p2);
        let e = (p1 + p2).length_squared();
        let p = if d >= e {
            Self::new(n * (T::ONE / d))
        } else {
            Self::new(n * (-T::ONE / e))
        };
        if (d - e).abs() <= T::EPSILON * (d + e) {
            p.tie()
        } else {
            p
        }
    }

    /// At the half turn, the member of the pair `p, -p` whose first non-zero component is
    /// positive.
    #[inline]
    fn tie(self) -> Self {
        let p = self.p;
        let lead = if p.x != T::ZERO {
            p.x
        } else if p.y != T::ZERO {
            p.y
        } else {
            p.z
        };
        if lead < T::ZERO {
            self.inverse()
        } else {
            self
        }
    }

    /// Converts the precision.
    #[inline]
    pub fn cast<U: Real>(self) -> Mrp<U> {
        Mrp::new(self.p.cast())
    }
}

impl<T: Real> Quat<T> {
    /// The canonical modified Rodrigues parameters of this rotation; see [`Mrp::from_quat`].
    #[inline]
    pub fn to_mrp(self) -> Mrp<T> {
        Mrp::from_quat(self)
    }

    /// The unit quaternion of modified Rodrigues parameters; see [`Mrp::to_quat`].
    #[inline]
    pub fn from_mrp(p: Vec3<T>) -> Self {
        Mrp::new(p).to_quat()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::dd::{add, div, mul, neg, Dd};
    use crate::testing::dd_rotation::{max_diff, quat_matrix};
    use crate::testing::rng::Lcg;

    fn random_quat(g: &mut Lcg) -> Quat<f64> {
        Quat::new(g.signed(), g.signed(), g.signed(), g.signed()).normalize()
    }

    /// The double-double MRP of the canonical unit quaternion `q` (`w >= 0`), `v / (1 + w)`,
    /// with `|q| = 1` assumed exact (the input is taken as given).
    fn dd_mrp(q: Quat<f64>) -> [f64; 3] {
        let q = q.canonical();
        let den = add((1.0, 0.0), (q.w, 0.0));
        [q.x, q.y, q.z].map(|c| {
            let r = div((c, 0.0), den);
            r.0 + r.1
        })
    }

    /// The double-double quaternion of `p`: `(2 p, 1 - |p|^2) / (1 + |p|^2)`, as the rotation
    /// matrix it gives.
    fn dd_matrix_of_mrp(p: Vec3<f64>) -> [[f64; 3]; 3] {
        let pd: [Dd; 3] = p.to_array().map(|c| (c, 0.0));
        let s = add(add(mul(pd[0], pd[0]), mul(pd[1], pd[1])), mul(pd[2], pd[2]));
        let one = (1.0, 0.0);
        let v = pd.map(|c| add(c, c));
        quat_matrix([v[0], v[1], v[2], add(one, neg(s))])
    }

    fn mat_rows(q: Quat<f64>) -> [[f64; 3]; 3] {
        q.to_rotation_matrix().as_mat3().to_rows_array()
    }

    #[test]
    fn matches_double_double_both_ways() {
        let mut g = Lcg(16);
        let (mut e_from, mut e_to, mut e32) = (0.0f64, 0.0f64, 0.0f64);
        let pi = core::f64::consts::PI;
        for k in 0..20000 {
            let q = match k % 5 {
                // Near the half turn and near the identity too.
                0 => crate::RotationVector::new(
                    Vec3::new(g.signed(), g.signed(), g.signed()).normalize()
                        * (pi - 1e-9 * g.signed().abs()),
                )
                .to_quat(),
                1 => {
                    crate::RotationVector::new(Vec3::new(g.signed(), g.signed(), g.signed()) * 1e-9)
                        .to_quat()
                }
                _ => random_quat(&mut g),
            };
            let p = Mrp::from_quat(q);
            assert!(p.p.length() <= 1.0 + 1e-15);
            let want = dd_mrp(q);
            e_from = e_from.max(p.p.max_abs_diff(Vec3::from_array(want)));
            // To the rotation: against the matrix of the dd quaternion of p, also for the
            // shadow set.
            for p in [p, p.shadow().unwrap_or(p)] {
                let got = mat_rows(p.to_quat());
                e_to = e_to.max(max_diff(got, dd_matrix_of_mrp(p.p)));
            }
            let p32 = p.cast::<f32>();
            let got = mat_rows(p32.to_quat().cast::<f64>());
            e32 = e32.max(max_diff(got, dd_matrix_of_mrp(p32.p.cast())));
        }
        assert!(e_from <= 4e-16, "from_quat {e_from}");
        assert!(e_to <= 4e-15, "to_quat {e_to}");
        assert!(e32 <= 2e-6, "f32 {e32}");
    }

    #[test]
    fn half_turn_tie_rule_and_shadow() {
        for axis in [
            Vec3::X,
            -Vec3::X,
            Vec3::new(0.0, -0.6, 0.8),
            Vec3::new(0.0, 0.0, -1.0),
        ] {
            let q = Quat::from_parts(axis, 0.0);
            let a = Mrp::from_quat(q);
            let b = Mrp::from_quat(-q);
            assert_eq!(a, b);
            assert!((a.p.length() - 1.0).abs() < 1e-16);
            let lead = [a.p.x, a.p.y, a.p.z]
                .into_iter()
                .find(|c| *c != 0.0)
                .unwrap();
            assert!(lead > 0.0, "{a:?}");
            assert_eq!(a.canonical(), a);
            assert_eq!(a.inverse().canonical(), a);
            // Within rounding of the half turn (w of either sign up to eps): the same rule.
            for w in [6.123233995736766e-17, -1e-16, f64::EPSILON] {
                let c = Mrp::from_quat(Quat::from_parts(axis, w));
                assert!(c.p.max_abs_diff(a.p) <= 2.0 * f64::EPSILON, "{w}: {c:?}");
            }
            let c = Mrp::from_quat(Quat::from_parts(axis, 3.0 * f64::EPSILON));
            assert!(c.p.max_abs_diff(axis) <= 8.0 * f64::EPSILON, "{c:?}");
        }
        // Shadow: same rotation, |p| |shadow| = 1, and undefined at the identity.
        let p = Mrp::new(Vec3::new(0.3, -0.2, 0.5));
        let s = p.shadow().unwrap();
        assert!((p.p.length() * s.p.length() - 1.0).abs() < 1e-15);
        assert!(p.to_quat().eq_rotation(s.to_quat(), 1e-15));
        assert!(s.canonical().p.max_abs_diff(p.p) < 1e-15);
        assert_eq!(Mrp::<f64>::IDENTITY.shadow(), Err(Error::ZeroNorm));
        assert_eq!(
            Mrp::new(Vec3::new(f64::NAN, 0.0, 0.0)).shadow(),
            Err(Error::NonFinite)
        );
        // A huge shadow vector is (almost) the identity, without overflow.
        let q = Mrp::new(Vec3::new(3e200, -4e200, 0.0)).to_quat();
        assert!(q.is_finite() && q.eq_rotation(Quat::IDENTITY, 1e-199));
        // The angle: 4 atan |p|.
        assert!((Mrp::from_quat(Quat::from_rotation_y(2.5)).angle() - 2.5).abs() < 1e-15);
    }

    #[test]
    fn composition_is_the_hamilton_product() {
        let mut g = Lcg(61);
        let mut worst = 0.0f64;
        for k in 0..20000 {
            let a = random_quat(&mut g);
            let mut b = random_quat(&mut g);
            if k % 7 == 0 {
                // Products near -1 and near +1: the case the shadow set exists for.
                b = a.conjugate() * Quat::from_rotation_x(1e-6 * g.signed());
            }
            let (pa, pb) = (Mrp::from_quat(a), Mrp::from_quat(b));
            // Also with shadow inputs.
            let pa = if k % 3 == 0 {
                pa.shadow().unwrap_or(pa)
            } else {
                pa
            };
            let p = pa.compose(&pb);
            assert!(p.p.length() <= 1.0 + 1e-15, "{p:?}");
            let want = Mrp::from_quat(a * b);
            worst = worst.max(max_diff(mat_rows(p.to_quat()), mat_rows(want.to_quat())));
            // The order: compose is "first other, then self".
            if k == 1 {
                let rev = Mrp::from_quat(b * a);
                assert!(p.p.max_abs_diff(rev.p) > 1e-3);
            }
        }
        assert!(worst <= 4e-15, "{worst}");
        // Exactly -1: two half turns about the same axis give the identity, p = 0.
        let h = Mrp::new(Vec3::<f64>::Z);
        assert_eq!(h.compose(&h).p.max_abs_element(), 0.0);
        // An exact half-turn result follows the tie rule.
        let h = Mrp::new(-Vec3::<f64>::Z).compose(&Mrp::IDENTITY);
        assert_eq!(h.p, Vec3::Z);
        // rz(90) rz(90): a half turn up to rounding, the tie rule too.
        let r = Mrp::from_quat(Quat::from_rotation_z(core::f64::consts::FRAC_PI_2));
        let h = r.compose(&r);
        assert!(h.p.max_abs_diff(Vec3::Z) < 1e-15, "{h:?}");
        let r = Mrp::from_quat(Quat::from_rotation_z(-core::f64::consts::FRAC_PI_2));
        let h = r.compose(&r);
        assert!(h.p.max_abs_diff(Vec3::Z) < 1e-15, "{h:?}");
    }

    #[test]
    fn quat_shortcuts() {
        let q = Quat::new(0.1, 0.2, 0.3, -0.9).normalize();
        assert_eq!(q.to_mrp(), Mrp::from_quat(q));
        assert!(Quat::from_mrp(q.to_mrp().p).eq_rotation(q, 1e-15));
        let m = q.to_rotation_matrix();
        assert!(Mrp::from_rotation_matrix(&m).p.max_abs_diff(q.to_mrp().p) < 1e-15);
        assert!(q.to_mrp().to_rotation_matrix().max_abs_diff(&m) < 1e-15);
    }
}
