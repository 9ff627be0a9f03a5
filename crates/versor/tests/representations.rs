//! The further representations of issue 16 against scipy 1.17.1 reference vectors
//! (`tests/data/gen_representations.py`, see `tests/data/README.md`): scalar-first
//! quaternions, modified Rodrigues parameters, Davenport angles, symmetry groups and `reduce`.
//!
//! Error measure as in `reference.rs`: the largest element of the difference of rotation
//! matrices (4e-15 in f64), or of the parameters where they are unique.

mod common;

use common::read_reference;
use versor::{
    Axis, DavenportAxes, Extrapolation, Frame, KeyframeTrack, Mrp, Quat, RotationSpline,
    SymmetryGroup, Vec3,
};

/// The f64 accuracy target: max element of the rotation matrix difference.
const TARGET: f64 = 4e-15;

fn quat(r: &[f64]) -> Quat<f64> {
    Quat::new(r[0], r[1], r[2], r[3])
}

fn mat_diff(a: Quat<f64>, b: Quat<f64>) -> f64 {
    a.to_rotation_matrix().max_abs_diff(&b.to_rotation_matrix())
}

#[test]
fn scalar_first_quaternions_match_scipy() {
    let blocks = read_reference("wxyz.txt");
    let rows = common::block(&blocks, "wxyz");
    assert_eq!(rows.len(), 277);
    for row in rows {
        let q = quat(&row[..4]);
        assert_eq!(q.to_wxyz_array(), [row[4], row[5], row[6], row[7]]);
        assert_eq!(Quat::from_wxyz(row[4], row[5], row[6], row[7]), q);
        assert_eq!(Quat::from_wxyz_array([row[4], row[5], row[6], row[7]]), q);
        assert_eq!(q.to_wxyz(), (row[4], row[5], row[6], row[7]));
    }
}

#[test]
fn mrp_matches_scipy() {
    let blocks = read_reference("mrp.txt");
    let as_mrp = common::block(&blocks, "as_mrp");
    assert_eq!(as_mrp.len(), 277);
    let mut ties = 0;
    for row in as_mrp {
        let q = quat(&row[..4]);
        let want = Vec3::new(row[4], row[5], row[6]);
        let p = Mrp::from_quat(q);
        if q.w <= f64::EPSILON {
            // Both signs are canonical at the half turn; scipy keeps its quaternion's, versor
            // follows its tie rule (first non-zero component positive) within rounding of it.
            ties += 1;
            assert!(
                p.p.max_abs_diff(want).min(p.p.max_abs_diff(-want)) < 1e-16,
                "{row:?}"
            );
            let lead = p.p.to_array().into_iter().find(|c| *c != 0.0).unwrap();
            assert!(lead > 0.0, "{p:?}");
        } else {
            assert!(p.p.max_abs_diff(want) <= 4e-16, "{row:?}: {p:?}");
        }
        assert!(mat_diff(Mrp::new(want).to_quat(), q) <= TARGET, "{row:?}");
        // f32.
        let p32 = Mrp::from_quat(q.cast::<f32>()).p.cast::<f64>();
        assert!(
            p32.max_abs_diff(want).min(p32.max_abs_diff(-want)) <= 2e-7,
            "{row:?}"
        );
    }
    // The rows at angle pi: seven axes, w between 0 and 3e-16.
    assert!(ties >= 5, "{ties}");
    let from_mrp = common::block(&blocks, "from_mrp");
    assert_eq!(from_mrp.len(), 107);
    for row in from_mrp {
        let want = quat(&row[..4]);
        let p = Mrp::new(Vec3::new(row[4], row[5], row[6]));
        let q = p.to_quat();
        assert!(
            q.max_abs_diff(want) <= 4e-16 || mat_diff(q, want) <= TARGET,
            "{row:?}"
        );
        assert!(mat_diff(q, want) <= TARGET, "{row:?}");
        // Canonical output: |p| <= 1, the same rotation.
        let c = p.canonical();
        assert!(c.p.length() <= 1.0 + 1e-15, "{row:?}");
        assert!(mat_diff(c.to_quat(), want) <= TARGET, "{row:?}");
    }
}

fn davenport_axes(row: &[f64]) -> DavenportAxes<f64> {
    let frame = if row[0] == 0.0 {
        Frame::Extrinsic
    } else {
        Frame::Intrinsic
    };
    let e = |i: usize| Vec3::new(row[1 + 3 * i], row[2 + 3 * i], row[3 + 3 * i]);
    DavenportAxes::new(frame, [e(0), e(1), e(2)]).unwrap()
}

