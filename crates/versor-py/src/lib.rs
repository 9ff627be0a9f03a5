//! The native half of the `versor` Python package: batch kernels over contiguous `(N, k)`
//! float64 arrays, each a loop over versor's public functions, with the GIL released and, for
//! long batches, the rows split over rayon's thread pool.
//!
//! The Python front-end (`python/versor/transform/`) does the argument handling, the shapes
//! and the messages; every function here takes flat row arrays (quaternions `(N, 4)` scalar
//! last, matrices `(N, 9)` row-major, vectors `(N, 3)`) and checks their shapes itself, so a
//! wrong call raises `ValueError` instead of panicking. Quaternion signs follow scipy's
//! formulas wherever scipy is not canonical (see `scipy_sign`).

use numpy::ndarray::{Array1, Array2, ArrayD, Dimension, Ix1, Ix2, IxDyn};
use numpy::{
    IntoPyArray, PyArray, PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyReadonlyArray1,
    PyReadonlyArray2, PyReadonlyArrayDyn, PyUntypedArrayMethods, ToPyArray,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use versor::{EulerConvention, Mat3, Quat, RotationMatrix, SlerpArc, Vec3};

mod extras;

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

/// A fresh C-ordered float64 array of `shape` for an output whose every element is then
/// written: numpy's `empty` from [`NUMPY_ALLOC_BYTES`] on (numpy's allocator asks the kernel for
/// huge pages for large buffers, where a `Vec` handed to numpy would take a page fault every
/// 4 KiB, and nothing is zeroed before it is written), `zeros` below (cheaper to create from
/// Rust) or should `empty` fail.
fn output<'py, D: Dimension>(py: Python<'py>, shape: D) -> Bound<'py, PyArray<f64, D>> {
    if shape.size() * size_of::<f64>() >= NUMPY_ALLOC_BYTES {
        let empty = py
            .import("numpy")
            .and_then(|np| np.getattr("empty"))
            .and_then(|empty| empty.call1((shape.slice().to_vec(),)))
            .and_then(|a| Ok(a.cast_into::<PyArray<f64, D>>()?));
        if let Ok(a) = empty {
            return a;
        }
    }
    PyArray::zeros(py, shape, false)
}

/// Fills a fresh numpy array with rows of width `O` (`out[i] = f(i)`), the GIL released for
/// long batches.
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
    fill_array(py, output(py, Ix2(n, O)), f)
}

/// One value per row, as an `(n,)` array.
fn batch1<'py>(
    py: Python<'py>,
    n: usize,
    f: impl Fn(usize) -> f64 + Sync + Send,
) -> Bound<'py, PyArray1<f64>> {
    fill_array(py, output(py, Ix1(n)), |i| [f(i)])
}

/// A float64 input of shape `(..., *tail)` (for example `(..., 4)` quaternions or `(..., 3, 3)`
/// matrices) as flat rows of `tail`'s size, with its leading (stack) shape.
///
/// Long C-contiguous inputs are borrowed from numpy; short ones are copied, which costs less
/// than rust-numpy's borrow tracking, and so are strided or broadcast views (read in logical
/// order, so they need not be made contiguous by the caller).
struct Input<'py> {
    data: InputData<'py>,
    lead: Vec<usize>,
}

enum InputData<'py> {
    Borrowed(PyReadonlyArrayDyn<'py, f64>),
    Copied(Vec<f64>),
}

