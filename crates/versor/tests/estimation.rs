//! Estimation: rotation means and vector alignment against scipy 1.17 reference vectors
//! (`tests/data/gen_estimation.py`) and known answers, including the degenerate inputs; and the
//! uniform sampler against the Haar measure with chi-square tests (seeded, so deterministic).

mod common;

use common::{read_reference, t, tol, RotDiff};
use rand::SeedableRng;
use versor::{Error, KarcherOptions, Mat3, Quat, Real, RigidTransform, RotationMatrix, Vec3};

const PI: f64 = core::f64::consts::PI;

fn block(file: &str, name: &str) -> Vec<Vec<f64>> {
    read_reference(file)
        .into_iter()
        .find(|b| b.name == name)
        .unwrap_or_else(|| panic!("{file}: no block {name}"))
        .rows
}

fn quat<T: Real>(r: &[f64]) -> Quat<T> {
    Quat::new(t(r[0]), t(r[1]), t(r[2]), t(r[3]))
}

fn vec3<T: Real>(r: &[f64]) -> Vec3<T> {
    Vec3::new(t(r[0]), t(r[1]), t(r[2]))
}

/// A row of estimation_mean.txt: rotations, weights, mean.
fn mean_row<T: Real>(row: &[f64]) -> (Vec<Quat<T>>, Vec<T>, Quat<f64>) {
    let n = row[0] as usize;
    let q = (0..n).map(|i| quat(&row[1 + 4 * i..])).collect();
    let w = (0..n).map(|i| t(row[1 + 4 * n + i])).collect();
    (q, w, quat(&row[1 + 5 * n..]))
}

/// f64: the eigenvector is accurate to a few ulps over the (at least 1 percent) eigenvalue gap.
fn mean_tol<T: Real>() -> f64 {
    tol::<T>(400.0)
}

fn chordal_mean_matches_scipy<T: Real>() {
    for (name, weighted) in [("mean", false), ("weighted_mean", true)] {
        let rows = block("estimation_mean.txt", name);
        assert!(rows.len() >= 30);
        for row in &rows {
            let (q, w, expected) = mean_row::<T>(row);
            let m = Quat::chordal_mean(&q, weighted.then_some(&w[..])).unwrap();
            assert!(m.w >= T::ZERO);
            assert_close!(
                RotDiff(m.cast::<f64>()),
                RotDiff(expected),
                mean_tol::<T>(),
                "{name} n = {}",
                q.len()
            );
        }
    }
}

fn chordal_mean_known_answers<T: Real>() {
    let z = |a: f64| Quat::from_rotation_z(t::<T>(a));
    // Symmetric about 0.2 rad, any signs.
    let q = [z(0.1), -z(0.3), z(-0.5), -z(0.9)];
    let m = Quat::chordal_mean(&q, None).unwrap();
    assert_close!(RotDiff(m), RotDiff(z(0.2)), tol::<T>(8.0));
    // Weights are relative: any positive scale gives the same mean, even 1e-300 or 1e30.
    let w: Vec<T> = [1.0, 2.0, 0.5, 3.0].iter().map(|&x| t(x)).collect();
    let base = Quat::chordal_mean(&q, Some(&w)).unwrap();
    for s in [1e-30, 1e30, 1e-300, 1e300] {
        let ws: Vec<T> = w.iter().map(|&x| x * t(s)).collect();
        if ws.iter().any(|x| *x == T::ZERO || !x.is_finite()) {
            continue; // beyond f32's range
        }
        let m = Quat::chordal_mean(&q, Some(&ws)).unwrap();
        assert_close!(m, base, tol::<T>(4.0), "scale {s}");
    }
    // The chordal mean is the nearest rotation to the weighted sum of the matrices.
    let mut sum = Mat3::ZERO;
    for (qi, wi) in q.iter().zip(&w) {
        sum = sum + qi.to_rotation_matrix().to_mat3() * *wi;
    }
    let nearest = RotationMatrix::from_mat3_nearest(sum).unwrap().to_quat();
    assert_close!(RotDiff(nearest), RotDiff(base), tol::<T>(16.0));
    // One rotation: itself, canonical.
    let one = Quat::chordal_mean(&[-z(2.0)], None).unwrap();
    assert_close!(one, z(2.0).canonical(), tol::<T>(4.0));
    // Non-unit input is normalised.
    let big = Quat::chordal_mean(&[z(0.1) * t::<T>(7.0), z(0.3) * t::<T>(0.01)], None).unwrap();
    assert_close!(RotDiff(big), RotDiff(z(0.2)), tol::<T>(8.0));
}

