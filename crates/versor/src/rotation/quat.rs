//! [`Quat`]: quaternions, the lecture's `q = (z, s)`, stored `(x, y, z, w)`.

use core::ops::{Add, Mul, Neg, Sub};

use crate::{Error, Mat3, Real, RotationMatrix, Vec3};

/// A quaternion `q = (z, s) = x i + y j + z k + w`, stored vector part first: `(x, y, z, w)`.
///
/// The lecture writes a quaternion as `(z, s)`: a vector part `z = (x, y, z)` and a scalar part
/// `s = w`. A rotation by `theta` about the unit axis `r` is the unit quaternion
/// `(r sin(theta/2), cos(theta/2))`; it acts on a vector `x`, taken as the pure quaternion
/// `(x, 0)`, by `x' = r x r*`. `q` and `-q` are the same rotation (the double cover).
///
/// # The product: Hamilton's convention
///
/// versor multiplies quaternions with Hamilton's rule `ij = k`:
///
/// ```text
/// q p = (s_q z_p + s_p z_q + z_q x z_p,  s_q s_p - z_q . z_p)
/// ```
///
/// The lecture prints the cross term as `z_p x z_q`, which is Hamilton's product in the other
/// order (`p q`), sometimes called the JPL or Shuster convention. We use Hamilton's because with
/// it `x' = r x r*` turns vectors by the right-hand rule (counter-clockwise seen from the tip of
/// the axis), `r = r1 r2` means "first `r2`, then `r1`" exactly as for matrices
/// (`R(r1 r2) = R(r1) R(r2)`), and it is what glam, nalgebra, Eigen, scipy and ROS use. With the
/// printed order, `r x r*` would turn vectors clockwise for the same `r`.
///
/// ```
/// use versor::{Quat, Vec3};
/// use core::f64::consts::FRAC_PI_2;
/// let rz = Quat::from_rotation_z(FRAC_PI_2); // x -> y
/// let rx = Quat::from_rotation_x(FRAC_PI_2); // y -> z
/// let r = rx * rz; // first rz, then rx
/// assert!((r * Vec3::X).max_abs_diff(Vec3::Z) < 1e-15); // x -> y -> z
/// // Hamilton: i j = k.
/// assert_eq!(Quat::new(1.0, 0.0, 0.0, 0.0) * Quat::new(0.0, 1.0, 0.0, 0.0), Quat::new(0.0, 0.0, 1.0, 0.0));
/// ```
///
/// Methods that treat `self` as a rotation ([`rotate`](Self::rotate), [`angle`](Self::angle),
/// the conversions) expect a unit quaternion and say what they do otherwise. Every rotation
/// constructor returns a unit quaternion to within an ulp or two.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Quat<T> {
    /// The i coefficient (vector part x).
    pub x: T,
    /// The j coefficient (vector part y).
    pub y: T,
    /// The k coefficient (vector part z).
    pub z: T,
    /// The scalar part `s`.
    pub w: T,
}

impl<T: Real> Quat<T> {
    /// The identity rotation `(0, 0, 0, 1)`.
    pub const IDENTITY: Self = Self::new(T::ZERO, T::ZERO, T::ZERO, T::ONE);

    /// Creates a quaternion from its coefficients, vector part first. No normalisation.
    #[inline]
    pub const fn new(x: T, y: T, z: T, w: T) -> Self {
        Self { x, y, z, w }
    }

