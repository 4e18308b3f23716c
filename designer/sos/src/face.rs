//! Facial reduction by the real zeros of `p`: sums of squares whose every
//! Gram matrix is singular.
//!
//! If `p = mᵀGm` with `G ⪰ 0` and `p(x*) = 0`, then `m(x*)ᵀ·G·m(x*) = 0`,
//! so `G·m(x*) = 0`: every Gram matrix of `p` has `m(x*)` in its kernel. A
//! sum of squares with real zeros therefore has no Gram matrix inside the
//! cone, and rounding a float Gram matrix ([`crate::exact`]) cannot land on
//! one. The classical remedy (facial reduction; Permenter–Parrilo) is to
//! restrict the search to the face those kernel vectors cut out:
//!
//! 1. **zeros**: minimise `p` numerically from seeded starts
//!    (Levenberg–Marquardt on `∇p = 0`); a point where `p` is negligible is
//!    a zero, and `m(x*)` a kernel vector;
//! 2. **an exact kernel**: the span of those vectors, its reduced row
//!    echelon form read back as small rationals (continued fractions). It
//!    is rational when the zeros form rationally parametrised sets — lines,
//!    curves `(t², 0, t)` — and not, in general, at isolated irrational
//!    zeros (then this step gives up);
//! 3. **the face**: `W` an exact basis of the complement (`W·Kᵀ = 0`), and
//!    `G = Wᵀ·S·W`, which has the kernel built in; `p = mᵀGm` is a linear
//!    system in `S`, solved exactly (a particular solution plus the null
//!    space, `S = S_p + Σ t_k·N_k` for every rational `t`);
//! 4. **inside the face**: `t` by float alternating projections (`S ⪰ ε`,
//!    least squares back onto the `t`-space), rounded to rationals — any
//!    rational `t` keeps `p = mᵀGm` exact.
//!
//! When the zeros give no rational kernel (isolated irrational zeros), the
//! kernel is taken from a Gram matrix of low rank instead
//! ([`crate::propose::Proposer::low_rank`], ranks `1, 2, …` up to a side of
//! [`LOW_RANK_SIDE`]): a sum of squares of `r` polynomials with rational
//! coefficients has a rational Gram matrix of rank `r`, whose kernel is
//! rational even when the zeros are not.
//!
//! The result is only a proposal: the caller factorises `G` exactly and
//! [`crate::SosProof::verify`] re-expands it against `p`. A wrong zero, a
//! wrong rounding or a wrong kernel costs a proof, never a false one.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{FromPrimitive, One, ToPrimitive, Zero};

use crate::basis::GramStructure;
use crate::exact::{LdlOutcome, Matrix, ldl};
use crate::poly::Poly;

/// Facial reduction is tried up to this Gram side (the exact system has
/// `side²/2` unknowns).
pub const MAX_SIDE: usize = 24;

/// … and up to this many variables (the zero search evaluates the `n²`
/// entries of the Hessian at every step).
pub const MAX_VARS: usize = 12;

/// Seeded starts of the zero search.
const STARTS: usize = 48;

/// A Gram matrix of `p` over `s` on the face its numerically found real
/// zeros cut out, exact (`p = mᵀGm` holds), or `None`.
pub fn gram_on_face(p: &Poly, s: &GramStructure) -> Option<Matrix> {
    let side = s.basis.len();
    if side == 0 || side > MAX_SIDE || p.nvars() > MAX_VARS {
        return None;
    }
    zeros_face(p, s).or_else(|| low_rank_face(p, s))
}

/// The face cut out by the kernel vectors `m(x*)` of the real zeros.
fn zeros_face(p: &Poly, s: &GramStructure) -> Option<Matrix> {
    let zeros = real_zeros(p);
    // m(x*) is a kernel vector when p(x*) is negligible against ‖m(x*)‖²
    // (mᵀGm = p): near a zero where m itself vanishes its direction is noise
    let vectors: Vec<Vec<f64>> = zeros
        .iter()
        .filter_map(|(x, fx)| {
            let m = monomials_at(&s.basis, x);
            let norm2: f64 = m.iter().map(|v| v * v).sum();
            (*fx <= 1e-18 * norm2).then(|| unit(m)).flatten()
        })
        .collect();
    if vectors.is_empty() {
        return None;
    }
    on_kernel(p, s, &vectors)
}

