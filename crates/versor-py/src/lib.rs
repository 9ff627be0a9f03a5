//! The native half of the `versor` Python package: batch kernels over contiguous `(N, k)`
//! float64 arrays, each a loop over versor's public functions, with the GIL released and, for
//! long batches, the rows split over rayon's thread pool.
//!
//! The Python front-end (`python/versor/transform/`) does the argument handling, the shapes
//! and the messages; every function here takes flat row arrays (quaternions `(N, 4)` scalar
//! last, matrices `(N, 9)` row-major, vectors `(N, 3)`) and checks their shapes itself, so a
//! wrong call raises `ValueError` instead of panicking. Quaternion signs follow scipy's
//! formulas wherever scipy is not canonical (see `scipy_sign`).

use numpy::ndarray::{Array1, Array2};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use versor::{EulerConvention, Mat3, Quat, RotationMatrix, Vec3};

/// Rows per rayon task; shorter batches run on the calling thread.
const PAR_ROWS: usize = 1 << 14;

/// Batches of at least this many rows run with the GIL released (for shorter ones releasing
/// and re-taking it costs more than it lets other threads do).
const GIL_ROWS: usize = 1 << 10;

/// The rows of a contiguous `(N, K)` array as fixed-size arrays.
fn rows<'a, const K: usize>(
    a: &'a PyReadonlyArray2<'_, f64>,
    name: &str,
) -> PyResult<&'a [[f64; K]]> {
    let shape = a.shape();
    if shape[1] != K {
        return Err(PyValueError::new_err(format!(
            "Expected `{name}` to have shape (N, {K}), got {shape:?}."
        )));
    }
    let flat = a
        .as_slice()
        .map_err(|_| PyValueError::new_err(format!("`{name}` must be C-contiguous.")))?;
    Ok(bytemuck::cast_slice(flat))
}

/// A contiguous 1-D array as a slice.
fn slice1<'a>(a: &'a PyReadonlyArray1<'_, f64>, name: &str) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| PyValueError::new_err(format!("`{name}` must be C-contiguous.")))
}

/// `out[i] = f(i)` for every row, in parallel for long batches.
fn fill<const O: usize>(out: &mut [[f64; O]], f: impl Fn(usize) -> [f64; O] + Sync) {
    if out.len() < PAR_ROWS {
        for (i, o) in out.iter_mut().enumerate() {
            *o = f(i);
        }
    } else {
        out.par_chunks_mut(PAR_ROWS)
            .enumerate()
            .for_each(|(c, chunk)| {
                for (j, o) in chunk.iter_mut().enumerate() {
                    *o = f(c * PAR_ROWS + j);
                }
            });
    }
}

/// Fills a fresh numpy array with rows of width `O` (`out[i] = f(i)`), the GIL released for
/// long batches.
///
/// The array is numpy's own allocation, which asks the kernel for huge pages for large
/// buffers; a `Vec` handed to numpy would take a page fault every 4 KiB.
fn fill_array<'py, D: numpy::ndarray::Dimension, const O: usize>(
    py: Python<'py>,
    out: Bound<'py, numpy::PyArray<f64, D>>,
    f: impl Fn(usize) -> [f64; O] + Sync + Send,
) -> Bound<'py, numpy::PyArray<f64, D>> {
    {
        let mut rw = out.readwrite();
        let flat: &mut [[f64; O]] =
            bytemuck::cast_slice_mut(rw.as_slice_mut().expect("a fresh array is C-contiguous"));
        if flat.len() < GIL_ROWS {
            fill(flat, f);
        } else {
            py.detach(|| fill(flat, f));
        }
    }
    out
}

/// `n` rows of width `O`, `out[i] = f(i)`, as an `(n, O)` array.
fn batch<'py, const O: usize>(
    py: Python<'py>,
    n: usize,
    f: impl Fn(usize) -> [f64; O] + Sync + Send,
) -> Bound<'py, PyArray2<f64>> {
    fill_array(py, PyArray2::zeros(py, [n, O], false), f)
}

/// One value per row, as an `(n,)` array.
fn batch1<'py>(
    py: Python<'py>,
    n: usize,
    f: impl Fn(usize) -> f64 + Sync + Send,
) -> Bound<'py, PyArray1<f64>> {
    fill_array(py, PyArray1::zeros(py, [n], false), |i| [f(i)])
}

fn quat(r: &[f64; 4]) -> Quat<f64> {
    Quat::new(r[0], r[1], r[2], r[3])
}

fn arr(q: Quat<f64>) -> [f64; 4] {
    [q.x, q.y, q.z, q.w]
}

/// A rotation matrix's elements, row-major.
fn rows_of(m: &RotationMatrix<f64>) -> [f64; 9] {
    let r = m.as_mat3().to_rows_array();
    [
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    ]
}

fn vec3(r: &[f64; 3]) -> Vec3<f64> {
    Vec3::new(r[0], r[1], r[2])
}

/// The length of a broadcast between row counts `n` and `m` (equal, or one of them 1).
fn broadcast_len(n: usize, m: usize) -> PyResult<usize> {
    if n == m || m == 1 {
        Ok(n)
    } else if n == 1 {
        Ok(m)
    } else {
        Err(PyValueError::new_err(format!(
            "Cannot broadcast {n} rows to {m} rows."
        )))
    }
}

/// Index `i` of a broadcast operand with `n` rows.
#[inline(always)]
fn bi(i: usize, n: usize) -> usize {
    if n == 1 {
        0
    } else {
        i
    }
}

/// `q / |q|`, the quaternion norm computed as numpy does (`sqrt` of the sum of squares).
#[inline(always)]
fn normalized(q: [f64; 4]) -> [f64; 4] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    q.map(|c| c / n)
}

