//! Shared helpers of the workspace acceptance tests.

use std::path::PathBuf;

/// The workspace root.
pub fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

/// The checked-in generated sources.
pub fn generated_src() -> PathBuf {
    workspace().join("generated").join("src")
}
