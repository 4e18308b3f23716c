//! The complete example in `docs/certificate-file.md` is a certificate that holds, and each
//! of its witnesses matters.

use std::path::Path;

use designer_check::{Error, check, parse};

fn example() -> String {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/certificate-file.md")).unwrap();
    let start = doc.find("```json\n").expect("the format page has a json example") + "```json\n".len();
    let len = doc[start..].find("```").unwrap();
    doc[start..start + len].to_string()
}

#[test]
fn the_format_example_holds() {
    let report = check(&parse(&example()).unwrap(), Path::new(".")).unwrap();
    assert_eq!(report.statements, 8);
    assert_eq!(report.files, 0);
}

#[test]
fn the_format_example_fails_when_its_damping_changes_sign() {
    let text = example().replace("[\"1\", [0, 0, 1]]", "[\"-1\", [0, 0, 1]]");
    let err = check(&parse(&text).unwrap(), Path::new(".")).unwrap_err();
    assert!(matches!(err, Error::Fails { ref statement, .. } if statement == "psd.R"), "{err}");
}
