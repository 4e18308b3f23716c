//! The control law of eq. (u) and the closed-loop identity
//! `S(x) u(x) = (J − R) ∇H` of eq. (cloloo).

use super::{Check, RESIDUAL_TERMS};
use crate::algebra::{add, display, mul, sub};
use crate::control_law::{ControlLaw, closed_loop_residual};
use crate::design::Design;
use crate::plant::Plant;

/// The law `(SᵀS)⁻¹Sᵀ(J − R)∇H` simplifies to a polynomial, and so do its
/// parts `u_ES` and `u_EPD` — or, where the design allows a rational law, its
/// reduced denominator is proven never to vanish.
pub fn polynomial_law(plant: &Plant, design: &Design, law: &ControlLaw) -> Check {
    let condition = if design.rational_law_allowed {
        "u = (SᵀS)⁻¹Sᵀ[(J_ℓ − R_ℓ)∇H_ℓ ; (J_0 − R_0)∇H_0] is a polynomial, or rational with a denominator that never vanishes"
    } else {
        "u = (SᵀS)⁻¹Sᵀ[(J_ℓ − R_ℓ)∇H_ℓ ; (J_0 − R_0)∇H_0] is a polynomial"
    };
    let builder = Check::new("law.polynomial", "eq. (u)", condition);
    let parts = [("u", &law.u), ("u_ES", &law.energy_shaping), ("u_EPD", &law.pumping_damping)];
    let rational: Vec<_> = parts.iter().filter(|(_, part)| part.as_polynomial().is_none()).collect();
    let Some((name, part)) = rational.first() else {
        return builder.holds("every component of (SᵀS)⁻¹Sᵀv divides exactly; u, u_ES and u_EPD are polynomials");
    };
    let k = (0..part.len()).find(|&i| !part.component(i).1.is_one()).unwrap_or(0);
    let (num, den) = part.component(k);
    let shown = format!("{name}{} = ({}) / ({})", k + 1, display(&num, RESIDUAL_TERMS), display(&den, RESIDUAL_TERMS));
    if !design.rational_law_allowed {
        return builder.fails(format!("{name} is a rational function, not a polynomial"), shown);
    }
    let mut proofs = Vec::new();
    for (name, part) in rational {
        let d = &part.denominator;
        match crate::algebra::sign::positive(d, &plant.ring) {
            crate::algebra::sign::Sign::Nonnegative(proof) => {
                proofs.push(format!("{name} has denominator {d} > 0: {proof}"))
            }
            crate::algebra::sign::Sign::Negative(w) => {
                return builder
                    .fails(format!("the denominator {d} of {name} vanishes or changes sign"), format!("{d} = {w}"));
            }
            crate::algebra::sign::Sign::Unknown(why) => {
                return builder.not_proven(format!("the denominator {d} of {name} is not proven nonzero: {why}"));
            }
        }
    }
    builder.holds(format!("rational: {}; {shown}", proofs.join("; ")))
}

/// `S(x)·u(x) − (J − R)∇H ≡ 0` (for a rational law `u = N/d`, the residual is
/// `S·N − d·(J − R)∇H`).
pub fn closed_loop(plant: &Plant, design: &Design, law: &ControlLaw) -> Check {
    let target = design.target_field(plant).total();
    let residual = closed_loop_residual(&plant.s, &law.u, &target);
    Check::new("law.closed_loop", "eq. (cloloo)", "S(x)·u(x) = (J − R)∇H").zero_residuals(
        residual.iter().enumerate().map(|(i, p)| (format!("row {} of S·u − (J − R)∇H", plant.state_name(i)), p)),
        format!("all {} rows of S·u − (J − R)∇H expand to 0", plant.n()),
    )
}

/// `u = u_ES + u_EPD`, and each part equals what the proposition states (S2).
///
/// For a rational law every part is a fraction `N / d`, and each identity is
/// checked with the denominators cleared: `u = u_ES + u_EPD` as
/// `N_u·d_ES·d_EPD − d_u·(N_ES·d_EPD + N_EPD·d_ES) = 0`, a stated polynomial
/// `c` as `N − d·c = 0` — so a claim is never dropped because the law divides.
pub fn claimed_split(plant: &Plant, design: &Design, law: &ControlLaw) -> Vec<Check> {
    let (u, es, epd) = (&law.u, &law.energy_shaping, &law.pumping_damping);
    let sum: Vec<_> = (0..u.len())
        .map(|i| {
            let (dn_es, dn_epd) = (&es.denominator, &epd.denominator);
            let parts = add(&mul(&es.numerators[i], dn_epd), &mul(&epd.numerators[i], dn_es));
            sub(&mul(&u.numerators[i], &mul(dn_es, dn_epd)), &mul(&u.denominator, &parts))
        })
        .collect();
    let rational = [u, es, epd].iter().any(|part| part.as_polynomial().is_none());
    let label = |i: usize| {
        let k = i + 1;
        if rational {
            format!("u{k} − u_ES{k} − u_EPD{k} with the denominators cleared")
        } else {
            format!("u{k} − u_ES{k} − u_EPD{k}")
        }
    };
    let mut checks = vec![Check::new("law.split", "footnote to P2", "u = u_ES + u_EPD").zero_residuals(
        sum.iter().enumerate().map(|(i, p)| (label(i), p)),
        "the energy-shaping and pumping-and-damping parts add up to u",
    )];
    for (id, name, derived, claimed) in [
        ("law.energy_shaping", "u_ES", es, &design.claims.energy_shaping),
        ("law.pumping_damping", "u_EPD", epd, &design.claims.pumping_damping),
    ] {
        let Some(claimed) = claimed else { continue };
        let polynomial = derived.as_polynomial().is_some();
        let residuals: Vec<_> =
            derived.numerators.iter().zip(claimed).map(|(n, c)| sub(n, &mul(&derived.denominator, c))).collect();
        let hs = design.shifted_energy();
        let shown: Vec<String> = claimed.iter().map(|c| crate::notation::pretty(&plant.ring, &hs, c)).collect();
        let label = |i: usize| {
            if polynomial {
                format!("derived {name}{} − stated", i + 1)
            } else {
                format!("numerator of derived {name}{} − denominator · stated", i + 1)
            }
        };
        checks.push(
            Check::new(id, "S2 / P2", format!("{name} as stated by {}: ({})", design.source, shown.join(", ")))
                .zero_residuals(
                    residuals.iter().enumerate().map(|(i, p)| (label(i), p)),
                    format!("the derived {name} equals the stated one"),
                ),
        );
    }
    checks
}
