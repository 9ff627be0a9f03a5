//! The quaternion product in `f32` lanes.

use safe_arch::{add_m128, bitxor_m128, m128, mul_m128};

use super::signs;

/// The Hamilton product `q p` of quaternions stored `[x, y, z, w]`.
///
/// Lane form of the portable kernel's formula (`r = q p`):
///
/// ```text
/// r = q_w [p_x,  p_y,  p_z,  p_w]
///   + q_x [p_w, -p_z,  p_y, -p_x]
///   + q_y [p_z,  p_w, -p_x, -p_y]
///   + q_z [-p_y, p_x,  p_w, -p_z]
/// ```
///
/// summed left to right, the order of the portable kernel: bit-identical to it.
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
