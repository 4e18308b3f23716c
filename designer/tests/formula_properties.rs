//! Properties of the spec-expression parser against Symbolica: for random
//! polynomial expressions, the exact value [`Formula::eval`] computes (big
//! rationals, no Symbolica) equals the value of the polynomial
//! [`Spec::build`](designer::spec::Spec::build) makes of the same text, at
//! random rational points; and [`Formula::derivative`] agrees with Symbolica's
//! derivative of that polynomial.

use std::path::{Path, PathBuf};

use designer::algebra::{Rational, eval};
use designer::formula::{BigRational, Formula};
use designer::spec::convert::to_rational;
use proptest::prelude::*;

/// A random expression in the Brockett spec's names (and `Hs` if `hs`), in
/// the grammar's every construct: sums, differences, products, powers,
/// signs, division by constants, fractions.
fn expression(hs: bool) -> impl Strategy<Value = String> {
    let mut names = vec!["z1", "z2", "z3", "gamma", "beta"];
    if hs {
        names.push("Hs");
    }
    let leaf = prop_oneof![
        3 => prop::sample::select(names).prop_map(String::from),
        1 => (0i64..20).prop_map(|v| v.to_string()),
        1 => (1i64..20, 1i64..9).prop_map(|(a, b)| format!("({a}/{b})")),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} + {b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("{a} - {b}")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("{a}*{b}")),
            (inner.clone(), 0u32..4).prop_map(|(a, k)| format!("({a})^{k}")),
            inner.clone().prop_map(|a| format!("-({a})")),
            (inner, 1i64..7).prop_map(|(a, c)| format!("({a})/{c}")),
        ]
    })
}

/// A random rational with a small numerator and denominator.
fn rational() -> impl Strategy<Value = BigRational> {
    (-5i64..6, 1i64..4).prop_map(|(n, d)| BigRational::new(n.into(), d.into()))
}

/// The Brockett spec with `dissipation = "<expression>"`, loaded.
fn spec_with_claim(expression: &str) -> designer::spec::Spec {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("specs").join("brockett.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let from = "dissipation = \"(z1^2 + z2^2)*(z3^2 + gamma*Hs^2)\"";
    assert!(text.contains(from));
    let edited = text.replacen(from, &format!("dissipation = \"{expression}\""), 1);
    designer::spec::parse(Path::new("random.toml"), edited).unwrap_or_else(|e| panic!("{expression}: {e}"))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn exact_values_agree_with_the_polynomial_symbolica_builds(
        text in expression(true),
        point in prop::collection::vec(rational(), 5),
    ) {
        let spec = spec_with_claim(&text);
        let formulas = spec.formulas();
        let claim = formulas.claims.dissipation.clone().unwrap();
        // Hs at the point, from the formulas alone.
        let mut values = point.clone();
        values.push(formulas.shifted_energy().eval(&point));
        let exact = claim.eval(&values);
        let agrees = designer::engine::run(move || {
            let (_, design) = spec.build().unwrap();
            let at: Vec<Rational> = point.iter().map(to_rational).collect();
            eval(design.claims.dissipation.as_ref().unwrap(), &at) == to_rational(&exact)
        });
        prop_assert!(agrees, "{}", text);
    }

    #[test]
    fn derivatives_agree_with_symbolicas(
        text in expression(false),
        point in prop::collection::vec(rational(), 5),
    ) {
        let spec = spec_with_claim(&text);
        let claim: Formula = spec.formulas().claims.dissipation.clone().unwrap();
        let exact: Vec<BigRational> = (0..5).map(|v| claim.derivative(v).eval(&point)).collect();
        let disagreeing = designer::engine::run(move || {
            let (_, design) = spec.build().unwrap();
            let p = design.claims.dissipation.unwrap();
            let at: Vec<Rational> = point.iter().map(to_rational).collect();
            (0..5).filter(|&v| eval(&p.derivative(v), &at) != to_rational(&exact[v])).collect::<Vec<_>>()
        });
        prop_assert!(disagreeing.is_empty(), "{}: ∂/∂ of variables {:?}", text, disagreeing);
    }
}
