//! The Lie group SO(3): hat and vee, the exponential and logarithm, plus and minus, the adjoint,
//! the left and right Jacobians and their inverses, the derivative of the Rodrigues map, and the
//! Jacobians of compose, inverse, act, plus and minus.
//!
//! # Conventions
//!
//! Everything follows Sola, Deray & Atchuthan 2018, "A micro Lie theory for state estimation in
//! robotics", arXiv:1812.01537. Equation numbers are those of its version 4 (arXiv:1812.01537v4,
//! the version the manif library cross-references); the formulas are the same in later
//! versions.
//!
//! - The tangent vector `theta` (a rotation vector: axis times angle, radians) lives in R^3;
//!   `hat(theta) = [theta]x` is the skew matrix, `vee` its inverse (eq. 10).
//! - `Exp(theta)` is the rotation by `|theta|` about `theta / |theta|` (eqs. 23 and 132);
//!   `Log(R)` is its inverse with `|Log(R)| <= pi` (eqs. 24 and 133).
//! - **Right (local) plus and minus**: `R (+) theta = R Exp(theta)` (eq. 25) and
//!   `Q (-) R = Log(R^-1 Q)` (eq. 26), so perturbations are expressed in the body (local) frame.
//! - **Jacobians are right Jacobians** (eq. 41): the derivative of `f(R)` is the linear map `J`
//!   with `f(R (+) d) = f(R) (+) (J d + O(|d|^2))`; for vector-valued inputs and outputs the
//!   plus is ordinary addition. This is manif's and Sola's convention.
//!
//! # The series branches
//!
//! The Jacobians are built from three functions of `|theta|` with removable singularities at 0;
//! their series, thresholds (`eps^(1/4)` and 1 radian) and error bounds are documented on
//! `RotationVector::jacobian_series_threshold`, and tested on both sides of each threshold.

use crate::kernels::trig::poly::horner;
use crate::{Mat3, Quat, Real, RotationMatrix, RotationVector, Vec3};

/// Taylor coefficients of `c(theta) = (theta - sin theta) / theta^3` in `theta^2`:
/// `(-1)^k / (2k + 3)!` for k = 0..7.
const C_SERIES: [f64; 8] = [
    1.0 / 6.0,
    -1.0 / 120.0,
    1.0 / 5040.0,
    -1.0 / 362_880.0,
    1.0 / 39_916_800.0,
    -1.0 / 6_227_020_800.0,
    1.0 / 1_307_674_368_000.0,
    -1.0 / 355_687_428_096_000.0,
];

/// Taylor coefficients of `d(theta) = (1 - (theta/2) cot(theta/2)) / theta^2` in `theta^2`:
/// `|B_2n| / (2n)!` for n = 1..10 (`B_2n` the Bernoulli numbers).
const D_SERIES: [f64; 10] = [
    1.0 / 12.0,
    1.0 / 720.0,
    1.0 / 30_240.0,
    1.0 / 1_209_600.0,
    1.0 / 47_900_160.0,
    691.0 / 1_307_674_368_000.0,
    1.0 / 74_724_249_600.0,
    3617.0 / 10_670_622_842_880_000.0,
    43867.0 / 5_109_094_217_170_944_000.0,
    174_611.0 / 802_857_662_698_291_200_000.0,
];

/// `sum_k coeffs[k] x^k` by Horner's rule ([`horner`]), the coefficients rounded to `T`.
#[inline]
fn poly<T: Real, const N: usize>(x: T, coeffs: &[f64; N]) -> T {
    horner(x, coeffs.map(T::from_f64))
}

/// `sin(theta/2) / theta`, with the series `1/2 - theta^2/48` below `eps^(1/4)`.
#[inline]
fn half_sinc<T: Real>(theta: T) -> T {
    if theta < RotationVector::<T>::series_threshold() {
        T::HALF - theta * theta / T::from_f64(48.0)
    } else {
        (theta * T::HALF).sin() / theta
    }
}

