//! The independent cross-check: every identity the certificate proves,
//! re-evaluated exactly at random rational points with arithmetic that shares
//! no code with the prover.
//!
//! The certificate proves identities with Symbolica's polynomials. A bug in
//! that arithmetic (an exponent that wraps around, a dropped term) could make
//! a false identity look true *inside the prover*. This module checks the
//! same statements another way:
//!
//! - the design is read from its own source — the spec's [`Formula`]s, or the
//!   chained form's Proposition 4 written out as a spec
//!   ([`chained::spec_text`]) — and evaluated with `num-rational` big
//!   rationals;
//! - gradients and Hessians come from evaluating those formulas in a jet
//!   algebra ([`jet`]), not from symbolic derivatives;
//! - the prover's results (the annihilator `A`, the law `u = N/d`, `Q`, …) are
//!   taken as plain lists of terms ([`Sparse`]) and the emitted program as its
//!   expression graph ([`program`]), both evaluated with the same independent
//!   arithmetic;
//! - the linear algebra at a point (ranks, `(SᵀS)u = Sᵀv`, definiteness) is
//!   exact Gaussian elimination ([`exact`]).
//!
//! A polynomial identity that is false fails at a random point of a set of
//! size `N` with probability at least `1 − d/N` (Schwartz–Zippel, `d` its
//! degree); the points here have integer coordinates `|a| ≤ 2²⁰` (so `N` is
//! about 2²¹ per coordinate), drawn afresh in every run (so no design can be
//! tuned to them), and every identity is tested at each of them. A sign condition that
//! "holds" is tested for what it implies at each point (a matrix proven `⪰ 0`
//! is positive semidefinite there, exactly). Only conditions the prover says
//! hold are re-checked: a disagreement is a bug in one of the two, and the
//! run fails.

pub mod chained;
pub mod exact;
pub mod jet;
pub mod program;
pub mod sparse;

use num_traits::{Signed, Zero};
use rand::{Rng, SeedableRng};

use crate::certificate::{Check, Verdict};
use crate::formula::Formula;
use crate::notation::program::Program;
use exact::{Matrix, Q};
use jet::JetAlgebra;
use sparse::Powers;
pub use sparse::Sparse;

/// The design as given, in exact formulas. Variables: state `0..n`,
/// parameters `n..n + p`, and `Hs = H_ℓ − target` as variable `n + p` (in `J`,
/// `R` and the claims).
#[derive(Clone, Debug)]
pub struct Inputs {
    /// Number of state coordinates `n`.
    pub n: usize,
    /// Whether each parameter is declared `> 0` (else `≥ 0`).
    pub positive: Vec<bool>,
    /// `x_ℓ`, as state indices.
    pub ell: Vec<usize>,
    /// `x_0`, as state indices.
    pub zero: Vec<usize>,
    /// `S`, `n × m`: in the plant's own coordinates `z` when `coordinates` is
    /// set, else in `x`.
    pub s: Vec<Vec<Formula>>,
    /// `H_ℓ`.
    pub h_ell: Formula,
    /// `H_0`.
    pub h_zero: Formula,
    /// `β_ℓ`.
    pub target: Formula,
    /// `J_ℓ`.
    pub j_ell: Vec<Vec<Formula>>,
    /// `R_ℓ`.
    pub r_ell: Vec<Vec<Formula>>,
    /// `J_0`.
    pub j_zero: Vec<Vec<Formula>>,
    /// `R_0`.
    pub r_zero: Vec<Vec<Formula>>,
    /// The stated closed forms.
    pub claims: Claims<Formula>,
    /// `x = φ(z)` (over `z` and the parameters) and `z = φ⁻¹(x)` (over `x`).
    pub coordinates: Option<(Vec<Formula>, Vec<Formula>)>,
}

