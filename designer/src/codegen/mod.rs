//! Code generation: exact polynomials → expression graph → Rust tokens →
//! the controller file (through the `templates/` skeleton and `prettyplease`).
//!
//! - [`horner`] factors each polynomial into a shared [`expr::Graph`];
//!   products of the shifted energy are first rewritten in terms of a named
//!   intermediate `Hs` (by exact division modulo `hs − Hs(x)`), so `Q` and `V`
//!   cost `O(n)` instead of the `O(n²)` of their expansion;
//! - [`hand`] is the hand-factored law, the baseline of the operation counts;
//! - [`tokens`] turns each function into a `quote` token tree, in either
//!   [`Precision`]; [`c`] prints the same program as C;
//! - [`template`] renders the file skeleton with tera, parses it back with
//!   `syn::parse_file` and formats it with `prettyplease`;
//! - [`robot`] lowers a robot's change of coordinates and input map into a
//!   program too, printed by the same two backends into the robot templates.
//!
//! Before anything is written, [`Emitted::verify`] expands every emitted
//! function (and every named intermediate it reads) back into a polynomial
//! and compares it with the derived one, so the file is certified to compute
//! exactly the certified law.

pub mod c;
pub mod hand;
pub mod limits;
pub mod module;
mod precision;
pub mod robot;
pub mod template;
pub mod tokens;

pub use precision::Precision;

use std::sync::Arc;

use symbolica::domains::rational::{Q, Rational};
use symbolica::poly::PolyVariable;

use crate::algebra::{Poly, Ring, add, mul, neg, sub};
use crate::notation::expr::{self, OpCount};
use crate::notation::program::{Function, Inputs, Program, Shape};
use crate::notation::{Fraction, Lowering};

/// The expression layer the generator emits from (re-exported from
/// `crate::notation`, where the certificate shares it).
pub use crate::notation::{Notation, pretty, pretty_expanded};

