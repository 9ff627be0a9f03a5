//! The kernels of `Quat::slerp` (`interpolation/slerp.rs`) as plain scalar code: the
//! reference that `kernels/sse2/slerp.rs` reproduces bit for bit. Quaternions are
//! `[x, y, z, w]` arrays.

/// `q` converted to `f64` (exact).
#[inline(always)]
pub(crate) fn widen(q: [f32; 4]) -> [f64; 4] {
    q.map(f64::from)
}

/// The squared chords `[|a - b|^2, |a + b|^2]`, each summed pairwise as
/// `(x^2 + y^2) + (z^2 + w^2)`.
#[inline(always)]
pub(crate) fn chord_squares(a: [f64; 4], b: [f64; 4]) -> [f64; 2] {
    let sq = |q: [f64; 4]| (q[0] * q[0] + q[1] * q[1]) + (q[2] * q[2] + q[3] * q[3]);
    let (mut d, mut s) = ([0.0; 4], [0.0; 4]);
    for k in 0..4 {
        d[k] = a[k] - b[k];
        s[k] = a[k] + b[k];
    }
    [sq(d), sq(s)]
}

/// `[if b < a { b } else { a }, if b < a { a } else { b }]`: the smaller and the larger of
/// `a`, `b`, a NaN kept in one of the two.
#[inline(always)]
pub(crate) fn sorted_pair(a: f64, b: f64) -> [f64; 2] {
    if b < a {
        [b, a]
    } else {
        [a, b]
    }
}

/// `-b` if `m2 < d2`, else `b` (not for a NaN).
#[inline(always)]
pub(crate) fn negate_if_less(b: [f64; 4], m2: f64, d2: f64) -> [f64; 4] {
    if m2 < d2 {
        b.map(|c| -c)
    } else {
        b
    }
}

/// `(a inv_s) sa + (b inv_s) sb`, coefficient by coefficient.
#[inline(always)]
pub(crate) fn combine(a: [f64; 4], b: [f64; 4], sa: f64, sb: f64, inv_s: f64) -> [f64; 4] {
    let mut r = [0.0; 4];
    for k in 0..4 {
        r[k] = (a[k] * inv_s) * sa + (b[k] * inv_s) * sb;
    }
    r
}