fn karcher_mean_converges_to_the_geodesic_mean<T: Real>() {
    let x = |a: f64| Quat::from_rotation_x(t::<T>(a));
    let y = |a: f64| Quat::from_rotation_y(t::<T>(a));
    // Symmetric data: the answer is known exactly.
    let q = [x(0.2), x(0.7), x(1.2)];
    let m = Quat::karcher_mean(&q, None, KarcherOptions::default()).unwrap();
    assert!(m.converged);
    assert_close!(RotDiff(m.mean), RotDiff(x(0.7)), tol::<T>(16.0));
    // Spread data about two axes: stationarity, sum w_i (q_i (-) m) = 0.
    let q = [x(0.9), y(-0.6), x(0.2) * y(0.8), y(1.1) * x(-0.4), x(-0.7)];
    let w: Vec<T> = [1.0, 0.5, 2.0, 1.5, 0.0].iter().map(|&a| t(a)).collect();
    let m = Quat::karcher_mean(&q, Some(&w), KarcherOptions::default()).unwrap();
    assert!(m.converged, "{m:?}");
    assert!(m.iterations > 1 && m.iterations < 50, "{}", m.iterations);
    assert!(m.last_step <= KarcherOptions::<T>::default().tolerance);
    let mut g = Vec3::ZERO;
    for (qi, wi) in q.iter().zip(&w) {
        g += qi.minus(m.mean) * *wi;
    }
    let total: f64 = w.iter().map(|x| x.to_f64()).sum();
    let limit = 2.0 * KarcherOptions::<T>::default().tolerance.to_f64();
    assert!(g.length().to_f64() / total <= limit, "{:?}", g);
    // It differs from the chordal mean (they agree only to second order in the spread).
    let c = Quat::chordal_mean(&q, Some(&w)).unwrap();
    assert!(c.angle_to(m.mean).to_f64() > 1e-5);
    assert!(c.angle_to(m.mean).to_f64() < 0.05);
    // Errors are those of the chordal mean.
    assert_eq!(
        Quat::karcher_mean(&q, Some(&[t(0.0); 5]), KarcherOptions::default()),
        Err(Error::ZeroWeights)
    );
    assert_eq!(
        Quat::<T>::karcher_mean(&[], None, KarcherOptions::default()),
        Err(Error::EmptyInput)
    );
}

/// A row of estimation_align.txt: a, b, weights, rotation, rssd.
type AlignRow<T> = (Vec<Vec3<T>>, Vec<Vec3<T>>, Vec<T>, Quat<f64>, f64);

fn align_row<T: Real>(row: &[f64]) -> AlignRow<T> {
    let n = row[0] as usize;
    let a = (0..n).map(|i| vec3(&row[1 + 3 * i..])).collect();
    let b = (0..n).map(|i| vec3(&row[1 + 3 * n + 3 * i..])).collect();
    let w = (0..n).map(|i| t(row[1 + 6 * n + i])).collect();
    let q = quat(&row[1 + 7 * n..]);
    (a, b, w, q, row[5 + 7 * n])
}

