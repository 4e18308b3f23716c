//! Structural bounds on what a formula expands to, computed from its shape
//! alone — before any algebra — so that the parser can refuse a formula whose
//! expansion would be too large instead of starting it.
//!
//! For every node three upper bounds are kept, combined by rules that are
//! valid whatever cancels:
//!
//! - the total degree: `deg(a ± b) = max`, `deg(a·b) = deg a + deg b`,
//!   `deg(a^k) = k·deg a`;
//! - the number of terms: `T(a ± b) = T(a) + T(b)`, `T(a·b) = T(a)·T(b)`,
//!   `T(a^k) = min(T(a)^k, C(v + k·deg a, v))` where `v` is the number of
//!   variables occurring in `a` (`C(v + d, v)` counts the monomials of degree
//!   at most `d` in `v` variables);
//! - the size of the coefficients: all coefficients written over one common
//!   denominator `D`, with integer numerators `nᵢ` whose sum of absolute values
//!   `Σ|nᵢ|` is bounded (it bounds every single numerator). A constant has its
//!   exact `D` and `|n|`; `a ± b` has `D = lcm(D_a, D_b)` and
//!   `Σ|n| ≤ Σ|n_a|·D/D_a + Σ|n_b|·D/D_b`; `a·b` has `D = D_a·D_b` and
//!   `Σ|n| ≤ Σ|n_a|·Σ|n_b|`; `a^k` has `D = D_a^k` and `Σ|n| ≤ (Σ|n_a|)^k`.
//!   The reported size of a coefficient is `⌊log₂ Σ|n|⌋ + 1 + bits(D)`; the
//!   logarithms are kept as `f64`, rounded upwards at every step.
//!
//! All counts saturate instead of overflowing.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Pow, Signed, ToPrimitive, Zero};

use super::{Algebra, BigRational, Formula};

/// Denominators beyond this many bits are no longer computed exactly; their
/// bit count is bounded instead (the bounds stay valid, only looser).
const DENOMINATOR_CAP_BITS: u64 = 1 << 20;

/// A set of variable indices (a bitset).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(super) struct VarSet(Vec<u64>);

impl VarSet {
    fn single(index: usize) -> VarSet {
        let mut words = vec![0u64; index / 64 + 1];
        words[index / 64] = 1 << (index % 64);
        VarSet(words)
    }

    fn union(&self, other: &VarSet) -> VarSet {
        let (long, short) = if self.0.len() >= other.0.len() { (self, other) } else { (other, self) };
        let mut words = long.0.clone();
        for (w, o) in words.iter_mut().zip(&short.0) {
            *w |= o;
        }
        VarSet(words)
    }

    fn len(&self) -> u64 {
        self.0.iter().map(|w| u64::from(w.count_ones())).sum()
    }
}

/// Degree and term-count bounds, and the variables that occur.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Shape {
    /// Upper bound on the total degree.
    pub(super) degree: u32,
    /// Upper bound on the number of terms once expanded.
    pub(super) terms: u64,
    /// The variables that occur.
    pub(super) vars: VarSet,
}

impl Shape {
    fn constant(zero: bool) -> Shape {
        Shape { degree: 0, terms: u64::from(!zero), vars: VarSet::default() }
    }

    fn var(index: usize) -> Shape {
        Shape { degree: 1, terms: 1, vars: VarSet::single(index) }
    }

    fn add(&self, other: &Shape) -> Shape {
        Shape {
            degree: self.degree.max(other.degree),
            terms: self.terms.saturating_add(other.terms),
            vars: self.vars.union(&other.vars),
        }
    }

    fn mul(&self, other: &Shape) -> Shape {
        Shape {
            degree: self.degree.saturating_add(other.degree),
            terms: self.terms.saturating_mul(other.terms),
            vars: self.vars.union(&other.vars),
        }
    }

