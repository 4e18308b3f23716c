//! The certificate as a file anyone can re-check: `designer … --certificate
//! FILE.json` writes the design's objects as exact term lists over ℚ and each
//! condition as an explicit statement, in the format of the separate checker
//! `designer-check` (`docs/certificate-file.md`, schema `epd-certificate/1`).
//!
//! What the file carries (each statement re-verified by full expansion):
//!
//! | statement | what it states |
//! |---|---|
//! | `structure.partition`, `structure.energy` | `H_ℓ = H_ℓ(x_ℓ)`, `H_0 = H_0(x_0)`, `H = H_ℓ + H_0` |
//! | `structure.j_blocks`, `structure.r_blocks` | `J`, `R` are the embeddings of their blocks (`P_ℓX_ℓP_ℓᵀ + P_0X_0P_0ᵀ`) |
//! | `plant.annihilator` | `AᵀS = 0` |
//! | `structure.j_skew` | `J = −Jᵀ` (the embedding of `J_ℓ` and `J_0`) |
//! | `structure.r_zero_symmetric` | `R_0 = R_0ᵀ` |
//! | `structure.r_zero_psd`, `C2.epd` | `R_0 ⪰ 0`, `(R_ℓ + R_ℓᵀ)·Hs ⪰ 0`, with rank-one witnesses, when the matrix is diagonal with entries `Hs^(2k)·Σ c·params·x^(2b)` |
//! | `C1.matching` | `Aᵀ(J − R)∇H = 0` |
//! | `law.closed_loop` | `S·u = (J − R)∇H` |
//! | `identity.shifted_energy`, `identity.lyapunov` | `Hs = H_ℓ − β`, `V = ½Hs² + H_0` |
//! | `identity.lyapunov_rate` | `∇Vᵀ(J − R)∇H = −Q` |
//! | `identity.dissipation_nonnegative` | `Q ≥ 0`, a sum of squares built from the two witnesses above, when both exist |
//! | `C3.minimum` | `∇H(0) = 0` and `∇²H(0) ≻ 0`, or `H − H(0)` an even positive form with a pure power of every coordinate (decided by the checker from `H`), when `H`'s quadratic part reads no parameter |
//! | `emit.program` | the straight-line program of the emitted `control` equals `u` |
//!
//! and the emitted files with their SHA-256. A condition whose witness this
//! writer cannot build (a non-diagonal damping, a sign proven by the SOS
//! prover; the program of a plant given in other coordinates, which computes
//! `u(φ(z))`) is listed under `input.not_carried`, so a reader sees what the
//! file does not prove. Not carried by any file yet: the cross-check, and robots.

use serde_json::{Value, json};

use crate::algebra::{Assumption, Poly, PolyMatrix, Ring, add, mul, ratio, to_big};
use crate::control_law::ControlLaw;
use crate::design::Design;
use crate::notation::expr::{Node, VarKind};
use crate::notation::program::Program;
use crate::plant::Plant;

/// The schema the checker reads.
pub const SCHEMA: &str = "epd-certificate/1";

/// One term `weight · Π multiplier · square²` of a sum-of-squares witness.
struct Square {
    weight: num_rational::BigRational,
    multiplier: Vec<String>,
    square: Poly,
}

