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

use super::template::TemplateError;

/// The floating-point type of one half of the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Float {
    /// `f64` / `double`.
    Double,
    /// `f32` / `float`.
    Single,
}

impl Float {
    fn rust(self) -> &'static str {
        match self {
            Float::Double => "f64",
            Float::Single => "f32",
        }
    }

    fn c(self) -> &'static str {
        match self {
            Float::Double => "double",
            Float::Single => "float",
        }
    }

    /// The tolerance on `cos² + sin² − 1`.
    fn unit_tolerance(self) -> &'static str {
        match self {
            Float::Double => "1e-6",
            Float::Single => "1e-3",
        }
    }
}

/// How literals are spelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Lang {
    Rust,
    C(Float),
}

fn literal(value: f64, lang: Lang) -> String {
    let text = format!("{value:?}");
    match lang {
        Lang::C(Float::Single) => format!("{text}f"),
        _ => text,
    }
}

/// The local name of ring variable `v` in the emitted code.
fn local(robot: &Robot, v: usize) -> String {
    robot.ring.name(v).to_lowercase()
}

/// `p` as a sum of monomials, `c·v1·v1·v2`, in the ring's term order.
fn polynomial(robot: &Robot, p: &Poly, lang: Lang) -> String {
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
fn fraction(robot: &Robot, f: &Frac, lang: Lang) -> String {
    let num = polynomial(robot, &f.num, lang);
    if f.den.is_one() {
        return num;
    }
    format!("({num}) / ({})", polynomial(robot, &f.den, lang))
}

/// The ring variables `fracs` read, in ring order.
fn reads(robot: &Robot, fracs: &[&Frac]) -> Vec<usize> {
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
fn bindings(robot: &Robot, vars: &[usize], lang: Lang) -> Result<String, TemplateError> {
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
fn mentioned<'a>(names: impl Iterator<Item = &'a str>, text: &str) -> Vec<&'a str> {
    let words: Vec<&str> = text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).collect();
    names.filter(|n| words.contains(n)).collect()
}

