//! Axis conventions on the command line: the `--from-frame` / `--to-frame` options of
//! `convert`, `compose`, `inverse`, `apply` and `show` ([`FrameFlags`], [`FrameChange`]), and
//! `versor frames` ([`list`], [`draw`]).

use std::io::Write;

use versor::{
    AxisAlphabet, AxisConvention, ConventionChange, Error, Handedness, PoseConvention, Quat, Vec3,
};

use crate::error::{CliError, Failure};

/// The `--from-frame` and `--to-frame` options.
#[derive(Clone, Debug, Default, PartialEq, Eq, clap::Args)]
pub struct FrameFlags {
    /// The axis conventions the input is written in: WORLD/BODY, or one code for both. A code
    /// is three letters over R L U D F B (body) or E W N S U D (world), or an alias (ros,
    /// opencv, opengl, unity, unreal, gltf, enu, ned, ...; see `versor frames`).
    #[arg(long, value_name = "CODE[/CODE]")]
    pub from_frame: Option<String>,
    /// The axis conventions to write the output in (default: those of the input).
    #[arg(long, value_name = "CODE[/CODE]")]
    pub to_frame: Option<String>,
}

impl FrameFlags {
    /// The change the options ask for; no change when neither is given, and a missing one is
    /// the same as the other.
    ///
    /// # Errors
    /// A bad code, a world code turned into a body code, or a change where only one of world
    /// and body changes handedness.
    pub fn change(&self) -> Result<FrameChange, CliError> {
        let parse = |flag: &str, s: &Option<String>| {
            s.as_deref()
                .map(|s| {
                    PoseConvention::parse(s)
                        .map_err(|e| CliError::args(format!("{flag} {s:?}: {}", describe(e))))
                })
                .transpose()
        };
        let from = parse("--from-frame", &self.from_frame)?;
        let to = parse("--to-frame", &self.to_frame)?;
        let (from, to) = match (from, to) {
            (None, None) => return Ok(FrameChange::NONE),
            (Some(a), None) => (a, a),
            (None, Some(b)) => (b, b),
            (Some(a), Some(b)) => (a, b),
        };
        ConventionChange::new(from, to)
            .map(|c| FrameChange(Some(c)))
            .map_err(|e| CliError::args(format!("{from} to {to}: {}", describe(e))))
    }
}

impl FrameFlags {
    /// The conventions the output is written in: `--to-frame`, else `--from-frame`, else none
    /// (a code that does not parse is none; [`change`](Self::change) reports it).
    pub fn output(&self) -> Option<PoseConvention> {
        self.to_frame
            .as_deref()
            .or(self.from_frame.as_deref())
            .and_then(|s| PoseConvention::parse(s).ok())
    }
}

/// The library's error in the command line's words.
fn describe(e: Error) -> String {
    match e {
        Error::AlphabetMismatch => "cannot turn a world code (E W N S U D) into a body code \
                                    (R L U D F B): that needs a heading"
            .into(),
        Error::HandednessMismatch => "only one of world and body changes handedness, so a \
                                      rotation would become a reflection"
            .into(),
        other => other.to_string(),
    }
}

/// A change of axis conventions for the rotations and points a command reads, or none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameChange(Option<ConventionChange>);

impl FrameChange {
    /// No change.
    pub const NONE: Self = Self(None);

    /// A `world_from_body` rotation in the output conventions (exact when world and body
    /// change alike; see [`ConventionChange::convert_quat`]).
    pub fn rotation(&self, q: Quat<f64>) -> Quat<f64> {
        match &self.0 {
            Some(c) => c.convert_quat(q),
            None => q,
        }
    }

    /// A point or vector in the world, in the output world convention. Exact.
    pub fn world_point(&self, p: Vec3<f64>) -> Vec3<f64> {
        match &self.0 {
            Some(c) => c.world().vector(p),
            None => p,
        }
    }
}

/// `versor frames`: the aliases with their codes and handedness, then all codes of each
/// alphabet by handedness.
///
/// # Errors
/// A write error.
pub fn list<W: Write>(out: &mut W) -> Result<(), Failure> {
    writeln!(
        out,
        "{:<12} {:<4} {:<13} used by",
        "alias", "code", "handedness"
    )?;
    for (name, c, used) in AxisConvention::ALIASES {
        writeln!(
            out,
            "{name:<12} {:<4} {:<13} {used}",
            c.to_string(),
            c.handedness().name()
        )?;
    }
    for (alphabet, title) in [
        (
            AxisAlphabet::Body,
            "body codes (R L U D F B: right left up down forward back)",
        ),
        (
            AxisAlphabet::World,
            "world codes (E W N S U D: east west north south up down)",
        ),
    ] {
        writeln!(out, "\n{title}:")?;
        for h in [Handedness::Right, Handedness::Left] {
            let codes: Vec<String> = AxisConvention::all(alphabet)
                .into_iter()
                .filter(|c| c.handedness() == h)
                .map(|c| c.to_string())
                .collect();
            writeln!(out, "  {:<13} {}", h.name(), codes.join(" "))?;
        }
    }
    Ok(())
}

/// The words for the letters of a code.
fn word(letter: char) -> &'static str {
    match letter {
        'R' => "right",
        'L' => "left",
        'U' => "up",
        'D' => "down",
        'F' => "forward",
        'B' => "back",
        'E' => "east",
        'W' => "west",
        'N' => "north",
        'S' => "south",
        _ => "?",
    }
}