/// scipy's sign for a rotation given by its matrix `m` (row-major): the quaternion component
/// that `scipy.spatial.transform.Rotation.from_matrix` solves for (the largest of `m00`, `m11`,
/// `m22` and the trace, first among ties, picks `x`, `y`, `z` or `w`) is positive, so `q` or
/// `-q` is returned accordingly.
#[inline(always)]
fn scipy_sign(m: &[f64; 9], q: [f64; 4]) -> [f64; 4] {
    let decision = [m[0], m[4], m[8], m[0] + m[4] + m[8]];
    let mut choice = 0;
    for k in 1..4 {
        if decision[k] > decision[choice] {
            choice = k;
        }
    }
    if q[choice] < 0.0 {
        q.map(|c| -c)
    } else {
        q
    }
}

/// A row-major 3x3 as a [`Mat3`].
fn mat(r: &[f64; 9]) -> Mat3<f64> {
    Mat3::from_cols(
        Vec3::new(r[0], r[3], r[6]),
        Vec3::new(r[1], r[4], r[7]),
        Vec3::new(r[2], r[5], r[8]),
    )
}

/// The determinant of a row-major 3x3 matrix with finite elements, as scipy's sign test needs
/// it: the plain cofactor formula, and where that overflows (elements near 1e103 and beyond
/// give `inf - inf = NaN`), the same formula on the matrix scaled by a power of two that
/// brings its largest element to [1, 2), which keeps the sign. An underflow to zero is kept,
/// as scipy's `np.linalg.det` also gives zero there.
fn determinant(r: &[f64; 9]) -> f64 {
    let d = mat(r).determinant();
    if d.is_finite() {
        return d;
    }
    let big = r.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let scale = (-(big.log2().floor())).exp2();
    mat(&r.map(|c| c * scale)).determinant()
}

/// scipy's `from_matrix` for one matrix with a positive determinant: orthogonal matrices (to
/// scipy's tolerance: every element of `m m^T` within `1e-12 + 1e-5 |I|` of the identity's)
/// through [`RotationMatrix::to_quat`], others through their nearest rotation
/// ([`RotationMatrix::from_mat3_nearest`], the SVD solution scipy uses); scipy's sign.
fn scipy_matrix_quat(r: &[f64; 9], assume_valid: bool) -> [f64; 4] {
    let a = mat(r);
    let orthogonal = assume_valid || {
        let g = a * a.transpose();
        (0..9).all(|k| {
            let e = if k % 4 == 0 { 1.0 } else { 0.0 };
            (g.get(k / 3, k % 3) - e).abs() <= 1e-12 + 1e-5 * e
        })
    };
    let rm = if orthogonal {
        // Any finite matrix passes an infinite tolerance; the checks above are scipy's.
        RotationMatrix::from_mat3_with_tolerance(a, f64::INFINITY)
    } else {
        RotationMatrix::from_mat3_nearest(a)
    };
    match rm {
        Ok(rm) if orthogonal => scipy_sign(r, arr(rm.to_quat())),
        Ok(rm) => scipy_sign(&rows_of(&rm), arr(rm.to_quat())),
        Err(_) => [f64::NAN; 4],
    }
}

/// Normalises quaternions (rows `x, y, z, w`).
///
/// # Errors
/// `ValueError` (scipy's message) if any quaternion has zero or NaN norm.
#[pyfunction]
pub fn quat_normalize<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    let bad = Flag::new();
    let out = batch(py, q.len(), |i| {
        let r = q[i];
        let n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
        // Zero and NaN norms, as scipy's check.
        if n2.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
            bad.set(i);
        }
        normalized(r)
    });
    if bad.get().is_some() {
        return Err(PyValueError::new_err(
            "Found zero norm quaternions in `quat`.",
        ));
    }
    Ok(out)
}

/// The first row index at which a check failed, recorded from parallel loops.
struct Flag(AtomicUsize);

impl Flag {
    fn new() -> Self {
        Self(AtomicUsize::new(usize::MAX))
    }

    fn set(&self, i: usize) {
        self.0.fetch_min(i, Ordering::Relaxed);
    }

    fn get(&self) -> Option<usize> {
        let i = self.0.load(Ordering::Relaxed);
        (i != usize::MAX).then_some(i)
    }
}

/// Rotation matrices `(N, 3, 3)` of unit quaternions, by [`Quat::to_rotation_matrix`].
#[pyfunction]
pub fn quat_to_matrix<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    let n = q.len();
    Ok(fill_array(py, PyArray3::zeros(py, [n, 3, 3], false), |i| {
        rows_of(&quat(&q[i]).to_rotation_matrix())
    }))
}

/// The error for a matrix with a NaN or infinite element (scipy's SVD fails on NaN and does
/// not return on infinity).
fn non_finite_matrix(i: usize) -> PyErr {
    PyValueError::new_err(format!("Found non-finite elements in rotation matrix {i}."))
}

/// Quaternions of matrices (rows of 9, row-major) with scipy's sign (`scipy_sign`).
///
/// # Errors
/// `ValueError` for a matrix with a NaN or infinite element.
///
/// Unless `assume_valid`, a matrix with a non-positive determinant is reported by its index
/// (the second result, -1 when there is none; the front-end raises scipy's `ValueError`), and
/// a matrix that is not orthogonal to scipy's tolerance (every element of `m m^T` within
/// `1e-12 + 1e-5 |I|` of the identity's) is replaced by its nearest rotation
/// ([`RotationMatrix::from_mat3_nearest`], the SVD solution scipy uses). Orthogonal matrices
/// go through [`RotationMatrix::to_quat`].
#[pyfunction]
pub fn matrix_to_quat<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
    assume_valid: bool,
) -> PyResult<(Bound<'py, PyArray2<f64>>, i64)> {
    let m = rows::<9>(&m, "matrix")?;
    let (non_finite, bad_det) = (Flag::new(), Flag::new());
    let out = batch(py, m.len(), |i| {
        let r = &m[i];
        if r.iter().any(|c| !c.is_finite()) {
            non_finite.set(i);
            return [f64::NAN; 4];
        }
        if !assume_valid && !(determinant(r) > 0.0) {
            bad_det.set(i);
            return [f64::NAN; 4];
        }
        scipy_matrix_quat(r, assume_valid)
    });
    if let Some(i) = non_finite.get() {
        return Err(non_finite_matrix(i));
    }
    Ok((out, bad_det.get().map_or(-1, |i| i as i64)))
}

