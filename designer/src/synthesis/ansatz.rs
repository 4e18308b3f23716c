//! The ansatz and the linear system C1 gives (Proposition 1,
//! `docs/paper.md#prop1`):
//!
//! - `J_ℓ`, `J_0` skew, each entry above the diagonal `Σ_α a_α x^α` over the
//!   monomials of the state of degree `≤ D`;
//! - `R_ℓ = γ·Hs·R̃` and `R_0` diagonal, each diagonal entry `Σ_α r_α x^{2α}`
//!   over the squares of the monomials of degree `≤ ⌊D/2⌋`, with `r_α ≥ 0` —
//!   so both are `⪰ 0` by construction, and the sign certificates prove it.
//!
//! With [`Damping::Gram`] (full damping) `R̃` and `R_0` are instead Gram
//! forms `R(x) = (I ⊗ m(x))ᵀ·G·(I ⊗ m(x))`, `m(x)` the monomials of degree
//! `≤ ⌊D/2⌋`: entry `[i][j]` of `R` is `Σ_{a,b} G[(i,a),(j,b)]·x^{a+b}`. The
//! diagonal of `G` is the diagonal ansatz above; its entries off the diagonal
//! are new unknowns of either sign, and `G` diagonally dominant with a
//! nonnegative diagonal (`G_pp ≥ Σ_{q≠p} |G_pq|`, linear, so the exact simplex
//! keeps deciding) makes `G ⪰ 0`, hence `R ⪰ 0` (Gershgorin).
//!
//! C1, `A_ℓᵀ(J_ℓ − R_ℓ)∇H_ℓ + A_0ᵀ(J_0 − R_0)∇H_0 = 0`, is linear in the
//! unknown coefficients: each unknown contributes a known polynomial vector,
//! and every monomial (in the state and the parameters) of every component
//! gives one equation over ℚ.

use std::collections::BTreeMap;

use num_rational::BigRational;
use serde::Serialize;

use super::linear::SparseRow;
use crate::algebra::{Poly, mul, neg, to_big};
use crate::design::Design;
use crate::plant::Plant;

/// The parameter of `R_ℓ = γ·Hs·R̃`: a spec for synthesis declares it `> 0`.
pub const GAIN: &str = "gamma";

/// Which matrix an unknown coefficient belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub enum Block {
    /// `J_ℓ`, above the diagonal.
    JEll,
    /// `J_0`, above the diagonal.
    JZero,
    /// `R̃` of `R_ℓ = γ·Hs·R̃`, on the diagonal.
    RTilde,
    /// `R_0`, on the diagonal.
    RZero,
}

impl Block {
    /// Whether the block's unknowns are coefficients of squares, required `≥ 0`.
    pub fn is_damping(self) -> bool {
        matches!(self, Block::RTilde | Block::RZero)
    }
}

/// The shape of the damping ansatz.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Damping {
    /// `R̃`, `R_0` diagonal, each entry a nonnegative combination of squares.
    Diagonal,
    /// `R̃`, `R_0` Gram forms with a diagonally dominant Gram matrix.
    Gram,
}

/// One unknown coefficient: of the monomial `x^monomial` in entry
/// `[row][col]` of `block` (`row < col` for `J`, `row == col` for the
/// diagonal of `R`; `row ≤ col` for an entry of a Gram matrix off its
/// diagonal, whose `pair` then names it).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub struct Unknown {
    /// The matrix.
    pub block: Block,
    /// The entry's row, in the order of `x_ℓ` (or `x_0`).
    pub row: usize,
    /// The entry's column.
    pub col: usize,
    /// The exponents of the monomial over the state coordinates (for `R`, an
    /// even monomial `x^{2α}`).
    pub monomial: Vec<u32>,
    /// For an entry `G[(row, a), (col, b)]` of a Gram matrix off its
    /// diagonal: `(a, b)`, with `monomial = a + b`. It adds `x^{a+b}` to
    /// `R[row][col]` and to `R[col][row]` (twice to `R[row][row]` when
    /// `row == col`), and has either sign.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pair: Option<(Vec<u32>, Vec<u32>)>,
}

impl Unknown {
    /// Whether the unknown must be `≥ 0`: a coefficient of a square (the
    /// diagonal of `R`, or of its Gram matrix).
    pub fn is_square(&self) -> bool {
        self.block.is_damping() && self.pair.is_none()
    }

