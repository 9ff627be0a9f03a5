//! SSE2 kernels: for `f32` the quaternion product, the 4x4 matrix operations and the 3x3
//! product and inverse, for `f64` the 4x4 and 3x3 inverses (two `f64` lanes to a register).
//!
//! Compiled only for `x86_64` with `sse2` (every x86_64 CPU has it, so this is the default
//! target); elsewhere the scalar kernels are used. They are reached through the hidden kernel
//! hooks of the sealed scalar trait (`real.rs`), which `f32` overrides with these functions;
//! the generic code in `quat.rs`, `mat3.rs` and `mat4.rs` calls the hooks and never this
//! module directly.
//!
//! The intrinsics come from [`safe_arch`], whose wrappers are safe functions (the workspace
//! denies `unsafe_code`). A `[f32; 4]` becomes an [`m128`] with `m128::from_array` and back
//! with `to_array`; matrices are arrays of columns, as `Mat4` stores them. The 4x4 transpose
//! and product take the columns by reference instead and move them with `load_unaligned_m128`
//! and `store_unaligned_m128`, one 16-byte access each (arrays by value were split into
//! scalars by LLVM there; see `Mat4::cols_ref`).
//!
//! # Exactness
//!
//! Every kernel performs, in each lane, exactly the IEEE operations of the scalar kernel it
//! replaces, in the same order: a lane computes `((t0 + t1) + t2) + t3` where the scalar code
//! computes `t0 + t1 + t2 + t3`, a subtraction `a - b` is kept as `sub`, and a sign change is an
//! exact flip of the sign bit (`xor` with `-0.0`) or a multiplication by `-r` where the scalar code
//! multiplies `-x` by `r` (`(-x) r = x (-r)` exactly, rounding to nearest being symmetric).
//! So the results are bit-identical to the scalar kernels (NaN payloads aside), which the unit
//! tests below check at random and at edge inputs.

use safe_arch::{
    add_m128, add_m128_s, add_m128d, add_m128d_s, bitxor_m128, bitxor_m128d, cmp_eq_mask_m128,
    cmp_eq_mask_m128d, get_f32_from_m128_s, get_f64_from_m128d_s, load_unaligned_m128, m128, m128d,
    move_high_low_m128, move_low_high_m128, move_mask_m128, move_mask_m128d, mul_m128, mul_m128d,
    set_splat_m128, set_splat_m128d, shuffle_abi_f32_all_m128, store_unaligned_m128, sub_m128,
    sub_m128_s, sub_m128d, sub_m128d_s, unpack_high_m128, unpack_high_m128d, unpack_low_m128,
    unpack_low_m128d, zeroed_m128, zeroed_m128d,
};

use crate::kernels::equilibrate::det_guard;

pub(crate) mod euler;
pub(crate) mod f64x2;
pub(crate) mod slerp;

/// The `shufps` immediate selecting lanes `[a[i0], a[i1], b[i2], b[i3]]` from `(a, b)`.
const fn sel(i0: i32, i1: i32, i2: i32, i3: i32) -> i32 {
    i0 | (i1 << 2) | (i2 << 4) | (i3 << 6)
}

/// `[a[i0], a[i1], b[i2], b[i3]]`: one `shufps`.
macro_rules! shuf {
    ($a:expr, $b:expr, [$i0:literal, $i1:literal, $i2:literal, $i3:literal]) => {
        shuffle_abi_f32_all_m128::<{ sel($i0, $i1, $i2, $i3) }>($a, $b)
    };
}

/// A vector whose lanes are `+0.0` (no change) or `-0.0` (sign flip) for [`bitxor_m128`].
#[inline(always)]
fn signs(s0: bool, s1: bool, s2: bool, s3: bool) -> m128 {
    let f = |s: bool| if s { -0.0 } else { 0.0 };
    m128::from_array([f(s0), f(s1), f(s2), f(s3)])
}

