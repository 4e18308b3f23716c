//! The a-priori bound on a design's work: once the spec is built (its
//! expressions expanded, each within the parser's limits) and before the law
//! is derived and the certificate expands anything, the number of terms of
//! the largest product below is bounded from the term counts of the inputs
//! alone, and a design whose bound is above the budget is refused with one line.
//!
//! What it does not bound: the least-squares law of an `S` whose columns are
//! not orthogonal (`adj(SᵀS)`, `det(SᵀS)`), the principal minors and the
//! sum-of-squares fallback of the sign checks, and `V̇` along `S·u` for a
//! design whose matching fails (the bound assumes `S·u = (J − R)∇H`).
//!
//! Every bound is structural, valid whatever cancels: `T(a ± b) ≤ T(a) + T(b)`
//! and `T(a·b) ≤ T(a)·T(b)`, where `T(p)` is the number of terms of `p`. With
//! `∇H_ℓ = g`, `∇H_0 = g0`, `f = (J − R)∇H` and `Hs = H_ℓ − β`:
//!
//! | product | bound |
//! |---|---|
//! | the closed loop `f_i` | `Σ_j (T(J_ij) + T(R_ij))·T(g_j)` |
//! | the law `Sᵀf` | `Σ_j T(S_ji)·T(f_j)` per input |
//! | `Q` (eq. (q)) | `Σ_ij T(R0_ij)·T(g0_i)·T(g0_j) + T(Hs)·Σ_ij (T(Rℓ_ij) + T(Rℓ_ji))·T(g_i)·T(g_j)` |
//! | `V = ½Hs² + H_0` | `T(Hs)² + T(H_0)` |
//! | `V̇ = ∇V·f` | `Σ_{i∈ℓ} T(Hs)·T(g_i)·T(f_i) + Σ_{i∈0} T(g0_i)·T(f_i)` |
//!
//! The budget, [`MAX_EXPANSION`] terms by default, is far above every shipped
//! design (the chained form of order 100: under 40 000, growing as `n²`) and below what
//! takes minutes and gigabytes; `--max-expansion` raises it.

use crate::algebra::{Poly, PolyMatrix};
use crate::design::Design;
use crate::error::LimitExceeded;
use crate::plant::Plant;

/// The default budget: the largest bound on one product's terms a design may have.
pub const MAX_EXPANSION: u64 = 10_000_000;

/// The largest bound and which product it belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Expansion {
    /// The bound on the product's number of terms.
    pub terms: u64,
    /// The product (`Q`, `V`, `V̇`, the closed loop, the law).
    pub what: &'static str,
}

fn t(p: &Poly) -> u64 {
    p.nterms() as u64
}

/// `Σ_j T(m_ij)·T(v_j)` for each row `i` of `m` (the term bound of `m·v`).
fn rows_times(m: &PolyMatrix, v: &[u64]) -> Vec<u64> {
    (0..m.rows())
        .map(|i| v.iter().enumerate().fold(0u64, |s, (j, &vj)| s.saturating_add(t(m.get(i, j)).saturating_mul(vj))))
        .collect()
}

/// `Σ_ij T(m_ij)·T(g_i)·T(g_j)` (the term bound of `gᵀ·m·g`).
fn quadratic(m: &PolyMatrix, g: &[u64]) -> u64 {
    rows_times(m, g).iter().zip(g).fold(0u64, |s, (&r, &gi)| s.saturating_add(r.saturating_mul(gi)))
}

