//! [`PoseConvention`]: the world's and the body's axis conventions of an attitude or a pose,
//! and [`ConventionChange`]: rotations, quaternions, rigid transforms and 4x4 matrices moved
//! from one pair of conventions to another.

use core::fmt;
use core::str::FromStr;

use crate::{AxisChange, AxisConvention, Error, Mat4, Quat, Real, RigidTransform, RotationMatrix};

/// The two axis conventions of a `world_from_body` attitude or pose: the world's (in which the
/// rotated vectors and the translation are written) and the body's.
///
/// Written `WORLD/BODY` (`"enu/flu"`, REP 103's pairing), or one code for both (`"unity"`),
/// each part parsed by [`AxisConvention::parse`]. World and body may use different alphabets.
///
/// ```
/// use versor::{AxisConvention, PoseConvention};
/// let p: PoseConvention = "enu/flu".parse()?;
/// assert_eq!(p.world, AxisConvention::ENU);
/// assert_eq!(p.body, AxisConvention::FLU);
/// assert_eq!(p.to_string(), "ENU/FLU");
/// assert_eq!("ros".parse::<PoseConvention>()?, PoseConvention::same(AxisConvention::FLU));
/// # Ok::<(), versor::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PoseConvention {
    /// The world frame's axes.
    pub world: AxisConvention,
    /// The body frame's axes.
    pub body: AxisConvention,
}

impl PoseConvention {
    /// A world and a body convention.
    pub const fn new(world: AxisConvention, body: AxisConvention) -> Self {
        Self { world, body }
    }

    /// The same convention for world and body (a game engine's scene).
    pub const fn same(c: AxisConvention) -> Self {
        Self { world: c, body: c }
    }

    /// Parses `WORLD/BODY` or a single code for both.
    ///
    /// # Errors
    /// [`Error::InvalidAxisCode`] for a part that is not a code or alias, or more than one `/`.
    pub fn parse(s: &str) -> Result<Self, Error> {
        match s.split_once('/') {
            None => AxisConvention::parse(s).map(Self::same),
            Some((w, b)) if !b.contains('/') => Ok(Self::new(
                AxisConvention::parse(w)?,
                AxisConvention::parse(b)?,
            )),
            Some(_) => Err(Error::InvalidAxisCode),
        }
    }

    /// The change from this pair of conventions to `to`; see [`ConventionChange::new`].
    ///
    /// # Errors
    /// As [`ConventionChange::new`].
    pub fn change_to(self, to: Self) -> Result<ConventionChange, Error> {
        ConventionChange::new(self, to)
    }
}

impl fmt::Display for PoseConvention {
    /// `WORLD/BODY`, or one code when both are the same.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.world == self.body {
            write!(f, "{}", self.world)
        } else {
            write!(f, "{}/{}", self.world, self.body)
        }
    }
}

impl FromStr for PoseConvention {
    type Err = Error;
    /// As [`PoseConvention::parse`].
    fn from_str(s: &str) -> Result<Self, Error> {
        Self::parse(s)
    }
}

