//! Axis conventions: every code to every other within its alphabet, both ways, on random
//! rotations and points, checked against the matrix formula `C_b^T C_a` and bit for bit on the
//! way back; the named examples (Unity/ROS, OpenCV/OpenGL, ENU/NED, ENU-FLU/NED-FRD as MAVROS,
//! glTF) against values worked out by hand.

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};
use versor::{
    AxisAlphabet, AxisConvention, ConventionChange, Error, EulerConvention, Handedness, Mat3, Mat4,
    PoseConvention, Quat, RigidTransform, RotationMatrix, Vec3,
};

/// splitmix64: a seeded stream of numbers in [-1, 1), so the test needs no generator crate.
struct Stream(u64);

impl Stream {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn vec3(&mut self) -> Vec3<f64> {
        Vec3::new(self.next(), self.next(), self.next()) * 10.0
    }
    fn quat(&mut self) -> Quat<f64> {
        Quat::new(self.next(), self.next(), self.next(), self.next())
            .normalize()
            .canonical()
    }
}

fn bits3(v: Vec3<f64>) -> [u64; 3] {
    v.to_array().map(f64::to_bits)
}

fn bits4(q: Quat<f64>) -> [u64; 4] {
    q.to_array().map(f64::to_bits)
}

fn bits_mat4(m: &Mat4<f64>) -> [[u64; 4]; 4] {
    m.to_rows_array().map(|r| r.map(f64::to_bits))
}

fn bits_mat3(m: &Mat3<f64>) -> [[u64; 3]; 3] {
    m.to_rows_array().map(|r| r.map(f64::to_bits))
}

/// `M_W A M_B^T` by plain matrix products with the basis matrices: the reference formula.
fn by_formula(from: PoseConvention, to: PoseConvention, a: &Mat3<f64>) -> Mat3<f64> {
    let m_w = to.world.basis::<f64>().transpose() * from.world.basis();
    let m_b = to.body.basis::<f64>().transpose() * from.body.basis();
    m_w * *a * m_b.transpose()
}

/// Checks one change on a rotation, a quaternion, a pose, a 4x4 matrix and points: equal to
/// the formula, exact where exactness is claimed, bit for bit on the way back.
fn check_change(from: PoseConvention, to: PoseConvention, s: &mut Stream) {
    let c = ConventionChange::new(from, to).unwrap();
    let back = ConventionChange::new(to, from).unwrap();
    assert_eq!(back, c.inverse());
    let q = s.quat();
    let r = q.to_rotation_matrix();
    let t = s.vec3();
    let p = s.vec3();

    // Rotation matrices: exactly the formula (products with 0 and 1), back bit for bit.
    let r2 = c.convert_rotation_matrix(&r);
    assert_eq!(
        *r2.as_mat3(),
        by_formula(from, to, r.as_mat3()),
        "{from} -> {to}"
    );
    assert_eq!(
        bits_mat3(back.convert_rotation_matrix(&r2).as_mat3()),
        bits_mat3(r.as_mat3())
    );

    // Quaternions: the same rotation; exact when world and body change alike.
    let q2 = c.convert_quat(q);
    assert!(q2.w >= 0.0);
    let exact = c.world() == c.body();
    let tol = if exact { 1e-15 } else { 2e-15 };
    assert!(
        q2.to_rotation_matrix().max_abs_diff(&r2) <= tol,
        "{from} -> {to}: {q2:?} {}",
        q2.to_rotation_matrix().max_abs_diff(&r2)
    );
    let q3 = back.convert_quat(q2);
    if exact {
        // A signed permutation: every output component is an input component or its negation.
        let a = q.to_array();
        for x in q2.to_array() {
            assert!(a.iter().any(|&y| x == y || x == -y), "{from} -> {to}");
        }
        assert_eq!(bits4(q3), bits4(q), "{from} -> {to}");
    } else {
        assert!(q3.rotation_diff(q) < 1e-15, "{from} -> {to}");
    }

    // Points: a body point, rotated into the world, is the same physical point either way.
    let world_point = c.world().vector(r * p);
    let via_new = r2 * c.body().vector(p);
    assert!(world_point.max_abs_diff(via_new) < 1e-14);
    assert_eq!(
        bits3(c.world().inverse().vector(c.world().vector(p))),
        bits3(p)
    );

    // Poses: translation by M_W exactly; back bit for bit when the quaternion is exact.
    let pose = RigidTransform::new(q, t);
    let pose2 = c.convert_rigid(&pose);
    assert_eq!(pose2.translation, c.world().vector(t));
    if exact {
        assert_eq!(back.convert_rigid(&pose2), pose);
    }

    // 4x4 matrices: any matrix, exactly, back bit for bit.
    let m = Mat4::from_rows_array([
        [s.next(), s.next(), s.next(), s.next()],
        [s.next(), s.next(), s.next(), s.next()],
        [s.next(), s.next(), s.next(), s.next()],
        [s.next(), s.next(), s.next(), s.next()],
    ]);
    let m2 = c.convert_mat4(&m);
    assert_eq!(m2.linear(), by_formula(from, to, &m.linear()));
    assert_eq!(bits_mat4(&back.convert_mat4(&m2)), bits_mat4(&m));
    let rigid4 = c.convert_mat4(&Mat4::from_mat3_translation(*r.as_mat3(), t));
    assert_eq!(rigid4.linear(), *r2.as_mat3());
    assert_eq!(rigid4.translation(), pose2.translation);
}

