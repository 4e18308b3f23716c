//! A controller in the robot's own coordinates (issue 14): one self-contained
//! file per robot whose functions take the robot's pose and return its own
//! inputs, `u = M(q)⁻¹·k(z(q))` — the certified change of coordinates
//! `z(q)` ([`crate::robot`], proven by `certificate::transformation`), the
//! certified chained law `k` of order `n` (embedded as the module `chained`,
//! the very `orderN.rs` the designer writes) and the certified inverse input
//! map.
//!
//! # Trigonometry
//!
//! `core` has no `sin`/`cos`, and embedded code usually has them already (an
//! IMU, an encoder table, a CORDIC): the caller passes `cos θ` and `sin θ`
//! (and the same for every other angle). The formulas read only those values
//! (and, for the unicycle, `θ` itself, its first chained coordinate).
//!
//! # Outside the domain
//!
//! Every public function first checks its arguments and returns
//! `Err(Refusal)`, never a silent NaN: a NaN or infinite argument
//! (`NotFinite`), a cosine–sine pair with `|cos² + sin² − 1|` above
//! `UNIT_TOLERANCE` (`NotUnit`: not the pair of one angle at all), a physical
//! or tuning parameter outside its declared range (`Parameter`), a pose
//! outside the domain where the transformation is a diffeomorphism
//! (`OutsideDomain`, e.g. the car at `|θ| ≥ π/2`, that is `cos θ ≤ 0`), and a
//! result that overflows (`Overflow`). The C file returns the same refusals as
//! status codes (0 when the result was written).
//!
//! Rust and C share one printed expression per quantity (the same operand
//! order, the same literals), so the C twin returns bit for bit what Rust
//! returns.

use crate::algebra::{Poly, to_big};
use crate::notation::expr::to_f64;
use crate::robot::{Frac, Robot};

use crate::error::TemplateError;

mod c;
mod rust;

pub use c::{c, c_stem};
pub use rust::rust;

/// The floating-point type of one half of the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Float {
    /// `f64` / `double`.
    Double,
    /// `f32` / `float`.
    Single,
}

impl Float {
    pub(super) fn rust(self) -> &'static str {
        match self {
            Float::Double => "f64",
            Float::Single => "f32",
        }
    }

    pub(super) fn c(self) -> &'static str {
        match self {
            Float::Double => "double",
            Float::Single => "float",
        }
    }

    /// The tolerance on `cos² + sin² − 1`.
    pub(super) fn unit_tolerance(self) -> &'static str {
        match self {
            Float::Double => "1e-6",
            Float::Single => "1e-3",
        }
    }
}

/// How literals are spelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Lang {
    Rust,
    C(Float),
}

pub(super) fn literal(value: f64, lang: Lang) -> String {
    let text = format!("{value:?}");
    match lang {
        Lang::C(Float::Single) => format!("{text}f"),
        _ => text,
    }
}

/// The local name of ring variable `v` in the emitted code.
pub(super) fn local(robot: &Robot, v: usize) -> String {
    robot.ring.name(v).to_lowercase()
}

/// `p` as a sum of monomials, `c·v1·v1·v2`, in the ring's term order.
pub(super) fn polynomial(robot: &Robot, p: &Poly, lang: Lang) -> String {
    if p.is_zero() {
        return literal(0.0, lang);
    }
    let mut out = String::new();
    for (i, t) in p.into_iter().enumerate() {
        let c = to_f64(&to_big(t.coefficient));
        let (negative, magnitude) = (c < 0.0, c.abs());
        out.push_str(match (i, negative) {
            (0, true) => "-",
            (0, false) => "",
            (_, true) => " - ",
            (_, false) => " + ",
        });
        let mut factors: Vec<String> = Vec::new();
        if magnitude != 1.0 {
            factors.push(literal(magnitude, lang));
        }
        for (v, &e) in t.exponents.iter().enumerate() {
            factors.extend(std::iter::repeat_n(local(robot, v), e as usize));
        }
        if factors.is_empty() {
            factors.push(literal(1.0, lang));
        }
        out.push_str(&factors.join(" * "));
    }
    out
}

