//! `designer --lang c`: the C files, the default directory, `--check`, and a
//! bad `--lang` as a one-line error with exit code 2. Processes run one at a
//! time (Symbolica's restricted mode; see cli.rs).

use std::process::{Command, Output};
use std::sync::Mutex;

static SERIAL: Mutex<()> = Mutex::new(());

fn designer(args: &[&str]) -> Output {
    let _one_at_a_time = SERIAL.lock().unwrap_or_else(|p| p.into_inner());
    Command::new(env!("CARGO_BIN_EXE_designer")).args(args).output().expect("run designer")
}

fn files(dir: &std::path::Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

#[test]
fn a_bad_lang_is_one_line_and_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    for lang in ["py", "", "C++"] {
        let o = designer(&["--order", "4", "--lang", lang, "--out-dir", dir.path().to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--lang {lang:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err:?}");
        assert!(err.starts_with("error: ") && err.contains("--lang"), "{err}");
    }
    assert!(files(dir.path()).is_empty());
}

#[test]
fn lang_c_writes_the_header_source_pairs_and_the_report() {
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("r.json");
    let o = designer(&[
        "--order",
        "4",
        "--lang",
        "c",
        "--out-dir",
        dir.path().to_str().unwrap(),
        "--report",
        report.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(files(dir.path()), ["epd_order4.c", "epd_order4.h", "epd_order4f.c", "epd_order4f.h", "r.json"]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("Result: all 20 conditions hold.") && stdout.contains("epd_order4f.c"), "{stdout}");
    let source = std::fs::read_to_string(dir.path().join("epd_order4.c")).unwrap();
    assert!(source.contains("void epd_order4_control(const double x[4], double gamma, double beta, double u[2])\n{"));
}

#[test]
fn lang_c_check_defaults_to_generated_c_and_finds_an_edit() {
    let o = designer(&["--order", "5", "--lang", "c", "--check"]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{stdout}{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("generated/c"), "{stdout}");

    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    assert_eq!(designer(&["--order", "3", "--lang", "c", "--out-dir", out]).status.code(), Some(0));
    let path = dir.path().join("epd_order3f.c");
    let edited = std::fs::read_to_string(&path).unwrap().replacen("0.5f", "0.25f", 1);
    std::fs::write(&path, &edited).unwrap();
    let o = designer(&["--order", "3", "--lang", "c", "--out-dir", out, "--check"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stdout).contains("epd_order3f.c differs"));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), edited, "--check writes nothing");
}
