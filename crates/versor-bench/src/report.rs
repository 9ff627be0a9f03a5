//! The Markdown of `ACCURACY.md`: number format, tables, summary and the list of versor cells
//! above the target.

use core::fmt::Write;

use crate::accuracy::{Table, Worst};

/// An error in scientific notation with two significant digits (`4.4e-16`), `0` for zero,
/// `NaN` for a non-finite output; in bold when above `target`.
pub fn format_error(error: f64, target: f64) -> String {
    let text = if error == 0.0 {
        "0".to_string()
    } else if error.is_finite() {
        format!("{error:.1e}")
    } else {
        "NaN".to_string()
    };
    if error > target {
        format!("**{text}**")
    } else {
        text
    }
}

/// A cell: `-` when the library does not offer the conversion.
pub fn format_cell(cell: Option<&Worst>, target: f64) -> String {
    cell.map_or_else(|| "-".to_string(), |w| format_error(w.error, target))
}

/// A table as Markdown: one column per (input set, library), set-major.
pub fn table(t: &Table, target: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "### {}\n", t.title);
    if !t.note.is_empty() {
        let _ = writeln!(s, "{}\n", t.note);
    }
    s.push_str("| |");
    for set in &t.sets {
        for lib in &t.libraries {
            let _ = write!(s, " {lib} {set} |");
        }
    }
    s.push_str("\n|---|");
    for _ in 0..t.sets.len() * t.libraries.len() {
        s.push_str("---:|");
    }
    s.push('\n');
    for row in &t.rows {
        let _ = write!(s, "| {} |", row.label);
        for set in 0..t.sets.len() {
            for lib in 0..t.libraries.len() {
                let _ = write!(s, " {} |", format_cell(t.cell(row, set, lib), target));
            }
        }
        s.push('\n');
    }
    s
}

/// The worst error of library `library` over every row of `tables` for the input set named
/// `set`; `None` if no table has that set or the library offers none of the conversions.
pub fn worst_over(tables: &[Table], set: &str, library: usize) -> Option<f64> {
    let mut worst: Option<f64> = None;
    for t in tables {
        let Some(s) = t.sets.iter().position(|n| *n == set) else {
            continue;
        };
        for row in &t.rows {
            if let Some(w) = t.cell(row, s, library) {
                worst = Some(worst.map_or(w.error, |x| x.max(w.error)));
            }
        }
    }
    worst
}

/// One cell above the target: where it is and the input that gave the error.
#[derive(Clone, Debug)]
pub struct Exceedance {
    /// The table title.
    pub table: String,
    /// The row label.
    pub row: String,
    /// The input set.
    pub set: String,
    /// The worst error and its input.
    pub worst: Worst,
}

/// Every cell of library `library` whose error is above `target`.
pub fn above_target(tables: &[Table], library: usize, target: f64) -> Vec<Exceedance> {
    let mut out = Vec::new();
    for t in tables {
        for row in &t.rows {
            for (s, set) in t.sets.iter().enumerate() {
                if let Some(w) = t.cell(row, s, library) {
                    if w.error > target {
                        out.push(Exceedance {
                            table: t.title.clone(),
                            row: row.label.clone(),
                            set: set.to_string(),
                            worst: w.clone(),
                        });
                    }
                }
            }
        }
    }
    out
}

/// The table titled exactly `title`.
pub fn find<'t>(tables: &'t [Table], title: &str) -> Option<&'t Table> {
    tables.iter().find(|t| t.title == title)
}

/// The cell of `library` in the row labelled `row` of the table titled `title`, for input set
/// `set`, formatted without bold; `?` if there is none.
pub fn lookup(tables: &[Table], title: &str, row: &str, set: &str, library: &str) -> String {
    let found = find(tables, title).and_then(|t| {
        let r = t.rows.iter().find(|r| r.label == row)?;
        let s = t.sets.iter().position(|n| *n == set)?;
        let l = t.libraries.iter().position(|n| *n == library)?;
        Some(format_cell(t.cell(r, s, l), f64::INFINITY))
    });
    found.unwrap_or_else(|| "?".to_string())
}

/// The worst cell of `library` for input set `set` over the rows of the table titled `title`
/// whose label satisfies `select`: the row label and the cell.
pub fn worst_row(
    tables: &[Table],
    title: &str,
    set: &str,
    library: &str,
    select: impl Fn(&str) -> bool,
) -> Option<(String, Worst)> {
    let t = find(tables, title)?;
    let s = t.sets.iter().position(|n| *n == set)?;
    let l = t.libraries.iter().position(|n| *n == library)?;
    let mut best: Option<(String, Worst)> = None;
    for row in t.rows.iter().filter(|r| select(&r.label)) {
        if let Some(w) = t.cell(row, s, l) {
            let larger = match &best {
                None => true,
                Some((_, b)) => w.error > b.error,
            };
            if larger {
                best = Some((row.label.clone(), w.clone()));
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_format() {
        assert_eq!(format_error(4.44e-16, 4e-15), "4.4e-16");
        assert_eq!(format_error(5.0e-15, 4e-15), "**5.0e-15**");
        assert_eq!(format_error(0.0, 4e-15), "0");
        assert_eq!(format_error(f64::INFINITY, 4e-15), "**NaN**");
        assert_eq!(format_error(1.3, 2e-6), "**1.3e0**");
    }
}