/// A function body's prologue: destructure what it reads, bind the ring variables.
fn prologue(robot: &Robot, fracs: &[&Frac], lang: Lang) -> Result<(String, String), TemplateError> {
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
struct Formulas {
    z: Vec<String>,
    u: Vec<String>,
    z_head: (String, String),
    u_head: (String, String),
}

fn formulas(robot: &Robot, lang: Lang) -> Result<Formulas, TemplateError> {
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
fn all_params(robot: &Robot) -> Vec<(&'static str, String)> {
    let mut out = vec![
        ("gamma", "`γ > 0`: gain of the energy pumping-and-damping term.".to_string()),
        ("beta", "`β ≥ 0`: target level of `H_ℓ`; `β = 0` parks the robot at the origin.".to_string()),
    ];
    out.extend(robot.code.params.iter().map(|(n, d)| (*n, d.to_string())));
    out
}

/// The checks every public function starts with, as statements returning
/// `refuse(kind)` (Rust: `return Err(Refusal::Kind)`; C: `return CODE`).
fn checks(robot: &Robot, lang: Lang, refuse: impl Fn(&str) -> String) -> String {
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

/// `<robot>.rs`: the `f64` functions, `pub mod single` in `f32`, and the
/// chained controller as `pub mod chained`.
pub fn rust(about: &About) -> Result<String, TemplateError> {
    let robot = about.robot;
    let n = robot.z.len();
    let mut text = header_docs(about);
    text.push_str(&format!(
        "/// The order of the chained form the pose is mapped to.\npub const ORDER: usize = {n};\n"
    ));
    text.push_str(REFUSAL);
    text.push_str(&rust_items(robot, Float::Double)?);
    text.push_str("/// The same controller in single precision (`f32`): identical formulas and operation order.\npub mod single {\n");
    text.push_str("/// The order of the chained form the pose is mapped to.\npub const ORDER: usize = super::ORDER;\n");
    text.push_str(
        &rust_items(robot, Float::Single)?
            .replace("chained::", "super::chained::single::")
            .replace("Refusal", "super::Refusal"),
    );
    text.push_str("}\n");
    text.push_str(&super::module::wrap(about.chained, "chained")?);
    let file = syn::parse_file(&text).map_err(|e| TemplateError::Parse { name: "robot", message: e.to_string() })?;
    Ok(prettyplease::unparse(&file))
}

const REFUSAL: &str = "/// Why a function refused its arguments (nothing was computed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refusal {
    /// An argument is NaN or infinite.
    NotFinite = 1,
    /// A cosine–sine pair has `|cos² + sin² − 1| > UNIT_TOLERANCE`.
    NotUnit = 2,
    /// `γ ≤ 0`, `β < 0` or a physical parameter `≤ 0`.
    Parameter = 3,
    /// The pose is outside the domain where the transformation is valid.
    OutsideDomain = 4,
    /// The result overflowed.
    Overflow = 5,
}
";

fn header_docs(about: &About) -> String {
    let robot = about.robot;
    let n = robot.z.len();
    let mut d = vec![
        format!("EPD IDA-PBC controller for {}, in its own coordinates.", robot.title),
        String::new(),
        format!("The pose is mapped to the chained form of order {n}, the certified chained law `w = k(z)` (module"),
        "[`chained`]) is applied, and `w` is mapped back to the robot's inputs: `u = M(q)⁻¹·k(z(q))`.".into(),
        String::new(),
        format!("Domain: {}.", robot.domain),
        String::new(),
        "@generated by designer — do not edit; regenerate with `designer robot`.".into(),
        "The file is self-contained: no `use` of other crates, no allocation, no `unsafe`, no panics; it compiles under `#![no_std]`.".into(),
        "`core` has no `sin`/`cos`: the caller passes the cosine and sine of every angle.".into(),
        "Outside the domain, or for arguments that are not finite, every function returns a [`Refusal`], never a NaN.".into(),
        String::new(),
        "# The transformation, as emitted".into(),
        String::new(),
        "```text".into(),
    ];
    for (k, z) in robot.z.iter().enumerate() {
        d.push(format!("z{} = {}", k + 1, fraction(robot, z, Lang::Rust)));
    }
    for (i, u) in robot.inverse_inputs.iter().enumerate() {
        d.push(format!("{} = {}", robot.code.inputs[i], fraction(robot, u, Lang::Rust)));
    }
    let names: Vec<String> = robot
        .code
        .bindings
        .iter()
        .filter(|(v, e)| local(robot, *v) != *e)
        .map(|(v, e)| format!("{} = {e}", local(robot, *v)))
        .collect();
    d.push(format!("where {}", names.join(", ")));
    d.push("```".into());
    d.push(String::new());
    d.push("# Certificate".into());
    d.push(String::new());
    d.extend(about.certificate.iter().cloned());
    d.push("- the chained law: every condition of module [`chained`]'s certificate".into());
    d.iter().map(|l| if l.is_empty() { "//!\n".to_string() } else { format!("//! {l}\n") }).collect()
}

fn rust_items(robot: &Robot, float: Float) -> Result<String, TemplateError> {
    let t = float.rust();
    let f = formulas(robot, Lang::Rust)?;
    let pose_fields: String = robot.code.pose.iter().map(|(n, doc)| format!("/// {doc}\npub {n}: {t},\n")).collect();
    let params: String = all_params(robot).iter().map(|(n, doc)| format!("/// {doc}\npub {n}: {t},\n")).collect();
    let check = checks(robot, Lang::Rust, |k| format!("return Err(Refusal::{k});"));
    let all_fields: Vec<&str> = robot.code.pose.iter().map(|(n, _)| *n).collect();
    let all_params: Vec<&str> = all_params(robot).iter().map(|(n, _)| *n).collect();
    let tol = float.unit_tolerance();
    let [u1, u2] = robot.code.inputs;
    Ok(format!(
        "/// Largest `|cos² + sin² − 1|` accepted for a cosine–sine pair: loose enough for table or CORDIC values, \
         tight enough to refuse what is not the pair of one angle (a raw angle, a zero).
pub const UNIT_TOLERANCE: {t} = {tol};
/// The robot's pose, with the cosine and sine of every angle (`repr(C)`: the C twin's `_pose` struct).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Pose {{
{pose_fields}}}
/// The tuning parameters of the law and the robot's physical parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {{
{params}}}
/// Refuses what is not finite, not a cosine–sine pair, a parameter out of range, a pose outside the domain.
#[inline]
pub fn check(q: &Pose, p: &Params) -> Result<(), Refusal> {{
    let Pose {{ {fields} }} = *q;
    let Params {{ {pnames} }} = *p;
    {check}
    Ok(())
}}
#[inline]
fn z_of(q: &Pose, p: &Params) -> [{t}; ORDER] {{
    let _ = (q, p);
    {zh0}{zh1}
    [{z}]
}}
#[inline]
fn u_of(q: &Pose, p: &Params, w: &[{t}; 2]) -> [{t}; 2] {{
    let _ = (q, p, w);
    {uh0}{uh1}
    [{u}]
}}
/// The chained coordinates `z(q)`.
#[inline]
pub fn chained_coordinates(q: &Pose, p: &Params) -> Result<[{t}; ORDER], Refusal> {{
    check(q, p)?;
    Ok(z_of(q, p))
}}
/// The robot's inputs `[{u1}, {u2}] = M(q)⁻¹·w` for the chained inputs `w`.
#[inline]
pub fn inputs(q: &Pose, p: &Params, w: &[{t}; 2]) -> Result<[{t}; 2], Refusal> {{
    check(q, p)?;
    if !(w[0].is_finite() && w[1].is_finite()) {{ return Err(Refusal::NotFinite); }}
    finite(u_of(q, p, w))
}}
/// The law in the robot's coordinates: `[{u1}, {u2}] = M(q)⁻¹·k(z(q))`.
#[inline]
pub fn control(q: &Pose, p: &Params) -> Result<[{t}; 2], Refusal> {{
    check(q, p)?;
    let z = z_of(q, p);
    let w = chained::control(&z, &chained::Params {{ gamma: p.gamma, beta: p.beta }});
    finite(u_of(q, p, &w))
}}
/// The certified Lyapunov function `V(z(q))` (eq. (v)), non-increasing along the closed loop.
#[inline]
pub fn lyapunov(q: &Pose, p: &Params) -> Result<{t}, Refusal> {{
    check(q, p)?;
    let v = chained::lyapunov(&z_of(q, p), &chained::Params {{ gamma: p.gamma, beta: p.beta }});
    if v.is_finite() {{ Ok(v) }} else {{ Err(Refusal::Overflow) }}
}}
#[inline]
fn finite(u: [{t}; 2]) -> Result<[{t}; 2], Refusal> {{
    if u[0].is_finite() && u[1].is_finite() {{ Ok(u) }} else {{ Err(Refusal::Overflow) }}
}}
",
        fields = all_fields.join(", "),
        pnames = all_params.join(", "),
        zh0 = f.z_head.0,
        zh1 = f.z_head.1,
        uh0 = f.u_head.0,
        uh1 = f.u_head.1,
        z = f.z.join(", "),
        u = f.u.join(", "),
    ))
}

