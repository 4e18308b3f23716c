//! The certificate file (`--certificate`) of real designs, re-checked by the
//! separate checker `designer-check`, which shares nothing with the prover:
//! every sampled chained order and every shipped spec is accepted, and a
//! change of one thing of each kind in a real certificate is rejected, naming
//! the statement (or the file) that no longer holds.

use std::path::{Path, PathBuf};

use designer_check::{Error, check, check_file, parse};
use serde_json::Value;

fn specs() -> PathBuf {
    acceptance::workspace().join("designer").join("specs")
}

/// Emits `config` with a certificate into `dir`; the certificate's path.
fn emit(config: designer::Config, dir: &Path) -> PathBuf {
    let path = dir.join("certificate.json");
    let emission = config.out_dir(dir).certificate(&path).emit().expect("emit");
    assert!(emission.controller.holds(), "{}", emission.controller.name);
    path
}

#[test]
fn the_checker_accepts_the_certificates_of_chained_orders_and_every_shipped_spec() {
    let mut checked = 0;
    for n in [3, 4, 5, 6, 8, 12] {
        let dir = tempfile::tempdir().unwrap();
        let report =
            check_file(&emit(designer::Config::new(n), dir.path())).unwrap_or_else(|e| panic!("order {n}: {e}"));
        assert_eq!((report.statements, report.files), (17, 1), "order {n}: every statement carried, one file bound");
        checked += 1;
    }
    let mut shipped: Vec<PathBuf> = Vec::new();
    for dir in [specs(), specs().join("synth").join("found")] {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") && !path.ends_with("brockett-wrong.toml") {
                shipped.push(path);
            }
        }
    }
    assert!(shipped.len() >= 14, "{shipped:?}");
    for spec in &shipped {
        let dir = tempfile::tempdir().unwrap();
        let path = emit(designer::Config::from_spec(spec), dir.path());
        let report = check_file(&path).unwrap_or_else(|e| panic!("{}: {e}", spec.display()));
        let file: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let not_carried = file["input"]["not_carried"].as_array().unwrap().len();
        // a plant given in its own coordinates adds φ's three statements
        let coordinates = if file["objects"].get("phi").is_some() { 3 } else { 0 };
        assert_eq!(
            report.statements + not_carried,
            17 + coordinates,
            "{}: each statement carried or named as not carried",
            spec.display()
        );
        checked += 1;
    }
    assert!(checked >= 20);
}

#[test]
fn a_plant_in_its_own_coordinates_binds_its_program_through_phi() {
    let dir = tempfile::tempdir().unwrap();
    let path = emit(designer::Config::from_spec(specs().join("brockett-remark.toml")), dir.path());
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let report = check(&parse(&good.to_string()).unwrap(), dir.path()).expect("accepted");
    assert_eq!(report.statements, 20, "every statement carried, emit.program among them");
    assert_eq!(good["input"]["not_carried"], serde_json::json!([]));
    let cases: Vec<(&str, Tamper, &str)> = vec![
        (
            "a coefficient of φ",
            |v| v["objects"]["phi"]["entries"][2]["terms"][0][0] = "1".into(),
            "plant.coordinates.inverse",
        ),
        (
            "a term of φ⁻¹",
            |v| v["objects"]["phi_inv"]["entries"][2]["terms"].as_array_mut().unwrap().truncate(1),
            "plant.coordinates.inverse",
        ),
        (
            "an entry of the given plant",
            |v| v["objects"]["S_z"]["entries"][4]["terms"][0][0] = "1".into(),
            "plant.original",
        ),
        (
            "the program bound to u itself, not u(φ(z))",
            |v| statement(v, "emit.program")["equals"]["u1"] = serde_json::json!({"entry": [{"ref": "u"}, 0, 0]}),
            "emit.program",
        ),
    ];
    rejected(&good, dir.path(), cases);
}

