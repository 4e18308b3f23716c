//! The `designer` binary: exit codes, one-line errors, nothing half-written;
//! `--lang c` ([`cli_lang`]) and spec files through the binary ([`specs`]).
//!
//! Each test starts `designer` processes. Symbolica (restricted mode) allows one
//! Symbolica thread per user at a time, so this binary does no symbolic work
//! in-process and runs its processes one at a time: every test of every module
//! here starts them through [`designer`] or [`designer_with_umask`], which hold
//! [`SERIAL`] (a second designer would wait for the engine's lock and say so on
//! stderr, which the one-line assertions would see). The in-process tests are
//! in `designer/tests/all`.

mod cli_lang;
mod specs;

use std::path::Path;
use std::process::{Command, Output};
use std::sync::Mutex;

/// Held while a `designer` process runs: one at a time in this binary.
static SERIAL: Mutex<()> = Mutex::new(());

/// Runs `designer ARGS` (holding [`SERIAL`]) and waits for it.
fn designer(args: &[&str]) -> Output {
    let _one_at_a_time = SERIAL.lock().unwrap_or_else(|p| p.into_inner());
    Command::new(env!("CARGO_BIN_EXE_designer")).args(args).output().expect("run designer")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

#[test]
fn bad_orders_get_one_line_and_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    for (order, needle) in [
        ("2", "outside 3..=400"),
        ("0", "outside 3..=400"),
        ("1", "outside 3..=400"),
        ("401", "outside 3..=400"),
        ("100000", "outside 3..=400"),
        ("-3", "outside 3..=400"),
        ("six", "not an integer"),
        ("6.5", "not an integer"),
        ("", "not an integer"),
    ] {
        let o = designer(&["--order", order, "--out-dir", out]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "--order {order:?}: {err}");
        assert_eq!(err.lines().count(), 1, "--order {order:?}: one line, got {err:?}");
        assert!(err.starts_with("error: ") && err.contains("--order") && err.contains(needle), "{err}");
        assert!(!err.contains("panicked") && !err.contains("backtrace"), "{err}");
    }
    assert!(files(dir.path()).is_empty(), "nothing was written");
}

#[test]
fn missing_order_and_unknown_flags_are_one_line_errors() {
    for args in [&[][..], &["--bogus"][..], &["--order"][..]] {
        let o = designer(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err:?}");
    }
}

#[test]
fn unusable_output_paths_are_rejected_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "").unwrap();
    let missing = dir.path().join("missing");
    for (args, needle) in [
        (vec!["--out-dir", missing.to_str().unwrap()], "does not exist"),
        (vec!["--out-dir", file.to_str().unwrap()], "not a directory"),
        (vec!["--out-dir", "/proc"], "not writable"),
        (vec!["--out-dir", dir.path().to_str().unwrap(), "--report", dir.path().to_str().unwrap()], "is a directory"),
        (
            vec!["--out-dir", dir.path().to_str().unwrap(), "--report", missing.join("r.json").to_str().unwrap()],
            "--report",
        ),
    ] {
        let mut full = vec!["--order", "4"];
        full.extend(args.iter().copied());
        let o = designer(&full);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{full:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err:?}");
        assert!(err.contains(needle), "{full:?}: {err}");
        assert!(!stdout(&o).contains("Symbolica"), "no symbolic work was started: {full:?}");
    }
    assert_eq!(files(dir.path()), vec!["a-file".to_string()], "nothing else was written");
}

#[test]
fn order_6_designs_reports_and_writes_code_and_library() {
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("certificate.json");
    let o =
        designer(&["--order", "6", "--out-dir", dir.path().to_str().unwrap(), "--report", report.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("Result: all 23 conditions hold."), "{text}");
    assert!(text.contains("u2    = x3·("), "{text}");
    assert!(text.contains("has the wrong sign"), "the printed Q slip is shown: {text}");
    assert_eq!(files(dir.path()), vec!["certificate.json", "lib.rs", "order6.rs"]);
    let lib = std::fs::read_to_string(dir.path().join("lib.rs")).unwrap();
    assert!(lib.contains("pub mod order6;"));
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&report).unwrap()).unwrap();
    assert_eq!(json["holds"], true);
    assert_eq!(json["order"], 6);
}

