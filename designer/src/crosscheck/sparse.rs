//! The prover's polynomials as plain data — coefficients as `num-rational`
//! big rationals, exponents as `(variable, power)` pairs — evaluated exactly
//! at a point with arithmetic that is not the prover's.

use std::collections::HashMap;

use num_traits::{Pow, Zero};

use super::exact::Q;

/// A polynomial `Σ c · Π x_v^{e_v}` as a list of terms.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sparse {
    /// The terms: coefficient and the nonzero exponents.
    pub terms: Vec<(Q, Vec<(usize, u32)>)>,
}

impl Sparse {
    /// Whether the polynomial is the constant `c`.
    pub fn is_constant(&self, c: &Q) -> bool {
        match self.terms.as_slice() {
            [] => c.is_zero(),
            [(k, e)] => e.is_empty() && k == c,
            _ => false,
        }
    }

    /// The value at `point` (one value per variable), with `powers` a cache
    /// of `x_v^e` shared between the polynomials evaluated at that point.
    pub fn eval(&self, point: &[Q], powers: &mut Powers) -> Q {
        let mut sum = Q::zero();
        for (c, exps) in &self.terms {
            let mut term = c.clone();
            for &(v, e) in exps {
                term *= powers.get(point, v, e);
            }
            sum += term;
        }
        sum
    }
}

/// Powers `x_v^e` already computed at one point.
#[derive(Debug, Default)]
pub struct Powers(HashMap<(usize, u32), Q>);

impl Powers {
    /// `point[v]^e`.
    pub fn get(&mut self, point: &[Q], v: usize, e: u32) -> &Q {
        self.0.entry((v, e)).or_insert_with(|| Pow::pow(&point[v], e))
    }
}