    /// Creates a quaternion from `[x, y, z, w]`. No normalisation.
    #[inline]
    pub const fn from_array(a: [T; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }

    /// The coefficients `[x, y, z, w]`.
    #[inline]
    pub const fn to_array(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// Creates a quaternion from its coefficients in scalar-first order `w, x, y, z` (MATLAB,
    /// numpy-quaternion, Blender's mathutils, MuJoCo, pyquaternion, Eigen's constructor, scipy's
    /// `scalar_first=True`). No normalisation; stored as `(x, y, z, w)` like every `Quat`.
    ///
    /// ```
    /// use versor::Quat;
    /// let q = Quat::from_wxyz(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q, Quat::new(2.0, 3.0, 4.0, 1.0));
    /// assert_eq!(q.to_wxyz(), (1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline]
    pub const fn from_wxyz(w: T, x: T, y: T, z: T) -> Self {
        Self::new(x, y, z, w)
    }

    /// Creates a quaternion from the scalar-first array `[w, x, y, z]`. No normalisation.
    ///
    /// ```
    /// use versor::Quat;
    /// let q = Quat::from_wxyz_array([1.0, 2.0, 3.0, 4.0]);
    /// assert_eq!(q.to_array(), [2.0, 3.0, 4.0, 1.0]);
    /// assert_eq!(q.to_wxyz_array(), [1.0, 2.0, 3.0, 4.0]);
    /// ```
    #[inline]
    pub const fn from_wxyz_array(a: [T; 4]) -> Self {
        Self::new(a[1], a[2], a[3], a[0])
    }

    /// The coefficients in scalar-first order `(w, x, y, z)`; see [`from_wxyz`](Self::from_wxyz).
    #[inline]
    pub const fn to_wxyz(self) -> (T, T, T, T) {
        (self.w, self.x, self.y, self.z)
    }

    /// The coefficients as the scalar-first array `[w, x, y, z]`.
    #[inline]
    pub const fn to_wxyz_array(self) -> [T; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The lecture's `(z, s)`: vector part and scalar part.
    #[inline]
    pub const fn from_parts(v: Vec3<T>, s: T) -> Self {
        Self::new(v.x, v.y, v.z, s)
    }

    /// A vector as the pure quaternion `(v, 0)`.
    #[inline]
    pub const fn from_vector(v: Vec3<T>) -> Self {
        Self::from_parts(v, T::ZERO)
    }

    /// The vector part `z = (x, y, z)`.
    #[inline]
    pub const fn vector(self) -> Vec3<T> {
        Vec3::new(self.x, self.y, self.z)
    }

    /// The scalar part `s = w`.
    #[inline]
    pub const fn scalar(self) -> T {
        self.w
    }

    /// Rotation by `angle` radians about the x axis: `(sin(angle/2), 0, 0, cos(angle/2))`.
    #[inline]
    pub fn from_rotation_x(angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::new(s, T::ZERO, T::ZERO, c)
    }

    /// Rotation by `angle` radians about the y axis: `(0, sin(angle/2), 0, cos(angle/2))`.
    #[inline]
    pub fn from_rotation_y(angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::new(T::ZERO, s, T::ZERO, c)
    }

    /// Rotation by `angle` radians about the z axis: `(0, 0, sin(angle/2), cos(angle/2))`.
    #[inline]
    pub fn from_rotation_z(angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::new(T::ZERO, T::ZERO, s, c)
    }

    /// The lecture's rotation quaternion `(r sin(theta/2), cos(theta/2))` for a rotation by
    /// `angle` radians about `axis` (normalised here; right-hand rule).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite input; [`Error::ZeroAxis`] if `axis` is zero
    /// and `angle` is not (a zero axis with a zero angle is the identity).
    ///
    /// See also [`AxisAngle`](crate::AxisAngle).
    #[inline]
    pub fn from_axis_angle(axis: Vec3<T>, angle: T) -> Result<Self, Error> {
        Ok(crate::AxisAngle::new(axis, angle)?.to_quat())
    }

    /// The squared norm `|q|^2 = z . z + s^2 = q q*`.
    #[inline]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// The norm (magnitude) `|q| = sqrt(z . z + s^2)`, computed without overflow or underflow
    /// for any finite quaternion.
    #[inline]
    pub fn length(self) -> T {
        crate::scalar::scaled_length(self.to_array())
    }

    /// The four-dimensional dot product `x1 x2 + y1 y2 + z1 z2 + w1 w2`. For unit quaternions it
    /// is `cos(phi)`, where the rotations differ by the angle `2 phi` (or `2 pi - 2 phi`).
    #[inline]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z + self.w * o.w
    }

    /// The conjugate `q* = (-z, s)`. For a unit quaternion, also its inverse.
    #[inline]
    pub fn conjugate(self) -> Self {
        Self::new(-self.x, -self.y, -self.z, self.w)
    }

    /// The multiplicative inverse `q^-1 = q* / |q|^2`, so that `q q^-1 = 1`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN or infinite input, [`Error::ZeroNorm`] for the zero
    /// quaternion or one whose inverse overflows.
    ///
    /// See also [`conjugate`](Self::conjugate), the inverse of a unit quaternion.
    #[inline]
    pub fn inverse(self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        let n = self.length();
        if n == T::ZERO {
            return Err(Error::ZeroNorm);
        }
        // Divide twice by n rather than once by n^2 to stay in range for tiny or huge q.
        let inv = self.conjugate() * (T::ONE / n) * (T::ONE / n);
        if inv.is_finite() {
            Ok(inv)
        } else {
            Err(Error::ZeroNorm)
        }
    }

    /// The unit quaternion `q / |q|` (a few ulps from unit length for any finite non-zero input,
    /// tiny or huge).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a coefficient is NaN or infinite, [`Error::ZeroNorm`] for zero.
    ///
    /// See also [`normalize`](Self::normalize).
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        // The common case first: a finite, normal squared norm means every coefficient is
        // finite and the plain formula neither overflows nor underflows.
        let s = self.length_squared();
        if s.is_finite() && s >= T::MIN_POSITIVE {
            return Ok(self * (T::ONE / s.sqrt()));
        }
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        // Tiny (subnormal) or huge: scale by the largest coefficient first, dividing rather
        // than multiplying by a reciprocal that would overflow.
        let m = self.max_abs_element();
        if m == T::ZERO {
            return Err(Error::ZeroNorm);
        }
        let q = Self::new(self.x / m, self.y / m, self.z / m, self.w / m);
        Ok(q * (T::ONE / q.length_squared().sqrt()))
    }

    /// The unit quaternion `q / |q|`, or all-NaN for a zero or non-finite input (documented so it
    /// propagates visibly). See [`try_normalize`](Self::try_normalize) for the checked form.
    #[inline]
    pub fn normalize(self) -> Self {
        self.try_normalize()
            .unwrap_or(Self::new(T::NAN, T::NAN, T::NAN, T::NAN))
    }

    /// Whether `| |q|^2 - 1 | <= 2 tol`, i.e. `|q|` is within about `tol` of one.
    #[inline]
    pub fn is_normalized(self, tol: T) -> bool {
        (self.length_squared() - T::ONE).abs() <= T::TWO * tol
    }

    /// Whether every coefficient is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }

    /// Whether any coefficient is NaN.
    #[inline]
    pub fn is_nan(self) -> bool {
        self.x.is_nan() || self.y.is_nan() || self.z.is_nan() || self.w.is_nan()
    }

    /// The largest absolute coefficient.
    #[inline]
    pub fn max_abs_element(self) -> T {
        self.x
            .abs()
            .max(self.y.abs())
            .max(self.z.abs())
            .max(self.w.abs())
    }

    /// The largest coefficient difference `max |q_i - o_i|` (sign-sensitive; see
    /// [`angle_to`](Self::angle_to) for the rotation distance).
    #[inline]
    pub fn max_abs_diff(self, o: Self) -> T {
        (self - o).max_abs_element()
    }

    /// Rotates the vector `v` by the unit quaternion `self`: `x' = r x r*`.
    ///
    /// Computed with the cheap form `t = 2 (u x v)`, `v' = v + w t + u x t` (where `u` is the
    /// vector part), 15 multiplies and 15 adds, algebraically equal to the sandwich product for a
    /// unit quaternion. For a non-unit `self` the result is scaled and sheared; normalise first.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let q = Quat::from_rotation_z(core::f64::consts::FRAC_PI_2);
    /// assert!(q.rotate(Vec3::X).max_abs_diff(Vec3::Y) < 1e-15); // right-hand rule
    /// ```
    #[inline]
    pub fn rotate(self, v: Vec3<T>) -> Vec3<T> {
        let u = self.vector();
        let t = u.cross(v) * T::TWO;
        v + t * self.w + u.cross(t)
    }

    /// The sandwich product `r (v, 0) r*`, spelled out as two quaternion products as in the
    /// lecture. Slower than [`rotate`](Self::rotate) (which computes the same thing); kept for
    /// teaching and as a test oracle.
    #[inline]
    pub fn rotate_sandwich(self, v: Vec3<T>) -> Vec3<T> {
        (self * Self::from_vector(v) * self.conjugate()).vector()
    }

    /// The canonical representative of the rotation: `q` or `-q`, whichever has `w > 0`; if
    /// `w == 0`, the one whose first non-zero coefficient among `x, y, z` is positive (scipy's
    /// rule). Two unit quaternions are the same rotation exactly when their canonical forms are
    /// equal.
    #[inline]
    pub fn canonical(self) -> Self {
        let lead = if self.w != T::ZERO {
            self.w
        } else if self.x != T::ZERO {
            self.x
        } else if self.y != T::ZERO {
            self.y
        } else {
            self.z
        };
        if lead < T::ZERO {
            -self
        } else {
            self
        }
    }

    /// Whether `self` and `o` are the same rotation to within `tol` in every coefficient,
    /// allowing for the double cover: `min(max|q - o|, max|q + o|) <= tol`.
    #[inline]
    pub fn eq_rotation(self, o: Self, tol: T) -> bool {
        self.rotation_diff(o) <= tol
    }

    /// `min(max|q - o|, max|q + o|)`: the coefficient distance up to sign.
    #[inline]
    pub fn rotation_diff(self, o: Self) -> T {
        self.max_abs_diff(o).min(self.max_abs_diff(-o))
    }

    /// The rotation angle in [0, pi] of the unit quaternion: `2 atan2(|z|, |s|)`.
    ///
    /// The `atan2` form is accurate to an ulp everywhere, unlike `2 acos(w)` which loses half
    /// the digits near angle 0. For a non-unit quaternion it is the angle of `q / |q|`.
    #[inline]
    pub fn angle(self) -> T {
        T::TWO * self.vector().length().atan2(self.w.abs())
    }

    /// The geodesic angle in [0, pi] of the rotation that takes `self` to `o`: the angle of
    /// `self* o`, the same for `o` and `-o`.
    ///
    /// Computed as `4 atan2(|a - b|, |a + b|)` with `b = +-o` chosen so that `a . b >= 0`, which
    /// is accurate to an ulp for both tiny and near-pi angles (for unit inputs).
    #[inline]
    pub fn angle_to(self, o: Self) -> T {
        let b = if self.dot(o) < T::ZERO { -o } else { o };
        let four = T::TWO * T::TWO;
        four * (self - b).length().atan2((self + b).length())
    }

    /// The rotation matrix of the unit quaternion `q / |q|`:
    ///
    /// ```text
    ///     [ 1 - 2(y^2 + z^2)   2(xy - wz)         2(xz + wy)       ]
    /// R = [ 2(xy + wz)         1 - 2(x^2 + z^2)   2(yz - wx)       ]
    ///     [ 2(xz - wy)         2(yz + wx)         1 - 2(x^2 + y^2) ]
    /// ```
    ///
    /// with `2` replaced by `2 / |q|^2`, so any non-zero quaternion gives a rotation. Each element
    /// is within a few ulps of exact. A zero or non-finite quaternion gives a NaN matrix; the
    /// checked constructors never produce one.
    #[inline]
    pub fn to_rotation_matrix(self) -> RotationMatrix<T> {
        self.rotation_matrix_scaled(T::TWO / self.length_squared(), ScaledFactor::Second)
    }

    /// The matrix of [`to_rotation_matrix`](Self::to_rotation_matrix) with `s` in place of
    /// `2 / |q|^2`: with `(xs, ys, zs) = (x s, y s, z s)`, the squares are `xx = xs x` (and
    /// so on), `w` times a component is `xs w`, and the diagonal is `1 - (yy + zz)`.
    ///
    /// The cross products `xy, xz, yz` are `x ys, x zs, y zs` ([`ScaledFactor::Second`]); for
    /// `s = 2`, where scaling is exact, they may be `xs y, xs z, ys z`
    /// ([`ScaledFactor::FirstExact`]), the same values (both are `2xy` rounded once, unless
    /// `2|x|` overflows, when the diagonal is already infinite), which the compiler's
    /// vectoriser packs into fewer shuffles. For other `s` the two round differently.
    #[inline(always)]
    fn rotation_matrix_scaled(self, s: T, scaled: ScaledFactor) -> RotationMatrix<T> {
        let Self { x, y, z, w } = self;
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let (xy, xz, yz) = match scaled {
            ScaledFactor::FirstExact => (xs * y, xs * z, ys * z),
            ScaledFactor::Second => (x * ys, x * zs, y * zs),
        };
        let (xx, yy, zz) = (xs * x, ys * y, zs * z);
        let (wx, wy, wz) = (xs * w, ys * w, zs * w);
        let one = T::ONE;
        RotationMatrix::from_orthonormal_unchecked(Mat3::from_rows_array([
            [one - (yy + zz), xy - wz, xz + wy],
            [xy + wz, one - (xx + zz), yz - wx],
            [xz - wy, yz + wx, one - (xx + yy)],
        ]))
    }

    /// The rotation matrix of a quaternion already of unit length: the formula of
    /// [`to_rotation_matrix`](Self::to_rotation_matrix) with `2` in place of `2 / |q|^2`.
    ///
    /// This is the fast path for the quaternions that are unit by construction (from
    /// [`normalize`](Self::normalize), [`from_axis_angle`](Self::from_axis_angle), the checked
    /// constructors, products of unit quaternions): it skips the squared norm and the division
    /// (about a fifth of the time, `BENCHMARKS.md`) and is what glam's `Mat3::from_quat` and
    /// nalgebra's `UnitQuaternion::to_rotation_matrix` compute. For `|q|^2 = 1 + e` the result
    /// equals `to_rotation_matrix` to within about `2|e|` per element, so for a quaternion
    /// normalised to rounding it is accurate to a few ulps, like the general one; for a
    /// quaternion far from unit length it is *not* a rotation (its columns have lengths near
    /// `1 + 2e`), and [`to_rotation_matrix`](Self::to_rotation_matrix) is the one to use. A
    /// non-finite quaternion gives a non-finite matrix.
    ///
    /// ```
    /// use versor::Quat;
    /// let q = Quat::from_rotation_z(0.3f64);
    /// let (fast, general) = (q.to_rotation_matrix_unit(), q.to_rotation_matrix());
    /// assert!(fast.max_abs_diff(&general) < 4.0 * f64::EPSILON);
    /// ```
    #[inline]
    pub fn to_rotation_matrix_unit(self) -> RotationMatrix<T> {
        // x * 2 is exact, the same bits as x + x.
        self.rotation_matrix_scaled(T::TWO, ScaledFactor::FirstExact)
    }

    /// The unit quaternion of a rotation matrix; see [`RotationMatrix::to_quat`].
    #[inline]
    pub fn from_rotation_matrix(r: &RotationMatrix<T>) -> Self {
        r.to_quat()
    }

    /// The shortest-arc rotation taking the direction of `from` to the direction of `to`.
    ///
    /// With unit `a`, `b` and `n = (a x b) / |a x b|`, the result is
    /// `(n |a - b| / 2, |a + b| / 2)`: the half-angle form `(n sin(theta/2), cos(theta/2))`
    /// with both half-angle functions computed from well-conditioned lengths, and `a x b` from
    /// [`Vec3::cross_precise`] so the axis stays perpendicular to both inputs even when they
    /// are nearly antiparallel. The result maps `a` onto `b` to a few ulps for any inputs. Parallel inputs give the identity;
    /// exactly antiparallel ones a half turn about [`Vec3::any_orthonormal`]`(a)` (the axis is
    /// then a free choice: any perpendicular one is correct).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`] for a non-finite or zero input vector.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let q = Quat::from_rotation_arc(Vec3::X, Vec3::new(0.0, 2.0, 0.0)).unwrap();
    /// assert!((q * Vec3::X).max_abs_diff(Vec3::Y) < 1e-15);
    /// let h = Quat::from_rotation_arc(Vec3::Z, -Vec3::Z).unwrap();
    /// assert!((h * Vec3::<f64>::Z).max_abs_diff(-Vec3::Z) < 1e-15);
    /// ```
    pub fn from_rotation_arc(from: Vec3<T>, to: Vec3<T>) -> Result<Self, Error> {
        let a = from.try_normalize()?;
        let b = to.try_normalize()?;
        let c = a.cross_precise(b);
        let cos_half = (a + b).length() * T::HALF;
        let sin_half = (a - b).length() * T::HALF;
        let q = match c.try_normalize() {
            Ok(n) => Self::from_parts(n * sin_half, cos_half),
            Err(_) if a.dot(b) > T::ZERO => Self::IDENTITY,
            Err(_) => Self::from_parts(a.any_orthonormal(), T::ZERO),
        };
        q.try_normalize()
    }

    /// Converts each coefficient to another precision.
    #[inline]
    pub fn cast<U: Real>(self) -> Quat<U> {
        Quat::new(
            U::from_f64(self.x.to_f64()),
            U::from_f64(self.y.to_f64()),
            U::from_f64(self.z.to_f64()),
            U::from_f64(self.w.to_f64()),
        )
    }
}

impl<T: Real> Mul for Quat<T> {
    type Output = Self;
    /// The Hamilton product `q p = (s_q z_p + s_p z_q + z_q x z_p, s_q s_p - z_q . z_p)`.
    /// As rotations: first `p`, then `q`.
    ///
    /// Per coefficient (summed left to right):
    /// `x = qw px + qx pw + qy pz - qz py`, `y = qw py - qx pz + qy pw + qz px`,
    /// `z = qw pz + qx py - qy px + qz pw`, `w = qw pw - qx px - qy py - qz pz`.
    /// Every target's kernel performs these operations in this order, so the result is
    /// bit-identical on every platform.
    #[inline]
    fn mul(self, p: Self) -> Self {
        Self::from_array(T::quat_mul(self.to_array(), p.to_array()))
    }
}

impl<T: Real> Mul<Vec3<T>> for Quat<T> {
    type Output = Vec3<T>;
    /// Rotates a vector: [`Quat::rotate`].
    #[inline]
    fn mul(self, v: Vec3<T>) -> Vec3<T> {
        self.rotate(v)
    }
}

impl<T: Real> Mul<T> for Quat<T> {
    type Output = Self;
    /// Scales every coefficient.
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s, self.w * s)
    }
}

