//! `versor interpolate`: rotations at requested times from keyframes on standard input.

use std::io::{BufRead, Write};

use versor::{
    BezierSpline, CumulativeBSpline, Error, KeyframeTrack, Motion, Quat, RotationSpline, Squad,
};

use crate::error::{CliError, Failure, Location};
use crate::lines::{for_each_line, line_error};
use crate::numbers::{parse_numbers, push_numbers};

/// The interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    /// Piecewise spherical linear interpolation between neighbouring keyframes.
    Slerp,
    /// Shoemake's spherical quadrangle interpolation (C1, ignores time spacing).
    Squad,
    /// Cubic spherical Bezier segments with Shoemake's 1985 control points.
    Bezier,
    /// Cubic spherical Bezier segments with Catmull-Rom tangents (time-aware).
    CatmullRom,
    /// Cumulative cubic B-spline (C2, approximating: passes only the end keys).
    Bspline,
    /// C2 cubic spline in rotation-vector coordinates, as scipy's RotationSpline.
    Spline,
}

/// A fitted curve of any method.
pub enum Curve {
    /// Piecewise slerp.
    Slerp(KeyframeTrack<f64>),
    /// Squad.
    Squad(Squad<f64>),
    /// Bezier or Catmull-Rom.
    Bezier(BezierSpline<f64>),
    /// The cumulative B-spline.
    Bspline(CumulativeBSpline<f64>),
    /// The C2 rotation-vector spline.
    Spline(RotationSpline<f64>),
}

impl Curve {
    /// Fits `method` to the keyframes.
    ///
    /// # Errors
    /// Only the spline can fail (a singular system for its knot rates).
    pub fn fit(method: Method, track: KeyframeTrack<f64>) -> Result<Self, Error> {
        Ok(match method {
            Method::Slerp => Curve::Slerp(track),
            Method::Squad => Curve::Squad(Squad::new(track)),
            Method::Bezier => Curve::Bezier(BezierSpline::shoemake(track)),
            Method::CatmullRom => Curve::Bezier(BezierSpline::catmull_rom(track)),
            Method::Bspline => Curve::Bspline(CumulativeBSpline::new(track)),
            Method::Spline => Curve::Spline(RotationSpline::new(track)?),
        })
    }

    /// The rotation and its derivatives at `t`.
    ///
    /// # Errors
    /// A time outside the keyframes' range.
    pub fn motion(&self, t: f64) -> Result<Motion<f64>, Error> {
        match self {
            Curve::Slerp(c) => c.slerp_motion(t),
            Curve::Squad(c) => c.motion(t),
            Curve::Bezier(c) => c.motion(t),
            Curve::Bspline(c) => c.motion(t),
            Curve::Spline(c) => c.motion(t),
        }
    }
}

/// Appends the keyframe `(t, q)` read from line `n`, refusing a time that is not after the
/// previous keyframe's (the message `versor interpolate` and `versor serve` both give).
///
/// # Errors
/// `t` is not greater than the last time in `times`.
pub fn push_keyframe(
    times: &mut Vec<f64>,
    quats: &mut Vec<Quat<f64>>,
    n: usize,
    t: f64,
    q: Quat<f64>,
) -> Result<(), Failure> {
    if let Some(&prev) = times.last() {
        if t <= prev {
            return Err(line_error(
                n,
                format!("time {t} is not after the previous keyframe's time {prev}"),
            ));
        }
    }
    times.push(t);
    quats.push(q);
    Ok(())
}

/// Reads keyframes `time x y z w` from `input` (blank lines skipped).
///
/// # Errors
/// A bad line (count, number, zero quaternion, time not after the previous one), named by its
/// number, or no keyframes at all.
pub fn read_keyframes<R: BufRead>(input: R) -> Result<KeyframeTrack<f64>, Failure> {
    let mut times = Vec::new();
    let mut quats = Vec::new();
    for_each_line(input, |n, v| {
        if v.is_empty() {
            return Ok(());
        }
        if v.len() != 5 {
            return Err(line_error(
                n,
                format!("expected 5 numbers (time x y z w), got {}", v.len()),
            ));
        }
        let q = Quat::new(v[1], v[2], v[3], v[4]);
        if q.try_normalize().is_err() {
            return Err(line_error(n, "zero quaternion (it has no direction)"));
        }
        push_keyframe(&mut times, &mut quats, n, v[0], q)
    })?;
    KeyframeTrack::new(times, quats).map_err(|e| {
        Failure::Input(match e {
            Error::EmptyTrack => CliError::args("no keyframes on standard input"),
            other => CliError::args(other.to_string()),
        })
    })
}

/// Parses the `--at` list `T1,T2,...` (commas and/or spaces).
///
/// # Errors
/// A time that is not a finite number, or an empty list.
pub fn parse_times(at: &str) -> Result<Vec<f64>, CliError> {
    let mut times = Vec::new();
    parse_numbers(at, &mut times).map_err(|e| e.at(Location::Option("--at")))?;
    if times.is_empty() {
        return Err(CliError::args("no times given").at(Location::Option("--at")));
    }
    Ok(times)
}

/// Reads keyframes `time x y z w` (strictly increasing times, non-zero quaternions, normalised
/// here) and writes `time x y z w` for each requested time, quaternion canonical (`w >= 0`);
/// with `velocity`, three more columns `wx wy wz`: the world-frame angular velocity, radians
/// per unit of time.
///
/// # Errors
/// A bad keyframe line (count, number, zero quaternion, time not after the previous one), no
/// keyframes, a requested time outside the keyframes' range, or an I/O error.
pub fn interpolate<R: BufRead, W: Write>(
    method: Method,
    at: &[f64],
    velocity: bool,
    input: R,
    out: &mut W,
) -> Result<(), Failure> {
    let track = read_keyframes(input)?;
    let curve = Curve::fit(method, track).map_err(|e| CliError::args(e.to_string()))?;
    let mut line = String::new();
    let mut ryu = ryu::Buffer::new();
    for &t in at {
        let m = curve
            .motion(t)
            .map_err(|e| CliError::args(e.to_string()).at(Location::Option("--at")))?;
        line.clear();
        let q = m.rotation.normalize().canonical();
        push_numbers(&mut line, &[t, q.x, q.y, q.z, q.w], &mut ryu);
        if velocity {
            line.push(' ');
            push_numbers(&mut line, &m.angular_velocity.to_array(), &mut ryu);
        }
        line.push('\n');
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}