/// The face of the kernel spanned by `vectors`, read back as rationals, and
/// a Gram matrix inside it.
fn on_kernel(p: &Poly, s: &GramStructure, vectors: &[Vec<f64>]) -> Option<Matrix> {
    let side = s.basis.len();
    let kernel = rational_span(vectors, side)?;
    if kernel.is_empty() || kernel.len() >= side {
        return None;
    }
    let w = complement(&kernel, side);
    let system = FaceSystem::new(p, s, &w)?;
    let sm = system.interior()?;
    Some(congruence(&w, &sm))
}

/// Low-rank attempts are made up to this Gram side (each rank costs up to
/// 2000 eigendecompositions).
pub const LOW_RANK_SIDE: usize = 16;

/// Rounds of [`crate::propose::Proposer::low_rank`] per rank.
const LOW_RANK_ROUNDS: usize = 2000;

/// The face of a Gram matrix of low rank: for each rank `r` from 1 up,
/// alternating projections onto the affine space and onto the PSD matrices
/// of rank `≤ r`; when they converge (the other eigenvalues vanish to
/// `1e-10` of the largest), the eigenvectors of the vanishing eigenvalues
/// are the kernel, read back as rationals. It reaches sums of squares whose
/// zeros are isolated irrational points but whose decomposition is rational
/// (`(1 − z1 + z2z3)² + (z1 − 2z2)² + (z3² − z1z2 + 3)²`: rank 3).
fn low_rank_face(p: &Poly, s: &GramStructure) -> Option<Matrix> {
    let side = s.basis.len();
    if side > LOW_RANK_SIDE {
        return None;
    }
    for rank in 1..side {
        let mut proposer = crate::propose::Proposer::new(s, p);
        let _ = proposer.run(0.0, 300);
        let Some(eig) = proposer.low_rank(rank, LOW_RANK_ROUNDS) else { continue };
        let mut order: Vec<usize> = (0..side).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
        let top = eig.eigenvalues[order[0]];
        let vanishing = order[rank..].iter().all(|&i| eig.eigenvalues[i].abs() <= 1e-10 * top);
        if !(top > 0.0 && vanishing) {
            continue;
        }
        let kernel: Vec<Vec<f64>> =
            order[rank..].iter().map(|&i| eig.eigenvectors.column(i).iter().copied().collect()).collect();
        if let Some(g) = on_kernel(p, s, &kernel) {
            return Some(g);
        }
    }
    None
}

/// `m(x)` in floats.
fn monomials_at(basis: &[Vec<u32>], x: &[f64]) -> Vec<f64> {
    basis.iter().map(|a| a.iter().zip(x).map(|(&e, &v)| v.powi(e as i32)).product()).collect()
}

/// `v/‖v‖`, or `None` when `v` is (nearly) zero.
fn unit(v: Vec<f64>) -> Option<Vec<f64>> {
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    (norm > 1e-9 && norm.is_finite()).then(|| v.into_iter().map(|x| x / norm).collect())
}

/// `∂p/∂x_v`, exactly.
fn derivative(p: &Poly, v: usize) -> Poly {
    let n = p.nvars();
    Poly::from_terms(
        n,
        p.terms().iter().filter(|(e, _)| e[v] > 0).map(|(e, c)| {
            let mut d = e.clone();
            d[v] -= 1;
            (d, c * BigRational::from_integer(BigInt::from(e[v])))
        }),
    )
}

