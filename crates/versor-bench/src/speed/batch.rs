//! The batch cases: one rotation applied to a slice of points (cache-resident and far larger
//! than the caches), one rotation per point, and slice conversions and compositions. versor's
//! batch functions (`Quat::rotate_slice`, ...) beside a plain per-element loop over each
//! library's single-value operation (ultraviolet's own `Rotor3::rotate_vecs` where it has one),
//! and, for the large case, beside a plain copy of the same bytes (`copy_from_slice`), the
//! memory-bandwidth limit.

use std::hint::black_box;
use std::rc::Rc;

use super::inputs::Inputs;
use super::{Case, Kernel};

/// Points in the cache-resident cases (48 KiB of `f32` points).
pub const SMALL: usize = 4096;

/// Points in the memory-bound case.
pub const LARGE: usize = 10_000_000;

/// Every batch case, `f32` then `f64`.
pub fn cases() -> Vec<Case> {
    let inputs = Inputs::new(SMALL);
    let mut v = f32_cases(&inputs);
    v.extend(f64_cases(&inputs));
    v
}

/// A kernel running `f` over owned data, [`SMALL`] (or `ops`) operations per batch.
fn kernel<D: 'static>(
    library: &'static str,
    function: &'static str,
    ops: usize,
    mut data: D,
    f: impl Fn(&mut D) + 'static,
) -> Kernel {
    Kernel::new(library, function, ops as u64, move |reps| {
        for _ in 0..reps {
            f(black_box(&mut data));
        }
        black_box(&mut data);
    })
}

