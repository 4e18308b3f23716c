//! The in-process integration tests of `designer`, in one binary (one link of
//! Symbolica instead of one per file; docs/CONTRIBUTING.md, "Test binaries
//! and their cost").
//!
//! Tests here may run in parallel threads: every design goes through the
//! engine, which runs one Symbolica job at a time (its mutex, and across
//! processes its file lock; `designer/src/symbolic_thread.rs`). No test here starts a
//! `designer` process: those live in `designer/tests/cli` (one at a time),
//! `designer/tests/concurrency.rs` (several at once on purpose) and
//! `designer/tests/consumers.rs` (designs in build scripts).

mod emit;
mod fixtures;
mod formula_properties;
mod fuzz_corpus;
mod lasalle;
mod robots;
mod specs;
mod synthesis;
mod work;
