//! The law of Proposition 4 written by hand for speed in plain Rust: one pass
//! over the state, no allocation, the order a compile-time constant so the
//! loop is unrolled, and four independent accumulators per sum so that the
//! additions of a long sum do not each wait for the previous one (floating
//! point addition is not reassociated by the compiler). Its operations are
//! those `designer` reports as "factored by hand" (`designer::internal::codegen::hand`:
//! `2n + 1` multiplications, `2n − 3` additions) plus the few additions that
//! combine the accumulators.
//!
//! ```text
//! u1 = −x2·x3
//! u2 = x3·(x1 + x3·x4 + … + x(n−1)·xn) − γ·x2·Hs,   Hs = ½·(x1² + x2² + x4² + … + xn²) − β
//! ```

/// `u = (u1, u2)` for the chained form of order `N ≥ 3`.
#[inline]
pub fn control<const N: usize>(x: &[f64; N], gamma: f64, beta: f64) -> [f64; 2] {
    let (x1, x2, x3) = (x[0], x[1], x[2]);
    let mut chain = [x1, 0.0, 0.0, 0.0];
    let mut squares = [x1 * x1, x2 * x2, 0.0, 0.0];
    for k in 3..N {
        chain[k % 4] += x[k - 1] * x[k];
        squares[k % 4] += x[k] * x[k];
    }
    let chain = (chain[0] + chain[1]) + (chain[2] + chain[3]);
    let hs = 0.5 * ((squares[0] + squares[1]) + (squares[2] + squares[3])) - beta;
    [-(x2 * x3), x3 * chain - gamma * x2 * hs]
}