impl<T: Real> Add for Quat<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z, self.w + o.w)
    }
}

impl<T: Real> Sub for Quat<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z, self.w - o.w)
    }
}

impl<T: Real> Neg for Quat<T> {
    type Output = Self;
    /// `-q`: the same rotation, the other sheet of the double cover.
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z, -self.w)
    }
}

impl<T: Real> From<RotationMatrix<T>> for Quat<T> {
    #[inline]
    fn from(r: RotationMatrix<T>) -> Self {
        r.to_quat()
    }
}

/// Which factor of the cross products `xy, xz, yz` carries the scale `s` in
/// `Quat::rotation_matrix_scaled` (a plain parameter the compiler folds at each call).
#[derive(Clone, Copy)]
enum ScaledFactor {
    /// `x (y s)`: right for any scale.
    Second,
    /// `(x s) y`: the same value as [`Second`](Self::Second) only where scaling by `s` is
    /// exact (`s = 2`).
    FirstExact,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::rng::Lcg;

    #[test]
    fn hamilton_units() {
        let i = Quat::new(1.0, 0.0, 0.0, 0.0);
        let j = Quat::new(0.0, 1.0, 0.0, 0.0);
        let k = Quat::new(0.0, 0.0, 1.0, 0.0);
        let m1 = Quat::new(0.0, 0.0, 0.0, -1.0);
        assert_eq!(i * j, k);
        assert_eq!(j * k, i);
        assert_eq!(k * i, j);
        assert_eq!(j * i, -k);
        assert_eq!(i * i, m1);
        assert_eq!(i * j * k, m1);
    }

