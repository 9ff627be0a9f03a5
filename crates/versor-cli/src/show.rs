//! `versor show`: one rotation in every representation, as a table or as JSON.

use std::io::Write;

use serde_json::json;
use versor::{DavenportAxes, EulerConvention, Frame, Quat};

use crate::error::{CliError, Failure};
use crate::frames::FrameChange;
use crate::numbers::{format_numbers, parse_numbers};
use crate::rep::{davenport_spec, Options, Rep};

/// Everything `show` prints about one rotation.
struct Shown {
    quat: Vec<f64>,
    matrix: Vec<f64>,
    rotvec: Vec<f64>,
    axis_angle: Vec<f64>,
    quat_wxyz: Vec<f64>,
    mrp: Vec<f64>,
    /// `None` at a half turn, where the Gibbs vector is infinite.
    gibbs: Option<Vec<f64>>,
    six_d: Vec<f64>,
    six_d_rows: Vec<f64>,
    euler: Vec<(EulerConvention, Vec<f64>, bool)>,
}

fn collect(q: Quat<f64>, opts: Options) -> Shown {
    let try_get = |rep: Rep| {
        let mut v = Vec::new();
        rep.write(q, opts, &mut v).ok().map(|_| v)
    };
    let get = |rep: Rep| try_get(rep).expect("only the Gibbs vector can be undefined");
    Shown {
        quat: get(Rep::Quat),
        matrix: get(Rep::Matrix),
        rotvec: get(Rep::Rotvec),
        axis_angle: get(Rep::AxisAngle),
        quat_wxyz: get(Rep::QuatWxyz),
        mrp: get(Rep::Mrp),
        gibbs: try_get(Rep::Gibbs),
        six_d: get(Rep::SixD),
        six_d_rows: get(Rep::SixDRows),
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
/// (`axis`, `angle`), `euler` (24 objects: `sequence`, `frame`, `angles`, `gimbal_lock`),
/// `quat_wxyz`, `mrp`, `gibbs` (`null` at a half turn), `6d` and `6d_rows` (two 3-vectors each),
/// and `davenport` (`frame`, `axes`, `angles`, `gimbal_lock`) when Davenport axes are given.
///
/// # Errors
/// The numbers do not make a rotation in `rep` (the location is the arguments).
pub fn show_json(rep: Rep, numbers: &[f64], opts: Options) -> Result<serde_json::Value, CliError> {
    show_json_in(rep, numbers, opts, FrameChange::NONE)
}

/// The document `versor show --json --from-frame A --to-frame B` prints: as [`show_json`],
/// with the rotation first moved into the output axis conventions (`frames`).
///
/// # Errors
/// As [`show_json`].
pub fn show_json_in(
    rep: Rep,
    numbers: &[f64],
    opts: Options,
    frames: FrameChange,
) -> Result<serde_json::Value, CliError> {
    let q = frames.rotation(rep.read(numbers, opts)?);
    Ok(json_of(rep, numbers, q, opts, None))
}

/// The Davenport angles of `q` about `axes`, in the output unit, and whether they are locked.
fn davenport_of(
    q: Quat<f64>,
    axes: Option<DavenportAxes<f64>>,
    opts: Options,
) -> Option<(DavenportAxes<f64>, [f64; 3], bool)> {
    let angle = |a: f64| if opts.degrees { a.to_degrees() } else { a };
    axes.map(|axes| {
        let d = q.to_davenport(&axes);
        (axes, d.angles.map(|a| angle(a) + 0.0), d.gimbal_lock)
    })
}

fn json_of(
    rep: Rep,
    numbers: &[f64],
    q: Quat<f64>,
    opts: Options,
    davenport: Option<DavenportAxes<f64>>,
) -> serde_json::Value {
    let mut s = collect(q, opts);
    let dav = davenport_of(q, davenport, opts);
    // JSON writes -0.0 as "-0.0"; print zeros as the table does.
    let clean = |v: &mut Vec<f64>| v.iter_mut().for_each(|x| *x += 0.0);
    clean(&mut s.quat);
    clean(&mut s.matrix);
    clean(&mut s.rotvec);
    clean(&mut s.axis_angle);
    clean(&mut s.quat_wxyz);
    clean(&mut s.mrp);
    s.gibbs.iter_mut().for_each(clean);
    clean(&mut s.six_d);
    clean(&mut s.six_d_rows);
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
    let mut doc = json!({
        "input": { "rep": rep.to_string(), "values": numbers },
        "angle_unit": if opts.degrees { "degrees" } else { "radians" },
        "quat": s.quat,
        "matrix": [&s.matrix[0..3], &s.matrix[3..6], &s.matrix[6..9]],
        "rotvec": s.rotvec,
        "axis_angle": { "axis": &s.axis_angle[..3], "angle": s.axis_angle[3] },
        "euler": euler,
        "quat_wxyz": s.quat_wxyz,
        "mrp": s.mrp,
        "gibbs": s.gibbs,
        "6d": [&s.six_d[..3], &s.six_d[3..]],
        "6d_rows": [&s.six_d_rows[..3], &s.six_d_rows[3..]],
    });
    if let Some((axes, angles, lock)) = &dav {
        doc["davenport"] = json!({
            "frame": match axes.frame() { Frame::Intrinsic => "intrinsic", Frame::Extrinsic => "extrinsic" },
            "axes": axes.axes().map(|a| a.to_array().map(|c| c + 0.0)),
            "angles": angles,
            "gimbal_lock": lock,
        });
    }
    doc
}

/// Prints the rotation given by `values` in `rep` in every representation, and its Davenport
/// angles about `davenport` if given, after moving it into the output axis conventions
/// (`frames`).
///
/// # Errors
/// Bad input values (located at the arguments), or a write error.
pub fn show<W: Write>(
    rep: Rep,
    values: &[String],
    opts: Options,
    as_json: bool,
    davenport: Option<DavenportAxes<f64>>,
    frames: FrameChange,
    out: &mut W,
) -> Result<(), Failure> {
    let mut numbers = Vec::new();
    parse_numbers(&values.join(" "), &mut numbers)?;
    let q = frames.rotation(rep.read(&numbers, opts)?);
    if as_json {
        let doc = json_of(rep, &numbers, q, opts, davenport);
        writeln!(
            out,
            "{}",
            serde_json::to_string_pretty(&doc).expect("JSON of numbers")
        )?;
        return Ok(());
    }
    let s = collect(q, opts);
    let dav = davenport_of(q, davenport, opts);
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
    writeln!(
        out,
        "quat-wxyz     w x y z        {}",
        format_numbers(&s.quat_wxyz)
    )?;
    writeln!(
        out,
        "mrp           x y z          {}",
        format_numbers(&s.mrp)
    )?;
    match &s.gibbs {
        Some(g) => writeln!(out, "gibbs         x y z          {}", format_numbers(g))?,
        None => writeln!(out, "gibbs         x y z          undefined (half turn)")?,
    }
    writeln!(
        out,
        "6d            columns 0, 1   {}",
        format_numbers(&s.six_d)
    )?;
    writeln!(
        out,
        "6d-rows       rows 0, 1      {}",
        format_numbers(&s.six_d_rows)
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
    if let Some((axes, angles, lock)) = &dav {
        let mark = if *lock {
            "   gimbal lock: third angle set to 0"
        } else {
            ""
        };
        writeln!(
            out,
            "davenport     {}   {}{mark}",
            davenport_spec(axes),
            format_numbers(angles)
        )?;
    }
    Ok(())
}
