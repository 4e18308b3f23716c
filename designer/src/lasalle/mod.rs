//! The LaSalle step of Proposition 1, computed exactly: the largest
//! invariant set of the closed loop inside `{Q = 0}`, as a union of real
//! algebraic sets, each classified.
//!
//! With `V̇ = −Q ≤ 0` (eq. (dotv), certified), LaSalle's invariance principle
//! says that every bounded trajectory converges to the largest invariant set
//! `M` contained in `{Q = 0}`. This module computes `M`:
//!
//! 1. **`{Q = 0}` by real generators.** When `R_0 ⪰ 0` and the EPD matrix
//!    `(R_ℓ + R_ℓᵀ)·Hs ⪰ 0` are certified (C2), `Q` is a sum of two quadratic
//!    forms of positive semidefinite matrices, and `vᵀMv = 0` holds for
//!    `M ⪰ 0` exactly when `Mv = 0`; so `{Q = 0}` is the real zero set of the
//!    entries of `R_0∇H_0` and of `Hs·(R_ℓ + R_ℓᵀ)∇H_ℓ` (for the chained form
//!    `x2²x3` and `2γ·Hs²·x2`). Otherwise `Q` itself is the generator.
//! 2. **Components.** A generator that factors splits its set: `{f·g = 0}`
//!    is `{f = 0} ∪ {g = 0}` ([`ideal::vanishing_factors`]; repeated factors
//!    count once, positive parameters never vanish).
//! 3. **Invariance.** A point's trajectory stays in the zero set of `g` exactly
//!    when every Lie derivative `L_f^k g` vanishes at the point (the
//!    trajectory is analytic in `t`, with Taylor coefficients `L_f^k g/k!`).
//!    So `M` is the zero set of the smallest ideal holding the generators and
//!    closed under `L_f` (`f` the closed loop): Lie derivatives are added,
//!    and split into components by their factors, until each component's
//!    ideal contains the Lie derivatives of its whole Gröbner basis
//!    ([`ideal::Ideal`], membership over `ℚ[x, parameters]`, so for every
//!    admissible value of the parameters). Nothing is dropped but empty
//!    components (basis `{1}`) and components inside another.
//! 4. **Classification.** A component on which `V` vanishes (`V` in its
//!    ideal) is the target set `{Hs = 0, H_0 = 0}` (or part of it); the others
//!    are undesired limits. A component on which the whole closed loop
//!    vanishes consists of equilibria. For the chained form the sets the paper
//!    names are recognised: Proposition 2's inadmissible initial set
//!    `h = (x1² + x2²)·x3² = 0` and Proposition 4's undesired set
//!    `{x2 = 0, x1 + x3x4 + … + x(n−1)xn = 0}`.
//!
//! The sets are exact; their union is `M` (over the reals: every real point
//! of `M` lies in one of them, and each is invariant). Which starts go where
//! is not decided here: that is the basin of each set (simulation, `sweep`).

pub mod ideal;

use crate::algebra::matrix::lie_derivative;
use crate::algebra::{Poly, Ring, add, mul};
use crate::design::Design;
use crate::plant::Plant;
use ideal::{Ideal, vanishing_factors};

/// The budget of Lie derivatives, shared by all components: this many per
/// component of [`MAX_COMPONENTS`].
const MAX_ROUNDS: usize = 12;

/// At most this many components at any time.
const MAX_COMPONENTS: usize = 32;

/// What a component of the largest invariant set is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// `V = 0` on it (`Hs` and `H_0`, or `V`, in its ideal): (part of) the
    /// target set `{Hs = 0, H_0 = 0}`.
    Target,
    /// `V ≠ 0` at a real point of it (exhibited, admissible parameters): a
    /// limit the design does not want.
    Undesired,
    /// Neither proven.
    Unclassified,
}

/// One component of the largest invariant set in `{Q = 0}`.
#[derive(Clone, Debug)]
pub struct InvariantSet {
    /// The equations of the set (`g = 0` for each), its ideal's generators
    /// as found.
    pub equations: Vec<Poly>,
    /// Its reduced Gröbner basis.
    basis: Ideal,
    /// Target or undesired.
    pub kind: Kind,
    /// Whether the closed loop vanishes on the whole set (every point an equilibrium).
    pub equilibria: bool,
    /// The paper's name for the set, when it names it.
    pub paper: Option<&'static str>,
}

