//! The 4x4 matrix kernels: in `f32` lanes the transpose, products, determinant and inverse,
//! in `f64` lanes the inverse.

use safe_arch::{
    add_m128, add_m128_s, add_m128d, add_m128d_s, bitxor_m128, bitxor_m128d, cmp_eq_mask_m128,
    cmp_eq_mask_m128d, get_f32_from_m128_s, get_f64_from_m128d_s, load_unaligned_m128, m128, m128d,
    move_high_low_m128, move_low_high_m128, move_mask_m128, move_mask_m128d, mul_m128, mul_m128d,
    set_splat_m128, set_splat_m128d, store_unaligned_m128, sub_m128, sub_m128_s, sub_m128d,
    sub_m128d_s, unpack_high_m128, unpack_high_m128d, unpack_low_m128, unpack_low_m128d,
    zeroed_m128, zeroed_m128d,
};

use super::signs;
use crate::kernels::equilibrate::det_guard;
use crate::kernels::portable::mat4::mat4_inverse_fallback;

/// Loads the four columns of a matrix.
#[inline(always)]
fn load4(m: [[f32; 4]; 4]) -> [m128; 4] {
    let [a, b, c, d] = m;
    [
        m128::from_array(a),
        m128::from_array(b),
        m128::from_array(c),
        m128::from_array(d),
    ]
}

/// Stores four columns.
#[inline(always)]
fn store4(c: [m128; 4]) -> [[f32; 4]; 4] {
    let [a, b, c, d] = c;
    [a.to_array(), b.to_array(), c.to_array(), d.to_array()]
}

/// The transpose of a 4x4 matrix given as columns, as a transpose of 2x2 blocks: the
/// `movlhps`/`movhlps` pairs gather the top and bottom halves of two columns, and a `shufps`
/// taking the even (odd) lanes of two of those makes a row. Eight shuffles; exact.
#[inline(always)]
pub(crate) fn mat4_transpose(m: &[[f32; 4]; 4], out: &mut [[f32; 4]; 4]) {
    let [c0, c1, c2, c3] = m.each_ref().map(load_unaligned_m128);
    let top01 = move_low_high_m128(c0, c1); // c0x c0y c1x c1y
    let bot01 = move_high_low_m128(c1, c0); // c0z c0w c1z c1w
    let top23 = move_low_high_m128(c2, c3);
    let bot23 = move_high_low_m128(c3, c2);
    let [r0, r1, r2, r3] = out;
    store_unaligned_m128(r0, shuf!(top01, top23, [0, 2, 0, 2]));
    store_unaligned_m128(r1, shuf!(top01, top23, [1, 3, 1, 3]));
    store_unaligned_m128(r2, shuf!(bot01, bot23, [0, 2, 0, 2]));
    store_unaligned_m128(r3, shuf!(bot01, bot23, [1, 3, 1, 3]));
}

/// `M v = c0 v_x + c1 v_y + c2 v_z + c3 v_w`, summed left to right like the portable code:
/// bit-identical to it.
#[inline(always)]
fn mul_vec4(c: &[m128; 4], v: m128) -> m128 {
    let t0 = mul_m128(c[0], shuf!(v, v, [0, 0, 0, 0]));
    let t1 = mul_m128(c[1], shuf!(v, v, [1, 1, 1, 1]));
    let t2 = mul_m128(c[2], shuf!(v, v, [2, 2, 2, 2]));
    let t3 = mul_m128(c[3], shuf!(v, v, [3, 3, 3, 3]));
    add_m128(add_m128(add_m128(t0, t1), t2), t3)
}

/// Matrix (columns) times vector: see [`mul_vec4`]. Bit-identical to the portable kernel.
#[inline(always)]
pub(crate) fn mat4_mul_vec4(m: [[f32; 4]; 4], v: [f32; 4]) -> [f32; 4] {
    mul_vec4(&load4(m), m128::from_array(v)).to_array()
}

