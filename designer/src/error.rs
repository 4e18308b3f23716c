//! Errors of the designer: bad input or an environment that refuses a write.
//! A certificate that does not hold is not an error for [`crate::Config::emit`]
//! (it is a result); for the build-script calls [`crate::Config::emit_to`] and
//! [`crate::Config::emit_c_to`] it is [`Error::NotCertified`], so `?` fails the build.

use std::path::PathBuf;

/// Everything that stops the designer before it can give a result.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The order is outside the supported range.
    #[error(
        "order {order} is outside {}..={} (the chained form needs n >= 3)",
        crate::config::ORDERS.start(),
        crate::config::ORDERS.end()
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
    Spec(#[from] crate::spec::SpecError),
    /// The design would exceed a limit of the exact arithmetic (an exponent
    /// above [`crate::algebra::MAX_EXPONENT`]); the message names it.
    #[error("{0}")]
    Limit(#[from] crate::algebra::LimitExceeded),
    /// The certificate does not hold, so no code was written (the JSON report,
    /// if one was asked for, was).
    #[error("{}: the certificate does not hold, so no code was written: {}", report.name, first_failure(report))]
    NotCertified {
        /// The certificate, with the failing conditions.
        report: Box<crate::report::json::Report>,
    },
    /// The file template failed to produce Rust (a bug: please report it).
    #[error(transparent)]
    Template(#[from] crate::codegen::template::TemplateError),
}

/// The file checks and writes of [`designer_sim::output`], as this crate's
/// variants (`what` is the flag that chose the path: `--out-dir`, `--report`).
impl From<designer_sim::output::Error> for Error {
    fn from(e: designer_sim::output::Error) -> Error {
        match e {
            designer_sim::output::Error::Unusable { what, path, reason } => Error::Output { what, path, reason },
            designer_sim::output::Error::Write { path, source } => Error::Write { path, source },
        }
    }
}

fn first_failure(report: &crate::report::json::Report) -> String {
    let mut failures = report.failures();
    match failures.next() {
        None => "no condition failed (a bug: please report it)".into(),
        Some(c) => {
            let more = failures.count();
            let more = if more > 0 { format!(" (and {more} more)") } else { String::new() };
            let verdict = crate::certificate::Verdict::word(c.verdict);
            format!("{} {verdict}: {}{more}", c.id, c.detail)
        }
    }
}
