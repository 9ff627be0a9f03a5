//! A small robot with a camera and an IMU as a frame tree: where a point the camera sees lies
//! on the map, what the IMU's gyro reading is in the robot's axes, and the camera's pose in
//! OpenGL's axes for a viewer.
//!
//! Run with `cargo run -p versor --example robot_frames`.

use core::f64::consts::FRAC_PI_2;

use versor::{AxisConvention, Error, FrameGraph, PoseConvention, Quat, RigidTransform, Vec3};

fn main() -> Result<(), Error> {
    let mut tf = FrameGraph::new();
    // The map is ENU (REP 103); the robot stands at (4, 2) facing north (yaw +90 degrees).
    tf.add_root("map", Some(AxisConvention::ENU))?;
    let robot = RigidTransform::new(Quat::from_rotation_z(FRAC_PI_2), Vec3::new(4.0, 2.0, 0.0));
    tf.add_frame("base_link", "map", robot, Some(AxisConvention::FLU))?;
    // A camera 0.3 m ahead and 0.5 m up, tilted 0.2 rad down (a positive turn about the
    // robot's left axis), and its optical frame: the same point, axes renamed to OpenCV's RDF.
    let camera = RigidTransform::new(Quat::from_rotation_y(0.2), Vec3::new(0.3, 0.0, 0.5));
    tf.add_frame(
        "camera_link",
        "base_link",
        camera,
        Some(AxisConvention::FLU),
    )?;
    tf.add_axes_frame("camera_optical", "camera_link", AxisConvention::RDF)?;
    // An IMU board mounted 0.1 m behind the centre with aerospace axes (FRD).
    let mount = RigidTransform::from_translation(Vec3::new(-0.1, 0.0, 0.2));
    tf.add_frame("imu_mount", "base_link", mount, Some(AxisConvention::FLU))?;
    tf.add_axes_frame("imu", "imu_mount", AxisConvention::FRD)?;

    // A point 3 m along the optical axis, 0.1 m right of the image centre, on the map.
    let seen = Vec3::new(0.1, 0.0, 3.0);
    let map_from_optical = tf.transform("map", "camera_optical")?;
    println!("path: {}", tf.path("camera_optical", "map")?.join(" -> "));
    println!(
        "point on the map: {:?}",
        map_from_optical.transform_point(seen)
    );

    // The gyro reads a yaw rate of 0.5 rad/s to the left: about FRD's z (down), negative.
    let gyro_imu = Vec3::new(0.0, 0.0, -0.5);
    let base_from_imu = tf.transform("base_link", "imu")?;
    println!(
        "yaw rate in base_link (FLU): {:?}",
        base_from_imu.transform_vector(gyro_imu)
    );

    // The camera's pose for a viewer that wants OpenGL camera axes (RUB) in an ENU world.
    let map_from_camera = tf.transform("map", "camera_link")?;
    let ros = PoseConvention::new(AxisConvention::ENU, AxisConvention::FLU);
    let gl = PoseConvention::new(AxisConvention::ENU, AxisConvention::RUB);
    let for_viewer = ros.change_to(gl)?.convert_rigid(&map_from_camera);
    let looking = for_viewer.transform_vector(Vec3::new(0.0, 0.0, -1.0));
    println!("the OpenGL camera looks along {looking:?} (north, slightly down)");
    Ok(())
}
