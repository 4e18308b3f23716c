//! Sound sign certificates for polynomials and polynomial matrices.
//!
//! A claim such as `R_0(x) ⪰ 0` must hold for *every* state and every admissible
//! parameter value. The checks here only answer "nonnegative" with a proof that
//! a reader can re-check by hand:
//!
//! - `p = c · m(x) · Π hᵢ^{kᵢ} · r(x)` where `c > 0` is a rational constant,
//!   `m` a monomial whose state exponents are all even (parameter exponents may
//!   be odd, parameters being declared `> 0` or `≥ 0`), each `hᵢ` a named design
//!   quantity that divides `p` exactly and appears with an even power (or is
//!   itself proven nonnegative), and `r` a sum of terms each with a positive
//!   coefficient and such a monomial;
//! - a symmetric matrix is positive semidefinite when, after dropping the rows
//!   and columns that are identically zero, it is diagonal with nonnegative
//!   entries, or (up to 4 × 4) all its principal minors are nonnegative.
//!
//! When these structural arguments do not apply, a **sum of squares** is
//! tried ([`designer_sos`]): a Gram matrix proposed numerically, rounded,
//! projected back onto `p = mᵀGm` exactly and checked `⪰ 0` by an exact
//! LDLᵀ; the proof printed is `p = Σ d_k·(q_k)²` (for a matrix, the same for
//! `yᵀM(x)y`). It treats the parameters as real variables, so a proof holds
//! for every parameter value, admissible or not. When the claim needs the
//! parameters' signs, the polynomial is grouped by monomials of the
//! parameters (each `≥ 0` by the declared signs) and each group, a polynomial
//! of the state, proven nonnegative alone (`by_parameter_monomials`).
//!
//! Anything else is *not proven* — never "holds". A claim is reported as
//! *failing* only with a witness: an exact rational point where the quantity is
//! negative.

use symbolica::domains::rational::Rational;

use crate::algebra::{Assumption, Poly, PolyMatrix, Ring, eval, power};

/// The sign of a quantity, as far as it can be shown.
#[derive(Clone, Debug, PartialEq)]
pub enum Sign {
    /// Nonnegative everywhere, with the argument.
    Nonnegative(String),
    /// Negative at an exact point: the counterexample.
    Negative(Witness),
    /// Neither proven nor refuted.
    Unknown(String),
}

/// A point (state and parameters, exact rationals) where a quantity is negative.
#[derive(Clone, Debug, PartialEq)]
pub struct Witness {
    /// The nonzero coordinates of the point, by name.
    pub point: Vec<(String, String)>,
    /// The value at that point.
    pub value: String,
}

impl std::fmt::Display for Witness {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let point: Vec<String> = self.point.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        if point.is_empty() {
            return write!(f, "{} everywhere", self.value);
        }
        write!(f, "{} at {}", self.value, point.join(", "))
    }
}

/// Proves `p ≥ 0` for all states and admissible parameters, or finds a point
/// where `p < 0`. `hints` are design quantities (e.g. `Hs`) to try as factors.
pub fn nonnegative(p: &Poly, ring: &Ring, hints: &[(&str, &Poly)]) -> Sign {
    match prove_nonnegative(p, ring, hints) {
        Ok(proof) => Sign::Nonnegative(proof),
        Err(reason) => match find_negative_point(p, ring) {
            Some(w) => Sign::Negative(w),
            None => match designer_sos::prove_nonnegative(&to_sos(p, ring)) {
                designer_sos::Nonnegativity::Proven(proof) => Sign::Nonnegative(format!(
                    "a sum of squares (exact Gram matrix, LDLᵀ): {}",
                    proof.render(&names(ring))
                )),
                designer_sos::Nonnegativity::Fails { witness, value } => {
                    match admissible_witness(ring, p, &witness, &value) {
                        Some(w) => Sign::Negative(w),
                        // negative only for inadmissible parameters
                        None => by_parameter_monomials(p, ring, hints).map_or(Sign::Unknown(reason), Sign::Nonnegative),
                    }
                }
                designer_sos::Nonnegativity::NotProven { reason: sos } => {
                    match by_parameter_monomials(p, ring, hints) {
                        Some(proof) => Sign::Nonnegative(proof),
                        None => Sign::Unknown(format!("{reason}; not a sum of squares found either ({sos})")),
                    }
                }
            },
        },
    }
}

