//! The recursive-descent parser of the grammar in the module docs. Sums and
//! products are loops; only nesting (parentheses and unary signs) recurses,
//! and it is bounded by [`Limits::max_depth`]. Every node is checked against
//! the size [`Limits`] as it is built, before its constant (if any) is folded.

use num_bigint::BigInt;
use num_traits::Zero;

use super::arena::Builder;
use super::error::{ErrorKind, FormulaError, quote};
use super::lexer::{Lexer, Tok, Token};
use super::size::{self, Size};
use super::{BigRational, Formula, Id, LIMITS, Limits};

/// Parses `text` with the default [`LIMITS`]; identifiers must be in `names`
/// and become `Var(index into names)`.
pub fn parse(text: &str, names: &[&str]) -> Result<Formula, FormulaError> {
    Parser::new(names).parse(text)
}

/// A configured parser: the known names, the limits, and the variables that
/// stand for other formulas (for the size bounds).
#[derive(Clone, Debug)]
pub struct Parser<'n> {
    names: &'n [&'n str],
    limits: Limits,
    defined: Vec<Option<Size>>,
}

impl<'n> Parser<'n> {
    /// A parser for formulas in `names` (variable `i` is `names[i]`), with
    /// the default [`LIMITS`].
    pub fn new(names: &'n [&'n str]) -> Parser<'n> {
        Parser { names, limits: LIMITS, defined: Vec::new() }
    }

    /// The same parser with other limits.
    pub fn with_limits(mut self, limits: Limits) -> Parser<'n> {
        self.limits = limits;
        self
    }

    /// The same parser, counting variable `index` in the size bounds as the
    /// formula `definition` (over the same variables) rather than as a single
    /// variable — `Hs` is `H_ell − target`, so `Hs^2` has the degree of
    /// `(H_ell − target)^2`. The parsed formula still contains `Var(index)`.
    pub fn define(mut self, index: usize, definition: &Formula) -> Parser<'n> {
        let size = size::sizes(definition, &self.defined);
        if self.defined.len() <= index {
            self.defined.resize(index + 1, None);
        }
        self.defined[index] = Some(size);
        self
    }

    /// Parses `text`.
    pub fn parse(&self, text: &str) -> Result<Formula, FormulaError> {
        if text.len() > self.limits.max_length {
            return Err(FormulaError::new(
                ErrorKind::Limit,
                self.limits.max_length,
                format!(
                    "the expression is {} bytes long, above the limit max_length = {}",
                    text.len(),
                    self.limits.max_length
                ),
            ));
        }
        if text.trim().is_empty() {
            return Err(FormulaError::new(ErrorKind::Empty, 0, "the expression is empty"));
        }
        let mut state = State {
            parser: self,
            text,
            lexer: Lexer::new(text, self.limits.max_digits),
            builder: Builder::default(),
            depth: 0,
        };
        let value = state.sum()?;
        let t = state.lexer.next()?;
        match t.tok {
            Tok::End => Ok(state.builder.finish(value.id)),
            Tok::RParen => Err(syntax(t.start, "`)` has no matching `(`")),
            _ => Err(syntax(t.start, format!("unexpected {}", t.tok.describe()))),
        }
    }
}

/// A parsed operand: its node, its bounds and where it is in the text.
struct Operand {
    id: Id,
    size: Size,
    start: usize,
    end: usize,
}

#[derive(Clone, Copy)]
enum Op {
    Add,
    Sub,
    Mul,
}

fn syntax(at: usize, message: impl Into<String>) -> FormulaError {
    FormulaError::new(ErrorKind::Syntax, at, message)
}

fn not_polynomial(at: usize, message: impl Into<String>) -> FormulaError {
    FormulaError::new(ErrorKind::NotPolynomial, at, message)
}

/// One parse in progress.
struct State<'p, 't> {
    parser: &'p Parser<'p>,
    text: &'t str,
    lexer: Lexer<'t>,
    builder: Builder,
    depth: usize,
}

impl State<'_, '_> {
    fn limits(&self) -> &Limits {
        &self.parser.limits
    }

    /// `sum := product (('+' | '-') product)*`
    fn sum(&mut self) -> Result<Operand, FormulaError> {
        let mut left = self.product()?;
        loop {
            let t = self.lexer.peek()?;
            let op = match t.tok {
                Tok::Plus => Op::Add,
                Tok::Minus => Op::Sub,
                _ => return Ok(left),
            };
            self.lexer.next()?;
            let right = self.product()?;
            left = self.binary(op, left, right, t.start)?;
        }
    }

    /// `product := unary (('*' | '/') unary)*`, refusing two operands in a row.
    fn product(&mut self) -> Result<Operand, FormulaError> {
        let mut left = self.unary()?;
        loop {
            let t = self.lexer.peek()?;
            match t.tok {
                Tok::Star => {
                    self.lexer.next()?;
                    let right = self.unary()?;
                    left = self.binary(Op::Mul, left, right, t.start)?;
                }
                Tok::Slash => {
                    self.lexer.next()?;
                    let right = self.unary()?;
                    left = self.divide(left, right, t.start)?;
                }
                tok if tok.starts_operand() => {
                    return Err(syntax(
                        t.start,
                        format!(
                            "missing operator before {}: write products with *, e.g. 2*z1 (not 2 z1) and (a)*(b)",
                            tok.describe()
                        ),
                    ));
                }
                _ => return Ok(left),
            }
        }
    }