/// The bound of the largest product the design's derivation and certificate form.
pub fn estimate(plant: &Plant, design: &Design) -> Expansion {
    let terms = |v: Vec<Poly>| v.iter().map(t).collect::<Vec<u64>>();
    let (g, g0) = (terms(design.grad_ell(plant)), terms(design.grad_zero(plant)));
    let hs = t(&design.h_ell).saturating_add(t(&design.beta));
    // f = J∇H − R∇H, each part bounded on its own: T(J_ij − R_ij) ≤ T(J_ij) + T(R_ij).
    let split = |j: &PolyMatrix, r: &PolyMatrix, v: &[u64]| {
        let (a, b) = (rows_times(j, v), rows_times(r, v));
        a.iter().zip(&b).map(|(x, y)| x.saturating_add(*y)).collect::<Vec<u64>>()
    };
    let f_ell = split(&design.j_ell, &design.r_ell, &g);
    let f_zero = split(&design.j_zero, &design.r_zero, &g0);
    let mut f = vec![0u64; plant.n()];
    for (slot, &i) in plant.partition.ell.iter().enumerate() {
        f[i] = f_ell[slot];
    }
    for (slot, &i) in plant.partition.zero.iter().enumerate() {
        f[i] = f_zero[slot];
    }
    let law = rows_times(&plant.s.transpose(), &f).into_iter().max().unwrap_or(0);
    let sym = quadratic(&design.r_ell, &g).saturating_mul(2);
    let q = quadratic(&design.r_zero, &g0).saturating_add(hs.saturating_mul(sym));
    let v = hs.saturating_mul(hs).saturating_add(t(&design.h_zero));
    let vdot_ell = plant
        .partition
        .ell
        .iter()
        .zip(&g)
        .fold(0u64, |s, (&i, &gi)| s.saturating_add(hs.saturating_mul(gi).saturating_mul(f[i])));
    let vdot =
        plant.partition.zero.iter().zip(&g0).fold(vdot_ell, |s, (&i, &gi)| s.saturating_add(gi.saturating_mul(f[i])));
    let field = f.iter().copied().max().unwrap_or(0);
    [
        (field, "the closed loop (J − R)∇H"),
        (law, "the law Sᵀ(J − R)∇H"),
        (q, "Q"),
        (v, "V = ½Hs² + H_0"),
        (vdot, "V̇ = ∇V·(J − R)∇H"),
    ]
    .into_iter()
    .map(|(terms, what)| Expansion { terms, what })
    .max_by_key(|e| e.terms)
    .expect("five products")
}

/// [`estimate`] within `budget`, or the one-line refusal naming both.
pub fn check(plant: &Plant, design: &Design, budget: u64) -> Result<(), LimitExceeded> {
    let e = estimate(plant, design);
    if e.terms <= budget {
        return Ok(());
    }
    Err(LimitExceeded {
        message: format!(
            "the design's largest product, {}, is bounded by {} terms before expansion, above the budget of {budget} \
             (raise it with --max-expansion, or use smaller expressions)",
            e.what, e.terms
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bound is an upper bound of what the certificate really expands.
    #[test]
    fn the_estimate_bounds_the_expanded_products_of_the_chained_designs() {
        crate::symbolic_thread::run(|| {
            for n in [3, 4, 6, 10, 20] {
                let plant = Plant::chained(n);
                let design = Design::proposition4(&plant);
                let e = estimate(&plant, &design);
                let q = design.dissipation_definition(&plant).nterms() as u64;
                let v = design.lyapunov().nterms() as u64;
                assert!(e.terms >= q && e.terms >= v, "order {n}: bound {} below Q {q} or V {v}", e.terms);
                // and it grows like the real sizes (V has O(n²) terms), not exponentially
                assert!(
                    e.terms <= 50 * (n as u64).pow(3),
                    "order {n}: bound {} far above the O(n³) it should be",
                    e.terms
                );
            }
        });
    }

    /// What `docs/cli.md` says: the largest chained design is far inside the budget.
    #[test]
    fn the_chained_form_of_order_100_is_bounded_by_under_forty_thousand_terms() {
        crate::symbolic_thread::run(|| {
            let plant = Plant::chained(100);
            let e = estimate(&plant, &Design::proposition4(&plant));
            assert!(e.terms < 40_000, "{e:?}");
        });
    }

    #[test]
    fn a_design_above_the_budget_is_refused_naming_the_bound_and_the_budget() {
        crate::symbolic_thread::run(|| {
            let plant = Plant::chained(6);
            let design = Design::proposition4(&plant);
            let e = estimate(&plant, &design);
            assert!(check(&plant, &design, e.terms).is_ok());
            let err = check(&plant, &design, e.terms - 1).expect_err("one below the bound");
            assert!(
                err.message.contains(&e.terms.to_string()) && err.message.contains("--max-expansion"),
                "{}",
                err.message
            );
        });
    }
}
