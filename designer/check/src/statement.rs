//! The statements: one function per kind, each returning `Ok(())` exactly
//! when the statement holds.
//!
//! What each kind proves, given that the certificate is well formed (all
//! equalities are of rational functions over ℚ in the ring variables,
//! modulo `c² + s² = 1` for each trig pair, so they hold wherever the
//! denominators involved are nonzero):
//!
//! - `identity`: every entry of `E` (or of `E − E₂`) is zero.
//! - `skew`: `E + Eᵀ = 0`; `symmetric`: `E − Eᵀ = 0`.
//! - `nonnegative`: `E` is a polynomial and `E = Σ wₖ·Πmₖ·qₖ²` with
//!   rationals `wₖ ≥ 0` and multipliers that are variables assumed `> 0` or
//!   `≥ 0`; hence `E ≥ 0` at every point that respects the assumptions.
//! - `positive`: as `nonnegative`, and one term has `wₖ > 0`, a nonzero
//!   constant `qₖ` and only variables assumed `> 0` as multipliers; that term
//!   is `> 0` and the rest are `≥ 0`, so `E > 0` under the assumptions.
//! - `psd`: `E` is symmetric and `E = Σ wₖ·vₖvₖᵀ` with each `wₖ` proven
//!   nonnegative as above; hence `xᵀEx = Σ wₖ·(vₖᵀx)² ≥ 0`.
//! - `counterexample`: at a rational point respecting the assumptions (and
//!   lying on every trig circle) the exact value of `E` violates the claim
//!   (`E ≥ 0`, `E > 0`, or the identity `E = 0`).
//! - `minimum`: `E` is a polynomial with no term of degree 1 in the `state`
//!   variables (so `∇E(0) = 0` for every value of the others), and either
//!   its terms of degree 2 in the state are free of the others and form a
//!   positive definite Hessian (positive pivots of exact elimination: a
//!   strict local minimum), or every term of positive state degree is an
//!   even monomial of the state with a positive rational coefficient and
//!   every state variable has a pure power (`E − E(0) ≥ Σ cᵢ·xᵢ^(2kᵢ) > 0`:
//!   the strict global minimum).
//! - `program`: each output of a straight-line program, expanded
//!   symbolically with its inputs bound to their expressions, equals its
//!   expression.

use std::collections::{BTreeMap, BTreeSet};

use num_rational::BigRational;
use num_traits::{Signed, Zero};

use crate::Failure;
use crate::expr::{Env, Expr, Matrix, check_shape};
use crate::poly::{Poly, parse_rational};
use crate::ratfun::{RatFun, Ring};
use crate::schema::{Certificate, Claim, Entry, LdlTerm, Let, Op, Sign, SosTerm, Statement, Term};

/// The largest state of a `minimum` (its Hessian has `k²` entries).
pub const MAX_STATE: usize = 1_000;

/// Everything the statements are checked against.
pub struct Ctx {
    env: Env,
    signs: BTreeMap<usize, Sign>,
}

fn malformed<T>(m: String) -> Result<T, Failure> {
    Err(Failure::Malformed(m))
}

fn fails<T>(m: String) -> Result<T, Failure> {
    Err(Failure::Fails(m))
}

/// Converts a file entry (`{terms}` or `{num, den}`) to a rational function.
fn entry(ring: &Ring, e: &Entry) -> Result<RatFun, Failure> {
    let poly = |terms: &[Term]| -> Result<Poly, Failure> {
        let terms = terms.iter().map(|(c, m)| Ok((parse_rational(c)?, m.clone())));
        ring.reduce(Poly::from_terms(ring.nvars(), terms.collect::<Result<Vec<_>, Failure>>()?)?)
    };
    match (&e.terms, &e.num, &e.den) {
        (Some(t), None, None) => Ok(RatFun::poly(poly(t)?)),
        (None, Some(num), Some(den)) => {
            let den = poly(&den.terms)?;
            if den.is_zero() {
                return malformed("a denominator is the zero polynomial".to_string());
            }
            Ok(RatFun::new(poly(&num.terms)?, den))
        }
        _ => malformed("an entry is {\"terms\": …} or {\"num\": …, \"den\": …}".to_string()),
    }
}

