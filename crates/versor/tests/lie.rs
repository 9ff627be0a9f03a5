//! The Lie groups SO(3) and SE(3) against one law suite, as Sophus runs one `LieGroupTests<G>`
//! per group: the `LieGroup` trait below describes a group the way the suite needs it
//! (exp, log, compose, inverse, plus, minus, the adjoint, the Jacobians where the library has
//! them, the tangent dimension), and every law is one generic function run for SO(3)
//! (`Quat` / `Vec3` rotation vectors) and SE(3) (`RigidTransform` / `Twist`), in f32 and f64.
//!
//! The laws (Sola, Deray & Atchuthan 2018, "A micro Lie theory for state estimation in
//! robotics", arXiv:1812.01537v4, the reference of `src/lie/`):
//!
//! - `Log(Exp(v)) = v` on the ball `|theta| < pi`, `Exp(Log(X)) = X` including half turns, and
//!   `Exp(v)` equal to the matrix exponential of `hat(v)` (an independent reference: a Taylor
//!   series with scaling and squaring, in f64), with `vee(hat(v)) = v`;
//! - group axioms: identity, `X X^-1 = E`, associativity, `(XY)^-1 = Y^-1 X^-1`,
//!   `Exp(-v) = Exp(v)^-1`, `Exp(s v) Exp(t v) = Exp((s + t) v)`, the action a homomorphism;
//! - right plus and minus (eqs. 25, 26): `(X (+) v) (-) X = v` and `X (+) (Y (-) X) = Y`;
//! - the adjoint (eq. 29): `Exp(Ad_X v) = X Exp(v) X^-1` for finite `v`, `Ad_X` the
//!   derivative of that map at 0, `Ad_XY = Ad_X Ad_Y`, `Ad_X^-1 = (Ad_X)^-1`;
//! - the Jacobians of inverse and compose are `-Ad_X`, `Ad_Y^-1` and `I` (section 4.2) against
//!   finite differences, for every group (so they test the adjoint), and the library's own
//!   Jacobian functions where it has them (SO(3): right and left Jacobians and their inverses,
//!   eqs. 143-146, and those of compose, inverse, act, plus and minus) against finite
//!   differences, their products with their inverses, `Jr(-v) = Jl(v)` and
//!   `Jl(v) = Ad_Exp(v) Jr(v)`.
//!
//! Fixtures: random tangents at random angles in (0, pi), and the singular points: exactly 0,
//! 1e-300, 1e-15, 1e-8, both sides of both series thresholds of the precision under test
//! (`eps^(1/4)` and 1 radian, which SE(3) inherits through `V = Jl`), near pi (pi - 1e-3,
//! pi - 1e-6, pi - 1e-10) and, where a law holds there, exactly pi and beyond (4 radians).
//!
//! Group-specific checks follow the suite: the Gallego-Yezzi derivative of the Rodrigues map,
//! `Jr^T = Jl` and the rotation-matrix forms for SO(3); pure translations, the adjoint matrix,
//! screw interpolation and dual-quaternion ScLERP for SE(3); and swing-twist.
//!
//! The values under test are computed in the precision under test; the references (finite
//! differences, the matrix exponential, compositions) always in f64 (finite-difference step
//! `h`, error about `h^2 + eps / h`), so the f32 results are judged against an f64 reference.

mod common;

use core::fmt::Debug;

use common::{t, tol, MaxDiff};
use rand::{Rng, SeedableRng};
use versor::{DualQuat, Mat3, Quat, Real, RigidTransform, RotationVector, Twist, Vec3};

const PI: f64 = core::f64::consts::PI;

fn rng() -> rand::rngs::Xoshiro256PlusPlus {
    rand::rngs::Xoshiro256PlusPlus::seed_from_u64(0x005e_ed1e)
}