/// What the generator needs from a certified design, as exact polynomials.
#[derive(Clone, Debug)]
pub struct ExactLaw {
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
    /// The extended variable map, one variable per program variable (ring
    /// variables, named intermediates, inputs; for a robot: the pose fields,
    /// its named bindings, `w`, its parameters).
    vars: Arc<Vec<PolyVariable>>,
    /// For each program variable that is a named intermediate or an input, the
    /// polynomial it stands for where an output reads it (in the extended
    /// ring); `None`: the variable itself.
    meaning: Vec<Option<Poly>>,
    /// For each program variable with a [`Program::definitions`] entry, the
    /// polynomial its definition must expand to.
    defined: Vec<Option<Poly>>,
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

/// Builds the straight-line program of a law: its outputs placed in one
/// graph, the eight functions that return them, and what each must expand to.
pub fn lower(law: &ExactLaw) -> Emitted {
    let mut l = Lowering::new(&law.ring, &law.shifted_energy, law.u.len());
    let placed = place(&mut l, law);
    let functions = functions(&law.ring, law.u.len(), &placed);
    let (meaning, defined) = meanings(&l, law);
    let expected = expected(&l, law, &placed.rows);
    let vars = l.ext.clone();
    let mut program = l.program(functions);
    program.pass_parameters_where_read();
    Emitted { program, vars, meaning, defined, expected }
}

/// The graph nodes of a law's outputs, in the order of its functions.
struct Placed {
    u: Vec<usize>,
    energy_shaping: Vec<usize>,
    pumping_damping: Vec<usize>,
    /// `S(x)·u` with `u_j` as program inputs, and its nodes.
    rows: Vec<Poly>,
    xdot: Vec<usize>,
    partial_energy: usize,
    total_energy: usize,
    lyapunov: usize,
    dissipation: usize,
}

/// Places every output of `law` in the graph of `l`, in the order the file emits them.
fn place(l: &mut Lowering, law: &ExactLaw) -> Placed {
    let place_all = |l: &mut Lowering, fs: &[Fraction]| fs.iter().map(|f| l.place_fraction(f)).collect::<Vec<_>>();
    let u = place_all(l, &law.u);
    let energy_shaping = place_all(l, &law.energy_shaping);
    let pumping_damping = place_all(l, &law.pumping_damping);
    let rows: Vec<Poly> = law
        .s
        .iter()
        .map(|row| {
            row.iter()
                .enumerate()
                .fold(Poly::new(&Q, None, l.ext.clone()), |acc, (j, s)| add(&acc, &mul(&l.lift(s), &l.input(j))))
        })
        .collect();
    let xdot = rows.iter().map(|r| l.place_exact(r)).collect();
    Placed {
        u,
        energy_shaping,
        pumping_damping,
        rows,
        xdot,
        partial_energy: l.place(&law.partial_energy),
        total_energy: l.place(&law.total_energy),
        lyapunov: l.place(&law.lyapunov),
        dissipation: l.place(&law.dissipation),
    }
}

/// The eight functions of a controller file (`m` inputs), on the placed outputs.
fn functions(ring: &Ring, m: usize, p: &Placed) -> Vec<Function> {
    let f = |name, summary, params, shape, outputs| function(ring, name, summary, params, shape, outputs);
    vec![
        f("control", "The control law `u = u_ES + u_EPD` (eq. (u)).", true, Shape::Array(m), p.u.clone()),
        f(
            "energy_shaping",
            "The energy-shaping part `u_ES` of the law.",
            false,
            Shape::Array(m),
            p.energy_shaping.clone(),
        ),
        f(
            "pumping_damping",
            "The energy pumping-and-damping part `u_EPD` of the law.",
            true,
            Shape::Array(m),
            p.pumping_damping.clone(),
        ),
        Function {
            inputs: Inputs::Call("control"),
            ..f("closed_loop", "The closed-loop vector field `ẋ = S(x)·u(x)`.", true, Shape::State, p.xdot.clone())
        },
        f("partial_energy", "The energy `H_ℓ(x_ℓ)` regulated to `β`.", false, Shape::Scalar, vec![p.partial_energy]),
        f("total_energy", "The total energy `H = H_ℓ + H_0`.", false, Shape::Scalar, vec![p.total_energy]),
        f("lyapunov", "The Lyapunov function `V = Hs²/2 + H_0` (eq. (v)).", true, Shape::Scalar, vec![p.lyapunov]),
        f(
            "dissipation",
            "The dissipation `Q`, with `dV/dt = −Q ≤ 0` along the closed loop (eq. (dotv)).",
            true,
            Shape::Scalar,
            vec![p.dissipation],
        ),
    ]
}

/// Whether `u` is a polynomial (every denominator 1): then `closed_loop` is
/// verified end to end (`u` substituted into `S·u`); a rational law row by
/// row as `S(x)·u`, with `control` verified on its own.
fn is_polynomial(law: &ExactLaw) -> bool {
    law.u.iter().all(|(_, d)| d.is_one())
}

/// What each program variable stands for where an output reads it, and what
/// each definition must expand to ([`Emitted`]'s `meaning` and `defined`).
fn meanings(l: &Lowering, law: &ExactLaw) -> (Vec<Option<Poly>>, Vec<Option<Poly>>) {
    let mut meaning = vec![None; l.vars.len()];
    meaning[l.hs_var] = Some(l.hs.clone());
    let defined = meaning.clone();
    if is_polynomial(law) {
        for (j, (uj, _)) in law.u.iter().enumerate() {
            meaning[l.first_input + j] = Some(l.lift(uj));
        }
    }
    (meaning, defined)
}

/// The fractions each function's outputs must equal, in the extended ring
/// (`rows`: `S(x)·u` with `u_j` as inputs).
fn expected(l: &Lowering, law: &ExactLaw, rows: &[Poly]) -> Vec<Vec<Fraction>> {
    let one = Poly::new(&Q, None, l.ext.clone()).one();
    let lift_all = |fs: &[Fraction]| fs.iter().map(|(n, d)| (l.lift(n), l.lift(d))).collect::<Vec<_>>();
    let whole = |p: Poly| (p, one.clone());
    let closed_loop = if is_polynomial(law) {
        law.xdot.iter().map(|p| whole(l.lift(p))).collect()
    } else {
        rows.iter().cloned().map(whole).collect()
    };
    vec![
        lift_all(&law.u),
        lift_all(&law.energy_shaping),
        lift_all(&law.pumping_damping),
        closed_loop,
        vec![whole(l.lift(&law.partial_energy))],
        vec![whole(l.lift(&law.total_energy))],
        vec![whole(l.lift(&law.lyapunov))],
        vec![whole(l.lift(&law.dissipation))],
    ]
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
    Function {
        name,
        doc: vec![summary.to_string()],
        takes_params,
        shape,
        outputs,
        output_names,
        inputs: Inputs::Absent,
    }
}

/// The first terms of a residual, for a report.
fn show(p: &Poly) -> String {
    crate::algebra::display(p, 6)
}

impl Emitted {
    /// Expands every function back to polynomials (named intermediates and
    /// inputs substituted) and compares with the derived polynomials; the
    /// definitions of the named intermediates a function reads are expanded
    /// and compared too.
    pub fn verify(&self) -> Vec<Faithfulness> {
        let value = self.expand();
        self.program
            .functions
            .iter()
            .zip(&self.expected)
            .map(|(f, expected)| {
                let mismatch = self.definition_mismatch(f, &value).or_else(|| {
                    f.outputs.iter().zip(expected).enumerate().find_map(|(k, (&o, (en, ed)))| {
                        let Some((n, d)) = self.fraction(o, &value) else {
                            return Some(format!("output {}: a division below its root, which is not expanded", k + 1));
                        };
                        if !(&n - en).is_zero() {
                            Some(format!("output {}: emitted − derived numerator = {}", k + 1, show(&(&n - en))))
                        } else if !(&d - ed).is_zero() {
                            Some(format!("output {}: emitted − derived denominator = {}", k + 1, show(&(&d - ed))))
                        } else {
                            None
                        }
                    })
                });
                Faithfulness { function: f.name, mismatch }
            })
            .collect()
    }