/// Points where `p` is negligible, by Levenberg–Marquardt from seeded
/// starts, with `p` there (normalised by its largest coefficient).
fn real_zeros(p: &Poly) -> Vec<(Vec<f64>, f64)> {
    let n = p.nvars();
    let scale = 2f64.powi(-(p.log2_magnitude().unwrap_or(0).clamp(-1000, 1000) as i32));
    let grad: Vec<Poly> = (0..n).map(|v| derivative(p, v)).collect();
    let hess: Vec<Vec<Poly>> = grad.iter().map(|g| (0..n).map(|v| derivative(g, v)).collect()).collect();
    let value = |x: &[f64]| p.eval_f64(x) * scale;
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = move || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
    };
    let mut out = Vec::new();
    for _ in 0..STARTS {
        let mut x: Vec<f64> = (0..n).map(|_| next()).collect();
        let mut fx = value(&x);
        let mut mu = 1e-3;
        for _ in 0..200 {
            if fx < 1e-28 {
                break;
            }
            let g = DVector::from_iterator(n, grad.iter().map(|d| d.eval_f64(&x) * scale));
            let h = DMatrix::from_fn(n, n, |i, j| hess[i][j].eval_f64(&x) * scale);
            let step = (h + DMatrix::identity(n, n) * mu).lu().solve(&(-g));
            let Some(step) = step else { break };
            let y: Vec<f64> = x.iter().zip(step.iter()).map(|(a, b)| a + b).collect();
            let fy = value(&y);
            if fy.is_finite() && fy < fx {
                (x, fx, mu) = (y, fy, (mu / 4.0).max(1e-12));
            } else {
                mu *= 8.0;
                if mu > 1e12 {
                    break;
                }
            }
        }
        if fx < 1e-20 && x.iter().all(|v| v.is_finite() && v.abs() < 1e3) {
            out.push((x, fx));
        }
    }
    out
}

/// The best rational approximation of `x` with denominator `≤ max_den`
/// (continued fractions), when it is within `tol`.
fn small_rational(x: f64, max_den: i64, tol: f64) -> Option<BigRational> {
    let (mut h0, mut h1, mut k0, mut k1) = (0i64, 1i64, 1i64, 0i64);
    let mut r = x;
    for _ in 0..40 {
        let a = r.floor();
        if !a.is_finite() || a.abs() > 1e12 {
            return None;
        }
        let a = a as i64;
        let (h2, k2) = (a.checked_mul(h1)?.checked_add(h0)?, a.checked_mul(k1)?.checked_add(k0)?);
        if k2 > max_den {
            break;
        }
        (h0, h1, k0, k1) = (h1, h2, k1, k2);
        if ((h1 as f64) / (k1 as f64) - x).abs() <= tol {
            return Some(BigRational::new(h1.into(), k1.into()));
        }
        let frac = r - a as f64;
        if frac.abs() < 1e-15 {
            break;
        }
        r = 1.0 / frac;
    }
    (k1 > 0 && ((h1 as f64) / (k1 as f64) - x).abs() <= tol).then(|| BigRational::new(h1.into(), k1.into()))
}

/// An exact basis (reduced row echelon rows) of the span of `vectors`
/// (unit rows of length `side`), when its float echelon form reads back as
/// small rationals.
fn rational_span(vectors: &[Vec<f64>], side: usize) -> Option<Vec<(usize, Vec<BigRational>)>> {
    let z = DMatrix::from_fn(vectors.len(), side, |i, j| vectors[i][j]);
    let svd = nalgebra::linalg::SVD::try_new(z, false, true, f64::EPSILON, 10_000)?;
    let vt = svd.v_t?;
    let top = svd.singular_values.iter().copied().fold(0.0, f64::max);
    let rank = svd.singular_values.iter().filter(|&&s| s > 1e-7 * top).count();
    if rank == 0 {
        return None;
    }
    // the rank rows of Vᵀ with the largest singular values span the kernel vectors
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let mut rows: Vec<Vec<f64>> = order[..rank].iter().map(|&i| vt.row(i).iter().copied().collect()).collect();
    // Gauss–Jordan with the largest pivot of each row
    let mut pivots = Vec::with_capacity(rank);
    for r in 0..rank {
        let col =
            (0..side).filter(|c| !pivots.contains(c)).max_by(|&a, &b| rows[r][a].abs().total_cmp(&rows[r][b].abs()))?;
        let lead = rows[r][col];
        if lead.abs() < 1e-9 {
            return None;
        }
        for v in rows[r].iter_mut() {
            *v /= lead;
        }
        let pivot_row = rows[r].clone();
        for (i, row) in rows.iter_mut().enumerate() {
            if i != r {
                let f = row[col];
                for (v, q) in row.iter_mut().zip(&pivot_row) {
                    *v -= f * q;
                }
            }
        }
        pivots.push(col);
    }
    rows.iter()
        .zip(pivots)
        .map(|(row, p)| Some((p, row.iter().map(|&v| small_rational(v, 1_000, 1e-7)).collect::<Option<Vec<_>>>()?)))
        .collect()
}

