//! The hostile-input table (`src/docs/hostile_input.md`, the rustdoc page
//! `versor::hostile_input`), asserted row by row: each row's entry point and input name one
//! call below, whose result is classified and compared with the row's `returns` cell. A row
//! this test does not know fails it, and so does a row whose result differs, so the page and
//! the library cannot drift apart.

use std::str::FromStr;

use rand::SeedableRng;
use versor::{
    Affine3, AxisAngle, AxisConvention, BezierSpline, ConventionChange, CumulativeBSpline,
    DavenportAxes, DualQuat, Error, EulerConvention, Extrapolation, Frame, FrameGraph, GibbsVector,
    KarcherOptions, KeyframeTrack, Mat3, Mat4, Mrp, PoseConvention, Quat, RigidTransform,
    RotationMatrix, RotationSpline, RotationVector, Squad, SymmetryGroup, Vec3, Vec4,
};

const TABLE: &str = include_str!("../src/docs/hostile_input.md");
const NAN: f64 = f64::NAN;
const INF: f64 = f64::INFINITY;
const HUGE: f64 = 1e308;
const SUB: f64 = 5e-324;
const PI: f64 = core::f64::consts::PI;

/// The rows `(entry point, input, returns)` of the table under `## {section}`, backticks
/// removed.
fn rows(section: &str) -> Vec<Vec<String>> {
    let heading = format!("## {section}");
    let start = TABLE.find(&heading).expect("section heading") + heading.len();
    let body = &TABLE[start..];
    let body = &body[..body.find("\n## ").unwrap_or(body.len())];
    body.lines()
        .filter(|l| l.starts_with('|'))
        .skip(2) // header and separator
        .map(|l| {
            l.trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().trim_matches('`').to_string())
                .collect()
        })
        .collect()
}

/// `Err(Variant)`: the variant's name without its fields.
fn err_name(e: Error) -> String {
    let d = format!("{e:?}");
    let end = d.find([' ', '{', '(']).unwrap_or(d.len());
    format!("Err({})", &d[..end])
}

fn outcome<T>(r: Result<T, Error>, class: impl FnOnce(&T) -> String) -> String {
    match r {
        Ok(v) => format!("Ok({})", class(&v)),
        Err(e) => err_name(e),
    }
}

/// `Ok` for a success whose value the row does not examine.
fn done<T>(r: Result<T, Error>) -> String {
    match r {
        Ok(_) => "Ok".to_string(),
        Err(e) => err_name(e),
    }
}

/// A quaternion: `NaN` (all four NaN), `non-finite`, `non-unit`, `identity`, `half turn` or
/// `unit`.
fn quat(q: &Quat<f64>) -> String {
    let a = q.to_array();
    if a.iter().all(|c| c.is_nan()) {
        return "NaN".into();
    }
    if !q.is_finite() {
        return "non-finite".into();
    }
    if (q.length() - 1.0).abs() > 1e-12 {
        return "non-unit".into();
    }
    let w = q.w.abs();
    if w >= 1.0 - 1e-15 {
        "identity".into()
    } else if w <= 1e-15 {
        "half turn".into()
    } else {
        "unit".into()
    }
}

/// A vector: `NaN`, `non-finite`, `zero`, `unit` or `finite`.
fn vec3(v: &Vec3<f64>) -> String {
    if [v.x, v.y, v.z].iter().all(|c| c.is_nan()) {
        "NaN".into()
    } else if !v.is_finite() {
        "non-finite".into()
    } else if *v == Vec3::ZERO {
        "zero".into()
    } else if (v.length() - 1.0).abs() <= 1e-12 {
        "unit".into()
    } else {
        "finite".into()
    }
}

/// A rotation matrix: `rotation` when finite, orthonormal and of determinant 1.
fn rotation(m: &RotationMatrix<f64>) -> String {
    let m = m.to_mat3();
    if m.is_finite() && m.orthonormality_error() < 1e-14 && (m.determinant() - 1.0).abs() < 1e-14 {
        "rotation".into()
    } else {
        format!("not a rotation: {m:?}")
    }
}

fn finite_mat3(m: &Mat3<f64>) -> String {
    if m.is_finite() {
        "finite".into()
    } else {
        "non-finite".into()
    }
}

fn angles(a: [f64; 3], locked: bool) -> String {
    if a.iter().all(|x| x.is_nan()) {
        "NaN".into()
    } else if !a.iter().all(|x| x.is_finite()) {
        "non-finite".into()
    } else if locked {
        "locked".into()
    } else {
        "finite".into()
    }
}

fn q(x: f64, y: f64, z: f64, w: f64) -> Quat<f64> {
    Quat::new(x, y, z, w)
}

fn v(x: f64, y: f64, z: f64) -> Vec3<f64> {
    Vec3::new(x, y, z)
}

