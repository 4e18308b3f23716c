//! The LaSalle step (`designer::internal::lasalle`): the largest invariant
//! set in `{Q = 0}` of each design, against the sets the paper states and
//! against seeded simulations of the closed loop (designer-sim).

use designer::internal::certificate::Certificate;
use designer::internal::control_law::ControlLaw;
use designer::internal::design::Design;
use designer::internal::lasalle::{self, Invariance, InvariantSet, Kind, Rendered};
use designer::internal::pipeline;
use designer::internal::plant::Plant;
use designer::internal::symbolic_thread;

fn sets_of(r: &Rendered) -> Vec<(Kind, Vec<String>, Option<String>)> {
    r.sets.iter().map(|s| (s.kind, s.equations.clone(), s.paper.clone())).collect()
}

fn report(n: usize) -> Rendered {
    pipeline::chained(n).expect("design").invariant_sets.expect("the certificate proves V̇ = −Q ≤ 0")
}

#[test]
fn order_3_names_the_target_and_the_excluded_set() {
    let r = report(3);
    assert!(r.found && r.trajectories_bounded, "{r:?}");
    let sets = sets_of(&r);
    assert_eq!(sets.len(), 3, "{sets:?}");
    assert_eq!(sets[0].0, Kind::Target);
    assert_eq!(sets[0].1, ["x3 = 0", "Hs = 0"]);
    let undesired: Vec<&Vec<String>> = sets[1..].iter().map(|s| &s.1).collect();
    assert!(undesired.contains(&&vec!["x2 = 0".to_string(), "x3 = 0".to_string()]), "{sets:?}");
    assert!(undesired.contains(&&vec!["x2 = 0".to_string(), "x1 = 0".to_string()]), "{sets:?}");
    for s in &sets[1..] {
        assert_eq!(s.0, Kind::Undesired);
        assert!(s.2.as_deref().is_some_and(|p| p.contains("Proposition 2")), "both lie where h = 0: {s:?}");
    }
    let text = designer::report::text(&pipeline::chained(3).unwrap());
    assert!(text.contains("Where trajectories end") && text.contains("{x2 = 0, x1 = 0}"), "{text}");
}

#[test]
fn orders_4_to_8_have_propositions_4_undesired_set() {
    for n in 4..=8 {
        let r = report(n);
        let sets = sets_of(&r);
        assert_eq!(sets.len(), 3, "order {n}: {sets:?}");
        assert_eq!(sets[0].0, Kind::Target, "order {n}");
        assert_eq!(sets[0].1, ["x3 = 0", "Hs = 0"], "order {n}");
        let s4: Vec<_> = sets.iter().filter(|s| s.2.as_deref().is_some_and(|p| p.contains("Proposition 4"))).collect();
        assert_eq!(s4.len(), 1, "order {n}: {sets:?}");
        assert_eq!(s4[0].0, Kind::Undesired);
        assert_eq!(s4[0].1[0], "x2 = 0", "order {n}");
        if n == 4 {
            assert_eq!(s4[0].1[1], "x1 + x3·x4 = 0");
        }
        assert!(sets.iter().any(|s| s.1 == ["x2 = 0", "x3 = 0"] && s.0 == Kind::Undesired), "order {n}: {sets:?}");
    }
}

#[test]
fn shipped_and_synthesized_specs_have_their_sets() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    // (spec, the undesired sets' equations)
    let cases: [(&str, &[&[&str]]); 5] = [
        ("brockett.toml", &[&["z1 = 0", "z2 = 0"]]),
        ("synth/found/brockett-crossed.toml", &[&["z1 = 0", "z2 = 0"]]),
        ("scaled-integrator.toml", &[&["z2 = 0", "z3 = 0"], &["z2 = 0", "z1 = 0"]]),
        ("synth/found/heisenberg.toml", &[&["z1 = 0", "z2 = 0", "Hs = 0"], &["z1 = 0", "z2 = 0", "z3 = 0"]]),
        ("synth/found/swapped-3.toml", &[&["z1 = 0", "z3 = 0"], &["z1 = 0", "z2 = 0"]]),
    ];
    for (file, undesired) in cases {
        let spec = designer::internal::spec::load(&root.join(file)).expect("spec");
        let c = pipeline::from_spec(spec).expect("design");
        let r = c.invariant_sets.unwrap_or_else(|| panic!("{file}: no analysis"));
        let sets = sets_of(&r);
        assert_eq!(sets.iter().filter(|s| s.0 == Kind::Target).count(), 1, "{file}: {sets:?}");
        let found: Vec<Vec<String>> = sets.iter().filter(|s| s.0 == Kind::Undesired).map(|s| s.1.clone()).collect();
        let expected: Vec<Vec<String>> = undesired.iter().map(|e| e.iter().map(|s| s.to_string()).collect()).collect();
        assert_eq!(found, expected, "{file}");
        assert!(sets.iter().all(|s| s.0 != Kind::Unclassified), "{file}: {sets:?}");
    }
}

