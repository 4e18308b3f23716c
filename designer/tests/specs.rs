//! Spec files: the shipped specs design and certify as documented, the spec
//! route reproduces `--order N` byte for byte, a wrong design is rejected with
//! the failing condition named, and malformed specs are pointed at by field,
//! line and column.

use std::path::{Path, PathBuf};

use designer::Config;
use designer::certificate::Verdict;

fn spec(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("specs").join(name)
}

#[test]
fn chained_specs_emit_exactly_the_code_of_the_order_flag() {
    for n in 3..=6 {
        let via_spec = Config::from_spec(spec(&format!("chained-{n}.toml"))).design().unwrap();
        let via_order = Config::new(n).design().unwrap();
        assert!(via_spec.holds(), "order {n}: {:?}", via_spec.failures().map(|c| c.id).collect::<Vec<_>>());
        assert_eq!(via_spec.name, format!("order{n}"));
        assert!(via_spec.code.is_some() && via_spec.code == via_order.code, "order {n}: the two routes differ");
        let ids = |c: &designer::Controller| c.checks.iter().map(|k| (k.id, k.verdict)).collect::<Vec<_>>();
        assert_eq!(ids(&via_spec), ids(&via_order), "order {n}: the same conditions, the same verdicts");
    }
}

#[test]
fn brockett_integrator_is_certified_in_its_own_coordinates() {
    let c = Config::from_spec(spec("brockett.toml")).design().unwrap();
    assert!(c.holds(), "{:?}", c.failures().collect::<Vec<_>>());
    assert_eq!((c.name.as_str(), c.order), ("brockett", 3));
    // A was computed, and the claims of the spec were verified.
    for id in ["plant.annihilator", "law.energy_shaping", "law.pumping_damping", "identity.dissipation"] {
        assert_eq!(c.checks.iter().find(|k| k.id == id).map(|k| k.verdict), Some(Verdict::Holds), "{id}");
    }
    let code = c.code.unwrap();
    assert!(code.contains("let [z1, z2, z3] = *x;"), "state names from the spec");
    assert!(code.contains("pub fn control(x: &[f64; ORDER], p: &Params) -> [f64; 2]"));
}

#[test]
fn wrong_design_is_rejected_with_the_condition_and_residual() {
    let c = Config::from_spec(spec("brockett-wrong.toml")).design().unwrap();
    assert!(!c.holds());
    assert!(c.code.is_none(), "no code for a failing certificate");
    let c1 = c.checks.iter().find(|k| k.id == "C1.matching").unwrap();
    assert_eq!(c1.verdict, Verdict::Fails);
    let residual = c1.residual.as_deref().unwrap();
    assert!(residual.starts_with("component 1 of the matching PDE = ") && residual.contains("z3"), "{residual}");
}

#[test]
fn rational_law_is_emitted_with_a_denominator_proven_positive() {
    let c = Config::from_spec(spec("scaled-integrator.toml")).design().unwrap();
    assert!(c.holds(), "{:?}", c.failures().collect::<Vec<_>>());
    let law = c.checks.iter().find(|k| k.id == "law.polynomial").unwrap();
    assert!(law.detail.contains("denominator 1+z1^2 > 0"), "{}", law.detail);
    assert_eq!(c.formulas.u[0], "(−z2·z3) / (z1² + 1)");
    assert!(c.code.unwrap().contains("/ (t0 + 1.0)"));
}

#[test]
fn change_of_coordinates_is_certified_and_the_code_takes_the_plants_state() {
    let c = Config::from_spec(spec("brockett-remark.toml")).design().unwrap();
    assert!(c.holds(), "{:?}", c.failures().collect::<Vec<_>>());
    let inverse = c.checks.iter().find(|k| k.id == "plant.coordinates").expect("the coordinates are checked");
    assert_eq!(inverse.verdict, Verdict::Holds);
    let plant_in_x = c.summary.iter().find(|(k, _)| k == "plant in x").map(|(_, v)| v.as_str());
    assert_eq!(plant_in_x, Some("ẋ1 = u1, ẋ2 = u2, ẋ3 = x2·u1"), "S in x is the chained form");
    let code = c.code.unwrap();
    assert!(code.contains("let [z1, z2, z3] = *x;"), "the code takes z");

    // A wrong inverse is caught.
    let text = std::fs::read_to_string(spec("brockett-remark.toml")).unwrap().replace("x1*x2 - 2*x3", "x1*x2 + 2*x3");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("wrong-inverse.toml");
    std::fs::write(&path, text).unwrap();
    let c = Config::from_spec(&path).design().unwrap();
    let inverse = c.checks.iter().find(|k| k.id == "plant.coordinates").unwrap();
    assert_eq!(inverse.verdict, Verdict::Fails, "{inverse:?}");
    assert!(c.code.is_none());
}

