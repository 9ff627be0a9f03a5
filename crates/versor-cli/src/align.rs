//! `versor align`: the rotation that best maps one set of vectors onto another.

use std::io::{BufRead, Write};

use versor::{Error, Quat, Vec3};

use crate::error::{CliError, Failure};
use crate::lines::{for_each_line, line_error};
use crate::numbers::format_numbers;

/// Reads vector pairs `ax ay az bx by bz [weight]`, one per line (weight 1 when left out), and
/// writes one line `x y z w rms`: the rotation `R` minimising `sum_i w_i |a_i - R b_i|^2` (so
/// `a ~ R b`, as scipy's `Rotation.align_vectors(a, b)`; [`Quat::align_vectors`]) as a
/// canonical quaternion (`w >= 0`), and the weighted root-mean-square residual
/// `sqrt(sum w |a - R b|^2 / sum w)`. A single pair gives the shortest arc from `b` to `a`; a
/// single antiparallel pair an exact half turn. Blank lines are skipped.
///
/// With `primary`, the first line's pair is aligned exactly (scipy's infinite weight, its own
/// weight ignored) and the others are fitted about it ([`Quat::align_vectors_primary`]); `rms`
/// is then that of the other pairs (0 without them).
///
/// # Errors
/// A line with other than 6 or 7 numbers, or a negative weight (its line); no pairs, only
/// zero weights (without `primary`), or a zero primary vector (arguments); an I/O error.
pub fn align<R: BufRead, W: Write>(primary: bool, input: R, out: &mut W) -> Result<(), Failure> {
    let (mut a, mut b, mut w) = (Vec::new(), Vec::new(), Vec::new());
    for_each_line(input, |n, v| {
        if v.is_empty() {
            return Ok(());
        }
        if v.len() != 6 && v.len() != 7 {
            return Err(line_error(
                n,
                format!(
                    "expected 6 or 7 numbers (ax ay az bx by bz [weight]), got {}",
                    v.len()
                ),
            ));
        }
        let weight = v.get(6).copied().unwrap_or(1.0);
        if weight < 0.0 {
            return Err(line_error(n, format!("weight {weight} is negative")));
        }
        a.push(Vec3::new(v[0], v[1], v[2]));
        b.push(Vec3::new(v[3], v[4], v[5]));
        w.push(weight);
        Ok(())
    })?;
    let describe = |e: Error| match e {
        Error::EmptyInput => CliError::args("no vector pairs on standard input"),
        Error::ZeroNorm => CliError::args("the primary pair (first line) has a zero vector"),
        other => CliError::args(other.to_string()),
    };
    let fit = if primary {
        if a.is_empty() {
            return Err(describe(Error::EmptyInput).into());
        }
        Quat::align_vectors_primary(a[0], b[0], &a[1..], &b[1..], Some(&w[1..]))
    } else {
        Quat::align_vectors(&a, &b, Some(&w))
    }
    .map_err(describe)?;
    let q = fit.rotation;
    writeln!(out, "{}", format_numbers(&[q.x, q.y, q.z, q.w, fit.rms]))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(input: &str) -> Result<String, String> {
        let mut out = Vec::new();
        match align(false, input.as_bytes(), &mut out) {
            Ok(()) => Ok(String::from_utf8(out).unwrap()),
            Err(Failure::Input(e)) => Err(e.to_string()),
            Err(Failure::Io(e)) => Err(e.to_string()),
        }
    }

    #[test]
    fn antiparallel_pair_and_errors() {
        let s = run("0 0 1 0 0 -1\n").unwrap();
        let v: Vec<f64> = s.split_whitespace().map(|t| t.parse().unwrap()).collect();
        assert_eq!(v.len(), 5);
        assert_eq!(v[3], 0.0, "{s}");
        assert_eq!(
            run("1 2 3 4 5\n").unwrap_err(),
            "error: line 1: expected 6 or 7 numbers (ax ay az bx by bz [weight]), got 5"
        );
        assert_eq!(
            run("1 0 0 1 0 0 -1\n").unwrap_err(),
            "error: line 1: weight -1 is negative"
        );
        assert_eq!(
            run("\n").unwrap_err(),
            "error: arguments: no vector pairs on standard input"
        );
        assert_eq!(
            run("1 0 0 1 0 0 0\n").unwrap_err(),
            "error: arguments: all weights are zero"
        );
    }

    #[test]
    fn primary_pair_is_exact() {
        let mut out = Vec::new();
        // Primary x -> y exactly; the secondary (z -> z with noise) fixes the roll.
        align(true, "0 1 0 1 0 0 5\n0.01 0 1 0 0 1\n".as_bytes(), &mut out).unwrap();
        let v: Vec<f64> = String::from_utf8(out)
            .unwrap()
            .split_whitespace()
            .map(|t| t.parse().unwrap())
            .collect();
        let q = Quat::new(v[0], v[1], v[2], v[3]);
        assert!((q * Vec3::X).max_abs_diff(Vec3::Y) < 1e-15, "{v:?}");
        let mut out = Vec::new();
        match align(true, "0 0 0 1 0 0\n".as_bytes(), &mut out) {
            Err(Failure::Input(e)) => assert_eq!(
                e.to_string(),
                "error: arguments: the primary pair (first line) has a zero vector"
            ),
            _ => panic!("zero primary accepted"),
        }
        let mut out = Vec::new();
        align(true, "0 0 1 0 0 -1\n".as_bytes(), &mut out).unwrap();
        assert!(String::from_utf8(out).unwrap().contains(" 0.0 0.0\n"));
    }
}