impl InvariantSet {
    /// Whether the set's ideal contains `p` (`p` vanishes on the set).
    pub fn vanishes(&self, p: &Poly) -> bool {
        self.basis.contains(p)
    }
}

/// The result of the analysis.
#[derive(Clone, Debug)]
pub enum Invariance {
    /// The largest invariant set in `{Q = 0}`, as the union of these sets.
    Found {
        /// The components, target sets first.
        sets: Vec<InvariantSet>,
        /// How `{Q = 0}` was written by real generators.
        zero_set: ZeroSet,
        /// Why `V` is radially unbounded (then every trajectory is bounded),
        /// when it is proven.
        bounded: Option<Proper>,
    },
    /// Not computed, and why (a premise not certified, or the budget of rounds).
    NotFound(String),
}

/// Why `H` is proper, which makes `V = Hs²/2 + H_0` radially unbounded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Proper {
    /// A sum of even terms with positive coefficients and a pure power of every coordinate.
    EvenForm,
    /// A positive definite quadratic form in every coordinate.
    QuadraticForm,
    /// `H − H(0) ≥ ε·Σ x_i^(2k_i)` by a sum of squares.
    SumOfSquares,
}

impl Proper {
    /// The first reason that holds of `plant`'s `H`, if any.
    fn of(plant: &Plant, design: &Design) -> Option<Proper> {
        let (h, n) = (design.total_energy(), plant.n());
        if crate::certificate::minimum::even_positive_form(&h, n).is_some() {
            Some(Proper::EvenForm)
        } else if ideal::positive_definite_quadratic_form(&h, n).is_some_and(|vars| vars.len() == n) {
            Some(Proper::QuadraticForm)
        } else {
            crate::certificate::minimum::sos_strict_minimum(&h, plant).map(|_| Proper::SumOfSquares)
        }
    }

    /// The words of the statement.
    fn reason(self) -> &'static str {
        match self {
            Proper::EvenForm => {
                "H is a sum of even terms with positive coefficients and a pure power of every coordinate"
            }
            Proper::QuadraticForm => "H is a positive definite quadratic form",
            Proper::SumOfSquares => "H − H(0) ≥ ε·Σ x_i^(2k_i) by a sum of squares",
        }
    }
}

/// How `{Q = 0}` was written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ZeroSet {
    /// From `R_0∇H_0 = 0` and `(R_ℓ + R_ℓᵀ)Hs∇H_ℓ = 0` (both matrices proven `⪰ 0`).
    SemidefiniteFactors,
    /// From `Q = 0` itself.
    Dissipation,
}

/// What the analysis reads: the certified design and its closed loop.
pub struct Inputs<'a> {
    /// The plant.
    pub plant: &'a Plant,
    /// The design.
    pub design: &'a Design,
    /// `ẋ = S(x)u(x)`, polynomial.
    pub xdot: &'a [Poly],
    /// `Q = −V̇`, certified.
    pub dissipation: &'a Poly,
    /// Whether `R_0 ⪰ 0` and C2 (`(R_ℓ + R_ℓᵀ)Hs ⪰ 0`) are certified.
    pub semidefinite: bool,
}

