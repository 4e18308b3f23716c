//! The prover's polynomials as plain data — integer coefficients over one
//! common denominator, exponents as `(variable, power)` pairs — evaluated
//! exactly at an integer point with arithmetic that is not the prover's.
//!
//! The cross-check's points are integers, so a whole polynomial evaluates in
//! big-integer arithmetic (no fraction to reduce per term) and is divided by
//! its denominator once: the evaluation of `Q` at order 200 (about 20 000
//! terms) costs a few milliseconds, not the seconds of term-by-term rational
//! sums.

use rustc_hash::FxHashMap as HashMap;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Pow, Zero};

use super::exact::Q;

/// A polynomial `(Σ c · Π x_v^{e_v}) / denominator`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sparse {
    /// The terms: an integer coefficient and the nonzero exponents.
    terms: Vec<(BigInt, Vec<(usize, u32)>)>,
    /// The common denominator (positive).
    denominator: BigInt,
}

impl Default for Sparse {
    fn default() -> Sparse {
        Sparse { terms: Vec::new(), denominator: BigInt::one() }
    }
}

impl Sparse {
    /// The polynomial `Σ c · Π x_v^{e_v}` of rational coefficients.
    pub fn new(terms: Vec<(Q, Vec<(usize, u32)>)>) -> Sparse {
        let denominator = terms.iter().fold(BigInt::one(), |acc, (c, _)| acc.lcm(c.denom()));
        let terms = terms.into_iter().map(|(c, e)| (c.numer() * (&denominator / c.denom()), e)).collect();
        Sparse { terms, denominator }
    }

    /// Whether the polynomial is the constant `c`.
    #[cfg(test)]
    pub fn is_constant(&self, c: &Q) -> bool {
        match self.terms.as_slice() {
            [] => c.is_zero(),
            [(k, e)] => e.is_empty() && Q::new(k.clone(), self.denominator.clone()) == *c,
            _ => false,
        }
    }

    /// The value at the integer `point` (one value per variable), with
    /// `powers` a cache of `x_v^e` shared between the polynomials evaluated
    /// at that point.
    pub fn eval(&self, point: &[BigInt], powers: &mut Powers) -> Q {
        let mut sum = BigInt::zero();
        for (c, exps) in &self.terms {
            let mut term = c.clone();
            for &(v, e) in exps {
                term *= powers.get(point, v, e);
            }
            sum += term;
        }
        Q::new(sum, self.denominator.clone())
    }
}

/// Powers `x_v^e` already computed at one point.
#[derive(Debug, Default)]
pub struct Powers(HashMap<(usize, u32), BigInt>);

impl Powers {
    /// `point[v]^e`.
    pub fn get(&mut self, point: &[BigInt], v: usize, e: u32) -> &BigInt {
        self.0.entry((v, e)).or_insert_with(|| Pow::pow(&point[v], e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evaluates_over_a_common_denominator() {
        // x0²/2 − x0·x1/3 + 5/6 at (3, 2): 9/2 − 2 + 5/6 = 10/3.
        let q = |n: i64, d: i64| Q::new(n.into(), d.into());
        let p = Sparse::new(vec![(q(1, 2), vec![(0, 2)]), (q(-1, 3), vec![(0, 1), (1, 1)]), (q(5, 6), vec![])]);
        assert_eq!(p.eval(&[3.into(), 2.into()], &mut Powers::default()), q(10, 3));
        assert!(Sparse::new(vec![(q(7, 2), vec![])]).is_constant(&q(7, 2)));
        assert!(Sparse::default().is_constant(&q(0, 1)));
    }
}
