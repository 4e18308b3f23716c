//! Design, certify and emit from code: the build-script API (the pattern of
//! `prost-build` and `bindgen`: a library call in `build.rs` that writes into
//! `OUT_DIR`, and `include!` in your code).
//!
//! ```no_run
//! // build.rs — with `designer` as a build-dependency
//! fn main() {
//!     let out = std::path::PathBuf::from(std::env::var_os("OUT_DIR").unwrap());
//!     match designer::Config::new(6).emit_to(out.join("order6.rs")) {
//!         Ok(certified) => {
//!             // The certificate as a typed value: every condition, each with its verdict.
//!             let c1 = certified.certificate.condition("C1.matching").unwrap();
//!             assert_eq!(c1.verdict, designer::Verdict::Holds);
//!         }
//!         Err(e) => {
//!             // Bad input, an unusable path, or a certificate that does not hold:
//!             // one line, and nothing was written.
//!             eprintln!("designer: {e}");
//!             std::process::exit(1);
//!         }
//!     }
//!     println!("cargo::rerun-if-changed=build.rs");
//! }
//! ```
//!
//! ```text
//! // src/main.rs (or lib.rs): the file is one `pub mod order6 { … }`.
//! include!(concat!(env!("OUT_DIR"), "/order6.rs"));
//!
//! let u = order6::control(&[0.5, 1.0, 0.1, 0.5, 0.0, 0.0], &order6::Params { gamma: 5.0, beta: 0.5 });
//! ```
//!
//! A spec file works the same way: `Config::from_spec("specs/brockett.toml")
//! .emit_to(out.join("brockett.rs"))` writes `pub mod brockett { … }` (the
//! module is the spec's `name`); add `cargo::rerun-if-changed` for the spec.
//! So does a robot: `Config::robot(RobotKind::Car).emit_to(out.join("car.rs"))`
//! writes `pub mod car { … }`, its chained law inside as `car::chained`.
//!
//! C, for firmware: [`Config::emit_c_to`] writes `epd_<module>.h`/`.c`
//! (`double`) and `epd_<module>f.h`/`.c` (`float`) into a directory (see
//! [`Controller::files`]); compile them with the `cc` crate, or copy them into
//! your firmware tree.
//!
//! The parameters (`γ` and `β` of the chained form, a spec's declared ones)
//! are always run-time arguments (`Params`, or the C functions' scalar
//! arguments): the certificate holds for every admissible value (`γ > 0`,
//! `β ≥ 0`), so no value is baked in and one generated file serves every
//! tuning.
//!
//! # Symbolica's restricted mode in build scripts
//!
//! The design step runs Symbolica. Without a licence key, Symbolica allows
//! **one Symbolica thread per user at a time, across all processes**; a second
//! one aborts its process. Cargo runs build scripts in parallel, so two crates
//! of one build (or two builds of the same user) whose build scripts design at
//! the same time would crash. They do not: every design holds a per-user
//! advisory file lock (`designer::lock_path()`), so the second build
//! script *waits* for the first (printing `designer: waiting for another design
//! to finish` once on its stderr, which cargo shows with `-vv`) and then runs.
//! The price is that designs of one user never run in parallel; each takes a
//! fraction of a second (0.14 s for order 6, 0.8 s for order 30, debug build).
//!
//! Other consequences for a build script:
//! - Symbolica prints its licence box on stdout at first use; cargo ignores
//!   build-script stdout lines that do not start with `cargo:`.
//! - The designer is a build-dependency, so it and Symbolica are compiled for
//!   the host, once per target directory: minutes, not seconds. In your root
//!   `Cargo.toml`, `[profile.dev.package.symbolica] opt-level = 3` and
//!   `debug = false` (as this workspace has) keep the design fast and the
//!   build small, and `[profile.dev.build-override]
//!   debug = true` (as this workspace has) compiles build-dependencies with
//!   the same profile as this workspace, so a target directory shared with it
//!   reuses its compiled Symbolica.
//! - The generated code itself depends on nothing: not on Symbolica, not on
//!   `designer`, not on `std`.

// The example is a build script, whose `fn main` is the point.
#![allow(clippy::needless_doctest_main)]

use std::path::{Path, PathBuf};

use super::{Action, Config, Drift, Emission, Lang};
use crate::codegen;
use crate::error::Error;
use crate::pipeline::Controller;
use crate::report::json::Report;

/// A certified controller and the files it was written to, from
/// [`Config::emit_to`] or [`Config::emit_c_to`].
#[derive(Clone, Debug)]
pub struct Certified {
    /// The files written: the code, then the JSON report if one was asked for.
    pub files: Vec<PathBuf>,
    /// The certificate: every condition with its verdict (all `holds`), the
    /// derived formulas and the operation counts, as the JSON report has them.
    pub certificate: Report,
}

