//! The expression graph in the paper's notation, for doc comments and reports:
//! `x3·(x1 + x3·x4) − γ·x2·Hs`.

use super::expr::{Id, Node, Prec, Rat};
use super::program::Program;

/// Renders node `id` of `program` in math notation (named intermediates by name).
pub fn render(program: &Program, id: Id) -> String {
    expr(program, id, true).0
}

/// Renders node `id` without replacing it by its own name when it is a
/// definition's root (for printing the definition itself).
pub fn render_definition(program: &Program, id: Id) -> String {
    expr(program, id, false).0
}

fn coef(c: &Rat) -> String {
    if *c == Rat::new(1.into(), 2.into()) { "½".into() } else { c.to_string() }
}

fn expr(p: &Program, id: Id, name_definitions: bool) -> (String, Prec) {
    if name_definitions && let Some(d) = p.definitions.iter().find(|d| d.root == id) {
        return (p.vars[d.var].math.clone(), Prec::Atom);
    }
    let g = &p.graph;
    match g.node(id) {
        Node::Var(v) => (p.vars[v].math.clone(), Prec::Atom),
        Node::Const(c) => (coef(g.value(c)), Prec::Atom),
        Node::Add(a, b) => (format!("{} + {}", op(p, a, Prec::Sum, false), op(p, b, Prec::Sum, false)), Prec::Sum),
        Node::Sub(a, b) => (format!("{} − {}", op(p, a, Prec::Sum, false), op(p, b, Prec::Sum, true)), Prec::Sum),
        Node::Mul(..) if let Some((v, e)) = power_of(p, id) => (crate::algebra::power(&p.vars[v].math, e), Prec::Atom),
        Node::Mul(a, b) => {
            (format!("{}·{}", op(p, a, Prec::Product, false), op(p, b, Prec::Product, false)), Prec::Product)
        }
        Node::Div(a, b) => {
            (format!("{}/{}", op(p, a, Prec::Product, false), op(p, b, Prec::Product, true)), Prec::Product)
        }
        Node::Neg(a) if matches!(g.node(a), Node::Mul(..)) => (format!("−{}", expr(p, a, true).0), Prec::Product),
        Node::Neg(a) => (format!("−{}", op(p, a, Prec::Unary, false)), Prec::Unary),
    }
}

/// `Some((v, e))` when node `id` is the product `x_v^e` (the emitted code's
/// powers by repeated squaring, `t = x·x; t·t`): shown as `x⁴`, not `x²·x²`.
fn power_of(p: &Program, id: Id) -> Option<(usize, u32)> {
    if p.definitions.iter().any(|d| d.root == id) {
        return None;
    }
    match p.graph.node(id) {
        Node::Var(v) => Some((v, 1)),
        Node::Mul(a, b) => match (power_of(p, a)?, power_of(p, b)?) {
            ((v, e), (w, f)) if v == w => Some((v, e + f)),
            _ => None,
        },
        _ => None,
    }
}

fn op(p: &Program, id: Id, min: Prec, right: bool) -> String {
    let (s, prec) = expr(p, id, true);
    if prec < min || (right && prec == min && min != Prec::Unary) { format!("({s})") } else { s }
}
