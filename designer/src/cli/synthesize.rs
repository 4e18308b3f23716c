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
use designer_common::output::{self, Batch};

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
    /// Refuse an ansatz of more unknowns than this, before building it (order 8 at degree 6 has 64383: about 25 s).
    #[arg(long, value_name = "N", default_value_t = synthesis::MAX_UNKNOWNS)]
    max_unknowns: u64,
    /// The damping ansatz: `diagonal`, `gram` (R̃, R_0 Gram forms with diagonally dominant Gram matrices), or `auto` (diagonal, then gram when no diagonal member exists).
    #[arg(long, value_name = "KIND", default_value = "auto", value_parser = ["auto", "diagonal", "gram"])]
    damping: String,
    /// Also write the whole family (basis, dimension, which members are admissible) as JSON.
    #[arg(long, value_name = "FILE.json")]
    family: Option<PathBuf>,
    /// Simulate K certified members of the family (1..=20) and compare them (needs --compare-out).
    #[arg(long, value_name = "K")]
    compare: Option<usize>,
    /// Where the comparison goes: compare.csv, compare.svg, compare.png.
    #[arg(long, value_name = "DIR", requires = "compare")]
    compare_out: Option<PathBuf>,
    /// The box of initial states of the comparison, every coordinate in [LO, HI].
    #[arg(long, value_name = "LO,HI", default_value = "-1,1", allow_hyphen_values = true)]
    x0_box: String,
    /// The number of seeded initial states of the comparison (1..=1000).
    #[arg(long, value_name = "M", default_value_t = 20)]
    samples: usize,
    /// γ > 0 of the comparison's runs.
    #[arg(long, value_name = "G", allow_negative_numbers = true, default_value_t = 1.0)]
    gamma: f64,
    /// β ≥ 0 of the comparison's runs.
    #[arg(long, value_name = "B", allow_negative_numbers = true, default_value_t = 0.5)]
    beta: f64,
    /// The horizon of the comparison's runs (0 < T ≤ 10000).
    #[arg(long, value_name = "T", allow_negative_numbers = true, default_value_t = 50.0)]
    t_end: f64,
}

/// The comparison's settings, checked before any work.
struct Comparison {
    k: usize,
    dir: PathBuf,
    lo: f64,
    hi: f64,
}

