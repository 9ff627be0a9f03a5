//! Batch operations: one rotation applied to many points, one rotation per point, and slice
//! conversions and compositions between representations.
//!
//! Every function here computes, element by element, what the single-value function it names
//! computes, to within a few ulps (the tests in `tests/batch.rs` hold them to the single-value
//! results with the accuracy tests' tolerances). They exist for speed: a rotation applied to a
//! whole slice is turned into its 3x3 matrix once, so each point costs 9 multiplies and 6 adds
//! instead of the quaternion's 15 and 15, and the loops are written so the compiler can keep the
//! matrix in registers and vectorise.
//!
//! Slices that must have equal lengths are checked: a mismatch is a programming error and
//! panics (`# Panics` in each function), as `copy_from_slice` does.
//!
//! With the `std` feature (the default), the loops of one rotation or matrix over many points,
//! of one rotation per point and of quaternion products are compiled several times, for the
//! default target and for wider vector units, and the best one the CPU supports is chosen at
//! run time (the `multiversion` crate, `targets = "simd"`: it detects the features once and
//! caches the choice; the feature-checked calls are the macro's, versor writes no `unsafe`).
//! Wider registers process more points per instruction. Rust never fuses a multiply and an
//! add on its own, so every version computes the same operations in the same order and gives
//! the same bits; the unit tests below compare them (one clone through a copy with only that
//! clone, so that it runs on machines that would pick a wider one). Without `std` there is no
//! detection and the default target's code runs.
//!
//! With the `rayon` feature, the `par_` functions split long slices into chunks of
//! [`PAR_CHUNK`] elements and process them on rayon's thread pool; the result is the same as
//! that of the sequential function, bit for bit.

use crate::kernels::backend::{prefetch_read, prefetch_write};
use crate::rotation::rotvec::{
    exp_factors, in_exp_kernel_range, plain_angle, quat_from_exp_factors, widen, AngleRange,
};
use crate::{EulerAngles, EulerConvention, Mat3, Mat4, Quat, Real, RotationMatrix, Vec3};

/// The chunk length (elements) of the `par_` functions: large enough that the work of a chunk
/// (tens of microseconds) dwarfs rayon's scheduling cost, small enough to spread a slice of a
/// few hundred thousand points over the cores.
#[cfg(feature = "rayon")]
pub const PAR_CHUNK: usize = 1 << 14;

/// Panics with a message naming the function when two slice lengths differ.
#[inline]
#[track_caller]
fn check_len(function: &str, a: usize, b: usize) {
    assert!(a == b, "{function}: slice lengths differ ({a} and {b})");
}

/// The linear map `v -> q v q*` as a 3x3 matrix, with the same formula as [`Quat::rotate`]:
/// `M = (1 - 2|u|^2) I + 2 u u^T + 2 w [u]x`, which is [`Quat::to_rotation_matrix_unit`]
/// (so for a non-unit `q` it is the same scaled map as `rotate`, not a rotation).
#[inline]
fn rotate_matrix<T: Real>(q: Quat<T>) -> Mat3<T> {
    *q.to_rotation_matrix_unit().as_mat3()
}

/// Points per block of the prefetching loops: 64 points are 12 (`f32`) or 24 (`f64`) cache
/// lines.
const BLOCK: usize = 64;

/// How far ahead (in points) the loops prefetch: 1024 points, 12 or 24 KiB, about a
/// microsecond of work at memory speed (the choice is explained in `BENCHMARKS.md`).
const AHEAD: usize = 1024;

/// Calls `prefetch` on one element per cache line of the block of [`BLOCK`] elements that
/// starts [`AHEAD`] elements after `start`, when that block is inside `s`.
#[inline(always)]
fn prefetch_block<E>(s: &[E], start: usize, prefetch: impl Fn(&E)) {
    let size = core::mem::size_of::<E>();
    let ahead = start + AHEAD;
    if size == 0 || ahead + BLOCK > s.len() {
        return;
    }
    let lines = BLOCK * size / 64;
    for line in 0..lines {
        prefetch(&s[ahead + line * 64 / size]);
    }
}

