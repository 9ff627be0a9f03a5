//! [`Rep`]: the rotation representations of the command line, and their number formats.

use std::fmt;
use std::str::FromStr;

use versor::{
    AxisAngle, DavenportAxes, Error, EulerAngles, EulerConvention, Frame, GibbsVector, Mat3, Mrp,
    Quat, RotationMatrix, RotationVector, Vec3,
};

use crate::error::CliError;

/// The tolerance a `matrix` input must meet to be accepted as a rotation (largest element of
/// `|R^T R - I|`), unless `--nearest` is given.
pub const MATRIX_TOLERANCE: f64 = 1e-6;

/// A rotation representation as written on the command line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rep {
    /// `quat`: `x y z w` (vector part first).
    Quat,
    /// `quat-wxyz`: `w x y z` (scalar first: MATLAB, Eigen's constructor, MuJoCo, Blender).
    QuatWxyz,
    /// `matrix`: 9 numbers, row-major.
    Matrix,
    /// `rotvec`: `x y z`, the rotation vector (angle = length).
    Rotvec,
    /// `axis-angle`: `x y z angle`.
    AxisAngle,
    /// `euler:SEQ`: three angles in the convention SEQ (scipy's letters).
    Euler(EulerConvention),
    /// `mrp`: `x y z`, modified Rodrigues parameters `axis tan(angle/4)` (output `|p| <= 1`).
    Mrp,
    /// `gibbs`: `x y z`, the Gibbs vector `axis tan(angle/2)` (undefined at a half turn).
    Gibbs,
    /// `6d`: the first two matrix columns (Zhou et al. 2019), `c0x c0y c0z c1x c1y c1z`.
    SixD,
    /// `6d-rows`: the first two matrix rows (PyTorch3D), `r0x r0y r0z r1x r1y r1z`.
    SixDRows,
    /// `davenport:FRAME:AX1:AX2:AX3`: three angles about the given axes (normalised; consecutive
    /// ones perpendicular), `FRAME` `intrinsic` or `extrinsic`.
    Davenport(DavenportAxes<f64>),
}

/// How numbers are read and written (the `--degrees` and `--nearest` options of every
/// rotation command).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::Args)]
pub struct Options {
    /// Angle inputs and outputs in degrees (Euler angles, the axis-angle angle, the rotation
    /// vector's length).
    #[arg(long)]
    pub degrees: bool,
    /// Accept a non-orthonormal matrix by taking the nearest rotation instead of refusing it.
    #[arg(long)]
    pub nearest: bool,
}

impl Rep {
    /// How many numbers the representation takes.
    pub fn arity(self) -> usize {
        match self {
            Rep::Quat | Rep::QuatWxyz | Rep::AxisAngle => 4,
            Rep::Matrix => 9,
            Rep::Rotvec | Rep::Euler(_) | Rep::Mrp | Rep::Gibbs | Rep::Davenport(_) => 3,
            Rep::SixD | Rep::SixDRows => 6,
        }
    }

