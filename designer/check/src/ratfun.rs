//! Rational functions `num / den` over the certificate's ring.
//!
//! The **ring** is ℚ[x_0 … x_{n−1}] modulo the trig relations
//! `c² + s² − 1` of the declared pairs. Every polynomial the checker builds
//! is kept in trig normal form ([`Ring::reduce`]): products are reduced as
//! they are formed, sums and derivatives of reduced polynomials are already
//! reduced. So "zero in the ring" is "the reduced polynomial has no terms".
//!
//! A **rational function** is a pair of polynomials, kept *unreduced*: no
//! gcd is ever taken. The only normalisation is that a constant denominator
//! `c` is divided into the numerator, so polynomial-valued functions always
//! have denominator exactly `1`. Then
//!
//! - `a/b` is zero iff `a` is zero (the denominator is never zero),
//! - `a/b = c/d` iff `a·d − c·b` is zero (cross-multiplication),
//!
//! and identities hold as identities of rational functions, i.e. wherever
//! the denominators do not vanish. Denominators stay nonzero because the
//! ring is an integral domain (each `c² + s² − 1` is absolutely irreducible)
//! and every division checks its divisor.
//!
//! **Angles.** A pair may name its angle `θ`, itself a ring variable. The
//! derivative along `θ` is then the derivation `∂/∂θ + c·∂/∂s − s·∂/∂c`
//! (`cos′ = −sin`, `sin′ = cos`), which maps `c² + s² − 1` to `0` and so is
//! well defined on the ring: it is the derivative of `θ ↦ p(θ, cos θ, sin θ)`.
//!
//! **Substitution** of rational functions for variables outside the pairs
//! (and not angles) is a ring homomorphism that fixes `c` and `s`, so it too
//! is well defined on the ring ([`RatFun::subst`]).

use num_rational::BigRational;
use num_traits::{One, Zero};

use crate::Failure;
use crate::poly::Poly;

/// The certificate's ring: variable names and trig pairs `(c, s)`.
#[derive(Clone, Debug)]
pub struct Ring {
    /// The variable names; position `i` is variable `x_i`.
    pub names: Vec<String>,
    /// The trig pairs, as variable indices `(c, s)` with `c² + s² = 1`.
    pub trig: Vec<(usize, usize)>,
    /// The named angles, as variable indices `(θ, c, s)` of a pair.
    pub angles: Vec<(usize, usize, usize)>,
}

impl Ring {
    /// The number of variables.
    pub fn nvars(&self) -> usize {
        self.names.len()
    }

    /// The index of a variable name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Is variable `i` one of a trig pair?
    pub fn is_trig(&self, i: usize) -> bool {
        self.trig.iter().any(|&(c, s)| c == i || s == i)
    }

    /// Is variable `i` the angle of a pair?
    pub fn is_angle(&self, i: usize) -> bool {
        self.angles.iter().any(|&(t, _, _)| t == i)
    }

    /// `∂p/∂x_i`, or the derivative along the angle `x_i = θ`:
    /// `∂p/∂θ + c·∂p/∂s − s·∂p/∂c` (in normal form when `p` is).
    pub fn deriv(&self, p: &Poly, i: usize) -> Result<Poly, Failure> {
        let Some(&(_, c, s)) = self.angles.iter().find(|&&(t, _, _)| t == i) else {
            return Ok(p.deriv(i));
        };
        let n = self.nvars();
        let along = self.mul(&Poly::var(n, c), &p.deriv(s))?.sub(&self.mul(&Poly::var(n, s), &p.deriv(c))?)?;
        p.deriv(i).add(&along)
    }

    /// The trig normal form of `p`.
    pub fn reduce(&self, p: Poly) -> Result<Poly, Failure> {
        self.trig.iter().try_fold(p, |p, &(c, s)| p.trig_reduce(c, s))
    }

    /// The product, in normal form.
    pub fn mul(&self, a: &Poly, b: &Poly) -> Result<Poly, Failure> {
        self.reduce(a.mul(b)?)
    }

