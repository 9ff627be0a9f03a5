//! A tour of versor: every transform of the lecture applied to one point, then one rotation in
//! every representation.
//!
//! Run with `cargo run --release -p versor --example tour`.

use core::f64::consts::FRAC_PI_2;
use versor::{
    Affine3, AxisAngle, EulerConvention, Mat3, Mat4, Quat, RotationVector, Shear, Vec3, Vec4,
};

fn show(name: &str, m: &Mat4<f64>, p: Vec3<f64>) {
    let q = m.transform_point(p);
    println!("{name:<34} ({:>7.4}, {:>7.4}, {:>7.4})", q.x, q.y, q.z);
}

fn main() {
    let p = Vec3::new(1.0, 2.0, 3.0);
    println!("The point p = (1, 2, 3) under each transform of the lecture (column vectors):\n");
    show("identity", &Mat4::IDENTITY, p);
    show(
        "translation by (10, 0, -1)",
        &Mat4::from_translation(Vec3::new(10.0, 0.0, -1.0)),
        p,
    );
    show(
        "scale (2, 0.5, -1)",
        &Mat4::from_scale(Vec3::new(2.0, 0.5, -1.0)),
        p,
    );
    for (name, h) in [
        (
            "shear h_xy = 1 (y into x)",
            Shear {
                xy: 1.0,
                ..Shear::IDENTITY
            },
        ),
        (
            "shear h_xz = 1 (z into x)",
            Shear {
                xz: 1.0,
                ..Shear::IDENTITY
            },
        ),
        (
            "shear h_yx = 1 (x into y)",
            Shear {
                yx: 1.0,
                ..Shear::IDENTITY
            },
        ),
        (
            "shear h_yz = 1 (z into y)",
            Shear {
                yz: 1.0,
                ..Shear::IDENTITY
            },
        ),
        (
            "shear h_zx = 1 (x into z)",
            Shear {
                zx: 1.0,
                ..Shear::IDENTITY
            },
        ),
        (
            "shear h_zy = 1 (y into z)",
            Shear {
                zy: 1.0,
                ..Shear::IDENTITY
            },
        ),
    ] {
        show(name, &Mat4::from_shear(h), p);
    }
    show("R_x(90 deg)", &Mat4::rotation_x(FRAC_PI_2), p);
    show("R_y(90 deg)", &Mat4::rotation_y(FRAC_PI_2), p);
    show("R_z(90 deg)", &Mat4::rotation_z(FRAC_PI_2), p);
    let rz_rx = Mat4::rotation_z(FRAC_PI_2) * Mat4::rotation_x(FRAC_PI_2);
    let rx_rz = Mat4::rotation_x(FRAC_PI_2) * Mat4::rotation_z(FRAC_PI_2);
    show("R_z R_x (R_x first)", &rz_rx, p);
    show("R_x R_z (R_z first): not the same", &rx_rz, p);

    println!("\nPoints (w = 1) move with translation; directions (w = 0) do not:");
    let t = Mat4::from_translation(Vec3::new(10.0, 0.0, 0.0));
    println!("  T (p, 1) = {:?}", t.mul_vec4(Vec4::from_point(p)));
    println!("  T (p, 0) = {:?}", t.mul_vec4(Vec4::from_vector(p)));
    let h = Vec4::new(2.0, 4.0, 6.0, 2.0);
    println!(
        "  homogeneous divide of {h:?} = {:?}",
        h.to_point().unwrap()
    );

    println!("\nDecomposing M = T R S H and composing it back:");
    let m = Affine3::from_translation(Vec3::new(1.0, 2.0, 3.0))
        * Affine3::from_mat3(Mat3::rotation_z(0.5) * Mat3::rotation_x(0.25))
        * Affine3::from_scale(Vec3::new(2.0, 3.0, 4.0))
        * Affine3::from_shear(Shear::upper(0.1, 0.2, 0.3));
    let d = m.decompose().expect("an invertible affine matrix");
    println!("  translation {:?}", d.translation);
    println!("  scale       {:?}", d.scale);
    println!(
        "  shear       xy {:.3}, xz {:.3}, yz {:.3}",
        d.shear.xy, d.shear.xz, d.shear.yz
    );
    println!("  round trip error {:.1e}", d.to_affine().max_abs_diff(&m));

    println!("\nOne rotation (intrinsic ZYX yaw 30, pitch 20, roll 10 degrees) in every form:");
    let q = Quat::from_euler(
        EulerConvention::INTRINSIC_ZYX,
        [30f64.to_radians(), 20f64.to_radians(), 10f64.to_radians()],
    );
    println!("  quaternion (x, y, z, w) {:?}", q.canonical().to_array());
    let r = q.to_rotation_matrix();
    for row in r.as_mat3().to_rows_array() {
        println!("  matrix row  {row:?}");
    }
    println!("  rotation vector {:?}", RotationVector::from_quat(q).r);
    let aa: AxisAngle<f64> = q.to_axis_angle();
    println!(
        "  axis {:?}, angle {:.6} deg",
        aa.axis(),
        aa.angle().to_degrees()
    );
    for conv in EulerConvention::ALL {
        let e = q.to_euler(conv);
        let [a, b, c] = e.to_degrees();
        println!("  euler {conv}: {a:>10.5} {b:>10.5} {c:>10.5}");
    }
}
