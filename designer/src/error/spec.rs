//! Errors in a spec file, located at the field (file, line, column).

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A problem with a spec file, pointing at the field where it is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpecError {
    /// The spec file.
    pub path: PathBuf,
    /// 1-based line and column of the offending value, when known.
    pub at: Option<(usize, usize)>,
    /// The field, e.g. `design.J_ell[2][1]`.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl SpecError {
    /// An error at `span` (byte offsets into `source`) of field `field`.
    pub fn at(
        path: &Path,
        source: &str,
        span: Option<Range<usize>>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> SpecError {
        SpecError {
            path: path.to_path_buf(),
            at: span.map(|s| line_column(source, s.start)),
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.path.display())?;
        if let Some((line, column)) = self.at {
            write!(f, ":{line}:{column}")?;
        }
        if !self.field.is_empty() {
            write!(f, ": {}", self.field)?;
        }
        // One line, whatever the underlying message looks like.
        let message = self.message.split_whitespace().collect::<Vec<_>>().join(" ");
        write!(f, ": {message}")
    }
}

impl std::error::Error for SpecError {}

/// 1-based line and column (in characters) of byte `offset` in `source`.
pub fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(source.len());
    let before = &source[..source.floor_char_boundary(offset)];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns() {
        let src = "a = 1\nbb = \"x\"\n";
        assert_eq!(line_column(src, 0), (1, 1));
        assert_eq!(line_column(src, 11), (2, 6));
        let e = SpecError::at(Path::new("s.toml"), src, Some(11..14), "bb", "bad\n  thing");
        assert_eq!(e.to_string(), "s.toml:2:6: bb: bad thing");
    }
}
