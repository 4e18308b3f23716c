//! Any `--x0` text: one number per entry, or one line naming the bad entry (`designer_sim::fuzzing::x0`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| designer_sim::fuzzing::x0(data));
