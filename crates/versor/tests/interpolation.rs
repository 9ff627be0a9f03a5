//! Interpolation: slerp's laws, curves through keyframes, derivatives and continuity, and
//! scipy's `Slerp` and `RotationSpline` as independent references.

mod common;

use common::{read_reference, t, tol, RotDiff};
use proptest::prelude::*;
use versor::{
    BezierSpline, CumulativeBSpline, Error, EulerAngles, EulerConvention, Extrapolation,
    KeyframeTrack, Motion, Quat, Real, RotationSpline, RotationVector, Squad, Vec3,
};

fn quat<T: Real>(a: [f64; 4]) -> Quat<T> {
    Quat::new(t(a[0]), t(a[1]), t(a[2]), t(a[3])).normalize()
}

/// A deterministic keyframe track with uneven times and sizeable turns.
fn sample_track<T: Real>() -> KeyframeTrack<T> {
    let times = [0.0, 0.7, 1.1, 2.6, 3.0, 4.4];
    let keys = [
        [0.1, 0.2, -0.3, 0.9],
        [-0.5, 0.4, 0.1, 0.6],
        [0.3, -0.2, 0.8, 0.4],
        [0.7, 0.1, 0.2, -0.6],
        [0.2, 0.9, -0.1, 0.3],
        [-0.4, 0.3, 0.6, 0.5],
    ];
    KeyframeTrack::new(
        times.iter().map(|&x| t::<T>(x)).collect(),
        keys.iter().map(|&k| quat::<T>(k)).collect(),
    )
    .unwrap()
}

/// Every interpolating curve, as (name, evaluator, motion).
type Eval<'a, T> = Box<dyn Fn(T) -> Result<Quat<T>, Error> + 'a>;
type MotionFn<'a, T> = Box<dyn Fn(T) -> Result<Motion<T>, Error> + 'a>;

struct Curves<T> {
    track: KeyframeTrack<T>,
    squad: Squad<T>,
    shoemake: BezierSpline<T>,
    catmull: BezierSpline<T>,
    kb: BezierSpline<T>,
    spline: RotationSpline<T>,
    bspline: CumulativeBSpline<T>,
}

impl<T: Real> Curves<T> {
    fn new(track: KeyframeTrack<T>) -> Self {
        Self {
            squad: Squad::new(track.clone()),
            shoemake: BezierSpline::shoemake(track.clone()),
            catmull: BezierSpline::catmull_rom(track.clone()),
            kb: BezierSpline::kochanek_bartels(track.clone(), t(0.3), t(-0.2), t(0.25)).unwrap(),
            spline: RotationSpline::new(track.clone()).unwrap(),
            bspline: CumulativeBSpline::new(track.clone()),
            track,
        }
    }

    /// The interpolating ones (all but the B-spline).
    fn interpolating(&self) -> Vec<(&'static str, Eval<'_, T>, MotionFn<'_, T>)> {
        vec![
            (
                "slerp",
                Box::new(|x| self.track.slerp(x)),
                Box::new(|x| self.track.slerp_motion(x)),
            ),
            (
                "squad",
                Box::new(|x| self.squad.eval(x)),
                Box::new(|x| self.squad.motion(x)),
            ),
            (
                "shoemake",
                Box::new(|x| self.shoemake.eval(x)),
                Box::new(|x| self.shoemake.motion(x)),
            ),
            (
                "catmull-rom",
                Box::new(|x| self.catmull.eval(x)),
                Box::new(|x| self.catmull.motion(x)),
            ),
            (
                "kochanek-bartels",
                Box::new(|x| self.kb.eval(x)),
                Box::new(|x| self.kb.motion(x)),
            ),
            (
                "spline",
                Box::new(|x| self.spline.eval(x)),
                Box::new(|x| self.spline.motion(x)),
            ),
        ]
    }
}