#[test]
fn every_code_to_every_other_both_ways() {
    let mut s = Stream(19);
    for alphabet in [AxisAlphabet::Body, AxisAlphabet::World] {
        let all = AxisConvention::all(alphabet);
        for a in all {
            for b in all {
                // Vectors, any handedness: the formula, and back bit for bit.
                let m = a.change_to(b).unwrap();
                let v = s.vec3();
                let w = m.vector(v);
                assert_eq!(
                    w,
                    b.basis::<f64>().transpose() * a.basis() * v,
                    "{a} -> {b}"
                );
                assert_eq!(bits3(b.change_to(a).unwrap().vector(w)), bits3(v));
                // A signed zero keeps its sign through the round trip.
                let z = Vec3::new(-0.0, 0.0, -0.0);
                assert_eq!(bits3(m.inverse().vector(m.vector(z))), bits3(z));
                // Attitudes with one code for world and body.
                check_change(PoseConvention::same(a), PoseConvention::same(b), &mut s);
            }
        }
    }
}

#[test]
fn world_and_body_codes_from_different_alphabets() {
    let mut s = Stream(103);
    let worlds = AxisConvention::all(AxisAlphabet::World);
    let bodies = AxisConvention::all(AxisAlphabet::Body);
    let mut exact = 0;
    let mut n = 0;
    for (i, &wa) in worlds.iter().enumerate() {
        for &wb in &worlds {
            // A body pair whose handedness change matches the world's, varying with i.
            let ba = bodies[(i * 7) % 48];
            for &bb in bodies.iter().skip(i % 5).step_by(5) {
                if ba.handedness() != wa.handedness() || bb.handedness() != wb.handedness() {
                    continue;
                }
                let (from, to) = (PoseConvention::new(wa, ba), PoseConvention::new(wb, bb));
                check_change(from, to, &mut s);
                n += 1;
                exact += usize::from(
                    from.change_to(to).unwrap().world() == from.change_to(to).unwrap().body(),
                );
            }
        }
    }
    assert!(n > 2000 && exact > 0, "{n} {exact}");
}

#[test]
fn every_alias_to_every_other() {
    let mut s = Stream(7);
    for (name_a, a, _) in AxisConvention::ALIASES {
        assert_eq!(AxisConvention::parse(&name_a.to_uppercase()), Ok(a));
        for (name_b, b, _) in AxisConvention::ALIASES {
            let (pa, pb) = (PoseConvention::parse(name_a), PoseConvention::parse(name_b));
            if a.alphabet() != b.alphabet() {
                assert_eq!(
                    a.change_to(b),
                    Err(Error::AlphabetMismatch),
                    "{name_a} {name_b}"
                );
                assert_eq!(
                    ConventionChange::new(pa.unwrap(), pb.unwrap()),
                    Err(Error::AlphabetMismatch)
                );
                continue;
            }
            check_change(pa.unwrap(), pb.unwrap(), &mut s);
        }
    }
}

