//! The native half of versor's own Python API beyond scipy (`versor.lie`, `versor.interpolate`,
//! `versor.euler`, `versor.swing_twist`): thin batch loops over versor's public functions, with
//! the same conventions as the rest of `versor._native` (flat `(N, k)` float64 rows,
//! quaternions scalar last, 3x3 and 4x4 matrices row-major, the GIL released for long batches).
//!
//! Each function checks its rows itself, so bad input raises `ValueError` with the index of the
//! first offending row (NaN or infinite numbers, a zero axis, a time outside a curve's keys)
//! instead of returning an undocumented NaN or panicking.

use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use versor::{
    BezierSpline, CumulativeBSpline, EulerAngles, EulerConvention, KeyframeTrack, Mat3, Mat4,
    Motion, Quat, RigidTransform, RotationVector, Squad, Twist, Vec3,
};

use crate::{
    arr, batch, batch1, bi, broadcast_len, fill_array, quat, rows, slice1, vec3, Flag, GIL_ROWS,
};

/// Registers this module's functions and classes in `versor._native`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(so3_exp, m)?)?;
    m.add_function(wrap_pyfunction!(so3_log, m)?)?;
    m.add_function(wrap_pyfunction!(so3_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(so3_hat, m)?)?;
    m.add_function(wrap_pyfunction!(so3_vee, m)?)?;
    m.add_function(wrap_pyfunction!(so3_adjoint, m)?)?;
    m.add_function(wrap_pyfunction!(se3_exp, m)?)?;
    m.add_function(wrap_pyfunction!(se3_log, m)?)?;
    m.add_function(wrap_pyfunction!(se3_hat, m)?)?;
    m.add_function(wrap_pyfunction!(se3_vee, m)?)?;
    m.add_function(wrap_pyfunction!(se3_adjoint, m)?)?;
    m.add_function(wrap_pyfunction!(euler_distance_to_lock, m)?)?;
    m.add_function(wrap_pyfunction!(euler_make_compatible, m)?)?;
    m.add_function(wrap_pyfunction!(swing_twist, m)?)?;
    m.add_function(wrap_pyfunction!(twist_angle, m)?)?;
    m.add_class::<Curve>()?;
    Ok(())
}

/// `ValueError` naming the first row of `name` with a NaN or infinite number, if any.
fn finite<const K: usize>(r: &[[f64; K]], name: &str) -> PyResult<()> {
    match r.iter().position(|x| x.iter().any(|c| !c.is_finite())) {
        Some(i) => Err(PyValueError::new_err(format!(
            "Found non-finite elements in `{name}` (row {i})."
        ))),
        None => Ok(()),
    }
}

/// Finite rows of `(N, K)`, or `ValueError` for a wrong shape or a non-finite row.
fn finite_rows<'a, const K: usize>(
    a: &'a PyReadonlyArray2<'_, f64>,
    name: &str,
) -> PyResult<&'a [[f64; K]]> {
    let r = rows::<K>(a, name)?;
    finite(r, name)?;
    Ok(r)
}

/// `n` rows of width `O` as an `(n, R, C)` array (`O = R C`, row-major blocks).
fn batch3<'py, const O: usize>(
    py: Python<'py>,
    n: usize,
    shape: [usize; 2],
    f: impl Fn(usize) -> [f64; O] + Sync + Send,
) -> Bound<'py, PyArray3<f64>> {
    debug_assert_eq!(shape[0] * shape[1], O);
    fill_array(py, PyArray3::zeros(py, [n, shape[0], shape[1]], false), f)
}

fn m3(m: Mat3<f64>) -> [f64; 9] {
    let r = m.to_rows_array();
    [
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    ]
}

fn m4(m: Mat4<f64>) -> [f64; 16] {
    let r = m.to_rows_array();
    core::array::from_fn(|k| r[k / 4][k % 4])
}

