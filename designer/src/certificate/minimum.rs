//! C3, the minimum condition (eq. (minconh)): `∇H(0) = 0` and `∇²H(0) ≻ 0`.
//!
//! What is proven is exactly that: the origin is a strict, isolated local
//! minimum of `H`. When `∇²H` is constant (`H` quadratic, every chained order
//! and the shipped specs) this is positive definiteness everywhere, so `H` is
//! a positive definite quadratic form: the minimum is global and `H` is
//! proper (radially unbounded). For any other `H` nothing is claimed away
//! from the origin, and the verdict says "local".

use super::{Check, RESIDUAL_TERMS};
use crate::algebra::display;
use crate::algebra::matrix::{gradient, hessian};
use crate::algebra::sign::constant_positive_definite;
use crate::design::Design;
use crate::plant::Plant;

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
    let at_origin = |p: &crate::algebra::Poly| {
        let mut out = p.zero();
        for t in p.into_iter().filter(|t| t.exponents[..n].iter().all(|&e| e == 0)) {
            out.append_monomial(t.coefficient.clone(), t.exponents);
        }
        out
    };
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
        Some(Err(k)) => builder.fails(
            "∇²H(0) is not positive definite",
            format!("pivot {} of the exact elimination of ∇²H(0) is ≤ 0", k + 1),
        ),
        Some(Ok(())) if constant => builder.holds(format!(
            "∇H(0) = 0; ∇²H is constant and its {n} pivots are positive: H is a positive definite quadratic form, so 0 is its strict global minimum and H is proper"
        )),
        Some(Ok(())) => builder.holds(format!(
            "∇H(0) = 0; the {n} pivots of ∇²H(0) are positive, so 0 is a strict, isolated local minimum (∇²H is not constant: nothing is claimed away from 0)"
        )),
    }
}