    /// `unary := ('+' | '-') unary | power`, as a loop over the signs (each
    /// one a level of nesting).
    fn unary(&mut self) -> Result<Operand, FormulaError> {
        let mut negate = false;
        let mut signs = 0;
        let mut start = None;
        loop {
            let t = self.lexer.peek()?;
            match t.tok {
                Tok::Plus | Tok::Minus => {
                    self.lexer.next()?;
                    self.enter(t.start)?;
                    signs += 1;
                    negate ^= t.tok == Tok::Minus;
                    start.get_or_insert(t.start);
                }
                _ => break,
            }
        }
        let operand = self.power();
        self.depth -= signs;
        let mut operand = operand?;
        if let Some(start) = start {
            operand.start = start;
        }
        if negate {
            operand.id = self.builder.neg(operand.id);
            operand.size = self.folded(operand.id, operand.size);
        }
        Ok(operand)
    }

    /// One more level of nesting at `at`.
    fn enter(&mut self, at: usize) -> Result<(), FormulaError> {
        self.depth += 1;
        if self.depth > self.limits().max_depth {
            return Err(FormulaError::new(
                ErrorKind::Limit,
                at,
                format!(
                    "nested deeper than the limit max_depth = {} (each `(` and each sign opens a level)",
                    self.limits().max_depth
                ),
            ));
        }
        Ok(())
    }

    /// `power := atom ('^' exponent)?`, refusing `a^b^c`.
    fn power(&mut self) -> Result<Operand, FormulaError> {
        let base = self.atom()?;
        let caret = self.lexer.peek()?;
        if caret.tok != Tok::Caret {
            return Ok(base);
        }
        self.lexer.next()?;
        let (k, end) = self.exponent(caret.start)?;
        let size = base.size.pow(k);
        let span = (base.start, end);
        self.check(&size, caret.start, span)?;
        let id = self.builder.pow(base.id, k);
        let size = self.folded(id, size);
        let next = self.lexer.peek()?;
        if next.tok == Tok::Caret {
            return Err(syntax(next.start, "`^` after a power is ambiguous: parenthesise, e.g. (z1^2)^3 or z1^(6)"));
        }
        Ok(Operand { id, size, start: base.start, end })
    }

    /// `exponent := integer | '(' integer ')'`: the exponent and the end of
    /// its text.
    fn exponent(&mut self, caret: usize) -> Result<(u32, usize), FormulaError> {
        let t = self.lexer.next()?;
        match t.tok {
            Tok::Int(digits) => Ok((self.exponent_value(digits, t.start)?, t.end)),
            Tok::LParen => {
                let inner = self.lexer.next()?;
                let Tok::Int(digits) = inner.tok else { return Err(self.bad_exponent(inner)) };
                let k = self.exponent_value(digits, inner.start)?;
                let close = self.lexer.next()?;
                match close.tok {
                    Tok::RParen => Ok((k, close.end)),
                    Tok::Slash => Err(not_polynomial(close.start, "fractional powers are not allowed in a polynomial")),
                    Tok::End => Err(syntax(t.start, "`(` is never closed")),
                    _ => Err(not_polynomial(
                        close.start,
                        "an exponent must be a single nonnegative integer literal such as 2, not an expression",
                    )),
                }
            }
            Tok::End => Err(syntax(caret, "expected an exponent after `^`")),
            _ => Err(self.bad_exponent(t)),
        }
    }

    fn bad_exponent(&self, t: Token<'_>) -> FormulaError {
        match t.tok {
            Tok::Minus => not_polynomial(t.start, "negative powers are not allowed in a polynomial"),
            Tok::End => syntax(t.start, "expected an exponent at the end"),
            _ => not_polynomial(
                t.start,
                format!("an exponent must be a nonnegative integer literal such as 2, not {}", t.tok.describe()),
            ),
        }
    }

    fn exponent_value(&self, digits: &str, at: usize) -> Result<u32, FormulaError> {
        let max = self.limits().max_exponent;
        let significant = digits.trim_start_matches('0');
        match significant.parse::<u64>() {
            Ok(k) if k <= u64::from(max) => Ok(k as u32),
            _ if significant.is_empty() => Ok(0),
            _ => Err(FormulaError::new(
                ErrorKind::Limit,
                at,
                format!("exponent {} is above the limit max_exponent = {max}", quote(digits)),
            )),
        }
    }