fn v3(v: Vec3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// `[q, t]` rows (a unit quaternion, scalar last, then a translation) as transforms.
fn transform(r: &[f64; 7]) -> RigidTransform<f64> {
    RigidTransform::new(
        Quat::new(r[0], r[1], r[2], r[3]),
        Vec3::new(r[4], r[5], r[6]),
    )
}

/// Unit quaternions of rotation vectors, by [`Quat::exp`].
///
/// # Errors
/// `ValueError` for a non-finite rotation vector.
#[pyfunction]
pub fn so3_exp<'py>(
    py: Python<'py>,
    theta: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let t = finite_rows::<3>(&theta, "rotvec")?;
    Ok(batch(py, t.len(), |i| arr(Quat::exp(vec3(&t[i])))))
}

/// Rotation vectors (`|theta| <= pi`) of unit quaternions, by [`Quat::log`].
///
/// # Errors
/// `ValueError` for a non-finite quaternion.
#[pyfunction]
pub fn so3_log<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = finite_rows::<4>(&q, "quat")?;
    Ok(batch(py, q.len(), |i| v3(quat(&q[i]).log())))
}

/// The SO(3) Jacobian `which` ("right", "left", "right_inverse" or "left_inverse") at each
/// rotation vector, `(N, 3, 3)`: [`RotationVector::right_jacobian`] and its siblings.
///
/// # Errors
/// `ValueError` for an unknown `which` or a non-finite rotation vector.
#[pyfunction]
pub fn so3_jacobian<'py>(
    py: Python<'py>,
    theta: PyReadonlyArray2<'py, f64>,
    which: &str,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let t = finite_rows::<3>(&theta, "rotvec")?;
    let f: fn(&RotationVector<f64>) -> Mat3<f64> = match which {
        "right" => RotationVector::right_jacobian,
        "left" => RotationVector::left_jacobian,
        "right_inverse" => RotationVector::right_jacobian_inverse,
        "left_inverse" => RotationVector::left_jacobian_inverse,
        _ => {
            return Err(PyValueError::new_err(format!(
                "Unknown Jacobian {which:?}: expected 'right', 'left', 'right_inverse' or \
                 'left_inverse'."
            )))
        }
    };
    Ok(batch3(py, t.len(), [3, 3], |i| {
        m3(f(&RotationVector::new(vec3(&t[i]))))
    }))
}

/// Skew matrices `[theta]x`, `(N, 3, 3)`, by [`RotationVector::hat`].
///
/// # Errors
/// `ValueError` for a non-finite vector.
#[pyfunction]
pub fn so3_hat<'py>(
    py: Python<'py>,
    theta: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let t = finite_rows::<3>(&theta, "vector")?;
    Ok(batch3(py, t.len(), [3, 3], |i| {
        m3(RotationVector::new(vec3(&t[i])).hat())
    }))
}

/// The vectors of the skew parts of 3x3 matrices (rows of 9), by [`RotationVector::vee`].
///
/// # Errors
/// `ValueError` for a non-finite matrix.
#[pyfunction]
pub fn so3_vee<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = finite_rows::<9>(&m, "matrix")?;
    Ok(batch(py, m.len(), |i| {
        let r = &m[i];
        let a = Mat3::from_rows_array([[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]]);
        v3(RotationVector::vee(&a).r)
    }))
}

/// Adjoint matrices `Ad_R = R`, `(N, 3, 3)`, by [`Quat::adjoint`].
///
/// # Errors
/// `ValueError` for a non-finite quaternion.
#[pyfunction]
pub fn so3_adjoint<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let q = finite_rows::<4>(&q, "quat")?;
    Ok(batch3(py, q.len(), [3, 3], |i| m3(quat(&q[i]).adjoint())))
}

/// The 4x4 matrices `(N, 4, 4)` of the transforms of twists `[rho, theta]`, by
/// [`RigidTransform::exp`] and [`RigidTransform::to_mat4`].
///
/// # Errors
/// `ValueError` for a non-finite twist.
#[pyfunction]
pub fn se3_exp<'py>(
    py: Python<'py>,
    tau: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let tau = finite_rows::<6>(&tau, "twist")?;
    Ok(batch3(py, tau.len(), [4, 4], |i| {
        m4(RigidTransform::exp(Twist::from_array(tau[i])).to_mat4())
    }))
}