/// The workspace's `generated/c`, where `designer --lang c` writes by default.
pub fn default_c_dir() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).join("generated").join("c")
}

/// The typed certificate of `controller`, or [`Error::NotCertified`].
fn certified(controller: &Controller) -> Result<Report, Error> {
    if controller.holds() { Ok(Report::new(controller)) } else { Err(controller.not_certified()) }
}

impl Config {
    /// Designs, certifies and writes the Rust controller to the one file
    /// `path` (typically `$OUT_DIR/order6.rs` in a build script), as a single
    /// `pub mod <module> { … }` so that `include!` accepts it; the module is
    /// `orderN` for [`Config::new`] and the spec's `name` for
    /// [`Config::from_spec`], whatever the file is called. Writes nothing
    /// but the JSON report (if asked for) when a condition does not hold, and
    /// returns [`Error::NotCertified`] then.
    pub fn emit_to(&self, path: impl AsRef<Path>) -> Result<Certified, Error> {
        let path = path.as_ref();
        let loaded = self.validate(Action::EmitTo(path))?;
        let controller = self.design_loaded(loaded)?;
        let mut batch = self.report_batch(&controller);
        let code = match controller.files(Lang::Rust) {
            Ok(files) => files.into_iter().next().map(|f| f.text).unwrap_or_default(),
            Err(e) => {
                // Not certified: the report (if asked for) is written, the code is not.
                batch.commit()?;
                return Err(e);
            }
        };
        let module = codegen::module::wrap(&code, &controller.name)?;
        let report: Vec<PathBuf> = batch.paths().map(Path::to_path_buf).collect();
        batch.add("emit_to", path, module);
        batch.commit()?;
        let mut files = vec![path.to_path_buf()];
        files.extend(report);
        Ok(Certified { files, certificate: Report::new(&controller) })
    }

    /// Designs, certifies and — only if every condition holds — writes the C
    /// files of [`Controller::files`] into the output directory (set it with
    /// [`Config::out_dir`]; `designer --lang c` defaults to `generated/c`).
    /// The JSON report is written either way. The files of the run are
    /// written all or none (see [`designer_common::output`]).
    pub fn emit_c(&self) -> Result<Emission, Error> {
        self.write(Lang::C)
    }

    /// [`Config::emit_c`] into `dir`, for build scripts: a certificate that does
    /// not hold is [`Error::NotCertified`].
    pub fn emit_c_to(&self, dir: impl Into<PathBuf>) -> Result<Certified, Error> {
        let emission = self.clone().out_dir(dir).emit_c()?;
        let certificate = certified(&emission.controller)?;
        let (mut files, report): (Vec<PathBuf>, Vec<PathBuf>) =
            emission.written.into_iter().partition(|p| Some(p.as_path()) != self.report_path());
        files.extend(report);
        Ok(Certified { files, certificate })
    }

    /// Designs and certifies, then compares the C files with those in the
    /// output directory. Writes no code.
    pub fn check_c(&self) -> Result<Drift, Error> {
        self.compare(Lang::C)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certificate::{Check, Verdict};

    fn controller(verdict: Verdict) -> Controller {
        let check = |id, verdict| Check {
            id,
            condition: "a condition".into(),
            source: "a source",
            verdict,
            detail: "what was found".into(),
            residual: (verdict == Verdict::Fails).then(|| "x1·x2".into()),
        };
        Controller {
            name: "order5".into(),
            title: "the chained-form system of order 5".into(),
            order: 5,
            source: "Proposition 4".into(),
            checks: vec![check("plant.rank", Verdict::Holds), check("C1.matching", verdict), check("C2.epd", verdict)],
            formulas: Default::default(),
            errata: vec![],
            parameters: vec![],
            summary: Default::default(),
            code: None,
            costs: vec![],
            program: None,
            robot: None,
            invariant_sets: None,
        }
    }

    #[test]
    fn a_certificate_that_does_not_hold_is_a_one_line_error() {
        let Err(e) = certified(&controller(Verdict::Fails)) else { panic!("not certified") };
        let text = e.to_string();
        assert_eq!(text.lines().count(), 1, "{text}");
        assert!(text.contains("order5:") && text.contains("C1.matching FAILS: what was found (and 1 more)"), "{text}");
        let Error::NotCertified { name, failures } = e else { panic!("NotCertified") };
        assert_eq!(name, "order5");
        assert_eq!(failures.iter().map(|c| c.id.as_str()).collect::<Vec<_>>(), ["C1.matching", "C2.epd"]);
        assert_eq!(failures[0].verdict, "FAILS");
    }

    #[test]
    fn a_certificate_that_holds_is_returned() {
        let report = certified(&controller(Verdict::Holds)).expect("certified");
        assert!(report.holds);
        assert_eq!(report.conditions.len(), 3);
    }
}
