//! Test helpers: a tiny parser for expanded polynomials written by hand, and
//! the builder of the order-3 (nonholonomic integrator) certificate.
//!
//! Everything in `order3` is derived by hand, not computed by the crate:
//!
//! - plant ż1 = u1, ż2 = u2, ż3 = z2·u1, so S = [[1,0],[0,1],[z2,0]] and the
//!   annihilator A = (z2, 0, −1)ᵀ (AᵀS = 0);
//! - H = ½(z1² + z2² + z3²), Hs = ½(z1² + z2²) − β;
//! - J = [[0,−z3,0],[z3,0,0],[0,0,0]], R = diag(0, γ·Hs, z2²),
//!   R_ℓ = diag(0, γ·Hs) on x_ℓ = (z1, z2);
//! - (J − R)∇H = (−z2·z3, z1·z3 − γ·Hs·z2, −z2²·z3) = S·u for
//!   u = (−z2·z3, z1·z3 − γ·Hs·z2);
//! - (SᵀS)⁻¹ = diag(1/(1 + z2²), 1);
//! - V = ½Hs² + ½z3², ∇V = (Hs·z1, Hs·z2, z3), and
//!   ∇Vᵀ(J − R)∇H = −z2²·(z3² + γ·Hs²) = −Q;
//! - Q = γ·(z2·Hs)² + (z2·z3)², det(SᵀS) = 1 + z2²,
//!   (R_ℓ + R_ℓᵀ)·Hs = diag(0, 2γ·Hs²), S·Sᵀ = s₁s₁ᵀ + s₂s₂ᵀ;
//! - at z = 0, γ = 1, β = 1: R[1,1] = γ·Hs = −1 < 0 (R is not PSD: EPD pumps).
#![allow(dead_code)]

use serde_json::{Value, json};

/// The ring variables of the order-3 certificate.
pub const VARS: [&str; 5] = ["z1", "z2", "z3", "gamma", "beta"];

/// Parses a sum of monomials such as `3/2*z1^2*z3 - gamma*z2 + 1` (no
/// parentheses) into `{"terms": [...]}` over `vars`.
pub fn poly_in(vars: &[&str], s: &str) -> Value {
    let s: String = s.chars().filter(|c| !c.is_whitespace()).collect();
    let mut monomials = Vec::new();
    let mut current = String::new();
    for (i, c) in s.chars().enumerate() {
        if (c == '+' || c == '-') && i > 0 {
            monomials.push(std::mem::take(&mut current));
        }
        current.push(c);
    }
    monomials.push(current);
    let mut terms = Vec::new();
    for m in monomials {
        let (negative, body) = match m.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, m.strip_prefix('+').unwrap_or(&m)),
        };
        let mut coef = "1".to_string();
        let mut exps = vec![0u32; vars.len()];
        for factor in body.split('*') {
            if factor.starts_with(|c: char| c.is_ascii_digit()) {
                coef = factor.to_string();
                continue;
            }
            let (name, e) = factor.split_once('^').unwrap_or((factor, "1"));
            let i = vars.iter().position(|v| *v == name).unwrap_or_else(|| panic!("unknown variable {name}"));
            exps[i] += e.parse::<u32>().unwrap();
        }
        if coef == "0" {
            continue;
        }
        let coef = if negative { format!("-{coef}") } else { coef };
        terms.push(json!([coef, exps]));
    }
    json!({ "terms": terms })
}

/// `poly_in` over the order-3 variables.
pub fn p(s: &str) -> Value {
    poly_in(&VARS, s)
}

/// A matrix object from hand-written entries.
pub fn matrix(rows: usize, cols: usize, entries: &[&str]) -> Value {
    assert_eq!(entries.len(), rows * cols);
    json!({ "rows": rows, "cols": cols, "entries": entries.iter().map(|e| p(e)).collect::<Vec<_>>() })
}

fn r(name: &str) -> Value {
    json!({ "ref": name })
}

fn var(name: &str) -> Value {
    json!({ "var": name })
}

fn sq(e: Value) -> Value {
    json!({ "pow": [e, 2] })
}

/// The SHA-256 of a file, as lowercase hex.
pub fn sha256_of(path: &std::path::Path) -> String {
    use sha2::Digest;
    let bytes = std::fs::read(path).unwrap();
    sha2::Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// The directory of the fixtures.
pub fn fixtures() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures")
}

const GAMMA_HS: &str = "1/2*gamma*z1^2 + 1/2*gamma*z2^2 - gamma*beta";