/// An exact basis `W` (rows) of `{w : K·w = 0}` for the echelon rows `K`,
/// each with its pivot column (1 there, 0 in the other rows).
fn complement(kernel: &[(usize, Vec<BigRational>)], side: usize) -> Vec<Vec<BigRational>> {
    (0..side)
        .filter(|c| !kernel.iter().any(|(p, _)| p == c))
        .map(|free| {
            let mut w = vec![BigRational::zero(); side];
            w[free] = BigRational::one();
            for (p, row) in kernel {
                w[*p] = -row[free].clone();
            }
            w
        })
        .collect()
}

/// `Wᵀ·S·W`.
fn congruence(w: &[Vec<BigRational>], sm: &Matrix) -> Matrix {
    let side = w.first().map_or(0, Vec::len);
    let r = w.len();
    let mut sw = vec![vec![BigRational::zero(); side]; r];
    for a in 0..r {
        for b in 0..r {
            if sm[a][b].is_zero() {
                continue;
            }
            for j in 0..side {
                if !w[b][j].is_zero() {
                    sw[a][j] += &sm[a][b] * &w[b][j];
                }
            }
        }
    }
    let mut g = vec![vec![BigRational::zero(); side]; side];
    for a in 0..r {
        for i in 0..side {
            if w[a][i].is_zero() {
                continue;
            }
            for j in 0..side {
                if !sw[a][j].is_zero() {
                    g[i][j] += &w[a][i] * &sw[a][j];
                }
            }
        }
    }
    g
}

/// `p = mᵀ·(WᵀSW)·m` as a linear system in the upper triangle of `S`,
/// solved: `S = S_p + Σ t_k·N_k`.
struct FaceSystem {
    r: usize,
    particular: Vec<BigRational>,
    null: Vec<Vec<BigRational>>,
}

impl FaceSystem {
    fn new(p: &Poly, s: &GramStructure, w: &[Vec<BigRational>]) -> Option<FaceSystem> {
        let r = w.len();
        let pairs: Vec<(usize, usize)> = upper(r).collect();
        let mut rows: Vec<Vec<BigRational>> = Vec::with_capacity(s.classes.len());
        let mut covered = 0usize;
        for (gamma, entries) in &s.classes {
            let mut row = vec![BigRational::zero(); pairs.len() + 1];
            for (k, &(a, b)) in pairs.iter().enumerate() {
                // G_ij = Σ_a W_ai·u_aa·W_aj + Σ_{a<b} u_ab·(W_ai·W_bj + W_bi·W_aj), and the
                // class sums G over ordered pairs: a stored (i, j), i ≠ j, counts twice
                let mut c = BigRational::zero();
                for &(i, j) in entries {
                    let t = if a == b { &w[a][i] * &w[a][j] } else { &w[a][i] * &w[b][j] + &w[b][i] * &w[a][j] };
                    c += if i == j { t.clone() } else { &t + &t };
                }
                row[k] = c;
            }
            let target = p.coeff(gamma);
            if !target.is_zero() {
                covered += 1;
            }
            row[pairs.len()] = target;
            rows.push(row);
        }
        if covered != p.terms().len() {
            return None; // a term of p no Gram entry produces
        }
        let (particular, null) = solve(rows, pairs.len())?;
        Some(FaceSystem { r, particular, null })
    }

