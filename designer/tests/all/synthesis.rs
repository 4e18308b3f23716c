//! `designer synthesize` through the library: the family contains the
//! paper's designs (exact membership), the chosen member certifies (with the
//! independent cross-check), an empty family comes with a Farkas certificate
//! that re-checks, the checked-in outputs are what synthesis writes today,
//! and bad input is a one-line error.

use std::path::{Path, PathBuf};

use designer::internal::synthesis::{
    self, Block, Choice, Damping, DampingSearch, Family, Outcome, OwnCoordinate, synthesize, synthesize_with,
};
use designer::{Error, Verdict};

fn specs() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("specs")
}

/// The inputs of `designer synthesize`: the `*.toml` files of
/// `designer/specs/synth` itself, sorted by file name.
fn inputs() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(specs().join("synth"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|name| name.ends_with(".toml"))
        .collect();
    names.sort();
    names
}

fn member(family: &Family, input: &Path, design: &Path) -> Vec<num_rational::BigRational> {
    synthesis::coordinates_of(family, input, design).expect("the same system").expect("inside the ansatz")
}

/// Every input with a hand design of the same file name in `designer/specs`
/// (the paper's, or the Brockett integrator's).
#[test]
fn the_family_contains_the_papers_designs_and_the_choice_certifies() {
    let with_hand_design: Vec<String> = inputs().into_iter().filter(|i| specs().join(i).is_file()).collect();
    assert!(with_hand_design.len() >= 5, "{with_hand_design:?}");
    for input in &with_hand_design {
        let known = input;
        let s = synthesize(&specs().join("synth").join(input), 2).expect("synthesize");
        assert!(s.certified(), "{input}: the chosen member certifies");
        let Outcome::Chosen { member: chosen, controller, .. } = &s.outcome else { panic!("{input}: chosen") };
        assert!(s.family.admissible(chosen), "{input}: the choice is admissible");
        let cross = controller.checks.iter().find(|c| c.id == "crosscheck.independent").expect("cross-check");
        assert_eq!(cross.verdict, Verdict::Holds, "{input}: {}", cross.detail);
        // Proposition 2/4 (and the hand design of the Brockett integrator) is a member.
        let paper = member(&s.family, &specs().join("synth").join(input), &specs().join(known));
        assert!(s.family.contains(&paper), "{input}: {known}'s J, R solve the system");
        assert!(s.family.admissible(&paper), "{input}: {known}'s J, R are admissible");
        // A perturbed design is not.
        let mut wrong = paper.clone();
        let k = wrong.iter().position(|v| *v != num_rational::BigRational::from_integer(0.into())).unwrap();
        wrong[k] = &wrong[k] * num_rational::BigRational::from_integer(2.into());
        assert!(!s.family.contains(&wrong), "{input}: a perturbed design is refused");
    }
    // A design of another system is refused, not mapped onto this family.
    let s = synthesize(&specs().join("synth").join("chained-4.toml"), 2).unwrap();
    let other = synthesis::coordinates_of(
        &s.family,
        &specs().join("synth").join("chained-4.toml"),
        &specs().join("brockett.toml"),
    );
    assert!(matches!(other, Err(Error::Synthesis(ref m)) if m.contains("is not the system")), "{other:?}");
}

#[test]
fn the_chosen_member_of_the_chained_form_is_the_papers() {
    // Orders 3..6: the deterministic choice is exactly Proposition 2/4.
    for n in 3..=6 {
        let s = synthesize(&specs().join("synth").join(format!("chained-{n}.toml")), 2).unwrap();
        let Outcome::Chosen { member: chosen, .. } = &s.outcome else { panic!("chosen") };
        let input = specs().join("synth").join(format!("chained-{n}.toml"));
        assert_eq!(chosen, &member(&s.family, &input, &specs().join(format!("chained-{n}.toml"))), "order {n}");
    }
}

#[test]
fn no_admissible_member_comes_with_a_farkas_certificate() {
    let s = synthesize(&specs().join("synth").join("chained-4.toml"), 1).expect("synthesize");
    assert!(!s.certified());
    let Outcome::Infeasible { reason, farkas } = &s.outcome else { panic!("degree 1 has no admissible member") };
    assert!(!farkas.is_empty() && reason.contains("Farkas"), "{reason}");
    // The family itself is not empty (free J directions), only inadmissible.
    assert!(s.family.dimension() > 0);
    assert!(s.family.basis.iter().all(|v| !s.family.admissible(&s.family.dense(v))));
}

