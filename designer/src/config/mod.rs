//! [`Config`]: the one public entry to design, certify and emit a controller.
//!
//! ```no_run
//! // Design order 6, certify it, and write `order6.rs` (and `lib.rs`) into a directory.
//! let emission = designer::Config::new(6).out_dir("generated/src").emit()?;
//! assert!(emission.controller.holds());
//! # Ok::<(), designer::Error>(())
//! ```
//!
//! A robot in its own coordinates is one more [`Source`]:
//!
//! ```no_run
//! // The car's controller: `car.rs` with the chained law of order 4 embedded;
//! // in C its four files and the four of `epd_order4` they include.
//! let drift = designer::Config::robot(designer::RobotKind::Car).out_dir("generated/c").check_c()?;
//! assert!(drift.differences.is_empty());
//! # Ok::<(), designer::Error>(())
//! ```
//!
//! The examples are `no_run`: Symbolica without a licence key allows one
//! Symbolica thread per user at a time, so doctests (which may run in parallel
//! processes) must not call it.

use std::path::{Path, PathBuf};

mod emit;
mod files;
mod lang;

pub use emit::{Certified, default_c_dir};
pub use files::{File, Files};
pub use lang::Lang;

use crate::budget::MAX_EXPANSION;
use crate::error::Error;
use crate::pipeline::{self, Controller};
use crate::report::json::Report;
use crate::robot::RobotKind;
use designer_common::output::{self, Difference};

/// The supported orders of the chained form (one constant for both crates).
pub use designer_common::ORDERS;

use files as config_files;

/// Checks the certificate `value` with the emitted `files` written into
/// `scratch` under their names (the file's paths, which name them relative to
/// the certificate, are replaced by those names; `relative` checks its own
/// paths).
fn check_staged(value: &serde_json::Value, files: &config_files::Files, scratch: &Path) -> Result<(), String> {
    let mut value = value.clone();
    for f in files.iter() {
        std::fs::write(scratch.join(&f.name), &f.text).map_err(|e| e.to_string())?;
    }
    if let Some(list) = value["files"].as_array_mut() {
        for (entry, f) in list.iter_mut().zip(files.iter()) {
            entry["path"] = serde_json::Value::String(f.name.clone());
        }
    }
    let certificate = designer_check::parse(&value.to_string()).map_err(|e| e.to_string())?;
    designer_check::check(&certificate, scratch).map(|_| ()).map_err(|e| e.to_string())
}

/// The file `name` in the directory `dir` as a path relative to the
/// directory `base`, with `/` separators: both directories canonical (they
/// exist: validated before the design), so no `..` or symbolic link of theirs
/// is read wrongly; `..` where they part. `None` when one cannot be resolved.
fn relative(base: &Path, dir: &Path, name: &str) -> Option<String> {
    let (base, dir) = (std::fs::canonicalize(base).ok()?, std::fs::canonicalize(dir).ok()?);
    let (b, t): (Vec<_>, Vec<_>) = (base.components().collect(), dir.components().collect());
    let common = b.iter().zip(&t).take_while(|(x, y)| x == y).count();
    let mut parts: Vec<String> = std::iter::repeat_n("..".to_string(), b.len() - common).collect();
    parts.extend(t[common..].iter().map(|c| c.as_os_str().to_string_lossy().into_owned()));
    parts.push(name.to_string());
    let joined = parts.join("/");
    // the path, resolved from `base`, names the file in `dir` (a check of this function)
    (std::fs::canonicalize(base.join(parts[..parts.len() - 1].join("/"))).ok()? == dir).then_some(joined)
}

/// What to design and where its outputs go.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    source: Source,
    out_dir: PathBuf,
    report: Option<PathBuf>,
    certificate: Option<PathBuf>,
    max_expansion: u64,
}

