//! Sparse multivariate polynomials over ℚ: the checker's arithmetic.
//!
//! A [`Poly`] in `nvars` variables is a map from exponent vectors (one `u32`
//! per variable) to nonzero [`BigRational`] coefficients. Nothing clever
//! happens here on purpose: every exact verdict of this crate reduces to
//! "these two `Poly`s are equal" and "this `Poly` evaluates to a negative
//! number at this rational point", so this file must be small enough to
//! check by reading.
//!
//! Polynomials with different `nvars` can be combined: the result lives in
//! the larger number of variables (a polynomial in `x1, x2` is also one in
//! `x1, x2, x3`).

use std::collections::BTreeMap;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// A sparse polynomial with rational coefficients in `nvars` variables.
///
/// Invariants: every key has length `nvars`, and no stored coefficient is zero
/// (so two equal polynomials have equal maps, and `==` is polynomial equality).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Poly {
    nvars: usize,
    terms: BTreeMap<Vec<u32>, BigRational>,
}

/// Pads `e` with zeros to length `n` (never truncates).
fn padded(mut e: Vec<u32>, n: usize) -> Vec<u32> {
    if e.len() < n {
        e.resize(n, 0);
    }
    e
}

impl Poly {
    /// The zero polynomial in `nvars` variables.
    pub fn zero(nvars: usize) -> Poly {
        Poly { nvars, terms: BTreeMap::new() }
    }

    /// The constant `c` in `nvars` variables.
    pub fn constant(nvars: usize, c: BigRational) -> Poly {
        Poly::monomial(vec![0; nvars], c)
    }

    /// The integer constant `c` in `nvars` variables.
    pub fn int(nvars: usize, c: i64) -> Poly {
        Poly::constant(nvars, BigRational::from_integer(BigInt::from(c)))
    }

    /// The variable with index `i` (0-based), in `max(nvars, i + 1)` variables.
    pub fn var(nvars: usize, i: usize) -> Poly {
        let mut e = vec![0; nvars.max(i + 1)];
        e[i] = 1;
        Poly::monomial(e, BigRational::one())
    }

    /// The single term `c · x^exps`, in `exps.len()` variables.
    pub fn monomial(exps: Vec<u32>, c: BigRational) -> Poly {
        let mut p = Poly::zero(exps.len());
        p.add_term(exps, c);
        p
    }

    /// The sum of the given terms in `nvars` variables (more if an exponent
    /// vector is longer; shorter ones are padded with zeros). Repeated
    /// exponent vectors are added up.
    pub fn from_terms<I>(nvars: usize, terms: I) -> Poly
    where
        I: IntoIterator<Item = (Vec<u32>, BigRational)>,
    {
        let mut p = Poly::zero(nvars);
        for (e, c) in terms {
            p.add_term(e, c);
        }
        p
    }

    /// Adds `c · x^e` in place (growing `nvars` if `e` is longer).
    pub fn add_term(&mut self, e: Vec<u32>, c: BigRational) {
        if e.len() > self.nvars {
            self.widen(e.len());
        }
        if c.is_zero() {
            return;
        }
        let e = padded(e, self.nvars);
        match self.terms.get_mut(&e) {
            Some(old) => {
                *old += c;
                if old.is_zero() {
                    self.terms.remove(&e);
                }
            }
            None => {
                self.terms.insert(e, c);
            }
        }
    }

    /// Re-expresses the polynomial in `n ≥ nvars` variables (no-op if `n` is smaller).
    fn widen(&mut self, n: usize) {
        if n <= self.nvars {
            return;
        }
        let old = std::mem::take(&mut self.terms);
        self.terms = old.into_iter().map(|(e, c)| (padded(e, n), c)).collect();
        self.nvars = n;
    }

    /// The same polynomial in `max(n, nvars)` variables.
    pub fn widened(&self, n: usize) -> Poly {
        let mut p = self.clone();
        p.widen(n);
        p
    }

    /// The number of variables.
    pub fn nvars(&self) -> usize {
        self.nvars
    }

    /// The terms, exponent vector → nonzero coefficient.
    pub fn terms(&self) -> &BTreeMap<Vec<u32>, BigRational> {
        &self.terms
    }

    /// The coefficient of `x^e` (zero if absent; `e` is padded with zeros).
    pub fn coeff(&self, e: &[u32]) -> BigRational {
        if e.len() > self.nvars && e[self.nvars..].iter().any(|&k| k != 0) {
            return BigRational::zero();
        }
        let key = padded(e.iter().copied().take(self.nvars).collect(), self.nvars);
        self.terms.get(&key).cloned().unwrap_or_else(BigRational::zero)
    }

    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The total degree (0 for constants and for the zero polynomial).
    pub fn degree(&self) -> u64 {
        self.terms.keys().map(|e| total(e)).max().unwrap_or(0)
    }

    /// The constant term.
    pub fn constant_term(&self) -> BigRational {
        self.coeff(&vec![0; self.nvars])
    }

