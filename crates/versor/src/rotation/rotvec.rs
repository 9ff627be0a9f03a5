//! [`RotationVector`]: the exponential map, `r = theta * axis`.

use crate::kernels::trig::{self, Precision};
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
    ///
    /// Evaluated in `f64` for both precisions (an `f32` vector is converted exactly and each
    /// coefficient rounded once; the angle is `f32`'s [`angle`](Self::angle)). For `theta/2 <= pi/2` (the pi-ball and a little beyond) the
    /// sine and cosine are versor's polynomial kernel (`kernels/trig`, about an ulp in `f64`, one
    /// evaluation for both), the library `sin_cos` beyond; in `f64` `1 / theta` is computed
    /// beside them, off the critical path, and multiplied in (one more rounding than a
    /// division); for `f32` results `sin(theta/2) / (theta/2)` comes from the sine polynomial
    /// itself (`1 + z Q(z)`), with no division and no series branch.
    #[inline]
    pub fn to_quat(&self) -> Quat<T> {
        // The angle in the caller's precision, as `angle()` gives it: for f32 the rounded
        // f32 norm, so that the sign of w near a half turn (|r| within f32 rounding of pi)
        // is the one the f32 angle implies, as consistent with f32 arithmetic elsewhere.
        let r = widen(self.r);
        let theta = self.angle().to_f64();
        if theta.is_infinite() && r.is_finite() {
            // |r| beyond the type's range (finite components near MAX): the half angle
            // |r/2| is in range, and (r/2) sin(theta/2) / (theta/2) is the vector part.
            let half = r * 0.5;
            let h = half.length();
            let (s, c) = h.sin_cos();
            return quat_from_exp_factors::<T>(half, s / h, c);
        }
        let (k, c) = exp_factors::<T>(theta, AngleRange::Any);
        quat_from_exp_factors::<T>(r, k, c)
    }

    /// The logarithm of a unit quaternion: the rotation vector with `|r| <= pi`.
    ///
    /// With the canonical `q` (`w >= 0`), `theta = 2 atan2(|z|, w)` and `r = z theta / |z|`.
    /// The `atan2` form is accurate near pi, where `2 acos(w)` and `asin` forms lose digits.
    /// When `u = |z| / w = tan(theta / 2)` is below the `f64`
    /// [`series_threshold`](Self::series_threshold), `r = z (2 / w)(1 - u^2 / 3)` (the series
    /// of `atan(u) / u`, truncation error below `eps / 5`). Both forms are invariant under
    /// scaling `q`, so a non-unit `q` needs no normalisation: the result is that of `q / |q|`.
    /// A zero or non-finite `q` gives a NaN vector (normalise with [`Quat::try_normalize`] to
    /// get an error instead).
    ///
    /// Evaluated in `f64` for both precisions (each `f32` component rounded once at the end).
    /// The canonical sign is applied to the factor (`r = z k sign(w)` with `k` computed from
    /// `|w|`), without a branch; only `w = 0` (a half turn, where the canonical form looks at
    /// the other components) takes a separate path. The `atan2` is versor's kernel
    /// (`kernels/trig`: about an ulp in `f64`, worst measured 1.34 ulp), and `1 / |z|` is computed
    /// beside it, off the critical path (one more rounding than a division).
    #[inline]
    pub fn from_quat(q: Quat<T>) -> Self {
        let (v, w) = (
            Vec3::new(q.x.to_f64(), q.y.to_f64(), q.z.to_f64()),
            q.w.to_f64(),
        );
        if w == 0.0 {
            return Self::from_half_turn(q);
        }
        let s2 = v.length_squared();
        let aw = w.abs();
        let precision = Precision::for_epsilon(T::EPSILON.to_f64());
        // s = |z|, and squares of s and |w| in the same ratio for the atan2 kernel's interval
        // choice (neither underflowing where the ratio matters).
        let (s, s2, w2) =
            if precision == Precision::F32 || (f64::MIN_POSITIVE..=f64::MAX).contains(&s2) {
                (s2.sqrt(), s2, aw * aw)
            } else {
                let s = v.length();
                let sc = 1.0 / s.max(aw);
                (s, (s * sc) * (s * sc), (aw * sc) * (aw * sc))
            };
        if !(s.is_finite() && aw.is_finite()) {
            return Self::new(Vec3::splat(T::NAN));
        }
        let inv = 2.0 / s;
        let k = if s < RotationVector::<f64>::series_threshold() * aw {
            let u = s / aw;
            2.0 / aw * (1.0 - u * u / 3.0)
        } else {
            trig::atan2_of_roots(s, aw, s2, w2, precision) * inv
        };
        let r = v * k.copysign(w);
        Self::new(Vec3::new(
            T::from_f64(r.x),
            T::from_f64(r.y),
            T::from_f64(r.z),
        ))
    }

    /// [`from_quat`](Self::from_quat) for `w = +-0` (a half turn, or a zero `q`): the
    /// canonical sign follows the first non-zero component, and `theta = pi`.
    #[cold]
    #[inline(never)]
    fn from_half_turn(q: Quat<T>) -> Self {
        let q = q.canonical();
        let v = q.vector();
        let s = v.length();
        if !s.is_finite() {
            return Self::new(Vec3::splat(T::NAN));
        }
        // Zero by zero (a zero q) gives NaN here.
        Self::new(v * (T::TWO * s.atan2(q.w) / s))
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

/// What [`exp_factors`] may assume of the angle.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum AngleRange {
    /// Any angle, NaN included: the kernels test the range and fall back to the library
    /// functions beyond it.
    Any,
    /// [`in_exp_kernel_range`] holds (the caller has tested it or redoes the other angles):
    /// the polynomials alone.
    InKernelRange,
}