/// The product `a b` of two matrices given as columns: column `j` is `a (b_j)`.
/// Bit-identical to the portable kernel.
#[inline(always)]
pub(crate) fn mat4_mul(a: &[[f32; 4]; 4], b: &[[f32; 4]; 4], out: &mut [[f32; 4]; 4]) {
    let a = a.each_ref().map(load_unaligned_m128);
    for (o, b) in out.iter_mut().zip(b) {
        store_unaligned_m128(o, mul_vec4(&a, load_unaligned_m128(b)));
    }
}

/// The twelve 2x2 minors of the column pairs `(a, b)` (`s`) and `(c, d)` (`k`), packed as
/// `[k0, k1, s0, s1]`, `[k2, k3, s2, s3]`, `[k4, k5, s4, s5]`.
///
/// With rows `(p, q)` in the order `(0,1) (0,2) (0,3) (1,2) (1,3) (2,3)` for minors 0 to 5,
/// `s_n = a_p b_q - a_q b_p` and `k_n = c_p d_q - c_q d_p`, each one `mul`, `mul`, `sub`
/// as in the portable code. Ten shuffles feed all twelve.
#[inline(always)]
fn minors(m: &[m128; 4]) -> [m128; 3] {
    let [a, b, c, d] = *m;
    let ca_12 = shuf!(c, a, [1, 2, 1, 2]);
    let db_12 = shuf!(d, b, [1, 2, 1, 2]);
    let u01 = sub_m128(
        mul_m128(shuf!(c, a, [0, 0, 0, 0]), db_12),
        mul_m128(ca_12, shuf!(d, b, [0, 0, 0, 0])),
    );
    let u23 = sub_m128(
        mul_m128(shuf!(c, a, [0, 1, 0, 1]), shuf!(d, b, [3, 2, 3, 2])),
        mul_m128(shuf!(c, a, [3, 2, 3, 2]), shuf!(d, b, [0, 1, 0, 1])),
    );
    let u45 = sub_m128(
        mul_m128(ca_12, shuf!(d, b, [3, 3, 3, 3])),
        mul_m128(shuf!(c, a, [3, 3, 3, 3]), db_12),
    );
    [u01, u23, u45]
}

/// The determinant from the packed minors, in lane 0:
/// `((s0 k5 + s5 k0) - (s1 k4 + s4 k1)) + (s2 k3 + s3 k2)`, the portable kernel's order.
#[inline(always)]
fn det_from_minors(u: &[m128; 3]) -> m128 {
    let [u01, u23, u45] = *u;
    let sk = mul_m128(shuf!(u01, u23, [2, 3, 2, 3]), shuf!(u45, u23, [1, 0, 1, 0]));
    let ks = mul_m128(shuf!(u45, u23, [3, 2, 3, 2]), shuf!(u01, u23, [0, 1, 0, 1]));
    let v = add_m128(sk, ks); // [s0k5 + s5k0, s1k4 + s4k1, s2k3 + s3k2, _]
    add_m128_s(
        sub_m128_s(v, shuf!(v, v, [1, 1, 1, 1])),
        move_high_low_m128(v, v),
    )
}

/// The determinant of a 4x4 matrix given as columns, by the Laplace expansion along the first
/// two columns (complementary 2x2 minors; see `Mat4::determinant`). Bit-identical to the
/// portable kernel.
#[inline(always)]
pub(crate) fn mat4_determinant(m: [[f32; 4]; 4]) -> f32 {
    get_f32_from_m128_s(det_from_minors(&minors(&load4(m))))
}

/// The direct inverse with its quick test, on a matrix given as columns: [`direct_inverse`].
#[cfg(test)]
#[inline(always)]
pub(crate) fn mat4_inverse_direct(m: [[f32; 4]; 4]) -> Option<[[f32; 4]; 4]> {
    direct_inverse(load4(m))
}

/// The inverse (see `Mat4::inverse`) in `f32`: [`direct_inverse`], and where its quick test
/// refuses, the portable fallback, with the columns passed as the loaded registers to a cold
/// function (as in `mat3_inverse`).
#[inline(always)]
pub(crate) fn mat4_inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
    let cols = load4(m);
    match direct_inverse(cols) {
        Some(inv) => Ok(inv),
        None => fallback_from_columns(cols[0], cols[1], cols[2], cols[3]),
    }
}

