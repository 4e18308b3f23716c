//! C1, the matching PDE (eq. (pde_general)):
//! `A_ℓᵀ (J_ℓ − R_ℓ) ∇H_ℓ + A_0ᵀ (J_0 − R_0) ∇H_0 = 0`.

use super::Check;
use crate::algebra::{Poly, add};
use crate::design::Design;
use crate::plant::Plant;

/// The `n − m` components of the matching-PDE residual, each a polynomial that
/// must be identically zero.
pub fn residual(plant: &Plant, design: &Design) -> Vec<Poly> {
    let ell = plant.a_ell().transpose().mul_vec(&design.j_ell.sub(&design.r_ell).mul_vec(&design.grad_ell(plant)));
    let zero = plant.a_zero().transpose().mul_vec(&design.j_zero.sub(&design.r_zero).mul_vec(&design.grad_zero(plant)));
    ell.iter().zip(&zero).map(|(a, b)| add(a, b)).collect()
}

/// C1 holds when every component of [`residual`] expands to the zero polynomial.
pub fn matching_pde(plant: &Plant, design: &Design) -> Check {
    let r = residual(plant, design);
    let count = r.len();
    Check::new("C1.matching", "C1, eq. (pde_general)", "A_ℓᵀ(J_ℓ − R_ℓ)∇H_ℓ + A_0ᵀ(J_0 − R_0)∇H_0 = 0").zero_residuals(
        r.iter().enumerate().map(|(k, p)| (format!("component {} of the matching PDE", k + 1), p)),
        if count == 1 {
            "its one component expands to the zero polynomial".to_string()
        } else {
            format!("all {count} components expand to the zero polynomial")
        },
    )
}