#[test]
fn a_design_that_fails_writes_a_file_that_proves_it_fails() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("certificate.json");
    let config =
        designer::Config::from_spec(specs().join("brockett-wrong.toml")).out_dir(dir.path()).certificate(&path);
    let emission = config.emit().expect("a failing design is no error");
    assert!(!emission.controller.holds());
    let names: Vec<String> =
        std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    assert_eq!(names, ["certificate.json"], "no code, only the certificate");
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let report = check(&parse(&good.to_string()).unwrap(), dir.path()).expect("accepted");
    assert_eq!(report.refutations, 2, "C1 and the closed loop refuted");
    assert_eq!(good["input"]["verdict"], "fails");
    assert_eq!(good["input"]["refuted"], serde_json::json!(["C1.matching", "law.closed_loop"]));
    let c1 = good["statements"].as_array().unwrap().iter().find(|s| s["id"] == "C1.matching").unwrap();
    assert_eq!(c1["kind"], "counterexample");
    let cases: Vec<(&str, Tamper, &str)> = vec![
        // the residual −2·(z1² + z2²)·z3 vanishes at z3 = 0
        (
            "a point where the residual is zero",
            |v| statement(v, "C1.matching")["point"]["z3"] = "0".into(),
            "C1.matching",
        ),
        (
            "a true identity claimed refuted",
            |v| {
                let s = statement(v, "C1.matching");
                s["expr"] = serde_json::json!({"entry": [{"sub": [{"ref": "H"}, {"add": [{"ref": "H_ell"}, {"ref": "H_zero"}]}]}, 0, 0]});
            },
            "C1.matching",
        ),
    ];
    rejected(&good, dir.path(), cases);
}

#[test]
fn a_damping_that_is_not_semidefinite_is_refuted_by_a_negative_entry() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(specs().join("brockett.toml")).unwrap();
    let wrong = text.replace("R_zero = [[\"z1^2 + z2^2\"]]", "R_zero = [[\"z1^2 + z2^2 - 1\"]]");
    assert_ne!(wrong, text, "the edit applies");
    let spec = dir.path().join("negative.toml");
    std::fs::write(&spec, wrong).unwrap();
    let path = dir.path().join("certificate.json");
    let emission = designer::Config::from_spec(&spec).out_dir(dir.path()).certificate(&path).emit().unwrap();
    assert!(!emission.controller.holds());
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let report = check(&parse(&good.to_string()).unwrap(), dir.path()).expect("accepted");
    assert!(report.refutations >= 1);
    let refuted = good["input"]["refuted"].as_array().unwrap();
    assert!(refuted.iter().any(|r| r == "structure.r_zero_psd"), "{refuted:?}");
    let cases: Vec<(&str, Tamper, &str)> = vec![(
        "a point outside the unit disc, where R_0 > 0",
        |v| {
            let p = &mut statement(v, "structure.r_zero_psd")["point"];
            p["z1"] = "1".into();
            p["z2"] = "1".into();
        },
        "structure.r_zero_psd",
    )];
    rejected(&good, dir.path(), cases);
}

#[test]
fn an_indefinite_damping_with_a_nonnegative_diagonal_is_refuted_by_a_minor() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(specs().join("brockett.toml")).unwrap();
    // (R_ℓ + R_ℓᵀ)·Hs = 2γ·Hs²·[[1, 2], [2, 1]]: its diagonal is ≥ 0, its determinant is not
    let wrong = text.replace(
        "[\"gamma*Hs\", \"0\"],\n  [\"0\", \"gamma*Hs\"]",
        "[\"gamma*Hs\", \"2*gamma*Hs\"],\n  [\"2*gamma*Hs\", \"gamma*Hs\"]",
    );
    assert_ne!(wrong, text, "the edit applies");
    let spec = dir.path().join("indefinite.toml");
    std::fs::write(&spec, wrong).unwrap();
    let path = dir.path().join("certificate.json");
    let emission = designer::Config::from_spec(&spec).out_dir(dir.path()).certificate(&path).emit().unwrap();
    assert!(!emission.controller.holds());
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    check(&parse(&good.to_string()).unwrap(), dir.path()).expect("accepted");
    let c2 = good["statements"].as_array().unwrap().iter().find(|s| s["id"] == "C2.epd").expect("C2 refuted");
    assert_eq!(c2["kind"], "counterexample");
    assert!(c2["expr"].get("sub").is_some(), "by a 2×2 minor, not a diagonal entry: {}", c2["expr"]);
}

