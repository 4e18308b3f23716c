//! Proofs, for n = 4, of where a run ends, from its state at one time `T`
//! (each a few inequalities on that state; what is numerical is only the
//! integrated state itself).
//!
//! Exact facts used (closed loop, READING.md): with `I(t) = ∫_T^t x2²`,
//! `Hs(t) = Hs(T)·e^{−γI}` and `|x3(t)| = |x3(T)|·e^{−I}`; so a run reaches
//! the target (`Hs, x3 → 0`) iff `I(∞) = ∞`, and otherwise ends (LaSalle,
//! `V̇ = −x2²(x3² + γHs²)`) in the undesired set `{x2 = 0, w = 0}` with
//! `Hs(∞) = Hs(T)e^{−γI(∞)} ≠ 0` and `x3(∞) ≠ 0`. For n = 4 split
//! `y = (x1, x4)` along `d = (1, x3)`: `w = x1 + x3x4 = d·y`,
//! `c = x4 − x3x1`, and exactly
//!
//! ```text
//! H_ℓ = (w² + c²)/(2(1 + x3²)) + x2²/2,      ċ = x1·x3·x2².
//! ```
//!
//! For `Hs(T) > 0`, `H_ℓ` decreases, so `|x1| ≤ X1 = √(2H_ℓ(T))` and
//! `|c(t) − c(T)| ≤ X1·|x3(T)|·I(t)`.
//!
//! - [`floor`] (undesired): if for some `h* ∈ (0, Hs(T))`
//!   `(|c(T)| − X1|x3(T)|·ln(Hs(T)/h*)/γ)₊²/(2(1 + x3(T)²)) − β > h*`, then
//!   `Hs` never reaches `h*` (at the first time it did, `I = ln(Hs(T)/h*)/γ`
//!   and `Hs ≥ c²/(2(1 + x3²)) − β > h*`): `Hs(∞) ≥ h* > 0`.
//! - [`target`] (target): if `δ = √(2β) − |c(T)| > 0`, ending in the
//!   undesired set would need `c(∞)² = 2(1 + x3(∞)²)(β + Hs(∞)) > 2β`, i.e.
//!   `I(∞) ≥ I* = δ/(X1|x3(T)|)`, and then `V(∞) ≤ (Hs(T)²e^{−2γI*} +
//!   x3(T)²e^{−2I*})/2`. If that is below `target_tol²/2`, then either way
//!   `√(2V)` falls below `target_tol` at some finite time.
//! - [`not_reaching_target`] (undesired): the bootstrap on
//!   `E = (1 + x3²)x2² + w²`, `Ė = −2x2²[x2²x3² + γHs(1 + x3²) + w·x3·x4]`
//!   (exact), which bounds `I(∞)` when `x2` and `w` are already small.

use super::classify::w;
use crate::simulate::summary::partial_energy;

/// `(c, X1)` of an n = 4 state with `Hs > 0` and `x3 ≠ 0`.
fn split(x: &[f64], beta: f64) -> Option<(f64, f64, f64)> {
    let hs = partial_energy(x) - beta;
    (x.len() == 4 && hs > 0.0 && x[2] != 0.0).then(|| (x[3] - x[2] * x[0], (2.0 * (hs + beta)).sqrt(), hs))
}

/// For n = 4: a certified lower bound `h* > 0` on `Hs(∞)` (module documentation), the largest of a few tried.
pub fn floor(x: &[f64], gamma: f64, beta: f64) -> Option<f64> {
    let (c, x1_max, hs) = split(x, beta)?;
    let x3 = x[2].abs();
    let bound = c * c / (2.0 * (1.0 + x3 * x3)) - beta;
    let holds = |h: f64| {
        let shrunk = (c.abs() - x1_max * x3 * (hs / h).ln() / gamma).max(0.0);
        h > 0.0 && h < hs && shrunk * shrunk / (2.0 * (1.0 + x3 * x3)) - beta > h
    };
    [0.999, 0.99, 0.9, 0.5, 0.1, 0.01].iter().map(|f| f * bound).find(|&h| holds(h))
}

/// For n = 4: whether the run from `x` is proven to reach `√(2V) ≤ tol` at some finite time.
pub fn target(x: &[f64], gamma: f64, beta: f64, tol: f64) -> bool {
    let Some((c, x1_max, hs)) = split(x, beta) else {
        return false;
    };
    let delta = (2.0 * beta).sqrt() - c.abs();
    if delta <= 0.0 {
        return false;
    }
    let i_star = delta / (x1_max * x[2].abs());
    let v2 = (hs * (-gamma * i_star).exp()).powi(2) + (x[2] * (-i_star).exp()).powi(2);
    v2 < tol * tol
}

/// For n = 4: lower bounds `(Hs(∞), |x3(∞)|)` certified from the state `x`
/// at some time by the bootstrap on `E` (module documentation), if it closes.
pub fn not_reaching_target(x: &[f64], gamma: f64, beta: f64) -> Option<(f64, f64)> {
    if x.len() != 4 {
        return None;
    }
    let hs = partial_energy(x) - beta;
    let (x2, x3) = (x[1], x[2].abs());
    if hs <= 0.0 || x3 == 0.0 {
        return None;
    }
    let e = (1.0 + x3 * x3) * x2 * x2 + w(x).powi(2);
    let x4_max = (2.0 * (hs + beta)).sqrt();
    let cross = e.sqrt() * x3 * x4_max;
    let m = |i: f64| gamma * hs * (-gamma * i).exp() - cross;
    if m(0.0) <= 0.0 {
        return None;
    }
    // Candidate: twice the first estimate; it closes when E/(2m(I*)) < I*.
    let candidate = e / m(0.0);
    let closes = m(candidate) > 0.0 && e / (2.0 * m(candidate)) < candidate;
    closes.then(|| (hs * (-gamma * candidate).exp(), x3 * (-candidate).exp()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_split_of_the_partial_energy_is_exact() {
        for x in [[0.5, 1.0, 0.1, 0.9], [-0.3, 0.02, 0.7, 1.4], [2.0, -1.0, -0.4, 0.1]] {
            let (c, x3) = (x[3] - x[2] * x[0], x[2]);
            let split = (w(&x).powi(2) + c * c) / (2.0 * (1.0 + x3 * x3)) + 0.5 * x[1] * x[1];
            assert!((split - partial_energy(&x)).abs() < 1e-14, "{x:?}");
        }
    }

    #[test]
    fn the_floor_and_the_target_proof_exclude_each_other() {
        // Frozen x4 just above and below √(2β) = 1, x3 tiny: each proof decides its side only.
        let above = [0.3, 1e-4, 1e-7, 1.01];
        let below = [0.3, 1e-4, 1e-7, 0.99];
        assert!(floor(&above, 0.5, 0.5).is_some_and(|h| h > 0.009 && h < 0.0101));
        assert!(!target(&above, 0.5, 0.5, 1e-4));
        assert!(floor(&below, 0.5, 0.5).is_none());
        assert!(target(&below, 0.5, 0.5, 1e-4));
        // x3 not small: the drift of c is not bounded tightly enough for the target proof.
        assert!(!target(&[0.3, 1e-4, 0.1, 0.99], 0.5, 0.5, 1e-4));
    }
}
