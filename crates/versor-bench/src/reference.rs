//! Reference rotation matrices in double-double precision, and the error measure.
//!
//! Every function here takes the exact value of its `f64` (or `f32`, widened exactly) inputs and
//! computes the rotation they denote with [`Dd`] arithmetic, from the textbook definition of
//! the representation:
//!
//! - quaternion: the matrix of `q / |q|`, `I + 2 (w [v]x + [v]x^2) / |q|^2`, written out;
//! - Euler angles: the product of the three elementary rotation matrices `R_x`, `R_y`, `R_z`
//!   in the convention's order (no quaternion involved);
//! - axis-angle and rotation vector: Rodrigues' formula `I + sin t [n]x + 2 sin^2(t/2) [n]x^2`
//!   with `n` the normalised axis.
//!
//! Nothing here calls versor's, glam's or nalgebra's arithmetic; versor's [`EulerConvention`]
//! is only read for its axes and frame.

use versor::{EulerConvention, Frame};

use crate::dd::Dd;

/// A 3x3 matrix in double-double, row-major: `m[i][j]` is row `i`, column `j`.
pub type DdMat = [[Dd; 3]; 3];

/// A quaternion `[x, y, z, w]` in double-double.
pub type DdQuat = [Dd; 4];

/// The identity matrix.
pub const IDENTITY: DdMat = [
    [Dd::ONE, Dd::ZERO, Dd::ZERO],
    [Dd::ZERO, Dd::ONE, Dd::ZERO],
    [Dd::ZERO, Dd::ZERO, Dd::ONE],
];

/// The exact double-double value of an `f64` matrix (row-major).
pub fn mat_from_f64(m: [[f64; 3]; 3]) -> DdMat {
    m.map(|row| row.map(Dd::new))
}

/// The matrix rounded to `f64`.
pub fn mat_to_f64(m: &DdMat) -> [[f64; 3]; 3] {
    m.map(|row| row.map(Dd::to_f64))
}

/// The exact double-double value of an `f64` quaternion.
pub fn quat_from_f64(q: [f64; 4]) -> DdQuat {
    q.map(Dd::new)
}

/// The quaternion rounded to `f64`.
pub fn quat_to_f64(q: &DdQuat) -> [f64; 4] {
    q.map(Dd::to_f64)
}

/// The rotation matrix of `q / |q|` (any non-zero quaternion).
pub fn mat_from_quat(q: &DdQuat) -> DdMat {
    let [x, y, z, w] = *q;
    let s = Dd::new(2.0) / (x.sqr() + y.sqr() + z.sqr() + w.sqr());
    let (xx, yy, zz) = (x * x * s, y * y * s, z * z * s);
    let (xy, xz, yz) = (x * y * s, x * z * s, y * z * s);
    let (wx, wy, wz) = (w * x * s, w * y * s, w * z * s);
    [
        [Dd::ONE - (yy + zz), xy - wz, xz + wy],
        [xy + wz, Dd::ONE - (xx + zz), yz - wx],
        [xz - wy, yz + wx, Dd::ONE - (xx + yy)],
    ]
}

/// The matrix product `a b`.
pub fn mat_mul(a: &DdMat, b: &DdMat) -> DdMat {
    let mut c = [[Dd::ZERO; 3]; 3];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, cij) in row.iter_mut().enumerate() {
            *cij = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    c
}

/// The elementary rotation by `t` about coordinate axis `axis` (0 = x, 1 = y, 2 = z),
/// right-hand rule, from `(sin t, cos t)`.
pub fn elementary(axis: usize, t: Dd) -> DdMat {
    let (s, c) = t.sin_cos();
    let (o, z) = (Dd::ONE, Dd::ZERO);
    match axis {
        0 => [[o, z, z], [z, c, -s], [z, s, c]],
        1 => [[c, z, s], [z, o, z], [-s, z, c]],
        _ => [[c, -s, z], [s, c, z], [z, z, o]],
    }
}