impl Inputs {
    /// The inputs of a spec's parsed expressions, with the partition and the
    /// parameters' declared signs.
    pub fn from_formulas(f: &crate::spec::Formulas, ell: Vec<usize>, zero: Vec<usize>, positive: Vec<bool>) -> Inputs {
        let c = &f.claims;
        Inputs {
            n: f.nstate,
            positive,
            ell,
            zero,
            s: f.s.clone(),
            h_ell: f.h_ell.clone(),
            h_zero: f.h_zero.clone(),
            target: f.target_level(),
            j_ell: f.j_ell.clone(),
            r_ell: f.r_ell.clone(),
            j_zero: f.j_zero.clone(),
            r_zero: f.r_zero.clone(),
            claims: Claims {
                energy_shaping: c.energy_shaping.clone(),
                pumping_damping: c.pumping_damping.clone(),
                shifted_energy_rate: c.shifted_energy_rate.clone(),
                zero_dynamics: c.zero_dynamics.clone(),
                dissipation: c.dissipation.clone(),
            },
            coordinates: f.coordinates.as_ref().map(|c| (c.to_design.clone(), c.to_original.clone())),
        }
    }
}

/// Closed forms stated for a design (by its source or by the prover).
#[derive(Clone, Debug, Default)]
pub struct Claims<T> {
    /// `u_ES`.
    pub energy_shaping: Option<Vec<T>>,
    /// `u_EPD`.
    pub pumping_damping: Option<Vec<T>>,
    /// `Ḣs`.
    pub shifted_energy_rate: Option<T>,
    /// `ẋ_0`.
    pub zero_dynamics: Option<Vec<T>>,
    /// `Q`.
    pub dissipation: Option<T>,
}

/// A vector of fractions with one denominator, `N / d`, as plain data.
#[derive(Clone, Debug, Default)]
pub struct Fraction {
    /// `N`.
    pub numerators: Vec<Sparse>,
    /// `d`.
    pub denominator: Sparse,
}

/// What the prover derived and certified, as plain data over the state and
/// the parameters (no `Hs` variable: it is expanded).
#[derive(Clone, Debug, Default)]
pub struct Claimed {
    /// `S` in the design coordinates.
    pub s: Vec<Vec<Sparse>>,
    /// `A`.
    pub a: Vec<Vec<Sparse>>,
    /// `H_ℓ`, `H_0`, `β_ℓ` as the prover read them.
    pub h_ell: Sparse,
    /// `H_0`.
    pub h_zero: Sparse,
    /// `β_ℓ`.
    pub target: Sparse,
    /// `J_ℓ`, `R_ℓ`, `J_0`, `R_0` as the prover read them.
    pub j_ell: Vec<Vec<Sparse>>,
    /// `R_ℓ`.
    pub r_ell: Vec<Vec<Sparse>>,
    /// `J_0`.
    pub j_zero: Vec<Vec<Sparse>>,
    /// `R_0`.
    pub r_zero: Vec<Vec<Sparse>>,
    /// `u`.
    pub u: Fraction,
    /// `u_ES`.
    pub energy_shaping: Fraction,
    /// `u_EPD`.
    pub pumping_damping: Fraction,
    /// `Q` derived along the closed loop, when the prover derived it.
    pub dissipation: Option<Sparse>,
    /// The verdict of every check of the certificate, by id.
    pub verdicts: Vec<(&'static str, Verdict)>,
    /// Whether C3 claims a strict minimum with `∇²H(0)` singular (its even
    /// form) rather than `∇²H(0) ≻ 0`.
    pub strict_minimum: bool,
}

/// How many points, and where the randomness comes from.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Random points per run (each identity is tested at every one).
    pub points: usize,
    /// A fixed seed (for tests); `None` draws one from the operating system.
    pub seed: Option<u64>,
}

impl Default for Options {
    fn default() -> Options {
        Options { points: 3, seed: None }
    }
}

