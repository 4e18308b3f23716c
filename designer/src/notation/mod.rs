//! The notation layer: exact polynomials as factored straight-line programs
//! and as formulas in the paper's notation. Both the certificate (which
//! prints residuals and derived formulas) and the code generator (which emits
//! the programs) stand on it; it knows neither.
//!
//! - [`horner`] factors a polynomial into a shared [`expr::Graph`] (greedy
//!   Horner scheme: common monomials, shared rational coefficients, then the
//!   most frequent variable);
//! - [`expr`] is the hash-consed expression graph (common subexpressions are
//!   one node), with exact big-rational constants;
//! - [`program`] is a straight-line program over that graph: named
//!   intermediates (`Hs`) and functions with their outputs;
//! - [`math`] renders a graph node as a formula (`x2²·(x3 + γ·Hs)`);
//! - [`Notation`] writes the formulas of one design, in terms of the named
//!   shifted energy `Hs` where that is shorter (exact division modulo
//!   `hs − Hs(x)`).

pub mod expr;
pub mod horner;
pub mod math;
pub mod program;
mod reduction;

use std::sync::Arc;

use symbolica::domains::rational::{Q, Rational};
use symbolica::poly::PolyVariable;
use symbolica::symbol;

use crate::algebra::{Poly, Ring};
use expr::{Graph, OpCount, Var, VarKind};
use horner::Term;
use program::{Definition, Function, Program};

/// A component of a law: `numerator / denominator` (denominator 1 for a polynomial).
pub type Fraction = (Poly, Poly);

#[derive(Clone)]
pub(crate) struct Lowering {
    pub(crate) ext: Arc<Vec<PolyVariable>>,
    pub(crate) vars: Vec<Var>,
    pub(crate) hs_var: usize,
    pub(crate) first_input: usize,
    pub(crate) hs: Poly,
    /// `Hs` over the ring (the key of [`reduction::remainder`]).
    pub(crate) shifted: Poly,
    pub(crate) hs_relation: Poly,
    pub(crate) hs_root: usize,
    pub(crate) hs_cost: OpCount,
    pub(crate) graph: Graph,
    /// For reports: write in `Hs` whenever that has no more terms.
    pub(crate) prefer_named: bool,
}

/// Above this degree in a coordinate of `Hs`, a polynomial is emitted as
/// derived, not reduced modulo `hs − Hs(x)` ([`Lowering::place`]).
const MAX_REDUCED_DEGREE: u16 = 32;

impl Lowering {
    pub(crate) fn new(ring: &Ring, shifted_energy: &Poly, inputs: usize) -> Lowering {
        let n = ring.nstate();
        let mut vars: Vec<Var> = (0..n)
            .map(|i| Var { ident: ring.name(i).to_string(), math: ring.name(i).to_string(), kind: VarKind::State(i) })
            .collect();
        vars.extend(ring.parameters().iter().map(|p| Var {
            ident: p.name.clone(),
            math: p.math.clone(),
            kind: VarKind::Param,
        }));
        let hs_var = vars.len();
        vars.push(Var { ident: "hs".into(), math: "Hs".into(), kind: VarKind::Named });
        let first_input = vars.len();
        vars.extend((1..=inputs).map(|j| Var { ident: format!("u{j}"), math: format!("u{j}"), kind: VarKind::Input }));

        let mut symbols: Vec<PolyVariable> = ring.variables().iter().cloned().collect();
        symbols.push(PolyVariable::Symbol(symbol!("designer_codegen_hs")));
        symbols.extend((1..=inputs).map(|j| PolyVariable::Symbol(symbol!(format!("designer_codegen_u{j}")))));
        let ext = Arc::new(symbols);
        let hs = extend(shifted_energy, &ext);
        let hs_relation = &hs - &ext_var(&ext, hs_var);
        let mut graph = Graph::new();
        let hs_root = horner::build(&mut graph, &terms(&hs)).resolve(&mut graph);
        let hs_cost = graph.count(&[hs_root]);
        let shifted = shifted_energy.clone();
        Lowering {
            ext,
            vars,
            hs_var,
            first_input,
            hs,
            shifted,
            hs_relation,
            hs_root,
            hs_cost,
            graph,
            prefer_named: false,
        }
    }

    pub(crate) fn lift(&self, p: &Poly) -> Poly {
        extend(p, &self.ext)
    }

    /// Places `p` in the graph in its cheaper form: as derived, or reduced
    /// modulo `hs − Hs(x)` (exact multivariate division, lex order).
    pub(crate) fn place(&mut self, p: &Poly) -> usize {
        if self.high_power_of_hs_variable(p) {
            // The remainder of a high power of a coordinate of Hs has about
            // (degree/2)² terms (z1^1000: 125 751, seconds and gigabytes to
            // compute), and the expanded form wins anyway.
            return self.place_exact(&self.lift(p));
        }
        // `p` is lifted only when the derived form may be emitted: a
        // remembered remainder (Q, V) then costs no copy of `p`'s `O(n²)`
        // terms over the wider ring.
        let reduced =
            reduction::remainder(p, &self.shifted, || self.lift(p), &self.hs_relation, &self.ext, self.hs_var);
        let direct_terms = p.nterms();
        let reduced_wins = if !reduced.contains(self.hs_var) {
            false
        } else if self.prefer_named && reduced.nterms() < direct_terms {
            true
        } else if direct_terms > 4 * self.hs.nterms() && 2 * reduced.nterms() < direct_terms {
            // Far shorter once written in Hs (Q, V): skip costing the expansion.
            true
        } else if reduced.nterms() > 8 * direct_terms + 64 {
            // Far longer once written in Hs (a high power of a coordinate of
            // Hs: z1^200 has 5151 terms in Hs and z2): skip costing it, which
            // took seconds, for a form that cannot win.
            false
        } else {
            // Ties go to the form in Hs: the paper's form, at no extra cost.
            self.cost(&reduced).arithmetic() <= self.cost(&self.lift(p)).arithmetic()
        };
        if reduced_wins { self.place_exact(&reduced) } else { self.place_exact(&self.lift(p)) }
    }

