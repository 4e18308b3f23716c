//! C3, the minimum condition (eq. (minconh)): `∇H(0) = 0` and `∇²H(0) ≻ 0`.
//!
//! What is proven is exactly that: the origin is a strict, isolated local
//! minimum of `H`. When `∇²H` is constant (`H` quadratic, every chained order
//! and the shipped specs) this is positive definiteness everywhere, so `H` is
//! a positive definite quadratic form: the minimum is global and `H` is
//! proper (radially unbounded). For any other `H` with `∇²H(0) ≻ 0` nothing
//! is claimed away from the origin, and the verdict says "local". With
//! `∇²H(0)` singular, an even positive form ([`even_positive_form`]) or a sum
//! of squares of `H − H(0) − ε·Σ x_i^(2k_i)` proves a strict *global*
//! minimum and a proper `H`; the condition then says "strict minimum".

use super::{Check, RESIDUAL_TERMS};
use crate::algebra::display;
use crate::algebra::matrix::{gradient, hessian};
use crate::algebra::sign::constant_positive_definite;
use crate::design::Design;
use crate::plant::Plant;

/// The condition C3 states when `∇²H(0)` is singular but an even form proves
/// the minimum (issue: C3 beyond quadratics).
pub const STRICT_MINIMUM: &str = "∇H(0) = 0 and 0 is the strict minimum of H (∇²H(0) singular)";

/// When `H − H(0)` (its terms with a state coordinate) has only rational
/// coefficients `> 0` and even powers of the state, and holds a pure power
/// `x_i^(2k_i)` of every coordinate: the smallest such `k_i` per coordinate.
/// Then `H(x) − H(0) ≥ Σ c_i·x_i^(2k_i)`, which is `> 0` for `x ≠ 0` and
/// unbounded as `|x| → ∞`.
pub(crate) fn even_positive_form(h: &crate::algebra::Poly, n: usize) -> Option<Vec<u16>> {
    let even_positive = h.into_iter().all(|t| {
        let (state, params) = t.exponents.split_at(n);
        state.iter().all(|&e| e == 0) // H(0)
            || (params.iter().all(|&e| e == 0)
                && crate::algebra::to_big(t.coefficient) > num_rational::BigRational::from_integer(0.into())
                && state.iter().all(|e| e % 2 == 0))
    });
    if even_positive { pure_even_powers(h, n) } else { None }
}

/// `p` at `x = 0`: its terms in which no state coordinate occurs.
fn at_origin(p: &crate::algebra::Poly, n: usize) -> crate::algebra::Poly {
    let mut out = p.zero();
    for t in p.into_iter().filter(|t| t.exponents[..n].iter().all(|&e| e == 0)) {
        out.append_monomial(t.coefficient.clone(), t.exponents);
    }
    out
}

/// Whether `∇²H(0)` is a constant positive definite matrix (positive pivots).
pub(crate) fn positive_definite_at_origin(h: &crate::algebra::Poly, n: usize) -> bool {
    let state: Vec<usize> = (0..n).collect();
    constant_positive_definite(&hessian(h, &state).map(|p| at_origin(p, n))) == Some(Ok(()))
}

/// For each coordinate, the smallest `k` with `x_i^(2k)` a term of `H`
/// with a positive rational coefficient (`None` if a coordinate has none).
fn pure_even_powers(h: &crate::algebra::Poly, n: usize) -> Option<Vec<u16>> {
    let mut pure: Vec<Option<u16>> = vec![None; n];
    for t in h.into_iter() {
        let (state, params) = t.exponents.split_at(n);
        let nonzero: Vec<usize> = (0..n).filter(|&i| state[i] > 0).collect();
        let positive = params.iter().all(|&e| e == 0)
            && crate::algebra::to_big(t.coefficient) > num_rational::BigRational::from_integer(0.into());
        if let [i] = nonzero[..]
            && positive
            && state[i] % 2 == 0
        {
            let k = state[i] / 2;
            pure[i] = Some(pure[i].map_or(k, |old| old.min(k)));
        }
    }
    pure.into_iter().collect()
}