    /// What the numbers are, for error messages.
    pub fn layout(self) -> &'static str {
        match self {
            Rep::Quat => "x y z w",
            Rep::QuatWxyz => "w x y z",
            Rep::Mrp | Rep::Gibbs => "x y z",
            Rep::SixD => "c0x c0y c0z c1x c1y c1z: two columns",
            Rep::SixDRows => "r0x r0y r0z r1x r1y r1z: two rows",
            Rep::Matrix => "9 numbers, row-major",
            Rep::Rotvec => "x y z",
            Rep::AxisAngle => "x y z angle",
            Rep::Euler(_) | Rep::Davenport(_) => "three angles",
        }
    }

    /// Reads one rotation from its numbers.
    ///
    /// # Errors
    /// Wrong count of numbers, a zero quaternion, a zero axis with a non-zero angle, a matrix
    /// that is not a rotation within [`MATRIX_TOLERANCE`] (not orthonormal, or a reflection)
    /// unless `opts.nearest`, two parallel or zero 6D vectors. The location is added by the
    /// caller.
    pub fn read(self, v: &[f64], opts: Options) -> Result<Quat<f64>, CliError> {
        if v.len() != self.arity() {
            return Err(CliError::args(format!(
                "expected {} numbers for {self} ({}), got {}",
                self.arity(),
                self.layout(),
                v.len()
            )));
        }
        let angle = |a: f64| if opts.degrees { a.to_radians() } else { a };
        let q = match self {
            Rep::Quat => Quat::new(v[0], v[1], v[2], v[3])
                .try_normalize()
                .map_err(|e| describe(e, "quaternion"))?,
            Rep::QuatWxyz => Quat::from_wxyz(v[0], v[1], v[2], v[3])
                .try_normalize()
                .map_err(|e| describe(e, "quaternion"))?,
            Rep::Mrp => Mrp::new(Vec3::new(v[0], v[1], v[2])).to_quat(),
            Rep::Gibbs => GibbsVector::new(Vec3::new(v[0], v[1], v[2]))
                .to_quat()
                .map_err(|e| describe(e, "gibbs"))?,
            Rep::SixD => RotationMatrix::from_6d([v[0], v[1], v[2], v[3], v[4], v[5]])
                .map_err(|e| describe(e, "6d"))?
                .to_quat(),
            Rep::SixDRows => RotationMatrix::from_6d_rows([v[0], v[1], v[2], v[3], v[4], v[5]])
                .map_err(|e| describe(e, "6d"))?
                .to_quat(),
            Rep::Davenport(axes) => {
                Quat::from_davenport(&axes, [angle(v[0]), angle(v[1]), angle(v[2])])
            }
            Rep::Matrix => {
                let m = Mat3::from_rows_array([
                    [v[0], v[1], v[2]],
                    [v[3], v[4], v[5]],
                    [v[6], v[7], v[8]],
                ]);
                let r = if opts.nearest {
                    RotationMatrix::from_mat3_nearest(m)
                } else {
                    RotationMatrix::from_mat3_with_tolerance(m, MATRIX_TOLERANCE)
                };
                r.map_err(|e| describe(e, "matrix"))?.to_quat()
            }
            Rep::Rotvec => {
                RotationVector::new(Vec3::new(angle(v[0]), angle(v[1]), angle(v[2]))).to_quat()
            }
            Rep::AxisAngle => AxisAngle::new(Vec3::new(v[0], v[1], v[2]), angle(v[3]))
                .map_err(|e| describe(e, "axis"))?
                .to_quat(),
            Rep::Euler(conv) => {
                EulerAngles::new(conv, [angle(v[0]), angle(v[1]), angle(v[2])]).to_quat()
            }
        };
        Ok(q.normalize())
    }

    /// Writes a rotation in this representation, canonical: quaternion with `w >= 0` and unit
    /// norm; rotation vector with `|r| <= pi`; axis-angle with a unit axis and the angle in
    /// [0, pi]; Euler angles in their canonical ranges (third angle zero at gimbal lock); MRP
    /// with `|p| <= 1` (at `|p| = 1`, first non-zero component positive).
    ///
    /// # Errors
    /// A half turn has no Gibbs vector. The location is added by the caller.
    pub fn write(self, q: Quat<f64>, opts: Options, out: &mut Vec<f64>) -> Result<(), CliError> {
        out.clear();
        let angle = |a: f64| if opts.degrees { a.to_degrees() } else { a };
        match self {
            Rep::Quat => out.extend(q.canonical().to_array()),
            Rep::QuatWxyz => out.extend(q.canonical().to_wxyz_array()),
            Rep::Mrp => out.extend(Mrp::from_quat(q).p.to_array()),
            Rep::Gibbs => out.extend(
                GibbsVector::from_quat(q)
                    .map_err(|e| describe(e, "gibbs"))?
                    .g
                    .to_array(),
            ),
            Rep::SixD => out.extend(q.to_rotation_matrix().to_6d()),
            Rep::SixDRows => out.extend(q.to_rotation_matrix().to_6d_rows()),
            Rep::Davenport(axes) => out.extend(q.to_davenport(&axes).angles.map(angle)),
            Rep::Matrix => {
                for row in q.to_rotation_matrix().as_mat3().to_rows_array() {
                    out.extend(row);
                }
            }
            Rep::Rotvec => out.extend(RotationVector::from_quat(q).r.to_array().map(angle)),
            Rep::AxisAngle => {
                let aa = q.to_axis_angle();
                out.extend(aa.axis().to_array());
                out.push(angle(aa.angle()));
            }
            Rep::Euler(conv) => out.extend(q.to_euler(conv).angles.map(angle)),
        }
        Ok(())
    }
}

