//! Every interpolation method through the same keyframes, compared side by side.
//!
//! Run with `cargo run --release -p versor --example interpolation`. For the picture, pipe the
//! same keyframes to `cargo run --release -- plot interpolate -o paths.png`.

use versor::{
    BezierSpline, CumulativeBSpline, EulerConvention, KeyframeTrack, Motion, Quat, RotationSpline,
    Squad,
};

fn main() {
    // Five keyframes, uneven times, turns of up to about 130 degrees between neighbours.
    let times = vec![0.0, 1.0, 2.5, 3.0, 4.0];
    let keys = vec![
        Quat::IDENTITY,
        Quat::from_rotation_z(core::f64::consts::FRAC_PI_2),
        Quat::new(0.5, 0.5, 0.5, 0.5),
        Quat::new(0.0, 1.0, 0.0, 0.0),
        Quat::new(0.3, -0.4, 0.2, 0.8).normalize(),
    ];
    let track = KeyframeTrack::new(times, keys).expect("valid keyframes");
    println!("keyframes: t x y z w");
    for (t, q) in track.times().iter().zip(track.rotations()) {
        println!("  {t:4.1}  {:8.4} {:8.4} {:8.4} {:8.4}", q.x, q.y, q.z, q.w);
    }

    let squad = Squad::new(track.clone());
    let bezier = BezierSpline::shoemake(track.clone());
    let catmull = BezierSpline::catmull_rom(track.clone());
    let bspline = CumulativeBSpline::new(track.clone());
    let spline = RotationSpline::new(track.clone()).expect("spline fit");
    type MotionAt<'a> = Box<dyn Fn(f64) -> Motion<f64> + 'a>;
    let methods: Vec<(&str, MotionAt)> = vec![
        ("slerp", Box::new(|t| track.slerp_motion(t).unwrap())),
        ("squad", Box::new(|t| squad.motion(t).unwrap())),
        ("bezier", Box::new(|t| bezier.motion(t).unwrap())),
        ("catmull-rom", Box::new(|t| catmull.motion(t).unwrap())),
        ("bspline", Box::new(|t| bspline.motion(t).unwrap())),
        ("spline", Box::new(|t| spline.motion(t).unwrap())),
    ];

    println!(
        "\nper method, over 400 samples: the largest miss of a keyframe (radians), the largest"
    );
    println!(
        "jump of angular velocity and of angular acceleration at the inner keys, the peak speed,"
    );
    println!("and the largest angle from the slerp path:\n");
    println!(
        "{:<12} {:>10} {:>10} {:>10} {:>8} {:>12}",
        "method", "key miss", "vel jump", "acc jump", "peak", "from slerp"
    );
    let (t0, t1) = (track.start(), track.end());
    for (name, m) in &methods {
        let miss = track
            .times()
            .iter()
            .zip(track.rotations())
            .map(|(&t, q)| m(t).rotation.angle_to(*q))
            .fold(0.0, f64::max);
        let (mut dv, mut da) = (0.0f64, 0.0f64);
        for &k in &track.times()[1..track.len() - 1] {
            let (l, r) = (m(k - 1e-9), m(k));
            dv = dv.max((l.angular_velocity - r.angular_velocity).length());
            da = da.max((l.angular_acceleration - r.angular_acceleration).length());
        }
        let (mut peak, mut dev) = (0.0f64, 0.0f64);
        for i in 0..400 {
            let t = t0 + (t1 - t0) * i as f64 / 399.0;
            let s = m(t);
            peak = peak.max(s.angular_velocity.length());
            dev = dev.max(s.rotation.angle_to(track.slerp(t).unwrap()));
        }
        println!("{name:<12} {miss:>10.1e} {dv:>10.2e} {da:>10.2e} {peak:>8.3} {dev:>12.4}");
    }

    println!(
        "\nnaive Euler-angle interpolation (intrinsic ZYX) against slerp, per segment: the largest"
    );
    println!(
        "angle between the two paths (slerp is the geodesic; Euler lerp only matches it when the"
    );
    println!("turn is about one of the convention's axes):");
    let conv = EulerConvention::INTRINSIC_ZYX;
    let r = track.rotations();
    for i in 0..r.len() - 1 {
        let (a, b) = (r[i].to_euler(conv), r[i + 1].to_euler(conv));
        let worst = (0..=100)
            .map(|k| {
                let u = k as f64 / 100.0;
                a.lerp(&b, u).to_quat().angle_to(r[i].slerp(r[i + 1], u))
            })
            .fold(0.0, f64::max);
        println!("  keys {i} -> {}: {worst:.4} rad", i + 1);
    }
}