/// The Hamilton product `q p` of quaternions stored `[x, y, z, w]`.
///
/// Lane form of the scalar formula (`r = q p`):
///
/// ```text
/// r = q_w [p_x,  p_y,  p_z,  p_w]
///   + q_x [p_w, -p_z,  p_y, -p_x]
///   + q_y [p_z,  p_w, -p_x, -p_y]
///   + q_z [-p_y, p_x,  p_w, -p_z]
/// ```
///
/// summed left to right, the order of the scalar code: bit-identical to it.
#[inline(always)]
pub(crate) fn quat_mul(q: [f32; 4], p: [f32; 4]) -> [f32; 4] {
    let (q, p) = (m128::from_array(q), m128::from_array(p));
    let t0 = mul_m128(shuf!(q, q, [3, 3, 3, 3]), p);
    let t1 = mul_m128(shuf!(q, q, [0, 0, 0, 0]), shuf!(p, p, [3, 2, 1, 0]));
    let t2 = mul_m128(shuf!(q, q, [1, 1, 1, 1]), shuf!(p, p, [2, 3, 0, 1]));
    let t3 = mul_m128(shuf!(q, q, [2, 2, 2, 2]), shuf!(p, p, [1, 0, 3, 2]));
    let t1 = bitxor_m128(t1, signs(false, true, false, true));
    let t2 = bitxor_m128(t2, signs(false, false, true, true));
    let t3 = bitxor_m128(t3, signs(true, false, false, true));
    add_m128(add_m128(add_m128(t0, t1), t2), t3).to_array()
}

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

/// `M v = c0 v_x + c1 v_y + c2 v_z + c3 v_w`, summed left to right like the scalar code:
/// bit-identical to it.
#[inline(always)]
fn mul_vec4(c: &[m128; 4], v: m128) -> m128 {
    let t0 = mul_m128(c[0], shuf!(v, v, [0, 0, 0, 0]));
    let t1 = mul_m128(c[1], shuf!(v, v, [1, 1, 1, 1]));
    let t2 = mul_m128(c[2], shuf!(v, v, [2, 2, 2, 2]));
    let t3 = mul_m128(c[3], shuf!(v, v, [3, 3, 3, 3]));
    add_m128(add_m128(add_m128(t0, t1), t2), t3)
}

/// Matrix (columns) times vector: see [`mul_vec4`]. Bit-identical to the scalar kernel.
#[inline(always)]
pub(crate) fn mat4_mul_vec4(m: [[f32; 4]; 4], v: [f32; 4]) -> [f32; 4] {
    mul_vec4(&load4(m), m128::from_array(v)).to_array()
}

/// The product `a b` of two matrices given as columns: column `j` is `a (b_j)`.
/// Bit-identical to the scalar kernel.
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
/// as in the scalar code. Ten shuffles feed all twelve.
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
/// `((s0 k5 + s5 k0) - (s1 k4 + s4 k1)) + (s2 k3 + s3 k2)`, the scalar kernel's order.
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
/// scalar kernel.
#[inline(always)]
pub(crate) fn mat4_determinant(m: [[f32; 4]; 4]) -> f32 {
    get_f32_from_m128_s(det_from_minors(&minors(&load4(m))))
}

/// The 4x4 kernel on a matrix given as columns: [`mat4_inverse_regs`].
#[cfg(test)]
#[inline(always)]
pub(crate) fn mat4_inverse_quick(m: [[f32; 4]; 4]) -> Option<[[f32; 4]; 4]> {
    mat4_inverse_regs(load4(m))
}

/// [`Mat4::inverse`](crate::Mat4::inverse) for `f32`: [`mat4_inverse_quick`], and where its
/// test refuses, the slow path, with the columns passed as the loaded registers to a cold
/// function (as in [`mat3_inverse`]).
#[inline(always)]
pub(crate) fn mat4_inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
    let cols = load4(m);
    match mat4_inverse_regs(cols) {
        Some(inv) => Ok(inv),
        None => mat4_inverse_cold(cols[0], cols[1], cols[2], cols[3]),
    }
}

/// The slow path of [`mat4_inverse`]: `mat4::inverse_slow` on the columns.
#[cold]
#[inline(never)]
fn mat4_inverse_cold(a: m128, b: m128, c: m128, d: m128) -> Result<[[f32; 4]; 4], crate::Error> {
    crate::linear::mat4::inverse_slow([a.to_array(), b.to_array(), c.to_array(), d.to_array()])
}