    #[test]
    fn canonical_rules() {
        assert_eq!(
            Quat::new(1.0, 0.0, 0.0, -0.5).canonical(),
            Quat::new(-1.0, 0.0, 0.0, 0.5)
        );
        assert_eq!(
            Quat::new(0.0, -1.0, 0.0, 0.0).canonical(),
            Quat::new(0.0, 1.0, 0.0, 0.0)
        );
        assert_eq!(
            Quat::new(-1.0, 1.0, 0.0, 0.0).canonical(),
            Quat::new(1.0, -1.0, 0.0, 0.0)
        );
    }

    #[test]
    fn inverse_errors() {
        assert_eq!(
            Quat::<f64>::new(0.0, 0.0, 0.0, 0.0).inverse(),
            Err(Error::ZeroNorm)
        );
        assert_eq!(
            Quat::new(f32::NAN, 0.0, 0.0, 1.0).inverse(),
            Err(Error::NonFinite)
        );
        let q = Quat::new(1.0, 2.0, 3.0, 4.0f64);
        let p = q * q.inverse().unwrap();
        assert!(p.max_abs_diff(Quat::IDENTITY) < 4.0 * f64::EPSILON, "{p:?}");
        let tiny = Quat::new(1e-300, 0.0, 0.0, 1e-300f64).inverse().unwrap();
        assert!(tiny.is_finite());
    }