/// `b(theta) = (1 - cos theta) / theta^2 = 2 (sin(theta/2) / theta)^2`.
#[inline]
pub(crate) fn coeff_b<T: Real>(theta: T) -> T {
    let s = half_sinc(theta);
    T::TWO * s * s
}

/// `c(theta) = (theta - sin theta) / theta^3`.
#[inline]
pub(crate) fn coeff_c<T: Real>(theta: T) -> T {
    if theta < RotationVector::<T>::jacobian_series_threshold() {
        poly(theta * theta, &C_SERIES)
    } else {
        (theta - theta.sin()) / (theta * theta * theta)
    }
}

/// `d(theta) = 1/theta^2 - (1 + cos theta) / (2 theta sin theta)`.
#[inline]
pub(crate) fn coeff_d<T: Real>(theta: T) -> T {
    if theta < RotationVector::<T>::jacobian_series_threshold() {
        poly(theta * theta, &D_SERIES)
    } else {
        let (s, c) = (theta * T::HALF).sin_cos();
        T::ONE / (theta * theta) - c / (T::TWO * theta * s)
    }
}

/// `[v]x [v]x = v v^T - |v|^2 I`, exactly symmetric.
#[inline]
fn skew_squared<T: Real>(v: Vec3<T>) -> Mat3<T> {
    let k = Mat3::skew(v);
    k * k
}

impl<T: Real> RotationVector<T> {
    /// Below this angle (1 radian, in both precisions) the Jacobians use Taylor series for two
    /// of their coefficients.
    ///
    /// The SO(3) Jacobians ([`right_jacobian`](Self::right_jacobian) and the others) are built
    /// from three functions of `t = |theta|`, each with a removable singularity at 0:
    ///
    /// - `b(t) = (1 - cos t) / t^2`, computed as `2 (sin(t/2) / t)^2`, without cancellation;
    ///   only `sin(t/2) / t` needs a series, `1/2 - t^2/48`, below
    ///   [`series_threshold`](Self::series_threshold) (`eps^(1/4)`: 1.2e-4 in f64, 1.9e-2 in
    ///   f32), the branch of [`to_quat`](Self::to_quat) (truncation `t^4 / 1920` relative).
    /// - `c(t) = (t - sin t) / t^3`: the closed form loses `6 eps / t^2` relative to
    ///   cancellation, so below this threshold the series `sum_k (-1)^k t^(2k) / (2k + 3)!` is
    ///   used up to `t^14` (truncation about `5e-17` relative at 1 rad); above it the closed
    ///   form is within about `6 eps`.
    /// - `d(t) = 1/t^2 - (1 + cos t) / (2 t sin t) = (1 - (t/2) cot(t/2)) / t^2`: the closed
    ///   form loses `12 eps / t^2`, so below this threshold the series
    ///   `sum_n |B_2n| t^(2n - 2) / (2n)!` (Bernoulli numbers) is used up to `t^18`
    ///   (truncation below `7e-17` relative at 1 rad); above it the closed form is within
    ///   `12 eps`.
    ///
    /// So every Jacobian element is accurate to a few ulps for every angle: 0 (where the
    /// Jacobians are exactly `I`), angles so small that `t^2` underflows, the threshold itself
    /// and half turns. The same threshold switches
    /// [`rotation_matrix_derivatives`](Self::rotation_matrix_derivatives) between its two
    /// forms.
    #[inline]
    pub fn jacobian_series_threshold() -> T {
        T::ONE
    }

    /// The hat operator of so(3) (Sola et al. eq. 10): the skew matrix `[theta]x`, with
    /// `[theta]x v = theta x v`. The same as [`Mat3::skew`].
    #[inline]
    pub fn hat(&self) -> Mat3<T> {
        Mat3::skew(self.r)
    }