/// `p <- m p` for every point, in blocks of [`BLOCK`] points, prefetching the block
/// [`AHEAD`] points further on for writing. The loop over a block is plain: LLVM vectorises it
/// over groups of points. The prefetch is what lets one core approach memory speed on slices
/// far larger than the caches; it changes no result. This is the body before dispatch;
/// [`apply_in_place`] is the dispatched one.
#[inline(always)]
fn apply_in_place_portable<T: Real>(m: &Mat3<T>, points: &mut [Vec3<T>]) {
    let mut start = 0;
    while start + BLOCK <= points.len() {
        prefetch_block(points, start, prefetch_write);
        for p in &mut points[start..start + BLOCK] {
            *p = m.mul_vec3(*p);
        }
        start += BLOCK;
    }
    for p in &mut points[start..] {
        *p = m.mul_vec3(*p);
    }
}

/// [`apply_in_place_portable`], compiled also for x86-64-v2, v3 and v4 and dispatched at run
/// time (with `std`; see the module documentation).
#[cfg_attr(feature = "std", multiversion::multiversion(targets = "simd"))]
fn apply_in_place<T: Real>(m: &Mat3<T>, points: &mut [Vec3<T>]) {
    apply_in_place_portable(m, points);
}

/// `dst <- m src` for every point (equal lengths), prefetching as
/// [`apply_in_place_portable`] does (`src` for reading, `dst` for writing): the portable body
/// of [`apply_into`].
#[inline(always)]
fn apply_into_portable<T: Real>(m: &Mat3<T>, src: &[Vec3<T>], dst: &mut [Vec3<T>]) {
    let n = src.len().min(dst.len());
    let (src, dst) = (&src[..n], &mut dst[..n]);
    let mut start = 0;
    while start + BLOCK <= n {
        prefetch_block(src, start, prefetch_read);
        prefetch_block(dst, start, prefetch_write);
        let block = start..start + BLOCK;
        for (d, s) in dst[block.clone()].iter_mut().zip(&src[block]) {
            *d = m.mul_vec3(*s);
        }
        start += BLOCK;
    }
    for (d, s) in dst[start..].iter_mut().zip(&src[start..]) {
        *d = m.mul_vec3(*s);
    }
}

/// [`apply_into_portable`], dispatched as [`apply_in_place`] is.
#[cfg_attr(feature = "std", multiversion::multiversion(targets = "simd"))]
fn apply_into<T: Real>(m: &Mat3<T>, src: &[Vec3<T>], dst: &mut [Vec3<T>]) {
    apply_into_portable(m, src, dst);
}

/// `p <- m p + t` for every point: the portable body of [`apply_affine_in_place`].
#[inline(always)]
fn apply_affine_in_place_portable<T: Real>(m: &Mat3<T>, t: Vec3<T>, points: &mut [Vec3<T>]) {
    for p in points {
        *p = m.mul_vec3(*p) + t;
    }
}

/// [`apply_affine_in_place_portable`], dispatched as [`apply_in_place`] is.
#[cfg_attr(feature = "std", multiversion::multiversion(targets = "simd"))]
fn apply_affine_in_place<T: Real>(m: &Mat3<T>, t: Vec3<T>, points: &mut [Vec3<T>]) {
    apply_affine_in_place_portable(m, t, points);
}

/// `points[i] <- rotations[i] points[i]` by [`Quat::rotate`] (lengths already checked).
#[cfg_attr(feature = "std", multiversion::multiversion(targets = "simd"))]
fn rotate_each<T: Real>(rotations: &[Quat<T>], points: &mut [Vec3<T>]) {
    for (p, q) in points.iter_mut().zip(rotations) {
        *p = q.rotate(*p);
    }
}

/// `out[i] <- a[i] b[i]` (lengths already checked), by the portable kernel of the product
/// rather than `Quat * Quat` (which may be a vector kernel per product): the portable form
/// lets the compiler vectorise across products, and gives the same bits (every kernel keeps
/// its order; `tests/batch.rs` checks).
#[cfg_attr(feature = "std", multiversion::multiversion(targets = "simd"))]
fn compose_quats<T: Real>(a: &[Quat<T>], b: &[Quat<T>], out: &mut [Quat<T>]) {
    for ((o, a), b) in out.iter_mut().zip(a).zip(b) {
        *o = Quat::from_array(T::quat_mul_portable(a.to_array(), b.to_array()));
    }
}

