//! Exact polynomial algebra over ℚ, on top of Symbolica.
//!
//! Every quantity of the design is a polynomial in the state `x1..xn` and the
//! tuning parameters (`gamma`, `beta`) with rational coefficients. A
//! [`Ring`] fixes the variables once so that every [`Poly`] of a design shares
//! one variable map, and an identity such as the matching PDE is checked by
//! asking whether a polynomial *is the zero polynomial* — an exact test, with no
//! sampling and no floating point.

pub mod matrix;
pub mod sign;

use std::sync::Arc;

use symbolica::atom::Symbol;
pub use symbolica::domains::rational::Rational;
use symbolica::domains::rational::{Q, RationalField};
use symbolica::poly::PolyVariable;
use symbolica::poly::polynomial::MultivariatePolynomial;
use symbolica::symbol;

pub use matrix::PolyMatrix;

/// A polynomial with rational coefficients over the variables of a [`Ring`].
pub type Poly = MultivariatePolynomial<RationalField, u16>;

/// What is known about the sign of a parameter of the design.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Assumption {
    /// The parameter is strictly positive (e.g. `gamma > 0`).
    Positive,
    /// The parameter is nonnegative (e.g. `beta >= 0`).
    Nonnegative,
}

impl Assumption {
    /// The relation in ASCII, as the JSON report and the C header write it:
    /// `> 0` or `>= 0`.
    pub fn relation(self) -> &'static str {
        match self {
            Assumption::Positive => "> 0",
            Assumption::Nonnegative => ">= 0",
        }
    }
}

/// A named tuning parameter of the design and its declared sign.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Parameter {
    /// The name used in reports and in generated code (`gamma`).
    pub name: String,
    /// The name in the paper's notation (`γ`).
    pub math: String,
    /// Its declared sign.
    pub assumption: Assumption,
    /// What it does, for the generated `Params` docs.
    pub doc: String,
}

impl Parameter {
    /// A parameter with the conventional math name of `name` (`gamma` → `γ`).
    pub fn new(name: &str, assumption: Assumption, doc: &str) -> Parameter {
        Parameter {
            name: name.to_string(),
            math: greek(name).unwrap_or(name).to_string(),
            assumption,
            doc: doc.to_string(),
        }
    }
}

/// The Greek letter a parameter name spells, if it spells one.
pub fn greek(name: &str) -> Option<&'static str> {
    const LETTERS: [(&str, &str); 24] = [
        ("alpha", "α"),
        ("beta", "β"),
        ("gamma", "γ"),
        ("delta", "δ"),
        ("epsilon", "ε"),
        ("zeta", "ζ"),
        ("eta", "η"),
        ("theta", "θ"),
        ("iota", "ι"),
        ("kappa", "κ"),
        ("lambda", "λ"),
        ("mu", "μ"),
        ("nu", "ν"),
        ("xi", "ξ"),
        ("omicron", "ο"),
        ("pi", "π"),
        ("rho", "ρ"),
        ("sigma", "σ"),
        ("tau", "τ"),
        ("upsilon", "υ"),
        ("phi", "φ"),
        ("chi", "χ"),
        ("psi", "ψ"),
        ("omega", "ω"),
    ];
    LETTERS.iter().find(|(n, _)| *n == name).map(|(_, g)| *g)
}

/// The variables of a design: the state coordinates followed by the parameters.
///
/// Variable `i < n` is the `i`-th state coordinate (`x(i+1)` in the chained
/// form); variable `n + k` is the `k`-th parameter.
#[derive(Clone, Debug)]
pub struct Ring {
    nstate: usize,
    parameters: Vec<Parameter>,
    names: Vec<String>,
    vars: Arc<Vec<PolyVariable>>,
}

impl Ring {
    /// A ring over the named state coordinates and the given parameters.
    pub fn new(states: Vec<String>, parameters: Vec<Parameter>) -> Ring {
        let nstate = states.len();
        let mut names = states;
        names.extend(parameters.iter().map(|p| p.name.clone()));
        let vars = names.iter().map(|name| PolyVariable::Symbol(Self::symbol(name))).collect();
        Ring { nstate, parameters, names, vars: Arc::new(vars) }
    }

