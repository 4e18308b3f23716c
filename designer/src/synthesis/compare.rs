//! `designer synthesize --compare K`: `K` certified members of the family,
//! simulated from the same initial states ([`designer_sim::compare`]).
//!
//! The members, deterministically: the chosen one; then the "pure" members
//! ([`super::Family::pure_members`]: one square in `R̃`, one in `R_0`, by
//! degree); then the chosen one plus each basis vector of a free `J`
//! coordinate (no damping part, so admissible). Many of the latter only add
//! a `J` with `J∇H = 0` and so give the same closed loop: a candidate whose
//! certified law equals a kept member's is skipped, and so is one whose
//! certificate does not hold (both are counted). The law of each is its certified,
//! emitted program, evaluated in `f64` ([`crate::notation::program::Program::evaluate`]).

use num_rational::BigRational;

use super::{Outcome, Synthesis};
use crate::error::Error;
use crate::pipeline::Controller;
use designer_sim::compare::Loop;

/// A member of the family and its certified design.
pub struct Member {
    /// `chosen` or `chosen + b<k>`.
    pub name: String,
    /// Its design and certificate.
    pub controller: Controller,
}

/// Up to `k` certified members with distinct laws (see the module docs),
/// and how many candidates were skipped: `(same law, not certified)`.
pub fn members(s: &Synthesis, k: usize) -> Result<(Vec<Member>, (usize, usize)), Error> {
    let Outcome::Chosen { member, .. } = &s.outcome else { return Ok((vec![], (0, 0))) };
    let n = s.family.unknowns.len();
    let free_j =
        s.family.basis.iter().enumerate().filter(|(_, v)| v.keys().all(|&c| !s.family.unknowns[c].block.is_damping()));
    let mut candidates: Vec<(String, Vec<BigRational>)> = vec![("chosen".into(), member.clone())];
    for c in s.family.pure_members() {
        let damping: Vec<String> = (0..n)
            .filter(|&k| s.family.unknowns[k].block.is_damping() && !num_traits::Zero::is_zero(&c[k]))
            .map(|k| s.unknown_name(k))
            .collect();
        candidates.push((damping.join(" + "), c));
    }
    for (b, v) in free_j {
        let mut c = member.clone();
        for (&col, a) in v {
            c[col] = &c[col] + a;
        }
        candidates.push((format!("chosen + b{}", b + 1), c));
    }
    let (mut kept, mut same, mut refused): (Vec<Member>, usize, usize) = (Vec::new(), 0, 0);
    // Each candidate is a certification; a bounded number is tried.
    for (name, c) in candidates.into_iter().take(8 * k) {
        if kept.len() == k {
            break;
        }
        debug_assert_eq!(c.len(), n);
        let (_, controller) = s.certify_member(&c)?;
        if !(controller.holds() && !super::law_is_zero(&controller) && controller.program.is_some()) {
            refused += 1;
        } else if kept.iter().any(|m| m.controller.formulas.u == controller.formulas.u) {
            same += 1;
        } else {
            kept.push(Member { name, controller });
        }
    }
    Ok((kept, (same, refused)))
}

/// The closed loop of a certified member at `γ`, `β`.
pub fn closed_loop(m: &Member, gamma: f64, beta: f64) -> Option<Loop> {
    let program = m.controller.program.clone()?;
    let params = move || [("gamma", gamma), ("beta", beta)];
    let (p1, p2, p3) = (program.clone(), program.clone(), program);
    Some(Loop {
        name: m.name.clone(),
        xdot: Box::new(move |x| p1.evaluate("closed_loop", x, &params())),
        u: Box::new(move |x| p2.evaluate("control", x, &params())),
        // √(2V) = √(Hs² + 2·H_0): √(Hs² + |x_0|²) for H_0 = |x_0|²/2.
        distance: Box::new(move |x| {
            let v = p3.evaluate("lyapunov", x, &params())?;
            Some((2.0 * v.first()?).max(0.0).sqrt())
        }),
    })
}
