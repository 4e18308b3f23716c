//! The `designer-check` binary: exit codes and its one line of output.

use super::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(args: &[&Path]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_designer-check")).args(args).output().unwrap()
}

fn lines(bytes: &[u8]) -> Vec<String> {
    String::from_utf8(bytes.to_vec()).unwrap().lines().map(str::to_string).collect()
}

/// A copy of the fixtures with the certificate replaced by `text`.
fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(common::fixtures().join("epd_order3.rs"), dir.join("epd_order3.rs")).unwrap();
    std::fs::write(dir.join("cert.json"), text).unwrap();
    dir.join("cert.json")
}

#[test]
fn the_good_certificate_exits_0_with_one_line() {
    let out = run(&[&common::fixtures().join("order3.json")]);
    assert_eq!(out.status.code(), Some(0));
    // the fixture refutes one sign claim (a counterexample statement)
    assert_eq!(lines(&out.stdout), ["certificate holds: 17 statements, 1 of them refutations"]);
    assert!(out.stderr.is_empty());
}

#[test]
fn a_tampered_certificate_exits_1_naming_the_statement() {
    let mut v = common::order3();
    let i = v["statements"].as_array().unwrap().iter().position(|s| s["id"] == "psd.gram").unwrap();
    v["statements"][i]["ldl"][1]["vector"][1] = common::p("2");
    let out = run(&[&scratch("bin-tampered", &v.to_string())]);
    assert_eq!(out.status.code(), Some(1));
    let got = lines(&out.stdout);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(got[0].starts_with("statement psd.gram: "), "{got:?}");
}

#[test]
fn a_changed_bound_file_exits_1_naming_the_file() {
    let cert = scratch("bin-file", &common::order3_text());
    std::fs::write(cert.with_file_name("epd_order3.rs"), "// replaced\n").unwrap();
    let out = run(&[&cert]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(lines(&out.stdout), ["file epd_order3.rs: sha256 mismatch"]);
}

fn assert_malformed(out: &Output, needle: &str) {
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = lines(&out.stderr);
    assert_eq!(err.len(), 1, "{err:?}");
    assert!(err[0].contains(needle), "{err:?}");
}

#[test]
fn malformed_input_exits_2_with_one_line_on_stderr() {
    assert_malformed(&run(&[&scratch("bin-json", "{\"schema\": ")]), "bad JSON");
    let mut v = common::order3();
    v["objects"]["S"]["rows"] = 2.into();
    assert_malformed(&run(&[&scratch("bin-dims", &v.to_string())]), "object \"S\"");
    let mut v = common::order3();
    v["statements"][0]["kind"] = "two\nlines".into();
    assert_malformed(&run(&[&scratch("bin-newline", &v.to_string())]), "unknown variant");
}

#[test]
fn a_nonexistent_path_or_no_argument_exits_2() {
    assert_malformed(&run(&[Path::new("/nonexistent/order3.json")]), "cannot read");
    assert_malformed(&run(&[]), "usage");
}

#[test]
fn an_exponent_of_100000_is_refused_with_exit_2() {
    let mut v = common::order3();
    v["objects"]["H"]["entries"][0]["terms"][0][1][0] = 100_000.into();
    assert_malformed(&run(&[&scratch("bin-limit", &v.to_string())]), "limit exceeded: exponent 100000");
}
