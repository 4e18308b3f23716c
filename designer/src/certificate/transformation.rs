//! The change of coordinates of a robot to chained form, proven exactly
//! (`crate::robot`): with `c = cos θ`, `s = sin θ` as ring variables modulo
//! `c² + s² − 1`,
//!
//! - `robot.chained`: `ż = (w1, w2, z2·w1, …, z_{n−1}·w1)` along the robot's
//!   kinematics, with `w = M(q)·u`: every numerator of `ż_k − chained_k`
//!   reduces to 0;
//! - `robot.inputs`: `M(q)·u(q, w) = w` for the stated inverse, and `det M`
//!   is `± const·` a product of the domain's nonvanishing quantities
//!   (`cos θ`, `cos φ`, `L > 0`), so `M` is invertible on the whole domain.

use super::Check;
use crate::algebra::{Poly, display};
use crate::robot::{Frac, Robot};

/// The checks of `robot`'s transformation.
pub fn transformation(robot: &Robot) -> Vec<Check> {
    vec![chained(robot), inputs(robot)]
}

fn chained(robot: &Robot) -> Check {
    let residuals: Vec<(String, Poly)> = (0..robot.z.len())
        .map(|k| (format!("ż{} − (chained form)", k + 1), robot.reduce(&robot.zdot(k).sub(&robot.chained(k)).num)))
        .collect();
    Check::new(
        "robot.chained",
        "issue 14: change of coordinates",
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

fn inputs(robot: &Robot) -> Check {
    let check = Check::new(
        "robot.inputs",
        "issue 14: input transformation",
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
    let mut allowed = robot.nonzero.clone();
    allowed.extend((robot.ring.nstate()..robot.ring.nvars()).filter(|&v| robot.ring.assumption(v).is_some()));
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
