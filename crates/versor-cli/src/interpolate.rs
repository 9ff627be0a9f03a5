//! `versor interpolate`: rotations at requested times from keyframes on standard input.

use std::io::{BufRead, Write};

use versor::{Error, KeyframeTrack, Quat};

use crate::error::{CliError, Failure, Location};
use crate::lines::{for_each_line, line_error};
use crate::numbers::{parse_numbers, push_numbers};

/// The interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    /// Piecewise spherical linear interpolation between neighbouring keyframes.
    Slerp,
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
/// here) and writes `time x y z w` for each requested time, quaternion canonical (`w >= 0`).
///
/// # Errors
/// A bad keyframe line (count, number, zero quaternion, time not after the previous one), no
/// keyframes, a requested time outside the keyframes' range, or an I/O error.
pub fn interpolate<R: BufRead, W: Write>(
    method: Method,
    at: &[f64],
    input: R,
    out: &mut W,
) -> Result<(), Failure> {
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
        if let Some(&prev) = times.last() {
            if v[0] <= prev {
                return Err(line_error(
                    n,
                    format!(
                        "time {} is not after the previous keyframe's time {prev}",
                        v[0]
                    ),
                ));
            }
        }
        times.push(v[0]);
        quats.push(q);
        Ok(())
    })?;
    let track = KeyframeTrack::new(times, quats).map_err(|e| match e {
        Error::EmptyTrack => CliError::args("no keyframes on standard input"),
        other => CliError::args(other.to_string()),
    })?;
    let mut line = String::new();
    let mut ryu = ryu::Buffer::new();
    for &t in at {
        let q = match method {
            Method::Slerp => track.slerp(t),
        }
        .map_err(|e| CliError::args(e.to_string()).at(Location::Option("--at")))?;
        line.clear();
        let q = q.canonical();
        push_numbers(&mut line, &[t, q.x, q.y, q.z, q.w], &mut ryu);
        line.push('\n');
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}