    /// The ring of the chained-form design: `x1..xn`, `gamma > 0`, `beta >= 0`.
    pub fn chained(nstate: usize) -> Ring {
        Ring::new((1..=nstate).map(|i| format!("x{i}")).collect(), chained_parameters())
    }

    fn symbol(name: &str) -> Symbol {
        symbol!(name)
    }

    /// Number of state coordinates `n`.
    pub fn nstate(&self) -> usize {
        self.nstate
    }

    /// Total number of variables (state and parameters).
    pub fn nvars(&self) -> usize {
        self.names.len()
    }

    /// The parameters, in variable order after the state.
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }

    /// Name of variable `i` (`x3`, `gamma`).
    pub fn name(&self, i: usize) -> &str {
        &self.names[i]
    }

    /// Name of variable `i` in the paper's notation (`x3`, `γ`).
    pub fn math_name(&self, i: usize) -> &str {
        match i.checked_sub(self.nstate) {
            Some(k) => &self.parameters[k].math,
            None => &self.names[i],
        }
    }

    /// The time derivative of state coordinate `i` in the paper's notation
    /// (`ẋ3`, `ż1`): a dot over the first letter.
    pub fn dot(&self, i: usize) -> String {
        dotted(&self.names[i])
    }

    /// All variable names in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Index of the parameter called `name`.
    pub fn parameter_index(&self, name: &str) -> Option<usize> {
        self.parameters.iter().position(|p| p.name == name).map(|k| self.nstate + k)
    }

    /// The sign assumption on variable `i`, if it is a parameter.
    pub fn assumption(&self, i: usize) -> Option<Assumption> {
        i.checked_sub(self.nstate).map(|k| self.parameters[k].assumption)
    }

    /// The shared Symbolica variable map.
    pub fn variables(&self) -> &Arc<Vec<PolyVariable>> {
        &self.vars
    }

    /// The zero polynomial.
    pub fn zero(&self) -> Poly {
        Poly::new(&Q, None, self.vars.clone())
    }

    /// The constant polynomial `c`.
    pub fn constant(&self, c: Rational) -> Poly {
        self.zero().constant(c)
    }

    /// The constant polynomial `num/den`.
    pub fn rational(&self, num: i64, den: i64) -> Poly {
        self.constant((num, den).into())
    }

    /// The polynomial consisting of variable `i` alone.
    pub fn var(&self, i: usize) -> Poly {
        let mut exponents = vec![0u16; self.nvars()];
        exponents[i] = 1;
        self.zero().monomial(Rational::one(), exponents)
    }

    /// The state coordinate `x_k`, **1-based** as in the paper (`x(1)` is `x1`).
    pub fn x(&self, k: usize) -> Poly {
        assert!(k >= 1 && k <= self.nstate, "state coordinate x{k} out of range");
        self.var(k - 1)
    }

    /// The parameter called `name`.
    pub fn param(&self, name: &str) -> Poly {
        let i = self.parameter_index(name).expect("unknown parameter");
        self.var(i)
    }
}

/// `γ > 0` and `β ≥ 0` of Propositions 2 and 4.
pub fn chained_parameters() -> Vec<Parameter> {
    vec![
        Parameter::new("gamma", Assumption::Positive, "`γ > 0`: gain of the energy pumping-and-damping term."),
        Parameter::new(
            "beta",
            Assumption::Nonnegative,
            "`β ≥ 0`: target level of `H_ℓ`; `β = 0` regulates the state to the origin.",
        ),
    ]
}

/// The largest exponent Symbolica's polynomials can hold (`u16` exponents).
///
/// An exponent that would pass it is never formed: [`mul`] and [`compose`]
/// check the degree of every product before computing it and stop the design
/// with [`LimitExceeded`] instead (Symbolica itself would wrap the exponent
/// around silently, turning `x^(a+b)` into `x^(a+b−65536)`).
pub const MAX_EXPONENT: u32 = u16::MAX as u32;

pub use crate::error::LimitExceeded;

/// The largest exponent of each variable in `p` (its degree in each variable).
pub fn degrees(p: &Poly) -> Vec<u32> {
    let mut d = vec![0u32; p.nvars()];
    for t in p.into_iter() {
        for (m, &e) in d.iter_mut().zip(t.exponents) {
            *m = (*m).max(u32::from(e));
        }
    }
    d
}

