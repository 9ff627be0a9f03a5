//! `versor apply`: rotate or transform points read from standard input.

use std::io::{BufRead, Write};

use versor::{Affine3, Mat4, Vec3};

use crate::error::{CliError, Failure};
use crate::frames::FrameChange;
use crate::lines::{for_each_line, line_error};
use crate::numbers::{parse_numbers, push_numbers};
use crate::rep::{Options, Rep};

/// What `apply` applies: a rotation in any [`Rep`], an affine 3x4 matrix, or a projective 4x4.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Transformer {
    /// A rotation.
    Rotation(Rep),
    /// `affine`: 12 numbers, the rows of `[A | t]`: `p' = A p + t`.
    Affine,
    /// `matrix4`: 16 numbers, row-major; points are `(p, 1)` and get the homogeneous divide.
    Matrix4,
}

impl std::str::FromStr for Transformer {
    type Err = CliError;
    fn from_str(s: &str) -> Result<Self, CliError> {
        match s {
            "affine" => Ok(Transformer::Affine),
            "matrix4" => Ok(Transformer::Matrix4),
            _ => s.parse().map(Transformer::Rotation).map_err(|e| {
                CliError::args(format!("{} (or affine, matrix4 for apply)", e.message))
            }),
        }
    }
}

/// Reads `x y z` points, one per line, and writes each transformed point as `x y z`. With
/// axis conventions (`frames`), points are read in the input body convention and written in
/// the output world convention.
///
/// # Errors
/// A bad transform (arguments), a line without exactly three numbers, a point mapped to
/// infinity by a projective matrix (its line), or an I/O error.
pub fn apply<R: BufRead, W: Write>(
    what: Transformer,
    values: &[String],
    opts: Options,
    frames: FrameChange,
    input: R,
    out: &mut W,
) -> Result<(), Failure> {
    let mut v = Vec::new();
    parse_numbers(&values.join(" "), &mut v)?;
    let m: Mat4<f64> = match what {
        Transformer::Rotation(rep) => {
            Mat4::from_mat3(*rep.read(&v, opts)?.to_rotation_matrix().as_mat3())
        }
        Transformer::Affine | Transformer::Matrix4 => {
            let n = if what == Transformer::Affine { 12 } else { 16 };
            if v.len() != n {
                return Err(
                    CliError::args(format!("expected {n} numbers, got {}", v.len())).into(),
                );
            }
            let mut rows = [[0.0; 4]; 4];
            for (k, x) in v.iter().enumerate() {
                rows[k / 4][k % 4] = *x;
            }
            if what == Transformer::Affine {
                rows[3] = [0.0, 0.0, 0.0, 1.0];
            }
            Mat4::from_rows_array(rows)
        }
    };
    let affine = Affine3::from_mat4(&m).ok();
    let mut line = String::new();
    let mut ryu = ryu::Buffer::new();
    for_each_line(input, |n, p| {
        line.clear();
        if p.is_empty() {
            line.push('\n');
        } else {
            if p.len() != 3 {
                return Err(line_error(
                    n,
                    format!("expected 3 numbers (x y z), got {}", p.len()),
                ));
            }
            let p = Vec3::new(p[0], p[1], p[2]);
            let q = match &affine {
                Some(a) => a.transform_point(p),
                None => m
                    .project_point(p)
                    .map_err(|_| line_error(n, "the point maps to infinity (w = 0)"))?,
            };
            push_numbers(&mut line, &frames.world_point(q).to_array(), &mut ryu);
            line.push('\n');
        }
        out.write_all(line.as_bytes())?;
        Ok(())
    })
}
