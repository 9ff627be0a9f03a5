//! The command line under stress: a bad line after a million good ones, a reader that closes
//! the pipe after one line (`versor convert | head -1`), and output that cannot be written
//! (`> /dev/full`). Throughput and memory of long streams are measured by the benchmark
//! `crates/versor-bench/src/bin/cli-stress.rs`, not here.

mod support;

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

use support::BIN;

const GOOD: usize = 1_000_000;

/// `n` lines of ZYX Euler angles (radians), each different.
fn euler_lines(n: usize) -> String {
    let mut s = String::with_capacity(n * 24);
    for i in 0..n {
        let a = (i % 1000) as f64 * 1e-3;
        s.push_str(&format!("{a} {} 0.25\n", -a / 2.0));
    }
    s
}

#[test]
fn a_bad_line_after_a_million_good_ones_is_named_after_all_good_output() {
    let mut input = euler_lines(GOOD);
    input.push_str("0.1 oops 0.3\n");
    input.push_str("0.1 0.2 0.3\n"); // after the error: never converted
    let r = support::run(&["convert", "--from", "euler:ZYX", "--to", "quat"], &input);
    assert_eq!(r.code, Some(1), "stderr: {}", r.stderr);
    let prefix = format!("error: line {}: ", GOOD + 1);
    assert!(
        r.stderr.starts_with(&prefix) && r.stderr.lines().count() == 1,
        "one error line naming line {}: {}",
        GOOD + 1,
        r.stderr
    );
    let lines: Vec<&str> = r.stdout.lines().collect();
    assert_eq!(lines.len(), GOOD, "every good line's output is written");
    // The first and last good lines: ZYX (0, 0, 0.25) and (0.999, -0.4995, 0.25).
    let first: Vec<f64> = lines[0].split(' ').map(|x| x.parse().unwrap()).collect();
    let q = versor::Quat::from_euler("ZYX".parse().unwrap(), [0.0, -0.0, 0.25]);
    let want = [q.x, q.y, q.z, q.w];
    for (g, w) in first.iter().zip(want) {
        assert!((g - w).abs() < 1e-15, "first line {first:?} vs {want:?}");
    }
    let last: Vec<f64> = lines[GOOD - 1]
        .split(' ')
        .map(|x| x.parse().unwrap())
        .collect();
    let q = versor::Quat::<f64>::from_euler("ZYX".parse().unwrap(), [0.999, -0.4995, 0.25]);
    let want = [q.x, q.y, q.z, q.w];
    let same = last.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-15);
    let opposite = last.iter().zip(want).all(|(g, w)| (g + w).abs() < 1e-15);
    assert!(same || opposite, "last line {last:?} vs {want:?}");
}

#[test]
fn a_reader_that_closes_after_one_line_ends_the_stream_quietly() {
    // `versor convert ... | head -1`: the reader takes one line and closes the pipe while
    // versor still has most of its input to convert.
    let mut child = Command::new(BIN)
        .args(["convert", "--from", "euler:ZYX", "--to", "matrix"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn versor");
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || {
        // versor stops reading once its output is gone: a broken pipe here is expected.
        let _ = stdin.write_all(euler_lines(GOOD).as_bytes());
    });
    let mut out = BufReader::new(child.stdout.take().expect("stdout"));
    let mut first = String::new();
    out.read_line(&mut first).expect("one line");
    assert_eq!(first.split(' ').count(), 9, "a matrix line: {first:?}");
    drop(out);
    let output = child.wait_with_output().expect("wait");
    writer.join().expect("stdin writer");
    assert_eq!(
        output.status.code(),
        Some(0),
        "exit status {:?}",
        output.status
    );
    assert_eq!(
        String::from_utf8_lossy(&output.stderr),
        "",
        "nothing on stderr"
    );
}

#[test]
fn unwritable_output_is_an_error() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        eprintln!("no /dev/full on this system: skipped");
        return;
    };
    let mut child = Command::new(BIN)
        .args(["convert", "--from", "quat", "--to", "matrix"])
        .stdin(Stdio::piped())
        .stdout(full)
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn versor");
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all("0 0 0 1\n".repeat(100_000).as_bytes());
    });
    let output = child.wait_with_output().expect("wait");
    writer.join().expect("stdin writer");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "stderr: {stderr}");
    assert!(
        stderr.starts_with("error: ") && stderr.contains("No space left on device"),
        "stderr: {stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "one error line: {stderr}");
}

#[test]
fn unwritable_output_of_a_single_value_is_an_error() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return;
    };
    let output = Command::new(BIN)
        .args([
            "convert", "--from", "quat", "--to", "matrix", "0", "0", "0", "1",
        ])
        .stdout(full)
        .output()
        .expect("run versor");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "stderr: {stderr}");
    assert!(
        stderr.contains("No space left on device"),
        "stderr: {stderr}"
    );
}