/// The fallback of [`mat4_inverse`]: [`mat4_inverse_fallback`] on the columns.
#[cold]
#[inline(never)]
fn fallback_from_columns(
    a: m128,
    b: m128,
    c: m128,
    d: m128,
) -> Result<[[f32; 4]; 4], crate::Error> {
    mat4_inverse_fallback([a.to_array(), b.to_array(), c.to_array(), d.to_array()])
}

/// The inverse `adj(M) / det(M)` of a 4x4 matrix given as columns, or `None` if the
/// quick test ([`all_finite`], with the determinant's guard) fails;
/// when `Some`, bit-identical to the portable kernel.
///
/// Column `j` of the adjugate holds, in lanes `0..4`, elements `j` of rows 0 to 3 of the
/// portable kernel's adjugate. With `X = [b_x, a_x, d_x, c_x]` (and `Y`, `Z`, `W` likewise, a
/// transpose of `(b, a, d, c)`) and `M_n = [k_n, k_n, s_n, s_n]`, the columns are
///
/// ```text
/// adj_0 = (Y M5 - Z M4) + W M3      scaled by [ r, -r,  r, -r]
/// adj_1 = (X M5 - Z M2) + W M1      scaled by [-r,  r, -r,  r]
/// adj_2 = (X M4 - Y M2) + W M0      scaled by [ r, -r,  r, -r]
/// adj_3 = (X M3 - Y M1) + Z M0      scaled by [-r,  r, -r,  r]
/// ```
///
/// with `r = 1 / det`, each lane the portable kernel's operations in its order (the alternating
/// signs of the cofactors are carried by `-r`): bit-identical to it. The finiteness test is
/// [`all_finite`].
#[inline(always)]
fn direct_inverse(cols: [m128; 4]) -> Option<[[f32; 4]; 4]> {
    let [a, b, c, d] = cols;
    let u = minors(&cols);
    let det = get_f32_from_m128_s(det_from_minors(&u));
    let [u01, u23, u45] = u;
    let m0 = shuf!(u01, u01, [0, 0, 2, 2]);
    let m1 = shuf!(u01, u01, [1, 1, 3, 3]);
    let m2 = shuf!(u23, u23, [0, 0, 2, 2]);
    let m3 = shuf!(u23, u23, [1, 1, 3, 3]);
    let m4 = shuf!(u45, u45, [0, 0, 2, 2]);
    let m5 = shuf!(u45, u45, [1, 1, 3, 3]);
    let lo_ba = unpack_low_m128(b, a); // bx ax by ay
    let lo_dc = unpack_low_m128(d, c); // dx cx dy cy
    let hi_ba = unpack_high_m128(b, a); // bz az bw aw
    let hi_dc = unpack_high_m128(d, c); // dz cz dw cw
    let x = move_low_high_m128(lo_ba, lo_dc);
    let y = move_high_low_m128(lo_dc, lo_ba);
    let z = move_low_high_m128(hi_ba, hi_dc);
    let w = move_high_low_m128(hi_dc, hi_ba);
    let inv_det = 1.0 / det;
    let r = set_splat_m128(inv_det);
    let r_even = bitxor_m128(r, signs(false, true, false, true));
    let r_odd = bitxor_m128(r, signs(true, false, true, false));
    let term = |p: m128, mp: m128, q: m128, mq: m128, t: m128, mt: m128, s: m128| {
        mul_m128(
            add_m128(sub_m128(mul_m128(p, mp), mul_m128(q, mq)), mul_m128(t, mt)),
            s,
        )
    };
    let inv = [
        term(y, m5, z, m4, w, m3, r_even),
        term(x, m5, z, m2, w, m1, r_odd),
        term(x, m4, y, m2, w, m0, r_even),
        term(x, m3, y, m1, z, m0, r_odd),
    ];
    if all_finite(&inv, det_guard(det, inv_det)) {
        Some(store4(inv))
    } else {
        None
    }
}