    #[test]
    fn normalize_tiny_and_huge() {
        let t = Quat::new(0.0, 0.0, 1e-320, 0.0f64).try_normalize().unwrap();
        assert_eq!(t, Quat::new(0.0, 0.0, 1.0, 0.0));
        let h = Quat::new(1e308, 1e308, 1e308, 1e308f64)
            .try_normalize()
            .unwrap();
        assert!(
            h.max_abs_diff(Quat::new(0.5, 0.5, 0.5, 0.5)) < 1e-16,
            "{h:?}"
        );
        let f = Quat::new(3e38, -3e38, 0.0, 1e-45f32)
            .try_normalize()
            .unwrap();
        assert!((f.length() - 1.0).abs() < 1e-6, "{f:?}");
    }

    #[test]
    fn angle_to_small_and_large() {
        let a = Quat::from_rotation_x(0.3f64);
        let b = Quat::from_rotation_x(0.3 + 1e-9);
        // The inputs differ by 1e-9 up to the rounding of 0.3 + 1e-9 (an ulp of 0.3, 5.6e-17);
        // an acos-based formula would be off by about 1e-8 here.
        assert!((a.angle_to(b) - 1e-9).abs() < 1e-16, "{}", a.angle_to(b));
        assert!((a.angle_to(-b) - 1e-9).abs() < 1e-16);
        let c = Quat::from_rotation_x(0.3 + core::f64::consts::PI);
        assert!((a.angle_to(c) - core::f64::consts::PI).abs() < 1e-15);
    }