fn align_vectors_matches_scipy<T: Real>() {
    let rows = block("estimation_align.txt", "align");
    assert!(rows.len() >= 40);
    for row in &rows {
        let (a, b, w, q, rssd) = align_row::<T>(row);
        let fit = Quat::align_vectors(&a, &b, Some(&w)).unwrap();
        assert_close!(
            RotDiff(fit.rotation.cast::<f64>()),
            RotDiff(q),
            tol::<T>(200.0),
            "n = {}",
            a.len()
        );
        // scipy's rssd is sqrt(sum w (|a|^2 + |b|^2) - 2 sum s), whose square is off by about
        // eps sum w (|a|^2 + |b|^2) (cancellation); versor sums the residuals directly. So
        // compare the squares, with that tolerance plus the precision under test.
        let scale2: f64 = a
            .iter()
            .zip(&b)
            .zip(&w)
            .map(|((x, y), wi)| wi.to_f64() * (x.length_squared() + y.length_squared()).to_f64())
            .sum();
        let ssd_tol = (64.0 * f64::EPSILON + tol::<T>(64.0)) * scale2;
        let ours = fit.rssd.to_f64();
        assert_close!(ours * ours, rssd * rssd, ssd_tol, "rssd");
        let total: f64 = w.iter().map(|x| x.to_f64()).sum();
        let rms = fit.rms.to_f64();
        assert_close!(rms * rms * total, rssd * rssd, ssd_tol, "rms");
    }
    // Single pairs: the shortest arc (scipy's choice); antiparallel ones a half turn.
    for row in &block("estimation_align.txt", "align_single") {
        let (a, b, _, q, _) = align_row::<T>(row);
        let fit = Quat::align_vectors(&a, &b, None).unwrap();
        let (an, bn) = (a[0].normalize(), b[0].normalize());
        assert_close!(fit.rotation * bn, an, tol::<T>(8.0));
        if an.dot(bn).to_f64() > -0.999 {
            assert_close!(
                RotDiff(fit.rotation.cast::<f64>()),
                RotDiff(q),
                tol::<T>(16.0)
            );
        } else {
            assert_eq!(fit.rotation.w, T::ZERO, "an exact half turn");
        }
        // scipy reports 0 for a single pair; versor the true residual | |a| - |b| |.
        let expected = (a[0].length() - b[0].length()).abs();
        assert_close!(
            fit.rms.to_f64(),
            expected.to_f64(),
            tol::<T>(8.0) * b[0].length().to_f64()
        );
    }
}

/// Weights 1e10, 1e15 and 1e300 times the others (versor issue 17: scipy's
/// test_align_vectors_antiparallel compares weights [1e10, 1] with [inf, 1]); the reference is
/// mpmath's SVD optimum at 400 digits (gen_align_scaled.py). f64 only: the ratios do not fit f32.
#[test]
fn align_vectors_with_badly_scaled_weights() {
    for (name, ratio) in [
        ("ratio_1e10", 1e10),
        ("ratio_1e15", 1e15),
        ("ratio_1e300", 1e300),
    ] {
        let rows = block("estimation_align_scaled.txt", name);
        assert_eq!(rows.len(), 12, "{name}");
        for (k, row) in rows.iter().enumerate() {
            let (a, b, w, q, rssd) = align_row::<f64>(row);
            let top = w.iter().fold(0.0f64, |m, &x| m.max(x));
            assert!(top >= 0.1 * ratio, "{name} row {k}: the heavy weight");
            let fit = Quat::align_vectors(&a, &b, Some(&w)).unwrap();
            assert_close!(
                RotDiff(fit.rotation),
                RotDiff(q),
                16.0 * f64::EPSILON,
                "{name} row {k}"
            );
            // rssd is dominated by the heavy pair's residual, itself the rounding level of
            // R b when that pair is noise-free.
            let floor = 8.0 * f64::EPSILON * top.sqrt() * b.iter().map(|v| v.length()).sum::<f64>();
            assert_close!(fit.rssd, rssd, 1e-13 * rssd + floor, "{name} row {k} rssd");
        }
    }
}