    /// Every node the checks read (the outputs, a division's operands, the
    /// definitions' roots) as a polynomial, the variables read as their
    /// meaning; `None` for a division and for what reads one (a division only
    /// ends an output). Any other node's polynomial is dropped after its last
    /// reader: at order 400 the intermediates of `Q` and `V` have `O(n²)`
    /// terms, tens of megabytes each.
    fn expand(&self) -> Vec<Option<Poly>> {
        let g = &self.program.graph;
        let mut keep = vec![false; g.len()];
        for f in &self.program.functions {
            for &o in &f.outputs {
                keep[o] = true;
                if let expr::Node::Div(n, d) = g.node(o) {
                    keep[n] = true;
                    keep[d] = true;
                }
            }
        }
        for d in &self.program.definitions {
            keep[d.root] = true;
        }
        let mut last_reader = vec![0usize; g.len()];
        for id in 0..g.len() {
            for c in g.children(id) {
                last_reader[c] = last_reader[c].max(id);
            }
        }
        let zero = Poly::new(&Q, None, self.vars.clone());
        let mut value: Vec<Option<Poly>> = Vec::with_capacity(g.len());
        for id in 0..g.len() {
            let get = |k: usize| value[k].as_ref();
            let both = |a: usize, b: usize, op: fn(&Poly, &Poly) -> Poly| Some(op(get(a)?, get(b)?));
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
                expr::Node::Add(a, b) => both(a, b, add),
                expr::Node::Sub(a, b) => both(a, b, sub),
                expr::Node::Mul(a, b) => both(a, b, mul),
                expr::Node::Neg(a) => get(a).map(neg),
                expr::Node::Div(..) => None,
            };
            value.push(p);
            for c in g.children(id) {
                if last_reader[c] == id && !keep[c] {
                    value[c] = None;
                }
            }
        }
        value
    }

    /// Output `o` as numerator and denominator (1 unless it is a division);
    /// `None` when a division is anywhere but at its root.
    fn fraction(&self, o: usize, value: &[Option<Poly>]) -> Option<(Poly, Poly)> {
        match self.program.graph.node(o) {
            expr::Node::Div(n, d) => Some((value[n].clone()?, value[d].clone()?)),
            _ => Some((value[o].clone()?, Poly::new(&Q, None, self.vars.clone()).one())),
        }
    }

    /// The first definition `f` reads whose expansion is not what it names.
    fn definition_mismatch(&self, f: &Function, value: &[Option<Poly>]) -> Option<String> {
        let roots = self.program.roots(f);
        self.program.definitions.iter().filter(|d| roots.contains(&d.root)).find_map(|d| {
            let expected = self.defined[d.var].as_ref()?;
            let Some(got) = value[d.root].as_ref() else {
                return Some(format!(
                    "definition of {}: a division, which is not expanded",
                    self.program.vars[d.var].math
                ));
            };
            let difference = got - expected;
            (!difference.is_zero()).then(|| {
                format!("definition of {}: emitted − derived = {}", self.program.vars[d.var].math, show(&difference))
            })
        })
    }

    /// Operation counts per function.
    pub fn counts(&self) -> Vec<(&'static str, OpCount)> {
        self.program.functions.iter().map(|f| (f.name, self.program.count(f))).collect()
    }
}
