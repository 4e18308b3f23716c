//! The certificate of `epd-park`'s escape (`docs/reach.md`): what makes the
//! hybrid law reach the target once the EPD law stops making progress.
//!
//! - `park.approach`: the σ-process is exponentially stable — the
//!   characteristic polynomial of `Ā − e0·K`, computed as a determinant, is
//!   exactly `∏(s + λ_i)` with every `λ_i > 0`;
//! - `park.kick`: for each rate `μ` the kick's straightened chain has the
//!   characteristic polynomial `(s + μ)^(n−2)`;
//! - `park.target`: `S(x)` does not depend on `x1` or `xn`, so `y = x − p*`
//!   with `p* = (a, 0, …, 0, e)` is again chained; `p*` is on the target set
//!   (`Hs(p*) = ½(a² + e² − 2β)`, zero for `a² + e² = 2β`, and `x3(p*) = 0`)
//!   and at rest under the law (`u(p*) = 0`);
//! - `scaling.orbit`: the scaled law `σ(x)·u(x)` (time scaling) has the closed
//!   loop `σ·(J − R)∇H` and `V̇ = −σQ`.

use num_rational::BigRational;

use super::Check;
use crate::algebra::matrix::{PolyMatrix, gradient};
use crate::algebra::{Poly, Ring, add, compose, from_big, mul, sub};
use crate::control_law::ControlLaw;
use crate::hybrid::{KICK_RATES, approach_gains, approach_poles, kick_gains};
use crate::plant::Plant;

/// `park.approach`.
pub fn approach(n: usize) -> Check {
    approach_with(n, &approach_gains(n))
}

/// `park.approach` for the gains `k` (a mutation test gives wrong ones).
pub fn approach_with(n: usize, k: &[BigRational]) -> Check {
    let builder = Check::new(
        "park.approach",
        "docs/reach.md#the-approach",
        "det(sI − (Ā − e0·K)) = ∏(s + λ_i), λ_i = 1, 2, 3, … > 0: the σ-process u = (−y1, −K·ξ) is exponentially stable",
    );
    let ring = Ring::new(vec!["s".into()], vec![]);
    let m = n - 1;
    let mut matrix = PolyMatrix::zeros(&ring, m, m);
    let s = ring.var(0);
    for (j, kj) in k.iter().enumerate() {
        let entry = if j == 0 { add(&s, &constant(&ring, kj)) } else { constant(&ring, kj) };
        matrix.set(0, j, entry);
    }
    for i in 1..m {
        matrix.set(i, i, sub(&s, &ring.rational(i as i64, 1)));
        matrix.set(i, i - 1, ring.rational(1, 1));
    }
    let target = approach_poles(n).iter().fold(ring.rational(1, 1), |acc, l| mul(&acc, &add(&s, &constant(&ring, l))));
    let residual = sub(&matrix.determinant(), &target);
    let shown = k.iter().map(BigRational::to_string).collect::<Vec<_>>().join(", ");
    builder.zero_residuals(
        [("det(sI − Ā + e0K) − ∏(s + λ_i)".to_string(), &residual)],
        format!("K = ({shown}); the determinant expands to ∏(s + λ_i)"),
    )
}

/// `park.kick`.
pub fn kick(n: usize) -> Check {
    kick_with(n, |rate| kick_gains(n, rate))
}

/// `park.kick` for the gains `gains(rate)` (a mutation test gives wrong ones).
pub fn kick_with(n: usize, gains: impl Fn((i64, i64)) -> Vec<BigRational>) -> Check {
    let builder = Check::new(
        "park.kick",
        "docs/reach.md#the-kick",
        "for μ = 2, 1, 1/2, 1/4: det(sI − (N − e0·g_μ)) = (s + μ)^(n−2): the kick straightens y2, …, y(n−1)",
    );
    let ring = Ring::new(vec!["s".into()], vec![]);
    let s = ring.var(0);
    let m = n - 2;
    let mut residuals = Vec::new();
    for rate in KICK_RATES {
        let g = gains(rate);
        let mut matrix = PolyMatrix::zeros(&ring, m, m);
        for (j, gj) in g.iter().enumerate() {
            let entry = if j == 0 { add(&s, &constant(&ring, gj)) } else { constant(&ring, gj) };
            matrix.set(0, j, entry);
        }
        for i in 1..m {
            matrix.set(i, i, s.clone());
            matrix.set(i, i - 1, ring.rational(-1, 1));
        }
        let mu = add(&s, &ring.rational(rate.0, rate.1));
        let target = (0..m).fold(ring.rational(1, 1), |acc, _| mul(&acc, &mu));
        residuals.push((format!("μ = {}/{}: det − (s + μ)^{m}", rate.0, rate.1), sub(&matrix.determinant(), &target)));
    }
    builder.zero_residuals(
        residuals.iter().map(|(l, p)| (l.clone(), p)),
        format!("all four determinants expand to (s + μ)^{m}"),
    )
}

