//! The σ-process approach (Astolfi 1996): with `u1 = −y1` the chained form
//! becomes linear in `ξ = (y2, y3/y1, y4/y1², …, yn/y1^(n−2))`,
//!
//! ```text
//! ξ̇_0 = u2,   ξ̇_i = −ξ_(i−1) + i·ξ_i   (i = 1..n−2)
//! ```
//!
//! and `u2 = −K·ξ` places the eigenvalues of `Ā − e0·K` at `−λ_i`. Then `ξ`
//! decays like `e^(−λ_min t)`, `y1 = y1(0)·e^(−t)`, and every
//! `y_k = ξ_(k−2)·y1^(k−2)` decays at least as fast: the state converges
//! exponentially to the point `y = 0`, along a path that never crosses
//! `y1 = 0` (the chained form's only singularity of this law).
//!
//! Because `ξ` is linear, the future of an approach started now is known:
//! [`Approach::admissible`] integrates it ahead (RK4 in the approach's own
//! time `s`, where `y1(s) = y1·e^(−s)`) and asks the caller's constraints
//! about every predicted state — the supervisor enters the approach only when
//! the whole predicted path respects the limits.

/// Step of the predictions, in the approach's time `s`.
pub const STEP: f64 = 0.05;
/// Length of the predictions: `y1` shrinks by `e^(−16) ≈ 1.1e-7`.
pub const HORIZON: f64 = 16.0;

/// The gains `K` of `u2 = −K·ξ` for the closed-loop eigenvalues `−λ_i`
/// (`poles.len() = n − 1`). The characteristic polynomial of `Ā − e0·K` is
/// `s·(s−1)⋯(s−(n−2)) + Σ_j K_j·(−1)^j·∏_{i=j+1}^{n−2}(s − i)`; matching it
/// with `∏(s + λ_i)` is a triangular system, solved from the highest power
/// down. With dyadic `λ_i` (multiples of ½) every step is exact in `f64`.
pub fn gains(poles: &[f64]) -> Vec<f64> {
    let m = poles.len(); // n − 1
    let target = poly_from_roots(&poles.iter().map(|l| -l).collect::<Vec<_>>());
    // open loop: s·∏_{i=1}^{m−1}(s − i)
    let open_roots: Vec<f64> = (0..m).map(|i| i as f64).collect();
    let mut rest = sub(&target, &poly_from_roots(&open_roots));
    let mut k = vec![0.0; m];
    #[allow(clippy::needless_range_loop)] // j is the coefficient's index in the formula, not only k's
    for j in 0..m {
        // c_j = (−1)^j ∏_{i=j+1}^{m−1}(s − i): degree m−1−j, leading coefficient (−1)^j
        let roots: Vec<f64> = (j + 1..m).map(|i| i as f64).collect();
        let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
        let c: Vec<f64> = poly_from_roots(&roots).iter().map(|a| sign * a).collect();
        let degree = m - 1 - j;
        k[j] = rest[degree] / c[degree];
        rest = sub(&rest, &c.iter().map(|a| a * k[j]).collect::<Vec<_>>());
    }
    k
}

/// Coefficients (lowest power first) of `∏(s − r)`.
fn poly_from_roots(roots: &[f64]) -> Vec<f64> {
    let mut p = vec![1.0];
    for &r in roots {
        let mut q = vec![0.0; p.len() + 1];
        for (i, a) in p.iter().enumerate() {
            q[i + 1] += a;
            q[i] -= r * a;
        }
        p = q;
    }
    p
}

fn sub(a: &[f64], b: &[f64]) -> Vec<f64> {
    (0..a.len().max(b.len())).map(|i| a.get(i).unwrap_or(&0.0) - b.get(i).unwrap_or(&0.0)).collect()
}

/// The σ-process approach of order `n` with its gains.
#[derive(Clone, Debug, PartialEq)]
pub struct Approach {
    /// `K`, `n − 1` entries.
    pub gains: Vec<f64>,
}

impl Approach {
    /// The approach with closed-loop eigenvalues `−λ_i`.
    pub fn new(poles: &[f64]) -> Approach {
        Approach { gains: gains(poles) }
    }

    /// `ξ(y)`; `y1 ≠ 0`.
    pub fn xi(&self, y: &[f64]) -> Vec<f64> {
        let mut xi = Vec::with_capacity(y.len() - 1);
        xi.push(y[1]);
        let mut power = y[0];
        for yk in &y[2..] {
            xi.push(yk / power);
            power *= y[0];
        }
        xi
    }

    /// `u = (−y1, −K·ξ(y))`.
    pub fn control(&self, y: &[f64]) -> [f64; 2] {
        let xi = self.xi(y);
        [-y[0], -self.gains.iter().zip(&xi).map(|(k, x)| k * x).sum::<f64>()]
    }

