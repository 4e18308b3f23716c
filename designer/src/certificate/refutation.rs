//! A design that fails, written as a certificate file that proves it fails
//! (`--certificate` on a design whose certificate does not hold): every
//! statement of the file ([`super::file`]) that the separate checker
//! accepts is kept, and every identity, skew or symmetry it rejects is
//! replaced by a `counterexample` of the same id — one entry of the
//! difference and a rational point where it is not zero (claim `zero`).
//! A rejected statement with no such point found (a difference zero at
//! every candidate) is dropped and named under `input.not_carried`. A sign
//! condition the writer had no witness for (`R_0 ⪰ 0`, C2, `Q ≥ 0`, named as
//! not carried) is refuted by a diagonal entry negative at a point (then
//! `e_aᵀ·E·e_a < 0`), or else by a 2×2 principal minor `E_aa·E_bb − E_ab²`
//! negative at one (a semidefinite matrix has none). The refuted ids are `input.refuted`, and
//! `input.verdict` is `"fails"`.
//!
//! The points are small rationals, positive for a variable assumed `> 0`
//! or `≥ 0`: a nonzero polynomial of low degree is nonzero at most of them.
//! The checker decides each one; this module only proposes. The search is
//! bounded: 8 points per candidate, one entry per identity (the one the
//! checker names), the first 16 diagonal entries and the minors of the first
//! 6 rows of a sign condition; each check reads only the objects it names.

use std::path::Path;

use serde_json::{Map, Value, json};

/// How many points are tried per entry.
const POINTS: usize = 8;
/// How many diagonal entries of a sign condition are tried.
const ENTRIES: usize = 16;
/// The 2×2 principal minors tried are those of the first `MINOR_ROWS` rows.
const MINOR_ROWS: usize = 6;

/// `file` with each statement the checker rejects refuted, or named as not carried.
pub fn refute(mut file: Value) -> Value {
    // the candidate points give no angle and lie on no circle: no refutation in a trig ring
    let refutable = file["trig"].as_array().is_none_or(|t| t.is_empty());
    let statements: Vec<Value> = file["statements"].as_array().cloned().unwrap_or_default();
    let (mut kept, mut refuted, mut rejected) = (Vec::new(), Vec::new(), Vec::new());
    for statement in statements {
        let reason = match verdict(&file, &statement) {
            Ok(()) => {
                kept.push(statement);
                continue;
            }
            Err(designer_check::Error::Fails { reason, .. }) => Some(reason),
            Err(_) => None,
        };
        let id = statement["id"].as_str().unwrap_or_default().to_string();
        match reason.filter(|_| refutable).and_then(|reason| counterexample(&file, &statement, &reason)) {
            Some(c) => {
                kept.push(c);
                refuted.push(id);
            }
            None => rejected.push(id),
        }
    }
    let mut not_carried = Vec::new();
    for id in file["input"]["not_carried"].as_array().cloned().unwrap_or_default() {
        let id = id.as_str().unwrap_or_default().to_string();
        let refutation = sign_condition(&id)
            .filter(|_| refutable)
            .and_then(|e| negative_diagonal(&file, &id, &e).or_else(|| negative_minor(&file, &id, &e)));
        match refutation {
            Some(c) => {
                kept.push(c);
                refuted.push(id);
            }
            None => not_carried.push(id),
        }
    }
    not_carried.extend(rejected);
    file["statements"] = json!(kept);
    if let Value::Object(input) = &mut file["input"] {
        input.insert("verdict".into(), json!("fails"));
        input.insert("refuted".into(), json!(refuted));
        input.insert("not_carried".into(), json!(not_carried));
    }
    file
}

/// What the checker says of `file` with `statement` as its only statement,
/// only the objects it names, and no files.
fn verdict(file: &Value, statement: &Value) -> Result<(), designer_check::Error> {
    let mut names = Vec::new();
    named_objects(statement, &mut names);
    let objects: Map<String, Value> = file["objects"]
        .as_object()
        .into_iter()
        .flatten()
        .filter(|(name, _)| names.contains(name))
        .map(|(name, o)| (name.clone(), o.clone()))
        .collect();
    let mut one = Map::new();
    for key in ["schema", "variables", "assumptions", "trig"] {
        if let Some(v) = file.get(key) {
            one.insert(key.to_string(), v.clone());
        }
    }
    one.insert("objects".into(), Value::Object(objects));
    one.insert("statements".into(), json!([statement]));
    let text = Value::Object(one).to_string();
    designer_check::check(&designer_check::parse(&text)?, Path::new(".")).map(|_| ())
}

/// The objects an expression names: `{"ref": name}`, `{"den"|"num": [name, i, j]}`.
fn named_objects(v: &Value, names: &mut Vec<String>) {
    match v {
        Value::Object(map) => {
            for (key, item) in map {
                match (key.as_str(), item) {
                    ("ref", Value::String(name)) => names.push(name.clone()),
                    ("den" | "num", Value::Array(a)) if a.first().is_some_and(Value::is_string) => {
                        names.push(a[0].as_str().unwrap_or_default().to_string());
                    }
                    _ => named_objects(item, names),
                }
            }
        }
        Value::Array(items) => items.iter().for_each(|i| named_objects(i, names)),
        _ => {}
    }
}