#[test]
fn the_checked_in_outputs_are_what_synthesis_writes() {
    let found = specs().join("synth").join("found");
    let mut outputs: Vec<String> =
        std::fs::read_dir(&found).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    outputs.sort();
    assert_eq!(outputs, inputs(), "one checked-in output in synth/found per input in synth, and no other");
    assert!(outputs.len() >= 7, "{outputs:?}");
    for input in inputs() {
        let input = input.as_str();
        let s = synthesize(&specs().join("synth").join(input), 2).unwrap();
        let Outcome::Chosen { spec, .. } = &s.outcome else { panic!("{input}") };
        let checked_in = std::fs::read_to_string(found.join(input)).unwrap();
        assert!(
            *spec == checked_in,
            "designer/specs/synth/found/{input} drifted: run `cargo run -p designer -- synthesize --spec designer/specs/synth/{input} --out designer/specs/synth/found/{input}`"
        );
    }
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn bad_input_is_one_line_naming_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let input = std::fs::read_to_string(specs().join("synth").join("chained-4.toml")).unwrap();
    let one_line = |e: Error, needle: &str| {
        let text = e.to_string();
        assert_eq!(text.lines().count(), 1, "{text}");
        assert!(text.contains(needle), "{needle}: {text}");
    };
    // J and R given.
    one_line(synthesize(&specs().join("chained-4.toml"), 2).unwrap_err(), "J_ell");
    // Degrees outside 1..=6.
    for d in [0, 7] {
        one_line(synthesize(&specs().join("synth").join("chained-4.toml"), d).unwrap_err(), &format!("--degree {d}"));
    }
    // No gain parameter.
    let no_gain = input.replace("name = \"gamma\"", "name = \"kappa\"");
    one_line(synthesize(&write(dir.path(), "a.toml", &no_gain), 2).unwrap_err(), "gamma");
    // A partition that is not a permutation: the spec's own error, at its line in the input.
    let bad_partition = input.replace("zero = [\"x3\"]", "zero = [\"x4\"]");
    let e = synthesize(&write(dir.path(), "b.toml", &bad_partition), 2).unwrap_err();
    let line = bad_partition.lines().position(|l| l.starts_with("ell")).unwrap() + 1;
    assert!(matches!(&e, Error::Spec(s) if s.at.map(|a| a.0) == Some(line)), "{e}");
    // A non-polynomial energy, reported at its line in the input (not in the text synthesis parses).
    let bad_h = input.replace("H_zero = \"x3^2/2\"", "H_zero = \"x3^2/x1\"");
    let e = synthesize(&write(dir.path(), "c.toml", &bad_h), 2).unwrap_err();
    let line = bad_h.lines().position(|l| l.starts_with("H_zero")).unwrap() + 1;
    assert!(matches!(&e, Error::Spec(s) if s.at.map(|a| a.0) == Some(line)), "{e}");
    // An error after [design] (where synthesis adds its lines) is still at its line in the input.
    let bad_claim = format!("{input}\n[claims]\ndissipation = \"x9\"\n");
    let e = synthesize(&write(dir.path(), "e.toml", &bad_claim), 2).unwrap_err();
    let line = bad_claim.lines().position(|l| l.starts_with("dissipation")).unwrap() + 1;
    assert!(matches!(&e, Error::Spec(s) if s.at.map(|a| a.0) == Some(line)), "{e}");
    // Not TOML.
    one_line(synthesize(&write(dir.path(), "d.toml", "name = \n"), 2).unwrap_err(), "d.toml");
}

/// The Heisenberg system: the cheapest member leaves u3 ≡ 0 (z3 undamped, no
/// `J` entry in its row); the choice damps every input's own coordinate, and
/// the certified law moves every input.
#[test]
fn every_input_of_the_heisenberg_system_moves() {
    let s = synthesize(&specs().join("synth").join("heisenberg.toml"), 2).expect("synthesize");
    let Choice::Member(cheapest) = s.family.choose() else { panic!("an admissible member") };
    let own: Vec<Option<OwnCoordinate>> =
        (0..3).map(|slot| Some(OwnCoordinate { damping: Block::RTilde, slot })).collect();
    assert_eq!(s.family.dead_inputs(&cheapest, &own), vec![2], "the cheapest member leaves u3 identically 0");
    assert_eq!(s.moving.revived, vec![2]);
    assert!(s.moving.dead.is_empty(), "{:?}", s.moving);
    assert!(s.certified(), "the chosen member certifies");
    let Outcome::Chosen { member, controller, .. } = &s.outcome else { panic!("chosen") };
    assert!(s.family.admissible(member) && s.family.dead_inputs(member, &own).is_empty());
    assert_eq!(controller.formulas.u.len(), 3);
    assert!(controller.formulas.u.iter().all(|u| u != "0"), "every input moves: {:?}", controller.formulas.u);
}

/// C3 beyond quadratics: the Brockett integrator with `H_ℓ = (z1⁴ + z2²)/2`
/// (∇²H(0) singular) synthesizes at degree 4, and its certificate holds with
/// C3 as a strict minimum proven by the even form — the independent
/// cross-check agreeing (it tests `H(x) > H(0)` at its random point).
#[test]
fn a_quartic_energy_synthesizes_and_certifies_with_a_strict_minimum() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(specs().join("synth").join("brockett.toml")).unwrap();
    let quartic = text.replace("H_ell = \"(z1^2 + z2^2)/2\"", "H_ell = \"(z1^4 + z2^2)/2\"");
    assert!(quartic.contains("z1^4"), "the spec was changed");
    let s = synthesize(&write(dir.path(), "q.toml", &quartic), 4).expect("synthesize");
    assert!(s.certified(), "the chosen member certifies");
    let Outcome::Chosen { controller, .. } = &s.outcome else { panic!("chosen") };
    let c3 = controller.checks.iter().find(|c| c.id == "C3.minimum").expect("C3");
    assert_eq!(
        (c3.verdict, c3.condition.as_str()),
        (Verdict::Holds, "∇H(0) = 0 and 0 is the strict minimum of H (∇²H(0) singular)")
    );
    let cross = controller.checks.iter().find(|c| c.id == "crosscheck.independent").expect("cross-check");
    assert_eq!(cross.verdict, Verdict::Holds, "{}", cross.detail);
}

