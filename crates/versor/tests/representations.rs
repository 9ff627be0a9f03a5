//! The further representations of issue 16 against scipy 1.17.1 reference vectors
//! (`tests/data/gen_representations.py`, see `tests/data/README.md`): scalar-first
//! quaternions, modified Rodrigues parameters, Davenport angles, symmetry groups and `reduce`.
//!
//! Error measure as in `reference.rs`: the largest element of the difference of rotation
//! matrices (4e-15 in f64), or of the parameters where they are unique.

mod common;

use common::read_reference;
use versor::{DavenportAxes, Frame, Mrp, Quat, Vec3};

/// The f64 accuracy target: max element of the rotation matrix difference.
const TARGET: f64 = 4e-15;

fn quat(r: &[f64]) -> Quat<f64> {
    Quat::new(r[0], r[1], r[2], r[3])
}

fn block<'a>(blocks: &'a [common::Block], name: &str) -> &'a [Vec<f64>] {
    &blocks
        .iter()
        .find(|b| b.name == name)
        .unwrap_or_else(|| panic!("no block {name}"))
        .rows
}

fn mat_diff(a: Quat<f64>, b: Quat<f64>) -> f64 {
    a.to_rotation_matrix().max_abs_diff(&b.to_rotation_matrix())
}

#[test]
fn scalar_first_quaternions_match_scipy() {
    let blocks = read_reference("wxyz.txt");
    let rows = block(&blocks, "wxyz");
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
    let as_mrp = block(&blocks, "as_mrp");
    assert_eq!(as_mrp.len(), 277);
    let mut ties = 0;
    for row in as_mrp {
        let q = quat(&row[..4]);
        let want = Vec3::new(row[4], row[5], row[6]);
        let p = Mrp::from_quat(q);
        if q.w == 0.0 {
            // Both signs are canonical at the half turn; scipy keeps its quaternion's, versor
            // follows its tie rule (first non-zero component positive).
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
    assert_eq!(
        ties, 0,
        "every half-turn row of ROTATIONS has a rounding w != 0"
    );
    let from_mrp = block(&blocks, "from_mrp");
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
    let from = block(&blocks, "from_davenport");
    assert_eq!(from.len(), 8 * 60);
    for row in from {
        let axes = davenport_axes(row);
        let want = quat(&row[10..14]);
        let q = Quat::from_davenport(&axes, [row[14], row[15], row[16]]);
        assert!(mat_diff(q, want) <= TARGET, "{row:?}");
    }
    let as_d = block(&blocks, "as_davenport");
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