/// Quaternions of rotation vectors scaled by `scale` (1, or pi/180 for degrees), by
/// [`Quat::from_rotation_vector`] (`w = cos(|r|/2)`, negative beyond a half turn, as scipy).
#[pyfunction]
pub fn rotvec_to_quat<'py>(
    py: Python<'py>,
    v: PyReadonlyArray2<'py, f64>,
    scale: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let v = rows::<3>(&v, "rotvec")?;
    Ok(batch(py, v.len(), |i| {
        arr(Quat::from_rotation_vector(vec3(&v[i]) * scale))
    }))
}

/// Rotation vectors (`|r| <= pi`) of unit quaternions, scaled by `scale`, by
/// [`Quat::to_rotation_vector`].
#[pyfunction]
pub fn quat_to_rotvec<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    scale: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    Ok(batch(py, q.len(), |i| {
        let r = quat(&q[i]).to_rotation_vector().r * scale;
        [r.x, r.y, r.z]
    }))
}

/// A three-axis convention for scipy's sequence `seq` (one to three letters, all lower case
/// for extrinsic or all upper case for intrinsic, consecutive axes distinct, checked by the
/// front-end): shorter sequences are padded with axes whose angles are zero.
fn convention(seq: &str) -> PyResult<EulerConvention> {
    let bad = || PyValueError::new_err(format!("Invalid Euler sequence {seq:?}."));
    let lower = seq.to_ascii_lowercase();
    let mut s: Vec<char> = lower.chars().collect();
    if s.is_empty() || s.len() > 3 || s.iter().any(|c| !"xyz".contains(*c)) {
        return Err(bad());
    }
    while s.len() < 3 {
        let last = s[s.len() - 1];
        let next = "xyz".chars().find(|c| *c != last).ok_or_else(bad)?;
        s.push(next);
    }
    let name: String = if seq.chars().all(|c| c.is_ascii_uppercase()) {
        s.iter().collect::<String>().to_ascii_uppercase()
    } else {
        s.iter().collect()
    };
    name.parse().map_err(|_| bad())
}

/// Quaternions of Euler angles `(N, k)` (`k` = the length of `seq`) scaled by `scale`, by
/// [`Quat::from_euler`]: the product of the axis quaternions, with the sign of that formula.
#[pyfunction]
pub fn euler_to_quat<'py>(
    py: Python<'py>,
    seq: &str,
    angles: PyReadonlyArray2<'py, f64>,
    scale: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let conv = convention(seq)?;
    let k = seq.len();
    if angles.shape()[1] != k {
        return Err(PyValueError::new_err("angles do not match the sequence"));
    }
    let a = angles
        .as_slice()
        .map_err(|_| PyValueError::new_err("`angles` must be C-contiguous."))?;
    let n = angles.shape()[0];
    Ok(batch(py, n, |i| {
        let mut t = [0.0; 3];
        for j in 0..k {
            t[j] = a[i * k + j] * scale;
        }
        arr(Quat::from_euler(conv, t))
    }))
}

/// Euler angles of unit quaternions in the three-axis sequence `seq`, scaled by `scale`, by
/// [`Quat::to_euler`], with the number of rotations within 1e-7 of gimbal lock (where scipy
/// warns). Angles are in scipy's ranges: first and third in [-pi, pi) (versor's +pi is
/// reported as -pi), middle in [-pi/2, pi/2] or [0, pi].
#[pyfunction]
pub fn quat_to_euler<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    seq: &str,
    scale: f64,
) -> PyResult<(Bound<'py, PyArray2<f64>>, usize)> {
    let q = rows::<4>(&q, "quat")?;
    if seq.len() != 3 {
        return Err(PyValueError::new_err(format!(
            "Expected 3 axes, got {seq}."
        )));
    }
    let conv = convention(seq)?;
    let proper = seq.as_bytes()[0].eq_ignore_ascii_case(&seq.as_bytes()[2]);
    let (pi, half) = (core::f64::consts::PI, core::f64::consts::FRAC_PI_2);
    let locked = AtomicUsize::new(0);
    // scipy's ranges: versor's +pi for the outer angles is scipy's -pi.
    let wrap = |x: f64| if x >= pi { x - 2.0 * pi } else { x };
    let out = batch(py, q.len(), |i| {
        let [a, b, c] = quat(&q[i]).to_euler(conv).angles;
        let near = if proper {
            b.abs() <= 1e-7 || (b - pi).abs() <= 1e-7
        } else {
            (b.abs() - half).abs() <= 1e-7
        };
        if near {
            locked.fetch_add(1, Ordering::Relaxed);
        }
        [wrap(a) * scale, b * scale, wrap(c) * scale]
    });
    Ok((out, locked.into_inner()))
}

