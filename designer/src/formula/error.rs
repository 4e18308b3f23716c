//! Why a text is not a formula, and where.

use std::fmt;

/// What kind of problem a [`FormulaError`] is, so that a caller can phrase
/// its own message around it (the spec loader says "`…` is not a
/// polynomial: …" or "`…` does not parse: …").
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The text is empty or only whitespace.
    Empty,
    /// Not in the grammar: a stray character, a missing operand or operator,
    /// unbalanced parentheses, trailing text.
    Syntax,
    /// A decimal number (`1.5`, `.5`, `1e5`) where an exact rational is needed.
    Decimal,
    /// In the grammar's shape but not a polynomial: a function, a negative,
    /// fractional or non-literal power, division by a non-constant or by 0.
    NotPolynomial,
    /// A name that is not among the known ones (the name).
    UnknownName(String),
    /// Over one of the [`Limits`](super::Limits).
    Limit,
}

/// A text that is not a formula: the byte offset of the offending character
/// and a one-line message naming the problem.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FormulaError {
    /// Byte offset into the text of the offending character (the text's
    /// length when the problem is at its end).
    pub offset: usize,
    /// One line saying what is wrong, quoting the offending piece.
    pub message: String,
    /// What kind of problem it is.
    pub kind: ErrorKind,
}

impl FormulaError {
    pub(super) fn new(kind: ErrorKind, offset: usize, message: impl Into<String>) -> FormulaError {
        FormulaError { offset, message: message.into(), kind }
    }
}

impl fmt::Display for FormulaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at byte {}: {}", self.offset, self.message)
    }
}

impl std::error::Error for FormulaError {}

/// `text` for a message: at most 40 characters, cut with `…`.
pub(crate) fn quote(text: &str) -> String {
    const MAX: usize = 40;
    let text = text.trim();
    if text.chars().count() <= MAX {
        return text.to_string();
    }
    let head: String = text.chars().take(MAX).collect();
    format!("{head}…")
}