/// `|a - b|` modulo `2 pi`.
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).abs() % core::f64::consts::TAU;
    d.min(core::f64::consts::TAU - d)
}

#[test]
fn davenport_matches_scipy() {
    let blocks = read_reference("davenport.txt");
    let from = common::block(&blocks, "from_davenport");
    assert_eq!(from.len(), 8 * 60);
    for row in from {
        let axes = davenport_axes(row);
        let want = quat(&row[10..14]);
        let q = Quat::from_davenport(&axes, [row[14], row[15], row[16]]);
        assert!(mat_diff(q, want) <= TARGET, "{row:?}");
    }
    let as_d = common::block(&blocks, "as_davenport");
    assert_eq!(as_d.len(), 8 * 277);
    let (mut same, mut near_lock) = (0, 0);
    for row in as_d {
        let axes = davenport_axes(row);
        let q = quat(&row[10..14]);
        let want = [row[14], row[15], row[16]];
        let d = q.to_davenport(&axes);
        // The angles always reproduce the rotation to the f64 target.
        assert!(mat_diff(d.to_quat(), q) <= TARGET, "{row:?}: {d:?}");
        // And equal scipy's away from lock, where scipy snaps within 1e-7 and versor within
        // 4 eps (the split between the first and third angles is then free).
        // scipy's angles reproduce the rotation only to about 1e-7 where it snapped.
        let scipy_exact = mat_diff(Quat::from_davenport(&axes, want), q) <= 1e-12;
        if scipy_exact
            && want
                .iter()
                .zip(d.angles)
                .all(|(w, a)| angle_diff(*w, a) <= 1e-13)
        {
            same += 1;
        } else {
            near_lock += 1;
            // Only near lock: scipy snapped, or the split of the first and third angles is
            // ill-conditioned (their sum or difference still agrees, through the rotation).
            let middle_to_end = d.angles[1] - want[1];
            assert!(
                !scipy_exact || d.gimbal_lock || middle_to_end.abs() <= 1e-7,
                "{row:?}: versor {d:?}"
            );
        }
    }
    assert!(
        same + near_lock == 8 * 277 && near_lock <= 20,
        "same {same}, near lock {near_lock}"
    );
}

/// The group of a block name `NAME_AXIS` (`T_Z`, `D6_X`, ...).
fn group_of(name: &str, axis: &str) -> SymmetryGroup {
    let axis = match axis {
        "X" => Axis::X,
        "Y" => Axis::Y,
        _ => Axis::Z,
    };
    match name {
        "T" => SymmetryGroup::Tetrahedral,
        "O" => SymmetryGroup::Octahedral,
        "I" => SymmetryGroup::Icosahedral,
        _ => {
            let n: u32 = name[1..].parse().unwrap();
            if name.starts_with('C') {
                SymmetryGroup::Cyclic { n, axis }
            } else {
                SymmetryGroup::Dihedral { n, axis }
            }
        }
    }
}

#[test]
fn symmetry_groups_match_scipy() {
    let blocks = read_reference("groups.txt");
    let mut count = 0;
    for b in blocks.iter().filter(|b| !b.name.is_empty()) {
        let (name, axis) = b.name.split_once('_').unwrap();
        let group = group_of(name, axis);
        let ours = group.elements::<f64>().unwrap();
        assert_eq!(ours.len(), b.rows.len(), "{}", b.name);
        // The same elements in the same order, up to sign (scipy's half turns of D_n have
        // w = 6e-17 where versor's is 0); so also the same set.
        for (i, (row, q)) in b.rows.iter().zip(&ours).enumerate() {
            assert!(
                q.rotation_diff(quat(row)) <= 4e-16,
                "{} [{i}]: {q:?} vs {row:?}",
                b.name
            );
        }
        for row in &b.rows {
            let hits = ours
                .iter()
                .filter(|q| q.rotation_diff(quat(row)) <= 4e-16)
                .count();
            assert_eq!(hits, 1, "{}: {row:?}", b.name);
        }
        count += 1;
    }
    assert_eq!(count, 3 + 2 * 8 * 3);
}

