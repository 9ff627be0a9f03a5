//! The batch functions (`src/batch.rs`) against the single-value functions they stand for: the
//! same results, bit for bit where the batch function uses the same formula, and within the
//! accuracy tests' tolerance (12 ulps of the point's length, as in `tests/laws.rs`) where it
//! does not (`Quat::rotate_slice` goes through a matrix). Lengths that differ panic.

mod common;

use common::{t, tol};
use versor::{EulerAngles, EulerConvention, Mat3, Mat4, Quat, Real, RotationMatrix, Vec3};

/// A small deterministic generator (SplitMix64), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn quat<T: Real>(&mut self) -> Quat<T> {
        Quat::new(self.next(), self.next(), self.next(), self.next())
            .normalize()
            .cast()
    }
    fn vec<T: Real>(&mut self, scale: f64) -> Vec3<T> {
        Vec3::new(self.next(), self.next(), self.next()).cast::<T>() * t(scale)
    }
}

/// Points of very different sizes, and the special ones.
fn points<T: Real>(rng: &mut Rng, n: usize) -> Vec<Vec3<T>> {
    let mut v: Vec<Vec3<T>> = (0..n)
        .map(|i| rng.vec(10f64.powi((i % 7) as i32 - 3)))
        .collect();
    v.extend([Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z, -Vec3::X]);
    v
}

fn rotate_slice_matches_rotate<T: Real>() {
    let mut rng = Rng(1);
    let pts = points::<T>(&mut rng, 1000);
    let mut qs: Vec<Quat<T>> = (0..20).map(|_| rng.quat()).collect();
    qs.extend([
        Quat::IDENTITY,
        Quat::from_rotation_x(T::PI),
        Quat::from_rotation_z(T::FRAC_PI_2),
        -Quat::from_rotation_y(t(0.3)),
    ]);
    for q in qs {
        let mut got = pts.clone();
        q.rotate_slice(&mut got);
        let mut into = vec![Vec3::ZERO; pts.len()];
        q.rotate_slice_into(&pts, &mut into);
        assert_eq!(got, into, "{q:?}");
        for (p, g) in pts.iter().zip(&got) {
            let scale = p.length().to_f64().max(f64::MIN_POSITIVE);
            assert_close!(*g, q.rotate(*p), tol::<T>(12.0) * scale, "{q:?} {p:?}");
        }
    }
}

fn rotate_slice_of_non_unit_quat_is_rotates_map<T: Real>() {
    // `rotate` of a non-unit quaternion is a scaled map; the batch function is the same map.
    let mut rng = Rng(2);
    let pts = points::<T>(&mut rng, 200);
    let q = rng.quat::<T>() * t::<T>(1.5);
    let mut got = pts.clone();
    q.rotate_slice(&mut got);
    for (p, g) in pts.iter().zip(&got) {
        let scale = p.length().to_f64() * 2.25;
        assert_close!(*g, q.rotate(*p), tol::<T>(12.0) * scale, "{p:?}");
    }
}