/// Whether [`exp_factors`] at `theta` is its polynomial path, `theta/2` within the sine and
/// cosine kernels' range (false for NaN): there `AngleRange::InKernelRange` gives the same
/// bits as `AngleRange::Any`.
#[inline(always)]
pub(crate) fn in_exp_kernel_range(theta: f64) -> bool {
    trig::in_sin_range(0.5 * theta)
}

/// The factors of the exponential map in `f64`, `(k, c) = (sin(theta/2) / theta, cos(theta/2))`
/// for the angle `theta = |r|` (non-negative or NaN), to the precision of `T`, as
/// [`RotationVector::to_quat`] documents them: for `f64` the sine and cosine kernel and `1 /
/// theta` beside it (or the series `1/2 - theta^2 / 48` below the
/// [`series_threshold`](RotationVector::series_threshold)), for `f32` half the `sin(x) / x`
/// of the short polynomial. `range` says whether the range test and fallback are needed.
#[inline(always)]
pub(crate) fn exp_factors<T: Real>(theta: f64, range: AngleRange) -> (f64, f64) {
    let precision = Precision::for_epsilon(T::EPSILON.to_f64());
    let x = 0.5 * theta;
    if precision == Precision::F32 {
        // sin(theta/2) / theta straight from the polynomial, no division, no series.
        let (sinc, c) = match range {
            AngleRange::Any => trig::sinc_cos_for_f32(x),
            AngleRange::InKernelRange => trig::sinc_cos_for_f32_in_range(x),
        };
        (0.5 * sinc, c)
    } else {
        let (s, c) = match range {
            AngleRange::Any => trig::sin_cos(x, precision),
            AngleRange::InKernelRange => trig::sin_cos_in_range(x, precision),
        };
        let inv = 1.0 / theta;
        let k = if theta < RotationVector::<f64>::series_threshold() {
            0.5 - theta * theta / 48.0
        } else {
            s * inv
        };
        (k, c)
    }
}

/// `r` in `f64` (exact).
#[inline(always)]
pub(crate) fn widen<T: Real>(r: Vec3<T>) -> Vec3<f64> {
    Vec3::new(r.x.to_f64(), r.y.to_f64(), r.z.to_f64())
}

/// The unit quaternion `(r k, c)` in `T` from the [`widen`]ed rotation vector `r` and the
/// [`exp_factors`] `(k, c)` of its angle: the products in `f64`, each coefficient rounded once.
#[inline(always)]
pub(crate) fn quat_from_exp_factors<T: Real>(r: Vec3<f64>, k: f64, c: f64) -> Quat<T> {
    let v = r * k;
    Quat::new(
        T::from_f64(v.x),
        T::from_f64(v.y),
        T::from_f64(v.z),
        T::from_f64(c),
    )
}