fn objects() -> Value {
    let kinv = json!({ "rows": 2, "cols": 2, "entries": [
        { "num": p("1"), "den": p("1 + z2^2") }, p("0"), p("0"), p("1") ] });
    json!({
        "H": matrix(1, 1, &["1/2*z1^2 + 1/2*z2^2 + 1/2*z3^2"]),
        "Hs": matrix(1, 1, &["1/2*z1^2 + 1/2*z2^2 - beta"]),
        "S": matrix(3, 2, &["1", "0", "0", "1", "z2", "0"]),
        "A": matrix(3, 1, &["z2", "0", "-1"]),
        "J": matrix(3, 3, &["0", "-z3", "0", "z3", "0", "0", "0", "0", "0"]),
        "R": matrix(3, 3, &["0", "0", "0", "0", GAMMA_HS, "0", "0", "0", "z2^2"]),
        "Rl": matrix(2, 2, &["0", "0", "0", GAMMA_HS]),
        "u": matrix(2, 1, &["-z2*z3", "z1*z3 - 1/2*gamma*z1^2*z2 - 1/2*gamma*z2^3 + gamma*beta*z2"]),
        "Kinv": kinv,
        "I2": matrix(2, 2, &["1", "0", "0", "1"]),
        "V": matrix(1, 1, &["1/8*z1^4 + 1/4*z1^2*z2^2 + 1/8*z2^4 - 1/2*beta*z1^2 - 1/2*beta*z2^2 + 1/2*beta^2 + 1/2*z3^2"]),
        "Q": matrix(1, 1, &["z2^2*z3^2 + 1/4*gamma*z1^4*z2^2 + 1/2*gamma*z1^2*z2^4 + 1/4*gamma*z2^6 - gamma*beta*z1^2*z2^2 - gamma*beta*z2^4 + gamma*beta^2*z2^2"]),
    })
}

fn identity(id: &str, expr: Value, equals: Option<Value>) -> Value {
    let mut st = json!({ "id": id, "kind": "identity", "expr": expr });
    if let Some(e) = equals {
        st["equals"] = e;
    }
    st
}

fn sos(weight: &str, multiplier: &[&str], square: &str) -> Value {
    json!({ "weight": weight, "multiplier": multiplier, "square": p(square) })
}

fn statements() -> Vec<Value> {
    let z = ["z1", "z2", "z3"];
    let grad_h = json!({ "grad": r("H"), "wrt": z });
    let grad_v = json!({ "grad": r("V"), "wrt": z });
    let jr = json!({ "sub": [r("J"), r("R")] });
    let st = json!({ "transpose": r("S") });
    let half = json!({ "const": "1/2" });
    let g = json!({ "mul": [st, r("S")] });
    let at = |i: usize, j: usize| json!({ "entry": [g, i, j] });
    let one = json!({ "expr": { "const": "1" }, "sos": [sos("1", &[], "1")] });
    let lets = [
        ("t0", "mul", vec!["z2", "z3"]),
        ("u1", "neg", vec!["t0"]),
        ("t1", "pow", vec!["z1", "2"]),
        ("t2", "mul", vec!["z2", "z2"]),
        ("t3", "add", vec!["t1", "t2"]),
        ("t4", "div", vec!["t3", "2"]),
        ("hs", "sub", vec!["t4", "beta"]),
        ("t5", "mul", vec!["gamma", "hs", "z2"]),
        ("t6", "mul", vec!["z1", "z3"]),
        ("u2", "sub", vec!["t6", "t5"]),
    ];
    let program: Vec<Value> = lets.iter().map(|(l, op, args)| json!({ "let": l, "op": op, "args": args })).collect();
    vec![
        identity("identity.annihilator", json!({ "mul": [{ "transpose": r("A") }, r("S")] }), None),
        identity(
            "identity.hs",
            r("Hs"),
            Some(json!({ "sub": [
            { "mul": [half, { "add": [sq(var("z1")), sq(var("z2"))] }] }, var("beta")] })),
        ),
        identity(
            "identity.v",
            r("V"),
            Some(json!({ "add": [
            { "mul": [half, sq(r("Hs"))] }, { "mul": [half, sq(var("z3"))] }] })),
        ),
        identity(
            "identity.q",
            r("Q"),
            Some(json!({ "mul": [sq(var("z2")), { "add": [
            sq(var("z3")), { "mul": [var("gamma"), sq(r("Hs"))] }] }] })),
        ),
        json!({ "id": "skew.J", "kind": "skew", "expr": r("J") }),
        json!({ "id": "symmetric.R", "kind": "symmetric", "expr": r("R") }),
        identity("identity.kinv", json!({ "mul": [r("Kinv"), st, r("S")] }), Some(r("I2"))),
        identity("identity.law", json!({ "mul": [r("Kinv"), st, jr, grad_h] }), Some(r("u"))),
        identity("identity.matching", json!({ "mul": [r("S"), r("u")] }), Some(json!({ "mul": [jr, grad_h] }))),
        identity("identity.pde", json!({ "mul": [{ "transpose": r("A") }, jr, grad_h] }), None),
        identity(
            "identity.dotv",
            json!({ "mul": [{ "transpose": grad_v }, jr, grad_h] }),
            Some(json!({ "neg": r("Q") })),
        ),
        json!({ "id": "nonnegative.Q", "kind": "nonnegative", "expr": r("Q"), "sos": [
            sos("1", &["gamma"], "1/2*z1^2*z2 + 1/2*z2^3 - beta*z2"), sos("1", &[], "z2*z3")] }),
        json!({ "id": "positive.det", "kind": "positive",
            "expr": { "sub": [{ "mul": [at(0, 0), at(1, 1)] }, { "mul": [at(0, 1), at(1, 0)] }] },
            "sos": [sos("1", &[], "1"), sos("1", &[], "z2")] }),
        json!({ "id": "psd.epd", "kind": "psd",
            "expr": { "mul": [{ "add": [r("Rl"), { "transpose": r("Rl") }] }, r("Hs")] },
            "ldl": [{ "weight": {
                "expr": { "mul": [{ "const": "2" }, var("gamma"), sq(r("Hs"))] },
                "sos": [sos("2", &["gamma"], "1/2*z1^2 + 1/2*z2^2 - beta")] },
                "vector": [p("0"), p("1")] }] }),
        json!({ "id": "psd.gram", "kind": "psd", "expr": { "mul": [r("S"), st] },
            "ldl": [{ "weight": one, "vector": [p("1"), p("0"), p("z2")] },
                    { "weight": one, "vector": [p("0"), p("1"), p("0")] }] }),
        json!({ "id": "counterexample.R", "kind": "counterexample", "expr": { "entry": [r("R"), 1, 1] },
            "point": { "z1": "0", "z2": "0", "z3": "0", "gamma": "1", "beta": "1" }, "claim": "nonnegative" }),
        json!({ "id": "program.u", "kind": "program", "program": program,
            "outputs": { "u1": "u1", "u2": "u2" },
            "equals": { "u1": { "entry": [r("u"), 0, 0] }, "u2": { "entry": [r("u"), 1, 0] } } }),
    ]
}

