//! Regression tests for the ways a certificate can be fooled: each case would
//! say "holds" for a false design, drop a claim, or promise more than it
//! proved, without the check that stops it.

use std::path::PathBuf;

use designer::Verdict;
use designer::{Config, Controller, Error};

/// Writes `text` as a spec file in a fresh directory and designs it in memory.
fn design(text: &str) -> Result<Controller, Error> {
    let dir = tempfile::tempdir().expect("tempdir");
    let path: PathBuf = dir.path().join("spec.toml");
    std::fs::write(&path, text).expect("write spec");
    Config::from_spec(&path).design()
}

fn verdict(c: &Controller, id: &str) -> Verdict {
    c.checks.iter().find(|k| k.id == id).unwrap_or_else(|| panic!("{id} was not checked")).verdict
}

fn spec(name: &str) -> String {
    std::fs::read_to_string(acceptance::workspace().join("designer/specs").join(name)).expect("shipped spec")
}

/// Symbolica's exponents wrap around above 65535 (`x^(a+b)` becomes
/// `x^(a+b−65536)`), and this false design — its true C1 residual is
/// `x2²x3⁵(k^80000 − k^14464)` — would certify with all conditions holding.
/// It is refused before any algebra: its exponents exceed the limit of spec
/// expressions (1000), one line at the field, exit 2.
#[test]
fn exponents_never_wrap_around() {
    let g = acceptance::specgen::wrap_around_at(40000);
    assert!(g.text.contains("k^54464*x3^7") && g.text.contains("k^14464"), "the wrap-around spec:\n{}", g.text);
    let text = g.text.as_str();
    match design(text) {
        Err(e @ Error::Spec(_)) => {
            let line = e.to_string();
            assert_eq!(line.lines().count(), 1, "{line}");
            assert!(line.contains("design.H_zero") && line.contains("exponent"), "{line}");
        }
        Err(other) => panic!("expected the exponent limit of spec expressions, got: {other}"),
        Ok(c) => panic!("a design beyond the exponent limit was certified (holds = {})", c.holds()),
    }
}

