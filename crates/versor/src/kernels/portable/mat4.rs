//! The 4x4 matrix kernels, on matrices given as their columns (`m[j][i]` is row `i`,
//! column `j`).

use crate::kernels::equilibrate::{det_is_usable, slow_inverse};
use crate::kernels::float::Float;
use crate::kernels::Cols4;

/// The transpose of `m`, written to `out`.
#[inline(always)]
pub(crate) fn mat4_transpose<F: Float>(m: &Cols4<F>, out: &mut Cols4<F>) {
    let [a, b, c, d] = *m;
    *out = [
        [a[0], b[0], c[0], d[0]],
        [a[1], b[1], c[1], d[1]],
        [a[2], b[2], c[2], d[2]],
        [a[3], b[3], c[3], d[3]],
    ];
}

/// `M v = ((c0 v0 + c1 v1) + c2 v2) + c3 v3`, per element.
#[inline(always)]
pub(crate) fn mat4_mul_vec4<F: Float>(m: Cols4<F>, v: [F; 4]) -> [F; 4] {
    let [a, b, c, d] = m;
    let e = |i: usize| a[i] * v[0] + b[i] * v[1] + c[i] * v[2] + d[i] * v[3];
    [e(0), e(1), e(2), e(3)]
}

/// The product `a b`, written to `out`: column `j` is `a b_j` ([`mat4_mul_vec4`]).
#[inline(always)]
pub(crate) fn mat4_mul<F: Float>(a: &Cols4<F>, b: &Cols4<F>, out: &mut Cols4<F>) {
    let (a, b) = (*a, *b);
    *out = [
        mat4_mul_vec4(a, b[0]),
        mat4_mul_vec4(a, b[1]),
        mat4_mul_vec4(a, b[2]),
        mat4_mul_vec4(a, b[3]),
    ];
}

/// The 2x2 minors of two columns `u, v`, rows `(0,1) (0,2) (0,3) (1,2) (1,3) (2,3)`:
/// `u_p v_q - u_q v_p`.
#[inline(always)]
fn minors<F: Float>(u: [F; 4], v: [F; 4]) -> [F; 6] {
    [
        u[0] * v[1] - u[1] * v[0],
        u[0] * v[2] - u[2] * v[0],
        u[0] * v[3] - u[3] * v[0],
        u[1] * v[2] - u[2] * v[1],
        u[1] * v[3] - u[3] * v[1],
        u[2] * v[3] - u[3] * v[2],
    ]
}

/// `((s0 k5 + s5 k0) - (s1 k4 + s4 k1)) + (s2 k3 + s3 k2)`: the Laplace expansion by
/// complementary minors of the first two columns.
#[inline(always)]
fn det_from_minors<F: Float>(s: &[F; 6], k: &[F; 6]) -> F {
    ((s[0] * k[5] + s[5] * k[0]) - (s[1] * k[4] + s[4] * k[1])) + (s[2] * k[3] + s[3] * k[2])
}

/// The determinant, by the Laplace expansion along the first two columns (see
/// `Mat4::determinant`).
#[inline(always)]
pub(crate) fn mat4_determinant<F: Float>(m: Cols4<F>) -> F {
    let (s, k) = (minors(m[0], m[1]), minors(m[2], m[3]));
    det_from_minors(&s, &k)
}

/// The inverse (see `Mat4::inverse`): [`mat4_inverse_direct`], and where it refuses,
/// [`mat4_inverse_fallback`].
#[inline(always)]
pub(crate) fn mat4_inverse<F: Float>(m: Cols4<F>) -> Result<Cols4<F>, crate::Error> {
    match mat4_inverse_direct(m) {
        Some(inv) => Ok(inv),
        None => mat4_inverse_fallback(m),
    }
}

