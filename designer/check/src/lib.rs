#![warn(missing_docs)]
//! `designer-check`: an independent, exact checker for proof-carrying
//! certificates of polynomial control designs (schema `epd-certificate/1`,
//! described in the book, `docs/certificate-file.md`).
//!
//! A certificate names some matrices of rational functions in a set of ring
//! variables and makes statements about them: identities, skew-symmetry,
//! symmetry, nonnegativity and positivity with sum-of-squares witnesses,
//! positive semidefiniteness with rank-one witnesses, counterexamples to
//! sign claims, and straight-line programs that must compute given
//! expressions. It also binds files by their SHA-256. This crate re-checks
//! every statement by full expansion over ℚ — no floating point, no random
//! points, no simplifier it has to trust — so that what it says holds,
//! holds.
//!
//! The trusted base reads bottom-up:
//!
//! - `poly` — sparse polynomials over ℚ and the trig normal form;
//! - `ratfun` — the ring and unreduced rational functions over it;
//! - `expr` — the expression language, evaluated to matrices;
//! - `schema` — the file's shapes (serde only);
//! - `statement` — one function per statement kind;
//! - `file` — the SHA-256 bindings.
//!
//! ```no_run
//! let report = designer_check::check_file(std::path::Path::new("cert.json"))?;
//! println!("certificate holds: {} statements", report.statements);
//! # Ok::<(), designer_check::Error>(())
//! ```

mod expr;
mod file;
mod poly;
mod ratfun;
mod schema;
mod statement;
mod unique;

use std::fmt;
use std::path::Path;

pub use schema::Certificate;

/// Why a certificate was not accepted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// The input cannot be read as a certificate, or exceeds a size limit
    /// (exit code 2).
    Malformed(String),
    /// A statement does not hold (exit code 1).
    Fails {
        /// The statement's id.
        statement: String,
        /// Why it does not hold.
        reason: String,
    },
    /// A bound file is missing or has another hash (exit code 1).
    FileFails {
        /// The file's path as written in the certificate.
        path: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl Error {
    /// The process exit code for this error: 2 for malformed input, 1 for
    /// a certificate that does not hold.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Malformed(_) => 2,
            Error::Fails { .. } | Error::FileFails { .. } => 1,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Malformed(m) => write!(f, "malformed certificate: {m}"),
            Error::Fails { statement, reason } => write!(f, "statement {statement}: {reason}"),
            Error::FileFails { path, reason } => write!(f, "file {path}: {reason}"),
        }
    }
}

impl std::error::Error for Error {}

/// What a certificate that holds contained.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Report {
    /// The number of statements checked.
    pub statements: usize,
    /// The number of files whose hashes were checked.
    pub files: usize,
    /// How many of the statements are counterexamples: claims the
    /// certificate proves false (a design that fails carries one per
    /// condition it refutes).
    pub refutations: usize,
}

/// The internal verdict of one check, before it is attributed to a
/// statement or a file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Failure {
    /// The input is malformed or too large.
    Malformed(String),
    /// The claim does not hold, for the reason given.
    Fails(String),
}

impl Failure {
    /// The bare message.
    pub(crate) fn message(self) -> String {
        match self {
            Failure::Malformed(m) | Failure::Fails(m) => m,
        }
    }

    /// The same verdict with `what: ` put in front of its message.
    pub(crate) fn context(self, what: &str) -> Failure {
        match self {
            Failure::Malformed(m) => Failure::Malformed(format!("{what}: {m}")),
            Failure::Fails(m) => Failure::Fails(format!("{what}: {m}")),
        }
    }
}

/// Parses a certificate from JSON text, checking its schema first.
pub fn parse(text: &str) -> Result<Certificate, Error> {
    unique::distinct_keys(text).map_err(|e| Error::Malformed(format!("bad JSON: {e}")))?;
    let value: serde_json::Value =
        serde_json::from_str(text).map_err(|e| Error::Malformed(format!("bad JSON: {e}")))?;
    match value.get("schema").and_then(|s| s.as_str()) {
        Some(schema::SCHEMA) => {}
        Some(other) => return Err(Error::Malformed(format!("unknown schema {other:?}"))),
        None => return Err(Error::Malformed("no \"schema\" string".to_string())),
    }
    serde_json::from_str(text).map_err(|e| Error::Malformed(e.to_string()))
}

/// Reads, parses and checks the certificate at `path`; bound files are
/// looked up relative to its directory.
pub fn check_file(path: &Path) -> Result<Report, Error> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error::Malformed(format!("cannot read {}: {e}", path.display())))?;
    let cert = parse(&text)?;
    let base = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    check(&cert, base)
}

/// Checks every statement and every bound file of `cert`.
///
/// Malformed input anywhere wins over a failing statement; otherwise the
/// first failure in file order (statements, then files) is returned.
pub fn check(cert: &Certificate, base_dir: &Path) -> Result<Report, Error> {
    if cert.schema != schema::SCHEMA {
        return Err(Error::Malformed(format!("unknown schema {:?}", cert.schema)));
    }
    let ctx = statement::Ctx::new(cert).map_err(|f| Error::Malformed(f.message()))?;
    let mut first: Option<Error> = None;
    for st in &cert.statements {
        match statement::check(&ctx, st) {
            Ok(()) => {}
            Err(Failure::Malformed(m)) => {
                return Err(Error::Malformed(format!("statement {}: {m}", st.id())));
            }
            Err(Failure::Fails(reason)) => {
                first.get_or_insert(Error::Fails { statement: st.id().to_string(), reason });
            }
        }
    }
    for f in &cert.files {
        match file::check(base_dir, f) {
            Ok(()) => {}
            Err(Failure::Malformed(m)) => return Err(Error::Malformed(format!("file {}: {m}", f.path))),
            Err(Failure::Fails(reason)) => {
                first.get_or_insert(Error::FileFails { path: f.path.clone(), reason });
            }
        }
    }
    match first {
        Some(e) => Err(e),
        None => {
            let refutations = cert.statements.iter().filter(|s| matches!(s, schema::Statement::Counterexample { .. }));
            Ok(Report { statements: cert.statements.len(), files: cert.files.len(), refutations: refutations.count() })
        }
    }
}