fn per_element_functions_are_bit_identical<T: Real>() {
    let mut rng = Rng(3);
    let n = 300;
    let pts = points::<T>(&mut rng, n - 5);
    let qa: Vec<Quat<T>> = (0..n).map(|_| rng.quat()).collect();
    let qb: Vec<Quat<T>> = (0..n).map(|_| rng.quat()).collect();

    let mut each = pts.clone();
    Quat::rotate_each(&qa, &mut each);
    for i in 0..n {
        assert_eq!(each[i], qa[i] * pts[i]);
    }

    let mut composed = vec![Quat::IDENTITY; n];
    Quat::compose_slices(&qa, &qb, &mut composed);
    for i in 0..n {
        assert_eq!(composed[i], qa[i] * qb[i]);
    }

    let mut mats = vec![RotationMatrix::IDENTITY; n];
    Quat::to_rotation_matrices(&qa, &mut mats);
    let mut back = vec![Quat::IDENTITY; n];
    RotationMatrix::to_quats(&mats, &mut back);
    let mut mats_b = vec![RotationMatrix::IDENTITY; n];
    Quat::to_rotation_matrices(&qb, &mut mats_b);
    let mut mat_products = vec![RotationMatrix::IDENTITY; n];
    RotationMatrix::compose_slices(&mats, &mats_b, &mut mat_products);
    for i in 0..n {
        assert_eq!(mats[i], qa[i].to_rotation_matrix());
        assert_eq!(back[i], mats[i].to_quat());
        assert_eq!(mat_products[i], mats[i] * mats_b[i]);
    }

    for conv in EulerConvention::ALL {
        let mut angles = vec![EulerAngles::new(conv, [T::ZERO; 3]); n];
        Quat::to_euler_slice(&qa, conv, &mut angles);
        let raw: Vec<[T; 3]> = angles.iter().map(|e| e.angles).collect();
        let mut again = vec![Quat::IDENTITY; n];
        Quat::from_euler_slice(conv, &raw, &mut again);
        for i in 0..n {
            assert_eq!(angles[i], qa[i].to_euler(conv), "{conv}");
            assert_eq!(again[i], Quat::from_euler(conv, raw[i]), "{conv}");
        }
    }

    let r = mats[7];
    let mut by_matrix = pts.clone();
    r.rotate_slice(&mut by_matrix);
    let m = Mat3::from_rows_array(
        [[1.0, 2.0, -0.5], [0.25, -3.0, 1.0], [0.0, 0.5, 2.0]].map(|r| r.map(t::<T>)),
    );
    let mut by_mat3 = pts.clone();
    m.mul_vec3_slice(&mut by_mat3);
    let a = Mat4::from_mat3_translation(m, Vec3::new(t(1.0), t(-2.0), t(0.5)));
    let mut by_mat4 = pts.clone();
    a.transform_point_slice(&mut by_mat4);
    for i in 0..pts.len() {
        assert_eq!(by_matrix[i], r * pts[i]);
        assert_eq!(by_mat3[i], m * pts[i]);
        assert_eq!(by_mat4[i], a.transform_point(pts[i]));
    }
}

fn empty_slices_are_fine<T: Real>() {
    let q = Quat::<T>::IDENTITY;
    q.rotate_slice(&mut []);
    q.rotate_slice_into(&[], &mut []);
    Quat::<T>::rotate_each(&[], &mut []);
    Quat::<T>::compose_slices(&[], &[], &mut []);
}

both_precisions!(
    rotate_slice_matches_rotate,
    rotate_slice_of_non_unit_quat_is_rotates_map,
    per_element_functions_are_bit_identical,
    empty_slices_are_fine,
);

#[test]
#[should_panic(expected = "Quat::rotate_slice_into: slice lengths differ (2 and 3)")]
fn rotate_slice_into_checks_lengths() {
    Quat::<f64>::IDENTITY.rotate_slice_into(&[Vec3::X; 2], &mut [Vec3::ZERO; 3]);
}

#[test]
#[should_panic(expected = "Quat::rotate_each: slice lengths differ")]
fn rotate_each_checks_lengths() {
    Quat::<f32>::rotate_each(&[Quat::IDENTITY; 3], &mut [Vec3::X; 2]);
}

#[test]
#[should_panic(expected = "Quat::compose_slices: slice lengths differ")]
fn compose_checks_lengths() {
    let a = [Quat::<f64>::IDENTITY; 2];
    Quat::compose_slices(&a, &a[..1], &mut [Quat::IDENTITY; 2]);
}

#[test]
#[should_panic(expected = "RotationMatrix::to_quats: slice lengths differ")]
fn to_quats_checks_lengths() {
    RotationMatrix::<f64>::to_quats(&[RotationMatrix::IDENTITY; 2], &mut []);
}

/// The `par_` functions give the sequential results bit for bit, on slices several chunks long
/// with a ragged end.
#[cfg(feature = "rayon")]
#[test]
fn parallel_equals_sequential() {
    let mut rng = Rng(4);
    let n = 3 * versor::PAR_CHUNK + 17;
    let pts = points::<f32>(&mut rng, n);
    let q = rng.quat::<f32>();
    let mut seq = pts.clone();
    q.rotate_slice(&mut seq);
    let mut par = pts.clone();
    q.par_rotate_slice(&mut par);
    assert_eq!(seq, par);
    let mut par_into = vec![Vec3::ZERO; pts.len()];
    q.par_rotate_slice_into(&pts, &mut par_into);
    assert_eq!(seq, par_into);
    let qs: Vec<Quat<f32>> = (0..pts.len()).map(|_| rng.quat()).collect();
    let mut seq_each = pts.clone();
    Quat::rotate_each(&qs, &mut seq_each);
    let mut par_each = pts.clone();
    Quat::par_rotate_each(&qs, &mut par_each);
    assert_eq!(seq_each, par_each);
}
