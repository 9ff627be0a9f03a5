//! `constructors`: see [`versor::fuzzing::fuzz_constructors`].
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| versor::fuzzing::fuzz_constructors(data));