/// The statements a robot's file adds to the chained law's 17.
const ROBOT_STATEMENTS: [&str; 9] = [
    "robot.chained",
    "robot.inputs",
    "robot.jacobian",
    "robot.jacobian.numerator",
    "robot.pose.heading.x",
    "robot.pose.heading.y",
    "robot.z_of",
    "robot.u_of",
    "robot.closed_loop",
];

#[test]
fn the_checker_accepts_every_robot_certificate_in_rust_and_c() {
    for kind in [designer::RobotKind::Unicycle, designer::RobotKind::Car, designer::RobotKind::CarTrailer] {
        for c in [false, true] {
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("certificate.json");
            let config = designer::Config::robot(kind).out_dir(dir.path()).certificate(&path);
            let holds =
                if c { config.emit_c().unwrap().controller.holds() } else { config.emit().unwrap().controller.holds() };
            assert!(holds, "{kind:?}");
            let report = check_file(&path).unwrap_or_else(|e| panic!("{kind:?}: {e}"));
            assert_eq!(report.files, if c { 8 } else { 1 }, "{kind:?}: the robot's files (and in C the chained law's)");
            let file: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
            let ids: Vec<&str> =
                file["statements"].as_array().unwrap().iter().map(|s| s["id"].as_str().unwrap()).collect();
            for id in ROBOT_STATEMENTS.iter().chain(&["emit.program", "C2.epd", "identity.dissipation_nonnegative"]) {
                assert!(ids.contains(id), "{kind:?}: {id} carried");
            }
            let domain = ids.iter().filter(|i| i.starts_with("robot.denominator.")).count();
            assert_eq!(
                domain > 0,
                kind != designer::RobotKind::Unicycle,
                "{kind:?}: denominators only off the unicycle"
            );
            assert_eq!(ids.contains(&"robot.domain_of"), kind != designer::RobotKind::Unicycle, "{kind:?}");
            let not_carried = file["input"]["not_carried"].as_array().unwrap();
            assert!(not_carried.iter().any(|n| n == "park.kick"), "{kind:?}: the parking mode is named as not carried");
            assert!(
                !not_carried.iter().any(|n| n.as_str().unwrap().starts_with("robot.")),
                "{kind:?}: {not_carried:?}"
            );
        }
    }
}

/// The index of `name` in the file's ring.
fn variable(v: &Value, name: &str) -> usize {
    v["variables"].as_array().unwrap().iter().position(|n| n == name).unwrap_or_else(|| panic!("variable {name}"))
}