    /// `S` (symmetric, exact) from the unknowns' vector.
    fn matrix(&self, v: &[BigRational]) -> Matrix {
        let mut m = vec![vec![BigRational::zero(); self.r]; self.r];
        for ((a, b), x) in upper(self.r).zip(v) {
            m[a][b] = x.clone();
            m[b][a] = x.clone();
        }
        m
    }

    /// An exact `S ⪰ 0` of the system, or `None`.
    fn interior(&self) -> Option<Matrix> {
        let psd = |v: &[BigRational]| {
            let m = self.matrix(v);
            matches!(ldl(&m), LdlOutcome::Psd { .. }).then_some(m)
        };
        if let Some(m) = psd(&self.particular) {
            return Some(m);
        }
        if self.null.is_empty() {
            return None;
        }
        let f = |v: &[BigRational]| v.iter().map(|x| x.to_f64().unwrap_or(f64::NAN)).collect::<Vec<f64>>();
        let sp = DVector::from_vec(f(&self.particular));
        let n = DMatrix::from_columns(&self.null.iter().map(|c| DVector::from_vec(f(c))).collect::<Vec<_>>());
        if sp.iter().chain(n.iter()).any(|v| !v.is_finite()) {
            return None; // beyond f64: the float search cannot help
        }
        let pinv = n.clone().pseudo_inverse(1e-12).ok()?;
        let mut t = DVector::zeros(self.null.len());
        for &eps in &[1e-2, 1e-4, 1e-6] {
            for _ in 0..400 {
                let s = &sp + &n * &t;
                let clipped = clip(&self.unpack(&s), eps)?;
                t = &pinv * (self.pack(&clipped) - &sp);
            }
            for bits in [8, 16, 24, 32, 40] {
                let scale = 2f64.powi(bits);
                let mut v = self.particular.clone();
                for (k, column) in self.null.iter().enumerate() {
                    let numer = BigInt::from_f64((t[k] * scale).round())?;
                    let tk = BigRational::new(numer, BigInt::one() << bits);
                    if tk.is_zero() {
                        continue;
                    }
                    for (vi, ci) in v.iter_mut().zip(column) {
                        *vi += &tk * ci;
                    }
                }
                if let Some(m) = psd(&v) {
                    return Some(m);
                }
            }
        }
        None
    }

    fn unpack(&self, v: &DVector<f64>) -> DMatrix<f64> {
        let mut m = DMatrix::zeros(self.r, self.r);
        for ((a, b), &x) in upper(self.r).zip(v.iter()) {
            m[(a, b)] = x;
            m[(b, a)] = x;
        }
        m
    }

    fn pack(&self, m: &DMatrix<f64>) -> DVector<f64> {
        DVector::from_iterator(self.r * (self.r + 1) / 2, upper(self.r).map(|(a, b)| m[(a, b)]))
    }
}

/// The entries `(a, b)`, `a ≤ b`, of an `r × r` symmetric matrix, row by
/// row: the order of the unknowns of [`FaceSystem`].
fn upper(r: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..r).flat_map(move |a| (a..r).map(move |b| (a, b)))
}

/// The nearest matrix with every eigenvalue `≥ eps·λ_max` (`None` when the
/// eigendecomposition does not converge, e.g. on non-finite input).
fn clip(m: &DMatrix<f64>, eps: f64) -> Option<DMatrix<f64>> {
    if m.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let e = SymmetricEigen::try_new(m.clone(), f64::EPSILON, crate::propose::EIGEN_SWEEPS)?;
    let top = e.eigenvalues.iter().copied().fold(0.0, f64::max).max(1e-300);
    let d = DMatrix::from_diagonal(&e.eigenvalues.map(|l| l.max(eps * top)));
    Some(&e.eigenvectors * d * e.eigenvectors.transpose())
}

