//! Any `--x0` text: one number per entry, or one line naming the bad entry (`designer::fuzzing::x0`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| designer::fuzzing::x0(data));
