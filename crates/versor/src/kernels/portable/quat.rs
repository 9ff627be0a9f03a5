//! The quaternion product.

use crate::kernels::float::Float;

/// The Hamilton product `q p` of `[x, y, z, w]` quaternions,
///
/// ```text
/// q p = (s_q z_p + s_p z_q + z_q x z_p,  s_q s_p - z_q . z_p)
/// ```
///
/// written out per coefficient and summed left to right (the SSE2 kernel keeps this order).
#[inline(always)]
pub(crate) fn quat_mul<F: Float>(q: [F; 4], p: [F; 4]) -> [F; 4] {
    let [qx, qy, qz, qw] = q;
    let [px, py, pz, pw] = p;
    [
        qw * px + qx * pw + qy * pz - qz * py,
        qw * py - qx * pz + qy * pw + qz * px,
        qw * pz + qx * py - qy * px + qz * pw,
        qw * pw - qx * px - qy * py - qz * pz,
    ]
}
