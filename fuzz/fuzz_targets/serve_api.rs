//! `serve_api`: see [`versor_cli::fuzzing::fuzz_serve_api`].
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| versor_cli::fuzzing::fuzz_serve_api(data));
