//! The design step of the chained form and of a spec file: plant → design →
//! control law → certificate → verified code, on the symbolic thread.

use super::controller::{Controller, FunctionCost};
use super::formulas::{self, Formulas};
use super::summary::DesignSummary;
use super::{checks, claimed, code};
use crate::certificate::{Certificate, Check, Verdict};
use crate::codegen;
use crate::codegen::template::TemplateError;
use crate::control_law::ControlLaw;
use crate::crosscheck;
use crate::design::Design;
use crate::notation::program::Program;
use crate::paper;
use crate::plant::Plant;
use crate::symbolic_thread;

/// Designs, certifies and emits the chained-form controller of order `n`,
/// with the hand-factored operation counts beside the emitted ones.
pub fn chained(n: usize) -> Result<Controller, crate::Error> {
    chained_with_work(n, None).map(|(controller, _)| controller)
}

/// [`chained`], with the work its symbolic thread did (`crate::work_counters`);
/// `seed` fixes the cross-check's random points (else they are drawn afresh).
pub fn chained_with_work(
    n: usize,
    seed: Option<u64>,
) -> Result<(Controller, crate::work_counters::Work), crate::Error> {
    let inputs = chained_inputs(n)?;
    let (mut controller, work) = symbolic_thread::try_run(move || {
        crate::work_counters::take();
        crate::work_counters::fix_seed(seed);
        crate::progress::stage("design");
        let plant = Plant::chained(n);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        crate::progress::stage("certificate");
        let certificate = Certificate::certify(&plant, &design, &law);
        finish(&format!("order{n}"), &plant, &design, &law, certificate, true, &inputs)
            .map(|controller| (controller, crate::work_counters::take()))
    })??;
    let hand = codegen::hand::HandLaw::chained(n);
    for cost in &mut controller.costs {
        cost.hand = hand.cost(cost.function);
    }
    Ok((controller, work))
}

/// Designs the chained form of order `n` as `designer --order n` does
/// ([`chained`], the cross-check at the points of [`crate::work_counters::SEED`])
/// and returns the work its symbolic thread did. Orders outside
/// [`designer_common::ORDERS`] are refused like the CLI refuses them.
pub fn work_of_chained(n: usize) -> Result<crate::work_counters::Work, crate::Error> {
    if !designer_common::ORDERS.contains(&n) {
        return Err(crate::Error::Order { order: n });
    }
    chained_with_work(n, Some(crate::work_counters::SEED)).map(|(_, work)| work)
}

/// Designs the system of a spec file as [`from_spec`] does and returns the
/// work its symbolic thread did (the regression guard of high degrees).
pub fn work_of_spec(spec: crate::spec::Spec) -> Result<crate::work_counters::Work, crate::Error> {
    symbolic_thread::try_run(move || {
        crate::work_counters::take();
        crate::work_counters::fix_seed(Some(crate::work_counters::SEED));
        design_spec(&spec, crate::budget::MAX_EXPANSION)?;
        Ok(crate::work_counters::take())
    })?
}

/// Designs, certifies and emits the system of a spec file.
pub fn from_spec(spec: crate::spec::Spec) -> Result<Controller, crate::Error> {
    from_spec_within(spec, crate::budget::MAX_EXPANSION)
}

/// [`from_spec`], refused up front when the bound of its largest product
/// ([`crate::budget::estimate`]) is above `budget` terms.
pub fn from_spec_within(spec: crate::spec::Spec, budget: u64) -> Result<Controller, crate::Error> {
    symbolic_thread::try_run(move || design_spec(&spec, budget))?
}

/// The design of a spec, on the symbolic thread: build, derive, certify, finish.
fn design_spec(spec: &crate::spec::Spec, budget: u64) -> Result<Controller, crate::Error> {
    crate::progress::stage("design");
    let (plant, design) = spec.build()?;
    crate::budget::check(&plant, &design, budget)?;
    let law = ControlLaw::derive(&plant, &design);
    crate::progress::stage("certificate");
    let certificate = Certificate::certify(&plant, &design, &law);
    let inputs = spec_inputs(spec.formulas(), &plant);
    Ok(finish(spec.name(), &plant, &design, &law, certificate, false, &inputs)?)
}

/// The cross-check's inputs of a spec: its own parsed expressions.
fn spec_inputs(formulas: &crate::spec::Formulas, plant: &Plant) -> crosscheck::Inputs {
    let positive =
        plant.ring.parameters().iter().map(|p| p.assumption == crate::algebra::Assumption::Positive).collect();
    crosscheck::Inputs::from_formulas(formulas, plant.partition.ell.clone(), plant.partition.zero.clone(), positive)
}

