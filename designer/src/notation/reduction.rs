//! The reduction of a polynomial modulo `hs − Hs(x)`, remembered.
//!
//! Writing a polynomial in terms of the named intermediate `Hs` is an exact
//! multivariate division by `Hs(x) − hs` ([`crate::notation`]). Its remainder
//! is the unique normal form modulo that one polynomial (a single polynomial
//! is a Gröbner basis of the ideal it generates), so it depends only on the
//! terms of `p` and of `Hs`. One design divides the same large polynomial
//! several times — `Q` (`O(n²)` terms at order `n`) for the claim checked by
//! the certificate, for the derived formulas and for the emitted code — and
//! each division of `Q` costs as much as the rest of code generation. The
//! remainders of large polynomials are therefore kept, per thread (each
//! design runs on its own symbolic thread, see [`crate::symbolic_thread`]), and a
//! repeated division returns the remembered remainder rebuilt over the
//! caller's variables: the same polynomial, so the same emitted text.

use std::cell::RefCell;
use std::sync::Arc;

use symbolica::domains::rational::{Q, Rational};
use symbolica::poly::PolyVariable;

use crate::algebra::Poly;

/// Polynomials with fewer terms are divided again: cheap, and not worth keeping.
const REMEMBER_FROM: usize = 256;

/// At most this many remainders are kept (the oldest is dropped first).
const CAPACITY: usize = 8;

struct Remembered {
    /// `p` over the design's ring.
    p: Poly,
    /// `Hs` over the design's ring.
    hs: Poly,
    /// The remainder's terms: the ring's exponents, then the one of `hs`.
    terms: Vec<(Rational, Vec<u16>)>,
}

thread_local! {
    static REMEMBERED: RefCell<Vec<Remembered>> = const { RefCell::new(Vec::new()) };
}

/// The remainder of `lift()` (that is `p` over `ext`, the ring's variables,
/// then `hs`, then any others) divided by `relation = Hs(x) − hs` (over
/// `ext`), with `hs` the variable `hs_var = p.nvars()`; `lift` is called
/// only when the remainder is not remembered.
pub(super) fn remainder(
    p: &Poly,
    hs: &Poly,
    lift: impl FnOnce() -> Poly,
    relation: &Poly,
    ext: &Arc<Vec<PolyVariable>>,
    hs_var: usize,
) -> Poly {
    if p.nterms() < REMEMBER_FROM || hs_var != p.nvars() {
        crate::work_counters::add_reduced_terms(p.nterms());
        return divide(&lift(), relation);
    }
    let known =
        REMEMBERED.with(|r| r.borrow().iter().find(|k| k.p == *p && k.hs == *hs).map(|k| rebuild(&k.terms, ext)));
    if let Some(reduced) = known {
        return reduced;
    }
    crate::work_counters::add_reduced_terms(p.nterms());
    let reduced = divide(&lift(), relation);
    let width = hs_var + 1;
    let terms: Vec<(Rational, Vec<u16>)> =
        reduced.into_iter().map(|t| (t.coefficient.clone(), t.exponents.to_vec())).collect();
    // Only a remainder over the ring and `hs` alone is kept (always so: `p`
    // and `Hs` have no other variables).
    if terms.iter().all(|(_, e)| e[width..].iter().all(|&x| x == 0)) {
        let terms = terms.into_iter().map(|(c, mut e)| {
            e.truncate(width);
            (c, e)
        });
        REMEMBERED.with(|r| {
            let mut r = r.borrow_mut();
            if r.len() == CAPACITY {
                r.remove(0);
            }
            r.push(Remembered { p: p.clone(), hs: hs.clone(), terms: terms.collect() });
        });
    }
    reduced
}

/// The remainder of `p` divided by `relation` (the normal form modulo the
/// one polynomial `relation`, for the monomial order of [`Poly`]).
///
/// When the leading monomial of `relation` is a pure power `x_v^d` and no
/// other term of it holds `x_v` (every chained form: `Hs − hs` leads with
/// `x1²/2`), the remainder is a substitution, not a division: with
/// `relation = c·x_v^d + rest` and `x_v^d ≡ r = −rest/c`, grouping
/// `p = Σ_q P_q(x)·x_v^(d·q)` with every `P_q` of degree `< d` in `x_v` gives
/// `Σ_q P_q·r^q`, which has no term divisible by `x_v^d` and differs from
/// `p` by a multiple of `relation` — so it is the remainder, the same
/// polynomial the division returns (the normal form is unique). It costs
/// products of `P_q` by powers of `r` (`O(n²)` terms for the `Q` of order
/// `n`) where the heap division did one reduction step per term of the
/// quotient, each of `|relation|` terms (`O(n³)`). Any other `relation` is
/// divided.
pub(super) fn divide(p: &Poly, relation: &Poly) -> Poly {
    match substitution(relation) {
        Some(sub) => sub.apply(p),
        None => p.quot_rem(relation, false).1,
    }
}

