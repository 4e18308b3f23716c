//! Tokens of a spec expression, read on demand with one token of lookahead.
//! Number literals are checked here: decimals in every notation, a number
//! glued to a name, radix prefixes and over-long literals are refused with
//! their own messages.

use super::error::{ErrorKind, FormulaError, quote};

/// What a token is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Tok<'t> {
    /// A decimal integer literal (its digits).
    Int(&'t str),
    /// A name.
    Ident(&'t str),
    /// `+`
    Plus,
    /// `-`
    Minus,
    /// `*`
    Star,
    /// `/`
    Slash,
    /// `^`
    Caret,
    /// `(`
    LParen,
    /// `)`
    RParen,
    /// The end of the text.
    End,
}

impl Tok<'_> {
    /// Whether the token can begin an operand (so that two operands in a row
    /// are a missing operator).
    pub(super) fn starts_operand(self) -> bool {
        matches!(self, Tok::Int(_) | Tok::Ident(_) | Tok::LParen)
    }

    /// The token as written, for messages.
    pub(super) fn describe(self) -> String {
        match self {
            Tok::Int(d) => format!("`{}`", quote(d)),
            Tok::Ident(n) => format!("`{}`", quote(n)),
            Tok::Plus => "`+`".into(),
            Tok::Minus => "`-`".into(),
            Tok::Star => "`*`".into(),
            Tok::Slash => "`/`".into(),
            Tok::Caret => "`^`".into(),
            Tok::LParen => "`(`".into(),
            Tok::RParen => "`)`".into(),
            Tok::End => "the end".into(),
        }
    }
}

/// A token and where it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Token<'t> {
    /// What it is.
    pub(super) tok: Tok<'t>,
    /// Byte offset of its first character.
    pub(super) start: usize,
    /// Byte offset just after it.
    pub(super) end: usize,
}

/// Reads tokens from a text.
pub(super) struct Lexer<'t> {
    text: &'t str,
    pos: usize,
    peeked: Option<Token<'t>>,
    max_digits: usize,
}

fn is_name_start(c: u8) -> bool {
    c.is_ascii_alphabetic() || c == b'_'
}

