//! Spec expressions: a strict parser, exact evaluation and differentiation,
//! sharing no code with Symbolica.
//!
//! A spec writes every quantity as text, `"(z1^2 + z2^2)/2"`. [`parse`] reads
//! such a text into a [`Formula`] and refuses, with a one-line
//! [`FormulaError`] at a byte offset, everything that is not a polynomial with
//! exact rational coefficients written in the grammar below — and everything
//! larger than the a-priori [`LIMITS`], so that no input can make the
//! designer run out of stack, memory or patience.
//!
//! ```text
//! sum      := product (('+' | '-') product)*
//! product  := unary (('*' | '/') unary)*          a divisor must fold to a nonzero constant
//! unary    := ('+' | '-') unary | power
//! power    := atom ('^' exponent)?                 a^b^c is refused: parenthesise
//! exponent := integer | '(' integer ')'
//! atom     := integer | identifier | '(' sum ')'
//! ```
//!
//! Integers are decimal digit strings of any length up to
//! [`Limits::max_digits`]; identifiers are ASCII (`[A-Za-z_][A-Za-z0-9_]*`)
//! and must be one of the names given to the parser, whose position in that
//! list becomes the variable index. Whitespace may separate tokens.
//! Refused, each with its own message: decimals in every notation (`1.5`,
//! `.5`, `1.`, `1e5`), a number glued to a name (`2z1`, `0x1`), juxtaposition
//! (`2 z1`, `(a)(b)`), negative, fractional or non-literal powers, functions,
//! division by anything but a nonzero constant, unknown names, empty text,
//! unbalanced parentheses and trailing garbage.
//!
//! A [`Formula`] is an arena of [`Node`]s in post-order (children before
//! parents, the root last), so evaluation is one forward pass — no recursion,
//! whatever the nesting. Constant subexpressions are folded exactly while
//! parsing (`(1/2)^3` is the single node `1/8`). [`Formula::evaluate`] maps the
//! arena into any [`Algebra`]: exact big rationals ([`Formula::eval`]), the
//! designer's Symbolica polynomials (in `spec`), or anything else a check
//! needs. [`Formula::derivative`] differentiates symbolically, sharing the
//! subexpressions of the original.

#![warn(missing_docs)]

mod arena;
mod derivative;
mod error;
mod lexer;
mod limits;
mod parser;
mod size;
#[cfg(test)]
mod tests;

use std::collections::BTreeSet;

pub(crate) use error::quote;
pub use error::{ErrorKind, FormulaError};
pub use limits::{LIMITS, Limits};
pub use num_bigint::BigInt;
pub use num_rational::BigRational;
use num_traits::{One, Pow, Zero};
pub use parser::{Parser, parse};

use arena::Builder;

/// The index of a node in its formula's arena.
pub type Id = usize;

/// One node of a [`Formula`]. Children are ids of earlier nodes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Node {
    /// An exact rational constant.
    Number(BigRational),
    /// Variable `index` (the position of its name in the parser's list).
    Var(usize),
    /// `a + b`.
    Add(Id, Id),
    /// `a − b`.
    Sub(Id, Id),
    /// `a · b`.
    Mul(Id, Id),
    /// `−a`.
    Neg(Id),
    /// `a^k`.
    Pow(Id, u32),
}

impl Node {
    /// The ids this node reads (zero, one or two).
    pub fn children(&self) -> impl Iterator<Item = Id> {
        let (a, b) = match *self {
            Node::Number(_) | Node::Var(_) => (None, None),
            Node::Neg(a) | Node::Pow(a, _) => (Some(a), None),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => (Some(a), Some(b)),
        };
        a.into_iter().chain(b)
    }

    /// The same node with its children renamed through `map`.
    fn renumbered(self, map: &[Id]) -> Node {
        match self {
            Node::Number(_) | Node::Var(_) => self,
            Node::Add(a, b) => Node::Add(map[a], map[b]),
            Node::Sub(a, b) => Node::Sub(map[a], map[b]),
            Node::Mul(a, b) => Node::Mul(map[a], map[b]),
            Node::Neg(a) => Node::Neg(map[a]),
            Node::Pow(a, k) => Node::Pow(map[a], k),
        }
    }

    /// The same node with every child id shifted by `offset`.
    fn shifted(&self, offset: usize) -> Node {
        match *self {
            Node::Number(_) | Node::Var(_) => self.clone(),
            Node::Add(a, b) => Node::Add(a + offset, b + offset),
            Node::Sub(a, b) => Node::Sub(a + offset, b + offset),
            Node::Mul(a, b) => Node::Mul(a + offset, b + offset),
            Node::Neg(a) => Node::Neg(a + offset),
            Node::Pow(a, k) => Node::Pow(a + offset, k),
        }
    }
}