/// The quick test of four vectors and a scalar `g` (the determinant's guard, [`det_guard`]):
/// the lanewise sum `t = ((c0 + c1) + (c2 + c3)) + g` is finite in every lane when every
/// element and `g` are (unless a sum overflows: a false alarm, which the caller's slow path
/// settles with the portable kernel's exact test), and never in a lane holding an infinity or
/// NaN; `t - t` is then `0` in a finite lane and NaN otherwise.
#[inline(always)]
fn all_finite(c: &[m128; 4], g: f32) -> bool {
    let t = add_m128(add_m128(c[0], c[1]), add_m128(c[2], c[3]));
    let t = add_m128(t, set_splat_m128(g));
    move_mask_m128(cmp_eq_mask_m128(sub_m128(t, t), zeroed_m128())) == 0b1111
}

/// The inverse (see `Mat4::inverse`) in `f64`: [`mat4_inverse_direct_f64`], and where its
/// quick test refuses, the portable fallback.
#[inline(always)]
pub(crate) fn mat4_inverse_f64(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
    match mat4_inverse_direct_f64(m) {
        Some(inv) => Ok(inv),
        None => mat4_inverse_fallback(m),
    }
}

/// A column of `f64` as two registers: `(x, y)` and `(z, w)`.
type Col2 = (m128d, m128d);

/// Loads a column of `f64`.
#[inline(always)]
fn load_col(c: [f64; 4]) -> Col2 {
    (
        m128d::from_array([c[0], c[1]]),
        m128d::from_array([c[2], c[3]]),
    )
}

/// Element `p` of two columns side by side, `[(u_p, v_p); 4]`: four `unpck` shuffles.
#[inline(always)]
fn pairs(u: Col2, v: Col2) -> [m128d; 4] {
    [
        unpack_low_m128d(u.0, v.0),
        unpack_high_m128d(u.0, v.0),
        unpack_low_m128d(u.1, v.1),
        unpack_high_m128d(u.1, v.1),
    ]
}

/// The 2x2 minors of an `f64` matrix, paired `(k_n, s_n)` for `n = 0..6` (rows
/// `(0,1) (0,2) (0,3) (1,2) (1,3) (2,3)`; `s` of columns 0 and 1, `k` of columns 2 and 3): with
/// `ca_p = (c_p, a_p)` and `db_p = (d_p, b_p)`, the pair is `ca_p db_q - ca_q db_p`, the portable
/// kernel's `u_p v_q - u_q v_p` in each lane.
#[inline(always)]
fn minor_pairs(a: Col2, b: Col2, c: Col2, d: Col2) -> [m128d; 6] {
    let (ca, db) = (pairs(c, a), pairs(d, b));
    let minor = |p: usize, q: usize| sub_m128d(mul_m128d(ca[p], db[q]), mul_m128d(ca[q], db[p]));
    [
        minor(0, 1),
        minor(0, 2),
        minor(0, 3),
        minor(1, 2),
        minor(1, 3),
        minor(2, 3),
    ]
}

/// `((s0 k5 + s5 k0) - (s1 k4 + s4 k1)) + (s2 k3 + s3 k2)` from the paired minors, in lane 0:
/// the portable kernel's operations (products and sums of two terms commute exactly).
#[inline(always)]
fn det_from_minor_pairs(ks: &[m128d; 6]) -> m128d {
    let s01 = unpack_high_m128d(ks[0], ks[1]);
    let k54 = unpack_low_m128d(ks[5], ks[4]);
    let s54 = unpack_high_m128d(ks[5], ks[4]);
    let k01 = unpack_low_m128d(ks[0], ks[1]);
    // [s0 k5 + s5 k0, s1 k4 + s4 k1]
    let ab = add_m128d(mul_m128d(s01, k54), mul_m128d(s54, k01));
    // [s2 k3, s3 k2]
    let c = mul_m128d(
        unpack_high_m128d(ks[2], ks[3]),
        unpack_low_m128d(ks[3], ks[2]),
    );
    let c = add_m128d_s(c, unpack_high_m128d(c, c));
    add_m128d_s(sub_m128d_s(ab, unpack_high_m128d(ab, ab)), c)
}

