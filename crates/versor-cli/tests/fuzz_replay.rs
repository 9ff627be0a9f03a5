//! Replays the committed fuzz corpus and crash artifacts (`fuzz/corpus/NAME/*`,
//! `fuzz/artifacts/NAME/*`) through the fuzz targets' bodies on the stable toolchain, so that
//! `cargo test --workspace` checks every input the fuzzer kept without libFuzzer or nightly.
//! A failing input is named by its file. See `fuzz/README.md` to run the fuzzers.

use std::fs;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz")
}

/// Runs `body` on every file of the target's corpus and artifacts; panics naming each file
/// that fails. Returns how many inputs ran.
fn replay(name: &str, body: fn(&[u8])) -> usize {
    let mut files = Vec::new();
    for dir in ["corpus", "artifacts"] {
        if let Ok(entries) = fs::read_dir(fuzz_dir().join(dir).join(name)) {
            files.extend(entries.map(|e| e.unwrap().path()).filter(|p| p.is_file()));
        }
    }
    files.sort();
    let mut failed = Vec::new();
    for path in &files {
        let data = fs::read(path).unwrap();
        if catch_unwind(AssertUnwindSafe(|| body(&data))).is_err() {
            failed.push(path.display().to_string());
        }
    }
    assert!(failed.is_empty(), "{name}: failing inputs: {failed:#?}");
    files.len()
}

#[test]
fn replay_cli_parse() {
    assert!(replay("cli_parse", versor_cli::fuzzing::fuzz_cli_parse) > 0);
}

#[test]
fn replay_serve_api() {
    assert!(replay("serve_api", versor_cli::fuzzing::fuzz_serve_api) > 0);
}

#[test]
fn replay_serde_json() {
    assert!(replay("serde_json", versor::fuzzing::fuzz_serde_json) > 0);
}

#[test]
fn replay_constructors() {
    assert!(replay("constructors", versor::fuzzing::fuzz_constructors) > 0);
}

#[test]
fn replay_interpolation() {
    assert!(replay("interpolation", versor::fuzzing::fuzz_interpolation) > 0);
}