/// Hamilton products `p * q`, normalised, broadcasting a single row against many.
#[pyfunction]
pub fn quat_compose<'py>(
    py: Python<'py>,
    p: PyReadonlyArray2<'py, f64>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (p, q) = (rows::<4>(&p, "p")?, rows::<4>(&q, "q")?);
    let n = broadcast_len(p.len(), q.len())?;
    Ok(batch(py, n, |i| {
        normalized(arr(quat(&p[bi(i, p.len())]) * quat(&q[bi(i, q.len())])))
    }))
}

/// Rotated vectors `q v q*` (or `q* v q` when `inverse`), broadcasting a single rotation or a
/// single vector.
#[pyfunction]
pub fn quat_apply<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    v: PyReadonlyArray2<'py, f64>,
    inverse: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (q, v) = (rows::<4>(&q, "quat")?, rows::<3>(&v, "vectors")?);
    let n = broadcast_len(q.len(), v.len())?;
    if q.len() == 1 {
        // One rotation: its matrix once, as scipy (and as fast as a product can be).
        let mut r = quat(&q[0]);
        if inverse {
            r = r.conjugate();
        }
        let m = r.to_rotation_matrix();
        return Ok(batch(py, n, |i| {
            let o = m * vec3(&v[bi(i, v.len())]);
            [o.x, o.y, o.z]
        }));
    }
    Ok(batch(py, n, |i| {
        let mut r = quat(&q[i]);
        if inverse {
            r = r.conjugate();
        }
        let o = r.to_rotation_matrix() * vec3(&v[bi(i, v.len())]);
        [o.x, o.y, o.z]
    }))
}

/// Conjugates (the inverse rotations).
#[pyfunction]
pub fn quat_inv<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    Ok(batch(py, q.len(), |i| arr(quat(&q[i]).conjugate())))
}

/// Rotation angles in [0, pi], by [`Quat::angle`].
#[pyfunction]
pub fn quat_magnitude<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    Ok(batch1(py, q.len(), |i| quat(&q[i]).angle()))
}

/// The angles of `q * p^-1` (scipy's `approx_equal` measure), broadcasting.
#[pyfunction]
pub fn quat_angle_between<'py>(
    py: Python<'py>,
    p: PyReadonlyArray2<'py, f64>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (p, q) = (rows::<4>(&p, "p")?, rows::<4>(&q, "q")?);
    let n = broadcast_len(p.len(), q.len())?;
    Ok(batch1(py, n, |i| {
        (quat(&q[bi(i, q.len())]) * quat(&p[bi(i, p.len())]).conjugate()).angle()
    }))
}

/// `q^n` as `exp(n log q)`: the rotation vector scaled by `n` (scipy's definition).
#[pyfunction]
pub fn quat_pow<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    n: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    Ok(batch(py, q.len(), |i| {
        arr(Quat::from_rotation_vector(
            quat(&q[i]).to_rotation_vector().r * n,
        ))
    }))
}

/// Chordal means of `groups` consecutive groups of equal size, optionally weighted, by
/// [`Quat::chordal_mean`].
///
/// # Errors
/// `ValueError` for versor's errors (empty groups, non-finite input, negative weights).
#[pyfunction]
#[pyo3(signature = (q, groups, weights=None))]
pub fn quat_mean<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    groups: usize,
    weights: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    let w = match &weights {
        Some(w) => Some(slice1(w, "weights")?),
        None => None,
    };
    if groups == 0 || q.len() % groups != 0 || w.is_some_and(|w| w.len() != q.len()) {
        return Err(PyValueError::new_err("mean: inconsistent group sizes"));
    }
    let k = q.len() / groups;
    let quats: Vec<Quat<f64>> = q.iter().map(quat).collect();
    let means: Vec<Result<[f64; 4], versor::Error>> = py.detach(|| {
        (0..groups)
            .map(|g| {
                let ws = w.map(|w| &w[g * k..(g + 1) * k]);
                let all_zero = ws.is_some_and(|ws| ws.iter().all(|&x| x == 0.0));
                if all_zero {
                    // scipy's eigenvector of the zero matrix.
                    return Ok([0.0, 0.0, 0.0, 1.0]);
                }
                Quat::chordal_mean(&quats[g * k..(g + 1) * k], ws).map(arr)
            })
            .collect()
    });
    let mut flat = Vec::with_capacity(groups * 4);
    for m in means {
        flat.extend_from_slice(&m.map_err(|e| PyValueError::new_err(e.to_string()))?);
    }
    Ok(Array2::from_shape_vec((groups, 4), flat)
        .expect("4 groups elements")
        .into_pyarray(py))
}

/// Spherical linear interpolation along a keyframe sequence: for each time `t`, the segment
/// `i` with `times[i] <= t <= times[i+1]` (the first one for `t = times[0]`) and
/// `keys[i].slerp(keys[i+1], alpha)` ([`Quat::slerp`], the shorter arc, which is scipy's
/// `keys[i] * exp(alpha log(keys[i]^-1 keys[i+1]))` with its sign). Times outside the keys'
/// range give NaN rows (the front-end raises before calling).
#[pyfunction]
pub fn slerp_eval<'py>(
    py: Python<'py>,
    keys: PyReadonlyArray2<'py, f64>,
    times: PyReadonlyArray1<'py, f64>,
    t: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let keys = rows::<4>(&keys, "keys")?;
    let times = slice1(&times, "times")?;
    let t = slice1(&t, "t")?;
    if times.len() != keys.len() || keys.len() < 2 {
        return Err(PyValueError::new_err(
            "slerp: keys and times differ in length",
        ));
    }
    let last = times.len() - 1;
    Ok(batch(py, t.len(), |j| {
        let tj = t[j];
        if !(tj >= times[0] && tj <= times[last]) {
            return [f64::NAN; 4];
        }
        // The segment: the last key time strictly below t (or the first segment).
        let i = times
            .partition_point(|&x| x < tj)
            .saturating_sub(1)
            .min(last - 1);
        let alpha = (tj - times[i]) / (times[i + 1] - times[i]);
        arr(quat(&keys[i]).slerp(quat(&keys[i + 1]), alpha))
    }))
}

