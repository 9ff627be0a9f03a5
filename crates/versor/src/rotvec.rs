//! [`RotationVector`]: the exponential map, `r = theta * axis`.

use crate::{Mat3, Quat, Real, RotationMatrix, Vec3};

/// A rotation vector (exponential coordinates, angular displacement vector): the rotation by
/// `theta = |r|` radians about the axis `r / |r|`.
///
/// Every 3-vector is a valid rotation vector. The rotations fill the ball `|r| <= pi`; vectors
/// outside it repeat them (`r` and `r (1 - 2 pi / |r|)` are the same rotation), and on the
/// shells `|r| = 2 pi k` the whole shell is the identity: near there the map from `r` to the
/// rotation is singular. [`canonical`](Self::canonical) moves any `r` into the pi-ball (Grassia
/// 1998); [`closest_to`](Self::closest_to) picks, among the equivalent vectors, the one nearest
/// a previous value, for continuous sequences.
///
/// ```
/// use versor::{RotationVector, Vec3};
/// let r = RotationVector::new(Vec3::new(0.0, 0.0, core::f64::consts::FRAC_PI_2));
/// assert!(r.to_quat().rotate(Vec3::X).max_abs_diff(Vec3::Y) < 1e-15);
/// assert!(r.to_matrix_rodrigues().max_abs_diff(r.to_rotation_matrix().as_mat3()) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RotationVector<T> {
    /// The vector `r = theta * axis`.
    pub r: Vec3<T>,
}

impl<T: Real> RotationVector<T> {
    /// The identity, `r = 0`.
    pub const IDENTITY: Self = Self { r: Vec3::ZERO };

    /// Wraps a vector.
    #[inline]
    pub const fn new(r: Vec3<T>) -> Self {
        Self { r }
    }

    /// The rotation vector `axis * angle` (the axis is normalised first).
    ///
    /// # Errors
    /// As [`AxisAngle::new`](crate::AxisAngle::new): a zero axis with a non-zero angle, or
    /// non-finite input.
    #[inline]
    pub fn from_axis_angle(axis: Vec3<T>, angle: T) -> Result<Self, crate::Error> {
        let a = crate::AxisAngle::new(axis, angle)?;
        Ok(Self::new(a.axis() * a.angle()))
    }

    /// The angle `theta = |r|` (not reduced to [0, pi]).
    #[inline]
    pub fn angle(&self) -> T {
        self.r.length()
    }

    /// Below this angle, the `sin(theta/2) / theta` and `theta / sin(theta/2)` factors use their
    /// Taylor series: `eps^(1/4)`, about `1.2e-4` in f64 and `1.9e-2` in f32.
    ///
    /// The series are truncated after the `theta^2` term, so the truncation error is
    /// `theta^4 / 1920` relative, below `eps / 1900` at the threshold. Above it the closed
    /// forms are used; both sides are accurate to about an ulp. (The series exists so that
    /// `r` so small that `|r|^2` underflows still maps correctly: `theta = 0` with `r != 0`.)
    #[inline]
    pub fn series_threshold() -> T {
        T::EPSILON.sqrt().sqrt()
    }

    /// The exponential map to a unit quaternion: `(r sin(theta/2) / theta, cos(theta/2))`.
    ///
    /// This is the lecture's `(r̂ sin(theta/2), cos(theta/2))` with `r̂ = r / theta`. For
    /// `theta` below [`series_threshold`](Self::series_threshold),
    /// `sin(theta/2) / theta = 1/2 - theta^2 / 48`. The result is not made canonical: for
    /// `pi < theta < 3 pi` it has `w < 0`, which keeps sequences of rotation vectors continuous
    /// in quaternion space. Each coefficient is within about an ulp of exact.
    pub fn to_quat(&self) -> Quat<T> {
        let theta = self.angle();
        let half = theta * T::HALF;
        let (s, c) = half.sin_cos();
        let k = if theta < Self::series_threshold() {
            T::HALF - theta * theta / T::from_f64(48.0)
        } else {
            s / theta
        };
        Quat::from_parts(self.r * k, c)
    }

    /// The logarithm of a unit quaternion: the rotation vector with `|r| <= pi`.
    ///
    /// With the canonical `q` (`w >= 0`), `theta = 2 atan2(|z|, w)` and `r = z theta / |z|`.
    /// The `atan2` form is accurate near pi, where `2 acos(w)` and `asin` forms lose digits.
    /// When `u = |z| / w = tan(theta / 2)` is below [`series_threshold`](Self::series_threshold),
    /// `r = z (2 / w)(1 - u^2 / 3)` (the series of `atan(u) / u`, truncation error below
    /// `eps / 5`). Both forms are invariant under scaling `q`, so a non-unit `q` needs no
    /// normalisation: the result is that of `q / |q|`. A zero or non-finite `q` gives a NaN
    /// vector (normalise with [`Quat::try_normalize`] to get an error instead).
    pub fn from_quat(q: Quat<T>) -> Self {
        let q = q.canonical();
        let v = q.vector();
        let (s, w) = (v.length(), q.w);
        if !(s.is_finite() && w.is_finite()) {
            return Self::new(Vec3::splat(T::NAN));
        }
        let k = if s < Self::series_threshold() * w {
            let u = s / w;
            T::TWO / w * (T::ONE - u * u / T::from_f64(3.0))
        } else {
            // Zero by zero (a zero q) gives NaN here.
            T::TWO * s.atan2(w) / s
        };
        Self::new(v * k)
    }