    /// A polynomial for a message: written out, cut at 200 characters.
    pub fn show(&self, p: &Poly) -> String {
        let text = p.display(&self.names);
        match text.char_indices().nth(200) {
            Some((cut, _)) => format!("{}… ({} terms)", &text[..cut], p.terms().count()),
            None => text,
        }
    }
}

/// A rational function `num / den`; `den` is never zero.
#[derive(Clone, Debug)]
pub struct RatFun {
    /// The numerator.
    pub num: Poly,
    /// The denominator (exactly `1` for a polynomial).
    pub den: Poly,
}

impl RatFun {
    /// `num / den`, dividing a constant denominator into the numerator.
    /// The caller guarantees `den ≠ 0`.
    pub fn new(num: Poly, den: Poly) -> RatFun {
        match den.constant_value() {
            Some(c) if !c.is_zero() => {
                let one = Poly::constant(den.nvars(), BigRational::one());
                RatFun { num: num.scale(&c.recip()), den: one }
            }
            _ => RatFun { num, den },
        }
    }

    /// The polynomial `p` as a rational function.
    pub fn poly(p: Poly) -> RatFun {
        let den = Poly::constant(p.nvars(), BigRational::one());
        RatFun { num: p, den }
    }

    /// The constant `c` in `nvars` variables.
    pub fn constant(nvars: usize, c: BigRational) -> RatFun {
        RatFun::poly(Poly::constant(nvars, c))
    }

    /// The numerator if this is a polynomial (denominator `1`).
    pub fn as_poly(&self) -> Option<&Poly> {
        (self.den.constant_value() == Some(BigRational::one())).then_some(&self.num)
    }

    /// Is this the zero function? (The numerator is reduced again first.)
    pub fn is_zero(&self, ring: &Ring) -> Result<bool, Failure> {
        Ok(ring.reduce(self.num.clone())?.is_zero())
    }

    /// `−self`.
    pub fn neg(&self) -> RatFun {
        RatFun { num: self.num.neg(), den: self.den.clone() }
    }

    /// `self + other`; equal denominators are kept, others multiplied.
    pub fn add(&self, other: &RatFun, ring: &Ring) -> Result<RatFun, Failure> {
        if self.den == other.den {
            return Ok(RatFun::new(self.num.add(&other.num)?, self.den.clone()));
        }
        let num = ring.mul(&self.num, &other.den)?.add(&ring.mul(&other.num, &self.den)?)?;
        Ok(RatFun::new(num, ring.mul(&self.den, &other.den)?))
    }

    /// `self − other`.
    pub fn sub(&self, other: &RatFun, ring: &Ring) -> Result<RatFun, Failure> {
        self.add(&other.neg(), ring)
    }

    /// `self · other`.
    pub fn mul(&self, other: &RatFun, ring: &Ring) -> Result<RatFun, Failure> {
        let num = ring.mul(&self.num, &other.num)?;
        Ok(RatFun::new(num, ring.mul(&self.den, &other.den)?))
    }

    /// `self / other`; a zero divisor is a failure of the statement.
    pub fn div(&self, other: &RatFun, ring: &Ring) -> Result<RatFun, Failure> {
        if other.is_zero(ring)? {
            return Err(Failure::Fails("division by zero".to_string()));
        }
        let num = ring.mul(&self.num, &other.den)?;
        Ok(RatFun::new(num, ring.mul(&self.den, &other.num)?))
    }

    /// `self^k` by repeated squaring.
    pub fn pow(&self, k: u32, ring: &Ring) -> Result<RatFun, Failure> {
        let mut result = RatFun::constant(ring.nvars(), BigRational::one());
        let mut base = self.clone();
        let mut k = k;
        while k > 0 {
            if k % 2 == 1 {
                result = result.mul(&base, ring)?;
            }
            k /= 2;
            if k > 0 {
                base = base.mul(&base, ring)?;
            }
        }
        Ok(result)
    }

    /// `∂self/∂x_i` ([`Ring::deriv`]) by the quotient rule `(a′b − ab′)/b²`
    /// (just `a′` when the denominator is `1`). Only for variables outside
    /// trig pairs, where differentiation respects the relations.
    pub fn deriv(&self, i: usize, ring: &Ring) -> Result<RatFun, Failure> {
        if self.as_poly().is_some() {
            return Ok(RatFun::poly(ring.deriv(&self.num, i)?));
        }
        let top = ring.mul(&ring.deriv(&self.num, i)?, &self.den)?;
        let top = top.sub(&ring.mul(&self.num, &ring.deriv(&self.den, i)?)?)?;
        Ok(RatFun::new(top, ring.mul(&self.den, &self.den)?))
    }