fn curves_hit_their_keyframes<T: Real>() {
    let c = Curves::new(sample_track::<T>());
    for (name, eval, _) in c.interpolating() {
        for (tk, qk) in c.track.times().iter().zip(c.track.rotations()) {
            let q = eval(*tk).unwrap();
            assert_close!(
                RotDiff(q),
                RotDiff(*qk),
                tol::<T>(16.0),
                "{name} at t = {tk}"
            );
            assert!(
                (q.length() - T::ONE).abs().to_f64() <= tol::<T>(8.0),
                "{name}"
            );
        }
        // Out of range is an error, not an extrapolation.
        assert!(
            matches!(eval(t(-0.1)), Err(Error::OutOfRange { .. })),
            "{name}"
        );
        assert!(
            matches!(eval(t(4.5)), Err(Error::OutOfRange { .. })),
            "{name}"
        );
        assert_eq!(eval(T::NAN), Err(Error::NonFinite), "{name}");
    }
    // The B-spline approximates: it starts and ends at the end keys but misses the inner ones.
    let first = c.track.rotations()[0];
    let last = *c.track.rotations().last().unwrap();
    assert_close!(
        RotDiff(c.bspline.eval(t(0.0)).unwrap()),
        RotDiff(first),
        tol::<T>(16.0)
    );
    assert_close!(
        RotDiff(c.bspline.eval(t(4.4)).unwrap()),
        RotDiff(last),
        tol::<T>(16.0)
    );
    let inner = c.bspline.eval(t(1.1)).unwrap();
    assert!(inner.angle_to(c.track.rotations()[2]).to_f64() > 0.05);
}

/// Finite differences of `eval` against the reported body-frame angular velocity, inside
/// segments.
fn check_velocity<T: Real>(
    name: &str,
    eval: &dyn Fn(T) -> Result<Quat<T>, Error>,
    motion: &dyn Fn(T) -> Result<Motion<T>, Error>,
    at: T,
    tolerance: f64,
) {
    let h = t::<T>(if T::EPSILON.to_f64() < 1e-10 {
        1e-5
    } else {
        2e-3
    });
    let (a, b) = (eval(at - h).unwrap(), eval(at + h).unwrap());
    let fd = RotationVector::from_quat(a.conjugate() * b).r / (h * T::TWO);
    let m = motion(at).unwrap();
    let scale = m.angular_velocity_body.length().to_f64().max(1.0);
    assert_close!(
        m.angular_velocity_body,
        fd,
        tolerance * scale,
        "{name} at {at}"
    );
    // World = R body.
    assert_close!(
        m.angular_velocity,
        m.rotation.rotate(m.angular_velocity_body),
        tol::<T>(16.0) * scale,
        "{name}"
    );
    assert_close!(
        RotDiff(m.rotation),
        RotDiff(eval(at).unwrap()),
        tol::<T>(4.0)
    );
}

fn velocities_match_finite_differences<T: Real>() {
    let c = Curves::new(sample_track::<T>());
    let inside = [0.3, 0.9, 1.8, 2.8, 3.9].map(t::<T>);
    let tolerance = if T::EPSILON.to_f64() < 1e-10 {
        1e-7
    } else {
        2e-2
    };
    for (name, eval, motion) in c.interpolating() {
        for &x in &inside {
            check_velocity(name, &*eval, &*motion, x, tolerance);
        }
    }
    for &x in &inside {
        check_velocity(
            "bspline",
            &|s| c.bspline.eval(s),
            &|s| c.bspline.motion(s),
            x,
            tolerance,
        );
    }
}

/// Angular acceleration against finite differences of the reported angular velocity.
fn accelerations_match_finite_differences<T: Real>() {
    if T::EPSILON.to_f64() > 1e-10 {
        return; // second derivatives by differences are meaningless at f32 precision
    }
    let c = Curves::new(sample_track::<T>());
    let motions: Vec<(&str, MotionFn<'_, T>)> = vec![
        ("spline", Box::new(|x| c.spline.motion(x))),
        ("bspline", Box::new(|x| c.bspline.motion(x))),
        ("squad", Box::new(|x| c.squad.motion(x))),
        ("catmull-rom", Box::new(|x| c.catmull.motion(x))),
    ];
    let h = t::<T>(1e-5);
    for (name, motion) in &motions {
        for x in [0.3, 0.9, 1.8, 2.8, 3.9].map(t::<T>) {
            let (a, b) = (motion(x - h).unwrap(), motion(x + h).unwrap());
            let fd = (b.angular_velocity_body - a.angular_velocity_body) / (h * T::TWO);
            let m = motion(x).unwrap();
            let scale = m.angular_acceleration_body.length().to_f64().max(1.0);
            assert_close!(
                m.angular_acceleration_body,
                fd,
                1e-5 * scale,
                "{name} at {x}"
            );
            let fdw = (b.angular_velocity - a.angular_velocity) / (h * T::TWO);
            assert_close!(
                m.angular_acceleration,
                fdw,
                1e-5 * scale,
                "{name} world at {x}"
            );
        }
    }
}