/// Stops the design with [`LimitExceeded`] if some variable's degree in `a · b`
/// (the sum of its degrees in `a` and `b`: exact over ℚ) passes [`MAX_EXPONENT`].
fn check_product(a: &Poly, b: &Poly) {
    let (da, db) = (degrees(a), degrees(b));
    if let Some(v) = (0..da.len()).find(|&v| da[v] + db[v] > MAX_EXPONENT) {
        exceeded(format!(
            "a polynomial of the design would have degree {} in {} (the exact arithmetic holds exponents up to {MAX_EXPONENT}); lower the degrees of the spec's expressions",
            da[v] + db[v],
            a.variables()[v]
        ));
    }
}

/// Unwinds out of the symbolic job with [`LimitExceeded`] (see there).
pub fn exceeded(message: String) -> ! {
    std::panic::resume_unwind(Box::new(LimitExceeded { message }))
}

/// `a · b`, with every exponent of the product checked against
/// [`MAX_EXPONENT`] before it is formed.
pub fn mul(a: &Poly, b: &Poly) -> Poly {
    if a.is_zero() || b.is_zero() {
        return a.zero();
    }
    check_product(a, b);
    crate::work_counters::add_algebra_terms(a.nterms() * b.nterms());
    a * b
}

/// `a + b`.
pub fn add(a: &Poly, b: &Poly) -> Poly {
    if b.is_zero() {
        return a.clone();
    }
    if a.is_zero() {
        return b.clone();
    }
    crate::work_counters::add_algebra_terms(a.nterms() + b.nterms());
    a + b
}

/// `a - b`.
pub fn sub(a: &Poly, b: &Poly) -> Poly {
    if b.is_zero() {
        return a.clone();
    }
    crate::work_counters::add_algebra_terms(a.nterms() + b.nterms());
    a - b
}

/// The rational `c` with `a = c·b`, when there is one (`0` for `a = 0`;
/// none for `b = 0 ≠ a`).
pub fn ratio(a: &Poly, b: &Poly) -> Option<Rational> {
    if a.is_zero() {
        return Some(Rational::zero());
    }
    if b.is_zero() || a.nterms() != b.nterms() {
        return None;
    }
    let c = a.lcoeff().clone() / b.lcoeff().clone();
    (a - &b.clone().mul_coeff(c.clone())).is_zero().then_some(c)
}

/// `-a`.
pub fn neg(a: &Poly) -> Poly {
    -a.clone()
}

/// `c · a` for a rational constant `c`.
pub fn scale(a: &Poly, c: &Rational) -> Poly {
    if c.is_zero() {
        return a.zero();
    }
    a.clone().mul_coeff(c.clone())
}

/// `p` with each ring variable `v` replaced by the polynomial `images[v]`
/// (all `images` over one target ring): composition `p ∘ images`.
pub fn compose(p: &Poly, images: &[Poly]) -> Poly {
    assert_eq!(images.len(), p.nvars(), "one image per variable");
    let zero = images.first().map(Poly::zero).expect("at least one variable");
    let mut powers: Vec<Vec<Poly>> = images.iter().map(|q| vec![q.one(), q.clone()]).collect();
    let mut out = zero.clone();
    for t in p.into_iter() {
        let mut term = zero.constant(t.coefficient.clone());
        for (v, &e) in t.exponents.iter().enumerate() {
            if e == 0 {
                continue;
            }
            let e = usize::from(e);
            while powers[v].len() <= e {
                let next = mul(&powers[v][powers[v].len() - 1], &images[v]);
                powers[v].push(next);
            }
            term = mul(&term, &powers[v][e]);
        }
        out = add(&out, &term);
    }
    out
}

/// `r` as a `num-rational` big rational, exactly (the notation layer and the
/// independent cross-check compute with those, not with Symbolica's numbers).
pub fn to_big(r: &Rational) -> num_rational::BigRational {
    use num_bigint::BigInt;
    match (r.numerator().to_i64(), r.denominator().to_i64()) {
        (Some(n), Some(d)) => num_rational::BigRational::new_raw(BigInt::from(n), BigInt::from(d)),
        _ => r.to_string().parse().expect("a Symbolica rational prints as num/den"),
    }
}

