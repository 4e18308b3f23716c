//! The design step end to end, on the symbolic thread: plant → design →
//! control law → certificate → code, returning plain data only.

use serde::Serialize;

use crate::certificate::{Certificate, Check, Verdict};
use crate::codegen::expr::OpCount;
use crate::codegen::template::{self, ControllerContext, TemplateError};
use crate::codegen::tokens::{self, Float};
use crate::codegen::{self, Law, math};
use crate::control_law::ControlLaw;
use crate::design::Design;
use crate::engine;
use crate::paper::{self, Erratum};
use crate::plant::Plant;

/// The derived formulas in the paper's notation.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Formulas {
    /// `u1, u2, …` as emitted.
    pub u: Vec<String>,
    /// `u_ES`.
    pub energy_shaping: Vec<String>,
    /// `u_EPD`.
    pub pumping_damping: Vec<String>,
    /// `Hs = …`.
    pub shifted_energy: String,
    /// `Ḣs` along the closed loop.
    pub shifted_energy_rate: String,
    /// `ẋ_0` along the closed loop, as `(ẋ3, formula)`.
    pub zero_dynamics: Vec<(String, String)>,
    /// `Q = −V̇`.
    pub dissipation: String,
}

/// Operation count of one emitted function.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FunctionCost {
    /// The function.
    pub function: &'static str,
    /// Its operations.
    pub ops: OpCount,
}

/// Everything the design step found and produced, as plain data.
#[derive(Clone, Debug)]
pub struct Controller {
    /// The order `n`.
    pub order: usize,
    /// The proposition the design instantiates.
    pub source: String,
    /// The checks of the certificate, including the faithfulness of the code.
    pub checks: Vec<Check>,
    /// Derived formulas (empty when the law is not polynomial).
    pub formulas: Formulas,
    /// The printed paper against the derivation.
    pub errata: Vec<Erratum>,
    /// The declared parameters and their signs.
    pub parameters: Vec<crate::algebra::Parameter>,
    /// The plant and design, one line each, in the paper's notation.
    pub summary: Vec<(String, String)>,
    /// The generated `orderN.rs`, when the certificate allowed generating it.
    pub code: Option<String>,
    /// Operation counts of the emitted functions.
    pub costs: Vec<FunctionCost>,
    /// The certified straight-line program behind `code`, for other backends
    /// (C: [`codegen::c`]); present exactly when `code` is.
    pub program: Option<codegen::program::Program>,
}

impl Controller {
    /// Whether every check holds.
    pub fn holds(&self) -> bool {
        self.checks.iter().all(|c| c.verdict == Verdict::Holds)
    }

    /// The checks that do not hold.
    pub fn failures(&self) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(|c| c.verdict != Verdict::Holds)
    }
}

/// Designs, certifies and emits the chained-form controller of order `n`.
pub fn chained(n: usize) -> Result<Controller, TemplateError> {
    engine::run(move || {
        let plant = Plant::chained(n);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        let certificate = Certificate::certify(&plant, &design, &law);
        finish(&plant, &design, &law, certificate)
    })
}