/// A change of conventions for attitudes and poses: a `world_from_body` rotation `R` given in
/// world convention `Wa` and body convention `Ba` becomes, in `Wb` and `Bb`,
///
/// `R' = C_Wb^T C_Wa R C_Ba^T C_Bb = M_W R M_B^T`,
///
/// with `M_W` and `M_B` the two [`AxisChange`]s. With one convention for world and body this is
/// the similarity `R_b = M R_a M^T`. Vectors in the world (a translation, a rotated point)
/// change by `M_W`, vectors in the body by `M_B`.
///
/// # Exactness
/// `M_W` and `M_B` are signed permutations, so rotation matrices, 4x4 matrices, translations
/// and points are converted without rounding, and converting back gives the input bit for bit.
/// A quaternion is converted exactly (a signed permutation of `x y z w`) when the world and
/// the body change alike (`M_W = M_B`, as with a single code on each side) or differ by a half
/// turn about a reference axis; otherwise (ENU/FLU to NED/FRD: `M_W = R_z(90°) M_B`) the
/// quaternion is multiplied by that turn's quaternion, whose components (`√½`, `½`) are
/// rounded: an error of a few ulps.
///
/// # Left-handed conventions and positive angles
/// A rotation matrix or quaternion acts on coordinates by the same formulas in every
/// convention. In a left-handed frame, a positive angle therefore turns by the **left-hand
/// rule**: with the left thumb along the axis, the fingers curl in the positive direction
/// (clockwise seen from the tip of the axis). Unity's rotation by +90° about its up axis (`y`)
/// turns forward (`z`) into right (`x`), a clockwise turn seen from above; in ROS coordinates
/// it is a rotation by -90° about `z`:
///
/// ```
/// use versor::{AxisConvention, PoseConvention, Quat};
/// let unity = PoseConvention::same(AxisConvention::RUF);
/// let ros = PoseConvention::same(AxisConvention::FLU);
/// let change = unity.change_to(ros)?;
/// let yaw = Quat::new(0.0, 0.7071067811865476, 0.0, 0.7071067811865476); // +90° about y
/// let q = change.convert_quat(yaw);
/// assert_eq!(q.to_array(), [0.0, 0.0, -0.7071067811865476, 0.7071067811865476]);
/// # Ok::<(), versor::Error>(())
/// ```
///
/// The change is defined only when it maps rotations to rotations: `det M_W = det M_B`, that
/// is, the world and the body change handedness together (Unity to ROS changes both;
/// ENU/FLU to ENU/RUF would turn a rotation into a reflection).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ConventionChange {
    world: AxisChange,
    body: AxisChange,
}

impl ConventionChange {
    /// The change from the conventions `from` to `to`.
    ///
    /// # Errors
    /// [`Error::AlphabetMismatch`] when a world code would become a body code or the reverse
    /// (`from.world` and `to.world` in different alphabets, or `from.body` and `to.body`);
    /// [`Error::HandednessMismatch`] when only one of world and body changes handedness (the
    /// result would be a reflection).
    pub fn new(from: PoseConvention, to: PoseConvention) -> Result<Self, Error> {
        let world = from.world.change_to(to.world)?;
        let body = from.body.change_to(to.body)?;
        if world.determinant() != body.determinant() {
            return Err(Error::HandednessMismatch);
        }
        Ok(Self { world, body })
    }

    /// The world's change of axes `M_W` (for translations and points in the world).
    pub const fn world(&self) -> AxisChange {
        self.world
    }

    /// The body's change of axes `M_B` (for points in the body).
    pub const fn body(&self) -> AxisChange {
        self.body
    }

    /// The change back.
    pub fn inverse(&self) -> Self {
        Self {
            world: self.world.inverse(),
            body: self.body.inverse(),
        }
    }

    /// `M_W R M_B^T`. Exact: each element is one element of `r`, possibly negated.
    pub fn convert_rotation_matrix<T: Real>(&self, r: &RotationMatrix<T>) -> RotationMatrix<T> {
        let a = r.as_mat3().to_rows_array();
        let mut out = [[T::ZERO; 3]; 3];
        for (j, row) in out.iter_mut().enumerate() {
            let (wj, nj) = self.world.row_source(j);
            for (k, x) in row.iter_mut().enumerate() {
                let (bk, nk) = self.body.row_source(k);
                let v = a[wj][bk];
                *x = if nj != nk { -v } else { v };
            }
        }
        RotationMatrix::from_orthonormal_unchecked(crate::Mat3::from_rows_array(out))
    }

    /// The same rotation as [`convert_rotation_matrix`](Self::convert_rotation_matrix), as a
    /// quaternion, returned [canonical](Quat::canonical) (`w >= 0`).
    ///
    /// With `M_W = N M_B` (`N` a rotation by a multiple of 90°): the body change alone is
    /// `q_B = (det M_B · M_B v, w)` (a proper `M` rotates the axis; an improper `-M` is a
    /// proper rotation with the same similarity), and then `q' = n q_B` with `n` the
    /// quaternion of `N`. Exact unless `N` is a quarter or third turn (see the type's docs).
    pub fn convert_quat<T: Real>(&self, q: Quat<T>) -> Quat<T> {
        let v = self.body.vector(q.vector());
        let v = if self.body.determinant() < 0 { -v } else { v };
        let q_b = Quat::from_parts(v, q.scalar());
        let n = self.world.after(&self.body.inverse());
        let out = if n.is_identity() {
            q_b
        } else if let Some(k) = half_turn_axis(&n) {
            mul_axis(k, q_b)
        } else {
            let n =
                Quat::from_rotation_matrix(&RotationMatrix::from_orthonormal_unchecked(n.matrix()));
            n * q_b
        };
        out.canonical()
    }