/// `park.target`.
pub fn target(plant: &Plant, law: &ControlLaw) -> Check {
    let n = plant.n();
    let builder = Check::new(
        "park.target",
        "docs/reach.md#the-target-point",
        "∂S/∂x1 = ∂S/∂xn = 0; p* = (a, 0, …, 0, e) has Hs(p*) = ½(a² + e² − 2β), x3(p*) = 0 and u(p*) = 0",
    );
    let Some(u) = law.u.as_polynomial() else {
        return builder.fails("the law is not a polynomial", "u rational");
    };
    let mut residuals: Vec<(String, Poly)> = Vec::new();
    for (i, j, entry) in plant.s.nonzero_entries() {
        for (v, d) in [0, n - 1].iter().zip(gradient(entry, &[0, n - 1])) {
            residuals.push((format!("∂S[{}, {}]/∂x{}", i + 1, j + 1, v + 1), d));
        }
    }
    // p* in a ring over (a, e) and the parameters γ, β.
    let ring = Ring::new(vec!["a".into(), "e".into()], plant.ring.parameters().to_vec());
    let images: Vec<Poly> = (0..plant.ring.nvars())
        .map(|v| match v {
            0 => ring.var(0),
            v if v == n - 1 && n > 3 => ring.var(1),
            v if v < n => ring.zero(),
            v => ring.var(2 + (v - n)),
        })
        .collect();
    let e = if n > 3 { ring.var(1) } else { ring.zero() };
    let half = ring.rational(1, 2);
    let level = mul(
        &half,
        &sub(&add(&mul(&ring.var(0), &ring.var(0)), &mul(&e, &e)), &mul(&ring.rational(2, 1), &ring.param("beta"))),
    );
    let hs = sub(&plant_energy(plant), &plant.ring.param("beta"));
    residuals.push(("Hs(p*) − ½(a² + e² − 2β)".into(), sub(&compose(&hs, &images), &level)));
    residuals.push(("x3(p*)".into(), compose(&plant.ring.x(3), &images)));
    for (k, uk) in u.iter().enumerate() {
        residuals.push((format!("u{}(p*)", k + 1), compose(uk, &images)));
    }
    builder.zero_residuals(
        residuals.iter().map(|(l, p)| (l.clone(), p)),
        "S is free of x1 and xn; Hs(p*), x3(p*) and u(p*) expand as stated",
    )
}

/// `½|x_ℓ|²` over the partition's `ℓ` coordinates (Proposition 4's `H_ℓ`).
fn plant_energy(plant: &Plant) -> Poly {
    let half = plant.ring.rational(1, 2);
    plant
        .partition
        .ell
        .iter()
        .fold(plant.ring.zero(), |acc, &i| add(&acc, &mul(&half, &mul(&plant.ring.var(i), &plant.ring.var(i)))))
}

/// `scaling.orbit`, from the checks of the unscaled law: linear in `u`.
pub fn scaling(earlier: &[Check]) -> Check {
    let builder = Check::new(
        "scaling.orbit",
        "docs/reach.md#time-scaling",
        "for every scalar σ(x): S(x)·σu(x) = σ·(J − R)∇H and V̇ = −σ·Q along the scaled loop",
    );
    let needed = ["law.closed_loop", "identity.lyapunov_rate"];
    let missing: Vec<&str> = needed
        .iter()
        .filter(|id| !earlier.iter().any(|c| c.id == **id && c.verdict == super::Verdict::Holds))
        .copied()
        .collect();
    if missing.is_empty() {
        builder.holds(
            "by linearity in u from law.closed_loop and identity.lyapunov_rate: σ·(S·u − (J − R)∇H) = 0 and \
             ∇V·S·(σu) + σQ = σ·(∇V·S·u + Q) = 0; saturate σ = min(1, 1/r) > 0, cruise σ = 1/r > 0 where u ≠ 0",
        )
    } else {
        builder.fails("a check of the unscaled law does not hold", missing.join(", "))
    }
}

fn constant(ring: &Ring, r: &BigRational) -> Poly {
    ring.constant(from_big(r))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certificate::Verdict;

    #[test]
    fn the_escape_s_checks_hold_for_the_robots_orders_and_fail_for_a_wrong_gain() {
        let verdicts = crate::symbolic_thread::run(|| {
            let mut out = Vec::new();
            for n in 3..=5 {
                out.push((format!("approach {n}"), approach(n).verdict, Verdict::Holds));
                out.push((format!("kick {n}"), kick(n).verdict, Verdict::Holds));
                let mut k = approach_gains(n);
                k[n - 2] += BigRational::from_integer(1.into());
                out.push((format!("approach {n}, K off by 1"), approach_with(n, &k).verdict, Verdict::Fails));
                let wrong = kick_with(n, |rate| {
                    let mut g = kick_gains(n, rate);
                    g[0] = -g[0].clone();
                    g
                });
                out.push((format!("kick {n}, a sign flipped"), wrong.verdict, Verdict::Fails));
                let plant = crate::plant::Plant::chained(n);
                let design = crate::design::Design::proposition4(&plant);
                let law = crate::control_law::ControlLaw::derive(&plant, &design);
                out.push((format!("target {n}"), target(&plant, &law).verdict, Verdict::Holds));
            }
            out
        });
        for (what, got, want) in verdicts {
            assert_eq!(got, want, "{what}");
        }
    }
}