/// The largest invariant set of the closed loop in `{Q = 0}` (module docs).
pub fn largest_invariant_set(inputs: &Inputs<'_>) -> Invariance {
    let Inputs { plant, design, xdot, dissipation, semidefinite } = *inputs;
    let ring = &plant.ring;
    let hs = design.shifted_energy();
    let (generators, zero_set) = if semidefinite {
        (semidefinite_generators(plant, design, &hs), ZeroSet::SemidefiniteFactors)
    } else {
        (vec![vec![dissipation.clone()]], ZeroSet::Dissipation)
    };
    let generators: Vec<Vec<Poly>> =
        generators.into_iter().filter(|product| product.iter().all(|p| !p.is_zero())).collect();
    if generators.is_empty() {
        // Q ≡ 0 (V̇ ≡ 0): every point is in {Q = 0}, which is invariant.
        return Invariance::NotFound(
            "Q is identically zero, so {Q = 0} is the whole state space and LaSalle's principle says nothing".into(),
        );
    }
    let known = [&hs];
    let mut open: Vec<Vec<Poly>> = vec![Vec::new()];
    for product in &generators {
        let mut factors: Vec<Poly> = Vec::new();
        for f in product.iter().flat_map(|p| vanishing_factors(p, ring, &known)) {
            ideal::push_distinct(&mut factors, f);
        }
        open = split(open, &factors, ring);
        if open.len() > MAX_COMPONENTS {
            return Invariance::NotFound(format!("{{Q = 0}} splits into more than {MAX_COMPONENTS} components"));
        }
    }
    let mut done: Vec<(Vec<Poly>, Ideal)> = Vec::new();
    let mut rounds = 0usize;
    loop {
        // The largest sets first (fewest equations), and none whose equations
        // hold another's: it lies inside that one.
        open = without_supersets(open);
        open.sort_by_key(|e| std::cmp::Reverse(e.len()));
        let Some(equations) = open.pop() else { break };
        let basis = Ideal::new(&equations);
        if basis.is_whole() || done.iter().any(|(_, d)| basis.contains_ideal(d)) {
            continue; // empty, or inside a set already closed
        }
        let new: Option<Poly> =
            basis.basis.iter().map(|b| basis.reduce(&lie_derivative(b, xdot))).find(|r| !r.is_zero());
        match new {
            None => {
                done.retain(|(_, d)| !d.contains_ideal(&basis));
                done.push((equations, basis));
            }
            Some(r) => {
                rounds += 1;
                if rounds > MAX_ROUNDS * MAX_COMPONENTS {
                    return Invariance::NotFound(format!(
                        "the ideals did not close under the closed loop within {} Lie derivatives",
                        MAX_ROUNDS * MAX_COMPONENTS
                    ));
                }
                let factors = vanishing_factors(&r, ring, &known);
                if factors.is_empty() {
                    continue; // a nonzero constant: the component is empty
                }
                open.extend(split(vec![equations], &factors, ring));
                if open.len() + done.len() > MAX_COMPONENTS {
                    return Invariance::NotFound(format!("more than {MAX_COMPONENTS} invariant components"));
                }
            }
        }
    }
    let mut sets: Vec<InvariantSet> = done
        .into_iter()
        .map(|(equations, basis)| {
            let kind = classify(plant, design, &hs, &basis);
            let equilibria = xdot.iter().all(|f| basis.contains(f));
            let paper = paper_name(plant, design, &basis, kind);
            InvariantSet { equations, basis, kind, equilibria, paper }
        })
        .collect();
    sets.sort_by_key(|s| (s.kind != Kind::Target, s.equations.len()));
    Invariance::Found { sets, zero_set, bounded: Proper::of(plant, design) }
}

/// Target when `Hs` and `H_0` lie in the ideal (or `V`, when it is small
/// enough to reduce); undesired when `V ≠ 0` at a real point of the set
/// ([`real_point`]).
fn classify(plant: &Plant, design: &Design, hs: &Poly, basis: &Ideal) -> Kind {
    // H_0 first: it is short, and when it is outside the ideal Hs (whose
    // normal form modulo x1 + x3x4 + … has O(n²) terms) is not divided.
    if basis.contains(&design.h_zero) && basis.contains(hs) {
        return Kind::Target;
    }
    for attempt in 0..3 {
        if let Some(point) = real_point(&plant.ring, basis, attempt) {
            // V = Hs²/2 + H_0 (eq. (v)), from the two short polynomials.
            let (h, h0) = (crate::algebra::eval(hs, &point), crate::algebra::eval(&design.h_zero, &point));
            let v = &(&(&h * &h) / &crate::algebra::Rational::from(2)) + &h0;
            if !v.is_zero() {
                return Kind::Undesired;
            }
        }
    }
    let v = design.lyapunov();
    if v.nterms() <= REDUCE_V_UP_TO_TERMS && basis.contains(&v) { Kind::Target } else { Kind::Unclassified }
}

/// `V` is reduced modulo a set's ideal only up to this size (the `O(n²)`
/// terms of a high order take seconds to divide).
const REDUCE_V_UP_TO_TERMS: usize = 4096;