impl<'py> Input<'py> {
    /// # Errors
    /// `ValueError` naming `name` if the trailing axes are not `tail`.
    fn new(a: &Bound<'py, PyArrayDyn<f64>>, tail: &[usize], name: &str) -> PyResult<Self> {
        let shape = a.shape();
        let split = shape.len().checked_sub(tail.len());
        let Some(split) = split.filter(|&s| shape[s..] == *tail) else {
            return Err(PyValueError::new_err(format!(
                "Expected `{name}` to have shape (..., {}), got {shape:?}.",
                tail.iter()
                    .map(|d| d.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        };
        let lead = shape[..split].to_vec();
        let n: usize = lead.iter().product();
        // Logical (row-major) order, whatever the strides.
        let copy = || a.to_owned_array().iter().copied().collect();
        let data = if !a.is_c_contiguous() {
            InputData::Copied(copy())
        } else if n < GIL_ROWS {
            InputData::Copied(a.to_vec().unwrap_or_else(|_| copy()))
        } else {
            let r = a
                .try_readonly()
                .map_err(|e| PyValueError::new_err(format!("`{name}`: {e}")))?;
            match r.as_slice() {
                Ok(_) => InputData::Borrowed(r),
                Err(_) => InputData::Copied(copy()), // misaligned
            }
        };
        Ok(Self { data, lead })
    }

    /// The elements in row-major order.
    fn flat(&self) -> &[f64] {
        match &self.data {
            InputData::Borrowed(a) => a.as_slice().expect("checked in `new`"),
            InputData::Copied(v) => v,
        }
    }

    /// The rows as fixed-size arrays (`K` is the size of `tail`).
    fn rows<const K: usize>(&self) -> &[[f64; K]] {
        bytemuck::cast_slice(self.flat())
    }
}

/// Output arrays of at least this many bytes are numpy's own allocation, which asks the kernel
/// for huge pages from 4 MiB on (see [`fill_array`]); shorter ones are collected in a `Vec`
/// that numpy takes over, so they are neither zeroed first nor copied.
const NUMPY_ALLOC_BYTES: usize = 1 << 22;

/// `out[i] = f(i)` for `i < n`, collected, in parallel for long batches (chunks of at least
/// [`PAR_ROWS`] rows, as [`fill`]).
fn collect_rows<const O: usize>(
    n: usize,
    f: impl Fn(usize) -> [f64; O] + Sync + Send,
) -> Vec<[f64; O]> {
    if n < PAR_ROWS {
        (0..n).map(f).collect()
    } else {
        (0..n)
            .into_par_iter()
            .with_min_len(PAR_ROWS)
            .map(f)
            .collect()
    }
}

/// A fresh array of shape `lead + tail` whose rows (of `O` elements, `tail`'s size) are
/// `out[i] = f(i)`, the GIL released for long batches.
fn batch_nd<'py, const O: usize>(
    py: Python<'py>,
    lead: &[usize],
    tail: &[usize],
    f: impl Fn(usize) -> [f64; O] + Sync + Send,
) -> Bound<'py, PyArrayDyn<f64>> {
    let n: usize = lead.iter().product();
    let shape: Vec<usize> = lead.iter().chain(tail).copied().collect();
    if n * O * size_of::<f64>() >= NUMPY_ALLOC_BYTES {
        return fill_array(py, output(py, IxDyn(&shape)), f);
    }
    let rows = if n < GIL_ROWS {
        collect_rows(n, f)
    } else {
        py.detach(|| collect_rows(n, f))
    };
    ArrayD::from_shape_vec(IxDyn(&shape), bytemuck::cast_vec(rows))
        .expect("the rows fill the shape")
        .into_pyarray(py)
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
    // The running maximum of `m00, m11, m22, tr` and the component it picks, and the sign as
    // a factor (exact), by selections rather than an index and a branch: random rotations
    // pick at random.
    let (mut best, mut component) = (m[0], q[0]);
    if m[4] > best {
        (best, component) = (m[4], q[1]);
    }
    if m[8] > best {
        (best, component) = (m[8], q[2]);
    }
    if m[0] + m[4] + m[8] > best {
        component = q[3];
    }
    let sign = if component < 0.0 { -1.0 } else { 1.0 };
    q.map(|c| c * sign)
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

/// Whether `m m^T` is within scipy's tolerance of the identity (numpy's `isclose` with
/// `atol = 1e-12` and its `rtol = 1e-5`: every element within `1e-12 + 1e-5 |I_ij|` of the
/// identity's), `m` row-major. Element `(i, j)` of `m m^T` is the dot product of rows `i` and
/// `j`, the same three products summed in the same order as `(j, i)`, so the six distinct
/// ones decide.
#[inline(always)]
fn scipy_orthogonal(m: &[f64; 9]) -> bool {
    let row = |i: usize| Vec3::new(m[3 * i], m[3 * i + 1], m[3 * i + 2]);
    let (r0, r1, r2) = (row(0), row(1), row(2));
    let (diag, off) = (1e-12 + 1e-5, 1e-12);
    // `&` rather than `&&`: all six tests, without a branch each.
    ((r0.dot(r0) - 1.0).abs() <= diag)
        & ((r1.dot(r1) - 1.0).abs() <= diag)
        & ((r2.dot(r2) - 1.0).abs() <= diag)
        & (r0.dot(r1).abs() <= off)
        & (r0.dot(r2).abs() <= off)
        & (r1.dot(r2).abs() <= off)
}

/// scipy's `from_matrix` for one matrix `r` (row-major), with scipy's sign:
/// - `Err(NonFinite)` for a NaN or infinite element;
/// - `Err(Reflection)` for a determinant below zero, and unless `assume_valid` for a zero one
///   (its sign by [`determinant`] where the plain formula overflows);
/// - orthogonal matrices (`assume_valid`, or [`scipy_orthogonal`]) through
///   [`RotationMatrix::to_quat`], the lean path: the finiteness and determinant tests of
///   [`RotationMatrix::from_mat3_with_tolerance`] (an infinite tolerance, which measures
///   nothing more) and scipy's test of `m m^T`, each once;
/// - the others through their nearest rotation ([`RotationMatrix::from_mat3_nearest`], the
///   SVD solution scipy uses).
#[inline(always)]
fn scipy_matrix_quat_checked(r: &[f64; 9], assume_valid: bool) -> Result<[f64; 4], versor::Error> {
    let a = mat(r);
    let rm = RotationMatrix::from_mat3_with_tolerance(a, f64::INFINITY)?;
    if assume_valid || scipy_orthogonal(r) {
        return Ok(scipy_sign(r, arr(rm.to_quat())));
    }
    // The sign test again where the library's determinant overflowed (NaN passes it).
    if determinant(r) <= 0.0 {
        return Err(versor::Error::Reflection);
    }
    let rm = RotationMatrix::from_mat3_nearest(a)?;
    Ok(scipy_sign(&rows_of(&rm), arr(rm.to_quat())))
}

/// [`scipy_matrix_quat_checked`] for a matrix whose finiteness and determinant the caller has
/// checked, NaN for the rest.
fn scipy_matrix_quat(r: &[f64; 9], assume_valid: bool) -> [f64; 4] {
    scipy_matrix_quat_checked(r, assume_valid).unwrap_or([f64::NAN; 4])
}

/// Normalises quaternions (shape `(..., 4)`, `x, y, z, w`).
///
/// # Errors
/// `ValueError` (scipy's message) if any quaternion has zero or NaN norm.
#[pyfunction]
pub fn quat_normalize<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyArrayDyn<f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let input = Input::new(q, &[4], "quat")?;
    let q = input.rows::<4>();
    let bad = Flag::new();
    let out = batch_nd(py, &input.lead, &[4], |i| {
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

/// Rotation matrices `(..., 3, 3)` of unit quaternions `(..., 4)`, by
/// [`Quat::to_rotation_matrix`].
#[pyfunction]
pub fn quat_to_matrix<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyArrayDyn<f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let input = Input::new(q, &[4], "quat")?;
    let q = input.rows::<4>();
    Ok(batch_nd(py, &input.lead, &[3, 3], |i| {
        rows_of(&quat(&q[i]).to_rotation_matrix())
    }))
}

/// The error for a matrix with a NaN or infinite element (scipy's SVD fails on NaN and does
/// not return on infinity).
fn non_finite_matrix(i: usize) -> PyErr {
    PyValueError::new_err(format!("Found non-finite elements in rotation matrix {i}."))
}

/// Quaternions `(..., 4)` of matrices `(..., 3, 3)` with scipy's sign (`scipy_sign`).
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
    m: &Bound<'py, PyArrayDyn<f64>>,
    assume_valid: bool,
) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, i64)> {
    let input = Input::new(m, &[3, 3], "matrix")?;
    let m = input.rows::<9>();
    let (non_finite, bad_det) = (Flag::new(), Flag::new());
    let out = batch_nd(py, &input.lead, &[4], |i| {
        scipy_matrix_quat_checked(&m[i], assume_valid).unwrap_or_else(|e| {
            match e {
                versor::Error::NonFinite => non_finite.set(i),
                // A non-positive determinant (scipy does not look at it for `assume_valid`,
                // whose reflections give NaN rows).
                _ if !assume_valid => bad_det.set(i),
                _ => {}
            }
            [f64::NAN; 4]
        })
    });
    if let Some(i) = non_finite.get() {
        return Err(non_finite_matrix(i));
    }
    Ok((out, bad_det.get().map_or(-1, |i| i as i64)))
}

/// Quaternions of rotation vectors scaled by `scale` (1, or pi/180 for degrees), by
/// [`Quat::from_rotation_vectors`], the batch form of [`Quat::from_rotation_vector`] with its
/// bits (`w = cos(|r|/2)`, negative beyond a half turn, as scipy).
///
/// The batch function works on whole blocks of rows, so the rows are scaled a block at a time
/// into a buffer on the stack and converted from there, straight into numpy's array; long
/// batches run in chunks of `PAR_ROWS` on rayon's pool with the GIL released, as `batch`
/// does.
#[pyfunction]
pub fn rotvec_to_quat<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyArrayDyn<f64>>,
    scale: f64,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    /// `out[i] = exp(scale v[i])` for one chunk (equal lengths).
    fn convert(v: &[[f64; 3]], scale: f64, out: &mut [Quat<f64>]) {
        const BLOCK: usize = 256;
        let mut scaled = [Vec3::ZERO; BLOCK];
        for (v, out) in v.chunks(BLOCK).zip(out.chunks_mut(BLOCK)) {
            let scaled = &mut scaled[..v.len()];
            for (s, r) in scaled.iter_mut().zip(v) {
                *s = vec3(r) * scale;
            }
            Quat::from_rotation_vectors(scaled, out);
        }
    }
    /// [`convert`] on the whole batch, in chunks of [`PAR_ROWS`] on rayon's pool if long.
    fn convert_all(v: &[[f64; 3]], scale: f64, out: &mut [Quat<f64>]) {
        if v.len() < PAR_ROWS {
            convert(v, scale, out);
        } else {
            out.par_chunks_mut(PAR_ROWS)
                .zip(v.par_chunks(PAR_ROWS))
                .for_each(|(out, v)| convert(v, scale, out));
        }
    }
    let input = Input::new(v, &[3], "rotvec")?;
    let v = input.rows::<3>();
    let shape: Vec<usize> = input.lead.iter().chain(&[4]).copied().collect();
    let out = output(py, IxDyn(&shape));
    {
        let mut rw = out.readwrite();
        let flat: &mut [Quat<f64>] =
            bytemuck::cast_slice_mut(rw.as_slice_mut().expect("a fresh array is C-contiguous"));
        if v.len() < GIL_ROWS {
            convert_all(v, scale, flat);
        } else {
            py.detach(|| convert_all(v, scale, flat));
        }
    }
    Ok(out)
}

/// Rotation vectors (`|r| <= pi`) of unit quaternions, scaled by `scale`, by
/// [`Quat::to_rotation_vector`].
#[pyfunction]
pub fn quat_to_rotvec<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyArrayDyn<f64>>,
    scale: f64,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let input = Input::new(q, &[4], "quat")?;
    let q = input.rows::<4>();
    Ok(batch_nd(py, &input.lead, &[3], |i| {
        let r = quat(&q[i]).to_rotation_vector().r * scale;
        [r.x, r.y, r.z]
    }))
}

