//! The complete example in `docs/certificate-file.md` is a certificate that holds, and each
//! of its witnesses matters.

use std::path::Path;

use designer_check::{Error, check, parse};

/// The `k`-th JSON example of the format page.
fn json_block(k: usize) -> String {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/certificate-file.md")).unwrap();
    let mut start = 0;
    for _ in 0..=k {
        start += doc[start..].find("```json\n").expect("the format page has this json example") + "```json\n".len();
    }
    let len = doc[start..].find("```").unwrap();
    doc[start..start + len].to_string()
}

fn example() -> String {
    json_block(0)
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

#[test]
fn the_robot_example_holds_and_needs_its_angle() {
    let robot = json_block(1);
    let report = check(&parse(&robot).unwrap(), Path::new(".")).unwrap();
    assert_eq!(report.statements, 3);
    let pair = robot.replace("[\"c\", \"s\", \"t\"]", "[\"c\", \"s\"]");
    assert_ne!(pair, robot, "the edit applies");
    let err = check(&parse(&pair).unwrap(), Path::new(".")).unwrap_err();
    assert!(matches!(err, Error::Fails { ref statement, .. } if statement == "kinematics"), "{err}");
    // cos_t bound to s instead of c: the program computes another z2
    let swapped = robot.replace("\"cos_t\": { \"var\": \"c\" }", "\"cos_t\": { \"var\": \"s\" }");
    assert_ne!(swapped, robot, "the edit applies");
    let err = check(&parse(&swapped).unwrap(), Path::new(".")).unwrap_err();
    assert!(matches!(err, Error::Fails { ref statement, .. } if statement == "program.z2"), "{err}");
}