/// The inverse `adj(M) / det(M)` of a 4x4 matrix given as columns, or `None` if the
/// quick test ([`all_finite`], with the determinant's guard) fails;
/// when `Some`, bit-identical to the scalar kernel.
///
/// Column `j` of the adjugate holds, in lanes `0..4`, elements `j` of rows 0 to 3 of the
/// scalar kernel's adjugate. With `X = [b_x, a_x, d_x, c_x]` (and `Y`, `Z`, `W` likewise, a
/// transpose of `(b, a, d, c)`) and `M_n = [k_n, k_n, s_n, s_n]`, the columns are
///
/// ```text
/// adj_0 = (Y M5 - Z M4) + W M3      scaled by [ r, -r,  r, -r]
/// adj_1 = (X M5 - Z M2) + W M1      scaled by [-r,  r, -r,  r]
/// adj_2 = (X M4 - Y M2) + W M0      scaled by [ r, -r,  r, -r]
/// adj_3 = (X M3 - Y M1) + Z M0      scaled by [-r,  r, -r,  r]
/// ```
///
/// with `r = 1 / det`, each lane the scalar kernel's operations in its order (the alternating
/// signs of the cofactors are carried by `-r`): bit-identical to it. The finiteness test is
/// [`all_finite`].
#[inline(always)]
fn mat4_inverse_regs(cols: [m128; 4]) -> Option<[[f32; 4]; 4]> {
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
/// settles with the scalar kernel's exact test), and never in a lane holding an infinity or
/// NaN; `t - t` is then `0` in a finite lane and NaN otherwise.
#[inline(always)]
fn all_finite(c: &[m128; 4], g: f32) -> bool {
    let t = add_m128(add_m128(c[0], c[1]), add_m128(c[2], c[3]));
    let t = add_m128(t, set_splat_m128(g));
    move_mask_m128(cmp_eq_mask_m128(sub_m128(t, t), zeroed_m128())) == 0b1111
}

/// The product `a b` of two 3x3 `f32` matrices given as columns; the SSE2 form of
/// `mat3::scalar_mul`, bit-identical to it.
///
/// The columns of `a` are loaded by [`load3`] (lane 3 holds a neighbouring element, and its
/// products are discarded); column `j` of the result is
///
/// ```text
/// c_j = (a_0 [b_j0; 4] + a_1 [b_j1; 4]) + a_2 [b_j2; 4]
/// ```
///
/// summed in that order, each lane the scalar kernel's operations (three `mulps`, two `addps`
/// and three broadcasts a column; a product of two numbers commutes exactly). The columns are
/// then packed into the result's memory order, `[c0_x, c0_y, c0_z, c1_x]`,
/// `[c1_y, c1_z, c2_x, c2_y]` and `c2_z` (four shuffles), for two 16-byte stores and one
/// 4-byte store. The compiler vectorises the scalar kernel in that memory order instead,
/// gathering the elements of `a` and `b` for each group of four results: about 25 shuffles
/// where this takes 16, and 72 instructions a product in the benchmark's loop (loop
/// included) where this takes 54.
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

/// The 3x3 kernel on a matrix given as columns (loaded by [`load3`]): [`mat3_inverse_regs`].
#[cfg(test)]
#[inline(always)]
pub(crate) fn mat3_inverse_quick(m: [[f32; 3]; 3]) -> Option<[[f32; 3]; 3]> {
    let [a, b, c] = load3(m);
    mat3_inverse_regs(a, b, c)
}

/// [`Mat3::inverse`](crate::Mat3::inverse) for `f32`: [`mat3_inverse_regs`] on the loaded
/// columns, and where its test refuses, the slow path with the columns as loaded. They are
/// passed as registers to a cold function, which spills them only on that path (an array
/// argument made the fast path store the matrix on every call).
#[inline(always)]
pub(crate) fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
    let [a, b, c] = load3(m);
    match mat3_inverse_regs(a, b, c) {
        Some(inv) => Ok(inv),
        None => mat3_inverse_cold(a, b, c),
    }
}