    /// Whether a term of `p` has a power above [`MAX_REDUCED_DEGREE`] of a
    /// variable of `Hs` (one pass over the terms; `Hs` is asked only about
    /// such a power, which is rare).
    fn high_power_of_hs_variable(&self, p: &Poly) -> bool {
        p.into_iter()
            .any(|t| t.exponents.iter().enumerate().any(|(v, &d)| d > MAX_REDUCED_DEGREE && self.shifted.degree(v) > 0))
    }

    /// Places `num / den`: a division node last, unless `den` is 1.
    pub(crate) fn place_fraction(&mut self, (num, den): &Fraction) -> usize {
        let n = self.place(num);
        if den.is_one() {
            return n;
        }
        let d = self.place(den);
        self.graph.div(n, d)
    }

    /// Places an already-lifted polynomial as it is.
    pub(crate) fn place_exact(&mut self, p: &Poly) -> usize {
        horner::build(&mut self.graph, &terms(p)).resolve(&mut self.graph)
    }

    fn cost(&self, q: &Poly) -> OpCount {
        let mut scratch = Graph::new();
        let id = horner::build(&mut scratch, &terms(q)).resolve(&mut scratch);
        let own = scratch.count(&[id]);
        if q.contains(self.hs_var) { own + self.hs_cost } else { own }
    }

    pub(crate) fn input(&self, j: usize) -> Poly {
        ext_var(&self.ext, self.first_input + j)
    }

    pub(crate) fn program(self, functions: Vec<Function>) -> Program {
        let definitions = vec![Definition { var: self.hs_var, root: self.hs_root }];
        Program { vars: self.vars, graph: self.graph, definitions, functions }
    }
}

pub(crate) fn ext_var(ext: &Arc<Vec<PolyVariable>>, v: usize) -> Poly {
    let mut e = vec![0u16; ext.len()];
    e[v] = 1;
    Poly::new(&Q, None, ext.clone()).monomial(Rational::one(), e)
}

/// `p` over the extended variable map (same leading variables, zeros appended).
pub(crate) fn extend(p: &Poly, ext: &Arc<Vec<PolyVariable>>) -> Poly {
    let mut out = Poly::new(&Q, Some(p.nterms()), ext.clone());
    let pad = ext.len() - p.nvars();
    for t in p.into_iter() {
        let mut e = t.exponents.to_vec();
        e.extend(std::iter::repeat_n(0, pad));
        out.append_monomial(t.coefficient.clone(), &e);
    }
    out
}

/// The terms of `p` as plain data for the Horner scheme.
pub(crate) fn terms(p: &Poly) -> Vec<Term> {
    let mut terms: Vec<Term> = p
        .into_iter()
        .map(|t| Term { coef: crate::algebra::to_big(t.coefficient), exps: t.exponents.to_vec() })
        .collect();
    // Leading terms first, x1 before x2: the order a reader writes them in.
    terms.reverse();
    terms
}

/// The formulas of one design in the paper's notation, for reports and docs.
///
/// Rendering a polynomial lowers it into an expression graph that already
/// holds `Hs`; building that graph is the expensive part (`O(n)` terms of `Hs`
/// over `n + 2` variables), so it is built once here and each formula starts
/// from a copy — the same text as a fresh lowering, without the `O(n²)`
/// rebuild per formula that made reports of high orders cubic.
#[derive(Clone)]
pub struct Notation {
    named: Lowering,
    expanded: Lowering,
}

impl Notation {
    /// The notation of a design over `ring` whose shifted energy is `hs`.
    pub fn new(ring: &Ring, shifted_energy: &Poly) -> Notation {
        let mut named = Lowering::new(ring, shifted_energy, 0);
        named.prefer_named = true;
        Notation { named, expanded: Lowering::new(ring, &ring.zero(), 0) }
    }

    /// `p` factored like emitted code and written in terms of `Hs` where
    /// that is shorter.
    pub fn pretty(&self, p: &Poly) -> String {
        let mut l = self.named.clone();
        let id = l.place(p);
        math::render(&l.program(vec![]), id)
    }

    /// `p` factored, not rewritten in `Hs`.
    pub fn expanded(&self, p: &Poly) -> String {
        let mut l = self.expanded.clone();
        let lifted = l.lift(p);
        let id = l.place_exact(&lifted);
        math::render(&l.program(vec![]), id)
    }
}

/// Renders `p` in the paper's notation, factored but not rewritten in `Hs`
/// (one formula; for many, build a [`Notation`] once).
pub fn pretty_expanded(ring: &Ring, p: &Poly) -> String {
    Notation::new(ring, &ring.zero()).expanded(p)
}

/// Renders `p` in the paper's notation, factored like emitted code and
/// written in terms of `Hs` where that is shorter (one formula; for many,
/// build a [`Notation`] once).
pub fn pretty(ring: &Ring, shifted_energy: &Poly, p: &Poly) -> String {
    Notation::new(ring, shifted_energy).pretty(p)
}