    /// The vee operator (inverse of [`hat`](Self::hat), Sola et al. eq. 10): the vector of a
    /// skew matrix. For a matrix that is not exactly skew it returns the vector of its skew part
    /// `(m - m^T) / 2`: `((m21 - m12) / 2, (m02 - m20) / 2, (m10 - m01) / 2)`.
    #[inline]
    pub fn vee(m: &Mat3<T>) -> Self {
        let h = T::HALF;
        Self::new(Vec3::new(
            (m.get(2, 1) - m.get(1, 2)) * h,
            (m.get(0, 2) - m.get(2, 0)) * h,
            (m.get(1, 0) - m.get(0, 1)) * h,
        ))
    }

    /// The right Jacobian of SO(3) (Sola et al. eq. 143):
    ///
    /// ```text
    /// Jr(theta) = I - (1 - cos t) / t^2 [theta]x + (t - sin t) / t^3 [theta]x^2,   t = |theta|
    /// ```
    ///
    /// the derivative of `Exp` with a right (local) perturbation:
    /// `Exp(theta + d) = Exp(theta) Exp(Jr(theta) d + O(|d|^2))`. `Jr(0) = I`. Accurate to a
    /// few ulps for every `theta` (see the module's series branches: `eps^(1/4)` for the first
    /// coefficient, 1 radian for the second: see
    /// [`jacobian_series_threshold`](Self::jacobian_series_threshold)).
    /// `Jr(-theta) = Jl(theta) = Jr(theta)^T`.
    ///
    /// Convention (Sola et al. 2018, arXiv:1812.01537v4, eq. 41, as everywhere in versor):
    /// right Jacobians, local perturbations, `R (+) theta = R Exp(theta)` and
    /// `Q (-) R = Log(R^-1 Q)`.
    ///
    /// ```
    /// use versor::{Quat, RotationVector, Vec3};
    /// let t = RotationVector::new(Vec3::new(0.3, -0.2, 1.1));
    /// let d = Vec3::new(1e-7, 2e-7, -1e-7);
    /// let lhs = Quat::exp(t.r + d);
    /// let rhs = Quat::exp(t.r) * Quat::exp(t.right_jacobian() * d);
    /// assert!(lhs.eq_rotation(rhs, 1e-13));
    /// ```
    pub fn right_jacobian(&self) -> Mat3<T> {
        let theta = self.angle();
        Mat3::IDENTITY - self.hat() * coeff_b(theta) + skew_squared(self.r) * coeff_c(theta)
    }

    /// The left Jacobian of SO(3) (Sola et al. eq. 145):
    ///
    /// ```text
    /// Jl(theta) = I + (1 - cos t) / t^2 [theta]x + (t - sin t) / t^3 [theta]x^2
    /// ```
    ///
    /// the derivative of `Exp` with a left (global) perturbation:
    /// `Exp(theta + d) = Exp(Jl(theta) d) Exp(theta)`, to first order. It is also the `V` matrix
    /// of the SE(3) exponential (eq. 174). Precision and series as
    /// [`right_jacobian`](Self::right_jacobian).
    pub fn left_jacobian(&self) -> Mat3<T> {
        let theta = self.angle();
        Mat3::IDENTITY + self.hat() * coeff_b(theta) + skew_squared(self.r) * coeff_c(theta)
    }

    /// The inverse of the right Jacobian (Sola et al. eq. 144):
    ///
    /// ```text
    /// Jr^-1(theta) = I + [theta]x / 2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [theta]x^2
    /// ```
    ///
    /// the derivative of `Log` with a right perturbation: `Log(R Exp(d)) = Log(R) + Jr^-1 d`, to
    /// first order, with `theta = Log(R)`. Series below 1 radian
    /// ([`jacobian_series_threshold`](Self::jacobian_series_threshold)). The inverse does
    /// not exist at `|theta| = 2 pi k` (k >= 1); near there the last coefficient,
    /// `1/t^2 - cos(t/2) / (2 t sin(t/2))`, grows like `1 / (t - 2 pi k)`, and at the
    /// floating-point neighbours of `2 pi k` the result is huge but finite (no nonzero float is
    /// a multiple of pi, so `sin(t/2)` is not zero: at `f64`'s `2 pi` it is `1.2e-16` and the
    /// coefficient `6.5e14`); everywhere
    /// else, in particular on the whole ball `|theta| <= pi` that [`Quat::log`] returns, it is
    /// accurate to a few ulps.
    pub fn right_jacobian_inverse(&self) -> Mat3<T> {
        let theta = self.angle();
        Mat3::IDENTITY + self.hat() * T::HALF + skew_squared(self.r) * coeff_d(theta)
    }