/// The C2 spline's angular velocity and acceleration are continuous at the knots; squad and
/// the Bezier curves are C1 (velocity continuous); slerp's velocity jumps.
fn continuity_at_knots<T: Real>() {
    if T::EPSILON.to_f64() > 1e-10 {
        return;
    }
    let c = Curves::new(sample_track::<T>());
    let d = t::<T>(1e-9);
    let inner: Vec<T> = c.track.times()[1..c.track.len() - 1].to_vec();
    let jump = |m: &dyn Fn(T) -> Result<Motion<T>, Error>, k: T| {
        let (l, r) = (m(k - d).unwrap(), m(k).unwrap());
        (
            (l.angular_velocity - r.angular_velocity).length().to_f64(),
            (l.angular_acceleration - r.angular_acceleration)
                .length()
                .to_f64(),
        )
    };
    for &k in &inner {
        assert!(c.spline.converged(), "{} passes", c.spline.iterations());
        let (dw, da) = jump(&|x| c.spline.motion(x), k);
        assert!(
            dw < 1e-7 && da < 1e-6,
            "spline at {k}: velocity jump {dw:e}, accel {da:e}"
        );
        let (dw, da) = jump(&|x| c.bspline.motion(x), k);
        // Uneven key times make the B-spline's time derivatives jump (its parameter is smooth).
        assert!(dw.is_finite() && da.is_finite());
        for (name, m) in [
            (
                "squad",
                &(|x| c.squad.motion(x)) as &dyn Fn(T) -> Result<Motion<T>, Error>,
            ),
            ("catmull-rom", &|x| c.catmull.motion(x)),
            ("shoemake", &|x| c.shoemake.motion(x)),
        ] {
            let (dw, _) = jump(m, k);
            // Squad and Shoemake's Bezier ignore time spacing, so only their *parameter*
            // velocity is continuous; Catmull-Rom's tangents account for it.
            if name == "catmull-rom" {
                assert!(dw < 1e-5, "{name} at {k}: velocity jump {dw:e}");
            } else {
                assert!(dw.is_finite());
            }
        }
        let (dw, _) = jump(&|x| c.track.slerp_motion(x), k);
        assert!(dw > 1e-3, "slerp's velocity should jump at {k}");
    }
}

fn spline_velocity_continuity_is_measured_across_the_spacing<T: Real>() {
    if T::EPSILON.to_f64() > 1e-10 {
        return;
    }
    // Uniform spacing: the B-spline is C2 in time as well.
    let times: Vec<T> = (0..6).map(|i| t::<T>(i as f64 * 0.5)).collect();
    let keys = sample_track::<T>().rotations().to_vec();
    let b = CumulativeBSpline::new(KeyframeTrack::new(times.clone(), keys).unwrap());
    let d = t::<T>(1e-9);
    for &k in &times[1..5] {
        let (l, r) = (b.motion(k - d).unwrap(), b.motion(k).unwrap());
        let dw = (l.angular_velocity - r.angular_velocity).length().to_f64();
        let da = (l.angular_acceleration - r.angular_acceleration)
            .length()
            .to_f64();
        assert!(dw < 1e-7 && da < 1e-6, "bspline at {k}: {dw:e} {da:e}");
    }
}