/// The certificate file of a design: `input` (free-form, echoed), the
/// program of the emitted `control` if any, and `files` (name relative to the
/// certificate's directory, SHA-256 in hex).
pub fn certificate_file(
    input: Value,
    plant: &Plant,
    design: &Design,
    law: &ControlLaw,
    program: Option<&Program>,
    files: &[(String, String)],
) -> Value {
    let ring = &plant.ring;
    let n = plant.n();
    let (j, r) = (embed(plant, &design.j_ell, &design.j_zero), embed(plant, &design.r_ell, &design.r_zero));
    let hs = design.shifted_energy();
    let q = design.dissipation_definition(plant);
    let u: Vec<Value> = (0..law.u.len())
        .map(|i| {
            let (num, den) = law.u.component(i);
            if den.is_one() { poly(&num, ring) } else { json!({ "num": poly(&num, ring), "den": poly(&den, ring) }) }
        })
        .collect();
    let states: Vec<&str> = (0..n).map(|i| ring.name(i)).collect();
    let grad = |name: &str| json!({ "grad": { "ref": name }, "wrt": states });
    let field = json!({ "mul": [ { "sub": [ { "ref": "J" }, { "ref": "R" } ] }, grad("H") ] });
    let names = |part: &[usize]| part.iter().map(|&i| ring.name(i)).collect::<Vec<&str>>();
    let (ell, zero) = (names(&plant.partition.ell), names(&plant.partition.zero));
    // X = P_ℓ·X_ℓ·P_ℓᵀ + P_0·X_0·P_0ᵀ: the blocks the conditions are stated on are the matrices of the field
    let embedded = |x: &str| {
        json!({ "add": [
            { "mul": [ { "ref": "P_ell" }, { "ref": format!("{x}_ell") }, { "transpose": { "ref": "P_ell" } } ] },
            { "mul": [ { "ref": "P_zero" }, { "ref": format!("{x}_zero") }, { "transpose": { "ref": "P_zero" } } ] },
        ] })
    };
    let mut statements = vec![
        // H_ℓ reads x_ℓ only, H_0 reads x_0 only (so ∇H is the blocks' gradients):
        // Σ (∂H_ℓ/∂x_0)² + Σ (∂H_0/∂x_ℓ)² = 0
        json!({ "id": "structure.partition", "kind": "identity", "expr": { "add": [
            squared_gradient("H_ell", &zero), squared_gradient("H_zero", &ell), { "const": "0" } ] } }),
        json!({ "id": "structure.energy", "kind": "identity", "expr": { "ref": "H" },
                "equals": { "add": [ { "ref": "H_ell" }, { "ref": "H_zero" } ] } }),
        json!({ "id": "structure.j_blocks", "kind": "identity", "expr": { "ref": "J" }, "equals": embedded("J") }),
        json!({ "id": "structure.r_blocks", "kind": "identity", "expr": { "ref": "R" }, "equals": embedded("R") }),
        json!({ "id": "plant.annihilator", "kind": "identity", "expr": { "mul": [ { "transpose": { "ref": "A" } }, { "ref": "S" } ] } }),
        json!({ "id": "structure.j_skew", "kind": "skew", "expr": { "ref": "J" } }),
        json!({ "id": "structure.r_zero_symmetric", "kind": "symmetric", "expr": { "ref": "R_zero" } }),
        json!({ "id": "C1.matching", "kind": "identity", "expr": { "mul": [ { "transpose": { "ref": "A" } }, field ] } }),
        json!({ "id": "law.closed_loop", "kind": "identity", "expr": { "mul": [ { "ref": "S" }, { "ref": "u" } ] }, "equals": field }),
        json!({ "id": "identity.shifted_energy", "kind": "identity", "expr": { "ref": "Hs" },
                "equals": { "sub": [ { "ref": "H_ell" }, { "ref": "beta_ell" } ] } }),
        json!({ "id": "identity.lyapunov", "kind": "identity", "expr": { "ref": "V" },
                "equals": { "add": [ { "mul": [ { "const": "1/2" }, { "pow": [ { "ref": "Hs" }, 2 ] } ] }, { "ref": "H_zero" } ] } }),
        json!({ "id": "identity.lyapunov_rate", "kind": "identity",
                "expr": { "mul": [ { "transpose": grad("V") }, field ] }, "equals": { "neg": { "ref": "Q" } } }),
    ];
    let mut not_carried = Vec::new();
    // C3: the checker decides it from H alone (no witness), when H's terms of
    // degree 2 in the state read no parameter or H is an even positive form.
    let h = design.total_energy();
    // (not for a strict minimum proven by a sum of squares: the checker has no witness for it)
    let hessian_decides = quadratic_part_is_constant(&h, n) && super::minimum::positive_definite_at_origin(&h, n);
    if hessian_decides || super::minimum::even_positive_form(&h, n).is_some() {
        statements.push(json!({ "id": "C3.minimum", "kind": "minimum", "expr": { "ref": "H" }, "state": states }));
    } else {
        not_carried.push("C3.minimum");
    }
    let zero_expr = json!({ "ref": "R_zero" });
    let zero_witness = psd_witness(&design.r_zero, None, &zero_expr, ring);
    let epd_m = design.r_ell.add(&design.r_ell.transpose());
    let epd_expr =
        json!({ "mul": [ { "add": [ { "ref": "R_ell" }, { "transpose": { "ref": "R_ell" } } ] }, { "ref": "Hs" } ] });
    let epd_witness = psd_witness(&epd_m, Some(&hs), &epd_expr, ring);
    match &zero_witness {
        Some(w) => statements.push(psd("structure.r_zero_psd", zero_expr, w, ring)),
        None => not_carried.push("structure.r_zero_psd"),
    }
    match &epd_witness {
        Some(w) => statements.push(psd("C2.epd", epd_expr, w, ring)),
        None => not_carried.push("C2.epd"),
    }
    match (&zero_witness, &epd_witness) {
        (Some(z), Some(e)) => {
            // Q = ∇H_0ᵀR_0∇H_0 + ½·∇H_ℓᵀ((R_ℓ + R_ℓᵀ)·Hs)∇H_ℓ with each matrix
            // Σ_k w_k·v_k·v_kᵀ: each square of w_k times v_kᵀ∇H.
            let (g0, g) = (design.grad_zero(plant), design.grad_ell(plant));
            let mut sos = Vec::new();
            for (terms, grads, factor) in [(z, &g0, (1, 1)), (e, &g, (1, 2))] {
                for term in terms {
                    let along = term.vector.iter().zip(grads).fold(ring.zero(), |acc, (v, gi)| add(&acc, &mul(v, gi)));
                    for s in &term.squares {
                        let weight = &s.weight * num_rational::BigRational::new(factor.0.into(), factor.1.into());
                        sos.push(Square { weight, multiplier: s.multiplier.clone(), square: mul(&s.square, &along) });
                    }
                }
            }
            statements.push(json!({ "id": "identity.dissipation_nonnegative", "kind": "nonnegative",
                                    "expr": { "ref": "Q" }, "sos": sos_json(&sos, ring) }));
        }
        _ => not_carried.push("identity.dissipation_nonnegative"),
    }
    // The program of a plant given in other coordinates computes u(φ(z)) in
    // those coordinates; binding it needs φ in the file (not written yet).
    if let Some(program) = program.filter(|_| plant.coordinates.is_none()) {
        let law_output = |k: usize| (format!("u{}", k + 1), json!({ "entry": [ { "ref": "u" }, k, 0 ] }));
        if let Some(statement) = program_statement(program, "control", "emit.program", law_output) {
            statements.push(statement);
        } else {
            not_carried.push("emit.program");
        }
    } else if program.is_some() {
        not_carried.push("emit.program");
    }
    let mut input = input;
    if let Value::Object(map) = &mut input {
        map.insert("not_carried".into(), json!(not_carried));
    }
    let objects = json!({
        "S": matrix(&plant.s, ring),
        "A": matrix(&plant.a, ring),
        "J": matrix(&j, ring),
        "R": matrix(&r, ring),
        "J_ell": matrix(&design.j_ell, ring),
        "J_zero": matrix(&design.j_zero, ring),
        "P_ell": matrix(&selection(plant, &plant.partition.ell), ring),
        "P_zero": matrix(&selection(plant, &plant.partition.zero), ring),
        "R_ell": matrix(&design.r_ell, ring),
        "R_zero": matrix(&design.r_zero, ring),
        "H": scalar(&design.total_energy(), ring),
        "H_ell": scalar(&design.h_ell, ring),
        "H_zero": scalar(&design.h_zero, ring),
        "beta_ell": scalar(&design.beta, ring),
        "Hs": scalar(&hs, ring),
        "V": scalar(&design.lyapunov(), ring),
        "Q": scalar(&q, ring),
        "u": { "rows": u.len(), "cols": 1, "entries": u },
    });
    let files: Vec<Value> = files.iter().map(|(path, sha)| json!({ "path": path, "sha256": sha })).collect();
    json!({
        "schema": SCHEMA,
        "input": input,
        "variables": ring.names(),
        "assumptions": assumptions(ring),
        "objects": objects,
        "statements": statements,
        "files": files,
    })
}