/// `p = c·m·Π hᵢ^(2kᵢ)·Σ_μ μ(params)·p_μ(x)`: after its monomial (even in
/// the state) and even powers of the hints, the rest grouped by monomials
/// `μ` of the parameters — each `≥ 0`, every parameter being declared `> 0`
/// or `≥ 0` — with every state polynomial `p_μ` a sum of nonnegative terms or
/// a sum of squares. Then `p ≥ 0` for every state and admissible parameter
/// (a Positivstellensatz certificate with the assumptions as multipliers:
/// `γβ + βz3² + γ(z1 − z2)²`, which no Gram matrix over the parameters as
/// real variables proves, since `γβ` is negative for `γ < 0 < β`).
fn by_parameter_monomials(p: &Poly, ring: &Ring, hints: &[(&str, &Poly)]) -> Option<String> {
    let n = ring.nstate();
    let (monomial, rest) = split_monomial(p);
    if monomial[..n].iter().any(|e| e % 2 != 0) {
        return None;
    }
    let (factors, rest) = factor_hints(rest, hints);
    if factors.iter().any(|&(_, _, k)| !k.is_multiple_of(2)) {
        return None;
    }
    let mut groups: Vec<(Vec<u16>, Poly)> = Vec::new();
    for t in rest.into_iter() {
        let mut state = t.exponents.to_vec();
        let params = state.split_off(n);
        state.extend(std::iter::repeat_n(0, params.len()));
        let term = rest.zero().monomial(t.coefficient.clone(), state);
        match groups.iter_mut().find(|(m, _)| *m == params) {
            Some((_, q)) => *q = crate::algebra::add(q, &term),
            None => groups.push((params, term)),
        }
    }
    if groups.len() < 2 {
        return None; // one group is what the SOS prover already tried
    }
    let mut parts = Vec::new();
    for (params, q) in &groups {
        let factor: Vec<String> = params
            .iter()
            .enumerate()
            .filter(|(_, e)| **e > 0)
            .map(|(k, &e)| power(ring.math_name(n + k), u32::from(e)))
            .collect();
        let factor = if factor.is_empty() { "1".to_string() } else { factor.join("·") };
        let why = if definite_sign(q, ring) == Some(1) {
            format!("{q}, nonnegative terms")
        } else {
            match designer_sos::prove_nonnegative(&to_sos(q, ring)) {
                designer_sos::Nonnegativity::Proven(proof) => proof.render(&names(ring)),
                _ => return None,
            }
        };
        parts.push(format!("{factor} ≥ 0 times [{why}]"));
    }
    let mut head: Vec<String> = monomial
        .iter()
        .enumerate()
        .filter(|(_, e)| **e > 0)
        .map(|(v, &e)| format!("{} ≥ 0", power(ring.math_name(v), u32::from(e))))
        .collect();
    head.extend(factors.iter().map(|&(name, _, k)| format!("{} ≥ 0 (even power)", power(name, k))));
    let head = if head.is_empty() { String::new() } else { format!("{}; ", head.join(", ")) };
    Some(format!(
        "{head}grouped by the parameters' monomials (each ≥ 0 by the declared signs), each group a nonnegative polynomial of the state: {}",
        parts.join(" + ")
    ))
}

/// `p` in the sum-of-squares prover's polynomials (same variables, exact coefficients).
pub(crate) fn to_sos(p: &Poly, ring: &Ring) -> designer_sos::Poly {
    designer_sos::Poly::from_terms(
        ring.nvars(),
        p.into_iter()
            .map(|t| (t.exponents.iter().map(|&e| u32::from(e)).collect(), crate::algebra::to_big(t.coefficient))),
    )
}

fn names(ring: &Ring) -> Vec<&str> {
    (0..ring.nvars()).map(|i| ring.math_name(i)).collect()
}