/// Full damping: the Brockett integrator with the crossed energy
/// `H_ℓ = (z1² + z1z2 + z2²)/2` has no member with diagonal damping (a Farkas
/// certificate that re-checks); the search goes on to Gram forms and finds a
/// member whose `R̃` is not diagonal and whose `R_0` is not a sum of squares
/// of monomials, and its certificate holds (with the cross-check).
#[test]
fn full_damping_finds_the_crossed_energy_member_diagonal_damping_cannot() {
    let input = specs().join("synth").join("brockett-crossed.toml");
    let diagonal = synthesize_with(&input, 2, synthesis::MAX_UNKNOWNS, DampingSearch::Diagonal).expect("synthesize");
    let Outcome::Infeasible { reason, farkas } = &diagonal.outcome else { panic!("a diagonal member was found") };
    assert!(reason.contains("Farkas") && !farkas.is_empty(), "{reason}");

    let s = synthesize(&input, 2).expect("synthesize");
    assert_eq!(s.damping, Damping::Gram);
    assert!(s.diagonal.as_deref().is_some_and(|d| d.contains("Farkas")), "{:?}", s.diagonal);
    let Outcome::Chosen { spec, .. } = &s.outcome else { panic!("chosen") };
    assert!(spec.contains("# Full damping: no diagonal member exists"), "{spec}");
    assert!(s.certified(), "the Gram member certifies");
    let Outcome::Chosen { member, controller, .. } = &s.outcome else { panic!("chosen") };
    assert!(s.family.admissible(member), "diagonally dominant Gram matrices");
    let off_diagonal =
        |block| s.family.unknowns.iter().zip(member).any(|(u, v)| u.block == block && u.is_cross() && *v != zero());
    assert!(
        off_diagonal(Block::RTilde) && off_diagonal(Block::RZero),
        "both Gram matrices have entries off the diagonal"
    );
    let r_ell = &controller.summary.r_ell;
    assert!(r_ell.contains("R_ℓ[z1,z2] = ") && r_ell.contains("R_ℓ[z2,z1] = "), "R_ℓ is not diagonal: {r_ell}");
    for id in ["structure.r_zero_psd", "C2.epd", "C1.matching", "crosscheck.independent"] {
        let check = controller.checks.iter().find(|c| c.id == id).expect(id);
        assert_eq!(check.verdict, Verdict::Holds, "{id}: {}", check.detail);
    }
    // The same sets as the plain Brockett integrator: the target and {z1 = z2 = 0}.
    let sets = controller.invariant_sets.as_ref().expect("the LaSalle step");
    assert_eq!(sets.sets.len(), 2, "{sets:?}");
    assert!(sets.trajectories_bounded, "H is a positive definite quadratic form");

    // A Gram entry pushed past dominance is no longer admissible.
    let k = s.family.unknowns.iter().zip(member).position(|(u, v)| u.is_cross() && *v != zero()).unwrap();
    let mut beyond = member.clone();
    beyond[k] = &beyond[k] * num_rational::BigRational::from_integer(3.into());
    assert!(!s.family.admissible(&beyond), "not diagonally dominant");
}

/// Gram damping on a system that has a diagonal member still chooses a
/// certified one (the diagonal ansatz is part of the Gram ansatz), and a
/// Gram ansatz above the budget is refused up front.
#[test]
fn gram_damping_contains_the_diagonal_members_and_is_bounded() {
    let input = specs().join("synth").join("chained-3.toml");
    let s = synthesize_with(&input, 2, synthesis::MAX_UNKNOWNS, DampingSearch::Gram).expect("synthesize");
    assert_eq!(s.damping, Damping::Gram);
    assert!(s.certified());
    let Outcome::Chosen { spec, .. } = &s.outcome else { panic!("chosen") };
    assert!(spec.contains("# Full damping (--damping gram)") && !spec.contains("no diagonal member exists"), "{spec}");
    let paper = member(&s.family, &input, &specs().join("chained-3.toml"));
    assert!(s.family.admissible(&paper), "Proposition 2 is a member of the Gram family");
    let big = specs().join("synth").join("chained-8.toml");
    match synthesize_with(&big, 2, synthesis::MAX_UNKNOWNS, DampingSearch::Gram) {
        Err(Error::Synthesis(m)) => assert!(m.contains("Gram entries") && m.contains("budget"), "{m}"),
        other => panic!("expected a refusal, got {:?}", other.map(|s| s.certified())),
    }
}

fn zero() -> num_rational::BigRational {
    num_rational::BigRational::from_integer(0.into())
}