    /// The inverse of the left Jacobian (Sola et al. eq. 146):
    ///
    /// ```text
    /// Jl^-1(theta) = I - [theta]x / 2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [theta]x^2
    /// ```
    ///
    /// the derivative of `Log` with a left perturbation: `Log(Exp(d) R) = Log(R) + Jl^-1 d`, to
    /// first order. Singular at `|theta| = 2 pi k` (k >= 1) as
    /// [`right_jacobian_inverse`](Self::right_jacobian_inverse).
    pub fn left_jacobian_inverse(&self) -> Mat3<T> {
        let theta = self.angle();
        Mat3::IDENTITY - self.hat() * T::HALF + skew_squared(self.r) * coeff_d(theta)
    }

    /// The derivatives `dR / d theta_i` (i = 0, 1, 2) of the rotation matrix
    /// `R(theta) = Exp(theta)` with respect to the exponential coordinates themselves (additive,
    /// not Lie-group, perturbations): the Jacobian of the Rodrigues map.
    ///
    /// Gallego & Yezzi 2015, "A compact formula for the derivative of a 3-D rotation in
    /// exponential coordinates", J. Math. Imaging Vis. 51(3), 378-384,
    /// doi:10.1007/s10851-014-0528-x (arXiv:1312.0788), their compact formula:
    ///
    /// ```text
    /// dR/d theta_i = (theta_i [theta]x + [theta x (I - R) e_i]x) R / |theta|^2
    /// ```
    ///
    /// used for `|theta| >= 1` radian ([`jacobian_series_threshold`]). Below it the formula
    /// loses about `eps / |theta|` to cancellation and is 0/0 at zero, so the equal form
    /// `dR/d theta_i = [Jl(theta) e_i]x R` (which follows from the left Jacobian,
    /// [`left_jacobian`](Self::left_jacobian)) is used, whose series make it accurate to a few
    /// ulps down to `theta = 0`, where `dR/d theta_i = [e_i]x`.
    ///
    /// [`jacobian_series_threshold`]: Self::jacobian_series_threshold
    pub fn rotation_matrix_derivatives(&self) -> [Mat3<T>; 3] {
        let theta = self.angle();
        let r = *self.to_rotation_matrix().as_mat3();
        if theta < Self::jacobian_series_threshold() {
            let jl = self.left_jacobian();
            return [0, 1, 2].map(|i| Mat3::skew(jl.col(i)) * r);
        }
        let k = self.hat();
        let i_minus_r = Mat3::IDENTITY - r;
        let inv = T::ONE / (theta * theta);
        [0, 1, 2].map(|i| {
            let w = self.r.cross(i_minus_r.col(i));
            (k * self.r[i] + Mat3::skew(w)) * r * inv
        })
    }
}