/// The rotation best mapping vectors `b` onto `a` (Wahba's problem, [`Quat::align_vectors`]),
/// with scipy's sign (`scipy_sign` of its matrix) and the root sum of squared distances.
///
/// # Errors
/// `ValueError` for versor's errors (non-finite input, bad weights).
#[pyfunction]
#[pyo3(signature = (a, b, weights=None))]
pub fn align_vectors<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
    weights: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, f64)> {
    let a: Vec<Vec3<f64>> = rows::<3>(&a, "a")?.iter().map(vec3).collect();
    let b: Vec<Vec3<f64>> = rows::<3>(&b, "b")?.iter().map(vec3).collect();
    let w = match &weights {
        Some(w) => Some(slice1(w, "weights")?),
        None => None,
    };
    let fit = py
        .detach(|| Quat::align_vectors(&a, &b, w))
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let q = arr(fit.rotation);
    let q = scipy_sign(&rows_of(&fit.rotation.to_rotation_matrix()), q);
    Ok((Array1::from_vec(q.to_vec()).into_pyarray(py), fit.rssd))
}

/// The elements of a rotation group (scipy's `Rotation.create_group`) in scipy's order and
/// sign, by [`versor::SymmetryGroup::elements`] (whose D_n cyclic part has C_n's signs, where
/// scipy's has `w >= 0`): `kind` is `"I"`, `"O"`, `"T"`, `"C"` or `"D"`, `n` the
/// order of the cyclic part (ignored for I, O, T), `axis` 0, 1 or 2 for x, y, z.
///
/// # Errors
/// `ValueError` for an unknown kind, `n = 0` or an axis outside 0..3.
#[pyfunction]
pub fn group_elements<'py>(
    py: Python<'py>,
    kind: &str,
    n: u32,
    axis: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let axis = [versor::Axis::X, versor::Axis::Y, versor::Axis::Z]
        .get(axis)
        .copied()
        .ok_or_else(|| PyValueError::new_err("`axis` must be one of x, y, z, X, Y, Z"))?;
    let group = match kind {
        "I" => versor::SymmetryGroup::Icosahedral,
        "O" => versor::SymmetryGroup::Octahedral,
        "T" => versor::SymmetryGroup::Tetrahedral,
        "C" => versor::SymmetryGroup::Cyclic { n, axis },
        "D" => versor::SymmetryGroup::Dihedral { n, axis },
        _ => {
            return Err(PyValueError::new_err(
                "`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'",
            ))
        }
    };
    let mut el = group
        .elements::<f64>()
        .map_err(|_| PyValueError::new_err("Group order must be positive"))?;
    if let versor::SymmetryGroup::Dihedral { n, .. } = group {
        // scipy's D_n lists its cyclic part with w >= 0 (unlike its C_n, which versor's
        // elements follow for both): the rotations k > n/2 come negated.
        for q in el.iter_mut().take(n as usize) {
            if q.w < 0.0 {
                *q = -*q;
            }
        }
    }
    Ok(batch(py, el.len(), |i| arr(el[i])))
}

/// scipy's `Rotation.reduce`: for each rotation `p`, the pair `(l, r)` from `left` and
/// `right` giving the smallest `l p r`, chosen by [`Quat::reduce`], and the product
/// `l p r` itself with the sign of the product (scipy does not make it canonical).
///
/// # Errors
/// `ValueError` if `left` or `right` is empty.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn quat_reduce<'py>(
    py: Python<'py>,
    p: PyReadonlyArray2<'py, f64>,
    left: PyReadonlyArray2<'py, f64>,
    right: PyReadonlyArray2<'py, f64>,
) -> PyResult<(
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i64>>,
    Bound<'py, PyArray1<i64>>,
)> {
    let p = rows::<4>(&p, "quat")?;
    let left: Vec<Quat<f64>> = rows::<4>(&left, "left")?.iter().map(quat).collect();
    let right: Vec<Quat<f64>> = rows::<4>(&right, "right")?.iter().map(quat).collect();
    if left.is_empty() || right.is_empty() {
        return Err(PyValueError::new_err(
            "`left` and `right` must not be empty.",
        ));
    }
    let (left, right) = (&left, &right);
    let one = |r: &[f64; 4]| {
        let pq = quat(r);
        let red = pq.reduce(left, right).expect("non-empty groups");
        let q = normalized(arr(left[red.left] * (pq * right[red.right])));
        (q, red.left as i64, red.right as i64)
    };
    let res: Vec<([f64; 4], i64, i64)> = if p.len() < GIL_ROWS {
        p.iter().map(one).collect()
    } else {
        py.detach(|| p.par_iter().map(one).collect())
    };
    let flat: Vec<f64> = res.iter().flat_map(|r| r.0).collect();
    let out = Array2::from_shape_vec((res.len(), 4), flat)
        .expect("4 per row")
        .into_pyarray(py);
    let li: Vec<i64> = res.iter().map(|r| r.1).collect();
    let ri: Vec<i64> = res.iter().map(|r| r.2).collect();
    Ok((out, li.into_pyarray(py), ri.into_pyarray(py)))
}

/// Quaternions of modified Rodrigues parameters, by [`Quat::from_mrp`]
/// (`(2 p, 1 - |p|^2) / (1 + |p|^2)`, `w < 0` for `|p| > 1`, as scipy).
#[pyfunction]
pub fn mrp_to_quat<'py>(
    py: Python<'py>,
    p: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let p = rows::<3>(&p, "mrp")?;
    Ok(batch(py, p.len(), |i| arr(Quat::from_mrp(vec3(&p[i])))))
}

