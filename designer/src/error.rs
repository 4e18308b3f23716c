//! Errors of the designer: bad input or an environment that refuses a write.
//! A certificate that does not hold is not an error; it is a result.

use std::path::PathBuf;

/// Everything that stops the designer before it can give a result.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The order is outside the supported range.
    #[error("order {order} is outside 3..=200 (the chained form needs n >= 3)")]
    Order {
        /// The rejected order.
        order: usize,
    },
    /// An output location is unusable.
    #[error("{what} {}: {reason}", path.display())]
    Output {
        /// Which output (`--out-dir`, `--report`).
        what: &'static str,
        /// The path given.
        path: PathBuf,
        /// Why it cannot be used.
        reason: String,
    },
    /// Writing a file failed.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// Reading a file failed.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A spec file is malformed (with its line and column).
    #[error(transparent)]
    Spec(#[from] crate::spec::SpecError),
    /// A value outside its accepted range; the message names the flag.
    #[error("{0}")]
    Input(String),
    /// The file template failed to produce Rust (a bug: please report it).
    #[error(transparent)]
    Template(#[from] crate::codegen::template::TemplateError),
}
