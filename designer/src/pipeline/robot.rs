//! A robot's controller in its own coordinates, end to end: the chained law
//! of its order ([`super::chained`]), then on the symbolic thread the
//! robot's change of coordinates certified (`certificate::transformation`),
//! its formulas lowered into a program ([`codegen::robot::lower`]) and
//! proven like the chained law's (`emit.faithful`, `emit.arguments`,
//! `emit.constants`), and — when every condition holds — its Rust and C
//! files.

use super::controller::{Controller, FunctionCost, RobotCode};
use super::summary::DesignSummary;
use super::{checks, code};
use crate::algebra::{Assumption, Parameter};
use crate::certificate::{Check, Verdict};
use crate::codegen;
use crate::codegen::c::CFile;
use crate::robot::{RobotKind, RobotModel};
use crate::symbolic_thread;

/// Designs, certifies and emits the controller of `kind` in its own
/// coordinates. The module is [`RobotKind::module`].
pub fn robot(kind: RobotKind) -> Result<Controller, crate::Error> {
    let chained = super::design::chained(kind.order())?;
    // Rust embeds the chained module; C includes and ships its files.
    let chained_c = match (&chained.program, chained.holds()) {
        (Some(program), true) => codegen::c::files(&chained.c_about(), program)?,
        _ => Vec::new(),
    };
    symbolic_thread::try_run(move || design(kind, &chained, chained_c))?
}

/// The symbolic part of [`robot`], beside the certified `chained` law.
fn design(kind: RobotKind, chained: &Controller, chained_c: Vec<CFile>) -> Result<Controller, crate::Error> {
    let robot = RobotModel::of(kind);
    let mut checks = crate::certificate::transformation::transformation(&robot);
    checks.push(chained_law(chained));
    checks.extend(park_checks(kind.order(), chained));
    let mut emitted = codegen::robot::lower(&robot)?;
    checks.extend(checks::code_checks(&emitted));
    let costs: Vec<FunctionCost> =
        emitted.counts().into_iter().map(|(function, ops)| FunctionCost { function, ops, hand: None }).collect();
    code::document(&mut emitted.program, &costs.iter().map(|c| c.ops).collect::<Vec<_>>());
    let mut parameters = chained.parameters.clone();
    parameters.extend(robot.code.params.iter().map(|(name, doc)| Parameter::new(name, Assumption::Positive, doc)));
    let mut controller = Controller {
        name: kind.module().to_string(),
        title: robot.title.clone(),
        order: robot.z.len(),
        source: format!("{} in the robot's coordinates", chained.source),
        checks,
        formulas: Default::default(),
        errata: vec![],
        parameters,
        summary: DesignSummary::default(),
        code: None,
        costs,
        program: None,
        robot: Some(RobotCode { domain: robot.domain.clone(), c_files: vec![], chained_program: None }),
        // In the chained coordinates z, where the law is designed.
        invariant_sets: chained.invariant_sets.clone(),
    };
    if !controller.holds() {
        return Ok(controller);
    }
    let chained_rs = chained.code.as_deref().expect("a certified chained law has its code");
    let about = codegen::robot::About {
        robot: &robot,
        certificate: controller.checks.iter().map(|c| format!("- {}", c.line())).collect(),
        chained: chained_rs,
        program: &emitted.program,
    };
    controller.code = Some(codegen::robot::rust(&about)?);
    let mut c_files = codegen::robot::c(&about, kind.module())?;
    c_files.extend(chained_c);
    let chained_program = chained.program.clone();
    controller.robot = Some(RobotCode { domain: robot.domain.clone(), c_files, chained_program });
    controller.program = Some(emitted.program);
    Ok(controller)
}

/// The certificate of `epd-park`'s escape and time scaling for order `n`
/// (`certificate::hybrid`), beside the chained law's own.
fn park_checks(n: usize, chained: &Controller) -> Vec<Check> {
    use crate::certificate::hybrid;
    let plant = crate::plant::Plant::chained(n);
    let design = crate::design::Design::proposition4(&plant);
    let law = crate::control_law::ControlLaw::derive(&plant, &design);
    vec![hybrid::approach(n), hybrid::kick(n), hybrid::target(&plant, &law), hybrid::scaling(&chained.checks)]
}

/// `chained.law`: every condition of the chained law's certificate holds.
fn chained_law(chained: &Controller) -> Check {
    let condition = format!("the chained law k of order {}: every condition of its certificate", chained.order);
    let failures: Vec<&Check> = chained.failures().collect();
    let (verdict, detail, residual) = match failures.first() {
        None => (Verdict::Holds, format!("all {} conditions of {} hold", chained.checks.len(), chained.name), None),
        Some(first) => (
            first.verdict,
            format!("{} of {}: {} {}", first.id, chained.name, first.verdict.word(), first.detail),
            Some(failures.iter().map(|c| c.id).collect::<Vec<_>>().join(", ")),
        ),
    };
    Check { id: "chained.law", condition, source: "the chained form", verdict, detail, residual }
}