/// What is designed: the chained form of an order, the system of a spec
/// file, or a robot in its own coordinates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// The chained form of order `n` (Proposition 4; Proposition 2 for `n = 3`).
    Chained(usize),
    /// A spec file (see `designer/specs/`).
    Spec(PathBuf),
    /// A robot: the chained law of its order composed with its certified
    /// change of coordinates and input map (`designer robot`).
    Robot(RobotKind),
}

/// A [`Source`] checked and read, ready to design.
pub(crate) enum Loaded {
    /// An order in [`ORDERS`].
    Chained(usize),
    /// A parsed and checked spec file.
    Spec(Box<crate::spec::Spec>),
    /// A robot.
    Robot(RobotKind),
}

impl Loaded {
    /// The generated module's name: `orderN`, the spec's `name`, or the robot's module.
    fn name(&self) -> String {
        match self {
            Loaded::Chained(n) => format!("order{n}"),
            Loaded::Spec(spec) => spec.name().to_string(),
            Loaded::Robot(kind) => kind.module().to_string(),
        }
    }

    /// The C files of the module: its four, and for a robot also the four of
    /// the chained law its files include (written with them).
    fn c_files(&self) -> Vec<String> {
        let mut files = crate::codegen::c::file_names(&self.name());
        if let Loaded::Robot(kind) = self {
            files.extend(crate::codegen::c::file_names(&format!("order{}", kind.order())));
        }
        files
    }
}

/// What a run of the design does with code files: which it writes (or, for `--check`, reads), so that
/// [`Config::validate`] can check every output path before the design.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Action<'a> {
    /// [`Config::emit`] (Rust: `<module>.rs` and `lib.rs`) or
    /// [`Config::emit_c`] (C: the four C files) into the output directory.
    Emit(Lang),
    /// [`Config::emit_to`]: the one file given.
    EmitTo(&'a Path),
    /// [`Config::check`] (Rust) or [`Config::check_c`] (C): the files compared.
    Check(Lang),
}

/// The result of [`Config::emit`].
#[derive(Clone, Debug)]
pub struct Emission {
    /// The certified design.
    pub controller: Controller,
    /// The files written, in order.
    pub written: Vec<PathBuf>,
    /// Why `lib.rs` was left alone, if it was.
    pub library_skipped: Option<String>,
}

/// The result of [`Config::check`].
#[derive(Clone, Debug)]
pub struct Drift {
    /// The certified design.
    pub controller: Controller,
    /// Files whose content on disk differs from what would be written.
    pub differences: Vec<Difference>,
}

/// The workspace's `generated/src`, the default output directory.
pub fn default_out_dir() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).join("generated").join("src")
}

impl Config {
    /// `source` with the defaults: `generated/src`, no report, no certificate
    /// file, the default budget.
    fn of(source: Source) -> Config {
        Config { source, out_dir: default_out_dir(), report: None, certificate: None, max_expansion: MAX_EXPANSION }
    }

    /// Designs the chained form of order `order` (3 ≤ order ≤ 400), writing to
    /// the workspace's `generated/src` unless told otherwise.
    pub fn new(order: usize) -> Config {
        Config::of(Source::Chained(order))
    }

    /// Designs the system described by the spec file at `path`.
    pub fn from_spec(path: impl Into<PathBuf>) -> Config {
        Config::of(Source::Spec(path.into()))
    }

    /// Designs the controller of a robot in its own coordinates: the
    /// module [`RobotKind::module`] (`car.rs`; in C `epd_car.{h,c}`,
    /// `epd_carf.{h,c}`, written with the chained law's `epd_orderN` files
    /// they include).
    pub fn robot(kind: RobotKind) -> Config {
        Config::of(Source::Robot(kind))
    }

    /// The directory that receives the controller, `<module>.rs` (and
    /// `lib.rs`, when it is absent or was generated by this tool), or its C
    /// files.
    pub fn out_dir(mut self, dir: impl Into<PathBuf>) -> Config {
        self.out_dir = dir.into();
        self
    }

