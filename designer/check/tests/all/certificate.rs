//! The order-3 certificate, its tamper corpus, malformed inputs, size
//! limits, and small certificates for the trig normal form.

use super::common;

use std::path::{Path, PathBuf};

use designer_check::{Error, Report, check, check_file, parse};
use serde_json::{Value, json};

fn run(v: &Value, base: &Path) -> Result<Report, Error> {
    check(&parse(&serde_json::to_string(v).unwrap())?, base)
}

fn fixture() -> Value {
    serde_json::from_str(&std::fs::read_to_string(common::fixtures().join("order3.json")).unwrap()).unwrap()
}

/// A fresh directory under cargo's temporary directory for integration tests.
fn temp_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn fixture_is_what_the_builder_makes() {
    let path = common::fixtures().join("order3.json");
    let built = common::order3_text();
    if std::env::var_os("UPDATE_FIXTURES").is_some() {
        std::fs::write(&path, &built).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap();
    assert!(on_disk == built, "tests/fixtures/order3.json is stale: rerun with UPDATE_FIXTURES=1");
}

#[test]
fn the_order3_certificate_holds() {
    let report = check_file(&common::fixtures().join("order3.json")).unwrap();
    assert_eq!(report, Report { statements: 17, files: 1, refutations: 1 });
}

/// Where a tampered certificate must be rejected.
#[derive(Debug)]
enum Expect {
    Statement(&'static str),
    File,
    Malformed,
}

fn set(v: &mut Value, pointer: &str, new: Value) {
    *v.pointer_mut(pointer).unwrap_or_else(|| panic!("no {pointer}")) = new;
}

fn remove(v: &mut Value, pointer: &str, index: usize) {
    v.pointer_mut(pointer).and_then(Value::as_array_mut).unwrap_or_else(|| panic!("no {pointer}")).remove(index);
}

fn statement_index(v: &Value, id: &str) -> usize {
    v["statements"].as_array().unwrap().iter().position(|s| s["id"] == id).unwrap()
}

type Tamper = (&'static str, fn(&mut Value), Expect);

fn corpus() -> Vec<Tamper> {
    use Expect::*;
    fn st(v: &Value, id: &str, rest: &str) -> String {
        format!("/statements/{}{rest}", statement_index(v, id))
    }
    vec![
        ("a coefficient of u", |v| set(v, "/objects/u/entries/1/terms/1/0", json!("-1/3")), Statement("identity.law")),
        ("an exponent in J", |v| set(v, "/objects/J/entries/3/terms/0/1/2", json!(2)), Statement("skew.J")),
        ("a term of Q dropped", |v| remove(v, "/objects/Q/entries/0/terms", 0), Statement("identity.q")),
        (
            "a denominator of Kinv",
            |v| set(v, "/objects/Kinv/entries/0/den/terms/1/0", json!("2")),
            Statement("identity.kinv"),
        ),
        ("an entry of R", |v| set(v, "/objects/R/entries/8/terms/0/1/1", json!(3)), Statement("identity.law")),
        (
            "a witness weight made negative",
            |v| {
                let p = st(v, "nonnegative.Q", "/sos/1/weight");
                set(v, &p, json!("-1"))
            },
            Statement("nonnegative.Q"),
        ),
        (
            "a witness weight changed",
            |v| {
                let p = st(v, "nonnegative.Q", "/sos/1/weight");
                set(v, &p, json!("2"))
            },
            Statement("nonnegative.Q"),
        ),
        (
            "a square's coefficient",
            |v| {
                let p = st(v, "nonnegative.Q", "/sos/0/square/terms/0/0");
                set(v, &p, json!("1/3"))
            },
            Statement("nonnegative.Q"),
        ),
        (
            "a multiplier dropped",
            |v| {
                let p = st(v, "nonnegative.Q", "/sos/0/multiplier");
                set(v, &p, json!([]))
            },
            Statement("nonnegative.Q"),
        ),
        (
            "the positive constant term zeroed",
            |v| {
                let p = st(v, "positive.det", "/sos/0/weight");
                set(v, &p, json!("0"))
            },
            Statement("positive.det"),
        ),
        (
            "an LDL vector entry",
            |v| {
                let p = st(v, "psd.gram", "/ldl/0/vector/2/terms/0/0");
                set(v, &p, json!("2"))
            },
            Statement("psd.gram"),
        ),
        (
            "an LDL weight's witness",
            |v| {
                let p = st(v, "psd.epd", "/ldl/0/weight/sos/0/weight");
                set(v, &p, json!("1"))
            },
            Statement("psd.epd"),
        ),
        (
            "an LDL weight made negative",
            |v| {
                let p = st(v, "psd.epd", "/ldl/0/weight/expr/mul/0/const");
                set(v, &p, json!("-2"))
            },
            Statement("psd.epd"),
        ),
        (
            "a program op",
            |v| {
                let p = st(v, "program.u", "/program/0/op");
                set(v, &p, json!("add"))
            },
            Statement("program.u"),
        ),
        (
            "a program literal",
            |v| {
                let p = st(v, "program.u", "/program/5/args/1");
                set(v, &p, json!("3"))
            },
            Statement("program.u"),
        ),
        (
            "a program output swapped",
            |v| {
                let p = st(v, "program.u", "/outputs/u1");
                set(v, &p, json!("t0"))
            },
            Statement("program.u"),
        ),
        (
            "the counterexample point",
            |v| {
                let p = st(v, "counterexample.R", "/point/beta");
                set(v, &p, json!("0"))
            },
            Statement("counterexample.R"),
        ),
        (
            "the counterexample point off the assumptions",
            |v| {
                let p = st(v, "counterexample.R", "/point");
                set(v, &p, json!({ "z1": "0", "z2": "0", "gamma": "-1", "beta": "-1" }))
            },
            Statement("counterexample.R"),
        ),
        (
            "the counterexample point incomplete",
            |v| {
                let p = st(v, "counterexample.R", "/point");
                set(v, &p, json!({ "z1": "0", "gamma": "1", "beta": "1" }))
            },
            Statement("counterexample.R"),
        ),
        ("the assumption on gamma removed", |v| remove(v, "/assumptions", 0), Statement("nonnegative.Q")),
        (
            "a hash hex digit",
            |v| {
                let h = v["files"][0]["sha256"].as_str().unwrap().to_string();
                let flipped = if h.starts_with('0') { "1" } else { "0" };
                set(v, "/files/0/sha256", json!(format!("{flipped}{}", &h[1..])))
            },
            File,
        ),
        ("a bound file renamed", |v| set(v, "/files/0/path", json!("missing.rs")), File),
        ("an exponent vector's length", |v| set(v, "/objects/H/entries/0/terms/0/1", json!([2, 0, 0, 0])), Malformed),
        ("an unknown object", |v| set(v, "/statements/0/expr/mul/1/ref", json!("T")), Malformed),
        ("a dimension mismatch", |v| set(v, "/statements/0/expr/mul/1/ref", json!("u")), Malformed),
        ("a bad rational", |v| set(v, "/objects/H/entries/0/terms/0/0", json!("1/0")), Malformed),
        ("a zero denominator", |v| set(v, "/objects/Kinv/entries/0/den", json!({ "terms": [] })), Malformed),
        ("an unknown schema", |v| set(v, "/schema", json!("epd-certificate/2")), Malformed),
        ("an unknown statement kind", |v| set(v, "/statements/4/kind", json!("antisymmetric")), Malformed),
        ("a misspelt field", |v| v["statements"][4]["exprs"] = json!(1), Malformed),
        ("a repeated statement id", |v| set(v, "/statements/1/id", json!("identity.annihilator")), Malformed),
        ("an exponent beyond the limit", |v| set(v, "/objects/H/entries/0/terms/0/1/0", json!(100_000)), Malformed),
    ]
}

#[test]
fn every_tamper_is_rejected_and_named() {
    let base = common::fixtures();
    let good = fixture();
    assert!(run(&good, &base).is_ok());
    for (what, tamper, expect) in corpus() {
        let mut v = good.clone();
        tamper(&mut v);
        let got = run(&v, &base);
        match (&expect, &got) {
            (Expect::Statement(id), Err(Error::Fails { statement, .. })) if statement == id => {}
            (Expect::File, Err(Error::FileFails { path, .. }))
                if Some(path.as_str()) == v["files"][0]["path"].as_str() => {}
            (Expect::Malformed, Err(Error::Malformed(_))) => {}
            _ => panic!("tampering with {what}: expected {expect:?}, got {got:?}"),
        }
        eprintln!("{what}: {}", got.as_ref().unwrap_err());
        let code = got.unwrap_err().exit_code();
        assert_eq!(code, if matches!(expect, Expect::Malformed) { 2 } else { 1 }, "{what}");
    }
}

#[test]
fn one_byte_of_the_bound_file_is_noticed() {
    let dir = temp_dir("byte-tamper");
    let mut code = std::fs::read(common::fixtures().join("epd_order3.rs")).unwrap();
    std::fs::copy(common::fixtures().join("order3.json"), dir.join("order3.json")).unwrap();
    std::fs::write(dir.join("epd_order3.rs"), &code).unwrap();
    assert!(check_file(&dir.join("order3.json")).is_ok());
    code[10] ^= 1;
    std::fs::write(dir.join("epd_order3.rs"), &code).unwrap();
    let err = check_file(&dir.join("order3.json")).unwrap_err();
    assert_eq!(err, Error::FileFails { path: "epd_order3.rs".into(), reason: "sha256 mismatch".into() });
    assert_eq!(err.to_string(), "file epd_order3.rs: sha256 mismatch");
}

#[test]
fn reasons_say_what_is_wrong() {
    let base = common::fixtures();
    let mut v = fixture();
    remove(&mut v, "/assumptions", 0);
    let err = run(&v, &base).unwrap_err().to_string();
    assert_eq!(err, "statement nonnegative.Q: sos term 0: multiplier gamma has no sign assumption");
    let mut v = fixture();
    set(&mut v, "/objects/J/entries/3/terms/0/1/2", json!(2));
    let err = run(&v, &base).unwrap_err().to_string();
    assert_eq!(err, "statement skew.J: entry (0,1) of E + Eᵀ is not zero: numerator -z3 + z3^2");
}

#[test]
fn malformed_input_beats_an_earlier_failure() {
    let mut v = fixture();
    set(&mut v, "/objects/J/entries/3/terms/0/1/2", json!(2)); // skew.J fails
    let last = v["statements"].as_array().unwrap().len() - 1;
    set(&mut v, &format!("/statements/{last}/outputs/u1"), json!("nowhere"));
    assert!(matches!(run(&v, &common::fixtures()), Err(Error::Malformed(m)) if m.contains("nowhere")));
}

#[test]
fn bad_json_and_missing_files_are_malformed() {
    assert!(matches!(parse("{ not json"), Err(Error::Malformed(m)) if m.starts_with("bad JSON")));
    assert!(matches!(parse("[]"), Err(Error::Malformed(_))));
    assert!(matches!(check_file(Path::new("/nonexistent/cert.json")), Err(Error::Malformed(_))));
}

/// A small certificate over `vars` with the given statements.
fn small(vars: &[&str], trig: Value, objects: Value, statements: Value) -> Value {
    json!({ "schema": "epd-certificate/1", "variables": vars, "trig": trig,
            "assumptions": [{ "variable": "g", "sign": "positive" }, { "variable": "b", "sign": "nonnegative" }],
            "objects": objects, "statements": statements })
}

const SMALL: [&str; 5] = ["x", "c", "s", "g", "b"];

fn sp(s: &str) -> Value {
    common::poly_in(&SMALL, s)
}

fn small_run(statements: Value) -> Result<Report, Error> {
    let objects = json!({ "F": { "rows": 1, "cols": 1, "entries": [sp("1 - c")] },
                          "W": { "rows": 1, "cols": 1, "entries": [{ "num": sp("x"), "den": sp("1 + x^2") }] } });
    run(&small(&SMALL, json!([["c", "s"]]), objects, statements), Path::new("."))
}

#[test]
fn trig_relations_are_used_in_identities_sos_and_points() {
    // An expression has exactly one key.
    let two_keys = json!([{ "id": "e", "kind": "identity", "expr": { "var": "x", "const": "1" } }]);
    assert!(matches!(small_run(two_keys), Err(Error::Malformed(_))));
    let good = json!([
        { "id": "circle", "kind": "identity",
          "expr": { "add": [{ "pow": [{ "var": "c" }, 2] }, { "pow": [{ "var": "s" }, 2] }] }, "equals": { "const": "1" } },
        { "id": "s3", "kind": "identity", "expr": { "pow": [{ "var": "s" }, 3] },
          "equals": { "sub": [{ "var": "s" }, { "mul": [{ "var": "s" }, { "pow": [{ "var": "c" }, 2] }] }] } },
        // 1 - c = ((1 - c)^2 + s^2) / 2 on the circle
        { "id": "one.minus.c", "kind": "nonnegative", "expr": { "ref": "F" },
          "sos": [{ "weight": "1/2", "square": sp("1 - c") }, { "weight": "1/2", "square": sp("s") }] },
        { "id": "c.below.one", "kind": "counterexample", "expr": { "sub": [{ "var": "c" }, { "const": "1" }] },
          "point": { "c": "3/5", "s": "4/5" }, "claim": "nonnegative" },
        { "id": "dW", "kind": "identity", "expr": { "mul": [{ "grad": { "ref": "W" }, "wrt": ["x"] }, { "pow": [{ "var": "x" }, 2] }] },
          "equals": { "mul": [{ "sub": [{ "const": "1" }, { "pow": [{ "var": "x" }, 2] }] }, { "pow": [{ "ref": "W" }, 2] }] } }
    ]);
    // d/dx x/(1+x^2) = (1 - x^2)/(1+x^2)^2, so x^2 W' = (1 - x^2) W^2
    assert_eq!(small_run(good.clone()).unwrap().statements, 5);
    let mut off = good.clone();
    off[3]["point"] = json!({ "c": "1/2", "s": "1/2" });
    assert!(matches!(small_run(off), Err(Error::Fails { statement, .. }) if statement == "c.below.one"));
    let mut half = good.clone();
    half[3]["point"] = json!({ "c": "3/5" });
    assert!(matches!(small_run(half), Err(Error::Fails { statement, .. }) if statement == "c.below.one"));
    let mut d = good;
    d[4]["expr"]["mul"][0]["wrt"] = json!(["c"]);
    assert!(matches!(small_run(d), Err(Error::Malformed(m)) if m.contains("trig variable")));
}

#[test]
fn sign_witnesses_need_polynomials_and_strict_terms() {
    // x^2 + b = x^2 + b*1^2 is nonnegative but not provably positive: b may be 0.
    let weak = json!([{ "id": "p", "kind": "positive", "expr": { "add": [{ "pow": [{ "var": "x" }, 2] }, { "var": "b" }] },
        "sos": [{ "weight": "1", "square": sp("x") }, { "weight": "1", "multiplier": ["b"], "square": sp("1") }] }]);
    let err = small_run(weak.clone()).unwrap_err();
    assert!(
        matches!(&err, Error::Fails { statement, reason } if statement == "p" && reason.contains("strictly positive")),
        "{err}"
    );
    let mut strong = weak.clone();
    strong[0]["expr"]["add"][1]["var"] = json!("g");
    strong[0]["sos"][1]["multiplier"] = json!(["g"]);
    assert!(small_run(strong).is_ok());
    let mut nonneg = weak;
    nonneg[0]["kind"] = json!("nonnegative");
    assert!(small_run(nonneg).is_ok());
    // A rational function with a nonconstant denominator is not accepted.
    let rational = json!([{ "id": "w", "kind": "nonnegative", "expr": { "ref": "W" }, "sos": [] }]);
    assert!(matches!(small_run(rational), Err(Error::Fails { reason, .. }) if reason.contains("not a polynomial")));
    // A counterexample whose claim actually holds there is refused; a pole is refused.
    let pos = json!([{ "id": "c", "kind": "counterexample", "expr": { "var": "g" }, "point": { "g": "1/2" }, "claim": "positive" }]);
    assert!(matches!(small_run(pos), Err(Error::Fails { .. })));
    let zero = json!([{ "id": "c", "kind": "counterexample", "expr": { "var": "b" }, "point": { "b": "0" }, "claim": "positive" }]);
    assert!(small_run(zero).is_ok());
}

#[test]
fn programs_refuse_division_by_zero_and_unbound_names() {
    let prog = |lets: Value| {
        json!([{ "id": "prog", "kind": "program", "program": lets,
        "outputs": { "y": "t1" }, "equals": { "y": { "const": "1" } } }])
    };
    let ok = prog(
        json!([{ "let": "t0", "op": "add", "args": ["x", "1"] }, { "let": "t1", "op": "div", "args": ["t0", "t0"] }]),
    );
    assert!(small_run(ok).is_ok());
    let by_zero = prog(
        json!([{ "let": "t0", "op": "sub", "args": ["x", "x"] }, { "let": "t1", "op": "div", "args": ["x", "t0"] }]),
    );
    assert!(matches!(small_run(by_zero), Err(Error::Fails { reason, .. }) if reason.contains("division by zero")));
    let unbound = prog(json!([{ "let": "t1", "op": "mul", "args": ["x", "t9"] }]));
    assert!(matches!(small_run(unbound), Err(Error::Malformed(_))));
    let rebind =
        prog(json!([{ "let": "x", "op": "neg", "args": ["1"] }, { "let": "t1", "op": "neg", "args": ["-1"] }]));
    assert!(matches!(small_run(rebind), Err(Error::Malformed(_))));
}

#[test]
fn size_limits_are_refused_as_malformed() {
    let limit = |objects: Value, statements: Value| {
        let err = run(&small(&SMALL, json!([]), objects, statements), Path::new(".")).unwrap_err();
        assert!(matches!(&err, Error::Malformed(m) if m.contains("limit exceeded")), "{err}");
    };
    let entry = |e: u32| json!({ "rows": 1, "cols": 1, "entries": [{ "terms": [["1", [e, 0, 0, 0, 0]]] }] });
    limit(json!({ "X": entry(100_000) }), json!([]));
    // 6000 + 6000 > 10000 in a product
    limit(
        json!({ "X": entry(6000) }),
        json!([{ "id": "i", "kind": "identity", "expr": { "pow": [{ "ref": "X" }, 2] } }]),
    );
    // 64·64 distinct terms squared is more than 10^7 term products
    let terms: Vec<Value> = (0..64u32).flat_map(|i| (0..64u32).map(move |j| json!(["1", [i, j, 0, 0, 0]]))).collect();
    let wide = json!({ "rows": 1, "cols": 1, "entries": [{ "terms": terms }] });
    limit(json!({ "X": wide }), json!([{ "id": "i", "kind": "identity", "expr": { "pow": [{ "ref": "X" }, 2] } }]));
    limit(json!({ "X": { "rows": 10_001, "cols": 1, "entries": [] } }), json!([]));
}

/// The pointers of every coefficient and every exponent in `v`.
fn term_slots(v: &Value, here: &str, out: &mut Vec<String>) {
    match v {
        Value::Object(map) => {
            for (k, x) in map {
                if k == "terms" {
                    for (i, t) in x.as_array().unwrap().iter().enumerate() {
                        out.push(format!("{here}/terms/{i}/0"));
                        for j in 0..t[1].as_array().unwrap().len() {
                            out.push(format!("{here}/terms/{i}/1/{j}"));
                        }
                    }
                } else {
                    term_slots(x, &format!("{here}/{k}"), out);
                }
            }
        }
        Value::Array(items) => {
            for (i, x) in items.iter().enumerate() {
                term_slots(x, &format!("{here}/{i}"), out);
            }
        }
        _ => {}
    }
}

#[test]
fn every_coefficient_and_exponent_matters() {
    let good = fixture();
    let mut slots = Vec::new();
    term_slots(&good, "", &mut slots);
    assert!(slots.len() > 300, "{}", slots.len());
    for slot in &slots {
        let mut v = good.clone();
        let x = v.pointer_mut(slot).unwrap();
        // a/b becomes a/(10b+1), a becomes 10a+1, e becomes e+1: always another value.
        *x = match x {
            Value::String(c) => json!(format!("{c}1")),
            Value::Number(e) => json!(e.as_u64().unwrap() + 1),
            _ => unreachable!(),
        };
        let got = run(&v, &common::fixtures());
        assert!(matches!(got, Err(Error::Fails { .. })), "changing {slot} gave {got:?}");
    }
}

#[test]
fn a_minimum_needs_a_zero_gradient_and_a_definite_hessian_or_an_even_form() {
    const VARS: [&str; 4] = ["x", "y", "g", "b"];
    let claim = |e: &str| {
        let objects = json!({ "E": { "rows": 1, "cols": 1, "entries": [common::poly_in(&VARS, e)] } });
        let statements = json!([{ "id": "min", "kind": "minimum", "expr": { "ref": "E" }, "state": ["x", "y"] }]);
        run(&small(&VARS, json!([]), objects, statements), Path::new("."))
    };
    let holds = |e: &str| assert!(claim(e).is_ok(), "{e}: {:?}", claim(e));
    let fails = |e: &str, why: &str| {
        let err = claim(e).unwrap_err();
        assert!(
            matches!(&err, Error::Fails { statement, reason } if statement == "min" && reason.contains(why)),
            "{e}: {err}"
        );
    };
    holds("x^2 + x*y + y^2");
    holds("x^2 + y^2 + g*x^3 + b"); // higher terms and the constant may read parameters
    holds("x^4 + y^2"); // singular Hessian, even positive form
    holds("3*x^2*y^2 + x^6 + 1/2*y^4 + g");
    fails("x^2 + 3*x*y + y^2", "neither");
    fails("x^2 + y^2 + x", "degree 1");
    fails("x^2 + y^2 + g*y", "degree 1");
    fails("g*x^2 + y^2", "neither"); // the Hessian reads g, and g is no state coordinate
    fails("x^4 + y^2 - x^2*y^2", "neither");
    fails("x^4 + x^2*y^2", "neither"); // no pure power of y
    fails("-x^2 - y^2", "neither");
    let objects = json!({ "E": { "rows": 1, "cols": 1, "entries": [common::poly_in(&VARS, "x^2")] } });
    let repeated = json!([{ "id": "min", "kind": "minimum", "expr": { "ref": "E" }, "state": ["x", "x"] }]);
    assert!(matches!(run(&small(&VARS, json!([]), objects, repeated), Path::new(".")), Err(Error::Malformed(_))));
    // a state beyond the limit is refused before its Hessian is allocated
    let many: Vec<String> = (0..1001).map(|i| format!("v{i}")).collect();
    let mut names: Vec<&str> = many.iter().map(String::as_str).collect();
    names.extend(["g", "b"]);
    let objects = json!({ "E": { "rows": 1, "cols": 1, "entries": [common::poly_in(&names, "v0^2")] } });
    let wide = json!([{ "id": "min", "kind": "minimum", "expr": { "ref": "E" }, "state": many }]);
    let got = run(&small(&names, json!([]), objects, wide), Path::new("."));
    assert!(matches!(&got, Err(Error::Malformed(m)) if m.contains("limit exceeded")), "{got:?}");
    // θ² + sin θ has no minimum at θ = 0: an angle (or a pair's member) is no state of a minimum
    const ANGLE: [&str; 5] = ["t", "c", "s", "g", "b"];
    let objects = json!({ "E": { "rows": 1, "cols": 1, "entries": [common::poly_in(&ANGLE, "t^2 + s")] } });
    for state in ["t", "c"] {
        let st = json!([{ "id": "min", "kind": "minimum", "expr": { "ref": "E" }, "state": [state] }]);
        let cert = small(&ANGLE, json!([["c", "s", "t"]]), objects.clone(), st);
        assert!(matches!(run(&cert, Path::new(".")), Err(Error::Malformed(_))), "state {state}");
    }
}