    /// `dξ/ds = (Ā − e0·K)ξ`.
    fn rate(&self, xi: &[f64]) -> Vec<f64> {
        let mut d = vec![0.0; xi.len()];
        d[0] = -self.gains.iter().zip(xi).map(|(k, x)| k * x).sum::<f64>();
        for i in 1..xi.len() {
            d[i] = -xi[i - 1] + i as f64 * xi[i];
        }
        d
    }

    /// Whether the approach started at `y` keeps `within(y)` true along its
    /// whole predicted path (`y1 ≠ 0`; RK4 steps of [`STEP`] up to
    /// [`HORIZON`]).
    pub fn admissible(&self, y: &[f64], within: impl Fn(&[f64]) -> bool) -> bool {
        if y[0] == 0.0 || !within(y) {
            return false;
        }
        let mut xi = self.xi(y);
        let mut y1 = y[0];
        let shrink = (-STEP).exp();
        let mut point = y.to_vec();
        for _ in 0..(HORIZON / STEP).round() as usize {
            xi = rk4(&xi, STEP, |v| self.rate(v));
            y1 *= shrink;
            point[0] = y1;
            point[1] = xi[0];
            let mut power = y1;
            for k in 2..y.len() {
                point[k] = xi[k - 1] * power;
                power *= y1;
            }
            if !within(&point) {
                return false;
            }
        }
        true
    }
}

/// One classic Runge–Kutta step of `dv/dt = f(v)`.
pub(crate) fn rk4(v: &[f64], h: f64, f: impl Fn(&[f64]) -> Vec<f64>) -> Vec<f64> {
    let add = |a: &[f64], b: &[f64], c: f64| a.iter().zip(b).map(|(x, y)| x + c * y).collect::<Vec<_>>();
    let k1 = f(v);
    let k2 = f(&add(v, &k1, h / 2.0));
    let k3 = f(&add(v, &k2, h / 2.0));
    let k4 = f(&add(v, &k3, h));
    (0..v.len()).map(|i| v[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The eigenvalues of `Ā − e0·K`, through its characteristic polynomial
    /// evaluated at each `−λ_i` (it must vanish there).
    fn char_poly_at(k: &[f64], s: f64) -> f64 {
        let m = k.len();
        // det(sI − Ā + e0 K) by the formula of `gains`, recomputed term by term.
        let mut p: f64 = (0..m).map(|i| s - i as f64).product();
        for (j, kj) in k.iter().enumerate() {
            let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
            p += kj * sign * (j + 1..m).map(|i| s - i as f64).product::<f64>();
        }
        p
    }

    #[test]
    fn gains_place_the_poles() {
        for poles in [vec![1.0, 1.5], vec![1.0, 1.5, 2.0], vec![1.5, 2.0, 2.5, 3.0], vec![1.0, 1.0, 1.0]] {
            let k = gains(&poles);
            for &l in &poles {
                assert!(char_poly_at(&k, -l).abs() < 1e-9, "{poles:?}: p(−{l}) = {}", char_poly_at(&k, -l));
            }
        }
        // the literature's values for n = 4, all poles at −1: (6, −19, 27)
        assert_eq!(gains(&[1.0, 1.0, 1.0]), vec![6.0, -19.0, 27.0]);
    }

    #[test]
    fn the_characteristic_polynomial_is_that_of_the_matrix() {
        // Independent check through a 2×2 determinant (n = 3):
        // [[s + K0, K1], [1, s − 1]] → s² + (K0 − 1)s − K0 − K1.
        let k = gains(&[2.0, 3.0]); // s² + 5s + 6
        assert_eq!(k[0] - 1.0, 5.0);
        assert_eq!(-k[0] - k[1], 6.0);
    }

    #[test]
    fn an_approach_converges_and_its_prediction_agrees() {
        let a = Approach::new(&[1.0, 1.5, 2.0]);
        let mut y = vec![-2.0, 0.0, 0.3, 1.0];
        let start = y.clone();
        let h = 1e-3;
        let mut peak: f64 = 0.0;
        for _ in 0..20_000 {
            let u = a.control(&y);
            y = rk4(&y, h, |z| chained(z, u));
            peak = peak.max(y[1].abs());
        }
        assert!(y.iter().all(|v| v.abs() < 1e-6), "{y:?}");
        // the prediction bounds |y2| by what the run met, and refuses a bound below it
        assert!(a.admissible(&start, |p| p[1].abs() <= peak * 1.01));
        assert!(!a.admissible(&start, |p| p[1].abs() <= peak * 0.9));
        assert!(!a.admissible(&[0.0, 0.0, 0.3, 1.0], |_| true), "y1 = 0 cannot start an approach");
    }

    pub(crate) fn chained(x: &[f64], u: [f64; 2]) -> Vec<f64> {
        let mut d = vec![0.0; x.len()];
        d[0] = u[0];
        d[1] = u[1];
        for k in 2..x.len() {
            d[k] = x[k - 1] * u[0];
        }
        d
    }
}
