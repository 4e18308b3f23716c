//! Exact linear algebra over ℚ for the ansatz: the reduced row echelon form
//! of a sparse system `M c = 0` and the basis of its solutions.

use num_rational::BigRational;
use num_traits::{One, Zero};

/// A sparse row: column → nonzero coefficient.
pub type SparseRow = super::modular::SparseRow;

/// `M` in reduced row echelon form: each row has a leading 1 in its pivot
/// column, and no other row has an entry there.
#[derive(Clone, Debug)]
pub struct Echelon {
    /// The number of columns (unknowns).
    pub cols: usize,
    /// The nonzero rows, each with its pivot column.
    pub rows: Vec<(usize, SparseRow)>,
}

impl Echelon {
    /// Reduces `rows` (over `cols` unknowns): modulo primes, reconstructed
    /// and verified exactly ([`super::modular`]), or, if the primes do not
    /// settle, by [`Echelon::reduce_exact`]. The RREF is unique, so both give
    /// the same rows.
    pub fn reduce(cols: usize, rows: Vec<SparseRow>) -> Echelon {
        match super::modular::reduce(cols, &rows) {
            Some(rows) => Echelon { cols, rows },
            None => Echelon::reduce_exact(cols, rows),
        }
    }

    /// Reduces `rows` (over `cols` unknowns) by Gauss–Jordan elimination
    /// over ℚ, the pivot of each column taken from the shortest row that has
    /// it, so that the leftmost independent columns are the pivots.
    pub fn reduce_exact(cols: usize, rows: Vec<SparseRow>) -> Echelon {
        let mut pending: Vec<SparseRow> = rows.into_iter().filter(|r| !r.is_empty()).collect();
        let mut done: Vec<(usize, SparseRow)> = Vec::new();
        for col in 0..cols {
            let Some(at) = pending
                .iter()
                .enumerate()
                .filter(|(_, r)| r.contains_key(&col))
                .min_by_key(|(_, r)| r.len())
                .map(|(i, _)| i)
            else {
                continue;
            };
            let mut pivot = pending.swap_remove(at);
            let lead = pivot[&col].clone();
            if !lead.is_one() {
                for v in pivot.values_mut() {
                    *v = &*v / &lead;
                }
            }
            for row in pending.iter_mut().chain(done.iter_mut().map(|(_, r)| r)) {
                if let Some(f) = row.get(&col).cloned() {
                    eliminate(row, &pivot, &f);
                }
            }
            pending.retain(|r| !r.is_empty());
            done.push((col, pivot));
        }
        done.sort_by_key(|(c, _)| *c);
        Echelon { cols, rows: done }
    }

    /// The rank of `M`.
    pub fn rank(&self) -> usize {
        self.rows.len()
    }

    /// The columns without a pivot: the coordinates of the solution space.
    pub fn free(&self) -> Vec<usize> {
        let pivots: std::collections::BTreeSet<usize> = self.rows.iter().map(|(c, _)| *c).collect();
        (0..self.cols).filter(|c| !pivots.contains(c)).collect()
    }

    /// A basis of `{c : M c = 0}`: for each free column `f`, `c_f = 1`, the
    /// other free columns 0, and each pivot column set by its row.
    pub fn kernel(&self) -> Vec<SparseRow> {
        super::modular::kernel(self.cols, &self.rows)
    }
}

/// `row −= f · pivot`, dropping entries that cancel.
fn eliminate(row: &mut SparseRow, pivot: &SparseRow, f: &BigRational) {
    for (c, a) in pivot {
        let next = row.get(c).cloned().unwrap_or_else(BigRational::zero) - f * a;
        if next.is_zero() {
            row.remove(c);
        } else {
            row.insert(*c, next);
        }
    }
}

/// The sparse `v` as a dense vector of length `len`.
pub fn dense(v: &SparseRow, len: usize) -> Vec<BigRational> {
    (0..len).map(|k| v.get(&k).cloned().unwrap_or_else(BigRational::zero)).collect()
}

/// `M c`, one entry per row of `rows`.
pub fn apply(rows: &[SparseRow], c: &[BigRational]) -> Vec<BigRational> {
    rows.iter().map(|r| r.iter().map(|(k, a)| a * &c[*k]).fold(BigRational::zero(), |s, t| s + t)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn q(n: i64) -> BigRational {
        BigRational::from_integer(n.into())
    }

    fn row(entries: &[(usize, i64)]) -> SparseRow {
        entries.iter().map(|&(c, v)| (c, q(v))).collect()
    }

    #[test]
    fn the_kernel_solves_the_system_and_has_the_right_dimension() {
        // x0 + x1 + x2 = 0, 2x0 + 2x1 + 2x2 = 0 (dependent), x1 − x3 = 0.
        let rows = vec![row(&[(0, 1), (1, 1), (2, 1)]), row(&[(0, 2), (1, 2), (2, 2)]), row(&[(1, 1), (3, -1)])];
        let e = Echelon::reduce(4, rows.clone());
        assert_eq!(e.rank(), 2);
        assert_eq!(e.free(), vec![2, 3]);
        let kernel = e.kernel();
        assert_eq!(kernel.len(), 2);
        for v in &kernel {
            let dense = dense(v, 4);
            assert!(apply(&rows, &dense).iter().all(Zero::is_zero), "{dense:?}");
        }
    }

    #[test]
    fn a_full_rank_system_has_only_the_zero_solution() {
        let rows = vec![row(&[(0, 1), (1, 2)]), row(&[(0, 3), (1, 4)])];
        let e = Echelon::reduce(2, rows);
        assert_eq!(e.rank(), 2);
        assert!(e.kernel().is_empty());
    }

    /// Random sparse systems with large fractions and planted dependencies:
    /// the modular RREF equals the exact one entry for entry.
    #[test]
    fn the_modular_rref_is_the_exact_one() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(23);
        for case in 0..40 {
            let cols = rng.random_range(1..30);
            let mut rows: Vec<SparseRow> = Vec::new();
            for _ in 0..rng.random_range(1..25) {
                let mut row = SparseRow::new();
                for c in 0..cols {
                    if rng.random_bool(0.3) {
                        let v = BigRational::new(
                            rng.random_range(-1_000_000_000i64..1_000_000_000).into(),
                            rng.random_range(1i64..1000).into(),
                        );
                        if !v.is_zero() {
                            row.insert(c, v);
                        }
                    }
                }
                rows.push(row);
            }
            // a dependent row: a combination of two others
            if rows.len() >= 2 {
                let mut dep = SparseRow::new();
                for (k, v) in rows[0].iter().chain(rows[1].iter()) {
                    *dep.entry(*k).or_insert_with(BigRational::zero) += v * BigRational::new(7.into(), 3.into());
                }
                dep.retain(|_, v| !v.is_zero());
                rows.push(dep);
            }
            let exact = Echelon::reduce_exact(cols, rows.clone());
            let modular = super::super::modular::reduce(cols, &rows).expect("the primes settle");
            assert_eq!(modular, exact.rows, "case {case}");
        }
    }
}