macro_rules! batch_cases {
    ($fn_name:ident, $t:ident, $prec:literal,
     glam: ($gq:ty, $gv3:ty, $gm3:ty), uv: ($uq:ty, $uv3:ty)) => {
        /// The batch cases in one precision.
        pub fn $fn_name(inp: &Inputs) -> Vec<Case> {
            use nalgebra as na;
            use versor::{Quat, RotationMatrix, Vec3};

            let c = |x: f64| x as $t;
            let vq: Vec<Quat<$t>> = inp.quats.iter().map(|q| Quat::from_array(q.map(c))).collect();
            let vq2: Vec<Quat<$t>> = inp.quats2.iter().map(|q| Quat::from_array(q.map(c))).collect();
            let vp: Vec<Vec3<$t>> = inp.vec3s.iter().map(|p| Vec3::from_array(p.map(c))).collect();
            let gq: Vec<$gq> = inp.quats.iter().map(|q| <$gq>::from_array(q.map(c))).collect();
            let gq2: Vec<$gq> = inp.quats2.iter().map(|q| <$gq>::from_array(q.map(c))).collect();
            let gp: Vec<$gv3> = inp.vec3s.iter().map(|p| <$gv3>::from_array(p.map(c))).collect();
            let nq: Vec<na::UnitQuaternion<$t>> = inp.quats.iter().map(|q| {
                na::UnitQuaternion::new_unchecked(na::Quaternion::new(c(q[3]), c(q[0]), c(q[1]), c(q[2])))
            }).collect();
            let nq2: Vec<na::UnitQuaternion<$t>> = inp.quats2.iter().map(|q| {
                na::UnitQuaternion::new_unchecked(na::Quaternion::new(c(q[3]), c(q[0]), c(q[1]), c(q[2])))
            }).collect();
            let np: Vec<na::Vector3<$t>> = inp.vec3s.iter().map(|p| na::Vector3::from(p.map(c))).collect();
            let cq: Vec<cgmath::Quaternion<$t>> = inp.quats.iter()
                .map(|q| cgmath::Quaternion::new(c(q[3]), c(q[0]), c(q[1]), c(q[2]))).collect();
            let cq2: Vec<cgmath::Quaternion<$t>> = inp.quats2.iter()
                .map(|q| cgmath::Quaternion::new(c(q[3]), c(q[0]), c(q[1]), c(q[2]))).collect();
            let cp: Vec<cgmath::Vector3<$t>> = inp.vec3s.iter().map(|p| cgmath::Vector3::from(p.map(c))).collect();
            let uq: Vec<$uq> = inp.quats.iter().map(|q| <$uq>::from_quaternion_array(q.map(c))).collect();
            let uq2: Vec<$uq> = inp.quats2.iter().map(|q| <$uq>::from_quaternion_array(q.map(c))).collect();
            let up: Vec<$uv3> = inp.vec3s.iter().map(|p| <$uv3>::from(p.map(c))).collect();
            let n = SMALL;
            let case = |name, note, kernels| Case { group: "batch", name, precision: $prec, note, kernels };

            let (q0, g0, n0, c0, u0) = (vq[0], gq[0], nq[0], cq[0], uq[0]);
            let mut out = vec![
                case("rotate 4096 points, one rotation", "In place. versor: `Quat::rotate_slice` \
                      (the quaternion's matrix, once, then 9 multiplies and 6 adds per point, \
                      in the AVX-512 or AVX2 clone the CPU supports, chosen at run time); \
                      `versor (loop)` and the others: `for p in points { *p = q * *p }`; \
                      ultraviolet: `Rotor3::rotate_vecs`. Target: versor at least 3x faster \
                      than glam.", vec![
                    kernel("versor", "Quat::rotate_slice", n, vp.clone(), move |p| q0.rotate_slice(p)),
                    kernel("versor (loop)", "Quat * Vec3", n, vp.clone(), move |p| for x in p.iter_mut() { *x = q0 * *x }),
                    kernel("glam", "Quat * Vec3", n, gp.clone(), move |p| for x in p.iter_mut() { *x = g0 * *x }),
                    kernel("nalgebra", "UnitQuaternion * Vector3", n, np.clone(), move |p| for x in p.iter_mut() { *x = n0 * *x }),
                    kernel("cgmath", "Quaternion * Vector3", n, cp.clone(), move |p| for x in p.iter_mut() { *x = c0 * *x }),
                    kernel("ultraviolet", "Rotor3::rotate_vecs", n, up.clone(), move |p| u0.rotate_vecs(p)),
                ]),
                case("rotate 4096 points, one rotation each", "In place, `points[i] = \
                      rotations[i] * points[i]`. versor: `Quat::rotate_each` (dispatched at \
                      run time like `rotate_slice`); the others: a loop over the slices.", vec![
                    kernel("versor", "Quat::rotate_each", n, (vq.clone(), vp.clone()), |(q, p)| Quat::rotate_each(q, p)),
                    kernel("glam", "Quat * Vec3", n, (gq.clone(), gp.clone()), |(q, p)| for (x, r) in p.iter_mut().zip(q.iter()) { *x = *r * *x }),
                    kernel("nalgebra", "UnitQuaternion * Vector3", n, (nq.clone(), np.clone()), |(q, p)| for (x, r) in p.iter_mut().zip(q.iter()) { *x = *r * *x }),
                    kernel("cgmath", "Quaternion * Vector3", n, (cq.clone(), cp.clone()), |(q, p)| for (x, r) in p.iter_mut().zip(q.iter()) { *x = *r * *x }),
                    kernel("ultraviolet", "Rotor3 * Vec3", n, (uq.clone(), up.clone()), |(q, p)| for (x, r) in p.iter_mut().zip(q.iter()) { *x = *r * *x }),
                ]),
                case("compose 4096 quaternion pairs", "`out[i] = a[i] * b[i]`. versor: \
                      `Quat::compose_slices` (dispatched at run time); the others: a loop.", vec![
                    kernel("versor", "Quat::compose_slices", n, (vq.clone(), vq2.clone(), vq.clone()), |(a, b, o)| Quat::compose_slices(a, b, o)),
                    kernel("glam", "Quat * Quat", n, (gq.clone(), gq2.clone(), gq.clone()), |(a, b, o)| for ((o, a), b) in o.iter_mut().zip(a.iter()).zip(b.iter()) { *o = *a * *b }),
                    kernel("nalgebra", "UnitQuaternion * UnitQuaternion", n, (nq.clone(), nq2.clone(), nq.clone()), |(a, b, o)| for ((o, a), b) in o.iter_mut().zip(a.iter()).zip(b.iter()) { *o = *a * *b }),
                    kernel("cgmath", "Quaternion * Quaternion", n, (cq.clone(), cq2.clone(), cq.clone()), |(a, b, o)| for ((o, a), b) in o.iter_mut().zip(a.iter()).zip(b.iter()) { *o = *a * *b }),
                    kernel("ultraviolet", "Rotor3 * Rotor3", n, (uq.clone(), uq2.clone(), uq.clone()), |(a, b, o)| for ((o, a), b) in o.iter_mut().zip(a.iter()).zip(b.iter()) { *o = *a * *b }),
                ]),
                case("4096 quaternions to matrices", "versor: `Quat::to_rotation_matrices`; the \
                      others: a loop.", vec![
                    kernel("versor", "Quat::to_rotation_matrices", n, (vq.clone(), vec![RotationMatrix::IDENTITY; n]), |(q, o)| Quat::to_rotation_matrices(q, o)),
                    kernel("glam", "Mat3::from_quat", n, (gq.clone(), vec![<$gm3>::IDENTITY; n]), |(q, o)| for (o, q) in o.iter_mut().zip(q.iter()) { *o = <$gm3>::from_quat(*q) }),
                    kernel("nalgebra", "UnitQuaternion::to_rotation_matrix", n, (nq.clone(), vec![na::Rotation3::identity(); n]), |(q, o)| for (o, q) in o.iter_mut().zip(q.iter()) { *o = q.to_rotation_matrix() }),
                    kernel("cgmath", "Matrix3::from(Quaternion)", n, (cq.clone(), vec![cgmath::Matrix3::from_scale(1.0); n]), |(q, o)| for (o, q) in o.iter_mut().zip(q.iter()) { *o = cgmath::Matrix3::from(*q) }),
                    kernel("ultraviolet", "Rotor3::into_matrix", n, (uq.clone(), vec![uq[0].into_matrix(); n]), |(q, o)| for (o, q) in o.iter_mut().zip(q.iter()) { *o = q.into_matrix() }),
                ]),
            ];

            // The memory-bound case: out of place, so that versor moves the same bytes as the copy.
            let big: Rc<Vec<Vec3<$t>>> = Rc::new((0..LARGE).map(|i| vp[i % n]).collect());
            let gbig: Rc<Vec<$gv3>> = Rc::new((0..LARGE).map(|i| gp[i % n]).collect());
            let (s1, s2, s3, s4) = (big.clone(), big.clone(), big.clone(), gbig.clone());
            out.push(case("rotate 10M points, one rotation", "Out of place, `dst[i] = q * \
                  src[i]`, 10^7 points (120 MB of `f32`, 240 MB of `f64`, each way): far larger \
                  than the caches. `copy`: `dst.copy_from_slice(src)` of the same bytes, the \
                  memory limit. versor (rayon): `Quat::par_rotate_slice_into` on every core; \
                  versor (in place): `Quat::rotate_slice` on one array, which reads and writes \
                  each byte once like the copy (out of place, a store to a line not in the \
                  cache first reads it, 50% more traffic than the copy's string move, which \
                  avoids that). versor's loops prefetch 1024 points ahead, for writing what \
                  they will store. Target: versor within 1.2x of the copy.", vec![
                kernel("versor", "Quat::rotate_slice_into", LARGE, vec![Vec3::ZERO; LARGE], move |d| q0.rotate_slice_into(&s1, d)),
                kernel("versor (rayon)", "Quat::par_rotate_slice_into", LARGE, vec![Vec3::ZERO; LARGE], move |d| q0.par_rotate_slice_into(&s2, d)),
                kernel("versor (in place)", "Quat::rotate_slice", LARGE, (*big).clone(), move |d| q0.rotate_slice(d)),
                kernel("copy", "copy_from_slice", LARGE, vec![Vec3::ZERO; LARGE], move |d| d.copy_from_slice(&s3)),
                kernel("glam", "Quat * Vec3", LARGE, vec![<$gv3>::ZERO; LARGE], move |d| for (d, s) in d.iter_mut().zip(s4.iter()) { *d = g0 * *s }),
            ]));
            out
        }
    };
}

batch_cases!(f32_cases, f32, "f32",
    glam: (glam::Quat, glam::Vec3, glam::Mat3), uv: (ultraviolet::Rotor3, ultraviolet::Vec3));
batch_cases!(f64_cases, f64, "f64",
    glam: (glam::DQuat, glam::DVec3, glam::DMat3), uv: (ultraviolet::DRotor3, ultraviolet::DVec3));
