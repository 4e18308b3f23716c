//! Polynomial → straight-line code: a greedy multivariate Horner scheme.
//!
//! At each step the largest common monomial and (when it pays) the common
//! rational content are factored out, then the variable occurring in the most
//! terms is pulled out, `p = v·q + r`, and both parts are factored again. For
//! the chained-form law this turns the expanded `u2` into
//! `x3·(x1 + x4·(x3 + x5) + …) − γ·x2·Hs`: `O(n)` operations.

use rustc_hash::FxHashMap as HashMap;

use num_integer::Integer;
use num_traits::{One, Signed as _, Zero};

use super::expr::{Graph, Id, Rat};

/// One term `coef · Π x_v^{exps[v]}` of a polynomial.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Term {
    /// The exact coefficient (nonzero, any size).
    pub coef: Rat,
    /// Exponent of each program variable.
    pub exps: Vec<u16>,
}

impl Term {
    /// A term with a small coefficient `num/den` (tests and the hand law).
    pub fn small(num: i64, den: i64, exps: Vec<u16>) -> Term {
        Term { coef: Rat::new(num.into(), den.into()), exps }
    }
}

/// A node together with a pending sign: the value is `−node` when `negative`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signed {
    /// The node.
    pub id: Id,
    /// Whether the value is the negation of the node.
    pub negative: bool,
}

impl Signed {
    /// Materialises the sign as a negation node where needed.
    pub fn resolve(self, g: &mut Graph) -> Id {
        if self.negative { g.neg(self.id) } else { self.id }
    }
}

/// Factors `terms` (their sum) into `g`.
pub fn build(g: &mut Graph, terms: &[Term]) -> Signed {
    build_owned(g, terms.to_vec())
}

/// [`build`] of terms it owns: each level hands its parts down and keeps
/// only what it still needs (the part without the pulled-out variable), so
/// the live terms stay `O(T)` however deep the scheme goes (a level per
/// power of one variable: `O(T·degree)` before).
fn build_owned(g: &mut Graph, terms: Vec<Term>) -> Signed {
    match terms.as_slice() {
        [] => Signed { id: g.constant(Rat::zero()), negative: false },
        [t] => monomial(g, t),
        _ => build_sum(g, terms),
    }
}

fn build_sum(g: &mut Graph, mut terms: Vec<Term>) -> Signed {
    crate::work_counters::add_horner_terms(terms.len());
    let nvars = terms[0].exps.len();
    // 1. The largest monomial dividing every term.
    let common: Vec<u16> = (0..nvars).map(|v| terms.iter().map(|t| t.exps[v]).min().unwrap_or(0)).collect();
    if common.iter().any(|&e| e > 0) {
        for t in &mut terms {
            for (e, c) in t.exps.iter_mut().zip(&common) {
                *e -= c;
            }
        }
        let factor = power_product(g, &common).expect("nonzero common monomial");
        let inner = build_owned(g, terms);
        return Signed { id: g.mul(factor, inner.id), negative: inner.negative };
    }
    // 2. A common sign, and the rational content when it saves multiplications.
    if terms.iter().all(|t| t.coef.is_negative()) {
        for t in &mut terms {
            t.coef = -&t.coef;
        }
        let inner = build_owned(g, terms);
        return Signed { id: inner.id, negative: !inner.negative };
    }
    let content = content(&terms);
    // Searched once: both the content test and 2b read it.
    let shared = shared_coefficient(&terms);
    if !content.is_one() {
        let scaled: Vec<Term> = terms.iter().map(|t| Term { coef: &t.coef / &content, exps: t.exps.clone() }).collect();
        let non_unit = |ts: &[Term]| ts.iter().filter(|t| !unit(&t.coef)).count();
        let grouped = shared.as_ref().map_or(usize::MAX, |(_, _, rest)| 1 + non_unit(rest));
        if non_unit(&scaled) + 1 < non_unit(&terms) && non_unit(&scaled) < grouped {
            drop((terms, shared));
            let c = g.constant(content);
            let inner = build_owned(g, scaled);
            return Signed { id: g.mul(c, inner.id), negative: inner.negative };
        }
    }
    // 2b. Terms sharing one non-unit coefficient: c·(a + b + …) + rest.
    if let Some((c, group, rest)) = shared {
        drop(terms);
        let k = g.constant(c);
        let inner = build_owned(g, group);
        let head = Signed { id: g.mul(k, inner.id), negative: inner.negative };
        if rest.is_empty() {
            return head;
        }
        let tail = build_owned(g, rest);
        return add_signed(g, head, tail);
    }
    // 3. Pull out the variable that occurs in the most terms.
    let (best, count) = (0..nvars)
        .map(|v| (v, terms.iter().filter(|t| t.exps[v] > 0).count()))
        .fold((0, 0), |acc, cur| if cur.1 > acc.1 { cur } else { acc });
    if count <= 1 {
        return plain_sum(g, &terms);
    }
    let (mut with, without): (Vec<Term>, Vec<Term>) = terms.into_iter().partition(|t| t.exps[best] > 0);
    for t in &mut with {
        t.exps[best] -= 1;
    }
    let v = g.var(best);
    let inner = build_owned(g, with);
    let head = Signed { id: g.mul(v, inner.id), negative: inner.negative };
    if without.is_empty() {
        return head;
    }
    let tail = build_owned(g, without);
    add_signed(g, head, tail)
}

