//! The float proposer: alternating projections between the Gram affine space
//! and a shrunken PSD cone.
//!
//! The Gram matrices of `p` form the affine space `A = {G = Gᵀ : p = mᵀGm}`;
//! a PSD one is an SOS certificate. The proposer looks for a point of
//! `A ∩ {G ⪰ ε·I}` by alternating the two Frobenius projections:
//!
//! * onto `A`: per class, spread the residual evenly over the class's
//!   ordered entries (exact in exact arithmetic; here in `f64`);
//! * onto `{G ⪰ ε·I}`: eigendecompose (nalgebra's pure-Rust
//!   [`SymmetricEigen`]) and clip the eigenvalues at `ε`.
//!
//! For closed convex sets that intersect, alternating projections converge to
//! a point of the intersection (von Neumann, Bregman). Asking for `ε > 0`
//! pushes the result *inside* the cone, which is what makes exact rounding
//! work afterwards ([`crate::exact`]); the margins are tried from large to
//! small, because a large margin may not be attainable. Everything here is a
//! proposal: no float result is ever reported as a proof.

use nalgebra::{DMatrix, SymmetricEigen};

use crate::basis::GramStructure;
use crate::poly::Poly;

/// The bound on the QR sweeps of one symmetric eigendecomposition.
pub const EIGEN_SWEEPS: usize = 10_000;

/// The state of an alternating-projection run on one Gram problem.
#[derive(Clone, Debug)]
pub struct Proposer<'a> {
    structure: &'a GramStructure,
    /// Class targets `p_γ·2^(−e)`.
    targets: Vec<f64>,
    /// The normalisation exponent `e` ([`Poly::log2_magnitude`]).
    scale_exp: i32,
    /// The current iterate (normalised, in `A` after every step).
    g: DMatrix<f64>,
}

/// What one stage of [`Proposer::run`] reached.
#[derive(Clone, Debug)]
pub struct Stage {
    /// The Gram matrix of the normalised `p·2^(−scale_exp)` (satisfies it up
    /// to float error); multiply by `2^scale_exp` for `p`'s own scale.
    pub gram: DMatrix<f64>,
    /// The normalisation exponent.
    pub scale_exp: i32,
    /// The smallest eigenvalue of `gram`.
    pub min_eigenvalue: f64,
    /// Whether the requested margin was reached within the iteration budget.
    pub reached: bool,
    /// The iterations used.
    pub iterations: usize,
}