impl<T: Real> Quat<T> {
    /// The exponential map of SO(3) (Sola et al. 2018, arXiv:1812.01537v4, eqs. 23 and 132):
    /// the unit quaternion of the rotation by `|theta|` radians about `theta / |theta|`,
    /// `(theta / |theta| sin(|theta|/2), cos(|theta|/2))`.
    ///
    /// This is Sola's capital `Exp` from the tangent vector (not the quaternion exponential of
    /// a pure quaternion `(v, 0)`, which turns by `2 |v|`). It is [`RotationVector::to_quat`],
    /// with its small-angle series (below `eps^(1/4)`) and its precision (about an ulp per
    /// coefficient). Every finite `theta` is valid; the result is not made canonical. A NaN
    /// or infinite `theta` gives NaN.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let q = Quat::exp(Vec3::new(0.0, 0.0, core::f64::consts::FRAC_PI_2));
    /// assert!((q * Vec3::X).max_abs_diff(Vec3::Y) < 1e-15);
    /// assert!(q.log().max_abs_diff(Vec3::new(0.0, 0.0, core::f64::consts::FRAC_PI_2)) < 1e-15);
    /// ```
    #[inline]
    pub fn exp(theta: Vec3<T>) -> Self {
        RotationVector::new(theta).to_quat()
    }

    /// The logarithm map of SO(3) (Sola et al. eqs. 24 and 133): the rotation vector
    /// `theta` with `|theta| <= pi` and `Exp(theta) = self` (up to the sign of the quaternion).
    ///
    /// It is [`RotationVector::from_quat`]: `q` is normalised and made canonical (`w >= 0`), and
    /// `theta = 2 atan2(|v|, w) v / |v|`, accurate to an ulp near 0 and near pi. At exactly a
    /// half turn both `theta` and `-theta` are logarithms; the one from the canonical `q` is
    /// returned. A zero or non-finite quaternion gives NaN (check with
    /// [`try_normalize`](Self::try_normalize) first to get an error instead).
    #[inline]
    pub fn log(self) -> Vec3<T> {
        RotationVector::from_quat(self).r
    }

    /// Right plus (Sola et al. 2018, arXiv:1812.01537v4, eq. 25):
    /// `self (+) theta = self Exp(theta)`, a perturbation `theta` expressed in the local (body)
    /// frame of `self`. This right (local) convention is the one of every Jacobian in versor
    /// (eq. 41); the left plus `Exp(theta) self` (eq. 27) is `Quat::exp(theta) * self`.
    /// Non-finite input gives NaN (see [`normalize`](Self::normalize)). The result is normalised, so
    /// repeated updates (a filter's) do not drift from unit length.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let a = Quat::from_rotation_x(0.4f64);
    /// let d = Vec3::new(0.1, -0.2, 0.3);
    /// assert!((a.plus(d).minus(a) - d).max_abs_element() < 1e-15);
    /// ```
    #[inline]
    pub fn plus(self, theta: Vec3<T>) -> Self {
        (self * Self::exp(theta)).normalize()
    }

    /// Right minus (Sola et al. eq. 26): `self (-) other = Log(other^-1 self)`, the local
    /// rotation vector taking `other` to `self` (`other (+) (self (-) other) = self`), with
    /// `|result| <= pi`.
    ///
    /// Both inputs should be unit quaternions (the inverse is the conjugate). The sign of
    /// either input does not matter. At a relative half turn the result's sign is chosen by
    /// [`log`](Self::log).
    #[inline]
    pub fn minus(self, other: Self) -> Vec3<T> {
        (other.conjugate() * self).log()
    }

    /// The adjoint matrix of SO(3) at `self` (Sola et al. eq. 139): `Ad_R = R`, so that
    /// `R Exp(theta) = Exp(Ad_R theta) R`. The rotation matrix of `self`
    /// ([`Quat::to_rotation_matrix`], each element within a few ulps for a unit quaternion).
    #[inline]
    pub fn adjoint(self) -> Mat3<T> {
        self.to_rotation_matrix().to_mat3()
    }

    /// The composition `self * other` with its right Jacobians (Sola et al. eqs. 141, 142):
    /// `(self * other, J_self, J_other)` with `J_self = R(other)^T` and `J_other = I`. Valid
    /// for every pair of unit quaternions (no singular points); each element within a few ulps.
    pub fn compose_jacobians(self, other: Self) -> (Self, Mat3<T>, Mat3<T>) {
        (
            self * other,
            other.to_rotation_matrix().inverse().to_mat3(),
            Mat3::IDENTITY,
        )
    }

