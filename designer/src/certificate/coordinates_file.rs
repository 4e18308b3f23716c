//! The certificate file of a plant given in its own coordinates `z` and
//! designed in `x = φ(z)` (the paper's last remark, `brockett-remark.toml`):
//! the design's file ([`super::file`]) with the plant's own state appended to
//! the ring (the parameters are shared), and what binds the emitted code,
//! which reads `z`, to the design in `x`.
//!
//! | statement | kind | what it states |
//! |---|---|---|
//! | `plant.coordinates.inverse` | identity | `φ(φ⁻¹(x)) = x` |
//! | `plant.coordinates.forward` | identity | `φ⁻¹(φ(z)) = z` |
//! | `plant.original` | identity | `S = (Dφ·S_z)(φ⁻¹(x))`: the design's plant is the given one, in `x` |
//! | `emit.program` | program | the emitted `control`, reading `z`, computes `u(φ(z))` |
//!
//! Objects: `phi` (`φ(z)`, a column), `phi_inv` (`φ⁻¹(x)`), `S_z` (the
//! plant as given), `x_vars` and `z_vars` (the two states as columns).

use serde_json::{Map, Value, json};

use super::file::{identity, matrix, poly, program_statement, widen};
use crate::algebra::{Poly, PolyMatrix, Ring};
use crate::notation::program::Program;
use crate::plant::Plant;

/// `file` extended for `plant`'s change of coordinates, with `program`'s
/// `control` bound to `u(φ(z))`; `file` unchanged for a plant designed in
/// its own coordinates, or when the two states share a name.
pub fn coordinates_certificate(mut file: Value, plant: &Plant, program: Option<&Program>) -> Value {
    let Some(c) = &plant.coordinates else { return file };
    let (ring, original) = (&plant.ring, &c.original);
    let n = ring.nstate();
    let z_names: Vec<String> = (0..n).map(|i| original.name(i).to_string()).collect();
    if z_names.iter().any(|z| ring.names().contains(z)) {
        return file;
    }
    widen(&mut file, 0, n);
    let width = ring.nvars() + n;
    // the original ring's z_i is the file's variable nvars + i; its parameters are the design's
    let in_file = |p: &Poly| original_poly(p, original, ring.nvars(), width);
    let column = |entries: Vec<Value>| json!({ "rows": entries.len(), "cols": 1, "entries": entries });
    let wide = |v: Value| {
        let mut v = v;
        widen(&mut v, 0, n);
        v
    };
    let objects = [
        ("phi", column(c.to_design[..n].iter().map(in_file).collect())),
        ("phi_inv", wide(column(c.to_original[..n].iter().map(|p| poly(p, ring)).collect()))),
        ("S_z", s_original(&c.s_original, original, ring.nvars(), width)),
        ("x_vars", wide(matrix(&PolyMatrix::from_rows((0..n).map(|i| vec![ring.var(i)]).collect(), 1), ring))),
        ("z_vars", column((0..n).map(|i| in_file(&original.var(i))).collect())),
    ];
    let x_names: Vec<&str> = (0..n).map(|i| ring.name(i)).collect();
    let at = |names: &[&str], object: &str| -> Map<String, Value> {
        names
            .iter()
            .enumerate()
            .map(|(i, v)| (v.to_string(), json!({ "entry": [ { "ref": object }, i, 0 ] })))
            .collect()
    };
    let z_refs: Vec<&str> = z_names.iter().map(String::as_str).collect();
    let (to_x, to_z) = (at(&z_refs, "phi_inv"), at(&x_names, "phi"));
    let mut statements = vec![
        identity(
            "plant.coordinates.inverse",
            json!({ "subst": { "ref": "phi" }, "with": to_x }),
            json!({ "ref": "x_vars" }),
        ),
        identity(
            "plant.coordinates.forward",
            json!({ "subst": { "ref": "phi_inv" }, "with": to_z }),
            json!({ "ref": "z_vars" }),
        ),
        identity(
            "plant.original",
            json!({ "subst": { "mul": [ { "jacobian": { "ref": "phi" }, "wrt": z_refs }, { "ref": "S_z" } ] }, "with": to_x }),
            json!({ "ref": "S" }),
        ),
    ];
    let pulled =
        |k: usize| (format!("u{}", k + 1), json!({ "subst": { "entry": [ { "ref": "u" }, k, 0 ] }, "with": to_z }));
    let program = program.and_then(|p| program_statement(p, "control", "emit.program", pulled));
    if let Some(program) = &program {
        statements.push(program.clone());
    }
    let mut variables: Vec<Value> = file["variables"].as_array().cloned().unwrap_or_default();
    variables.extend(z_names.iter().map(|z| json!(z)));
    file["variables"] = json!(variables);
    if let Some(map) = file["objects"].as_object_mut() {
        map.extend(objects.into_iter().map(|(k, v)| (k.to_string(), v)));
    }
    if let Some(list) = file["statements"].as_array_mut() {
        list.extend(statements);
    }
    if program.is_some()
        && let Some(list) = file["input"]["not_carried"].as_array_mut()
    {
        list.retain(|s| s != "emit.program");
    }
    file
}

/// A polynomial of the original ring (`z`, then the parameters) in the
/// file's ring: `z_i` at `offset + i`, the parameters where the design's are.
fn original_poly(p: &Poly, original: &Ring, offset: usize, width: usize) -> Value {
    let n = original.nstate();
    let terms: Vec<Value> = p
        .into_iter()
        .map(|t| {
            let mut e = vec![0u32; width];
            for (v, &x) in t.exponents.iter().enumerate() {
                let at = if v < n { offset + v } else { v };
                e[at] = u32::from(x);
            }
            json!([crate::algebra::to_big(t.coefficient).to_string(), e])
        })
        .collect();
    json!({ "terms": terms })
}

/// `S_z` in the file's ring.
fn s_original(s: &PolyMatrix, original: &Ring, offset: usize, width: usize) -> Value {
    let entries: Vec<Value> = (0..s.rows())
        .flat_map(|i| (0..s.cols()).map(move |j| (i, j)))
        .map(|(i, j)| original_poly(s.get(i, j), original, offset, width))
        .collect();
    json!({ "rows": s.rows(), "cols": s.cols(), "entries": entries })
}