#[test]
fn one_change_of_each_kind_in_a_robot_certificate_is_rejected() {
    let dir = tempfile::tempdir().unwrap();
    let path = emit(designer::Config::robot(designer::RobotKind::CarTrailer), dir.path());
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert!(check(&parse(&good.to_string()).unwrap(), dir.path()).is_ok());
    let cases: Vec<(&str, Tamper, &str)> = vec![
        ("a coefficient of z(q)", |v| v["objects"]["Z"]["entries"][0]["terms"][0][0] = "2".into(), "robot.chained"),
        (
            "a term of a vector field",
            |v| {
                let entries = v["objects"]["G"]["entries"].as_array_mut().unwrap();
                entries[0]["terms"].as_array_mut().unwrap().pop();
            },
            "robot.chained",
        ),
        (
            "an angle no longer named (∂/∂θ1 without the chain rule)",
            |v| v["trig"][0].as_array_mut().unwrap().truncate(2),
            "robot.chained",
        ),
        ("an entry of M", |v| v["objects"]["M"]["entries"][3] = serde_json::json!({"terms": []}), "robot.chained"),
        (
            "an entry of the inverse input map",
            |v| {
                let k = variable(v, "w1");
                let width = v["variables"].as_array().unwrap().len();
                let mut e = vec![0; width];
                e[k] = 1;
                v["objects"]["U"]["entries"][0] = serde_json::json!({"terms": [["1", e]]});
            },
            "robot.inputs",
        ),
        (
            "the domain's assumption cos θ1 > 0 dropped",
            |v| v["assumptions"].as_array_mut().unwrap().retain(|a| a["variable"] != "c1"),
            "robot.denominator.1",
        ),
        ("det ∂z/∂q", |v| v["objects"]["det_Jz"]["entries"][0]["num"]["terms"][0][0] = "2".into(), "robot.jacobian"),
        (
            "the heading the pose binds",
            |v| {
                let inputs = &mut statement(v, "robot.pose.heading.x");
                inputs["equals"] = serde_json::json!({"entry": [{"ref": "G"}, 1, 0]});
            },
            "robot.pose.heading.x",
        ),
        (
            "a pose field bound to another value",
            |v| statement(v, "robot.z_of")["inputs"]["cos_theta"] = serde_json::json!({"var": "c1"}),
            "robot.z_of",
        ),
        ("an op of u_of", |v| first_product_summed(v, "robot.u_of"), "robot.u_of"),
        (
            "the composition fed the wrong chained input",
            |v| {
                let with = &mut statement(v, "robot.closed_loop")["expr"]["mul"][2]["with"];
                let w2 = with["w2"].clone();
                with["w1"] = w2;
            },
            "robot.closed_loop",
        ),
    ];
    rejected(&good, dir.path(), cases);
}

/// The first term of the first entry of object `name`.
fn first_term<'a>(v: &'a mut Value, name: &str) -> &'a mut Value {
    &mut v["objects"][name]["entries"][0]["terms"][0]
}

/// `2·c` for a rational literal `a` or `a/b`.
fn double(c: &str) -> String {
    match c.split_once('/') {
        Some((a, b)) => format!("{}/{b}", 2 * a.parse::<i64>().unwrap()),
        None => (2 * c.parse::<i64>().unwrap()).to_string(),
    }
}

fn statement<'a>(v: &'a mut Value, id: &str) -> &'a mut Value {
    let all = v["statements"].as_array_mut().unwrap();
    all.iter_mut().find(|s| s["id"] == id).unwrap_or_else(|| panic!("statement {id}"))
}

/// The first `mul` of program statement `id` made an `add`.
fn first_product_summed(v: &mut Value, id: &str) {
    let lets = statement(v, id)["program"].as_array_mut().unwrap();
    let k = lets.iter().position(|l| l["op"] == "mul").unwrap();
    lets[k]["op"] = "add".into();
}

/// A tamper: what it changes, the change, the statement that must fail.
type Tamper = fn(&mut Value);

/// Each case applied to `good` alone is rejected, naming its statement.
fn rejected(good: &Value, dir: &Path, cases: Vec<(&str, Tamper, &str)>) {
    for (what, tamper, id) in cases {
        let mut v = good.clone();
        tamper(&mut v);
        match check(&parse(&v.to_string()).unwrap_or_else(|e| panic!("{what}: {e}")), dir) {
            Err(Error::Fails { statement, .. }) => assert_eq!(statement, id, "{what}"),
            other => panic!("{what}: expected statement {id} to fail, got {other:?}"),
        }
    }
}

