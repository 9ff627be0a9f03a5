//! Reading and writing numbers: separators, non-finite values, shortest round-trip output.

use crate::error::CliError;

/// Splits a line into numbers separated by spaces, tabs and/or commas.
///
/// # Errors
/// A token that is not a number (`"abc" is not a number`), or NaN / infinity (`NaN or infinity
/// is not allowed`). The location is added by the caller.
pub fn parse_numbers(line: &str, out: &mut Vec<f64>) -> Result<(), CliError> {
    out.clear();
    for token in line
        .split(|c: char| c == ',' || c.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
    {
        let v: f64 = token
            .parse()
            .map_err(|_| CliError::args(format!("{token:?} is not a number")))?;
        if !v.is_finite() {
            return Err(CliError::args(format!(
                "{token:?}: NaN or infinity is not allowed"
            )));
        }
        out.push(v);
    }
    Ok(())
}

/// Appends `v` in the shortest form that reads back to the same f64 (ryu), with `-0` written
/// as `0.0`.
pub fn push_number(out: &mut String, v: f64, buf: &mut ryu::Buffer) {
    let v = if v == 0.0 { 0.0 } else { v };
    out.push_str(buf.format(v));
}

/// Appends numbers separated by one space.
pub fn push_numbers(out: &mut String, values: &[f64], buf: &mut ryu::Buffer) {
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        push_number(out, *v, buf);
    }
}

/// The numbers as one space-separated string.
pub fn format_numbers(values: &[f64]) -> String {
    let mut s = String::new();
    push_numbers(&mut s, values, &mut ryu::Buffer::new());
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn separators_and_errors() {
        let mut v = Vec::new();
        parse_numbers(" 1, 2,3\t-4.5e-1 ", &mut v).unwrap();
        assert_eq!(v, [1.0, 2.0, 3.0, -0.45]);
        assert!(parse_numbers("1 x 2", &mut v)
            .unwrap_err()
            .message
            .contains("\"x\" is not a number"));
        assert!(parse_numbers("1 NaN", &mut v)
            .unwrap_err()
            .message
            .contains("NaN or infinity"));
        assert!(parse_numbers("inf", &mut v).is_err());
    }

    #[test]
    fn shortest_round_trip() {
        for x in [0.1, 1.0 / 3.0, 1e-300, -2.5e17, core::f64::consts::PI] {
            let s = format_numbers(&[x]);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
        }
        assert_eq!(format_numbers(&[-0.0, 1.0]), "0.0 1.0");
    }
}