    /// The inverse `self^-1` (the conjugate, for a unit quaternion) with its right Jacobian
    /// (Sola et al. eq. 140): `J = -R(self)`. Valid for every unit quaternion; the conjugate is
    /// exact, the Jacobian within a few ulps.
    pub fn inverse_jacobian(self) -> (Self, Mat3<T>) {
        (self.conjugate(), -self.adjoint())
    }

    /// The group action `R v` with its right Jacobians (Sola et al. eqs. 136, 150, 151):
    /// `(R v, J_R, J_v)` with `J_R = -R [v]x` (the derivative with respect to a local rotation
    /// perturbation of `self`) and `J_v = R`. Valid everywhere; each element within a few ulps
    /// of `|v|` (for `J_R` and `R v`) or of 1 (for `J_v`).
    pub fn rotate_jacobians(self, v: Vec3<T>) -> (Vec3<T>, Mat3<T>, Mat3<T>) {
        let r = self.adjoint();
        (r * v, -(r * Mat3::skew(v)), r)
    }

    /// Right plus with its Jacobians: `(self (+) theta, J_self, J_theta)` with
    /// `J_self = R(Exp(theta))^T` (the adjoint of `Exp(theta)` inverted: eq. 141 with
    /// `other = Exp(theta)`, since Ad = R by eq. 139) and `J_theta = Jr(theta)` (eqs. 142 and
    /// 143: the derivative of `Exp` composed with a Jacobian of identity).
    pub fn plus_jacobians(self, theta: Vec3<T>) -> (Self, Mat3<T>, Mat3<T>) {
        let e = Self::exp(theta);
        let tau = RotationVector::new(theta);
        (
            (self * e).normalize(),
            e.to_rotation_matrix().inverse().to_mat3(),
            tau.right_jacobian(),
        )
    }

    /// Right minus with its Jacobians: `(tau, J_self, J_other)` with
    /// `tau = self (-) other = Log(other^-1 self)`, `J_self = Jr^-1(tau)` and
    /// `J_other = -Jl^-1(tau)` (Sola et al. eqs. 144 and 146 with the chain rule through
    /// eqs. 140-142).
    ///
    /// Valid for `|tau| < pi`; at exactly a relative half turn the minus itself jumps between
    /// `tau` and `-tau`, so no derivative exists there.
    pub fn minus_jacobians(self, other: Self) -> (Vec3<T>, Mat3<T>, Mat3<T>) {
        let tau = RotationVector::new(self.minus(other));
        (
            tau.r,
            tau.right_jacobian_inverse(),
            -tau.left_jacobian_inverse(),
        )
    }
}

impl<T: Real> RotationMatrix<T> {
    /// The exponential map (Sola et al. eq. 132, Rodrigues): the rotation matrix of the
    /// rotation vector `theta`, through [`Quat::exp`] (each element within a few ulps).
    #[inline]
    pub fn exp(theta: Vec3<T>) -> Self {
        Quat::exp(theta).to_rotation_matrix()
    }

    /// The logarithm map (Sola et al. eq. 133): the rotation vector with `|theta| <= pi`,
    /// through Shepperd's quaternion ([`RotationMatrix::to_quat`]) and [`Quat::log`], so
    /// accurate at half turns too.
    #[inline]
    pub fn log(&self) -> Vec3<T> {
        self.to_quat().log()
    }

    /// Right plus (Sola et al. eq. 25): `self Exp(theta)`, a perturbation in the local frame.
    /// Precision: that of [`exp`](Self::exp) and one matrix product (not re-orthonormalised:
    /// use [`Quat::plus`] for repeated updates). Every finite `theta` is valid.
    #[inline]
    pub fn plus(&self, theta: Vec3<T>) -> Self {
        *self * Self::exp(theta)
    }