/// A counterexample of the prover as a [`Witness`], when its parameters are admissible.
fn admissible_witness(
    ring: &Ring,
    p: &Poly,
    point: &[num_rational::BigRational],
    value: &num_rational::BigRational,
) -> Option<Witness> {
    use num_traits::{Signed, Zero};
    let admissible = ring.parameters().iter().enumerate().all(|(k, p)| {
        let v = &point[ring.nstate() + k];
        match p.assumption {
            Assumption::Positive => v.is_positive(),
            Assumption::Nonnegative => !v.is_negative(),
        }
    });
    (admissible && value.is_negative() && !value.is_zero()).then(|| {
        let exact: Vec<Rational> = point.iter().map(crate::algebra::from_big).collect();
        witness(ring, p, &exact, &crate::algebra::from_big(value))
    })
}

fn prove_nonnegative(p: &Poly, ring: &Ring, hints: &[(&str, &Poly)]) -> Result<String, String> {
    if p.is_zero() {
        return Ok("identically zero".into());
    }
    let (monomial, rest) = split_monomial(p);
    let (factors, rest) = factor_hints(rest, hints);
    argue(&monomial, &rest, &factors, ring)
}

/// A named factor `h^k` of a polynomial: the hint's name, the hint and `k`.
pub(crate) type Factor<'a> = (&'a str, &'a Poly, u32);

/// Divides `rest` by each non-constant hint as often as it divides exactly:
/// the factors found (in the hints' order) and what remains.
pub(crate) fn factor_hints<'a>(mut rest: Poly, hints: &[(&'a str, &'a Poly)]) -> (Vec<Factor<'a>>, Poly) {
    let mut factors = Vec::new();
    if rest.is_zero() {
        return (factors, rest); // every hint divides 0, forever
    }
    for &(name, hint) in hints {
        if hint.is_constant() {
            continue;
        }
        let mut k = 0u32;
        while let Some(q) = rest.try_div(hint) {
            rest = q;
            k += 1;
        }
        if k > 0 {
            factors.push((name, hint, k));
        }
    }
    (factors, rest)
}

/// `p·h ≥ 0` for the single hint `h` (`hints == [(name, h)]`), without
/// forming the product: `p = c·m·h^k·r` gives `p·h = c·m·h^(k+1)·r` when `h`
/// has no monomial factor, by unique factorisation the same monomial, factors
/// and remainder the product would be split into, so the same argument. `None`
/// when that shortcut does not apply or the argument fails (the caller then
/// decides the product itself, counterexamples included).
fn prove_nonnegative_times(p: &Poly, h: &Poly, ring: &Ring, hints: &[(&str, &Poly)]) -> Option<String> {
    let [(_, hint)] = hints else { return None };
    if *hint != h || h.is_constant() || split_monomial(h).0.iter().any(|&e| e > 0) {
        return None;
    }
    if p.is_zero() {
        return Some("identically zero".into());
    }
    let (monomial, rest) = split_monomial(p);
    let (mut factors, rest) = factor_hints(rest, hints);
    match factors.first_mut() {
        Some(f) => f.2 += 1,
        None => factors.push((hints[0].0, h, 1)),
    }
    argue(&monomial, &rest, &factors, ring).ok()
}