/// `r` as Symbolica's rational, exactly: numerator and denominator assembled
/// from base-2³² digits with exact rational arithmetic.
pub fn from_big(r: &num_rational::BigRational) -> Rational {
    let integer = |n: &num_bigint::BigInt| {
        let (sign, digits) = n.to_u32_digits();
        let base = Rational::from(1i64 << 32);
        let magnitude =
            digits.iter().rev().fold(Rational::zero(), |acc, &d| &(&acc * &base) + &Rational::from(i64::from(d)));
        if sign == num_bigint::Sign::Minus { -magnitude } else { magnitude }
    };
    &integer(r.numer()) / &integer(r.denom())
}

/// The value of `p` at an exact rational point (one value per ring variable).
pub fn eval(p: &Poly, point: &[Rational]) -> Rational {
    p.replace_all(point)
}

/// `name` with a dot over its first letter (`x3` → `ẋ3`).
pub fn dotted(name: &str) -> String {
    let mut chars = name.chars();
    let Some(first) = chars.next() else { return String::new() };
    let rest: String = chars.collect();
    let precomposed = match first {
        'x' => Some('ẋ'),
        'y' => Some('ẏ'),
        'z' => Some('ż'),
        'w' => Some('ẇ'),
        _ => None,
    };
    match precomposed {
        Some(c) => format!("{c}{rest}"),
        None => format!("{first}\u{307}{rest}"),
    }
}

/// `base` raised to `exp`, with a superscript exponent (`x2²`, `γ`).
pub fn power(base: &str, exp: u32) -> String {
    if exp == 1 {
        return base.to_string();
    }
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let sup: String = exp.to_string().chars().map(|c| DIGITS[c as usize - '0' as usize]).collect();
    format!("{base}{sup}")
}

/// Renders `p` for a human, cutting it after `max_terms` terms.
pub fn display(p: &Poly, max_terms: usize) -> String {
    if p.nterms() <= max_terms {
        return p.to_string();
    }
    let mut head = p.zero();
    for (i, term) in p.into_iter().enumerate() {
        if i == max_terms {
            break;
        }
        head.append_monomial(term.coefficient.clone(), term.exponents);
    }
    format!("{head} + … ({} more terms)", p.nterms() - max_terms)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_variables_follow_the_paper() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(4);
            assert_eq!(ring.names(), ["x1", "x2", "x3", "x4", "gamma", "beta"]);
            assert_eq!(ring.assumption(4), Some(Assumption::Positive));
            assert_eq!(ring.assumption(3), None);
            assert_eq!(ring.x(3).to_string(), "x3");
        });
    }

    #[test]
    fn arithmetic_is_exact() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(3);
            let half = Rational::from((1, 2));
            let p = scale(&mul(&ring.x(1), &ring.x(1)), &half);
            let twice = add(&p, &p);
            assert_eq!(sub(&twice, &mul(&ring.x(1), &ring.x(1))), ring.zero());
            let point: Vec<Rational> = [3, 0, 0, 1, 0].iter().map(|&v| Rational::from(v)).collect();
            assert_eq!(eval(&p, &point), Rational::from((9, 2)));
        });
    }

    #[test]
    fn composition_substitutes_polynomials() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(3);
            // p = x1·x2 + x3 with x1 → x2 + x3, x2 → x2, x3 → 1, γ, β fixed.
            let p = add(&mul(&ring.x(1), &ring.x(2)), &ring.x(3));
            let images = vec![add(&ring.x(2), &ring.x(3)), ring.x(2), ring.rational(1, 1), ring.var(3), ring.var(4)];
            let expected = add(&add(&mul(&ring.x(2), &ring.x(2)), &mul(&ring.x(3), &ring.x(2))), &ring.rational(1, 1));
            assert_eq!(compose(&p, &images), expected);
        });
    }

    #[test]
    fn display_truncates_long_polynomials() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(5);
            let mut p = ring.zero();
            for k in 1..=5 {
                p = add(&p, &ring.x(k));
            }
            let shown = display(&p, 2);
            assert!(shown.contains("3 more terms"), "{shown}");
        });
    }
}