    fn pow(&self, k: u32) -> Shape {
        if k == 0 {
            return Shape::constant(false);
        }
        let degree = self.degree.saturating_mul(k);
        let terms = saturating_pow(self.terms, k).min(monomials(self.vars.len(), degree));
        Shape { degree, terms, vars: self.vars.clone() }
    }
}

/// `t^k`, saturating at `u64::MAX`.
fn saturating_pow(t: u64, k: u32) -> u64 {
    if t <= 1 {
        return t;
    }
    let mut out: u64 = 1;
    for _ in 0..k {
        match out.checked_mul(t) {
            Some(v) => out = v,
            None => return u64::MAX,
        }
    }
    out
}

/// `C(v + d, v)`, the number of monomials of degree at most `d` in `v`
/// variables, saturating at `u64::MAX`.
pub(super) fn monomials(v: u64, d: u32) -> u64 {
    let d = u64::from(d);
    let n = u128::from(v) + u128::from(d);
    let k = v.min(d);
    // C(n, i) for i = 1..=k grows with i (k ≤ n/2), so once it leaves u64 it
    // stays out: at most ~64 steps before saturating.
    let mut c: u128 = 1;
    for i in 1..=u128::from(k) {
        c = c * (n - u128::from(k) + i) / i;
        if c > u128::from(u64::MAX) {
            return u64::MAX;
        }
    }
    c as u64
}

/// `x` nudged upwards, so that floating-point rounding cannot turn an upper
/// bound on a logarithm into something smaller than the truth.
fn up(x: f64) -> f64 {
    if x.is_finite() { x + 1e-9 * (1.0 + x.abs()) } else { x }
}

/// `log₂ m` for a positive integer `m`, rounded up: from its leading 64 bits
/// when it is too large for an `f64`.
fn log2_big(m: &BigInt) -> f64 {
    let bits = m.bits();
    if bits <= 1000 {
        return up(m.to_f64().unwrap_or(f64::INFINITY).log2());
    }
    let shift = bits - 64;
    let top: BigInt = m >> shift;
    let top = top.to_f64().unwrap_or(f64::INFINITY) * (1.0 + 1e-15);
    up(top.log2() + shift as f64)
}

/// `log₂(2^a + 2^b)`, rounded up.
fn log2_sum(a: f64, b: f64) -> f64 {
    let (hi, lo) = if a >= b { (a, b) } else { (b, a) };
    if lo == f64::NEG_INFINITY {
        return hi;
    }
    up(hi + (1.0 + (lo - hi).exp2()).log2())
}

/// The bounds of one node, coefficients included.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Size {
    /// Degree and term bounds.
    pub(super) shape: Shape,
    /// Upper bound on `log₂ Σ|nᵢ|`, the sum of the integer numerators over
    /// `denominator` (`−∞` for the zero polynomial).
    log_l1: f64,
    /// A common denominator of every coefficient, while it is small enough to
    /// compute exactly.
    denominator: Option<BigInt>,
    /// Its bit count (an upper bound when `denominator` is `None`).
    denominator_bits: u64,
    /// The exact coefficient size of a constant.
    exact_bits: Option<u64>,
}

impl Size {
    /// The exact size of the constant `c`.
    pub(super) fn exact(c: &BigRational) -> Size {
        let log_l1 = if c.is_zero() { f64::NEG_INFINITY } else { log2_big(&c.numer().abs()) };
        Size {
            shape: Shape::constant(c.is_zero()),
            log_l1,
            denominator: Some(c.denom().clone()),
            denominator_bits: c.denom().bits(),
            exact_bits: Some(c.numer().bits() + c.denom().bits()),
        }
    }

    /// Variable `index` on its own.
    pub(super) fn var(index: usize) -> Size {
        Size {
            shape: Shape::var(index),
            log_l1: 0.0,
            denominator: Some(BigInt::one()),
            denominator_bits: 1,
            exact_bits: None,
        }
    }

