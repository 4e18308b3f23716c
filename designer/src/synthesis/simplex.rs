//! An exact linear program over ℚ: `min wᵀz` subject to `E z = b`, `z ≥ 0`,
//! by the two-phase simplex method with Bland's rule (which cannot cycle).
//! Every number is a `BigRational`, so the optimum is exact — no rounding —
//! and an infeasible program comes with a Farkas certificate `y`
//! (`yᵀE ≤ 0` componentwise and `yᵀb > 0`, so no `z ≥ 0` has `E z = b`)
//! that [`farkas_holds`] re-checks from `E` and `b` alone.
//!
//! Dense tableau: meant for the small programs of the synthesis (tens of
//! variables), not for large ones.

use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// The answer of [`minimize`].
#[derive(Clone, Debug, PartialEq)]
pub enum Lp {
    /// An optimal vertex `z`.
    Optimal(Vec<BigRational>),
    /// No `z ≥ 0` solves `E z = b`; the Farkas vector `y`.
    Infeasible(Vec<BigRational>),
    /// The objective is unbounded below.
    Unbounded,
}

struct Tableau {
    /// `rows × (cols + 1)`: the constraint rows, the right-hand side last.
    t: Vec<Vec<BigRational>>,
    /// The basic column of each row.
    basis: Vec<usize>,
}

impl Tableau {
    fn rhs(&self, i: usize) -> &BigRational {
        self.t[i].last().expect("right-hand side")
    }

    fn pivot(&mut self, r: usize, c: usize) {
        let lead = self.t[r][c].clone();
        for v in self.t[r].iter_mut() {
            *v = &*v / &lead;
        }
        let pivot = self.t[r].clone();
        for (i, row) in self.t.iter_mut().enumerate() {
            if i != r && !row[c].is_zero() {
                let f = row[c].clone();
                for (v, p) in row.iter_mut().zip(&pivot) {
                    if !p.is_zero() {
                        *v = &*v - &f * p;
                    }
                }
            }
        }
        self.basis[r] = c;
    }

    /// The reduced cost of column `j` for costs `cost`.
    fn reduced(&self, cost: &[BigRational], j: usize) -> BigRational {
        let mut d = cost[j].clone();
        for (i, &b) in self.basis.iter().enumerate() {
            if !self.t[i][j].is_zero() {
                d -= &cost[b] * &self.t[i][j];
            }
        }
        d
    }

    /// Bland's rule over the columns `allowed`: `false` when unbounded.
    fn optimise(&mut self, cost: &[BigRational], allowed: usize) -> bool {
        loop {
            let Some(enter) = (0..allowed).find(|&j| !self.basis.contains(&j) && self.reduced(cost, j).is_negative())
            else {
                return true;
            };
            let mut leave: Option<(usize, BigRational)> = None;
            for i in 0..self.t.len() {
                let a = &self.t[i][enter];
                if a.is_positive() {
                    let ratio = self.rhs(i) / a;
                    let better = match &leave {
                        None => true,
                        Some((k, best)) => ratio < *best || (ratio == *best && self.basis[i] < self.basis[*k]),
                    };
                    if better {
                        leave = Some((i, ratio));
                    }
                }
            }
            let Some((r, _)) = leave else { return false };
            self.pivot(r, enter);
        }
    }
}

/// `min wᵀz` subject to `E z = b`, `z ≥ 0` (`E` is `rows × w.len()`).
pub fn minimize(e: &[Vec<BigRational>], b: &[BigRational], w: &[BigRational]) -> Lp {
    let (m, n) = (e.len(), w.len());
    // Phase 1: rows with b ≥ 0, one artificial variable per row (columns n..n+m).
    let sign: Vec<bool> = b.iter().map(|v| v.is_negative()).collect();
    let mut t = Vec::with_capacity(m);
    for i in 0..m {
        let flip = |v: &BigRational| if sign[i] { -v.clone() } else { v.clone() };
        let mut row: Vec<BigRational> = e[i].iter().map(flip).collect();
        row.extend((0..m).map(|k| if k == i { BigRational::one() } else { BigRational::zero() }));
        row.push(flip(&b[i]));
        t.push(row);
    }
    let mut tab = Tableau { t, basis: (n..n + m).collect() };
    let phase1: Vec<BigRational> =
        (0..n + m).map(|j| if j < n { BigRational::zero() } else { BigRational::one() }).collect();
    tab.optimise(&phase1, n + m);
    let infeasibility: BigRational =
        (0..m).filter(|&i| tab.basis[i] >= n).map(|i| tab.rhs(i).clone()).fold(BigRational::zero(), |s, v| s + v);
    if infeasibility.is_positive() {
        // y = c_Bᵀ B⁻¹, B⁻¹ being the artificial columns; back to the unflipped rows.
        let y = (0..m)
            .map(|k| {
                let yk: BigRational =
                    (0..m).map(|i| &phase1[tab.basis[i]] * &tab.t[i][n + k]).fold(BigRational::zero(), |s, v| s + v);
                if sign[k] { -yk } else { yk }
            })
            .collect();
        return Lp::Infeasible(y);
    }
    // Drive the artificial variables out of the basis (their level is 0);
    // a row with no original column left is redundant and dropped.
    let mut i = 0;
    while i < tab.t.len() {
        if tab.basis[i] >= n {
            match (0..n).find(|&j| !tab.t[i][j].is_zero()) {
                Some(j) => tab.pivot(i, j),
                None => {
                    tab.t.remove(i);
                    tab.basis.remove(i);
                    continue;
                }
            }
        }
        i += 1;
    }
    let mut cost: Vec<BigRational> = w.to_vec();
    cost.extend((0..m).map(|_| BigRational::zero()));
    if !tab.optimise(&cost, n) {
        return Lp::Unbounded;
    }
    let mut z = vec![BigRational::zero(); n];
    for (i, &bcol) in tab.basis.iter().enumerate() {
        if bcol < n {
            z[bcol] = tab.rhs(i).clone();
        }
    }
    Lp::Optimal(z)
}