/// Rows per block of [`rotation_vectors_to_quats`]: the block's angles, 2 KiB, stay in L1.
const EXP_BLOCK: usize = 256;

/// `out[i] <- Quat::from_rotation_vector(src[i])` (lengths already checked), bit for bit, in
/// blocks of [`EXP_BLOCK`] rows and three passes, each a loop without branches that LLVM
/// vectorises across rows (so the square roots, polynomials and divisions of neighbouring
/// rows overlap instead of waiting on each other): the angles by their plain square root
/// ([`plain_angle`], NaN where the sum of squares is not normal), then the exponential map's
/// factors by the polynomials alone and the products ([`exp_factors`] with
/// [`AngleRange::InKernelRange`], [`quat_from_exp_factors`]); finally the rows whose angle is
/// not [`in_exp_kernel_range`] (NaN: tiny, huge or non-finite inputs; or beyond `pi/2` half
/// angle) are redone by the single-value function. Each row is thus the single-value
/// function's formula on the same values.
/// This is the body before dispatch; [`rotation_vectors_to_quats`] is the dispatched one.
#[inline(always)]
fn rotation_vectors_to_quats_portable<T: Real>(src: &[Vec3<T>], out: &mut [Quat<T>]) {
    let mut theta = [0.0f64; EXP_BLOCK];
    for (src, out) in src.chunks(EXP_BLOCK).zip(out.chunks_mut(EXP_BLOCK)) {
        let theta = &mut theta[..src.len()];
        for (t, r) in theta.iter_mut().zip(src) {
            *t = plain_angle(*r);
        }
        for ((o, r), t) in out.iter_mut().zip(src).zip(theta.iter()) {
            let (k, c) = exp_factors::<T>(*t, AngleRange::InKernelRange);
            *o = quat_from_exp_factors::<T>(widen(*r), k, c);
        }
        for ((o, r), t) in out.iter_mut().zip(src).zip(theta.iter()) {
            if !in_exp_kernel_range(*t) {
                *o = Quat::from_rotation_vector(*r);
            }
        }
    }
}

/// [`rotation_vectors_to_quats_portable`], dispatched as [`apply_in_place`] is.
#[cfg_attr(feature = "std", multiversion::multiversion(targets = "simd"))]
fn rotation_vectors_to_quats<T: Real>(src: &[Vec3<T>], out: &mut [Quat<T>]) {
    rotation_vectors_to_quats_portable(src, out);
}

/// `out[i] <- quats[i].to_rotation_matrix()` (lengths already checked).
#[inline]
fn quats_to_matrices<T: Real>(quats: &[Quat<T>], out: &mut [RotationMatrix<T>]) {
    for (o, q) in out.iter_mut().zip(quats) {
        *o = q.to_rotation_matrix();
    }
}

/// `out[i] <- mats[i].to_quat()` (lengths already checked).
#[inline]
fn matrices_to_quats<T: Real>(mats: &[RotationMatrix<T>], out: &mut [Quat<T>]) {
    for (o, m) in out.iter_mut().zip(mats) {
        *o = m.to_quat();
    }
}

impl<T: Real> Quat<T> {
    /// Rotates every point of the slice in place by `self`: `p <- self * p`.
    ///
    /// The quaternion is turned once into the matrix of the same linear map as
    /// [`rotate`](Self::rotate) (`(1 - 2|u|^2) I + 2 u u^T + 2 w [u]x`, with `u` the vector
    /// part), and each point costs a matrix-vector product. Each coordinate differs from
    /// `self.rotate(p)` by a few ulps of `|p|`. As for `rotate`, a non-unit `self` scales and
    /// shears; normalise first.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let q = Quat::from_rotation_z(core::f64::consts::FRAC_PI_2);
    /// let mut points = [Vec3::X, Vec3::Y, Vec3::Z];
    /// q.rotate_slice(&mut points);
    /// assert!(points[0].max_abs_diff(Vec3::Y) < 1e-15);
    /// assert!(points[1].max_abs_diff(-Vec3::X) < 1e-15);
    /// assert_eq!(points[2], Vec3::Z);
    /// ```
    ///
    /// See also [`rotate_slice_into`](Self::rotate_slice_into) and
    /// [`rotate_each`](Self::rotate_each) (one rotation per point).
    #[inline]
    pub fn rotate_slice(self, points: &mut [Vec3<T>]) {
        apply_in_place(&rotate_matrix(self), points);
    }