/// A three-axis convention for scipy's sequence `seq` (one to three letters, all lower case
/// for extrinsic or all upper case for intrinsic, consecutive axes distinct, checked by the
/// front-end): shorter sequences are padded with axes whose angles are zero.
fn convention(seq: &str) -> PyResult<EulerConvention> {
    if let Ok(conv) = seq.parse() {
        return Ok(conv); // three axes
    }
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

/// Quaternions `(..., 4)` of Euler angles `(..., k)` (`k` = the length of `seq`) scaled by `scale`, by
/// [`Quat::from_euler`]: the product of the axis quaternions, with the sign of that formula.
#[pyfunction]
pub fn euler_to_quat<'py>(
    py: Python<'py>,
    seq: &str,
    angles: &Bound<'py, PyArrayDyn<f64>>,
    scale: f64,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let conv = convention(seq)?;
    let k = seq.len();
    let input = Input::new(angles, &[k], "angles")?;
    let a = input.flat();
    Ok(batch_nd(py, &input.lead, &[4], |i| {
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
    q: &Bound<'py, PyArrayDyn<f64>>,
    seq: &str,
    scale: f64,
) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, usize)> {
    let input = Input::new(q, &[4], "quat")?;
    let q = input.rows::<4>();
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
    let out = batch_nd(py, &input.lead, &[3], |i| {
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

/// Hamilton products `p * q`, normalised, broadcasting a single row against many (the
/// result has the leading shape of the longer operand).
#[pyfunction]
pub fn quat_compose<'py>(
    py: Python<'py>,
    p: &Bound<'py, PyArrayDyn<f64>>,
    q: &Bound<'py, PyArrayDyn<f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (pi, qi) = (Input::new(p, &[4], "p")?, Input::new(q, &[4], "q")?);
    let (p, q) = (pi.rows::<4>(), qi.rows::<4>());
    broadcast_len(p.len(), q.len())?;
    let lead = if q.len() == 1 { &pi.lead } else { &qi.lead };
    Ok(batch_nd(py, lead, &[4], |i| {
        normalized(arr(quat(&p[bi(i, p.len())]) * quat(&q[bi(i, q.len())])))
    }))
}

/// Rotated vectors `q v q*` (or `q* v q` when `inverse`), broadcasting a single rotation or a
/// single vector (the result has the leading shape of the longer operand).
#[pyfunction]
pub fn quat_apply<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyArrayDyn<f64>>,
    v: &Bound<'py, PyArrayDyn<f64>>,
    inverse: bool,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (qi, vi) = (
        Input::new(q, &[4], "quat")?,
        Input::new(v, &[3], "vectors")?,
    );
    let (q, v) = (qi.rows::<4>(), vi.rows::<3>());
    broadcast_len(q.len(), v.len())?;
    let lead = if v.len() == 1 { &qi.lead } else { &vi.lead };
    if q.len() == 1 {
        // One rotation: its matrix once, as scipy (and as fast as a product can be).
        let mut r = quat(&q[0]);
        if inverse {
            r = r.conjugate();
        }
        let m = r.to_rotation_matrix();
        return Ok(batch_nd(py, lead, &[3], |i| {
            let o = m * vec3(&v[bi(i, v.len())]);
            [o.x, o.y, o.z]
        }));
    }
    Ok(batch_nd(py, lead, &[3], |i| {
        let mut r = quat(&q[i]);
        if inverse {
            r = r.conjugate();
        }
        let o = r.to_rotation_matrix() * vec3(&v[bi(i, v.len())]);
        [o.x, o.y, o.z]
    }))
}

/// Conjugates (the inverse rotations).
///
/// On one thread even for long batches (the GIL released): a copy with three signs flipped
/// is memory-bound, and one thread streams it faster than rayon's two (BENCHMARKS.md).
#[pyfunction]
pub fn quat_inv<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyArrayDyn<f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let input = Input::new(q, &[4], "quat")?;
    let q = input.rows::<4>();
    let conjugate = |r: &[f64; 4]| [-r[0], -r[1], -r[2], r[3]];
    if q.len() < GIL_ROWS {
        return Ok(batch_nd(py, &input.lead, &[4], |i| conjugate(&q[i])));
    }
    let shape: Vec<usize> = input.lead.iter().chain(&[4]).copied().collect();
    let out = output(py, IxDyn(&shape));
    {
        let mut rw = out.readwrite();
        let flat: &mut [[f64; 4]] =
            bytemuck::cast_slice_mut(rw.as_slice_mut().expect("a fresh array is C-contiguous"));
        py.detach(|| {
            for (o, r) in flat.iter_mut().zip(q) {
                *o = conjugate(r);
            }
        });
    }
    Ok(out)
}

/// Rotation angles in [0, pi] (shape `(...)` for quaternions `(..., 4)`), by [`Quat::angle`].
#[pyfunction]
pub fn quat_magnitude<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyArrayDyn<f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let input = Input::new(q, &[4], "quat")?;
    let q = input.rows::<4>();
    Ok(batch_nd(py, &input.lead, &[], |i| [quat(&q[i]).angle()]))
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
/// [`Quat::chordal_mean`] ([`Quat::par_chordal_mean`], the same bits, for long groups).
///
/// # Errors
/// `ValueError` for versor's errors (empty groups, non-finite input, negative weights).
#[pyfunction]
#[pyo3(signature = (q, groups, weights=None))]
pub fn quat_mean<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyArrayDyn<f64>>,
    groups: usize,
    weights: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let input = Input::new(q, &[4], "quat")?;
    let q = input.rows::<4>();
    let w = match &weights {
        Some(w) => Some(slice1(w, "weights")?),
        None => None,
    };
    if groups == 0 || q.len() % groups != 0 || w.is_some_and(|w| w.len() != q.len()) {
        return Err(PyValueError::new_err("mean: inconsistent group sizes"));
    }
    let k = q.len() / groups;
    let quats: &[Quat<f64>] = bytemuck::cast_slice(q);
    let mean = |g: usize| {
        let ws = w.map(|w| &w[g * k..(g + 1) * k]);
        if ws.is_some_and(|ws| ws.iter().all(|&x| x == 0.0)) {
            // scipy's eigenvector of the zero matrix.
            return Ok([0.0, 0.0, 0.0, 1.0]);
        }
        let group = &quats[g * k..(g + 1) * k];
        // The same bits either way; long groups sum their blocks on rayon's pool.
        if k >= PAR_ROWS {
            Quat::par_chordal_mean(group, ws).map(arr)
        } else {
            Quat::chordal_mean(group, ws).map(arr)
        }
    };
    let means: Vec<Result<[f64; 4], versor::Error>> = if q.len() < GIL_ROWS {
        (0..groups).map(mean).collect()
    } else {
        py.detach(|| (0..groups).map(mean).collect())
    };
    let mut flat = Vec::with_capacity(groups * 4);
    for m in means {
        flat.extend_from_slice(&m.map_err(|e| PyValueError::new_err(e.to_string()))?);
    }
    Ok(Array2::from_shape_vec((groups, 4), flat)
        .expect("4 elements per group")
        .to_pyarray(py))
}

/// The number of key times strictly below `t` (`times` ascending), found from a guess `g` of
/// it by Numerical Recipes' `hunt` (Press et al., "Numerical Recipes", 3rd ed., 2007,
/// section 3.1.1): steps of doubling length from the guess until the answer is bracketed,
/// then bisection; `O(log d)` comparisons for an answer `d` places from the guess, so a run
/// of sorted times costs little more than one comparison each.
fn count_below_from(times: &[f64], t: f64, g: usize) -> usize {
    let below = |k: usize| times[k] < t;
    let n = times.len();
    let g = g.min(n);
    // The answer c in [lo, hi]: every key before lo is below t, none from hi on is.
    let (mut lo, mut hi) = (0, n);
    let mut step = 1;
    if g < n && below(g) {
        lo = g + 1;
        while g + step < n {
            if !below(g + step) {
                hi = g + step;
                break;
            }
            lo = g + step + 1;
            step *= 2;
        }
    } else {
        hi = g;
        while step <= g {
            if below(g - step) {
                lo = g - step + 1;
                break;
            }
            hi = g - step;
            step *= 2;
        }
    }
    lo + times[lo..hi].partition_point(|&x| x < t)
}

/// Spherical linear interpolation along a keyframe sequence: for each time `t`, the segment
/// `i` with `times[i] <= t <= times[i+1]` (the last key time strictly below `t`, or the first
/// segment for `t = times[0]`) and `keys[i].slerp(keys[i+1], alpha)` ([`Quat::slerp`], the
/// shorter arc, which is scipy's `keys[i] * exp(alpha log(keys[i]^-1 keys[i+1]))` with its
/// sign). Times outside the keys' range give NaN rows (the front-end raises before calling).
///
/// The rows are evaluated in chunks (split over rayon's pool for long batches), each
/// remembering its last segment: a time in the same segment reuses it and its
/// [`SlerpArc`] (the pair's chords, angle and sine, computed once), and a time elsewhere
/// finds its segment by `count_below_from` the last one, so sorted times (scipy's usual
/// input) cost a comparison and the two sines each, and unsorted ones a hunt (at most about
/// twice a binary search's comparisons) and a full slerp.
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
    let arc = |i: usize| SlerpArc::new(quat(&keys[i]), quat(&keys[i + 1]));
    let eval = |out: &mut [[f64; 4]], t: &[f64]| {
        let mut i = 0;
        let mut seg = arc(0);
        for (o, &tj) in out.iter_mut().zip(t) {
            if !(tj >= times[0] && tj <= times[last]) {
                *o = [f64::NAN; 4];
                continue;
            }
            if !(times[i] < tj && tj <= times[i + 1]) {
                // The segment: the last key time strictly below t (or the first segment).
                let j = count_below_from(times, tj, i + 1)
                    .saturating_sub(1)
                    .min(last - 1);
                if j != i {
                    (i, seg) = (j, arc(j));
                }
            }
            let alpha = (tj - times[i]) / (times[i + 1] - times[i]);
            *o = arr(seg.at(alpha));
        }
    };
    let out = PyArray2::zeros(py, [t.len(), 4], false);
    {
        let mut rw = out.readwrite();
        let flat: &mut [[f64; 4]] =
            bytemuck::cast_slice_mut(rw.as_slice_mut().expect("a fresh array is C-contiguous"));
        let n = flat.len();
        let mut run = move || {
            if n < PAR_ROWS {
                eval(flat, t);
            } else {
                flat.par_chunks_mut(PAR_ROWS)
                    .zip(t.par_chunks(PAR_ROWS))
                    .for_each(|(o, t)| eval(o, t));
            }
        };
        if n < GIL_ROWS {
            run();
        } else {
            py.detach(run);
        }
    }
    Ok(out)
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
    // `Vec3<f64>` is three f64 (bytemuck's `Pod`): the rows are read in place.
    let a: &[Vec3<f64>] = bytemuck::cast_slice(rows::<3>(&a, "a")?);
    let b: &[Vec3<f64>] = bytemuck::cast_slice(rows::<3>(&b, "b")?);
    let w = match &weights {
        Some(w) => Some(slice1(w, "weights")?),
        None => None,
    };
    let fit = py
        .detach(|| Quat::align_vectors(a, b, w))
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
    let a: &[Vec3<f64>] = bytemuck::cast_slice(rows::<3>(&a, "a")?);
    let b: &[Vec3<f64>] = bytemuck::cast_slice(rows::<3>(&b, "b")?);
    let w = match &weights {
        Some(w) => Some(slice1(w, "weights")?),
        None => None,
    };
    let (fit, s) = py
        .detach(|| Quat::align_vectors_with_sensitivity(a, b, w))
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
    extras::register(m)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::count_below_from;

    /// The hunt gives `partition_point`'s count from every guess, for times between, at and
    /// beyond the keys.
    #[test]
    fn hunt_counts_as_a_binary_search() {
        for n in [1usize, 2, 3, 7, 64, 1000] {
            let times: Vec<f64> = (0..n).map(|k| (k * k) as f64 / 7.0).collect();
            let mut ts: Vec<f64> = times.iter().flat_map(|&x| [x, x + 1e-3]).collect();
            ts.extend([-1.0, f64::INFINITY, f64::NEG_INFINITY]);
            for &t in &ts {
                let want = times.partition_point(|&x| x < t);
                for g in [0, 1, n / 3, n / 2, n.saturating_sub(1), n, n + 5] {
                    assert_eq!(count_below_from(&times, t, g), want, "n {n} t {t} g {g}");
                }
                for g in 0..n.min(80) {
                    assert_eq!(count_below_from(&times, t, g), want, "n {n} t {t} g {g}");
                }
            }
        }
    }
}