    /// `atom := integer | identifier | '(' sum ')'`
    fn atom(&mut self) -> Result<Operand, FormulaError> {
        let t = self.lexer.next()?;
        match t.tok {
            Tok::Int(digits) => {
                let value: BigInt = digits.parse().expect("the lexer gives decimal digits");
                let c = BigRational::from_integer(value);
                let size = Size::exact(&c);
                let id = self.builder.number(c);
                Ok(Operand { id, size, start: t.start, end: t.end })
            }
            Tok::Ident(name) => {
                let Some(index) = self.parser.names.iter().position(|n| *n == name) else {
                    return Err(self.unknown(name, t.start));
                };
                let size = self.parser.defined.get(index).cloned().flatten().unwrap_or_else(|| Size::var(index));
                let id = self.builder.var(index);
                Ok(Operand { id, size, start: t.start, end: t.end })
            }
            Tok::LParen => {
                self.enter(t.start)?;
                let inner = self.sum();
                self.depth -= 1;
                let inner = inner?;
                let close = self.lexer.next()?;
                match close.tok {
                    Tok::RParen => Ok(Operand { end: close.end, start: t.start, ..inner }),
                    Tok::End => Err(syntax(t.start, "`(` is never closed")),
                    tok => Err(syntax(close.start, format!("expected `)`, found {}", tok.describe()))),
                }
            }
            Tok::End => Err(syntax(t.start, "expected a number, a name or `(` at the end")),
            tok => Err(syntax(t.start, format!("expected a number, a name or `(` before {}", tok.describe()))),
        }
    }

    /// An identifier that is not a known name (a function when `(` follows).
    fn unknown(&mut self, name: &str, at: usize) -> FormulaError {
        let known = self.parser.names.join(", ");
        let function = matches!(self.lexer.peek(), Ok(Token { tok: Tok::LParen, .. }));
        let what = if function { ": functions are not allowed" } else { "" };
        FormulaError::new(
            ErrorKind::UnknownName(name.to_string()),
            at,
            format!("unknown symbol or function `{}`{what} (known: {known})", quote(name)),
        )
    }

    /// `a + b`, `a − b` or `a · b`, checked and folded.
    fn binary(&mut self, op: Op, a: Operand, b: Operand, at: usize) -> Result<Operand, FormulaError> {
        let size = match op {
            Op::Add | Op::Sub => a.size.add(&b.size),
            Op::Mul => a.size.mul(&b.size),
        };
        self.check(&size, at, (a.start, b.end))?;
        let id = match op {
            Op::Add => self.builder.add(a.id, b.id),
            Op::Sub => self.builder.sub(a.id, b.id),
            Op::Mul => self.builder.mul(a.id, b.id),
        };
        let size = self.folded(id, size);
        Ok(Operand { id, size, start: a.start, end: b.end })
    }

    /// `a / b`: `a · (1/b)` when `b` folded to a nonzero constant.
    fn divide(&mut self, a: Operand, b: Operand, at: usize) -> Result<Operand, FormulaError> {
        let divisor = quote(&self.text[b.start..b.end]);
        let Some(c) = self.builder.number_at(b.id) else {
            return Err(not_polynomial(
                b.start,
                format!("division by `{divisor}`, which is not a constant (only a nonzero constant may divide)"),
            ));
        };
        if c.is_zero() {
            return Err(not_polynomial(b.start, format!("division by zero (`{divisor}` is 0)")));
        }
        let reciprocal = c.recip();
        let size = a.size.mul(&Size::exact(&reciprocal));
        self.check(&size, at, (a.start, b.end))?;
        let r = self.builder.number(reciprocal);
        let id = self.builder.mul(a.id, r);
        let size = self.folded(id, size);
        Ok(Operand { id, size, start: a.start, end: b.end })
    }

    /// `size`, or the exact size of the constant `id` folded to.
    fn folded(&self, id: Id, size: Size) -> Size {
        match self.builder.number_at(id) {
            Some(c) => Size::exact(c),
            None => size,
        }
    }

    /// The size limits, for the node spanning `span` built at `at`.
    fn check(&self, size: &Size, at: usize, span: (usize, usize)) -> Result<(), FormulaError> {
        let l = self.limits();
        let piece = || quote(&self.text[span.0..span.1]);
        let limit = |message: String| Err(FormulaError::new(ErrorKind::Limit, at, message));
        if size.shape.degree > l.max_degree {
            return limit(format!(
                "`{}` has degree up to {}, above the limit max_degree = {}",
                piece(),
                size.shape.degree,
                l.max_degree
            ));
        }
        if size.shape.terms > l.max_terms {
            return limit(format!(
                "`{}` may expand to {} terms, above the limit max_terms = {}",
                piece(),
                shown(size.shape.terms),
                l.max_terms
            ));
        }
        let bits = size.coefficient_bits();
        if bits > l.max_coefficient_bits {
            return limit(format!(
                "`{}` may expand to coefficients of {} bits, above the limit max_coefficient_bits = {}",
                piece(),
                shown(bits),
                l.max_coefficient_bits
            ));
        }
        Ok(())
    }
}

/// A saturated count as "more than 18446744073709551614", else the number.
fn shown(v: u64) -> String {
    if v == u64::MAX { format!("more than {}", u64::MAX - 1) } else { v.to_string() }
}