/// The rational content `gcd(numerators) / lcm(denominators)` of `terms`.
/// The gcd stops at 1 and the lcm skips denominators 1: num-bigint's binary
/// gcd of 1 and an `N`-bit number takes `O(N²)` (a shift and a subtraction
/// per bit), which made high powers of one variable (its Horner scheme takes
/// a level per power) cost seconds.
fn content(terms: &[Term]) -> Rat {
    let mut num_gcd = num_bigint::BigInt::zero();
    for t in terms {
        num_gcd = num_gcd.gcd(t.coef.numer());
        if num_gcd.is_one() {
            break;
        }
    }
    let mut den_lcm = num_bigint::BigInt::one();
    for t in terms.iter().filter(|t| !t.coef.denom().is_one()) {
        if !den_lcm.is_multiple_of(t.coef.denom()) {
            den_lcm = den_lcm.lcm(t.coef.denom());
        }
    }
    Rat::new(num_gcd, den_lcm)
}

/// `|a| = |b|`, without allocating (the coefficients are reduced fractions).
fn same_magnitude(a: &Rat, b: &Rat) -> bool {
    a.denom() == b.denom() && a.numer().magnitude() == b.numer().magnitude()
}

/// `|c| = 1`, without allocating.
fn unit(c: &Rat) -> bool {
    c.denom().is_one() && c.numer().magnitude().is_one()
}

/// The most frequent coefficient magnitude other than 1, when at least two
/// terms share it (the first such magnitude in term order among the most
/// frequent): those terms divided by it, and the others. Counted in one pass
/// with a hash map, so the cost is linear in the number of terms (and
/// counted in [`crate::work_counters`]'s Horner terms).
fn shared_coefficient(terms: &[Term]) -> Option<(Rat, Vec<Term>, Vec<Term>)> {
    fn key(t: &Term) -> (&num_bigint::BigUint, &num_bigint::BigInt) {
        (t.coef.numer().magnitude(), t.coef.denom())
    }
    let mut counts: HashMap<_, usize> = HashMap::default();
    for t in terms.iter().filter(|t| !unit(&t.coef)) {
        *counts.entry(key(t)).or_default() += 1;
    }
    // One look-up per term and pass: the work of the search (a search that
    // compared every pair of terms would count `T²` here).
    crate::work_counters::add_horner_terms(2 * counts.values().sum::<usize>());
    let mut best: Option<(&Term, usize)> = None;
    for t in terms.iter().filter(|t| !unit(&t.coef)) {
        let k = counts[&key(t)];
        if k >= 2 && best.is_none_or(|(_, b)| k > b) {
            best = Some((t, k));
        }
    }
    let (first, k) = best?;
    if k == terms.len() {
        return None;
    }
    let c = first.coef.abs();
    let (group, rest): (Vec<Term>, Vec<Term>) = terms.iter().cloned().partition(|t| same_magnitude(&t.coef, &c));
    let group = group.into_iter().map(|t| Term { coef: t.coef.signum(), ..t }).collect();
    Some((c, group, rest))
}