/// The same class: an exponent that only the design's own products would
/// push past 65535 — here the composition `φ(φ⁻¹(x))`, whose third component
/// `(x2 − x1^700)^100` reaches degree 70000 in `x1`, though every expression of
/// the spec is below the limits — stops the design with the exponent limit
/// named, instead of wrapping around.
#[test]
fn products_beyond_the_exponent_limit_stop_the_design() {
    let remark = spec("brockett-remark.toml");
    let text = remark
        .replace(r#"to_design = ["z1", "z2", "(z1*z2 - z3)/2"]"#, r#"to_design = ["z1", "z2 + z1^700", "z3 + z2^100"]"#)
        .replace(r#"to_original = ["x1", "x2", "x1*x2 - 2*x3"]"#, r#"to_original = ["x1", "x2 - x1^700", "x3"]"#);
    assert!(text.contains("z2^100"), "the spec was changed");
    match design(&text) {
        Err(e @ Error::Limit(_)) => {
            let line = e.to_string();
            assert_eq!(line.lines().count(), 1, "{line}");
            assert!(line.contains("65535") && line.contains(" in x1"), "{line}");
        }
        Err(other) => panic!("expected the exponent limit of the arithmetic, got: {other}"),
        Ok(c) => panic!("a design beyond the exponent limit was designed (holds = {})", c.holds()),
    }
}

/// With `law = "rational"` the claims on `u_ES` and `u_EPD` are checked too,
/// with the denominators cleared.
#[test]
fn claims_of_a_rational_law_are_checked() {
    let wrong = format!(
        "{}\n[claims]\nenergy_shaping = [\"12345*z1\", \"z2^7\"]\npumping_damping = [\"0\", \"0\"]\n",
        spec("scaled-integrator.toml")
    );
    let c = design(&wrong).expect("designs");
    assert_eq!(verdict(&c, "law.energy_shaping"), Verdict::Fails);
    assert_eq!(verdict(&c, "law.pumping_damping"), Verdict::Fails);
    assert!(!c.holds());
    assert!(c.code.is_none(), "no code for a certificate that does not hold");

    // The true u_EPD = (0, −γ·Hs·z2) is a polynomial and is accepted; the law
    // itself stays rational (u1 = −z2·z3/(1 + z1²)).
    let right = format!("{}\n[claims]\npumping_damping = [\"0\", \"-gamma*Hs*z2\"]\n", spec("scaled-integrator.toml"));
    let c = design(&right).expect("designs");
    assert_eq!(verdict(&c, "law.pumping_damping"), Verdict::Holds);
    assert_eq!(verdict(&c, "law.split"), Verdict::Holds, "u = u_ES + u_EPD is checked for rational laws too");
    assert!(c.holds(), "{:?}", c.failures().map(|k| k.id).collect::<Vec<_>>());
}

/// C3 examines ∇²H(0) only, and says what it proves: a strict local minimum
/// at 0, global only when ∇²H is constant (a quadratic H) — never "∇²H ≻ 0"
/// for a non-quadratic H.
#[test]
fn the_minimum_condition_says_local_unless_h_is_quadratic() {
    let quartic = spec("chained-3.toml").replace("H_ell = \"(x1^2 + x2^2)/2\"", "H_ell = \"x1^2/2 - x1^4/4 + x2^2/2\"");
    assert!(quartic.contains("x1^4"), "the spec was changed");
    let c = design(&quartic).expect("designs");
    let c3 = c.checks.iter().find(|k| k.id == "C3.minimum").expect("C3");
    assert_eq!(c3.condition, "∇H(0) = 0 and ∇²H(0) ≻ 0");
    assert_eq!(c3.verdict, Verdict::Holds);
    assert!(c3.detail.contains("local") && !c3.detail.contains("global"), "{}", c3.detail);

    let quadratic = design(&spec("chained-3.toml")).expect("designs");
    let c3 = quadratic.checks.iter().find(|k| k.id == "C3.minimum").expect("C3");
    assert!(c3.detail.contains("global") && c3.detail.contains("proper"), "{}", c3.detail);
}

/// C3 beyond quadratics: `∇²H(0)` singular, `H = (x1⁴ + x2²)/2 + x3²/2` a
/// strict minimum proven by its even form; with a negative cross term or an
/// odd power the even form does not apply and C3 fails as before.
#[test]
fn a_strict_minimum_with_a_singular_hessian_holds_and_says_so() {
    let c3_of = |h: &str| {
        let text = spec("chained-3.toml").replace("H_ell = \"(x1^2 + x2^2)/2\"", &format!("H_ell = \"{h}\""));
        assert!(text.contains(h), "the spec was changed");
        let c = design(&text).expect("designs");
        c.checks.into_iter().find(|k| k.id == "C3.minimum").expect("C3")
    };
    let c3 = c3_of("(x1^4 + x2^2)/2");
    assert_eq!(c3.verdict, Verdict::Holds, "{}", c3.detail);
    assert!(c3.condition.contains("strict minimum") && !c3.condition.contains("≻ 0"), "{}", c3.condition);
    assert!(c3.detail.contains("x1^4") && c3.detail.contains("x2^2") && c3.detail.contains("proper"), "{}", c3.detail);
    for h in ["x1^4/2 - x1^2*x2^2 + x2^2/2", "x1^4/2 + x1^3*x2 + x2^2/2", "x1^2*x2^2 + x2^2/2"] {
        let c3 = c3_of(h);
        assert_eq!(c3.verdict, Verdict::Fails, "{h}: {}", c3.detail);
        assert_eq!(c3.condition, "∇H(0) = 0 and ∇²H(0) ≻ 0", "{h}");
    }
}

/// The design of the nonholonomic integrator with `H_0 = c·x3²/2` and
/// `R_0 = x2²/c` for a big integer `c` (C1 holds for any `c > 0`).
fn scaled_zero_energy(c: &str) -> String {
    format!(
        r#"
name = "big"
state = ["x1", "x2", "x3"]
[[parameter]]
name = "gamma"
sign = "> 0"
[[parameter]]
name = "beta"
sign = ">= 0"
[plant]
S = [["1", "0"], ["0", "1"], ["x2", "0"]]
[partition]
ell = ["x1", "x2"]
zero = ["x3"]
[design]
H_ell = "(x1^2 + x2^2)/2"
H_zero = "{c}*x3^2/2"
J_ell = [["0", "-x3"], ["x3", "0"]]
R_ell = [["0", "0"], ["0", "gamma*Hs"]]
J_zero = [["0"]]
R_zero = [["x2^2/{c}"]]
[claims]
zero_dynamics = ["-x2^2*x3"]
"#
    )
}

/// A 54-digit coefficient is valid input, exact throughout (no internal error
/// from a coefficient that does not fit in `i64`): a 30-digit one certifies and is emitted as its
/// nearest `f64`; a 54-digit one (≈ 1.2·10⁵³, beyond `f32`, whose code would
/// compute with infinity) fails the condition `emit.constants`, naming it.
#[test]
fn big_coefficients_are_exact_through_code_generation() {
    let c = "123456789012345678901234567890";
    let controller = design(&scaled_zero_energy(c)).unwrap_or_else(|e| panic!("{e}"));
    assert!(controller.holds(), "{:?}", controller.failures().map(|k| (k.id, &k.detail)).collect::<Vec<_>>());
    let code = controller.code.expect("code");
    let nearest: f64 = c.parse().expect("a float");
    let literal = "123456789012345680000000000000.0";
    assert_eq!(literal.parse::<f64>(), Ok(nearest), "the literal is the nearest f64");
    assert!(code.contains(literal), "{literal} in\n{code}");

    let c = "123456789012345678901234567890123456789012345678901234";
    let controller = design(&scaled_zero_energy(c)).unwrap_or_else(|e| panic!("{e}"));
    let failing: Vec<_> = controller.failures().map(|k| k.id).collect();
    assert_eq!(failing, ["emit.constants"]);
    let check = controller.checks.iter().find(|k| k.id == "emit.constants").expect("checked");
    assert!(check.detail.contains("f32") && check.detail.contains("1.235e53"), "{}", check.detail);
    assert!(controller.code.is_none());
}