/// Modified Rodrigues parameters (`|p| <= 1`) of unit quaternions, by [`Quat::to_mrp`]. At
/// the half turn, where both `p` and `-p` are canonical, scipy's choice: the sign of
/// the given quaternion's vector part (flipped when `w < 0`), where versor's tie rule
/// depends only on the rotation.
#[pyfunction]
pub fn quat_to_mrp<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = rows::<4>(&q, "quat")?;
    Ok(batch(py, q.len(), |i| {
        let r = quat(&q[i]);
        let mut p = r.to_mrp().p;
        let v = if r.w < 0.0 { -r.vector() } else { r.vector() };
        if p.dot(v) < 0.0 {
            p = -p;
        }
        [p.x, p.y, p.z]
    }))
}

/// Davenport axes from `k` rows of 3 (one to three axes; shorter sequences padded with axes
/// whose angles the caller sets to zero: a perpendicular second axis, the first as third).
fn davenport_axes(ax: &[f64], intrinsic: bool) -> Result<versor::DavenportAxes<f64>, String> {
    let e = |i: usize| Vec3::new(ax[3 * i], ax[3 * i + 1], ax[3 * i + 2]);
    let k = ax.len() / 3;
    let e1 = e(0);
    let e2 = if k > 1 { e(1) } else { e1.any_orthonormal() };
    let e3 = if k > 2 { e(2) } else { e1 };
    let frame = if intrinsic {
        versor::Frame::Intrinsic
    } else {
        versor::Frame::Extrinsic
    };
    versor::DavenportAxes::new(frame, [e1, e2, e3]).map_err(|e| match e {
        versor::Error::NotPerpendicular { .. } => "Consecutive axes must be orthogonal.".into(),
        e => format!("Invalid Davenport axes: {e}."),
    })
}

/// Checked Davenport axes for `m` rows of `k` axes (rows of `3 k`).
fn davenport_axes_rows(
    axes: &PyReadonlyArray2<'_, f64>,
    k: usize,
    intrinsic: bool,
) -> PyResult<Vec<versor::DavenportAxes<f64>>> {
    if !(1..=3).contains(&k) || axes.shape()[1] != 3 * k {
        return Err(PyValueError::new_err(
            "Expected `angles` to match the number of axes.",
        ));
    }
    let flat = axes
        .as_slice()
        .map_err(|_| PyValueError::new_err("`axes` must be C-contiguous."))?;
    flat.chunks_exact(3 * k)
        .map(|r| davenport_axes(r, intrinsic).map_err(PyValueError::new_err))
        .collect()
}

/// Quaternions of Davenport angles `(N, k)` about `k` axes (`(M, 3 k)` rows of axes, `M` 1
/// or `N`, `k` of 1 to 3), by [`Quat::from_davenport`] (the product of the axis quaternions,
/// with its sign).
///
/// # Errors
/// `ValueError` for axes that are zero, non-finite or not consecutively perpendicular
/// (`|e_i . e_i+1| > 1e-7`, scipy's tolerance).
#[pyfunction]
pub fn davenport_to_quat<'py>(
    py: Python<'py>,
    axes: PyReadonlyArray2<'py, f64>,
    intrinsic: bool,
    angles: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let k = angles.shape()[1];
    let axes = davenport_axes_rows(&axes, k, intrinsic)?;
    let a = angles
        .as_slice()
        .map_err(|_| PyValueError::new_err("`angles` must be C-contiguous."))?;
    let n = broadcast_len(angles.shape()[0], axes.len())?;
    let na = angles.shape()[0];
    Ok(batch(py, n, |i| {
        let r = bi(i, na);
        let mut t = [0.0; 3];
        t[..k].copy_from_slice(&a[r * k..(r + 1) * k]);
        arr(Quat::from_davenport(&axes[bi(i, axes.len())], t))
    }))
}

/// Davenport angles of unit quaternions about three axes (`(M, 9)` rows of axes, `M` 1 or
/// `N`), by [`Quat::to_davenport`], with the number of rotations within 1e-7 of gimbal lock
/// (the middle angle within 1e-7 of an end of its range, where scipy warns).
///
/// # Errors
/// As [`davenport_to_quat`].
#[pyfunction]
pub fn quat_to_davenport<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    axes: PyReadonlyArray2<'py, f64>,
    intrinsic: bool,
) -> PyResult<(Bound<'py, PyArray2<f64>>, usize)> {
    let q = rows::<4>(&q, "quat")?;
    let axes = davenport_axes_rows(&axes, 3, intrinsic)?;
    let n = broadcast_len(q.len(), axes.len())?;
    let pi = core::f64::consts::PI;
    let locked = AtomicUsize::new(0);
    let out = batch(py, n, |i| {
        let ax = &axes[bi(i, axes.len())];
        let d = quat(&q[bi(i, q.len())]).to_davenport(ax);
        let [a, b, c] = d.angles;
        // The middle angle's range is [-lambda, pi - lambda] (negated when the middle axis
        // is flipped), lambda the angle from the first to the last extrinsic axis about it.
        let [e1, e2, e3] = ax.axes();
        let (n1, n3) = if intrinsic { (e3, e1) } else { (e1, e3) };
        let lambda = n3.dot(n1.cross(e2)).atan2(n3.dot(n1));
        let beta = if lambda < 0.0 {
            -lambda - b
        } else {
            b + lambda
        };
        if d.gimbal_lock || beta.abs() <= 1e-7 || (beta - pi).abs() <= 1e-7 {
            locked.fetch_add(1, Ordering::Relaxed);
        }
        [a, b, c]
    });
    Ok((out, locked.into_inner()))
}