fn align_vectors_degenerate_inputs<T: Real>() {
    let v = |x: f64, y: f64, z: f64| Vec3::new(t::<T>(x), t(y), t(z));
    // Noise-free data is recovered exactly, at any scale.
    let r = Quat::from_axis_angle(v(0.3, -1.0, 0.5), t(2.9)).unwrap();
    let b = [
        v(1.0, 0.0, 0.0),
        v(0.0, 2.0, 0.0),
        v(0.5, 0.5, 3.0),
        v(-1.0, 1.0, 1.0),
    ];
    let big = if T::EPSILON.to_f64() > 1e-10 {
        1e15
    } else {
        1e150
    };
    for s in [1.0, 1.0 / big, big] {
        let bs: Vec<Vec3<T>> = b.iter().map(|x| *x * t(s)).collect();
        let a: Vec<Vec3<T>> = bs.iter().map(|x| r * *x).collect();
        let fit = Quat::align_vectors(&a, &bs, None).unwrap();
        assert_close!(
            RotDiff(fit.rotation),
            RotDiff(r),
            tol::<T>(16.0),
            "scale {s}"
        );
        assert!(
            fit.rms.to_f64() <= tol::<T>(16.0) * s * 4.0,
            "{s} {:?}",
            fit.rms
        );
    }
    // One antiparallel pair: an exact half turn (scipy issue #20660: once the identity).
    for axis in [v(1.0, 0.0, 0.0), v(0.0, 0.0, 1.0), v(1.0, 2.0, 3.0)] {
        let fit = Quat::align_vectors(&[axis], &[-axis * t(2.0)], None).unwrap();
        assert_eq!(fit.rotation.w, T::ZERO);
        assert_close!(fit.rotation.vector().dot(axis).to_f64(), 0.0, tol::<T>(8.0));
        assert_close!(
            fit.rotation * (-axis),
            axis,
            tol::<T>(8.0) * axis.length().to_f64()
        );
    }
    // Several pairs along one line (rank-one B): the shortest arc between the lines.
    let dir_b = v(1.0, 1.0, 0.0).normalize();
    let dir_a = v(0.0, 0.0, -1.0);
    let bs = [dir_b, dir_b * t(3.0), -dir_b * t(0.5)];
    let a_s = [dir_a, dir_a * t(3.0), -dir_a * t(0.5)];
    let fit = Quat::align_vectors(&a_s, &bs, None).unwrap();
    let arc = Quat::from_rotation_arc(dir_b, dir_a).unwrap();
    assert_close!(RotDiff(fit.rotation), RotDiff(arc), tol::<T>(16.0));
    // Two antiparallel pairs on one line: again an exact half turn, never the identity.
    let fit =
        Quat::align_vectors(&[-dir_b, dir_b * t(2.0)], &[dir_b, -dir_b * t(2.0)], None).unwrap();
    assert_close!(fit.rotation * dir_b, -dir_b, tol::<T>(16.0));
    assert_close!(fit.rotation.w.to_f64(), 0.0, tol::<T>(16.0));
    // B = 0: every rotation is as good; the identity.
    let fit = Quat::align_vectors(
        &[v(1.0, 0.0, 0.0), v(1.0, 0.0, 0.0)],
        &[v(1.0, 0.0, 0.0), v(-1.0, 0.0, 0.0)],
        None,
    )
    .unwrap();
    assert_eq!(fit.rotation, Quat::IDENTITY);
    // Zero weights on all but one pair: that pair alone decides.
    let fit = Quat::align_vectors(
        &[v(0.0, 1.0, 0.0), v(5.0, 5.0, 5.0)],
        &[v(1.0, 0.0, 0.0), v(1.0, 2.0, 3.0)],
        Some(&[t(1.0), t(0.0)]),
    )
    .unwrap();
    assert_close!(
        RotDiff(fit.rotation),
        RotDiff(Quat::from_rotation_z(t(PI / 2.0))),
        tol::<T>(8.0)
    );
    // Named errors.
    let one = [v(1.0, 0.0, 0.0)];
    assert_eq!(
        Quat::align_vectors(&one, &one, Some(&[t(-1.0)])),
        Err(Error::NegativeWeight { index: 0 })
    );
    assert_eq!(
        Quat::align_vectors(&one, &[v(f64::INFINITY, 0.0, 0.0)], None),
        Err(Error::NonFinite)
    );
}