    /// `c · self`.
    pub fn scale(&self, c: &BigRational) -> Poly {
        if c.is_zero() {
            return Poly::zero(self.nvars);
        }
        Poly { nvars: self.nvars, terms: self.terms.iter().map(|(e, a)| (e.clone(), a * c)).collect() }
    }

    /// `self · other`, or `None` if an exponent would exceed `u32::MAX`.
    pub fn checked_mul(&self, other: &Poly) -> Option<Poly> {
        let n = self.nvars.max(other.nvars);
        let (a, b) = (self.widened(n), other.widened(n));
        let mut out = Poly::zero(n);
        for (ea, ca) in &a.terms {
            for (eb, cb) in &b.terms {
                let e = ea.iter().zip(eb).map(|(x, y)| x.checked_add(*y)).collect::<Option<Vec<u32>>>()?;
                out.add_term(e, ca * cb);
            }
        }
        Some(out)
    }

    /// `self^k`, or `None` if an exponent would exceed `u32::MAX`.
    pub fn checked_pow(&self, k: u32) -> Option<Poly> {
        let mut out = Poly::int(self.nvars, 1);
        for _ in 0..k {
            out = out.checked_mul(self)?;
        }
        Some(out)
    }

    /// The exact value at `point`, or `None` unless `point.len() == nvars`.
    pub fn eval(&self, point: &[BigRational]) -> Option<BigRational> {
        if point.len() != self.nvars {
            return None;
        }
        let mut sum = BigRational::zero();
        for (e, c) in &self.terms {
            let mut t = c.clone();
            for (x, &k) in point.iter().zip(e) {
                if k > 0 {
                    t *= pow(x, k);
                }
            }
            sum += t;
        }
        Some(sum)
    }

    /// A floating-point value at `point` (missing coordinates count as 0);
    /// for searching only, never for deciding.
    pub fn eval_f64(&self, point: &[f64]) -> f64 {
        self.terms
            .iter()
            .map(|(e, c)| {
                let mut t = c.to_f64().unwrap_or(f64::NAN);
                for (i, &k) in e.iter().enumerate() {
                    if k > 0 {
                        t *= point.get(i).copied().unwrap_or(0.0).powi(k.min(i32::MAX as u32) as i32);
                    }
                }
                t
            })
            .sum()
    }

    /// An integer `e` with `2^(e−1) < max |coefficient| < 2^(e+1)` (roughly
    /// `log2` of the largest coefficient; `None` for the zero polynomial).
    /// Floats see `p·2^(−e)`, whose coefficients neither overflow nor all
    /// underflow, whatever the scale of `p`.
    pub fn log2_magnitude(&self) -> Option<i64> {
        self.terms.values().map(|c| c.numer().bits() as i64 - c.denom().bits() as i64).max()
    }

    /// The coefficients as `f64` after scaling by `2^(−e)`, `e` =
    /// [`Poly::log2_magnitude`] (so the largest is near 1); for searching only.
    pub fn normalized_f64_terms(&self) -> Vec<(Vec<u32>, f64)> {
        self.f64_terms_scaled(self.log2_magnitude().unwrap_or(0))
    }

    /// The coefficients times `2^(−e)`, as `f64` (0 where they underflow);
    /// for searching only.
    pub fn f64_terms_scaled(&self, e: i64) -> Vec<(Vec<u32>, f64)> {
        let e = e.clamp(-(1 << 30), 1 << 30);
        let s = if e >= 0 {
            BigRational::new(BigInt::one(), BigInt::one() << e as u64)
        } else {
            BigRational::from_integer(BigInt::one() << e.unsigned_abs())
        };
        self.terms.iter().map(|(k, c)| (k.clone(), (c * &s).to_f64().unwrap_or(0.0))).collect()
    }

    /// The part of total degree exactly `d` (the top form when `d = degree()`).
    pub fn homogeneous_part(&self, d: u64) -> Poly {
        Poly {
            nvars: self.nvars,
            terms: self.terms.iter().filter(|(e, _)| total(e) == d).map(|(e, c)| (e.clone(), c.clone())).collect(),
        }
    }

    /// A display of the polynomial with the given variable names (missing
    /// names print as `x1, x2, …`, numbered from 1).
    pub fn display<'a>(&'a self, names: &'a [&'a str]) -> impl fmt::Display + 'a {
        Named { p: self, names }
    }
}

/// The total degree of an exponent vector.
pub fn total(e: &[u32]) -> u64 {
    e.iter().map(|&k| u64::from(k)).sum()
}

/// `x^k` exactly (square and multiply).
pub fn pow(x: &BigRational, mut k: u32) -> BigRational {
    let mut base = x.clone();
    let mut acc = BigRational::one();
    while k > 0 {
        if k & 1 == 1 {
            acc *= &base;
        }
        k >>= 1;
        if k > 0 {
            base = &base * &base;
        }
    }
    acc
}

/// An integer as a rational.
pub fn rat(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

/// The fraction `n / d` (`d ≠ 0`; a zero denominator gives 0 rather than a panic).
pub fn frac(n: i64, d: i64) -> BigRational {
    if d == 0 {
        return BigRational::zero();
    }
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

struct Named<'a> {
    p: &'a Poly,
    names: &'a [&'a str],
}

