//! The 3x3 matrix kernels: in `f32` lanes the product and the inverse, in `f64` lanes the
//! inverse.

use safe_arch::{
    add_m128, add_m128d, add_m128d_s, cmp_eq_mask_m128, cmp_eq_mask_m128d, get_f32_from_m128_s,
    get_f64_from_m128d_s, m128, m128d, move_mask_m128, move_mask_m128d, mul_m128, mul_m128d,
    set_splat_m128, set_splat_m128d, sub_m128, sub_m128d, sub_m128d_s, unpack_high_m128,
    unpack_high_m128d, unpack_low_m128, unpack_low_m128d,
};

use crate::kernels::equilibrate::{det_bits_usable_f32, det_bits_usable_f64};
use crate::kernels::portable::mat3::mat3_inverse_fallback;

/// The product `a b` of two 3x3 `f32` matrices given as columns; the SSE2 form of the
/// portable `mat3_mul`, bit-identical to it.
///
/// The columns of `a` are loaded by [`load3`] (lane 3 holds a neighbouring element, and its
/// products are discarded); column `j` of the result is
///
/// ```text
/// c_j = (a_0 [b_j0; 4] + a_1 [b_j1; 4]) + a_2 [b_j2; 4]
/// ```
///
/// summed in that order, each lane the portable kernel's operations (a product of two numbers
/// commutes exactly). The columns are then packed into the result's memory order,
/// `[c0_x, c0_y, c0_z, c1_x]`, `[c1_y, c1_z, c2_x, c2_y]` and `c2_z` (four shuffles), for two
/// 16-byte stores and one 4-byte store. (The compiler vectorises the portable kernel in that
/// memory order instead, gathering the elements of `a` and `b` for each group of four
/// results, with more shuffles.)
#[inline(always)]
pub(crate) fn mat3_mul(a: [[f32; 3]; 3], b: [[f32; 3]; 3]) -> [[f32; 3]; 3] {
    let [a0, a1, a2] = load3(a);
    let col = |v: [f32; 3]| {
        let t0 = mul_m128(a0, set_splat_m128(v[0]));
        let t1 = mul_m128(a1, set_splat_m128(v[1]));
        let t2 = mul_m128(a2, set_splat_m128(v[2]));
        add_m128(add_m128(t0, t1), t2)
    };
    let (c0, c1, c2) = (col(b[0]), col(b[1]), col(b[2]));
    let t = shuf!(c0, c1, [2, 2, 0, 0]); // [c0_z, c0_z, c1_x, c1_x]
    let k0 = shuf!(c0, t, [0, 1, 0, 2]).to_array();
    let k1 = shuf!(c1, c2, [1, 2, 0, 1]).to_array();
    let k2 = c2.to_array();
    [
        [k0[0], k0[1], k0[2]],
        [k0[3], k1[0], k1[1]],
        [k1[2], k1[3], k2[2]],
    ]
}

/// The direct inverse with its quick test, on a matrix given as columns: [`direct_inverse`]
/// on the columns loaded by [`load3`].
#[cfg(test)]
#[inline(always)]
pub(crate) fn mat3_inverse_direct(m: [[f32; 3]; 3]) -> Option<[[f32; 3]; 3]> {
    let [a, b, c] = load3(m);
    direct_inverse(a, b, c)
}

/// The inverse (see `Mat3::inverse`) in `f32`: [`direct_inverse`] on the loaded columns, and
/// where its quick test refuses, the portable fallback with the columns as loaded. They are
/// passed as registers to a cold function, which spills them only on that path (an array
/// argument would make the fast path store the matrix on every call).
#[inline(always)]
pub(crate) fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
    let [a, b, c] = load3(m);
    match direct_inverse(a, b, c) {
        Some(inv) => Ok(inv),
        None => fallback_from_columns(a, b, c),
    }
}