    /// The rotation matrix, through [`to_quat`](Self::to_quat) (each element within a few ulps).
    #[inline]
    pub fn to_rotation_matrix(&self) -> RotationMatrix<T> {
        self.to_quat().to_rotation_matrix()
    }

    /// The rotation vector of a matrix, `|r| <= pi` (through Shepperd's quaternion, so accurate
    /// at half turns too).
    #[inline]
    pub fn from_rotation_matrix(m: &RotationMatrix<T>) -> Self {
        Self::from_quat(m.to_quat())
    }

    /// The lecture's Rodrigues matrix `r̂ r̂^T + sin(theta) [r̂]x - cos(theta) [r̂]x^2`.
    ///
    /// Equal to `cos(theta) I + sin(theta) [r̂]x + (1 - cos(theta)) r̂ r̂^T`. Accurate to a few
    /// ulps in every element (absolute); at `theta = 0` it returns the identity. Kept in the
    /// lecture's form for teaching and as an independent check of
    /// [`to_rotation_matrix`](Self::to_rotation_matrix).
    pub fn to_matrix_rodrigues(&self) -> Mat3<T> {
        let theta = self.angle();
        let Ok(n) = self.r.try_normalize() else {
            return Mat3::IDENTITY;
        };
        let (s, c) = theta.sin_cos();
        let k = Mat3::skew(n);
        Mat3::outer(n, n) + k * s - (k * k) * c
    }

    /// The lecture's Rodrigues formula applied to a vector:
    /// `x' = r̂ (r̂ . x) + sin(theta) (r̂ x x) - cos(theta) (r̂ x (r̂ x x))`.
    ///
    /// At `theta = 0` it returns `x`.
    pub fn rotate_rodrigues(&self, x: Vec3<T>) -> Vec3<T> {
        let theta = self.angle();
        let Ok(n) = self.r.try_normalize() else {
            return x;
        };
        let (s, c) = theta.sin_cos();
        let nx = n.cross(x);
        n * n.dot(x) + nx * s - n.cross(nx) * c
    }

    /// The equivalent rotation vector inside the pi-ball, `|r| <= pi`.
    ///
    /// Grassia 1998, "Practical parameterization of rotations using the exponential map"
    /// (J. Graphics Tools 3(3)), section 4.2: when `|r| > pi`, replace `r` by
    /// `r (1 - 2 pi / |r|)`, repeated for larger multiples; here done in one step as
    /// `r̂ wrap(theta)` with `wrap` into [-pi, pi]. This keeps values away from the singular
    /// shells at `2 pi k`. Vectors with `|r| <= pi` are returned unchanged.
    pub fn canonical(&self) -> Self {
        let theta = self.angle();
        if theta <= T::PI {
            return *self;
        }
        let wrapped = theta.wrap_angle();
        Self::new(self.r * (wrapped / theta))
    }

    /// Among the rotation vectors equivalent to `self` (`r̂ (theta + 2 pi k)` for integer `k`),
    /// the one nearest `prev`.
    ///
    /// The distance `|r̂ (theta + 2 pi k) - prev|` is smallest for
    /// `k = round((r̂ . prev - theta) / 2 pi)`. Use it to make a sequence of rotation vectors
    /// continuous (for curves and filters); see [`make_continuous`](Self::make_continuous).
    /// For the identity (`r = 0`) the candidates are `prev`'s direction times `2 pi k`.
    pub fn closest_to(&self, prev: &Self) -> Self {
        let theta = self.angle();
        let (n, theta) = match self.r.try_normalize() {
            Ok(n) => (n, theta),
            Err(_) => match prev.r.try_normalize() {
                Ok(n) => (n, T::ZERO),
                Err(_) => return *self,
            },
        };
        let k = ((n.dot(prev.r) - theta) / T::TAU).round();
        Self::new(n * (theta + T::TAU * k))
    }

    /// Rewrites a sequence in place so each vector is the equivalent one nearest its
    /// predecessor ([`closest_to`](Self::closest_to)); the first is left as it is.
    pub fn make_continuous(seq: &mut [Self]) {
        for i in 1..seq.len() {
            seq[i] = seq[i].closest_to(&seq[i - 1]);
        }
    }

