//! Code generation: exact polynomials → expression graph → Rust tokens →
//! the controller file (through the `templates/` skeleton and `prettyplease`).
//!
//! - [`horner`] factors each polynomial into a shared [`expr::Graph`];
//!   products of the shifted energy are first rewritten in terms of a named
//!   intermediate `Hs` (by exact division modulo `hs − Hs(x)`), so `Q` and `V`
//!   cost `O(n)` instead of the `O(n²)` of their expansion;
//! - [`hand`] is the hand-factored law, the baseline of the operation counts;
//! - [`tokens`] turns each function into a `quote` token tree, in `f64` and `f32`;
//! - [`template`] renders the file skeleton with tera, parses it back with
//!   `syn::parse_file` and formats it with `prettyplease`.
//!
//! Before anything is written, [`Emitted::verify`] expands every emitted
//! function back into a polynomial and compares it with the derived one, so
//! the file is certified to compute exactly the certified law.

pub mod c;
pub mod expr;
pub mod hand;
pub mod horner;
pub mod math;
pub mod module;
pub mod program;
mod reduction;
pub mod template;
pub mod tokens;

use std::sync::Arc;

use symbolica::domains::rational::{Q, Rational};
use symbolica::poly::PolyVariable;
use symbolica::symbol;

use crate::algebra::{Poly, Ring, add, mul, neg, sub};
use expr::{Graph, OpCount, Var, VarKind};
use horner::Term;
use program::{Definition, Function, Program, Shape};

/// A component of a law: `numerator / denominator` (denominator 1 for a polynomial).
pub type Fraction = (Poly, Poly);

/// What the generator needs from a certified design, as exact polynomials.
#[derive(Clone, Debug)]
pub struct Law {
    /// The ring of the design.
    pub ring: Ring,
    /// `S(x)`, `n × m`, row by row.
    pub s: Vec<Vec<Poly>>,
    /// `u`.
    pub u: Vec<Fraction>,
    /// `u_ES`.
    pub energy_shaping: Vec<Fraction>,
    /// `u_EPD`.
    pub pumping_damping: Vec<Fraction>,
    /// `Hs = H_ℓ − β`.
    pub shifted_energy: Poly,
    /// `H_ℓ`.
    pub partial_energy: Poly,
    /// `H`.
    pub total_energy: Poly,
    /// `V = Hs²/2 + H_0`.
    pub lyapunov: Poly,
    /// `Q = −V̇`.
    pub dissipation: Poly,
    /// `ẋ = S(x)u(x)`, for verifying `closed_loop` (used when `u` is a polynomial).
    pub xdot: Vec<Poly>,
}

/// The program of a controller, with the polynomials it must reproduce.
pub struct Emitted {
    /// The straight-line program.
    pub program: Program,
    /// The extended variable map (ring variables, named intermediates, inputs).
    vars: Arc<Vec<PolyVariable>>,
    /// For each program variable that is a named intermediate or an input, the
    /// polynomial it stands for (in the extended ring).
    meaning: Vec<Option<Poly>>,
    /// For each function, the fractions its outputs must equal.
    expected: Vec<Vec<Fraction>>,
}

/// The result of expanding one emitted function back to polynomials.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Faithfulness {
    /// The function.
    pub function: &'static str,
    /// `None` when every output expands to the derived polynomial; otherwise
    /// the first nonzero difference.
    pub mismatch: Option<String>,
}

/// The shared state of lowering polynomials into one graph: the extended
/// variable map and the named intermediate `hs = Hs(x)`.
#[derive(Clone)]
struct Lowering {
    ext: Arc<Vec<PolyVariable>>,
    vars: Vec<Var>,
    hs_var: usize,
    first_input: usize,
    hs: Poly,
    /// `Hs` over the ring (the key of [`reduction::remainder`]).
    shifted: Poly,
    hs_relation: Poly,
    hs_root: usize,
    hs_cost: OpCount,
    graph: Graph,
    /// For reports: write in `Hs` whenever that has no more terms.
    prefer_named: bool,
}