    /// Writes `dst[i] = self * src[i]`; otherwise as [`rotate_slice`](Self::rotate_slice).
    ///
    /// # Panics
    /// If the slices have different lengths.
    #[inline]
    pub fn rotate_slice_into(self, src: &[Vec3<T>], dst: &mut [Vec3<T>]) {
        check_len("Quat::rotate_slice_into", src.len(), dst.len());
        apply_into(&rotate_matrix(self), src, dst);
    }

    /// Rotates each point by its own rotation, in place: `points[i] <- rotations[i] * points[i]`,
    /// exactly as [`rotate`](Self::rotate) does (the same formula, so the same bits).
    ///
    /// # Panics
    /// If the slices have different lengths.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let r = [Quat::from_rotation_z(1.0), Quat::from_rotation_x(-0.5)];
    /// let mut p = [Vec3::new(1.0, 2.0, 3.0), Vec3::new(-1.0, 0.5, 2.0f64)];
    /// let expected = [r[0] * p[0], r[1] * p[1]];
    /// Quat::rotate_each(&r, &mut p);
    /// assert_eq!(p, expected);
    /// ```
    #[inline]
    pub fn rotate_each(rotations: &[Self], points: &mut [Vec3<T>]) {
        check_len("Quat::rotate_each", rotations.len(), points.len());
        rotate_each(rotations, points);
    }

    /// Writes `out[i] = a[i] * b[i]` (first `b[i]`, then `a[i]`), the Hamilton product of
    /// [`Mul`](core::ops::Mul), bit for bit.
    ///
    /// # Panics
    /// If the three slices do not all have the same length.
    #[inline]
    pub fn compose_slices(a: &[Self], b: &[Self], out: &mut [Self]) {
        check_len("Quat::compose_slices", a.len(), out.len());
        check_len("Quat::compose_slices", b.len(), out.len());
        compose_quats(a, b, out);
    }

    /// Writes `out[i] = Quat::from_rotation_vector(src[i])`
    /// ([`from_rotation_vector`](Self::from_rotation_vector), the exponential map
    /// `(r sin(theta/2) / theta, cos(theta/2))` with `theta = |r|`, bit for bit, special
    /// values included: zero gives the identity, tiny vectors the series, NaN or infinite
    /// coordinates NaN, as the single-value function documents).
    ///
    /// Faster than a loop over the single-value function: the rows are processed in blocks,
    /// each step for the whole block at once, so that the work of neighbouring rows overlaps
    /// and vectorises.
    ///
    /// # Panics
    /// If the slices have different lengths.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let r = [Vec3::new(0.0, 0.0, core::f64::consts::FRAC_PI_2), Vec3::ZERO];
    /// let mut q = [Quat::IDENTITY; 2];
    /// Quat::from_rotation_vectors(&r, &mut q);
    /// assert_eq!(q, [Quat::from_rotation_vector(r[0]), Quat::IDENTITY]);
    /// ```
    #[inline]
    pub fn from_rotation_vectors(src: &[Vec3<T>], out: &mut [Self]) {
        check_len("Quat::from_rotation_vectors", src.len(), out.len());
        rotation_vectors_to_quats(src, out);
    }

    /// Writes `out[i] = quats[i].to_rotation_matrix()` ([`to_rotation_matrix`](Self::to_rotation_matrix),
    /// bit for bit).
    ///
    /// # Panics
    /// If the slices have different lengths.
    #[inline]
    pub fn to_rotation_matrices(quats: &[Self], out: &mut [RotationMatrix<T>]) {
        check_len("Quat::to_rotation_matrices", quats.len(), out.len());
        quats_to_matrices(quats, out);
    }

    /// Writes `out[i] = Quat::from_euler(convention, angles[i])`
    /// ([`from_euler`](Self::from_euler), bit for bit).
    ///
    /// # Panics
    /// If the slices have different lengths.
    #[inline]
    pub fn from_euler_slice(convention: EulerConvention, angles: &[[T; 3]], out: &mut [Self]) {
        check_len("Quat::from_euler_slice", angles.len(), out.len());
        for (o, a) in out.iter_mut().zip(angles) {
            *o = Self::from_euler(convention, *a);
        }
    }

