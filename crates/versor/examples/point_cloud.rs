//! Rotating a point cloud with the batch API: one rotation for a million points, then a
//! rotation per point, checked against the single-value API.
//!
//! Run with `cargo run --release -p versor --example point_cloud` (add `--features rayon` for
//! the multi-core `par_` variants in your own code).

use std::time::Instant;

use versor::{EulerConvention, Quat, Vec3};

fn main() {
    // A deterministic cloud on a helix, a million points.
    let n = 1_000_000;
    let cloud: Vec<Vec3<f32>> = (0..n)
        .map(|i| {
            let t = i as f32 * 1e-4;
            Vec3::new(t.cos(), t.sin(), t * 0.01)
        })
        .collect();
    let q = Quat::from_euler(EulerConvention::INTRINSIC_ZYX, [0.3f32, -0.2, 1.1]);

    // One rotation for all points, in place.
    let mut rotated = cloud.clone();
    let start = Instant::now();
    q.rotate_slice(&mut rotated);
    let batch = start.elapsed();

    // The same with the single-value API.
    let start = Instant::now();
    let single: Vec<Vec3<f32>> = cloud.iter().map(|&p| q * p).collect();
    let each = start.elapsed();
    let worst = rotated
        .iter()
        .zip(&single)
        .map(|(a, b)| a.max_abs_diff(*b))
        .fold(0.0f32, f32::max);
    println!("{n} points, one rotation:");
    println!(
        "  batch  rotate_slice: {:>8.2} ms",
        batch.as_secs_f64() * 1e3
    );
    println!(
        "  single q * p loop:   {:>8.2} ms",
        each.as_secs_f64() * 1e3
    );
    println!("  largest difference between the two: {worst:e}");
    // Lengths are kept (rotations are isometries).
    let stretch = cloud
        .iter()
        .zip(&rotated)
        .map(|(a, b)| (a.length() - b.length()).abs())
        .fold(0.0f32, f32::max);
    println!("  largest change of length: {stretch:e}");

    // A rotation per point: the cloud twisted about z, more the higher the point.
    let twists: Vec<Quat<f32>> = cloud
        .iter()
        .map(|p| Quat::from_rotation_z(p.z * 3.0))
        .collect();
    let mut twisted = cloud.clone();
    Quat::rotate_each(&twists, &mut twisted);
    let worst = twisted
        .iter()
        .zip(cloud.iter().zip(&twists))
        .map(|(t, (p, r))| t.max_abs_diff(*r * *p))
        .fold(0.0f32, f32::max);
    println!(
        "\n{n} points, one rotation each (rotate_each): largest difference from q * p: {worst:e}"
    );
}