/// A parsed formula: an arena of [`Node`]s in post-order, every node reachable
/// from the root (the last node). Build one with [`parse`] or with the
/// builders ([`Formula::number`], [`Formula::var`], [`Formula::add`], …),
/// which fold constants and the neutral elements 0 and 1 but check no
/// [`Limits`] (those guard untrusted text).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Formula {
    nodes: Vec<Node>,
}

/// What a [`Formula`] can be evaluated into: a commutative ring with the
/// rationals in it (exact rationals, polynomials, residues modulo a prime, …).
pub trait Algebra {
    /// An element of the ring.
    type Value: Clone;
    /// The constant `c`.
    fn constant(&self, c: &BigRational) -> Self::Value;
    /// Variable `index`.
    fn var(&self, index: usize) -> Self::Value;
    /// `a + b`.
    fn add(&self, a: &Self::Value, b: &Self::Value) -> Self::Value;
    /// `a − b`.
    fn sub(&self, a: &Self::Value, b: &Self::Value) -> Self::Value;
    /// `a · b`.
    fn mul(&self, a: &Self::Value, b: &Self::Value) -> Self::Value;
    /// `−a`.
    fn neg(&self, a: &Self::Value) -> Self::Value;
    /// `a^k` (`k ≥ 2` when called by [`Formula::evaluate`]); by default by
    /// repeated squaring with [`Algebra::mul`], `⌊log₂ k⌋` squarings and at
    /// most as many further products.
    fn pow(&self, a: &Self::Value, k: u32) -> Self::Value {
        let mut result: Option<Self::Value> = None;
        let mut square = a.clone();
        let mut k = k;
        loop {
            if k & 1 == 1 {
                result = Some(match result {
                    None => square.clone(),
                    Some(r) => self.mul(&r, &square),
                });
            }
            k >>= 1;
            if k == 0 {
                break;
            }
            square = self.mul(&square, &square);
        }
        result.unwrap_or_else(|| self.constant(&BigRational::one()))
    }
}

/// Exact rational arithmetic at a point: `values[i]` for variable `i`.
struct AtPoint<'a> {
    values: &'a [BigRational],
}

impl Algebra for AtPoint<'_> {
    type Value = BigRational;
    fn constant(&self, c: &BigRational) -> BigRational {
        c.clone()
    }
    fn var(&self, index: usize) -> BigRational {
        self.values[index].clone()
    }
    fn add(&self, a: &BigRational, b: &BigRational) -> BigRational {
        a + b
    }
    fn sub(&self, a: &BigRational, b: &BigRational) -> BigRational {
        a - b
    }
    fn mul(&self, a: &BigRational, b: &BigRational) -> BigRational {
        a * b
    }
    fn neg(&self, a: &BigRational) -> BigRational {
        -a
    }
    fn pow(&self, a: &BigRational, k: u32) -> BigRational {
        Pow::pow(a, k)
    }
}

impl Formula {
    /// The nodes, in post-order: every child before its parent, the root last.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The id of the root (the last node).
    pub fn root(&self) -> Id {
        self.nodes.len() - 1
    }

    /// The formula mapped into `algebra`, in one forward pass over the arena
    /// (no recursion); each node is computed once, however often it is shared,
    /// and each value is dropped after its last use.
    pub fn evaluate<A: Algebra>(&self, algebra: &A) -> A::Value {
        let mut remaining = vec![0usize; self.nodes.len()];
        for node in &self.nodes {
            for child in node.children() {
                remaining[child] += 1;
            }
        }
        let mut values: Vec<Option<A::Value>> = vec![None; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            let value = {
                let get = |id: Id| values[id].as_ref().expect("children are computed first and kept until used");
                match node {
                    Node::Number(c) => algebra.constant(c),
                    Node::Var(index) => algebra.var(*index),
                    Node::Add(a, b) => algebra.add(get(*a), get(*b)),
                    Node::Sub(a, b) => algebra.sub(get(*a), get(*b)),
                    Node::Mul(a, b) => algebra.mul(get(*a), get(*b)),
                    Node::Neg(a) => algebra.neg(get(*a)),
                    Node::Pow(a, k) => algebra.pow(get(*a), *k),
                }
            };
            for child in node.children() {
                remaining[child] -= 1;
                if remaining[child] == 0 {
                    values[child] = None;
                }
            }
            values[i] = Some(value);
        }
        values.pop().flatten().expect("a formula has a root")
    }

    /// The exact value with `values[i]` for variable `i`.
    ///
    /// # Panics
    /// If `values` has no entry for a variable the formula uses.
    pub fn eval(&self, values: &[BigRational]) -> BigRational {
        self.evaluate(&AtPoint { values })
    }

