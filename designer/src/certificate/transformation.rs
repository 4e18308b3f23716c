//! The change of coordinates of a robot to chained form, proven exactly
//! (`crate::robot`): with `c = cos θ`, `s = sin θ` as ring variables modulo
//! `c² + s² − 1`,
//!
//! - `robot.chained`: `ż = (w1, w2, z2·w1, …, z_{n−1}·w1)` along the robot's
//!   kinematics, with `w = M(q)·u`: every numerator of `ż_k − chained_k`
//!   reduces to 0;
//! - `robot.inputs`: `M(q)·u(q, w) = w` for the stated inverse, and `det M`
//!   is `± const·` a product of the domain's nonvanishing quantities
//!   (`cos θ`, `cos φ`, `L > 0`), so `M` is invertible on the whole domain;
//! - `robot.denominators`: every denominator of `z`, of the vector fields, of
//!   `M` and of its inverse is such a product, so nothing divides by zero on
//!   the domain (the identities above are identities of functions there);
//! - `robot.jacobian`: `det ∂z/∂q` is such a product too, so `z` is a local
//!   diffeomorphism at every configuration of the domain;
//! - `robot.pose`: the emitted code's bindings of the model's trigonometric
//!   variables, read back from their text as polynomials in the pose's own
//!   cosines and sines, are cosine–sine pairs (modulo the pose's
//!   `cos² + sin² = 1`), a plain renaming binds `c ← cos_X` and `s ← sin_X`
//!   of one angle `X`, and the model's heading of `(x, y)` (`ẋ/v`, `ẏ/v`)
//!   becomes the pose's `cos θ`, `sin θ` — so for the trailer, carried in
//!   `Δ = θ0 − θ1`, the code's `cos Δ`, `sin Δ` are those of `θ0 − θ1`.

use super::Check;
use crate::algebra::{Assumption, Poly, PolyMatrix, add, compose, display, mul};
use crate::robot::{Frac, RobotModel};

/// The checks of `robot`'s transformation.
pub fn transformation(robot: &RobotModel) -> Vec<Check> {
    vec![chained(robot), inputs(robot), denominators(robot), jacobian(robot), pose(robot)]
}

fn pose(robot: &RobotModel) -> Check {
    let check = Check::new(
        "robot.pose",
        "docs/robots.md#the-certificate: the pose the code reads",
        "the code's cosines and sines are those of the pose's angles, and its heading is the pose's".to_string(),
    );
    let fields: Vec<&str> = robot.code.pose.iter().map(|(n, _)| *n).collect();
    let ring = crate::algebra::Ring::new(fields.iter().map(|f| f.to_string()).collect(), vec![]);
    let index = |name: &str| fields.iter().position(|f| *f == name);
    let relations: Vec<Poly> = robot
        .code
        .unit
        .iter()
        .filter_map(|(c, s)| {
            let (c, s) = (ring.var(index(c)?), ring.var(index(s)?));
            Some(crate::algebra::sub(&add(&mul(&c, &c), &mul(&s, &s)), &ring.constant(1.into())))
        })
        .collect();
    let reduce = |p: &Poly| relations.iter().fold(p.clone(), |acc, rel| acc.quot_rem(rel, false).1);
    // The image of every ring variable the pose binds (zero for the others,
    // which the checked expressions must not read).
    let mut images = vec![ring.zero(); robot.ring.nvars()];
    let mut bound = vec![false; robot.ring.nvars()];
    for angle in &robot.angles {
        for v in [angle.cos, angle.sin] {
            let Some((_, text)) = robot.code.bindings.iter().find(|(b, _)| *b == v) else {
                return check.not_proven(format!("`{}` has no binding to the pose", robot.ring.name(v)));
            };
            match crate::formula::parse(text, &fields) {
                Ok(f) => images[v] = f.evaluate(&crate::spec::convert::Polynomials::new(&ring, None)),
                Err(e) => {
                    return check.not_proven(format!("the binding `{text}` is not a polynomial of the pose: {e}"));
                }
            }
            bound[v] = true;
        }
        let (c, s) = (&images[angle.cos], &images[angle.sin]);
        // A renaming must pair c with cos_X and s with sin_X of the same X.
        let names = [angle.cos, angle.sin].map(|v| robot.code.bindings.iter().find(|(b, _)| *b == v).map(|(_, t)| *t));
        if let [Some(tc), Some(ts)] = names
            && index(tc).is_some()
            && index(ts).is_some()
            && (tc.strip_prefix("cos_").is_none() || tc.strip_prefix("cos_") != ts.strip_prefix("sin_"))
        {
            return check
                .fails(format!("`{tc}`, `{ts}` are not the cosine and sine of one angle"), format!("{tc}, {ts}"));
        }
        let unit = reduce(&crate::algebra::sub(&add(&mul(c, c), &mul(s, s)), &ring.constant(1.into())));
        if !unit.is_zero() {
            return check.fails(
                format!("the code's pair for {} is not a cosine–sine pair", robot.ring.name(angle.theta)),
                display(&unit, 4),
            );
        }
    }
    // The heading of (x, y): the coefficients of v in ẋ and ẏ.
    let Some((cos_h, sin_h)) = robot.code.unit.first().and_then(|(c, s)| Some((index(c)?, index(s)?))) else {
        return check.not_proven("the pose has no heading".to_string());
    };
    for (k, target) in [(0, cos_h), (1, sin_h)] {
        let g = &robot.fields[0][k];
        let reads_unbound = [&g.num, &g.den]
            .iter()
            .any(|p| p.into_iter().any(|t| t.exponents.iter().enumerate().any(|(v, &e)| e > 0 && !bound[v])));
        if reads_unbound || !g.den.is_one() {
            return check
                .not_proven(format!("the heading {} is not a polynomial of the bound trigonometric values", k));
        }
        let residual = reduce(&crate::algebra::sub(&compose(&g.num, &images), &ring.var(target)));
        if !residual.is_zero() {
            return check
                .fails(format!("the model's heading is not the pose's {}", fields[target]), display(&residual, 4));
        }
    }
    check.holds(format!(
        "{} angle(s): cosine–sine pairs of the pose; the heading of (x, y) is ({}, {})",
        robot.angles.len(),
        fields[cos_h],
        fields[sin_h]
    ))
}

