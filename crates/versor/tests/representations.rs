//! The further representations of issue 16 against scipy 1.17.1 reference vectors
//! (`tests/data/gen_representations.py`, see `tests/data/README.md`): scalar-first
//! quaternions, modified Rodrigues parameters, Davenport angles, symmetry groups and `reduce`.
//!
//! Error measure as in `reference.rs`: the largest element of the difference of rotation
//! matrices (4e-15 in f64), or of the parameters where they are unique.

mod common;

use common::read_reference;
use versor::{Mrp, Quat, Vec3};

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