#[test]
fn reduce_matches_scipy() {
    let blocks = read_reference("reduce.txt");
    let (mut count, mut ties) = (0, 0);
    for b in blocks.iter().filter(|b| !b.name.is_empty()) {
        let parts: Vec<&str> = b.name.split('_').collect();
        let left = group_of(parts[0], parts[1]).elements::<f64>().unwrap();
        let right = group_of(parts[2], parts[3]).elements::<f64>().unwrap();
        assert_eq!(b.rows.len(), 51);
        for row in &b.rows {
            let p = quat(&row[..4]);
            let r = p.reduce(&left, &right).unwrap();
            let (sl, sr) = (row[4] as usize, row[5] as usize);
            let w = |i: usize, j: usize| (left[i] * p * right[j]).w.abs();
            if (r.left, r.right) == (sl, sr) {
                assert!(
                    r.rotation.rotation_diff(quat(&row[6..])) <= 4e-15,
                    "{}: {row:?}",
                    b.name
                );
            } else {
                // An exact tie (scipy takes the first maximum of its rounded values, so rounding
                // decides among tied pairs; versor takes the first pair within 8 eps): scipy's
                // pair is as small a rotation, and versor's comes first in scipy's order.
                ties += 1;
                assert!(
                    (w(sl, sr) - r.rotation.w).abs() <= 8.0 * f64::EPSILON,
                    "{}: {row:?}",
                    b.name
                );
                assert!((r.left, r.right) < (sl, sr), "{}: {row:?}: {r:?}", b.name);
            }
            count += 1;
        }
    }
    assert_eq!(count, 6 * 51);
    // Ties only where both sides are groups of order > 1 (O x O, I x T, ...).
    assert!(ties < count / 2, "{ties}");
}