impl fmt::Display for Named<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.p.terms.is_empty() {
            return write!(f, "0");
        }
        // Highest total degree first, then the reverse of lexicographic order.
        let mut terms: Vec<_> = self.p.terms.iter().collect();
        terms.sort_by(|(a, _), (b, _)| total(b).cmp(&total(a)).then_with(|| b.cmp(a)));
        for (k, (e, c)) in terms.into_iter().enumerate() {
            let negative = c.is_negative();
            match (k, negative) {
                (0, false) => {}
                (0, true) => write!(f, "-")?,
                (_, false) => write!(f, " + ")?,
                (_, true) => write!(f, " - ")?,
            }
            let a = c.abs();
            let is_const = e.iter().all(|&x| x == 0);
            if is_const || !a.is_one() {
                write!(f, "{a}")?;
                if !is_const {
                    write!(f, "*")?;
                }
            }
            let mut first = true;
            for (i, &x) in e.iter().enumerate() {
                if x == 0 {
                    continue;
                }
                if !first {
                    write!(f, "*")?;
                }
                first = false;
                match self.names.get(i) {
                    Some(n) => write!(f, "{n}")?,
                    None => write!(f, "x{}", i + 1)?,
                }
                if x > 1 {
                    write!(f, "^{x}")?;
                }
            }
        }
        Ok(())
    }
}

impl fmt::Display for Poly {
    /// Variables print as `x1, x2, …`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.display(&[]))
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, other: &Poly) -> Poly {
        let mut out = self.widened(other.nvars);
        for (e, c) in &other.terms {
            out.add_term(e.clone(), c.clone());
        }
        out
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, other: &Poly) -> Poly {
        let mut out = self.widened(other.nvars);
        for (e, c) in &other.terms {
            out.add_term(e.clone(), -c.clone());
        }
        out
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        self.scale(&-BigRational::one())
    }
}

impl Mul for &Poly {
    type Output = Poly;
    /// # Panics
    /// If an exponent of the product exceeds `u32::MAX` (like integer
    /// overflow); use [`Poly::checked_mul`] for untrusted input.
    fn mul(self, other: &Poly) -> Poly {
        self.checked_mul(other).expect("exponent overflow in Poly multiplication")
    }
}

macro_rules! by_value {
    ($tr:ident, $m:ident) => {
        impl $tr for Poly {
            type Output = Poly;
            fn $m(self, other: Poly) -> Poly {
                (&self).$m(&other)
            }
        }
        impl $tr<&Poly> for Poly {
            type Output = Poly;
            fn $m(self, other: &Poly) -> Poly {
                (&self).$m(other)
            }
        }
        impl $tr<Poly> for &Poly {
            type Output = Poly;
            fn $m(self, other: Poly) -> Poly {
                self.$m(&other)
            }
        }
    };
}
by_value!(Add, add);
by_value!(Sub, sub);
by_value!(Mul, mul);

impl Neg for Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        -&self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn x(i: usize) -> Poly {
        Poly::var(3, i)
    }

    #[test]
    fn arithmetic_and_normal_form() {
        let p = &(&x(0) + &x(1)) * &(&x(0) - &x(1));
        let q = &(&x(0) * &x(0)) - &(&x(1) * &x(1));
        assert_eq!(p, q);
        assert!((&p - &q).is_zero());
        assert_eq!(p.terms().len(), 2);
        assert_eq!(p.degree(), 2);
        assert_eq!(p.eval(&[rat(3), rat(2), rat(0)]), Some(rat(5)));
        assert_eq!(p.eval(&[rat(3)]), None);
        assert_eq!(p.scale(&frac(1, 2)).coeff(&[2, 0, 0]), frac(1, 2));
    }

    #[test]
    fn mixed_nvars_widen() {
        let a = Poly::var(1, 0);
        let b = Poly::var(2, 1);
        let s = &a + &b;
        assert_eq!(s.nvars(), 2);
        assert_eq!(s.coeff(&[1, 0]), rat(1));
        assert_eq!(s.coeff(&[0, 1]), rat(1));
        assert_eq!(a.coeff(&[1, 0]), rat(1));
        assert_eq!(a.coeff(&[1, 1]), rat(0));
    }

    #[test]
    fn display_orders_and_signs() {
        let p = &(&x(0) * &x(0)) - &(&x(1).scale(&frac(3, 2)) + &Poly::int(3, 1));
        assert_eq!(format!("{}", p.display(&["a", "b"])), "a^2 - 3/2*b - 1");
        assert_eq!(format!("{}", Poly::zero(2)), "0");
        assert_eq!(format!("{}", -&x(2)), "-x3");
    }

    #[test]
    fn overflow_is_none() {
        let big = Poly::monomial(vec![u32::MAX], rat(1));
        assert!(big.checked_mul(&Poly::var(1, 0)).is_none());
        assert!(big.checked_mul(&Poly::int(1, 2)).is_some());
    }
}