/// The argument for `p = m·Π factors·rest ≥ 0`: the monomial's and the
/// factors' signs, then the remainder's.
fn argue(monomial: &[u16], rest: &Poly, factors: &[Factor<'_>], ring: &Ring) -> Result<String, String> {
    let mut argument = Vec::new();
    let mut flips = 0usize;
    for (var, &exp) in monomial.iter().enumerate().filter(|(_, e)| **e > 0) {
        let p = power(ring.math_name(var), u32::from(exp));
        match ring.assumption(var) {
            Some(Assumption::Positive) => argument.push(format!("{p} > 0")),
            Some(Assumption::Nonnegative) => argument.push(format!("{p} ≥ 0")),
            None if exp.is_multiple_of(2) => argument.push(format!("{p} ≥ 0 (even power)")),
            None => return Err(format!("odd power {p} of a state coordinate")),
        }
    }
    for &(name, hint, k) in factors {
        let p = power(name, k);
        if k.is_multiple_of(2) {
            argument.push(format!("{p} ≥ 0 (even power)"));
        } else {
            match definite_sign(hint, ring) {
                Some(1) => argument.push(format!("{p} ≥ 0 (a sum of nonnegative terms)")),
                Some(_) => {
                    flips += 1;
                    argument.push(format!("{p} ≤ 0 (a sum of nonpositive terms)"));
                }
                None => return Err(format!("odd power {p} of an indefinite factor")),
            }
        }
    }
    match definite_sign(rest, ring) {
        Some(sign) => {
            let rest_positive = sign > 0;
            if rest_positive == flips.is_multiple_of(2) {
                if rest.is_constant() {
                    argument.push(format!("the constant {} > 0", rest.get_constant()));
                } else {
                    let what = if rest_positive { "nonnegative" } else { "nonpositive" };
                    argument.push(format!("remaining factor {rest} is a sum of {what} terms"));
                }
                Ok(argument.join("; "))
            } else {
                Err("the factors multiply to a nonpositive quantity".into())
            }
        }
        None => Err(format!("remaining factor {} has terms of both signs", crate::algebra::display(rest, 4))),
    }
}

/// Proves `p > 0` everywhere (a positive constant term plus terms that are all
/// nonnegative), or finds an exact point where `p ≤ 0`.
pub fn positive(p: &Poly, ring: &Ring) -> Sign {
    let constant = p.into_iter().find(|t| t.exponents.iter().all(|&e| e == 0)).map(|t| t.coefficient.clone());
    if let (Some(1), Some(c)) = (definite_sign(p, ring), &constant)
        && !c.is_negative()
        && !c.is_zero()
    {
        return Sign::Nonnegative(format!(
            "the constant {c} > 0 plus terms with positive coefficients and even powers of the state"
        ));
    }
    let vanishing = sample_points(ring).into_iter().find_map(|point| {
        let value = eval(p, &point);
        (value.is_negative() || value.is_zero()).then(|| witness(ring, p, &point, &value))
    });
    match vanishing {
        Some(w) => Sign::Negative(w),
        None => Sign::Unknown("not a positive constant plus nonnegative terms".into()),
    }
}

/// `Some(1)` if every term of `p` has a positive coefficient and an even
/// monomial (parameters may have any power), `Some(-1)` if every term is the
/// negative of such a term, `None` otherwise.
fn definite_sign(p: &Poly, ring: &Ring) -> Option<i8> {
    let mut sign = 0i8;
    for term in p.into_iter() {
        let even = term.exponents.iter().enumerate().all(|(v, e)| e % 2 == 0 || ring.assumption(v).is_some());
        if !even {
            return None;
        }
        let s = if term.coefficient.is_negative() { -1 } else { 1 };
        if sign != 0 && s != sign {
            return None;
        }
        sign = s;
    }
    (sign != 0).then_some(sign)
}

/// Splits `p = x^e · r`, with `x^e` the largest monomial dividing every term.
pub(crate) fn split_monomial(p: &Poly) -> (Vec<u16>, Poly) {
    if p.is_zero() {
        return (vec![0; p.nvars()], p.clone());
    }
    let mut min = vec![u16::MAX; p.nvars()];
    for term in p.into_iter() {
        for (m, &e) in min.iter_mut().zip(term.exponents) {
            *m = (*m).min(e);
        }
    }
    if min.iter().all(|&e| e == 0) {
        return (min, p.clone());
    }
    let divisor = p.zero().monomial(Rational::one(), min.clone());
    let rest = p.try_div(&divisor).expect("a common monomial divides every term");
    (min, rest)
}

/// Searches a fixed, deterministic set of exact points for one where `p < 0`.
pub fn find_negative_point(p: &Poly, ring: &Ring) -> Option<Witness> {
    sample_points(ring).into_iter().find_map(|point| {
        let value = eval(p, &point);
        value.is_negative().then(|| witness(ring, p, &point, &value))
    })
}

/// The nonzero coordinates of `point` that `p` reads (a target of
/// parameters alone is not shown at a state coordinate), and the value.
fn witness(ring: &Ring, p: &Poly, point: &[Rational], value: &Rational) -> Witness {
    let point = point
        .iter()
        .enumerate()
        .filter(|(i, v)| !v.is_zero() && p.degree(*i) > 0)
        .map(|(i, v)| (ring.name(i).to_string(), v.to_string()))
        .collect();
    Witness { point, value: value.to_string() }
}

/// The probe points: each state coordinate alone at ±1, all at 1, then a fixed
/// pseudo-random set; parameters at admissible values.
fn sample_points(ring: &Ring) -> Vec<Vec<Rational>> {
    let n = ring.nstate();
    let params = |seed: u64| -> Vec<Rational> {
        ring.parameters()
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let choice = ((seed >> (3 * k)) % 3) as i64;
                match p.assumption {
                    Assumption::Positive => Rational::from((1 + choice, 2)),
                    Assumption::Nonnegative => Rational::from((choice, 2)),
                }
            })
            .collect()
    };
    let mut points = Vec::new();
    for (i, sign) in (0..n).flat_map(|i| [(i, 1), (i, -1)]) {
        let mut x = vec![Rational::zero(); n];
        x[i] = Rational::from(sign);
        x.extend(params(i as u64));
        points.push(x);
    }
    let mut x = vec![Rational::one(); n];
    x.extend(params(7));
    points.push(x);
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    for _ in 0..48 {
        let mut x = Vec::with_capacity(ring.nvars());
        for _ in 0..n {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let v = ((state >> 33) % 9) as i64 - 4;
            x.push(Rational::from((v, 2)));
        }
        x.extend(params(state >> 40));
        points.push(x);
    }
    points
}