/// The slow path of [`mat3_inverse`]: the columns back from the loaded registers (see
/// [`load3`]), then `mat3::inverse_slow`.
#[cold]
#[inline(never)]
fn mat3_inverse_cold(a: m128, b: m128, c: m128) -> Result<[[f32; 3]; 3], crate::Error> {
    let (a, b, c) = (a.to_array(), b.to_array(), c.to_array());
    crate::linear::mat3::inverse_slow([[a[0], a[1], a[2]], [b[0], b[1], b[2]], [c[0], c[1], c[2]]])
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
/// the quick test fails; the SSE2 form of `mat3::scalar_inverse`, bit-identical to it when
/// `Some`.
///
/// The fourth lane of each column holds a neighbouring element and is ignored (the shuffles
/// keep it in lane 3). The adjugate's rows are cross products, each computed rotated:
/// `e = u v_yzx - u_yzx v` is `u x v` in the order `[z, x, y]`, with the scalar code's
/// operations in each lane (three shuffles for all three rows, the rotation being absorbed by
/// the rearrangement below). `det = (a_x r0_x + a_y r0_y) + a_z r0_z` as in the scalar code,
/// from `a_zxy e0`, in every lane. Little follows the division: the adjugate is rearranged
/// before it into the result's memory order, `k0 = [r0_x, r1_x, r2_x, r0_y]`,
/// `k1 = [r1_y, r2_y, r0_z, r1_z]`, `k2 = [r2_z; 4]` (seven shuffles, where transposing the
/// scaled rows took ten after it), so the division is followed only by the three products
/// with `s = 1 / det`, the finiteness test and the stores.
///
/// The quick test, in two parts. Before the division, `det` must be usable
/// ([`det_bits_usable_f32`](crate::kernels::equilibrate::det_bits_usable_f32), exactly
/// `det_is_usable`, with integer instructions on its bits; this replaced the guard term
/// `4 (det + s)` in the sum, which took two vector instructions). After it,
/// `(k0 s + k1 s) + k2 s` must be finite in every lane (see [`all_finite_lanes`]): each of
/// the nine elements is in some lane, so a non-finite one makes that lane non-finite. An
/// overflowing sum of finite elements is a false alarm, which the caller's slow path settles
/// with the exact test.
#[inline(always)]
fn mat3_inverse_regs(a: m128, b: m128, c: m128) -> Option<[[f32; 3]; 3]> {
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
    if !crate::kernels::equilibrate::det_bits_usable_f32(get_f32_from_m128_s(det)) {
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

/// [`Mat3::inverse`](crate::Mat3::inverse) for `f64`: [`mat3_inverse_f64_quick`], and where
/// its test refuses, the slow path, with the matrix passed as four pairs and one element (as
/// it lies in memory, the loads the kernel makes anyway) to a cold function. (An array
/// argument made the fast path store the whole matrix on every call; nine scalar arguments
/// kept too many registers alive.)
#[inline(always)]
pub(crate) fn mat3_inverse_f64(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
    let pair = |x: f64, y: f64| m128d::from_array([x, y]);
    let l = [
        pair(m[0][0], m[0][1]),
        pair(m[0][2], m[1][0]),
        pair(m[1][2], m[2][0]),
        pair(m[2][1], m[2][2]),
    ];
    match mat3_inverse_f64_quick(m) {
        Some(inv) => Ok(inv),
        None => mat3_inverse_f64_cold(l, m[1][1]),
    }
}

/// The slow path of [`mat3_inverse_f64`]: the matrix back from its registers, then
/// `mat3::inverse_slow`.
#[cold]
#[inline(never)]
fn mat3_inverse_f64_cold(l: [m128d; 4], b_y: f64) -> Result<[[f64; 3]; 3], crate::Error> {
    let [p, q, r, t] = [
        l[0].to_array(),
        l[1].to_array(),
        l[2].to_array(),
        l[3].to_array(),
    ];
    crate::linear::mat3::inverse_slow([[p[0], p[1], q[0]], [q[1], b_y, r[0]], [r[1], t[0], t[1]]])
}

/// The 3x3 inverse of an `f64` matrix given as columns, or `None` if the quick test fails;
/// the SSE2 form of `mat3::scalar_inverse`, bit-identical to it when `Some`.
///
/// With the elements numbered as they lie in memory (`e0 = a_x`, ..., `e8 = c_z`) and
/// `L_i = [e_i, e_(i+1)]` (one unaligned load each), three pairs of adjugate elements need no
/// shuffle: `L3 L7 - L4 L6 = [r0_z, r0_x]`, `L6 L1 - L7 L0 = [r1_z, r1_x]` and
/// `L0 L4 - L1 L3 = [r2_z, r2_x]` (rows `r0 = b x c`, `r1 = c x a`, `r2 = a x b`, each lane
/// the scalar cross product's operations); the `y` elements are computed in lane 0 alone, and
/// `det = (a_x r0_x + a_y r0_y) + a_z r0_z` too, then copied to both lanes. As in the `f32`
/// kernel ([`mat3_inverse_regs`]) the adjugate is arranged before the division in the
/// result's memory order, `[r0_x, r1_x]`, `[r2_x, r0_y]`, `[r1_y, r2_y]`, `[r0_z, r1_z]`,
/// `[r2_z, r2_x]` (four shuffles), so that only the products with `s = 1 / det`, the
/// finiteness test and the stores follow the division. The quick test as in the `f32`
/// kernel: `det` usable ([`det_bits_usable_f64`](crate::kernels::equilibrate::det_bits_usable_f64),
/// on the bits, before the division), then the lanewise sum of the five products finite in
/// both lanes (each element is in one).
#[inline(always)]
pub(crate) fn mat3_inverse_f64_quick(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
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
    if !crate::kernels::equilibrate::det_bits_usable_f64(get_f64_from_m128d_s(det)) {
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
/// `ca_p = (c_p, a_p)` and `db_p = (d_p, b_p)`, the pair is `ca_p db_q - ca_q db_p`, the scalar
/// kernel's `u_p v_q - u_q v_p` in each lane.
#[inline(always)]
fn minors_f64(a: Col2, b: Col2, c: Col2, d: Col2) -> [m128d; 6] {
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
/// the scalar kernel's operations (products and sums of two terms commute exactly).
#[inline(always)]
fn det_f64(ks: &[m128d; 6]) -> m128d {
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
/// determinant is not usable or the quick test fails; the `f64` form of [`mat4_inverse`].
///
/// Column `j` of the result is `[r0_j, r1_j]` and `[r2_j, r3_j]` (rows of the scalar kernel's
/// adjugate): the first from `ba_p = (b_p, a_p)` and `kk_n = (k_n, k_n)`, the second from
/// `dc_p = (d_p, c_p)` and `ss_n = (s_n, s_n)`, with the same three-term formulas as the `f32`
/// kernel and scaled by `(r, -r)` or `(-r, r)`, `r = 1 / det`. Bit-identical to the scalar
/// kernel.
#[inline(always)]
pub(crate) fn mat4_inverse_f64(m: [[f64; 4]; 4]) -> Option<[[f64; 4]; 4]> {
    let [a, b, c, d] = m;
    let (a, b, c, d) = (load_col(a), load_col(b), load_col(c), load_col(d));
    let ks = minors_f64(a, b, c, d);
    let det = get_f64_from_m128d_s(det_f64(&ks));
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

#[cfg(test)]
mod tests {
    //! Each SSE2 kernel against the scalar kernel it replaces, bit for bit, at random inputs
    //! and at edge inputs (zeros of both signs, singular, tiny, huge, infinite and NaN
    //! elements).

    use crate::linear::mat4::scalar as s;

    /// A small deterministic generator (xorshift64*), so the tests need no dependency.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
        }
        /// Uniform in [-1, 1), times a random power of two in [2^-e, 2^e].
        fn value(&mut self, e: i32) -> f32 {
            let u = (self.next() >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0;
            let k = (self.next() % (2 * e as u64 + 1)) as i32 - e;
            u * 2f32.powi(k)
        }
        /// An element: mostly ordinary values, sometimes an edge value.
        fn element(&mut self) -> f32 {
            const EDGE: [f32; 10] = [
                0.0,
                -0.0,
                1.0,
                -1.0,
                f32::MIN_POSITIVE,
                1e-30,
                3e38,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::NAN,
            ];
            if self.next().is_multiple_of(16) {
                EDGE[(self.next() % EDGE.len() as u64) as usize]
            } else {
                let e = if self.next().is_multiple_of(4) { 60 } else { 2 };
                self.value(e)
            }
        }
        fn vec(&mut self) -> [f32; 4] {
            [
                self.element(),
                self.element(),
                self.element(),
                self.element(),
            ]
        }
        fn mat(&mut self) -> [[f32; 4]; 4] {
            let mut m = [self.vec(), self.vec(), self.vec(), self.vec()];
            // Some singular matrices: a repeated column, or a zero row.
            match self.next() % 8 {
                0 => {
                    let (i, j) = ((self.next() % 4) as usize, (self.next() % 4) as usize);
                    m[i] = m[j];
                }
                1 => {
                    let i = (self.next() % 4) as usize;
                    m.iter_mut().for_each(|c| c[i] = 0.0);
                }
                _ => {}
            }
            m
        }
    }

    impl Rng {
        /// An `f64` element: an `f32` one widened, with a random extra power of two up to
        /// `2^±500` sometimes, or an `f64` edge value.
        fn element64(&mut self) -> f64 {
            const EDGE: [f64; 4] = [f64::MIN_POSITIVE, 1e-300, 1e300, f64::MAX];
            match self.next() % 32 {
                0 => EDGE[(self.next() % EDGE.len() as u64) as usize],
                1..=4 => {
                    let k = (self.next() % 1001) as i32 - 500;
                    f64::from(self.element()) * 2f64.powi(k)
                }
                _ => f64::from(self.element()) + f64::from(self.element()) * 1e-9,
            }
        }
        fn mat64(&mut self) -> [[f64; 4]; 4] {
            let m = self.mat(); // for its singular patterns
            let mut out = [[0.0; 4]; 4];
            for j in 0..4 {
                for i in 0..4 {
                    out[j][i] = if m[j][i] == 0.0 {
                        0.0
                    } else {
                        self.element64()
                    };
                }
            }
            if self.next().is_multiple_of(8) {
                out[1] = out[0];
            }
            out
        }
    }

    /// Equal bit for bit, except that any NaN equals any NaN (payloads are not specified).
    fn same(a: f32, b: f32) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// Equal bit for bit, except that any NaN equals any NaN, for either precision.
    trait SameBits: Copy + core::fmt::Debug {
        fn same_bits(self, o: Self) -> bool;
    }
    impl SameBits for f32 {
        fn same_bits(self, o: Self) -> bool {
            same(self, o)
        }
    }
    impl SameBits for f64 {
        fn same_bits(self, o: Self) -> bool {
            self.to_bits() == o.to_bits() || (self.is_nan() && o.is_nan())
        }
    }

    /// The outcomes of a quick inverse kernel against the exact one over many matrices: both
    /// accept (`some`; then the results must be equal bit for bit), both refuse (`none`), or
    /// the quick test refuses a finite result (`alarms`, settled by the slow path). A quick
    /// test that accepts what the exact test refuses panics, as does any differing bit.
    #[derive(Default, Debug)]
    struct Tally {
        some: usize,
        none: usize,
        alarms: usize,
    }

    impl Tally {
        fn add<E: SameBits, const R: usize, const C: usize>(
            &mut self,
            m: &impl core::fmt::Debug,
            quick: Option<[[E; R]; C]>,
            exact: Option<[[E; R]; C]>,
        ) {
            match (quick, exact) {
                (Some(v), Some(w)) => {
                    self.some += 1;
                    let ok = v
                        .iter()
                        .flatten()
                        .zip(w.iter().flatten())
                        .all(|(x, y)| x.same_bits(*y));
                    assert!(ok, "{m:?}: {v:?} != {w:?}");
                }
                (None, None) => self.none += 1,
                (None, Some(_)) => self.alarms += 1,
                (v, w) => panic!("{m:?}: {v:?} vs {w:?}"),
            }
        }

        /// Both outcomes more often than `n / some` and `n / none` times, false alarms fewer
        /// than `n / alarms` times.
        fn check(&self, n: usize, some: usize, none: usize, alarms: usize) {
            assert!(
                self.some > n / some && self.none > n / none && self.alarms < n / alarms,
                "{self:?}"
            );
        }
    }

    fn same4(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(&b).all(|(x, y)| same(*x, *y))
    }

    fn same16(a: [[f32; 4]; 4], b: [[f32; 4]; 4]) -> bool {
        a.iter().zip(&b).all(|(x, y)| same4(*x, *y))
    }

    const N: usize = 20_000;

    #[test]
    fn quat_mul_is_bit_identical() {
        let mut r = Rng(0x9E37_79B9_7F4A_7C15);
        for _ in 0..N {
            let (q, p) = (r.vec(), r.vec());
            let (v, w) = (super::quat_mul(q, p), crate::scalar::scalar_quat_mul(q, p));
            assert!(same4(v, w), "{q:?} * {p:?}: {v:?} != {w:?}");
        }
    }

    #[test]
    fn mat4_products_and_transpose_are_bit_identical() {
        let mut r = Rng(0xD1B5_4A32_D192_ED03);
        for _ in 0..N {
            let (a, b, v) = (r.mat(), r.mat(), r.vec());
            let mut t = [[0.0; 4]; 4];
            super::mat4_transpose(&a, &mut t);
            assert!(same16(t, s::transpose(a)));
            assert!(same4(super::mat4_mul_vec4(a, v), s::mul_vec4(a, v)));
            let mut p = [[0.0; 4]; 4];
            super::mat4_mul(&a, &b, &mut p);
            assert!(same16(p, s::mul(a, b)));
        }
    }

    #[test]
    fn mat3_mul_is_bit_identical() {
        let mut r = Rng(0x6A09_E667_F3BC_C908);
        let m3 = |m4: [[f32; 4]; 4]| [0, 1, 2].map(|j| [m4[j][0], m4[j][1], m4[j][2]]);
        for _ in 0..N {
            let (a, b) = (m3(r.mat()), m3(r.mat()));
            let (v, w) = (super::mat3_mul(a, b), crate::linear::mat3::scalar_mul(a, b));
            let ok = v
                .iter()
                .flatten()
                .zip(w.iter().flatten())
                .all(|(x, y)| same(*x, *y));
            assert!(ok, "{a:?} * {b:?}: {v:?} != {w:?}");
        }
    }

    #[test]
    fn mat4_determinant_and_inverse_are_bit_identical() {
        let mut r = Rng(0x94D0_49BB_1331_11EB);
        let mut tally = Tally::default();
        for _ in 0..N {
            let m = r.mat();
            let (d, e) = (super::mat4_determinant(m), s::determinant(m));
            assert!(same(d, e), "{m:?}: {d} != {e}");
            // The scalar kernel's test is exact; the SSE2 kernel's quick test may refuse a
            // finite result (a false alarm, settled by `Mat4::inverse`'s slow path with the
            // scalar kernel), but never accepts a result the exact test refuses.
            tally.add(&m, super::mat4_inverse_quick(m), s::inverse(m));
        }
        // Both outcomes were exercised often, and false alarms are rare.
        tally.check(N, 4, 10, 50);
    }

    #[test]
    fn f64_inverse_is_bit_identical() {
        let mut r = Rng(0xBF58_476D_1CE4_E5B9);
        let mut tally = Tally::default();
        for _ in 0..N {
            let m = r.mat64();
            // As for f32: false alarms allowed (and rare), false acceptances not.
            tally.add(&m, super::mat4_inverse_f64(m), s::inverse(m));
        }
        tally.check(N, 4, 20, 50);
    }

    #[test]
    fn mat3_f64_inverse_is_bit_identical() {
        let mut r = Rng(0x94D0_49BB_1331_11EB);
        let mut tally = Tally::default();
        for _ in 0..N {
            let m4 = r.mat64();
            let m = [0, 1, 2].map(|j| [m4[j][0], m4[j][1], m4[j][2]]);
            // Against the exact test: false alarms allowed (and rare), false acceptances not;
            // when both accept, bit for bit the scalar kernel's result.
            let exact = crate::linear::mat3::scalar_inverse_exact(m);
            tally.add(&m, super::mat3_inverse_f64_quick(m), exact);
        }
        tally.check(N, 2, 20, 50);
    }

    #[test]
    fn mat3_inverse_is_bit_identical() {
        let mut r = Rng(0x2545_F491_4F6C_DD1D);
        let mut tally = Tally::default();
        for _ in 0..N {
            let m4 = r.mat();
            let m = [0, 1, 2].map(|j| [m4[j][0], m4[j][1], m4[j][2]]);
            // Against the exact test: false alarms of the quick tests allowed (and rare),
            // false acceptances not; the scalar kernel's quick test alike.
            let exact = crate::linear::mat3::scalar_inverse_exact(m);
            for quick in [
                super::mat3_inverse_quick(m),
                crate::linear::mat3::scalar_inverse(m),
            ] {
                tally.add(&m, quick, exact);
            }
        }
        tally.check(N, 2, 10, 25);
    }
}