fn assumptions(ring: &Ring) -> Vec<Value> {
    ring.parameters()
        .iter()
        .map(|p| {
            let sign = match p.assumption {
                Assumption::Positive => "positive",
                Assumption::Nonnegative => "nonnegative",
            };
            json!({ "variable": p.name, "sign": sign })
        })
        .collect()
}

/// `p` as `{"terms": [[coefficient, exponents], …]}` over the ring's variables.
pub(super) fn poly(p: &Poly, ring: &Ring) -> Value {
    let width = ring.nvars();
    let terms: Vec<Value> = p
        .into_iter()
        .map(|t| {
            let mut e: Vec<u32> = t.exponents.iter().map(|&x| u32::from(x)).collect();
            e.resize(width, 0);
            json!([crate::algebra::to_big(t.coefficient).to_string(), e])
        })
        .collect();
    json!({ "terms": terms })
}

/// The statement `id`: `expr = equals`, an identity.
pub(super) fn identity(id: &str, expr: Value, equals: Value) -> Value {
    json!({ "id": id, "kind": "identity", "expr": expr, "equals": equals })
}

/// Every exponent vector in `v` (each `[coefficient, exponents]` of a
/// `"terms"` list) with `before` zeros put in front and `after` behind: a
/// polynomial of one ring written in a ring that contains it.
pub(super) fn widen(v: &mut Value, before: usize, after: usize) {
    match v {
        Value::Object(map) => {
            for (key, item) in map.iter_mut() {
                match (key.as_str(), item) {
                    ("terms", Value::Array(terms)) => {
                        for term in terms {
                            if let Some(Value::Array(e)) = term.get_mut(1) {
                                let mut wide = vec![json!(0); before];
                                wide.append(e);
                                wide.extend(std::iter::repeat_n(json!(0), after));
                                *e = wide;
                            }
                        }
                    }
                    (_, item) => widen(item, before, after),
                }
            }
        }
        Value::Array(items) => items.iter_mut().for_each(|i| widen(i, before, after)),
        _ => {}
    }
}