    /// Also write the certificate as JSON to `path`.
    pub fn report(mut self, path: impl Into<PathBuf>) -> Config {
        self.report = Some(path.into());
        self
    }

    /// Also write the certificate as a file for the separate checker
    /// `designer-check` (`docs/certificate-file.md`): the objects as exact
    /// term lists, each condition as a statement with its witness, the
    /// emitted program and the SHA-256 of each file the run writes (for a
    /// robot, its coordinates, input map and functions too). For a design
    /// that fails, no code and a file whose counterexamples prove each
    /// refuted condition false ([`crate::certificate::refutation`]).
    pub fn certificate(mut self, path: impl Into<PathBuf>) -> Config {
        self.certificate = Some(path.into());
        self
    }

    /// The budget of a spec design's largest product, in terms (default
    /// [`MAX_EXPANSION`]): a spec whose a-priori bound is above it is refused
    /// before the law and the certificate, with one line naming the bound and the budget.
    pub fn max_expansion(mut self, terms: u64) -> Config {
        self.max_expansion = terms;
        self
    }

    /// What is designed.
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The generated module's name: `orderN`, the spec's `name`, or the robot's module.
    pub fn module_name(&self) -> Result<String, Error> {
        match &self.source {
            Source::Chained(n) => Ok(format!("order{n}")),
            Source::Spec(path) => Ok(crate::spec::load(path)?.name().to_string()),
            Source::Robot(kind) => Ok(kind.module().to_string()),
        }
    }

    /// The directory outputs go to.
    pub fn output_dir(&self) -> &Path {
        &self.out_dir
    }

    /// The JSON report's path, if one was asked for.
    pub fn report_path(&self) -> Option<&Path> {
        self.report.as_deref()
    }

    /// The file the controller goes to.
    pub fn controller_path(&self) -> Result<PathBuf, Error> {
        Ok(self.out_dir.join(format!("{}.rs", self.module_name()?)))
    }

    /// The source checked and read: the order in range, the spec file parsed
    /// and checked. Cheap, and before any symbolic work.
    fn load(&self) -> Result<Loaded, Error> {
        match &self.source {
            Source::Chained(n) if !ORDERS.contains(n) => Err(Error::Order { order: *n }),
            Source::Chained(n) => Ok(Loaded::Chained(*n)),
            Source::Spec(path) => Ok(Loaded::Spec(Box::new(crate::spec::load(path)?))),
            Source::Robot(kind) => Ok(Loaded::Robot(*kind)),
        }
    }

