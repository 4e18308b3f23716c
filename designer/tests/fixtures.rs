//! Golden files (the `prost-build` way): the certificate report and its JSON
//! for orders 3 and 6 are compared byte for byte with `fixtures/`.
//! To accept an intended change: `DESIGNER_BLESS=1 cargo test -p designer --test fixtures`.

use std::path::PathBuf;

use designer::report::{self, json::Report};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures").join(name)
}

fn golden(name: &str, actual: &str) {
    let path = fixture(name);
    if std::env::var_os("DESIGNER_BLESS").is_some() {
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (bless with DESIGNER_BLESS=1)", path.display()));
    if expected != actual {
        let line = expected.lines().zip(actual.lines()).position(|(a, b)| a != b).map_or(0, |i| i + 1);
        panic!(
            "{} differs from the output, first at line {line}; bless with DESIGNER_BLESS=1 if intended",
            path.display()
        );
    }
}

#[test]
fn certificate_reports_match_the_golden_files() {
    for n in [3, 6] {
        let c = designer::Config::new(n).design().unwrap();
        golden(&format!("order{n}.report.txt"), &report::text(&c));
        golden(&format!("order{n}.certificate.json"), &Report::new(&c).to_json());
    }
}

#[test]
fn json_report_parses_back_with_its_schema() {
    let c = designer::Config::new(4).design().unwrap();
    let text = Report::new(&c).to_json();
    let back: Report = serde_json::from_str(&text).expect("parse the report back");
    assert_eq!(back.schema_version, designer::report::json::SCHEMA_VERSION);
    assert_eq!(back.order, 4);
    assert!(back.holds);
    assert_eq!(back.conditions.len(), c.checks.len());
    let c1 = back.conditions.iter().find(|k| k.id == "C1.matching").unwrap();
    assert_eq!(c1.verdict, "holds");
    assert_eq!(c1.residual, None);
}