/// The rotation matrix of Euler angles `(a, b, c)` in `convention`: `R_i(a) R_j(b) R_k(c)`
/// for intrinsic `IJK`, `R_k(c) R_j(b) R_i(a)` for extrinsic `ijk`.
pub fn mat_from_euler(convention: EulerConvention, angles: [Dd; 3]) -> DdMat {
    let axes = convention.axes();
    let r = |n: usize| elementary(axes[n].index(), angles[n]);
    match convention.frame() {
        Frame::Intrinsic => mat_mul(&mat_mul(&r(0), &r(1)), &r(2)),
        Frame::Extrinsic => mat_mul(&mat_mul(&r(2), &r(1)), &r(0)),
    }
}

/// The rotation matrix by `angle` about the direction of `axis` (normalised here), by
/// Rodrigues' formula. A zero axis gives the identity.
pub fn mat_from_axis_angle(axis: [Dd; 3], angle: Dd) -> DdMat {
    let len = (axis[0].sqr() + axis[1].sqr() + axis[2].sqr()).sqrt();
    if len.hi == 0.0 {
        return IDENTITY;
    }
    let n = axis.map(|a| a / len);
    let (sh, ch) = (angle * 0.5).sin_cos();
    let sin = sh * ch * 2.0;
    let one_minus_cos = sh.sqr() * 2.0;
    // [n]x and [n]x^2 = n n^T - I.
    let k = [
        [Dd::ZERO, -n[2], n[1]],
        [n[2], Dd::ZERO, -n[0]],
        [-n[1], n[0], Dd::ZERO],
    ];
    let mut m = IDENTITY;
    for i in 0..3 {
        for j in 0..3 {
            let delta = if i == j { Dd::ONE } else { Dd::ZERO };
            let k2 = n[i] * n[j] - delta;
            m[i][j] = m[i][j] + k[i][j] * sin + k2 * one_minus_cos;
        }
    }
    m
}

/// The rotation matrix of the rotation vector `r`: angle `|r|` about `r / |r|`.
pub fn mat_from_rotvec(r: [Dd; 3]) -> DdMat {
    let angle = (r[0].sqr() + r[1].sqr() + r[2].sqr()).sqrt();
    mat_from_axis_angle(r, angle)
}

/// The Hamilton product `a b` (used to *generate* inputs, not as a reference).
pub fn quat_mul(a: &DdQuat, b: &DdQuat) -> DdQuat {
    let [ax, ay, az, aw] = *a;
    let [bx, by, bz, bw] = *b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// The unit quaternion `(n sin(t/2), cos(t/2))` of a rotation by `angle` about the direction
/// of `axis` (used to generate quaternion inputs).
pub fn quat_from_axis_angle(axis: [Dd; 3], angle: Dd) -> DdQuat {
    let len = (axis[0].sqr() + axis[1].sqr() + axis[2].sqr()).sqrt();
    let (s, c) = (angle * 0.5).sin_cos();
    let v = axis.map(|a| a / len * s);
    [v[0], v[1], v[2], c]
}

/// The unit quaternion of Euler angles, as a product of three axis quaternions (used to
/// generate quaternion inputs).
pub fn quat_from_euler(convention: EulerConvention, angles: [Dd; 3]) -> DdQuat {
    let axes = convention.axes();
    let q = |n: usize| {
        let mut axis = [Dd::ZERO; 3];
        axis[axes[n].index()] = Dd::ONE;
        quat_from_axis_angle(axis, angles[n])
    };
    match convention.frame() {
        Frame::Intrinsic => quat_mul(&quat_mul(&q(0), &q(1)), &q(2)),
        Frame::Extrinsic => quat_mul(&quat_mul(&q(2), &q(1)), &q(0)),
    }
}

/// The error measure: `max_ij |a_ij - b_ij|`, rounded to `f64`; NaN if either has a NaN.
pub fn max_abs_diff(a: &DdMat, b: &DdMat) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let d = (a[i][j] - b[i][j]).abs().to_f64();
            if d.is_nan() {
                return f64::NAN;
            }
            worst = worst.max(d);
        }
    }
    worst
}

/// The rotation of modified Rodrigues parameters: the matrix of the quaternion
/// `(2 p, 1 - |p|^2)` (Shuster 1993, eq. 255, before its normalisation, which
/// [`mat_from_quat`] does).
pub fn mat_from_mrp(p: [Dd; 3]) -> DdMat {
    let s = p[0].sqr() + p[1].sqr() + p[2].sqr();
    mat_from_quat(&[p[0] * 2.0, p[1] * 2.0, p[2] * 2.0, Dd::ONE - s])
}