/// A real point of the zero set of `basis` with admissible parameters, when
/// the basis is solved for distinct state coordinates: every element
/// `c·x_v^d + r` (`d` 1 or 2) with `r` free of every element's leading
/// coordinate. The other coordinates take small integers, the parameters
/// halves of small squares (positive ones positive; `attempt` varies both),
/// and each leading coordinate `−r/c` (`d = 1`) or its square root when that
/// is a rational square (`d = 2`; `None` otherwise).
fn real_point(ring: &Ring, basis: &Ideal, attempt: u64) -> Option<Vec<crate::algebra::Rational>> {
    use crate::algebra::Rational;
    let mut leads: Vec<(usize, u16, Rational)> = Vec::new();
    for b in &basis.basis {
        let lead = b.into_iter().last()?;
        let mut vars = lead.exponents.iter().enumerate().filter(|(_, e)| **e > 0);
        let (v, &d) = vars.next()?;
        if d > 2 || vars.next().is_some() || v >= ring.nstate() {
            return None;
        }
        leads.push((v, d, lead.coefficient.clone()));
    }
    let lead_vars: Vec<usize> = leads.iter().map(|(v, _, _)| *v).collect();
    for b in &basis.basis {
        let lead = b.into_iter().last()?;
        for t in b.into_iter().filter(|t| t.exponents != lead.exponents) {
            if lead_vars.iter().any(|&v| t.exponents[v] > 0) {
                return None;
            }
        }
    }
    let n = ring.nstate();
    let mut point: Vec<Rational> = (0..ring.nvars())
        .map(|v| {
            let a = attempt as i64;
            if v < n {
                Rational::from(a + 1 + (v % 2) as i64)
            } else {
                let k = a + 2 + (v % 3) as i64;
                Rational::from((k * k, 2))
            }
        })
        .collect();
    for (b, (v, d, c)) in basis.basis.iter().zip(&leads) {
        point[*v] = Rational::zero();
        let value = -(&crate::algebra::eval(b, &point) / c);
        point[*v] = if *d == 1 { value } else { rational_sqrt(&value)? };
    }
    Some(point)
}

/// `√q` when `q ≥ 0` is the square of a rational.
fn rational_sqrt(q: &crate::algebra::Rational) -> Option<crate::algebra::Rational> {
    use num_traits::Signed;
    let q = crate::algebra::to_big(q);
    if q.is_negative() {
        return None;
    }
    let (n, d) = (q.numer().sqrt(), q.denom().sqrt());
    (&n * &n == *q.numer() && &d * &d == *q.denom())
        .then(|| crate::algebra::from_big(&num_rational::BigRational::new(n, d)))
}

/// The entries of `R_0∇H_0` and of `Hs·(R_ℓ + R_ℓᵀ)∇H_ℓ`, each as the
/// factors whose product it is (`Hs` kept apart: the product has `O(n²)`
/// terms at order `n`, and would only be divided by `Hs` again).
fn semidefinite_generators(plant: &Plant, design: &Design, hs: &Poly) -> Vec<Vec<Poly>> {
    let g0 = design.grad_zero(plant);
    let gl = design.grad_ell(plant);
    let sym = design.r_ell.add(&design.r_ell.transpose());
    let zero = design.r_zero.mul_vec(&g0).into_iter().filter(|p| !p.is_zero()).map(|p| vec![p]);
    let ell = sym.mul_vec(&gl).into_iter().filter(|p| !p.is_zero()).map(|p| vec![p, hs.clone()]);
    zero.chain(ell).collect()
}

/// Every component of `open` with one of `factors` added (one component per
/// factor, or per real alternative of a factor: [`ideal::real_alternatives`]);
/// no factor (a generator that never vanishes) empties the set.
fn split(open: Vec<Vec<Poly>>, factors: &[Poly], ring: &Ring) -> Vec<Vec<Poly>> {
    let alternatives: Vec<Vec<Poly>> = factors.iter().flat_map(|f| ideal::real_alternatives(f, ring)).collect();
    let mut out = Vec::with_capacity(open.len() * alternatives.len());
    for equations in open {
        for alternative in &alternatives {
            let mut e = equations.clone();
            for f in alternative {
                ideal::push_distinct(&mut e, f.clone());
            }
            out.push(e);
        }
    }
    out
}

/// `sets` without any whose equations include all of another's (its zero
/// set lies inside the other's), nor repeats.
fn without_supersets(sets: Vec<Vec<Poly>>) -> Vec<Vec<Poly>> {
    let holds = |a: &[Poly], b: &[Poly]| b.iter().all(|g| a.iter().any(|f| ideal::same_up_to_scale(f, g)));
    let mut out: Vec<Vec<Poly>> = Vec::new();
    for s in sets {
        if out.iter().any(|o| holds(&s, o)) {
            continue;
        }
        out.retain(|o| !holds(o, &s));
        out.push(s);
    }
    out
}