/// Where a physical direction goes on the page: a step `(column, row)`, the character drawn and
/// the number of steps. Up is up, right (east) is right, forward (north) goes into the page,
/// drawn as a diagonal.
fn stroke(letter: char) -> (i32, i32, char, i32) {
    match letter {
        'U' => (0, -1, '|', 4),
        'D' => (0, 1, '|', 4),
        'R' | 'E' => (1, 0, '-', 8),
        'L' | 'W' => (-1, 0, '-', 8),
        'F' | 'N' => (1, -1, '/', 3),
        _ => (-1, 1, '/', 3),
    }
}

/// `versor frames CODE`: the code's axes in words, and a picture of them.
///
/// # Errors
/// A bad code (arguments) or a write error.
pub fn draw<W: Write>(code: &str, out: &mut W) -> Result<(), Failure> {
    let c = AxisConvention::parse(code)
        .map_err(|e| CliError::args(format!("{code:?}: {}", describe(e))))?;
    let aliases: Vec<&str> = AxisConvention::ALIASES
        .iter()
        .filter(|(name, a, _)| *a == c && !name.eq_ignore_ascii_case(&c.to_string()))
        .map(|(name, _, _)| *name)
        .collect();
    let words: Vec<String> = (0..3)
        .map(|i| format!("{} {}", ["x", "y", "z"][i], word(c.letter(i))))
        .collect();
    write!(out, "{c}: {}, {}", words.join(", "), c.handedness().name())?;
    if !aliases.is_empty() {
        write!(out, " (alias {})", aliases.join(", "))?;
    }
    writeln!(out)?;

    const W: usize = 41;
    const H: usize = 13;
    let (ox, oy) = (20i32, 6i32);
    let mut grid = [[' '; W]; H];
    let mut put = |x: i32, y: i32, ch: char| {
        if (0..W as i32).contains(&x) && (0..H as i32).contains(&y) {
            grid[y as usize][x as usize] = ch;
        }
    };
    let mut labels = Vec::new();
    for i in 0..3 {
        let letter = c.letter(i);
        let (dx, dy, ch, n) = stroke(letter);
        for k in 1..=n {
            put(ox + dx * k, oy + dy * k, ch);
        }
        let label = format!("{} ({letter})", ["x", "y", "z"][i]);
        let (ex, ey) = (ox + dx * (n + 1), oy + dy * (n + 1));
        // Labels of strokes going left end just before the stroke; the others start just
        // after it (one blank between a horizontal stroke and its label).
        let gap = i32::from(dy == 0);
        let start = if dx < 0 {
            ex - gap - label.len() as i32 + 1
        } else if dx == 0 {
            ex - 1
        } else {
            ex + gap
        };
        labels.push((start, ey, label));
    }
    put(ox, oy, '+');
    for (x, y, label) in labels {
        for (k, ch) in label.chars().enumerate() {
            put(x + k as i32, y, ch);
        }
    }
    let rows: Vec<String> = grid
        .iter()
        .map(|r| r.iter().collect::<String>().trim_end().to_string())
        .collect();
    let first = rows.iter().position(|r| !r.is_empty()).unwrap_or(0);
    let last = rows.iter().rposition(|r| !r.is_empty()).unwrap_or(0);
    writeln!(out)?;
    for r in &rows[first..=last] {
        writeln!(out, "  {r}")?;
    }
    let depth = if c.alphabet() == AxisAlphabet::Body {
        "up is up, right is right, forward goes into the page (/)"
    } else {
        "up is up, east is right, north goes into the page (/)"
    };
    writeln!(out, "\n  seen from behind: {depth}")?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flags(from: Option<&str>, to: Option<&str>) -> FrameFlags {
        FrameFlags {
            from_frame: from.map(str::to_string),
            to_frame: to.map(str::to_string),
        }
    }

    #[test]
    fn defaults_and_errors() {
        assert_eq!(flags(None, None).change().unwrap(), FrameChange::NONE);
        let same = flags(Some("unity"), None).change().unwrap();
        let q = Quat::new(0.1, 0.2, 0.3, 0.9).normalize();
        assert_eq!(same.rotation(q), q.canonical());
        let e = flags(Some("enu"), Some("flu")).change().unwrap_err();
        assert!(e.message.contains("needs a heading"), "{}", e.message);
        let e = flags(Some("xyz"), None).change().unwrap_err();
        assert!(e.message.contains("--from-frame \"xyz\""), "{}", e.message);
        let e = flags(Some("enu/flu"), Some("enu/ruf"))
            .change()
            .unwrap_err();
        assert!(e.message.contains("reflection"), "{}", e.message);
    }

    #[test]
    fn pictures() {
        let mut out = Vec::new();
        draw("ros", &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.starts_with("FLU: x forward, y left, z up, right-handed (alias ros)"));
        for label in ["x (F)", "y (L)", "z (U)"] {
            assert!(text.contains(label), "{text}");
        }
        let mut out = Vec::new();
        draw("ned", &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.contains("x (N)") && text.contains("z (D)"), "{text}");
        assert!(draw("FFU", &mut Vec::new()).is_err());
    }
}