/// The inverse `adj(M) / det(M)` of an `f64` 4x4 matrix given as columns, or `None` if the
/// determinant is not usable or the quick test fails; the `f64` form of [`direct_inverse`].
///
/// Column `j` of the result is `[r0_j, r1_j]` and `[r2_j, r3_j]` (rows of the portable kernel's
/// adjugate): the first from `ba_p = (b_p, a_p)` and `kk_n = (k_n, k_n)`, the second from
/// `dc_p = (d_p, c_p)` and `ss_n = (s_n, s_n)`, with the same three-term formulas as the `f32`
/// kernel and scaled by `(r, -r)` or `(-r, r)`, `r = 1 / det`. Bit-identical to the portable
/// kernel.
#[inline(always)]
pub(crate) fn mat4_inverse_direct_f64(m: [[f64; 4]; 4]) -> Option<[[f64; 4]; 4]> {
    let [a, b, c, d] = m;
    let (a, b, c, d) = (load_col(a), load_col(b), load_col(c), load_col(d));
    let ks = minor_pairs(a, b, c, d);
    let det = get_f64_from_m128d_s(det_from_minor_pairs(&ks));
    let (ba, dc) = (pairs(b, a), pairs(d, c));
    let kk = |n: usize| unpack_low_m128d(ks[n], ks[n]);
    let ss = |n: usize| unpack_high_m128d(ks[n], ks[n]);
    let inv_det = 1.0 / det;
    let r = set_splat_m128d(inv_det);
    let r_even = bitxor_m128d(r, m128d::from_array([0.0, -0.0]));
    let r_odd = bitxor_m128d(r, m128d::from_array([-0.0, 0.0]));
    // ((e[p] m[u] - e[q] m[v]) + e[t] m[w]) * sign
    let term =
        |e: &[m128d; 4], m: &dyn Fn(usize) -> m128d, [p, u, q, v, t, w]: [usize; 6], sign| {
            let x = sub_m128d(mul_m128d(e[p], m(u)), mul_m128d(e[q], m(v)));
            mul_m128d(add_m128d(x, mul_m128d(e[t], m(w))), sign)
        };
    const FORMULAS: [[usize; 6]; 4] = [
        [1, 5, 2, 4, 3, 3],
        [0, 5, 2, 2, 3, 1],
        [0, 4, 1, 2, 3, 0],
        [0, 3, 1, 1, 2, 0],
    ];
    let sign = [r_even, r_odd, r_even, r_odd];
    let col = |j: usize| {
        (
            term(&ba, &kk, FORMULAS[j], sign[j]),
            term(&dc, &ss, FORMULAS[j], sign[j]),
        )
    };
    let cols = [col(0), col(1), col(2), col(3)];
    let v = [
        cols[0].0, cols[0].1, cols[1].0, cols[1].1, cols[2].0, cols[2].1, cols[3].0, cols[3].1,
    ];
    // The quick test (see `all_finite`), with the determinant's guard.
    let t = add_m128d(
        add_m128d(add_m128d(v[0], v[1]), add_m128d(v[2], v[3])),
        add_m128d(add_m128d(v[4], v[5]), add_m128d(v[6], v[7])),
    );
    let t = add_m128d(t, set_splat_m128d(det_guard(det, inv_det)));
    if move_mask_m128d(cmp_eq_mask_m128d(sub_m128d(t, t), zeroed_m128d())) == 0b11 {
        let out = |(lo, hi): Col2| {
            let (lo, hi) = (lo.to_array(), hi.to_array());
            [lo[0], lo[1], hi[0], hi[1]]
        };
        Some([out(cols[0]), out(cols[1]), out(cols[2]), out(cols[3])])
    } else {
        None
    }
}
