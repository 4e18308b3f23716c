//! The certificate for a reader ([`text`]) and for a program ([`json`]).

pub mod json;

use std::fmt::Write;

use crate::certificate::{Check, Verdict};
use crate::pipeline::Controller;

/// The checks as the report lists them: verdict, condition, id and source;
/// the detail, and the residual when there is one.
pub fn checks(checks: &[Check]) -> String {
    let mut out = String::new();
    for check in checks {
        let _ = writeln!(out, "  {:<10}  {}  [{}; {}]", check.verdict.word(), check.condition, check.id, check.source);
        let _ = writeln!(out, "              {}", check.detail);
        if let Some(r) = &check.residual {
            let _ = writeln!(out, "              residual: {r}");
        }
    }
    out
}

/// The human-readable certificate report.
pub fn text(c: &Controller) -> String {
    let mut out = String::new();
    let w = &mut out;
    match &c.robot {
        None => head(w, c),
        Some(robot) => {
            let _ = writeln!(w, "EPD IDA-PBC controller for {} ({})", c.title, c.source);
            let _ = writeln!(w);
            let _ = writeln!(w, "  chained coordinates  z of order {}", c.order);
            let _ = writeln!(w, "  domain               {}", robot.domain);
            let _ = writeln!(w);
            let _ = writeln!(
                w,
                "Certificate (exact identities over ℚ[q, cos, sin, parameters] modulo cos² + sin² = 1, and of the emitted code)"
            );
        }
    }
    w.push_str(&checks(&c.checks));
    let f = &c.formulas;
    if !f.u.is_empty() {
        let _ = writeln!(w);
        let _ = writeln!(w, "Derived, in the paper's notation");
        let mut rows: Vec<(String, String)> = Vec::new();
        for (k, u) in f.u.iter().enumerate() {
            rows.push((format!("u{}", k + 1), u.clone()));
        }
        rows.push(("u_ES".into(), format!("({})", f.energy_shaping.join(", "))));
        rows.push(("u_EPD".into(), format!("({})", f.pumping_damping.join(", "))));
        rows.push(("Hs".into(), f.shifted_energy.clone()));
        rows.push(("Ḣs".into(), f.shifted_energy_rate.clone()));
        rows.extend(f.zero_dynamics.iter().cloned());
        rows.push(("Q".into(), format!("{}    (V = Hs²/2 + H_0, V̇ = −Q)", f.dissipation)));
        let width = rows.iter().map(|(k, _)| k.chars().count()).max().unwrap_or(0);
        for (k, v) in rows {
            let pad = width - k.chars().count();
            let _ = writeln!(w, "  {k}{} = {v}", " ".repeat(pad));
        }
    }
    if let Some(sets) = &c.invariant_sets {
        invariant_sets(w, sets, c.robot.is_some());
    }
    if !c.errata.is_empty() {
        let _ = writeln!(w);
        let _ = writeln!(w, "Against the printed paper");
        for e in &c.errata {
            let _ = writeln!(w, "  {}: {} — {}", e.location, e.printed, e.finding);
        }
    }
    if !c.costs.is_empty() {
        let _ = writeln!(w);
        let _ = writeln!(w, "Emitted code, operations per call (shared subexpressions once)");
        for cost in &c.costs {
            let div = if cost.ops.div > 0 { format!(" {:>3} div", cost.ops.div) } else { String::new() };
            let _ = write!(
                w,
                "  {:<16} {:>4} mul {:>4} add {:>3} neg{div}",
                cost.function, cost.ops.mul, cost.ops.add, cost.ops.neg
            );
            if let Some(hand) = cost.hand {
                let _ = write!(w, "    factored by hand: {:>4} mul {:>4} add {:>3} neg", hand.mul, hand.add, hand.neg);
            }
            let _ = writeln!(w);
        }
    }
    let _ = writeln!(w);
    let total = c.checks.len();
    let bad: Vec<&str> = c.checks.iter().filter(|k| k.verdict != Verdict::Holds).map(|k| k.id).collect();
    if bad.is_empty() {
        let _ = writeln!(w, "Result: all {total} conditions hold.");
    } else {
        let _ = writeln!(w, "Result: {} of {total} conditions do not hold: {}.", bad.len(), bad.join(", "));
    }
    out
}

/// The LaSalle step: the statement, then one line per set.
fn invariant_sets(w: &mut String, r: &crate::lasalle::Rendered, robot: bool) {
    use crate::lasalle::Kind;
    let _ = writeln!(w);
    let coordinates = if robot { ", in the chained coordinates" } else { "" };
    let _ = writeln!(w, "Where trajectories end (the largest invariant set in {{Q = 0}}{coordinates})");
    let _ = writeln!(w, "  {}.", r.statement);
    for s in &r.sets {
        let kind = match s.kind {
            Kind::Target => "target",
            Kind::Undesired => "undesired",
            Kind::Unclassified => "unclassified",
        };
        let mut notes = Vec::new();
        if s.equilibria {
            notes.push("equilibria".to_string());
        }
        if let Some(p) = &s.paper {
            notes.push(p.clone());
        }
        let notes = if notes.is_empty() { String::new() } else { format!("  ({})", notes.join("; ")) };
        let _ = writeln!(w, "  {kind:<12}  {{{}}}{notes}", s.equations.join(", "));
    }
}

/// The head of a design's report: what it is, its summary, the certificate's title.
fn head(w: &mut String, c: &Controller) {
    let _ = writeln!(w, "EPD IDA-PBC design for {} ({})", c.title, c.source);
    let _ = writeln!(w);
    let rows = c.summary.rows();
    let width = rows.iter().map(|(k, _)| k.chars().count()).max().unwrap_or(0);
    for (key, value) in rows {
        let _ = writeln!(w, "  {key:<width$}  {value}");
    }
    let _ = writeln!(w);
    let _ = writeln!(w, "Certificate (exact identities over {})", ring(&c.parameters));
}

/// `ℚ[x, γ, β], γ > 0, β ≥ 0` for the declared parameters, in order.
fn ring(parameters: &[crate::algebra::Parameter]) -> String {
    use crate::algebra::Assumption;
    let names: Vec<&str> = parameters.iter().map(|p| p.math.as_str()).collect();
    let signs = parameters.iter().map(|p| match p.assumption {
        Assumption::Positive => format!("{} > 0", p.math),
        Assumption::Nonnegative => format!("{} ≥ 0", p.math),
    });
    std::iter::once(format!("ℚ[{}]", std::iter::once("x").chain(names).collect::<Vec<_>>().join(", ")))
        .chain(signs)
        .collect::<Vec<_>>()
        .join(", ")
}