/// `a + b` for signed operands, as one `+` or `−` node.
pub fn add_signed(g: &mut Graph, a: Signed, b: Signed) -> Signed {
    match (a.negative, b.negative) {
        (false, false) => Signed { id: g.add(a.id, b.id), negative: false },
        (false, true) => Signed { id: g.sub(a.id, b.id), negative: false },
        (true, false) => Signed { id: g.sub(b.id, a.id), negative: false },
        (true, true) => Signed { id: g.add(a.id, b.id), negative: true },
    }
}

/// A sum with no shared variable: the positive terms summed pairwise, the
/// negative ones summed pairwise, then one subtraction.
///
/// Pairwise (a balanced tree, `(a + b) + (c + d)`) rather than left to right:
/// the same `k − 1` additions, but a dependency chain of `⌈log₂ k⌉` of them
/// instead of `k − 1`. For `Hs = ½·(x1² + x2² + x4² + … + xn²) − β` that chain
/// was the critical path of `control` (each addition waits for the previous
/// one, about four cycles), so the order-96 law took as long as its `n` serial
/// additions; the rounding differs from the left-to-right sum by a few ulps.
fn plain_sum(g: &mut Graph, terms: &[Term]) -> Signed {
    let (negative, positive): (Vec<Signed>, Vec<Signed>) =
        terms.iter().map(|t| monomial(g, t)).partition(|s| s.negative);
    let magnitudes = |v: &[Signed]| v.iter().map(|s| s.id).collect::<Vec<Id>>();
    match (pairwise(g, &magnitudes(&positive)), pairwise(g, &magnitudes(&negative))) {
        (Some(p), Some(n)) => Signed { id: g.sub(p, n), negative: false },
        (Some(p), None) => Signed { id: p, negative: false },
        (None, Some(n)) => Signed { id: n, negative: true },
        (None, None) => Signed { id: g.constant(Rat::zero()), negative: false },
    }
}

/// `ids[0] + ids[1] + …` as a balanced tree (the left half one longer when
/// the count is odd), or `None` for no terms.
fn pairwise(g: &mut Graph, ids: &[Id]) -> Option<Id> {
    match ids {
        [] => None,
        [one] => Some(*one),
        _ => {
            let (left, right) = ids.split_at(ids.len().div_ceil(2));
            let (l, r) = (pairwise(g, left)?, pairwise(g, right)?);
            Some(g.add(l, r))
        }
    }
}

/// `c · Π x_v^{e_v}` for one term.
pub fn monomial(g: &mut Graph, t: &Term) -> Signed {
    let magnitude = t.coef.abs();
    let product = power_product(g, &t.exps);
    let id = match (product, unit(&magnitude)) {
        (Some(p), true) => p,
        (Some(p), false) => {
            let c = g.constant(magnitude);
            g.mul(c, p)
        }
        (None, _) => g.constant(magnitude),
    };
    Signed { id, negative: t.coef.is_negative() }
}

/// `Π x_v^{e_v}`, powers by repeated squaring, factors in variable order.
fn power_product(g: &mut Graph, exps: &[u16]) -> Option<Id> {
    let mut acc: Option<Id> = None;
    for (v, &e) in exps.iter().enumerate() {
        if e == 0 {
            continue;
        }
        let base = g.var(v);
        let p = power(g, base, e);
        acc = Some(match acc {
            None => p,
            Some(a) => g.mul(a, p),
        });
    }
    acc
}