/// Re-checks every condition of `claimed.verdicts` that holds, against
/// `inputs` and the emitted `program` (whose state is the plant's own
/// coordinates), and reports the outcome as the check `crosscheck.independent`.
pub fn cross_check(inputs: &Inputs, claimed: &Claimed, program: Option<&Program>, options: Options) -> Check {
    let seed = options.seed.or_else(crate::work_counters::fixed_seed).unwrap_or_else(os_seed);
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut run = Run { inputs, claimed, program, checked: 0, failure: None };
    for _ in 0..options.points.max(1) {
        let point = random_point(&mut rng, inputs);
        run.at(&point);
        if run.failure.is_some() {
            break;
        }
    }
    run.origin(&random_point(&mut rng, inputs));
    let condition =
        "every identity that holds re-evaluated at random rational points, with independent exact arithmetic"
            .to_string();
    let (verdict, detail, residual) = match run.failure {
        None => (
            Verdict::Holds,
            format!(
                "{} evaluations at {} random points (num-bigint rationals, jets for derivatives) agree with the certificate",
                run.checked,
                options.points.max(1)
            ),
            None,
        ),
        Some((id, what)) => (
            Verdict::Fails,
            format!("{id} does not hold at a random point (the prover says it does): {what}"),
            Some(what),
        ),
    };
    Check { id: "crosscheck.independent", condition, source: "independent evaluation", verdict, detail, residual }
}

/// A seed from the operating system's randomness (the keys of a fresh
/// `RandomState` are drawn from it once per process).
fn os_seed() -> u64 {
    use std::hash::{BuildHasher, Hasher};
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u64(0x5eed);
    h.finish()
}

/// An integer `a` with `|a| ≤ 2²⁰`.
fn random_integer(rng: &mut impl Rng) -> i64 {
    rng.random_range(-(1 << 20)..=(1 << 20))
}

/// State and parameters, integers: parameters declared `> 0` positive, `≥ 0`
/// nonnegative (zero one time in four, the boundary case).
fn random_point(rng: &mut impl Rng, inputs: &Inputs) -> Vec<Q> {
    let mut point: Vec<i64> = (0..inputs.n).map(|_| random_integer(rng)).collect();
    for &positive in &inputs.positive {
        let magnitude = random_integer(rng).abs();
        let value = match (positive, magnitude, rng.random_range(0..4)) {
            (true, 0, _) => 1,
            (false, _, 0) => 0,
            _ => magnitude,
        };
        point.push(value);
    }
    point.into_iter().map(|v| Q::from_integer(v.into())).collect()
}

struct Run<'a> {
    inputs: &'a Inputs,
    claimed: &'a Claimed,
    program: Option<&'a Program>,
    checked: usize,
    failure: Option<(&'static str, String)>,
}

/// What the design is at one point, computed from the inputs alone.
struct Design {
    /// State, parameters, `Hs`.
    full: Vec<Q>,
    /// State and parameters (the prover's variables).
    point: Vec<Q>,
    /// The same point as integers, for the prover's polynomials.
    integers: Vec<num_bigint::BigInt>,
    /// `S(x)` in the design coordinates.
    s: Matrix,
    grad_ell: Vec<Q>,
    grad_zero: Vec<Q>,
    j_ell: Matrix,
    r_ell: Matrix,
    j_zero: Matrix,
    r_zero: Matrix,
    /// `[J_ℓ∇H_ℓ ; (J_0 − R_0)∇H_0]` and `[−R_ℓ∇H_ℓ ; 0]`, in state order.
    shaping: Vec<Q>,
    epd: Vec<Q>,
    /// The plant's own coordinates `z = φ⁻¹(x)` (or `x`) and the parameters.
    code_point: Vec<Q>,
    /// `S` in the plant's own coordinates at `code_point`.
    s_code: Matrix,
}

impl Design {
    /// `Hs` at the point.
    fn shifted_energy(&self) -> &Q {
        &self.full[self.full.len() - 1]
    }

    /// `Q = ∇H_0ᵀR_0∇H_0 + ½·Hs·∇H_ℓᵀ(R_ℓ + R_ℓᵀ)∇H_ℓ` (eq. (q)) at the point.
    fn dissipation(&self) -> Q {
        let zero = exact::dot(&self.grad_zero, &exact::mul_vec(&self.r_zero, &self.grad_zero));
        let ell =
            exact::dot(&self.grad_ell, &exact::mul_vec(&exact::symmetric_part_twice(&self.r_ell), &self.grad_ell));
        zero + self.shifted_energy() * ell / Q::from_integer(2.into())
    }
}