/// The inverse `adj(M) / det(M)` as columns, or `None` if an element of it is not finite
/// or the determinant is not usable ([`det_is_usable`]).
///
/// Each cofactor is `(e1 m1 - e2 m2) + e3 m3`, an element of `M` times a complementary minor
/// of [`minors`], and each element of the result a cofactor times `1 / det`.
#[inline(always)]
pub(crate) fn mat4_inverse_direct<F: Float>(m: Cols4<F>) -> Option<Cols4<F>> {
    let [a, b, c, d] = m;
    let (s, k) = (minors(a, b), minors(c, d));
    let det = det_from_minors(&s, &k);
    // Rows of the adjugate; row i of adj(M) is orthogonal to every column j != i.
    let rows = [
        [
            b[1] * k[5] - b[2] * k[4] + b[3] * k[3],
            -(b[0] * k[5] - b[2] * k[2] + b[3] * k[1]),
            b[0] * k[4] - b[1] * k[2] + b[3] * k[0],
            -(b[0] * k[3] - b[1] * k[1] + b[2] * k[0]),
        ],
        [
            -(a[1] * k[5] - a[2] * k[4] + a[3] * k[3]),
            a[0] * k[5] - a[2] * k[2] + a[3] * k[1],
            -(a[0] * k[4] - a[1] * k[2] + a[3] * k[0]),
            a[0] * k[3] - a[1] * k[1] + a[2] * k[0],
        ],
        [
            d[1] * s[5] - d[2] * s[4] + d[3] * s[3],
            -(d[0] * s[5] - d[2] * s[2] + d[3] * s[1]),
            d[0] * s[4] - d[1] * s[2] + d[3] * s[0],
            -(d[0] * s[3] - d[1] * s[1] + d[2] * s[0]),
        ],
        [
            -(c[1] * s[5] - c[2] * s[4] + c[3] * s[3]),
            c[0] * s[5] - c[2] * s[2] + c[3] * s[1],
            -(c[0] * s[4] - c[1] * s[2] + c[3] * s[0]),
            c[0] * s[3] - c[1] * s[1] + c[2] * s[0],
        ],
    ];
    let inv_det = F::ONE / det;
    let col = |j: usize| {
        [
            rows[0][j] * inv_det,
            rows[1][j] * inv_det,
            rows[2][j] * inv_det,
            rows[3][j] * inv_det,
        ]
    };
    let inv = [col(0), col(1), col(2), col(3)];
    let [u, v, w, x] = inv;
    let finite =
        |c: [F; 4]| c[0].is_finite() & c[1].is_finite() & c[2].is_finite() & c[3].is_finite();
    (det_is_usable(det) && (finite(u) & finite(v) & finite(w) & finite(x))).then_some(inv)
}

/// The inverse where the direct kernel refused, off the fast path: non-finite input, a
/// determinant out of range (the badly scaled matrices, by column equilibration) or a
/// singular matrix; see [`slow_inverse`].
#[inline]
pub(crate) fn mat4_inverse_fallback<F: Float>(m: Cols4<F>) -> Result<Cols4<F>, crate::Error> {
    slow_inverse(m, mat4_inverse_direct, mat4_inverse_direct::<f64>)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows of a well-conditioned matrix, as printed.
    const SAMPLE: [[f64; 4]; 4] = [
        [2.0, 0.5, -1.0, 3.0],
        [0.0, 1.5, 0.25, -2.0],
        [1.0, -0.5, 3.0, 0.5],
        [0.1, 0.2, -0.3, 1.0],
    ];

    fn widen(m: Cols4<f32>) -> Cols4<f64> {
        m.map(|c| c.map(f64::from))
    }

    /// The kernels in `f32` (on x86_64 the public methods take the SSE2 kernels, whose tests
    /// compare them with these bit for bit): the inverse against the `f64` inverse of the same
    /// rounded matrix, the determinant against its `f64` value, the products and the
    /// transpose exactly against `f64` (products of small integers are exact in both).
    #[test]
    fn f32_kernels_against_f64() {
        let mut c = [[0.0f32; 4]; 4];
        mat4_transpose(&SAMPLE.map(|r| r.map(|e| e as f32)), &mut c);
        let inv = widen(mat4_inverse_direct(c).unwrap());
        let reference = mat4_inverse_direct(widen(c)).unwrap();
        for (x, y) in inv.iter().flatten().zip(reference.iter().flatten()) {
            assert!((x - y).abs() < 32.0 * f32::EPSILON as f64, "{x} vs {y}");
        }
        let d = f64::from(mat4_determinant(c));
        assert!((d - mat4_determinant(widen(c))).abs() < 16.0 * f32::EPSILON as f64);
        let k: Cols4<f32> =
            core::array::from_fn(|j| core::array::from_fn(|i| (i * 4 + j) as f32 - 7.0));
        let (mut p, mut p64) = ([[0.0f32; 4]; 4], [[0.0f64; 4]; 4]);
        mat4_mul(&k, &k, &mut p);
        mat4_mul(&widen(k), &widen(k), &mut p64);
        assert_eq!(widen(p), p64);
        mat4_transpose(&k, &mut p);
        mat4_transpose(&widen(k), &mut p64);
        assert_eq!(widen(p), p64);
        let v = [1.0, -2.0, 3.0, 0.5];
        assert_eq!(
            mat4_mul_vec4(k, v).map(f64::from),
            mat4_mul_vec4(widen(k), v.map(f64::from))
        );
        // The failures: singular, non-finite.
        let mut s = c;
        s[1] = s[0];
        assert_eq!(mat4_inverse_direct(s), None);
        assert_eq!(mat4_determinant(s), 0.0);
        s = c;
        s[2][3] = f32::NAN;
        assert_eq!(mat4_inverse_direct(s), None);
    }
}
