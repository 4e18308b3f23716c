//! The `epd-park` section of a robot's file: `templates/robot_park.rs.tera`
//! with the chained supervisor of `templates/park.rs.tera` inside, filled
//! with the exact constants of [`crate::hybrid`] (σ-process and kick gains,
//! certified by `park.approach` and `park.kick`) and the robot's own: the
//! powers of metres of its chained coordinates, its limits and stop box.

use serde::Serialize;
use tera::Context;

use crate::codegen::Precision;
use crate::codegen::template::{self, TemplateError};
use crate::hybrid::{KICK_RATES, approach_gains, kick_gains};
use crate::robot::RobotKind;

/// The skeleton of the robot's `park` module.
pub const ROBOT_PARK: &str = include_str!("../../../../templates/robot_park.rs.tera");
/// The skeleton of the chained supervisor.
pub const SUPERVISOR: &str = include_str!("../../../../templates/park.rs.tera");
/// The chained supervisor in C.
pub const SUPERVISOR_C: &str = include_str!("../../../../templates/park.c.tera");
/// The C header's park declarations.
pub const ROBOT_PARK_H: &str = include_str!("../../../../templates/robot_park.h.tera");
/// The C source's park definitions.
pub const ROBOT_PARK_C: &str = include_str!("../../../../templates/robot_park.c.tera");

/// `e^(−0.05)`: how much `y1` shrinks per step of the approach's prediction.
fn shrink() -> f64 {
    (-0.05f64).exp()
}

/// A value as a literal of `precision` (`{:?}` of the rounded value: the
/// shortest text that reads back to it).
fn literal(value: f64, precision: Precision) -> String {
    match precision {
        Precision::Double => format!("{value:?}"),
        Precision::Single => format!("{:?}", value as f32),
    }
}

fn array(values: &[f64], precision: Precision) -> String {
    format!("[{}]", values.iter().map(|&v| literal(v, precision)).collect::<Vec<_>>().join(", "))
}

/// "No limit" in a stop box: the largest finite value (C has no infinity
/// without `math.h`; every finite `|z|` is below it, as below infinity).
fn unbounded(precision: Precision) -> f64 {
    match precision {
        Precision::Double => f64::MAX,
        Precision::Single => f64::from(f32::MAX),
    }
}

fn to_f64(r: &num_rational::BigRational) -> f64 {
    crate::notation::expr::to_f64(r)
}

#[derive(Serialize)]
struct SupervisorContext {
    float: &'static str,
    law: String,
    approach_gains: String,
    kick_gains: String,
    shrink: String,
    sqrt_magic: &'static str,
    sqrt_steps: usize,
}

/// The chained supervisor's items for order `n`, reading the certified law at `law`.
pub fn supervisor(n: usize, precision: Precision, law: &str) -> Result<String, TemplateError> {
    let k: Vec<f64> = approach_gains(n).iter().map(to_f64).collect();
    let rows: Vec<String> = KICK_RATES
        .iter()
        .map(|&rate| array(&kick_gains(n, rate).iter().map(to_f64).collect::<Vec<_>>(), precision))
        .collect();
    let context = SupervisorContext {
        float: precision.rust(),
        law: law.to_string(),
        approach_gains: array(&k, precision),
        kick_gains: format!("[{}]", rows.join(", ")),
        shrink: literal(shrink(), precision),
        sqrt_magic: match precision {
            Precision::Double => "0x1FF8_0000_0000_0000",
            Precision::Single => "0x1FC0_0000",
        },
        sqrt_steps: match precision {
            Precision::Double => 5,
            Precision::Single => 4,
        },
    };
    template::render_text("park.rs.tera", SUPERVISOR, &context_of("park.rs.tera", &context)?)
}

#[derive(Serialize)]
struct ParkContext {
    robot: &'static str,
    ty: &'static str,
    turn: &'static str,
    chained: String,
    refusal: &'static str,
    supervisor: String,
    powers: String,
    heading_max_tan: String,
    hitch_max_tan: String,
    speed: String,
    turn_limit: String,
    tan_steer: String,
    stop_box: String,
    defaults_doc: String,
}

/// The powers of metres of the chained coordinates of `kind`.
pub fn length_powers(kind: RobotKind) -> &'static [i32] {
    match kind {
        RobotKind::Unicycle => &[0, 1, 1],
        RobotKind::Car => &[1, -1, 0, 1],
        RobotKind::CarTrailer => &[1, -2, -1, 0, 1],
    }
}