/// Twists `[rho, theta]` of transforms `[q, t]` (rows of 7), by [`RigidTransform::log`].
///
/// # Errors
/// `ValueError` for a non-finite transform.
#[pyfunction]
pub fn se3_log<'py>(
    py: Python<'py>,
    x: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let x = finite_rows::<7>(&x, "transform")?;
    Ok(batch(py, x.len(), |i| transform(&x[i]).log().to_array()))
}

/// The 4x4 matrices `[[theta]x rho; 0 0]` of twists `[rho, theta]`, `(N, 4, 4)`, by
/// [`Twist::hat`].
///
/// # Errors
/// `ValueError` for a non-finite twist.
#[pyfunction]
pub fn se3_hat<'py>(
    py: Python<'py>,
    tau: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let tau = finite_rows::<6>(&tau, "twist")?;
    Ok(batch3(py, tau.len(), [4, 4], |i| {
        m4(Twist::from_array(tau[i]).hat())
    }))
}

/// Twists `[rho, theta]` of 4x4 matrices (rows of 16), by [`Twist::vee`].
///
/// # Errors
/// `ValueError` for a non-finite matrix.
#[pyfunction]
pub fn se3_vee<'py>(
    py: Python<'py>,
    m: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = finite_rows::<16>(&m, "matrix")?;
    Ok(batch(py, m.len(), |i| {
        let r = &m[i];
        let a = Mat4::from_rows_array(core::array::from_fn(|row| {
            core::array::from_fn(|c| r[4 * row + c])
        }));
        Twist::vee(&a).to_array()
    }))
}

/// Adjoint matrices of transforms `[q, t]` (rows of 7), `(N, 6, 6)` acting on `[rho, theta]`,
/// by [`RigidTransform::adjoint`].
///
/// # Errors
/// `ValueError` for a non-finite transform.
#[pyfunction]
pub fn se3_adjoint<'py>(
    py: Python<'py>,
    x: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let x = finite_rows::<7>(&x, "transform")?;
    Ok(batch3(py, x.len(), [6, 6], |i| -> [f64; 36] {
        let ad = transform(&x[i]).adjoint();
        core::array::from_fn(|k| ad[k / 6][k % 6])
    }))
}

/// A three-axis Euler convention from scipy's notation (`"xyz"` extrinsic, `"XYZ"`
/// intrinsic), by `EulerConvention`'s `FromStr`.
fn euler_convention(seq: &str) -> PyResult<EulerConvention> {
    seq.parse().map_err(|e: versor::Error| {
        PyValueError::new_err(format!("Invalid Euler sequence {seq:?}: {e}."))
    })
}

/// Per unit quaternion, the distance (radians) of the middle angle of [`Quat::to_euler`] in
/// the convention `seq` from its nearest gimbal-lock value, by
/// [`EulerAngles::distance_to_lock`]; exactly 0 where [`EulerAngles::is_gimbal_locked`].
///
/// # Errors
/// `ValueError` for an invalid sequence or a non-finite quaternion.
#[pyfunction]
pub fn euler_distance_to_lock<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    seq: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let conv = euler_convention(seq)?;
    let q = finite_rows::<4>(&q, "quat")?;
    Ok(batch1(py, q.len(), |i| {
        quat(&q[i]).to_euler(conv).distance_to_lock()
    }))
}

/// A sequence of Euler triples (rows of 3, in the unit `scale` radians) unwrapped for
/// continuity: row 0 as given, each later row replaced by the equivalent triple nearest the
/// previous result, by [`EulerAngles::make_compatible`]. A scan, so one thread.
///
/// # Errors
/// `ValueError` for an invalid sequence or a non-finite angle.
#[pyfunction]
pub fn euler_make_compatible<'py>(
    py: Python<'py>,
    angles: PyReadonlyArray2<'py, f64>,
    seq: &str,
    scale: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let conv = euler_convention(seq)?;
    let a = finite_rows::<3>(&angles, "angles")?;
    let out = PyArray2::zeros(py, [a.len(), 3], false);
    {
        let mut rw = out.readwrite();
        let flat: &mut [[f64; 3]] =
            bytemuck::cast_slice_mut(rw.as_slice_mut().expect("a fresh array is C-contiguous"));
        let scan = |flat: &mut [[f64; 3]]| {
            let mut prev: Option<EulerAngles<f64>> = None;
            for (o, r) in flat.iter_mut().zip(a) {
                let e = EulerAngles::new(conv, r.map(|x| x * scale));
                let e = match prev {
                    Some(p) => e.make_compatible(&p),
                    None => e,
                };
                *o = e.angles.map(|x| x / scale);
                prev = Some(e);
            }
        };
        if flat.len() < GIL_ROWS {
            scan(flat);
        } else {
            py.detach(|| scan(flat));
        }
    }
    Ok(out)
}

