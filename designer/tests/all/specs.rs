//! Spec files: the shipped specs design and certify as documented, the spec
//! route reproduces `--order N` byte for byte, a wrong design is rejected with
//! the failing condition named, and malformed specs are pointed at by field,
//! line and column.

use std::path::{Path, PathBuf};

use designer::Config;
use designer::Verdict;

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
    let plant_in_x = c.summary.plant_in_x.as_deref();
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
        // unknown symbols (the column is that of `q` inside the string)
        (
            "R_zero = [[\"z1^2 + z2^2\"]]",
            "R_zero = [[\"z1^2 + q^2\"]]",
            "bad.toml:52:20: design.R_zero[1][1]: unknown symbol or function `q`",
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

/// Text that reaches the emitted comments (`title`, `source`, a parameter's
/// `doc`) holding a control, format or separator character is refused, one
/// line naming the field and the code point (a U+202E in a doc comment made
/// rustc and `gcc -Werror` reject the file; a newline made the template
/// render invalid Rust).
#[test]
fn unprintable_text_is_refused_in_every_text_field() {
    let fields = [
        ("title = \"the Brockett integrator\"", "title = \"the Brockett {}\"", "bad.toml:14:9: title: "),
        ("source = \"Proposition 1\"", "source = \"Proposition {}\"", "bad.toml:15:10: source: "),
        (
            "doc = \"`γ > 0`: gain of the energy pumping-and-damping term.\"",
            "doc = \"gain {}\"",
            "bad.toml:21:7: parameter.doc: ",
        ),
    ];
    let characters = [
        ("\\n", "U+000A, a control character"),
        ("\\r", "U+000D, a control character"),
        ("\\t", "U+0009, a control character"),
        ("\\u0007", "U+0007, a control character"),
        ("\\u0085", "U+0085, a control character"),
        ("\\u202e", "U+202E, a format character"),
        ("\\u202a", "U+202A, a format character"),
        ("\\u2066", "U+2066, a format character"),
        ("\\u2069", "U+2069, a format character"),
        ("\\u200b", "U+200B, a format character"),
        ("\\ufeff", "U+FEFF, a format character"),
        ("\\u00ad", "U+00AD, a format character"),
        ("\\U000e0001", "U+E0001, a format character"),
        ("\\u2028", "U+2028, a line separator"),
        ("\\u2029", "U+2029, a paragraph separator"),
    ];
    for (from, to, at) in fields {
        for (escape, class) in characters {
            let e = broken(from, &to.replace("{}", escape));
            assert!(e.starts_with(at) && e.contains(class), "{to} with {escape}: {e}\n  expected {at}…{class}");
            assert_eq!(e.lines().count(), 1, "one line: {e}");
        }
    }
}

/// Names that compile in one consumer and not another are refused: uppercase
/// or `__` (rustc's `non_snake_case` under `-D warnings`) and C++ keywords
/// (the C header read from C++).
#[test]
fn names_that_warn_in_rust_or_break_cpp_are_refused() {
    for (name, message) in [
        ("Z1", "`Z1` is not snake case"),
        ("NULL", "`NULL` is not snake case"),
        ("Option", "`Option` is not snake case"),
        ("a__b", "`a__b` is not snake case"),
        ("class", "`class` is not usable as a name"),
        ("namespace", "`namespace` is not usable as a name"),
        ("this", "`this` is not usable as a name"),
        ("template", "`template` is not usable as a name"),
        ("operator", "`operator` is not usable as a name"),
        ("new", "`new` is not usable as a name"),
    ] {
        let e = broken("name = \"beta\"", &format!("name = \"{name}\""));
        assert!(e.starts_with("bad.toml:") && e.contains(&format!("parameter.name: {message}")), "{name}: {e}");
        let e = broken("state = [\"z1\", \"z2\", \"z3\"]", &format!("state = [\"{name}\", \"z2\", \"z3\"]"));
        assert!(e.contains(&format!("state: {message}")), "{name}: {e}");
    }
    let e = broken("name = \"brockett\"", "name = \"brock__ett\"");
    assert!(e.contains("name: `brock__ett` is not a lowercase Rust identifier"), "{e}");
}

/// Expressions that a careless reader would accept, read wrongly, or crash on
/// (exit 3 or a stack overflow): each is a one-line error at the offending
/// character, from `spec::load`.
#[test]
fn hostile_expressions_are_one_line_errors_at_the_character() {
    let deep = format!("{}z3{}", "(".repeat(15_000), ")".repeat(15_000));
    let tower = format!("2{}", "^2".repeat(30_000));
    // `H_zero = "` puts the expression's first character in column 11.
    let cases: &[(&str, &str, &str)] = &[
        ("z3^2/2 + 1E-1", "bad.toml:41:20: design.H_zero: ", "`1E-1` is a decimal (scientific notation)"),
        ("0x1*z3^2", "bad.toml:41:11: design.H_zero: ", "`0x1*z3^2` does not parse: `0x1`: hexadecimal"),
        ("2 z3^2", "bad.toml:41:13: design.H_zero: ", "`2 z3^2` does not parse: missing operator before `z3`"),
        ("z3^-2*z3^4", "bad.toml:41:14: design.H_zero: ", "`z3^-2*z3^4` is not a polynomial: negative powers"),
        ("z3^65534", "bad.toml:41:14: design.H_zero: ", "exponent 65534 is above the limit max_exponent = 1000"),
        ("z3^100000", "bad.toml:41:14: design.H_zero: ", "exponent 100000 is above the limit max_exponent = 1000"),
        (&deep, "bad.toml:41:111: design.H_zero: ", "nested deeper than the limit max_depth = 100"),
        (&tower, "bad.toml:41:14: design.H_zero: `2^2^2^", "does not parse: `^` after a power is ambiguous"),
    ];
    for (expression, at, message) in cases {
        let e = broken("H_zero = \"z3^2/2\"", &format!("H_zero = \"{expression}\""));
        assert!(e.starts_with(at) && e.contains(message), "got {e}\n  expected {at}…{message}…");
        assert_eq!(e.lines().count(), 1, "one line: {e}");
    }
    // Hs is known only after H_ell and target, and the message says so.
    let e = broken("H_zero = \"z3^2/2\"", "H_zero = \"Hs^2\"");
    assert!(e.contains("unknown symbol or function `Hs` (known: z1, z2, z3, gamma, beta)"), "{e}");
    assert!(e.contains("may be used only in J_ell, R_ell, J_zero, R_zero and the claims"), "{e}");
    // A string with an escape is pointed at as a whole.
    let e = broken("H_zero = \"z3^2/2\"", "H_zero = \"z3^2/2 + \\u0071\"");
    assert!(e.starts_with("bad.toml:41:10: design.H_zero: unknown symbol or function `q`"), "{e}");
}

/// The Brockett spec with `from` replaced by `to`, parsed and built (on the
/// symbolic thread) without going on to the certificate.
fn build(
    from: &str,
    to: &str,
) -> Result<(designer::internal::plant::Plant, designer::internal::design::Design), String> {
    let text = std::fs::read_to_string(spec("brockett.toml")).unwrap();
    assert!(text.contains(from), "the edit applies: {from}");
    let spec = designer::internal::spec::parse(Path::new("edited.toml"), text.replacen(from, to, 1))
        .map_err(|e| e.to_string())?;
    designer::internal::symbolic_thread::run(move || spec.build().map_err(|e| e.to_string()))
}

/// A 54-digit coefficient is read exactly; the polynomial carries every
/// digit.
#[test]
fn a_54_digit_coefficient_is_read_exactly() {
    let digits = "123456789012345678901234567890123456789012345678901234";
    let (_, design) = build("H_zero = \"z3^2/2\"", &format!("H_zero = \"{digits}*z3^2 - 1/{digits}\"")).unwrap();
    let shown = designer::internal::symbolic_thread::run(move || design.h_zero.to_string());
    assert!(shown.contains(&format!("{digits}*z3^2")) && shown.contains(&format!("1/{digits}")), "{shown}");
}

/// `target` must be a constant the sign certificates can
/// rely on — parameters only, proven ≥ 0.
#[test]
fn the_target_must_be_a_nonnegative_constant() {
    for good in ["0", "beta", "2*beta", "beta + gamma^2", "gamma*beta/3"] {
        assert!(build("target = \"beta\"", &format!("target = \"{good}\"")).is_ok(), "{good}");
    }
    // `target = "` puts the string at column 10.
    let refused: &[(&str, &str)] = &[
        (
            "-1",
            "42:10: design.target: the target level `-1` must be ≥ 0 for every admissible parameter value (the sign certificates rely on it), but it is -1 everywhere",
        ),
        // the witness names the parameters the target reads, not a state coordinate
        (
            "beta - gamma",
            "42:10: design.target: the target level `beta - gamma` must be ≥ 0 for every admissible parameter value (the sign certificates rely on it), but it is -1/2 at gamma = 1/2",
        ),
        (
            "z1",
            "42:10: design.target: the target level must be a constant: it may use the parameters only, not the state coordinate `z1`",
        ),
        (
            "beta + z3^2",
            "42:10: design.target: the target level must be a constant: it may use the parameters only, not the state coordinate `z3`",
        ),
        ("Hs", "42:11: design.target: unknown symbol or function `Hs`"),
    ];
    for (bad, expected) in refused {
        let e = build("target = \"beta\"", &format!("target = \"{bad}\"")).unwrap_err();
        assert!(e.starts_with(&format!("edited.toml:{expected}")), "{bad}: {e}");
    }
}

/// The limits of `formula::LIMITS` leave the shipped specs orders of
/// magnitude of room (`docs/guarantees.md#spec-expressions` quotes these bounds).
#[test]
fn shipped_specs_are_far_below_the_expression_limits() {
    let (mut degree, mut terms, mut count) = (0, 0, 0);
    let found = spec("synth").join("found");
    let files = std::fs::read_dir(spec("")).unwrap().chain(std::fs::read_dir(&found).unwrap());
    for path in files.map(|e| e.unwrap().path()).filter(|p| p.is_file()) {
        let spec = designer::internal::spec::load(&path).unwrap();
        for (_, f) in spec.formulas().fields() {
            degree = degree.max(f.degree());
            terms = terms.max(f.terms());
            count += 1;
        }
    }
    assert!(count > 100, "every shipped expression: {count}");
    assert!(degree < 10 && terms < 100, "max degree {degree}, max terms {terms}");
}

/// The chained form of order `n` as a spec, following `chained-6.toml`.
fn chained_spec(n: usize) -> String {
    let x = |k: usize| format!("x{k}");
    let quoted = |items: Vec<String>| items.iter().map(|i| format!("\"{i}\"")).collect::<Vec<_>>().join(", ");
    let matrix =
        |rows: Vec<Vec<String>>| rows.into_iter().map(|r| format!("[{}]", quoted(r))).collect::<Vec<_>>().join(", ");
    let ell: Vec<usize> = [1, 2].into_iter().chain(4..=n).collect();
    let s = matrix(
        (1..=n)
            .map(|k| match k {
                1 => vec!["1".into(), "0".into()],
                2 => vec!["0".into(), "1".into()],
                _ => vec![x(k - 1), "0".into()],
            })
            .collect(),
    );
    let a = matrix(
        (1..=n)
            .map(|row| {
                (3..=n)
                    .map(|col| match row {
                        1 => x(col - 1),
                        _ if row == col => "-1".into(),
                        _ => "0".into(),
                    })
                    .collect()
            })
            .collect(),
    );
    let j = matrix(
        ell.iter()
            .map(|&r| {
                ell.iter()
                    .map(|&c| match (r, c) {
                        (1, 2) => "-x3".into(),
                        (2, 1) => "x3".into(),
                        (2, k) if k >= 4 => format!("x3*x{}", k - 1),
                        (k, 2) if k >= 4 => format!("-x3*x{}", k - 1),
                        _ => "0".into(),
                    })
                    .collect()
            })
            .collect(),
    );
    let r = matrix(
        ell.iter()
            .map(|&r| ell.iter().map(|&c| if (r, c) == (2, 2) { "gamma*Hs".into() } else { "0".into() }).collect())
            .collect(),
    );
    let h_ell = ell.iter().map(|&k| format!("x{k}^2")).collect::<Vec<_>>().join(" + ");
    let chain = std::iter::once("x1".to_string())
        .chain((3..n).map(|k| format!("x{k}*x{}", k + 1)))
        .collect::<Vec<_>>()
        .join(" + ");
    format!(
        "name = \"order{n}\"\nsource = \"Proposition 4\"\nstate = [{states}]\n\
         [[parameter]]\nname = \"gamma\"\nsign = \"> 0\"\n[[parameter]]\nname = \"beta\"\nsign = \">= 0\"\n\
         [plant]\nS = [{s}]\nA = [{a}]\n[partition]\nell = [{ell}]\nzero = [\"x3\"]\n\
         [design]\nH_ell = \"({h_ell})/2\"\nH_zero = \"x3^2/2\"\ntarget = \"beta\"\n\
         J_ell = [{j}]\nR_ell = [{r}]\nJ_zero = [[\"0\"]]\nR_zero = [[\"x2^2\"]]\n\
         [claims]\nenergy_shaping = [\"-x2*x3\", \"x3*({chain})\"]\npumping_damping = [\"0\", \"-gamma*Hs*x2\"]\n\
         shifted_energy_rate = \"-gamma*x2^2*Hs\"\nzero_dynamics = [\"-x2^2*x3\"]\ndissipation = \"x2^2*(x3^2 + gamma*Hs^2)\"\n",
        states = quoted((1..=n).map(x).collect()),
        ell = quoted(ell.iter().map(|&k| x(k)).collect()),
    )
}

/// The chained form of order 200, written as a spec, loads with every
/// expression far below the limits (and the generator writes `chained-6.toml`'s
/// expressions for n = 6).
#[test]
fn a_chained_spec_of_order_200_is_far_below_the_expression_limits() {
    let six = designer::internal::spec::parse(Path::new("six.toml"), chained_spec(6)).unwrap();
    let shipped = designer::internal::spec::load(&spec("chained-6.toml")).unwrap();
    let same = |s: &designer::internal::spec::Spec| {
        s.formulas()
            .fields()
            .into_iter()
            .map(|(k, f)| {
                (
                    k,
                    f.eval(
                        &[1, 2, 3, 4, 5, 6, 7, 8, 9]
                            .map(|v| designer::internal::formula::BigRational::from_integer(v.into())),
                    ),
                )
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(same(&six), same(&shipped));
    let big = designer::internal::spec::parse(Path::new("order200.toml"), chained_spec(200)).unwrap();
    let fields = big.formulas().fields();
    assert!(fields.len() > 199 * 199);
    let degree = fields.iter().map(|(_, f)| f.degree()).max().unwrap();
    let terms = fields.iter().map(|(_, f)| f.terms()).max().unwrap();
    // x2^2*(x3^2 + gamma*Hs^2) as written; H_ell and x3*(x1 + x3*x4 + … + x199*x200).
    assert_eq!((degree, terms), (5, 199));
}

#[test]
fn a_missing_spec_file_is_a_clear_error() {
    let e = Config::from_spec(Path::new("/nonexistent/spec.toml")).design().unwrap_err().to_string();
    assert!(e.contains("/nonexistent/spec.toml") && e.contains("cannot read"), "{e}");
}

/// The certificate's header names every declared parameter and its sign
/// (it said `γ > 0, β ≥ 0` whatever the spec declared).
#[test]
fn the_certificate_header_names_every_parameter_and_its_sign() {
    let text = std::fs::read_to_string(spec("brockett.toml")).unwrap().replacen(
        "[[parameter]]\nname = \"beta\"",
        "[[parameter]]\nname = \"k\"\nsign = \">= 0\"\n\n[[parameter]]\nname = \"beta\"",
        1,
    );
    assert!(text.contains("name = \"k\""), "the edit applies");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("with_k.toml");
    std::fs::write(&path, text).unwrap();
    let c = Config::from_spec(&path).design().unwrap();
    let report = designer::report::text(&c);
    assert!(
        report.contains("Certificate (exact identities over ℚ[x, γ, k, β], γ > 0, k ≥ 0, β ≥ 0)"),
        "{}",
        report.lines().find(|l| l.starts_with("Certificate")).unwrap_or("no header")
    );
}

/// C3 beyond quadratics and even forms: `H_ℓ = z1² + z1·z2² + z2⁴` has a
/// singular Hessian at 0 and an odd term, yet `H − ε·(z1² + z2⁴ + z3²)` is a
/// sum of squares: a strict global minimum, proven (the independent
/// cross-check then tests `H(x) > H(0)`). `(z1 + z2²)²` vanishes along
/// `z1 = −z2²`: no strict minimum, and C3 fails.
#[test]
fn a_strict_minimum_with_a_singular_hessian_is_proven_by_a_sum_of_squares() {
    let text = std::fs::read_to_string(spec("brockett.toml")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let c3 = |h_ell: &str| {
        let path = dir.path().join("h.toml");
        std::fs::write(&path, text.replacen("H_ell = \"(z1^2 + z2^2)/2\"", &format!("H_ell = \"{h_ell}\""), 1))
            .unwrap();
        let c = Config::from_spec(&path).design().expect("design");
        c.checks.into_iter().find(|k| k.id == "C3.minimum").expect("C3")
    };
    let strict = c3("z1^2 + z1*z2^2 + z2^4");
    assert_eq!(strict.verdict, Verdict::Holds, "{}", strict.detail);
    assert_eq!(strict.condition, "∇H(0) = 0 and 0 is the strict minimum of H (∇²H(0) singular)");
    assert!(strict.detail.contains("ε = ") && strict.detail.contains("z2^4"), "{}", strict.detail);
    let flat = c3("z1^2 + 2*z1*z2^2 + z2^4");
    assert_eq!(flat.verdict, Verdict::Fails, "{}", flat.detail);
}