/// `f` as `(num) / (den)`, or `num` when the denominator is 1.
pub(super) fn fraction(robot: &Robot, f: &Frac, lang: Lang) -> String {
    let num = polynomial(robot, &f.num, lang);
    if f.den.is_one() {
        return num;
    }
    format!("({num}) / ({})", polynomial(robot, &f.den, lang))
}

/// The ring variables `fracs` read, in ring order.
pub(super) fn reads(robot: &Robot, fracs: &[&Frac]) -> Vec<usize> {
    (0..robot.ring.nvars())
        .filter(|&v| {
            fracs.iter().any(|f| {
                [&f.num, &f.den].iter().any(|p| p.into_iter().any(|t| t.exponents.get(v).is_some_and(|&e| e > 0)))
            })
        })
        .collect()
}

/// The `let` statements that bind the ring variables `vars` from the pose,
/// the parameters and `w` (ring names lowercased; `let x = x;` skipped).
pub(super) fn bindings(robot: &Robot, vars: &[usize], lang: Lang) -> Result<String, TemplateError> {
    let mut out = String::new();
    for &v in vars {
        let Some((_, expr)) = robot.code.bindings.iter().find(|(b, _)| *b == v) else {
            return Err(TemplateError::Parse {
                name: "robot",
                message: format!(
                    "{}: the formulas read `{}`, which the pose does not provide",
                    robot.name,
                    robot.ring.name(v)
                ),
            });
        };
        let name = local(robot, v);
        if *expr == name {
            continue;
        }
        match lang {
            Lang::Rust => out.push_str(&format!("let {name} = {expr};\n")),
            Lang::C(f) => out.push_str(&format!("    const {} {name} = {expr};\n", f.c())),
        }
    }
    Ok(out)
}

/// The identifiers (pose fields, parameters) that `text` mentions.
pub(super) fn mentioned<'a>(names: impl Iterator<Item = &'a str>, text: &str) -> Vec<&'a str> {
    let words: Vec<&str> = text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).collect();
    names.filter(|n| words.contains(n)).collect()
}

/// A function body's prologue: destructure what it reads, bind the ring variables.
pub(super) fn prologue(robot: &Robot, fracs: &[&Frac], lang: Lang) -> Result<(String, String), TemplateError> {
    let vars = reads(robot, fracs);
    let lets = bindings(robot, &vars, lang)?;
    let used: String = vars
        .iter()
        .filter_map(|&v| robot.code.bindings.iter().find(|(b, _)| *b == v).map(|(_, e)| e.to_string()))
        .collect::<Vec<_>>()
        .join(" ");
    let fields: Vec<&str> = mentioned(robot.code.pose.iter().map(|(n, _)| *n), &used);
    let params: Vec<&str> = mentioned(robot.code.params.iter().map(|(n, _)| *n), &used);
    let mut head = String::new();
    if lang == Lang::Rust {
        if !fields.is_empty() {
            head.push_str(&format!("let Pose {{ {}, .. }} = *q;\n", fields.join(", ")));
        }
        if !params.is_empty() {
            head.push_str(&format!("let Params {{ {}, .. }} = *p;\n", params.join(", ")));
        }
        if used.split(|c: char| !c.is_ascii_alphanumeric()).any(|w| w == "w1" || w == "w2") {
            head.push_str("let [w1, w2] = *w;\n");
        }
    } else {
        for f in fields {
            head.push_str(&format!("    const {{T}} {f} = q->{f};\n"));
        }
        if used.split(|c: char| !c.is_ascii_alphanumeric()).any(|w| w == "w1" || w == "w2") {
            head.push_str("    const {T} w1 = w[0];\n    const {T} w2 = w[1];\n");
        }
    }
    Ok((head, lets))
}

/// The robot's emitted formulas, shared by both languages.
pub(super) struct Formulas {
    pub(super) z: Vec<String>,
    pub(super) u: Vec<String>,
    pub(super) z_head: (String, String),
    pub(super) u_head: (String, String),
}