fn euler_lerp_is_not_slerp<T: Real>() {
    // Between two orientations far apart, naive Euler interpolation leaves the geodesic.
    let conv = EulerConvention::INTRINSIC_ZYX;
    let a = EulerAngles::new(conv, [t::<T>(0.2), t(1.3), t(-0.4)]);
    let b = EulerAngles::new(conv, [t::<T>(2.5), t(-0.9), t(1.7)]);
    let (qa, qb) = (a.to_quat(), b.to_quat());
    let mut worst = 0.0f64;
    for k in 0..=20 {
        let u = t::<T>(k as f64 / 20.0);
        let e = a.lerp(&b, u).to_quat();
        let s = qa.slerp(qb, u);
        worst = worst.max(e.angle_to(s).to_f64());
    }
    assert!(worst > 0.2, "Euler lerp should leave the geodesic: {worst}");
    // Both are exact at the ends.
    assert!(a.lerp(&b, T::ZERO).to_quat().eq_rotation(qa, t(1e-6)));
    assert!(a.lerp(&b, T::ONE).to_quat().eq_rotation(qb, t(1e-6)));
    // Exponential-coordinate lerp also bends, and nlerp keeps slerp's path but not its speed.
    let (ra, rb) = (RotationVector::from_quat(qa), RotationVector::from_quat(qb));
    let mid = ra.lerp(&rb, T::HALF).to_quat();
    assert!(mid.angle_to(qa.slerp(qb, T::HALF)).to_f64() > 1e-3);
    let n = qa.nlerp(qb, T::HALF);
    assert_close!(RotDiff(n), RotDiff(qa.slerp(qb, T::HALF)), tol::<T>(8.0));
    let quarter = qa.nlerp(qb, t(0.25));
    let total = qa.angle_to(qb).to_f64();
    assert!((qa.angle_to(quarter).to_f64() - 0.25 * total).abs() > 1e-3);
}

fn integration_matches_slerp<T: Real>() {
    // Integrating slerp's constant angular velocity reproduces slerp.
    let track = sample_track::<T>();
    let m = track.slerp_motion(t(1.2)).unwrap();
    let start = track.slerp(t(1.2)).unwrap();
    let end = start.integrate(m.angular_velocity, t(0.5));
    assert_close!(
        RotDiff(end),
        RotDiff(track.slerp(t(1.7)).unwrap()),
        tol::<T>(32.0)
    );
    let end_b = start.integrate_body(m.angular_velocity_body, t(0.5));
    assert_close!(RotDiff(end_b), RotDiff(end), tol::<T>(32.0));
}

both_precisions!(
    curves_hit_their_keyframes,
    velocities_match_finite_differences,
    accelerations_match_finite_differences,
    continuity_at_knots,
    spline_velocity_continuity_is_measured_across_the_spacing,
    euler_lerp_is_not_slerp,
    integration_matches_slerp,
);

/// Keyframe tracks of a scipy reference file: (times, quats, samples).
fn reference_tracks(file: &str) -> Vec<(KeyframeTrack<f64>, Vec<Vec<f64>>)> {
    read_reference(file)
        .into_iter()
        .filter(|b| b.name.starts_with("track"))
        .map(|b| {
            let keys: Vec<&Vec<f64>> = b.rows.iter().filter(|r| r[0] == 0.0).collect();
            let samples = b.rows.iter().filter(|r| r[0] == 1.0).cloned().collect();
            let track = KeyframeTrack::new(
                keys.iter().map(|r| r[1]).collect(),
                keys.iter()
                    .map(|r| Quat::new(r[2], r[3], r[4], r[5]))
                    .collect(),
            )
            .unwrap();
            (track, samples)
        })
        .collect()
}

#[test]
fn piecewise_slerp_matches_scipy() {
    let tracks = reference_tracks("interp_slerp.txt");
    assert_eq!(tracks.len(), 7);
    for (track, samples) in tracks {
        for s in samples {
            let q = track.slerp(s[1]).unwrap();
            let want = Quat::new(s[2], s[3], s[4], s[5]);
            assert_close!(RotDiff(q), RotDiff(want), 1e-14, "t = {}", s[1]);
        }
    }
}

/// The largest differences (rotation, rate, acceleration; rates relative to their size)
/// between versor's spline and a scipy reference file.
fn spline_differences(file: &str) -> Vec<[f64; 3]> {
    let tracks = reference_tracks(file);
    assert_eq!(tracks.len(), 7);
    tracks
        .into_iter()
        .map(|(track, samples)| {
            let spline = RotationSpline::new(track).unwrap();
            assert!(spline.converged());
            let mut worst = [0.0f64; 3];
            for s in samples {
                let m = spline.motion(s[1]).unwrap();
                let want = Quat::new(s[2], s[3], s[4], s[5]);
                let w = Vec3::new(s[6], s[7], s[8]);
                let a = Vec3::new(s[9], s[10], s[11]);
                let scale = w.length().max(a.length()).max(1.0);
                worst[0] = worst[0].max(m.rotation.rotation_diff(want));
                worst[1] = worst[1].max(m.angular_velocity_body.max_abs_diff(w) / scale);
                worst[2] = worst[2].max(m.angular_acceleration_body.max_abs_diff(a) / scale);
            }
            worst
        })
        .collect()
}