/// The fallback of [`mat3_inverse`]: the columns back from the loaded registers (see
/// [`load3`]), then [`mat3_inverse_fallback`].
#[cold]
#[inline(never)]
fn fallback_from_columns(a: m128, b: m128, c: m128) -> Result<[[f32; 3]; 3], crate::Error> {
    let (a, b, c) = (a.to_array(), b.to_array(), c.to_array());
    mat3_inverse_fallback([[a[0], a[1], a[2]], [b[0], b[1], b[2]], [c[0], c[1], c[2]]])
}

/// The columns of a 3x3 `f32` matrix in lanes 0 to 2 of three registers, with whole 16-byte
/// loads: the fourth lane holds a neighbouring element (`b_x`, `c_x`, `b_z`).
#[inline(always)]
fn load3(m: [[f32; 3]; 3]) -> [m128; 3] {
    let a = m128::from_array([m[0][0], m[0][1], m[0][2], m[1][0]]);
    let b = m128::from_array([m[1][0], m[1][1], m[1][2], m[2][0]]);
    let c = m128::from_array([m[1][2], m[2][0], m[2][1], m[2][2]]);
    [a, b, shuf!(c, c, [1, 2, 3, 0])]
}

/// The 3x3 inverse of an `f32` matrix given as its columns loaded by [`load3`], or `None` if
/// the quick test fails; the SSE2 form of the portable `mat3_inverse_direct`, bit-identical
/// to it when `Some`.
///
/// The fourth lane of each column holds a neighbouring element and is ignored (the shuffles
/// keep it in lane 3). The adjugate's rows are cross products, each computed rotated:
/// `e = u v_yzx - u_yzx v` is `u x v` in the order `[z, x, y]`, with the portable code's
/// operations in each lane (three shuffles for all three rows, the rotation being absorbed by
/// the rearrangement below). `det = (a_x r0_x + a_y r0_y) + a_z r0_z` as in the portable code,
/// from `a_zxy e0`, in every lane. Little follows the division: the adjugate is rearranged
/// before it into the result's memory order, `k0 = [r0_x, r1_x, r2_x, r0_y]`,
/// `k1 = [r1_y, r2_y, r0_z, r1_z]`, `k2 = [r2_z; 4]`, so the division is followed only by the
/// three products with `s = 1 / det`, the finiteness test and the stores.
///
/// The quick test, in two parts. Before the division, `det` must be usable
/// ([`det_bits_usable_f32`], exactly `det_is_usable`, with integer instructions on its bits,
/// which leave the vector units to the kernel). After it,
/// `(k0 s + k1 s) + k2 s` must be finite in every lane (see [`all_finite_lanes`]): each of
/// the nine elements is in some lane, so a non-finite one makes that lane non-finite. An
/// overflowing sum of finite elements is a false alarm, which the caller's fallback settles
/// with the exact test.
#[inline(always)]
fn direct_inverse(a: m128, b: m128, c: m128) -> Option<[[f32; 3]; 3]> {
    let yzx = |v: m128| shuf!(v, v, [1, 2, 0, 3]);
    let (a1, b1, c1) = (yzx(a), yzx(b), yzx(c));
    // `e = u v_yzx - u_yzx v` holds `u x v` rotated: `[z, x, y]`.
    let e0 = sub_m128(mul_m128(b, c1), mul_m128(b1, c));
    let e1 = sub_m128(mul_m128(c, a1), mul_m128(c1, a));
    let e2 = sub_m128(mul_m128(a, b1), mul_m128(a1, b));
    // `[a_z r0_z, a_x r0_x, a_y r0_y]`
    let p = mul_m128(shuf!(a, a, [2, 0, 1, 3]), e0);
    let det = add_m128(
        add_m128(shuf!(p, p, [1, 1, 1, 1]), shuf!(p, p, [2, 2, 2, 2])),
        shuf!(p, p, [0, 0, 0, 0]),
    );
    // The adjugate in the result's memory order (see above).
    let lo = unpack_low_m128(e0, e1); // [r0_z, r1_z, r0_x, r1_x]
    let hi = unpack_high_m128(e0, e1); // [r0_y, r1_y, .., ..]
    let k0 = shuf!(lo, shuf!(e2, hi, [1, 1, 0, 0]), [2, 3, 0, 2]);
    let k1 = shuf!(shuf!(hi, e2, [1, 1, 2, 2]), lo, [0, 2, 0, 1]);
    let k2 = shuf!(e2, e2, [0, 0, 0, 0]);
    if !det_bits_usable_f32(get_f32_from_m128_s(det)) {
        return None;
    }
    let s = safe_arch::div_m128(set_splat_m128(1.0), det);
    let (k0, k1, k2) = (mul_m128(k0, s), mul_m128(k1, s), mul_m128(k2, s));
    if all_finite_lanes(add_m128(add_m128(k0, k1), k2)) {
        let (k0, k1, k2) = (k0.to_array(), k1.to_array(), k2.to_array());
        Some([
            [k0[0], k0[1], k0[2]],
            [k0[3], k1[0], k1[1]],
            [k1[2], k1[3], k2[0]],
        ])
    } else {
        None
    }
}

