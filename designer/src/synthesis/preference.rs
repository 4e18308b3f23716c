//! Members chosen for what they do: among the cheapest admissible member
//! and a few alternatives, the one with the fewest undesired invariant sets.
//!
//! The exact simplex picks the cheapest damping ([`super::family`]); that
//! says nothing about where the closed loop's trajectories end. The LaSalle
//! step ([`crate::lasalle`]) does: each certified member's report lists the
//! components of the largest invariant set in `{Q = 0}`, classified. So the
//! cheapest member is compared with the first [`ALTERNATIVES`] "pure"
//! members ([`super::Family::pure_members`]: one square in `R̃`, one in
//! `R_0`, by degree), each certified like any design: one with fewer sets
//! that are not the target (undesired or unclassified) — and every input
//! moving where the cheapest one moves them — replaces it. Ties keep the
//! cheapest. The count of sets is a coarse measure of "smaller" (it does not
//! compare the sets themselves), stated as such in [`Synthesis::why`].

use num_rational::BigRational;

use super::family::Family;
use crate::error::Error;
use crate::lasalle::Kind;
use crate::pipeline::Controller;

/// How many pure members are certified and compared (each is a certification).
pub const ALTERNATIVES: usize = 6;

/// The sets of `controller`'s LaSalle step that are not the target, when the
/// step found them.
fn not_target(controller: &Controller) -> Option<usize> {
    let sets = controller.invariant_sets.as_ref().filter(|r| r.found)?;
    Some(sets.sets.iter().filter(|s| s.kind != Kind::Target).count())
}

/// Whether every `u` of the controller's law is 0 (the trivial closed loop).
pub(super) fn law_is_zero(controller: &Controller) -> bool {
    !controller.formulas.u.is_empty() && controller.formulas.u.iter().all(|u| u == "0")
}

/// The inputs identically 0 in the certified law.
fn zero_inputs(controller: &Controller) -> Vec<usize> {
    controller.formulas.u.iter().enumerate().filter(|(_, u)| u.as_str() == "0").map(|(i, _)| i).collect()
}

/// An alternative that replaces the cheapest member.
pub(super) struct Preferred {
    /// Its coefficients.
    pub member: Vec<BigRational>,
    /// Its complete spec text.
    pub spec: String,
    /// Its design and certificate.
    pub controller: Controller,
}

/// The alternative with fewer sets that are not the target than the
/// certified `cheapest` member (whose design is `controller`), if any, and
/// why the member is the one it is. `certify` designs member `c` from its
/// complete spec text.
pub(super) fn fewer_undesired_sets(
    family: &Family,
    cheapest: &[BigRational],
    controller: &Controller,
    certify: impl Fn(&[BigRational]) -> Result<(String, Controller), Error>,
) -> Result<(Option<Preferred>, String), Error> {
    let Some(base) = not_target(controller) else {
        let why = "the cheapest admissible member (the exact simplex); its invariant sets were not found, so no alternative was compared";
        return Ok((None, why.into()));
    };
    if base == 0 {
        return Ok((
            None,
            "the cheapest admissible member (the exact simplex); its only invariant set is the target".into(),
        ));
    }
    let dead = zero_inputs(controller);
    let mut best: Option<(usize, Preferred)> = None;
    let mut tried = 0;
    for c in family.pure_members().into_iter().filter(|c| c != cheapest).take(ALTERNATIVES) {
        tried += 1;
        // an alternative that cannot be designed (a budget, say) is skipped like one that fails
        let Ok((spec, candidate)) = certify(&c) else { continue };
        let kills = zero_inputs(&candidate).iter().any(|i| !dead.contains(i));
        if !candidate.holds() || law_is_zero(&candidate) || kills {
            continue;
        }
        let Some(count) = not_target(&candidate) else { continue };
        if count < best.as_ref().map_or(base, |b| b.0) {
            best = Some((count, Preferred { member: c, spec, controller: candidate }));
        }
    }
    Ok(match best {
        Some((count, preferred)) => {
            let why = format!(
                "the cheapest admissible member (the exact simplex) has {base} invariant set(s) besides the target; \
                 this pure member has {count}, the fewest of the {tried} alternatives certified and compared"
            );
            (Some(preferred), why)
        }
        None if tried == 0 => (
            None,
            format!(
                "the cheapest admissible member (the exact simplex), with {base} invariant set(s) besides the target; \
                 the family has no pure alternative to compare"
            ),
        ),
        None => (
            None,
            format!(
                "the cheapest admissible member (the exact simplex), with {base} invariant set(s) besides the target; \
                 none of the {tried} alternatives certified and compared has fewer"
            ),
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Started from the pure member of chained order 4 with the most sets
    /// besides the target, the comparison replaces it by one with fewer, and
    /// started from the one with the fewest it keeps it.
    #[test]
    fn a_member_with_more_undesired_sets_is_replaced() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/synth/chained-4.toml");
        let s = super::super::synthesize(&path, 2).expect("synthesize");
        let certify = |c: &[BigRational]| s.certify_member(c);
        let mut counted: Vec<(usize, Vec<BigRational>, Controller)> = Vec::new();
        for c in s.family.pure_members().into_iter().take(ALTERNATIVES) {
            let (_, controller) = certify(&c).unwrap();
            if controller.holds()
                && let Some(k) = not_target(&controller)
            {
                counted.push((k, c, controller));
            }
        }
        counted.sort_by_key(|(k, _, _)| *k);
        let (fewest, most) = (counted.first().unwrap(), counted.last().unwrap());
        assert!(
            most.0 > fewest.0,
            "the pure members differ in their sets: {:?}",
            counted.iter().map(|c| c.0).collect::<Vec<_>>()
        );
        let (preferred, why) = fewer_undesired_sets(&s.family, &most.1, &most.2, certify).unwrap();
        let preferred = preferred.expect("replaced");
        assert_eq!(not_target(&preferred.controller), Some(fewest.0), "{why}");
        assert!(why.contains(&format!("has {} invariant set(s)", most.0)), "{why}");
        let (kept, why) = fewer_undesired_sets(&s.family, &fewest.1, &fewest.2, certify).unwrap();
        assert!(kept.is_none(), "{why}");
    }
}