/// The `park` module of `kind`'s file in one precision; `chained` is the path
/// of the chained module from the items of that precision (`chained`,
/// `super::chained::single`).
pub fn robot(kind: RobotKind, precision: Precision, chained: &str) -> Result<String, TemplateError> {
    let n = kind.order();
    let law = format!("super::super::{chained}");
    let lit = |v: f64| literal(v, precision);
    let ty = precision.rust();
    let speed = defaults(kind).0;
    let stop_box = format!("[{}]", stop_box(kind, precision, |v| literal(v, precision), "p.hitch").join(", "));
    let defaults_doc = match kind {
        RobotKind::Unicycle => "The defaults: `|v| ≤ 0.5 m/s`, `|ω| ≤ 1 rad/s`, `ℓ = 1`, cruise, parked within 1 cm \
                                 and 1° (the stop box), windows of 0.3 s with ratio ½, kicks up to 8, goal at the \
                                 origin with heading 0."
            .to_string(),
        _ => "The defaults: `|v| ≤ 1 m/s`, `|φ̇| ≤ 1 rad/s`, `|φ| ≤ 0.6 rad`, `ℓ = 1`, cruise, parked within 5 cm and \
              2° (the stop box), windows of 0.3 s with ratio ½, kicks up to 8, goal at the origin with heading 0."
            .to_string(),
    };
    let refusal = match precision {
        Precision::Double => "super::Refusal",
        Precision::Single => "super::super::Refusal",
    };
    let context = ParkContext {
        robot: kind.name(),
        ty,
        turn: match kind {
            RobotKind::Unicycle => "ω",
            _ => "φ̇",
        },
        chained: chained.to_string(),
        refusal,
        supervisor: supervisor(n, precision, &law)?,
        powers: format!("{:?}", length_powers(kind)),
        heading_max_tan: lit(1.5f64.tan()),
        hitch_max_tan: lit(1.2f64.tan()),
        speed: lit(speed),
        turn_limit: lit(1.0),
        tan_steer: lit(0.6f64.tan()),
        stop_box,
        defaults_doc,
    };
    template::render_text("robot_park.rs.tera", ROBOT_PARK, &context_of("robot_park.rs.tera", &context)?)
}

/// The default speed limit and pose tolerance (distance, heading) of `kind`.
fn defaults(kind: RobotKind) -> (f64, f64, f64) {
    let deg = std::f64::consts::PI / 180.0;
    match kind {
        RobotKind::Unicycle => (0.5, 0.01, deg),
        _ => (1.0, 0.05, 2.0 * deg),
    }
}

/// The default stop box of `kind` as expressions (`lit` spells a constant,
/// `hitch` names the hitch length): inside it the pose is within the default
/// tolerance (the derivation is `designer_sim::robot::park::stop_box`'s).
fn stop_box(kind: RobotKind, precision: Precision, lit: impl Fn(f64) -> String, hitch: &str) -> Vec<String> {
    let (_, distance, heading) = defaults(kind);
    let half = std::f64::consts::FRAC_1_SQRT_2;
    let free = lit(unbounded(precision));
    match kind {
        RobotKind::Unicycle => vec![lit(heading), lit(distance * half), lit(distance * half)],
        RobotKind::Car => vec![lit(distance * half), free, lit(heading.tan()), lit(distance * half)],
        RobotKind::CarTrailer => {
            // r = (d_tol − 2·d·sin(θ_tol/4))/√2, |θ1|, |Δ| ≤ θ_tol/2
            let r = format!(
                "({} - {} * {hitch} * {}) * {}",
                lit(distance),
                lit(2.0),
                lit((heading / 4.0).sin()),
                lit(half)
            );
            let t = lit((heading / 2.0).tan());
            vec![r.clone(), free, format!("{t} / {hitch}"), t, r]
        }
    }
}

/// The C literals the park templates need, in one precision.
#[derive(Serialize)]
struct CLiterals {
    zero: String,
    one: String,
    two: String,
    three: String,
    six: String,
    half: String,
    one_half: String,
    hundred: String,
    step: String,
    shrink: String,
    epd_margin: String,
    plan_margin: String,
    epsilon: String,
    excursion: String,
    heading_max_tan: String,
    hitch_max_tan: String,
    speed: String,
    turn: String,
    tan_steer: String,
    window: String,
    kick_reach: String,
}