    /// `∂/∂var` of the formula, symbolically (product, power and sum rules),
    /// folding 0 and 1 so that untouched branches vanish; the result shares
    /// the subexpressions it needs with the original.
    pub fn derivative(&self, var: usize) -> Formula {
        derivative::derivative(self, var)
    }

    /// Whether variable `var` occurs.
    pub fn uses(&self, var: usize) -> bool {
        self.nodes.contains(&Node::Var(var))
    }

    /// The variables that occur, sorted and deduplicated.
    pub fn vars(&self) -> Vec<usize> {
        let set: BTreeSet<usize> = self
            .nodes
            .iter()
            .filter_map(|n| match n {
                Node::Var(i) => Some(*i),
                _ => None,
            })
            .collect();
        set.into_iter().collect()
    }

    /// A structural upper bound on the total degree: `deg(a·b) = deg a + deg b`,
    /// `deg(a^k) = k·deg a`, `deg(a ± b) = max`, saturating at `u32::MAX`.
    /// Exact unless terms cancel.
    pub fn degree(&self) -> u32 {
        size::shapes(self).degree
    }

    /// A structural upper bound on the number of terms of the expanded
    /// polynomial (see [`Limits::max_terms`] for the rules), saturating at
    /// `u64::MAX`.
    pub fn terms(&self) -> u64 {
        size::shapes(self).terms
    }

    /// The value, when no variable occurs.
    pub fn constant(&self) -> Option<BigRational> {
        if self.nodes.iter().any(|n| matches!(n, Node::Var(_))) {
            return None;
        }
        Some(self.eval(&[]))
    }

    /// The formula `0`.
    pub fn zero() -> Formula {
        Formula::number(BigRational::zero())
    }

    /// The formula `1`.
    pub fn one() -> Formula {
        Formula::number(BigRational::one())
    }

    /// The constant `c`.
    pub fn number(c: BigRational) -> Formula {
        Formula { nodes: vec![Node::Number(c)] }
    }

    /// The integer constant `c`.
    pub fn integer(c: i64) -> Formula {
        Formula::number(BigRational::from_integer(c.into()))
    }

    /// The constant `num/den`.
    ///
    /// # Panics
    /// If `den` is 0.
    pub fn rational(num: i64, den: i64) -> Formula {
        Formula::number(BigRational::new(num.into(), den.into()))
    }

    /// Variable `index`.
    pub fn var(index: usize) -> Formula {
        Formula { nodes: vec![Node::Var(index)] }
    }

    /// `self + other`.
    pub fn add(&self, other: &Formula) -> Formula {
        self.combine(other, Builder::add)
    }

    /// `self − other`.
    pub fn sub(&self, other: &Formula) -> Formula {
        self.combine(other, Builder::sub)
    }

    /// `self · other`.
    pub fn mul(&self, other: &Formula) -> Formula {
        self.combine(other, Builder::mul)
    }

    /// `−self`.
    pub fn neg(&self) -> Formula {
        let mut b = Builder::from_nodes(self.nodes.clone());
        let root = b.neg(self.root());
        b.finish(root)
    }

    /// `self^k` (`self^0 = 1`).
    pub fn pow(&self, k: u32) -> Formula {
        let mut b = Builder::from_nodes(self.nodes.clone());
        let root = b.pow(self.root(), k);
        b.finish(root)
    }

    /// `Σ terms` (`0` when empty), in one arena: linear in the total size.
    pub fn sum(terms: impl IntoIterator<Item = Formula>) -> Formula {
        Formula::fold(terms, Formula::zero(), Builder::add)
    }

    /// `Π factors` (`1` when empty), in one arena: linear in the total size.
    pub fn product(factors: impl IntoIterator<Item = Formula>) -> Formula {
        Formula::fold(factors, Formula::one(), Builder::mul)
    }

    fn combine(&self, other: &Formula, op: fn(&mut Builder, Id, Id) -> Id) -> Formula {
        let mut b = Builder::from_nodes(self.nodes.clone());
        let right = b.append(other);
        let root = op(&mut b, self.root(), right);
        b.finish(root)
    }

    fn fold(items: impl IntoIterator<Item = Formula>, empty: Formula, op: fn(&mut Builder, Id, Id) -> Id) -> Formula {
        let mut items = items.into_iter();
        let Some(first) = items.next() else { return empty };
        let mut acc = first.root();
        let mut b = Builder::from_nodes(first.nodes);
        for item in items {
            let right = b.append(&item);
            acc = op(&mut b, acc, right);
        }
        b.finish(acc)
    }
}

impl Builder {
    /// Copies `f`'s nodes after the current ones; the id of its root here.
    fn append(&mut self, f: &Formula) -> Id {
        let offset = self.nodes.len();
        self.nodes.extend(f.nodes.iter().map(|n| n.shifted(offset)));
        self.nodes.len() - 1
    }
}
