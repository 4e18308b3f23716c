//! The certificate file of a robot in its own coordinates
//! (`designer robot --model M --certificate FILE`): the chained law's
//! certificate of the robot's order ([`super::file`]) with the robot's
//! variables appended to the ring, and what binds the emitted robot
//! functions to it.
//!
//! The ring is the chained one (`x1 … xn`, `γ`, `β`) followed by the model's
//! (the configuration with each angle's `θ`, `cos θ`, `sin θ` declared a
//! trig triple, the inputs, `w1`, `w2`, the physical parameters). The
//! domain (`|θ| < π/2`, …) is the assumption `cos θ > 0`; `L > 0`, `d > 0`
//! are assumptions too. Objects: `Z = z(q)`, `G` (column `j` the field of
//! input `j`), `M` (`w = M(q)·u`), `U = u(q, w)` and `W = (w1, w2)`.
//!
//! | statement | kind | what it states |
//! |---|---|---|
//! | `robot.chained` | identity | `∂z/∂q·G = S(z(q))·M`: along the robot, `ż = S(z)·w` with `w = M(q)·u` |
//! | `robot.inputs` | identity | `M·U = W`: `u(q, w)` inverts the input map |
//! | `robot.denominator.k` | positive | each denominator written in `Z`, `G`, `M`, `U` is `> 0` on the domain |
//! | `robot.pose.unit.c` | identity | each cosine–sine pair the code reads is one (`cos² + sin² = 1`) |
//! | `robot.pose.heading.x`, `.y` | identity | the code's `(cos θ, sin θ)` is the heading `(ẋ/v, ẏ/v)` of the model |
//! | `robot.z_of`, `robot.u_of`, `robot.domain_of` | program | the emitted functions compute `z(q)`, `u(q, w)` and the quantities the domain makes positive |
//! | `robot.closed_loop` | identity | `∂z/∂q·G·U(q, u(z(q))) = ((J − R)∇H)(z(q))`: the robot driven by the composition moves `z` along the certified closed loop |
//!
//! The programs read the pose's fields as `inputs`, each bound to its
//! expression in the model's ring (a renamed variable, or the heading).
//! The composition `u_of(q, control(z_of(q)))` itself is the template's
//! code, bound by the files' hashes; `det ∂z/∂q ≠ 0` (`robot.jacobian`) and
//! the parking mode's checks (`park.*`, `scaling.orbit`) are listed under
//! `input.not_carried`.

use serde_json::{Map, Value, json};

use super::file::{identity, poly, program_statement, widen};
use crate::algebra::{Assumption, Poly, neg};
use crate::notation::expr::VarKind;
use crate::notation::program::Program;
use crate::robot::{Frac, RobotModel};

/// The robot's certificate: `chained`, the file of the chained law of the
/// robot's order, extended with the robot's ring, objects and statements.
/// `Err` names what the writer cannot express (a bug of a model).
pub fn robot_certificate(mut chained: Value, robot: &RobotModel, program: &Program) -> Result<Value, String> {
    let chained_names: Vec<String> = names(&chained["variables"]);
    let robot_names: Vec<String> = robot.ring.names().to_vec();
    if let Some(clash) = robot_names.iter().find(|n| chained_names.contains(n)) {
        return Err(format!("the robot's variable {clash} is also a variable of the chained law"));
    }
    let (nc, nr) = (chained_names.len(), robot_names.len());
    widen(&mut chained, 0, nr);
    let mut extra = Extension { robot, offset: nc, statements: Vec::new(), not_carried: Vec::new() };
    let mut objects = extra.objects();
    let determinant = super::transformation::jacobian_determinant(robot).ok_or("z has the wrong length")?;
    objects.push(("det_Jz", extra.matrix(&[vec![determinant]])));
    let states = &chained_names[..robot.z.len()];
    extra.statements.push(extra.chained(states));
    extra.statements.push(identity("robot.inputs", json!({ "mul": [ r("M"), r("U") ] }), r("W")));
    extra.denominators(&objects);
    extra.jacobian(&objects);
    let inputs = extra.inputs(program)?;
    extra.pose(&inputs);
    extra.programs(program, &inputs)?;
    extra.statements.push(extra.closed_loop(states));
    extra.not_carried.extend(["park.approach", "park.kick", "park.target", "scaling.orbit"]);

    let mut variables = chained_names;
    variables.extend(robot_names);
    chained["variables"] = json!(variables);
    let trig: Vec<Value> = robot
        .angles
        .iter()
        .map(|a| json!([robot.ring.name(a.cos), robot.ring.name(a.sin), robot.ring.name(a.theta)]))
        .collect();
    chained["trig"] = json!(trig);
    let assumptions = chained["assumptions"].as_array_mut().ok_or("the chained file has no assumptions")?;
    assumptions
        .extend(extra.positive().into_iter().map(|v| json!({ "variable": robot.ring.name(v), "sign": "positive" })));
    let object_map = chained["objects"].as_object_mut().ok_or("the chained file has no objects")?;
    for (name, value) in objects {
        object_map.insert(name.to_string(), value);
    }
    chained["statements"].as_array_mut().ok_or("the chained file has no statements")?.extend(extra.statements);
    let not_carried = chained["input"]["not_carried"].as_array_mut().ok_or("the chained file has no not_carried")?;
    not_carried.extend(extra.not_carried.iter().map(|s| json!(s)));
    Ok(chained)
}