fn uniform(r: &mut impl Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * ((r.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
}

fn direction(r: &mut impl Rng) -> Vec3<f64> {
    loop {
        let v = Vec3::new(
            uniform(r, -1.0, 1.0),
            uniform(r, -1.0, 1.0),
            uniform(r, -1.0, 1.0),
        );
        let n = v.length();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

fn v3<T: Real>(v: Vec3<f64>) -> Vec3<T> {
    v.cast()
}

fn m64<T: Real>(m: Mat3<T>) -> Mat3<f64> {
    m.cast()
}

// ------------------------------------------------------------------------------------------
// Dense f64 vectors and matrices for the tangent spaces (dimension 3 or 6) and the matrix
// representations (3x3 or 4x4).

/// A tangent vector as f64 coordinates.
#[derive(Clone, Debug, PartialEq)]
struct Vector(Vec<f64>);

impl MaxDiff for Vector {
    fn max_diff(&self, o: &Self) -> f64 {
        assert_eq!(self.0.len(), o.0.len());
        self.0
            .iter()
            .zip(&o.0)
            .fold(0.0, |m: f64, (a, b)| m.max((a - b).abs()))
    }
}

impl Vector {
    fn norm(&self) -> f64 {
        self.0.iter().map(|x| x * x).sum::<f64>().sqrt()
    }
}

/// A square f64 matrix, row-major: `Matrix(rows)[i][j]`.
#[derive(Clone, Debug, PartialEq)]
struct Matrix(Vec<Vec<f64>>);

impl MaxDiff for Matrix {
    fn max_diff(&self, o: &Self) -> f64 {
        assert_eq!(self.0.len(), o.0.len());
        let mut m: f64 = 0.0;
        for (a, b) in self.0.iter().zip(&o.0) {
            for (x, y) in a.iter().zip(b) {
                m = m.max((x - y).abs());
                if x.is_nan() != y.is_nan() {
                    return f64::NAN;
                }
            }
        }
        m
    }
}

impl Matrix {
    fn identity(n: usize) -> Self {
        Self(
            (0..n)
                .map(|i| (0..n).map(|j| f64::from(i == j)).collect())
                .collect(),
        )
    }

    fn from_mat3<T: Real>(m: Mat3<T>) -> Self {
        Self(
            (0..3)
                .map(|i| (0..3).map(|j| m.get(i, j).to_f64()).collect())
                .collect(),
        )
    }

    /// The matrix whose column `j` is `cols[j]`.
    fn from_cols(cols: &[Vector]) -> Self {
        let n = cols[0].0.len();
        Self(
            (0..n)
                .map(|i| cols.iter().map(|c| c.0[i]).collect())
                .collect(),
        )
    }

    fn n(&self) -> usize {
        self.0.len()
    }

    fn mul(&self, o: &Self) -> Self {
        let n = self.n();
        Self(
            (0..n)
                .map(|i| {
                    (0..n)
                        .map(|j| (0..n).map(|k| self.0[i][k] * o.0[k][j]).sum())
                        .collect()
                })
                .collect(),
        )
    }

    fn apply(&self, v: &Vector) -> Vector {
        Vector(
            self.0
                .iter()
                .map(|row| row.iter().zip(&v.0).map(|(a, b)| a * b).sum())
                .collect(),
        )
    }

    fn scale(&self, s: f64) -> Self {
        Self(
            self.0
                .iter()
                .map(|r| r.iter().map(|x| x * s).collect())
                .collect(),
        )
    }

    fn add(&self, o: &Self) -> Self {
        Self(
            self.0
                .iter()
                .zip(&o.0)
                .map(|(a, b)| a.iter().zip(b).map(|(x, y)| x + y).collect())
                .collect(),
        )
    }

    fn max_abs(&self) -> f64 {
        self.0
            .iter()
            .flatten()
            .fold(0.0, |m: f64, x| m.max(x.abs()))
    }

    /// `e^A` by scaling and squaring: `(sum_k (A / 2^s)^k / k!)^(2^s)` with `|A| / 2^s <= 1/2`
    /// and 24 terms (truncation below `1e-30` relative), in f64. The independent reference for
    /// `Exp` (Sola et al. eqs. 10 and 23: `Exp(v) = exp(hat(v))`).
    fn exp(&self) -> Self {
        let n = self.n();
        let norm = self.max_abs() * n as f64;
        let mut s = 0;
        while norm / f64::from(1u32 << s) > 0.5 {
            s += 1;
        }
        let a = self.scale(1.0 / f64::from(1u32 << s));
        let mut term = Self::identity(n);
        let mut sum = Self::identity(n);
        for k in 1..24 {
            term = term.mul(&a).scale(1.0 / k as f64);
            sum = sum.add(&term);
        }
        for _ in 0..s {
            sum = sum.mul(&sum);
        }
        sum
    }
}

/// Central differences of a tangent-valued function of a tangent perturbation of dimension
/// `n`: column `i` is `(f(h e_i) - f(-h e_i)) / 2h`.
fn fd(n: usize, h: f64, f: impl Fn(&Vector) -> Vector) -> Matrix {
    let e = |i: usize, s: f64| Vector((0..n).map(|j| if i == j { s } else { 0.0 }).collect());
    let cols: Vec<Vector> = (0..n)
        .map(|i| {
            let (p, m) = (f(&e(i, h)), f(&e(i, -h)));
            Vector(
                p.0.iter()
                    .zip(&m.0)
                    .map(|(a, b)| (a - b) / (2.0 * h))
                    .collect(),
            )
        })
        .collect();
    Matrix::from_cols(&cols)
}

// ------------------------------------------------------------------------------------------
// The group description.

/// The Jacobians of `Exp` and `Log` at a tangent `v` (Sola et al. eqs. 41 and 44): `Jr`,
/// `Jl`, `Jr^-1`, `Jl^-1`, evaluated in the precision under test, as f64.
struct ExpJacobians {
    right: Matrix,
    left: Matrix,
    right_inverse: Matrix,
    left_inverse: Matrix,
}

/// A Lie group as the law suite sees it. Elements and tangents come in any precision `T`
/// (`G<T>`, `V<T>`); the suite computes the values under test in `T` and the references in f64.
/// The Jacobian functions return `None` where the library has no closed form for that group
/// (the suite then checks only the laws that follow from the adjoint).
trait LieGroup {
    /// The tangent dimension (degrees of freedom).
    const DOF: usize;
    /// Tolerance of `Log(Exp(v)) = v`, in units of `eps |v|` (relative to the tangent).
    const ROUND_TRIP_ULPS: f64;
    /// A group element.
    type G<T: Real>: Copy + Debug;
    /// A tangent vector.
    type V<T: Real>: Copy + Debug;

    fn exp<T: Real>(v: Self::V<T>) -> Self::G<T>;
    fn log<T: Real>(x: &Self::G<T>) -> Self::V<T>;
    fn identity<T: Real>() -> Self::G<T>;
    fn compose<T: Real>(a: &Self::G<T>, b: &Self::G<T>) -> Self::G<T>;
    fn inverse<T: Real>(a: &Self::G<T>) -> Self::G<T>;
    /// Right plus, `x Exp(v)` (eq. 25).
    fn plus<T: Real>(x: &Self::G<T>, v: Self::V<T>) -> Self::G<T>;
    /// Right minus, `Log(x^-1 y)` (eq. 26).
    fn minus<T: Real>(y: &Self::G<T>, x: &Self::G<T>) -> Self::V<T>;
    /// The adjoint matrix `Ad_x`, as f64.
    fn adjoint<T: Real>(x: &Self::G<T>) -> Matrix;
    /// The group action on a point (a rotation; a rigid motion).
    fn act<T: Real>(x: &Self::G<T>, p: Vec3<T>) -> Vec3<T>;
    /// `vee(hat(v))`, computed in `T`.
    fn hat_vee<T: Real>(v: Self::V<T>) -> Self::V<T>;
    /// The Lie-algebra matrix `hat(v)` of the library, as f64.
    fn hat(v: Self::V<f64>) -> Matrix;
    /// The faithful matrix representation of an element (3x3 rotation matrix; 4x4
    /// homogeneous matrix), as f64.
    fn matrix<T: Real>(x: &Self::G<T>) -> Matrix;
    /// The element's coordinates as stored, sign included (a quaternion and `-q` differ).
    fn coords<T: Real>(x: &Self::G<T>) -> Vector;
    fn cast<T: Real, U: Real>(x: &Self::G<T>) -> Self::G<U>;
    fn to_vector<T: Real>(v: Self::V<T>) -> Vector;
    fn from_vector<T: Real>(v: &Vector) -> Self::V<T>;
    /// The tangent with rotation vector `theta` and (SE(3)) linear part `rho`.
    fn tangent(rho: Vec3<f64>, theta: Vec3<f64>) -> Self::V<f64>;
    /// The rotation angle `|theta|` of a tangent.
    fn angle(v: Self::V<f64>) -> f64;

    fn exp_jacobians<T: Real>(v: Self::V<T>) -> Option<ExpJacobians>;
    /// `(a b, J_a, J_b)`.
    fn compose_jacobians<T: Real>(
        a: &Self::G<T>,
        b: &Self::G<T>,
    ) -> Option<(Self::G<T>, Matrix, Matrix)>;
    /// `(a^-1, J_a)`.
    fn inverse_jacobian<T: Real>(a: &Self::G<T>) -> Option<(Self::G<T>, Matrix)>;
    /// `(a p, J_a, J_p)`; `J_p` is 3x3.
    fn act_jacobians<T: Real>(a: &Self::G<T>, p: Vec3<T>) -> Option<(Vec3<T>, Matrix, Matrix)>;
    /// `(a (+) v, J_a, J_v)`.
    fn plus_jacobians<T: Real>(
        a: &Self::G<T>,
        v: Self::V<T>,
    ) -> Option<(Self::G<T>, Matrix, Matrix)>;
    /// `(y (-) x, J_y, J_x)`.
    fn minus_jacobians<T: Real>(
        y: &Self::G<T>,
        x: &Self::G<T>,
    ) -> Option<(Self::V<T>, Matrix, Matrix)>;
}

/// SO(3) as unit quaternions with rotation-vector tangents.
struct So3;

impl LieGroup for So3 {
    const DOF: usize = 3;
    const ROUND_TRIP_ULPS: f64 = 8.0;
    type G<T: Real> = Quat<T>;
    type V<T: Real> = Vec3<T>;

    fn exp<T: Real>(v: Vec3<T>) -> Quat<T> {
        Quat::exp(v)
    }
    fn log<T: Real>(x: &Quat<T>) -> Vec3<T> {
        x.log()
    }
    fn identity<T: Real>() -> Quat<T> {
        Quat::IDENTITY
    }
    fn compose<T: Real>(a: &Quat<T>, b: &Quat<T>) -> Quat<T> {
        *a * *b
    }
    fn inverse<T: Real>(a: &Quat<T>) -> Quat<T> {
        a.conjugate()
    }
    fn plus<T: Real>(x: &Quat<T>, v: Vec3<T>) -> Quat<T> {
        x.plus(v)
    }
    fn minus<T: Real>(y: &Quat<T>, x: &Quat<T>) -> Vec3<T> {
        y.minus(*x)
    }
    fn adjoint<T: Real>(x: &Quat<T>) -> Matrix {
        Matrix::from_mat3(x.adjoint())
    }
    fn act<T: Real>(x: &Quat<T>, p: Vec3<T>) -> Vec3<T> {
        *x * p
    }
    fn hat_vee<T: Real>(v: Vec3<T>) -> Vec3<T> {
        RotationVector::vee(&RotationVector::new(v).hat()).r
    }
    fn hat(v: Vec3<f64>) -> Matrix {
        Matrix::from_mat3(RotationVector::new(v).hat())
    }
    fn matrix<T: Real>(x: &Quat<T>) -> Matrix {
        Matrix::from_mat3(x.cast::<f64>().to_rotation_matrix().to_mat3())
    }
    fn coords<T: Real>(x: &Quat<T>) -> Vector {
        Vector([x.x, x.y, x.z, x.w].map(|c| c.to_f64()).to_vec())
    }
    fn cast<T: Real, U: Real>(x: &Quat<T>) -> Quat<U> {
        x.cast()
    }
    fn to_vector<T: Real>(v: Vec3<T>) -> Vector {
        Vector(v.to_array().map(|c| c.to_f64()).to_vec())
    }
    fn from_vector<T: Real>(v: &Vector) -> Vec3<T> {
        Vec3::new(t(v.0[0]), t(v.0[1]), t(v.0[2]))
    }
    fn tangent(_rho: Vec3<f64>, theta: Vec3<f64>) -> Vec3<f64> {
        theta
    }
    fn angle(v: Vec3<f64>) -> f64 {
        v.length()
    }

    fn exp_jacobians<T: Real>(v: Vec3<T>) -> Option<ExpJacobians> {
        let x = RotationVector::new(v);
        Some(ExpJacobians {
            right: Matrix::from_mat3(x.right_jacobian()),
            left: Matrix::from_mat3(x.left_jacobian()),
            right_inverse: Matrix::from_mat3(x.right_jacobian_inverse()),
            left_inverse: Matrix::from_mat3(x.left_jacobian_inverse()),
        })
    }
    fn compose_jacobians<T: Real>(a: &Quat<T>, b: &Quat<T>) -> Option<(Quat<T>, Matrix, Matrix)> {
        let (c, ja, jb) = a.compose_jacobians(*b);
        Some((c, Matrix::from_mat3(ja), Matrix::from_mat3(jb)))
    }
    fn inverse_jacobian<T: Real>(a: &Quat<T>) -> Option<(Quat<T>, Matrix)> {
        let (i, j) = a.inverse_jacobian();
        Some((i, Matrix::from_mat3(j)))
    }
    fn act_jacobians<T: Real>(a: &Quat<T>, p: Vec3<T>) -> Option<(Vec3<T>, Matrix, Matrix)> {
        let (w, ja, jp) = a.rotate_jacobians(p);
        Some((w, Matrix::from_mat3(ja), Matrix::from_mat3(jp)))
    }
    fn plus_jacobians<T: Real>(a: &Quat<T>, v: Vec3<T>) -> Option<(Quat<T>, Matrix, Matrix)> {
        let (p, ja, jv) = a.plus_jacobians(v);
        Some((p, Matrix::from_mat3(ja), Matrix::from_mat3(jv)))
    }
    fn minus_jacobians<T: Real>(y: &Quat<T>, x: &Quat<T>) -> Option<(Vec3<T>, Matrix, Matrix)> {
        let (m, jy, jx) = y.minus_jacobians(*x);
        Some((m, Matrix::from_mat3(jy), Matrix::from_mat3(jx)))
    }
}

/// SE(3) as rigid transforms (unit quaternion and translation) with twists `(rho, theta)`.
/// versor has no closed-form SE(3) Jacobians, so only the adjoint-based laws check derivatives.
struct Se3;

impl LieGroup for Se3 {
    const DOF: usize = 6;
    const ROUND_TRIP_ULPS: f64 = 4.0;
    type G<T: Real> = RigidTransform<T>;
    type V<T: Real> = Twist<T>;

    fn exp<T: Real>(v: Twist<T>) -> RigidTransform<T> {
        RigidTransform::exp(v)
    }
    fn log<T: Real>(x: &RigidTransform<T>) -> Twist<T> {
        x.log()
    }
    fn identity<T: Real>() -> RigidTransform<T> {
        RigidTransform::IDENTITY
    }
    fn compose<T: Real>(a: &RigidTransform<T>, b: &RigidTransform<T>) -> RigidTransform<T> {
        *a * *b
    }
    fn inverse<T: Real>(a: &RigidTransform<T>) -> RigidTransform<T> {
        a.inverse()
    }
    fn plus<T: Real>(x: &RigidTransform<T>, v: Twist<T>) -> RigidTransform<T> {
        x.plus(v)
    }
    fn minus<T: Real>(y: &RigidTransform<T>, x: &RigidTransform<T>) -> Twist<T> {
        y.minus(x)
    }
    fn adjoint<T: Real>(x: &RigidTransform<T>) -> Matrix {
        Matrix(
            x.adjoint()
                .iter()
                .map(|r| r.map(|c| c.to_f64()).to_vec())
                .collect(),
        )
    }
    fn act<T: Real>(x: &RigidTransform<T>, p: Vec3<T>) -> Vec3<T> {
        x.transform_point(p)
    }
    fn hat_vee<T: Real>(v: Twist<T>) -> Twist<T> {
        Twist::vee(&v.hat())
    }
    fn hat(v: Twist<f64>) -> Matrix {
        let m = v.hat();
        Matrix(
            (0..4)
                .map(|i| (0..4).map(|j| m.get(i, j)).collect())
                .collect(),
        )
    }
    fn matrix<T: Real>(x: &RigidTransform<T>) -> Matrix {
        let m = x.cast::<f64>().to_mat4();
        Matrix(
            (0..4)
                .map(|i| (0..4).map(|j| m.get(i, j)).collect())
                .collect(),
        )
    }
    fn coords<T: Real>(x: &RigidTransform<T>) -> Vector {
        let (q, p) = (x.rotation, x.translation);
        Vector(
            [q.x, q.y, q.z, q.w, p.x, p.y, p.z]
                .map(|c| c.to_f64())
                .to_vec(),
        )
    }
    fn cast<T: Real, U: Real>(x: &RigidTransform<T>) -> RigidTransform<U> {
        x.cast()
    }
    fn to_vector<T: Real>(v: Twist<T>) -> Vector {
        Vector(v.to_array().map(|c| c.to_f64()).to_vec())
    }
    fn from_vector<T: Real>(v: &Vector) -> Twist<T> {
        Twist::from_array(core::array::from_fn(|i| t(v.0[i])))
    }
    fn tangent(rho: Vec3<f64>, theta: Vec3<f64>) -> Twist<f64> {
        Twist::new(rho, theta)
    }
    fn angle(v: Twist<f64>) -> f64 {
        v.angular.length()
    }

    fn exp_jacobians<T: Real>(_: Twist<T>) -> Option<ExpJacobians> {
        None
    }
    fn compose_jacobians<T: Real>(
        _: &RigidTransform<T>,
        _: &RigidTransform<T>,
    ) -> Option<(RigidTransform<T>, Matrix, Matrix)> {
        None
    }
    fn inverse_jacobian<T: Real>(_: &RigidTransform<T>) -> Option<(RigidTransform<T>, Matrix)> {
        None
    }
    fn act_jacobians<T: Real>(
        _: &RigidTransform<T>,
        _: Vec3<T>,
    ) -> Option<(Vec3<T>, Matrix, Matrix)> {
        None
    }
    fn plus_jacobians<T: Real>(
        _: &RigidTransform<T>,
        _: Twist<T>,
    ) -> Option<(RigidTransform<T>, Matrix, Matrix)> {
        None
    }
    fn minus_jacobians<T: Real>(
        _: &RigidTransform<T>,
        _: &RigidTransform<T>,
    ) -> Option<(Twist<T>, Matrix, Matrix)> {
        None
    }
}

// ------------------------------------------------------------------------------------------
// Fixtures.

/// `theta` moved to the nearest vector that `T` represents exactly, and, if it is inside the
/// ball `|theta| < pi` in f64 but not once rounded to `T` (f32's pi rounds up), shrunk by ulps
/// until its length computed in `T` is below pi: so a fixture "just below a half turn" stays
/// below it in both precisions.
fn in_precision<T: Real>(theta: Vec3<f64>) -> Vec3<f64> {
    let mut v = v3::<T>(theta);
    if theta.length() < PI {
        while v.length().to_f64() >= PI {
            v *= T::ONE - T::EPSILON;
        }
    }
    v.cast()
}

/// The Jacobian fixtures: `(v, h, ftol)`, a tangent, the finite-difference step and the
/// finite-difference tolerance in f64.
///
/// Rotation parts: random directions at random angles in (0, pi), exactly 0, 1e-8, near pi
/// (pi - 1e-3, and pi - 1e-6 with a step small enough to stay inside the ball), both sides of
/// both series thresholds of `T` (`eps^(1/4)` and 1 radian); with `beyond_pi`, also exactly pi
/// and 4 radians (for the laws of `Exp`, which hold everywhere). Linear parts (SE(3)) random,
/// of length up to 3.
fn tangents<G: LieGroup, T: Real>(beyond_pi: bool) -> Vec<(G::V<f64>, f64, f64)> {
    let mut r = rng();
    let mut out = Vec::new();
    let mut push = |r: &mut rand::rngs::Xoshiro256PlusPlus, theta: Vec3<f64>, h, ftol| {
        let rho = direction(r) * uniform(r, 0.0, 3.0);
        out.push((
            G::tangent(v3::<T>(rho).cast(), in_precision::<T>(theta)),
            h,
            ftol,
        ));
    };
    for _ in 0..20 {
        let theta = direction(&mut r) * uniform(&mut r, 0.0, PI - 0.01);
        push(&mut r, theta, 1e-5, 1e-9);
    }
    let t_b = RotationVector::<T>::series_threshold().to_f64();
    let t_c = RotationVector::<T>::jacobian_series_threshold().to_f64();
    let mut angles = vec![
        (0.0, 1e-5, 1e-9),
        (1e-8, 1e-5, 1e-9),
        (PI - 1e-3, 1e-5, 1e-9),
        (PI - 1e-6, 1e-8, 1e-6),
    ];
    for k in [1.0 - 1e-3, 1.0 - 1e-9, 1.0 + 1e-9, 1.0 + 1e-3] {
        angles.push((t_b * k, 1e-6, 1e-9));
        angles.push((t_c * k, 1e-5, 1e-9));
    }
    if beyond_pi {
        angles.push((PI, 1e-5, 1e-9));
        angles.push((4.0, 1e-5, 1e-9));
    }
    for (angle, h, ftol) in angles {
        let theta = direction(&mut r) * angle;
        push(&mut r, theta, h, ftol);
    }
    out
}

/// The round-trip fixtures, all inside the ball `|theta| < pi`: 50 random angles in
/// (0, pi), exactly 0, 1e-300 (its square underflows), 1e-15, 1e-9, 1e-8, 1e-4, 1 radian, both
/// sides of both series thresholds, pi - 1e-6, pi - 1e-7 and pi - 1e-10; linear parts (SE(3))
/// of random length up to 3, and zero and tiny ones.
fn ball_tangents<G: LieGroup, T: Real>() -> Vec<G::V<f64>> {
    let mut r = rng();
    let mut angles: Vec<f64> = (0..50).map(|_| uniform(&mut r, 0.0, PI)).collect();
    angles.extend([0.0, 1e-300, 1e-15, 1e-9, 1e-8, 1e-4, 1.0]);
    angles.extend([PI - 1e-6, PI - 1e-7, PI - 1e-10]);
    for threshold in [
        RotationVector::<T>::series_threshold().to_f64(),
        RotationVector::<T>::jacobian_series_threshold().to_f64(),
    ] {
        angles.extend([threshold * (1.0 - 1e-9), threshold * (1.0 + 1e-9)]);
    }
    let mut out = Vec::new();
    for (k, angle) in angles.into_iter().enumerate() {
        let theta = in_precision::<T>(direction(&mut r) * angle);
        let rho = match k % 5 {
            0 => Vec3::ZERO,
            1 => direction(&mut r) * 1e-200,
            _ => direction(&mut r) * uniform(&mut r, 0.0, 3.0),
        };
        out.push(G::tangent(v3::<T>(rho).cast(), theta));
    }
    out
}

/// A random element: rotation angle up to 3 radians, translation (SE(3)) up to 3.
fn element<G: LieGroup>(r: &mut impl Rng) -> G::G<f64> {
    let rho = direction(r) * uniform(r, 0.0, 3.0);
    let theta = direction(r) * uniform(r, 0.0, 3.0);
    G::exp(G::tangent(rho, theta))
}

/// The half turns: `Exp` of rotation vectors of length exactly pi in `T` (about x, y, z and a
/// random axis), with random linear parts.
fn half_turns<G: LieGroup, T: Real>() -> Vec<G::V<f64>> {
    let mut r = rng();
    let pi = t::<T>(PI).to_f64();
    let mut axes = vec![Vec3::X, Vec3::Y, Vec3::Z];
    axes.push(direction(&mut r));
    axes.into_iter()
        .map(|a| G::tangent(direction(&mut r), v3::<T>(a * pi).cast()))
        .collect()
}

fn add(a: &Vector, b: &Vector) -> Vector {
    Vector(a.0.iter().zip(&b.0).map(|(x, y)| x + y).collect())
}

fn neg(a: &Vector) -> Vector {
    Vector(a.0.iter().map(|x| -x).collect())
}

/// The tolerance of an analytic Jacobian in `T` against an f64 finite difference with the f64
/// tolerance `fd`: f32 adds its own rounding (and that of casting the point to f32).
fn jac_tol<T: Real>(fd: f64) -> f64 {
    fd.max(tol::<T>(16.0))
}

// ------------------------------------------------------------------------------------------
// The laws.

/// `Log(Exp(v)) = v` to `ROUND_TRIP_ULPS eps |v|` on the ball (relative to the tangent, so
/// also at 1e-300); `Exp(Log(X)) = X` at the half turns, where `Log` has length pi.
fn exp_log_round_trip<G: LieGroup, T: Real>() {
    for v in ball_tangents::<G, T>() {
        let vt = G::from_vector::<T>(&G::to_vector(v));
        let back = G::to_vector(G::log(&G::exp(vt)));
        let want = G::to_vector(vt);
        let e = tol::<T>(G::ROUND_TRIP_ULPS) * want.norm().max(1e-300);
        assert_close!(back, want, e, "Log(Exp(v)) at {v:?}");
    }
    for v in half_turns::<G, T>() {
        let x = G::exp(G::from_vector::<T>(&G::to_vector(v)));
        let log = G::from_vector::<f64>(&G::to_vector(G::log(&x)));
        assert_close!(G::angle(log), PI, tol::<T>(4.0), "|Log| at {v:?}");
        let back = G::exp(G::from_vector::<T>(&G::to_vector(log)));
        let e = tol::<T>(2.0) * (1.0 + G::to_vector(v).norm());
        assert_close!(G::matrix(&back), G::matrix(&x), e, "Exp(Log(X))");
    }
}

/// `Exp(v)` is the matrix exponential of `hat(v)` (eqs. 10 and 23; reference in f64, scaling and
/// squaring), everywhere including exactly pi and beyond; `vee(hat(v)) = v` exactly.
fn exp_is_the_matrix_exponential<G: LieGroup, T: Real>() {
    for (v, _, _) in tangents::<G, T>(true) {
        let vt = G::from_vector::<T>(&G::to_vector(v));
        let v64 = G::from_vector::<f64>(&G::to_vector(vt));
        let want = G::hat(v64).exp();
        let e = tol::<T>(8.0) * (1.0 + G::to_vector(v64).norm());
        assert_close!(G::matrix(&G::exp(vt)), want, e, "Exp at {v:?}");
        assert_eq!(G::to_vector(G::hat_vee(vt)), G::to_vector(vt));
    }
}

/// Identity, inverse, associativity, `(ab)^-1 = b^-1 a^-1`, `Exp(-v) = Exp(v)^-1`,
/// `Exp(s v) Exp(u v) = Exp((s + u) v)`, the action a homomorphism; and the products and
/// inverses in `T` against f64.
fn group_axioms<G: LieGroup, T: Real>() {
    let mut r = rng();
    for _ in 0..40 {
        let (a, b, c) = (
            element::<G>(&mut r),
            element::<G>(&mut r),
            element::<G>(&mut r),
        );
        let (at, bt, ct) = (
            G::cast::<f64, T>(&a),
            G::cast::<f64, T>(&b),
            G::cast::<f64, T>(&c),
        );
        let e = tol::<T>(32.0); // 32 ulps: translations reach about 9 after two products
        let id = G::identity::<T>();
        assert_eq!(G::coords(&G::compose(&id, &at)), G::coords(&at));
        assert_eq!(G::coords(&G::compose(&at, &id)), G::coords(&at));
        let one = G::compose(&at, &G::inverse(&at));
        assert_close!(G::matrix(&one), G::matrix(&id), e, "a a^-1");
        let back = G::inverse(&G::inverse(&at));
        assert_close!(G::coords(&back), G::coords(&at), e, "(a^-1)^-1");
        let left = G::compose(&G::compose(&at, &bt), &ct);
        let right = G::compose(&at, &G::compose(&bt, &ct));
        assert_close!(G::coords(&left), G::coords(&right), e, "(ab)c");
        let inv = G::inverse(&G::compose(&at, &bt));
        let inv2 = G::compose(&G::inverse(&bt), &G::inverse(&at));
        assert_close!(G::coords(&inv), G::coords(&inv2), e, "(ab)^-1");
        // The products and inverses in T against f64.
        let ab = G::coords(&G::compose(&a, &b));
        assert_close!(G::coords(&G::compose(&at, &bt)), ab, tol::<T>(8.0));
        let ia = G::coords(&G::inverse(&a));
        assert_close!(
            G::coords(&G::inverse(&at)),
            ia,
            tol::<T>(2.0) * ia.0.iter().fold(1.0, |m: f64, x| m.max(x.abs()))
        );
        // One-parameter subgroups.
        let v = G::log(&at);
        let vv = G::to_vector(v);
        let scaled = |s: f64| G::from_vector::<T>(&Vector(vv.0.iter().map(|x| x * s).collect()));
        let e = tol::<T>(4.0) * (1.0 + vv.norm());
        let minus = G::exp(G::from_vector::<T>(&neg(&vv)));
        let inv = G::inverse(&G::exp(v));
        assert_close!(G::matrix(&minus), G::matrix(&inv), e, "Exp(-v)");
        let sum = G::compose(&G::exp(scaled(0.3)), &G::exp(scaled(0.5)));
        let want = G::exp(scaled(0.8));
        assert_close!(G::matrix(&sum), G::matrix(&want), e, "Exp(s v) Exp(u v)");
        // The action: identity, homomorphism, inverse.
        let p = v3::<T>(direction(&mut r) * uniform(&mut r, 0.1, 5.0));
        assert_eq!(G::act(&id, p), p);
        let e = tol::<T>(2.0) * 16.0;
        let ab_p = G::act(&G::compose(&at, &bt), p);
        assert_close!(ab_p, G::act(&at, G::act(&bt, p)), e, "(ab) p");
        assert_close!(G::act(&G::inverse(&at), G::act(&at, p)), p, e, "a^-1 a p");
    }
}

/// Right plus and minus invert each other: `(X (+) v) (-) X = v` on the ball and
/// `X (+) (Y (-) X) = Y`.
fn plus_minus<G: LieGroup, T: Real>() {
    let mut r = rng();
    for v in ball_tangents::<G, T>() {
        let vt = G::from_vector::<T>(&G::to_vector(v));
        let a = G::cast::<f64, T>(&G::exp(G::tangent(direction(&mut r), direction(&mut r))));
        let e = tol::<T>(4.0) * (1.0 + G::to_vector(v).norm());
        let back = G::to_vector(G::minus(&G::plus(&a, vt), &a));
        assert_close!(back, G::to_vector(vt), e, "(X (+) v) (-) X at {v:?}");
        let y = G::cast::<f64, T>(&element::<G>(&mut r));
        let there = G::plus(&a, G::minus(&y, &a));
        assert_close!(
            G::matrix(&there),
            G::matrix(&y),
            tol::<T>(16.0),
            "X (+) (Y (-) X)"
        );
    }
}

/// The adjoint: `Exp(Ad_X v) = X Exp(v) X^-1` for every fixture (not only small ones),
/// `Ad_X` the derivative of `v -> Log(X Exp(v) X^-1)` at 0 (finite differences), `Ad_E = I`,
/// `Ad_XY = Ad_X Ad_Y`, `Ad_X^-1 Ad_X = I`.
fn adjoint_laws<G: LieGroup, T: Real>() {
    let mut r = rng();
    let n = G::DOF;
    assert_eq!(G::adjoint(&G::identity::<T>()), Matrix::identity(n));
    for (v, h, ftol) in tangents::<G, T>(true) {
        let x = element::<G>(&mut r);
        let y = G::cast::<f64, T>(&element::<G>(&mut r));
        let xt = G::cast::<f64, T>(&x);
        let ad = G::adjoint(&xt);
        let scale = ad.max_abs();
        // Exp(Ad v) = X Exp(v) X^-1, with Ad v in f64 from the T matrix.
        let vt = G::from_vector::<T>(&G::to_vector(v));
        let conj = G::compose(&G::compose(&xt, &G::exp(vt)), &G::inverse(&xt));
        let moved = G::exp(G::from_vector::<T>(&ad.apply(&G::to_vector(vt))));
        let e = tol::<T>(8.0) * (1.0 + scale) * (1.0 + G::to_vector(v).norm());
        assert_close!(G::matrix(&moved), G::matrix(&conj), e, "Exp(Ad v) at {v:?}");
        // The derivative of the conjugation at the identity.
        let num = fd(n, h, |d| {
            let d = G::exp(G::from_vector::<f64>(d));
            G::to_vector(G::log(&G::compose(&G::compose(&x, &d), &G::inverse(&x))))
        });
        let e = jac_tol::<T>(ftol) * (1.0 + scale);
        assert_close!(ad, num, e, "Ad vs finite differences");
        // Products and inverses.
        let e = tol::<T>(16.0) * (1.0 + scale) * (1.0 + scale);
        let xy = G::adjoint(&G::compose(&xt, &y));
        assert_close!(xy, ad.mul(&G::adjoint(&y)), e, "Ad_XY");
        let one = G::adjoint(&G::inverse(&xt)).mul(&ad);
        assert_close!(one, Matrix::identity(n), e, "Ad_X^-1 Ad_X");
    }
}

/// The right and left Jacobians of `Exp` and their inverses (eqs. 41 and 44) against finite
/// differences: `Exp(v + d) = Exp(v) Exp(Jr d)`, `Exp(v + d) = Exp(Jl d) Exp(v)`,
/// `Log(X Exp(d)) = v + Jr^-1 d`, `Log(Exp(d) X) = v + Jl^-1 d` (on the ball), the products
/// `Jr Jr^-1 = Jl Jl^-1 = I`, `Jr(-v) = Jl(v)` and `Jl(v) = Ad_Exp(v) Jr(v)`.
fn exp_jacobians<G: LieGroup, T: Real>() {
    let n = G::DOF;
    for (v, h, ftol) in tangents::<G, T>(true) {
        let vt = G::from_vector::<T>(&G::to_vector(v));
        let j = G::exp_jacobians(vt).expect("the group has Jacobians");
        let x = G::exp(v);
        let vv = G::to_vector(v);
        let jt = jac_tol::<T>(ftol);
        let exp_at = |d: &Vector| G::exp(G::from_vector::<f64>(&add(&vv, d)));
        let num = fd(n, h, |d| G::to_vector(G::minus(&exp_at(d), &x)));
        assert_close!(j.right, num, jt, "Jr at {v:?}");
        let num = fd(n, h, |d| {
            G::to_vector(G::log(&G::compose(&exp_at(d), &G::inverse(&x))))
        });
        assert_close!(j.left, num, jt, "Jl at {v:?}");
        if G::angle(v) < PI {
            let num = fd(n, h, |d| {
                G::to_vector(G::log(&G::compose(&x, &G::exp(G::from_vector::<f64>(d)))))
            });
            assert_close!(j.right_inverse, num, jt, "Jr^-1 at {v:?}");
            let num = fd(n, h, |d| {
                G::to_vector(G::log(&G::compose(&G::exp(G::from_vector::<f64>(d)), &x)))
            });
            assert_close!(j.left_inverse, num, jt, "Jl^-1 at {v:?}");
            let i = Matrix::identity(n);
            let e = tol::<T>(32.0);
            assert_close!(j.right.mul(&j.right_inverse), i, e, "Jr Jr^-1 at {v:?}");
            assert_close!(j.left.mul(&j.left_inverse), i, e, "Jl Jl^-1 at {v:?}");
        }
        let minus = G::exp_jacobians(G::from_vector::<T>(&neg(&G::to_vector(vt)))).unwrap();
        assert_close!(minus.right, j.left, tol::<T>(4.0), "Jr(-v) at {v:?}");
        let moved = G::adjoint(&G::exp(vt)).mul(&j.right);
        assert_close!(moved, j.left, tol::<T>(16.0), "Ad Jr at {v:?}");
    }
}

/// The Jacobians of the group operations against finite differences (right Jacobians,
/// eq. 41). For every group: `J_a(a^-1) = -Ad_a`, `J_a(ab) = Ad_b^-1`, `J_b(ab) = I`
/// (section 4.2) and `J_a(a (+) v) = Ad_Exp(v)^-1`. Where the library has its own
/// Jacobian functions, their values and Jacobians too: compose, inverse, the action, plus,
/// and minus (on the ball).
fn operation_jacobians<G: LieGroup, T: Real>() {
    let mut r = rng();
    let n = G::DOF;
    let from = |d: &Vector| G::from_vector::<f64>(d);
    for (v, h, ftol) in tangents::<G, T>(false) {
        let (a, b) = (element::<G>(&mut r), element::<G>(&mut r));
        let p = direction(&mut r) * uniform(&mut r, 0.1, 5.0);
        let (at, bt, vt) = (
            G::cast::<f64, T>(&a),
            G::cast::<f64, T>(&b),
            G::from_vector::<T>(&G::to_vector(v)),
        );
        let jt = |m: &Matrix| jac_tol::<T>(ftol) * m.max_abs().max(1.0);
        let ab = G::compose(&a, &b);
        let j_ab_a = fd(n, h, |d| {
            G::to_vector(G::minus(&G::compose(&G::plus(&a, from(d)), &b), &ab))
        });
        let j_ab_b = fd(n, h, |d| {
            G::to_vector(G::minus(&G::compose(&a, &G::plus(&b, from(d))), &ab))
        });
        let ia = G::inverse(&a);
        let j_inv = fd(n, h, |d| {
            G::to_vector(G::minus(&G::inverse(&G::plus(&a, from(d))), &ia))
        });
        let ap = G::plus(&a, v);
        let j_plus_a = fd(n, h, |d| {
            G::to_vector(G::minus(&G::plus(&G::plus(&a, from(d)), v), &ap))
        });
        let vv = G::to_vector(v);
        let j_plus_v = fd(n, h, |d| {
            G::to_vector(G::minus(&G::plus(&a, from(&add(&vv, d))), &ap))
        });
        // The laws of every group, through the adjoint.
        let ad_b_inv = G::adjoint(&G::inverse(&bt));
        assert_close!(ad_b_inv, j_ab_a, jt(&j_ab_a), "J_a(ab)");
        assert_close!(Matrix::identity(n), j_ab_b, jt(&j_ab_b), "J_b(ab)");
        let minus_ad = G::adjoint(&at).scale(-1.0);
        assert_close!(minus_ad, j_inv, jt(&j_inv), "J(a^-1)");
        let ad_exp_inv = G::adjoint(&G::inverse(&G::exp(vt)));
        assert_close!(ad_exp_inv, j_plus_a, jt(&j_plus_a), "J_a(a (+) v) {v:?}");
        // The library's Jacobian functions.
        if let Some((c, ja, jb)) = G::compose_jacobians(&at, &bt) {
            assert_close!(G::coords(&c), G::coords(&ab), tol::<T>(8.0), "compose");
            assert_close!(ja, j_ab_a, jt(&j_ab_a), "compose/a");
            assert_close!(jb, j_ab_b, jt(&j_ab_b), "compose/b");
        }
        if let Some((inv, ji)) = G::inverse_jacobian(&at) {
            assert_close!(G::coords(&inv), G::coords(&ia), tol::<T>(2.0), "inverse");
            assert_close!(ji, j_inv, jt(&j_inv), "inverse");
        }
        if let Some((w, ja, jp)) = G::act_jacobians(&at, v3::<T>(p)) {
            assert_close!(w.cast::<f64>(), G::act(&a, p), tol::<T>(32.0), "act");
            let num = fd(n, h, |d| {
                let q = G::act(&G::plus(&a, from(d)), p);
                Vector(q.to_array().to_vec())
            });
            assert_close!(ja, num, jt(&num), "act/a");
            let num = fd(3, h, |d| {
                let q = G::act(&a, p + Vec3::new(d.0[0], d.0[1], d.0[2]));
                Vector(q.to_array().to_vec())
            });
            assert_close!(jp, num, jt(&num), "act/p");
        }
        if let Some((x, ja, jv)) = G::plus_jacobians(&at, vt) {
            let e = tol::<T>(16.0);
            assert_close!(G::matrix(&x), G::matrix(&ap), e, "plus {v:?}");
            assert_close!(ja, j_plus_a, jt(&j_plus_a), "plus/a {v:?}");
            assert_close!(jv, j_plus_v, jt(&j_plus_v), "plus/v {v:?}");
        }
        if G::angle(v) < PI {
            // At y = a (+) v, so that y (-) a = v.
            let y = ap;
            if let Some((m, jy, ja)) = G::minus_jacobians(&G::cast::<f64, T>(&y), &at) {
                let e = tol::<T>(4.0) * (1.0 + vv.norm());
                assert_close!(G::to_vector(m), vv, e, "minus value {v:?}");
                let num = fd(n, h, |d| G::to_vector(G::minus(&G::plus(&y, from(d)), &a)));
                assert_close!(jy, num, jt(&num), "minus/y {v:?}");
                let num = fd(n, h, |d| G::to_vector(G::minus(&y, &G::plus(&a, from(d)))));
                assert_close!(ja, num, jt(&num), "minus/x {v:?}");
            }
        }
    }
}

/// One module per group, one test per law and precision: `so3::f64::adjoint_laws`.
macro_rules! lie_group_suite {
    ($group:ident: $G:ty => [$($law:ident),* $(,)?]) => {
        mod $group {
            mod f32 {
                $( #[test] fn $law() { crate::$law::<$G, f32>() } )*
            }
            mod f64 {
                $( #[test] fn $law() { crate::$law::<$G, f64>() } )*
            }
        }
    };
}

lie_group_suite!(so3: crate::So3 => [
    exp_log_round_trip,
    exp_is_the_matrix_exponential,
    group_axioms,
    plus_minus,
    adjoint_laws,
    exp_jacobians,
    operation_jacobians,
]);

// versor has no closed-form SE(3) Jacobians of Exp: `exp_jacobians` would have nothing to test.
lie_group_suite!(se3: crate::Se3 => [
    exp_log_round_trip,
    exp_is_the_matrix_exponential,
    group_axioms,
    plus_minus,
    adjoint_laws,
    operation_jacobians,
]);

// ------------------------------------------------------------------------------------------
// SO(3) only.

/// The Gallego-Yezzi derivative of the Rodrigues map (additive perturbations of the rotation
/// vector), `Jr^T = Jl` (true of SO(3), not of SE(3)), and the rotation-matrix forms of
/// exp, log, plus and minus against the quaternion ones.
fn so3_specific<T: Real>() {
    for (tau, h, ftol) in tangents::<So3, T>(true) {
        let x = RotationVector::new(v3::<T>(tau));
        let jt = jac_tol::<T>(ftol);
        let dr = x.rotation_matrix_derivatives();
        for i in 0..3 {
            let ei = Vec3::unit(i) * h;
            let num = (Quat::exp(tau + ei).to_rotation_matrix().to_mat3()
                - Quat::exp(tau - ei).to_rotation_matrix().to_mat3())
                * (0.5 / h);
            assert_close!(m64(dr[i]), num, jt, "dR/dtau_{i} at {tau:?}");
        }
        assert_close!(
            x.right_jacobian().transpose(),
            x.left_jacobian(),
            tol::<T>(4.0)
        );
    }
    let mut r = rng();
    for tau in ball_tangents::<So3, T>() {
        let tau = v3::<T>(tau);
        let m = versor::RotationMatrix::exp(tau);
        assert_close!(m.log(), tau, tol::<T>(16.0), "{tau:?}");
        let q = Quat::exp(tau);
        assert_close!(m, q.to_rotation_matrix(), tol::<T>(4.0), "{tau:?}");
        let a = Quat::exp(v3::<T>(direction(&mut r)));
        let ma = a.to_rotation_matrix();
        assert_close!(
            ma.plus(tau),
            a.plus(tau).to_rotation_matrix(),
            tol::<T>(16.0)
        );
        assert_close!(ma.plus(tau).minus(&ma), tau, tol::<T>(32.0), "{tau:?}");
        assert_close!(ma.adjoint(), a.adjoint(), tol::<T>(4.0));
    }
}

// ------------------------------------------------------------------------------------------
// SE(3) only.

/// A pure translation is its own exponential, exactly; the adjoint matrix times a twist is
/// `adjoint_apply`; hat puts 0 in the corner.
fn se3_specific<T: Real>() {
    let p = Twist::new(v3::<T>(Vec3::new(1.0, 2.0, 3.0)), Vec3::ZERO);
    let x = RigidTransform::exp(p);
    assert_eq!(x.translation, p.linear);
    assert_eq!(x.rotation, Quat::IDENTITY);
    assert_eq!(x.log(), p);
    assert_eq!(p.hat().get(3, 3), T::ZERO);
    // One screw, and the adjoint identity at a small twist, to a few ulps.
    let tau = Twist::new(
        v3::<T>(Vec3::new(0.3, -1.0, 2.0)),
        v3::<T>(Vec3::new(0.5, 0.1, -0.7)),
    );
    assert_close!(
        RigidTransform::exp(tau).log().max_abs_diff(tau).to_f64(),
        0.0,
        tol::<T>(4.0)
    );
    let x = RigidTransform::new(
        Quat::from_axis_angle(v3::<T>(Vec3::new(1.0, -1.0, 2.0)), t(0.9)).unwrap(),
        v3::<T>(Vec3::new(0.4, 1.5, -0.3)),
    );
    let small = Twist::new(
        v3::<T>(Vec3::new(1e-3, -2e-3, 5e-4)),
        v3::<T>(Vec3::new(2e-3, 1e-3, -1e-3)),
    );
    let lhs = x * RigidTransform::exp(small);
    let rhs = RigidTransform::exp(x.adjoint_apply(small)) * x;
    assert_close!(lhs.max_abs_diff(&rhs).to_f64(), 0.0, tol::<T>(4.0));
    let ad = Se3::adjoint(&x).apply(&Se3::to_vector(small));
    assert_close!(
        Se3::to_vector(x.adjoint_apply(small)),
        ad,
        tol::<T>(4.0) * 1e-3
    );
    let mut r = rng();
    for (tau, _, _) in tangents::<Se3, T>(true) {
        let x = element::<Se3>(&mut r).cast::<T>();
        let tau = Twist::<T>::from_array(tau.to_array().map(t));
        let ad = Se3::adjoint(&x);
        let v = Se3::to_vector(tau);
        let e = tol::<T>(8.0) * ad.max_abs() * v.norm();
        assert_close!(
            Se3::to_vector(x.adjoint_apply(tau)),
            ad.apply(&v),
            e,
            "{tau:?}"
        );
    }
}

/// Screw interpolation: endpoints, equal steps give equal relative motions, and
/// dual-quaternion ScLERP is the same curve.
fn se3_screws<T: Real>() {
    let mut r = rng();
    for k in 0..40 {
        let angle = match k {
            0 => 0.0,
            1 => 1e-9,
            2 => PI - 1e-6,
            _ => uniform(&mut r, 0.0, PI - 1e-3),
        };
        let tau = Twist::new(
            v3::<T>(direction(&mut r) * uniform(&mut r, 0.0, 3.0)),
            v3::<T>(in_precision::<T>(direction(&mut r) * angle)),
        );
        let x = RigidTransform::exp(tau);
        let a = RigidTransform::exp(Twist::new(
            v3::<T>(direction(&mut r)),
            v3::<T>(direction(&mut r)),
        ));
        let b = a * x;
        assert_eq!(a.screw_interpolate(&b, T::ZERO), a);
        let end = a.screw_interpolate(&b, T::ONE);
        assert_close!(end.max_abs_diff(&b).to_f64(), 0.0, tol::<T>(64.0));
        let s1 = a.screw_interpolate(&b, t(0.25));
        let s2 = a.screw_interpolate(&b, t(0.5));
        let d1 = s1.minus(&a);
        let d2 = s2.minus(&s1);
        assert_close!(d1.max_abs_diff(d2).to_f64(), 0.0, tol::<T>(64.0), "{tau:?}");
        let (qa, qb) = (DualQuat::from_rigid(&a), DualQuat::from_rigid(&b));
        for s in [0.0, 0.1, 0.5, 0.9, 1.0] {
            let q = qa.sclerp(&qb, t(s)).to_rigid();
            let w = a.screw_interpolate(&b, t(s));
            assert_close!(q.max_abs_diff(&w).to_f64(), 0.0, tol::<T>(64.0), "{s}");
        }
    }
}

/// ScLERP against the classical screw-parameter formula (Kavan et al. 2008, eq. 2): the
/// relative motion `a* b` has angle `theta`, axis `l`, pitch `d` and moment `m`; its power
/// `s` has angle `s theta` and pitch `s d` about the same line.
#[test]
fn sclerp_matches_screw_parameters() {
    let mut r = rng();
    for _ in 0..30 {
        let a = RigidTransform::new(
            Quat::exp(direction(&mut r) * uniform(&mut r, 0.0, 3.0)),
            direction(&mut r) * 2.0,
        );
        let rel = RigidTransform::new(
            Quat::exp(direction(&mut r) * uniform(&mut r, 0.1, 3.0)),
            direction(&mut r) * uniform(&mut r, 0.0, 3.0),
        );
        let b = a * rel;
        // Screw of rel: axis l, angle theta, slide d = t . l, a point on the axis
        // c = ((I - R^T) t) / (2 (1 - cos theta)) projected off l.
        let q = rel.rotation.canonical();
        let theta = 2.0 * q.vector().length().atan2(q.w);
        let l = q.vector().normalize();
        let tr = rel.translation;
        let d = tr.dot(l);
        let perp = tr - l * d;
        // For a rotation about a line through c: t_perp = (I - R) c, c perpendicular to l:
        // c = (perp + cot(theta/2) l x perp) / 2.
        let c = (perp + l.cross(perp) / (theta / 2.0).tan()) * 0.5;
        for s in [0.2, 0.5, 0.8] {
            let rs = Quat::from_axis_angle(l, s * theta).unwrap();
            let ts = c - rs * c + l * (s * d);
            let expected = a * RigidTransform::new(rs, ts);
            let got = DualQuat::from_rigid(&a)
                .sclerp(&DualQuat::from_rigid(&b), s)
                .to_rigid();
            assert_close!(got.max_abs_diff(&expected), 0.0, 1e-13, "{s}");
        }
    }
}

#[test]
fn sclerp_is_nan_free_at_identical_and_nearly_identical_inputs() {
    let a = DualQuat::from_rotation_translation(
        Quat::from_rotation_x(0.7f64),
        Vec3::new(1.0, -2.0, 0.5),
    );
    let near = a * DualQuat::from_rigid(&RigidTransform::exp(Twist::new(
        Vec3::new(1e-13, 0.0, 2e-13),
        Vec3::new(0.0, 3e-14, 0.0),
    )));
    for s in [0.0, 0.3, 0.5, 1.0, -1.0, 2.0] {
        for b in [a, -a, near, DualQuat::IDENTITY * a] {
            let q = a.sclerp(&b, s);
            assert!(q.is_finite(), "{s} {b:?}");
        }
        assert_close!(a.sclerp(&a, s).to_rigid(), a.to_rigid(), 4e-16);
        let q32 = a.cast32().sclerp(&a.cast32(), s as f32);
        assert!(q32.is_finite());
    }
    // Pure translation: a straight line.
    let p = DualQuat::from_rotation_translation(Quat::IDENTITY, Vec3::new(4.0, 0.0, -2.0));
    let mid = DualQuat::IDENTITY.sclerp(&p, 0.25);
    assert_close!(mid.translation(), Vec3::new(1.0, 0.0, -0.5), 1e-15);
    assert_eq!(mid.rotation(), Quat::IDENTITY);
}

/// f32 copies for the NaN test.
trait Cast32 {
    fn cast32(&self) -> DualQuat<f32>;
}
impl Cast32 for DualQuat<f64> {
    fn cast32(&self) -> DualQuat<f32> {
        DualQuat::new(self.real.cast(), self.dual.cast())
    }
}

impl common::MaxDiff for RigidTransform<f64> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(o)
    }
}

fn swing_twist_laws<T: Real>() {
    let mut r = rng();
    for _ in 0..200 {
        let q = Quat::exp(v3::<T>(direction(&mut r) * uniform(&mut r, 0.0, PI)));
        let n = v3::<T>(direction(&mut r));
        let (swing, twist) = q.swing_twist(n).unwrap();
        assert_close!(swing * twist, q, tol::<T>(8.0));
        // The twist turns about n; the swing about an axis perpendicular to n.
        assert_close!(
            twist.vector().cross(n).length().to_f64(),
            0.0,
            tol::<T>(8.0)
        );
        assert_close!(swing.vector().dot(n).to_f64(), 0.0, tol::<T>(8.0));
        assert!(twist.w >= T::ZERO);
        // The twist angle agrees.
        let angle = q.twist_angle(n).unwrap();
        let expected = Quat::exp(n * angle);
        assert_close!(
            common::RotDiff(expected),
            common::RotDiff(twist),
            tol::<T>(16.0)
        );
        // The swing maps n to R n along the shortest arc.
        let arc = Quat::from_rotation_arc(n, q * n).unwrap();
        assert_close!(common::RotDiff(arc), common::RotDiff(swing), tol::<T>(64.0));
    }
}

both_precisions!(so3_specific, se3_specific, se3_screws, swing_twist_laws);
