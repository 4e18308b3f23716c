//! Certificates: what a proof *is*, and the check that decides it.
//!
//! A [`SosProof`] of `p ≥ 0` is a monomial vector `m`, a rational Gram matrix
//! `G` and an exact factorisation `G = L·diag(d)·Lᵀ` with `d ≥ 0`. It proves
//! `p ≥ 0` on all of ℝⁿ because then
//!
//! ```text
//! p = mᵀ G m = Σ_k d_k · (l_kᵀ m)²      (l_k the k-th column of L)
//! ```
//!
//! is a sum of squares with nonnegative weights. [`SosProof::verify`] checks
//! exactly these two identities over ℚ and nothing else, so it does not
//! matter how the proof was found (float proposer, hand-written, deserialised
//! from a file): if `verify` returns `true`, the polynomial is nonnegative.

use std::fmt::Write;

use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::exact::{Matrix, gram_poly, reconstruct};
use crate::poly::Poly;

/// An exact sum-of-squares certificate for `p ≥ 0`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SosProof {
    /// The monomial vector `m`, as exponent vectors (each of length `nvars`).
    pub basis: Vec<Vec<u32>>,
    /// The Gram matrix `G` (symmetric, side `basis.len()`), `p = mᵀGm`.
    pub gram: Matrix,
    /// `(L, d)`: `L` unit lower triangular, `d ≥ 0`, `G = L·diag(d)·Lᵀ`.
    pub ldl: (Matrix, Vec<BigRational>),
}

impl SosProof {
    /// The certificate of the zero polynomial: the empty sum.
    pub fn empty() -> SosProof {
        SosProof { basis: Vec::new(), gram: Vec::new(), ldl: (Vec::new(), Vec::new()) }
    }

    /// Re-checks the certificate from scratch, exactly: the shapes agree, `L`
    /// is unit lower triangular, every `d_k ≥ 0`, `L·diag(d)·Lᵀ = G`
    /// (which makes `G` PSD), and `mᵀGm = p` term by term. `true` proves
    /// `p(x) ≥ 0` for every real `x`.
    pub fn verify(&self, p: &Poly) -> bool {
        let n = self.basis.len();
        let (l, d) = &self.ldl;
        if self.basis.iter().any(|a| a.len() != p.nvars()) {
            return false;
        }
        if self.gram.len() != n || self.gram.iter().any(|r| r.len() != n) || l.len() != n || d.len() != n {
            return false;
        }
        for (i, row) in l.iter().enumerate() {
            if row.len() != n || !row[i].is_one() || row[i + 1..].iter().any(|x| !x.is_zero()) {
                return false;
            }
        }
        if d.iter().any(|x| x.is_negative()) {
            return false;
        }
        match reconstruct(l, d) {
            Some(g) if g == self.gram => {}
            _ => return false,
        }
        match gram_poly(p.nvars(), &self.basis, &self.gram) {
            Some(q) => q == *p,
            None => false,
        }
    }

    /// The weighted squares `(d_k, l_kᵀm)` with `d_k > 0`, so that
    /// `p = Σ d_k · (l_kᵀm)²` once the proof verifies. The polynomials are in
    /// as many variables as the basis vectors have entries.
    pub fn squares(&self) -> Vec<(BigRational, Poly)> {
        let nvars = self.basis.first().map_or(0, Vec::len);
        let (l, d) = &self.ldl;
        let mut out = Vec::new();
        for (k, dk) in d.iter().enumerate() {
            if dk.is_zero() {
                continue;
            }
            let mut q = Poly::zero(nvars);
            for (i, a) in self.basis.iter().enumerate() {
                if let Some(c) = l.get(i).and_then(|r| r.get(k)) {
                    q.add_term(a.clone(), c.clone());
                }
            }
            out.push((dk.clone(), q));
        }
        out
    }

    /// The certificate as text, `d_1·(…)² + d_2·(…)² + …` with the given
    /// variable names (missing names print as `x1, x2, …`); `0` for the empty sum.
    pub fn render(&self, names: &[&str]) -> String {
        let sq = self.squares();
        if sq.is_empty() {
            return "0".to_string();
        }
        let mut s = String::new();
        for (k, (d, q)) in sq.iter().enumerate() {
            if k > 0 {
                s.push_str(" + ");
            }
            if !d.is_one() {
                let _ = write!(s, "{d}*");
            }
            let _ = write!(s, "({})^2", q.display(names));
        }
        s
    }
}

/// An exact certificate for `R(x) ⪰ 0` for every real `x`: a [`SosProof`] of
/// the quadratic form `q(x, y) = yᵀR(x)y` in the variables `x1…xn, y1…ym`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PsdProof {
    /// `n`, the number of `x` variables (the `y` variables come after them).
    pub nvars: usize,
    /// `m`, the side of the matrix.
    pub size: usize,
    /// The certificate of `yᵀR(x)y ≥ 0`.
    pub sos: SosProof,
}

impl PsdProof {
    /// Re-checks the certificate from scratch: `R` is square of side `size`
    /// and exactly symmetric, its entries have at most `nvars` variables,
    /// and [`SosProof::verify`] accepts `yᵀR(x)y`. `true` proves `R(x) ⪰ 0`
    /// for every real `x`.
    pub fn verify(&self, r: &[Vec<Poly>]) -> bool {
        if r.len() != self.size || r.iter().flatten().any(|e| e.nvars() > self.nvars) {
            return false;
        }
        match quadratic_form_in(r, self.nvars) {
            Ok(q) => self.sos.verify(&q),
            Err(_) => false,
        }
    }

