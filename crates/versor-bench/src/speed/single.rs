//! The single-value cases: mathbench-rs's operations, each as a loop of independent calls over
//! [`BATCH`] random inputs, for every library that has the operation.
//!
//! Types: versor's `Quat`, `Vec3`, `Vec4`, `Mat3`, `Mat4`, `RotationMatrix`; glam's `Quat`,
//! `Vec3`, `Vec4`, `Mat3`, `Mat4` (`DQuat`, ... in `f64`; the `f32` `Quat`, `Vec4` and `Mat4`
//! are SSE2 vectors, `Vec3` and `Mat3` are not); nalgebra's `UnitQuaternion`, `Vector3`,
//! `Vector4`, `Matrix3`, `Matrix4`, `Rotation3`; cgmath's `Quaternion`, `Vector3`, `Vector4`,
//! `Matrix3`, `Matrix4`; ultraviolet's `Rotor3`, `Vec3`, `Vec4`, `Mat3`, `Mat4` (`DRotor3`, ...
//! in `f64`). ultraviolet's rotor product composes in the same order as a quaternion product.

use super::inputs::Inputs;
use super::{binary, ternary, unary, Case, BATCH};

/// Every single-value case, `f32` then `f64`.
pub fn cases() -> Vec<Case> {
    let inputs = Inputs::new(BATCH);
    let mut v = f32_cases(&inputs);
    v.extend(f64_cases(&inputs));
    v
}

/// The note of the Euler cases.
pub const EULER_NOTE: &str = "Convention: intrinsic ZYX (yaw, pitch, roll; nalgebra's \
     roll-pitch-yaw) for versor, glam and nalgebra; cgmath's `Euler` is intrinsic XYZ and \
     ultraviolet's `from_euler_angles` is its own yaw-pitch-roll order (both Tait-Bryan, the \
     same work). ultraviolet has no rotor to Euler angles.";

