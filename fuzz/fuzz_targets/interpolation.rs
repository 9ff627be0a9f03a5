//! `interpolation`: see [`versor::fuzzing::fuzz_interpolation`].
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| versor::fuzzing::fuzz_interpolation(data));