/// The ring variables nonzero on the domain: the listed cosines and the
/// parameters declared positive.
fn allowed(robot: &RobotModel) -> Vec<usize> {
    let mut allowed = robot.nonzero.clone();
    let r = &robot.ring;
    allowed.extend((r.nstate()..r.nvars()).filter(|&v| r.assumption(v) == Some(Assumption::Positive)));
    allowed
}

fn denominators(robot: &RobotModel) -> Check {
    let check = Check::new(
        "robot.denominators",
        "docs/robots.md#the-certificate: the domain of the transformation",
        "every denominator of z, of the kinematics, of M and of M⁻¹ is nonzero on the domain".to_string(),
    );
    let allowed = allowed(robot);
    let named = |stem: &str, fracs: &[Frac]| -> Vec<(String, Frac)> {
        fracs.iter().enumerate().map(|(k, f)| (format!("{stem}{}", k + 1), f.clone())).collect()
    };
    let mut all = named("z", &robot.z);
    for (j, g) in robot.fields.iter().enumerate() {
        all.extend(named(&format!("g{}·", j + 1), g));
    }
    for (i, row) in robot.input_map.iter().enumerate() {
        all.extend(named(&format!("M{}", i + 1), row));
    }
    all.extend(named("u", &robot.inverse_inputs));
    for (label, f) in &all {
        let den = robot.reduce(&f.den);
        if !nonvanishing(&den, &allowed) {
            return check.not_proven(format!(
                "the denominator of {label}, {}, is not shown to be nonzero on {}",
                display(&den, 4),
                robot.domain
            ));
        }
    }
    check.holds(format!("all {} denominators are products of quantities nonzero on {}", all.len(), robot.domain))
}

fn jacobian(robot: &RobotModel) -> Check {
    let check = Check::new(
        "robot.jacobian",
        "Murray & Sastry 1993, chained form (docs/robots.md#the-certificate)",
        "det ∂z/∂q is nonzero on the domain: z is a local diffeomorphism there".to_string(),
    );
    let n = robot.configuration.len();
    let Some(det) = jacobian_determinant(robot) else {
        return check.fails(format!("z has {} components for {n} coordinates", robot.z.len()), String::new());
    };
    let allowed = allowed(robot);
    let shown = |p: &Poly| display(p, 3);
    if det.num.is_zero() {
        check.fails("det ∂z/∂q is identically 0".to_string(), "0".to_string())
    } else if nonvanishing(&det.num, &allowed) && nonvanishing(&det.den, &allowed) {
        check.holds(format!("det ∂z/∂q = ({}) / ({}), nonzero on {}", shown(&det.num), shown(&det.den), robot.domain))
    } else {
        check.not_proven(format!(
            "det ∂z/∂q = ({}) / (…) is not shown to be nonzero on {}",
            display(&det.num, 4),
            robot.domain
        ))
    }
}

