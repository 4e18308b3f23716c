//! The general formula of eq. (u), `u = (SᵀS)⁻¹Sᵀ(J − R)∇H`, evaluated at run
//! time with nalgebra — what a user writes without a code generator.
//!
//! Two forms: [`control`] with fixed-size matrices (`SMatrix`, on the stack,
//! sizes known to the compiler: the fairest nalgebra form, and the one the
//! targets are measured against), and `designer_sim::reference::Chained::control`,
//! the project's `DMatrix` reference (heap-allocated, the form for an order
//! known only at run time).

use nalgebra::{SMatrix, SVector};

/// `u` for the chained form of order `N`, from the matrices of Proposition 4:
/// `S(x)`, `J(x)` with `J_ℓ` embedded, `R = R_ℓ ⊕ R_0`, `∇H = x`, solved by
/// Cholesky on the 2×2 Gram matrix `SᵀS`.
#[inline]
pub fn control<const N: usize>(x: &[f64; N], gamma: f64, beta: f64) -> [f64; 2] {
    let grad = SVector::<f64, N>::from_column_slice(x);
    let mut s = SMatrix::<f64, N, 2>::zeros();
    s[(0, 0)] = 1.0;
    s[(1, 1)] = 1.0;
    for k in 2..N {
        s[(k, 0)] = x[k - 1];
    }
    let x3 = x[2];
    let hs = 0.5 * (grad.norm_squared() - x3 * x3) - beta;
    let mut j = SMatrix::<f64, N, N>::zeros();
    j[(0, 1)] = -x3;
    j[(1, 0)] = x3;
    for k in 3..N {
        let e = x3 * x[k - 1];
        j[(1, k)] = e;
        j[(k, 1)] = -e;
    }
    let mut r = SMatrix::<f64, N, N>::zeros();
    r[(1, 1)] = gamma * hs;
    r[(2, 2)] = x[1] * x[1];
    let v = (j - r) * grad;
    let st = s.transpose();
    let rhs = st * v;
    match (st * s).cholesky() {
        Some(c) => {
            let u = c.solve(&rhs);
            [u[0], u[1]]
        }
        None => [f64::NAN; 2],
    }
}
