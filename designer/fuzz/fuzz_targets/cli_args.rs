//! Any command line, NUL-separated: parses, or one line of error (`designer::internal::fuzzing::cli_args`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| designer::internal::fuzzing::cli_args(data));