impl Ctx {
    /// Validates the certificate's declarations and builds its objects.
    pub fn new(cert: &Certificate) -> Result<Ctx, Failure> {
        let mut seen = BTreeSet::new();
        for v in &cert.variables {
            if v.is_empty() || parse_rational(v).is_ok() || !seen.insert(v) {
                return malformed(format!("variable name {v:?} is empty, a number, or repeated"));
            }
        }
        let ring = Ring { names: cert.variables.clone(), trig: Vec::new(), angles: Vec::new() };
        let find =
            |name: &str| ring.index(name).ok_or_else(|| Failure::Malformed(format!("unknown variable {name:?}")));
        let (mut trig, mut angles) = (Vec::new(), Vec::new());
        // every variable of a pair or an angle, each used once
        let mut used = BTreeSet::new();
        for names in &cert.trig {
            if !(2..=3).contains(&names.len()) {
                return malformed(format!("a trig entry is [c, s] or [c, s, angle], found {names:?}"));
            }
            let idx = names.iter().map(|n| find(n)).collect::<Result<Vec<usize>, _>>()?;
            if !idx.iter().all(|&i| used.insert(i)) {
                return malformed(format!("trig entry {names:?} reuses a variable"));
            }
            trig.push((idx[0], idx[1]));
            if let Some(&theta) = idx.get(2) {
                angles.push((theta, idx[0], idx[1]));
            }
        }
        let mut signs = BTreeMap::new();
        for a in &cert.assumptions {
            if signs.insert(find(&a.variable)?, a.sign).is_some() {
                return malformed(format!("two assumptions on {:?}", a.variable));
            }
        }
        let ring = Ring { trig, angles, ..ring };
        let mut objects = BTreeMap::new();
        for (name, o) in &cert.objects {
            check_shape(o.rows, o.cols).map_err(|f| f.context(&format!("object {name:?}")))?;
            if o.entries.len() != o.rows.saturating_mul(o.cols) {
                return malformed(format!(
                    "object {name:?}: {}×{} needs {} entries, has {}",
                    o.rows,
                    o.cols,
                    o.rows.saturating_mul(o.cols),
                    o.entries.len()
                ));
            }
            let m = Matrix::build(o.rows, o.cols, |i, j| entry(&ring, &o.entries[i * o.cols + j]));
            objects.insert(name.clone(), m.map_err(|f| f.context(&format!("object {name:?}")))?);
        }
        let mut ids = BTreeSet::new();
        for st in &cert.statements {
            if st.id().is_empty() || !ids.insert(st.id()) {
                return malformed(format!("statement id {:?} is empty or repeated", st.id()));
            }
        }
        Ok(Ctx { env: Env { ring, objects }, signs })
    }

    fn ring(&self) -> &Ring {
        &self.env.ring
    }

    fn var_index(&self, name: &str) -> Result<usize, Failure> {
        self.ring().index(name).ok_or_else(|| Failure::Malformed(format!("unknown variable {name:?}")))
    }
}

/// Checks one statement.
pub fn check(ctx: &Ctx, st: &Statement) -> Result<(), Failure> {
    match st {
        Statement::Identity { expr, equals, .. } => identity(ctx, expr, equals.as_ref()),
        Statement::Skew { expr, .. } => skew(ctx, expr),
        Statement::Symmetric { expr, .. } => symmetric(ctx, expr),
        Statement::Nonnegative { expr, sos, .. } => nonnegative(ctx, expr, sos),
        Statement::Positive { expr, sos, .. } => positive(ctx, expr, sos),
        Statement::Psd { expr, ldl, .. } => psd(ctx, expr, ldl),
        Statement::Counterexample { expr, point, claim, .. } => counterexample(ctx, expr, point, *claim),
        Statement::Minimum { expr, state, .. } => minimum(ctx, expr, state),
        Statement::Program { inputs, program: lets, outputs, equals, .. } => {
            program(ctx, &bind_inputs(ctx, inputs)?, lets, outputs, equals)
        }
    }
}