fn scalar(p: &Poly, ring: &Ring) -> Value {
    json!({ "rows": 1, "cols": 1, "entries": [poly(p, ring)] })
}

pub(super) fn matrix(m: &PolyMatrix, ring: &Ring) -> Value {
    let entries: Vec<Value> =
        (0..m.rows()).flat_map(|i| (0..m.cols()).map(move |j| (i, j))).map(|(i, j)| poly(m.get(i, j), ring)).collect();
    json!({ "rows": m.rows(), "cols": m.cols(), "entries": entries })
}

/// `∇ᵀX·∇X` over `wrt` (the constant 0 when `wrt` is empty).
fn squared_gradient(x: &str, wrt: &[&str]) -> Value {
    if wrt.is_empty() {
        return json!({ "const": "0" });
    }
    let g = json!({ "grad": { "ref": x }, "wrt": wrt });
    json!({ "mul": [ { "transpose": g.clone() }, g ] })
}

/// `P`, `n × |part|`: column `a` is the unit vector of state `part[a]`.
fn selection(plant: &Plant, part: &[usize]) -> PolyMatrix {
    let n = plant.n();
    let rows = (0..n)
        .map(|i| part.iter().map(|&k| if k == i { plant.ring.rational(1, 1) } else { plant.ring.zero() }).collect())
        .collect();
    PolyMatrix::from_rows(rows, part.len())
}

