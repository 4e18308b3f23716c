//! `designer synthesize`: find `J`, `R` for a spec that leaves them out,
//! write the complete spec (only when it certifies) and, optionally, the
//! whole family as JSON.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use serde_json::{Value, json};

use crate::error::Error;
use crate::report;
use crate::synthesis::{self, Block, Outcome, Synthesis};
use designer_sim::output::{self, Batch};

/// Flags of `designer synthesize`.
#[derive(Debug, Args)]
pub struct SynthesizeArgs {
    /// A spec whose [design] gives H_ell, H_zero and target but not J_ell, R_ell, J_zero, R_zero.
    #[arg(long, value_name = "FILE")]
    spec: PathBuf,
    /// Where the complete spec goes (written only when its certificate holds).
    #[arg(long, value_name = "OUT.toml")]
    out: PathBuf,
    /// The degree of the polynomial entries of J (1..=6); R's squares have degree ≤ this.
    #[arg(long, value_name = "D", default_value_t = 2)]
    degree: u32,
    /// Also write the whole family (basis, dimension, which members are admissible) as JSON.
    #[arg(long, value_name = "FILE.json")]
    family: Option<PathBuf>,
}

/// Runs the synthesis: exit 0 when the complete spec certifies, 1 when there
/// is no admissible member or its certificate fails, `Err` (exit 2) for bad input.
pub(super) fn run(args: SynthesizeArgs, out: &mut dyn std::io::Write) -> Result<ExitCode, Error> {
    macro_rules! say {
        ($($t:tt)*) => {{ let _ = write!(out, $($t)*); }};
    }
    output::writable_file("--out", &args.out)?;
    if let Some(f) = &args.family {
        output::writable_file("--family", f)?;
    }
    let mut targets = vec![("--spec", "the spec", args.spec.as_path()), ("--out", "the complete spec", &args.out)];
    if let Some(f) = &args.family {
        targets.push(("--family", "the family", f));
    }
    output::distinct(&targets)?;
    let s = synthesis::synthesize(&args.spec, args.degree)?;
    say!("{}", summary(&s));
    let mut batch = Batch::new();
    if let Some(f) = &args.family {
        batch.add("--family", f, serde_json::to_string_pretty(&family_json(&s)).unwrap_or_default() + "\n");
    }
    let code = match &s.outcome {
        Outcome::Infeasible { reason, .. } => {
            eprintln!("error: no admissible J, R at degree {}: {reason}; try --degree {}", s.degree, s.degree + 1);
            ExitCode::from(1)
        }
        Outcome::Chosen { spec, controller, .. } => {
            say!("\n{}", report::text(controller));
            if s.certified() {
                batch.add("--out", &args.out, spec.as_bytes());
                ExitCode::SUCCESS
            } else if synthesis::law_is_zero(controller) {
                eprintln!("error: the chosen member's law is identically zero; nothing written to {}", args.out.display());
                ExitCode::from(1)
            } else {
                for check in controller.failures() {
                    eprintln!("error: {} {} — {}", check.id, check.verdict.word(), check.detail);
                }
                eprintln!("error: the chosen member does not certify; nothing written to {}", args.out.display());
                ExitCode::from(1)
            }
        }
    };
    for path in batch.commit()? {
        say!("wrote {}\n", path.display());
    }
    Ok(code)
}

/// The family and the choice, a few lines.
fn summary(s: &Synthesis) -> String {
    let f = &s.family;
    let count = |b: Block| f.unknowns.iter().filter(|u| u.block == b).count();
    let mut out = format!(
        "synthesis of {} at degree {}\n  ansatz: {} unknowns (J_ℓ {}, J_0 {}, R̃ {}, R_0 {})\n  C1: {} equations of rank {}: a family of dimension {}\n",
        s.name,
        s.degree,
        f.unknowns.len(),
        count(Block::JEll),
        count(Block::JZero),
        count(Block::RTilde),
        count(Block::RZero),
        f.equations.len(),
        f.echelon.rank(),
        f.dimension()
    );
    let admissible = f.basis.iter().filter(|v| f.admissible(&dense(v, f.unknowns.len()))).count();
    out.push_str(&format!("  admissible basis vectors (R̃, R_0 ≠ 0, damping ≥ 0): {admissible} of {}\n", f.dimension()));
    if let Outcome::Chosen { member, .. } = &s.outcome {
        let terms: Vec<String> = member
            .iter()
            .enumerate()
            .filter(|(_, v)| !v.is_zero())
            .map(|(k, v)| format!("{} = {v}", s.unknown_name(k)))
            .collect();
        out.push_str(&format!("  chosen ({} nonzero): {}\n", terms.len(), terms.join(", ")));
    }
    out
}

fn dense(v: &crate::synthesis::Row, len: usize) -> Vec<BigRational> {
    (0..len).map(|k| v.get(&k).cloned().unwrap_or_else(BigRational::zero)).collect()
}

/// The family as JSON: the unknowns, the basis, which vectors are admissible, the choice.
fn family_json(s: &Synthesis) -> Value {
    let f = &s.family;
    let n = f.unknowns.len();
    let named = |v: &[BigRational]| -> Value {
        Value::Object(
            v.iter()
                .enumerate()
                .filter(|(_, c)| !c.is_zero())
                .map(|(k, c)| (s.unknown_name(k), Value::String(c.to_string())))
                .collect(),
        )
    };
    let basis: Vec<Value> = f
        .basis
        .iter()
        .map(|v| {
            let d = dense(v, n);
            let damping_nonnegative = f.unknowns.iter().zip(&d).all(|(u, c)| !u.block.is_damping() || !c.is_negative());
            json!({ "coefficients": named(&d), "damping_nonnegative": damping_nonnegative, "admissible": f.admissible(&d) })
        })
        .collect();
    let outcome = match &s.outcome {
        Outcome::Chosen { member, controller, .. } => json!({
            "chosen": { "coefficients": named(member), "admissible": f.admissible(member), "certified": s.certified(),
                        "failures": controller.failures().map(|c| c.id).collect::<Vec<_>>() },
        }),
        Outcome::Infeasible { reason, farkas } => json!({
            "infeasible": { "reason": reason, "farkas": farkas.iter().map(ToString::to_string).collect::<Vec<_>>() },
        }),
    };
    json!({
        "name": s.name,
        "degree": s.degree,
        "states": s.states,
        "unknowns": (0..n).map(|k| s.unknown_name(k)).collect::<Vec<_>>(),
        "equations": f.equations.len(),
        "rank": f.echelon.rank(),
        "dimension": f.dimension(),
        "basis": basis,
        "outcome": outcome,
    })
}