/// `minimum`: `∇E(0) = 0` and `∇²E(0) ≻ 0`, or `E − E(0)` an even form with
/// positive coefficients and a pure power of every state variable.
fn minimum(ctx: &Ctx, expr: &Expr, state: &[String]) -> Result<(), Failure> {
    let e = ctx.env.scalar(expr)?;
    let Some(den) = e.den.constant_value().filter(|d| !d.is_zero()) else {
        return malformed("a minimum is claimed of a polynomial, not a rational function".to_string());
    };
    let idx = state.iter().map(|s| ctx.var_index(s)).collect::<Result<Vec<usize>, _>>()?;
    if idx.iter().collect::<BTreeSet<_>>().len() != idx.len() || idx.is_empty() {
        return malformed("the state of a minimum is empty or repeats a variable".to_string());
    }
    // "for every value of the others" needs the others free of the state:
    // an angle moves its cosine and sine, and a pair's members bind each other
    if let Some(&v) = idx.iter().find(|&&v| ctx.ring().is_trig(v) || ctx.ring().is_angle(v)) {
        return malformed(format!("the state of a minimum has {:?}, of a trig pair or an angle", ctx.ring().names[v]));
    }
    let k = idx.len();
    if k > MAX_STATE {
        return malformed(format!("limit exceeded: a minimum over {k} state variables (at most {MAX_STATE})"));
    }
    let mut hessian = vec![vec![BigRational::zero(); k]; k];
    let (mut even, mut pure, mut quadratic_is_constant) = (true, vec![false; k], true);
    let num = ctx.ring().reduce(e.num.clone())?;
    for (m, c) in num.terms() {
        let c = c / &den;
        let degrees: Vec<u32> = idx.iter().map(|&i| m[i]).collect();
        let degree: u64 = degrees.iter().map(|&d| u64::from(d)).sum();
        let vars: Vec<usize> = (0..k).filter(|&a| degrees[a] > 0).collect();
        let others = (0..m.len()).any(|v| m[v] > 0 && !idx.contains(&v));
        match degree {
            0 => continue,
            1 => {
                let term = Poly::from_terms(m.len(), [(c, m.clone())])?;
                return fails(format!("∇E(0) ≠ 0: the term {} has degree 1 in the state", ctx.ring().show(&term)));
            }
            2 if others => quadratic_is_constant = false,
            2 => match vars[..] {
                [a] => hessian[a][a] += &c * BigRational::from_integer(2.into()),
                [a, b] => {
                    hessian[a][b] += &c;
                    hessian[b][a] += &c;
                }
                _ => unreachable!("degree 2 has one or two variables"),
            },
            _ => {}
        }
        if others || !c.is_positive() || degrees.iter().any(|d| d % 2 != 0) {
            even = false;
        } else if let [a] = vars[..] {
            pure[a] = true;
        }
    }
    if quadratic_is_constant && positive_definite(hessian) {
        return Ok(());
    }
    if even && pure.iter().all(|&p| p) {
        return Ok(());
    }
    fails(
        "neither ∇²E(0) ≻ 0 (with a Hessian free of the other variables) nor E − E(0) an even form with positive coefficients and a pure power of every state variable"
            .to_string(),
    )
}

/// Whether the symmetric rational matrix `a` is positive definite: every
/// pivot of elimination without exchanges is `> 0` (Sylvester's criterion).
fn positive_definite(mut a: Vec<Vec<BigRational>>) -> bool {
    let k = a.len();
    for i in 0..k {
        let pivot = a[i][i].clone();
        if !pivot.is_positive() {
            return false;
        }
        for r in i + 1..k {
            let (above, below) = a.split_at_mut(r);
            let (pivot_row, row) = (&above[i], &mut below[0]);
            let factor = &row[i] / &pivot;
            for (x, y) in row[i..].iter_mut().zip(&pivot_row[i..]) {
                *x -= &factor * y;
            }
        }
    }
    true
}

/// Fails unless every entry of `m` is zero; `what` names `m` in the reason.
fn all_zero(ctx: &Ctx, m: &Matrix, what: &str) -> Result<(), Failure> {
    for i in 0..m.rows {
        for j in 0..m.cols {
            let num = ctx.ring().reduce(m.at(i, j)?.num.clone())?;
            if !num.is_zero() {
                return fails(format!("entry ({i},{j}) of {what} is not zero: numerator {}", ctx.ring().show(&num)));
            }
        }
    }
    Ok(())
}

