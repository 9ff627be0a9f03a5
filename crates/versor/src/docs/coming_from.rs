//! # Coming from glam, nalgebra or scipy
//!
//! "You used X there, use Y here." The conventions are the same as all three (Hamilton
//! quaternions stored `(x, y, z, w)`, active rotations, column vectors, right-handed frames),
//! except where noted. Documentation only; it contains no items.
//!
//! ## Types
//!
//! | glam | nalgebra | scipy | versor |
//! | --- | --- | --- | --- |
//! | `Vec3` / `DVec3` | `Vector3<T>`, `Point3<T>` | `ndarray (3,)` | [`Vec3<T>`](crate::Vec3) (points and directions) |
//! | `Vec4` | `Vector4<T>` | | [`Vec4<T>`](crate::Vec4) (homogeneous) |
//! | `Mat3` | `Matrix3<T>` | `(3, 3)` array | [`Mat3<T>`](crate::Mat3) |
//! | `Mat4` | `Matrix4<T>` | `(4, 4)` array | [`Mat4<T>`](crate::Mat4) |
//! | `Affine3A` | `Affine3<T>` | | [`Affine3<T>`](crate::Affine3) |
//! | `Quat` | `UnitQuaternion<T>` | `Rotation` (`as_quat`) | [`Quat<T>`](crate::Quat) |
//! | (`Mat3`) | `Rotation3<T>` | `Rotation` (`as_matrix`) | [`RotationMatrix<T>`](crate::RotationMatrix) (checked) |
//! | `EulerRot` | (roll-pitch-yaw only) | sequence strings `"xyz"`, `"ZYX"` | [`EulerConvention`](crate::EulerConvention) |
//! | (`to_scaled_axis`) | (`scaled_axis`) | `Rotation` (`as_rotvec`) | [`RotationVector<T>`](crate::RotationVector) |
//! | (`to_axis_angle`) | (`axis_angle`) | | [`AxisAngle<T>`](crate::AxisAngle) |
//! | | `Isometry3<T>` | | `RigidTransform<T>` |
//! | | | `Slerp` | [`KeyframeTrack::slerp`](crate::KeyframeTrack::slerp) |
//! | | | `RotationSpline` | [`RotationSpline<T>`](crate::RotationSpline) |
//!
//! ## Functions
//!
//! | glam | nalgebra | scipy | versor |
//! | --- | --- | --- | --- |
//! | `Quat::from_xyzw(x, y, z, w)` | `Quaternion::new(w, i, j, k)` (scalar first!) | `from_quat([x, y, z, w])` | [`Quat::new(x, y, z, w)`](crate::Quat::new) |
//! | `Quat::from_axis_angle(axis, angle)` | `UnitQuaternion::from_axis_angle(&unit, angle)` | `from_rotvec(axis * angle)` | [`Quat::from_axis_angle`](crate::Quat::from_axis_angle) (returns `Result`: a zero axis is an error) |
//! | `Quat::from_scaled_axis(v)` | `UnitQuaternion::from_scaled_axis(v)` | `from_rotvec(v)` | [`RotationVector::new(v).to_quat()`](crate::RotationVector::to_quat) |
//! | `q.to_scaled_axis()` | `q.scaled_axis()` | `as_rotvec()` | [`q.to_rotation_vector()`](crate::Quat::to_rotation_vector) |
//! | `Quat::from_euler(EulerRot::ZYX, a, b, c)` | `UnitQuaternion::from_euler_angles(roll, pitch, yaw)` | `from_euler("ZYX", [a, b, c])` | [`Quat::from_euler(EulerConvention::INTRINSIC_ZYX, [a, b, c])`](crate::Quat::from_euler) |
//! | `EulerRot::XYZEx` | | `"xyz"` | `EulerConvention::EXTRINSIC_XYZ` |
//! | `q.to_euler(EulerRot::ZYX)` | `q.euler_angles()` (returns roll, pitch, yaw) | `as_euler("ZYX")` | [`q.to_euler(EulerConvention::INTRINSIC_ZYX)`](crate::Quat::to_euler) (exact near gimbal lock) |
//! | `Quat::from_mat3(&m)` | `UnitQuaternion::from_rotation_matrix(&r)` | `from_matrix(m)` | [`RotationMatrix::from_mat3(m)?.to_quat()`](crate::RotationMatrix::to_quat) |
//! | `Mat3::from_quat(q)` | `q.to_rotation_matrix()` | `as_matrix()` | [`q.to_rotation_matrix()`](crate::Quat::to_rotation_matrix) |
//! | | `Rotation3::from_matrix(&m)` (may not terminate on some inputs) | `from_matrix(m)` (projects) | [`RotationMatrix::from_mat3_nearest`](crate::RotationMatrix::from_mat3_nearest) (always terminates) |
//! | `q * v` | `q * v` | `apply(v)` | [`q * v`](crate::Quat::rotate) |
//! | `a * b` | `a * b` | `a * b` | `a * b` (first `b`, then `a`, in all four) |
//! | `q.inverse()` | `q.inverse()` | `inv()` | [`q.conjugate()`](crate::Quat::conjugate) for unit `q`; [`q.inverse()`](crate::Quat::inverse) in general (`Result`) |
//! | `a.slerp(b, t)` | `a.slerp(&b, t)` | `Slerp([0, 1], ...)(t)` | [`a.slerp(b, t)`](crate::Quat::slerp) |
//! | `Quat::from_rotation_arc(a, b)` | `UnitQuaternion::rotation_between(&a, &b)` (`None` when antiparallel) | `align_vectors` | [`Quat::from_rotation_arc(a, b)`](crate::Quat::from_rotation_arc) (exact half turn when antiparallel) |
//! | `q.angle_between(p)` | `q.angle_to(&p)` | `(a.inv() * b).magnitude()` | [`q.angle_to(p)`](crate::Quat::angle_to) |
//! | | `Quaternion::new(w, i, j, k)` | `from_quat(q, scalar_first=True)` | [`Quat::from_wxyz(w, x, y, z)`](crate::Quat::from_wxyz), [`to_wxyz_array`](crate::Quat::to_wxyz_array) |
//! | | | `from_mrp(p)`, `as_mrp()` | [`Mrp::new(p).to_quat()`](crate::Mrp::to_quat), [`Mrp::from_quat(q)`](crate::Mrp::from_quat) (tie rule at the half turn) |
//! | | | | [`GibbsVector`](crate::GibbsVector) (`Error::HalfTurn` at the half turn) |
//! | | | `from_davenport(axes, order, angles)`, `as_davenport` | [`Quat::from_davenport`](crate::Quat::from_davenport), [`q.to_davenport(&axes)`](crate::Quat::to_davenport) ([`DavenportAxes`](crate::DavenportAxes) checks `|e1 . e2|`, `|e2 . e3|`) |
//! | | | | [`RotationMatrix::to_6d`](crate::RotationMatrix::to_6d) (Zhou et al.), [`to_6d_rows`](crate::RotationMatrix::to_6d_rows) (PyTorch3D) |
//! | `Mat4::inverse()` (no error) | `try_inverse()` (`Option`) | `np.linalg.inv` | [`m.inverse()`](crate::Mat4::inverse) (`Result`: `Singular`) |
//! | `Mat4::to_scale_rotation_translation()` (no shear) | | | [`m.decompose()`](crate::Mat4::decompose) (with shear; as transforms3d's `decompose44`) |
//!
//! ## Differences to watch
//!
//! - **Errors instead of silent garbage.** Where glam returns NaN or an identity and nalgebra an
//!   `Option`, versor returns a [`Result`] with a named [`Error`](crate::Error).
//! - **scipy's quaternion is scalar-last like versor**; nalgebra's constructor is scalar-first.
//! - **Gimbal lock.** scipy snaps to lock within 1e-7 and warns; versor extracts exact angles
//!   up to 4 ulps from lock and sets the third angle to zero only at lock itself.
//! - **Canonical forms.** versor's conversions return `w >= 0` quaternions, `|r| <= pi`
//!   rotation vectors and angles in documented ranges; [`Quat::canonical`](crate::Quat::canonical)
//!   is scipy's `canonical=True`.
