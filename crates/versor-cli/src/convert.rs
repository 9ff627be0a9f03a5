//! `versor convert` and `versor inverse`: one rotation, or a stream of them, from one
//! representation to another.

use std::io::{BufRead, Write};

use crate::error::Failure;
use crate::frames::FrameChange;
use crate::lines::for_each_line;
use crate::numbers::{parse_numbers, push_numbers};
use crate::rep::{Options, Rep};

/// What to do to each rotation on its way through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Transform {
    /// Nothing: a plain conversion.
    Identity,
    /// The inverse rotation.
    Inverse,
}

/// Converts the rotation given as numbers on the command line and writes one line. The
/// rotation is first moved into the output axis conventions (`frames`), then transformed.
///
/// # Errors
/// Bad numbers for `from` (located at the arguments), or a write error.
pub fn convert_values<W: Write>(
    values: &[String],
    from: Rep,
    to: Rep,
    opts: Options,
    transform: Transform,
    frames: FrameChange,
    out: &mut W,
) -> Result<(), Failure> {
    let mut numbers = Vec::new();
    parse_numbers(&values.join(" "), &mut numbers)?;
    let mut scratch = Scratch::default();
    convert_one(&numbers, from, to, opts, (transform, frames), &mut scratch)?;
    out.write_all(scratch.line.as_bytes())?;
    Ok(())
}

/// Converts one rotation per input line, writing one output line per input line as it goes
/// (blank lines stay blank). Memory is flat in the input length.
///
/// # Errors
/// The first bad line, with its number; lines before it have been written.
pub fn convert_stream<R: BufRead, W: Write>(
    input: R,
    from: Rep,
    to: Rep,
    opts: Options,
    transform: Transform,
    frames: FrameChange,
    out: &mut W,
) -> Result<(), Failure> {
    let mut scratch = Scratch::default();
    for_each_line(input, |_, numbers| {
        if numbers.is_empty() {
            out.write_all(b"\n")?;
        } else {
            convert_one(numbers, from, to, opts, (transform, frames), &mut scratch)?;
            out.write_all(scratch.line.as_bytes())?;
        }
        Ok(())
    })
}

/// Buffers reused from line to line.
#[derive(Default)]
struct Scratch {
    values: Vec<f64>,
    line: String,
    ryu: ryu::Buffer,
}

/// Reads one rotation, transforms it, and leaves its output line in `scratch.line`.
fn convert_one(
    numbers: &[f64],
    from: Rep,
    to: Rep,
    opts: Options,
    (transform, frames): (Transform, FrameChange),
    scratch: &mut Scratch,
) -> Result<(), Failure> {
    let q = frames.rotation(from.read(numbers, opts)?);
    let q = match transform {
        Transform::Identity => q,
        Transform::Inverse => q.conjugate(),
    };
    to.write(q, opts, &mut scratch.values)?;
    scratch.line.clear();
    push_numbers(&mut scratch.line, &scratch.values, &mut scratch.ryu);
    scratch.line.push('\n');
    Ok(())
}