/// [`Quat::align_vectors_with_sensitivity`]: the rotation (scipy's sign), the root sum of
/// squared distances and scipy's sensitivity matrix (row-major 3x3).
///
/// # Errors
/// `ValueError` for versor's errors (including no unique rotation).
#[pyfunction]
#[pyo3(signature = (a, b, weights=None))]
#[allow(clippy::type_complexity)]
pub fn align_vectors_sensitivity<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
    weights: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, f64, Bound<'py, PyArray2<f64>>)> {
    let a: Vec<Vec3<f64>> = rows::<3>(&a, "a")?.iter().map(vec3).collect();
    let b: Vec<Vec3<f64>> = rows::<3>(&b, "b")?.iter().map(vec3).collect();
    let w = match &weights {
        Some(w) => Some(slice1(w, "weights")?),
        None => None,
    };
    let (fit, s) = py
        .detach(|| Quat::align_vectors_with_sensitivity(&a, &b, w))
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let q = scipy_sign(
        &rows_of(&fit.rotation.to_rotation_matrix()),
        arr(fit.rotation),
    );
    let r = s.to_rows_array();
    let sens = Array2::from_shape_vec((3, 3), r.iter().flatten().copied().collect())
        .expect("3x3")
        .into_pyarray(py);
    Ok((
        Array1::from_vec(q.to_vec()).into_pyarray(py),
        fit.rssd,
        sens,
    ))
}

/// A fitted [`versor::RotationSpline`] with the input quaternions, whose signs the results
/// follow (scipy multiplies its segment's input rotation by the interpolated rotation).
#[pyclass(frozen)]
pub struct Spline {
    spline: versor::RotationSpline<f64>,
    inputs: Vec<Quat<f64>>,
}

#[pymethods]
impl Spline {
    /// Fits the spline to keyframes at strictly increasing `times`.
    ///
    /// # Errors
    /// `ValueError` for versor's errors (non-finite or unsorted times, zero quaternions).
    #[new]
    pub fn new(
        times: PyReadonlyArray1<'_, f64>,
        quats: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Self> {
        let t = slice1(&times, "times")?.to_vec();
        let inputs: Vec<Quat<f64>> = rows::<4>(&quats, "quat")?.iter().map(quat).collect();
        let track = versor::KeyframeTrack::new(t, inputs.clone())
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let spline =
            versor::RotationSpline::new(track).map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(Self { spline, inputs })
    }

    /// Rotations (`order` 0, rows of 4), body angular velocities (1) or accelerations (2),
    /// rows of 3 padded to 4. Outside the keys' range the end segments' polynomials are
    /// continued ([`versor::Extrapolation::Continue`], as scipy's `PPoly`); non-finite
    /// times give NaN rows.
    pub fn eval<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        order: u8,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let t = slice1(&t, "times")?;
        let (spline, inputs) = (&self.spline, &self.inputs);
        let track = spline.track();
        let last = track.len().saturating_sub(2);
        Ok(batch(py, t.len(), |j| {
            let Ok(m) = spline.motion_with(t[j], versor::Extrapolation::Continue) else {
                return [f64::NAN; 4];
            };
            match order {
                0 => {
                    // The segment whose polynomial gave the rotation (the end ones outside).
                    let i = track
                        .segment(t[j])
                        .map_or_else(|_| if t[j] < track.start() { 0 } else { last }, |s| s.0);
                    let i = i.min(inputs.len().saturating_sub(2));
                    let key = spline.track().rotations()[i];
                    let q = if key.dot(inputs[i]) < 0.0 {
                        -m.rotation
                    } else {
                        m.rotation
                    };
                    arr(q)
                }
                1 => {
                    let w = m.angular_velocity_body;
                    [w.x, w.y, w.z, 0.0]
                }
                _ => {
                    let a = m.angular_acceleration_body;
                    [a.x, a.y, a.z, 0.0]
                }
            }
        }))
    }
}

/// The rotation block (row-major 3x3) of a row-major 4x4.
fn block(m: &[f64; 16]) -> [f64; 9] {
    [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]
}

/// A row-major 4x4 from a rotation block and a translation.
fn rigid(r: &[f64; 9], t: Vec3<f64>) -> [f64; 16] {
    [
        r[0], r[1], r[2], t.x, r[3], r[4], r[5], t.y, r[6], r[7], r[8], t.z, 0.0, 0.0, 0.0, 1.0,
    ]
}

/// scipy's `RigidTransform` normalisation of 4x4 matrices (rows of 16, row-major): the last
/// row must be exactly `[0, 0, 0, 1]` and the rotation block have a positive determinant
/// (otherwise the index of the first offender is returned: `(index, -1)` or `(-1, index)`);
/// the block is replaced by the matrix of its quaternion (`scipy_matrix_quat`), as scipy.
///
/// # Errors
/// `ValueError` for a rotation block with a NaN or infinite element.
#[pyfunction]
pub fn rigid_normalize<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, i64, i64)> {
    let m = rows::<16>(&m, "matrix")?;
    if let Some(i) = m.iter().position(|r| r[12..] != [0.0, 0.0, 0.0, 1.0]) {
        return Ok((PyArray2::zeros(py, [0, 16], false), i as i64, -1));
    }
    let (non_finite, bad_det) = (Flag::new(), Flag::new());
    let out = batch(py, m.len(), |i| {
        let r = &m[i];
        let b = block(r);
        if b.iter().any(|c| !c.is_finite()) {
            non_finite.set(i);
            return [f64::NAN; 16];
        }
        if mat(&b).determinant() <= 0.0 {
            bad_det.set(i);
            return [f64::NAN; 16];
        }
        let q = quat(&scipy_matrix_quat(&b, false));
        rigid(
            &rows_of(&q.to_rotation_matrix()),
            Vec3::new(r[3], r[7], r[11]),
        )
    });
    if let Some(i) = non_finite.get() {
        return Err(non_finite_matrix(i));
    }
    Ok((out, -1, bad_det.get().map_or(-1, |i| i as i64)))
}

