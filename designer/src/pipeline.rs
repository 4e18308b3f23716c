//! The design step end to end, on the symbolic thread: plant → design →
//! control law → certificate → code, returning plain data only.

use serde::Serialize;

use crate::algebra::{Poly, PolyMatrix};
use crate::certificate::{Certificate, Check, Derived, Verdict};
use crate::notation::expr::OpCount;
use crate::codegen::template::{self, ControllerContext, ParameterDoc, TemplateError};
use crate::codegen::tokens::{self, Float};
use crate::codegen::{self, Law};
use crate::notation::math;
use crate::control_law::ControlLaw;
use crate::crosscheck;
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
    /// The operations of the same function factored by hand
    /// ([`codegen::hand`]), where the design has such a baseline.
    pub hand: Option<OpCount>,
}

/// Everything the design step found and produced, as plain data.
#[derive(Clone, Debug)]
pub struct Controller {
    /// The generated module's name (`order6`, `brockett`).
    pub name: String,
    /// What the plant is (`the chained-form system of order 6`).
    pub title: String,
    /// The number of state coordinates `n`.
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
    pub program: Option<crate::notation::program::Program>,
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

/// Designs, certifies and emits the chained-form controller of order `n`,
/// with the hand-factored operation counts beside the emitted ones.
pub fn chained(n: usize) -> Result<Controller, crate::Error> {
    chained_with_work(n, None).map(|(controller, _)| controller)
}

/// [`chained`], with the work its symbolic thread did ([`crate::work`]);
/// `seed` fixes the cross-check's random points (else they are drawn afresh).
pub fn chained_with_work(n: usize, seed: Option<u64>) -> Result<(Controller, crate::work::Work), crate::Error> {
    let inputs = chained_inputs(n)?;
    let (mut controller, work) = engine::try_run(move || {
        crate::work::take();
        crate::work::fix_seed(seed);
        let plant = Plant::chained(n);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        let certificate = Certificate::certify(&plant, &design, &law);
        finish(&format!("order{n}"), &plant, &design, &law, certificate, true, &inputs)
            .map(|controller| (controller, crate::work::take()))
    })??;
    let hand = codegen::hand::HandLaw::chained(n);
    for cost in &mut controller.costs {
        cost.hand = hand.cost(cost.function);
    }
    Ok((controller, work))
}

/// Designs the chained form of order `n` as `designer --order n` does
/// ([`chained`], the cross-check at the points of [`crate::work::SEED`])
/// and returns the work its symbolic thread did. Orders outside
/// [`designer_sim::ORDERS`] are refused like the CLI refuses them.
pub fn work_of_chained(n: usize) -> Result<crate::work::Work, crate::Error> {
    if !designer_sim::ORDERS.contains(&n) {
        return Err(crate::Error::Order { order: n });
    }
    chained_with_work(n, Some(crate::work::SEED)).map(|(_, work)| work)
}

/// Designs, certifies and emits the system of a spec file.
pub fn from_spec(spec: crate::spec::Spec) -> Result<Controller, crate::Error> {
    engine::try_run(move || {
        let (plant, design) = spec.build()?;
        let law = ControlLaw::derive(&plant, &design);
        let certificate = Certificate::certify(&plant, &design, &law);
        let inputs = spec_inputs(spec.formulas(), &plant);
        Ok(finish(spec.name(), &plant, &design, &law, certificate, false, &inputs)?)
    })?
}

/// The cross-check's inputs of a spec: its own parsed expressions.
fn spec_inputs(formulas: &crate::spec::Formulas, plant: &Plant) -> crosscheck::Inputs {
    let positive =
        plant.ring.parameters().iter().map(|p| p.assumption == crate::algebra::Assumption::Positive).collect();
    crosscheck::Inputs::from_formulas(formulas, plant.partition.ell.clone(), plant.partition.zero.clone(), positive)
}

/// The cross-check's inputs of the chained form: Proposition 4 written out as
/// a spec ([`crosscheck::chained::spec_text`]) and read by the spec parser,
/// independently of [`Design::proposition4`].
pub fn chained_inputs(n: usize) -> Result<crosscheck::Inputs, crate::Error> {
    let path = std::path::Path::new("proposition-4.toml");
    let spec = crate::spec::parse(path, crosscheck::chained::spec_text(n))?;
    let f = spec.formulas();
    let ell = (0..n).filter(|&i| i != 2).collect();
    Ok(crosscheck::Inputs::from_formulas(f, ell, vec![2], vec![true, false]))
}

/// The prover's results as plain data for the cross-check.
fn claimed(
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
                    let exps =
                        t.exponents.iter().enumerate().filter(|(_, e)| **e > 0).map(|(v, &e)| (v, u32::from(e))).collect();
                    (crate::algebra::to_big(t.coefficient), exps)
                })
                .collect(),
        )
    };
    let matrix = |m: &PolyMatrix| (0..m.rows()).map(|i| (0..m.cols()).map(|j| sparse(m.get(i, j))).collect()).collect();
    let list = |v: &Option<Vec<Poly>>| v.as_ref().map(|v| v.iter().map(sparse).collect());
    let fraction = |r: &crate::control_law::RationalVector| crosscheck::Fraction {
        numerators: r.numerators.iter().map(sparse).collect(),
        denominator: sparse(&r.denominator),
    };
    let c = &design.claims;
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
        claims: crosscheck::Claims {
            energy_shaping: list(&c.energy_shaping),
            pumping_damping: list(&c.pumping_damping),
            shifted_energy_rate: c.shifted_energy_rate.as_ref().map(sparse),
            zero_dynamics: list(&c.zero_dynamics),
            dissipation: c.dissipation.as_ref().map(sparse),
        },
        u: fraction(&law.u),
        energy_shaping: fraction(&law.energy_shaping),
        pumping_damping: fraction(&law.pumping_damping),
        dissipation: derived.map(|d| sparse(&d.dissipation)),
        verdicts: checks.iter().map(|k| (k.id, k.verdict)).collect(),
    }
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
    let name = name.to_string();
    let mut checks = certificate.checks;
    let order = plant.n();
    let source = design.source.clone();
    let cross_check = |checks: &[Check], program: Option<&crate::notation::program::Program>| {
        let claimed = claimed(plant, design, law, certificate.derived.as_ref(), checks);
        crosscheck::cross_check(inputs, &claimed, program, crosscheck::Options::default())
    };
    let Some(derived) = certificate.derived.as_ref() else {
        checks.push(cross_check(&checks, None));
        let summary = summary(plant, design);
        let parameters = plant.ring.parameters().to_vec();
        return Ok(Controller {
            name,
            title: plant.title.clone(),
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
    let summary = summary(plant, design);
    let ring = &plant.ring;
    let hs = design.shifted_energy();
    let notation = codegen::Notation::new(ring, &hs);
    let pretty = |p: &crate::algebra::Poly| notation.pretty(p);
    let fractions = |v: &crate::control_law::RationalVector| (0..v.len()).map(|i| v.component(i)).collect::<Vec<_>>();
    let pretty_fraction = |(n, d): &crate::notation::Fraction| {
        if d.is_one() { pretty(n) } else { format!("({}) / ({})", pretty(n), notation.expanded(d)) }
    };
    let (u, es, epd) = (fractions(&law.u), fractions(&law.energy_shaping), fractions(&law.pumping_damping));
    let formulas = Formulas {
        u: u.iter().map(pretty_fraction).collect(),
        energy_shaping: es.iter().map(pretty_fraction).collect(),
        pumping_damping: epd.iter().map(pretty_fraction).collect(),
        shifted_energy: notation.expanded(&hs),
        shifted_energy_rate: pretty(&derived.shifted_energy_rate),
        zero_dynamics: plant
            .partition
            .zero
            .iter()
            .zip(&derived.zero_dynamics)
            .map(|(&i, p)| (ring.dot(i), pretty(p)))
            .collect(),
        dissipation: pretty(&derived.dissipation),
    };
    let errata = if compare_with_paper { paper::errata(plant, design, &derived) } else { Vec::new() };

    // The code takes the plant's own coordinates: with a change of coordinates
    // every polynomial is pulled back, p(φ(z)), and S is the plant's S_z.
    let coordinates = plant.coordinates.as_ref();
    let to_code = |p: &crate::algebra::Poly| coordinates.map_or_else(|| p.clone(), |c| c.pull_back(p));
    let fractions_to_code =
        |fs: &[crate::notation::Fraction]| fs.iter().map(|(n, d)| (to_code(n), to_code(d))).collect::<Vec<_>>();
    let s_code = coordinates.map_or(&plant.s, |c| &c.s_original);
    let s = (0..s_code.rows()).map(|i| (0..s_code.cols()).map(|j| s_code.get(i, j).clone()).collect()).collect();
    let u_code = fractions_to_code(&u);
    let xdot = match coordinates {
        None => derived.xdot.clone(),
        Some(c) => c.s_original.mul_vec(&u_code.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>()),
    };
    let law_polys = Law {
        ring: coordinates.map_or_else(|| ring.clone(), |c| c.original.clone()),
        s,
        u: u_code,
        energy_shaping: fractions_to_code(&es),
        pumping_damping: fractions_to_code(&epd),
        shifted_energy: to_code(&hs),
        partial_energy: to_code(&design.h_ell),
        total_energy: to_code(&design.total_energy()),
        lyapunov: to_code(&design.lyapunov()),
        dissipation: to_code(&derived.dissipation),
        xdot,
    };
    let mut emitted = codegen::lower(&law_polys);
    checks.push(faithfulness(&emitted.verify()));
    checks.push(arguments(&emitted.program));
    checks.push(constants(&emitted.program));
    checks.push(cross_check(&checks, Some(&emitted.program)));
    let costs: Vec<FunctionCost> =
        emitted.counts().into_iter().map(|(function, ops)| FunctionCost { function, ops, hand: None }).collect();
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
        let line =
            |key: &str| summary.iter().find(|(k, _)| k == key).map(|(_, v)| format!("`{v}`")).unwrap_or_default();
        let ctx = ControllerContext {
            order,
            title: plant.title.clone(),
            source: source.clone(),
            plant: line("plant").replace(", ", "`, `"),
            partition: line("partition"),
            coordinates: line("coordinates"),
            parameters: ring
                .parameters()
                .iter()
                .map(|p| ParameterDoc { name: p.name.clone(), doc: p.doc.clone() })
                .collect(),
            law: lines,
            certificate: checks.iter().map(Check::line).collect(),
            functions_f64: items(Float::F64),
            functions_f32: items(Float::F32),
        };
        Some(template::controller(&ctx)?)
    } else {
        None
    };
    let program = code.as_ref().map(|_| emitted.program);
    let parameters = plant.ring.parameters().to_vec();
    let title = plant.title.clone();
    Ok(Controller { name, title, order, source, checks, formulas, errata, parameters, summary, code, costs, program })
}

/// The plant and the design in a few lines. Only what is shown is rendered:
/// a long matrix or list shows its first few entries and a count, so the
/// summary of order `n` costs `O(n)` formulas, not the `O(n²)` entries of `A`.
fn summary(plant: &Plant, design: &Design) -> Vec<(String, String)> {
    let hs = design.shifted_energy();
    let notation = codegen::Notation::new(&plant.ring, &hs);
    let pretty = |p: &crate::algebra::Poly| notation.pretty(p);
    let names = |idx: &[usize]| idx.iter().map(|&i| plant.state_name(i)).collect::<Vec<_>>().join(", ");
    let entries = |name: &str, m: &crate::algebra::PolyMatrix, idx: &[usize]| {
        let shown: Vec<String> = m
            .nonzero_entries()
            .take(7)
            .map(|(i, j, p)| {
                format!("{name}[{},{}] = {}", plant.state_name(idx[i]), plant.state_name(idx[j]), pretty(p))
            })
            .collect();
        match shown.len() {
            0 => format!("{name} = 0"),
            k if k <= 6 => shown.join(", "),
            _ => format!("{}, … ({} nonzero entries)", shown[..6].join(", "), m.nonzero_entries().count()),
        }
    };
    let (ell, zero) = (&plant.partition.ell, &plant.partition.zero);
    // ẋ = S(x)u, one row per coordinate, in the given ring and its notation.
    let equations = |ring: &crate::algebra::Ring, s: &crate::algebra::PolyMatrix| {
        let expanded = codegen::Notation::new(ring, &ring.zero());
        let row = |i: usize| {
            let terms: Vec<String> = (0..s.cols())
                .filter(|&j| !s.get(i, j).is_zero())
                .map(|j| {
                    let e = s.get(i, j);
                    if e.is_one() { format!("u{}", j + 1) } else { format!("{}·u{}", expanded.expanded(e), j + 1) }
                })
                .collect();
            format!("{} = {}", ring.dot(i), if terms.is_empty() { "0".into() } else { terms.join(" + ") })
        };
        let n = s.rows();
        if n <= 6 {
            (0..n).map(row).collect::<Vec<_>>().join(", ")
        } else {
            format!("{}, …, {}", (0..4).map(row).collect::<Vec<_>>().join(", "), row(n - 1))
        }
    };
    let mut lines: Vec<(String, String)> = Vec::new();
    match &plant.coordinates {
        None => lines.push(("plant".into(), equations(&plant.ring, &plant.s))),
        Some(c) => {
            let list = |ring: &crate::algebra::Ring, ps: &[crate::algebra::Poly]| {
                let expanded = codegen::Notation::new(ring, &ring.zero());
                ps[..plant.n()].iter().map(|p| expanded.expanded(p)).collect::<Vec<_>>().join(", ")
            };
            lines.push(("plant".into(), equations(&c.original, &c.s_original)));
            lines.push((
                "coordinates".into(),
                format!(
                    "({}) = φ({}) = ({}), inverse ({})",
                    names(&(0..plant.n()).collect::<Vec<_>>()),
                    (0..plant.n()).map(|i| c.original.name(i).to_string()).collect::<Vec<_>>().join(", "),
                    list(&c.original, &c.to_design),
                    list(&plant.ring, &c.to_original)
                ),
            ));
            lines.push(("plant in x".into(), equations(&plant.ring, &plant.s)));
        }
    }
    let column = |j: usize| {
        let entries: Vec<String> = (0..plant.n()).map(|i| pretty(plant.a.get(i, j))).collect();
        format!("({})", entries.join(", "))
    };
    let a_line = match plant.a.cols() {
        k if k <= 4 => format!("columns {}", (0..k).map(column).collect::<Vec<_>>().join(", ")),
        k => format!("columns {}, … ({k} columns)", (0..3).map(column).collect::<Vec<_>>().join(", ")),
    };
    let expanded = |p: &crate::algebra::Poly| notation.expanded(p);
    lines.extend([
        ("A(x)".into(), a_line),
        ("partition".into(), format!("x_ℓ = ({}), x_0 = ({})", names(ell), names(zero))),
        (
            "energies".into(),
            format!(
                "H_ℓ = {}, H_0 = {}, Hs = {}",
                expanded(&design.h_ell),
                expanded(&design.h_zero),
                match &design.beta {
                    b if b.is_zero() => "H_ℓ".to_string(),
                    b if b.nterms() == 1 => format!("H_ℓ − {}", expanded(b)),
                    b => format!("H_ℓ − ({})", expanded(b)),
                }
            ),
        ),
        ("J_ℓ".into(), entries("J_ℓ", &design.j_ell, ell)),
        ("R_ℓ".into(), entries("R_ℓ", &design.r_ell, ell)),
        (
            "J_0, R_0".into(),
            format!("{}; {}", entries("J_0", &design.j_zero, zero), entries("R_0", &design.r_zero, zero)),
        ),
    ]);
    lines
}

fn function_doc(program: &crate::notation::program::Program, f: &crate::notation::program::Function, cost: OpCount) -> Vec<String> {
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

/// `emit.arguments`: every emitted function reads only what its arguments
/// give it, so the code compiles (structurally; the tests also compile it).
fn arguments(program: &crate::notation::program::Program) -> Check {
    let condition = "every emitted function reads only its arguments".to_string();
    let unbound = program.unbound_variables();
    let (verdict, detail, residual) = match unbound.first() {
        None => (
            Verdict::Holds,
            format!(
                "the state, Params where a parameter is read, {} named intermediate(s) and the inputs returned by control",
                program.definitions.len()
            ),
            None,
        ),
        Some((function, var)) => (
            Verdict::Fails,
            format!("{function} reads `{var}`, which none of its arguments provides"),
            Some(unbound.iter().map(|(f, v)| format!("{f}: {v}")).collect::<Vec<_>>().join(", ")),
        ),
    };
    Check { id: "emit.arguments", condition, source: "code generation", verdict, detail, residual }
}

/// `emit.constants`: every constant of the program is a finite `f64` and
/// `f32`, nonzero when it is nonzero (else that precision computes another law).
fn constants(program: &crate::notation::program::Program) -> Check {
    let condition = "every constant of the emitted code is a finite, nonzero f64 and f32".to_string();
    let lost = program.unrepresentable_constants();
    let (verdict, detail, residual) = match lost.first() {
        None => {
            (Verdict::Holds, "each exact constant stays finite and nonzero when rounded to f64 and to f32".into(), None)
        }
        Some((c, float, rounded)) => (
            Verdict::Fails,
            format!(
                "the constant {} becomes {rounded} in {float}, so the {float} code would not compute the certified law",
                crate::notation::expr::display(c)
            ),
            Some(
                lost.iter()
                    .map(|(c, f, _)| format!("{f}: {}", crate::notation::expr::display(c)))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
        ),
    };
    Check { id: "emit.constants", condition, source: "code generation", verdict, detail, residual }
}