/// The `n × n` matrix with `ell` block at the indices of `x_ℓ` and `zero` at those of `x_0`.
fn embed(plant: &Plant, ell: &PolyMatrix, zero: &PolyMatrix) -> PolyMatrix {
    let n = plant.n();
    let mut rows = vec![vec![plant.ring.zero(); n]; n];
    for (block, part) in [(ell, &plant.partition.ell), (zero, &plant.partition.zero)] {
        for (a, &i) in part.iter().enumerate() {
            for (b, &k) in part.iter().enumerate() {
                rows[i][k] = block.get(a, b).clone();
            }
        }
    }
    PolyMatrix::from_rows(rows, n)
}

/// One term `w·v·vᵀ` of a `psd` witness: the weight as an expression of
/// the file (an entry of the matrix, scaled), the vector, and the squares
/// that prove `w ≥ 0`.
struct LdlWitness {
    weight: Value,
    vector: Vec<Poly>,
    squares: Vec<Square>,
}

/// `m` (times `factor`) as `Σ w_k·v_k·v_kᵀ` with each `w_k ≥ 0` witnessed,
/// `expr` naming `m·factor` in the file: diagonal `m` entry by entry
/// ([`diagonal_witness`]), or `m = e·C` for one polynomial `e` and a
/// constant symmetric `C` (a Gram damping such as `[[1, −½], [−½, 1]]`), by
/// the exact LDLᵀ of `C`.
fn psd_witness(m: &PolyMatrix, factor: Option<&Poly>, expr: &Value, ring: &Ring) -> Option<Vec<LdlWitness>> {
    diagonal_witness(m, factor, expr, ring).or_else(|| scaled_constant_witness(m, factor, expr, ring))
}

/// For a diagonal `m`, optionally times `factor`: per nonzero diagonal
/// entry `w = (m·factor)_aa`, `v = e_a`, and the terms `c·Π params·square²`
/// of `w` when it is `factor^(2k)`-times-nonnegative-terms (`h^(2k)·Σ c·params·x^(2b)`,
/// every `c > 0`), or, without a factor, a sum of squares found by the
/// prover.
fn diagonal_witness(m: &PolyMatrix, factor: Option<&Poly>, expr: &Value, ring: &Ring) -> Option<Vec<LdlWitness>> {
    let k = m.rows();
    if (0..k).any(|a| (0..k).any(|b| a != b && !m.get(a, b).is_zero())) {
        return None;
    }
    let mut out = Vec::new();
    for a in 0..k {
        let entry = match factor {
            Some(h) => mul(m.get(a, a), h),
            None => m.get(a, a).clone(),
        };
        if entry.is_zero() {
            continue;
        }
        let squares =
            entry_witness(&entry, factor, ring).or_else(|| factor.is_none().then(|| sos_witness(&entry, ring))?)?;
        let vector = (0..k).map(|b| if b == a { ring.rational(1, 1) } else { ring.zero() }).collect();
        out.push(LdlWitness { weight: json!({ "entry": [expr.clone(), a, a] }), vector, squares });
    }
    Some(out)
}

/// `m = e·C` with `e` its first nonzero diagonal entry `m_rr` and `C`
/// constant: `C = L·diag(d)·Lᵀ` exactly, so `m·factor = Σ_k (d_k·(m·factor)_rr)·l_k·l_kᵀ`.
fn scaled_constant_witness(
    m: &PolyMatrix,
    factor: Option<&Poly>,
    expr: &Value,
    ring: &Ring,
) -> Option<Vec<LdlWitness>> {
    use num_rational::BigRational;
    let k = m.rows();
    let r = (0..k).find(|&a| !m.get(a, a).is_zero())?;
    let e = m.get(r, r);
    let c: Vec<Vec<BigRational>> = (0..k)
        .map(|i| (0..k).map(|j| ratio(m.get(i, j), e).map(|c| to_big(&c))).collect::<Option<Vec<_>>>())
        .collect::<Option<_>>()?;
    let designer_sos::LdlOutcome::Psd { l, d } = designer_sos::ldl(&c) else { return None };
    let base = match factor {
        Some(h) => mul(e, h),
        None => e.clone(),
    };
    let mut out = Vec::new();
    for (col, dk) in d.iter().enumerate() {
        if num_traits::Zero::is_zero(dk) {
            continue;
        }
        let weight_poly = mul(&base, &ring.constant(crate::algebra::from_big(dk)));
        let squares = entry_witness(&weight_poly, factor, ring)?;
        let vector = (0..k).map(|i| ring.constant(crate::algebra::from_big(&l[i][col]))).collect();
        let weight = json!({ "mul": [ { "const": dk.to_string() }, { "entry": [expr.clone(), r, r] } ] });
        out.push(LdlWitness { weight, vector, squares });
    }
    Some(out)
}