/// The order-3 certificate, binding `epd_order3.rs` by its current hash.
pub fn order3() -> Value {
    json!({
        "schema": "epd-certificate/1",
        "input": { "kind": "order", "order": 3 },
        "variables": VARS,
        "assumptions": [
            { "variable": "gamma", "sign": "positive" },
            { "variable": "beta", "sign": "nonnegative" }
        ],
        "objects": objects(),
        "statements": statements(),
        "files": [{ "path": "epd_order3.rs", "sha256": sha256_of(&fixtures().join("epd_order3.rs")) }],
    })
}

/// The certificate as the fixture file's text.
pub fn order3_text() -> String {
    let mut out = String::new();
    pretty(&order3(), 0, &mut out);
    out + "\n"
}

/// Keys in reading order (serde_json's maps are sorted alphabetically).
const KEY_ORDER: [&str; 23] = [
    "schema",
    "input",
    "variables",
    "assumptions",
    "trig",
    "objects",
    "statements",
    "files",
    "id",
    "kind",
    "expr",
    "rows",
    "cols",
    "variable",
    "num",
    "weight",
    "multiplier",
    "let",
    "op",
    "program",
    "outputs",
    "path",
    "claim",
];

fn ordered(m: &serde_json::Map<String, Value>) -> Vec<(&String, &Value)> {
    let mut kv: Vec<_> = m.iter().collect();
    kv.sort_by_key(|(k, _)| (KEY_ORDER.iter().position(|o| o == k).unwrap_or(KEY_ORDER.len()), k.to_string()));
    kv
}

/// One line, keys in reading order.
fn compact(v: &Value) -> String {
    match v {
        Value::Object(m) => {
            let items: Vec<String> = ordered(m).iter().map(|(k, x)| format!("{k:?}: {}", compact(x))).collect();
            format!("{{ {} }}", items.join(", "))
        }
        Value::Array(a) => format!("[{}]", a.iter().map(compact).collect::<Vec<_>>().join(", ")),
        _ => v.to_string(),
    }
}

/// Indented JSON whose short values stay on one line.
fn pretty(v: &Value, indent: usize, out: &mut String) {
    let one_line = compact(v);
    if one_line.len() + indent <= 100 {
        out.push_str(&one_line);
        return;
    }
    let pad = " ".repeat(indent + 2);
    let (open, close, items): (&str, &str, Vec<(Option<&String>, &Value)>) = match v {
        Value::Object(m) => ("{", "}", ordered(m).into_iter().map(|(k, x)| (Some(k), x)).collect()),
        Value::Array(a) => ("[", "]", a.iter().map(|x| (None, x)).collect()),
        _ => unreachable!("scalars are short"),
    };
    out.push_str(open);
    for (i, (k, x)) in items.iter().enumerate() {
        out.push_str(if i == 0 { "\n" } else { ",\n" });
        out.push_str(&pad);
        if let Some(k) = k {
            out.push_str(&format!("{k:?}: "));
        }
        pretty(x, indent + 2, out);
    }
    out.push_str(&format!("\n{}{close}", " ".repeat(indent)));
}
