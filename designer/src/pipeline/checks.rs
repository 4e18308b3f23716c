//! The checks of the emitted program (`emit.faithful`, `emit.arguments`,
//! `emit.constants`): conditions on the code, so they join the certificate
//! here, above both [`crate::certificate`] and [`crate::codegen`].

use crate::certificate::{Check, Verdict};
use crate::codegen;
use crate::notation::program::Program;

/// `emit.faithful`: every emitted function, expanded back with `Hs` and `u`
/// substituted, is the derived polynomial ([`codegen::Emitted::verify`]).
pub(super) fn faithfulness(results: &[codegen::Faithfulness]) -> Check {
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
pub(super) fn arguments(program: &Program) -> Check {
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
pub(super) fn constants(program: &Program) -> Check {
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
