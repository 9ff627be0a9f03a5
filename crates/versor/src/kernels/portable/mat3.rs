//! The 3x3 matrix kernels, on matrices given as their columns (`m[j][i]` is row `i`,
//! column `j`).

use crate::kernels::equilibrate::{det_guard, det_is_usable, slow_inverse};
use crate::kernels::float::Float;

/// The product `a b`: column `j` is `(a_0 b_j0 + a_1 b_j1) + a_2 b_j2` (`a_k` column `k` of
/// `a`), summed left to right as in `Mat3::mul_vec3`.
#[inline(always)]
pub(crate) fn mat3_mul<F: Float>(a: [[F; 3]; 3], b: [[F; 3]; 3]) -> [[F; 3]; 3] {
    let col = |v: [F; 3]| [0, 1, 2].map(|i| a[0][i] * v[0] + a[1][i] * v[1] + a[2][i] * v[2]);
    [col(b[0]), col(b[1]), col(b[2])]
}

/// The inverse (see `Mat3::inverse`): [`mat3_inverse_direct`], and where its quick test
/// refuses, [`mat3_inverse_fallback`].
#[inline(always)]
pub(crate) fn mat3_inverse<F: Float>(m: [[F; 3]; 3]) -> Result<[[F; 3]; 3], crate::Error> {
    match mat3_inverse_direct(m) {
        Some(inv) => Ok(inv),
        None => mat3_inverse_fallback(m),
    }
}

/// The inverse `adj(M) / det(M)` with the quick finiteness test, or `None`.
///
/// `Some` only when the quick test finds every element finite and `det` usable (not zero,
/// subnormal, or so large that `1 / det` is: see [`det_guard`]); `None` otherwise, also when
/// the quick test fails on finite elements (its sum overflowing), which
/// [`mat3_inverse_exact`] then settles off the fast path.
#[inline(always)]
pub(crate) fn mat3_inverse_direct<F: Float>(m: [[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    let (det, s, [u, v, w]) = adjugate_over_det(m);
    // The quick test is the sum of the elements: finite when every element is (unless the sum
    // overflows), never finite when one is not (an infinity or NaN propagates). It is grouped
    // as the elements lie in memory, four (f32) or two (f64) to a register. The determinant's
    // guard term joins the sum, so one test also refuses an unusable determinant.
    let (p0, p1, p2, p3) = (u[0] + v[1], u[1] + v[2], u[2] + w[0], v[0] + w[1]);
    let guard = det_guard(det, s);
    (((((p0 + p2) + (p1 + p3)) + w[2]) + guard).is_finite()).then_some([u, v, w])
}

/// [`mat3_inverse_direct`] with the exact test: `Some` whenever `det` is usable
/// ([`det_is_usable`]) and every element of the result is finite.
#[inline]
pub(crate) fn mat3_inverse_exact<F: Float>(m: [[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    let (det, _, inv) = adjugate_over_det(m);
    (det_is_usable(det) && inv.iter().flatten().all(|x| x.is_finite())).then_some(inv)
}

/// The inverse where the direct kernel's quick test refused, off the fast path: non-finite
/// input, a false alarm (settled by [`mat3_inverse_exact`]), a determinant out of range (the
/// badly scaled matrices, by column equilibration) or a singular matrix; see
/// [`slow_inverse`].
#[inline]
pub(crate) fn mat3_inverse_fallback<F: Float>(m: [[F; 3]; 3]) -> Result<[[F; 3]; 3], crate::Error> {
    slow_inverse(m, mat3_inverse_exact, mat3_inverse_exact::<f64>)
}

/// `u x v = (u_y v_z - u_z v_y, u_z v_x - u_x v_z, u_x v_y - u_y v_x)`.
#[inline(always)]
fn cross<F: Float>(u: [F; 3], v: [F; 3]) -> [F; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// `(det, 1 / det, adj(M) / det)`, the result as columns.
///
/// With columns `a, b, c`: rows `r0 = b x c`, `r1 = c x a`, `r2 = a x b` of the adjugate,
/// `det = (a_x r0_x + a_y r0_y) + a_z r0_z`, `s = 1 / det`, and element `(i, j)` of the
/// result `r_i[j] * s`.
#[inline(always)]
fn adjugate_over_det<F: Float>(m: [[F; 3]; 3]) -> (F, F, [[F; 3]; 3]) {
    let [a, b, c] = m;
    let r0 = cross(b, c);
    let r1 = cross(c, a);
    let r2 = cross(a, b);
    let det = a[0] * r0[0] + a[1] * r0[1] + a[2] * r0[2];
    let s = F::ONE / det;
    // The adjugate's rows scaled, written straight into columns of the result.
    (
        det,
        s,
        [
            [r0[0] * s, r1[0] * s, r2[0] * s],
            [r0[1] * s, r1[1] * s, r2[1] * s],
            [r0[2] * s, r1[2] * s, r2[2] * s],
        ],
    )
}
