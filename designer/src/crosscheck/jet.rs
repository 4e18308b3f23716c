//! Values with their first and second derivatives (sparse jets), computed by
//! evaluating a [`Formula`] in the jet algebra: the gradients and Hessians the
//! cross-check needs, without symbolic differentiation and without the
//! prover's polynomials.

use std::collections::BTreeMap;

use num_traits::{One, Zero};

use super::exact::Q;
use crate::formula::{Algebra, Formula};

/// `f(p)`, `∇f(p)` and (when asked for) `∇²f(p)`, sparse: only the entries
/// that are not known to be zero are stored.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Jet {
    /// The value.
    pub value: Q,
    /// `∂f/∂x_i` by variable `i`.
    pub gradient: BTreeMap<usize, Q>,
    /// `∂²f/∂x_i∂x_j` by `(i, j)` with `i ≤ j`.
    pub hessian: BTreeMap<(usize, usize), Q>,
}

impl Jet {
    /// `∂f/∂x_i`.
    pub fn d(&self, i: usize) -> Q {
        self.gradient.get(&i).cloned().unwrap_or_else(Q::zero)
    }

    /// `∂²f/∂x_i∂x_j`.
    pub fn dd(&self, i: usize, j: usize) -> Q {
        self.hessian.get(&(i.min(j), i.max(j))).cloned().unwrap_or_else(Q::zero)
    }
}

/// The jet algebra at a point: variables `differentiate` get unit gradients.
pub struct JetAlgebra<'a> {
    /// The point (one value per variable of the formulas).
    pub point: &'a [Q],
    /// Which variables derivatives are taken with respect to.
    pub differentiate: &'a [bool],
    /// Whether second derivatives are kept.
    pub second: bool,
}

impl JetAlgebra<'_> {
    /// The jet of `f` at the point.
    pub fn jet(&self, f: &Formula) -> Jet {
        f.evaluate(self)
    }
}

fn add_into<K: Ord + Clone>(into: &mut BTreeMap<K, Q>, from: &BTreeMap<K, Q>, scale: Option<&Q>) {
    for (k, v) in from {
        let v = match scale {
            Some(s) => s * v,
            None => v.clone(),
        };
        if v.is_zero() {
            continue;
        }
        let slot = into.entry(k.clone()).or_insert_with(Q::zero);
        *slot += v;
        if slot.is_zero() {
            into.remove(k);
        }
    }
}

fn negated<K: Ord + Copy>(m: &BTreeMap<K, Q>) -> BTreeMap<K, Q> {
    m.iter().map(|(k, v)| (*k, -v)).collect()
}

impl Algebra for JetAlgebra<'_> {
    type Value = Jet;

    fn constant(&self, c: &Q) -> Jet {
        Jet { value: c.clone(), ..Jet::default() }
    }

    fn var(&self, index: usize) -> Jet {
        let mut jet = Jet { value: self.point[index].clone(), ..Jet::default() };
        if self.differentiate.get(index).copied().unwrap_or(false) {
            jet.gradient.insert(index, Q::one());
        }
        jet
    }

    fn add(&self, a: &Jet, b: &Jet) -> Jet {
        let mut out = a.clone();
        out.value += &b.value;
        add_into(&mut out.gradient, &b.gradient, None);
        add_into(&mut out.hessian, &b.hessian, None);
        out
    }

    fn sub(&self, a: &Jet, b: &Jet) -> Jet {
        self.add(a, &self.neg(b))
    }

    fn neg(&self, a: &Jet) -> Jet {
        Jet { value: -&a.value, gradient: negated(&a.gradient), hessian: negated(&a.hessian) }
    }

    fn mul(&self, a: &Jet, b: &Jet) -> Jet {
        let mut out = Jet { value: &a.value * &b.value, ..Jet::default() };
        add_into(&mut out.gradient, &b.gradient, Some(&a.value));
        add_into(&mut out.gradient, &a.gradient, Some(&b.value));
        if self.second {
            add_into(&mut out.hessian, &b.hessian, Some(&a.value));
            add_into(&mut out.hessian, &a.hessian, Some(&b.value));
            // a_i b_j + a_j b_i for i ≤ j.
            let mut cross = BTreeMap::new();
            for (&i, ai) in &a.gradient {
                for (&j, bj) in &b.gradient {
                    let key = (i.min(j), i.max(j));
                    let v = ai * bj;
                    let v = if i == j { &v + &v } else { v };
                    *cross.entry(key).or_insert_with(Q::zero) += v;
                }
            }
            add_into(&mut out.hessian, &cross, None);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Q {
        Q::from_integer(n.into())
    }

    #[test]
    fn derivatives_of_a_polynomial() {
        // f = x0²·x1 + 3·x1 at (2, 5): f = 35, ∇f = (2·x0·x1, x0² + 3) = (20, 7), ∇²f = [[2x1, 2x0], [2x0, 0]] = [[10, 4], [4, 0]].
        let f = crate::formula::parse("x0^2*x1 + 3*x1", &["x0", "x1"]).expect("parses");
        let point = [q(2), q(5)];
        let jets = JetAlgebra { point: &point, differentiate: &[true, true], second: true };
        let j = jets.jet(&f);
        assert_eq!(j.value, q(35));
        assert_eq!((j.d(0), j.d(1)), (q(20), q(7)));
        assert_eq!((j.dd(0, 0), j.dd(0, 1), j.dd(1, 0), j.dd(1, 1)), (q(10), q(4), q(4), q(0)));
    }
}