/// The angle `|r|` as [`RotationVector::angle`] computes it when the sum of squares is finite
/// and normal (its plain square root, in `T`, widened), NaN otherwise (where `angle` rescales
/// or the input is not finite): the branch-free part of the norm, for batches that redo
/// the NaN rows.
#[inline(always)]
pub(crate) fn plain_angle<T: Real>(r: Vec3<T>) -> f64 {
    let s = crate::scalar::sum_of_squares(r.to_array());
    if crate::scalar::is_normal_sum_of_squares(s) {
        s.sqrt().to_f64()
    } else {
        f64::NAN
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

    use crate::testing::rng::Lcg;

    #[test]
    fn kernels_match_the_library_formulas() {
        // exp and log against the textbook formulas with the library functions (f64), for
        // angles across the pi-ball and beyond it (the library fallback), and w of both signs.
        let mut g = Lcg(5);
        let (mut e64, mut l64, mut e32, mut l32) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for k in 0..20000 {
            let scale = if k % 4 == 0 { 6.0 } else { 1.8 };
            let r = Vec3::new(g.signed(), g.signed(), g.signed()) * scale;
            let theta = r.length();
            let (s, c) = (theta / 2.0).sin_cos();
            let want = Quat::from_parts(r * (s / theta), c);
            let got = RotationVector::new(r).to_quat();
            e64 = e64.max(got.max_abs_diff(want) / f64::EPSILON);
            let q = Quat::new(g.signed(), g.signed(), g.signed(), g.signed());
            let qc = q.canonical();
            let v = qc.vector();
            let want = v * (2.0 * v.length().atan2(qc.w) / v.length());
            let got = RotationVector::from_quat(q).r;
            l64 = l64.max((got - want).max_abs_element() / f64::EPSILON);
            // f32: the f64 formulas of the f32 inputs, rounded once.
            let r32 = Vec3::new(r.x as f32, r.y as f32, r.z as f32);
            let rw = Vec3::new(r32.x as f64, r32.y as f64, r32.z as f64);
            let th = r32.length() as f64; // exp uses the f32 angle
            let (s, c) = (th / 2.0).sin_cos();
            let want = Quat::from_parts(rw * (s / th), c);
            let got = RotationVector::new(r32).to_quat();
            let got = Quat::new(got.x as f64, got.y as f64, got.z as f64, got.w as f64);
            e32 = e32.max(got.max_abs_diff(want) / f32::EPSILON as f64);
            let q32 = Quat::new(q.x as f32, q.y as f32, q.z as f32, q.w as f32);
            let qw = Quat::new(q32.x as f64, q32.y as f64, q32.z as f64, q32.w as f64);
            let qc = qw.canonical();
            let v = qc.vector();
            let want = v * (2.0 * v.length().atan2(qc.w) / v.length());
            let got = RotationVector::from_quat(q32).r;
            let got = Vec3::new(got.x as f64, got.y as f64, got.z as f64);
            l32 = l32.max((got - want).max_abs_element() / f32::EPSILON as f64);
        }
        // Measured: exp 1 and log 4 eps in f64 (both sides round; log's components reach pi,
        // whose ulp is 2 eps), exp 0.25 and log 1.0 eps in f32 (half an f32 ulp, for
        // components below 2 and below 4).
        std::println!("f64 exp {e64} log {l64} eps; f32 exp {e32} log {l32} eps");
        assert!(e64 <= 2.0 && l64 <= 5.0, "f64 exp {e64} log {l64} eps");
        assert!(e32 <= 0.3 && l32 <= 1.05, "f32 exp {e32} log {l32} eps");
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

    /// Found by the `constructors` fuzzer: a finite vector longer than the type's range
    /// (`f64` components 1.5e308, `f32` components 3e38) had an infinite angle, and
    /// `to_quat` (so `Quat::exp`) returned NaN.
    #[test]
    fn regression_fuzz_to_quat_of_a_vector_longer_than_max() {
        let r = RotationVector::new(Vec3::new(1.5e308f64, 1.5e308, 1.5e308));
        assert!(r.angle().is_infinite());
        let q = r.to_quat();
        // The angle sqrt(3) 1.5e308 about (1, 1, 1)/sqrt(3): the half angle is in range, and
        // the platform's sin_cos reduces it exactly.
        let h = (r.r * 0.5).length();
        let (s, c) = h.sin_cos();
        let want = Quat::from_parts(Vec3::new(1.0, 1.0, 1.0).normalize() * s, c);
        assert!(q.max_abs_diff(want) < 1e-15, "{q:?} {want:?}");
        assert!((q.length() - 1.0).abs() < 1e-15);

        let r = RotationVector::new(Vec3::new(3e38f32, 3e38, -3e38));
        let q = r.to_quat();
        assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-6, "{q:?}");
        assert!(Quat::exp(r.r).is_finite());
    }
}