/// Products of 4x4 matrices (rows of 16), broadcasting a single one against many.
#[pyfunction]
pub fn rigid_compose<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (a, b) = (rows::<16>(&a, "a")?, rows::<16>(&b, "b")?);
    let n = broadcast_len(a.len(), b.len())?;
    Ok(batch(py, n, |i| {
        let (x, y) = (&a[bi(i, a.len())], &b[bi(i, b.len())]);
        let mut o = [0.0; 16];
        for r in 0..4 {
            for c in 0..4 {
                o[4 * r + c] = (0..4).map(|k| x[4 * r + k] * y[4 * k + c]).sum();
            }
        }
        o
    }))
}

/// Transformed points `R p + t` (or `R^T (p - t)` when `inverse`), broadcasting.
#[pyfunction]
pub fn rigid_apply<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
    v: PyReadonlyArray2<'py, f64>,
    inverse: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (m, v) = (rows::<16>(&m, "matrix")?, rows::<3>(&v, "vector")?);
    let n = broadcast_len(m.len(), v.len())?;
    Ok(batch(py, n, |i| {
        let (x, p) = (&m[bi(i, m.len())], vec3(&v[bi(i, v.len())]));
        let r = mat(&block(x));
        let t = Vec3::new(x[3], x[7], x[11]);
        let o = if inverse {
            let rt = r.transpose();
            rt * p - rt * t
        } else {
            r * p + t
        };
        [o.x, o.y, o.z]
    }))
}

/// Inverse transforms `[R^T | -R^T t]`.
#[pyfunction]
pub fn rigid_inv<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = rows::<16>(&m, "matrix")?;
    Ok(batch(py, m.len(), |i| {
        let x = &m[i];
        let rt = mat(&block(x)).transpose();
        let t = -(rt * Vec3::new(x[3], x[7], x[11]));
        let r = rt.to_rows_array();
        rigid(
            &[
                r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
            ],
            t,
        )
    }))
}

/// Transforms from exponential coordinates `[theta, rho]` (scipy's order: rotation vector
/// first), by [`versor::RigidTransform::exp`].
#[pyfunction]
pub fn rigid_exp<'py>(
    py: Python<'py>,
    c: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let c = rows::<6>(&c, "exp_coords")?;
    Ok(batch(py, c.len(), |i| {
        let r = &c[i];
        let tw = versor::Twist::new(Vec3::new(r[3], r[4], r[5]), Vec3::new(r[0], r[1], r[2]));
        let x = versor::RigidTransform::exp(tw);
        rigid(&rows_of(&x.rotation.to_rotation_matrix()), x.translation)
    }))
}

/// Exponential coordinates `[theta, rho]` of transforms, by [`versor::RigidTransform::log`]
/// of the rotation block's quaternion (scipy's `from_matrix` without re-orthogonalising).
#[pyfunction]
pub fn rigid_log<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = rows::<16>(&m, "matrix")?;
    Ok(batch(py, m.len(), |i| {
        let r = &m[i];
        let q = quat(&scipy_matrix_quat(&block(r), true));
        let tw = versor::RigidTransform::new(q, Vec3::new(r[3], r[7], r[11])).log();
        let (a, l) = (tw.angular, tw.linear);
        [a.x, a.y, a.z, l.x, l.y, l.z]
    }))
}

/// Hamilton products `p * q` without normalisation (dual-quaternion parts), broadcasting.
#[pyfunction]
pub fn quat_mul_raw<'py>(
    py: Python<'py>,
    p: PyReadonlyArray2<'py, f64>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (p, q) = (rows::<4>(&p, "p")?, rows::<4>(&q, "q")?);
    let n = broadcast_len(p.len(), q.len())?;
    Ok(batch(py, n, |i| {
        arr(quat(&p[bi(i, p.len())]) * quat(&q[bi(i, q.len())]))
    }))
}

/// Quaternions of rotation blocks of 4x4 matrices as scipy's `_from_matrix_orthogonal`.
#[pyfunction]
pub fn rigid_quat<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = rows::<16>(&m, "matrix")?;
    Ok(batch(py, m.len(), |i| {
        scipy_matrix_quat(&block(&m[i]), true)
    }))
}

/// The extension module `versor._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(quat_normalize, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(matrix_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(rotvec_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(euler_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(quat_compose, m)?)?;
    m.add_function(wrap_pyfunction!(quat_apply, m)?)?;
    m.add_function(wrap_pyfunction!(quat_inv, m)?)?;
    m.add_function(wrap_pyfunction!(quat_magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(quat_angle_between, m)?)?;
    m.add_function(wrap_pyfunction!(quat_pow, m)?)?;
    m.add_function(wrap_pyfunction!(quat_mean, m)?)?;
    m.add_function(wrap_pyfunction!(slerp_eval, m)?)?;
    m.add_function(wrap_pyfunction!(align_vectors, m)?)?;
    m.add_class::<Spline>()?;
    m.add_function(wrap_pyfunction!(group_elements, m)?)?;
    m.add_function(wrap_pyfunction!(quat_reduce, m)?)?;
    m.add_function(wrap_pyfunction!(mrp_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(davenport_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(align_vectors_sensitivity, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_normalize, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_compose, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_apply, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_inv, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_exp, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_log, m)?)?;
    m.add_function(wrap_pyfunction!(quat_mul_raw, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_quat, m)?)?;
    Ok(())
}