fn vecs(v: &[f64]) -> Vec<Vec3<f64>> {
    v.chunks(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect()
}

#[test]
fn align_vectors_primary_and_sensitivity_match_scipy() {
    let blocks = read_reference("estimation_primary.txt");
    let primary = common::block(&blocks, "primary");
    assert_eq!(primary.len(), 60);
    for row in primary {
        let n = row[0] as usize;
        let a = vecs(&row[1..1 + 3 * n]);
        let b = vecs(&row[1 + 3 * n..1 + 6 * n]);
        let w = &row[1 + 6 * n..6 * n + n];
        let q = quat(&row[6 * n + n..6 * n + n + 4]);
        let rssd = row[6 * n + n + 4];
        let fit = Quat::align_vectors_primary(a[0], b[0], &a[1..], &b[1..], Some(w)).unwrap();
        // The primary direction exactly, and scipy's rotation.
        let d = (fit.rotation * b[0].normalize()).max_abs_diff(a[0].normalize());
        assert!(d <= 1e-15, "{row:?}: primary off by {d}");
        if n > 1 {
            assert!(fit.rotation.rotation_diff(q) <= 1e-14, "{row:?}: {fit:?}");
        } else {
            // One pair: scipy's shortest arc, except for its own choice of axis when
            // antiparallel (both are half turns taking b to a).
            assert!(
                fit.rotation.rotation_diff(q) <= 1e-14 || q.w.abs() < 1e-15,
                "{row:?}"
            );
        }
        assert!(
            (fit.rssd - rssd).abs() <= 1e-14 * (1.0 + rssd),
            "{row:?}: {}",
            fit.rssd
        );
        // The same through an infinite weight in align_vectors.
        let mut wi = vec![f64::INFINITY];
        wi.extend_from_slice(w);
        let via = Quat::align_vectors(&a, &b, Some(&wi)).unwrap();
        assert_eq!(via.rotation, fit.rotation);
    }
    let sens = common::block(&blocks, "sensitivity");
    assert_eq!(sens.len(), 48);
    for row in sens {
        let n = row[0] as usize;
        let a = vecs(&row[1..1 + 3 * n]);
        let b = vecs(&row[1 + 3 * n..1 + 6 * n]);
        let w = &row[1 + 6 * n..1 + 7 * n];
        let q = quat(&row[1 + 7 * n..5 + 7 * n]);
        let want = &row[6 + 7 * n..15 + 7 * n];
        let (fit, s) = Quat::align_vectors_with_sensitivity(&a, &b, Some(w)).unwrap();
        let got = s.to_rows_array().concat();
        let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        // Both are the Wahba optimum; they differ by rounding amplified by the conditioning,
        // which the sensitivity measures.
        let tol = 1e-14 * scale.max(1.0);
        assert!(
            fit.rotation.rotation_diff(q) <= tol,
            "{row:?}: {fit:?} {s:?}"
        );
        for (g, x) in got.iter().zip(want) {
            // Two pairs: B is rank two and s3 = 0, so zeta is a product of differences of
            // eigenvalues, good to about 1e-15 relative to the largest.
            assert!((g - x).abs() <= 1e-11 * scale, "{row:?}: {got:?}");
        }
    }
}

#[test]
fn align_vectors_infinite_weight_errors() {
    let v = [Vec3::X, Vec3::Y, Vec3::Z];
    let inf = f64::INFINITY;
    assert_eq!(
        Quat::align_vectors(&v, &v, Some(&[inf, 1.0, inf])).unwrap_err(),
        versor::Error::MultipleInfiniteWeights
    );
    assert_eq!(
        Quat::align_vectors_with_sensitivity(&v, &v, Some(&[inf, 1.0, 1.0])).unwrap_err(),
        versor::Error::NoSensitivity
    );
    assert_eq!(
        Quat::align_vectors_with_sensitivity(&v[..1], &v[..1], None).unwrap_err(),
        versor::Error::NoSensitivity
    );
    // Collinear data: the rotation about the line is free, no sensitivity.
    let c = [Vec3::X, Vec3::X * 2.0];
    assert_eq!(
        Quat::align_vectors_with_sensitivity(&c, &c, None).unwrap_err(),
        versor::Error::NoSensitivity
    );
    assert_eq!(
        Quat::align_vectors_primary(Vec3::<f64>::ZERO, Vec3::X, &[], &[], None).unwrap_err(),
        versor::Error::ZeroNorm
    );
    // Parallel and antiparallel single pairs: the minimal rotation (scipy's
    // test_align_vectors_parallel), also as a primary.
    let p = Quat::align_vectors_primary(Vec3::<f64>::X, Vec3::X, &[], &[], None).unwrap();
    assert_eq!(p.rotation, Quat::IDENTITY);
    let h = Quat::align_vectors_primary(-Vec3::<f64>::X, Vec3::X, &[], &[], None).unwrap();
    assert_eq!(h.rotation.w, 0.0);
    // Secondaries along the primary fix nothing: the shortest arc.
    let s = Quat::align_vectors_primary(Vec3::Y, Vec3::X, &[Vec3::Y], &[Vec3::X], None).unwrap();
    assert!(s
        .rotation
        .eq_rotation(Quat::from_rotation_z(core::f64::consts::FRAC_PI_2), 4e-16));
}

#[test]
fn spline_extrapolation_matches_scipy() {
    let blocks = read_reference("interp_spline_extrapolate.txt");
    let tracks: Vec<_> = blocks
        .iter()
        .filter(|b| b.name.starts_with("track"))
        .collect();
    assert_eq!(tracks.len(), 4);
    for b in tracks {
        let keys: Vec<&Vec<f64>> = b.rows.iter().filter(|r| r[0] == 0.0).collect();
        let track = KeyframeTrack::new(
            keys.iter().map(|r| r[1]).collect(),
            keys.iter().map(|r| quat(&r[2..6])).collect(),
        )
        .unwrap();
        let spline = RotationSpline::new(track).unwrap();
        for r in b.rows.iter().filter(|r| r[0] == 1.0) {
            let t = r[1];
            assert!(spline.eval(t).is_err(), "the default stays OutOfRange");
            assert!(spline.motion_with(t, Extrapolation::Error).is_err());
            let m = spline.motion_with(t, Extrapolation::Continue).unwrap();
            // scipy stops its fixed-point iteration for the knot rates at a relative change
            // of 1e-9, versor at 1e-13: the knot rates, and so the continued polynomials,
            // differ at that level (1e-11 here); the continuation itself is the same.
            assert!(
                m.rotation.rotation_diff(quat(&r[2..6])) <= 1e-9,
                "{}: {r:?}: {m:?}",
                b.name
            );
            let w = Vec3::new(r[6], r[7], r[8]);
            let a = Vec3::new(r[9], r[10], r[11]);
            assert!(
                m.angular_velocity_body.max_abs_diff(w) <= 1e-9,
                "{}: {r:?}: {m:?}",
                b.name
            );
            assert!(
                m.angular_acceleration_body.max_abs_diff(a) <= 1e-9,
                "{}: {r:?}: {m:?}",
                b.name
            );
            // World-frame rates are the body ones rotated.
            assert!(
                m.angular_velocity
                    .max_abs_diff(m.rotation * m.angular_velocity_body)
                    <= 1e-14
            );
            assert_eq!(
                spline.eval_with(t, Extrapolation::Continue).unwrap(),
                m.rotation
            );
        }
    }
    assert!(
        RotationSpline::new(KeyframeTrack::new(vec![0.0], vec![Quat::IDENTITY]).unwrap())
            .unwrap()
            .motion_with(5.0, Extrapolation::Continue)
            .unwrap()
            .angular_velocity_body
            == Vec3::ZERO
    );
}
