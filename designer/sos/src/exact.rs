//! The exact half: rounding, the exact affine projection, and LDLᵀ over ℚ.
//!
//! A float Gram matrix from the proposer satisfies `p = mᵀGm` only up to
//! rounding error, so it proves nothing. Peyrl and Parrilo ("Computing sum of
//! squares decompositions with rational coefficients", 2008) turn it into a
//! proof in two exact steps:
//!
//! 1. **round** every entry to a rational with a chosen denominator, then
//!    **project** the rational matrix orthogonally onto the affine space
//!    `{G = Gᵀ : p = mᵀGm}`. That space is defined by one linear equation per
//!    class (see [`crate::basis`]) on disjoint sets of entries, so the
//!    projection is: for each class, add the same correction
//!    `δ = (p_γ − Σ_{(i,j)∈γ} G_ij) / #γ` to each of its ordered entries. Done
//!    in [`BigRational`], the result satisfies `p = mᵀGm` *exactly*;
//! 2. **check** `G ⪰ 0` exactly with a symmetric elimination (LDLᵀ) over ℚ.
//!
//! If the proposer's matrix was at distance `ε` inside the PSD cone (its
//! smallest eigenvalue `≥ ε`) and rounding plus projection moved it by less
//! than `ε`, step 2 succeeds. On the boundary of the cone (every Gram matrix
//! singular, e.g. a square of a polynomial with real zeros) it can fail even
//! though `p` is a sum of squares; that outcome is "not proven", never
//! "holds".

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{FromPrimitive, One, Signed, Zero};

use crate::basis::{GramStructure, add_exps};
use crate::poly::Poly;

/// A square matrix of rationals, row by row.
pub type Matrix = Vec<Vec<BigRational>>;

/// The outcome of [`ldl`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LdlOutcome {
    /// `A = L·diag(d)·Lᵀ` with `L` unit lower triangular and every `d_k ≥ 0`:
    /// `A` is positive semidefinite.
    Psd {
        /// The unit lower-triangular factor.
        l: Matrix,
        /// The diagonal, all entries `≥ 0`.
        d: Vec<BigRational>,
    },
    /// `yᵀAy = value < 0`: `A` is not positive semidefinite.
    NotPsd {
        /// The witness vector.
        y: Vec<BigRational>,
        /// `yᵀAy`, computed from `A` itself.
        value: BigRational,
    },
    /// `A` is not square or not symmetric.
    Malformed(String),
}

/// `yᵀAy` exactly (`A` square of side `y.len()`).
pub fn quadratic(a: &[Vec<BigRational>], y: &[BigRational]) -> BigRational {
    let mut s = BigRational::zero();
    for (i, row) in a.iter().enumerate() {
        if y[i].is_zero() {
            continue;
        }
        let mut r = BigRational::zero();
        for (j, x) in row.iter().enumerate() {
            if !y[j].is_zero() && !x.is_zero() {
                r += x * &y[j];
            }
        }
        s += &y[i] * r;
    }
    s
}

/// Whether `a` is square and exactly symmetric; the reason if not.
#[allow(clippy::needless_range_loop)] // (i, j) against (j, i): indices are the point
pub fn check_symmetric(a: &[Vec<BigRational>]) -> Result<(), String> {
    let n = a.len();
    for (i, row) in a.iter().enumerate() {
        if row.len() != n {
            return Err(format!("row {i} has {} entries, the matrix has {n} rows", row.len()));
        }
    }
    for i in 0..n {
        for j in 0..i {
            if a[i][j] != a[j][i] {
                return Err(format!("entry ({i}, {j}) = {} differs from ({j}, {i}) = {}", a[i][j], a[j][i]));
            }
        }
    }
    Ok(())
}