    /// `self` with `images[i]` put for every variable `x_i` that has one, all
    /// at once: with `a(r) = a′/A` and `b(r) = b′/B` over the common
    /// denominators of [`subst_poly`], `(a/b)(r) = (a′·B²)/(b′·A·B)`. The
    /// extra `B` keeps every image's denominator in the result's, so that a
    /// nonzero denominator still means every part has a value (a
    /// counterexample point cannot sit on a pole of an image). A denominator
    /// the substitution makes zero fails. The caller guarantees no trig
    /// variable or angle has an image.
    pub fn subst(&self, images: &[Option<RatFun>], ring: &Ring) -> Result<RatFun, Failure> {
        let (a, a_den) = subst_poly(&self.num, images, ring)?;
        let (b, b_den) = subst_poly(&self.den, images, ring)?;
        let den = ring.mul(&ring.mul(&b, &a_den)?, &b_den)?;
        if den.is_zero() {
            return Err(Failure::Fails("the substitution makes a denominator zero".to_string()));
        }
        Ok(RatFun::new(ring.mul(&ring.mul(&a, &b_den)?, &b_den)?, den))
    }

    /// The numerator of `self − other` over a common denominator:
    /// `a·d − c·b`. Zero exactly when the two functions are equal.
    pub fn residual(&self, other: &RatFun, ring: &Ring) -> Result<Poly, Failure> {
        if self.den == other.den {
            return ring.reduce(self.num.sub(&other.num)?);
        }
        let ad = ring.mul(&self.num, &other.den)?;
        ring.reduce(ad.sub(&ring.mul(&other.num, &self.den)?)?)
    }
}

/// The largest degree of a variable that a substitution replaces (the
/// limit of `pow`'s exponent: each power of the image is built).
pub const MAX_SUBST_DEGREE: u32 = 64;

