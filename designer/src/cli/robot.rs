//! `designer robot --model unicycle|car|car-trailer [--lang rust|c]
//! [--out-dir DIR] [--report FILE] [--certificate FILE] [--check]`: [`crate::Config::robot`] from
//! the flags, then the same report, files and `--check` as the design step —
//! the robot's change of coordinates and input map certified exactly, its
//! emitted formulas proven (`emit.faithful`, `emit.arguments`), and its
//! controller in its own coordinates (`<model>.rs`, with `lib.rs`; or
//! `epd_<model>.{h,c}`, `epd_<model>f.{h,c}` with the chained law's
//! `epd_orderN` files).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::design::{Outputs, run_config};
use super::lang::LangArg;
use crate::config::Config;
use crate::error::Error;
use crate::robot::RobotKind;

/// Flags of `designer robot`.
#[derive(Debug, Args)]
pub struct RobotArgs {
    /// The model: unicycle (x, y, θ; inputs v, ω), car (x, y, θ, φ; inputs v, φ̇; wheelbase L > 0) or car-trailer (x, y, θ0, φ, θ1; inputs v, φ̇; wheelbase L, hitch d > 0).
    #[arg(long, value_enum, value_name = "MODEL")]
    model: RobotKind,
    /// Directory for the controller [default: generated/src of the workspace; with --lang c, generated/c].
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// The language: rust (<model>.rs, f64 and f32, the chained law embedded) or c (epd_<model>.h/.c, epd_<model>f.h/.c, calling epd_orderN, whose files are written with them).
    #[arg(long, value_enum, value_name = "LANG", default_value_t = LangArg::Rust)]
    lang: LangArg,
    /// Certify and compare with the files on disk; write no code.
    #[arg(long)]
    check: bool,
    /// Write the certificate as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    report: Option<PathBuf>,
    /// Also write the certificate as a file for the separate checker `designer-check` (docs/certificate-file.md); for a design that fails, a file whose counterexamples prove each refuted condition false.
    #[arg(long, value_name = "FILE")]
    certificate: Option<PathBuf>,
}

/// Prints the certificate and writes (or compares) the code; exit 0 when
/// every check holds (and, with --check, nothing differs), 1 otherwise.
pub(super) fn run(args: RobotArgs, out: &mut dyn std::io::Write) -> Result<ExitCode, Error> {
    let outputs = Outputs { lang: args.lang.into(), out_dir: args.out_dir, report: args.report, check: args.check };
    let config = match args.certificate {
        Some(path) => Config::robot(args.model).certificate(path),
        None => Config::robot(args.model),
    };
    run_config(config, outputs, out)
}