    /// Linear interpolation in exponential coordinates: `r(t) = r0 + t (r1' - r0)`, where
    /// `r1'` is the rotation vector of `other` nearest `self` ([`closest_to`](Self::closest_to)).
    ///
    /// This is *not* the geodesic (slerp is): unless both rotations share an axis, the path
    /// bends and the angular speed varies. It is shown beside slerp to let users see the
    /// difference; it is exact at `t = 0` and `t = 1`.
    #[inline]
    pub fn lerp(&self, other: &Self, t: T) -> Self {
        let b = other.closest_to(self);
        if t == T::ONE {
            return b;
        }
        Self::new(self.r + (b.r - self.r) * t)
    }

    /// Whether every coordinate is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.r.is_finite()
    }
}

impl<T: Real> Quat<T> {
    /// The rotation vector (logarithm) of this rotation, `|r| <= pi`; see
    /// [`RotationVector::from_quat`].
    #[inline]
    pub fn to_rotation_vector(self) -> RotationVector<T> {
        RotationVector::from_quat(self)
    }

    /// The exponential map of a rotation vector; see [`RotationVector::to_quat`].
    #[inline]
    pub fn from_rotation_vector(r: Vec3<T>) -> Self {
        RotationVector::new(r).to_quat()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_threshold_both_sides() {
        let t = RotationVector::<f64>::series_threshold();
        for theta in [t * 0.999, t * 1.001, 1e-300, 1e-160] {
            let r = RotationVector::new(Vec3::new(theta, 0.0, 0.0));
            let q = r.to_quat();
            let exact_s = (theta / 2.0).sin();
            assert!(
                (q.x - exact_s).abs() <= exact_s * 2.0 * f64::EPSILON,
                "{theta} {q:?}"
            );
            let back = RotationVector::from_quat(q);
            assert!(
                (back.r.x - theta).abs() <= theta * 4.0 * f64::EPSILON,
                "{theta} {back:?}"
            );
        }
    }

    #[test]
    fn log_needs_no_unit_input() {
        let axis = Vec3::new(0.36, -0.48, 0.8f64);
        let nan = |r: RotationVector<f64>| r.r.x.is_nan() && r.r.y.is_nan() && r.r.z.is_nan();
        for theta in [
            0.0,
            1e-300,
            1e-8,
            1e-4,
            0.5,
            3.0,
            core::f64::consts::PI - 1e-7,
        ] {
            let q = Quat::from_axis_angle(axis, theta).unwrap();
            let want = RotationVector::from_quat(q).r;
            assert!(
                (want - axis * theta).max_abs_element() <= 4.0 * f64::EPSILON * theta.max(1e-300)
            );
            // Scaled copies, the negated one, and scales near the ends of the range.
            for k in [1e-150, 0.5, 3.0, -2.0, 1e150] {
                if theta * k.abs() < 1e-280 {
                    continue; // the scaled vector part underflows: the input lost the rotation
                }
                let got = RotationVector::from_quat(q * k).r;
                assert!(
                    (got - want).max_abs_element() <= 4.0 * f64::EPSILON * theta.max(1e-300),
                    "{theta} {k} {got:?} {want:?}"
                );
            }
        }
        // A half turn: w = 0, the sign of z follows the canonical tie rule.
        let h = RotationVector::from_quat(Quat::new(0.0, -3.0, 4.0, 0.0)).r;
        let pi = core::f64::consts::PI;
        assert!((h - Vec3::new(0.0, 0.6 * pi, -0.8 * pi)).max_abs_element() < 8.0 * f64::EPSILON);
        assert!(nan(RotationVector::from_quat(Quat::new(
            0.0, 0.0, 0.0, 0.0
        ))));
        assert!(nan(RotationVector::from_quat(Quat::new(
            0.0,
            0.0,
            0.0,
            f64::INFINITY
        ))));
        assert!(nan(RotationVector::from_quat(Quat::new(
            f64::INFINITY,
            0.0,
            0.0,
            1.0
        ))));
        assert!(nan(RotationVector::from_quat(Quat::new(
            f64::NAN,
            0.0,
            0.0,
            1.0
        ))));
    }

    #[test]
    fn canonical_and_closest() {
        let pi = core::f64::consts::PI;
        let r = RotationVector::new(Vec3::new(0.0, 1.5 * pi, 0.0));
        let c = r.canonical();
        assert!(c.r.max_abs_diff(Vec3::new(0.0, -0.5 * pi, 0.0)) < 1e-15);
        let back = c.closest_to(&RotationVector::new(Vec3::new(0.0, 4.0, 0.0)));
        assert!(back.r.max_abs_diff(r.r) < 1e-15);
        let id = RotationVector::<f64>::IDENTITY
            .closest_to(&RotationVector::new(Vec3::new(6.0, 0.0, 0.0)));
        assert!(id.r.max_abs_diff(Vec3::new(2.0 * pi, 0.0, 0.0)) < 1e-15);
    }
}