/// `det ∂z/∂q`, simplified (numerator and denominator reduced, their gcd
/// cancelled); `None` when `z` has not one component per coordinate.
pub fn jacobian_determinant(robot: &RobotModel) -> Option<Frac> {
    let n = robot.configuration.len();
    if robot.z.len() != n {
        return None;
    }
    // Row k of ∂z/∂q over one common denominator d_k: P[k][j] = ∂z_k/∂q_j · d_k.
    let mut rows = Vec::with_capacity(n);
    let mut scale = robot.ring.constant(1.into());
    for z in &robot.z {
        let entries: Vec<Frac> = (0..n).map(|j| robot.simplify(&robot.partial(j, z))).collect();
        let d = entries.iter().fold(robot.ring.constant(1.into()), |d, e| {
            let g = d.gcd(&e.den);
            mul(&d, &e.den.try_div(&g).expect("the gcd divides"))
        });
        rows.push(entries.iter().map(|e| mul(&e.num, &d.try_div(&e.den).expect("a multiple"))).collect::<Vec<Poly>>());
        scale = mul(&scale, &d);
    }
    Some(robot.simplify(&Frac::ratio(PolyMatrix::from_rows(rows, n).determinant(), scale)))
}

fn chained(robot: &RobotModel) -> Check {
    let residuals: Vec<(String, Poly)> = (0..robot.z.len())
        .map(|k| (format!("ż{} − (chained form)", k + 1), robot.reduce(&robot.zdot(k).sub(&robot.chained(k)).num)))
        .collect();
    Check::new(
        "robot.chained",
        "Murray & Sastry 1993, chained form (docs/robots.md#the-certificate)",
        format!("ż = chained form of order {} in w = M(q)·u, modulo cos² + sin² = 1", robot.z.len()),
    )
    .zero_residuals(
        residuals.iter().map(|(l, p)| (l.clone(), p)),
        format!("all {} components reduce to 0 on {}", robot.z.len(), robot.domain),
    )
}

/// Whether `p` is `± const` times a product of powers of `allowed` variables.
fn nonvanishing(p: &Poly, allowed: &[usize]) -> bool {
    p.nterms() == 1
        && p.into_iter().all(|t| t.exponents.iter().enumerate().all(|(v, &e)| e == 0 || allowed.contains(&v)))
}

fn inputs(robot: &RobotModel) -> Check {
    let check = Check::new(
        "robot.inputs",
        "Murray & Sastry 1993, input transformation (docs/robots.md#the-certificate)",
        "w = M(q)·u is invertible on the domain, with u(q, w) = M(q)⁻¹·w".to_string(),
    );
    // M·u(q, w) − w = 0.
    for (i, row) in robot.input_map.iter().enumerate() {
        let mw =
            row.iter().zip(&robot.inverse_inputs).fold(Frac::poly(robot.ring.zero()), |a, (m, u)| a.add(&m.mul(u)));
        let residual = robot.reduce(&mw.sub(&Frac::poly(robot.ring.var(robot.chained_inputs[i]))).num);
        if !residual.is_zero() {
            return check.fails(format!("row {} of M·u(q, w) is not w{}", i + 1, i + 1), display(&residual, 6));
        }
    }
    let [[a, b], [c, d]] = [0, 1].map(|i| [0, 1].map(|j| robot.input_map[i][j].clone()));
    let det = robot.simplify(&a.mul(&d).sub(&b.mul(&c)));
    let det_num = robot.reduce(&det.num);
    let allowed = allowed(robot);
    // The denominator is a product of the fields' denominators: ± const · such a monomial.
    let den_ok = nonvanishing(&robot.reduce(&det.den), &allowed);
    if det_num.is_zero() {
        return check.fails("det M is identically 0", "0".to_string());
    }
    if nonvanishing(&det_num, &allowed) && den_ok {
        let shown = |p: &Poly| display(p, 3);
        check.holds(format!(
            "M·u(q, w) = w exactly; det M = ({}) / ({}), a product of quantities nonzero on {}",
            shown(&det_num),
            shown(&robot.reduce(&det.den)),
            robot.domain
        ))
    } else {
        check.not_proven(format!(
            "det M = ({}) / (…) is not shown to be nonzero on {}",
            display(&det_num, 4),
            robot.domain
        ))
    }
}