macro_rules! precision_cases {
    ($fn_name:ident, $t:ident, $prec:literal,
     glam: ($gq:ty, $gv3:ty, $gv4:ty, $gm3:ty, $gm4:ty),
     uv: ($uq:ty, $uv3:ty, $uv4:ty, $um3:ty, $um4:ty)) => {
        /// The cases in one precision.
        pub fn $fn_name(inp: &Inputs) -> Vec<Case> {
            use cgmath::{Matrix as _, SquareMatrix as _};
            use nalgebra as na;
            use ultraviolet::interp::Slerp as _;
            use versor::{EulerConvention, Mat3, Mat4, Quat, RotationMatrix, Vec3, Vec4};

            let c = |x: f64| x as $t;
            let rows3 = |m: &[[f64; 3]; 3]| m.map(|r| r.map(c));
            let rows4 = |m: &[[f64; 4]; 4]| m.map(|r| r.map(c));
            let cols3 = |m: &[[f64; 3]; 3]| [0, 1, 2].map(|j| [0, 1, 2].map(|i| c(m[i][j])));
            let cols4 = |m: &[[f64; 4]; 4]| [0, 1, 2, 3].map(|j| [0, 1, 2, 3].map(|i| c(m[i][j])));

            // versor
            let v_quat = |s: &[[f64; 4]]| -> Vec<Quat<$t>> {
                s.iter().map(|q| Quat::from_array(q.map(c))).collect()
            };
            let v_vec3 = |s: &[[f64; 3]]| -> Vec<Vec3<$t>> {
                s.iter().map(|v| Vec3::from_array(v.map(c))).collect()
            };
            let v_vec4 = |s: &[[f64; 4]]| -> Vec<Vec4<$t>> {
                s.iter().map(|v| Vec4::from_array(v.map(c))).collect()
            };
            let v_mat3 = |s: &[[[f64; 3]; 3]]| -> Vec<Mat3<$t>> {
                s.iter().map(|m| Mat3::from_rows_array(rows3(m))).collect()
            };
            let v_mat4 = |s: &[[[f64; 4]; 4]]| -> Vec<Mat4<$t>> {
                s.iter().map(|m| Mat4::from_rows_array(rows4(m))).collect()
            };
            let v_rot = |s: &[[[f64; 3]; 3]]| -> Vec<RotationMatrix<$t>> {
                s.iter()
                    .map(|m| RotationMatrix::from_mat3(Mat3::from_rows_array(rows3(m))).unwrap())
                    .collect()
            };
            // glam
            let g_quat = |s: &[[f64; 4]]| -> Vec<$gq> {
                s.iter().map(|q| <$gq>::from_array(q.map(c))).collect()
            };
            let g_vec3 = |s: &[[f64; 3]]| -> Vec<$gv3> {
                s.iter().map(|v| <$gv3>::from_array(v.map(c))).collect()
            };
            let g_vec4 = |s: &[[f64; 4]]| -> Vec<$gv4> {
                s.iter().map(|v| <$gv4>::from_array(v.map(c))).collect()
            };
            let g_mat3 = |s: &[[[f64; 3]; 3]]| -> Vec<$gm3> {
                s.iter()
                    .map(|m| <$gm3>::from_cols_array_2d(&cols3(m)))
                    .collect()
            };
            let g_mat4 = |s: &[[[f64; 4]; 4]]| -> Vec<$gm4> {
                s.iter()
                    .map(|m| <$gm4>::from_cols_array_2d(&cols4(m)))
                    .collect()
            };
            // nalgebra
            let n_quat = |s: &[[f64; 4]]| -> Vec<na::UnitQuaternion<$t>> {
                s.iter()
                    .map(|q| {
                        na::UnitQuaternion::new_unchecked(na::Quaternion::new(
                            c(q[3]),
                            c(q[0]),
                            c(q[1]),
                            c(q[2]),
                        ))
                    })
                    .collect()
            };
            let n_vec3 = |s: &[[f64; 3]]| -> Vec<na::Vector3<$t>> {
                s.iter().map(|v| na::Vector3::from(v.map(c))).collect()
            };
            let n_vec4 = |s: &[[f64; 4]]| -> Vec<na::Vector4<$t>> {
                s.iter().map(|v| na::Vector4::from(v.map(c))).collect()
            };
            let n_mat3 = |s: &[[[f64; 3]; 3]]| -> Vec<na::Matrix3<$t>> {
                s.iter().map(|m| na::Matrix3::from(cols3(m))).collect()
            };
            let n_mat4 = |s: &[[[f64; 4]; 4]]| -> Vec<na::Matrix4<$t>> {
                s.iter().map(|m| na::Matrix4::from(cols4(m))).collect()
            };
            let n_rot = |s: &[[[f64; 3]; 3]]| -> Vec<na::Rotation3<$t>> {
                s.iter()
                    .map(|m| na::Rotation3::from_matrix_unchecked(na::Matrix3::from(cols3(m))))
                    .collect()
            };
            // cgmath
            let c_quat = |s: &[[f64; 4]]| -> Vec<cgmath::Quaternion<$t>> {
                s.iter()
                    .map(|q| cgmath::Quaternion::new(c(q[3]), c(q[0]), c(q[1]), c(q[2])))
                    .collect()
            };
            let c_vec3 = |s: &[[f64; 3]]| -> Vec<cgmath::Vector3<$t>> {
                s.iter().map(|v| cgmath::Vector3::from(v.map(c))).collect()
            };
            let c_vec4 = |s: &[[f64; 4]]| -> Vec<cgmath::Vector4<$t>> {
                s.iter().map(|v| cgmath::Vector4::from(v.map(c))).collect()
            };
            let c_mat3 = |s: &[[[f64; 3]; 3]]| -> Vec<cgmath::Matrix3<$t>> {
                s.iter().map(|m| cgmath::Matrix3::from(cols3(m))).collect()
            };
            let c_mat4 = |s: &[[[f64; 4]; 4]]| -> Vec<cgmath::Matrix4<$t>> {
                s.iter().map(|m| cgmath::Matrix4::from(cols4(m))).collect()
            };
            // ultraviolet
            let u_quat = |s: &[[f64; 4]]| -> Vec<$uq> {
                s.iter()
                    .map(|q| <$uq>::from_quaternion_array(q.map(c)))
                    .collect()
            };
            let u_vec3 = |s: &[[f64; 3]]| -> Vec<$uv3> {
                s.iter().map(|v| <$uv3>::from(v.map(c))).collect()
            };
            let u_vec4 = |s: &[[f64; 4]]| -> Vec<$uv4> {
                s.iter().map(|v| <$uv4>::from(v.map(c))).collect()
            };
            let u_mat3 = |s: &[[[f64; 3]; 3]]| -> Vec<$um3> {
                s.iter()
                    .map(|m| {
                        let k = cols3(m);
                        <$um3>::new(k[0].into(), k[1].into(), k[2].into())
                    })
                    .collect()
            };
            let u_mat4 = |s: &[[[f64; 4]; 4]]| -> Vec<$um4> {
                s.iter()
                    .map(|m| {
                        let k = cols4(m);
                        <$um4>::new(k[0].into(), k[1].into(), k[2].into(), k[3].into())
                    })
                    .collect()
            };
            let ts: Vec<$t> = inp.ts.iter().map(|&t| c(t)).collect();
            let e = |s: &[[f64; 3]]| -> Vec<[$t; 3]> { s.iter().map(|a| a.map(c)).collect() };

            let (q1, q2, v3, v4) = (&inp.quats, &inp.quats2, &inp.vec3s, &inp.vec4s);
            let (m3a, m3b, m4a, m4b) = (&inp.mat3s, &inp.mat3s2, &inp.mat4s, &inp.mat4s2);
            let (r3, eu) = (&inp.rot3s, &inp.eulers);
            let rv: Vec<[f64; 3]> = v3.iter().map(|v| v.map(|x| 1.8 * x)).collect();
            let case = |name, note, kernels| Case {
                group: "single",
                name,
                precision: $prec,
                note,
                kernels,
            };
            vec![
                case(
                    "quat * quat",
                    "",
                    vec![
                        binary("versor", "Quat * Quat", v_quat(q1), v_quat(q2), |a, b| {
                            a * b
                        }),
                        binary("glam", "Quat * Quat", g_quat(q1), g_quat(q2), |a, b| a * b),
                        binary(
                            "nalgebra",
                            "UnitQuaternion * UnitQuaternion",
                            n_quat(q1),
                            n_quat(q2),
                            |a, b| a * b,
                        ),
                        binary(
                            "cgmath",
                            "Quaternion * Quaternion",
                            c_quat(q1),
                            c_quat(q2),
                            |a, b| a * b,
                        ),
                        binary(
                            "ultraviolet",
                            "Rotor3 * Rotor3",
                            u_quat(q1),
                            u_quat(q2),
                            |a, b| a * b,
                        ),
                    ],
                ),
                case(
                    "quat * vec3",
                    "",
                    vec![
                        binary("versor", "Quat * Vec3", v_quat(q1), v_vec3(v3), |a, b| {
                            a * b
                        }),
                        binary("glam", "Quat * Vec3", g_quat(q1), g_vec3(v3), |a, b| a * b),
                        binary(
                            "nalgebra",
                            "UnitQuaternion * Vector3",
                            n_quat(q1),
                            n_vec3(v3),
                            |a, b| a * b,
                        ),
                        binary(
                            "cgmath",
                            "Quaternion * Vector3",
                            c_quat(q1),
                            c_vec3(v3),
                            |a, b| a * b,
                        ),
                        binary(
                            "ultraviolet",
                            "Rotor3 * Vec3",
                            u_quat(q1),
                            u_vec3(v3),
                            |a, b| a * b,
                        ),
                    ],
                ),
                case(
                    "mat3 * mat3",
                    "",
                    vec![
                        binary("versor", "Mat3 * Mat3", v_mat3(m3a), v_mat3(m3b), |a, b| {
                            a * b
                        }),
                        binary("glam", "Mat3 * Mat3", g_mat3(m3a), g_mat3(m3b), |a, b| {
                            a * b
                        }),
                        binary(
                            "nalgebra",
                            "Matrix3 * Matrix3",
                            n_mat3(m3a),
                            n_mat3(m3b),
                            |a, b| a * b,
                        ),
                        binary(
                            "cgmath",
                            "Matrix3 * Matrix3",
                            c_mat3(m3a),
                            c_mat3(m3b),
                            |a, b| a * b,
                        ),
                        binary(
                            "ultraviolet",
                            "Mat3 * Mat3",
                            u_mat3(m3a),
                            u_mat3(m3b),
                            |a, b| a * b,
                        ),
                    ],
                ),
                case(
                    "mat4 * mat4",
                    "",
                    vec![
                        binary("versor", "Mat4 * Mat4", v_mat4(m4a), v_mat4(m4b), |a, b| {
                            a * b
                        }),
                        binary("glam", "Mat4 * Mat4", g_mat4(m4a), g_mat4(m4b), |a, b| {
                            a * b
                        }),
                        binary(
                            "nalgebra",
                            "Matrix4 * Matrix4",
                            n_mat4(m4a),
                            n_mat4(m4b),
                            |a, b| a * b,
                        ),
                        binary(
                            "cgmath",
                            "Matrix4 * Matrix4",
                            c_mat4(m4a),
                            c_mat4(m4b),
                            |a, b| a * b,
                        ),
                        binary(
                            "ultraviolet",
                            "Mat4 * Mat4",
                            u_mat4(m4a),
                            u_mat4(m4b),
                            |a, b| a * b,
                        ),
                    ],
                ),
                case(
                    "mat3 * vec3",
                    "",
                    vec![
                        binary("versor", "Mat3 * Vec3", v_mat3(m3a), v_vec3(v3), |a, b| {
                            a * b
                        }),
                        binary("glam", "Mat3 * Vec3", g_mat3(m3a), g_vec3(v3), |a, b| a * b),
                        binary(
                            "nalgebra",
                            "Matrix3 * Vector3",
                            n_mat3(m3a),
                            n_vec3(v3),
                            |a, b| a * b,
                        ),
                        binary(
                            "cgmath",
                            "Matrix3 * Vector3",
                            c_mat3(m3a),
                            c_vec3(v3),
                            |a, b| a * b,
                        ),
                        binary(
                            "ultraviolet",
                            "Mat3 * Vec3",
                            u_mat3(m3a),
                            u_vec3(v3),
                            |a, b| a * b,
                        ),
                    ],
                ),
                case(
                    "mat4 * vec4",
                    "",
                    vec![
                        binary("versor", "Mat4 * Vec4", v_mat4(m4a), v_vec4(v4), |a, b| {
                            a * b
                        }),
                        binary("glam", "Mat4 * Vec4", g_mat4(m4a), g_vec4(v4), |a, b| a * b),
                        binary(
                            "nalgebra",
                            "Matrix4 * Vector4",
                            n_mat4(m4a),
                            n_vec4(v4),
                            |a, b| a * b,
                        ),
                        binary(
                            "cgmath",
                            "Matrix4 * Vector4",
                            c_mat4(m4a),
                            c_vec4(v4),
                            |a, b| a * b,
                        ),
                        binary(
                            "ultraviolet",
                            "Mat4 * Vec4",
                            u_mat4(m4a),
                            u_vec4(v4),
                            |a, b| a * b,
                        ),
                    ],
                ),
                case(
                    "mat3 transpose",
                    "",
                    vec![
                        unary("versor", "Mat3::transpose", v_mat3(m3a), |a| a.transpose()),
                        unary("glam", "Mat3::transpose", g_mat3(m3a), |a| a.transpose()),
                        unary("nalgebra", "Matrix3::transpose", n_mat3(m3a), |a| {
                            a.transpose()
                        }),
                        unary("cgmath", "Matrix3::transpose", c_mat3(m3a), |a| {
                            a.transpose()
                        }),
                        unary("ultraviolet", "Mat3::transposed", u_mat3(m3a), |a| {
                            a.transposed()
                        }),
                    ],
                ),
                case(
                    "mat4 transpose",
                    "",
                    vec![
                        unary("versor", "Mat4::transpose", v_mat4(m4a), |a| a.transpose()),
                        unary("glam", "Mat4::transpose", g_mat4(m4a), |a| a.transpose()),
                        unary("nalgebra", "Matrix4::transpose", n_mat4(m4a), |a| {
                            a.transpose()
                        }),
                        unary("cgmath", "Matrix4::transpose", c_mat4(m4a), |a| {
                            a.transpose()
                        }),
                        unary("ultraviolet", "Mat4::transposed", u_mat4(m4a), |a| {
                            a.transposed()
                        }),
                    ],
                ),
                case(
                    "mat3 determinant",
                    "",
                    vec![
                        unary("versor", "Mat3::determinant", v_mat3(m3a), |a| {
                            a.determinant()
                        }),
                        unary("glam", "Mat3::determinant", g_mat3(m3a), |a| {
                            a.determinant()
                        }),
                        unary("nalgebra", "Matrix3::determinant", n_mat3(m3a), |a| {
                            a.determinant()
                        }),
                        unary("cgmath", "Matrix3::determinant", c_mat3(m3a), |a| {
                            a.determinant()
                        }),
                        unary("ultraviolet", "Mat3::determinant", u_mat3(m3a), |a| {
                            a.determinant()
                        }),
                    ],
                ),
                case(
                    "mat4 determinant",
                    "",
                    vec![
                        unary("versor", "Mat4::determinant", v_mat4(m4a), |a| {
                            a.determinant()
                        }),
                        unary("glam", "Mat4::determinant", g_mat4(m4a), |a| {
                            a.determinant()
                        }),
                        unary("nalgebra", "Matrix4::determinant", n_mat4(m4a), |a| {
                            a.determinant()
                        }),
                        unary("cgmath", "Matrix4::determinant", c_mat4(m4a), |a| {
                            a.determinant()
                        }),
                        unary("ultraviolet", "Mat4::determinant", u_mat4(m4a), |a| {
                            a.determinant()
                        }),
                    ],
                ),
                case(
                    "mat3 inverse",
                    "versor, nalgebra and cgmath check for a singular \
                      matrix (versor also for non-finite input and an overflowing result); \
                      glam and ultraviolet do not.",
                    vec![
                        unary("versor", "Mat3::inverse", v_mat3(m3a), |a| {
                            a.inverse().unwrap_or(Mat3::IDENTITY)
                        }),
                        unary("glam", "Mat3::inverse", g_mat3(m3a), |a| a.inverse()),
                        unary("nalgebra", "Matrix3::try_inverse", n_mat3(m3a), |a| {
                            a.try_inverse().unwrap_or(na::Matrix3::identity())
                        }),
                        unary("cgmath", "Matrix3::invert", c_mat3(m3a), |a| {
                            a.invert().unwrap_or(cgmath::Matrix3::identity())
                        }),
                        unary("ultraviolet", "Mat3::inversed", u_mat3(m3a), |a| {
                            a.inversed()
                        }),
                    ],
                ),
                case(
                    "mat4 inverse",
                    "As for mat3 inverse.",
                    vec![
                        unary("versor", "Mat4::inverse", v_mat4(m4a), |a| {
                            a.inverse().unwrap_or(Mat4::IDENTITY)
                        }),
                        unary("glam", "Mat4::inverse", g_mat4(m4a), |a| a.inverse()),
                        unary("nalgebra", "Matrix4::try_inverse", n_mat4(m4a), |a| {
                            a.try_inverse().unwrap_or(na::Matrix4::identity())
                        }),
                        unary("cgmath", "Matrix4::invert", c_mat4(m4a), |a| {
                            a.invert().unwrap_or(cgmath::Matrix4::identity())
                        }),
                        unary("ultraviolet", "Mat4::inversed", u_mat4(m4a), |a| {
                            a.inversed()
                        }),
                    ],
                ),
                case(
                    "quat from mat3",
                    "Input: rotation matrices (versor's \
                      `RotationMatrix`, already checked). versor's result is normalised and \
                      canonical (w >= 0); ultraviolet's method takes four square roots and \
                      is not accurate near half turns.",
                    vec![
                        unary("versor", "RotationMatrix::to_quat", v_rot(r3), |a| {
                            a.to_quat()
                        }),
                        unary("glam", "Quat::from_mat3", g_mat3(r3), |a| {
                            <$gq>::from_mat3(&a)
                        }),
                        unary(
                            "nalgebra",
                            "UnitQuaternion::from_rotation_matrix",
                            n_rot(r3),
                            |a| na::UnitQuaternion::from_rotation_matrix(&a),
                        ),
                        unary(
                            "cgmath",
                            "Quaternion::from(Matrix3)",
                            c_mat3(r3),
                            cgmath::Quaternion::from,
                        ),
                        unary("ultraviolet", "Mat3::into_rotor3", u_mat3(r3), |a| {
                            a.into_rotor3()
                        }),
                    ],
                ),
                case(
                    "mat3 from quat",
                    "Unit quaternions in. versor: `to_rotation_matrix_unit`, which like the \
                      others assumes a unit input; `versor (any norm)`: \
                      `to_rotation_matrix`, which divides by |q|^2 so that any non-zero \
                      quaternion gives a rotation (not counted in the ratio).",
                    vec![
                        unary("versor", "Quat::to_rotation_matrix_unit", v_quat(q1), |a| {
                            a.to_rotation_matrix_unit()
                        }),
                        unary(
                            "versor (any norm)",
                            "Quat::to_rotation_matrix",
                            v_quat(q1),
                            |a| a.to_rotation_matrix(),
                        ),
                        unary("glam", "Mat3::from_quat", g_quat(q1), <$gm3>::from_quat),
                        unary(
                            "nalgebra",
                            "UnitQuaternion::to_rotation_matrix",
                            n_quat(q1),
                            |a| a.to_rotation_matrix(),
                        ),
                        unary(
                            "cgmath",
                            "Matrix3::from(Quaternion)",
                            c_quat(q1),
                            cgmath::Matrix3::from,
                        ),
                        unary("ultraviolet", "Rotor3::into_matrix", u_quat(q1), |a| {
                            a.into_matrix()
                        }),
                    ],
                ),
                case(
                    "slerp",
                    "t uniform in [0, 1); independent random unit quaternions.",
                    vec![
                        ternary(
                            "versor",
                            "Quat::slerp",
                            v_quat(q1),
                            v_quat(q2),
                            ts.clone(),
                            |a, b, t| a.slerp(b, t),
                        ),
                        ternary(
                            "glam",
                            "Quat::slerp",
                            g_quat(q1),
                            g_quat(q2),
                            ts.clone(),
                            |a, b, t| a.slerp(b, t),
                        ),
                        ternary(
                            "nalgebra",
                            "UnitQuaternion::slerp",
                            n_quat(q1),
                            n_quat(q2),
                            ts.clone(),
                            |a, b, t| a.slerp(&b, t),
                        ),
                        ternary(
                            "cgmath",
                            "Quaternion::slerp",
                            c_quat(q1),
                            c_quat(q2),
                            ts.clone(),
                            |a, b, t| a.slerp(b, t),
                        ),
                        ternary(
                            "ultraviolet",
                            "Rotor3::slerp",
                            u_quat(q1),
                            u_quat(q2),
                            ts.clone(),
                            |a, b, t| a.slerp(b, t),
                        ),
                    ],
                ),
                case(
                    "euler to quat",
                    EULER_NOTE,
                    vec![
                        unary("versor", "Quat::from_euler", e(eu), |a| {
                            Quat::from_euler(EulerConvention::INTRINSIC_ZYX, a)
                        }),
                        unary("glam", "Quat::from_euler", e(eu), |a| {
                            <$gq>::from_euler(glam::EulerRot::ZYX, a[0], a[1], a[2])
                        }),
                        unary(
                            "nalgebra",
                            "UnitQuaternion::from_euler_angles",
                            e(eu),
                            |a| na::UnitQuaternion::from_euler_angles(a[2], a[1], a[0]),
                        ),
                        unary("cgmath", "Quaternion::from(Euler)", e(eu), |a| {
                            cgmath::Quaternion::from(cgmath::Euler::new(
                                cgmath::Rad(a[0]),
                                cgmath::Rad(a[1]),
                                cgmath::Rad(a[2]),
                            ))
                        }),
                        unary("ultraviolet", "Rotor3::from_euler_angles", e(eu), |a| {
                            <$uq>::from_euler_angles(a[2], a[1], a[0])
                        }),
                    ],
                ),
                case(
                    "quat to euler",
                    EULER_NOTE,
                    vec![
                        unary("versor", "Quat::to_euler", v_quat(q1), |a| {
                            a.to_euler(EulerConvention::INTRINSIC_ZYX).angles
                        }),
                        unary("glam", "Quat::to_euler", g_quat(q1), |a| {
                            a.to_euler(glam::EulerRot::ZYX)
                        }),
                        unary(
                            "nalgebra",
                            "UnitQuaternion::euler_angles",
                            n_quat(q1),
                            |a| a.euler_angles(),
                        ),
                        unary(
                            "cgmath",
                            "Euler::from(Quaternion)",
                            c_quat(q1),
                            cgmath::Euler::from,
                        ),
                    ],
                ),
                case(
                    "rotvec to quat",
                    ROTVEC_NOTE,
                    vec![
                        unary("versor", "RotationVector::to_quat", v_vec3(&rv), |a| {
                            versor::RotationVector::new(a).to_quat()
                        }),
                        unary(
                            "glam",
                            "Quat::from_scaled_axis",
                            g_vec3(&rv),
                            <$gq>::from_scaled_axis,
                        ),
                        unary(
                            "nalgebra",
                            "UnitQuaternion::from_scaled_axis",
                            n_vec3(&rv),
                            na::UnitQuaternion::from_scaled_axis,
                        ),
                    ],
                ),
                case(
                    "quat to rotvec",
                    ROTVEC_NOTE,
                    vec![
                        unary("versor", "RotationVector::from_quat", v_quat(q1), |a| {
                            versor::RotationVector::from_quat(a).r
                        }),
                        unary("glam", "Quat::to_scaled_axis", g_quat(q1), |a| {
                            a.to_scaled_axis()
                        }),
                        unary("nalgebra", "UnitQuaternion::scaled_axis", n_quat(q1), |a| {
                            a.scaled_axis()
                        }),
                    ],
                ),
            ]
        }
    };
}

/// The note of the rotation-vector (exponential map) cases.
pub const ROTVEC_NOTE: &str = "The exponential map and its inverse (rotation vector `r = \
     theta axis`, `|r| = theta`). Rotation vectors: the random 3-vectors times 1.8 (angles \
     from 0 to 3.1). cgmath and ultraviolet have no rotation-vector functions. Not among \
     mathbench-rs's operations; the issue names exp and log among the transcendental-bound \
     ones.";

precision_cases!(f32_cases, f32, "f32",
    glam: (glam::Quat, glam::Vec3, glam::Vec4, glam::Mat3, glam::Mat4),
    uv: (ultraviolet::Rotor3, ultraviolet::Vec3, ultraviolet::Vec4, ultraviolet::Mat3, ultraviolet::Mat4));
precision_cases!(f64_cases, f64, "f64",
    glam: (glam::DQuat, glam::DVec3, glam::DVec4, glam::DMat3, glam::DMat4),
    uv: (ultraviolet::DRotor3, ultraviolet::DVec3, ultraviolet::DVec4, ultraviolet::DMat3, ultraviolet::DMat4));
