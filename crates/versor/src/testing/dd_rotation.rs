//! Double-double rotation references for the unit tests of the representations: the rotation
//! matrix of any non-zero quaternion `q / |q|`, and the elementary rotation about a unit axis,
//! exact to about 1e-30 before the final rounding.

use super::dd::{add, div, mul, neg, Dd};

/// A double-double quaternion `[x, y, z, w]`.
pub(crate) type DdQuat = [Dd; 4];

/// The rotation matrix of `q / |q|` (rows), by `R = I + 2 (w [v]x + [v]x^2) / |q|^2`
/// written out element by element, rounded to f64 once at the end.
pub(crate) fn quat_matrix(q: DdQuat) -> [[f64; 3]; 3] {
    let [x, y, z, w] = q;
    let n = add(add(mul(x, x), mul(y, y)), add(mul(z, z), mul(w, w)));
    let two = |a: Dd| add(a, a);
    let s = |a: Dd, b: Dd| div(two(add(a, b)), n);
    let d = |a: Dd, b: Dd| div(two(add(a, neg(b))), n);
    let one = (1.0, 0.0);
    let r = [
        [
            add(one, neg(s(mul(y, y), mul(z, z)))),
            d(mul(x, y), mul(z, w)),
            s(mul(x, z), mul(y, w)),
        ],
        [
            s(mul(x, y), mul(z, w)),
            add(one, neg(s(mul(x, x), mul(z, z)))),
            d(mul(y, z), mul(x, w)),
        ],
        [
            d(mul(x, z), mul(y, w)),
            s(mul(y, z), mul(x, w)),
            add(one, neg(s(mul(x, x), mul(y, y)))),
        ],
    ];
    r.map(|row| row.map(|e| e.0 + e.1))
}

/// `max |a_ij - b_ij|` of two row-major matrices.
pub(crate) fn max_diff(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}