/// Proves `M(x) ⪰ 0` for a symmetric polynomial matrix, or refutes it with a
/// negative diagonal entry or principal minor at an exact point.
/// `labels` name the rows and columns (e.g. `x2`) in the proof text.
pub fn positive_semidefinite(m: &PolyMatrix, ring: &Ring, hints: &[(&str, &Poly)], labels: &[&str]) -> Sign {
    let label = |i: usize| labels.get(i).map_or_else(|| (i + 1).to_string(), |l| (*l).to_string());
    let active: Vec<usize> =
        (0..m.rows()).filter(|&i| (0..m.cols()).any(|j| !m.get(i, j).is_zero() || !m.get(j, i).is_zero())).collect();
    if active.is_empty() {
        return Sign::Nonnegative("the zero matrix".into());
    }
    let sub = m.submatrix(&active, &active);
    if sub.is_diagonal() {
        let mut proofs = Vec::new();
        for (k, &i) in active.iter().enumerate() {
            match nonnegative(sub.get(k, k), ring, hints) {
                Sign::Nonnegative(proof) => proofs.push(format!("entry [{0},{0}]: {proof}", label(i))),
                Sign::Negative(w) => return Sign::Negative(w),
                Sign::Unknown(why) => return Sign::Unknown(format!("entry [{0},{0}]: {why}", label(i))),
            }
        }
        return Sign::Nonnegative(format!("diagonal once zero rows and columns are dropped; {}", proofs.join("; ")));
    }
    if active.len() > 4 {
        return psd_by_sos(&sub, ring).unwrap_or_else(|| {
            Sign::Unknown(format!(
                "a non-diagonal {0}×{0} block: principal minors are only tried up to 4×4, and no sum of squares was found",
                active.len()
            ))
        });
    }
    let k = active.len();
    let mut unknown = None;
    for mask in 1u32..(1 << k) {
        let idx: Vec<usize> = (0..k).filter(|b| mask & (1 << b) != 0).collect();
        let minor = sub.submatrix(&idx, &idx).determinant();
        match nonnegative(&minor, ring, hints) {
            Sign::Nonnegative(_) => {}
            Sign::Negative(w) => return Sign::Negative(w),
            Sign::Unknown(why) => unknown = Some(why),
        }
    }
    match unknown {
        None => Sign::Nonnegative(format!("all {} principal minors are nonnegative", (1 << k) - 1)),
        Some(why) => psd_by_sos(&sub, ring).unwrap_or_else(|| Sign::Unknown(format!("a principal minor: {why}"))),
    }
}