#[test]
fn library_lists_every_order_present() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    for n in ["9", "4"] {
        assert_eq!(designer(&["--order", n, "--out-dir", out]).status.code(), Some(0));
    }
    let lib = std::fs::read_to_string(dir.path().join("lib.rs")).unwrap();
    let four = lib.find("pub mod order4;").expect("order4 declared");
    let nine = lib.find("pub mod order9;").expect("order9 declared");
    assert!(four < nine, "ascending order");
    assert!(lib.contains("pub const ORDERS: &[usize] = &[4, 9];"), "{lib}");
}

#[test]
fn foreign_lib_rs_is_left_alone() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("lib.rs"), "// mine\n").unwrap();
    let o = designer(&["--order", "3", "--out-dir", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(std::fs::read_to_string(dir.path().join("lib.rs")).unwrap(), "// mine\n");
    assert!(stdout(&o).contains("declare `pub mod order3;` yourself"));
}

#[test]
fn check_mode_writes_nothing_and_exits_1_on_a_difference() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    // Nothing on disk yet: a difference, and nothing is written.
    let o = designer(&["--order", "5", "--out-dir", out, "--check"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stdout(&o).contains("missing on disk"));
    assert!(files(dir.path()).is_empty());
    // After writing, the check passes.
    assert_eq!(designer(&["--order", "5", "--out-dir", out]).status.code(), Some(0));
    let o = designer(&["--order", "5", "--out-dir", out, "--check"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // A hand edit is found, and the file is not touched.
    let path = dir.path().join("order5.rs");
    let edited = std::fs::read_to_string(&path).unwrap().replacen(
        "pub const ORDER: usize = 5;",
        "pub const ORDER: usize = 5; // edited",
        1,
    );
    std::fs::write(&path, &edited).unwrap();
    let o = designer(&["--order", "5", "--out-dir", out, "--check"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("order5.rs differs"), "{}", stdout(&o));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), edited);
}

#[test]
fn checked_in_files_pass_the_check() {
    let o = designer(&["--order", "8", "--check"]);
    assert_eq!(o.status.code(), Some(0), "{}{}", stdout(&o), stderr(&o));
}

#[test]
fn order_30_succeeds() {
    let dir = tempfile::tempdir().unwrap();
    let o = designer(&["--order", "30", "--out-dir", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let code = std::fs::read_to_string(dir.path().join("order30.rs")).unwrap();
    assert!(code.contains("pub const ORDER: usize = 30;"));
}

#[test]
fn outputs_are_byte_identical_across_runs() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    for d in [&a, &b] {
        let r = d.path().join("r.json");
        let o = designer(&["--order", "7", "--out-dir", d.path().to_str().unwrap(), "--report", r.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(0));
    }
    for f in ["order7.rs", "lib.rs", "r.json"] {
        assert_eq!(std::fs::read(a.path().join(f)).unwrap(), std::fs::read(b.path().join(f)).unwrap(), "{f}");
    }
}

#[test]
fn spec_files_exit_0_when_certified_1_when_wrong_and_2_when_malformed() {
    let specs = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o = designer(&["--spec", specs.join("brockett.toml").to_str().unwrap(), "--out-dir", out]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("EPD IDA-PBC design for the Brockett integrator"));
    assert!(dir.path().join("brockett.rs").exists());
    let lib = std::fs::read_to_string(dir.path().join("lib.rs")).unwrap();
    assert!(lib.contains("pub mod brockett;") && !lib.contains("$callback ! (3, brockett)"), "{lib}");

    let o = designer(&["--spec", specs.join("brockett-wrong.toml").to_str().unwrap(), "--out-dir", out]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("error: C1.matching FAILS"), "{}", stderr(&o));
    assert!(!dir.path().join("brockett_wrong.rs").exists(), "no code for a failing certificate");

    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "name = \"x1\"\nstate = [\"a\"]\n").unwrap();
    let o = designer(&["--spec", bad.to_str().unwrap(), "--out-dir", out]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("bad.toml:") && err.contains("missing field"), "{err}");

    let o = designer(&["--order", "3", "--spec", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cannot be used with"));

    // Each expression within its limits (7381 terms), but V = ½Hs² alone is
    // bounded by 7382² terms: refused before the law and the certificate, one line naming the
    // largest bound and the budget.
    let text = std::fs::read_to_string(specs.join("brockett.toml")).unwrap();
    let text = text.split("[claims]").next().unwrap();
    let big = dir.path().join("big.toml");
    std::fs::write(&big, text.replace("H_ell = \"(z1^2 + z2^2)/2\"", "H_ell = \"(z1 + z2 + 1)^120\"")).unwrap();
    let empty = tempfile::tempdir().unwrap();
    let o = designer(&["--spec", big.to_str().unwrap(), "--out-dir", empty.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(files(empty.path()).is_empty(), "nothing written: {:?}", files(empty.path()));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("terms before expansion, above the budget of 10000000"), "{err}");
    // a smaller budget refuses the shipped design, naming the flag
    let o =
        designer(&["--spec", specs.join("brockett.toml").to_str().unwrap(), "--out-dir", out, "--max-expansion", "3"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("(raise it with --max-expansion"), "{}", stderr(&o));
}

#[test]
fn the_order_of_flags_does_not_change_any_output() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let (ra, rb) = (a.path().join("r.json"), b.path().join("r.json"));
    let first = designer(&["--order", "5", "--out-dir", a.path().to_str().unwrap(), "--report", ra.to_str().unwrap()]);
    let second = designer(&["--report", rb.to_str().unwrap(), "--out-dir", b.path().to_str().unwrap(), "--order", "5"]);
    assert_eq!((first.status.code(), second.status.code()), (Some(0), Some(0)));
    for f in ["order5.rs", "lib.rs", "r.json"] {
        assert_eq!(std::fs::read(a.path().join(f)).unwrap(), std::fs::read(b.path().join(f)).unwrap(), "{f}");
    }
    // The human report differs only in the paths it names.
    let strip = |o: &Output, d: &Path| stdout(o).replace(d.to_str().unwrap(), "DIR");
    assert_eq!(strip(&first, a.path()), strip(&second, b.path()));
}

/// `designer ARGS` under `umask MASK` (set in a shell that then execs it).
fn designer_with_umask(mask: &str, args: &[&str]) -> Output {
    let _one_at_a_time = SERIAL.lock().unwrap_or_else(|p| p.into_inner());
    Command::new("sh")
        .arg("-c")
        .arg(format!("umask {mask}; exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_designer"))
        .args(args)
        .output()
        .expect("run designer under sh")
}

fn mode(path: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(path).unwrap().permissions().mode() & 0o7777
}

fn mkfifo(path: &Path) {
    let made = Command::new("mkfifo").arg(path).status().expect("mkfifo");
    assert!(made.success(), "mkfifo {}", path.display());
}

/// `--report` onto a FIFO is refused before any work, and the FIFO is still
/// a FIFO (not replaced by a regular file).
#[test]
fn report_onto_a_fifo_is_refused_and_the_fifo_stays() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("r.json");
    mkfifo(&fifo);
    let o = designer(&["--order", "4", "--out-dir", dir.path().to_str().unwrap(), "--report", fifo.to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err:?}");
    assert!(err.contains("--report") && err.contains("is not a regular file (a FIFO)"), "{err}");
    assert!(!stdout(&o).contains("Symbolica"), "refused before the design");
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "still a FIFO");
    assert_eq!(files(dir.path()), ["r.json"], "nothing written");
}

/// `--report` naming the controller, `lib.rs` or the spec
/// file — however the directory is spelled — is refused, and nothing is
/// written or overwritten.
#[test]
fn report_naming_another_file_of_the_run_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    let out = dir.path().to_str().unwrap();
    let spec = dir.path().join("brockett.toml");
    std::fs::copy(Path::new(env!("CARGO_MANIFEST_DIR")).join("specs").join("brockett.toml"), &spec).unwrap();
    let spec_text = std::fs::read_to_string(&spec).unwrap();
    let at =
        |parts: &[&str]| parts.iter().fold(dir.path().to_path_buf(), |p, s| p.join(s)).to_str().unwrap().to_string();
    for (what, report, needle) in [
        (vec!["--order", "4"], at(&["order4.rs"]), "is the same file as the controller"),
        (vec!["--order", "4"], at(&[".", "lib.rs"]), "is the same file as lib.rs"),
        (vec!["--order", "4"], at(&["sub", "..", "order4.rs"]), "is the same file as the controller"),
        (vec!["--order", "4", "--check"], at(&["order4.rs"]), "is the same file as the controller"),
        (vec!["--order", "4", "--lang", "c"], at(&["epd_order4f.h"]), "is the same file as the C file"),
        (vec!["--spec", spec.to_str().unwrap()], at(&["brockett.toml"]), "is the same file as the spec file"),
        (
            vec!["--spec", spec.to_str().unwrap()],
            at(&["sub", "..", "brockett.rs"]),
            "is the same file as the controller",
        ),
    ] {
        let mut args = what.clone();
        args.extend(["--out-dir", out, "--report", &report]);
        let o = designer(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err:?}");
        assert!(err.starts_with("error: --report ") && err.contains(needle), "{args:?}: {err}");
        assert_eq!(files(dir.path()), ["brockett.toml", "sub"], "{args:?}: nothing written");
    }
    assert_eq!(std::fs::read_to_string(&spec).unwrap(), spec_text, "the spec is untouched");
}

/// Files are created with the permissions of an ordinary
/// write — a new file 0666 less the umask, an existing file keeps its mode —
/// not 0600.
#[test]
fn new_files_follow_the_umask_and_existing_files_keep_their_mode() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("r.json");
    std::fs::write(&report, "{}").unwrap();
    std::fs::set_permissions(&report, std::fs::Permissions::from_mode(0o604)).unwrap();
    let out = dir.path().to_str().unwrap();
    let o = designer_with_umask("027", &["--order", "4", "--out-dir", out, "--report", report.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(mode(&dir.path().join("order4.rs")), 0o666 & !0o027, "a new file: 0666 & !umask");
    assert_eq!(mode(&dir.path().join("lib.rs")), 0o640);
    assert_eq!(mode(&report), 0o604, "an existing file keeps its mode");
    assert!(std::fs::read_to_string(&report).unwrap().contains("\"holds\": true"), "and gets the new contents");
    assert_eq!(files(dir.path()), ["lib.rs", "order4.rs", "r.json"], "no temporary left");
    let o = designer_with_umask("002", &["--order", "5", "--out-dir", out]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(mode(&dir.path().join("order5.rs")), 0o664);
    assert_eq!(mode(&dir.path().join("lib.rs")), 0o640, "lib.rs existed: its mode is kept");
}

/// `designer simulate|sweep|experiments` are designer-sim's subcommands: the
/// same flags write byte-identical files through `designer` (a process) and
/// through designer-sim's command line (`designer_sim::cli::main_with`, what
/// the `designer-sim` binary runs), refuse bad input with the same line, and
/// `experiments` is there.
#[test]
fn the_numeric_subcommands_are_designer_sims() {
    let simulate = |out: &str| -> Vec<String> {
        ["simulate", "--order", "3", "--gamma", "5", "--beta", "0.5", "--x0", "3,2,2", "--t-end", "1", "--out", out]
            .map(String::from)
            .to_vec()
    };
    let sweep = |out: &str| -> Vec<String> {
        let grid = ["--grid", "gamma", "--grid-from", "0.5", "--grid-to", "5", "--grid-steps", "2", "--steps", "2"];
        let mut v: Vec<String> =
            ["sweep", "--order", "4", "--gamma", "0.5", "--beta", "0.5", "--x0", "0.5,1,0.1,0.5", "--vary", "x4"]
                .map(String::from)
                .to_vec();
        v.extend(["--from", "0.5", "--to", "2", "--t-end", "20", "--out", out].map(String::from));
        v.extend(grid.map(String::from));
        v
    };
    for args in [simulate, sweep] {
        let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let through_designer = args(a.path().to_str().unwrap());
        let o = designer(&through_designer.iter().map(String::as_str).collect::<Vec<_>>());
        assert_eq!(o.status.code(), Some(0), "{through_designer:?}: {}", stderr(&o));
        assert!(!stdout(&o).contains("Symbolica"), "no licence box: the numeric path never starts Symbolica");
        let through_sim = args(b.path().to_str().unwrap());
        let code = designer_sim::cli::main_with(
            std::iter::once("designer-sim".into()).chain(through_sim.iter().map(Into::into)),
        );
        assert_eq!(code, std::process::ExitCode::SUCCESS, "{through_sim:?}");
        let names = files(a.path());
        assert_eq!(names.len(), 3, "{names:?}");
        assert_eq!(names, files(b.path()));
        for name in &names {
            let (x, y) = (std::fs::read(a.path().join(name)).unwrap(), std::fs::read(b.path().join(name)).unwrap());
            assert!(x == y, "{name} differs between designer and designer-sim");
        }
    }
    let o = designer(&[
        "sweep",
        "--order",
        "4",
        "--x0",
        "0.5,1,0.1,0.5",
        "--vary",
        "x4",
        "--from",
        "0.5",
        "--to",
        "2",
        "--scan",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o), "error: --scan must be in 2..=100000, got 1\n");
    let o = designer(&["experiments", "--help"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("Usage: designer experiments --out <DIR>"), "{}", stdout(&o));
}

/// `designer synthesize`: exit 0 and the complete spec (which `designer
/// --spec` then certifies) when the chosen member certifies; exit 1 and no
/// spec when the family has no admissible member (the family JSON is
/// written); exit 2, one line and nothing written for bad input.
#[test]
fn synthesize_writes_a_spec_only_when_it_certifies() {
    let dir = tempfile::tempdir().unwrap();
    let synth = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs").join("synth").join("chained-4.toml");
    let synth = synth.to_str().unwrap();
    let out = dir.path().join("c4.toml");
    let family = dir.path().join("c4.json");
    let o = designer(&[
        "synthesize",
        "--spec",
        synth,
        "--out",
        out.to_str().unwrap(),
        "--family",
        family.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("a family of dimension 11"), "{}", stdout(&o));
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&family).unwrap()).unwrap();
    assert_eq!(json["dimension"], 11);
    assert_eq!(json["basis"].as_array().map(Vec::len), Some(11));
    assert_eq!(json["outcome"]["chosen"]["certified"], true);
    let code = dir.path().join("code");
    std::fs::create_dir(&code).unwrap();
    let certified = designer(&["--spec", out.to_str().unwrap(), "--out-dir", code.to_str().unwrap()]);
    assert_eq!(certified.status.code(), Some(0), "designer --spec OUT certifies: {}", stderr(&certified));

    // Degree 1: no admissible member, exit 1, the family but no spec.
    let (out1, family1) = (dir.path().join("d1.toml"), dir.path().join("d1.json"));
    let o = designer(&[
        "synthesize",
        "--spec",
        synth,
        "--out",
        out1.to_str().unwrap(),
        "--degree",
        "1",
        "--family",
        family1.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("no admissible J, R at degree 1") && stderr(&o).contains("--degree 2"),
        "{}",
        stderr(&o)
    );
    assert!(!out1.exists() && family1.exists());

    // Bad input: exit 2, one line, nothing written.
    let given = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs").join("chained-4.toml");
    for (args, needle) in [
        (vec!["--spec", given.to_str().unwrap()], "J_ell"),
        (vec!["--spec", synth, "--degree", "0"], "--degree 0"),
        (vec!["--spec", synth, "--degree", "7"], "--degree 7"),
        (vec!["--spec", "/nonexistent/spec.toml"], "cannot read"),
        // counted before it is built: order 4 at degree 6 has 770 unknowns
        (
            vec!["--spec", synth, "--degree", "6", "--max-unknowns", "700"],
            "--degree 6 gives an ansatz of 770 unknowns for 4 states, above the budget of 700 (raise it with --max-unknowns",
        ),
    ] {
        let bad = dir.path().join("bad.toml");
        let mut all = vec!["synthesize", "--out", bad.to_str().unwrap()];
        all.extend(args);
        let o = designer(&all);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {}", stderr(&o));
        assert_eq!(stderr(&o).lines().count(), 1, "{}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{needle}: {}", stderr(&o));
        assert!(!bad.exists(), "nothing written");
    }
    // --compare: a CSV row per distinct certified member, the figure; bad settings are exit 2.
    let cmp = dir.path().join("cmp");
    std::fs::create_dir(&cmp).unwrap();
    let o = designer(&[
        "synthesize",
        "--spec",
        synth,
        "--out",
        out.to_str().unwrap(),
        "--compare",
        "3",
        "--compare-out",
        cmp.to_str().unwrap(),
        "--samples",
        "4",
        "--t-end",
        "20",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let csv = std::fs::read_to_string(cmp.join("compare.csv")).unwrap();
    assert_eq!(csv.lines().next(), Some("member,runs,reached,fraction,median_time,peak_u"));
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(csv.lines().nth(1).unwrap().starts_with("chosen,4,"), "{csv}");
    let reached: usize = csv.lines().nth(1).unwrap().split(',').nth(2).unwrap().parse().unwrap();
    assert!(reached > 0, "the chosen member reaches the band from some initial state: {csv}");
    assert!(cmp.join("compare.svg").exists() && cmp.join("compare.png").exists());
    for (flag, value, needle) in
        [("--x0-box", "1,0", "--x0-box"), ("--compare", "0", "--compare 0"), ("--gamma", "-1", "--gamma")]
    {
        let bad = dir.path().join("bad.toml");
        let mut args =
            vec!["synthesize", "--spec", synth, "--out", bad.to_str().unwrap(), "--compare-out", cmp.to_str().unwrap()];
        if flag != "--compare" {
            args.extend(["--compare", "2"]);
        }
        args.extend([flag, value]);
        let o = designer(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{needle}: {}", stderr(&o));
        assert!(!bad.exists());
    }
    // --out onto the input spec is refused before any work.
    let o = designer(&["synthesize", "--spec", synth, "--out", synth]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("same file"), "{}", stderr(&o));
}

/// `designer robot`: the transformation certificate of each model (exit 0),
/// with `emit.faithful` and `emit.arguments` in its `--report`, and its
/// controller in the robot's coordinates, written to `--out-dir` (Rust:
/// `<model>.rs` and `lib.rs`; C: its four files and the chained law's four)
/// and compared by `--check`; bad input is one line and exit 2, nothing
/// written.
#[test]
fn robot_certifies_and_writes_the_controller_in_its_coordinates() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    for kind in designer::RobotKind::ALL {
        let (model, order, module) = (kind.name(), format!("order {}", kind.order()), kind.module());
        let report = dir.path().join(format!("{module}.json"));
        let o = designer(&["robot", "--model", model, "--out-dir", out, "--report", report.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(0), "{model}: {}", stderr(&o));
        let text = stdout(&o);
        assert!(text.contains(&order) && text.contains("robot.chained") && text.contains("robot.inputs"), "{text}");
        assert!(!text.contains("FAILS") && !text.contains("NOT PROVEN"), "{text}");
        // The JSON certificate: the transformation and the emitted code, proven.
        let json = designer::report::json::Report::from_json(&std::fs::read_to_string(&report).unwrap()).unwrap();
        assert!(json.holds && json.name == module, "{model}: {json:?}");
        for id in ["robot.chained", "robot.pose", "chained.law", "emit.faithful", "emit.arguments"] {
            let condition = json.condition(id).unwrap_or_else(|| panic!("{model}: {id} in the report"));
            assert_eq!(condition.verdict, designer::Verdict::Holds, "{model}: {id}");
        }
        let written = std::fs::read_to_string(dir.path().join(format!("{module}.rs"))).unwrap();
        let checked_in = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../generated/src/{module}.rs")),
        )
        .unwrap();
        assert!(written == checked_in, "{module}.rs differs from generated/src");
        let o = designer(&["robot", "--model", model, "--out-dir", out, "--lang", "c"]);
        assert_eq!(o.status.code(), Some(0), "{model}: {}", stderr(&o));
        let n = kind.order();
        for f in [
            format!("epd_{module}.h"),
            format!("epd_{module}.c"),
            format!("epd_{module}f.h"),
            format!("epd_{module}f.c"),
            format!("epd_order{n}.c"),
            format!("epd_order{n}f.h"),
        ] {
            assert!(dir.path().join(&f).is_file(), "{f}");
        }
        let o = designer(&["robot", "--model", model, "--out-dir", out, "--check"]);
        assert_eq!(o.status.code(), Some(0), "{model} --check: {}", stdout(&o));
    }
    let lib = std::fs::read_to_string(dir.path().join("lib.rs")).unwrap();
    assert!(designer::RobotKind::ALL.iter().all(|k| lib.contains(&format!("pub mod {};", k.module()))), "{lib}");
    // A modified file is found by --check (exit 1, named).
    std::fs::write(dir.path().join("car.rs"), "// edited\n").unwrap();
    let o = designer(&["robot", "--model", "car", "--out-dir", out, "--check"]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    assert!(stdout(&o).contains("car.rs"), "{}", stdout(&o));
    // Bad input: one line, exit 2, nothing written.
    let empty = tempfile::tempdir().unwrap();
    let missing = empty.path().join("absent");
    for args in [
        vec!["robot", "--model", "truck", "--out-dir", empty.path().to_str().unwrap()],
        vec!["robot", "--model", "car", "--out-dir", missing.to_str().unwrap()],
        vec!["robot", "--model", "car", "--lang", "fortran", "--out-dir", empty.path().to_str().unwrap()],
    ] {
        let o = designer(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert_eq!(stderr(&o).lines().count(), 1, "{args:?}: {}", stderr(&o));
        assert_eq!(std::fs::read_dir(empty.path()).unwrap().count(), 0, "{args:?} wrote something");
    }
}