impl<'a> Proposer<'a> {
    /// A proposer for `p` over `structure`, starting from the projection of
    /// the identity onto the affine space.
    pub fn new(structure: &'a GramStructure, p: &Poly) -> Proposer<'a> {
        // Normalise by 2^e (exactly representable), so that margins are relative
        // and no coefficient overflows or underflows in f64.
        let scale_exp = p.log2_magnitude().unwrap_or(0).clamp(-(1 << 20), 1 << 20) as i32;
        let coeffs: std::collections::BTreeMap<Vec<u32>, f64> = p.normalized_f64_terms().into_iter().collect();
        let targets = structure.classes.iter().map(|(gamma, _)| coeffs.get(gamma).copied().unwrap_or(0.0)).collect();
        let n = structure.basis.len();
        let mut me = Proposer { structure, targets, scale_exp, g: DMatrix::identity(n, n) };
        me.project_affine();
        me
    }

    /// Projects the iterate onto the affine space, per class.
    fn project_affine(&mut self) {
        for ((_, entries), &t) in self.structure.classes.iter().zip(&self.targets) {
            let mut sum = 0.0;
            let mut count = 0.0;
            for &(i, j) in entries {
                let w = if i == j { 1.0 } else { 2.0 };
                sum += w * self.g[(i, j)];
                count += w;
            }
            let delta = (t - sum) / count;
            for &(i, j) in entries {
                self.g[(i, j)] += delta;
                if i != j {
                    self.g[(j, i)] += delta;
                }
            }
        }
    }

    /// Alternates the two projections with margin `eps` (relative to the
    /// normalised coefficients, the largest near 1) for
    /// at most `max_iters` rounds, stopping as soon as the affine iterate has
    /// smallest eigenvalue `≥ eps/2` (or `≥ −1e-12` when `eps = 0`), and
    /// returns the affine iterate. Later calls continue from where this one
    /// stopped.
    pub fn run(&mut self, eps: f64, max_iters: usize) -> Stage {
        let n = self.g.nrows();
        let goal = if eps > 0.0 { eps / 2.0 } else { -1e-12 };
        let mut min = f64::NEG_INFINITY;
        let mut iterations = 0;
        let mut reached = false;
        if n > 0 {
            for it in 0..=max_iters {
                // A non-finite matrix would make the eigen iteration spin forever;
                // `try_new` with a bound gives up instead.
                if self.g.iter().any(|v| !v.is_finite()) {
                    min = f64::NAN;
                    break;
                }
                let Some(eig) = SymmetricEigen::try_new(self.g.clone(), f64::EPSILON, EIGEN_SWEEPS) else {
                    min = f64::NAN;
                    break;
                };
                min = eig.eigenvalues.iter().copied().fold(f64::INFINITY, f64::min);
                if !min.is_finite() {
                    break;
                }
                if min >= goal {
                    reached = true;
                    iterations = it;
                    break;
                }
                if it == max_iters {
                    iterations = it;
                    break;
                }
                let clipped = eig.eigenvalues.map(|l| l.max(eps));
                let v = &eig.eigenvectors;
                let mut g = v * DMatrix::from_diagonal(&clipped) * v.transpose();
                // Symmetrise against drift.
                g = (&g + g.transpose()) * 0.5;
                self.g = g;
                self.project_affine();
            }
        } else {
            reached = true;
            min = 0.0;
        }
        Stage { gram: self.g.clone(), scale_exp: self.scale_exp, min_eigenvalue: min, reached, iterations }
    }

    /// Alternates the affine projection with the nearest PSD matrix of rank
    /// `≤ rank` (the top `rank` eigenvalues kept, clipped at 0, the rest
    /// dropped) for `iters` rounds from the current iterate, and returns the
    /// eigendecomposition of the last affine iterate: near a Gram matrix of
    /// that rank its smallest `n − rank` eigenvalues vanish, and their
    /// eigenvectors are the kernel every such matrix has. A non-convex
    /// heuristic (it proposes a face; [`crate::face`] decides it exactly).
    pub fn low_rank(&mut self, rank: usize, iters: usize) -> Option<SymmetricEigen<f64, nalgebra::Dyn>> {
        let n = self.g.nrows();
        for it in 0..iters {
            let eig = SymmetricEigen::try_new(self.g.clone(), f64::EPSILON, EIGEN_SWEEPS)?;
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
            let top = eig.eigenvalues[order[0]].abs().max(f64::MIN_POSITIVE);
            let tail = order[rank.min(n)..].iter().map(|&i| eig.eigenvalues[i].abs()).fold(0.0, f64::max);
            // converged, or (after a first stretch) not heading for this rank
            if tail <= 1e-13 * top || (it == iters / 4 && tail > 1e-4 * top) {
                return Some(eig);
            }
            let mut kept = nalgebra::DVector::zeros(n);
            for &i in order.iter().take(rank) {
                kept[i] = eig.eigenvalues[i].max(0.0);
            }
            let v = &eig.eigenvectors;
            let g = v * DMatrix::from_diagonal(&kept) * v.transpose();
            self.g = (&g + g.transpose()) * 0.5;
            self.project_affine();
            if self.g.iter().any(|v| !v.is_finite()) {
                return None;
            }
        }
        SymmetricEigen::try_new(self.g.clone(), f64::EPSILON, EIGEN_SWEEPS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basis::{BasisLimits, gram_basis};
    use crate::poly::rat;

    #[test]
    fn finds_an_interior_gram_matrix() {
        // 2x² + 2xy + y² in the basis (x, y): G = [[2, 1], [1, 1]] is forced.
        let p = Poly::from_terms(2, [(vec![2, 0], rat(2)), (vec![1, 1], rat(2)), (vec![0, 2], rat(1))]);
        let b = gram_basis(&p, &[], BasisLimits::default()).unwrap();
        let s = GramStructure::new(2, b).unwrap();
        let mut pr = Proposer::new(&s, &p);
        let st = pr.run(1e-3, 200);
        assert!(st.reached);
        // Normalised by 2^e with e = log2_magnitude(p) = 1 (the coefficient 2).
        assert_eq!(st.scale_exp, 1);
        assert!((st.gram[(0, 1)] * 2.0 - 1.0).abs() < 1e-9);
    }

    #[test]
    fn non_sos_does_not_reach_a_margin() {
        // x² − y² has Gram diag(1, −1) only.
        let p = Poly::from_terms(2, [(vec![2, 0], rat(1)), (vec![0, 2], rat(-1))]);
        let b = gram_basis(&p, &[], BasisLimits::default()).unwrap();
        let s = GramStructure::new(2, b).unwrap();
        let st = Proposer::new(&s, &p).run(0.0, 50);
        assert!(!st.reached);
        assert!(st.min_eigenvalue < -0.5);
    }
}