/// A strict global minimum with a singular Hessian, by a sum of squares:
/// `H − H(0) − ε·Σ_i x_i^(2k_i)` (the lowest pure even power of each
/// coordinate in `H`) proven `≥ 0` for every state and every admissible
/// value of the parameters (the sign prover may use their declared signs),
/// for `ε = 1/2, 1/8, 1/64`. Then `H(x) − H(0) ≥ ε·Σ x_i^(2k_i)`,
/// which is `> 0` for `x ≠ 0` and unbounded as `|x| → ∞`. The `ε` and the
/// squares, when found.
pub(crate) fn sos_strict_minimum(h: &crate::algebra::Poly, plant: &Plant) -> Option<(Vec<u16>, String, String)> {
    let n = plant.n();
    let powers = pure_even_powers(h, n)?;
    let ring = &plant.ring;
    let mut floor = ring.zero();
    for (i, &k) in powers.iter().enumerate() {
        let mut term = ring.rational(1, 1);
        for _ in 0..2 * k {
            term = crate::algebra::mul(&term, &ring.var(i));
        }
        floor = crate::algebra::add(&floor, &term);
    }
    let mut rest = ring.zero(); // H − H(0)
    for t in h.into_iter().filter(|t| t.exponents[..n].iter().any(|&e| e > 0)) {
        rest.append_monomial(t.coefficient.clone(), t.exponents);
    }
    for (num, den) in [(1, 2), (1, 8), (1, 64)] {
        let p = crate::algebra::sub(&rest, &crate::algebra::mul(&floor, &ring.rational(num, den)));
        if let crate::algebra::sign::Sign::Nonnegative(proof) = crate::algebra::sign::nonnegative(&p, ring, &[]) {
            return Some((powers, format!("{num}/{den}"), proof));
        }
    }
    None
}

/// `∇H(0) = 0` (every gradient entry vanishes at `x = 0`, for all parameters)
/// and `∇²H(0) ≻ 0` (positive pivots in exact elimination): a strict local
/// minimum at 0. When `∇²H` is constant, this is positive definiteness
/// everywhere, and the origin is the strict global minimum of the quadratic `H`.
pub fn minimum(plant: &Plant, design: &Design) -> Check {
    let builder = Check::new("C3.minimum", "C3, eq. (minconh)", "∇H(0) = 0 and ∇²H(0) ≻ 0");
    let h = design.total_energy();
    let n = plant.n();
    let state: Vec<usize> = (0..n).collect();
    // p(0, γ, β): the terms in which no state coordinate occurs.
    let at_origin = |p: &crate::algebra::Poly| at_origin(p, n);
    for (i, g) in gradient(&h, &state).iter().enumerate() {
        let g0 = at_origin(g);
        if !g0.is_zero() {
            return builder.fails(
                format!("∂H/∂{} does not vanish at x = 0", plant.state_name(i)),
                format!("∂H/∂{}(0) = {}", plant.state_name(i), display(&g0, RESIDUAL_TERMS)),
            );
        }
    }
    let hess = hessian(&h, &state);
    let constant = hess.is_constant();
    let hess0 = hess.map(at_origin);
    match constant_positive_definite(&hess0) {
        None => builder.not_proven("∇²H(0) depends on the parameters; its definiteness is not examined"),
        Some(Err(k)) => match even_positive_form(&h, n) {
            // ∇²H(0) singular, yet 0 a strict minimum: say exactly that (not "∇²H(0) ≻ 0")
            Some(powers) => Check::new("C3.minimum", "C3, eq. (minconh)", STRICT_MINIMUM).holds(format!(
                "∇²H(0) is singular (pivot {}), but H − H(0) is a sum of even monomials of the state with positive rational \
                 coefficients and holds the pure power {} of every coordinate: H(x) − H(0) ≥ Σ c_i·x_i^(2k_i) > 0 for x ≠ 0, \
                 so 0 is the strict global minimum and H is proper",
                k + 1,
                powers.iter().enumerate().map(|(i, k)| format!("{}^{}", plant.state_name(i), 2 * k)).collect::<Vec<_>>().join(", ")
            )),
            None => match sos_strict_minimum(&h, plant) {
                Some((powers, eps, proof)) => Check::new("C3.minimum", "C3, eq. (minconh)", STRICT_MINIMUM).holds(format!(
                    "∇²H(0) is singular (pivot {}), but H − H(0) − ε·({}) ≥ 0 with ε = {eps} ({proof}): \
                     H(x) − H(0) ≥ ε·Σ x_i^(2k_i) > 0 for x ≠ 0, so 0 is the strict global minimum and H is proper",
                    k + 1,
                    powers.iter().enumerate().map(|(i, k)| format!("{}^{}", plant.state_name(i), 2 * k)).collect::<Vec<_>>().join(" + ")
                )),
                None => builder.fails(
                    "∇²H(0) is not positive definite",
                    format!("pivot {} of the exact elimination of ∇²H(0) is ≤ 0", k + 1),
                ),
            },
        },
        Some(Ok(())) if constant => builder.holds(format!(
            "∇H(0) = 0; ∇²H is constant and its {n} pivots are positive: H is a positive definite quadratic form, so 0 is its strict global minimum and H is proper"
        )),
        Some(Ok(())) => builder.holds(format!(
            "∇H(0) = 0; the {n} pivots of ∇²H(0) are positive, so 0 is a strict, isolated local minimum (∇²H is not constant: nothing is claimed away from 0)"
        )),
    }
}