fn eval_matrix(m: &[Vec<Formula>], values: &[Q]) -> Matrix {
    m.iter().map(|row| row.iter().map(|f| f.eval(values)).collect()).collect()
}

fn eval_sparse_matrix(m: &[Vec<Sparse>], point: &[num_bigint::BigInt], powers: &mut Powers) -> Matrix {
    m.iter().map(|row| row.iter().map(|p| p.eval(point, powers)).collect()).collect()
}

fn sub_matrix(a: &Matrix, b: &Matrix) -> Matrix {
    a.iter().zip(b).map(|(x, y)| x.iter().zip(y).map(|(p, q)| p - q).collect()).collect()
}

fn show(values: &[Q]) -> String {
    let shown: Vec<String> = values.iter().map(ToString::to_string).collect();
    format!("({})", shown.join(", "))
}

impl Run<'_> {
    fn holds(&self, id: &str) -> bool {
        self.claimed.verdicts.iter().any(|(i, v)| *i == id && *v == Verdict::Holds)
    }

    /// Records one evaluated identity; the first disagreement is kept.
    fn expect(&mut self, id: &'static str, ok: bool, what: impl FnOnce() -> String) {
        self.checked += 1;
        if !ok && self.failure.is_none() {
            self.failure = Some((id, what()));
        }
    }

    fn design(&self, point: &[Q]) -> Design {
        let i = self.inputs;
        let (n, np) = (i.n, i.positive.len());
        let no_derivatives = vec![false; n + np + 1];
        let plain = JetAlgebra { point, differentiate: &no_derivatives, second: false };
        let hs = plain.jet(&i.h_ell).value - plain.jet(&i.target).value;
        let mut full = point.to_vec();
        full.push(hs);
        let (code_point, s_code, s) = match &i.coordinates {
            None => {
                let s = eval_matrix(&i.s, &full);
                (point.to_vec(), s.clone(), s)
            }
            Some((to_design, to_original)) => {
                let mut z: Vec<Q> = to_original.iter().map(|f| f.eval(&full)).collect();
                z.extend_from_slice(&point[n..]);
                let s_z = eval_matrix(&i.s, &z);
                let wrt: Vec<bool> = (0..z.len()).map(|v| v < n).collect();
                let jets = JetAlgebra { point: &z, differentiate: &wrt, second: false };
                let jacobian: Matrix =
                    to_design.iter().map(|f| jets.jet(f)).map(|j| (0..n).map(|k| j.d(k)).collect()).collect();
                let m = s_z.first().map_or(0, Vec::len);
                let s_x = (0..n)
                    .map(|r| {
                        (0..m).map(|c| (0..n).fold(Q::zero(), |acc, k| acc + &jacobian[r][k] * &s_z[k][c])).collect()
                    })
                    .collect();
                (z, s_z, s_x)
            }
        };
        let wrt: Vec<bool> = (0..full.len()).map(|v| v < n).collect();
        let jets = JetAlgebra { point: &full, differentiate: &wrt, second: false };
        let (h_ell, h_zero) = (jets.jet(&i.h_ell), jets.jet(&i.h_zero));
        let grad_ell: Vec<Q> = i.ell.iter().map(|&k| h_ell.d(k)).collect();
        let grad_zero: Vec<Q> = i.zero.iter().map(|&k| h_zero.d(k)).collect();
        let (j_ell, r_ell) = (eval_matrix(&i.j_ell, &full), eval_matrix(&i.r_ell, &full));
        let (j_zero, r_zero) = (eval_matrix(&i.j_zero, &full), eval_matrix(&i.r_zero, &full));
        let mut shaping = vec![Q::zero(); n];
        let mut epd = vec![Q::zero(); n];
        let j_grad = exact::mul_vec(&j_ell, &grad_ell);
        let r_grad = exact::mul_vec(&r_ell, &grad_ell);
        for (slot, &k) in i.ell.iter().enumerate() {
            shaping[k] = j_grad[slot].clone();
            epd[k] = -&r_grad[slot];
        }
        let zero_field = exact::mul_vec(&sub_matrix(&j_zero, &r_zero), &grad_zero);
        for (slot, &k) in i.zero.iter().enumerate() {
            shaping[k] = zero_field[slot].clone();
        }
        Design {
            full,
            point: point.to_vec(),
            integers: point.iter().map(|v| v.to_integer()).collect(),
            s,
            grad_ell,
            grad_zero,
            j_ell,
            r_ell,
            j_zero,
            r_zero,
            shaping,
            epd,
            code_point,
            s_code,
        }
    }

    /// Every identity at one random point.
    fn at(&mut self, point: &[Q]) {
        let d = self.design(point);
        let mut powers = Powers::default();
        self.inputs_as_read(&d, &mut powers);
        // The prover's A at the point, once for the plant checks and C1.
        let a = eval_sparse_matrix(&self.claimed.a, &d.integers, &mut powers);
        self.plant(&d, &a);
        self.structure(&d);
        self.matching(&d, &a);
        self.law(&d, &mut powers);
        self.emitted(&d);
    }

    /// The prover read the same design the inputs state.
    fn inputs_as_read(&mut self, d: &Design, powers: &mut Powers) {
        let c = self.claimed;
        let same_matrix = |a: &Matrix, b: &[Vec<Sparse>], powers: &mut Powers| {
            a.len() == b.len() && eval_sparse_matrix(b, &d.integers, powers) == *a
        };
        let ok = same_matrix(&d.s, &c.s, powers)
            && same_matrix(&d.j_ell, &c.j_ell, powers)
            && same_matrix(&d.r_ell, &c.r_ell, powers)
            && same_matrix(&d.j_zero, &c.j_zero, powers)
            && same_matrix(&d.r_zero, &c.r_zero, powers);
        self.expect("design.read", ok, || "the prover's S, J or R differs from the spec's".into());
        let i = self.inputs;
        for (name, formula, sparse) in
            [("H_ℓ", &i.h_ell, &c.h_ell), ("H_0", &i.h_zero, &c.h_zero), ("the target", &i.target, &c.target)]
        {
            let (a, b) = (formula.eval(&d.full), sparse.eval(&d.integers, powers));
            self.expect("design.read", a == b, || format!("the prover's {name} is {b}, the spec's {a}"));
        }
    }

    fn plant(&mut self, d: &Design, a: &Matrix) {
        let n = self.inputs.n;
        let m = d.s.first().map_or(0, Vec::len);
        if self.holds("plant.annihilator") {
            let ats: Vec<Q> =
                exact::transpose_mul(a, a.first().map_or(0, Vec::len), &d.s, m).into_iter().flatten().collect();
            self.expect("plant.annihilator", ats.iter().all(Zero::is_zero), || format!("AᵀS = {}", show(&ats)));
        }
        if self.holds("plant.rank") {
            let (rs, ra) = (exact::rank(&d.s), exact::rank(a));
            self.expect("plant.rank", rs == m && ra == n - m, || format!("rank S = {rs}, rank A = {ra}"));
        }
        if self.holds("plant.coordinates")
            && let Some((to_design, to_original)) = &self.inputs.coordinates
        {
            let round_trip: Vec<Q> = to_design.iter().map(|f| f.eval(&d.code_point)).collect();
            self.expect("plant.coordinates", round_trip == d.point[..n], || {
                format!("φ(φ⁻¹(x)) = {} at x = {}", show(&round_trip), show(&d.point[..n]))
            });
            // And the other way round, at z = φ⁻¹(x): φ⁻¹(φ(z)) = z.
            let mut x = round_trip;
            x.extend_from_slice(&d.point[n..]);
            x.push(Q::zero());
            let z: Vec<Q> = to_original.iter().map(|f| f.eval(&x)).collect();
            self.expect("plant.coordinates", z == d.code_point[..n], || "φ⁻¹(φ(z)) ≠ z".into());
        }
    }

    fn structure(&mut self, d: &Design) {
        let i = self.inputs;
        if self.holds("structure.partition") {
            let stray = |f: &Formula, allowed: &[usize]| (0..i.n).any(|v| !allowed.contains(&v) && f.uses(v));
            let ok = !stray(&i.h_ell, &i.ell) && !stray(&i.h_zero, &i.zero);
            self.expect("structure.partition", ok, || "H_ℓ or H_0 depends on the other part of the state".into());
        }
        for (id, m) in [("structure.j_ell_skew", &d.j_ell), ("structure.j_zero_skew", &d.j_zero)] {
            if self.holds(id) {
                let sum = exact::symmetric_part_twice(m);
                self.expect(id, sum.iter().flatten().all(Zero::is_zero), || "J + Jᵀ ≠ 0".into());
            }
        }
        if self.holds("structure.r_zero_psd") {
            let skew = sub_matrix(&d.r_zero, &exact::transpose(&d.r_zero, d.r_zero.len()));
            let ok = skew.iter().flatten().all(Zero::is_zero) && exact::positive_semidefinite(&d.r_zero);
            self.expect("structure.r_zero_psd", ok, || "R_0 is not symmetric positive semidefinite".into());
        }
        if self.holds("C2.epd") {
            let hs = d.shifted_energy().clone();
            let scaled = |v: Q| if v.is_zero() { v } else { v * &hs };
            let m: Matrix = exact::symmetric_part_twice(&d.r_ell)
                .into_iter()
                .map(|row| row.into_iter().map(scaled).collect())
                .collect();
            self.expect("C2.epd", exact::positive_semidefinite(&m), || "(R_ℓ + R_ℓᵀ)·Hs is not ⪰ 0".into());
        }
    }

    fn matching(&mut self, d: &Design, a: &Matrix) {
        if !self.holds("C1.matching") {
            return;
        }
        let i = self.inputs;
        let k = a.first().map_or(0, Vec::len);
        let ell_field = exact::mul_vec(&sub_matrix(&d.j_ell, &d.r_ell), &d.grad_ell);
        let zero_field = exact::mul_vec(&sub_matrix(&d.j_zero, &d.r_zero), &d.grad_zero);
        // The field (J − R)∇H in state order, then Aᵀ times it (zeros skipped).
        let mut field = vec![Q::zero(); i.n];
        for (&r, v) in i.ell.iter().zip(ell_field).chain(i.zero.iter().zip(zero_field)) {
            field[r] = v;
        }
        let residual: Vec<Q> = exact::transpose_mul_vec(a, k, &field);
        self.expect("C1.matching", residual.iter().all(Zero::is_zero), || {
            format!("A_ℓᵀ(J_ℓ − R_ℓ)∇H_ℓ + A_0ᵀ(J_0 − R_0)∇H_0 = {}", show(&residual))
        });
    }

    /// `(SᵀS)⁻¹Sᵀv` at the point, by exact elimination.
    fn least_squares(s: &Matrix, v: &[Q]) -> Option<Vec<Q>> {
        let m = s.first().map_or(0, Vec::len);
        let st = exact::transpose(s, m);
        let gram: Matrix = st.iter().map(|row| st.iter().map(|col| exact::dot(row, col)).collect()).collect();
        exact::solve(&gram, &exact::mul_vec(&st, v))
    }

    fn law(&mut self, d: &Design, powers: &mut Powers) {
        let c = self.claimed;
        let total: Vec<Q> = d.shaping.iter().zip(&d.epd).map(|(a, b)| a + b).collect();
        let value = |f: &Fraction, powers: &mut Powers| -> Option<Vec<Q>> {
            let den = f.denominator.eval(&d.integers, powers);
            (!den.is_zero()).then(|| f.numerators.iter().map(|p| p.eval(&d.integers, powers) / &den).collect())
        };
        let (u, es, epd) = (value(&c.u, powers), value(&c.energy_shaping, powers), value(&c.pumping_damping, powers));
        if self.holds("law.polynomial") {
            let ok = u.is_some() && es.is_some() && epd.is_some();
            self.expect("law.polynomial", ok, || "a denominator of the law vanishes at the point".into());
        }
        let (Some(u), Some(es), Some(epd)) = (u, es, epd) else { return };
        if self.holds("law.closed_loop") {
            let su = exact::mul_vec(&d.s, &u);
            self.expect("law.closed_loop", su == total, || {
                format!("S·u = {}, (J − R)∇H = {}", show(&su), show(&total))
            });
        }
        if self.holds("law.split") {
            let sum: Vec<Q> = es.iter().zip(&epd).map(|(a, b)| a + b).collect();
            let derived = Self::least_squares(&d.s, &d.shaping) == Some(es.clone())
                && Self::least_squares(&d.s, &d.epd) == Some(epd.clone());
            self.expect("law.split", sum == u && derived, || {
                format!("u = {}, u_ES = {}, u_EPD = {}", show(&u), show(&es), show(&epd))
            });
        }
        let i = self.inputs;
        for (id, stated, derived) in [
            ("law.energy_shaping", &i.claims.energy_shaping, &es),
            ("law.pumping_damping", &i.claims.pumping_damping, &epd),
        ] {
            if let (true, Some(stated)) = (self.holds(id), stated) {
                let values: Vec<Q> = stated.iter().map(|f| f.eval(&d.full)).collect();
                self.expect(id, values == *derived, || format!("stated {}, derived {}", show(&values), show(derived)));
            }
        }
        self.identities(d, &u, powers);
    }

    /// `Ḣs`, `ẋ_0`, `V̇ = −Q` and `Q ≥ 0` along `ẋ = S·u`.
    fn identities(&mut self, d: &Design, u: &[Q], powers: &mut Powers) {
        let i = self.inputs;
        let xdot = exact::mul_vec(&d.s, u);
        let hs = d.shifted_energy().clone();
        let x_ell_dot: Vec<Q> = i.ell.iter().map(|&k| xdot[k].clone()).collect();
        let x_zero_dot: Vec<Q> = i.zero.iter().map(|&k| xdot[k].clone()).collect();
        let hs_rate = exact::dot(&d.grad_ell, &x_ell_dot);
        if self.holds("identity.shifted_energy_rate") {
            let expected = match &i.claims.shifted_energy_rate {
                Some(f) => f.eval(&d.full),
                None => -exact::dot(&d.grad_ell, &exact::mul_vec(&d.r_ell, &d.grad_ell)),
            };
            self.expect("identity.shifted_energy_rate", hs_rate == expected, || {
                format!("Ḣs = {hs_rate}, stated {expected}")
            });
        }
        if self.holds("identity.zero_dynamics") {
            let expected: Vec<Q> = match &i.claims.zero_dynamics {
                Some(fs) => fs.iter().map(|f| f.eval(&d.full)).collect(),
                None => exact::mul_vec(&sub_matrix(&d.j_zero, &d.r_zero), &d.grad_zero),
            };
            self.expect("identity.zero_dynamics", x_zero_dot == expected, || {
                format!("ẋ_0 = {}, stated {}", show(&x_zero_dot), show(&expected))
            });
        }
        let q_def = d.dissipation();
        let q_rate = -(&hs * &hs_rate + exact::dot(&d.grad_zero, &x_zero_dot));
        if self.holds("identity.lyapunov_rate") {
            let prover = self.claimed.dissipation.as_ref().map(|q| q.eval(&d.integers, powers));
            let ok = q_rate == q_def && prover.as_ref().is_none_or(|p| *p == q_def);
            self.expect("identity.lyapunov_rate", ok, || format!("−V̇ = {q_rate}, Q of eq. (q) = {q_def}"));
        }
        if let (true, Some(f)) = (self.holds("identity.dissipation"), &i.claims.dissipation) {
            let stated = f.eval(&d.full);
            self.expect("identity.dissipation", stated == q_def, || format!("Q = {q_def}, stated {stated}"));
        }
        if self.holds("identity.q_nonnegative") {
            self.expect("identity.q_nonnegative", !q_def.is_negative(), || format!("Q = {q_def} < 0"));
        }
    }

    /// Each emitted function, run in exact arithmetic, against the design.
    fn emitted(&mut self, d: &Design) {
        let Some(program) = self.program else { return };
        if !self.holds("emit.faithful") {
            return;
        }
        let i = self.inputs;
        let n = i.n;
        let hs = d.shifted_energy().clone();
        let (Some(u), Some(es), Some(epd)) = (
            Self::least_squares(&d.s, &d.shaping.iter().zip(&d.epd).map(|(a, b)| a + b).collect::<Vec<_>>()),
            Self::least_squares(&d.s, &d.shaping),
            Self::least_squares(&d.s, &d.epd),
        ) else {
            self.expect("emit.faithful", false, || "SᵀS is singular at the point".into());
            return;
        };
        let plain = JetAlgebra { point: &d.full, differentiate: &[], second: false };
        let (h_ell, h_zero) = (plain.jet(&i.h_ell).value, plain.jet(&i.h_zero).value);
        let half = Q::new(1.into(), 2.into());
        let q_def = d.dissipation();
        let expected = |name: &str| -> Option<Vec<Q>> {
            Some(match name {
                "control" => u.clone(),
                "energy_shaping" => es.clone(),
                "pumping_damping" => epd.clone(),
                "closed_loop" => exact::mul_vec(&d.s_code, &u),
                "partial_energy" => vec![h_ell.clone()],
                "total_energy" => vec![&h_ell + &h_zero],
                "lyapunov" => vec![&half * &hs * &hs + &h_zero],
                "dissipation" => vec![q_def.clone()],
                _ => return None,
            })
        };
        for f in &program.functions {
            let Some(want) = expected(f.name) else { continue };
            let got = program::outputs(program, f, &d.code_point[..n], &d.code_point[n..]);
            let ok = got.as_ref().is_ok_and(|g| *g == want);
            self.expect("emit.faithful", ok, || match &got {
                Ok(g) => format!("{} returns {}, the design gives {}", f.name, show(g), show(&want)),
                Err(e) => format!("{}: {e}", f.name),
            });
        }
    }

    /// C3 at the origin, for the parameters of `random` (a random point):
    /// `∇H(0) = 0`, and `∇²H(0) ≻ 0` — or, for a claimed strict minimum with
    /// a singular Hessian, `H(x) > H(0)` at the random state `x ≠ 0`.
    fn origin(&mut self, random: &[Q]) {
        if !self.holds("C3.minimum") || self.failure.is_some() {
            return;
        }
        let i = self.inputs;
        let n = i.n;
        let params = &random[n..];
        let mut point = vec![Q::zero(); n];
        point.extend_from_slice(params);
        point.push(Q::zero());
        let wrt: Vec<bool> = (0..point.len()).map(|v| v < n).collect();
        let jets = JetAlgebra { point: &point, differentiate: &wrt, second: true };
        let (a, b) = (jets.jet(&i.h_ell), jets.jet(&i.h_zero));
        let gradient_zero = (0..n).all(|k| (a.d(k) + b.d(k)).is_zero());
        if self.claimed.strict_minimum {
            // H(x) > H(0) at the random state x (when it is not the origin)
            let mut x = random.to_vec();
            x.push(Q::zero());
            let none = vec![false; x.len()];
            let plain = JetAlgebra { point: &x, differentiate: &none, second: false };
            let above = plain.jet(&i.h_ell).value + plain.jet(&i.h_zero).value > a.value.clone() + b.value.clone();
            let moved = random[..n].iter().any(|v| !v.is_zero());
            return self.expect("C3.minimum", gradient_zero && (!moved || above), || {
                "∇H(0) ≠ 0, or H(x) ≤ H(0) at the random point".into()
            });
        }
        let hessian: Matrix = (0..n).map(|r| (0..n).map(|c| a.dd(r, c) + b.dd(r, c)).collect()).collect();
        self.expect("C3.minimum", gradient_zero && exact::positive_definite(&hessian), || {
            "∇H(0) ≠ 0 or ∇²H(0) is not positive definite".into()
        });
    }
}
