//! Aligning vector sets: Wahba's problem ([`Quat::align_vectors`], Davenport's q-method) and its
//! rigid variant with a translation ([`RigidTransform::align_points`], Kabsch).

use crate::estimation::mean::{check_weights, weight};
use crate::linear::eigen::{quat_k_matrix, sym_eigen4};
use crate::{Error, Mat3, Quat, Real, RigidTransform, Vec3};

/// The result of [`Quat::align_vectors`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment<T> {
    /// The rotation `R` minimising `sum_i w_i |a_i - R b_i|^2` (unit, canonical: `w >= 0`).
    pub rotation: Quat<T>,
    /// The weighted root-mean-square residual `sqrt(sum_i w_i |a_i - R b_i|^2 / sum_i w_i)`.
    pub rms: T,
    /// The root of the weighted sum of squared residuals `sqrt(sum_i w_i |a_i - R b_i|^2)`,
    /// scipy's `rssd` (with the weights as given, not scaled).
    pub rssd: T,
}

/// The result of [`RigidTransform::align_points`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidAlignment<T> {
    /// The transform `X = (R, t)` minimising `sum_i w_i |a_i - (R b_i + t)|^2`.
    pub transform: RigidTransform<T>,
    /// The weighted root-mean-square residual `sqrt(sum_i w_i |a_i - X b_i|^2 / sum_i w_i)`.
    pub rms: T,
    /// `sqrt(sum_i w_i |a_i - X b_i|^2)`.
    pub rssd: T,
}

