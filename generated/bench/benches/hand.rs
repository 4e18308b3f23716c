//! The law of Proposition 4 written by hand for speed in plain Rust: one pass
//! over the state, no allocation, the order a compile-time constant so the
//! loop is unrolled. It is the form whose operations `designer` reports as
//! "factored by hand" (`designer::codegen::hand`): `2n + 1` multiplications,
//! `2n − 3` additions.
//!
//! ```text
//! u1 = −x2·x3
//! u2 = x3·(x1 + x3·x4 + … + x(n−1)·xn) − γ·x2·Hs,   Hs = ½·(x1² + x2² + x4² + … + xn²) − β
//! ```

/// `u = (u1, u2)` for the chained form of order `N ≥ 3`.
#[inline]
pub fn control<const N: usize>(x: &[f64; N], gamma: f64, beta: f64) -> [f64; 2] {
    let (x1, x2, x3) = (x[0], x[1], x[2]);
    let mut chain = x1;
    let mut squares = x1 * x1 + x2 * x2;
    for k in 3..N {
        chain += x[k - 1] * x[k];
        squares += x[k] * x[k];
    }
    let hs = 0.5 * squares - beta;
    [-(x2 * x3), x3 * chain - gamma * x2 * hs]
}