fn square(ctx: &Ctx, expr: &Expr) -> Result<Matrix, Failure> {
    let m = ctx.env.eval(expr)?;
    if m.rows != m.cols {
        return malformed(format!("expected a square matrix, found {}×{}", m.rows, m.cols));
    }
    Ok(m)
}

/// `identity`: `E = 0`, or `E = E₂` when `equals` is given.
fn identity(ctx: &Ctx, expr: &Expr, equals: Option<&Expr>) -> Result<(), Failure> {
    let m = ctx.env.eval(expr)?;
    match equals {
        None => all_zero(ctx, &m, "the expression"),
        Some(e2) => all_zero(ctx, &m.sub(&ctx.env.eval(e2)?, ctx.ring())?, "expr − equals"),
    }
}

/// `skew`: `E + Eᵀ = 0`.
fn skew(ctx: &Ctx, expr: &Expr) -> Result<(), Failure> {
    let m = square(ctx, expr)?;
    all_zero(ctx, &m.add(&m.transpose()?, ctx.ring())?, "E + Eᵀ")
}

/// `symmetric`: `E − Eᵀ = 0`.
fn symmetric(ctx: &Ctx, expr: &Expr) -> Result<(), Failure> {
    let m = square(ctx, expr)?;
    all_zero(ctx, &m.sub(&m.transpose()?, ctx.ring())?, "E − Eᵀ")
}

/// The square of an SOS term, which must be a polynomial.
fn sos_square(ctx: &Ctx, k: usize, t: &SosTerm) -> Result<Poly, Failure> {
    let q = entry(ctx.ring(), &t.square)?;
    match q.as_poly() {
        Some(p) => Ok(p.clone()),
        None => fails(format!("sos term {k}: the square is not a polynomial")),
    }
}

/// One SOS term `w · Π m · q²`, after checking `w ≥ 0` and the multipliers'
/// sign assumptions.
fn sos_term(ctx: &Ctx, k: usize, t: &SosTerm) -> Result<Poly, Failure> {
    let w = parse_rational(&t.weight)?;
    if w.is_negative() {
        return fails(format!("sos term {k}: weight {w} is negative"));
    }
    let q = sos_square(ctx, k, t)?;
    let mut term = ctx.ring().mul(&q, &q)?.scale(&w);
    for name in &t.multiplier {
        let i = ctx.var_index(name)?;
        if !ctx.signs.contains_key(&i) {
            return fails(format!("sos term {k}: multiplier {name} has no sign assumption"));
        }
        term = ctx.ring().mul(&term, &Poly::var(ctx.ring().nvars(), i))?;
    }
    Ok(term)
}

/// `value = Σ` of the witness's terms, `value` being a polynomial.
fn sos_holds(ctx: &Ctx, value: &RatFun, sos: &[SosTerm]) -> Result<(), Failure> {
    let Some(p) = value.as_poly() else {
        return fails("the expression is not a polynomial: its denominator is not constant".to_string());
    };
    let mut sum = Poly::zero(ctx.ring().nvars());
    for (k, t) in sos.iter().enumerate() {
        sum = sum.add(&sos_term(ctx, k, t)?)?;
    }
    let rest = ctx.ring().reduce(p.sub(&sum)?)?;
    if !rest.is_zero() {
        return fails(format!("the expression minus the sum of squares is {}, not 0", ctx.ring().show(&rest)));
    }
    Ok(())
}

/// `nonnegative`: `E ≥ 0` by its SOS witness.
fn nonnegative(ctx: &Ctx, expr: &Expr, sos: &[SosTerm]) -> Result<(), Failure> {
    sos_holds(ctx, &ctx.env.scalar(expr)?, sos)
}

/// `positive`: `E > 0`: an SOS witness with a strictly positive constant term.
fn positive(ctx: &Ctx, expr: &Expr, sos: &[SosTerm]) -> Result<(), Failure> {
    sos_holds(ctx, &ctx.env.scalar(expr)?, sos)?;
    for (k, t) in sos.iter().enumerate() {
        let q = sos_square(ctx, k, t)?.constant_value().unwrap_or_default();
        let strict =
            t.multiplier.iter().all(|n| ctx.var_index(n).is_ok_and(|i| ctx.signs.get(&i) == Some(&Sign::Positive)));
        if parse_rational(&t.weight)?.is_positive() && !q.is_zero() && strict {
            return Ok(());
        }
    }
    fails(
        "no sos term is a strictly positive constant (weight > 0, nonzero constant square, only positive multipliers)"
            .to_string(),
    )
}

