//! `cli_parse`: see [`versor_cli::fuzzing::fuzz_cli_parse`].
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| versor_cli::fuzzing::fuzz_cli_parse(data));