/// The C twins: `epd_<robot>.h`, `epd_<robot>.c` (`double`) and
/// `epd_<robot>f.{h,c}` (`float`), as `(file name, text)`. They call the
/// chained law of `epd_orderN.h` / `epd_orderNf.h`, compiled beside them.
pub fn c(about: &About) -> Result<Vec<(String, String)>, TemplateError> {
    let mut out = Vec::new();
    for float in [Float::Double, Float::Single] {
        let stem = c_stem(about.robot, float);
        out.push((format!("{stem}.h"), c_header(about, float, &stem)));
        out.push((format!("{stem}.c"), c_source(about, float, &stem)?));
    }
    Ok(out)
}

/// `epd_unicycle`, `epd_car_trailerf`.
pub fn c_stem(robot: &Robot, float: Float) -> String {
    let base = format!("epd_{}", robot.name.replace('-', "_"));
    match float {
        Float::Double => base,
        Float::Single => format!("{base}f"),
    }
}

fn chained_stem(robot: &Robot, float: Float) -> String {
    let n = robot.z.len();
    match float {
        Float::Double => format!("epd_order{n}"),
        Float::Single => format!("epd_order{n}f"),
    }
}

const CODES: [(&str, &str, u8); 5] = [
    ("NotFinite", "NOT_FINITE", 1),
    ("NotUnit", "NOT_UNIT", 2),
    ("Parameter", "PARAMETER", 3),
    ("OutsideDomain", "OUTSIDE_DOMAIN", 4),
    ("Overflow", "OVERFLOW", 5),
];