/// The cross-check's inputs of the chained form: Proposition 4 written out as
/// a spec (`crosscheck::chained::spec_text`) and read by the spec parser,
/// independently of [`Design::proposition4`].
pub fn chained_inputs(n: usize) -> Result<crosscheck::Inputs, crate::Error> {
    let path = std::path::Path::new("proposition-4.toml");
    let spec = crate::spec::parse(path, crosscheck::chained::spec_text(n))?;
    let f = spec.formulas();
    let ell = (0..n).filter(|&i| i != 2).collect();
    Ok(crosscheck::Inputs::from_formulas(f, ell, vec![2], vec![true, false]))
}

/// Completes a certified design: formulas, the comparison with the printed
/// paper (`compare_with_paper`, for the chained form) and, when every
/// condition holds, the verified code. Runs on the symbolic thread.
pub fn finish(
    name: &str,
    plant: &Plant,
    design: &Design,
    law: &ControlLaw,
    certificate: Certificate,
    compare_with_paper: bool,
    inputs: &crosscheck::Inputs,
) -> Result<Controller, TemplateError> {
    let mut checks = certificate.checks;
    let cross_check = |checks: &[Check], program: Option<&Program>| {
        let claimed = claimed::claimed(plant, design, law, certificate.derived.as_ref(), checks);
        crosscheck::cross_check(inputs, &claimed, program, crosscheck::Options::default())
    };
    let mut controller = Controller {
        name: name.to_string(),
        title: plant.title.clone(),
        order: plant.n(),
        source: design.source.clone(),
        checks: Vec::new(),
        formulas: Formulas::default(),
        errata: vec![],
        parameters: plant.ring.parameters().to_vec(),
        summary: DesignSummary::of(plant, design),
        code: None,
        costs: vec![],
        program: None,
        robot: None,
        invariant_sets: None,
    };
    let Some(derived) = certificate.derived.as_ref() else {
        checks.push(cross_check(&checks, None));
        controller.checks = checks;
        return Ok(controller);
    };
    crate::progress::stage("formulas");
    let hs = design.shifted_energy();
    let notation = codegen::Notation::new(&plant.ring, &hs);
    let fractions = |v: &crate::control_law::RationalVector| (0..v.len()).map(|i| v.component(i)).collect::<Vec<_>>();
    let (u, es, epd) = (fractions(&law.u), fractions(&law.energy_shaping), fractions(&law.pumping_damping));
    controller.formulas = formulas::formulas(plant, &notation, [&u, &es, &epd], &hs, derived);
    if compare_with_paper {
        controller.errata = paper::errata(plant, design, derived);
    }

    crate::progress::stage("invariant sets");
    controller.invariant_sets = invariant_sets(plant, design, derived, &checks);

    crate::progress::stage("code");
    let mut emitted = codegen::lower(&code::law(plant, design, derived, &u, &es, &epd));
    crate::progress::stage("code checks");
    checks.extend(checks::code_checks_of(&emitted, checks::Reads::Chained));
    crate::progress::stage("cross-check");
    checks.push(cross_check(&checks, Some(&emitted.program)));
    controller.costs =
        emitted.counts().into_iter().map(|(function, ops)| FunctionCost { function, ops, hand: None }).collect();
    code::document(&mut emitted.program, &controller.costs.iter().map(|c| c.ops).collect::<Vec<_>>());
    if checks.iter().all(|c| c.verdict == Verdict::Holds) {
        let file = code::rust_file(plant, &controller.source, &controller.summary, &emitted.program, &checks)?;
        controller.code = Some(file);
        controller.program = Some(emitted.program);
    }
    controller.checks = checks;
    Ok(controller)
}

/// The LaSalle step on a certified `V̇ = −Q ≤ 0` (`None` when the
/// certificate does not prove it).
fn invariant_sets(
    plant: &Plant,
    design: &Design,
    derived: &crate::certificate::Derived,
    checks: &[Check],
) -> Option<crate::lasalle::Rendered> {
    let holds = |id: &str| checks.iter().any(|c| c.id == id && c.verdict == Verdict::Holds);
    if !(holds("identity.lyapunov_rate") && holds("identity.q_nonnegative")) {
        return None;
    }
    let inputs = crate::lasalle::Inputs {
        plant,
        design,
        xdot: &derived.xdot,
        dissipation: &derived.dissipation,
        semidefinite: holds("structure.r_zero_psd") && holds("C2.epd"),
    };
    Some(crate::lasalle::largest_invariant_set(&inputs).render(plant, design))
}