#[derive(Serialize)]
struct CContext<'a> {
    robot: &'static str,
    ty: &'static str,
    stem: &'a str,
    guard: String,
    s: String,
    #[serde(rename = "S")]
    upper: String,
    #[serde(rename = "G")]
    mode_prefix: String,
    ctx: String,
    within: String,
    /// The prefix of the supervisor's static functions (`epd_car_sv`).
    sv: String,
    chained: String,
    n: usize,
    n1: usize,
    n2: usize,
    order: usize,
    bits: &'static str,
    sqrt_magic: &'static str,
    sqrt_steps: usize,
    approach_gains: String,
    kick_gains: String,
    powers: String,
    stop_box: Vec<String>,
    params_args: String,
    args: String,
    all_params: Vec<&'a str>,
    physical: &'a [&'static str],
    turn_ascii: &'static str,
    lit: CLiterals,
    supervisor: String,
}

/// The C park section of `kind`'s files in one precision: the header's
/// declarations and the source's definitions (the supervisor inside).
pub fn c(
    kind: RobotKind,
    precision: Precision,
    stem: &str,
    physical: &[&'static str],
) -> Result<(String, String), TemplateError> {
    let n = kind.order();
    let lit = |v: f64| crate::codegen::c::literal(precision, v);
    let init = |values: Vec<String>| format!("{{ {} }}", values.join(", "));
    let k: Vec<String> = approach_gains(n).iter().map(|r| lit(to_f64(r))).collect();
    let rows: Vec<String> =
        KICK_RATES.iter().map(|&rate| init(kick_gains(n, rate).iter().map(|r| lit(to_f64(r))).collect())).collect();
    let ty = precision.c();
    let guard = stem.to_uppercase();
    let s = format!("{stem}_park");
    let mut all_params = vec!["gamma", "beta"];
    all_params.extend(physical.iter().copied());
    let params_args = all_params.iter().map(|p| format!("{ty} {p}")).collect::<Vec<_>>().join(", ");
    let args = format!("const {stem}_pose *q, {params_args}");
    let (speed, _, _) = defaults(kind);
    let mut context = CContext {
        robot: kind.name(),
        ty,
        stem,
        guard: guard.clone(),
        upper: s.to_uppercase(),
        mode_prefix: guard,
        ctx: format!("{s}_ctx"),
        within: format!("{s}_within"),
        sv: format!("{stem}_sv"),
        s,
        chained: crate::codegen::c::stem(precision, &format!("order{n}")),
        n,
        n1: n - 1,
        n2: n - 2,
        order: n,
        bits: match precision {
            Precision::Double => "unsigned long long",
            Precision::Single => "unsigned int",
        },
        sqrt_magic: match precision {
            Precision::Double => "0x1FF8000000000000ULL",
            Precision::Single => "0x1FC00000U",
        },
        sqrt_steps: match precision {
            Precision::Double => 5,
            Precision::Single => 4,
        },
        approach_gains: init(k),
        kick_gains: init(rows),
        powers: init(length_powers(kind).iter().map(i32::to_string).collect()),
        stop_box: stop_box(kind, precision, lit, "hitch"),
        params_args,
        args,
        all_params,
        physical,
        turn_ascii: match kind {
            RobotKind::Unicycle => "omega",
            _ => "phi_dot",
        },
        lit: CLiterals {
            zero: lit(0.0),
            one: lit(1.0),
            two: lit(2.0),
            three: lit(3.0),
            six: lit(6.0),
            half: lit(0.5),
            one_half: lit(1.5),
            hundred: lit(100.0),
            step: lit(0.05),
            shrink: lit(shrink()),
            epd_margin: lit(0.9),
            plan_margin: lit(0.95),
            epsilon: lit(1e-12),
            excursion: lit(3.0),
            heading_max_tan: lit(1.5f64.tan()),
            hitch_max_tan: lit(1.2f64.tan()),
            speed: lit(speed),
            turn: lit(1.0),
            tan_steer: lit(0.6f64.tan()),
            window: lit(0.3),
            kick_reach: lit(8.0),
        },
        supervisor: String::new(),
    };
    // The supervisor's statics get their own prefix (`epd_car_sv_…`), apart from the park API's.
    let (s, upper) = (context.s.clone(), context.upper.clone());
    context.s = context.sv.clone();
    context.upper = context.sv.to_uppercase();
    let ctx = context_of("park.c.tera", &context)?;
    context.supervisor = template::render_text("park.c.tera", SUPERVISOR_C, &ctx)?;
    (context.s, context.upper) = (s, upper);
    let ctx = context_of("robot_park.c.tera", &context)?;
    let header = template::render_text("robot_park.h.tera", ROBOT_PARK_H, &ctx)?;
    let source = template::render_text("robot_park.c.tera", ROBOT_PARK_C, &ctx)?;
    Ok((header, source))
}

fn context_of(name: &'static str, value: &impl Serialize) -> Result<Context, TemplateError> {
    Context::from_serialize(value).map_err(|e| TemplateError::Render { name, message: e.to_string() })
}