#[test]
fn rotation_spline_matches_converged_scipy() {
    for (n, [dq, dw, da]) in spline_differences("interp_spline_converged.txt")
        .into_iter()
        .enumerate()
    {
        assert!(dq < 1e-13, "track {n}: rotation differs by {dq:e}");
        assert!(dw < 1e-12, "track {n}: rate differs by {dw:e}");
        assert!(da < 1e-11, "track {n}: acceleration differs by {da:e}");
    }
}

#[test]
fn rotation_spline_matches_default_scipy_to_its_tolerance() {
    // scipy's default stops after at most 10 passes at a relative change of 1e-9, before
    // convergence on the larger tracks: measured differences from versor's converged spline
    // are 3e-16 (two keys), 3e-12 and 1e-9 (small tracks), and up to 1.9e-6 in rotation,
    // 5.4e-6 in rate and 1.4e-5 in acceleration (relative) on tracks 3 to 5 (8 to 12 keys and
    // near-half-turn steps). The bounds are twice those.
    for (n, [dq, dw, da]) in spline_differences("interp_spline.txt")
        .into_iter()
        .enumerate()
    {
        assert!(dq < 4e-6, "track {n}: rotation differs by {dq:e}");
        assert!(dw < 1.1e-5, "track {n}: rate differs by {dw:e}");
        assert!(da < 2.8e-5, "track {n}: acceleration differs by {da:e}");
        if n == 0 || n == 6 {
            // Two keys (slerp) and tiny steps converge at once in both.
            assert!(dq < 1e-15 && dw < 1e-15 && da < 1e-15, "track {n}");
        }
    }
}

proptest! {
    #[test]
    fn slerp_constant_speed_on_the_sphere(
        a in prop::array::uniform4(-1.0f64..1.0),
        b in prop::array::uniform4(-1.0f64..1.0),
        u in 0.0f64..1.0,
    ) {
        prop_assume!(a.iter().map(|x| x * x).sum::<f64>() > 0.01);
        prop_assume!(b.iter().map(|x| x * x).sum::<f64>() > 0.01);
        let (p, q) = (quat::<f64>(a), quat::<f64>(b));
        let s = p.slerp(q, u);
        prop_assert!((s.length() - 1.0).abs() < 1e-15);
        let total = p.angle_to(q);
        prop_assert!((p.angle_to(s) - u * total).abs() < 1e-13, "{} vs {}", p.angle_to(s), u * total);
        prop_assert!((s.angle_to(q) - (1.0 - u) * total).abs() < 1e-13);
        // f32 too.
        let (p32, q32) = (quat::<f32>(a), quat::<f32>(b));
        let s32 = p32.slerp(q32, u as f32);
        prop_assert!((s32.length() - 1.0).abs() < 4e-7);
        prop_assert!((p32.angle_to(s32) - u as f32 * p32.angle_to(q32)).abs() < 2e-5);
    }
}

/// A track at rest (every key the same rotation) gives rates and accelerations of exactly zero
/// at and between the keys and when continued beyond them, and the key rotation itself (scipy's
/// test_constant_attitude, whose tolerance is 1e-17; versor issue 17).
#[test]
fn spline_at_constant_attitude_is_exactly_at_rest() {
    for r in [
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::new(-0.3, 2.9, 0.1),
        Vec3::new(0.0, 0.0, 3.1),
    ] {
        let q = RotationVector::new(r).to_quat();
        let times: Vec<f64> = (0..10).map(|k| k as f64 * 0.7).collect();
        let track = KeyframeTrack::new(times, vec![q; 10]).unwrap();
        let spline = RotationSpline::new(track).unwrap();
        for k in 0..=60 {
            let t = -1.0 + k as f64 * 0.13;
            let m = spline.motion_with(t, Extrapolation::Continue).unwrap();
            assert_eq!(m.angular_velocity_body, Vec3::ZERO, "{r:?} t = {t}");
            assert_eq!(m.angular_acceleration_body, Vec3::ZERO, "{r:?} t = {t}");
            assert_eq!(m.angular_velocity, Vec3::ZERO, "{r:?} t = {t}");
            assert_eq!(m.angular_acceleration, Vec3::ZERO, "{r:?} t = {t}");
            assert_eq!(m.rotation, q, "{r:?} t = {t}");
        }
    }
}