    /// The error of the unit path's diagonal against its exact value `1 - 2(b^2 + c^2)` at
    /// the given (rounded) quaternion, in units of `EPSILON` ("ulps of 1"): for `f32` input
    /// the reference is computed in `f64` (the squares are exact there and the sum is off by
    /// at most 2^-52 of 2, far below an `f32` ulp); for `f64` in double-double, with the squares
    /// split exactly by `mul_add`.
    fn diagonal_errors_f32(q: Quat<f32>) -> [f64; 3] {
        let m = q.to_rotation_matrix_unit();
        let [x, y, z] = [q.x, q.y, q.z].map(f64::from);
        let exact = [
            1.0 - 2.0 * (y * y + z * z),
            1.0 - 2.0 * (x * x + z * z),
            1.0 - 2.0 * (x * x + y * y),
        ];
        core::array::from_fn(|i| {
            (f64::from(m.get(i, i)) - exact[i]).abs() / f64::from(f32::EPSILON)
        })
    }

    fn diagonal_errors_f64(q: Quat<f64>) -> [f64; 3] {
        use crate::testing::dd::{add, mul, two_sum};
        let square = |a: f64| mul((a, 0.0), (a, 0.0));
        let m = q.to_rotation_matrix_unit();
        let (x, y, z) = (square(q.x), square(q.y), square(q.z));
        let pairs = [add(y, z), add(x, z), add(x, y)];
        core::array::from_fn(|i| {
            let (sh, sl) = pairs[i];
            // exact = 1 - 2 (sh + sl); the error (m - (1 - 2 sh)) + 2 sl.
            let (eh, el) = two_sum(m.get(i, i) - 1.0, 2.0 * sh);
            (eh + (el + 2.0 * sl)).abs() / f64::EPSILON
        })
    }