#[test]
fn unity_to_ros_and_the_left_hand_rule() {
    let unity = PoseConvention::parse("unity").unwrap();
    let ros = PoseConvention::parse("ros").unwrap();
    assert_eq!(unity.world.handedness(), Handedness::Left);
    let c = unity.change_to(ros).unwrap();
    // Unity's +90 degrees about up (y) turns forward (z) into right (x), by the same formula
    // as anywhere: the left-hand rule, clockwise seen from above.
    let yaw = Quat::from_rotation_y(FRAC_PI_2);
    assert!((yaw * Vec3::Z).max_abs_diff(Vec3::X) < 1e-15);
    // In ROS it is -90 degrees about z (forward x into right -y), exactly.
    let q = c.convert_quat(yaw);
    assert_eq!(q.to_array(), [0.0, 0.0, -yaw.y, yaw.w]);
    assert!(q.eq_rotation(Quat::from_rotation_z(-FRAC_PI_2), 1e-16));
    assert!((q * Vec3::X).max_abs_diff(-Vec3::Y) < 1e-15);
    // Points: Unity (right 1, up 2, forward 3) is ROS (forward 3, left -1, up 2).
    let p = c.world().vector(Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(p, Vec3::new(3.0, -1.0, 2.0));
    // Unreal (FRU, left-handed, z up): the same yaw is +90 about its z.
    let unreal = PoseConvention::parse("unreal").unwrap();
    let q_unreal = unity.change_to(unreal).unwrap().convert_quat(yaw);
    assert!(q_unreal.eq_rotation(Quat::from_rotation_z(FRAC_PI_2), 1e-16));
}

#[test]
fn opencv_camera_pose_to_opengl() {
    // The same camera in an ENU world, body axes OpenCV (RDF) or OpenGL (RUB): the y and z
    // columns of world_from_camera flip, the translation stays.
    let cv = PoseConvention::new(
        AxisConvention::ENU,
        AxisConvention::parse("opencv").unwrap(),
    );
    let gl = PoseConvention::new(
        AxisConvention::ENU,
        AxisConvention::parse("opengl").unwrap(),
    );
    let c = cv.change_to(gl).unwrap();
    let r = Quat::new(0.1, -0.7, 0.3, 0.6)
        .normalize()
        .to_rotation_matrix();
    let r2 = c.convert_rotation_matrix(&r);
    for i in 0..3 {
        assert_eq!(r2.get(i, 0), r.get(i, 0));
        assert_eq!(r2.get(i, 1), -r.get(i, 1));
        assert_eq!(r2.get(i, 2), -r.get(i, 2));
    }
    // A point 2 m in front of the camera and 1 m below its centre.
    assert_eq!(
        c.body().vector(Vec3::new(0.0, 1.0, 2.0)),
        Vec3::new(0.0, -1.0, -2.0)
    );
    // The quaternion: a half turn about the camera's x on the right, exact.
    let q = r.to_quat();
    let q2 = c.convert_quat(q);
    assert!(q2.eq_rotation(q * Quat::new(1.0, 0.0, 0.0, 0.0), 0.0));
    // Both cameras looking at the same target from look_at agree with the conversion.
    let eye = Vec3::new(1.0, 2.0, 3.0);
    let target = Vec3::new(0.0, 5.0, 0.0);
    let a = cv.look_at(eye, target, Vec3::Z).unwrap();
    let b = gl.look_at(eye, target, Vec3::Z).unwrap();
    assert!(c.convert_rigid(&a).max_abs_diff(&b) < 1e-15);
}

#[test]
fn enu_to_ned() {
    let c = PoseConvention::parse("enu")
        .unwrap()
        .change_to(PoseConvention::parse("ned").unwrap())
        .unwrap();
    // east 1, north 2, up 3 is north 2, east 1, down -3.
    assert_eq!(
        c.world().vector(Vec3::new(1.0, 2.0, 3.0)),
        Vec3::new(2.0, 1.0, -3.0)
    );
    assert_eq!(
        AxisConvention::ENU
            .change_to(AxisConvention::NWU)
            .unwrap()
            .vector(Vec3::new(1.0, 2.0, 3.0)),
        Vec3::new(2.0, -1.0, 3.0)
    );
    // ENU to NED is a half turn about the north-east diagonal (both are right-handed): up
    // becomes down, so a turn by a about up is R_z(-a) in NED.
    let q = c.convert_quat(Quat::from_rotation_z(0.3));
    assert!(q.eq_rotation(Quat::from_rotation_z(-0.3), 1e-16));
}

#[test]
fn enu_flu_to_ned_frd_as_mavros() {
    // MAVROS: q_ned_frd = q_enu_to_ned * q_enu_flu * q_flu_to_frd. A body facing east with no
    // tilt in ENU/FLU (identity) has heading +90 degrees in NED/FRD.
    let from = PoseConvention::parse("enu/flu").unwrap();
    let to = PoseConvention::parse("ned/frd").unwrap();
    let c = from.change_to(to).unwrap();
    let east = c.convert_rotation_matrix(&RotationMatrix::IDENTITY);
    assert_eq!(
        *east.as_mat3(),
        Mat3::from_rows_array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    );
    // yaw, pitch, roll (intrinsic ZYX): yaw_ned = 90 degrees - yaw_enu; pitch changes sign
    // (about left, positive nose down; about right, positive nose up); roll is kept.
    let zyx = EulerConvention::INTRINSIC_ZYX;
    for [yaw, pitch, roll] in [[0.3, 0.2, 0.1], [-2.0, -0.7, 1.2], [FRAC_PI_4, 0.0, -0.4]] {
        let q = Quat::from_euler(zyx, [yaw, pitch, roll]);
        let ned = c.convert_quat(q);
        let expected = Quat::from_euler(zyx, [FRAC_PI_2 - yaw, -pitch, roll]);
        assert!(ned.eq_rotation(expected, 4e-16), "{ned:?} {expected:?}");
        // The matrix route agrees.
        let m = c.convert_rotation_matrix(&q.to_rotation_matrix());
        assert!(m.max_abs_diff(&expected.to_rotation_matrix()) < 1e-15);
        // And back.
        assert!(c.inverse().convert_quat(ned).eq_rotation(q, 4e-16));
    }
    // A position: east 10, north 20, up 5 is north 20, east 10, down -5.
    let pose = RigidTransform::from_translation(Vec3::new(10.0, 20.0, 5.0));
    assert_eq!(
        c.convert_rigid(&pose).translation,
        Vec3::new(20.0, 10.0, -5.0)
    );
}

#[test]
fn gltf_assets() {
    // glTF: y up, the asset's front +z, its right -x (LUF). In ROS the front is x, left y.
    let gltf = AxisConvention::parse("gltf").unwrap();
    assert_eq!(gltf.handedness(), Handedness::Right);
    let to_ros = gltf.change_to(AxisConvention::FLU).unwrap();
    assert_eq!(to_ros.vector(Vec3::new(0.0, 0.0, 1.0)), Vec3::X);
    assert_eq!(to_ros.vector(Vec3::new(-1.0, 0.0, 0.0)), -Vec3::Y);
    // glTF to three.js (RUB) is a half turn about up: a turn about y stays a turn about y,
    // and the quaternion conversion is exact.
    let c = PoseConvention::same(gltf)
        .change_to(PoseConvention::parse("threejs").unwrap())
        .unwrap();
    let spin = Quat::from_rotation_y(0.4);
    assert_eq!(c.convert_quat(spin), spin);
    let tilt = Quat::from_rotation_x(0.4);
    assert_eq!(c.convert_quat(tilt), Quat::from_rotation_x(-0.4));
}

#[test]
fn f32_is_exact_too() {
    let mut s = Stream(32);
    let all = AxisConvention::all(AxisAlphabet::Body);
    for a in all {
        for b in all {
            let c = PoseConvention::same(a)
                .change_to(PoseConvention::same(b))
                .unwrap();
            let q: Quat<f32> = s.quat().cast::<f32>().normalize().canonical();
            let back = c.inverse().convert_quat(c.convert_quat(q));
            assert_eq!(
                back.to_array().map(f32::to_bits),
                q.to_array().map(f32::to_bits)
            );
            let p = RigidTransform::new(q, s.vec3().cast::<f32>());
            assert_eq!(c.inverse().convert_rigid(&c.convert_rigid(&p)), p);
            let r = q.to_rotation_matrix();
            assert_eq!(
                c.inverse()
                    .convert_rotation_matrix(&c.convert_rotation_matrix(&r)),
                r
            );
        }
    }
}
