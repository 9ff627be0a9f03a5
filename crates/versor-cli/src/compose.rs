//! `versor compose`: the product of rotations, in the stated order.

use std::io::{BufRead, Write};

use versor::Quat;

use crate::error::{CliError, Failure};
use crate::frames::FrameChange;
use crate::lines::for_each_line;
use crate::numbers::{format_numbers, parse_numbers};
use crate::rep::{Options, Rep};

/// Writes the product `A B C ...` of the rotations given (as matrices and Hamilton quaternions
/// multiply: the last one is applied first). Each argument is one rotation's numbers; with no
/// arguments, one rotation per line of `input`, multiplied in line order. The product is
/// taken in the input axis conventions and then moved into the output ones (`frames`).
///
/// # Errors
/// A bad rotation (its argument number, or its line), no rotations at all, or a write error.
pub fn compose<R: BufRead, W: Write>(
    from: Rep,
    to: Rep,
    rotations: &[String],
    opts: Options,
    frames: FrameChange,
    input: R,
    out: &mut W,
) -> Result<(), Failure> {
    let mut product = Quat::IDENTITY;
    let mut count = 0;
    if rotations.is_empty() {
        for_each_line(input, |_, numbers| {
            if !numbers.is_empty() {
                product = product * from.read(numbers, opts)?;
                count += 1;
            }
            Ok(())
        })?;
    } else {
        let mut numbers = Vec::new();
        for (i, arg) in rotations.iter().enumerate() {
            let q = parse_numbers(arg, &mut numbers)
                .and_then(|_| from.read(&numbers, opts))
                .map_err(|e| CliError::args(format!("rotation {}: {}", i + 1, e.message)))?;
            product = product * q;
            count += 1;
        }
    }
    if count == 0 {
        return Err(CliError::args("no rotations to compose").into());
    }
    let mut values = Vec::new();
    to.write(frames.rotation(product.normalize()), opts, &mut values)?;
    writeln!(out, "{}", format_numbers(&values))?;
    Ok(())
}
