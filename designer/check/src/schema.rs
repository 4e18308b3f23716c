//! The certificate file, as serde types (schema `epd-certificate/1`).
//!
//! This module only describes shapes; nothing here is trusted to check
//! mathematics. Every struct refuses unknown fields, so a misspelt key is a
//! malformed file rather than a silently ignored one. `docs/certificate-file.md` is the
//! reference for what each field means.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::expr::Expr;

/// The one schema this checker reads.
pub const SCHEMA: &str = "epd-certificate/1";

/// A whole certificate file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Certificate {
    /// Must be [`SCHEMA`].
    pub(crate) schema: String,
    /// What the certificate was made from; carried for readers, not checked.
    #[serde(default)]
    #[allow(dead_code)]
    pub(crate) input: serde_json::Value,
    /// The ring variables, in exponent-vector order.
    pub(crate) variables: Vec<String>,
    /// Sign assumptions on variables (the design's parameters).
    #[serde(default)]
    pub(crate) assumptions: Vec<Assumption>,
    /// Pairs `[c, s]` with `c² + s² = 1`, or triples `[c, s, θ]` that also
    /// name the angle (a derivative along `θ` follows the chain rule).
    #[serde(default)]
    pub(crate) trig: Vec<Vec<String>>,
    /// Named scalars and matrices.
    #[serde(default)]
    pub(crate) objects: BTreeMap<String, Object>,
    /// The claims, checked in order.
    pub(crate) statements: Vec<Statement>,
    /// Files bound to the certificate by their SHA-256.
    #[serde(default)]
    pub(crate) files: Vec<FileHash>,
}

/// A sign assumption on one variable.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Assumption {
    /// The variable's name.
    pub variable: String,
    /// Its sign.
    pub sign: Sign,
}

/// The signs a variable may be assumed to have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Sign {
    /// `x > 0`.
    Positive,
    /// `x ≥ 0`.
    Nonnegative,
}

/// A named matrix of rational functions, entries in row-major order.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Object {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// `rows·cols` entries, row by row.
    pub entries: Vec<Entry>,
}

/// One term: a coefficient string and an exponent vector.
pub type Term = (String, Vec<u32>);

/// A polynomial `{ "terms": [...] }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolyJson {
    /// Its terms; repeated exponent vectors are summed.
    pub terms: Vec<Term>,
}

/// An entry: either `{ "terms" }` or `{ "num", "den" }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// The terms of a polynomial entry.
    pub terms: Option<Vec<Term>>,
    /// The numerator of a rational entry.
    pub num: Option<PolyJson>,
    /// The denominator of a rational entry.
    pub den: Option<PolyJson>,
}

/// One term `weight · Π multiplier · square²` of a sum-of-squares witness.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SosTerm {
    /// A rational `≥ 0`.
    pub weight: String,
    /// Variable names (with repetition) whose product multiplies the square.
    #[serde(default)]
    pub multiplier: Vec<String>,
    /// The polynomial that is squared.
    pub square: Entry,
}

/// A scalar together with its nonnegativity witness.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Witness {
    /// The scalar.
    pub expr: Expr,
    /// Its sum-of-squares witness.
    pub sos: Vec<SosTerm>,
}

/// One term `w · v·vᵀ` of a PSD witness.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LdlTerm {
    /// The weight `w`, with its own nonnegativity witness.
    pub weight: Witness,
    /// The vector `v`.
    pub vector: Vec<Entry>,
}

/// The sign claim that a counterexample refutes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Claim {
    /// The claim `E ≥ 0`.
    Nonnegative,
    /// The claim `E > 0`.
    Positive,
    /// The claim `E = 0` (an identity).
    Zero,
}

/// The operations of a straight-line program.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Op {
    /// The sum of one or more arguments.
    Add,
    /// `a − b`.
    Sub,
    /// The product of one or more arguments.
    Mul,
    /// `−a`.
    Neg,
    /// `a / b`.
    Div,
    /// `a^k`, `k` an integer literal `0..=64`.
    Pow,
}

/// One line `let name = op(args)` of a program.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Let {
    /// The new name.
    #[serde(rename = "let")]
    pub name: String,
    /// The operation.
    pub op: Op,
    /// Earlier names, variables or rational literals.
    pub args: Vec<String>,
}

/// A file bound to the certificate.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileHash {
    /// Relative to the certificate's directory.
    pub path: String,
    /// 64 lowercase hex digits.
    pub sha256: String,
}

/// One statement; `kind` selects the variant. Each field is the file key
/// of the same name, as `docs/certificate-file.md` describes it; `id` names the statement.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
#[allow(missing_docs)]
pub enum Statement {
    /// Every entry of `expr` (or of `expr − equals`) is zero.
    Identity {
        id: String,
        expr: Expr,
        #[serde(default)]
        equals: Option<Expr>,
    },
    /// `expr + exprᵀ = 0`.
    Skew { id: String, expr: Expr },
    /// `expr = exprᵀ`.
    Symmetric { id: String, expr: Expr },
    /// `expr ≥ 0`, by the sum of squares `sos`.
    Nonnegative { id: String, expr: Expr, sos: Vec<SosTerm> },
    /// `expr > 0`, by a sum of squares with a strictly positive constant term.
    Positive { id: String, expr: Expr, sos: Vec<SosTerm> },
    /// `expr ⪰ 0`, by the weighted rank-one terms `ldl`.
    Psd { id: String, expr: Expr, ldl: Vec<LdlTerm> },
    /// The sign `claim` on `expr` fails at `point` (variable ↦ rational).
    Counterexample { id: String, expr: Expr, point: BTreeMap<String, String>, claim: Claim },
    /// The polynomial `expr` has a strict minimum at the origin of the
    /// `state` variables (for every value of the other variables).
    Minimum { id: String, expr: Expr, state: Vec<String> },
    /// The straight-line `program`, its free `inputs` bound to expressions,
    /// computes, for each output name, the let (or input, variable, or
    /// literal) in `outputs`, which must equal `equals`.
    Program {
        id: String,
        #[serde(default)]
        inputs: BTreeMap<String, Expr>,
        program: Vec<Let>,
        outputs: BTreeMap<String, String>,
        equals: BTreeMap<String, Expr>,
    },
}

impl Statement {
    /// The statement's id.
    pub fn id(&self) -> &str {
        match self {
            Statement::Identity { id, .. }
            | Statement::Skew { id, .. }
            | Statement::Symmetric { id, .. }
            | Statement::Nonnegative { id, .. }
            | Statement::Positive { id, .. }
            | Statement::Psd { id, .. }
            | Statement::Counterexample { id, .. }
            | Statement::Minimum { id, .. }
            | Statement::Program { id, .. } => id,
        }
    }
}