    /// Calls `f(kind, q)` for `n` unit quaternions of each kind, about random axes: `kind` 0
    /// has the rotation angle `pi - d` (near a half turn), 1 the angle `d` (near the identity),
    /// 2 a uniform angle in [0, pi); `d` is log-uniform in [1e-8, 1e-1].
    fn for_each_quat(seed: u64, n: usize, mut f: impl FnMut(usize, Quat<f64>)) {
        let mut g = Lcg(seed);
        for _ in 0..n {
            let mut d = 1.0 + 9.0 * g.unit();
            for _ in 0..2 + (g.unit() * 7.0) as usize {
                d *= 0.1;
            }
            let (a, b, c) = (g.signed(), g.signed(), g.signed());
            let r = Real::sqrt(a * a + b * b + c * c);
            let pi = core::f64::consts::PI;
            for (kind, angle) in [(0, pi - d), (1, d), (2, pi * g.unit())] {
                let (s, c2) = Real::sin_cos(angle / 2.0);
                f(
                    kind,
                    Quat::new(s * a / r, s * b / r, s * c / r, c2).normalize(),
                );
            }
        }
    }

    #[test]
    fn rotation_matrix_diagonal_accuracy() {
        // Measured worst cases, 20000 of each kind (f32, f64): near a half turn 1.237, 1.241
        // ulps of 1; near the identity 0.251, 0.253 (one rounding of the result, which is in
        // [0.5, 1), plus the products' roundings; a formula that rounds `1 - yy` before
        // subtracting `zz` reaches 0.5 here); uniform angles 1.228, 1.212. `worst[kind]` is
        // `[f32, f64]`.
        let mut worst = [[0.0f64; 2]; 3];
        for_each_quat(0x9e37_79b9_7f4a_7c15, 20000, |kind, q| {
            let w = &mut worst[kind];
            w[0] = diagonal_errors_f32(q.cast::<f32>())
                .into_iter()
                .fold(w[0], f64::max);
            w[1] = diagonal_errors_f64(q).into_iter().fold(w[1], f64::max);
        });
        let [wh, ws, wa] = worst;
        assert!(wh[0] <= 1.3 && wh[1] <= 1.3, "near a half turn {wh:?}");
        assert!(ws[0] <= 0.26 && ws[1] <= 0.26, "near the identity {ws:?}");
        assert!(wa[0] <= 1.3 && wa[1] <= 1.3, "uniform {wa:?}");
    }

    #[test]
    fn unit_path_is_the_general_formula_at_s_two() {
        // `xs * y` and `x * ys` are the same value when `s = 2`: the unit path equals the
        // kernel with the general pairing, bit for bit.
        for_each_quat(7, 2000, |_, q| {
            for q in [q, q * 0.75, q * 1e-160, q * 1e150] {
                let bits = |m: RotationMatrix<f64>| {
                    m.as_mat3().to_rows_array().map(|r| r.map(f64::to_bits))
                };
                assert_eq!(
                    bits(q.to_rotation_matrix_unit()),
                    bits(q.rotation_matrix_scaled(2.0, ScaledFactor::Second)),
                    "{q:?}"
                );
                let q32 = q.cast::<f32>();
                let bits = |m: RotationMatrix<f32>| {
                    m.as_mat3().to_rows_array().map(|r| r.map(f32::to_bits))
                };
                assert_eq!(
                    bits(q32.to_rotation_matrix_unit()),
                    bits(q32.rotation_matrix_scaled(2.0, ScaledFactor::Second)),
                    "{q32:?}"
                );
            }
        });
    }
}