    /// Everything that can be checked before the design: [`Config::load`],
    /// and every path the run writes (`run` says which code files): each is
    /// absent or a regular file in a writable directory, and no two of them
    /// — nor one of them and the spec file — are the same file. The source it
    /// read goes on to [`Config::design_loaded`], so a spec file is read once
    /// per run.
    pub(crate) fn validate(&self, run: Action) -> Result<Loaded, Error> {
        let loaded = self.load()?;
        let name = loaded.name();
        let in_dir = |file: String| self.out_dir.join(file);
        let rust = || {
            vec![
                ("--out-dir", "the controller", in_dir(format!("{name}.rs"))),
                ("--out-dir", "lib.rs", in_dir("lib.rs".into())),
            ]
        };
        let c = || loaded.c_files().into_iter().map(|f| ("--out-dir", "the C file", in_dir(f))).collect::<Vec<_>>();
        let (code, writes) = match run {
            Action::Emit(Lang::Rust) => (rust(), true),
            Action::Emit(Lang::C) => (c(), true),
            Action::EmitTo(path) => (vec![("emit_to", "the controller", path.to_path_buf())], true),
            Action::Check(Lang::Rust) => (rust(), false),
            Action::Check(Lang::C) => (c(), false),
        };
        if writes && !matches!(run, Action::EmitTo(_)) {
            output::writable_dir("--out-dir", &self.out_dir)?;
        }
        for (what, _, path) in &code {
            if writes {
                output::writable_file(what, path)?;
            } else {
                output::regular_or_absent(what, path)?;
            }
        }
        if let Some(certificate) = &self.certificate {
            if !writes {
                return Err(Error::Output {
                    what: "--certificate",
                    path: certificate.clone(),
                    reason: "--check writes nothing; write the certificate file without --check".into(),
                });
            }
            output::writable_file("--certificate", certificate)?;
        }
        if let Some(report) = &self.report {
            output::writable_file("--report", report)?;
        }
        let mut targets: Vec<(&'static str, &str, &Path)> = Vec::new();
        if let Source::Spec(spec) = &self.source {
            targets.push(("--spec", "the spec file", spec));
        }
        targets.extend(code.iter().map(|(what, role, path)| (*what, *role, path.as_path())));
        if let Some(report) = &self.report {
            targets.push(("--report", "the JSON report", report));
        }
        output::distinct(&targets)?;
        Ok(loaded)
    }

    /// Designs and certifies in memory; writes nothing.
    pub fn design(&self) -> Result<Controller, Error> {
        self.design_loaded(self.load()?)
    }

    /// Designs and certifies what [`Config::validate`] read.
    pub(crate) fn design_loaded(&self, loaded: Loaded) -> Result<Controller, Error> {
        match loaded {
            Loaded::Chained(n) => pipeline::chained(n),
            Loaded::Spec(spec) => pipeline::from_spec_within(*spec, self.max_expansion),
            Loaded::Robot(kind) => pipeline::robot(kind),
        }
    }

    /// A batch holding the JSON report, if one was asked for: every run
    /// writes it, with its code files (if any) in the same batch.
    pub(crate) fn report_batch(&self, controller: &Controller) -> output::Batch<'static> {
        let mut batch = output::Batch::new();
        if let Some(path) = &self.report {
            batch.add("--report", path, Report::new(controller).to_json());
        }
        batch
    }

    /// Designs, certifies and — only if every condition holds — writes the
    /// controller and refreshes `lib.rs`. The JSON report is written either way.
    /// The files of the run are written all or none (see [`designer_common::output`]).
    pub fn emit(&self) -> Result<Emission, Error> {
        self.write(Lang::Rust)
    }

    /// validate → design → the report and, when the certificate holds, the
    /// code of `lang` (with `lib.rs` for Rust) in one batch.
    fn write(&self, lang: Lang) -> Result<Emission, Error> {
        let loaded = self.validate(Action::Emit(lang))?;
        let controller = self.design_loaded(loaded)?;
        let mut batch = self.report_batch(&controller);
        let mut library_skipped = None;
        if controller.holds() {
            let files = match controller.files(lang) {
                Ok(files) => files,
                Err(e) => {
                    // The report is written either way.
                    batch.commit()?;
                    return Err(e);
                }
            };
            if let Some(path) = &self.certificate {
                let file = self.certificate_file(path, &controller, &files)?;
                batch.add("--certificate", path, file);
            }
            files.add_to(&mut batch, "--out-dir", &self.out_dir);
            if lang == Lang::Rust {
                match self.library(&controller.name)? {
                    Some(lib) => batch.add("--out-dir", self.out_dir.join("lib.rs"), lib),
                    None => library_skipped = Some("lib.rs exists and was not generated by designer".into()),
                }
            }
        } else if let Some(path) = &self.certificate {
            // no code: the file proves the failure (each refuted condition's counterexample)
            let file = self.certificate_file(path, &controller, &config_files::Files::new(lang, Vec::new()))?;
            batch.add("--certificate", path, file);
        }
        let written = batch.commit()?;
        Ok(Emission { controller, written, library_skipped })
    }