    /// Whether it is an entry of a Gram matrix off its diagonal.
    pub fn is_cross(&self) -> bool {
        self.pair.is_some()
    }

    /// The degree of its monomial.
    pub fn degree(&self) -> u32 {
        self.monomial.iter().sum()
    }
}

/// The exponent vectors over `n` variables of total degree `d`, the highest
/// power of the first variable first.
pub fn monomials(n: usize, d: u32) -> Vec<Vec<u32>> {
    if n == 0 {
        return if d == 0 { vec![vec![]] } else { vec![] };
    }
    let mut out = Vec::new();
    for first in (0..=d).rev() {
        for mut rest in monomials(n - 1, d - first) {
            rest.insert(0, first);
            out.push(rest);
        }
    }
    out
}

/// The number of unknowns [`unknowns`] would list, without listing them
/// (saturating: a huge ansatz is refused, not built).
pub fn count(n: usize, n_ell: usize, n_zero: usize, degree: u32) -> u64 {
    // monomials of degree exactly d in n variables: C(n + d − 1, d)
    let monomials =
        |d: u32| -> u64 { (1..=u64::from(d)).fold(1u64, |acc, k| acc.saturating_mul(n as u64 + k - 1) / k) };
    let pairs = |s: usize| (s * s.saturating_sub(1) / 2) as u64;
    let skew = (0..=degree).map(|d| monomials(d).saturating_mul(pairs(n_ell) + pairs(n_zero)));
    let diagonal = (0..=degree / 2).map(|d| monomials(d).saturating_mul((n_ell + n_zero) as u64));
    skew.chain(diagonal).fold(0u64, u64::saturating_add)
}

/// The number of unknowns of the ansatz with `damping`: [`count`], and for
/// [`Damping::Gram`] the entries of the Gram matrices above their diagonal.
pub fn count_with(n: usize, n_ell: usize, n_zero: usize, degree: u32, damping: Damping) -> u64 {
    let base = count(n, n_ell, n_zero, degree);
    if damping == Damping::Diagonal {
        return base;
    }
    // m(x): the monomials of degree ≤ ⌊D/2⌋, C(n + ⌊D/2⌋, ⌊D/2⌋) of them
    let half = u64::from(degree / 2);
    let basis = (1..=half).fold(1u64, |acc, k| acc.saturating_mul(n as u64 + k) / k);
    let pairs = |s: usize| {
        let p = basis.saturating_mul(s as u64);
        p.saturating_mul(p.saturating_sub(1)) / 2
    };
    base.saturating_add(pairs(n_ell)).saturating_add(pairs(n_zero))
}

/// The unknowns of the ansatz of degree `degree`, in the order of preference
/// (lower degree first, then by entry and monomial): the reduced row echelon
/// form makes the leftmost independent unknowns its pivots.
pub fn unknowns(n: usize, n_ell: usize, n_zero: usize, degree: u32) -> Vec<Unknown> {
    let mut out = Vec::new();
    for (block, size) in [(Block::JEll, n_ell), (Block::JZero, n_zero)] {
        for d in 0..=degree {
            for row in 0..size {
                for col in row + 1..size {
                    out.extend(monomials(n, d).into_iter().map(|monomial| Unknown {
                        block,
                        row,
                        col,
                        monomial: monomial.clone(),
                        pair: None,
                    }));
                }
            }
        }
    }
    for (block, size) in [(Block::RTilde, n_ell), (Block::RZero, n_zero)] {
        for d in 0..=degree / 2 {
            for i in 0..size {
                out.extend(monomials(n, d).into_iter().map(|alpha| Unknown {
                    block,
                    row: i,
                    col: i,
                    monomial: alpha.iter().map(|e| 2 * e).collect(),
                    pair: None,
                }));
            }
        }
    }
    out
}