/// The `ValueError` for a swing-twist axis or quaternion versor refuses.
fn axis_error(e: versor::Error, i: usize) -> PyErr {
    PyValueError::new_err(format!(
        "Cannot decompose rotation {i} about its axis: {e} (the axis must be finite and \
         non-zero)."
    ))
}

/// Swing and twist `[swing, twist]` (rows of 8) of unit quaternions about axes (rows of 3),
/// broadcasting a single row against many, by [`Quat::swing_twist`].
///
/// # Errors
/// `ValueError` for a zero or non-finite axis or quaternion.
#[pyfunction]
pub fn swing_twist<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    axis: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (q, ax) = (rows::<4>(&q, "quat")?, rows::<3>(&axis, "axis")?);
    let n = broadcast_len(q.len(), ax.len())?;
    let bad = Flag::new();
    let out = batch(py, n, |i| {
        match quat(&q[bi(i, q.len())]).swing_twist(vec3(&ax[bi(i, ax.len())])) {
            Ok((s, t)) => {
                let (s, t) = (arr(s), arr(t));
                [s[0], s[1], s[2], s[3], t[0], t[1], t[2], t[3]]
            }
            Err(_) => {
                bad.set(i);
                [f64::NAN; 8]
            }
        }
    });
    if let Some(i) = bad.get() {
        let e = quat(&q[bi(i, q.len())])
            .swing_twist(vec3(&ax[bi(i, ax.len())]))
            .expect_err("the row failed above");
        return Err(axis_error(e, i));
    }
    Ok(out)
}

/// Signed twist angles in (-pi, pi] of unit quaternions about axes, broadcasting, by
/// [`Quat::twist_angle`].
///
/// # Errors
/// As [`swing_twist`].
#[pyfunction]
pub fn twist_angle<'py>(
    py: Python<'py>,
    q: PyReadonlyArray2<'py, f64>,
    axis: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (q, ax) = (rows::<4>(&q, "quat")?, rows::<3>(&axis, "axis")?);
    let n = broadcast_len(q.len(), ax.len())?;
    let angle = |i: usize| quat(&q[bi(i, q.len())]).twist_angle(vec3(&ax[bi(i, ax.len())]));
    let bad = Flag::new();
    let out = batch1(py, n, |i| match angle(i) {
        Ok(a) => a,
        Err(_) => {
            bad.set(i);
            f64::NAN
        }
    });
    if let Some(i) = bad.get() {
        return Err(axis_error(angle(i).expect_err("the row failed above"), i));
    }
    Ok(out)
}

/// One of versor's keyframe curves.
enum Kind {
    Squad(Squad<f64>),
    Bezier(BezierSpline<f64>),
    BSpline(CumulativeBSpline<f64>),
}

/// A keyframe curve of versor's ([`Squad`], [`BezierSpline`] or [`CumulativeBSpline`]),
/// evaluated at many times at once.
#[pyclass(frozen)]
pub struct Curve(Kind);

impl Curve {
    fn motion(&self, t: f64) -> Result<Motion<f64>, versor::Error> {
        match &self.0 {
            Kind::Squad(c) => c.motion(t),
            Kind::Bezier(c) => c.motion(t),
            Kind::BSpline(c) => c.motion(t),
        }
    }

    fn eval(&self, t: f64) -> Result<Quat<f64>, versor::Error> {
        match &self.0 {
            Kind::Squad(c) => c.eval(t),
            Kind::Bezier(c) => c.eval(t),
            Kind::BSpline(c) => c.eval(t),
        }
    }