/// The rotation of a Gibbs vector: the matrix of the quaternion `(g, 1)`.
pub fn mat_from_gibbs(g: [Dd; 3]) -> DdMat {
    mat_from_quat(&[g[0], g[1], g[2], Dd::ONE])
}

/// The rotation of a 6D vector `[a1, a2]` (two columns) by Gram-Schmidt (Zhou et al. 2019).
pub fn mat_from_6d(v: [Dd; 6]) -> DdMat {
    let dot = |a: [Dd; 3], b: [Dd; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let unit = |a: [Dd; 3]| {
        let n = dot(a, a).sqrt();
        a.map(|x| x / n)
    };
    let b1 = unit([v[0], v[1], v[2]]);
    let a2 = [v[3], v[4], v[5]];
    let d = dot(b1, a2);
    let b2 = unit([a2[0] - d * b1[0], a2[1] - d * b1[1], a2[2] - d * b1[2]]);
    let b3 = [
        b1[1] * b2[2] - b1[2] * b2[1],
        b1[2] * b2[0] - b1[0] * b2[2],
        b1[0] * b2[1] - b1[1] * b2[0],
    ];
    [
        [b1[0], b2[0], b3[0]],
        [b1[1], b2[1], b3[1]],
        [b1[2], b2[2], b3[2]],
    ]
}

/// The rotation of Davenport angles about `axes` (normalised here): `R_3(c) R_2(b) R_1(a)`
/// (extrinsic) or `R_1(a) R_2(b) R_3(c)` (intrinsic).
pub fn mat_from_davenport(axes: [[Dd; 3]; 3], extrinsic: bool, angles: [Dd; 3]) -> DdMat {
    let r: Vec<DdMat> = (0..3)
        .map(|i| mat_from_axis_angle(axes[i], angles[i]))
        .collect();
    if extrinsic {
        mat_mul(&mat_mul(&r[2], &r[1]), &r[0])
    } else {
        mat_mul(&mat_mul(&r[0], &r[1]), &r[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_matrix_agrees_with_quaternion_product() {
        // Two independent double-double routes to the same rotation.
        let angles = [0.7, -1.3, 2.9].map(Dd::new);
        for conv in EulerConvention::ALL {
            let a = mat_from_euler(conv, angles);
            let b = mat_from_quat(&quat_from_euler(conv, angles));
            assert!(max_abs_diff(&a, &b) < 1e-30, "{conv}");
        }
    }

    #[test]
    fn rodrigues_agrees_with_quaternion() {
        let axis = [0.3, -0.5, 0.8].map(Dd::new);
        for angle in [0.0, 1e-15, 0.4, 3.0, core::f64::consts::PI] {
            let a = mat_from_axis_angle(axis, Dd::new(angle));
            let b = mat_from_quat(&quat_from_axis_angle(axis, Dd::new(angle)));
            assert!(max_abs_diff(&a, &b) < 1e-30, "{angle}");
        }
    }

    #[test]
    fn conventions_as_documented() {
        // Intrinsic ZYX (a, b, c) = R_z(a) R_y(b) R_x(c) = extrinsic xyz (c, b, a).
        let (a, b, c) = (Dd::new(0.3), Dd::new(0.2), Dd::new(0.1));
        let zyx = mat_from_euler(EulerConvention::INTRINSIC_ZYX, [a, b, c]);
        let xyz = mat_from_euler(EulerConvention::EXTRINSIC_XYZ, [c, b, a]);
        let direct = mat_mul(
            &mat_mul(&elementary(2, a), &elementary(1, b)),
            &elementary(0, c),
        );
        assert!(max_abs_diff(&zyx, &direct) < 1e-31);
        assert!(max_abs_diff(&xyz, &direct) < 1e-31);
        // R_z(pi/2) maps x to y.
        let rz = elementary(2, Dd::FRAC_PI_2);
        assert!((rz[1][0] - Dd::ONE).abs().hi < 1e-31);
    }
}