/// The matrix a sign condition of the file claims `⪰ 0` (or a scalar `≥ 0`).
fn sign_condition(id: &str) -> Option<Value> {
    let r = |name: &str| json!({ "ref": name });
    match id {
        "structure.r_zero_psd" => Some(r("R_zero")),
        "C2.epd" => Some(json!({ "mul": [ { "add": [ r("R_ell"), { "transpose": r("R_ell") } ] }, r("Hs") ] })),
        "identity.dissipation_nonnegative" => Some(r("Q")),
        _ => None,
    }
}

/// A counterexample to `E ⪰ 0`: a diagonal entry negative at a candidate point.
fn negative_diagonal(file: &Value, id: &str, matrix: &Value) -> Option<Value> {
    for a in 0..ENTRIES {
        match negative_at(file, id, &json!({ "entry": [ matrix, a, a ] })) {
            Ok(Some(c)) => return Some(c),
            Ok(None) => {}
            // past the last row
            Err(()) => return None,
        }
    }
    None
}

/// A counterexample to `E ⪰ 0`: a principal minor `E_aa·E_bb − E_ab²`
/// negative at a candidate point.
fn negative_minor(file: &Value, id: &str, matrix: &Value) -> Option<Value> {
    let entry = |i: usize, j: usize| json!({ "entry": [ matrix, i, j ] });
    for b in 1..MINOR_ROWS {
        for a in 0..b {
            let minor = json!({ "sub": [ { "mul": [ entry(a, a), entry(b, b) ] }, { "pow": [ entry(a, b), 2 ] } ] });
            match negative_at(file, id, &minor) {
                Ok(Some(c)) => return Some(c),
                Ok(None) => {}
                // past the last row
                Err(()) => return None,
            }
        }
    }
    None
}

/// A counterexample to `expr ≥ 0` at one of the candidate points: `Ok(None)`
/// when none refutes it, `Err` when `expr` is malformed (an entry past the
/// matrix's last row).
fn negative_at(file: &Value, id: &str, expr: &Value) -> Result<Option<Value>, ()> {
    for k in 0..POINTS {
        let c = json!({ "id": id, "kind": "counterexample", "expr": expr, "point": point(file, k),
                        "claim": "nonnegative" });
        match verdict(file, &c) {
            Ok(()) => return Ok(Some(c)),
            Err(designer_check::Error::Malformed(_)) => return Err(()),
            Err(_) => {}
        }
    }
    Ok(None)
}

/// The difference an identity-like statement claims is zero.
fn difference(statement: &Value) -> Option<Value> {
    let expr = statement.get("expr")?.clone();
    match statement["kind"].as_str()? {
        "identity" => Some(match statement.get("equals") {
            Some(equals) => json!({ "sub": [ expr, equals ] }),
            None => expr,
        }),
        "skew" => Some(json!({ "add": [ expr.clone(), { "transpose": expr } ] })),
        "symmetric" => Some(json!({ "sub": [ expr.clone(), { "transpose": expr } ] })),
        _ => None,
    }
}

/// A counterexample to `statement`, which the checker rejected for
/// `reason`: the entry of its difference that the reason names as the first
/// nonzero one (`entry (i,j) of … is not zero`), at the first candidate
/// point where it is nonzero. Each candidate is one check of one statement,
/// so a refutation costs at most [`POINTS`] checks.
fn counterexample(file: &Value, statement: &Value, reason: &str) -> Option<Value> {
    let d = difference(statement)?;
    let (i, j) = named_entry(reason).unwrap_or((0, 0));
    let entry = json!({ "entry": [ d, i, j ] });
    (0..POINTS).find_map(|k| {
        let c = json!({ "id": statement["id"], "kind": "counterexample", "expr": entry.clone(),
                        "point": point(file, k), "claim": "zero" });
        verdict(file, &c).is_ok().then_some(c)
    })
}

/// `(i, j)` of a reason `entry (i,j) of … is not zero: …`.
fn named_entry(reason: &str) -> Option<(usize, usize)> {
    let rest = reason.split_once("entry (")?.1;
    let (inside, _) = rest.split_once(')')?;
    let (i, j) = inside.split_once(',')?;
    Some((i.trim().parse().ok()?, j.trim().parse().ok()?))
}

/// The `k`-th candidate point: every variable a small rational, positive
/// when it is assumed `> 0` or `≥ 0`.
fn point(file: &Value, k: usize) -> Map<String, Value> {
    const VALUES: [&str; 10] = ["0", "2", "-1", "3", "1/2", "-2", "5", "1/3", "-3/2", "4"];
    const POSITIVE: [&str; 10] = ["1", "2", "3", "1/2", "5", "1/3", "7", "3/2", "4", "2/3"];
    let assumed: Vec<&str> =
        file["assumptions"].as_array().into_iter().flatten().filter_map(|a| a["variable"].as_str()).collect();
    let variables = file["variables"].as_array().into_iter().flatten().filter_map(Value::as_str);
    variables
        .enumerate()
        .map(|(v, name)| {
            let at = (3 * v + 7 * k) % VALUES.len();
            let value = if assumed.contains(&name) { POSITIVE[at] } else { VALUES[at] };
            (name.to_string(), json!(value))
        })
        .collect()
}