/// Whether every lane of `t` is finite: its exponent bits (`t & inf`) are not all ones. A bit
/// mask and a comparison, so the test adds little latency after the last sum.
#[inline(always)]
fn all_finite_lanes(t: m128) -> bool {
    let inf = set_splat_m128(f32::INFINITY);
    move_mask_m128(cmp_eq_mask_m128(safe_arch::bitand_m128(t, inf), inf)) == 0
}

/// The inverse (see `Mat3::inverse`) in `f64`: [`mat3_inverse_direct_f64`], and where its
/// quick test refuses, the portable fallback, with the matrix passed as four pairs and one
/// element (as it lies in memory, the loads the kernel makes anyway) to a cold function. (An
/// array argument would make the fast path store the whole matrix on every call; nine scalar
/// arguments keep too many registers alive.)
#[inline(always)]
pub(crate) fn mat3_inverse_f64(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
    let pair = |x: f64, y: f64| m128d::from_array([x, y]);
    let l = [
        pair(m[0][0], m[0][1]),
        pair(m[0][2], m[1][0]),
        pair(m[1][2], m[2][0]),
        pair(m[2][1], m[2][2]),
    ];
    match mat3_inverse_direct_f64(m) {
        Some(inv) => Ok(inv),
        None => fallback_from_pairs(l, m[1][1]),
    }
}

/// The fallback of [`mat3_inverse_f64`]: the matrix back from its registers, then
/// [`mat3_inverse_fallback`].
#[cold]
#[inline(never)]
fn fallback_from_pairs(l: [m128d; 4], b_y: f64) -> Result<[[f64; 3]; 3], crate::Error> {
    let [p, q, r, t] = [
        l[0].to_array(),
        l[1].to_array(),
        l[2].to_array(),
        l[3].to_array(),
    ];
    mat3_inverse_fallback([[p[0], p[1], q[0]], [q[1], b_y, r[0]], [r[1], t[0], t[1]]])
}