    /// Writes `out[i] = quats[i].to_euler(convention)` ([`to_euler`](Self::to_euler), bit
    /// for bit).
    ///
    /// # Panics
    /// If the slices have different lengths.
    #[inline]
    pub fn to_euler_slice(quats: &[Self], convention: EulerConvention, out: &mut [EulerAngles<T>]) {
        check_len("Quat::to_euler_slice", quats.len(), out.len());
        for (o, q) in out.iter_mut().zip(quats) {
            *o = q.to_euler(convention);
        }
    }
}

impl<T: Real> RotationMatrix<T> {
    /// Rotates every point of the slice in place: `p <- self * p`, exactly as
    /// [`rotate`](Self::rotate) does (the same products and sums, so the same bits).
    #[inline]
    pub fn rotate_slice(&self, points: &mut [Vec3<T>]) {
        apply_in_place(self.as_mat3(), points);
    }

    /// Writes `out[i] = mats[i].to_quat()` ([`to_quat`](Self::to_quat), bit for bit).
    ///
    /// # Panics
    /// If the slices have different lengths.
    #[inline]
    pub fn to_quats(mats: &[Self], out: &mut [Quat<T>]) {
        check_len("RotationMatrix::to_quats", mats.len(), out.len());
        matrices_to_quats(mats, out);
    }

    /// Writes `out[i] = a[i] * b[i]` (first `b[i]`, then `a[i]`), bit for bit.
    ///
    /// # Panics
    /// If the three slices do not all have the same length.
    #[inline]
    pub fn compose_slices(a: &[Self], b: &[Self], out: &mut [Self]) {
        check_len("RotationMatrix::compose_slices", a.len(), out.len());
        check_len("RotationMatrix::compose_slices", b.len(), out.len());
        for ((o, a), b) in out.iter_mut().zip(a).zip(b) {
            *o = *a * *b;
        }
    }
}

impl<T: Real> Mat3<T> {
    /// Multiplies every vector of the slice in place: `v <- self * v`, exactly as
    /// [`mul_vec3`](Self::mul_vec3) does (the same bits).
    #[inline]
    pub fn mul_vec3_slice(&self, vectors: &mut [Vec3<T>]) {
        apply_in_place(self, vectors);
    }
}

impl<T: Real> Mat4<T> {
    /// Transforms every point of the slice in place as [`transform_point`](Self::transform_point)
    /// does (`A p + t`, the matrix taken as affine; the same bits).
    #[inline]
    pub fn transform_point_slice(&self, points: &mut [Vec3<T>]) {
        apply_affine_in_place(&self.linear(), self.translation(), points);
    }
}

#[cfg(feature = "rayon")]
mod par {
    use rayon::prelude::*;

    use super::{apply_in_place, apply_into, check_len, rotate_matrix, PAR_CHUNK};
    use crate::estimation::mean::{
        chordal_add, chordal_block_sum, chordal_check, chordal_finish, CHORDAL_BLOCK,
    };
    use crate::{Error, Quat, Real, Vec3};
    use alloc::vec::Vec;

    impl<T: Real> Quat<T> {
        /// [`rotate_slice`](Self::rotate_slice) on rayon's thread pool, in chunks of
        /// [`PAR_CHUNK`](crate::PAR_CHUNK) points; the same result bit for bit. Worth it from
        /// about a hundred thousand points; below [`PAR_CHUNK`](crate::PAR_CHUNK) it runs on
        /// the calling thread.
        pub fn par_rotate_slice(self, points: &mut [Vec3<T>]) {
            let m = rotate_matrix(self);
            points
                .par_chunks_mut(PAR_CHUNK)
                .for_each(|c| apply_in_place(&m, c));
        }

        /// [`rotate_slice_into`](Self::rotate_slice_into) on rayon's thread pool; the same
        /// result bit for bit.
        ///
        /// # Panics
        /// If the slices have different lengths.
        pub fn par_rotate_slice_into(self, src: &[Vec3<T>], dst: &mut [Vec3<T>]) {
            check_len("Quat::par_rotate_slice_into", src.len(), dst.len());
            let m = rotate_matrix(self);
            dst.par_chunks_mut(PAR_CHUNK)
                .zip(src.par_chunks(PAR_CHUNK))
                .for_each(|(d, s)| apply_into(&m, s, d));
        }