/// Completes a certified design: formulas, errata and, when the law is a
/// polynomial, the verified code. Runs on the symbolic thread.
pub fn finish(
    plant: &Plant,
    design: &Design,
    law: &ControlLaw,
    certificate: Certificate,
) -> Result<Controller, TemplateError> {
    let mut checks = certificate.checks;
    let order = plant.n();
    let source = design.source.clone();
    let Some(derived) = certificate.derived else {
        let summary = summary(plant, design);
        let parameters = plant.ring.parameters().to_vec();
        return Ok(Controller {
            order,
            source,
            checks,
            formulas: Formulas::default(),
            errata: vec![],
            parameters,
            summary,
            code: None,
            costs: vec![],
            program: None,
        });
    };
    let ring = &plant.ring;
    let hs = design.shifted_energy();
    let pretty = |p: &crate::algebra::Poly| codegen::pretty(ring, &hs, p);
    let polynomial = |v: &crate::control_law::RationalVector| v.as_polynomial().map(<[_]>::to_vec).unwrap_or_default();
    let es = polynomial(&law.energy_shaping);
    let epd = polynomial(&law.pumping_damping);
    let formulas = Formulas {
        u: derived.u.iter().map(pretty).collect(),
        energy_shaping: es.iter().map(pretty).collect(),
        pumping_damping: epd.iter().map(pretty).collect(),
        shifted_energy: codegen::pretty_expanded(ring, &hs),
        shifted_energy_rate: pretty(&derived.shifted_energy_rate),
        zero_dynamics: plant
            .partition
            .zero
            .iter()
            .zip(&derived.zero_dynamics)
            .map(|(&i, p)| (format!("ẋ{}", i + 1), pretty(p)))
            .collect(),
        dissipation: pretty(&derived.dissipation),
    };
    let errata = paper::errata(plant, design, &derived);

    let s = (0..plant.n()).map(|i| (0..plant.m()).map(|j| plant.s.get(i, j).clone()).collect()).collect();
    let law_polys = Law {
        ring: ring.clone(),
        s,
        u: derived.u.clone(),
        energy_shaping: es,
        pumping_damping: epd,
        shifted_energy: hs.clone(),
        partial_energy: design.h_ell.clone(),
        total_energy: design.total_energy(),
        lyapunov: design.lyapunov(),
        dissipation: derived.dissipation.clone(),
        xdot: derived.xdot.clone(),
    };
    let mut emitted = codegen::lower(&law_polys);
    checks.push(faithfulness(&emitted.verify()));
    let costs: Vec<FunctionCost> =
        emitted.counts().into_iter().map(|(function, ops)| FunctionCost { function, ops }).collect();
    let docs: Vec<Vec<String>> =
        emitted.program.functions.iter().zip(&costs).map(|(f, c)| function_doc(&emitted.program, f, c.ops)).collect();
    for (f, doc) in emitted.program.functions.iter_mut().zip(docs) {
        f.doc.extend(doc);
    }
    let all_hold = checks.iter().all(|c| c.verdict == Verdict::Holds);
    let code = if all_hold {
        let program = &emitted.program;
        let items = |float| {
            program
                .functions
                .iter()
                .map(|f| tokens::function(program, f, float).to_string())
                .collect::<Vec<_>>()
                .join("\n")
        };
        let control = program.function("control").expect("control");
        let mut lines: Vec<String> = control
            .outputs
            .iter()
            .enumerate()
            .map(|(k, &o)| format!("u{} = {}", k + 1, math::render(program, o)))
            .collect();
        for d in &program.definitions {
            lines.push(format!("{} = {}", program.vars[d.var].math, math::render_definition(program, d.root)));
        }
        let ctx = ControllerContext {
            order,
            source: source.clone(),
            law: lines,
            certificate: checks.iter().map(|c| format!("{}: {} — {}", c.id, c.condition, c.verdict.word())).collect(),
            functions_f64: items(Float::F64),
            functions_f32: items(Float::F32),
        };
        Some(template::controller(&ctx)?)
    } else {
        None
    };
    let program = code.as_ref().map(|_| emitted.program);
    let summary = summary(plant, design);
    let parameters = plant.ring.parameters().to_vec();
    Ok(Controller { order, source, checks, formulas, errata, parameters, summary, code, costs, program })
}