/// The squares of the sum-of-squares prover's proof that `p ≥ 0` (for
/// every real value of the parameters too), when it finds one.
fn sos_witness(p: &Poly, ring: &Ring) -> Option<Vec<Square>> {
    let designer_sos::Nonnegativity::Proven(proof) =
        designer_sos::prove_nonnegative(&crate::algebra::sign::to_sos(p, ring))
    else {
        return None;
    };
    let squares = proof.squares().into_iter().map(|(weight, q)| {
        let square = q.terms().iter().fold(ring.zero(), |acc, (exps, c)| {
            let e: Vec<u16> = exps.iter().map(|&x| u16::try_from(x).unwrap_or(u16::MAX)).collect();
            add(&acc, &ring.rational(1, 1).monomial(crate::algebra::from_big(c), e))
        });
        Square { weight, multiplier: Vec::new(), square }
    });
    Some(squares.collect())
}

fn entry_witness(p: &Poly, hint: Option<&Poly>, ring: &Ring) -> Option<Vec<Square>> {
    let (k, rest) = match hint {
        Some(h) => {
            let (factors, rest) = crate::algebra::sign::factor_hints(p.clone(), &[("Hs", h)]);
            (factors.first().map_or(0, |f| f.2), rest)
        }
        None => (0, p.clone()),
    };
    if !k.is_multiple_of(2) {
        return None;
    }
    let half_power = match hint {
        Some(h) if k > 0 => (0..k / 2).fold(ring.rational(1, 1), |acc, _| mul(&acc, h)),
        _ => ring.rational(1, 1),
    };
    let nstate = ring.nstate();
    rest.into_iter()
        .map(|t| {
            let c = crate::algebra::to_big(t.coefficient);
            if c <= num_rational::BigRational::from_integer(0.into()) {
                return None;
            }
            let mut half = vec![0u16; ring.nvars()];
            let mut multiplier = Vec::new();
            for (v, &e) in t.exponents.iter().enumerate() {
                if v < nstate {
                    if e % 2 != 0 {
                        return None;
                    }
                    half[v] = e / 2;
                } else {
                    multiplier.extend(std::iter::repeat_n(ring.name(v).to_string(), usize::from(e)));
                }
            }
            let monomial = ring.rational(1, 1).monomial(symbolica::domains::rational::Rational::one(), half);
            Some(Square { weight: c, multiplier, square: mul(&monomial, &half_power) })
        })
        .collect()
}

fn sos_json(squares: &[Square], ring: &Ring) -> Vec<Value> {
    squares
        .iter()
        .map(|s| json!({ "weight": s.weight.to_string(), "multiplier": s.multiplier, "square": poly(&s.square, ring) }))
        .collect()
}

/// A `psd` statement: `expr = Σ_k w_k·v_k·v_kᵀ`, each weight with its witness.
fn psd(id: &str, expr: Value, witness: &[LdlWitness], ring: &Ring) -> Value {
    let ldl: Vec<Value> = witness
        .iter()
        .map(|t| {
            let vector: Vec<Value> = t.vector.iter().map(|v| poly(v, ring)).collect();
            json!({ "weight": { "expr": t.weight, "sos": sos_json(&t.squares, ring) }, "vector": vector })
        })
        .collect();
    json!({ "id": id, "kind": "psd", "expr": expr, "ldl": ldl })
}