/// Whether `y` proves `E z = b, z ≥ 0` infeasible: `yᵀE_j ≤ 0` for every
/// column `j` and `yᵀb > 0` (then `0 ≥ yᵀE z = yᵀb > 0` for any such `z`).
pub fn farkas_holds(e: &[Vec<BigRational>], b: &[BigRational], y: &[BigRational]) -> bool {
    let cols = e.first().map_or(0, Vec::len);
    let column_ok = |j: usize| {
        let s = e.iter().zip(y).map(|(row, yi)| &row[j] * yi).fold(BigRational::zero(), |s, v| s + v);
        !s.is_positive()
    };
    let yb = b.iter().zip(y).map(|(bi, yi)| bi * yi).fold(BigRational::zero(), |s, v| s + v);
    y.len() == e.len() && (0..cols).all(column_ok) && yb.is_positive()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> BigRational {
        BigRational::from_integer(n.into())
    }

    fn m(rows: &[&[i64]]) -> Vec<Vec<BigRational>> {
        rows.iter().map(|r| r.iter().map(|&v| q(v)).collect()).collect()
    }

    #[test]
    fn the_optimum_is_an_exact_vertex() {
        // min z0 + 2 z1 + 3 z2 s.t. z0 + z1 + z2 = 1, z0 − z1 = 0 → z = (1/2, 1/2, 0), value 3/2.
        let e = m(&[&[1, 1, 1], &[1, -1, 0]]);
        let Lp::Optimal(z) = minimize(&e, &[q(1), q(0)], &[q(1), q(2), q(3)]) else { panic!("feasible") };
        let half = BigRational::new(1.into(), 2.into());
        assert_eq!(z, vec![half.clone(), half, q(0)]);
    }

    #[test]
    fn an_infeasible_program_has_a_farkas_certificate_that_checks() {
        // z0 + z1 = 1 and z0 + z1 = −1 (flipped row), z ≥ 0: infeasible.
        let e = m(&[&[1, 1], &[1, 1]]);
        let b = [q(1), q(-1)];
        let Lp::Infeasible(y) = minimize(&e, &b, &[q(0), q(0)]) else { panic!("infeasible") };
        assert!(farkas_holds(&e, &b, &y), "{y:?}");
        // A wrong certificate is refused.
        assert!(!farkas_holds(&e, &b, &[q(1), q(0)]));
        // z0 − z1 = 1, z0 + z1 = 0, z ≥ 0 forces z = 0 and then 0 = 1.
        let e = m(&[&[1, -1], &[1, 1]]);
        let b = [q(1), q(0)];
        let Lp::Infeasible(y) = minimize(&e, &b, &[q(0), q(0)]) else { panic!("infeasible") };
        assert!(farkas_holds(&e, &b, &y), "{y:?}");
    }

    #[test]
    fn redundant_rows_are_dropped_and_unbounded_is_reported() {
        let e = m(&[&[1, 1], &[2, 2]]);
        let Lp::Optimal(z) = minimize(&e, &[q(1), q(2)], &[q(1), q(0)]) else { panic!("feasible") };
        assert_eq!(z, vec![q(0), q(1)]);
        let e = m(&[&[1, -1]]);
        assert_eq!(minimize(&e, &[q(0)], &[q(-1), q(0)]), Lp::Unbounded);
    }
}