        /// [`from_rotation_vectors`](Self::from_rotation_vectors) on rayon's thread pool, in
        /// chunks of [`PAR_CHUNK`](crate::PAR_CHUNK) rows; the same result bit for bit.
        ///
        /// # Panics
        /// If the slices have different lengths.
        pub fn par_from_rotation_vectors(src: &[Vec3<T>], out: &mut [Self]) {
            check_len("Quat::par_from_rotation_vectors", src.len(), out.len());
            out.par_chunks_mut(PAR_CHUNK)
                .zip(src.par_chunks(PAR_CHUNK))
                .for_each(|(o, s)| Self::from_rotation_vectors(s, o));
        }

        /// [`rotate_each`](Self::rotate_each) on rayon's thread pool; the same result bit for
        /// bit.
        ///
        /// # Panics
        /// If the slices have different lengths.
        pub fn par_rotate_each(rotations: &[Self], points: &mut [Vec3<T>]) {
            check_len("Quat::par_rotate_each", rotations.len(), points.len());
            points
                .par_chunks_mut(PAR_CHUNK)
                .zip(rotations.par_chunks(PAR_CHUNK))
                .for_each(|(p, r)| Self::rotate_each(r, p));
        }

        /// [`chordal_mean`](Self::chordal_mean) with the sums of its blocks of 16384 rotations
        /// computed on rayon's thread pool and added in order; the same result bit for bit,
        /// and the same error (that of the first bad rotation).
        ///
        /// # Errors
        /// As [`chordal_mean`](Self::chordal_mean).
        ///
        /// ```
        /// use versor::Quat;
        /// let q: Vec<_> = (0..40_000).map(|i| Quat::from_rotation_z(1e-5 * i as f64)).collect();
        /// let m = Quat::par_chordal_mean(&q, None).unwrap();
        /// assert_eq!(m, Quat::chordal_mean(&q, None).unwrap());
        /// assert!(m.eq_rotation(Quat::from_rotation_z(1e-5 * 39_999.0 / 2.0), 1e-12));
        /// ```
        pub fn par_chordal_mean(rotations: &[Self], weights: Option<&[T]>) -> Result<Self, Error> {
            let inv_max = chordal_check(rotations, weights)?;
            let sums: Vec<Result<[[T; 4]; 4], Error>> =
                (0..rotations.len().div_ceil(CHORDAL_BLOCK))
                    .into_par_iter()
                    .map(|block| chordal_block_sum(rotations, weights, inv_max, block))
                    .collect();
            let mut m = [[T::ZERO; 4]; 4];
            for sum in sums {
                chordal_add(&mut m, &sum?);
            }
            chordal_finish(m)
        }
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;
    use crate::RotationVector;
    use alloc::{vec, vec::Vec};

    /// The body of [`apply_in_place`] with only the x86-64-v3 (AVX2 + FMA) clone, so that the
    /// AVX2 code is exercised on a machine whose CPU would otherwise get the AVX-512 clone.
    #[multiversion::multiversion(targets("x86_64+avx+avx2+fma"))]
    fn apply_in_place_avx2<T: Real>(m: &Mat3<T>, points: &mut [Vec3<T>]) {
        apply_in_place_portable(m, points);
    }

    /// [`rotation_vectors_to_quats_portable`] with only the x86-64-v3 clone, as
    /// [`apply_in_place_avx2`].
    #[multiversion::multiversion(targets("x86_64+avx+avx2+fma"))]
    fn rotation_vectors_to_quats_avx2<T: Real>(src: &[Vec3<T>], out: &mut [Quat<T>]) {
        rotation_vectors_to_quats_portable(src, out);
    }

