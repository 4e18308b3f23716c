//! The exact certificate of a design: one check per condition of the paper,
//! each returning a typed [`Verdict`] with its residual.
//!
//! Identities (the matching PDE, `AᵀS = 0`, the closed loop, `V̇ = −Q`, …) are
//! decided by expanding a residual and testing it against the zero polynomial.
//! Sign conditions (`R_0 ⪰ 0`, the EPD condition, `Q ≥ 0`) use the sound
//! certificates of [`sign`]: they hold only with a proof, fail only with a
//! counterexample, and are otherwise *not proven*.

mod check;
pub mod closed_loop;
pub mod coordinates_file;
pub mod file;
pub mod hybrid;
pub mod identities;
pub mod matching;
pub mod minimum;
pub mod plant;
pub mod refutation;
pub mod robot_file;
pub mod structure;
pub mod transformation;

use crate::control_law::ControlLaw;
use crate::design::Design;
use crate::plant::Plant;

pub use check::{Check, Verdict};
pub use identities::Derived;

use check::{CheckBuilder, RESIDUAL_TERMS};

/// The certificate of one design: every check, in order.
#[derive(Clone, Debug)]
pub struct Certificate {
    /// The checks in the order of the report.
    pub checks: Vec<Check>,
    /// Quantities derived along the closed loop (for a polynomial law).
    pub derived: Option<Derived>,
}

impl Certificate {
    /// Runs every check on `design` for `plant` with the derived `law`.
    pub fn certify(plant: &Plant, design: &Design, law: &ControlLaw) -> Certificate {
        // ẋ along the closed loop: S·u for a polynomial law; for a rational law the
        // target field (J − R)∇H, which law.closed_loop proves equal to S·u.
        let target = design.target_field(plant).total();
        let xdot = match law.u.as_polynomial() {
            Some(u) => Some(plant.s.mul_vec(u)),
            None => crate::control_law::closed_loop_residual(&plant.s, &law.u, &target)
                .iter()
                .all(|p| p.is_zero())
                .then_some(target),
        };
        let derived = xdot.map(|xdot| Derived::compute(plant, design, xdot));
        let mut checks = vec![
            plant::annihilator(plant),
            plant::full_rank(plant),
            structure::partition(plant, design),
            structure::skew("structure.j_ell_skew", "J_ℓ", &design.j_ell, plant, &plant.partition.ell),
            structure::skew("structure.j_zero_skew", "J_0", &design.j_zero, plant, &plant.partition.zero),
            structure::damping_zero(plant, design),
            structure::epd(plant, design),
            matching::matching_pde(plant, design),
            minimum::minimum(plant, design),
            closed_loop::polynomial_law(plant, design, law),
            closed_loop::closed_loop(plant, design, law),
        ];
        checks.splice(2..2, plant::coordinates(plant));
        checks.extend(closed_loop::claimed_split(plant, design, law));
        checks.extend(identities::checks(plant, design, derived.as_ref(), &checks));
        Certificate { checks, derived }
    }

    /// Whether every check holds.
    pub fn holds(&self) -> bool {
        self.checks.iter().all(|c| c.verdict == Verdict::Holds)
    }

    /// The checks that do not hold.
    pub fn failures(&self) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(|c| c.verdict != Verdict::Holds)
    }

    /// The check with the given id.
    pub fn check(&self, id: &str) -> Option<&Check> {
        self.checks.iter().find(|c| c.id == id)
    }
}