/// The Brockett spec with `from` replaced by `to`, checked; the error text.
fn broken(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(spec("brockett.toml")).unwrap();
    assert!(text.contains(from), "the edit applies: {from}");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    match Config::from_spec(&path).design() {
        Ok(c) => panic!("{from} → {to}: accepted ({} checks)", c.checks.len()),
        Err(e) => e.to_string().replace(&format!("{}", path.display()), "bad.toml"),
    }
}

#[test]
fn malformed_specs_are_pointed_at_by_field_line_and_column() {
    let cases: &[(&str, &str, &str)] = &[
        // unknown symbols
        (
            "R_zero = [[\"z1^2 + z2^2\"]]",
            "R_zero = [[\"z1^2 + q^2\"]]",
            "bad.toml:52:12: design.R_zero[1][1]: unknown symbol or function `q`",
        ),
        // non-polynomial expressions
        ("H_zero = \"z3^2/2\"", "H_zero = \"sin(z3)\"", "design.H_zero: unknown symbol or function `sin`"),
        ("H_zero = \"z3^2/2\"", "H_zero = \"z3^2/z1\"", "design.H_zero: `z3^2/z1` is not a polynomial"),
        ("H_zero = \"z3^2/2\"", "H_zero = \"z3^(-2)\"", "is not a polynomial"),
        ("H_zero = \"z3^2/2\"", "H_zero = \"z3^(1/2)\"", "is not a polynomial"),
        ("H_zero = \"z3^2/2\"", "H_zero = \"0.5*z3^2\"", "not decimals"),
        ("H_zero = \"z3^2/2\"", "H_zero = \"z3^2 +\"", "does not parse"),
        // wrong matrix sizes
        ("J_zero = [[\"0\"]]", "J_zero = [[\"0\", \"0\"]]", "design.J_zero: must be 1 × 1"),
        ("  [\"-z2\", \"z1\"],\n]", "]", "plant.S: S must be 3 × m"),
        // a partition that is not a permutation
        (
            "zero = [\"z3\"]",
            "zero = [\"z2\"]",
            "partition: ell and zero must be non-empty and together list every state coordinate exactly once",
        ),
        ("zero = [\"z3\"]", "zero = [\"w\"]", "partition.zero: `w` is not a state coordinate"),
        // J not skew
        (
            "  [\"-z3\", \"0\"],\n]\nR_ell",
            "  [\"z3\", \"0\"],\n]\nR_ell",
            "design.J_ell[1][2]: design.J_ell is not skew: entry [1][2] + entry [2][1] = 2*z3",
        ),
        // structure of the file
        ("name = \"brockett\"", "name = \"Brockett\"", "name: `Brockett` is not a lowercase Rust identifier"),
        ("state = [\"z1\", \"z2\", \"z3\"]", "state = [\"z1\", \"z1\", \"z3\"]", "state: `z1` is declared twice"),
        ("sign = \"> 0\"", "sign = \"positive\"", "parameter.sign"),
        ("source = \"Proposition 1\"", "source = \"Proposition 1\"\ncolour = \"blue\"", "unknown field `colour`"),
        ("[partition]", "[partitions]", "unknown field `partitions`"),
    ];
    for (from, to, expected) in cases {
        let e = broken(from, to);
        assert!(e.contains(expected), "{from:?} → {to:?}\n  got:      {e}\n  expected: …{expected}…");
        assert!(e.starts_with("bad.toml:"), "names the file and the place: {e}");
        assert_eq!(e.lines().count(), 1, "one line: {e}");
    }
}

#[test]
fn a_missing_spec_file_is_a_clear_error() {
    let e = Config::from_spec(Path::new("/nonexistent/spec.toml")).design().unwrap_err().to_string();
    assert!(e.contains("/nonexistent/spec.toml") && e.contains("cannot read"), "{e}");
}