/// `psd`: `E` symmetric and `E = Σ wₖ·vₖvₖᵀ` with each `wₖ ≥ 0` proven.
fn psd(ctx: &Ctx, expr: &Expr, ldl: &[LdlTerm]) -> Result<(), Failure> {
    let ring = ctx.ring();
    let m = square(ctx, expr)?;
    all_zero(ctx, &m.sub(&m.transpose()?, ring)?, "E − Eᵀ").map_err(|f| f.context("not symmetric"))?;
    let n = m.rows;
    let mut sum = Matrix::build(n, n, |_, _| Ok(RatFun::constant(ring.nvars(), BigRational::zero())))?;
    for (k, t) in ldl.iter().enumerate() {
        let w = ctx.env.scalar(&t.weight.expr)?;
        sos_holds(ctx, &w, &t.weight.sos).map_err(|f| f.context(&format!("ldl term {k} weight")))?;
        if t.vector.len() != n {
            return malformed(format!("ldl term {k}: vector of length {} for a {n}×{n} matrix", t.vector.len()));
        }
        let v = t.vector.iter().map(|e| entry(ring, e)).collect::<Result<Vec<_>, _>>()?;
        let outer = Matrix::build(n, n, |i, j| w.mul(&v[i], ring)?.mul(&v[j], ring))?;
        sum = sum.add(&outer, ring)?;
    }
    all_zero(ctx, &m.sub(&sum, ring)?, "E − Σ w·v·vᵀ")
}

/// `counterexample`: the claim on `E` is violated at `point`.
fn counterexample(ctx: &Ctx, expr: &Expr, point: &BTreeMap<String, String>, claim: Claim) -> Result<(), Failure> {
    let ring = ctx.ring();
    let e = ctx.env.scalar(expr)?;
    let mut values: Vec<Option<BigRational>> = vec![None; ring.nvars()];
    for (name, value) in point {
        let i = ctx.var_index(name)?;
        // a rational θ has a rational cos θ only at 0 (Niven): no point
        // gives an angle, so that c, s are free on their circle
        if ring.is_angle(i) {
            return fails(format!("the point gives the angle {name}, whose cosine and sine it cannot also give"));
        }
        values[i] = Some(parse_rational(value)?);
    }
    for (i, name) in ring.names.iter().enumerate() {
        if (e.num.uses(i) || e.den.uses(i)) && values[i].is_none() {
            return fails(format!("the point does not give {name}, which the expression reads"));
        }
        let sign_ok = match (ctx.signs.get(&i), &values[i]) {
            (Some(Sign::Positive), Some(x)) => x.is_positive(),
            (Some(Sign::Nonnegative), Some(x)) => !x.is_negative(),
            _ => true,
        };
        if !sign_ok {
            return fails(format!("the point violates the assumption on {name}"));
        }
    }
    for &(c, s) in &ring.trig {
        let on_circle = match (&values[c], &values[s]) {
            (None, None) => true,
            (Some(x), Some(y)) => x * x + y * y == BigRational::from_integer(1.into()),
            _ => false,
        };
        if !on_circle {
            return fails(format!("the point does not give {}² + {}² = 1", ring.names[c], ring.names[s]));
        }
    }
    let at: Vec<BigRational> = values.into_iter().map(Option::unwrap_or_default).collect();
    let den = e.den.eval(&at)?;
    if den.is_zero() {
        return fails("the denominator is zero at the point".to_string());
    }
    let value = e.num.eval(&at)? / den;
    let (violated, name) = match claim {
        Claim::Nonnegative => (value.is_negative(), "nonnegative"),
        Claim::Positive => (!value.is_positive(), "positive"),
        Claim::Zero => (!value.is_zero(), "zero"),
    };
    if !violated {
        return fails(format!("the value {value} at the point does not violate the claim {name}"));
    }
    Ok(())
}