/// The plant and the design in a few lines.
fn summary(plant: &Plant, design: &Design) -> Vec<(String, String)> {
    let hs = design.shifted_energy();
    let pretty = |p: &crate::algebra::Poly| codegen::pretty(&plant.ring, &hs, p);
    let names = |idx: &[usize]| idx.iter().map(|&i| plant.state_name(i)).collect::<Vec<_>>().join(", ");
    let entries = |name: &str, m: &crate::algebra::PolyMatrix, idx: &[usize]| {
        let all: Vec<String> = m
            .nonzero_entries()
            .map(|(i, j, p)| {
                format!("{name}[{},{}] = {}", plant.state_name(idx[i]), plant.state_name(idx[j]), pretty(p))
            })
            .collect();
        match all.len() {
            0 => format!("{name} = 0"),
            k if k <= 6 => all.join(", "),
            k => format!("{}, … ({} nonzero entries)", all[..6].join(", "), k),
        }
    };
    let (ell, zero) = (&plant.partition.ell, &plant.partition.zero);
    let s_rows: Vec<String> = (0..plant.n())
        .map(|i| {
            let terms: Vec<String> = (0..plant.m())
                .filter(|&j| !plant.s.get(i, j).is_zero())
                .map(|j| {
                    let e = plant.s.get(i, j);
                    if e.is_one() { format!("u{}", j + 1) } else { format!("{}·u{}", pretty(e), j + 1) }
                })
                .collect();
            format!("ẋ{} = {}", i + 1, if terms.is_empty() { "0".into() } else { terms.join(" + ") })
        })
        .collect();
    let plant_line = if s_rows.len() <= 6 {
        s_rows.join(", ")
    } else {
        format!("{}, …, {}", s_rows[..4].join(", "), s_rows[s_rows.len() - 1])
    };
    vec![
        ("plant".into(), plant_line),
        ("partition".into(), format!("x_ℓ = ({}), x_0 = ({})", names(ell), names(zero))),
        (
            "energies".into(),
            format!(
                "H_ℓ = {}, H_0 = {}, Hs = H_ℓ − β",
                codegen::pretty_expanded(&plant.ring, &design.h_ell),
                codegen::pretty_expanded(&plant.ring, &design.h_zero)
            ),
        ),
        ("J_ℓ".into(), entries("J_ℓ", &design.j_ell, ell)),
        ("R_ℓ".into(), entries("R_ℓ", &design.r_ell, ell)),
        (
            "J_0, R_0".into(),
            format!("{}; {}", entries("J_0", &design.j_zero, zero), entries("R_0", &design.r_zero, zero)),
        ),
    ]
}

fn function_doc(program: &codegen::program::Program, f: &codegen::program::Function, cost: OpCount) -> Vec<String> {
    let mut doc = vec![String::new(), "```text".to_string()];
    for (name, &o) in f.output_names.iter().zip(&f.outputs) {
        doc.push(format!("{name} = {}", math::render(program, o)));
    }
    let reads_hs = program.roots(f).iter().any(|&r| program.definitions.iter().any(|d| d.root == r));
    if reads_hs {
        for d in &program.definitions {
            doc.push(format!("{} = {}", program.vars[d.var].math, math::render_definition(program, d.root)));
        }
    }
    doc.push("```".to_string());
    doc.push(String::new());
    let plural = |k: usize, word: &str| {
        if k == 1 { format!("{k} {word}") } else { format!("{k} {word}s") }
    };
    doc.push(format!(
        "Cost: {}, {}, {}.",
        plural(cost.mul, "multiplication"),
        plural(cost.add, "addition"),
        plural(cost.neg, "negation")
    ));
    doc
}

fn faithfulness(results: &[codegen::Faithfulness]) -> Check {
    let condition = "every emitted function expands to the derived polynomial".to_string();
    let failed: Vec<_> = results.iter().filter(|r| r.mismatch.is_some()).collect();
    let (verdict, detail, residual) = match failed.first() {
        None => (
            Verdict::Holds,
            format!("all {} functions re-expanded exactly (Hs and u substituted)", results.len()),
            None,
        ),
        Some(r) => {
            (Verdict::Fails, format!("{} does not compute the derived polynomial", r.function), r.mismatch.clone())
        }
    };
    Check { id: "emit.faithful", condition, source: "code generation", verdict, detail, residual }
}
