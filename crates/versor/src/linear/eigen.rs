//! Eigen-decomposition of a symmetric 4x4 matrix by the cyclic Jacobi method (crate-internal).
//!
//! Used wherever a rotation is the top eigenvector of a quaternion "K matrix": the nearest
//! rotation to a 3x3 matrix (Bar-Itzhack 2000) and, later, rotation averaging (Markley et al.
//! 2007) and Davenport's q-method for Wahba's problem.
//!
//! Method: Golub & Van Loan, *Matrix Computations* (4th ed.), Algorithm 8.5.3 (cyclic Jacobi),
//! with the stable rotation of Algorithm 8.5.1 (`symSchur2`). Each sweep annihilates all six
//! off-diagonal pairs; convergence is quadratic, and the loop is capped at a fixed number of
//! sweeps so it terminates on any input (NaN included, which callers reject beforehand).

use crate::{Mat3, Real};

/// The symmetric 4x4 matrix `K(M)` with `q^T K q = tr(M^T R(q))` for unit quaternions
/// `q = (x, y, z, w)`: its top eigenvector is the rotation nearest `M` (Bar-Itzhack 2000; Horn
/// 1987) and, with `M = B` the attitude profile matrix, Davenport's q-method solution of
/// Wahba's problem (Markley & Crassidis 2014, "Fundamentals of Spacecraft Attitude
/// Determination and Control", section 5.5.1).
pub(crate) fn quat_k_matrix<T: Real>(m: &Mat3<T>) -> [[T; 4]; 4] {
    let g = |i, j| m.get(i, j);
    [
        [
            g(0, 0) - g(1, 1) - g(2, 2),
            g(0, 1) + g(1, 0),
            g(0, 2) + g(2, 0),
            g(2, 1) - g(1, 2),
        ],
        [
            g(0, 1) + g(1, 0),
            g(1, 1) - g(0, 0) - g(2, 2),
            g(1, 2) + g(2, 1),
            g(0, 2) - g(2, 0),
        ],
        [
            g(0, 2) + g(2, 0),
            g(1, 2) + g(2, 1),
            g(2, 2) - g(0, 0) - g(1, 1),
            g(1, 0) - g(0, 1),
        ],
        [
            g(2, 1) - g(1, 2),
            g(0, 2) - g(2, 0),
            g(1, 0) - g(0, 1),
            g(0, 0) + g(1, 1) + g(2, 2),
        ],
    ]
}

/// Largest number of Jacobi sweeps. Quadratic convergence needs about 4 to 6 for a 4x4 matrix
/// in f64; the cap only matters for adversarial or non-finite input.
const MAX_SWEEPS: usize = 30;

/// Eigenvalues and eigenvectors of the symmetric matrix `a` (only symmetric input is
/// meaningful; the upper triangle is read). Returns `(values, vectors)` where `vectors[k]` is
/// the unit eigenvector for `values[k]`.
pub(crate) fn sym_eigen4<T: Real>(mut a: [[T; 4]; 4]) -> ([T; 4], [[T; 4]; 4]) {
    let mut v = [[T::ZERO; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = T::ONE;
    }
    for _ in 0..MAX_SWEEPS {
        let mut off = T::ZERO;
        let mut diag = T::ZERO;
        for i in 0..4 {
            diag += a[i][i] * a[i][i];
            for j in (i + 1)..4 {
                off += a[i][j] * a[i][j];
            }
        }
        // Stop once the off-diagonal part is negligible against the diagonal (or exactly 0).
        let threshold = T::EPSILON * T::EPSILON * diag * T::from_f64(1e-4);
        if off <= threshold || off.is_nan() {
            break;
        }
        for p in 0..3 {
            for q in (p + 1)..4 {
                if a[p][q] == T::ZERO {
                    continue;
                }
                // symSchur2: the rotation (c, s) that zeroes a[p][q].
                let tau = (a[q][q] - a[p][p]) / (T::TWO * a[p][q]);
                // t = tan of the rotation angle, the smaller root of t^2 + 2 tau t - 1 = 0.
                // (If tau^2 overflows, t comes out 0: a[p][q] is then negligible anyway.)
                let t = T::ONE.copysign(tau) / (tau.abs() + (T::ONE + tau * tau).sqrt());
                let c = T::ONE / (T::ONE + t * t).sqrt();
                let s = t * c;
                // A <- J^T A J, applied to rows and columns p and q.
                for k in 0..4 {
                    let akp = a[k][p];
                    let akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..4 {
                    let apk = a[p][k];
                    let aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                // V <- V J (eigenvectors are the columns of V; stored here as v[k][col]).
                for row in v.iter_mut() {
                    let vkp = row[p];
                    let vkq = row[q];
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    let values = [a[0][0], a[1][1], a[2][2], a[3][3]];
    let mut vectors = [[T::ZERO; 4]; 4];
    for (k, vec) in vectors.iter_mut().enumerate() {
        for (i, x) in vec.iter_mut().enumerate() {
            *x = v[i][k];
        }
    }
    (values, vectors)
}

/// The unit eigenvector of the largest eigenvalue of the symmetric matrix `a`, with that
/// eigenvalue.
pub(crate) fn top_eigenvector4<T: Real>(a: [[T; 4]; 4]) -> ([T; 4], T) {
    let (values, vectors) = sym_eigen4(a);
    let mut best = 0;
    for k in 1..4 {
        if values[k] > values[best] {
            best = k;
        }
    }
    (vectors[best], values[best])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagonalises_a_known_matrix() {
        // Check A v = lambda v and unit length for every returned pair, and the trace.
        let a = [
            [2.0, 1.0, 0.5, 0.0],
            [1.0, 3.0, 0.0, -1.0],
            [0.5, 0.0, -1.0, 2.0],
            [0.0, -1.0, 2.0, 0.25f64],
        ];
        let (vals, vecs) = sym_eigen4(a);
        for k in 0..4 {
            for i in 0..4 {
                let av: f64 = (0..4).map(|j| a[i][j] * vecs[k][j]).sum();
                assert!(
                    (av - vals[k] * vecs[k][i]).abs() < 1e-14,
                    "pair {k} row {i}"
                );
            }
            let n: f64 = vecs[k].iter().map(|x| x * x).sum();
            assert!((n - 1.0).abs() < 1e-15);
        }
        let trace: f64 = vals.iter().sum();
        assert!((trace - 4.25).abs() < 1e-14);
    }

    #[test]
    fn terminates_on_nan() {
        let (vals, _) = sym_eigen4([[f64::NAN; 4]; 4]);
        assert!(vals[0].is_nan());
    }
}