    /// Rotation vectors for the exponential map's paths: a scatter of angles up to `4 pi`
    /// (both sides of `pi`, where the kernels' range ends at `theta = 3.1416`, and of `2 pi`),
    /// then every special case of the single-value function (zero, the series threshold,
    /// the end of the kernels' range to the ulp, tiny and subnormal coordinates whose squares
    /// underflow, huge ones whose squares overflow, infinities and NaN), in `T`.
    fn rotation_vectors<T: Real>(n: usize) -> Vec<Vec3<T>> {
        let mut rng = crate::testing::rng::Lcg(17);
        let t = RotationVector::<f64>::series_threshold();
        let end = 2.0 * crate::kernels::trig::SIN_RANGE;
        let mut angles = vec![
            0.0,
            5e-324,
            1e-310,
            1e-300,
            1e-200,
            1e-160,
            1e-154,
            1e-45,
            1e-38,
            1e-30,
            1e-20,
            1e-8,
            t,
            t * (1.0 - 1e-15),
            t * (1.0 + 1e-15),
            0.019,
            0.5,
            1.0,
            3.0,
            core::f64::consts::PI,
            end,
            6.0,
            core::f64::consts::TAU,
            7.0,
            30.0,
            1e10,
            1e19,
            1e20,
            1e38,
            1e39,
            1e150,
            1e154,
            1e155,
            1e200,
            1e300,
            f64::MAX,
            f64::INFINITY,
            f64::NAN,
        ];
        for k in 1..=4 {
            let d = k as f64 * f64::EPSILON;
            angles.extend([end * (1.0 - d), end * (1.0 + d)]);
            angles.extend([
                core::f64::consts::PI * (1.0 - d),
                core::f64::consts::PI * (1.0 + d),
            ]);
        }
        let mut v: Vec<Vec3<T>> = Vec::new();
        for &a in &angles {
            for axis in [
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, -1.0, 0.0),
                Vec3::new(0.6, -0.8, 0.0),
                Vec3::new(0.48, 0.6, -0.64),
            ] {
                let r = axis * a;
                v.push(Vec3::new(
                    T::from_f64(r.x),
                    T::from_f64(r.y),
                    T::from_f64(r.z),
                ));
            }
        }
        v.push(Vec3::new(T::from_f64(-0.0), T::ZERO, T::from_f64(-0.0)));
        v.push(Vec3::new(T::ONE, T::NAN, T::ZERO));
        v.push(Vec3::new(
            T::from_f64(f64::INFINITY),
            T::ONE,
            T::from_f64(-f64::INFINITY),
        ));
        v.push(Vec3::new(
            T::from_f64(f64::MAX),
            T::from_f64(f64::MAX),
            T::ONE,
        ));
        v.push(Vec3::new(T::from_f64(1e-300), T::from_f64(1e300), T::ZERO));
        while v.len() < n {
            let axis = Vec3::new(rng.signed(), rng.signed(), rng.signed());
            let r = axis * (rng.unit() * 4.0 * core::f64::consts::PI / axis.length());
            v.push(Vec3::new(
                T::from_f64(r.x),
                T::from_f64(r.y),
                T::from_f64(r.z),
            ));
        }
        // Interleave the special cases with the scatter, so that they fall in every block and
        // lane position.
        let mut shuffled = v.clone();
        for (i, r) in v.into_iter().enumerate() {
            shuffled[(i * 7919) % n] = r;
        }
        shuffled
    }

    fn bits<T: Real>(q: &[Quat<T>]) -> Vec<[u64; 4]> {
        q.iter()
            .map(|q| q.to_array().map(|c| c.to_f64().to_bits()))
            .collect()
    }

    fn rotation_vectors_are_the_single_value_function<T: Real>() {
        let all = rotation_vectors::<T>(20_011);
        let expected: Vec<Quat<T>> = all.iter().map(|r| Quat::from_rotation_vector(*r)).collect();
        // The special values must reach the fallback: some results are NaN, some exact.
        assert!(expected.iter().any(|q| q.w.is_nan()));
        assert!(expected.contains(&Quat::IDENTITY));
        // Lengths around the block of 256 rows and the vector widths, and the whole set.
        for n in [0, 1, 3, 4, 5, 8, 17, 255, 256, 257, 513, 1000, all.len()] {
            let (src, expected) = (&all[..n], bits(&expected[..n]));
            let run = |f: fn(&[Vec3<T>], &mut [Quat<T>])| {
                let mut out = vec![Quat::new(T::ONE, T::ONE, T::ONE, T::ONE); n];
                f(src, &mut out);
                bits(&out)
            };
            assert_eq!(run(rotation_vectors_to_quats_portable), expected, "n = {n}");
            assert_eq!(run(rotation_vectors_to_quats_avx2), expected, "n = {n}");
            assert_eq!(run(Quat::from_rotation_vectors), expected, "n = {n}");
            #[cfg(feature = "rayon")]
            assert_eq!(run(Quat::par_from_rotation_vectors), expected, "n = {n}");
        }
    }