    /// Upper bound on the bits of any coefficient: of its numerator (at most
    /// `⌊log₂ Σ|nᵢ|⌋ + 1`) plus of the common denominator; exact for a
    /// constant.
    pub(super) fn coefficient_bits(&self) -> u64 {
        if let Some(bits) = self.exact_bits {
            return bits;
        }
        let numerator = if self.log_l1 == f64::NEG_INFINITY {
            0
        } else if self.log_l1.is_finite() && self.log_l1 < 1e18 {
            self.log_l1.max(0.0).floor() as u64 + 1
        } else {
            u64::MAX
        };
        numerator.saturating_add(self.denominator_bits)
    }

    /// `a ± b`: over `lcm(D_a, D_b)`, `Σ|n| ≤ Σ|n_a|·(D/D_a) + Σ|n_b|·(D/D_b)`.
    pub(super) fn add(&self, other: &Size) -> Size {
        let shape = self.shape.add(&other.shape);
        match (&self.denominator, &other.denominator) {
            (Some(da), Some(db)) => {
                let l = da.lcm(db);
                let log_l1 = log2_sum(self.log_l1 + log2_big(&(&l / da)), other.log_l1 + log2_big(&(&l / db)));
                let denominator_bits = l.bits();
                Size { shape, log_l1, denominator: Some(l), denominator_bits, exact_bits: None }
            }
            _ => Size {
                shape,
                log_l1: log2_sum(
                    self.log_l1 + other.denominator_bits as f64,
                    other.log_l1 + self.denominator_bits as f64,
                ),
                denominator: None,
                denominator_bits: self.denominator_bits.saturating_add(other.denominator_bits),
                exact_bits: None,
            },
        }
    }

    /// `a · b`: over `D_a·D_b`, `Σ|n| ≤ Σ|n_a| · Σ|n_b|`.
    pub(super) fn mul(&self, other: &Size) -> Size {
        let shape = self.shape.mul(&other.shape);
        let log_l1 = up(self.log_l1 + other.log_l1);
        let bits = self.denominator_bits.saturating_add(other.denominator_bits);
        let denominator = match (&self.denominator, &other.denominator) {
            (Some(da), Some(db)) if bits <= DENOMINATOR_CAP_BITS => Some(da * db),
            _ => None,
        };
        let denominator_bits = denominator.as_ref().map_or(bits, BigInt::bits);
        Size { shape, log_l1, denominator, denominator_bits, exact_bits: None }
    }

    /// `a^k`: over `D_a^k`, `Σ|n| ≤ (Σ|n_a|)^k`.
    pub(super) fn pow(&self, k: u32) -> Size {
        if k == 0 {
            return Size::exact(&BigRational::one());
        }
        let shape = self.shape.pow(k);
        let log_l1 = up(self.log_l1 * f64::from(k));
        let bits = self.denominator_bits.saturating_mul(u64::from(k));
        let denominator = match &self.denominator {
            Some(d) if bits <= DENOMINATOR_CAP_BITS => Some(Pow::pow(d, k)),
            _ => None,
        };
        let denominator_bits = denominator.as_ref().map_or(bits, BigInt::bits);
        Size { shape, log_l1, denominator, denominator_bits, exact_bits: None }
    }
}

/// The shape algebra: a formula evaluated into its bounds.
struct Shapes;

impl Algebra for Shapes {
    type Value = Shape;
    fn constant(&self, c: &BigRational) -> Shape {
        Shape::constant(c.is_zero())
    }
    fn var(&self, index: usize) -> Shape {
        Shape::var(index)
    }
    fn add(&self, a: &Shape, b: &Shape) -> Shape {
        a.add(b)
    }
    fn sub(&self, a: &Shape, b: &Shape) -> Shape {
        a.add(b)
    }
    fn mul(&self, a: &Shape, b: &Shape) -> Shape {
        a.mul(b)
    }
    fn neg(&self, a: &Shape) -> Shape {
        a.clone()
    }
    fn pow(&self, a: &Shape, k: u32) -> Shape {
        a.pow(k)
    }
}

/// The degree and term bounds of `f`.
pub(super) fn shapes(f: &Formula) -> Shape {
    f.evaluate(&Shapes)
}