#[test]
fn one_change_of_each_kind_in_a_real_certificate_is_rejected() {
    let dir = tempfile::tempdir().unwrap();
    let path = emit(designer::Config::new(4), dir.path());
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert!(check(&parse(&good.to_string()).unwrap(), dir.path()).is_ok());
    let cases: Vec<(&str, Tamper, &str)> = vec![
        ("a coefficient of Q", |v| first_term(v, "Q")[0] = "7".into(), "identity.lyapunov_rate"),
        ("an exponent of Hs", |v| first_term(v, "Hs")[1][0] = 3.into(), "identity.shifted_energy"),
        (
            "a term of J dropped",
            |v| {
                let entries = v["objects"]["J"]["entries"].as_array_mut().unwrap();
                let k = entries.iter().position(|e| !e["terms"].as_array().unwrap().is_empty()).unwrap();
                entries[k]["terms"].as_array_mut().unwrap().pop();
            },
            "structure.j_blocks",
        ),
        (
            "R_ell doubled with the witnesses of C2",
            |v| {
                // C2 still holds of the doubled R_ell; it is no longer the R of the closed loop
                for e in v["objects"]["R_ell"]["entries"].as_array_mut().unwrap() {
                    for t in e["terms"].as_array_mut().unwrap() {
                        t[0] = double(t[0].as_str().unwrap()).into();
                    }
                }
                for l in statement(v, "C2.epd")["ldl"].as_array_mut().unwrap() {
                    for t in l["weight"]["sos"].as_array_mut().unwrap() {
                        t["weight"] = double(t["weight"].as_str().unwrap()).into();
                    }
                }
            },
            "structure.r_blocks",
        ),
        (
            "an entry of S",
            |v| v["objects"]["S"]["entries"][0] = serde_json::json!({"terms": [["2", [0, 0, 0, 0, 0, 0]]]}),
            "plant.annihilator",
        ),
        ("a component of u", |v| first_term(v, "u")[0] = "3".into(), "law.closed_loop"),
        (
            "C3 claimed of V (its quadratic part reads β)",
            |v| statement(v, "C3.minimum")["expr"] = serde_json::json!({ "ref": "V" }),
            "C3.minimum",
        ),
        (
            "C3 claimed of −H",
            |v| statement(v, "C3.minimum")["expr"] = serde_json::json!({ "neg": { "ref": "H" } }),
            "C3.minimum",
        ),
        (
            "a witness weight of C2",
            |v| statement(v, "C2.epd")["ldl"][0]["weight"]["sos"][0]["weight"] = "5".into(),
            "C2.epd",
        ),
        (
            "a negative witness weight",
            |v| statement(v, "identity.dissipation_nonnegative")["sos"][0]["weight"] = "-1".into(),
            "identity.dissipation_nonnegative",
        ),
        (
            "a square of the SOS of Q",
            |v| statement(v, "identity.dissipation_nonnegative")["sos"][0]["square"]["terms"][0][0] = "2".into(),
            "identity.dissipation_nonnegative",
        ),
        (
            "a multiplier without its assumption",
            |v| v["assumptions"].as_array_mut().unwrap().retain(|a| a["variable"] != "gamma"),
            "C2.epd",
        ),
        ("an op of the program", |v| first_product_summed(v, "emit.program"), "emit.program"),
        (
            "a literal of the program",
            |v| {
                let lets = statement(v, "emit.program")["program"].as_array_mut().unwrap();
                let (k, a) = lets
                    .iter()
                    .enumerate()
                    .find_map(|(k, l)| {
                        l["args"]
                            .as_array()
                            .unwrap()
                            .iter()
                            .position(|a| a.as_str().is_some_and(|s| s.starts_with(|c: char| c.is_ascii_digit())))
                            .map(|a| (k, a))
                    })
                    .expect("a literal");
                lets[k]["args"][a] = "17/3".into();
            },
            "emit.program",
        ),
    ];
    rejected(&good, dir.path(), cases);
    // without the tie of R_ell to R, the doubled R_ell would pass: the tie is what catches it
    let mut v = good.clone();
    for e in v["objects"]["R_ell"]["entries"].as_array_mut().unwrap() {
        for t in e["terms"].as_array_mut().unwrap() {
            t[0] = double(t[0].as_str().unwrap()).into();
        }
    }
    for l in statement(&mut v, "C2.epd")["ldl"].as_array_mut().unwrap() {
        for t in l["weight"]["sos"].as_array_mut().unwrap() {
            t["weight"] = double(t["weight"].as_str().unwrap()).into();
        }
    }
    v["statements"].as_array_mut().unwrap().retain(|s| s["id"] != "structure.r_blocks");
    assert!(check(&parse(&v.to_string()).unwrap(), dir.path()).is_ok(), "C2 holds of the doubled R_ell");
    // a key repeated in one object: serde_json would keep the last, so a reader
    // could be shown a different `expr` than the one checked
    let text = good.to_string();
    let repeated = text.replacen("\"expr\":", "\"expr\":{\"const\":\"0\"},\"expr\":", 1);
    assert_ne!(repeated, text, "the edit applies");
    match parse(&repeated) {
        Err(Error::Malformed(m)) => assert!(m.contains("\"expr\" is repeated"), "{m}"),
        other => panic!("a repeated key must be malformed, got {:?}", other.map(|_| ())),
    }
    // the bound file: a hash digit, then one byte of the emitted code
    let mut v = good.clone();
    let hash = v["files"][0]["sha256"].as_str().unwrap().to_string();
    let (first, rest) = hash.split_at(1);
    let flipped = format!("{}{rest}", if first == "0" { "1" } else { "0" });
    v["files"][0]["sha256"] = flipped.into();
    assert!(matches!(check(&parse(&v.to_string()).unwrap(), dir.path()), Err(Error::FileFails { .. })), "a hash digit");
    let code = dir.path().join("order4.rs");
    let mut bytes = std::fs::read(&code).unwrap();
    let k = bytes.iter().position(|&b| b == b'*').unwrap();
    bytes[k] = b'+';
    std::fs::write(&code, bytes).unwrap();
    assert!(matches!(check_file(&path), Err(Error::FileFails { .. })), "one byte of the emitted file");
}

