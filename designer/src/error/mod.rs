//! Errors of the designer: bad input or an environment that refuses a write.
//! A certificate that does not hold is not an error for [`crate::Config::emit`]
//! (it is a result); for the build-script calls [`crate::Config::emit_to`] and
//! [`crate::Config::emit_c_to`] it is [`Error::NotCertified`], so `?` fails the build.

use std::path::PathBuf;

mod limit;
mod spec;
mod template;

pub use limit::LimitExceeded;
pub use spec::SpecError;
pub use template::TemplateError;

/// Everything that stops the designer before it can give a result.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The order is outside the supported range.
    #[error(
        "order {order} is outside {}..={} (the chained form needs n >= 3)",
        designer_common::ORDERS.start(),
        designer_common::ORDERS.end()
    )]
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
    Spec(#[from] SpecError),
    /// The design would exceed a limit of the exact arithmetic (an exponent
    /// above 65535); the message names it.
    #[error("{0}")]
    Limit(#[from] LimitExceeded),
    /// The certificate does not hold, so no code was written (the JSON report,
    /// if one was asked for, was).
    #[error("{name}: the certificate does not hold, so no code was written: {}", first_failure(failures))]
    NotCertified {
        /// The design's name (`order6`, a spec's `name`).
        name: String,
        /// The conditions that do not hold, in the certificate's order.
        failures: Vec<Failure>,
    },
    /// A synthesis request that cannot be run (its message names the problem).
    #[error("{0}")]
    Synthesis(String),
    /// The file template failed to produce Rust (a bug: please report it).
    #[error(transparent)]
    Template(#[from] TemplateError),
    /// The certificate file about to be written does not pass the separate
    /// checker (a bug of its writer: please report it); nothing was written.
    #[error("the certificate file would not pass designer-check (a bug: please report it): {0}")]
    CertificateFile(String),
}

/// The file checks and writes of [`designer_common::output`], as this crate's
/// variants (`what` is the flag that chose the path: `--out-dir`, `--report`).
impl From<designer_common::output::Error> for Error {
    fn from(e: designer_common::output::Error) -> Error {
        match e {
            designer_common::output::Error::Unusable { what, path, reason } => Error::Output { what, path, reason },
            designer_common::output::Error::Write { path, source } => Error::Write { path, source },
        }
    }
}

/// A condition of the certificate that does not hold, as [`Error::NotCertified`] reports it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Failure {
    /// The condition's id (`C1.matching`).
    pub id: String,
    /// Its verdict in words (`FAILS`, `NOT PROVEN`).
    pub verdict: &'static str,
    /// What was found.
    pub detail: String,
}

fn first_failure(failures: &[Failure]) -> String {
    match failures {
        [] => "no condition failed (a bug: please report it)".into(),
        [first, rest @ ..] => {
            let more = if rest.is_empty() { String::new() } else { format!(" (and {} more)", rest.len()) };
            format!("{} {}: {}{more}", first.id, first.verdict, first.detail)
        }
    }
}