fn is_name_char(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

impl<'t> Lexer<'t> {
    /// A lexer at the start of `text`.
    pub(super) fn new(text: &'t str, max_digits: usize) -> Lexer<'t> {
        Lexer { text, pos: 0, peeked: None, max_digits }
    }

    /// The next token, without consuming it.
    pub(super) fn peek(&mut self) -> Result<Token<'t>, FormulaError> {
        if let Some(t) = self.peeked {
            return Ok(t);
        }
        let t = self.read()?;
        self.peeked = Some(t);
        Ok(t)
    }

    /// The next token, consumed.
    pub(super) fn next(&mut self) -> Result<Token<'t>, FormulaError> {
        let t = self.peek()?;
        self.peeked = None;
        Ok(t)
    }

    fn byte(&self, at: usize) -> Option<u8> {
        self.text.as_bytes().get(at).copied()
    }

    /// The end of the run of bytes from `at` satisfying `f`.
    fn run(&self, at: usize, f: impl Fn(u8) -> bool) -> usize {
        let mut end = at;
        while self.byte(end).is_some_and(&f) {
            end += 1;
        }
        end
    }

    fn read(&mut self) -> Result<Token<'t>, FormulaError> {
        self.pos = self.run(self.pos, |c| c.is_ascii_whitespace());
        let start = self.pos;
        let Some(c) = self.byte(start) else {
            return Ok(Token { tok: Tok::End, start, end: start });
        };
        let single = |tok| Ok(Token { tok, start, end: start + 1 });
        let token = match c {
            b'0'..=b'9' => self.number(start),
            b'.' if self.byte(start + 1).is_some_and(|d| d.is_ascii_digit()) => Err(self.decimal(start, start)),
            c if is_name_start(c) => {
                let end = self.run(start, is_name_char);
                Ok(Token { tok: Tok::Ident(&self.text[start..end]), start, end })
            }
            b'+' => single(Tok::Plus),
            b'-' => single(Tok::Minus),
            b'*' if self.byte(start + 1) == Some(b'*') => Err(FormulaError::new(
                ErrorKind::Syntax,
                start,
                "`**` is not an operator: write powers with ^, e.g. z1^2",
            )),
            b'*' => single(Tok::Star),
            b'/' => single(Tok::Slash),
            b'^' => single(Tok::Caret),
            b'(' => single(Tok::LParen),
            b')' => single(Tok::RParen),
            _ => Err(self.unexpected(start)),
        }?;
        self.pos = token.end;
        Ok(token)
    }

    /// An integer literal at `start`, or the reason it is not one.
    fn number(&self, start: usize) -> Result<Token<'t>, FormulaError> {
        let end = self.run(start, |c| c.is_ascii_digit());
        let digits = &self.text[start..end];
        match self.byte(end) {
            Some(b'.') => return Err(self.decimal(start, end)),
            Some(b'e' | b'E') if self.exponent_follows(end + 1) => return Err(self.decimal(start, end)),
            Some(b'x' | b'X' | b'o' | b'O' | b'b' | b'B') if digits == "0" => {
                let glued = self.run(end, is_name_char);
                return Err(FormulaError::new(
                    ErrorKind::Syntax,
                    start,
                    format!(
                        "`{}`: hexadecimal, octal and binary literals are not allowed; write integers in decimal",
                        quote(&self.text[start..glued])
                    ),
                ));
            }
            Some(c) if is_name_start(c) => {
                let glued = self.run(end, is_name_char);
                let name = &self.text[end..glued];
                return Err(FormulaError::new(
                    ErrorKind::Syntax,
                    start,
                    format!(
                        "`{}`: a number directly followed by a name; write {}*{}",
                        quote(&self.text[start..glued]),
                        quote(digits),
                        quote(name)
                    ),
                ));
            }
            _ => {}
        }
        if digits.len() > self.max_digits {
            return Err(FormulaError::new(
                ErrorKind::Limit,
                start,
                format!(
                    "`{}` has {} digits, above the limit max_digits = {}",
                    quote(digits),
                    digits.len(),
                    self.max_digits
                ),
            ));
        }
        Ok(Token { tok: Tok::Int(digits), start, end })
    }

    /// Whether `at` begins the exponent of scientific notation (`5`, `-1`, `+2`).
    fn exponent_follows(&self, at: usize) -> bool {
        match self.byte(at) {
            Some(b'0'..=b'9') => true,
            Some(b'+' | b'-') => self.byte(at + 1).is_some_and(|d| d.is_ascii_digit()),
            _ => false,
        }
    }

    /// The decimal that starts at `start` (its integer part ends at `point`).
    fn decimal(&self, start: usize, point: usize) -> FormulaError {
        let mut end = point;
        if self.byte(end) == Some(b'.') {
            end = self.run(end + 1, |c| c.is_ascii_digit());
        }
        let scientific = matches!(self.byte(end), Some(b'e' | b'E')) && self.exponent_follows(end + 1);
        if scientific {
            end += 1;
            if matches!(self.byte(end), Some(b'+' | b'-')) {
                end += 1;
            }
            end = self.run(end, |c| c.is_ascii_digit());
        }
        let literal = quote(&self.text[start..end]);
        let notation = if scientific { " (scientific notation)" } else { "" };
        FormulaError::new(
            ErrorKind::Decimal,
            start,
            format!("`{literal}` is a decimal{notation}: write exact rationals such as 3/2, not decimals"),
        )
    }

    fn unexpected(&self, at: usize) -> FormulaError {
        let c = self.text[at..].chars().next().unwrap_or(' ');
        let hint = if c.is_ascii() {
            ""
        } else {
            " (expressions are ASCII: names such as gamma, the operators + - * / ^ and parentheses)"
        };
        FormulaError::new(ErrorKind::Syntax, at, format!("unexpected character `{c}`{hint}"))
    }
}
