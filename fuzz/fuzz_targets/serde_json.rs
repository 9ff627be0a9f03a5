//! `serde_json`: see [`versor::fuzzing::fuzz_serde_json`].
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| versor::fuzzing::fuzz_serde_json(data));
