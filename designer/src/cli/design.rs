//! The design step of the command line: [`crate::Config`] from the flags,
//! then the report and the files written (or compared, with `--check`).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::lang::LangArg;
use crate::config::{self, Config, Lang};
use crate::error::Error;
use crate::pipeline::Controller;
use crate::report;

/// Flags of the design step.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("what").required(true).args(["order", "spec"])))]
pub struct DesignArgs {
    /// Order n of the chained form (3 ≤ n ≤ 400).
    #[arg(long, value_name = "N", value_parser = designer_common::cli::parse_order, allow_negative_numbers = true)]
    order: Option<usize>,
    /// A spec file describing any polynomial driftless system and its design (see designer/specs/).
    #[arg(long, value_name = "FILE")]
    spec: Option<PathBuf>,
    /// Directory for the controller (and lib.rs) [default: generated/src of the workspace; with --lang c, generated/c].
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// The language of the emitted controller: rust (<module>.rs) or c (epd_<module>.h/.c, epd_<module>f.h/.c).
    #[arg(long, value_enum, value_name = "LANG", default_value_t = LangArg::Rust)]
    lang: LangArg,
    /// Certify and compare with the file on disk; write no code.
    #[arg(long)]
    check: bool,
    /// Write the certificate as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    report: Option<PathBuf>,
    /// Also write the certificate as a file for the separate checker `designer-check` (docs/certificate-file.md); for a design that fails, a file whose counterexamples prove each refuted condition false.
    #[arg(long, value_name = "FILE")]
    certificate: Option<PathBuf>,
    /// Refuse a spec whose largest product (the closed loop, the law, Q, V or V̇) is bounded, before the law and the certificate, by more than N terms.
    #[arg(long, value_name = "N", default_value_t = crate::budget::MAX_EXPANSION)]
    max_expansion: u64,
}

/// Runs the design step; the exit code says whether the certificate holds
/// (and, with `--check`, whether the files on disk match).
pub(super) fn run(args: DesignArgs, out: &mut dyn std::io::Write) -> Result<ExitCode, Error> {
    let config = match (args.order, args.spec) {
        (Some(order), _) => Config::new(order),
        (None, Some(spec)) => Config::from_spec(spec),
        (None, None) => unreachable!("clap requires --order or --spec"),
    }
    .max_expansion(args.max_expansion);
    let config = match args.certificate {
        Some(path) => config.certificate(path),
        None => config,
    };
    let outputs =
        Outputs { lang: Lang::from(args.lang), out_dir: args.out_dir, report: args.report, check: args.check };
    run_config(config, outputs, out)
}

/// The output flags every design command shares.
pub(super) struct Outputs {
    /// `--lang`.
    pub lang: Lang,
    /// `--out-dir`, if given (else `generated/src`, or `generated/c` for C).
    pub out_dir: Option<PathBuf>,
    /// `--report`.
    pub report: Option<PathBuf>,
    /// `--check`.
    pub check: bool,
}

/// Designs what `config` says with the `outputs` flags: prints the report,
/// then writes the files, or with `--check` compares them.
pub(super) fn run_config(
    mut config: Config,
    outputs: Outputs,
    out: &mut dyn std::io::Write,
) -> Result<ExitCode, Error> {
    // What cannot be written to stdout is not worth an error of the design.
    macro_rules! say {
        ($($t:tt)*) => {{ let _ = write!(out, $($t)*); }};
    }
    let lang = outputs.lang;
    match (outputs.out_dir, lang) {
        (Some(dir), _) => config = config.out_dir(dir),
        (None, Lang::C) => config = config.out_dir(config::default_c_dir()),
        (None, Lang::Rust) => {}
    }
    if let Some(path) = outputs.report {
        config = config.report(path);
    }
    let what = match config.source() {
        config::Source::Chained(n) => format!("order {n}"),
        config::Source::Spec(path) => {
            path.file_name().map_or_else(|| path.display().to_string(), |f| f.to_string_lossy().into_owned())
        }
        config::Source::Robot(kind) => kind.module().to_string(),
    };
    let progress = crate::progress::running(&what);
    if outputs.check {
        let drift = match lang {
            Lang::Rust => config.check()?,
            Lang::C => config.check_c()?,
        };
        drop(progress);
        say!("{}", report::text(&drift.controller));
        if !drift.controller.holds() {
            return Ok(certificate_failed(&drift.controller));
        }
        if drift.differences.is_empty() {
            match lang {
                Lang::Rust => say!(
                    "check: {} matches the certified design\n",
                    config.output_dir().join(format!("{}.rs", drift.controller.name)).display()
                ),
                Lang::C => say!(
                    "check: {} in {} match the certified design\n",
                    drift.controller.files(Lang::C)?.iter().map(|f| f.name.as_str()).collect::<Vec<_>>().join(", "),
                    config.output_dir().display()
                ),
            }
            return Ok(ExitCode::SUCCESS);
        }
        for d in &drift.differences {
            say!("check: {} {}\n", d.path.display(), d.summary);
        }
        eprintln!(
            "error: {} file(s) differ from the certified design; run without --check to regenerate",
            drift.differences.len()
        );
        return Ok(ExitCode::from(1));
    }
    let emission = match lang {
        Lang::Rust => config.emit()?,
        Lang::C => config.emit_c()?,
    };
    drop(progress);
    say!("{}", report::text(&emission.controller));
    for path in &emission.written {
        say!("wrote {}\n", path.display());
    }
    if let Some(why) = &emission.library_skipped {
        say!("note: {why}; declare `pub mod {};` yourself\n", emission.controller.name);
    }
    if !emission.controller.holds() {
        return Ok(certificate_failed(&emission.controller));
    }
    Ok(ExitCode::SUCCESS)
}

/// Each condition that does not hold, one line on stderr; exit code 1.
fn certificate_failed(c: &Controller) -> ExitCode {
    for check in c.failures() {
        let residual = check.residual.as_deref().map(|r| format!("; {r}")).unwrap_or_default();
        eprintln!("error: {} {} — {}{residual}", check.id, check.verdict.word(), check.detail);
    }
    ExitCode::from(1)
}
