//! Sparse multivariate polynomials with rational coefficients.
//!
//! A polynomial in the variables `x_0 … x_{n−1}` is stored as a map from
//! *exponent vectors* to nonzero coefficients: the term `3/2·x_0·x_2²` of a
//! polynomial in three variables is the entry `[1, 0, 2] ↦ 3/2`. The map is a
//! `BTreeMap`, so every polynomial has exactly one representation (no zero
//! coefficients are ever stored) and two polynomials are equal if and only if
//! their maps are equal. The zero polynomial is the empty map.
//!
//! Everything here is exact: coefficients are `BigRational`s and no operation
//! rounds. Arithmetic that could grow without bound refuses, with a
//! [`Failure::Malformed`] naming the limit, instead of exhausting the machine:
//! see the `MAX_*` constants.
//!
//! The *trig normal form* ([`Poly::trig_reduce`]) handles a pair of
//! variables `(c, s)` that stand for `cos θ` and `sin θ`: it rewrites every
//! `s²` as `1 − c²` until each term has `s`-degree at most one. Since
//! `{c² + s² − 1}` is a Gröbner basis of the ideal it generates (its leading
//! monomial is `s²`), two polynomials are equal on the circle `c² + s² = 1`
//! exactly when their normal forms are equal; several pairs on disjoint
//! variables have coprime leading monomials and reduce independently.

use std::collections::BTreeMap;
use std::collections::btree_map::Entry;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::Failure;

/// The largest exponent of any variable in any term.
pub const MAX_EXPONENT: u32 = 10_000;
/// The largest number of terms of any polynomial, input or intermediate.
pub const MAX_TERMS: usize = 1_000_000;
/// The largest number of term-by-term products in one multiplication.
pub const MAX_PRODUCTS: usize = 10_000_000;
/// The largest size, in bits, of a numerator or denominator that a product
/// or a power may produce.
pub const MAX_BITS: u64 = 1_000_000;

/// An exponent vector: entry `i` is the exponent of variable `i`.
pub type Monomial = Vec<u32>;

/// A polynomial in a fixed number of variables over ℚ.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Poly {
    nvars: usize,
    terms: BTreeMap<Monomial, BigRational>,
}

/// The error for a refused size: `limit exceeded: …`.
pub fn limit(what: String) -> Failure {
    Failure::Malformed(format!("limit exceeded: {what}"))
}

fn exponent_limit(e: u32) -> Failure {
    limit(format!("exponent {e} is larger than {MAX_EXPONENT}"))
}

/// Adds `c·m` to a term map, dropping the term if its coefficient cancels.
fn add_term(terms: &mut BTreeMap<Monomial, BigRational>, m: Monomial, c: BigRational) {
    if c.is_zero() {
        return;
    }
    match terms.entry(m) {
        Entry::Vacant(v) => {
            v.insert(c);
        }
        Entry::Occupied(mut o) => {
            *o.get_mut() += c;
            if o.get().is_zero() {
                o.remove();
            }
        }
    }
}

/// The size in bits of a rational: the larger of numerator and denominator.
pub fn bits(q: &BigRational) -> u64 {
    q.numer().bits().max(q.denom().bits())
}

impl Poly {
    /// The zero polynomial in `nvars` variables.
    pub fn zero(nvars: usize) -> Poly {
        Poly { nvars, terms: BTreeMap::new() }
    }

    /// The constant polynomial `c`.
    pub fn constant(nvars: usize, c: BigRational) -> Poly {
        let mut p = Poly::zero(nvars);
        add_term(&mut p.terms, vec![0; nvars], c);
        p
    }

    /// The polynomial `x_i`.
    pub fn var(nvars: usize, i: usize) -> Poly {
        let mut m = vec![0; nvars];
        if let Some(e) = m.get_mut(i) {
            *e = 1;
        }
        let mut p = Poly::zero(nvars);
        add_term(&mut p.terms, m, BigRational::one());
        p
    }

    /// Builds a polynomial from `(coefficient, exponent vector)` pairs,
    /// summing repeated exponent vectors. Refuses vectors of the wrong
    /// length, exponents above [`MAX_EXPONENT`] and more than [`MAX_TERMS`]
    /// terms.
    pub fn from_terms(nvars: usize, terms: impl IntoIterator<Item = (BigRational, Monomial)>) -> Result<Poly, Failure> {
        let mut p = Poly::zero(nvars);
        for (c, m) in terms {
            if m.len() != nvars {
                return Err(Failure::Malformed(format!(
                    "exponent vector {m:?} has length {} but there are {nvars} variables",
                    m.len()
                )));
            }
            if let Some(&e) = m.iter().find(|&&e| e > MAX_EXPONENT) {
                return Err(exponent_limit(e));
            }
            add_term(&mut p.terms, m, c);
            p.check_terms()?;
        }
        Ok(p)
    }