    /// Right minus (Sola et al. eq. 26): `Log(other^T self)`, `|result| <= pi`, through
    /// [`log`](Self::log), so accurate at relative half turns too, where the sign of the result
    /// is that of [`Quat::log`]'s canonical quaternion.
    #[inline]
    pub fn minus(&self, other: &Self) -> Vec3<T> {
        (other.inverse() * *self).log()
    }

    /// The adjoint (Sola et al. eq. 139): `Ad_R = R`, so that `R Exp(theta) = Exp(R theta) R`.
    /// Exact (a copy of the matrix).
    #[inline]
    pub fn adjoint(&self) -> Mat3<T> {
        self.to_mat3()
    }
}

#[cfg(test)]
mod tests {
    /// As documented on `right_jacobian_inverse`: huge but finite at `f64`'s `2 pi`.
    #[test]
    fn right_jacobian_inverse_at_two_pi_is_huge_but_finite() {
        let two_pi = 2.0 * core::f64::consts::PI;
        let d = super::coeff_d(two_pi);
        assert!((d / 6.5e14 - 1.0).abs() < 0.02, "{d:e}");
        let j =
            crate::RotationVector::new(crate::Vec3::new(two_pi, 0.0, 0.0)).right_jacobian_inverse();
        assert!(j.is_finite());
        // [theta]x^2 = diag(0, -t^2, -t^2) for theta along x.
        assert!((j.get(1, 1) / (-two_pi * two_pi * d) - 1.0).abs() < 1e-12);
    }

    use super::*;

    fn closed_c(t: f64) -> f64 {
        (t - t.sin()) / (t * t * t)
    }

    fn closed_d(t: f64) -> f64 {
        1.0 / (t * t) - (1.0 + t.cos()) / (2.0 * t * t.sin())
    }

    #[test]
    fn series_meet_closed_forms_at_the_threshold() {
        // Just below 1 rad the series is used; the closed form there is accurate to about
        // 12 eps relative, so the two must agree to that.
        for t in [0.999f64, 0.9999999, 1.0] {
            let c = poly(t * t, &C_SERIES);
            assert!((c - closed_c(t)).abs() <= 8.0 * f64::EPSILON * c, "{t} {c}");
            let d = poly(t * t, &D_SERIES);
            assert!(
                (d - closed_d(t)).abs() <= 16.0 * f64::EPSILON * d,
                "{t} {d}"
            );
        }
        // Both sides of the threshold, through the dispatching functions.
        let below = coeff_c(1.0f64 - f64::EPSILON / 2.0);
        let above = coeff_c(1.0f64);
        assert!((below - above).abs() < 8.0 * f64::EPSILON * below);
        let below = coeff_d(1.0f64 - f64::EPSILON / 2.0);
        let above = coeff_d(1.0f64);
        assert!((below - above).abs() < 16.0 * f64::EPSILON * below);
    }

    #[test]
    fn limits_at_zero() {
        assert_eq!(coeff_b(0.0f64), 0.5);
        assert_eq!(coeff_c(0.0f64), 1.0 / 6.0);
        assert_eq!(coeff_d(0.0f64), 1.0 / 12.0);
        assert_eq!(coeff_b(0.0f32), 0.5);
        // Tiny angles whose square underflows still give the limits.
        assert_eq!(coeff_c(1e-200f64), 1.0 / 6.0);
        assert!((coeff_b(1e-200f64) - 0.5).abs() < f64::EPSILON);
    }

    #[test]
    fn b_both_sides_of_its_threshold() {
        let t0 = RotationVector::<f64>::series_threshold();
        for t in [t0 * 0.999, t0 * 1.001] {
            let exact = 2.0 * (t / 2.0).sin().powi(2) / (t * t);
            assert!(
                (coeff_b(t) - exact).abs() <= 4.0 * f64::EPSILON * exact,
                "{t}"
            );
        }
    }
}
