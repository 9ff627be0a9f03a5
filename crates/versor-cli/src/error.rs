//! [`CliError`]: one clear line naming where the bad input was and what was wrong.

use std::fmt;

/// Where a bad input came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// The command-line arguments.
    Args,
    /// Line `n` (1-based) of standard input.
    Line(usize),
    /// A named option, such as `--at`.
    Option(&'static str),
}

/// A user-facing error: printed as one line, `error: line 3: expected 4 numbers ...`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CliError {
    /// Where the bad input was.
    pub location: Location,
    /// What was wrong with it.
    pub message: String,
}

impl CliError {
    /// An error in the command-line arguments.
    pub fn args(message: impl Into<String>) -> Self {
        Self {
            location: Location::Args,
            message: message.into(),
        }
    }

    /// An error on line `n` (1-based) of standard input.
    pub fn line(n: usize, message: impl Into<String>) -> Self {
        Self {
            location: Location::Line(n),
            message: message.into(),
        }
    }

    /// The same message at another location.
    pub fn at(self, location: Location) -> Self {
        Self { location, ..self }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.location {
            Location::Args => write!(f, "error: arguments: {}", self.message),
            Location::Line(n) => write!(f, "error: line {n}: {}", self.message),
            Location::Option(name) => write!(f, "error: {name}: {}", self.message),
        }
    }
}

impl std::error::Error for CliError {}

/// What a command can fail with: bad input (exit status 1) or an I/O failure (exit status 2).
#[derive(Debug)]
pub enum Failure {
    /// Bad input: a [`CliError`].
    Input(CliError),
    /// Reading or writing failed.
    Io(std::io::Error),
}

impl From<CliError> for Failure {
    fn from(e: CliError) -> Self {
        Failure::Input(e)
    }
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Io(e)
    }
}