    fn check_terms(&self) -> Result<(), Failure> {
        if self.terms.len() > MAX_TERMS {
            return Err(limit(format!("more than {MAX_TERMS} terms in one polynomial")));
        }
        Ok(())
    }

    /// The number of variables.
    pub fn nvars(&self) -> usize {
        self.nvars
    }

    /// The terms, in increasing order of exponent vector.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &BigRational)> {
        self.terms.iter()
    }

    /// Is this the zero polynomial?
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value of a constant polynomial (zero included), `None` otherwise.
    pub fn constant_value(&self) -> Option<BigRational> {
        match self.terms.iter().next() {
            None => Some(BigRational::zero()),
            Some((m, c)) if self.terms.len() == 1 && m.iter().all(|&e| e == 0) => Some(c.clone()),
            Some(_) => None,
        }
    }

    /// Does some term have a positive exponent of variable `i`?
    pub fn uses(&self, i: usize) -> bool {
        self.terms.keys().any(|m| m.get(i).is_some_and(|&e| e > 0))
    }

    /// `self + other`.
    pub fn add(&self, other: &Poly) -> Result<Poly, Failure> {
        let mut p = self.clone();
        for (m, c) in &other.terms {
            add_term(&mut p.terms, m.clone(), c.clone());
        }
        p.check_terms()?;
        Ok(p)
    }

    /// `−self`.
    pub fn neg(&self) -> Poly {
        self.scale(&-BigRational::one())
    }

    /// `self − other`.
    pub fn sub(&self, other: &Poly) -> Result<Poly, Failure> {
        self.add(&other.neg())
    }

    /// `c·self`.
    pub fn scale(&self, c: &BigRational) -> Poly {
        let mut p = Poly::zero(self.nvars);
        for (m, a) in &self.terms {
            add_term(&mut p.terms, m.clone(), a * c);
        }
        p
    }

    fn max_bits(&self) -> u64 {
        self.terms.values().map(bits).max().unwrap_or(0)
    }

    /// `self · other`, term by term.
    pub fn mul(&self, other: &Poly) -> Result<Poly, Failure> {
        let pairs = self.terms.len().saturating_mul(other.terms.len());
        if pairs > MAX_PRODUCTS {
            return Err(limit(format!("{pairs} term products in one multiplication (at most {MAX_PRODUCTS})")));
        }
        if self.max_bits() + other.max_bits() > MAX_BITS {
            return Err(limit(format!("a coefficient of more than {MAX_BITS} bits")));
        }
        let mut p = Poly::zero(self.nvars);
        for (ma, ca) in &self.terms {
            for (mb, cb) in &other.terms {
                let m: Monomial = ma.iter().zip(mb).map(|(a, b)| a + b).collect();
                if let Some(&e) = m.iter().find(|&&e| e > MAX_EXPONENT) {
                    return Err(exponent_limit(e));
                }
                add_term(&mut p.terms, m, ca * cb);
            }
            p.check_terms()?;
        }
        Ok(p)
    }

    /// The partial derivative `∂self/∂x_i`.
    pub fn deriv(&self, i: usize) -> Poly {
        let mut p = Poly::zero(self.nvars);
        for (m, c) in &self.terms {
            let e = m.get(i).copied().unwrap_or(0);
            if e > 0 {
                let mut m = m.clone();
                m[i] = e - 1;
                add_term(&mut p.terms, m, c * BigRational::from_integer(BigInt::from(e)));
            }
        }
        p
    }

    /// The value at a rational point (`point[i]` is the value of `x_i`).
    pub fn eval(&self, point: &[BigRational]) -> Result<BigRational, Failure> {
        let mut sum = BigRational::zero();
        for (m, c) in &self.terms {
            let mut size = bits(c);
            let mut t = c.clone();
            for (x, &e) in point.iter().zip(m) {
                if e > 0 {
                    size += bits(x) * u64::from(e);
                    if size > MAX_BITS {
                        return Err(limit(format!("a value of more than {MAX_BITS} bits")));
                    }
                    t *= num_traits::pow(x.clone(), e as usize);
                }
            }
            sum += t;
        }
        Ok(sum)
    }

    /// The trig normal form for the pair `(c, s)` (variable indices): every
    /// `s^e` with `e ≥ 2` becomes `s^(e mod 2)·(1 − c²)^(e div 2)`, expanded
    /// by the binomial theorem.
    pub fn trig_reduce(&self, c: usize, s: usize) -> Result<Poly, Failure> {
        let mut p = Poly::zero(self.nvars);
        for (m, coef) in &self.terms {
            let es = m.get(s).copied().unwrap_or(0);
            let ec = m.get(c).copied().unwrap_or(0);
            if es < 2 || c >= m.len() {
                add_term(&mut p.terms, m.clone(), coef.clone());
                continue;
            }
            let k = es / 2;
            let mut binom = BigInt::one(); // C(k, j)
            for j in 0..=k {
                let mut mj = m.clone();
                mj[s] = es % 2;
                mj[c] = ec + 2 * j;
                if mj[c] > MAX_EXPONENT {
                    return Err(exponent_limit(mj[c]));
                }
                let signed = if j % 2 == 0 { binom.clone() } else { -binom.clone() };
                add_term(&mut p.terms, mj, coef * BigRational::from_integer(signed));
                binom = binom * BigInt::from(k - j) / BigInt::from(j + 1);
            }
            p.check_terms()?;
        }
        Ok(p)
    }

    /// Writes the polynomial with the given variable names, e.g.
    /// `-1/2*z1^2*gamma + z2`.
    pub fn display(&self, names: &[String]) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut out = String::new();
        for (k, (m, c)) in self.terms.iter().enumerate() {
            let sign = if c.is_negative() { "-" } else { "+" };
            match (k, sign) {
                (0, "+") => {}
                (0, _) => out.push('-'),
                _ => out.push_str(&format!(" {sign} ")),
            }
            let mut factors: Vec<String> = Vec::new();
            let a = c.abs();
            if !a.is_one() || m.iter().all(|&e| e == 0) {
                factors.push(a.to_string());
            }
            for (name, &e) in names.iter().zip(m) {
                match e {
                    0 => {}
                    1 => factors.push(name.clone()),
                    _ => factors.push(format!("{name}^{e}")),
                }
            }
            out.push_str(&factors.join("*"));
        }
        out
    }
}