fn power(g: &mut Graph, base: Id, e: u16) -> Id {
    match e {
        1 => base,
        _ if e.is_multiple_of(2) => {
            let half = power(g, base, e / 2);
            g.mul(half, half)
        }
        _ => {
            let rest = power(g, base, e - 1);
            g.mul(rest, base)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::notation::expr::Node;

    fn term(num: i64, den: i64, exps: &[u16]) -> Term {
        Term::small(num, den, exps.to_vec())
    }

    #[test]
    fn shared_variable_is_factored_out() {
        // x0·x1 + x0·x2 = x0·(x1 + x2): one multiplication, one addition.
        let mut g = Graph::new();
        let s = build(&mut g, &[term(1, 1, &[1, 1, 0]), term(1, 1, &[1, 0, 1])]);
        let id = s.resolve(&mut g);
        assert_eq!(g.count(&[id]).mul, 1);
        assert_eq!(g.count(&[id]).add, 1);
    }

    #[test]
    fn half_sum_of_squares_factors_its_content() {
        // ½x0² + ½x1² + ½x2² − x3 = ½·(x0² + x1² + x2² − 2·x3)
        let mut g = Graph::new();
        let terms = [
            term(1, 2, &[2, 0, 0, 0]),
            term(1, 2, &[0, 2, 0, 0]),
            term(1, 2, &[0, 0, 2, 0]),
            term(-1, 1, &[0, 0, 0, 1]),
        ];
        let id = build(&mut g, &terms).resolve(&mut g);
        let c = g.count(&[id]);
        assert_eq!(c.mul, 3 + 1, "three squares and the ½ of ½·(x0² + x1² + x2²) − x3");
        assert_eq!(c.add, 3);
    }

    fn depth(g: &Graph, id: Id) -> usize {
        g.children(id).iter().map(|&c| 1 + depth(g, c)).max().unwrap_or(0)
    }

    #[test]
    fn a_sum_without_shared_variables_is_a_balanced_tree() {
        // x0² + … + x15²: 15 additions, 16 multiplications, depth 1 + 4 (not 1 + 15).
        let mut g = Graph::new();
        let squares: Vec<Term> = (0..16)
            .map(|v| {
                let mut exps = vec![0; 16];
                exps[v] = 2;
                term(1, 1, &exps)
            })
            .collect();
        let s = build(&mut g, &squares);
        assert!(!s.negative);
        assert_eq!(depth(&g, s.id), 5);
        let c = g.count(&[s.id]);
        assert_eq!((c.mul, c.add), (16, 15));
        // With subtractions: (x0 + x1 + x2) − (x3 + x4), one subtraction.
        let mut g = Graph::new();
        let mixed: Vec<Term> = (0..5)
            .map(|v| {
                let mut exps = vec![0; 5];
                exps[v] = 1;
                term(if v < 3 { 1 } else { -1 }, 1, &exps)
            })
            .collect();
        let s = build(&mut g, &mixed);
        assert!(!s.negative);
        let Node::Sub(p, n) = g.node(s.id) else { panic!("one subtraction at the root") };
        assert_eq!((depth(&g, p), depth(&g, n)), (2, 1));
        assert_eq!(g.count(&[s.id]).add, 4);
    }

    #[test]
    fn all_negative_sum_is_one_negation() {
        let mut g = Graph::new();
        let s = build(&mut g, &[term(-1, 1, &[1, 0]), term(-1, 1, &[0, 1])]);
        assert!(s.negative);
        assert_eq!(g.count(&[s.id]).add, 1);
    }

    #[test]
    fn powers_are_squared() {
        let mut g = Graph::new();
        let s = build(&mut g, &[term(1, 1, &[4])]);
        assert_eq!(g.count(&[s.id]).mul, 2);
    }
}