/// The emitted function `function` as a straight-line program statement
/// `id`: every node its outputs reach, in id order (children first), named
/// definitions (`hs`) by their root; output `k` is named and equated by
/// `output(k)`. `None` when the program has no such function.
pub(super) fn program_statement(
    program: &Program,
    function: &str,
    id: &str,
    output: impl Fn(usize) -> (String, Value),
) -> Option<Value> {
    let f = program.function(function)?;
    let roots = program.roots(f);
    // the named definitions' nodes first (a `let` of `hs` before its uses), then the rest;
    // within each, id order is children first (the graph is hash-consed bottom-up)
    let definitions: Vec<usize> = roots.iter().copied().filter(|r| !f.outputs.contains(r)).collect();
    let mut ids = program.graph.reachable(&definitions);
    ids.sort_unstable();
    let mut rest: Vec<usize> = program.graph.reachable(&roots).into_iter().filter(|i| !ids.contains(i)).collect();
    rest.sort_unstable();
    ids.extend(rest);
    // `%` is in no variable's name (spec names are identifiers) and in no numeral
    let name_of = |id: usize| format!("%{id}");
    let leaf = |id: usize| -> String {
        match program.graph.node(id) {
            Node::Var(v) => program.vars[v].ident.clone(),
            Node::Const(c) => program.graph.value(c).to_string(),
            _ => name_of(id),
        }
    };
    let arg = |id: usize| -> String {
        if definitions.contains(&id) {
            return name_of(id);
        }
        match program.graph.node(id) {
            Node::Var(v) => match program.vars[v].kind {
                VarKind::Named => {
                    program.definition(v).map_or_else(|| program.vars[v].ident.clone(), |d| name_of(d.root))
                }
                _ => program.vars[v].ident.clone(),
            },
            Node::Const(c) => program.graph.value(c).to_string(),
            _ => name_of(id),
        }
    };
    let mut lets = Vec::new();
    for &id in &ids {
        let (op, args): (&str, Vec<String>) = match program.graph.node(id) {
            // a definition that is a bare variable or constant still gets its `let`
            Node::Var(_) | Node::Const(_) if definitions.contains(&id) => ("add", vec![leaf(id)]),
            Node::Var(_) | Node::Const(_) => continue,
            Node::Add(a, b) => ("add", vec![arg(a), arg(b)]),
            Node::Sub(a, b) => ("sub", vec![arg(a), arg(b)]),
            Node::Mul(a, b) => ("mul", vec![arg(a), arg(b)]),
            Node::Div(a, b) => ("div", vec![arg(a), arg(b)]),
            Node::Neg(a) => ("neg", vec![arg(a)]),
        };
        lets.push(json!({ "let": name_of(id), "op": op, "args": args }));
    }
    let mut outputs = serde_json::Map::new();
    let mut equals = serde_json::Map::new();
    for (k, &root) in f.outputs.iter().enumerate() {
        let (out, expected) = output(k);
        let value = arg(root);
        // an output that is a bare variable or constant gets a `let` of its own
        let bound = if !value.starts_with('%') {
            let name = format!("%out{}", k + 1);
            lets.push(json!({ "let": name, "op": "add", "args": [value] }));
            name
        } else {
            value
        };
        outputs.insert(out.clone(), json!(bound));
        equals.insert(out, expected);
    }
    Some(json!({ "id": id, "kind": "program", "program": lets, "outputs": outputs, "equals": equals }))
}

/// Whether every term of `h` of degree 2 in the `n` state coordinates reads
/// no parameter (then `∇²h(0)` is a rational matrix the checker can decide).
fn quadratic_part_is_constant(h: &Poly, n: usize) -> bool {
    h.into_iter().all(|t| {
        let (state, params) = t.exponents.split_at(n);
        state.iter().map(|&e| u32::from(e)).sum::<u32>() != 2 || params.iter().all(|&e| e == 0)
    })
}