/// Parses a decimal rational `"a"` or `"a/b"` (`a` with an optional leading
/// `-`, `b` nonzero). Nothing else is accepted: no `+`, no spaces, no
/// decimal point.
pub fn parse_rational(s: &str) -> Result<BigRational, Failure> {
    let bad = || Failure::Malformed(format!("bad rational {s:?}: expected \"a\" or \"a/b\" in decimal"));
    if s.len() > 300_000 {
        return Err(limit("a rational literal of more than 300000 characters".to_string()));
    }
    let (negative, body) = match s.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, s),
    };
    let (a, b) = body.split_once('/').unwrap_or((body, "1"));
    let digits = |t: &str| !t.is_empty() && t.bytes().all(|c| c.is_ascii_digit());
    if !digits(a) || !digits(b) {
        return Err(bad());
    }
    let a = BigInt::parse_bytes(a.as_bytes(), 10).ok_or_else(bad)?;
    let b = BigInt::parse_bytes(b.as_bytes(), 10).ok_or_else(bad)?;
    if b.is_zero() {
        return Err(bad());
    }
    let q = BigRational::new(a, b);
    Ok(if negative { -q } else { q })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tiny seeded linear congruential generator (Knuth's MMIX constants).
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self, bound: u64) -> u64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (self.0 >> 33) % bound
        }

        fn rational(&mut self) -> BigRational {
            let n = self.next(19) as i64 - 9;
            let d = self.next(4) as i64 + 1;
            BigRational::new(n.into(), d.into())
        }

        fn poly(&mut self, nvars: usize) -> Poly {
            let count = self.next(5) as usize;
            let terms = (0..count)
                .map(|_| (self.rational(), (0..nvars).map(|_| self.next(3) as u32).collect()))
                .collect::<Vec<_>>();
            Poly::from_terms(nvars, terms).unwrap()
        }
    }

    fn q(s: &str) -> BigRational {
        parse_rational(s).unwrap()
    }

    const N: usize = 3;

    #[test]
    fn ring_axioms_hold_on_random_polynomials() {
        let mut rng = Lcg(2024);
        let one = Poly::constant(N, BigRational::one());
        for _ in 0..200 {
            let (a, b, c) = (rng.poly(N), rng.poly(N), rng.poly(N));
            assert_eq!(a.add(&b).unwrap(), b.add(&a).unwrap());
            assert_eq!(a.add(&b).unwrap().add(&c).unwrap(), a.add(&b.add(&c).unwrap()).unwrap());
            assert_eq!(a.mul(&b).unwrap(), b.mul(&a).unwrap());
            assert_eq!(a.mul(&b).unwrap().mul(&c).unwrap(), a.mul(&b.mul(&c).unwrap()).unwrap());
            let lhs = a.mul(&b.add(&c).unwrap()).unwrap();
            assert_eq!(lhs, a.mul(&b).unwrap().add(&a.mul(&c).unwrap()).unwrap());
            assert!(a.add(&a.neg()).unwrap().is_zero());
            assert_eq!(a.mul(&one).unwrap(), a);
            assert!(a.mul(&Poly::zero(N)).unwrap().is_zero());
        }
    }

    #[test]
    fn derivative_obeys_the_product_rule_and_evaluation_is_a_homomorphism() {
        let mut rng = Lcg(7);
        for _ in 0..200 {
            let (a, b) = (rng.poly(N), rng.poly(N));
            let ab = a.mul(&b).unwrap();
            for i in 0..N {
                let rule = a.deriv(i).mul(&b).unwrap().add(&a.mul(&b.deriv(i)).unwrap()).unwrap();
                assert_eq!(ab.deriv(i), rule);
            }
            let point = [rng.rational(), rng.rational(), rng.rational()];
            let ev = a.eval(&point).unwrap() * b.eval(&point).unwrap();
            assert_eq!(ab.eval(&point).unwrap(), ev);
        }
    }

    #[test]
    fn derivative_and_value_of_a_known_polynomial() {
        // p = 3/2 x0^2 x2 - x1 ; dp/dx0 = 3 x0 x2 ; p(2, 5, 1/3) = 2 - 5 = -3
        let p = Poly::from_terms(N, [(q("3/2"), vec![2, 0, 1]), (q("-1"), vec![0, 1, 0])]).unwrap();
        let d = Poly::from_terms(N, [(q("3"), vec![1, 0, 1])]).unwrap();
        assert_eq!(p.deriv(0), d);
        assert_eq!(p.eval(&[q("2"), q("5"), q("1/3")]).unwrap(), q("-3"));
        let names: Vec<String> = ["x", "y", "z"].iter().map(|s| s.to_string()).collect();
        assert_eq!(p.display(&names), "-y + 3/2*x^2*z");
    }

    #[test]
    fn trig_normal_form() {
        // variables (c, s, x): c^2 + s^2 - 1 reduces to zero.
        let circle =
            Poly::from_terms(N, [(q("1"), vec![2, 0, 0]), (q("1"), vec![0, 2, 0]), (q("-1"), vec![0, 0, 0])]).unwrap();
        assert!(circle.trig_reduce(0, 1).unwrap().is_zero());
        // s^3 -> s - s c^2
        let s3 = Poly::from_terms(N, [(q("1"), vec![0, 3, 0])]).unwrap();
        let want = Poly::from_terms(N, [(q("1"), vec![0, 1, 0]), (q("-1"), vec![2, 1, 0])]).unwrap();
        assert_eq!(s3.trig_reduce(0, 1).unwrap(), want);
        // s^4 x -> (1 - c^2)^2 x = x - 2 c^2 x + c^4 x
        let s4 = Poly::from_terms(N, [(q("1"), vec![0, 4, 1])]).unwrap();
        let want4 =
            Poly::from_terms(N, [(q("1"), vec![0, 0, 1]), (q("-2"), vec![2, 0, 1]), (q("1"), vec![4, 0, 1])]).unwrap();
        assert_eq!(s4.trig_reduce(0, 1).unwrap(), want4);
        // the normal form is compatible with multiplication
        let mut rng = Lcg(99);
        for _ in 0..100 {
            let (a, b) = (rng.poly(N), rng.poly(N));
            let direct = a.mul(&b).unwrap().trig_reduce(0, 1).unwrap();
            let ra = a.trig_reduce(0, 1).unwrap();
            let rb = b.trig_reduce(0, 1).unwrap();
            assert_eq!(ra.mul(&rb).unwrap().trig_reduce(0, 1).unwrap(), direct);
            // and never leaves an s^2
            assert!(direct.terms().all(|(m, _)| m[1] < 2));
        }
    }

    #[test]
    fn rationals_parse_strictly() {
        assert_eq!(q("-6/4"), BigRational::new((-3).into(), 2.into()));
        assert_eq!(q("0"), BigRational::zero());
        for bad in ["", "1/0", "+1", "1.5", "1/-2", " 1", "a", "1/", "/2", "--1"] {
            assert!(matches!(parse_rational(bad), Err(Failure::Malformed(_))), "{bad:?}");
        }
    }

    #[test]
    fn limits_are_refused_not_exceeded() {
        let big = Poly::from_terms(1, [(q("1"), vec![6000])]).unwrap();
        assert!(matches!(big.mul(&big), Err(Failure::Malformed(m)) if m.contains("limit")));
        assert!(Poly::from_terms(1, [(q("1"), vec![10_001])]).is_err());
        assert!(Poly::from_terms(2, [(q("1"), vec![1])]).is_err());
    }
}