/// Refuses a robot whose code description does not guard exactly the
/// certified domain: the variables checked `> 0` must be the ones the
/// certificate assumes nonzero (`Robot::nonzero`).
fn guarded(robot: &Robot) -> Result<(), TemplateError> {
    let mut positive: Vec<usize> = robot.code.positive.iter().map(|(v, _)| *v).collect();
    let mut nonzero = robot.nonzero.clone();
    positive.sort_unstable();
    nonzero.sort_unstable();
    if positive == nonzero {
        Ok(())
    } else {
        Err(TemplateError::Parse {
            name: "robot",
            message: format!("{}: the emitted domain checks do not match the certified domain", robot.name),
        })
    }
}

pub(super) fn formulas(robot: &Robot, lang: Lang) -> Result<Formulas, TemplateError> {
    guarded(robot)?;
    let z: Vec<&Frac> = robot.z.iter().collect();
    let u: Vec<&Frac> = robot.inverse_inputs.iter().collect();
    Ok(Formulas {
        z: z.iter().map(|f| fraction(robot, f, lang)).collect(),
        u: u.iter().map(|f| fraction(robot, f, lang)).collect(),
        z_head: prologue(robot, &z, lang)?,
        u_head: prologue(robot, &u, lang)?,
    })
}

/// The names `(field, c-expression of the param)` of `Params`, tuning first.
pub(super) fn all_params(robot: &Robot) -> Vec<(&'static str, String)> {
    let mut out = vec![
        ("gamma", "`γ > 0`: gain of the energy pumping-and-damping term.".to_string()),
        ("beta", "`β ≥ 0`: target level of `H_ℓ`; `β = 0` parks the robot at the origin.".to_string()),
    ];
    out.extend(robot.code.params.iter().map(|(n, d)| (*n, d.to_string())));
    out
}

/// The checks every public function starts with, as statements returning
/// `refuse(kind)` (Rust: `return Err(Refusal::Kind)`; C: `return CODE`).
pub(super) fn checks(robot: &Robot, lang: Lang, refuse: impl Fn(&str) -> String) -> String {
    let finite = |v: &str| match lang {
        Lang::Rust => format!("{v}.is_finite()"),
        Lang::C(_) => format!("{v} - {v} == 0"),
    };
    let mut all: Vec<String> = robot.code.pose.iter().map(|(n, _)| n.to_string()).collect();
    all.extend(all_params(robot).iter().map(|(n, _)| n.to_string()));
    let when = |cond: String, then: String| match lang {
        Lang::Rust => format!("if {cond} {{ {then} }}\n"),
        Lang::C(_) => format!("    if ({cond}) {{ {then} }}\n"),
    };
    let mut out = String::new();
    let conj = all.iter().map(|v| finite(v)).collect::<Vec<_>>().join(" && ");
    out.push_str(&when(format!("!({conj})"), refuse("NotFinite")));
    let one = literal(1.0, lang);
    let (tol, zero) = (
        match lang {
            Lang::Rust => "UNIT_TOLERANCE".to_string(),
            Lang::C(f) => literal(f.unit_tolerance().parse().expect("a number"), Lang::C(f)),
        },
        literal(0.0, lang),
    );
    for (c, s) in &robot.code.unit {
        let e = format!("{c} * {c} + {s} * {s} - {one}");
        out.push_str(&when(format!("{e} > {tol} || {e} < -{tol}"), refuse("NotUnit")));
    }
    // Every argument is finite from here on, so `<=` refuses exactly what `>` does not accept.
    out.push_str(&when(format!("gamma <= {zero} || beta < {zero}"), refuse("Parameter")));
    for (name, _) in &robot.code.params {
        out.push_str(&when(format!("{name} <= {zero}"), refuse("Parameter")));
    }
    for (v, _) in &robot.code.positive {
        let (_, expr) = robot.code.bindings.iter().find(|(b, _)| b == v).expect("a positive variable is bound");
        out.push_str(&when(format!("{expr} <= {zero}"), refuse("OutsideDomain")));
    }
    out
}

/// Everything the emitted file says about the robot and its certificate.
pub struct About<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The certificate lines of its transformation (`- robot.chained: … — holds`).
    pub certificate: Vec<String>,
    /// The chained module's file, `orderN.rs`, as the designer writes it.
    pub chained: &'a str,
}