fn m3(a: [[f64; 3]; 3]) -> Mat3<f64> {
    Mat3::from_rows_array(a)
}

fn diag(x: f64, y: f64, z: f64) -> Mat3<f64> {
    Mat3::from_diagonal(v(x, y, z))
}

fn track(times: &[f64]) -> Result<KeyframeTrack<f64>, Error> {
    let rotations = (0..times.len())
        .map(|i| Quat::from_rotation_z(0.4 * i as f64))
        .collect();
    KeyframeTrack::new(times.to_vec(), rotations)
}

fn spline(times: &[f64]) -> RotationSpline<f64> {
    RotationSpline::new(track(times).unwrap()).unwrap()
}

/// A graph `world (ENU) -> robot (FLU)` and a separate root `other` without axes.
fn graph() -> FrameGraph<f64> {
    let mut g = FrameGraph::new();
    g.add_root("world", Some(AxisConvention::ENU)).unwrap();
    let pose = RigidTransform::new(Quat::from_rotation_z(0.3), v(1.0, 2.0, 0.0));
    g.add_frame("robot", "world", pose, Some(AxisConvention::FLU))
        .unwrap();
    g.add_root("other", None).unwrap();
    g
}

/// A rotation whose ZYX Euler angles are at gimbal lock (pitch pi/2).
fn locked() -> Quat<f64> {
    Quat::from_rotation_z(0.3) * Quat::from_rotation_y(PI / 2.0)
}

fn pairs(n: usize) -> (Vec<Vec3<f64>>, Vec<Vec3<f64>>) {
    let a: Vec<_> = [Vec3::X, Vec3::Y, Vec3::Z].into_iter().take(n).collect();
    let r = Quat::from_rotation_x(0.7);
    let b = a.iter().map(|&x| r * x).collect();
    (a, b)
}