/// The unknowns of the ansatz with `damping`: [`unknowns`], then for
/// [`Damping::Gram`] the entries `G[(i,a),(j,b)]`, `(i,a) < (j,b)`, of each
/// damping block's Gram matrix over the basis `(i, a)`: `i` a row of the
/// block, `a` a monomial of degree `≤ ⌊D/2⌋` (lower degree first).
pub fn unknowns_with(n: usize, n_ell: usize, n_zero: usize, degree: u32, damping: Damping) -> Vec<Unknown> {
    let mut out = unknowns(n, n_ell, n_zero, degree);
    if damping == Damping::Diagonal {
        return out;
    }
    let half: Vec<Vec<u32>> = (0..=degree / 2).flat_map(|d| monomials(n, d)).collect();
    for (block, size) in [(Block::RTilde, n_ell), (Block::RZero, n_zero)] {
        let basis: Vec<(usize, &Vec<u32>)> = (0..size).flat_map(|i| half.iter().map(move |a| (i, a))).collect();
        for (p, &(i, a)) in basis.iter().enumerate() {
            for &(j, b) in &basis[p + 1..] {
                out.push(Unknown {
                    block,
                    row: i,
                    col: j,
                    monomial: a.iter().zip(b).map(|(x, y)| x + y).collect(),
                    pair: Some((a.clone(), b.clone())),
                });
            }
        }
    }
    out
}

/// `x^monomial` over the plant's ring.
fn monomial(plant: &Plant, exps: &[u32]) -> Poly {
    let mut p = plant.ring.constant(1.into());
    for (v, &e) in exps.iter().enumerate() {
        for _ in 0..e {
            p = mul(&p, &plant.ring.var(v));
        }
    }
    p
}

/// What one unknown adds to the `n − m` components of C1's left-hand side.
fn contribution(plant: &Plant, design: &Design, u: &Unknown) -> Vec<Poly> {
    let (at, grad) = match u.block {
        Block::JEll | Block::RTilde => (plant.a_ell().transpose(), design.grad_ell(plant)),
        Block::JZero | Block::RZero => (plant.a_zero().transpose(), design.grad_zero(plant)),
    };
    let m = monomial(plant, &u.monomial);
    (0..at.rows())
        .map(|c| match u.block {
            // J[row][col] = m, J[col][row] = −m: (J∇H)_row += m·g_col, (J∇H)_col −= m·g_row.
            Block::JEll | Block::JZero => {
                let a = mul(&mul(at.get(c, u.row), &m), &grad[u.col]);
                let b = mul(&mul(at.get(c, u.col), &m), &grad[u.row]);
                crate::algebra::sub(&a, &b)
            }
            // −R∇H with R[i][i] = m, or R[i][j] = R[j][i] = m for a Gram
            // entry off the diagonal (times γ·Hs for R_ℓ).
            Block::RTilde | Block::RZero => {
                // (R∇H)_row += m·g_col and, off the diagonal, (R∇H)_col += m·g_row
                let mut r = mul(&mul(at.get(c, u.row), &m), &grad[u.col]);
                if u.is_cross() {
                    r = crate::algebra::add(&r, &mul(&mul(at.get(c, u.col), &m), &grad[u.row]));
                }
                if u.block == Block::RTilde {
                    r = mul(&r, &mul(&plant.ring.param(GAIN), &design.shifted_energy()));
                }
                neg(&r)
            }
        })
        .collect()
}

/// The rows of the linear system: one per (component of C1, monomial in the
/// state and parameters), over the columns `unknowns`.
pub fn equations(plant: &Plant, design: &Design, unknowns: &[Unknown]) -> Vec<SparseRow> {
    let mut rows: BTreeMap<(usize, Vec<u16>), SparseRow> = BTreeMap::new();
    for (k, u) in unknowns.iter().enumerate() {
        for (c, p) in contribution(plant, design, u).iter().enumerate() {
            for t in p {
                let coefficient: BigRational = to_big(t.coefficient);
                rows.entry((c, t.exponents.to_vec())).or_default().insert(k, coefficient);
            }
        }
    }
    rows.into_values().collect()
}