/// The names of a JSON list of strings.
fn names(v: &Value) -> Vec<String> {
    v.as_array().into_iter().flatten().filter_map(|n| n.as_str().map(str::to_string)).collect()
}

/// `{"ref": name}`.
fn r(name: &str) -> Value {
    json!({ "ref": name })
}

/// Names and equates output `k` of a program statement.
type Output<'a> = dyn Fn(usize) -> (String, Value) + 'a;

/// What the robot adds to the chained file.
struct Extension<'a> {
    robot: &'a RobotModel,
    /// Where the model's variables start in the file's ring.
    offset: usize,
    statements: Vec<Value>,
    not_carried: Vec<&'static str>,
}

impl Extension<'_> {
    /// A polynomial of the model's ring, in the file's.
    fn poly(&self, p: &Poly) -> Value {
        let mut v = poly(p, &self.robot.ring);
        widen(&mut v, self.offset, 0);
        v
    }

    /// An entry: a polynomial, or `num/den` with a denominator whose one
    /// term has a positive coefficient when it has one term.
    fn entry(&self, f: &Frac) -> Value {
        if f.den.is_one() {
            return self.poly(&f.num);
        }
        let flip = f.den.nterms() == 1
            && f.den.into_iter().all(|t| num_traits::Signed::is_negative(&crate::algebra::to_big(t.coefficient)));
        let (num, den) = if flip { (neg(&f.num), neg(&f.den)) } else { (f.num.clone(), f.den.clone()) };
        json!({ "num": self.poly(&num), "den": self.poly(&den) })
    }

    fn matrix(&self, rows: &[Vec<Frac>]) -> Value {
        let entries: Vec<Value> = rows.iter().flatten().map(|f| self.entry(f)).collect();
        json!({ "rows": rows.len(), "cols": rows.first().map_or(0, Vec::len), "entries": entries })
    }

    /// `Z`, `G`, `M`, `U`, `W`.
    fn objects(&self) -> Vec<(&'static str, Value)> {
        let robot = self.robot;
        let column = |fs: &[Frac]| fs.iter().map(|f| vec![f.clone()]).collect::<Vec<_>>();
        let g: Vec<Vec<Frac>> = (0..robot.configuration.len())
            .map(|k| robot.fields.iter().map(|field| field[k].clone()).collect())
            .collect();
        let w: Vec<Frac> = robot.chained_inputs.iter().map(|&v| Frac::poly(robot.ring.var(v))).collect();
        vec![
            ("Z", self.matrix(&column(&robot.z))),
            ("G", self.matrix(&g)),
            ("M", self.matrix(&robot.input_map)),
            ("U", self.matrix(&column(&robot.inverse_inputs))),
            ("W", self.matrix(&column(&w))),
        ]
    }

    /// The configuration's names: `∂/∂q`.
    fn configuration(&self) -> Vec<&str> {
        self.robot.configuration.iter().map(|&v| self.robot.ring.name(v)).collect()
    }

    /// `x_i := Z_i` for the chained law's state `x1 … xn`.
    fn at_z(&self, states: &[String], expr: Value) -> Value {
        let with: Map<String, Value> =
            states.iter().enumerate().map(|(i, x)| (x.clone(), json!({ "entry": [ r("Z"), i, 0 ] }))).collect();
        json!({ "subst": expr, "with": with })
    }

    /// `robot.chained`: `∂z/∂q·G = S(z(q))·M`.
    fn chained(&self, states: &[String]) -> Value {
        let lhs = json!({ "mul": [ { "jacobian": r("Z"), "wrt": self.configuration() }, r("G") ] });
        identity("robot.chained", lhs, json!({ "mul": [ self.at_z(states, r("S")), r("M") ] }))
    }

    /// `robot.closed_loop`: `∂z/∂q·G·U(q, u(z(q))) = ((J − R)∇H)(z(q))`.
    fn closed_loop(&self, states: &[String]) -> Value {
        let robot = self.robot;
        let law = |k: usize| self.at_z(states, json!({ "entry": [ r("u"), k, 0 ] }));
        let with: Map<String, Value> =
            robot.chained_inputs.iter().enumerate().map(|(k, &w)| (robot.ring.name(w).to_string(), law(k))).collect();
        let inputs = json!({ "subst": r("U"), "with": with });
        let lhs = json!({ "mul": [ { "jacobian": r("Z"), "wrt": self.configuration() }, r("G"), inputs ] });
        let field = json!({ "mul": [ { "sub": [ r("J"), r("R") ] }, { "grad": r("H"), "wrt": states } ] });
        identity("robot.closed_loop", lhs, self.at_z(states, field))
    }

    /// `robot.denominator.k`: each distinct denominator written in the
    /// objects, positive on the domain as `c·Π v` with `c > 0` and every `v`
    /// assumed positive.
    fn denominators(&mut self, objects: &[(&'static str, Value)]) {
        let positive = self.positive();
        let mut seen: Vec<Value> = Vec::new();
        for (name, object) in objects {
            let cols = object["cols"].as_u64().unwrap_or(1) as usize;
            for (k, entry) in object["entries"].as_array().into_iter().flatten().enumerate() {
                let Some(den) = entry.get("den") else { continue };
                if seen.contains(den) {
                    continue;
                }
                seen.push(den.clone());
                let Some(sos) = monomial_witness(den, self.offset, &positive, self.robot) else {
                    self.not_carried.push("robot.denominators");
                    return;
                };
                let id = format!("robot.denominator.{}", seen.len());
                let expr = json!({ "den": [ name, k / cols, k % cols ] });
                self.statements.push(json!({ "id": id, "kind": "positive", "expr": expr, "sos": sos }));
            }
        }
    }

    /// `robot.jacobian`: `det ∂z/∂q = det_Jz`, and `robot.jacobian.numerator`:
    /// its numerator `± c·Π v`, nonzero on the domain (its denominator is
    /// among `robot.denominator.k`).
    fn jacobian(&mut self, objects: &[(&'static str, Value)]) {
        let det = json!({ "det": { "jacobian": r("Z"), "wrt": self.configuration() } });
        self.statements.push(identity("robot.jacobian", det, r("det_Jz")));
        let Some((_, object)) = objects.iter().find(|(name, _)| *name == "det_Jz") else { return };
        let entry = &object["entries"][0];
        let num = entry.get("num").unwrap_or(entry);
        let positive = self.positive();
        let negative = num["terms"][0][0].as_str().is_some_and(|c| c.starts_with('-'));
        let magnitude = if negative { negated(num) } else { num.clone() };
        match monomial_witness(&magnitude, self.offset, &positive, self.robot) {
            Some(sos) => {
                let value = json!({ "num": [ "det_Jz", 0, 0 ] });
                let expr = if negative { json!({ "neg": value }) } else { value };
                let id = "robot.jacobian.numerator";
                self.statements.push(json!({ "id": id, "kind": "positive", "expr": expr, "sos": sos }));
            }
            None => self.not_carried.push("robot.jacobian.numerator"),
        }
    }

    /// The model's variables assumed positive: the domain's cosines and the parameters.
    fn positive(&self) -> Vec<usize> {
        let ring = &self.robot.ring;
        let parameters = (ring.nstate()..ring.nvars()).filter(|&v| ring.assumption(v) == Some(Assumption::Positive));
        self.robot.nonzero.iter().copied().chain(parameters).collect()
    }

    /// The value of every variable the robot's program reads, as the file
    /// binds it: nothing for a variable of the file's ring of that name and
    /// meaning, the model's variable for a renaming (`cos_theta ← c`), the
    /// model's heading for the pose's heading pair when it is no renaming.
    fn inputs(&self, program: &Program) -> Result<Map<String, Value>, String> {
        let robot = self.robot;
        let mut inputs = Map::new();
        for var in program.vars.iter().filter(|v| v.kind != VarKind::Named) {
            let name = var.ident.as_str();
            let renamed = robot.code.bindings.iter().find(|(_, text)| text.trim() == name).map(|&(v, _)| v);
            let value = match renamed {
                Some(v) if robot.ring.name(v) == name => continue,
                Some(v) => json!({ "var": robot.ring.name(v) }),
                None => self.heading(name).ok_or_else(|| format!("the program reads {name}, which has no binding"))?,
            };
            if robot.ring.names().iter().any(|n| n == name) {
                return Err(format!("the pose's {name} is bound to another variable of the same name"));
            }
            inputs.insert(name.to_string(), value);
        }
        Ok(inputs)
    }

    /// The pose's heading field `name` (`cos_theta`, `sin_theta`) as the
    /// first field's `ẋ` or `ẏ` component, when it is.
    fn heading(&self, name: &str) -> Option<Value> {
        let (cos, sin) = *self.robot.code.unit.first()?;
        let row = [cos, sin].iter().position(|f| *f == name)?;
        Some(json!({ "entry": [ r("G"), row, 0 ] }))
    }

    /// `robot.pose.unit.*` and `robot.pose.heading`.
    fn pose(&mut self, inputs: &Map<String, Value>) {
        let value = |name: &str| inputs.get(name).cloned().unwrap_or_else(|| json!({ "var": name }));
        for &(cos, sin) in &self.robot.code.unit {
            let unit = json!({ "add": [ { "pow": [ value(cos), 2 ] }, { "pow": [ value(sin), 2 ] } ] });
            self.statements.push(identity(&format!("robot.pose.unit.{cos}"), unit, json!({ "const": "1" })));
        }
        if let Some(&(cos, sin)) = self.robot.code.unit.first() {
            for (row, (axis, field)) in [("x", cos), ("y", sin)].into_iter().enumerate() {
                let id = format!("robot.pose.heading.{axis}");
                self.statements.push(identity(&id, json!({ "entry": [ r("G"), row, 0 ] }), value(field)));
            }
        }
    }

    /// `robot.z_of`, `robot.u_of`, `robot.domain_of`: the emitted functions.
    fn programs(&mut self, program: &Program, inputs: &Map<String, Value>) -> Result<(), String> {
        let robot = self.robot;
        let z = |k: usize| (format!("z{}", k + 1), json!({ "entry": [ r("Z"), k, 0 ] }));
        let u = |k: usize| (robot.code.inputs[k].to_string(), json!({ "entry": [ r("U"), k, 0 ] }));
        let d = |k: usize| (format!("d{}", k + 1), json!({ "var": robot.ring.name(robot.code.positive[k].0) }));
        let functions: [(&str, &str, &Output); 3] =
            [("z_of", "robot.z_of", &z), ("u_of", "robot.u_of", &u), ("domain_of", "robot.domain_of", &d)];
        for (function, id, output) in functions {
            if program.function(function).is_none() && function == "domain_of" && robot.code.positive.is_empty() {
                continue;
            }
            let mut statement = program_statement(program, function, id, output)
                .ok_or_else(|| format!("the robot's program has no {function}"))?;
            statement["inputs"] = Value::Object(inputs.clone());
            self.statements.push(statement);
        }
        Ok(())
    }
}

/// A one-term polynomial's JSON with its coefficient negated.
fn negated(p: &Value) -> Value {
    let mut p = p.clone();
    if let Some(c) = p["terms"][0][0].as_str() {
        let flipped = c.strip_prefix('-').map_or_else(|| format!("-{c}"), str::to_string);
        p["terms"][0][0] = json!(flipped);
    }
    p
}

/// `c·Π v^e` (one term, `c > 0`, every `v` in `positive`) as a `positive`
/// witness `[{weight: c, multiplier: [v, …], square: 1}]`, from its JSON.
fn monomial_witness(den: &Value, offset: usize, positive: &[usize], robot: &RobotModel) -> Option<Value> {
    let terms = den["terms"].as_array()?;
    let [term] = terms.as_slice() else { return None };
    let coefficient = term[0].as_str()?;
    if coefficient.starts_with('-') || coefficient == "0" {
        return None;
    }
    let mut multiplier = Vec::new();
    for (i, e) in term[1].as_array()?.iter().enumerate() {
        let e = e.as_u64()?;
        if e == 0 {
            continue;
        }
        let v = i.checked_sub(offset).filter(|v| positive.contains(v))?;
        multiplier.extend(std::iter::repeat_n(robot.ring.name(v).to_string(), e as usize));
    }
    let width = terms[0][1].as_array()?.len();
    let one = json!({ "terms": [ [ "1", vec![0; width] ] ] });
    Some(json!([ { "weight": coefficient, "multiplier": multiplier, "square": one } ]))
}