/// Turns a library error into the command line's wording.
fn describe(e: Error, what: &str) -> CliError {
    let msg = match e {
        Error::ZeroNorm if what == "quaternion" => "zero quaternion (it has no direction)".into(),
        Error::ZeroNorm if what == "matrix" => "zero matrix (no nearest rotation)".into(),
        Error::ZeroAxis => "zero axis with a non-zero angle".into(),
        Error::Reflection => "matrix is a reflection (determinant -1), not a rotation".into(),
        Error::NotOrthonormal { deviation } => format!(
            "matrix is not orthonormal (max |R^T R - I| = {deviation:.3e} > {MATRIX_TOLERANCE:e}); \
             use --nearest for the nearest rotation"
        ),
        Error::NonFinite => "NaN or infinity is not allowed".into(),
        Error::HalfTurn => {
            "rotation is a half turn: its Gibbs vector is infinite (undefined)".into()
        }
        Error::ZeroNorm if what == "davenport" => "zero Davenport axis".into(),
        Error::NotPerpendicular { dot } => format!(
            "consecutive Davenport axes are not perpendicular (|e_i . e_i+1| = {dot:.3e} > 1e-7)"
        ),
        Error::ParallelVectors => {
            "the two 6D vectors are zero or parallel (they span no plane)".into()
        }
        other => other.to_string(),
    };
    CliError::args(msg)
}

impl FromStr for Rep {
    type Err = CliError;
    fn from_str(s: &str) -> Result<Self, CliError> {
        match s {
            "quat" => Ok(Rep::Quat),
            "quat-wxyz" => Ok(Rep::QuatWxyz),
            "mrp" => Ok(Rep::Mrp),
            "gibbs" => Ok(Rep::Gibbs),
            "6d" => Ok(Rep::SixD),
            "6d-rows" => Ok(Rep::SixDRows),
            "matrix" => Ok(Rep::Matrix),
            "rotvec" => Ok(Rep::Rotvec),
            "axis-angle" => Ok(Rep::AxisAngle),
            _ if s.starts_with("davenport:") => {
                parse_davenport(&s["davenport:".len()..]).map(Rep::Davenport)
            }
            _ => match s.strip_prefix("euler:") {
                Some(seq) => seq.parse().map(Rep::Euler).map_err(|_| {
                    CliError::args(format!(
                        "invalid Euler sequence {seq:?}: three axes from x, y, z, all lower case \
                         (extrinsic) or all upper case (intrinsic), no axis twice in a row"
                    ))
                }),
                None => Err(CliError::args(format!(
                    "unknown representation {s:?} (expected quat, quat-wxyz, matrix, rotvec, \
                     axis-angle, euler:SEQ, mrp, gibbs, 6d, 6d-rows or \
                     davenport:FRAME:AX1:AX2:AX3)"
                ))),
            },
        }
    }
}

impl fmt::Display for Rep {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rep::Quat => f.write_str("quat"),
            Rep::QuatWxyz => f.write_str("quat-wxyz"),
            Rep::Mrp => f.write_str("mrp"),
            Rep::Gibbs => f.write_str("gibbs"),
            Rep::SixD => f.write_str("6d"),
            Rep::SixDRows => f.write_str("6d-rows"),
            Rep::Davenport(axes) => write!(f, "davenport:{}", davenport_spec(axes)),
            Rep::Matrix => f.write_str("matrix"),
            Rep::Rotvec => f.write_str("rotvec"),
            Rep::AxisAngle => f.write_str("axis-angle"),
            Rep::Euler(c) => write!(f, "euler:{c}"),
        }
    }
}

