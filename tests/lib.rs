//! Shared helpers of the workspace acceptance tests.

use std::path::PathBuf;

pub mod specgen;

/// The workspace root.
pub fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

/// The checked-in generated sources.
pub fn generated_src() -> PathBuf {
    workspace().join("generated").join("src")
}

/// The checked-in C controllers (`generated/c`), compiled by `build.rs` with
/// the system C compiler, as Rust FFI declarations: `c::order6::control`
/// calls `epd_order6_control`, `c::order6::single::control` calls
/// `epd_order6f_control`.
pub mod c {
    include!(concat!(env!("OUT_DIR"), "/c_ffi.rs"));
}

/// The checked-in C controllers.
pub fn generated_c() -> PathBuf {
    workspace().join("generated").join("c")
}
