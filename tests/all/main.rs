//! The workspace acceptance tests that design, in one binary (one link of
//! Symbolica instead of one per file; docs/CONTRIBUTING.md, "Test binaries
//! and their cost").
//!
//! Tests here may run in parallel threads: every design goes through the
//! engine, which runs one Symbolica job at a time (`designer/src/symbolic_thread.rs`).
//! None starts a `designer` process.

mod c_output;
mod certificate_cannot_lie;
mod certificate_file;
mod cross_check;
mod drift;
mod emitted_code_compiles;
mod matching;
mod mutations;
mod operation_counts;
mod park_c;
mod robot_controllers;
mod soundness;
mod synthesized_controller;