/// The paper's name for a set of the chained form's design, when it has one.
fn paper_name(plant: &Plant, design: &Design, basis: &Ideal, kind: Kind) -> Option<&'static str> {
    let chained = design.source == "Proposition 2" || design.source == "Proposition 4";
    if !chained {
        return None;
    }
    let ring = &plant.ring;
    let n = plant.n();
    if kind == Kind::Target {
        return None;
    }
    if n == 3 {
        let (x1, x2, x3) = (ring.x(1), ring.x(2), ring.x(3));
        let h = mul(&add(&mul(&x1, &x1), &mul(&x2, &x2)), &mul(&x3, &x3));
        return basis.contains(&h).then_some("inside Proposition 2's inadmissible initial set h = (x1² + x2²)·x3² = 0");
    }
    let s4 = Ideal::new(&[ring.x(2), Design::proposition4_chain(ring, n)]);
    (basis.contains_ideal(&s4) && s4.contains_ideal(basis))
        .then_some("Proposition 4's undesired set {x2 = 0, x1 + x3x4 + … + x(n−1)xn = 0}")
}

/// The analysis for a reader and for a program: the statement it proves and
/// each set's equations in the paper's notation.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Rendered {
    /// What is proven, in one sentence (or why nothing is).
    pub statement: String,
    /// Whether the sets were found.
    pub found: bool,
    /// Whether every trajectory is bounded (`V` radially unbounded).
    pub trajectories_bounded: bool,
    /// The components of the largest invariant set in `{Q = 0}`.
    pub sets: Vec<RenderedSet>,
}

/// One set of [`Rendered`].
#[derive(Clone, Debug, serde::Serialize)]
pub struct RenderedSet {
    /// Its equations, `g = 0` each.
    pub equations: Vec<String>,
    /// Target, undesired or unclassified.
    pub kind: Kind,
    /// Whether every point of it is an equilibrium of the closed loop.
    pub equilibria: bool,
    /// The paper's name for it, when the paper names it.
    pub paper: Option<String>,
}

impl Invariance {
    /// The analysis in the paper's notation (`Hs` named where shorter).
    pub fn render(&self, plant: &Plant, design: &Design) -> Rendered {
        match self {
            Invariance::NotFound(why) => Rendered {
                statement: format!("The largest invariant set in {{Q = 0}} was not computed: {why}."),
                found: false,
                trajectories_bounded: false,
                sets: Vec::new(),
            },
            Invariance::Found { sets, zero_set, bounded } => {
                let notation = crate::notation::Notation::new(&plant.ring, &design.shifted_energy());
                let how = match zero_set {
                    ZeroSet::SemidefiniteFactors => {
                        "{Q = 0} = {R_0∇H_0 = 0, (R_ℓ + R_ℓᵀ)Hs∇H_ℓ = 0} (both matrices ⪰ 0)"
                    }
                    ZeroSet::Dissipation => "{Q = 0}",
                };
                let who = match bounded {
                    Some(p) => format!("and V is radially unbounded ({}), so every trajectory", p.reason()),
                    None => "so every bounded trajectory".to_string(),
                };
                let statement = format!(
                    "V̇ = −Q ≤ 0 {who} converges to the largest invariant set in {how}: the union of the {} sets below, exactly (the ideal of each, over ℚ[x, parameters], holds the Lie derivatives of its Gröbner basis along the closed loop)",
                    sets.len()
                );
                Rendered {
                    statement,
                    found: true,
                    trajectories_bounded: bounded.is_some(),
                    sets: sets
                        .iter()
                        .map(|s| RenderedSet {
                            equations: s.equations.iter().map(|g| format!("{} = 0", notation.pretty(g))).collect(),
                            kind: s.kind,
                            equilibria: s.equilibria,
                            paper: s.paper.map(str::to_string),
                        })
                        .collect(),
                }
            }
        }
    }
}

impl InvariantSet {
    /// The largest `|g(point)|` over the set's equations, in floating point
    /// (`point`: the state, then the parameters): how far a simulated state
    /// is from satisfying them.
    pub fn residual(&self, point: &[f64]) -> f64 {
        use num_traits::ToPrimitive;
        self.equations
            .iter()
            .map(|g| {
                g.into_iter()
                    .map(|t| {
                        let c = crate::algebra::to_big(t.coefficient).to_f64().unwrap_or(f64::NAN);
                        t.exponents.iter().zip(point).fold(c, |acc, (&e, &x)| acc * x.powi(i32::from(e)))
                    })
                    .sum::<f64>()
                    .abs()
            })
            .fold(0.0, f64::max)
    }
}
