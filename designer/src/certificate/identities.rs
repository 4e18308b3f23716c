//! Identities along the closed loop `ẋ = S(x)u(x)` used in the proofs of
//! Propositions 1, 2 and 4: `Ḣs`, `ẋ_0`, and `V̇ = −Q` with `Q ≥ 0` (eqs. (v),
//! (dotv), (q)).

use super::{Check, RESIDUAL_TERMS, Verdict};
use crate::algebra::matrix::dot;
use crate::algebra::{Poly, add, display, mul, neg, sub};
use crate::design::Design;
use crate::plant::Plant;

/// Quantities derived from the control law along the closed loop.
#[derive(Clone, Debug)]
pub struct Derived {
    /// `ẋ = S(x) u(x)`.
    pub xdot: Vec<Poly>,
    /// `Ḣs = ∇Hsᵀ ẋ`.
    pub shifted_energy_rate: Poly,
    /// `ẋ_0`, the rows of `ẋ` that belong to `x_0`.
    pub zero_dynamics: Vec<Poly>,
    /// `V̇ = ∇Vᵀ ẋ` with `V = Hs²/2 + H_0`.
    pub lyapunov_rate: Poly,
    /// `Q = −V̇`.
    pub dissipation: Poly,
}

impl Derived {
    /// Differentiates `Hs`, `x_0` and `V` along `ẋ = S(x)u(x)`, given as `xdot`.
    pub fn compute(plant: &Plant, design: &Design, xdot: Vec<Poly>) -> Derived {
        let rate = |f: &Poly| crate::algebra::matrix::lie_derivative(f, &xdot);
        let shifted_energy_rate = rate(&design.shifted_energy());
        let zero_dynamics = plant.partition.zero.iter().map(|&i| xdot[i].clone()).collect();
        // V = ½Hs² + H_0, so V̇ = Hs·Ḣs + Ḣ_0 (chain rule; avoids differentiating
        // the O(n²)-term expansion of Hs²).
        let lyapunov_rate = add(&mul(&design.shifted_energy(), &shifted_energy_rate), &rate(&design.h_zero));
        let dissipation = neg(&lyapunov_rate);
        Derived { xdot, shifted_energy_rate, zero_dynamics, lyapunov_rate, dissipation }
    }
}

/// The identity checks; `earlier` are the checks already made (the sign of `Q`
/// rests on `R_0 ⪰ 0` and C2).
pub fn checks(plant: &Plant, design: &Design, derived: Option<&Derived>, earlier: &[Check]) -> Vec<Check> {
    let hs = design.shifted_energy();
    let pretty = |p: &Poly| crate::notation::pretty(&plant.ring, &hs, p);
    let claims = &design.claims;
    let zero_names: Vec<String> = plant.partition.zero.iter().map(|&i| plant.ring.dot(i)).collect();
    let hs_rate = match &claims.shifted_energy_rate {
        Some(c) => format!("Ḣs = {}", pretty(c)),
        None => "Ḣs = −∇H_ℓᵀ R_ℓ ∇H_ℓ".to_string(),
    };
    let zero_dynamics = match &claims.zero_dynamics {
        Some(c) => zero_names.iter().zip(c).map(|(n, p)| format!("{n} = {}", pretty(p))).collect::<Vec<_>>().join(", "),
        None => "ẋ_0 = (J_0 − R_0)∇H_0".to_string(),
    };
    let builders = [
        Check::new("identity.shifted_energy_rate", "eq. (dottilhell), proofs of Props. 2 and 4", hs_rate),
        Check::new("identity.zero_dynamics", "proofs of Props. 2 and 4", zero_dynamics),
        Check::new(
            "identity.lyapunov_rate",
            "eqs. (v), (dotv), (q)",
            "V̇ = −Q, Q = ‖∇H_0‖²_{R_0} + ½Hs‖∇H_ℓ‖²_{R_ℓ+R_ℓᵀ}",
        ),
        Check::new(
            "identity.dissipation",
            "S3, eq. (qexa_prop3), sign corrected",
            claims.dissipation.as_ref().map_or_else(|| "Q as stated".to_string(), |c| format!("Q = {}", pretty(c))),
        ),
        Check::new("identity.q_nonnegative", "eq. (dotv)", "Q ≥ 0"),
    ];
    let Some(d) = derived else {
        return builders
            .into_iter()
            .filter(|b| b.id != "identity.dissipation" || claims.dissipation.is_some())
            .map(|b| b.not_proven("the closed loop does not match the target system, so ẋ is not known exactly"))
            .collect();
    };
    let [hs_rate, zero_dyn, v_rate, q_claim, q_sign] = builders;
    let mut out = Vec::new();

    // Ḣs against the proposition's closed form, else the structural −∇H_ℓᵀR_ℓ∇H_ℓ.
    let gl = design.grad_ell(plant);
    let structural = neg(&dot(&gl, &design.r_ell.mul_vec(&gl)));
    let expected = design.claims.shifted_energy_rate.clone().unwrap_or(structural);
    let r = sub(&d.shifted_energy_rate, &expected);
    out.push(hs_rate.zero_residuals([("Ḣs − stated".to_string(), &r)], "the derived Ḣs equals the stated form"));

    let g0 = design.grad_zero(plant);
    let structural = design.j_zero.sub(&design.r_zero).mul_vec(&g0);
    let expected = design.claims.zero_dynamics.clone().unwrap_or(structural);
    let residuals: Vec<Poly> = d.zero_dynamics.iter().zip(&expected).map(|(a, b)| sub(a, b)).collect();
    out.push(zero_dyn.zero_residuals(
        residuals.iter().enumerate().map(|(i, p)| (format!("ẋ_0[{}] − stated", i + 1), p)),
        "the derived ẋ_0 equals the stated form",
    ));

    let q_def = design.dissipation_definition(plant);
    let r = sub(&d.dissipation, &q_def);
    let rate_check =
        v_rate.zero_residuals([("−V̇ − Q".to_string(), &r)], "−V̇ computed along S·u equals Q of eq. (q) exactly");
    let rate_holds = rate_check.verdict == Verdict::Holds;
    out.push(rate_check);

    if let Some(c) = &design.claims.dissipation {
        let r = sub(&d.dissipation, c);
        out.push(q_claim.zero_residuals([("Q − stated".to_string(), &r)], "the derived Q equals the stated form"));
    }

    let premise = |id: &str| earlier.iter().find(|c| c.id == id).map(|c| c.verdict);
    let premises = [premise("structure.r_zero_psd"), premise("C2.epd")];
    out.push(if rate_holds && premises.iter().all(|v| *v == Some(Verdict::Holds)) {
        q_sign.holds(
            "Q = ∇H_0ᵀR_0∇H_0 + ½∇H_ℓᵀ[(R_ℓ + R_ℓᵀ)Hs]∇H_ℓ exactly, a sum of quadratic forms of matrices proven ⪰ 0 (R_0 ⪰ 0, C2)",
        )
    } else {
        let hs = design.shifted_energy();
        match crate::algebra::sign::nonnegative(&d.dissipation, &plant.ring, &[("Hs", &hs)]) {
            crate::algebra::sign::Sign::Nonnegative(proof) => q_sign.holds(proof),
            crate::algebra::sign::Sign::Negative(w) => q_sign.fails("Q takes a negative value", format!("Q = {w}")),
            crate::algebra::sign::Sign::Unknown(why) => q_sign.not_proven(format!(
                "the premises R_0 ⪰ 0, C2 or V̇ = −Q do not hold, and directly: {why}; Q = {}",
                display(&d.dissipation, RESIDUAL_TERMS)
            )),
        }
    });
    out
}