impl Lowering {
    fn new(ring: &Ring, shifted_energy: &Poly, inputs: usize) -> Lowering {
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

    fn lift(&self, p: &Poly) -> Poly {
        extend(p, &self.ext)
    }

    /// Places `p` in the graph in its cheaper form: as derived, or reduced
    /// modulo `hs − Hs(x)` (exact multivariate division, lex order).
    fn place(&mut self, p: &Poly) -> usize {
        let direct = self.lift(p);
        let reduced = reduction::remainder(p, &self.shifted, &direct, &self.hs_relation, &self.ext, self.hs_var);
        let chosen = if !reduced.contains(self.hs_var) {
            direct
        } else if self.prefer_named && reduced.nterms() < direct.nterms() {
            reduced
        } else if direct.nterms() > 4 * self.hs.nterms() && 2 * reduced.nterms() < direct.nterms() {
            // Far shorter once written in Hs (Q, V): skip costing the expansion.
            reduced
        } else if self.cost(&reduced).arithmetic() <= self.cost(&direct).arithmetic() {
            // Ties go to the form in Hs: the paper's form, at no extra cost.
            reduced
        } else {
            direct
        };
        self.place_exact(&chosen)
    }

    /// Places `num / den`: a division node last, unless `den` is 1.
    fn place_fraction(&mut self, (num, den): &Fraction) -> usize {
        let n = self.place(num);
        if den.is_one() {
            return n;
        }
        let d = self.place(den);
        self.graph.div(n, d)
    }

    /// Places an already-lifted polynomial as it is.
    fn place_exact(&mut self, p: &Poly) -> usize {
        horner::build(&mut self.graph, &terms(p)).resolve(&mut self.graph)
    }

    fn cost(&self, q: &Poly) -> OpCount {
        let mut scratch = Graph::new();
        let id = horner::build(&mut scratch, &terms(q)).resolve(&mut scratch);
        let own = scratch.count(&[id]);
        if q.contains(self.hs_var) { own + self.hs_cost } else { own }
    }

    fn input(&self, j: usize) -> Poly {
        ext_var(&self.ext, self.first_input + j)
    }

    fn program(self, functions: Vec<Function>) -> Program {
        let definitions = vec![Definition { var: self.hs_var, root: self.hs_root }];
        Program { vars: self.vars, graph: self.graph, definitions, functions }
    }
}

fn ext_var(ext: &Arc<Vec<PolyVariable>>, v: usize) -> Poly {
    let mut e = vec![0u16; ext.len()];
    e[v] = 1;
    Poly::new(&Q, None, ext.clone()).monomial(Rational::one(), e)
}

/// Builds the straight-line program of a law.
pub fn lower(law: &Law) -> Emitted {
    let m = law.u.len();
    let mut l = Lowering::new(&law.ring, &law.shifted_energy, m);
    let place_all = |l: &mut Lowering, fs: &[Fraction]| fs.iter().map(|f| l.place_fraction(f)).collect::<Vec<_>>();
    let u = place_all(&mut l, &law.u);
    let es = place_all(&mut l, &law.energy_shaping);
    let epd = place_all(&mut l, &law.pumping_damping);
    // S(x)·u with u_j as program inputs.
    let rows: Vec<Poly> = law
        .s
        .iter()
        .map(|row| {
            row.iter()
                .enumerate()
                .fold(Poly::new(&Q, None, l.ext.clone()), |acc, (j, s)| add(&acc, &mul(&l.lift(s), &l.input(j))))
        })
        .collect();
    let xdot: Vec<usize> = rows.iter().map(|r| l.place_exact(r)).collect();
    let h_ell = l.place(&law.partial_energy);
    let h = l.place(&law.total_energy);
    let v = l.place(&law.lyapunov);
    let q = l.place(&law.dissipation);

    let functions = vec![
        function(&law.ring, "control", "The control law `u = u_ES + u_EPD` (eq. (u)).", true, Shape::Array(m), u),
        function(&law.ring, "energy_shaping", "The energy-shaping part `u_ES` of the law.", false, Shape::Array(m), es),
        function(
            &law.ring,
            "pumping_damping",
            "The energy pumping-and-damping part `u_EPD` of the law.",
            true,
            Shape::Array(m),
            epd,
        ),
        Function {
            inputs_from: Some("control"),
            ..function(
                &law.ring,
                "closed_loop",
                "The closed-loop vector field `ẋ = S(x)·u(x)`.",
                true,
                Shape::State,
                xdot,
            )
        },
        function(
            &law.ring,
            "partial_energy",
            "The energy `H_ℓ(x_ℓ)` regulated to `β`.",
            false,
            Shape::Scalar,
            vec![h_ell],
        ),
        function(&law.ring, "total_energy", "The total energy `H = H_ℓ + H_0`.", false, Shape::Scalar, vec![h]),
        function(
            &law.ring,
            "lyapunov",
            "The Lyapunov function `V = Hs²/2 + H_0` (eq. (v)).",
            true,
            Shape::Scalar,
            vec![v],
        ),
        function(
            &law.ring,
            "dissipation",
            "The dissipation `Q`, with `dV/dt = −Q ≤ 0` along the closed loop (eq. (dotv)).",
            true,
            Shape::Scalar,
            vec![q],
        ),
    ];
    // A polynomial law is verified end to end (u substituted into S·u); a
    // rational one row by row as S(x)·u, with control() verified on its own.
    let polynomial = law.u.iter().all(|(_, d)| d.is_one());
    let mut meaning = vec![None; l.vars.len()];
    meaning[l.hs_var] = Some(l.hs.clone());
    if polynomial {
        for (j, (uj, _)) in law.u.iter().enumerate() {
            meaning[l.first_input + j] = Some(l.lift(uj));
        }
    }
    let one = Poly::new(&Q, None, l.ext.clone()).one();
    let lift_all = |fs: &[Fraction]| fs.iter().map(|(n, d)| (l.lift(n), l.lift(d))).collect::<Vec<_>>();
    let whole = |p: Poly| (p, one.clone());
    let closed_loop = if polynomial {
        law.xdot.iter().map(|p| whole(l.lift(p))).collect()
    } else {
        rows.iter().cloned().map(whole).collect()
    };
    let expected = vec![
        lift_all(&law.u),
        lift_all(&law.energy_shaping),
        lift_all(&law.pumping_damping),
        closed_loop,
        vec![whole(l.lift(&law.partial_energy))],
        vec![whole(l.lift(&law.total_energy))],
        vec![whole(l.lift(&law.lyapunov))],
        vec![whole(l.lift(&law.dissipation))],
    ];
    let vars = l.ext.clone();
    let mut program = l.program(functions);
    program.pass_parameters_where_read();
    Emitted { program, vars, meaning, expected }
}

fn function(
    ring: &Ring,
    name: &'static str,
    summary: &str,
    takes_params: bool,
    shape: Shape,
    outputs: Vec<usize>,
) -> Function {
    let output_names = match shape {
        Shape::Scalar => vec![name.to_string()],
        Shape::Array(_) => (1..=outputs.len()).map(|k| format!("u{k}")).collect(),
        Shape::State => (0..outputs.len()).map(|i| ring.dot(i)).collect(),
    };
    Function { name, doc: vec![summary.to_string()], takes_params, shape, outputs, output_names, inputs_from: None }
}

/// `p` over the extended variable map (same leading variables, zeros appended).
fn extend(p: &Poly, ext: &Arc<Vec<PolyVariable>>) -> Poly {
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
fn terms(p: &Poly) -> Vec<Term> {
    let mut terms: Vec<Term> = p
        .into_iter()
        .map(|t| Term { coef: crate::algebra::to_big(t.coefficient), exps: t.exponents.to_vec() })
        .collect();
    // Leading terms first, x1 before x2: the order a reader writes them in.
    terms.reverse();
    terms
}

impl Emitted {
    /// Expands every function back to polynomials (named intermediates and
    /// inputs substituted) and compares with the derived polynomials.
    pub fn verify(&self) -> Vec<Faithfulness> {
        let g = &self.program.graph;
        let zero = Poly::new(&Q, None, self.vars.clone());
        let mut value: Vec<Option<Poly>> = Vec::with_capacity(g.len());
        for id in 0..g.len() {
            let get = |k: usize| value[k].as_ref().expect("divisions only at the root of an output");
            let p = match g.node(id) {
                expr::Node::Var(v) => Some(match &self.meaning[v] {
                    Some(p) => p.clone(),
                    None => {
                        let mut e = vec![0u16; self.vars.len()];
                        e[v] = 1;
                        zero.monomial(Rational::one(), e)
                    }
                }),
                expr::Node::Const(c) => Some(zero.constant(crate::algebra::from_big(g.value(c)))),
                expr::Node::Add(a, b) => Some(add(get(a), get(b))),
                expr::Node::Sub(a, b) => Some(sub(get(a), get(b))),
                expr::Node::Mul(a, b) => Some(mul(get(a), get(b))),
                expr::Node::Neg(a) => Some(neg(get(a))),
                expr::Node::Div(..) => None,
            };
            value.push(p);
        }
        let one = zero.one();
        self.program
            .functions
            .iter()
            .zip(&self.expected)
            .map(|(f, expected)| {
                let mismatch = f.outputs.iter().zip(expected).enumerate().find_map(|(k, (&o, (en, ed)))| {
                    let (n, d) = match g.node(o) {
                        expr::Node::Div(n, d) => (value[n].clone(), value[d].clone()),
                        _ => (value[o].clone(), Some(one.clone())),
                    };
                    let (n, d) = (n.expect("numerator"), d.expect("denominator"));
                    let show = |p: &Poly| crate::algebra::display(p, 6);
                    if !(&n - en).is_zero() {
                        Some(format!("output {}: emitted − derived numerator = {}", k + 1, show(&(&n - en))))
                    } else if !(&d - ed).is_zero() {
                        Some(format!("output {}: emitted − derived denominator = {}", k + 1, show(&(&d - ed))))
                    } else {
                        None
                    }
                });
                Faithfulness { function: f.name, mismatch }
            })
            .collect()
    }

    /// Operation counts per function.
    pub fn counts(&self) -> Vec<(&'static str, OpCount)> {
        self.program.functions.iter().map(|f| (f.name, self.program.count(f))).collect()
    }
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