fn code(stem: &str, kind: &str) -> String {
    let (_, c, _) = CODES.iter().find(|(k, _, _)| *k == kind).expect("a known refusal");
    format!("{}_{c}", stem.to_uppercase())
}

fn c_signature(robot: &Robot, float: Float, stem: &str, name: &str, extra: &str) -> String {
    let t = float.c();
    let params: Vec<String> = all_params(robot).iter().map(|(n, _)| format!("{t} {n}")).collect();
    format!("int {stem}_{name}(const {stem}_pose *q, {}{extra})", params.join(", "))
}

fn c_header(about: &About, float: Float, stem: &str) -> String {
    let robot = about.robot;
    let t = float.c();
    let guard = format!("{}_H", stem.to_uppercase());
    let mut h = format!(
        "/* EPD IDA-PBC controller for {}, in its own coordinates (C99, {t}).\n * \
         @generated by designer — do not edit. Compile with {}.c; no libm, no system header.\n * \
         Domain: {}.\n * The caller passes the cosine and sine of every angle. Every function returns 0 when it wrote \
         its result, otherwise a refusal code below (nothing written). */\n#ifndef {guard}\n#define {guard}\n\n#include \"{}.h\"\n\n",
        robot.title,
        chained_stem(robot, float),
        robot.domain,
        chained_stem(robot, float),
    );
    h.push_str(&format!("#define {}_ORDER {}\n", stem.to_uppercase(), robot.z.len()));
    for (_, c, v) in CODES {
        h.push_str(&format!("#define {}_{c} {v}\n", stem.to_uppercase()));
    }
    h.push_str("\ntypedef struct {\n");
    for (n, doc) in &robot.code.pose {
        h.push_str(&format!("    {t} {n}; /* {doc} */\n"));
    }
    h.push_str(&format!("}} {stem}_pose;\n\n"));
    for (name, extra) in c_functions(robot, float) {
        h.push_str(&format!("{};\n", c_signature(robot, float, stem, name, &extra)));
    }
    h.push_str(&format!("\n#endif /* {guard} */\n"));
    h
}

fn c_functions(robot: &Robot, float: Float) -> Vec<(&'static str, String)> {
    let t = float.c();
    let n = robot.z.len();
    vec![
        ("check", String::new()),
        ("chained_coordinates", format!(", {t} z[{n}]")),
        ("inputs", format!(", const {t} w[2], {t} u[2]")),
        ("control", format!(", {t} u[2]")),
        ("lyapunov", format!(", {t} *v")),
    ]
}

