//! Symbolic differentiation: one forward pass that gives every node of the
//! original its derivative, built in the same arena so that `d(a·b) = da·b +
//! a·db` refers to `a` and `b` without copying them.

use num_rational::BigRational;

use super::arena::Builder;
use super::{Formula, Id, Node};

/// `∂f/∂var`.
pub(super) fn derivative(f: &Formula, var: usize) -> Formula {
    let mut b = Builder::from_nodes(f.nodes.clone());
    let zero = b.number(BigRational::from_integer(0.into()));
    let one = b.number(BigRational::from_integer(1.into()));
    let mut d: Vec<Id> = Vec::with_capacity(f.nodes.len());
    for node in &f.nodes {
        let di = match *node {
            Node::Number(_) => zero,
            Node::Var(i) => {
                if i == var {
                    one
                } else {
                    zero
                }
            }
            Node::Add(x, y) => b.add(d[x], d[y]),
            Node::Sub(x, y) => b.sub(d[x], d[y]),
            Node::Neg(x) => b.neg(d[x]),
            Node::Mul(x, y) => {
                let left = b.mul(d[x], y);
                let right = b.mul(x, d[y]);
                b.add(left, right)
            }
            Node::Pow(x, _) if b.is_zero(d[x]) => zero,
            Node::Pow(x, k) => {
                // k·x^(k−1)·dx, with k ≥ 2 in a built formula.
                let k_const = b.number(BigRational::from_integer(k.into()));
                let lower = b.pow(x, k - 1);
                let scaled = b.mul(k_const, lower);
                b.mul(scaled, d[x])
            }
        };
        d.push(di);
    }
    let root = d[f.root()];
    b.finish(root)
}