    /// `f(t)` at every time `t`, `ValueError` with versor's message for the first time that
    /// fails (outside the keys' range or non-finite).
    fn each<'py, const O: usize>(
        py: Python<'py>,
        t: &[f64],
        f: impl Fn(f64) -> Result<[f64; O], versor::Error> + Sync + Send,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let bad = Flag::new();
        let out = batch(py, t.len(), |j| {
            f(t[j]).unwrap_or_else(|_| {
                bad.set(j);
                [f64::NAN; O]
            })
        });
        if let Some(j) = bad.get() {
            let e = f(t[j]).expect_err("the time failed above");
            return Err(PyValueError::new_err(format!(
                "Cannot evaluate the curve at times[{j}] = {}: {e}.",
                t[j]
            )));
        }
        Ok(out)
    }
}

#[pymethods]
impl Curve {
    /// Builds the curve `kind` through unit quaternions (rows of 4) at strictly increasing
    /// `times`: "squad" ([`Squad::new`]), "bezier" ([`BezierSpline::shoemake`]),
    /// "kochanek_bartels" ([`BezierSpline::kochanek_bartels`] with `tension`, `continuity`
    /// and `bias`; all zero is Catmull-Rom) or "bspline" ([`CumulativeBSpline::new`]).
    ///
    /// # Errors
    /// `ValueError` for an unknown kind, non-finite parameters and versor's errors of
    /// [`KeyframeTrack::new`] (no keys, unequal lengths, unsorted or repeated times,
    /// non-finite or zero quaternions).
    #[new]
    pub fn new(
        kind: &str,
        times: PyReadonlyArray1<'_, f64>,
        quats: PyReadonlyArray2<'_, f64>,
        tension: f64,
        continuity: f64,
        bias: f64,
    ) -> PyResult<Self> {
        let t = slice1(&times, "times")?.to_vec();
        let q: Vec<Quat<f64>> = rows::<4>(&quats, "rotations")?.iter().map(quat).collect();
        let track = KeyframeTrack::new(t, q)
            .map_err(|e| PyValueError::new_err(format!("Invalid keyframes: {e}.")))?;
        if ![tension, continuity, bias].iter().all(|x| x.is_finite()) {
            return Err(PyValueError::new_err(
                "`tension`, `continuity` and `bias` must be finite.",
            ));
        }
        Ok(Self(match kind {
            "squad" => Kind::Squad(Squad::new(track)),
            "bezier" => Kind::Bezier(BezierSpline::shoemake(track)),
            "kochanek_bartels" => Kind::Bezier(
                BezierSpline::kochanek_bartels(track, tension, continuity, bias).map_err(|_| {
                    PyValueError::new_err(
                        "`tension`, `continuity` and `bias` must be finite, and small enough \
                         that the tangents are finite.",
                    )
                })?,
            ),
            "bspline" => Kind::BSpline(CumulativeBSpline::new(track)),
            _ => {
                return Err(PyValueError::new_err(format!(
                    "Unknown curve kind {kind:?}."
                )))
            }
        }))
    }

    /// The rotations (rows of 4) at `times`.
    ///
    /// # Errors
    /// `ValueError` for a time outside the keys' range or non-finite.
    pub fn rotations<'py>(
        &self,
        py: Python<'py>,
        times: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Self::each(py, slice1(&times, "times")?, |t| self.eval(t).map(arr))
    }

    /// Angular velocities (`order` 1) or accelerations (`order` 2), rows of 3, in the world
    /// frame or (`body`) the body frame, from [`Motion`].
    ///
    /// # Errors
    /// As [`rotations`](Self::rotations); `ValueError` for another `order`.
    pub fn rates<'py>(
        &self,
        py: Python<'py>,
        times: PyReadonlyArray1<'py, f64>,
        order: u8,
        body: bool,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let t = slice1(&times, "times")?;
        let pick: fn(&Motion<f64>) -> Vec3<f64> = match (order, body) {
            (1, false) => |m| m.angular_velocity,
            (1, true) => |m| m.angular_velocity_body,
            (2, false) => |m| m.angular_acceleration,
            (2, true) => |m| m.angular_acceleration_body,
            _ => return Err(PyValueError::new_err("`order` must be 0, 1 or 2.")),
        };
        Self::each(py, t, |t| self.motion(t).map(|m| v3(pick(&m))))
    }
}
