//! The build-script API: `Config::emit_to` and `Config::emit_c_to` write
//! certified code and return the certificate as a typed value; bad input is
//! an error, never a panic, and nothing is half-written.

use std::path::PathBuf;

use designer::certificate::Verdict;
use designer::{Config, Error};

fn checked_in(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join("generated").join("src").join(name);
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn emit_to_writes_one_includable_module_with_the_certified_items() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("order4.rs");
    let report = dir.path().join("order4.json");
    let certified = Config::new(4).report(&report).emit_to(&path).expect("emit_to");
    assert_eq!(certified.files, vec![path.clone(), report.clone()]);
    let c = &certified.certificate;
    assert!(c.holds && c.order == 4);
    assert_eq!(c.condition("C1.matching").map(|k| k.verdict), Some(Verdict::Holds));
    assert_eq!(c.failures().count(), 0);
    // The written file: one `pub mod order4`, no inner attributes (so
    // `include!` accepts it), and the same items as the checked-in order4.rs.
    let text = std::fs::read_to_string(&path).unwrap();
    let file = syn::parse_file(&text).expect("valid Rust");
    assert!(file.attrs.is_empty(), "no inner attributes");
    let [syn::Item::Mod(module)] = &file.items[..] else { panic!("one module item") };
    assert_eq!(module.ident, "order4");
    let original = syn::parse_file(&checked_in("order4.rs")).unwrap();
    let tokens =
        |items: &[syn::Item]| items.iter().map(|i| quote::ToTokens::to_token_stream(i).to_string()).collect::<Vec<_>>();
    assert_eq!(
        tokens(&module.content.as_ref().unwrap().1),
        tokens(&original.items),
        "the items of generated/src/order4.rs"
    );
    assert_eq!(module.attrs.len(), original.attrs.len(), "the file docs become the module docs");
    // The JSON report is the same certificate.
    let back = designer::report::json::Report::from_json(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(&back, c);
}

#[test]
fn emit_to_refuses_bad_input_without_writing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("order2.rs");
    assert!(matches!(Config::new(2).emit_to(&path), Err(Error::Order { order: 2 })));
    let missing = dir.path().join("no-such-dir").join("order3.rs");
    let e = Config::new(3).emit_to(&missing).unwrap_err();
    assert!(matches!(e, Error::Output { .. }), "{e}");
    assert!(e.to_string().contains("emit_to") && !e.to_string().contains('\n'), "{e}");
    let e = Config::new(3).emit_to(dir.path()).unwrap_err();
    assert!(e.to_string().contains("is a directory"), "{e}");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "nothing was written");
}

#[test]
fn emit_c_to_writes_the_four_c_files() {
    let dir = tempfile::tempdir().unwrap();
    let certified = Config::new(3).emit_c_to(dir.path()).expect("emit_c_to");
    let names: Vec<String> =
        certified.files.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    assert_eq!(names, ["epd_order3.h", "epd_order3.c", "epd_order3f.h", "epd_order3f.c"]);
    assert!(certified.certificate.holds);
    let header = std::fs::read_to_string(dir.path().join("epd_order3.h")).unwrap();
    assert!(header.contains("void epd_order3_control(const double x[3], double gamma, double beta, double u[2]);"));
}

/// Issue 10, row 8: the build-script API refuses a report that is the
/// controller file, and a target that is not a regular file, before the
/// design and without writing.
#[cfg(unix)]
#[test]
fn emit_to_refuses_a_report_on_the_controller_and_a_fifo() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("order3.rs");
    let e = Config::new(3).report(dir.path().join(".").join("order3.rs")).emit_to(&path).unwrap_err();
    assert!(matches!(e, Error::Output { what: "--report", .. }), "{e}");
    assert!(e.to_string().contains("is the same file as the controller"), "{e}");
    let fifo = dir.path().join("fifo.rs");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let e = Config::new(3).emit_to(&fifo).unwrap_err();
    assert!(e.to_string().contains("emit_to") && e.to_string().contains("a FIFO"), "{e}");
    let e = Config::new(3).report(&fifo).emit_c_to(dir.path()).unwrap_err();
    assert!(e.to_string().contains("--report") && e.to_string().contains("a FIFO"), "{e}");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1, "nothing written but the FIFO");
}