    /// The certificate as text, with names for the `x` variables (the `y`
    /// variables print as `y1, y2, …`).
    pub fn render(&self, names: &[&str]) -> String {
        let mut all: Vec<String> =
            (0..self.nvars).map(|i| names.get(i).map_or_else(|| format!("x{}", i + 1), |s| s.to_string())).collect();
        all.extend((0..self.size).map(|k| format!("y{}", k + 1)));
        let refs: Vec<&str> = all.iter().map(String::as_str).collect();
        self.sos.render(&refs)
    }
}

/// Why a polynomial matrix is not a valid input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MatrixError {
    /// Row `row` has `len` entries, but the matrix has `size` rows.
    NotSquare {
        /// The row index.
        row: usize,
        /// Its length.
        len: usize,
        /// The number of rows.
        size: usize,
    },
    /// `R[i][j] ≠ R[j][i]` as polynomials.
    NotSymmetric {
        /// The row of the offending entry.
        i: usize,
        /// Its column.
        j: usize,
    },
}

impl std::fmt::Display for MatrixError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MatrixError::NotSquare { row, len, size } => {
                write!(f, "row {row} has {len} entries, but the matrix has {size} rows")
            }
            MatrixError::NotSymmetric { i, j } => {
                write!(f, "the matrix is not symmetric: entry ({i}, {j}) differs from ({j}, {i})")
            }
        }
    }
}

impl std::error::Error for MatrixError {}

/// Checks that `r` is square and exactly symmetric.
#[allow(clippy::needless_range_loop)] // (i, j) against (j, i): indices are the point
pub fn check_matrix(r: &[Vec<Poly>]) -> Result<(), MatrixError> {
    let size = r.len();
    for (row, entries) in r.iter().enumerate() {
        if entries.len() != size {
            return Err(MatrixError::NotSquare { row, len: entries.len(), size });
        }
    }
    for i in 0..size {
        for j in 0..i {
            let n = r[i][j].nvars().max(r[j][i].nvars());
            if r[i][j].widened(n) != r[j][i].widened(n) {
                return Err(MatrixError::NotSymmetric { i, j });
            }
        }
    }
    Ok(())
}

/// The number of `x` variables of a matrix: the largest `nvars` of its entries.
pub fn matrix_nvars(r: &[Vec<Poly>]) -> usize {
    r.iter().flatten().map(Poly::nvars).max().unwrap_or(0)
}

/// The quadratic form `q(x, y) = yᵀR(x)y = Σ_{i,j} R_ij(x)·y_i·y_j` in the
/// variables `x1…xn, y1…ym` (`n` = [`matrix_nvars`], `y_k` has index `n + k`),
/// after checking that `R` is square and symmetric.
pub fn quadratic_form(r: &[Vec<Poly>]) -> Result<Poly, MatrixError> {
    quadratic_form_in(r, matrix_nvars(r))
}

/// [`quadratic_form`] with `n` given (`n ≥` every entry's `nvars`).
pub(crate) fn quadratic_form_in(r: &[Vec<Poly>], n: usize) -> Result<Poly, MatrixError> {
    check_matrix(r)?;
    let n = n.max(matrix_nvars(r));
    let m = r.len();
    let mut q = Poly::zero(n + m);
    for (i, row) in r.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            for (ex, c) in e.terms() {
                let mut full = ex.clone();
                full.resize(n + m, 0);
                full[n + i] += 1;
                full[n + j] += 1;
                q.add_term(full, c.clone());
            }
        }
    }
    Ok(q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::rat;

    #[test]
    fn a_hand_written_proof_verifies_and_a_wrong_one_does_not() {
        // x² − 2x + 1 = (x − 1)², basis (1, x), G = [[1, −1], [−1, 1]].
        let p = Poly::from_terms(1, [(vec![2], rat(1)), (vec![1], rat(-2)), (vec![0], rat(1))]);
        let proof = SosProof {
            basis: vec![vec![0], vec![1]],
            gram: vec![vec![rat(1), rat(-1)], vec![rat(-1), rat(1)]],
            ldl: (vec![vec![rat(1), rat(0)], vec![rat(-1), rat(1)]], vec![rat(1), rat(0)]),
        };
        assert!(proof.verify(&p));
        assert_eq!(proof.render(&["x"]), "(-x + 1)^2");
        let mut bad = proof.clone();
        bad.ldl.1[1] = rat(-1);
        bad.gram[1][1] = rat(0);
        assert!(!bad.verify(&p));
        assert!(!proof.verify(&p.widened(2)));
        assert!(SosProof::empty().verify(&Poly::zero(3)));
        assert!(!SosProof::empty().verify(&Poly::int(0, 1)));
    }

    #[test]
    fn matrices_must_be_square_and_symmetric() {
        let x = Poly::var(1, 0);
        let one = Poly::int(1, 1);
        assert_eq!(
            check_matrix(&[vec![one.clone(), x.clone()], vec![one.clone()]]),
            Err(MatrixError::NotSquare { row: 1, len: 1, size: 2 })
        );
        assert_eq!(
            check_matrix(&[vec![one.clone(), x.clone()], vec![one.clone(), one.clone()]]),
            Err(MatrixError::NotSymmetric { i: 1, j: 0 })
        );
        let q = quadratic_form(&[vec![one.clone(), x.clone()], vec![x.clone(), one.clone()]]).unwrap();
        assert_eq!(q.nvars(), 3);
        assert_eq!(q.coeff(&[1, 1, 1]), rat(2));
    }
}
