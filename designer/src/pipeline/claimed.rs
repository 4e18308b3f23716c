//! The prover's results as plain data, for the independent cross-check
//! ([`crate::crosscheck`], which sees no Symbolica type).

use crate::algebra::{Poly, PolyMatrix};
use crate::certificate::{Check, Derived};
use crate::control_law::ControlLaw;
use crate::crosscheck;
use crate::design::Design;
use crate::plant::Plant;

/// The prover's results as plain data for the cross-check.
pub(super) fn claimed(
    plant: &Plant,
    design: &Design,
    law: &ControlLaw,
    derived: Option<&Derived>,
    checks: &[Check],
) -> crosscheck::Claimed {
    let sparse = |p: &Poly| {
        crosscheck::Sparse::new(
            p.into_iter()
                .map(|t| {
                    let exps = t
                        .exponents
                        .iter()
                        .enumerate()
                        .filter(|(_, e)| **e > 0)
                        .map(|(v, &e)| (v, u32::from(e)))
                        .collect();
                    (crate::algebra::to_big(t.coefficient), exps)
                })
                .collect(),
        )
    };
    let matrix = |m: &PolyMatrix| (0..m.rows()).map(|i| (0..m.cols()).map(|j| sparse(m.get(i, j))).collect()).collect();
    let fraction = |r: &crate::control_law::RationalVector| crosscheck::Fraction {
        numerators: r.numerators.iter().map(sparse).collect(),
        denominator: sparse(&r.denominator),
    };
    crosscheck::Claimed {
        s: matrix(&plant.s),
        a: matrix(&plant.a),
        h_ell: sparse(&design.h_ell),
        h_zero: sparse(&design.h_zero),
        target: sparse(&design.beta),
        j_ell: matrix(&design.j_ell),
        r_ell: matrix(&design.r_ell),
        j_zero: matrix(&design.j_zero),
        r_zero: matrix(&design.r_zero),
        u: fraction(&law.u),
        energy_shaping: fraction(&law.energy_shaping),
        pumping_damping: fraction(&law.pumping_damping),
        dissipation: derived.map(|d| sparse(&d.dissipation)),
        verdicts: checks.iter().map(|k| (k.id, k.verdict)).collect(),
        strict_minimum: checks
            .iter()
            .any(|k| k.id == "C3.minimum" && k.condition == crate::certificate::minimum::STRICT_MINIMUM),
    }
}