/// `p` with `x_i := n_i/d_i` for each image: the numerator and the common
/// denominator `Π d_i^(deg_i p)`, where a term `m·Π x_i^(e_i)` contributes
/// `m·Π n_i^(e_i)·d_i^(deg_i − e_i)`. Terms are grouped by their exponents of
/// the substituted variables first, so each group costs one product.
fn subst_poly(p: &Poly, images: &[Option<RatFun>], ring: &Ring) -> Result<(Poly, Poly), Failure> {
    let n = ring.nvars();
    let moved: Vec<usize> = (0..n).filter(|&i| images.get(i).is_some_and(Option::is_some) && p.uses(i)).collect();
    let one = Poly::constant(n, BigRational::one());
    if moved.is_empty() {
        return Ok((p.clone(), one));
    }
    let degree = |i: usize| p.terms().map(|(m, _)| m[i]).max().unwrap_or(0);
    // the powers of each image are built one by one: as `pow`'s, at most 64 of them
    if let Some(&i) = moved.iter().find(|&&i| degree(i) > MAX_SUBST_DEGREE) {
        return Err(crate::poly::limit(format!(
            "substituting for {}, of degree {} (at most {MAX_SUBST_DEGREE})",
            ring.names[i],
            degree(i)
        )));
    }
    // powers[k][e] = (n_i^e, d_i^e) for the k-th moved variable i
    let mut powers = Vec::with_capacity(moved.len());
    for &i in &moved {
        let image = images[i].as_ref().expect("a moved variable has an image");
        let mut row = vec![(one.clone(), one.clone())];
        for e in 1..=degree(i) as usize {
            let (pn, pd) = &row[e - 1];
            row.push((ring.mul(pn, &image.num)?, ring.mul(pd, &image.den)?));
        }
        powers.push(row);
    }
    // each group's terms collected, then summed once (`from_terms`): linear, not quadratic
    let mut groups: std::collections::BTreeMap<Vec<u32>, Vec<(BigRational, Vec<u32>)>> =
        std::collections::BTreeMap::new();
    for (m, c) in p.terms() {
        let key: Vec<u32> = moved.iter().map(|&i| m[i]).collect();
        let mut rest = m.clone();
        for &i in &moved {
            rest[i] = 0;
        }
        groups.entry(key).or_default().push((c.clone(), rest));
    }
    let mut products = Vec::with_capacity(groups.len());
    for (key, rest) in groups {
        let mut product = Poly::from_terms(n, rest)?;
        for (k, &e) in key.iter().enumerate() {
            let top = powers[k].len() - 1;
            for factor in [&powers[k][e as usize].0, &powers[k][top - e as usize].1] {
                if factor.constant_value() != Some(BigRational::one()) {
                    product = ring.mul(&product, factor)?;
                }
            }
        }
        products.push(product);
    }
    let all = products.iter().flat_map(|q| q.terms().map(|(m, c)| (c.clone(), m.clone())));
    let num = Poly::from_terms(n, all)?;
    let den = powers.iter().try_fold(one, |acc, row| ring.mul(&acc, &row[row.len() - 1].1))?;
    Ok((num, den))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::parse_rational;

    fn ring() -> Ring {
        Ring { names: vec!["x".into(), "c".into(), "s".into()], trig: vec![(1, 2)], angles: vec![] }
    }

    fn p(terms: &[(&str, [u32; 3])]) -> Poly {
        Poly::from_terms(3, terms.iter().map(|(c, m)| (parse_rational(c).unwrap(), m.to_vec()))).unwrap()
    }

    #[test]
    fn quotient_rule_and_cross_multiplication() {
        let r = ring();
        // d/dx (1/x) = -1/x^2
        let inv = RatFun::new(p(&[("1", [0, 0, 0])]), p(&[("1", [1, 0, 0])]));
        let d = inv.deriv(0, &r).unwrap();
        let want = RatFun::new(p(&[("-1", [0, 0, 0])]), p(&[("1", [2, 0, 0])]));
        assert!(d.residual(&want, &r).unwrap().is_zero());
        // x^2/x = x, but x^2/x != 2x
        let x2x = RatFun::new(p(&[("1", [2, 0, 0])]), p(&[("1", [1, 0, 0])]));
        assert!(x2x.residual(&RatFun::poly(p(&[("1", [1, 0, 0])])), &r).unwrap().is_zero());
        assert!(!x2x.residual(&RatFun::poly(p(&[("2", [1, 0, 0])])), &r).unwrap().is_zero());
    }

    #[test]
    fn constant_denominators_are_divided_in_and_zero_divisors_refused() {
        let r = ring();
        let half_x = RatFun::new(p(&[("1", [1, 0, 0])]), p(&[("2", [0, 0, 0])]));
        assert_eq!(half_x.as_poly(), Some(&p(&[("1/2", [1, 0, 0])])));
        // c^2 + s^2 - 1 is zero in the ring, so dividing by it is refused.
        let circle = RatFun::poly(p(&[("1", [0, 2, 0]), ("1", [0, 0, 2]), ("-1", [0, 0, 0])]));
        assert!(circle.is_zero(&r).unwrap());
        assert!(matches!(half_x.div(&circle, &r), Err(Failure::Fails(_))));
    }

    #[test]
    fn the_derivative_along_an_angle_is_the_chain_rule() {
        // ring t, c, s with c = cos t, s = sin t
        let r = Ring { names: vec!["t".into(), "c".into(), "s".into()], trig: vec![(1, 2)], angles: vec![(0, 1, 2)] };
        // d/dt (t·c) = c − t·s; d/dt (s/c) = 1/c² (the derivative of tan)
        let tc = RatFun::poly(p(&[("1", [1, 1, 0])]));
        let want = RatFun::poly(p(&[("1", [0, 1, 0]), ("-1", [1, 0, 1])]));
        assert!(tc.deriv(0, &r).unwrap().residual(&want, &r).unwrap().is_zero());
        let tan = RatFun::new(p(&[("1", [0, 0, 1])]), p(&[("1", [0, 1, 0])]));
        let sec2 = RatFun::new(p(&[("1", [0, 0, 0])]), p(&[("1", [0, 2, 0])]));
        assert!(tan.deriv(0, &r).unwrap().residual(&sec2, &r).unwrap().is_zero());
        assert!(!tan.deriv(0, &r).unwrap().residual(&tan, &r).unwrap().is_zero());
        // c² + s², which is 1, has derivative 0
        let unit = RatFun::poly(r.reduce(p(&[("1", [0, 2, 0]), ("1", [0, 0, 2])])).unwrap());
        assert!(unit.deriv(0, &r).unwrap().is_zero(&r).unwrap());
    }

    #[test]
    fn substitution_is_a_homomorphism_and_refuses_a_zero_denominator() {
        let r = ring();
        // f = (x² + c)/(x − s); x := 1/(c + 2)
        let f = RatFun::new(p(&[("1", [2, 0, 0]), ("1", [0, 1, 0])]), p(&[("1", [1, 0, 0]), ("-1", [0, 0, 1])]));
        let image = RatFun::new(p(&[("1", [0, 0, 0])]), p(&[("1", [0, 1, 0]), ("2", [0, 0, 0])]));
        let images = [Some(image.clone()), None, None];
        let got = f.subst(&images, &r).unwrap();
        // the same by arithmetic: (image² + c)/(image − s)
        let c = RatFun::poly(p(&[("1", [0, 1, 0])]));
        let s = RatFun::poly(p(&[("1", [0, 0, 1])]));
        let want = image.mul(&image, &r).unwrap().add(&c, &r).unwrap().div(&image.sub(&s, &r).unwrap(), &r).unwrap();
        assert!(got.residual(&want, &r).unwrap().is_zero());
        assert!(!got.residual(&f, &r).unwrap().is_zero());
        // x := s makes x − s zero
        let zero_den = [Some(s.clone()), None, None];
        assert!(matches!(f.subst(&zero_den, &r), Err(Failure::Fails(_))));
        // 1/x at x := 1/c² is c², but its denominator keeps the pole of the image at c = 0
        let inv = RatFun::new(p(&[("1", [0, 0, 0])]), p(&[("1", [1, 0, 0])]));
        let pole = [Some(RatFun::new(p(&[("1", [0, 0, 0])]), p(&[("1", [0, 2, 0])]))), None, None];
        let at = inv.subst(&pole, &r).unwrap();
        assert!(at.residual(&RatFun::poly(p(&[("1", [0, 2, 0])])), &r).unwrap().is_zero());
        let origin = [BigRational::zero(), BigRational::zero(), BigRational::one()];
        assert!(at.den.eval(&origin).unwrap().is_zero(), "the pole is visible");
        // x^65 is beyond the limit of the powers built
        let high = RatFun::poly(p(&[("1", [65, 0, 0])]));
        assert!(matches!(high.subst(&images, &r), Err(Failure::Malformed(m)) if m.starts_with("limit exceeded")));
    }

    #[test]
    fn sums_products_and_powers_agree() {
        let r = ring();
        let a = RatFun::new(p(&[("1", [1, 1, 0])]), p(&[("1", [1, 0, 0]), ("1", [0, 0, 0])]));
        let b = RatFun::new(p(&[("3", [0, 0, 1])]), p(&[("1", [0, 0, 0]), ("-1", [2, 0, 0])]));
        // (a + b)^2 = a^2 + 2ab + b^2
        let lhs = a.add(&b, &r).unwrap().pow(2, &r).unwrap();
        let two = RatFun::constant(3, parse_rational("2").unwrap());
        let rhs = a.mul(&a, &r).unwrap();
        let rhs = rhs.add(&two.mul(&a, &r).unwrap().mul(&b, &r).unwrap(), &r).unwrap();
        let rhs = rhs.add(&b.mul(&b, &r).unwrap(), &r).unwrap();
        assert!(lhs.residual(&rhs, &r).unwrap().is_zero());
        // (a / b) * b = a
        let back = a.div(&b, &r).unwrap().mul(&b, &r).unwrap();
        assert!(back.residual(&a, &r).unwrap().is_zero());
        assert!(!back.residual(&b, &r).unwrap().is_zero());
    }
}