fn c_source(about: &About, float: Float, stem: &str) -> Result<String, TemplateError> {
    let robot = about.robot;
    let t = float.c();
    let lang = Lang::C(float);
    let f = formulas(robot, lang)?;
    let ch = chained_stem(robot, float);
    let fill = |s: &str| s.replace("{T}", t);
    let params: Vec<&str> = all_params(robot).iter().map(|(n, _)| *n).collect();
    let phys: Vec<&str> = robot.code.params.iter().map(|(n, _)| *n).collect();
    let sig = |name: &str, extra: &str| c_signature(robot, float, stem, name, extra);
    let static_params: String = phys.iter().map(|p| format!(", {t} {p}")).collect();
    let pass_phys: String = phys.iter().map(|p| format!(", {p}")).collect();
    let n = robot.z.len();
    // Every argument marked used: a robot's z or u may not read all of them.
    let voids: String = std::iter::once("q").chain(phys.iter().copied()).map(|a| format!("    (void){a};\n")).collect();
    let mut src = format!("/* @generated by designer — do not edit. */\n#include \"{stem}.h\"\n\n");
    let unpack: String = robot.code.pose.iter().map(|(n, _)| format!("    const {t} {n} = q->{n};\n")).collect();
    let check = checks(robot, lang, |k| format!("return {};", code(stem, k)));
    src.push_str(&format!("{} {{\n{unpack}{check}    return 0;\n}}\n\n", sig("check", "")));
    src.push_str(&format!(
        "static void {stem}_z(const {stem}_pose *q{static_params}, {t} z[{n}]) {{\n{voids}{}{}{}}}\n\n",
        fill(&f.z_head.0),
        f.z_head.1,
        f.z.iter().enumerate().map(|(k, e)| format!("    z[{k}] = {e};\n")).collect::<String>()
    ));
    src.push_str(&format!(
        "static void {stem}_u(const {stem}_pose *q{static_params}, const {t} w[2], {t} u[2]) {{\n{voids}{}{}    {{\n        const {t} u0 = {};\n        const {t} u1 = {};\n        u[0] = u0;\n        u[1] = u1;\n    }}\n}}\n\n",
        fill(&f.u_head.0),
        f.u_head.1,
        f.u[0],
        f.u[1],
    ));
    let overflow = code(stem, "Overflow");
    let not_finite = code(stem, "NotFinite");
    let first = format!(
        "    int status = {stem}_check(q, {});\n    if (status != 0) {{ return status; }}\n",
        params.join(", ")
    );
    src.push_str(&format!(
        "{} {{\n{first}    {stem}_z(q{pass_phys}, z);\n    return 0;\n}}\n\n",
        sig("chained_coordinates", &format!(", {t} z[{n}]"))
    ));
    src.push_str(&format!(
        "{} {{\n{first}    if (!(w[0] - w[0] == 0 && w[1] - w[1] == 0)) {{ return {not_finite}; }}\n    {{\n        {t} r[2];\n        {stem}_u(q{pass_phys}, w, r);\n        if (!(r[0] - r[0] == 0 && r[1] - r[1] == 0)) {{ return {overflow}; }}\n        u[0] = r[0];\n        u[1] = r[1];\n    }}\n    return 0;\n}}\n\n",
        sig("inputs", &format!(", const {t} w[2], {t} u[2]"))
    ));
    src.push_str(&format!(
        "{} {{\n{first}    {{\n        {t} z[{n}];\n        {t} w[2];\n        {t} r[2];\n        {stem}_z(q{pass_phys}, z);\n        {ch}_control(z, gamma, beta, w);\n        {stem}_u(q{pass_phys}, w, r);\n        if (!(r[0] - r[0] == 0 && r[1] - r[1] == 0)) {{ return {overflow}; }}\n        u[0] = r[0];\n        u[1] = r[1];\n    }}\n    return 0;\n}}\n\n",
        sig("control", &format!(", {t} u[2]"))
    ));
    src.push_str(&format!(
        "{} {{\n{first}    {{\n        {t} z[{n}];\n        {t} r;\n        {stem}_z(q{pass_phys}, z);\n        r = {ch}_lyapunov(z, gamma, beta);\n        if (!(r - r == 0)) {{ return {overflow}; }}\n        *v = r;\n    }}\n    return 0;\n}}\n",
        sig("lyapunov", &format!(", {t} *v"))
    ));
    Ok(src)
}
