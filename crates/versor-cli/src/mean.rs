//! `versor mean`: the chordal L2 mean of the rotations on standard input.

use std::io::{BufRead, Write};

use versor::{Error, Quat};

use crate::error::{CliError, Failure};
use crate::lines::{for_each_line, line_error};
use crate::numbers::format_numbers;

/// Reads one rotation `x y z w` per line (plus a fifth number, its weight, when `weighted`)
/// and writes their chordal L2 mean as one line `x y z w`, canonical (`w >= 0`): the rotation
/// minimising the weighted sum of squared Frobenius distances between rotation matrices, as
/// scipy's `Rotation.mean` ([`Quat::chordal_mean`]). Quaternions need not be unit (they are
/// normalised) and their signs do not matter; weights must be zero or positive. Blank lines are
/// skipped.
///
/// # Errors
/// A line with the wrong count of numbers, a zero quaternion or a negative weight (its line);
/// no rotations at all, or only zero weights (arguments); an I/O error.
pub fn mean<R: BufRead, W: Write>(weighted: bool, input: R, out: &mut W) -> Result<(), Failure> {
    let want = if weighted { 5 } else { 4 };
    let mut rotations = Vec::new();
    let mut weights = Vec::new();
    for_each_line(input, |n, v| {
        if v.is_empty() {
            return Ok(());
        }
        if v.len() != want {
            let what = if weighted {
                "x y z w weight"
            } else {
                "x y z w"
            };
            return Err(line_error(
                n,
                format!("expected {want} numbers ({what}), got {}", v.len()),
            ));
        }
        let q = Quat::new(v[0], v[1], v[2], v[3]);
        if q.try_normalize().is_err() {
            return Err(line_error(n, "zero quaternion (it has no direction)"));
        }
        if weighted {
            if v[4] < 0.0 {
                return Err(line_error(n, format!("weight {} is negative", v[4])));
            }
            weights.push(v[4]);
        }
        rotations.push(q);
        Ok(())
    })?;
    let m =
        Quat::chordal_mean(&rotations, weighted.then_some(&weights[..])).map_err(|e| match e {
            Error::EmptyInput => CliError::args("no rotations on standard input"),
            other => CliError::args(other.to_string()),
        })?;
    writeln!(out, "{}", format_numbers(&m.to_array()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(weighted: bool, input: &str) -> Result<String, String> {
        let mut out = Vec::new();
        match mean(weighted, input.as_bytes(), &mut out) {
            Ok(()) => Ok(String::from_utf8(out).unwrap()),
            Err(Failure::Input(e)) => Err(e.to_string()),
            Err(Failure::Io(e)) => Err(e.to_string()),
        }
    }

    #[test]
    fn mean_of_two_and_errors() {
        // The identity and a quarter turn about z: the eighth turn.
        let s = run(false, "0 0 0 1\n\n0 0 1 1\n").unwrap();
        let v: Vec<f64> = s.split_whitespace().map(|t| t.parse().unwrap()).collect();
        let (sin, cos) = (std::f64::consts::PI / 8.0).sin_cos();
        assert!(
            (v[2] - sin).abs() < 1e-15 && (v[3] - cos).abs() < 1e-15,
            "{s}"
        );
        assert_eq!(
            run(false, "0 0 0 1\n1 2 3\n").unwrap_err(),
            "error: line 2: expected 4 numbers (x y z w), got 3"
        );
        assert_eq!(
            run(true, "0 0 0 1 -2\n").unwrap_err(),
            "error: line 1: weight -2 is negative"
        );
        assert_eq!(
            run(true, "0 0 0 1 0\n").unwrap_err(),
            "error: arguments: all weights are zero"
        );
        assert_eq!(
            run(false, "").unwrap_err(),
            "error: arguments: no rotations on standard input"
        );
        assert_eq!(
            run(false, "0 0 0 0\n").unwrap_err(),
            "error: line 1: zero quaternion (it has no direction)"
        );
    }
}