/// Full damping carried: the crossed-energy Brockett member's `R̃` is not
/// diagonal and its `R_0 = (z1² + z1z2 + z2²)/2` is no sum of monomial
/// squares, and still every statement is carried — C2 by the exact LDLᵀ of
/// its constant Gram matrix, `R_0 ⪰ 0` by the prover's squares — and a
/// change of an LDLᵀ vector, of a weight's scale or of a square is rejected.
#[test]
fn gram_damping_is_carried_and_its_witnesses_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    let spec = specs().join("synth").join("found").join("brockett-crossed.toml");
    let path = emit(designer::Config::from_spec(&spec), dir.path());
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let report = check(&parse(&good.to_string()).unwrap(), dir.path()).expect("accepted");
    assert_eq!(report.statements, 17, "every statement carried");
    let c2 = good["statements"].as_array().unwrap().iter().find(|s| s["id"] == "C2.epd").unwrap();
    assert_eq!(c2["ldl"].as_array().unwrap().len(), 2, "two LDLᵀ terms of a 2×2 Gram matrix");
    let cases: Vec<(&str, Tamper, &str)> = vec![
        (
            "the off-diagonal entry of an LDLᵀ vector",
            |v| {
                statement(v, "C2.epd")["ldl"][0]["vector"][1] =
                    serde_json::json!({"terms": [["-1/3", [0, 0, 0, 0, 0]]]})
            },
            "C2.epd",
        ),
        (
            "the scale of an LDLᵀ weight",
            |v| statement(v, "C2.epd")["ldl"][1]["weight"]["expr"]["mul"][0]["const"] = "1".into(),
            "C2.epd",
        ),
        (
            "a square of R_0's sum of squares",
            |v| {
                statement(v, "structure.r_zero_psd")["ldl"][0]["weight"]["sos"][0]["square"]["terms"][0][0] = "3".into()
            },
            "structure.r_zero_psd",
        ),
    ];
    rejected(&good, dir.path(), cases);
}