/// Symmetric Gaussian elimination over ℚ in the natural order, no pivoting.
///
/// At step `k` the pivot is the `(k, k)` entry of the current Schur
/// complement `S`. A negative pivot, or a zero pivot whose row in `S` is not
/// zero, means `A` is not PSD, and a witness `y` is built from `S` and the
/// columns of `L` so far (`y = L⁻ᵀz` with `zᵀSz < 0`). A zero pivot with a
/// zero row is recorded as `d_k = 0` (its column of `L` stays zero). This
/// decides PSD exactly: Schur complements of PSD matrices are PSD, and a PSD
/// matrix with a zero diagonal entry has that row zero.
#[allow(clippy::needless_range_loop)] // the textbook index form, kept for the reader
pub fn ldl(a: &[Vec<BigRational>]) -> LdlOutcome {
    if let Err(e) = check_symmetric(a) {
        return LdlOutcome::Malformed(e);
    }
    let n = a.len();
    let mut s: Matrix = a.to_vec();
    let mut l: Matrix = identity(n);
    let mut d = vec![BigRational::zero(); n];
    for k in 0..n {
        let piv = s[k][k].clone();
        if piv.is_negative() {
            let mut z = vec![BigRational::zero(); n];
            z[k] = BigRational::one();
            return witness(a, &l, z);
        }
        if piv.is_zero() {
            if let Some(j) = (k + 1..n).find(|&j| !s[k][j].is_zero()) {
                // z = t·e_k + e_j: zᵀSz = 2t·S_kj + S_jj = −1 for this t.
                let t = -(&s[j][j] + BigRational::one()) / (BigRational::from_integer(BigInt::from(2)) * &s[k][j]);
                let mut z = vec![BigRational::zero(); n];
                z[k] = t;
                z[j] = BigRational::one();
                return witness(a, &l, z);
            }
            continue;
        }
        for i in k + 1..n {
            if !s[i][k].is_zero() {
                l[i][k] = &s[i][k] / &piv;
            }
        }
        for i in k + 1..n {
            if l[i][k].is_zero() {
                continue;
            }
            for j in k + 1..=i {
                if s[k][j].is_zero() {
                    continue;
                }
                let v = &s[i][j] - &l[i][k] * &s[k][j];
                s[j][i] = v.clone();
                s[i][j] = v;
            }
        }
        d[k] = piv;
    }
    LdlOutcome::Psd { l, d }
}

/// `y` with `Lᵀy = z` (back substitution), checked against `A` itself.
fn witness(a: &[Vec<BigRational>], l: &[Vec<BigRational>], z: Vec<BigRational>) -> LdlOutcome {
    let n = z.len();
    let mut y = z;
    for i in (0..n).rev() {
        let mut v = y[i].clone();
        for (j, yj) in y.iter().enumerate().skip(i + 1) {
            if !l[j][i].is_zero() && !yj.is_zero() {
                v -= &l[j][i] * yj;
            }
        }
        y[i] = v;
    }
    let value = quadratic(a, &y);
    if value.is_negative() {
        LdlOutcome::NotPsd { y, value }
    } else {
        // Cannot happen if the algebra above is right; never claim anything then.
        LdlOutcome::Malformed("internal: the elimination's witness is not negative".to_string())
    }
}

/// The identity matrix of side `n`.
pub fn identity(n: usize) -> Matrix {
    (0..n).map(|i| (0..n).map(|j| if i == j { BigRational::one() } else { BigRational::zero() }).collect()).collect()
}

/// `L·diag(d)·Lᵀ` (`None` if the shapes disagree).
pub fn reconstruct(l: &[Vec<BigRational>], d: &[BigRational]) -> Option<Matrix> {
    let n = d.len();
    if l.len() != n || l.iter().any(|r| r.len() != n) {
        return None;
    }
    let mut g = vec![vec![BigRational::zero(); n]; n];
    for i in 0..n {
        for j in 0..=i {
            let mut s = BigRational::zero();
            for k in 0..n {
                if !d[k].is_zero() && !l[i][k].is_zero() && !l[j][k].is_zero() {
                    s += &l[i][k] * &d[k] * &l[j][k];
                }
            }
            g[j][i] = s.clone();
            g[i][j] = s;
        }
    }
    Some(g)
}

/// `mᵀGm = Σ_{i,j} G_ij·x^{α_i+α_j}` in `nvars` variables (`None` if the shapes
/// disagree or an exponent overflows).
pub fn gram_poly(nvars: usize, basis: &[Vec<u32>], gram: &[Vec<BigRational>]) -> Option<Poly> {
    let n = basis.len();
    if gram.len() != n || gram.iter().any(|r| r.len() != n) || basis.iter().any(|a| a.len() != nvars) {
        return None;
    }
    let mut p = Poly::zero(nvars);
    for i in 0..n {
        for j in 0..n {
            if !gram[i][j].is_zero() {
                p.add_term(add_exps(&basis[i], &basis[j])?, gram[i][j].clone());
            }
        }
    }
    Some(p)
}

