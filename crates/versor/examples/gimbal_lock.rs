//! Gimbal lock, numerically: near pitch = 90 degrees, the ZYX Euler angles lose a degree of
//! freedom, and tiny changes of orientation need large changes of angles.
//!
//! Run with `cargo run --release -p versor --example gimbal_lock`.

use versor::{EulerAngles, EulerConvention, Mat3, Quat, RotationVector, Vec3};

/// The Jacobian of the rotation with respect to the three angles, as angular-velocity columns
/// (body frame): column k is the rotation rate per unit change of angle k. Its smallest
/// singular value measures how many degrees of freedom are left.
fn angle_jacobian(e: &EulerAngles<f64>) -> Mat3<f64> {
    let h = 1e-7;
    let q = e.to_quat();
    let mut cols = [Vec3::ZERO; 3];
    for (k, col) in cols.iter_mut().enumerate() {
        let mut d = *e;
        d.angles[k] += h;
        let dq = q.conjugate() * d.to_quat();
        *col = RotationVector::from_quat(dq).r / h;
    }
    Mat3::from_cols(cols[0], cols[1], cols[2])
}

/// Singular values of a 3x3 matrix from the eigenvalues of `J^T J` (closed form for symmetric
/// 3x3, Smith 1961, "Eigenvalues of a symmetric 3 x 3 matrix", CACM 4(4)).
fn singular_values(j: &Mat3<f64>) -> [f64; 3] {
    let a = j.transpose() * *j;
    let p1 = a.get(0, 1).powi(2) + a.get(0, 2).powi(2) + a.get(1, 2).powi(2);
    let q = a.trace() / 3.0;
    let p2 = (a.get(0, 0) - q).powi(2)
        + (a.get(1, 1) - q).powi(2)
        + (a.get(2, 2) - q).powi(2)
        + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    if p == 0.0 {
        return [q.sqrt(); 3];
    }
    let b = (a - Mat3::IDENTITY * q) * (1.0 / p);
    let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let e1 = q + 2.0 * p * phi.cos();
    let e3 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    let e2 = 3.0 * q - e1 - e3;
    [e1.max(0.0).sqrt(), e2.max(0.0).sqrt(), e3.max(0.0).sqrt()]
}

fn main() {
    let zyx = EulerConvention::INTRINSIC_ZYX;
    println!("intrinsic ZYX (yaw, pitch, roll): how much each angle still moves the rotation.");
    println!("singular values of d(rotation)/d(angles); the smallest goes to 0 at the lock.\n");
    println!("{:>14}  {:>9} {:>9} {:>9}", "pitch (deg)", "s1", "s2", "s3");
    for pitch_deg in [0.0, 45.0, 80.0, 89.0, 89.9, 89.999, 90.0] {
        let e = EulerAngles::new(zyx, [0.4, f64::to_radians(pitch_deg), -0.3]);
        let s = singular_values(&angle_jacobian(&e));
        println!(
            "{pitch_deg:>14}  {:>9.2e} {:>9.2e} {:>9.2e}",
            s[0], s[1], s[2]
        );
    }

    println!("\nat the lock only yaw - roll matters: these three are one rotation:");
    let half_pi = std::f64::consts::FRAC_PI_2;
    for (yaw, roll) in [(0.7, 0.2), (1.2, 0.7), (-0.3, -0.8)] {
        let q = EulerAngles::new(zyx, [yaw, half_pi, roll]).to_quat();
        let c = q.canonical();
        println!(
            "  yaw {yaw:5.2}, roll {roll:5.2} -> quat ({:.6}, {:.6}, {:.6}, {:.6})",
            c.x, c.y, c.z, c.w
        );
    }
    let q = EulerAngles::new(zyx, [0.7, half_pi, 0.2]).to_quat();
    let back = q.to_euler(zyx);
    println!(
        "  extraction: {:?}, locked: {} (the third angle is set to 0)",
        back.angles,
        back.is_gimbal_locked()
    );

    println!("\nnear the lock, a 1e-6 rad turn about the body z axis (the direction the locked");
    println!("yaw and roll axes no longer span) needs large angle changes:");
    for pitch in [half_pi - 1e-2, half_pi - 1e-4, half_pi - 1e-6] {
        let e = EulerAngles::new(zyx, [0.4, pitch, -0.3]);
        let nudged = e.to_quat() * Quat::from_rotation_z(1e-6);
        let f = nudged.to_euler(zyx).make_compatible(&e);
        let change: f64 = (0..3).map(|i| (f.angles[i] - e.angles[i]).abs()).sum();
        println!(
            "  pitch 90 deg - {:.0e} rad: the angles change by {change:.3e} rad in total",
            half_pi - pitch
        );
    }
}
