//! Structural conditions of Proposition 1: the partition, `J = −Jᵀ`,
//! `R_0 = R_0ᵀ ⪰ 0` (eq. (conintdam)) and the EPD condition C2 (eq. (sigrl)).

use super::{Check, RESIDUAL_TERMS};
use crate::algebra::sign::{Sign, positive_semidefinite, positive_semidefinite_times};
use crate::algebra::{PolyMatrix, display};
use crate::design::Design;
use crate::plant::Plant;

/// The partition is a permutation of the state, `H_ℓ` depends on `x_ℓ` only and
/// `H_0` on `x_0` only (eq. (parsta), Remark 1).
pub fn partition(plant: &Plant, design: &Design) -> Check {
    let builder = Check::new(
        "structure.partition",
        "eq. (parsta), Remark 1",
        "(x_ℓ, x_0) is a permutation of x; H_ℓ = H_ℓ(x_ℓ), H_0 = H_0(x_0)",
    );
    let p = &plant.partition;
    if !p.is_permutation_of(plant.n()) {
        return builder.fails("the partition is not a permutation of the state", format!("{p:?}"));
    }
    let stray =
        |h: &crate::algebra::Poly, allowed: &[usize]| (0..plant.n()).find(|i| !allowed.contains(i) && h.contains(*i));
    if let Some(i) = stray(&design.h_ell, &p.ell) {
        return builder.fails(
            format!("H_ℓ depends on {}, which is not in x_ℓ", plant.state_name(i)),
            format!("H_ℓ = {}", display(&design.h_ell, RESIDUAL_TERMS)),
        );
    }
    if let Some(i) = stray(&design.h_zero, &p.zero) {
        return builder.fails(
            format!("H_0 depends on {}, which is not in x_0", plant.state_name(i)),
            format!("H_0 = {}", display(&design.h_zero, RESIDUAL_TERMS)),
        );
    }
    let names = |idx: &[usize]| idx.iter().map(|&i| plant.state_name(i)).collect::<Vec<_>>().join(", ");
    builder.holds(format!("x_ℓ = ({}), x_0 = ({})", names(&p.ell), names(&p.zero)))
}

/// `J = −Jᵀ`: every entry of `J + Jᵀ` is the zero polynomial.
pub fn skew(id: &'static str, name: &str, j: &PolyMatrix, plant: &Plant, idx: &[usize]) -> Check {
    let sum = j.add(&j.transpose());
    let label = |a: usize, b: usize| {
        let (xa, xb) = (plant.state_name(idx[a]), plant.state_name(idx[b]));
        format!("{name}[{xa},{xb}] + {name}[{xb},{xa}]")
    };
    let residuals: Vec<_> =
        sum.nonzero_entries().filter(|(a, b, _)| a <= b).map(|(a, b, p)| (label(a, b), p)).collect();
    Check::new(id, "eq. (conintdam)", format!("{name} = −{name}ᵀ")).zero_residuals(
        residuals,
        format!(
            "all entries of {name} + {name}ᵀ expand to 0 ({} nonzero entries in {name})",
            j.nonzero_entries().count()
        ),
    )
}

/// `R_0 = R_0ᵀ ⪰ 0` (eq. (conintdam)).
pub fn damping_zero(plant: &Plant, design: &Design) -> Check {
    let builder = Check::new("structure.r_zero_psd", "eq. (conintdam)", "R_0 = R_0ᵀ ⪰ 0");
    let r = &design.r_zero;
    let asym = r.sub(&r.transpose());
    if let Some((a, b, p)) = asym.nonzero_entries().next() {
        let (xa, xb) = (plant.state_name(plant.partition.zero[a]), plant.state_name(plant.partition.zero[b]));
        return builder.fails(
            "R_0 is not symmetric",
            format!("R_0[{xa},{xb}] − R_0[{xb},{xa}] = {}", display(p, RESIDUAL_TERMS)),
        );
    }
    let hs = design.shifted_energy();
    let labels: Vec<&str> = plant.partition.zero.iter().map(|&i| plant.state_name(i)).collect();
    sign_verdict(builder, positive_semidefinite(r, &plant.ring, &[("Hs", &hs)], &labels), "R_0")
}

/// C2, the EPD condition `(R_ℓ + R_ℓᵀ)·Hs ⪰ 0` (eq. (sigrl)), with `γ > 0`.
pub fn epd(plant: &Plant, design: &Design) -> Check {
    let builder = Check::new("C2.epd", "C2, eq. (sigrl)", "(R_ℓ + R_ℓᵀ)·Hs ⪰ 0 for γ > 0, β ≥ 0");
    let hs = design.shifted_energy();
    let m = design.r_ell.add(&design.r_ell.transpose());
    let labels: Vec<&str> = plant.partition.ell.iter().map(|&i| plant.state_name(i)).collect();
    let sign = positive_semidefinite_times(&m, &hs, &plant.ring, &[("Hs", &hs)], &labels);
    sign_verdict(builder, sign, "(R_ℓ + R_ℓᵀ)·Hs")
}

pub(super) fn sign_verdict(builder: super::CheckBuilder, sign: Sign, what: &str) -> Check {
    match sign {
        Sign::Nonnegative(proof) => builder.holds(proof),
        Sign::Negative(w) => builder.fails(format!("{what} is not positive semidefinite"), format!("negative: {w}")),
        Sign::Unknown(why) => builder.not_proven(why),
    }
}