    #[test]
    fn rotation_vectors_bit_for_bit_f32() {
        rotation_vectors_are_the_single_value_function::<f32>();
    }

    #[test]
    fn rotation_vectors_bit_for_bit_f64() {
        rotation_vectors_are_the_single_value_function::<f64>();
    }

    /// A deterministic scatter of points and a rotation-like matrix (any matrix will do: the
    /// paths must agree bit for bit).
    fn inputs<T: Real>(n: usize) -> (Mat3<T>, Vec<Vec3<T>>) {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            T::from_f64((state >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0)
        };
        let m = Mat3::from_rows_array([
            [next(), next(), next()],
            [next(), next(), next()],
            [next(), next(), next()],
        ]);
        let points = (0..n).map(|_| Vec3::new(next(), next(), next())).collect();
        (m, points)
    }

    fn every_path_gives_the_same_bits<T: Real>() {
        // Lengths around every vector width (4, 8 and 16 lanes), the block of 64 points and
        // their remainders.
        // From 1088 = AHEAD + BLOCK points on, the blocks prefetch.
        for n in [
            0, 1, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 33, 64, 100, 257, 1087, 1088, 3001,
        ] {
            let (m, points) = inputs::<T>(n);
            let mut portable = points.clone();
            apply_in_place_portable(&m, &mut portable);
            for (p, q) in portable.iter().zip(&points) {
                assert_eq!(*p, m.mul_vec3(*q));
            }
            let mut dispatched = points.clone();
            apply_in_place(&m, &mut dispatched);
            assert_eq!(dispatched, portable, "n = {n}");
            let mut avx2 = points.clone();
            apply_in_place_avx2(&m, &mut avx2);
            assert_eq!(avx2, portable, "n = {n}");
            let mut into = vec![Vec3::new(T::ZERO, T::ZERO, T::ZERO); n];
            apply_into(&m, &points, &mut into);
            assert_eq!(into, portable, "n = {n}");
            let t = Vec3::new(T::ONE, -T::HALF, T::TWO);
            let mut affine = points.clone();
            apply_affine_in_place(&m, t, &mut affine);
            let mut affine_portable = points.clone();
            apply_affine_in_place_portable(&m, t, &mut affine_portable);
            assert_eq!(affine, affine_portable, "n = {n}");
        }
    }

    #[test]
    fn dispatched_and_portable_loops_agree_f32() {
        every_path_gives_the_same_bits::<f32>();
    }

    #[test]
    fn dispatched_and_portable_loops_agree_f64() {
        every_path_gives_the_same_bits::<f64>();
    }

    /// The parallel chordal mean adds the same block sums in the same order as the serial one
    /// (three blocks and part of a fourth, with and without weights) and reports the same
    /// first error.
    #[cfg(feature = "rayon")]
    #[test]
    fn par_chordal_mean_is_the_serial_one() {
        use crate::estimation::mean::CHORDAL_BLOCK;
        use crate::Error;
        let (_, points) = inputs::<f64>(3 * CHORDAL_BLOCK + 17);
        let q: Vec<Quat<f64>> = points
            .iter()
            .map(|p| Quat::new(p.x, p.y, p.z, 0.5))
            .collect();
        let w: Vec<f64> = points.iter().map(|p| p.x.abs()).collect();
        for weights in [None, Some(&w[..])] {
            let serial = Quat::chordal_mean(&q, weights).unwrap();
            assert_eq!(Quat::par_chordal_mean(&q, weights), Ok(serial));
        }
        let mut bad = q.clone();
        bad[2 * CHORDAL_BLOCK + 5] = Quat::new(0.0, 0.0, 0.0, 0.0);
        bad[3 * CHORDAL_BLOCK + 1] = Quat::new(f64::NAN, 0.0, 0.0, 1.0);
        let serial = Quat::chordal_mean(&bad, None);
        assert_eq!(serial, Err(Error::ZeroNorm));
        assert_eq!(Quat::par_chordal_mean(&bad, None), serial);
    }
}