/// Rounds the symmetric float matrix `g` (upper triangle, mirrored) to
/// integer multiples of `2^-k`. `None` if an entry is not finite.
pub fn round_matrix(g: &nalgebra::DMatrix<f64>, k: i32) -> Option<Matrix> {
    let n = g.nrows();
    let step = two_pow(-k);
    let scale = 2f64.powi(k);
    let mut out = vec![vec![BigRational::zero(); n]; n];
    for i in 0..n {
        for j in i..n {
            let v = (g[(i, j)] * scale).round();
            let q = BigRational::from_integer(BigInt::from_f64(v)?) * &step;
            out[j][i] = q.clone();
            out[i][j] = q;
        }
    }
    Some(out)
}

/// `2^e` as a rational (any sign of `e`).
pub fn two_pow(e: i32) -> BigRational {
    let p = BigInt::one() << e.unsigned_abs();
    if e >= 0 { BigRational::from_integer(p) } else { BigRational::new(BigInt::one(), p) }
}

/// The orthogonal (Frobenius) projection of the symmetric `g` onto
/// `{G = Gᵀ : p = mᵀGm}`, in place and exact: for each class `γ`, every
/// ordered entry gets `δ = (p_γ − Σ G_ij) / #γ`, where the sum and the count run
/// over ordered pairs (an off-diagonal entry and its mirror count twice).
/// Classes that `p` lacks get `p_γ = 0`. Monomials of `p` in no class are
/// not representable; [`GramStructure::obstruction`] reports those.
pub fn project_affine(g: &mut [Vec<BigRational>], s: &GramStructure, p: &Poly) {
    for (gamma, entries) in &s.classes {
        let mut sum = BigRational::zero();
        let mut count = 0u64;
        for &(i, j) in entries {
            let w = if i == j { 1 } else { 2 };
            count += w;
            sum += &g[i][j] * BigRational::from_integer(BigInt::from(w));
        }
        let delta = (p.coeff(gamma) - sum) / BigRational::from_integer(BigInt::from(count));
        if delta.is_zero() {
            continue;
        }
        for &(i, j) in entries {
            g[i][j] += &delta;
            if i != j {
                g[j][i] += &delta;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::{frac, rat};

    fn m(rows: &[&[i64]]) -> Matrix {
        rows.iter().map(|r| r.iter().map(|&x| rat(x)).collect()).collect()
    }

    #[test]
    fn ldl_of_psd_reconstructs() {
        let a = m(&[&[4, 2, 0], &[2, 1, 0], &[0, 0, 3]]);
        let LdlOutcome::Psd { l, d } = ldl(&a) else { panic!("PSD") };
        assert_eq!(d, vec![rat(4), rat(0), rat(3)]);
        assert_eq!(reconstruct(&l, &d).unwrap(), a);
    }

    #[test]
    fn ldl_witnesses_are_negative() {
        for a in [
            m(&[&[1, 2], &[2, 1]]),
            m(&[&[0, 1], &[1, 0]]),
            m(&[&[0, 1], &[1, 5]]),
            m(&[&[1, 0, 0], &[0, -1, 0], &[0, 0, 1]]),
            m(&[&[2, 1, 1], &[1, 2, 1], &[1, 1, 0]]),
        ] {
            match ldl(&a) {
                LdlOutcome::NotPsd { y, value } => {
                    assert!(value.is_negative());
                    assert_eq!(quadratic(&a, &y), value);
                }
                other => panic!("{a:?} gave {other:?}"),
            }
        }
        assert!(matches!(ldl(&m(&[&[1, 2], &[3, 1]])), LdlOutcome::Malformed(_)));
        assert!(matches!(ldl(&[vec![rat(1)], vec![]]), LdlOutcome::Malformed(_)));
        assert!(matches!(ldl(&[]), LdlOutcome::Psd { .. }));
    }

    #[test]
    fn rounding_is_exact_dyadic() {
        let g = nalgebra::DMatrix::from_row_slice(2, 2, &[0.3, 0.1, 0.1, 1.0]);
        let r = round_matrix(&g, 4).unwrap();
        assert_eq!(r[0][0], frac(5, 16));
        assert_eq!(r[0][1], r[1][0]);
        assert!(round_matrix(&nalgebra::DMatrix::from_element(1, 1, f64::NAN), 4).is_none());
    }
}