/// The size algebra, with some variables standing for formulas of known size.
struct Sizes<'a> {
    defined: &'a [Option<Size>],
}

impl Algebra for Sizes<'_> {
    type Value = Size;
    fn constant(&self, c: &BigRational) -> Size {
        Size::exact(c)
    }
    fn var(&self, index: usize) -> Size {
        self.defined.get(index).cloned().flatten().unwrap_or_else(|| Size::var(index))
    }
    fn add(&self, a: &Size, b: &Size) -> Size {
        a.add(b)
    }
    fn sub(&self, a: &Size, b: &Size) -> Size {
        a.add(b)
    }
    fn mul(&self, a: &Size, b: &Size) -> Size {
        a.mul(b)
    }
    fn neg(&self, a: &Size) -> Size {
        a.clone()
    }
    fn pow(&self, a: &Size, k: u32) -> Size {
        a.pow(k)
    }
}

/// The bounds of `f`, with variable `i` standing for a formula of size
/// `defined[i]` where given.
pub(super) fn sizes(f: &Formula, defined: &[Option<Size>]) -> Size {
    f.evaluate(&Sizes { defined })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monomial_counts_are_binomials() {
        assert_eq!(monomials(0, 7), 1);
        assert_eq!(monomials(1, 1000), 1001);
        assert_eq!(monomials(2, 2), 6); // 1, x, y, x², xy, y²
        assert_eq!(monomials(6, 1000), 1_418_299_634_202_451); // C(1006, 6)
        assert_eq!(monomials(200, u32::MAX), u64::MAX);
    }

    #[test]
    fn logarithms_round_up() {
        assert!(log2_big(&BigInt::from(8)) > 3.0 && log2_big(&BigInt::from(8)) < 3.0 + 1e-6);
        assert!(log2_sum(10.0, 10.0) > 11.0);
        assert_eq!(log2_sum(5.0, f64::NEG_INFINITY), 5.0);
        assert_eq!(saturating_pow(6, 1000), u64::MAX);
        assert_eq!(saturating_pow(3, 4), 81);
    }

    #[test]
    fn coefficient_bounds_hold_for_a_binomial_power() {
        // (x + 1)^10: Σ|n| = 2^10, largest coefficient C(10, 5) = 252 (8 bits).
        let x = Size::var(0);
        let one = Size::exact(&BigRational::one());
        let p = x.add(&one).pow(10);
        assert_eq!(p.shape.degree, 10);
        assert_eq!(p.shape.terms, 11);
        assert_eq!(p.coefficient_bits(), 11 + 1);
    }

    #[test]
    fn huge_integers_have_tight_logarithms() {
        let m = BigInt::one() << 32766u32;
        let l = log2_big(&m);
        assert!((32766.0..32766.001).contains(&l), "{l}");
        let m3 = BigInt::from(3) << 5000u32;
        let l3 = log2_big(&m3);
        assert!(l3 >= 5000.0 + 3f64.log2() && l3 < 5001.6, "{l3}");
        assert_eq!(Size::exact(&BigRational::from_integer(m)).coefficient_bits(), 32767 + 1);
        assert_eq!(up(f64::NEG_INFINITY), f64::NEG_INFINITY);
    }

    #[test]
    fn long_sums_grow_the_bound_logarithmically() {
        let mut s = Size::var(0);
        for i in 1..1024 {
            s = s.add(&Size::var(i));
        }
        // Σ|n| = 1024 = 2^10: 11 bits, plus the denominator 1.
        assert_eq!(s.coefficient_bits(), 12);
    }

    #[test]
    fn sums_of_halves_keep_one_denominator() {
        let half = Size::exact(&BigRational::new(1.into(), 2.into()));
        let mut s = half.mul(&Size::var(0));
        for i in 1..100 {
            s = s.add(&half.mul(&Size::var(i)));
        }
        assert_eq!(s.denominator, Some(BigInt::from(2)));
        assert_eq!(s.shape.terms, 100);
    }
}