/// `x_v^d ≡ r` for a `relation` whose leading monomial is `x_v^d` and whose
/// other terms have no `x_v`.
struct Substitution {
    v: usize,
    d: u16,
    r: Poly,
}

fn substitution(relation: &Poly) -> Option<Substitution> {
    let lead = relation.into_iter().last()?;
    let mut powers = lead.exponents.iter().enumerate().filter(|(_, e)| **e > 0);
    let (v, &d) = powers.next()?;
    if powers.next().is_some() {
        return None;
    }
    let mut rest = Poly::new(&Q, Some(relation.nterms()), relation.variables().clone());
    for t in relation.into_iter().filter(|t| t.exponents != lead.exponents) {
        if t.exponents[v] > 0 {
            return None;
        }
        rest.append_monomial(t.coefficient.clone(), t.exponents);
    }
    let minus_inverse = -lead.coefficient.inv();
    Some(Substitution { v, d, r: crate::algebra::scale(&rest, &minus_inverse) })
}

impl Substitution {
    /// `Σ_q P_q·r^q` for `p = Σ_q P_q·x_v^(d·q)`.
    ///
    /// The products are formed over sparse monomials (the few variables a
    /// term holds), not over the ring's dense exponent vectors: at order `n`
    /// a term of `Q` holds four of `n + 5` variables, and the `O(n²)`
    /// products of `P_q` by `r^q` on dense vectors were most of the cost.
    fn apply(&self, p: &Poly) -> Poly {
        let mut parts: Vec<Sparse> = Vec::new();
        for t in p.into_iter() {
            let k = t.exponents[self.v];
            let q = usize::from(k / self.d);
            if parts.len() <= q {
                parts.resize_with(q + 1, Sparse::default);
            }
            let mut m = sparse_monomial(t.exponents);
            set_exponent(&mut m, self.v, k % self.d);
            parts[q].add_term(m, t.coefficient.clone());
        }
        let r = Sparse::of(&self.r);
        let mut out = Sparse::default();
        let mut power = Sparse::one();
        for (q, part) in parts.iter().enumerate() {
            if q > 0 {
                power = power.mul(&r);
            }
            if !part.terms.is_empty() {
                out.add_product(part, &power);
            }
        }
        out.to_poly(p)
    }
}

/// A monomial as its nonzero exponents, `(variable, exponent)` by variable.
type Monomial = Vec<(u16, u16)>;

fn sparse_monomial(exponents: &[u16]) -> Monomial {
    exponents.iter().enumerate().filter(|(_, e)| **e > 0).map(|(v, &e)| (v as u16, e)).collect()
}

fn set_exponent(m: &mut Monomial, v: usize, e: u16) {
    let v = v as u16;
    match m.binary_search_by_key(&v, |(w, _)| *w) {
        Ok(i) if e == 0 => {
            m.remove(i);
        }
        Ok(i) => m[i].1 = e,
        Err(i) if e > 0 => m.insert(i, (v, e)),
        Err(_) => {}
    }
}