/// Runs the library row `entry` / `input` and classifies its result.
fn library(entry: &str, input: &str) -> String {
    let half = q(1.0, 0.0, 0.0, 0.0); // exactly a half turn: w = 0
    let ok_tol = KarcherOptions::default();
    match (entry, input) {
        ("Vec3::try_normalize", "zero") => outcome(Vec3::<f64>::ZERO.try_normalize(), vec3),
        ("Vec3::try_normalize", "NaN") => outcome(v(NAN, 0.0, 1.0).try_normalize(), vec3),
        ("Vec3::try_normalize", "+inf") => outcome(v(INF, 0.0, 1.0).try_normalize(), vec3),
        ("Vec3::try_normalize", "1e308") => outcome(Vec3::splat(HUGE).try_normalize(), vec3),
        ("Vec3::try_normalize", "subnormal") => outcome(v(SUB, 0.0, SUB).try_normalize(), vec3),
        ("Vec3::normalize", "zero") => vec3(&Vec3::<f64>::ZERO.normalize()),
        ("Vec4::to_point", "w = 0") => outcome(Vec4::new(1.0, 2.0, 3.0, 0.0).to_point(), vec3),
        ("Vec4::to_point", "NaN") => outcome(Vec4::new(NAN, 2.0, 3.0, 1.0).to_point(), vec3),
        ("Mat3::inverse", "singular") => {
            outcome(m3([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 0.0]]).inverse(), finite_mat3)
        }
        ("Mat3::inverse", "zero") => outcome(diag(0.0, 0.0, 0.0).inverse(), finite_mat3),
        ("Mat3::inverse", "NaN") => outcome(diag(1.0, NAN, 1.0).inverse(), finite_mat3),
        ("Mat3::inverse", "1e308 diagonal") => {
            outcome(diag(HUGE, HUGE, HUGE).inverse(), finite_mat3)
        }
        ("Mat3::inverse", "subnormal diagonal") => {
            outcome(diag(SUB, SUB, SUB).inverse(), finite_mat3)
        }
        ("Mat4::inverse", "singular") => {
            done(Mat4::from_scale(v(1.0, 0.0, 1.0)).inverse())
        }
        ("Mat4::inverse", "-inf") => done(Mat4::from_translation(v(-INF, 0.0, 0.0)).inverse()),
        ("Mat4::project_point", "w = 0") => {
            let mut rows = Mat4::<f64>::IDENTITY.to_rows_array();
            rows[3] = [0.0, 0.0, 1.0, 0.0]; // w' = z
            outcome(Mat4::from_rows_array(rows).project_point(v(1.0, 1.0, 0.0)), vec3)
        }
        ("Quat::try_normalize", "zero") => outcome(q(0.0, 0.0, 0.0, 0.0).try_normalize(), quat),
        ("Quat::try_normalize", "NaN") => outcome(q(NAN, 0.0, 0.0, 1.0).try_normalize(), quat),
        ("Quat::try_normalize", "-inf") => outcome(q(0.0, -INF, 0.0, 1.0).try_normalize(), quat),
        ("Quat::try_normalize", "1e308") => {
            outcome(q(HUGE, HUGE, HUGE, HUGE).try_normalize(), quat)
        }
        ("Quat::try_normalize", "subnormal") => {
            outcome(q(SUB, SUB, SUB, SUB).try_normalize(), quat)
        }
        ("Quat::normalize", "zero") => quat(&q(0.0, 0.0, 0.0, 0.0).normalize()),
        ("Quat::normalize", "NaN") => quat(&q(NAN, 0.0, 0.0, 1.0).normalize()),
        ("Quat::inverse", "zero") => outcome(q(0.0, 0.0, 0.0, 0.0).inverse(), quat),
        ("Quat::inverse", "NaN") => outcome(q(0.0, 0.0, NAN, 1.0).inverse(), quat),
        ("Quat::inverse", "1e308") => outcome(q(HUGE, 0.0, 0.0, HUGE).inverse(), |r| {
            if r.is_finite() { "finite" } else { "non-finite" }.into()
        }),
        ("Quat::inverse", "subnormal") => outcome(q(0.0, 0.0, 0.0, SUB).inverse(), quat),
        ("Quat::from_axis_angle", "zero axis") => {
            outcome(Quat::from_axis_angle(Vec3::ZERO, 1.0), quat)
        }
        ("Quat::from_axis_angle", "zero axis, zero angle") => {
            outcome(Quat::from_axis_angle(Vec3::ZERO, 0.0), quat)
        }
        ("Quat::from_axis_angle", "NaN angle") => {
            outcome(Quat::from_axis_angle(Vec3::X, NAN), quat)
        }
        ("Quat::from_axis_angle", "+inf angle") => {
            outcome(Quat::from_axis_angle(Vec3::X, INF), quat)
        }
        ("Quat::from_axis_angle", "1e308 axis") => {
            outcome(Quat::from_axis_angle(Vec3::splat(HUGE), 1.0), quat)
        }
        ("Quat::from_axis_angle", "subnormal axis") => {
            outcome(Quat::from_axis_angle(v(SUB, 0.0, 0.0), 1.0), quat)
        }
        ("Quat::from_rotation_arc", "parallel") => {
            outcome(Quat::from_rotation_arc(Vec3::X, v(3.0, 0.0, 0.0)), quat)
        }
        ("Quat::from_rotation_arc", "antiparallel") => {
            outcome(Quat::from_rotation_arc(Vec3::Z, -Vec3::Z), quat)
        }
        ("Quat::from_rotation_arc", "zero") => {
            outcome(Quat::from_rotation_arc(Vec3::ZERO, Vec3::Z), quat)
        }
        ("Quat::from_rotation_arc", "NaN") => {
            outcome(Quat::from_rotation_arc(Vec3::X, v(0.0, NAN, 0.0)), quat)
        }
        ("Quat::from_rotation_arc", "1e308") => {
            outcome(Quat::from_rotation_arc(v(HUGE, 0.0, 0.0), v(0.0, HUGE, HUGE)), quat)
        }
        ("Quat::swing_twist", "zero axis") => {
            outcome(Quat::from_rotation_x(0.3).swing_twist(Vec3::ZERO), |(s, _)| quat(s))
        }
        ("Quat::swing_twist", "zero") => {
            outcome(q(0.0, 0.0, 0.0, 0.0).swing_twist(Vec3::Z), |(s, _)| quat(s))
        }
        ("Quat::twist_angle", "NaN axis") => {
            done(Quat::from_rotation_x(0.3).twist_angle(v(NAN, 0.0, 1.0)))
        }
        ("Quat::try_slerp", "NaN t") => outcome(Quat::IDENTITY.try_slerp(half, NAN), quat),
        ("Quat::try_slerp", "zero") => {
            outcome(Quat::IDENTITY.try_slerp(q(0.0, 0.0, 0.0, 0.0), 0.5), quat)
        }
        ("Quat::try_slerp", "half turn") => outcome(Quat::IDENTITY.try_slerp(half, 0.5), quat),
        ("Quat::to_euler", "gimbal lock") => {
            let e = locked().to_euler(EulerConvention::from_str("ZYX").unwrap());
            angles(e.angles, e.is_gimbal_locked())
        }
        ("Quat::to_euler", "zero") => {
            let e = q(0.0, 0.0, 0.0, 0.0).to_euler(EulerConvention::from_str("xyz").unwrap());
            angles(e.angles, e.is_gimbal_locked())
        }
        ("Quat::to_euler", "NaN") => {
            let e = q(NAN, 0.0, 0.0, 1.0).to_euler(EulerConvention::from_str("zxz").unwrap());
            angles(e.angles, false)
        }
        ("Quat::to_euler", "1e308") => {
            let e = q(HUGE, -HUGE, 0.5, HUGE).to_euler(EulerConvention::from_str("XYZ").unwrap());
            angles(e.angles, e.is_gimbal_locked())
        }
        ("EulerConvention::from_str", s) if s.starts_with('"') || s == "empty" => {
            let s = if s == "empty" { "" } else { s.trim_matches('"') };
            done(EulerConvention::from_str(s))
        }
        ("RotationMatrix::from_mat3", "non-orthonormal") => {
            outcome(RotationMatrix::from_mat3(diag(1.0, 1.0, 1.0 + 1e-6)), rotation)
        }
        ("RotationMatrix::from_mat3", "det -1") => {
            outcome(RotationMatrix::from_mat3(diag(1.0, 1.0, -1.0)), rotation)
        }
        ("RotationMatrix::from_mat3", "NaN") => {
            outcome(RotationMatrix::from_mat3(diag(1.0, NAN, 1.0)), rotation)
        }
        ("RotationMatrix::from_mat3", "zero") => {
            outcome(RotationMatrix::from_mat3(diag(0.0, 0.0, 0.0)), rotation)
        }
        ("RotationMatrix::from_mat3", "1e308") => {
            outcome(RotationMatrix::from_mat3(diag(HUGE, HUGE, HUGE)), rotation)
        }
        ("RotationMatrix::from_mat3", "half turn") => {
            outcome(RotationMatrix::from_mat3(diag(1.0, -1.0, -1.0)), rotation)
        }
        ("RotationMatrix::from_mat3_nearest", "zero") => {
            outcome(RotationMatrix::from_mat3_nearest(diag(0.0, 0.0, 0.0)), rotation)
        }
        ("RotationMatrix::from_mat3_nearest", "+inf") => {
            outcome(RotationMatrix::from_mat3_nearest(diag(INF, 1.0, 1.0)), rotation)
        }
        ("RotationMatrix::from_mat3_nearest", "1e308") => {
            let m = Mat3::rotation_x(0.3) * HUGE;
            outcome(RotationMatrix::from_mat3_nearest(m), rotation)
        }
        ("RotationMatrix::from_mat3_nearest", "subnormal") => {
            outcome(RotationMatrix::from_mat3_nearest(diag(SUB, SUB, SUB)), rotation)
        }
        ("RotationMatrix::from_mat3_nearest", "det -1") => {
            outcome(RotationMatrix::from_mat3_nearest(diag(1.0, 1.0, -1.0)), rotation)
        }
        ("RotationMatrix::from_mat3_nearest", "singular") => {
            outcome(RotationMatrix::from_mat3_nearest(diag(1.0, 0.0, 0.0)), rotation)
        }
        ("RotationMatrix::to_quat", "half turn") => {
            quat(&RotationMatrix::from_mat3(diag(-1.0, 1.0, -1.0)).unwrap().to_quat())
        }
        ("RotationMatrix::from_6d", "parallel") => {
            outcome(RotationMatrix::from_6d([1.0, 0.0, 0.0, 2.0, 0.0, 0.0]), rotation)
        }
        ("RotationMatrix::from_6d", "zero") => outcome(RotationMatrix::from_6d([0.0; 6]), rotation),
        ("RotationMatrix::from_6d", "NaN") => {
            outcome(RotationMatrix::from_6d([1.0, 0.0, 0.0, 0.0, NAN, 0.0]), rotation)
        }
        ("RotationMatrix::from_6d", "1e308") => {
            outcome(RotationMatrix::from_6d([HUGE, HUGE, 0.0, 0.0, HUGE, HUGE]), rotation)
        }
        ("RotationMatrix::from_6d_rows", "parallel") => {
            outcome(RotationMatrix::from_6d_rows([0.0, 1.0, 0.0, 0.0, -1.0, 0.0]), rotation)
        }
        ("Quat::from_6d", "subnormal") => {
            outcome(Quat::from_6d([SUB, 0.0, 0.0, 0.0, SUB, 0.0]), quat)
        }
        ("AxisAngle::new", "zero axis") => done(AxisAngle::new(Vec3::ZERO, 0.5)),
        ("AxisAngle::new", "NaN") => done(AxisAngle::new(v(1.0, NAN, 0.0), 0.5)),
        ("RotationVector::from_axis_angle", "zero axis") => {
            done(RotationVector::from_axis_angle(Vec3::ZERO, 0.5))
        }
        ("RotationVector::from_quat", "half turn") => {
            let r = RotationVector::from_quat(half).r;
            if (r.length() - PI).abs() < 1e-15 { "half turn" } else { "not pi" }.into()
        }
        ("GibbsVector::from_quat", "half turn") => done(GibbsVector::from_quat(half)),
        ("GibbsVector::from_quat", "zero") => done(GibbsVector::from_quat(q(0.0, 0.0, 0.0, 0.0))),
        ("GibbsVector::from_quat", "NaN") => done(GibbsVector::from_quat(q(0.0, 0.0, 0.0, NAN))),
        ("GibbsVector::to_quat", "+inf") => outcome(GibbsVector::new(v(INF, 0.0, 0.0)).to_quat(), quat),
        ("GibbsVector::to_quat", "1e308") => {
            outcome(GibbsVector::new(v(HUGE, HUGE, 0.0)).to_quat(), quat)
        }
        ("GibbsVector::compose", "half turn") => {
            let g = GibbsVector::new(Vec3::<f64>::X); // a quarter turn about x
            done(g.compose(&g))
        }
        ("GibbsVector::compose", "1e308") => {
            let g = GibbsVector::new(v(HUGE, HUGE, 0.0));
            done(g.compose(&GibbsVector::new(v(0.0, HUGE, HUGE))))
        }
        ("Mrp::shadow", "zero") => done(Mrp::new(Vec3::<f64>::ZERO).shadow()),
        ("Mrp::shadow", "NaN") => done(Mrp::new(v(NAN, 0.0, 0.0)).shadow()),
        ("Mrp::to_quat", "1e308") => quat(&Mrp::new(v(HUGE, 0.0, HUGE)).to_quat()),
        ("DavenportAxes::new", "not perpendicular") => {
            done(DavenportAxes::new(Frame::Intrinsic, [Vec3::X, v(1.0, 1.0, 0.0), Vec3::Z]))
        }
        ("DavenportAxes::new", "zero axis") => {
            done(DavenportAxes::<f64>::new(Frame::Intrinsic, [Vec3::X, Vec3::ZERO, Vec3::Z]))
        }
        ("DavenportAxes::new", "NaN") => {
            done(DavenportAxes::new(Frame::Extrinsic, [Vec3::X, Vec3::Y, v(0.0, NAN, 1.0)]))
        }
        ("Quat::to_davenport", "gimbal lock") => {
            let axes = DavenportAxes::new(Frame::Intrinsic, [Vec3::Z, Vec3::Y, Vec3::X]).unwrap();
            let d = locked().to_davenport(&axes);
            angles(d.angles, d.gimbal_lock)
        }
        ("SymmetryGroup::elements", "n = 0") => done(
            SymmetryGroup::Cyclic {
                n: 0,
                axis: versor::Axis::Z,
            }
            .elements::<f64>(),
        ),
        ("Quat::reduce", "empty") => done(Quat::from_rotation_z(0.4).reduce(&[], &[])),
        ("Quat::random_within", "NaN angle") => {
            let mut rng = rand::rngs::SmallRng::seed_from_u64(20);
            outcome(Quat::random_within(Quat::IDENTITY, NAN, &mut rng), quat)
        }
        ("Quat::random_within", "zero") => {
            let mut rng = rand::rngs::SmallRng::seed_from_u64(20);
            outcome(Quat::random_within(q(0.0, 0.0, 0.0, 0.0), 0.1, &mut rng), quat)
        }
        ("Affine3::from_mat4", "projective") => {
            let mut rows = Mat4::<f64>::IDENTITY.to_rows_array();
            rows[3][0] = 1e-300;
            done(Affine3::from_mat4(&Mat4::from_rows_array(rows)))
        }
        ("Affine3::from_mat4", "NaN") => {
            done(Affine3::from_mat4(&Mat4::from_translation(v(0.0, NAN, 0.0))))
        }
        ("Affine3::inverse", "singular") => done(Affine3::from_scale(v(1.0, 1.0, 0.0)).inverse()),
        ("Affine3::inverse", "NaN translation") => {
            done(Affine3::from_translation(v(NAN, 0.0, 0.0)).inverse())
        }
        ("Affine3::decompose", "zero scale") => {
            done(Affine3::from_scale(v(2.0, 0.0, 1.0)).decompose())
        }
        ("Affine3::decompose", "det -1") => outcome(
            Affine3::from_scale(v(1.0, -2.0, 1.0)).decompose(),
            |d| rotation(&d.rotation),
        ),
        ("Affine3::decompose", "+inf") => {
            done(Affine3::from_scale(v(1.0, INF, 1.0)).decompose())
        }
        ("Mat4::decompose", "projective") => {
            let mut rows = Mat4::<f64>::IDENTITY.to_rows_array();
            rows[3][3] = 2.0;
            done(Mat4::from_rows_array(rows).decompose())
        }
        ("RigidTransform::try_new", "zero") => {
            done(RigidTransform::try_new(q(0.0, 0.0, 0.0, 0.0), Vec3::X))
        }
        ("RigidTransform::try_new", "NaN translation") => {
            done(RigidTransform::try_new(Quat::IDENTITY, v(0.0, 0.0, NAN)))
        }
        ("RigidTransform::from_affine", "det -1") => {
            done(RigidTransform::from_affine(&Affine3::from_scale(v(-1.0, 1.0, 1.0))))
        }
        ("RigidTransform::from_affine", "non-orthonormal") => {
            done(RigidTransform::from_affine(&Affine3::from_scale(v(2.0, 2.0, 2.0))))
        }
        ("RigidTransform::from_mat4", "projective") => {
            let mut rows = Mat4::<f64>::IDENTITY.to_rows_array();
            rows[3][2] = -1.0;
            done(RigidTransform::from_mat4(&Mat4::from_rows_array(rows)))
        }
        ("DualQuat::try_normalize", "zero") => {
            done(DualQuat::new(q(0.0, 0.0, 0.0, 0.0), q(1.0, 0.0, 0.0, 0.0)).try_normalize())
        }
        ("DualQuat::try_normalize", "NaN") => {
            done(DualQuat::new(Quat::IDENTITY, q(NAN, 0.0, 0.0, 0.0)).try_normalize())
        }
        ("DualQuat::try_sclerp", "NaN t") => {
            let d = DualQuat::from_rotation_translation(Quat::from_rotation_y(0.5), Vec3::X);
            done(d.try_sclerp(&d, NAN))
        }
        ("KeyframeTrack::new", "empty") => done(track(&[])),
        ("KeyframeTrack::new", "length mismatch") => {
            done(KeyframeTrack::new(vec![0.0, 1.0], vec![Quat::IDENTITY]))
        }
        ("KeyframeTrack::new", "duplicate times") => done(track(&[0.0, 1.0, 1.0])),
        ("KeyframeTrack::new", "unsorted times") => done(track(&[0.0, 2.0, 1.0])),
        ("KeyframeTrack::new", "NaN time") => done(track(&[0.0, NAN])),
        ("KeyframeTrack::new", "+inf time") => done(track(&[0.0, INF])),
        ("KeyframeTrack::new", "zero") => done(KeyframeTrack::new(
            vec![0.0, 1.0],
            vec![Quat::IDENTITY, q(0.0, 0.0, 0.0, 0.0)],
        )),
        ("KeyframeTrack::new", "one key") => done(track(&[3.0])),
        ("KeyframeTrack::new", "1e308 span") => done(track(&[-HUGE, 0.0, HUGE])),
        ("KeyframeTrack::new", "1e308 gap") => done(track(&[-HUGE, HUGE])),
        ("KeyframeTrack::slerp", "before start") => outcome(track(&[0.0, 1.0]).unwrap().slerp(-0.5), quat),
        ("KeyframeTrack::slerp", "NaN t") => outcome(track(&[0.0, 1.0]).unwrap().slerp(NAN), quat),
        ("KeyframeTrack::slerp", "one key") => outcome(track(&[3.0]).unwrap().slerp(3.0), quat),
        ("KeyframeTrack::slerp", "1e308 span") => {
            outcome(track(&[-HUGE, 0.0, HUGE]).unwrap().slerp(0.6e308), quat)
        }
        ("KeyframeTrack::slerp", "subnormal span") => {
            outcome(track(&[0.0, SUB, 2.0 * SUB]).unwrap().slerp(SUB), quat)
        }
        ("KeyframeTrack::segment", "-inf") => done(track(&[0.0, 1.0]).unwrap().segment(-INF)),
        ("RotationSpline::new", "one key") => done(RotationSpline::new(track(&[1.0]).unwrap())),
        ("RotationSpline::new", "1e308 span") => {
            done(RotationSpline::new(track(&[-HUGE, 0.0, HUGE]).unwrap()))
        }
        ("RotationSpline::new", "1e100 span") => {
            done(RotationSpline::new(track(&[-1e100, 0.0, 1e100]).unwrap()))
        }
        ("RotationSpline::new", "half turn in a 1e-99 gap") => {
            // Found by the interpolation fuzzer: the rates' iteration diverges.
            let times = vec![-1.0, -6e-99, 2e-182, 0.5, PI];
            let z = Quat::from_rotation_z(1.0);
            let rotations = vec![Quat::IDENTITY, Quat::IDENTITY, Quat::new(0.0, 1.0, 0.0, 0.0), z, z];
            done(RotationSpline::new(KeyframeTrack::new(times, rotations).unwrap()))
        }
        ("RotationSpline::new", "subnormal span") => {
            done(RotationSpline::new(track(&[0.0, SUB, 2.0 * SUB, 3.0 * SUB]).unwrap()))
        }
        ("RotationSpline::eval", "after end") => outcome(spline(&[0.0, 1.0, 2.0]).eval(2.5), quat),
        ("RotationSpline::eval", "NaN t") => outcome(spline(&[0.0, 1.0, 2.0]).eval(NAN), quat),
        ("RotationSpline::eval", "1e100 span") => {
            outcome(spline(&[-1e100, 0.0, 1e100]).eval(0.6e100), quat)
        }
        ("RotationSpline::eval_with", "after end, Continue") => outcome(
            spline(&[0.0, 1.0, 2.0]).eval_with(7.0, Extrapolation::Continue),
            quat,
        ),
        ("RotationSpline::eval_with", "1e308, Continue") => outcome(
            spline(&[0.0, 1.0, 2.0]).eval_with(HUGE, Extrapolation::Continue),
            quat,
        ),
        ("RotationSpline::eval_with", "+inf, Continue") => outcome(
            spline(&[0.0, 1.0, 2.0]).eval_with(INF, Extrapolation::Continue),
            quat,
        ),
        ("Squad::eval", "after end") => {
            outcome(Squad::new(track(&[0.0, 1.0, 2.0]).unwrap()).eval(3.0), quat)
        }
        ("BezierSpline::eval", "+inf") => outcome(
            BezierSpline::catmull_rom(track(&[0.0, 1.0, 2.0]).unwrap()).eval(INF),
            quat,
        ),
        ("CumulativeBSpline::eval", "before start") => outcome(
            CumulativeBSpline::new(track(&[0.0, 1.0, 2.0, 3.0]).unwrap()).eval(-1.0),
            quat,
        ),
        ("Quat::chordal_mean", "empty") => outcome(Quat::<f64>::chordal_mean(&[], None), quat),
        ("Quat::chordal_mean", "zero") => outcome(
            Quat::chordal_mean(&[Quat::IDENTITY, q(0.0, 0.0, 0.0, 0.0)], None),
            quat,
        ),
        ("Quat::chordal_mean", "NaN") => outcome(
            Quat::chordal_mean(&[Quat::IDENTITY, q(0.0, NAN, 0.0, 1.0)], None),
            quat,
        ),
        ("Quat::chordal_mean", "negative weight") => outcome(
            Quat::chordal_mean(&[Quat::IDENTITY, half], Some(&[1.0, -1.0])),
            quat,
        ),
        ("Quat::chordal_mean", "zero weights") => outcome(
            Quat::chordal_mean(&[Quat::IDENTITY, half], Some(&[0.0, 0.0])),
            quat,
        ),
        ("Quat::chordal_mean", "length mismatch") => outcome(
            Quat::chordal_mean(&[Quat::IDENTITY, half], Some(&[1.0])),
            quat,
        ),
        ("Quat::chordal_mean", "antipodal") => {
            let r = Quat::from_rotation_y(0.8);
            outcome(Quat::chordal_mean(&[r, -r], None), quat)
        }
        ("Quat::chordal_mean", "1e308") => outcome(
            Quat::chordal_mean(&[q(HUGE, 0.0, 0.0, HUGE), q(0.0, HUGE, 0.0, HUGE)], None),
            quat,
        ),
        ("Quat::karcher_mean", "empty") => done(Quat::<f64>::karcher_mean(&[], None, ok_tol)),
        ("Quat::karcher_mean", "NaN tolerance") => {
            let opts = KarcherOptions {
                tolerance: NAN,
                ..ok_tol
            };
            done(Quat::karcher_mean(&[Quat::IDENTITY, half], None, opts))
        }
        ("Quat::align_vectors", "empty") => done(Quat::<f64>::align_vectors(&[], &[], None)),
        ("Quat::align_vectors", "length mismatch") => {
            let (a, b) = pairs(3);
            done(Quat::align_vectors(&a, &b[..2], None))
        }
        ("Quat::align_vectors", "NaN") => {
            let (mut a, b) = pairs(3);
            a[1].y = NAN;
            done(Quat::align_vectors(&a, &b, None))
        }
        ("Quat::align_vectors", "two infinite weights") => {
            let (a, b) = pairs(3);
            done(Quat::align_vectors(&a, &b, Some(&[INF, 1.0, INF])))
        }
        ("Quat::align_vectors", "negative weight") => {
            let (a, b) = pairs(3);
            done(Quat::align_vectors(&a, &b, Some(&[1.0, -1.0, 1.0])))
        }
        ("Quat::align_vectors", "zero weights") => {
            let (a, b) = pairs(3);
            done(Quat::align_vectors(&a, &b, Some(&[0.0; 3])))
        }
        ("Quat::align_vectors", "antiparallel") => {
            outcome(Quat::align_vectors(&[Vec3::X], &[-Vec3::X], None), |r| quat(&r.rotation))
        }
        ("Quat::align_vectors", "zero") => outcome(
            Quat::align_vectors(&[Vec3::ZERO, Vec3::ZERO], &[Vec3::ZERO, Vec3::ZERO], None),
            |r| quat(&r.rotation),
        ),
        ("Quat::align_vectors", "1e308") => {
            let (a, b) = pairs(3);
            let (a, b): (Vec<_>, Vec<_>) = (a.iter().map(|&x| x * HUGE).collect(), b.iter().map(|&x| x * HUGE).collect());
            outcome(Quat::align_vectors(&a, &b, None), |r| quat(&r.rotation))
        }
        ("Quat::align_vectors_primary", "zero") => {
            let (a, b) = pairs(2);
            done(Quat::align_vectors_primary(Vec3::ZERO, Vec3::X, &a, &b, None))
        }
        ("Quat::align_vectors_with_sensitivity", "one pair") => {
            let (a, b) = pairs(1);
            done(Quat::align_vectors_with_sensitivity(&a, &b, None))
        }
        ("RigidTransform::align_points", "empty") => {
            done(RigidTransform::<f64>::align_points(&[], &[], None))
        }
        ("AxisConvention::parse", s) if s.starts_with('"') || s == "empty" => {
            let s = if s == "empty" { "" } else { s.trim_matches('"') };
            done(AxisConvention::parse(s))
        }
        ("AxisConvention::change_to", "world to body") => {
            done(AxisConvention::ENU.change_to(AxisConvention::FLU))
        }
        ("AxisChange::to_rotation_matrix", "handedness change") => done(
            AxisConvention::FLU
                .change_to(AxisConvention::RUF)
                .unwrap()
                .to_rotation_matrix::<f64>(),
        ),
        ("PoseConvention::parse", s) if s.starts_with('"') => {
            done(PoseConvention::parse(s.trim_matches('"')))
        }
        ("ConventionChange::new", "handedness change") => done(ConventionChange::new(
            PoseConvention::new(AxisConvention::ENU, AxisConvention::FLU),
            PoseConvention::new(AxisConvention::ENU, AxisConvention::RUF),
        )),
        ("PoseConvention::look_to", "parallel") => {
            let p = PoseConvention::new(AxisConvention::ENU, AxisConvention::FLU);
            outcome(p.look_to(v(0.0, 0.0, 2.0), Vec3::Z), rotation)
        }
        ("PoseConvention::look_to", "zero") => {
            let p = PoseConvention::new(AxisConvention::ENU, AxisConvention::FLU);
            outcome(p.look_to(Vec3::ZERO, Vec3::Z), rotation)
        }
        ("PoseConvention::look_to", "NaN") => {
            let p = PoseConvention::new(AxisConvention::ENU, AxisConvention::FLU);
            outcome(p.look_to(Vec3::X, v(0.0, NAN, 1.0)), rotation)
        }
        ("PoseConvention::look_to", "handedness change") => {
            let p = PoseConvention::new(AxisConvention::ENU, AxisConvention::RUF);
            outcome(p.look_to(Vec3::X, Vec3::Z), rotation)
        }
        ("PoseConvention::look_at", "eye = target") => {
            let p = PoseConvention::same(AxisConvention::RUB);
            done(p.look_at(Vec3::<f64>::X, Vec3::X, Vec3::Y))
        }
        ("FrameGraph::add_root", "duplicate name") => done(graph().add_root("world", None)),
        ("FrameGraph::add_frame", "unknown parent") => {
            done(graph().add_frame("arm", "nowhere", RigidTransform::IDENTITY, None))
        }
        ("FrameGraph::add_frame", "NaN") => {
            let pose = RigidTransform::new(Quat::IDENTITY, v(NAN, 0.0, 0.0));
            done(graph().add_frame("arm", "robot", pose, None))
        }
        ("FrameGraph::add_axes_frame", "parent without axes") => {
            done(graph().add_axes_frame("camera", "other", AxisConvention::RDF))
        }
        ("FrameGraph::connect", "cycle") => {
            done(graph().connect("robot", "world", RigidTransform::IDENTITY))
        }
        ("FrameGraph::connect", "child has parent") => {
            done(graph().connect("other", "robot", RigidTransform::IDENTITY))
        }
        ("FrameGraph::transform", "disconnected") => done(graph().transform("other", "robot")),
        ("FrameGraph::transform", "unknown frame") => done(graph().transform("world", "moon")),
        ("FrameGraph::path", "disconnected") => done(graph().path("robot", "other")),
        _ => panic!("hostile_input.md names an entry point or input this test does not know: {entry} / {input}"),
    }
}

#[test]
fn every_row_of_the_library_table_holds() {
    let rows = rows("Library");
    assert!(rows.len() > 150, "the table lost rows: {}", rows.len());
    let mut seen = std::collections::HashSet::new();
    let mut wrong = Vec::new();
    for row in &rows {
        let [entry, input, expected] = row.as_slice() else {
            panic!("a row needs three cells: {row:?}");
        };
        assert!(seen.insert((entry, input)), "row twice: {entry} / {input}");
        let got = library(entry, input);
        if &got != expected {
            wrong.push(format!(
                "{entry} / {input}: table says {expected}, got {got}"
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "rows that do not hold:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn an_unknown_row_fails() {
    let r = std::panic::catch_unwind(|| library("Quat::try_normalize", "purple"));
    assert!(r.is_err());
}