/// The 3x3 inverse of an `f64` matrix given as columns, or `None` if the quick test fails;
/// the SSE2 form of the portable `mat3_inverse_direct`, bit-identical to it when `Some`.
///
/// With the elements numbered as they lie in memory (`e0 = a_x`, ..., `e8 = c_z`) and
/// `L_i = [e_i, e_(i+1)]` (one unaligned load each), three pairs of adjugate elements need no
/// shuffle: `L3 L7 - L4 L6 = [r0_z, r0_x]`, `L6 L1 - L7 L0 = [r1_z, r1_x]` and
/// `L0 L4 - L1 L3 = [r2_z, r2_x]` (rows `r0 = b x c`, `r1 = c x a`, `r2 = a x b`, each lane
/// the portable cross product's operations); the `y` elements are computed in lane 0 alone, and
/// `det = (a_x r0_x + a_y r0_y) + a_z r0_z` too, then copied to both lanes. As in the `f32`
/// kernel ([`direct_inverse`]) the adjugate is arranged before the division in the
/// result's memory order, `[r0_x, r1_x]`, `[r2_x, r0_y]`, `[r1_y, r2_y]`, `[r0_z, r1_z]`,
/// `[r2_z, r2_x]` (four shuffles), so that only the products with `s = 1 / det`, the
/// finiteness test and the stores follow the division. The quick test as in the `f32`
/// kernel: `det` usable ([`det_bits_usable_f64`], on the bits, before the division), then the lanewise sum of the five products finite in
/// both lanes (each element is in one).
#[inline(always)]
pub(crate) fn mat3_inverse_direct_f64(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    use safe_arch::{mul_m128d_s as mul_s, shuffle_abi_f64_all_m128d as shuf_pd};
    let e = |i: usize| m[i / 3][i % 3];
    let l = |i: usize| m128d::from_array([e(i), e(i + 1)]);
    let (l0, l1, l2, l3, l4, l5, l6, l7) = (l(0), l(1), l(2), l(3), l(4), l(5), l(6), l(7));
    let e8 = m128d::from_array([e(8), 0.0]);
    let minor =
        |p: m128d, q: m128d, u: m128d, v: m128d| sub_m128d(mul_m128d(p, q), mul_m128d(u, v));
    let minor_s = |p: m128d, q: m128d, u: m128d, v: m128d| sub_m128d_s(mul_s(p, q), mul_s(u, v));
    let n0 = minor(l3, l7, l4, l6); // [r0_z, r0_x]
    let n1 = minor(l6, l1, l7, l0); // [r1_z, r1_x]
    let n2 = minor(l0, l4, l1, l3); // [r2_z, r2_x]
    let y0 = minor_s(l5, l6, l3, e8); // r0_y = b_z c_x - b_x c_z
    let y1 = minor_s(e8, l0, l6, l2); // r1_y = c_z a_x - c_x a_z
    let y2 = minor_s(l2, l3, l0, l5); // r2_y = a_z b_x - a_x b_z
    let det = add_m128d_s(
        add_m128d_s(mul_s(l0, unpack_high_m128d(n0, n0)), mul_s(l1, y0)),
        mul_s(l2, n0),
    );
    if !det_bits_usable_f64(get_f64_from_m128d_s(det)) {
        return None;
    }
    let det = unpack_low_m128d(det, det);
    let k = [
        unpack_high_m128d(n0, n1),
        shuf_pd::<0b01>(n2, y0),
        unpack_low_m128d(y1, y2),
        unpack_low_m128d(n0, n1),
        n2,
    ];
    let s = safe_arch::div_m128d(set_splat_m128d(1.0), det);
    let k = [
        mul_m128d(k[0], s),
        mul_m128d(k[1], s),
        mul_m128d(k[2], s),
        mul_m128d(k[3], s),
        mul_m128d(k[4], s),
    ];
    let t = add_m128d(
        add_m128d(add_m128d(k[0], k[1]), add_m128d(k[2], k[3])),
        k[4],
    );
    let inf = set_splat_m128d(f64::INFINITY);
    if move_mask_m128d(cmp_eq_mask_m128d(safe_arch::bitand_m128d(t, inf), inf)) == 0 {
        let k = [
            k[0].to_array(),
            k[1].to_array(),
            k[2].to_array(),
            k[3].to_array(),
            k[4].to_array(),
        ];
        Some([
            [k[0][0], k[0][1], k[1][0]],
            [k[1][1], k[2][0], k[2][1]],
            [k[3][0], k[3][1], k[4][0]],
        ])
    } else {
        None
    }
}