fn rigid_alignment<T: Real>() {
    let v = |x: f64, y: f64, z: f64| Vec3::new(t::<T>(x), t(y), t(z));
    let x = RigidTransform::new(
        Quat::from_axis_angle(v(1.0, 1.0, -2.0), t(1.3)).unwrap(),
        v(10.0, -3.0, 0.5),
    );
    let b = [
        v(0.0, 0.0, 0.0),
        v(1.0, 0.0, 0.0),
        v(0.0, 2.0, 0.0),
        v(0.3, 0.3, 1.0),
    ];
    let a: Vec<Vec3<T>> = b.iter().map(|p| x * *p).collect();
    let w = [t(1.0), t(2.0), t(0.5), t(1.0)];
    let fit = RigidTransform::align_points(&a, &b, Some(&w)).unwrap();
    assert_close!(
        fit.transform.max_abs_diff(&x).to_f64(),
        0.0,
        tol::<T>(64.0) * 10.0
    );
    assert!(fit.rms.to_f64() < tol::<T>(64.0) * 10.0);
    // With noise, the fit is at least as good as the truth.
    let noisy: Vec<Vec3<T>> = a
        .iter()
        .enumerate()
        .map(|(i, p)| *p + v(0.01 * i as f64, -0.02, 0.015 * (i % 2) as f64))
        .collect();
    let fit = RigidTransform::align_points(&noisy, &b, None).unwrap();
    let truth: f64 = noisy
        .iter()
        .zip(&b)
        .map(|(p, q)| (*p - x * *q).length_squared().to_f64())
        .sum::<f64>()
        / 4.0;
    assert!(
        fit.rms.to_f64() <= truth.sqrt() * (1.0 + 1e-4),
        "{:?} {truth}",
        fit.rms
    );
    // Two points: the rotation is the shortest arc between the segments.
    let fit = RigidTransform::align_points(
        &[v(1.0, 1.0, 1.0), v(1.0, 3.0, 1.0)],
        &[v(0.0, 0.0, 0.0), v(2.0, 0.0, 0.0)],
        None,
    )
    .unwrap();
    assert_close!(
        RotDiff(fit.transform.rotation),
        RotDiff(Quat::from_rotation_z(t(PI / 2.0))),
        tol::<T>(8.0)
    );
    assert_close!(fit.rms.to_f64(), 0.0, tol::<T>(16.0));
}

// ---------------------------------------------------------------------------------------------
// The uniform sampler
// ---------------------------------------------------------------------------------------------

/// Pearson's chi-square statistic of `counts` against expected probabilities `p`.
fn chi_square(counts: &[usize], p: &[f64]) -> f64 {
    let n: usize = counts.iter().sum();
    counts
        .iter()
        .zip(p)
        .map(|(&c, &pk)| {
            let e = n as f64 * pk;
            (c as f64 - e) * (c as f64 - e) / e
        })
        .sum()
}

/// The 0.999 quantile of chi-square with `k` degrees of freedom (Wilson-Hilferty), so a correct
/// sampler fails one seed in a thousand; the seeds are fixed, so the tests are deterministic.
fn chi_square_limit(k: usize) -> f64 {
    let k = k as f64;
    let z = 3.090_232; // standard normal 0.999 quantile
    k * (1.0 - 2.0 / (9.0 * k) + z * (2.0 / (9.0 * k)).sqrt()).powi(3)
}

/// Bins of the rotation angle (18 of 10 degrees), the axis' z (20 equal bins of [-1, 1], uniform
/// by Archimedes) and the axis' azimuth (20 equal bins), with chi-square statistics against the
/// Haar measure, whose angle has CDF `(theta - sin theta) / pi`.
fn haar_statistics(samples: impl Iterator<Item = Quat<f64>>) -> (f64, f64, f64) {
    let (mut angle, mut z, mut az) = (vec![0usize; 18], vec![0usize; 20], vec![0usize; 20]);
    for q in samples {
        let theta = q.angle();
        angle[((theta / PI * 18.0) as usize).min(17)] += 1;
        let n = q.vector().normalize();
        z[(((n.z + 1.0) / 2.0 * 20.0) as usize).min(19)] += 1;
        let phi = n.y.atan2(n.x) + PI;
        az[((phi / (2.0 * PI) * 20.0) as usize).min(19)] += 1;
    }
    let cdf = |x: f64| (x - x.sin()) / PI;
    let pa: Vec<f64> = (0..18)
        .map(|k| cdf((k + 1) as f64 * PI / 18.0) - cdf(k as f64 * PI / 18.0))
        .collect();
    (
        chi_square(&angle, &pa),
        chi_square(&z, &[0.05; 20]),
        chi_square(&az, &[0.05; 20]),
    )
}