fn comparison(args: &SynthesizeArgs) -> Result<Option<Comparison>, Error> {
    let Some(k) = args.compare else { return Ok(None) };
    let bad = |what: String| Err(Error::Synthesis(what));
    let Some(dir) = args.compare_out.clone() else { return bad("--compare needs --compare-out DIR".into()) };
    if !(1..=20).contains(&k) {
        return bad(format!("--compare {k} is outside 1..=20"));
    }
    if !(1..=1000).contains(&args.samples) {
        return bad(format!("--samples {} is outside 1..=1000", args.samples));
    }
    let parsed: Vec<Option<f64>> = args.x0_box.split(',').map(|v| v.trim().parse::<f64>().ok()).collect();
    let (lo, hi) = match parsed[..] {
        [Some(lo), Some(hi)] if lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite() => (lo, hi),
        _ => return bad(format!("--x0-box {}: expected LO,HI with finite LO < HI", args.x0_box)),
    };
    if !(args.gamma.is_finite() && args.gamma > 0.0) {
        return bad(format!("--gamma {} must be a finite number > 0", args.gamma));
    }
    if !(args.beta.is_finite() && args.beta >= 0.0) {
        return bad(format!("--beta {} must be a finite number >= 0", args.beta));
    }
    if !(args.t_end.is_finite() && args.t_end > 0.0 && args.t_end <= 1e4) {
        return bad(format!("--t-end {} must be in (0, 10000]", args.t_end));
    }
    output::writable_dir("--compare-out", &dir)?;
    Ok(Some(Comparison { k, dir, lo, hi }))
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
    let comparison = comparison(&args)?;
    let compare_files: Vec<PathBuf> =
        comparison.iter().flat_map(|c| ["compare.csv", "compare.svg", "compare.png"].map(|f| c.dir.join(f))).collect();
    for f in &compare_files {
        output::writable_file("--compare-out", f)?;
        targets.push(("--compare-out", "a comparison file", f));
    }
    output::distinct(&targets)?;
    let progress = crate::progress::running(&format!("synthesize {}", args.spec.display()));
    let search = match args.damping.as_str() {
        "diagonal" => synthesis::DampingSearch::Diagonal,
        "gram" => synthesis::DampingSearch::Gram,
        _ => synthesis::DampingSearch::Auto,
    };
    let s = synthesis::synthesize_with(&args.spec, args.degree, args.max_unknowns, search)?;
    drop(progress);
    say!("{}", summary(&s));
    let mut batch = Batch::new();
    if let Some(f) = &args.family {
        batch.add("--family", f, serde_json::to_string_pretty(&family_json(&s)).unwrap_or_default() + "\n");
    }
    let code = match &s.outcome {
        Outcome::Infeasible { reason, .. } => {
            eprintln!("error: no admissible J, R at degree {}: {reason}", s.degree);
            if s.degree < *synthesis::DEGREES.end() {
                eprintln!(
                    "note: the ansatz of --degree {} contains this one and more; whether it has a member is not known until it is searched",
                    s.degree + 1
                );
            }
            ExitCode::from(1)
        }
        Outcome::Chosen { spec, controller, .. } => {
            say!("\n{}", report::text(controller));
            if s.certified() {
                batch.add("--out", &args.out, spec.as_bytes());
                ExitCode::SUCCESS
            } else if synthesis::law_is_zero(controller) {
                eprintln!(
                    "error: the chosen member's law is identically zero; nothing written to {}",
                    args.out.display()
                );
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
    match (&comparison, s.certified()) {
        (Some(c), true) => compare(&s, &args, c, &mut batch, out)?,
        (Some(_), false) => eprintln!("note: --compare skipped: there is no certified member to compare"),
        (None, _) => {}
    }
    for path in batch.commit()? {
        say!("wrote {}\n", path.display());
    }
    Ok(code)
}

/// The family and the choice, a few lines.
fn summary(s: &Synthesis) -> String {
    let f = &s.family;
    let count = |b: Block| f.unknowns.iter().filter(|u| u.block == b).count();
    let mut out = format!("synthesis of {} at degree {}\n", s.name, s.degree);
    if let Some(why) = &s.diagonal {
        out.push_str(&format!("  diagonal damping: no member ({why})\n"));
    }
    let gram = if s.damping == synthesis::Damping::Gram { ", Gram forms" } else { "" };
    out.push_str(&format!(
        "  ansatz: {} unknowns (J_ℓ {}, J_0 {}, R̃ {}, R_0 {}{gram})\n  C1: {} equations of rank {}: a family of dimension {}\n",
        f.unknowns.len(),
        count(Block::JEll),
        count(Block::JZero),
        count(Block::RTilde),
        count(Block::RZero),
        f.equations.len(),
        f.echelon.rank(),
        f.dimension()
    ));
    let admissible = f.basis.iter().filter(|v| f.basis_vector_admissible(v)).count();
    out.push_str(&format!("  admissible basis vectors (R̃, R_0 ≠ 0, damping ≥ 0): {admissible} of {}\n", f.dimension()));
    if let Outcome::Chosen { member, .. } = &s.outcome {
        let terms: Vec<String> = member
            .iter()
            .enumerate()
            .filter(|(_, v)| !v.is_zero())
            .map(|(k, v)| format!("{} = {v}", s.unknown_name(k)))
            .collect();
        out.push_str(&format!("  chosen ({} nonzero): {}\n", terms.len(), terms.join(", ")));
        if !s.why.is_empty() {
            out.push_str(&format!("  why: {}\n", s.why));
        }
    }
    let inputs = synthesis::Moving::names;
    if !s.moving.revived.is_empty() {
        // what the certified law says, not the damping pattern
        let zero: Vec<usize> = match &s.outcome {
            Outcome::Chosen { controller, .. } => {
                controller.formulas.u.iter().enumerate().filter(|(_, u)| u.as_str() == "0").map(|(i, _)| i).collect()
            }
            Outcome::Infeasible { .. } => vec![],
        };
        let moves = if zero.is_empty() && s.moving.dead.is_empty() {
            "every input moves"
        } else {
            "some inputs still do not move"
        };
        out.push_str(&format!(
            "  {moves}: the cheapest member left {} identically 0; the chosen one damps the coordinate each drives alone\n",
            inputs(&s.moving.revived)
        ));
    }
    if !s.moving.dead.is_empty() {
        out.push_str(&format!(
            "  warning: {} is identically 0 in the chosen member (no admissible member damps the coordinate it drives alone)\n",
            inputs(&s.moving.dead)
        ));
    }
    out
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
            let d = f.dense(v);
            let damping_nonnegative = f.unknowns.iter().zip(&d).all(|(u, c)| !u.is_square() || !c.is_negative());
            json!({ "coefficients": named(&d), "damping_nonnegative": damping_nonnegative, "admissible": f.basis_vector_admissible(v) })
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
        "why": s.why,
        "basis": basis,
        "outcome": outcome,
    })
}

/// Simulates up to `c.k` certified members and adds the table and figure to `batch`.
fn compare(
    s: &Synthesis,
    args: &SynthesizeArgs,
    c: &Comparison,
    batch: &mut Batch<'_>,
    out: &mut dyn std::io::Write,
) -> Result<(), Error> {
    use designer_sim::compare as cmp;
    if let Outcome::Chosen { controller, .. } = &s.outcome
        && let Some(p) = controller.parameters.iter().find(|p| p.name != "gamma" && p.name != "beta")
    {
        return Err(Error::Synthesis(format!(
            "--compare runs the laws at --gamma and --beta only, and this spec also has the parameter `{}`",
            p.name
        )));
    }
    let (members, (same, refused)) = synthesis::compare::members(s, c.k)?;
    let loops: Vec<cmp::Loop> =
        members.iter().filter_map(|m| synthesis::compare::closed_loop(m, args.gamma, args.beta)).collect();
    let x0s = cmp::initial_states(s.states.len(), c.lo, c.hi, args.samples, 1);
    let settings = cmp::Settings { t_end: args.t_end, dt: (args.t_end / 2000.0).max(1e-3), band: 0.05 };
    let rows = cmp::compare(&loops, &x0s, &settings);
    let _ = writeln!(
        out,
        "\ncomparison: {} members, {} initial states in [{}, {}]^{}, γ = {}, β = {}, t ≤ {}, band √(2V) ≤ {}",
        rows.len(),
        args.samples,
        c.lo,
        c.hi,
        s.states.len(),
        args.gamma,
        args.beta,
        args.t_end,
        settings.band
    );
    let width = rows.iter().map(|r| r.name.chars().count()).max().unwrap_or(0);
    for r in &rows {
        let median = r.median_time.map_or_else(|| "—".to_string(), |t| format!("{t:.3}"));
        let _ = writeln!(
            out,
            "  {:<width$}  reached {:>4}/{:<4} median time {median:>9}  peak |u| {:.3}",
            r.name, r.reached, r.runs, r.peak_u
        );
    }
    if same + refused > 0 {
        let _ = writeln!(
            out,
            "  skipped: {same} candidate(s) with the law of a member above (a J with J∇H = 0 changes nothing), {refused} whose certificate does not hold"
        );
    }
    let figure = cmp::figure(&rows, &settings, &format!("{}: members of the synthesized family", s.name))
        .map_err(|e| Error::Synthesis(format!("the comparison figure: {e}")))?;
    batch.add("--compare-out", c.dir.join("compare.csv"), cmp::csv(&rows));
    batch.add("--compare-out", c.dir.join("compare.svg"), figure.svg);
    batch.add("--compare-out", c.dir.join("compare.png"), figure.png);
    Ok(())
}