/// `a·b` of two sparse monomials (a merge of the sorted variable lists).
fn product(a: &Monomial, b: &Monomial) -> Monomial {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].0.cmp(&b[j].0) {
            std::cmp::Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            std::cmp::Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            std::cmp::Ordering::Equal => {
                let e = a[i].1.checked_add(b[j].1).expect("exponents of a remainder stay below the ring's limit");
                out.push((a[i].0, e));
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    out
}

/// A polynomial as a map from sparse monomials to coefficients.
#[derive(Default)]
struct Sparse {
    terms: rustc_hash::FxHashMap<Monomial, Rational>,
}

impl Sparse {
    fn one() -> Sparse {
        let mut s = Sparse::default();
        s.terms.insert(Vec::new(), Rational::one());
        s
    }

    fn of(p: &Poly) -> Sparse {
        let mut s = Sparse::default();
        for t in p.into_iter() {
            s.add_term(sparse_monomial(t.exponents), t.coefficient.clone());
        }
        s
    }

    fn add_term(&mut self, m: Monomial, c: Rational) {
        match self.terms.entry(m) {
            std::collections::hash_map::Entry::Occupied(mut e) => {
                let sum = e.get() + &c;
                if sum.is_zero() {
                    e.remove();
                } else {
                    *e.get_mut() = sum;
                }
            }
            std::collections::hash_map::Entry::Vacant(e) => {
                if !c.is_zero() {
                    e.insert(c);
                }
            }
        }
    }

    /// `self += a·b` (counted as `|a|·|b|` algebra terms, as `algebra::mul` counts).
    fn add_product(&mut self, a: &Sparse, b: &Sparse) {
        crate::work_counters::add_algebra_terms(a.terms.len() * b.terms.len());
        for (ma, ca) in &a.terms {
            for (mb, cb) in &b.terms {
                self.add_term(product(ma, mb), ca * cb);
            }
        }
    }

    fn mul(&self, other: &Sparse) -> Sparse {
        let mut out = Sparse::default();
        out.add_product(self, other);
        out
    }

    /// Back over the variables of `like`, terms appended in increasing order.
    fn to_poly(&self, like: &Poly) -> Poly {
        let width = like.nvars();
        let mut dense: Vec<(Vec<u16>, &Rational)> = self
            .terms
            .iter()
            .map(|(m, c)| {
                let mut e = vec![0u16; width];
                for &(v, x) in m {
                    e[usize::from(v)] = x;
                }
                (e, c)
            })
            .collect();
        dense.sort_by(|a, b| a.0.cmp(&b.0));
        let mut out = Poly::new(&Q, Some(dense.len()), like.variables().clone());
        for (e, c) in dense {
            out.append_monomial(c.clone(), &e);
        }
        out
    }
}

/// The polynomial of `terms` (in order) over `ext`, exponents padded with zeros.
fn rebuild(terms: &[(Rational, Vec<u16>)], ext: &Arc<Vec<PolyVariable>>) -> Poly {
    let mut out = Poly::new(&Q, Some(terms.len()), ext.clone());
    let mut e = vec![0u16; ext.len()];
    for (c, exps) in terms {
        e[..exps.len()].copy_from_slice(exps);
        e[exps.len()..].fill(0);
        out.append_monomial(c.clone(), &e);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::{Ring, add, mul, scale, sub};
    use crate::notation::Lowering;

    /// Pseudo-random polynomials in the ring's states, `β`, `γ` and `hs`,
    /// with powers high enough to need several substitutions.
    fn samples(l: &Lowering, seed: u64) -> Vec<Poly> {
        let mut state = seed;
        let mut next = move |m: u64| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 33) % m
        };
        let width = l.ext.len();
        (0..12)
            .map(|_| {
                let mut p = Poly::new(&Q, None, l.ext.clone());
                for _ in 0..(1 + next(9)) {
                    let mut e = vec![0u16; width];
                    for _ in 0..next(6) {
                        e[next(l.hs_var as u64 + 1) as usize] += 1 + next(3) as u16;
                    }
                    let c = Rational::from((next(19) as i64 - 9, 1 + next(4) as i64));
                    p = add(&p, &Poly::new(&Q, None, l.ext.clone()).monomial(c, e));
                }
                p
            })
            .collect()
    }

    #[test]
    fn the_substitution_is_the_remainder_of_the_division() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(5);
            let (x1, x2, x3, x4) = (ring.x(1), ring.x(2), ring.x(3), ring.x(4));
            let beta = ring.param("beta");
            let half = Rational::from((1, 2));
            let sq = |p: &Poly| mul(p, p);
            let energies = [
                // chained order 5: x1²/2 leads, no other x1
                sub(&scale(&add(&add(&sq(&x1), &sq(&x2)), &sq(&x4)), &half), &beta),
                // a quartic lead (the strict-minimum Brockett energy)
                sub(&scale(&add(&sq(&sq(&x1)), &sq(&x2)), &half), &beta),
                // x1 elsewhere too: divided
                sub(&add(&sq(&x1), &mul(&x1, &x2)), &beta),
                // a mixed leading monomial: divided
                sub(&add(&mul(&x1, &x3), &sq(&x2)), &beta),
                // a lead in a later variable
                sub(&scale(&sq(&sq(&x3)), &Rational::from((3, 1))), &mul(&x4, &beta)),
            ];
            let mut substituted = 0;
            for (i, hs) in energies.iter().enumerate() {
                let l = Lowering::new(&ring, hs, 1);
                substituted += usize::from(substitution(&l.hs_relation).is_some());
                for p in samples(&l, i as u64 + 1) {
                    let expected = p.quot_rem(&l.hs_relation, false).1;
                    assert_eq!(divide(&p, &l.hs_relation), expected, "energy {i}, p = {p}");
                }
            }
            assert_eq!(substituted, 3, "the first two and the last energies take the substitution");
        });
    }
}