/// The sets of the chained form of order `n`, as polynomials.
fn invariant_sets(n: usize) -> (Vec<InvariantSet>, usize, usize) {
    symbolic_thread::run(move || {
        let plant = Plant::chained(n);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        let certificate = Certificate::certify(&plant, &design, &law);
        assert!(certificate.holds());
        let derived = certificate.derived.expect("polynomial law");
        let inputs = lasalle::Inputs {
            plant: &plant,
            design: &design,
            xdot: &derived.xdot,
            dissipation: &derived.dissipation,
            semidefinite: true,
        };
        let Invariance::Found { sets, .. } = lasalle::largest_invariant_set(&inputs) else { panic!("not found") };
        let gamma = plant.ring.parameter_index("gamma").expect("γ");
        let beta = plant.ring.parameter_index("beta").expect("β");
        (sets, gamma, beta)
    })
}

#[test]
fn seeded_simulations_of_order_4_end_on_the_computed_sets() {
    // E4's gains; starts seeded, in the box [−1.5, 1.5]⁴.
    let (gamma, beta) = (0.5, 0.5);
    let (sets, gi, bi) = invariant_sets(4);
    let mut state = 0x5eed_u64;
    let mut uniform = move || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 3.0 - 1.5
    };
    let mut ended = [0usize; 2];
    for run in 0..24 {
        let x0: Vec<f64> = (0..4).map(|_| uniform()).collect();
        // Convergence to a set is slow (LaSalle gives no rate): a long
        // horizon, and output rows only every 10 s.
        let mut setup = designer_sim::Setup::epd(gamma, beta, &x0, 3000.0);
        setup.dt_out = 10.0;
        let outcome = setup.run().expect("run");
        assert!(outcome.trajectory.stop.is_none(), "run {run} from {x0:?} stopped");
        let last = &outcome.trajectory.samples.last().expect("rows").x;
        let mut point = last.clone();
        point.resize(4 + 2, 0.0);
        point[gi] = gamma;
        point[bi] = beta;
        let (best, residual) = sets
            .iter()
            .enumerate()
            .map(|(k, s)| (k, s.residual(&point)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("sets");
        assert!(residual < 2e-2, "run {run} from {x0:?} ends at {last:?}, {residual} from every computed set");
        ended[usize::from(sets[best].kind != Kind::Target)] += 1;
    }
    assert!(ended[0] > 0 && ended[1] > 0, "the seeded starts reach both the target and an undesired set: {ended:?}");
}

#[test]
fn a_dissipation_identically_zero_says_nothing_and_returns() {
    // Q ≡ 0 on the path without the semidefinite premises: {Q = 0} is the
    // whole space (it hung, dividing 0 by Hs forever).
    let outcome = symbolic_thread::run(|| {
        let plant = Plant::chained(4);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        let derived = Certificate::certify(&plant, &design, &law).derived.expect("polynomial law");
        let zero = plant.ring.zero();
        let inputs = lasalle::Inputs {
            plant: &plant,
            design: &design,
            xdot: &derived.xdot,
            dissipation: &zero,
            semidefinite: false,
        };
        match lasalle::largest_invariant_set(&inputs) {
            Invariance::NotFound(why) => why,
            Invariance::Found { sets, .. } => panic!("found {} sets of Q ≡ 0", sets.len()),
        }
    });
    assert!(outcome.contains("identically zero"), "{outcome}");
}

/// Without the semidefinite premises `Q` itself is the generator: the same
/// undesired sets, and the target covered by coarser components (the factor
/// `x3² + γ·Hs²` of the expanded `Q` is not split over the reals there).
#[test]
fn without_the_semidefinite_premises_q_itself_gives_a_coarser_cover() {
    let with = |semidefinite: bool| {
        symbolic_thread::run(move || {
            let plant = Plant::chained(4);
            let design = Design::proposition4(&plant);
            let law = ControlLaw::derive(&plant, &design);
            let derived = Certificate::certify(&plant, &design, &law).derived.expect("polynomial law");
            let inputs = lasalle::Inputs {
                plant: &plant,
                design: &design,
                xdot: &derived.xdot,
                dissipation: &derived.dissipation,
                semidefinite,
            };
            sets_of(&lasalle::largest_invariant_set(&inputs).render(&plant, &design))
        })
    };
    let (precise, coarse) = (with(true), with(false));
    for set in precise.iter().filter(|s| s.0 == Kind::Undesired) {
        assert!(coarse.iter().any(|c| c.0 == Kind::Undesired && c.1 == set.1), "{set:?} in {coarse:?}");
    }
    // the target {x3 = 0, Hs = 0} lies in a component holding x3 = 0 and x3² + γHs² = 0
    assert!(
        coarse.iter().any(|c| c.1.iter().any(|e| e == "x3 = 0") && c.1.iter().any(|e| e.contains("x3² + γ·Hs²"))),
        "{coarse:?}"
    );
}