    /// The certificate file's bytes: the design rebuilt, its program, and
    /// each of `files` by its path relative to the certificate's directory.
    fn certificate_file(
        &self,
        path: &Path,
        controller: &Controller,
        files: &config_files::Files,
    ) -> Result<Vec<u8>, Error> {
        use sha2::Digest;
        let base = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let hashes: Vec<(String, String)> = files
            .iter()
            .map(|f| {
                let hex: String = sha2::Sha256::digest(f.text.as_bytes()).iter().map(|b| format!("{b:02x}")).collect();
                let rel = relative(base, &self.out_dir, &f.name).ok_or_else(|| Error::Output {
                    what: "--certificate",
                    path: path.to_path_buf(),
                    reason: format!("cannot name {} relative to the certificate's directory", f.name),
                })?;
                Ok((rel, hex))
            })
            .collect::<Result<_, Error>>()?;
        let program = controller.program.clone();
        let value = match &self.source {
            Source::Chained(n) => pipeline::certificate_file::of_chained(*n, program, hashes)?,
            Source::Spec(spec) => pipeline::certificate_file::of_spec(spec, program, hashes)?,
            Source::Robot(kind) => {
                let chained = controller.robot.as_ref().and_then(|r| r.chained_program.clone());
                pipeline::certificate_file::of_robot(*kind, program, chained, hashes)?
            }
        };
        let value = if controller.holds() { value } else { crate::certificate::refutation::refute(value) };
        self.check_certificate_file(&value, files)?;
        Ok(serde_json::to_vec_pretty(&value).expect("JSON values serialise"))
    }

    /// The separate checker run on the certificate file about to be written,
    /// with the emitted files staged beside it: a file it would reject is a
    /// bug of the writer, and nothing is written (exit 3).
    fn check_certificate_file(&self, value: &serde_json::Value, files: &config_files::Files) -> Result<(), Error> {
        let bug = Error::CertificateFile;
        // removed when dropped, whatever the check says
        let scratch = tempfile::tempdir().map_err(|e| bug(format!("no scratch directory to check it in: {e}")))?;
        check_staged(value, files, scratch.path()).map_err(bug)
    }

    /// validate → design → the report, then the code of `lang` (with `lib.rs`
    /// for Rust) compared with the output directory.
    fn compare(&self, lang: Lang) -> Result<Drift, Error> {
        let loaded = self.validate(Action::Check(lang))?;
        let dir = self.existing_out_dir()?;
        let controller = self.design_loaded(loaded)?;
        self.report_batch(&controller).commit()?;
        let mut differences = Vec::new();
        if controller.holds() {
            differences.extend(controller.files(lang)?.diff(dir));
            if lang == Lang::Rust
                && let Some(lib) = self.library(&controller.name)?
            {
                differences.extend(output::compare(&dir.join("lib.rs"), &lib));
            }
        }
        Ok(Drift { controller, differences })
    }

    /// The output directory, which `--check` compares against, so it must exist.
    pub(crate) fn existing_out_dir(&self) -> Result<&Path, Error> {
        if self.out_dir.is_dir() {
            Ok(&self.out_dir)
        } else {
            Err(Error::Output {
                what: "--out-dir",
                path: self.out_dir.clone(),
                reason: "is not an existing directory".into(),
            })
        }
    }

    /// The `lib.rs` for the modules on disk plus `module`, or `None` when the
    /// directory has a `lib.rs` of its own.
    fn library(&self, module: &str) -> Result<Option<String>, Error> {
        if !crate::generated_lib::library_is_ours(&self.out_dir) {
            return Ok(None);
        }
        let (orders, others) = crate::generated_lib::modules_present(&self.out_dir, module)?;
        Ok(Some(crate::codegen::template::library(&orders, &others)?))
    }

    /// Designs and certifies, then compares the controller (and `lib.rs`) with
    /// the files on disk. Writes no code (the JSON report, if asked for, is
    /// written).
    pub fn check(&self) -> Result<Drift, Error> {
        self.compare(Lang::Rust)
    }
}
