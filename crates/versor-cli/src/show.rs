//! `versor show`: one rotation in every representation, as a table or as JSON.

use std::io::Write;

use serde_json::json;
use versor::{EulerConvention, Frame, Quat};

use crate::error::{CliError, Failure};
use crate::frames::FrameChange;
use crate::numbers::{format_numbers, parse_numbers};
use crate::rep::{Options, Rep};

/// Everything `show` prints about one rotation.
struct Shown {
    quat: Vec<f64>,
    matrix: Vec<f64>,
    rotvec: Vec<f64>,
    axis_angle: Vec<f64>,
    euler: Vec<(EulerConvention, Vec<f64>, bool)>,
}

fn collect(q: Quat<f64>, opts: Options) -> Shown {
    let get = |rep: Rep| {
        let mut v = Vec::new();
        rep.write(q, opts, &mut v);
        v
    };
    Shown {
        quat: get(Rep::Quat),
        matrix: get(Rep::Matrix),
        rotvec: get(Rep::Rotvec),
        axis_angle: get(Rep::AxisAngle),
        euler: EulerConvention::ALL
            .into_iter()
            .map(|c| (c, get(Rep::Euler(c)), q.to_euler(c).is_gimbal_locked()))
            .collect(),
    }
}

/// The document `versor show --json` prints for the rotation given by `numbers` in `rep`: the
/// one schema of the command line and of `versor serve`'s `/api/show`.
///
/// Keys: `input` (`rep`, `values`), `angle_unit` (`"degrees"` or `"radians"`), then one key per
/// representation: `quat` (x y z w, canonical), `matrix` (three rows), `rotvec`, `axis_angle`
/// (`axis`, `angle`) and `euler` (24 objects: `sequence`, `frame`, `angles`, `gimbal_lock`).
///
/// # Errors
/// The numbers do not make a rotation in `rep` (the location is the arguments).
pub fn show_json(rep: Rep, numbers: &[f64], opts: Options) -> Result<serde_json::Value, CliError> {
    let q = rep.read(numbers, opts)?;
    Ok(json_of(rep, numbers, q, opts))
}

fn json_of(rep: Rep, numbers: &[f64], q: Quat<f64>, opts: Options) -> serde_json::Value {
    let mut s = collect(q, opts);
    // JSON writes -0.0 as "-0.0"; print zeros as the table does.
    let clean = |v: &mut Vec<f64>| v.iter_mut().for_each(|x| *x += 0.0);
    clean(&mut s.quat);
    clean(&mut s.matrix);
    clean(&mut s.rotvec);
    clean(&mut s.axis_angle);
    s.euler.iter_mut().for_each(|(_, a, _)| clean(a));
    let euler: Vec<_> = s
        .euler
        .iter()
        .map(|(c, a, lock)| {
            json!({
                "sequence": c.name(),
                "frame": match c.frame() { Frame::Intrinsic => "intrinsic", Frame::Extrinsic => "extrinsic" },
                "angles": a,
                "gimbal_lock": lock,
            })
        })
        .collect();
    json!({
        "input": { "rep": rep.to_string(), "values": numbers },
        "angle_unit": if opts.degrees { "degrees" } else { "radians" },
        "quat": s.quat,
        "matrix": [&s.matrix[0..3], &s.matrix[3..6], &s.matrix[6..9]],
        "rotvec": s.rotvec,
        "axis_angle": { "axis": &s.axis_angle[..3], "angle": s.axis_angle[3] },
        "euler": euler,
    })
}

/// Prints the rotation given by `values` in `rep` in every representation, after moving it into
/// the output axis conventions (`frames`).
///
/// # Errors
/// Bad input values (located at the arguments), or a write error.
pub fn show<W: Write>(
    rep: Rep,
    values: &[String],
    opts: Options,
    as_json: bool,
    frames: FrameChange,
    out: &mut W,
) -> Result<(), Failure> {
    let mut numbers = Vec::new();
    parse_numbers(&values.join(" "), &mut numbers)?;
    let q = frames.rotation(rep.read(&numbers, opts)?);
    if as_json {
        let doc = json_of(rep, &numbers, q, opts);
        writeln!(
            out,
            "{}",
            serde_json::to_string_pretty(&doc).expect("JSON of numbers")
        )?;
        return Ok(());
    }
    let s = collect(q, opts);
    let unit = if opts.degrees { "degrees" } else { "radians" };
    writeln!(
        out,
        "input         {rep} {}   (angles in {unit})",
        format_numbers(&numbers)
    )?;
    writeln!(
        out,
        "quat          x y z w        {}",
        format_numbers(&s.quat)
    )?;
    for (i, row) in s.matrix.chunks(3).enumerate() {
        let label = if i == 0 {
            "matrix        row-major      "
        } else {
            "                             "
        };
        writeln!(out, "{label}{}", format_numbers(row))?;
    }
    writeln!(
        out,
        "rotvec        x y z          {}",
        format_numbers(&s.rotvec)
    )?;
    writeln!(
        out,
        "axis-angle    x y z angle    {}",
        format_numbers(&s.axis_angle)
    )?;
    for (i, (c, a, lock)) in s.euler.iter().enumerate() {
        let label = if i == 0 { "euler" } else { "" };
        let frame = match c.frame() {
            Frame::Intrinsic => "intrinsic",
            Frame::Extrinsic => "extrinsic",
        };
        let mark = if *lock {
            "   gimbal lock: third angle set to 0"
        } else {
            ""
        };
        writeln!(
            out,
            "{label:<14}{:<5}{frame:<10}{}{mark}",
            c.name(),
            format_numbers(a)
        )?;
    }
    Ok(())
}
