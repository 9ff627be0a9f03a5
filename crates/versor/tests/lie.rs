//! Lie-group tools against central finite differences and their own laws: the SO(3) Jacobians
//! (right, left, their inverses, the Gallego-Yezzi derivative of the Rodrigues map, and the
//! Jacobians of compose, inverse, act, plus and minus) at random points, at 1e-8 from the
//! identity, near and at pi, and on both sides of every series threshold; exp/log round trips
//! for SO(3) and SE(3); screw interpolation and dual-quaternion ScLERP; swing-twist.
//!
//! The analytic Jacobians are evaluated in the precision under test; the finite differences
//! always in f64 (step `h`, error about `h^2 + eps / h`), so the f32 results are judged against
//! an f64 reference.

mod common;

use common::{t, tol};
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

/// The tangent points: `(tau, fd step, FD tolerance in f64)`.
///
/// Random directions at random angles in (0, pi), at 4 (beyond pi, for the Exp Jacobians),
/// exactly 0, 1e-8, near pi (pi - 1e-3 and pi - 1e-6, where the step must stay inside the
/// ball), both sides of both series thresholds of `T` (`eps^(1/4)` and 1 radian).
fn points<T: Real>(beyond_pi: bool) -> Vec<(Vec3<f64>, f64, f64)> {
    let mut r = rng();
    let mut out = Vec::new();
    for _ in 0..20 {
        let d = direction(&mut r);
        out.push((d * uniform(&mut r, 0.0, PI - 0.01), 1e-5, 1e-9));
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
    for (angle, h, tol) in angles {
        out.push((direction(&mut r) * angle, h, tol));
    }
    out
}

/// The tolerance of an analytic Jacobian in `T` against an f64 finite difference with the f64
/// tolerance `fd`: f32 adds its own rounding (and that of casting the point to f32).
fn jac_tol<T: Real>(fd: f64) -> f64 {
    fd.max(tol::<T>(16.0))
}

/// Central differences of a vector-valued function of a tangent perturbation: column `i` is
/// `(f(h e_i) - f(-h e_i)) / 2h`.
fn fd(h: f64, f: impl Fn(Vec3<f64>) -> Vec3<f64>) -> Mat3<f64> {
    let c = |i| (f(Vec3::unit(i) * h) - f(Vec3::unit(i) * -h)) / (2.0 * h);
    Mat3::from_cols(c(0), c(1), c(2))
}

fn so3_jacobians<T: Real>() {
    for (tau, h, ftol) in points::<T>(true) {
        let x = RotationVector::new(v3::<T>(tau));
        let e = Quat::exp(tau);
        let jt = jac_tol::<T>(ftol);
        // Jr: Exp(tau + d) = Exp(tau) Exp(Jr d).
        let num = fd(h, |d| Quat::exp(tau + d).minus(e));
        assert_close!(m64(x.right_jacobian()), num, jt, "Jr at {tau:?}");
        // Jl: Exp(tau + d) = Exp(Jl d) Exp(tau).
        let num = fd(h, |d| (Quat::exp(tau + d) * e.conjugate()).log());
        assert_close!(m64(x.left_jacobian()), num, jt, "Jl at {tau:?}");
        // Gallego-Yezzi: dR / d tau_i, additive perturbations of the rotation vector.
        let dr = x.rotation_matrix_derivatives();
        for i in 0..3 {
            let ei = Vec3::unit(i) * h;
            let num = (Quat::exp(tau + ei).to_rotation_matrix().to_mat3()
                - Quat::exp(tau - ei).to_rotation_matrix().to_mat3())
                * (0.5 / h);
            assert_close!(m64(dr[i]), num, jt, "dR/dtau_{i} at {tau:?}");
        }
        if tau.length() < PI {
            // Jr^-1: Log(R Exp(d)) = tau + Jr^-1 d.
            let num = fd(h, |d| (e * Quat::exp(d)).log());
            assert_close!(m64(x.right_jacobian_inverse()), num, jt, "Jr^-1 at {tau:?}");
            let num = fd(h, |d| (Quat::exp(d) * e).log());
            assert_close!(m64(x.left_jacobian_inverse()), num, jt, "Jl^-1 at {tau:?}");
            // And they are inverses.
            let p = m64(x.right_jacobian() * x.right_jacobian_inverse());
            assert_close!(p, Mat3::IDENTITY, tol::<T>(32.0), "Jr Jr^-1 at {tau:?}");
            let p = m64(x.left_jacobian() * x.left_jacobian_inverse());
            assert_close!(p, Mat3::IDENTITY, tol::<T>(32.0), "Jl Jl^-1 at {tau:?}");
        }
        // Jr(-tau) = Jl(tau) = Jr(tau)^T.
        let neg = RotationVector::new(-x.r);
        assert_close!(neg.right_jacobian(), x.left_jacobian(), tol::<T>(4.0));
        assert_close!(
            x.right_jacobian().transpose(),
            x.left_jacobian(),
            tol::<T>(4.0)
        );
    }
}

fn group_jacobians<T: Real>() {
    let mut r = rng();
    for (tau, h, ftol) in points::<T>(false) {
        let a = Quat::exp(direction(&mut r) * uniform(&mut r, 0.0, 3.0));
        let b = Quat::exp(direction(&mut r) * uniform(&mut r, 0.0, 3.0));
        let v = direction(&mut r) * uniform(&mut r, 0.1, 5.0);
        let (at, bt) = (a.cast::<T>(), b.cast::<T>());
        let jt = jac_tol::<T>(ftol) * 5.0; // |v| up to 5 scales the action's Jacobian
                                           // compose
        let (c, ja, jb) = at.compose_jacobians(bt);
        assert_close!(c.cast::<f64>(), a * b, tol::<T>(8.0));
        let ab = a * b;
        assert_close!(
            m64(ja),
            fd(h, |d| (a.plus(d) * b).minus(ab)),
            jt,
            "compose/a"
        );
        assert_close!(
            m64(jb),
            fd(h, |d| (a * b.plus(d)).minus(ab)),
            jt,
            "compose/b"
        );
        // inverse
        let (inv, ji) = at.inverse_jacobian();
        assert_close!(inv.cast::<f64>(), a.conjugate(), tol::<T>(2.0));
        let num = fd(h, |d| a.plus(d).conjugate().minus(a.conjugate()));
        assert_close!(m64(ji), num, jt, "inverse");
        // act
        let (w, jr, jv) = at.rotate_jacobians(v3::<T>(v));
        assert_close!(w.cast::<f64>(), a * v, tol::<T>(32.0));
        assert_close!(m64(jr), fd(h, |d| a.plus(d) * v), jt, "act/R");
        assert_close!(m64(jv), fd(h, |d| a * (v + d)), jt, "act/v");
        // plus, at the tangent point tau
        let (p, jx, jtau) = at.plus_jacobians(v3::<T>(tau));
        let ap = a.plus(tau);
        assert_close!(
            common::RotDiff(p.cast::<f64>()),
            common::RotDiff(ap),
            tol::<T>(16.0)
        );
        assert_close!(
            m64(jx),
            fd(h, |d| a.plus(d).plus(tau).minus(ap)),
            jt,
            "plus/X {tau:?}"
        );
        assert_close!(
            m64(jtau),
            fd(h, |d| a.plus(tau + d).minus(ap)),
            jt,
            "plus/tau {tau:?}"
        );
        // minus, at y = a (+) tau so that y (-) a = tau
        if tau.length() < PI {
            let y = a.plus(tau);
            let (m, jy, jx) = y.cast::<T>().minus_jacobians(at);
            assert_close!(
                m.cast::<f64>(),
                tau,
                tol::<T>(16.0) * 4.0,
                "minus value {tau:?}"
            );
            assert_close!(
                m64(jy),
                fd(h, |d| y.plus(d).minus(a)),
                jt,
                "minus/Y {tau:?}"
            );
            assert_close!(
                m64(jx),
                fd(h, |d| y.minus(a.plus(d))),
                jt,
                "minus/X {tau:?}"
            );
        }
    }
}

fn exp_log_round_trips<T: Real>() {
    let mut r = rng();
    let mut angles: Vec<f64> = (0..50).map(|_| uniform(&mut r, 0.0, PI)).collect();
    angles.extend([0.0, 1e-300, 1e-15, 1e-8, 1e-4, 1.0, PI - 1e-7, PI - 1e-10]);
    for angle in angles {
        let tau = v3::<T>(direction(&mut r) * angle);
        let back = Quat::exp(tau).log();
        let scale = tol::<T>(8.0) * angle.max(1e-300);
        assert_close!(back, tau, scale.max(tol::<T>(4.0) * angle), "{angle}");
        // Matrix forms agree.
        let m = versor::RotationMatrix::exp(tau);
        assert_close!(m.log(), tau, tol::<T>(16.0), "{angle}");
        // plus / minus invert each other.
        let a = Quat::exp(v3::<T>(direction(&mut r)));
        assert_close!(a.plus(tau).minus(a), tau, tol::<T>(32.0), "{angle}");
    }
    // A half turn: log has |theta| = pi and exp gives the rotation back.
    let h = Quat::from_rotation_y(t::<T>(PI));
    assert_close!(h.log().length().to_f64(), PI, tol::<T>(4.0));
    assert!(Quat::exp(h.log()).eq_rotation(h, t(tol::<T>(4.0))));
}

fn se3_round_trips_and_screws<T: Real>() {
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
            v3::<T>(direction(&mut r) * angle),
        );
        let x = RigidTransform::exp(tau);
        assert_close!(
            x.log().max_abs_diff(tau).to_f64(),
            0.0,
            tol::<T>(64.0),
            "{tau:?}"
        );
        // Screw interpolation: endpoints, and equal steps give equal relative motions.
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
        // Dual-quaternion ScLERP is the same curve.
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

both_precisions!(
    so3_jacobians,
    group_jacobians,
    exp_log_round_trips,
    se3_round_trips_and_screws,
    swing_twist_laws,
);
