//! The command-line table of the hostile-input page
//! (`crates/versor/src/docs/hostile_input.md`, section "Command line"), asserted row by row by
//! running the binary: each row's arguments and standard input, its exit status and a fragment
//! of its standard error (`-`: standard error must be empty).

mod support;

use support::run;

const TABLE: &str = include_str!("../../versor/src/docs/hostile_input.md");

/// The rows of the `## Command line` table, backticks removed.
fn rows() -> Vec<Vec<String>> {
    let heading = "## Command line";
    let body = &TABLE[TABLE.find(heading).expect("section heading") + heading.len()..];
    let body = &body[..body.find("\n## ").unwrap_or(body.len())];
    body.lines()
        .filter(|l| l.starts_with('|'))
        .skip(2)
        .map(|l| {
            l.trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().trim_matches('`').to_string())
                .collect()
        })
        .collect()
}

#[test]
fn every_row_of_the_command_line_table_holds() {
    let rows = rows();
    assert!(rows.len() >= 30, "the table lost rows: {}", rows.len());
    let mut wrong = Vec::new();
    for row in &rows {
        let [command, input, exit, stderr] = row.as_slice() else {
            panic!("a row needs four cells: {row:?}");
        };
        let args: Vec<&str> = command.split_whitespace().collect();
        let stdin = if input == "(empty)" {
            String::new()
        } else {
            input.replace("\\n", "\n") + "\n"
        };
        let r = run(&args, &stdin);
        let code_ok = r.code == Some(exit.parse().expect("exit status"));
        let err_ok = if stderr == "-" {
            r.stderr.is_empty()
        } else {
            r.stderr.contains(stderr.as_str()) && r.stderr.lines().count() == 1
        };
        if !code_ok || !err_ok {
            wrong.push(format!(
                "versor {command} <<< {input:?}: table says exit {exit}, stderr {stderr:?}; \
                 got exit {:?}, stderr {:?}",
                r.code, r.stderr
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "rows that do not hold:\n{}",
        wrong.join("\n")
    );
}