    /// The pose `(R, t)` in the new conventions: `(convert_quat(R), M_W t)`. The translation is
    /// exact; the rotation as for [`convert_quat`](Self::convert_quat).
    pub fn convert_rigid<T: Real>(&self, p: &RigidTransform<T>) -> RigidTransform<T> {
        RigidTransform::new(
            self.convert_quat(p.rotation),
            self.world.vector(p.translation),
        )
    }

    /// A homogeneous 4x4 matrix mapping body points to world points, in the new conventions:
    /// `diag(M_W, 1) A diag(M_B, 1)^T`. Any matrix (affine, scaled, projective) is accepted.
    /// Exact.
    pub fn convert_mat4<T: Real>(&self, m: &Mat4<T>) -> Mat4<T> {
        let a = m.to_rows_array();
        let source = |c: &AxisChange, j: usize| {
            if j == 3 {
                (3, false)
            } else {
                c.row_source(j)
            }
        };
        let mut out = [[T::ZERO; 4]; 4];
        for (j, row) in out.iter_mut().enumerate() {
            let (wj, nj) = source(&self.world, j);
            for (k, x) in row.iter_mut().enumerate() {
                let (bk, nk) = source(&self.body, k);
                let v = a[wj][bk];
                *x = if nj != nk { -v } else { v };
            }
        }
        Mat4::from_rows_array(out)
    }
}

/// For a half turn `N` about a reference axis (a diagonal signed permutation with two `-1`),
/// that axis `k`: the quaternion of `N` is then `e_k` (or `-e_k`, the same rotation).
fn half_turn_axis(n: &AxisChange) -> Option<usize> {
    let diagonal = (0..3).all(|j| n.row_source(j).0 == j);
    let negated = (0..3).filter(|&j| n.row_source(j).1).count();
    if diagonal && negated == 2 {
        (0..3).find(|&j| !n.row_source(j).1)
    } else {
        None
    }
}

/// `e_k q` for a unit axis `e_k`: `(w e_k + e_k × v, -v_k)`, a signed permutation of `q`'s
/// components.
fn mul_axis<T: Real>(k: usize, q: Quat<T>) -> Quat<T> {
    let [x, y, z, w] = q.to_array();
    match k {
        0 => Quat::new(w, -z, y, -x),
        1 => Quat::new(z, w, -x, -y),
        _ => Quat::new(-y, x, w, -z),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AxisAlphabet, Vec3};

    #[test]
    fn mul_axis_is_the_product() {
        let q = Quat::new(0.1, -0.7, 0.3, 0.6).normalize();
        for k in 0..3 {
            let e = Quat::from_vector(Vec3::<f64>::unit(k));
            assert_eq!(mul_axis(k, q), e * q);
        }
    }

    #[test]
    fn half_turns_are_found() {
        use AxisConvention as A;
        let all = A::all(AxisAlphabet::Body);
        let mut half = 0;
        for c in all {
            let n = A::FLU.change_to(c).unwrap();
            if !n.preserves_handedness() {
                continue;
            }
            let m = n.matrix::<f64>();
            let diagonal = (0..3).all(|j| m.get(j, j) != 0.0);
            let face_half_turn = diagonal && m.trace() == -1.0;
            assert_eq!(half_turn_axis(&n).is_some(), face_half_turn, "{c}");
            half += usize::from(face_half_turn);
        }
        // Of the cube group's 9 half turns, the 3 about the reference axes have quaternions
        // +-e_k; the 6 about edge diagonals have components sqrt(1/2).
        assert_eq!(half, 3);
    }

    #[test]
    fn mismatches_are_refused() {
        use AxisConvention as A;
        let p = PoseConvention::new;
        assert_eq!(
            ConventionChange::new(p(A::ENU, A::FLU), p(A::FLU, A::FLU)),
            Err(Error::AlphabetMismatch)
        );
        assert_eq!(
            ConventionChange::new(p(A::ENU, A::FLU), p(A::ENU, A::RUF)),
            Err(Error::HandednessMismatch)
        );
        assert_eq!(
            PoseConvention::parse("enu/flu/frd"),
            Err(Error::InvalidAxisCode)
        );
    }
}
