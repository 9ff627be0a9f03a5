//! Streaming over standard input one line at a time, with flat memory.

use std::io::BufRead;

use crate::error::{CliError, Failure, Location};
use crate::numbers::parse_numbers;

/// Calls `f(line_number, numbers)` for each line of `input` (line numbers 1-based), reusing
/// one line buffer and one number buffer, so memory stays flat however long the input.
/// A blank line gets `f(n, &[])`; the caller decides what that means.
///
/// # Errors
/// The first bad line (numbers that do not parse, or what `f` refuses), with its line number;
/// or a read error.
pub fn for_each_line<R: BufRead>(
    mut input: R,
    mut f: impl FnMut(usize, &[f64]) -> Result<(), Failure>,
) -> Result<(), Failure> {
    let mut line = String::new();
    let mut numbers = Vec::new();
    let mut n = 0;
    loop {
        line.clear();
        if input.read_line(&mut line)? == 0 {
            return Ok(());
        }
        n += 1;
        parse_numbers(&line, &mut numbers).map_err(|e| e.at(Location::Line(n)))?;
        f(n, &numbers).map_err(|e| match e {
            Failure::Input(e) if e.location == Location::Args => {
                Failure::Input(e.at(Location::Line(n)))
            }
            other => other,
        })?;
    }
}

/// An input error on line `n`.
pub fn line_error(n: usize, message: impl Into<String>) -> Failure {
    Failure::Input(CliError::line(n, message))
}