/// The values of a program's inputs: names that are neither variables nor
/// numerals, each bound to a scalar.
fn bind_inputs<'a>(ctx: &Ctx, inputs: &'a BTreeMap<String, Expr>) -> Result<BTreeMap<&'a str, RatFun>, Failure> {
    let mut bound = BTreeMap::new();
    for (name, e) in inputs {
        if name.is_empty() || ctx.ring().index(name).is_some() || parse_rational(name).is_ok() {
            return malformed(format!("input {name:?}: the name is empty, a number, or a variable"));
        }
        bound.insert(name.as_str(), ctx.env.scalar(e).map_err(|f| f.context(&format!("input {name}")))?);
    }
    Ok(bound)
}

/// Resolves a program argument: an earlier let or input, a variable, or a literal.
fn arg(ctx: &Ctx, lets: &BTreeMap<&str, RatFun>, a: &str) -> Result<RatFun, Failure> {
    if let Some(v) = lets.get(a) {
        return Ok(v.clone());
    }
    if ctx.ring().index(a).is_some() {
        return ctx.env.var(a);
    }
    let c = parse_rational(a).map_err(|_| Failure::Malformed(format!("unknown name {a:?}")))?;
    Ok(RatFun::constant(ctx.ring().nvars(), c))
}

/// The value of one line of a program.
fn run_let(ctx: &Ctx, lets: &BTreeMap<&str, RatFun>, l: &Let) -> Result<RatFun, Failure> {
    let ring = ctx.ring();
    let arity = |ok: bool| if ok { Ok(()) } else { malformed(format!("{:?} with {} arguments", l.op, l.args.len())) };
    let first = l.args.first().map(|a| arg(ctx, lets, a)).transpose()?;
    let Some(first) = first else { return malformed(format!("{:?} with no arguments", l.op)) };
    let rest = |from: usize| l.args[from..].iter().map(|a| arg(ctx, lets, a)).collect::<Result<Vec<_>, _>>();
    match l.op {
        Op::Add => rest(1)?.iter().try_fold(first, |acc, x| acc.add(x, ring)),
        Op::Mul => rest(1)?.iter().try_fold(first, |acc, x| acc.mul(x, ring)),
        Op::Neg => arity(l.args.len() == 1).map(|_| first.neg()),
        Op::Sub => {
            arity(l.args.len() == 2)?;
            first.sub(&arg(ctx, lets, &l.args[1])?, ring)
        }
        Op::Div => {
            arity(l.args.len() == 2)?;
            first.div(&arg(ctx, lets, &l.args[1])?, ring)
        }
        Op::Pow => {
            arity(l.args.len() == 2)?;
            let k = l.args[1].parse::<u32>().ok().filter(|&k| k <= crate::expr::MAX_POW);
            let Some(k) = k else {
                return malformed(format!("pow exponent {:?} is not an integer 0..=64", l.args[1]));
            };
            first.pow(k, ring)
        }
    }
}

/// `program`: every output, expanded, equals its expression.
fn program<'a>(
    ctx: &Ctx,
    inputs: &BTreeMap<&'a str, RatFun>,
    lines: &'a [Let],
    outputs: &BTreeMap<String, String>,
    equals: &BTreeMap<String, Expr>,
) -> Result<(), Failure> {
    // the inputs are the first names bound; a let may not rebind one
    let mut lets: BTreeMap<&str, RatFun> = inputs.clone();
    for l in lines {
        let name = l.name.as_str();
        if name.is_empty()
            || lets.contains_key(name)
            || ctx.ring().index(name).is_some()
            || parse_rational(name).is_ok()
        {
            return malformed(format!("let {name:?}: the name is empty, a number, a variable, or already bound"));
        }
        let value = run_let(ctx, &lets, l).map_err(|f| f.context(&format!("let {name}")))?;
        lets.insert(name, value);
    }
    if !outputs.keys().eq(equals.keys()) {
        return malformed("\"outputs\" and \"equals\" name different outputs".to_string());
    }
    for (name, target) in outputs {
        let got = arg(ctx, &lets, target)?;
        let Some(e) = equals.get(name) else { continue };
        let rest = got.residual(&ctx.env.scalar(e)?, ctx.ring())?;
        if !rest.is_zero() {
            return fails(format!(
                "output {name} differs from its expression: numerator of the difference {}",
                ctx.ring().show(&rest)
            ));
        }
    }
    Ok(())
}