/// `M·h ⪰ 0` for a scalar `h` that is also the only hint (`C2`: `(R_ℓ + R_ℓᵀ)·Hs`).
/// The verdict and its text are those of [`positive_semidefinite`] on the
/// product; a diagonal `M` is decided entry by entry without forming `M·h`
/// (whose entries at high order are `O(n²)` terms, only to be divided by `h`
/// again).
pub fn positive_semidefinite_times(
    m: &PolyMatrix,
    h: &Poly,
    ring: &Ring,
    hints: &[(&str, &Poly)],
    labels: &[&str],
) -> Sign {
    let product = || positive_semidefinite(&m.map(|p| crate::algebra::mul(p, h)), ring, hints, labels);
    let active: Vec<usize> =
        (0..m.rows()).filter(|&i| (0..m.cols()).any(|j| !m.get(i, j).is_zero() || !m.get(j, i).is_zero())).collect();
    let sub = m.submatrix(&active, &active);
    if active.is_empty() || h.is_zero() || !sub.is_diagonal() {
        return product();
    }
    let label = |i: usize| labels.get(i).map_or_else(|| (i + 1).to_string(), |l| (*l).to_string());
    let mut proofs = Vec::new();
    for (k, &i) in active.iter().enumerate() {
        match prove_nonnegative_times(sub.get(k, k), h, ring, hints) {
            Some(proof) => proofs.push(format!("entry [{0},{0}]: {proof}", label(i))),
            None => return product(),
        }
    }
    Sign::Nonnegative(format!("diagonal once zero rows and columns are dropped; {}", proofs.join("; ")))
}

/// `M ⪰ 0` by a sum of squares of `yᵀM(x)y`, when one is found.
fn psd_by_sos(m: &PolyMatrix, ring: &Ring) -> Option<Sign> {
    let rows: Vec<Vec<designer_sos::Poly>> =
        (0..m.rows()).map(|i| (0..m.cols()).map(|j| to_sos(m.get(i, j), ring)).collect()).collect();
    match designer_sos::prove_psd(&rows).ok()? {
        designer_sos::Psd::Proven(proof) => Some(Sign::Nonnegative(format!(
            "yᵀMy is a sum of squares (exact Gram matrix, LDLᵀ): {}",
            proof.render(&names(ring))
        ))),
        _ => None,
    }
}

/// Whether a constant symmetric matrix is positive definite, by symmetric
/// Gaussian elimination (all pivots positive ⇔ all leading minors positive).
/// Returns `None` when an entry is not a rational constant.
pub fn constant_positive_definite(m: &PolyMatrix) -> Option<Result<(), usize>> {
    let k = m.rows();
    let mut a: Vec<Vec<Rational>> = Vec::with_capacity(k);
    for i in 0..k {
        let mut row = Vec::with_capacity(k);
        for j in 0..k {
            let p = m.get(i, j);
            if !p.is_constant() {
                return None;
            }
            row.push(p.get_constant());
        }
        a.push(row);
    }
    for col in 0..k {
        let pivot = &a[col][col];
        if pivot.is_negative() || pivot.is_zero() {
            return Some(Err(col));
        }
        for i in col + 1..k {
            if !a[i][col].is_zero() {
                clear(&mut a, col, i, col);
            }
        }
    }
    Some(Ok(()))
}

/// Row `i` −= `(a[i][col] / a[p][col])` · row `p`, from column `col` on (`p ≠ i`).
fn clear(a: &mut [Vec<Rational>], p: usize, i: usize, col: usize) {
    let factor = &a[i][col] / &a[p][col];
    let (pivot_row, row) = if p < i {
        let (head, tail) = a.split_at_mut(i);
        (&head[p], &mut tail[0])
    } else {
        let (head, tail) = a.split_at_mut(p);
        (&tail[0], &mut head[i])
    };
    for (target, source) in row[col..].iter_mut().zip(&pivot_row[col..]) {
        if !source.is_zero() {
            *target = &*target - &(&factor * source);
        }
    }
}

