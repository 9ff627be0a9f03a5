//! [`Versor`]: the library under test.

use versor::{
    AxisAngle, DavenportAxes, EulerConvention, Frame, GibbsVector, Mat3, Mrp, Quat, Real,
    RotationMatrix, RotationVector, Vec3,
};

use super::{Library, Mat33, Quat4, Vec3a};

/// versor, through its public API (`Quat`, `RotationMatrix`, `EulerAngles`, `RotationVector`,
/// `AxisAngle`). Matrices enter through the checked `RotationMatrix::from_mat3`; a refusal
/// gives a NaN result, so it shows in the table.
#[derive(Clone, Copy, Debug, Default)]
pub struct Versor;

fn quat<T: Real>(q: Quat4<T>) -> Quat<T> {
    Quat::from_array(q)
}

fn vec<T: Real>(v: Vec3a<T>) -> Vec3<T> {
    Vec3::from_array(v)
}

fn rot<T: Real>(m: Mat33<T>) -> Option<RotationMatrix<T>> {
    RotationMatrix::from_mat3(Mat3::from_rows_array(m)).ok()
}

fn rows<T: Real>(r: RotationMatrix<T>) -> Mat33<T> {
    r.to_mat3().to_rows_array()
}

fn axis_angle<T: Real>(a: AxisAngle<T>) -> (Vec3a<T>, T) {
    (a.axis().to_array(), a.angle())
}

impl<T: Real> Library<T> for Versor {
    fn name(&self) -> &'static str {
        "versor"
    }
    fn quat_to_matrix(&self, q: Quat4<T>) -> Option<Mat33<T>> {
        Some(rows(quat(q).to_rotation_matrix()))
    }
    fn matrix_to_quat(&self, m: Mat33<T>) -> Option<Quat4<T>> {
        Some(rot(m).map_or([T::NAN; 4], |r| r.to_quat().to_array()))
    }
    fn euler_to_quat(&self, c: EulerConvention, angles: Vec3a<T>) -> Option<Quat4<T>> {
        Some(Quat::from_euler(c, angles).to_array())
    }
    fn euler_to_matrix(&self, c: EulerConvention, angles: Vec3a<T>) -> Option<Mat33<T>> {
        Some(rows(RotationMatrix::from_euler(c, angles)))
    }
    fn quat_to_euler(&self, c: EulerConvention, q: Quat4<T>) -> Option<Vec3a<T>> {
        Some(quat(q).to_euler(c).angles)
    }
    fn matrix_to_euler(&self, c: EulerConvention, m: Mat33<T>) -> Option<Vec3a<T>> {
        Some(rot(m).map_or([T::NAN; 3], |r| r.to_euler(c).angles))
    }
    fn rotvec_to_quat(&self, r: Vec3a<T>) -> Option<Quat4<T>> {
        Some(RotationVector::new(vec(r)).to_quat().to_array())
    }
    fn quat_to_rotvec(&self, q: Quat4<T>) -> Option<Vec3a<T>> {
        Some(quat(q).to_rotation_vector().r.to_array())
    }
    fn rotvec_to_matrix(&self, r: Vec3a<T>) -> Option<Mat33<T>> {
        Some(rows(RotationVector::new(vec(r)).to_rotation_matrix()))
    }
    fn matrix_to_rotvec(&self, m: Mat33<T>) -> Option<Vec3a<T>> {
        Some(rot(m).map_or([T::NAN; 3], |r| {
            RotationVector::from_rotation_matrix(&r).r.to_array()
        }))
    }
    fn axis_angle_to_quat(&self, axis: Vec3a<T>, angle: T) -> Option<Quat4<T>> {
        Some(AxisAngle::new(vec(axis), angle).map_or([T::NAN; 4], |a| a.to_quat().to_array()))
    }
    fn quat_to_axis_angle(&self, q: Quat4<T>) -> Option<(Vec3a<T>, T)> {
        Some(axis_angle(AxisAngle::from_quat(quat(q))))
    }
    fn axis_angle_to_matrix(&self, axis: Vec3a<T>, angle: T) -> Option<Mat33<T>> {
        Some(
            AxisAngle::new(vec(axis), angle)
                .map_or([[T::NAN; 3]; 3], |a| rows(a.to_rotation_matrix())),
        )
    }
    fn matrix_to_axis_angle(&self, m: Mat33<T>) -> Option<(Vec3a<T>, T)> {
        Some(rot(m).map_or(([T::NAN; 3], T::NAN), |r| {
            axis_angle(AxisAngle::from_rotation_matrix(&r))
        }))
    }
    fn quat_to_mrp(&self, q: Quat4<T>) -> Option<Vec3a<T>> {
        Some(Mrp::from_quat(quat(q)).p.to_array())
    }
    fn mrp_to_quat(&self, p: Vec3a<T>) -> Option<Quat4<T>> {
        Some(Mrp::new(vec(p)).to_quat().to_array())
    }
    fn quat_to_gibbs(&self, q: Quat4<T>) -> Option<Vec3a<T>> {
        Some(GibbsVector::from_quat(quat(q)).map_or([T::NAN; 3], |g| g.g.to_array()))
    }
    fn gibbs_to_quat(&self, g: Vec3a<T>) -> Option<Quat4<T>> {
        Some(
            GibbsVector::new(vec(g))
                .to_quat()
                .map_or([T::NAN; 4], |q| q.to_array()),
        )
    }
    fn six_d_to_matrix(&self, v: [T; 6]) -> Option<Mat33<T>> {
        Some(RotationMatrix::from_6d(v).map_or([[T::NAN; 3]; 3], rows))
    }
    fn davenport_to_quat(
        &self,
        axes: [Vec3a<T>; 3],
        extrinsic: bool,
        angles: Vec3a<T>,
    ) -> Option<Quat4<T>> {
        let axes = davenport_axes(axes, extrinsic)?;
        Some(Quat::from_davenport(&axes, angles).to_array())
    }
    fn quat_to_davenport(
        &self,
        axes: [Vec3a<T>; 3],
        extrinsic: bool,
        q: Quat4<T>,
    ) -> Option<Vec3a<T>> {
        let axes = davenport_axes(axes, extrinsic)?;
        Some(quat(q).to_davenport(&axes).angles)
    }
}

fn davenport_axes<T: Real>(axes: [Vec3a<T>; 3], extrinsic: bool) -> Option<DavenportAxes<T>> {
    let frame = if extrinsic {
        Frame::Extrinsic
    } else {
        Frame::Intrinsic
    };
    DavenportAxes::new(frame, axes.map(vec)).ok()
}
