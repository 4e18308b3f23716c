//! The command line: a thin layer over [`crate::Config`] (the design step,
//! the default action). The subcommands `simulate`, `sweep` and `experiments`
//! are designer-sim's ([`designer_sim::cli`]): their flags are its `Args`
//! structs and they run its functions, so `designer simulate …` and
//! `designer-sim simulate …` behave and write the same.
//!
//! Exit codes: 0 when every condition holds (and, with `--check`, the files on
//! disk match); 1 when a condition does not hold or `--check` finds a
//! difference (for `simulate`: the run stopped before `--t-end`; for `sweep`:
//! no boundary was found); 2 for bad input or an unusable output path.

use std::ffi::OsString;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod design;
mod lang;
mod limits;
mod robot;
mod synthesize;

use crate::error::Error;
use design::DesignArgs;
use designer_common::cli::one_line;

/// The command line of `designer`: the design step's flags, or a subcommand.
#[derive(Debug, Parser)]
#[command(
    name = "designer",
    version,
    about,
    long_about = None,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    design: DesignArgs,
}

/// The subcommands: `synthesize` (this crate's), and designer-sim's (their
/// help text comes with their flags); without one, `designer` runs the
/// design step.
#[derive(Debug, Subcommand)]
enum Command {
    Synthesize(synthesize::SynthesizeArgs),
    Robot(robot::RobotArgs),
    Limits(limits::LimitsArgs),
    Simulate(designer_sim::cli::SimulateArgs),
    Sweep(designer_sim::cli::SweepArgs),
    Experiments(designer_sim::cli::ExperimentsArgs),
}

/// Parses a command line (`args[0]` is the program name) exactly as
/// [`main_with`] does, without running anything: `Ok` when it parses (or is
/// `--help`/`--version`), else the one-line message `designer` would print.
/// Range checks that need the whole command (`--x0` against `--order`, an
/// output directory) happen later, in the run. The fuzz target `cli_args`
/// (`designer/fuzz`) calls this; `designer/tests/all/fuzz_corpus.rs` replays its
/// corpus.
pub fn parse_only(args: impl IntoIterator<Item = OsString>) -> Result<(), String> {
    match Cli::try_parse_from(args) {
        Ok(_) => Ok(()),
        Err(e) if !e.use_stderr() => Ok(()),
        Err(e) => Err(one_line(&e)),
    }
}

/// Parses `args` and runs; every error is one line on stderr.
pub fn main_with(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    // Not `stdout().lock()`: Symbolica prints its licence box from the
    // symbolic thread, which must not wait for this one.
    main_to(args, &mut std::io::stdout())
}

/// [`main_with`], with what the design step prints on stdout (the report,
/// the files written) written to `out` instead — the whole path of
/// `designer --order N`, for the benchmarks. Errors still go to stderr, and
/// the subcommands of designer-sim print on stdout as they do.
pub fn main_to(args: impl IntoIterator<Item = OsString>, out: &mut dyn std::io::Write) -> ExitCode {
    let cli: Cli = match designer_common::cli::parse_or_exit(args) {
        Ok(cli) => cli,
        Err(code) => return code,
    };
    let result = match cli.command {
        None => design::run(cli.design, out),
        Some(Command::Synthesize(args)) => synthesize::run(args, out),
        Some(Command::Robot(args)) => robot::run(args, out),
        Some(Command::Limits(args)) => limits::run(args, out),
        Some(command) => return numeric(command),
    };
    match result {
        Ok(code) => code,
        Err(e @ (Error::Template(_) | Error::CertificateFile(_))) => {
            eprintln!("error: {e}");
            ExitCode::from(3)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

/// Runs a subcommand of designer-sim; its error is one line, as designer-sim prints it.
fn numeric(command: Command) -> ExitCode {
    let result = match command {
        Command::Simulate(args) => designer_sim::cli::simulate(args),
        Command::Sweep(args) => designer_sim::cli::sweep(args),
        Command::Experiments(args) => designer_sim::cli::experiments(args),
        Command::Synthesize(_) | Command::Robot(_) | Command::Limits(_) => unreachable!("run by main_to"),
    };
    result.unwrap_or_else(|e| {
        eprintln!("error: {e}");
        e.exit_code()
    })
}