/// The coordinates of `design`'s `J`, `R` over `unknowns`, or `None` when
/// some term lies outside the ansatz.
pub fn coordinates(plant: &Plant, design: &Design, unknowns: &[Unknown]) -> Option<Vec<BigRational>> {
    let n = plant.ring.nstate();
    // the diagonal ansatz's coordinates (a Gram entry off the diagonal is not used)
    let index: std::collections::HashMap<(Block, usize, usize, Vec<u32>), usize> = unknowns
        .iter()
        .enumerate()
        .filter(|(_, u)| !u.is_cross())
        .map(|(k, u)| ((u.block, u.row, u.col, u.monomial.clone()), k))
        .collect();
    let mut c = vec![num_traits::Zero::zero(); unknowns.len()];
    let mut place = |block: Block, row: usize, col: usize, p: &Poly| -> Option<()> {
        for t in p {
            if t.exponents[n..].iter().any(|&e| e > 0) {
                return None;
            }
            let monomial: Vec<u32> = t.exponents[..n].iter().map(|&e| u32::from(e)).collect();
            c[*index.get(&(block, row, col, monomial))?] = to_big(t.coefficient);
        }
        Some(())
    };
    let gain = mul(&plant.ring.param(GAIN), &design.shifted_energy());
    let blocks = [
        (Block::JEll, &design.j_ell, None),
        (Block::JZero, &design.j_zero, None),
        (Block::RTilde, &design.r_ell, Some(&gain)),
        (Block::RZero, &design.r_zero, None),
    ];
    for (block, m, divisor) in blocks {
        for i in 0..m.rows() {
            for j in 0..m.cols() {
                let entry = m.get(i, j);
                let wanted = if block.is_damping() { i == j } else { i < j };
                if !wanted {
                    // Below the diagonal of J (skew, checked by the spec), off the diagonal of R.
                    if block.is_damping() && !entry.is_zero() {
                        return None;
                    }
                    continue;
                }
                let entry = match divisor {
                    None => entry.clone(),
                    Some(d) => {
                        let (q, r) = entry.quot_rem(d, false);
                        if !r.is_zero() {
                            return None;
                        }
                        q
                    }
                };
                place(block, i, j, &entry)?;
            }
        }
    }
    Some(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monomials_are_all_of_one_degree_without_repetition() {
        let m = monomials(3, 2);
        assert_eq!(m.len(), 6);
        assert_eq!(m[0], vec![2, 0, 0]);
        assert!(m.iter().all(|e| e.iter().sum::<u32>() == 2));
        let unique: std::collections::BTreeSet<_> = m.iter().collect();
        assert_eq!(unique.len(), 6);
        assert_eq!(monomials(4, 0), vec![vec![0, 0, 0, 0]]);
    }

    #[test]
    fn the_ansatz_counts_skew_entries_and_even_diagonals() {
        // n = 4, x_ℓ of 3, x_0 of 1, degree 2: J_ℓ 3 entries × 15 monomials,
        // J_0 none, R̃ 3 × 5 squares, R_0 1 × 5.
        let u = unknowns(4, 3, 1, 2);
        assert_eq!(u.iter().filter(|k| k.block == Block::JEll).count(), 45);
        assert_eq!(u.iter().filter(|k| k.block == Block::JZero).count(), 0);
        assert_eq!(u.iter().filter(|k| k.block == Block::RTilde).count(), 15);
        assert_eq!(u.iter().filter(|k| k.block == Block::RZero).count(), 5);
        assert!(u.iter().filter(|k| k.block.is_damping()).all(|k| k.monomial.iter().all(|e| e % 2 == 0)));
    }

    #[test]
    fn the_count_is_the_number_of_unknowns_listed() {
        for (n, n_ell, n_zero) in [(3, 2, 1), (4, 3, 1), (8, 7, 1), (5, 2, 3)] {
            for degree in 1..=4 {
                assert_eq!(count(n, n_ell, n_zero, degree), unknowns(n, n_ell, n_zero, degree).len() as u64);
            }
        }
        for (n, n_ell, n_zero, degree) in [(3, 2, 1, 2), (4, 3, 1, 2), (3, 2, 1, 4), (5, 2, 3, 3)] {
            let listed = unknowns_with(n, n_ell, n_zero, degree, Damping::Gram);
            assert_eq!(count_with(n, n_ell, n_zero, degree, Damping::Gram), listed.len() as u64);
            let unique: std::collections::BTreeSet<_> = listed.iter().collect();
            assert_eq!(unique.len(), listed.len(), "no Gram entry twice");
            assert!(listed.iter().filter(|u| u.is_cross()).all(|u| u.row <= u.col && u.block.is_damping()));
        }
        // the Brockett integrator at degree 2: m = (1, z1, z2, z3), R̃ over 8 basis elements, R_0 over 4
        assert_eq!(count_with(3, 2, 1, 2, Damping::Gram) - count(3, 2, 1, 2), 28 + 6);
        assert_eq!(count(8, 7, 1, 6), 64_383, "order 8 at degree 6, as the report says");
        // order 400 at degree 6: about 2.8e20 unknowns, counted without overflow and refused
        assert!(count(400, 399, 1, 6) > 100_000_000_000_000_000, "{}", count(400, 399, 1, 6));
    }
}