/// The rotation maximising `tr(B^T R)` for `B = sum_i w_i a_i b_i^T`, where `pair(i)` gives
/// `(w_i, a_i, b_i)` for `i < n` (weights scaled into [0, 1], vectors finite). A closure rather
/// than slices so the rigid variant can centre its points without allocating.
fn wahba<T: Real>(n: usize, pair: impl Fn(usize) -> (T, Vec3<T>, Vec3<T>)) -> Quat<T> {
    // Scale the vectors so that B cannot overflow; a positive scale of B does not change R.
    let (mut sa, mut sb) = (T::ZERO, T::ZERO);
    for i in 0..n {
        let (_, a, b) = pair(i);
        sa = sa.max(a.max_abs_element());
        sb = sb.max(b.max_abs_element());
    }
    if sa == T::ZERO || sb == T::ZERO {
        return Quat::IDENTITY;
    }
    let (ia, ib) = (T::ONE / sa, T::ONE / sb);
    let mut m = Mat3::ZERO;
    let mut effective = 0usize;
    let mut last = 0usize;
    for i in 0..n {
        let (w, a, b) = pair(i);
        let (a, b) = (a * ia, b * ib);
        if w != T::ZERO && a != Vec3::ZERO && b != Vec3::ZERO {
            effective += 1;
            last = i;
        }
        m = m + Mat3::outer(a * w, b);
    }
    if effective == 0 || m == Mat3::ZERO {
        return Quat::IDENTITY;
    }
    if effective == 1 {
        // One pair: the rotation about a is free; take the shortest arc (scipy's choice), an
        // exact half turn for antiparallel vectors.
        let (_, a, b) = pair(last);
        return Quat::from_rotation_arc(b, a).unwrap_or(Quat::IDENTITY);
    }
    // Davenport's K: q^T K q = tr(B^T R(q)).
    let k = quat_k_matrix(&m);
    let (values, vectors) = sym_eigen4(k);
    let mut order = [0usize, 1, 2, 3];
    order.sort_unstable_by(|&i, &j| {
        values[j]
            .partial_cmp(&values[i])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let l = order.map(|i| values[i]);
    // With singular values s1 >= s2 >= s3 of B, the eigenvalues are s1 + s2 + s3', s1 - s2 - s3',
    // -s1 + s2 - s3', -s1 - s2 + s3' (s3' = s3 sign(det B)), so (l1 - l2) + (l3 - l4) = 4 s2 and
    // l1 - l4 = 2 (s1 + s2): rank one exactly when s2 vanishes.
    let rank_one = (l[0] - l[1]) + (l[2] - l[3]) <= T::from_f64(128.0) * T::EPSILON * (l[0] - l[3]);
    if rank_one {
        // B = s1 u v^T: every rotation taking v to u is optimal; take the shortest arc.
        let (mut cu, mut rv) = (m.col(0), m.row(0));
        for j in 1..3 {
            if m.col(j).length_squared() > cu.length_squared() {
                cu = m.col(j);
            }
            if m.row(j).length_squared() > rv.length_squared() {
                rv = m.row(j);
            }
        }
        let v = if cu.dot(m * rv) < T::ZERO { -rv } else { rv };
        if let Ok(q) = Quat::from_rotation_arc(v, cu) {
            return q;
        }
    }
    Quat::from_array(vectors[order[0]])
        .try_normalize()
        .unwrap_or(Quat::IDENTITY)
}

/// Validates the inputs of an alignment; returns `1 / max weight`.
fn check_inputs<T: Real>(a: &[Vec3<T>], b: &[Vec3<T>], weights: Option<&[T]>) -> Result<T, Error> {
    if a.len() != b.len() {
        return Err(Error::LengthMismatch);
    }
    if a.is_empty() {
        return Err(Error::EmptyInput);
    }
    let max = check_weights(a.len(), weights)?;
    if a.iter().chain(b).any(|v| !v.is_finite()) {
        return Err(Error::NonFinite);
    }
    Ok(T::ONE / max)
}

/// `(sqrt(sum w r^2), sqrt(sum w r^2 / sum w))` for the residuals `r_i = a_i - f(b_i)` and the
/// weights as given (`inv_max` is one over the largest), computed with the residuals scaled by
/// their largest coordinate and the weights by theirs, so that no square overflows or
/// underflows.
fn residuals<T: Real>(
    a: &[Vec3<T>],
    b: &[Vec3<T>],
    weights: Option<&[T]>,
    inv_max: T,
    f: impl Fn(Vec3<T>) -> Vec3<T>,
) -> (T, T) {
    let mut scale = T::ZERO;
    for i in 0..a.len() {
        scale = scale.max((a[i] - f(b[i])).max_abs_element());
    }
    if scale == T::ZERO || !scale.is_finite() {
        return (scale, scale);
    }
    let inv = T::ONE / scale;
    let (mut ssd, mut total) = (T::ZERO, T::ZERO);
    for i in 0..a.len() {
        let w = weight(weights, i, inv_max);
        ssd += w * ((a[i] - f(b[i])) * inv).length_squared();
        total += w;
    }
    let rssd = scale * ssd.sqrt() / inv_max.sqrt();
    (rssd, scale * (ssd / total).sqrt())
}

impl<T: Real> Quat<T> {
    /// The rotation that best maps the vectors `b_i` onto the `a_i`: Wahba's problem,
    /// `R = argmin sum_i w_i |a_i - R b_i|^2`, so `a ~ R b` (scipy's `align_vectors(a, b)`).
    ///
    /// Method: Davenport's q-method (Markley 1988, "Attitude determination using vector
    /// observations and the singular value decomposition", J. Astronaut. Sci. 36(3), sets the
    /// problem up with `B = sum_i w_i a_i b_i^T`; Davenport's `K` matrix has `q^T K q =
    /// tr(B^T R(q))`, so the optimal quaternion is the eigenvector of its largest eigenvalue,
    /// found by a cyclic Jacobi iteration). This is equivalent to the Kabsch (1976) SVD
    /// solution with its determinant correction, and accurate to a few ulps when the problem is
    /// well conditioned (the error grows as `eps / (s2 + s3 sign(det B))` for singular values
    /// `s1 >= s2 >= s3` of `B`). The vectors' lengths act as weights, as in scipy; the vectors
    /// are scaled internally so that huge or tiny inputs do not overflow.
    ///
    /// Degenerate inputs have documented answers instead of arbitrary ones:
    ///
    /// - one pair (more exactly, one pair with non-zero weight and non-zero vectors): the
    ///   rotation about `a` is free, and the shortest arc from `b` to `a` is returned
    ///   ([`Quat::from_rotation_arc`], as scipy does); antiparallel vectors give an exact half
    ///   turn, never the identity (scipy issue #20660);
    /// - all pairs along one line (`B` of rank one, `s2 <= 64 eps s1`): again the shortest arc
    ///   taking the common direction of the `b_i` to that of the `a_i`;
    /// - `B = 0` (all vectors or weights zero, or contributions that cancel): every rotation is
    ///   equally good and the identity is returned;
    /// - `s2 + s3 sign(det B) = 0` otherwise (mirror-symmetric data): the minimiser is not
    ///   unique and one of them is returned.
    ///
    /// The residuals are computed directly (not from the eigenvalue, which would cancel). For
    /// a single pair the residual is `| |a| - |b| |`, where scipy reports 0.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `a`, `b` (and `weights`) differ in length;
    /// [`Error::EmptyInput`] without pairs; [`Error::NonFinite`] for a NaN or infinite number;
    /// [`Error::NegativeWeight`] or [`Error::ZeroWeights`] for bad weights.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let r = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.8).unwrap();
    /// let b = [Vec3::X, Vec3::Y, Vec3::new(0.0, 1.0, 1.0)];
    /// let a = b.map(|v| r * v);
    /// let fit = Quat::align_vectors(&a, &b, None).unwrap();
    /// assert!(fit.rotation.eq_rotation(r, 1e-15) && fit.rms < 1e-15);
    /// // One antiparallel pair: an exact half turn.
    /// let h = Quat::align_vectors(&[-Vec3::Z], &[Vec3::Z], None).unwrap();
    /// assert_eq!(h.rotation.w, 0.0);
    /// assert!((h.rotation * Vec3::<f64>::Z).max_abs_diff(-Vec3::Z) < 1e-16);
    /// ```
    pub fn align_vectors(
        a: &[Vec3<T>],
        b: &[Vec3<T>],
        weights: Option<&[T]>,
    ) -> Result<Alignment<T>, Error> {
        let inv_max = check_inputs(a, b, weights)?;
        let rotation = wahba(a.len(), |i| (weight(weights, i, inv_max), a[i], b[i])).canonical();
        let (rssd, rms) = residuals(a, b, weights, inv_max, |v| rotation.rotate(v));
        Ok(Alignment {
            rotation,
            rms,
            rssd,
        })
    }
}

impl<T: Real> RigidTransform<T> {
    /// The rigid transform that best maps the points `b_i` onto the `a_i`:
    /// `X = (R, t) = argmin sum_i w_i |a_i - (R b_i + t)|^2` (Kabsch 1976, "A solution for the
    /// best rotation to relate two sets of vectors", Acta Cryst. A32, with weights).
    ///
    /// The weighted centroids `a0 = sum w_i a_i / sum w_i` and `b0` are removed, the rotation
    /// aligns the centred points ([`Quat::align_vectors`], with its documented degenerate
    /// cases), and `t = a0 - R b0`. One point pair gives the identity rotation and the
    /// translation `a - b`; two pairs (or collinear points) give the shortest-arc rotation
    /// between the lines.
    ///
    /// # Errors
    /// As [`Quat::align_vectors`].
    ///
    /// ```
    /// use versor::{Quat, RigidTransform, Vec3};
    /// let x = RigidTransform::new(Quat::from_rotation_y(0.5), Vec3::new(1.0, -2.0, 0.5));
    /// let b = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
    /// let a = b.map(|p| x * p);
    /// let fit = RigidTransform::align_points(&a, &b, None).unwrap();
    /// assert!(fit.transform.max_abs_diff(&x) < 1e-15 && fit.rms < 1e-15);
    /// ```
    pub fn align_points(
        a: &[Vec3<T>],
        b: &[Vec3<T>],
        weights: Option<&[T]>,
    ) -> Result<RigidAlignment<T>, Error> {
        let inv_max = check_inputs(a, b, weights)?;
        let (mut ca, mut cb, mut total) = (Vec3::ZERO, Vec3::ZERO, T::ZERO);
        for i in 0..a.len() {
            let w = weight(weights, i, inv_max);
            ca += a[i] * w;
            cb += b[i] * w;
            total += w;
        }
        let (ca, cb) = (ca / total, cb / total);
        let centred = |i| (weight(weights, i, inv_max), a[i] - ca, b[i] - cb);
        let rotation = wahba(a.len(), centred).canonical();
        let transform = RigidTransform::new(rotation, ca - rotation.rotate(cb));
        let (rssd, rms) = residuals(a, b, weights, inv_max, |p| transform.transform_point(p));
        Ok(RigidAlignment {
            transform,
            rms,
            rssd,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn antiparallel_single_pair_is_a_half_turn() {
        for (a, b) in [
            (Vec3::X, -Vec3::X),
            (Vec3::new(1.0, 2.0, 3.0f64), Vec3::new(-2.0, -4.0, -6.0)),
        ] {
            let fit = Quat::align_vectors(&[a], &[b], Some(&[2.5])).unwrap();
            assert_eq!(fit.rotation.w, 0.0, "{a:?}");
            let r = fit.rotation.rotate(b.normalize());
            assert!(r.max_abs_diff(a.normalize()) < 8.0 * f64::EPSILON, "{r:?}");
        }
    }

    #[test]
    fn named_errors() {
        let v = [Vec3::<f64>::X];
        assert_eq!(
            Quat::align_vectors(&v, &[], None).unwrap_err(),
            Error::LengthMismatch
        );
        assert_eq!(
            Quat::<f64>::align_vectors(&[], &[], None).unwrap_err(),
            Error::EmptyInput
        );
        assert_eq!(
            Quat::align_vectors(&[Vec3::new(f64::NAN, 0.0, 0.0)], &v, None).unwrap_err(),
            Error::NonFinite
        );
        assert_eq!(
            Quat::align_vectors(&v, &v, Some(&[0.0])).unwrap_err(),
            Error::ZeroWeights
        );
    }

    #[test]
    fn zero_data_gives_identity() {
        let z = [Vec3::<f64>::ZERO; 3];
        let fit = Quat::align_vectors(&z, &z, None).unwrap();
        assert_eq!(fit.rotation, Quat::IDENTITY);
        assert_eq!(fit.rms, 0.0);
        let one = RigidTransform::align_points(&[Vec3::X], &[Vec3::Y], None).unwrap();
        assert_eq!(one.transform.rotation, Quat::IDENTITY);
        assert_eq!(one.transform.translation, Vec3::new(1.0, -1.0, 0.0));
    }
}