/// Parses `FRAME:AX1:AX2:AX3` (`FRAME` is `intrinsic` or `extrinsic`, each `AXi` three
/// comma-separated numbers), the axes of `davenport:...` and of `show --davenport`.
///
/// # Errors
/// A malformed spec, an axis that is not three finite numbers, a zero axis, or consecutive
/// axes that are not perpendicular within 1e-7.
pub fn parse_davenport(spec: &str) -> Result<DavenportAxes<f64>, CliError> {
    let usage = || {
        CliError::args(format!(
            "invalid Davenport axes {spec:?}: expected FRAME:AX1:AX2:AX3 with FRAME intrinsic or \
             extrinsic and each AX three comma-separated numbers, e.g. \
             extrinsic:1,0,0:0,1,0:0,0,1"
        ))
    };
    let parts: Vec<&str> = spec.split(':').collect();
    let [frame, a1, a2, a3] = parts[..] else {
        return Err(usage());
    };
    let frame = match frame {
        "intrinsic" => Frame::Intrinsic,
        "extrinsic" => Frame::Extrinsic,
        _ => return Err(usage()),
    };
    let mut axes = [Vec3::ZERO; 3];
    let mut numbers = Vec::new();
    for (axis, text) in axes.iter_mut().zip([a1, a2, a3]) {
        if text.contains(char::is_whitespace) {
            return Err(usage());
        }
        crate::numbers::parse_numbers(text, &mut numbers).map_err(|e| {
            CliError::args(format!("invalid Davenport axis {text:?}: {}", e.message))
        })?;
        if numbers.len() != 3 {
            return Err(usage());
        }
        *axis = Vec3::new(numbers[0], numbers[1], numbers[2]);
    }
    DavenportAxes::new(frame, axes).map_err(|e| describe(e, "davenport"))
}

/// `FRAME:AX1:AX2:AX3` of normalised axes, each number in its shortest round-trip form.
pub fn davenport_spec(axes: &DavenportAxes<f64>) -> String {
    let frame = match axes.frame() {
        Frame::Intrinsic => "intrinsic",
        Frame::Extrinsic => "extrinsic",
    };
    let mut s = String::from(frame);
    let mut buf = ryu::Buffer::new();
    for a in axes.axes() {
        s.push(':');
        for (i, c) in a.to_array().into_iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            crate::numbers::push_number(&mut s, c, &mut buf);
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_names() {
        assert_eq!("quat".parse::<Rep>().unwrap(), Rep::Quat);
        assert_eq!(
            "euler:ZYX".parse::<Rep>().unwrap(),
            Rep::Euler(EulerConvention::INTRINSIC_ZYX)
        );
        for bad in [
            "euler:xYz",
            "euler:xxy",
            "euler:abc",
            "euler:",
            "quaternion",
            "Quat",
        ] {
            assert!(bad.parse::<Rep>().is_err(), "{bad}");
        }
        assert_eq!(
            Rep::Euler(EulerConvention::EXTRINSIC_ZXZ).to_string(),
            "euler:zxz"
        );
    }

    #[test]
    fn read_write_degrees() {
        let o = Options {
            degrees: true,
            nearest: false,
        };
        let q = Rep::AxisAngle.read(&[0.0, 0.0, 2.0, 90.0], o).unwrap();
        let mut out = Vec::new();
        Rep::Rotvec.write(q, o, &mut out).unwrap();
        assert!((out[2] - 90.0).abs() < 1e-13, "{out:?}");
        assert!(Rep::Quat
            .read(&[0.0; 4], o)
            .unwrap_err()
            .message
            .contains("zero quaternion"));
        assert!(Rep::Quat
            .read(&[0.0; 3], o)
            .unwrap_err()
            .message
            .contains("expected 4 numbers"));
    }
}