fn uniform_sampler_is_haar<T: Real>() {
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(2024);
    let n = 200_000;
    let samples = (0..n).map(|_| Quat::<T>::random(&mut rng).cast::<f64>());
    let (ca, cz, cphi) = haar_statistics(samples);
    assert!(ca < chi_square_limit(17), "angle chi2 = {ca}");
    assert!(cz < chi_square_limit(19), "axis z chi2 = {cz}");
    assert!(cphi < chi_square_limit(19), "axis azimuth chi2 = {cphi}");
    // Every sample is a canonical unit quaternion.
    for _ in 0..1000 {
        let q = Quat::<T>::random(&mut rng);
        assert!(q.w >= T::ZERO);
        assert_close!(q.length().to_f64(), 1.0, tol::<T>(4.0));
    }
}

/// The test has power: uniform Euler angles (a common mistake) fail it by far.
#[test]
fn uniform_euler_angles_fail_the_haar_test() {
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(2024);
    let mut u = move || (rand::Rng::next_u64(&mut rng) >> 11) as f64 / (1u64 << 53) as f64;
    let samples = (0..200_000).map(|_| {
        let (a, b, c) = (
            (u() * 2.0 - 1.0) * PI,
            (u() - 0.5) * PI,
            (u() * 2.0 - 1.0) * PI,
        );
        Quat::from_rotation_z(a) * Quat::from_rotation_y(b) * Quat::from_rotation_x(c)
    });
    let (ca, _, _) = haar_statistics(samples);
    assert!(ca > 10.0 * chi_square_limit(17), "angle chi2 = {ca}");
}

fn random_within_is_uniform_in_the_ball<T: Real>() {
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(99);
    let center = Quat::from_axis_angle(Vec3::new(t::<T>(0.2), t(-1.0), t(0.4)), t(2.5)).unwrap();
    for max in [0.05, 0.7, 2.0] {
        let n = 100_000;
        let mut counts = vec![0usize; 10];
        let mut z = vec![0usize; 10];
        for _ in 0..n {
            let q = Quat::random_within(center, t(max), &mut rng).unwrap();
            let d = (center.conjugate() * q).cast::<f64>();
            let theta = d.angle();
            assert!(
                theta <= max * (1.0 + tol::<T>(8.0)) + tol::<T>(8.0),
                "{theta} > {max}"
            );
            counts[((theta / max * 10.0) as usize).min(9)] += 1;
            let axis = d.canonical().vector().normalize();
            z[(((axis.z + 1.0) / 2.0 * 10.0) as usize).min(9)] += 1;
        }
        // Density of the angle within the ball: proportional to 1 - cos theta.
        let g = |x: f64| x - x.sin();
        let p: Vec<f64> = (0..10)
            .map(|k| (g((k + 1) as f64 * max / 10.0) - g(k as f64 * max / 10.0)) / g(max))
            .collect();
        let c = chi_square(&counts, &p);
        assert!(c < chi_square_limit(9), "max {max}: angle chi2 = {c}");
        let cz = chi_square(&z, &[0.1; 10]);
        assert!(cz < chi_square_limit(9), "max {max}: axis chi2 = {cz}");
    }
    // Limits and errors.
    assert_eq!(
        Quat::random_within(center, T::ZERO, &mut rng).unwrap(),
        center.normalize().canonical()
    );
    let q = Quat::random_within(center, t(10.0), &mut rng).unwrap();
    assert!(q.is_finite());
    assert_eq!(
        Quat::random_within(center, T::NAN, &mut rng),
        Err(Error::NonFinite)
    );
    assert_eq!(
        Quat::random_within(
            Quat::new(T::ZERO, T::ZERO, T::ZERO, T::ZERO),
            t(1.0),
            &mut rng
        ),
        Err(Error::ZeroNorm)
    );
}

both_precisions!(
    chordal_mean_matches_scipy,
    chordal_mean_known_answers,
    karcher_mean_converges_to_the_geodesic_mean,
    align_vectors_matches_scipy,
    align_vectors_degenerate_inputs,
    rigid_alignment,
    uniform_sampler_is_haar,
    random_within_is_uniform_in_the_ball,
);