/// The rank of a constant matrix (rational Gaussian elimination).
pub fn constant_rank(rows: &[Vec<Rational>]) -> usize {
    let mut a = rows.to_vec();
    let cols = a.first().map_or(0, Vec::len);
    let mut rank = 0;
    for col in 0..cols {
        let Some(p) = (rank..a.len()).find(|&i| !a[i][col].is_zero()) else {
            continue;
        };
        a.swap(rank, p);
        for i in 0..a.len() {
            if i != rank && !a[i][col].is_zero() {
                clear(&mut a, rank, i, col);
            }
        }
        rank += 1;
    }
    rank
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::{add, mul, neg, sub};

    fn ring() -> Ring {
        Ring::chained(4)
    }

    #[test]
    fn parameters_as_multipliers_prove_what_a_gram_matrix_cannot() {
        crate::symbolic_thread::run(|| {
            let r = Ring::chained(3);
            let (z1, z2, z3) = (r.x(1), r.x(2), r.x(3));
            let (g, b) = (r.param("gamma"), r.param("beta"));
            let sq = |p: &Poly| mul(p, p);
            let d = sub(&z1, &z2);
            // the three cases
            let a = add(&add(&mul(&g, &b), &mul(&b, &sq(&z3))), &mul(&g, &sq(&d)));
            let c = add(&mul(&mul(&g, &b), &sq(&z1)), &mul(&mul(&g, &mul(&g, &g)), &sq(&sub(&z2, &z3))));
            let hs = sub(&add(&sq(&z1), &sq(&z2)), &b);
            let e = add(&mul(&sq(&hs), &sq(&d)), &mul(&b, &sq(&hs)));
            for (name, p) in
                [("γβ + βz3² + γ(z1 − z2)²", &a), ("γβz1² + γ³(z2 − z3)²", &c), ("Hs²(z1 − z2)² + βHs²", &e)]
            {
                let sign = nonnegative(p, &r, &[("Hs", &hs)]);
                assert!(matches!(sign, Sign::Nonnegative(_)), "{name}: {sign:?}");
            }
            // the sum of squares with curves of real zeros (every Gram matrix singular): facial reduction
            let curve = sub(&sub(&z1, &z2), &sq(&z3));
            let singular = mul(&add(&sq(&z1), &sq(&z2)), &add(&sq(&curve), &sq(&z2)));
            let sign = nonnegative(&singular, &r, &[]);
            assert!(matches!(sign, Sign::Nonnegative(ref why) if why.contains("sum of squares")), "{sign:?}");
            // … and the one with two isolated irrational zeros (a rational decomposition of rank 3)
            let one = r.rational(1, 1);
            let a = add(&sub(&one, &z1), &mul(&z2, &z3));
            let b2 = sub(&z1, &mul(&r.rational(2, 1), &z2));
            let c3 = add(&sub(&sq(&z3), &mul(&z1, &z2)), &r.rational(3, 1));
            let isolated = add(&add(&sq(&a), &sq(&b2)), &sq(&c3));
            let sign = nonnegative(&isolated, &r, &[]);
            assert!(matches!(sign, Sign::Nonnegative(ref why) if why.contains("sum of squares")), "{sign:?}");
            // and what is false stays unproven or refuted
            let wrong = sub(&mul(&g, &sq(&d)), &mul(&b, &sq(&z1)));
            assert!(!matches!(nonnegative(&wrong, &r, &[]), Sign::Nonnegative(_)));
            let wrong = add(&mul(&g, &b), &neg(&mul(&b, &sq(&z3))));
            assert!(matches!(nonnegative(&wrong, &r, &[]), Sign::Negative(_)));
            let odd = add(&mul(&g, &z1), &mul(&b, &sq(&z2)));
            assert!(!matches!(nonnegative(&odd, &r, &[]), Sign::Nonnegative(_)));
        });
    }

    #[test]
    fn even_powers_are_nonnegative() {
        crate::symbolic_thread::run(|| {
            let r = ring();
            let p = mul(&r.x(2), &r.x(2));
            assert!(matches!(nonnegative(&p, &r, &[]), Sign::Nonnegative(_)));
        });
    }

    #[test]
    fn negated_square_is_refuted_with_a_witness() {
        crate::symbolic_thread::run(|| {
            let r = ring();
            let p = neg(&mul(&r.x(2), &r.x(2)));
            let Sign::Negative(w) = nonnegative(&p, &r, &[]) else { panic!("not refuted") };
            assert_eq!(w.value, "-1");
            assert!(w.point.iter().any(|(k, _)| k == "x2"));
        });
    }

    #[test]
    fn hint_squared_times_positive_parameter_is_nonnegative() {
        crate::symbolic_thread::run(|| {
            let r = ring();
            let hs = sub(&mul(&r.x(1), &r.x(1)), &r.param("beta"));
            let p = mul(&mul(&r.param("gamma"), &hs), &hs);
            assert!(matches!(nonnegative(&p, &r, &[("Hs", &hs)]), Sign::Nonnegative(_)));
            // Without the hint the expanded form has terms of both signs: not proven,
            // and no negative point exists, so it must not be refuted either.
            assert!(matches!(nonnegative(&p, &r, &[]), Sign::Unknown(_)));
        });
    }

    #[test]
    fn psd_times_a_hint_says_what_psd_of_the_product_says() {
        crate::symbolic_thread::run(|| {
            let r = ring();
            let (x1, x2, x3) = (r.x(1), r.x(2), r.x(3));
            let gamma = r.param("gamma");
            let hs = sub(&add(&mul(&x1, &x1), &mul(&x2, &x2)), &r.param("beta"));
            let zero = r.zero();
            let diag = |a: Poly, b: Poly| PolyMatrix::from_rows(vec![vec![a, zero.clone()], vec![zero.clone(), b]], 2);
            let cases = [
                // the chained design's 2γ·Hs (the product is 2γ·Hs²), and Hs² itself
                diag(mul(&gamma, &hs), zero.clone()),
                diag(mul(&hs, &hs), mul(&x3, &x3)),
                // Hs alone: the product Hs² is nonnegative; γ·x3²: odd in Hs, not proven
                diag(hs.clone(), zero.clone()),
                diag(mul(&gamma, &mul(&x3, &x3)), hs.clone()),
                // a negative entry (refuted), an indefinite one, the zero matrix
                diag(neg(&mul(&hs, &hs)), zero.clone()),
                diag(mul(&x1, &x2), zero.clone()),
                diag(zero.clone(), zero.clone()),
                // not diagonal: decided on the product
                PolyMatrix::from_rows(vec![vec![hs.clone(), hs.clone()], vec![hs.clone(), hs.clone()]], 2),
            ];
            for m in &cases {
                let product = m.map(|p| mul(p, &hs));
                let hints = [("Hs", &hs)];
                let expected = positive_semidefinite(&product, &r, &hints, &["x1", "x2"]);
                assert_eq!(positive_semidefinite_times(m, &hs, &r, &hints, &["x1", "x2"]), expected, "{m:?}");
            }
            // proven without the product in the chained design's case
            let m = diag(mul(&gamma, &hs), zero.clone());
            assert!(matches!(positive_semidefinite_times(&m, &hs, &r, &[("Hs", &hs)], &[]), Sign::Nonnegative(_)));
        });
    }

    #[test]
    fn indefinite_product_is_refuted() {
        crate::symbolic_thread::run(|| {
            let r = ring();
            let p = mul(&r.x(1), &r.x(2));
            assert!(matches!(nonnegative(&p, &r, &[]), Sign::Negative(_)));
        });
    }

    #[test]
    fn psd_matrix_with_off_diagonal_block() {
        crate::symbolic_thread::run(|| {
            let r = ring();
            // [[x1², x1 x2], [x1 x2, x2²]] is PSD (rank one); its minors are x1², x2², 0.
            let (a, b) = (r.x(1), r.x(2));
            let m = PolyMatrix::from_rows(vec![vec![mul(&a, &a), mul(&a, &b)], vec![mul(&a, &b), mul(&b, &b)]], 2);
            assert!(matches!(positive_semidefinite(&m, &r, &[], &[]), Sign::Nonnegative(_)));
            // [[1, 2], [2, 1]] is not: the determinant is −3.
            let c = PolyMatrix::from_rows(
                vec![vec![r.rational(1, 1), r.rational(2, 1)], vec![r.rational(2, 1), r.rational(1, 1)]],
                2,
            );
            assert!(matches!(positive_semidefinite(&c, &r, &[], &[]), Sign::Negative(_)));
        });
    }

    #[test]
    fn constant_definiteness_and_rank() {
        crate::symbolic_thread::run(|| {
            let r = ring();
            let id = PolyMatrix::from_rows(
                vec![vec![r.rational(2, 1), r.rational(1, 1)], vec![r.rational(1, 1), r.rational(2, 1)]],
                2,
            );
            assert_eq!(constant_positive_definite(&id), Some(Ok(())));
            let indef = PolyMatrix::from_rows(
                vec![vec![r.rational(1, 1), r.rational(2, 1)], vec![r.rational(2, 1), r.rational(1, 1)]],
                2,
            );
            assert_eq!(constant_positive_definite(&indef), Some(Err(1)));
            let rows = vec![vec![Rational::from(1), Rational::from(2)], vec![Rational::from(2), Rational::from(4)]];
            assert_eq!(constant_rank(&rows), 1);
        });
    }
}