/// The solutions of `A·v = b` (rows `[A | b]`, `cols` unknowns), exactly:
/// a particular solution (free unknowns 0) and a basis of the null space;
/// `None` when inconsistent.
#[allow(clippy::type_complexity)]
fn solve(mut rows: Vec<Vec<BigRational>>, cols: usize) -> Option<(Vec<BigRational>, Vec<Vec<BigRational>>)> {
    let mut pivots: Vec<usize> = Vec::new();
    let mut r = 0;
    for c in 0..cols {
        let Some(k) = (r..rows.len()).find(|&k| !rows[k][c].is_zero()) else { continue };
        rows.swap(r, k);
        let lead = rows[r][c].clone();
        for v in rows[r].iter_mut() {
            *v = &*v / &lead;
        }
        let pivot_row = rows[r].clone();
        for (i, row) in rows.iter_mut().enumerate() {
            if i != r && !row[c].is_zero() {
                let f = row[c].clone();
                for (v, q) in row.iter_mut().zip(&pivot_row) {
                    if !q.is_zero() {
                        *v = &*v - &f * q;
                    }
                }
            }
        }
        pivots.push(c);
        r += 1;
        if r == rows.len() {
            break;
        }
    }
    if rows[r..].iter().any(|row| !row[cols].is_zero()) {
        return None;
    }
    let mut particular = vec![BigRational::zero(); cols];
    for (row, &p) in rows.iter().zip(&pivots) {
        particular[p] = row[cols].clone();
    }
    let null = (0..cols)
        .filter(|c| !pivots.contains(c))
        .map(|free| {
            let mut v = vec![BigRational::zero(); cols];
            v[free] = BigRational::one();
            for (row, &p) in rows.iter().zip(&pivots) {
                v[p] = -row[free].clone();
            }
            v
        })
        .collect();
    Some((particular, null))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn small_rationals_are_read_back_and_others_refused() {
        assert_eq!(small_rational(1.0 / 3.0 + 1e-9, 1000, 1e-7), Some(q(1, 3)));
        assert_eq!(small_rational(-0.0, 1000, 1e-7), Some(q(0, 1)));
        assert_eq!(small_rational(-2.5, 1000, 1e-7), Some(q(-5, 2)));
        assert_eq!(small_rational(std::f64::consts::SQRT_2, 1000, 1e-7), None, "√2 has no small denominator");
    }

    #[test]
    fn the_exact_solve_gives_every_solution_or_none() {
        // x + y = 2, x − y = 0 ⇒ (1, 1); x + y = 2, 2x + 2y = 5 inconsistent
        let rows = vec![vec![q(1, 1), q(1, 1), q(2, 1)], vec![q(1, 1), q(-1, 1), q(0, 1)]];
        assert_eq!(solve(rows, 2), Some((vec![q(1, 1), q(1, 1)], vec![])));
        let bad = vec![vec![q(1, 1), q(1, 1), q(2, 1)], vec![q(2, 1), q(2, 1), q(5, 1)]];
        assert_eq!(solve(bad, 2), None);
        // x + y = 2 alone: (2, 0) + t·(−1, 1)
        let (p, null) = solve(vec![vec![q(1, 1), q(1, 1), q(2, 1)]], 2).unwrap();
        assert_eq!((p, null), (vec![q(2, 1), q(0, 1)], vec![vec![q(-1, 1), q(1, 1)]]));
    }

    #[test]
    fn the_complement_annihilates_the_kernel() {
        // K = [1 0 2; 0 1 −1] (pivots 0, 1): W = [−2 1 1]
        let k = vec![(0, vec![q(1, 1), q(0, 1), q(2, 1)]), (1, vec![q(0, 1), q(1, 1), q(-1, 1)])];
        let w = complement(&k, 3);
        assert_eq!(w, vec![vec![q(-2, 1), q(1, 1), q(1, 1)]]);
        for (_, row) in &k {
            let dot: BigRational = row.iter().zip(&w[0]).map(|(a, b)| a * b).sum();
            assert!(dot.is_zero());
        }
    }
}
