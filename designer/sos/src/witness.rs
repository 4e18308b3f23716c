//! Counterexample search: rational points where `p < 0` (or where `R(x)` has
//! a vector `y` with `yᵀR(x)y < 0`).
//!
//! Floats only *choose* candidate points here: a small grid, rays towards
//! infinity along directions where the top-degree form is negative (every
//! odd-degree polynomial has such a direction), seeded random points, and a
//! derivative-free descent from them. A candidate counts only after it has
//! been rounded to a rational point and the value there has been computed
//! exactly and found negative. The search is deterministic (fixed seed).

use nalgebra::{DMatrix, SymmetricEigen};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{FromPrimitive, Signed, Zero};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use crate::exact::{LdlOutcome, ldl, two_pow};
use crate::poly::{Poly, frac};

/// A polynomial with `f64` coefficients, for screening: `p·2^(−e)` with the
/// largest coefficient near 1 ([`Poly::normalized_f64_terms`]); only signs
/// matter here, so tolerances are absolute.
struct FloatPoly {
    terms: Vec<(f64, Vec<u32>)>,
}

impl FloatPoly {
    fn new(p: &Poly) -> FloatPoly {
        FloatPoly { terms: p.normalized_f64_terms().into_iter().map(|(e, c)| (c, e)).collect() }
    }

    /// `p·2^(−e)` for a given `e` (the entries of one matrix share theirs).
    fn scaled(p: &Poly, e: i64) -> FloatPoly {
        FloatPoly { terms: p.f64_terms_scaled(e).into_iter().map(|(e, c)| (c, e)).collect() }
    }

    fn eval(&self, x: &[f64]) -> f64 {
        let mut s = 0.0;
        for (c, e) in &self.terms {
            let mut t = *c;
            for (k, &a) in e.iter().enumerate() {
                if a > 0 {
                    t *= x.get(k).copied().unwrap_or(0.0).powi(a.min(i32::MAX as u32) as i32);
                }
            }
            s += t;
        }
        s
    }
}

/// The grid values `0, ±1, ±2, ±1/2, ±3, ±3/2, ±1/4`, as `(num, den)`.
const GRID: [(i64, i64); 13] =
    [(0, 1), (1, 1), (-1, 1), (2, 1), (-2, 1), (1, 2), (-1, 2), (3, 1), (-3, 1), (3, 2), (-3, 2), (1, 4), (-1, 4)];

/// Calls `visit` on every point of `values^n` (as indices into `GRID`) with
/// the largest prefix of `GRID` such that there are at most `max_points`
/// points; stops when `visit` returns `Some`.
fn grid<T>(n: usize, max_points: usize, mut visit: impl FnMut(&[usize]) -> Option<T>) -> Option<T> {
    let mut len = GRID.len();
    while len > 1 && (len as f64).powi(n.min(1000) as i32) > max_points as f64 {
        len -= 1;
    }
    let mut idx = vec![0usize; n];
    loop {
        if let Some(t) = visit(&idx) {
            return Some(t);
        }
        let mut k = 0;
        while k < n {
            idx[k] += 1;
            if idx[k] < len {
                break;
            }
            idx[k] = 0;
            k += 1;
        }
        if k == n {
            return None;
        }
    }
}

fn grid_point_f64(idx: &[usize]) -> Vec<f64> {
    idx.iter().map(|&i| GRID[i].0 as f64 / GRID[i].1 as f64).collect()
}

fn grid_point_exact(idx: &[usize]) -> Vec<BigRational> {
    idx.iter().map(|&i| frac(GRID[i].0, GRID[i].1)).collect()
}

/// `x` rounded to integer multiples of `2^-k` (exactly `x` when `k` is `None`).
fn round_point(x: &[f64], k: Option<i32>) -> Option<Vec<BigRational>> {
    x.iter()
        .map(|&v| match k {
            Some(k) => Some(BigRational::from_integer(BigInt::from_f64((v * 2f64.powi(k)).round())?) * two_pow(-k)),
            None => BigRational::from_float(v),
        })
        .collect()
}

/// A standard normal sample (Box–Muller).
fn normal(rng: &mut StdRng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// Coordinate pattern search for a small value of `f` from `x`.
fn descend(f: &dyn Fn(&[f64]) -> f64, mut x: Vec<f64>, iters: usize, stop_below: f64) -> Vec<f64> {
    let mut fx = f(&x);
    let mut h = 0.25 * (1.0 + x.iter().fold(0.0f64, |a, v| a.max(v.abs())));
    for _ in 0..iters {
        if !fx.is_finite() || fx < stop_below || h < 1e-10 {
            break;
        }
        let mut improved = false;
        for k in 0..x.len() {
            for s in [h, -h] {
                x[k] += s;
                let fy = f(&x);
                if fy < fx {
                    fx = fy;
                    improved = true;
                    break;
                }
                x[k] -= s;
            }
        }
        h *= if improved { 1.5 } else { 0.5 };
    }
    x
}

/// The float tolerance below which a screened value is checked exactly.
const TOL: f64 = 1e-9;

/// A point with `p < 0`, exactly: `(point, p(point))`.
pub(crate) type ScalarWitness = (Vec<BigRational>, BigRational);

fn exact_negative(p: &Poly, x: Vec<BigRational>) -> Option<ScalarWitness> {
    let v = p.eval(&x)?;
    v.is_negative().then_some((x, v))
}

/// The float work of one evaluation (terms × variables), at least 1.
fn cost(p: &Poly) -> usize {
    (p.terms().len() * (p.nvars() + 1)).max(1)
}

/// The float work allowed for each phase of the search (grid, descent), in
/// term-variable products: enough for thousands of points of a small
/// polynomial, and it keeps a polynomial with thousands of terms from
/// taking minutes.
const WORK: usize = 4_000_000;

/// The cheap checks: the origin and a grid of at most `max_grid` points
/// (fewer for large polynomials, see [`WORK`]).
pub(crate) fn quick_negative(p: &Poly, max_grid: usize) -> Option<ScalarWitness> {
    let n = p.nvars();
    if let Some(w) = exact_negative(p, vec![BigRational::zero(); n]) {
        return Some(w);
    }
    let max_grid = max_grid.min(WORK / cost(p)).max(1);
    let fp = FloatPoly::new(p);
    let tol = TOL;
    let mut exact_budget = 200usize;
    grid(n, max_grid, |idx| {
        let v = fp.eval(&grid_point_f64(idx));
        if v < tol && exact_budget > 0 {
            exact_budget -= 1;
            return exact_negative(p, grid_point_exact(idx));
        }
        None
    })
}

/// The full search (module documentation).
pub(crate) fn find_negative(p: &Poly) -> Option<ScalarWitness> {
    let n = p.nvars();
    if let Some(w) = quick_negative(p, 20_000) {
        return Some(w);
    }
    if n == 0 {
        return None;
    }
    let mut rng = StdRng::seed_from_u64(20_261_215);
    let tol = TOL;
    // Rays: p(t·v) has the sign of h(v) for large t, h the top-degree form.
    let d = p.degree();
    let h = p.homogeneous_part(d);
    let fh = FloatPoly::new(&h);
    let mut directions: Vec<Vec<f64>> = Vec::new();
    let ray_budget = WORK / cost(&h);
    if 3f64.powi(n as i32) <= 3000f64.min(ray_budget as f64) {
        let mut idx = vec![0usize; n];
        loop {
            directions.push(idx.iter().map(|&i| i as f64 - 1.0).collect());
            let mut k = 0;
            while k < n {
                idx[k] += 1;
                if idx[k] < 3 {
                    break;
                }
                idx[k] = 0;
                k += 1;
            }
            if k == n {
                break;
            }
        }
    }
    for _ in 0..64.min(ray_budget.max(8)) {
        directions.push((0..n).map(|_| rng.random_range(-3i64..=3) as f64).collect());
    }
    let mut marches = 0;
    for v in directions {
        if marches >= 24 {
            break;
        }
        let hv = fh.eval(&v);
        let v = if d % 2 == 1 && hv > tol {
            v.iter().map(|x| -x).collect()
        } else if hv < -tol {
            v
        } else {
            continue;
        };
        let Some(ve) = round_point(&v, Some(0)) else { continue };
        if !h.eval(&ve).is_some_and(|x| x.is_negative()) {
            continue;
        }
        marches += 1;
        for k in 0..64 {
            let t = two_pow(k);
            let x: Vec<BigRational> = ve.iter().map(|c| c * &t).collect();
            if let Some(w) = exact_negative(p, x) {
                return Some(w);
            }
        }
    }
    // Random starts and descent.
    let fp = FloatPoly::new(p);
    let f = |x: &[f64]| fp.eval(x);
    let starts = 48;
    let iters = (WORK / (starts * 2 * n * cost(p))).clamp(2, 80);
    for start in 0..starts {
        let scale = [0.5, 1.0, 3.0][start % 3];
        let x0: Vec<f64> = (0..n).map(|_| scale * normal(&mut rng)).collect();
        let x = descend(&f, x0, iters, -1e-3);
        if f(&x) < tol {
            for k in [Some(0), Some(1), Some(2), Some(4), Some(8), Some(16), Some(30), None] {
                if let Some(w) = round_point(&x, k).and_then(|xe| exact_negative(p, xe)) {
                    return Some(w);
                }
            }
        }
    }
    None
}

/// A point `x` and vector `y` with `yᵀR(x)y < 0`, exactly: `(x, y, value)`.
pub(crate) type MatrixWitness = (Vec<BigRational>, Vec<BigRational>, BigRational);

/// The smallest eigenvalue of the float matrix `R(x)`.
fn min_eigenvalue(entries: &[Vec<FloatPoly>], x: &[f64]) -> f64 {
    let m = entries.len();
    let a = DMatrix::from_fn(m, m, |i, j| entries[i][j].eval(x));
    if a.iter().any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    match SymmetricEigen::try_new(a, f64::EPSILON, crate::propose::EIGEN_SWEEPS) {
        Some(e) => e.eigenvalues.iter().copied().fold(f64::INFINITY, f64::min),
        None => f64::NAN,
    }
}

/// `R(x)` exactly, then LDLᵀ; the witness if not PSD.
fn exact_indefinite(r: &[Vec<Poly>], n: usize, x: Vec<BigRational>) -> Option<MatrixWitness> {
    let a: Option<Vec<Vec<BigRational>>> =
        r.iter().map(|row| row.iter().map(|e| e.widened(n).eval(&x)).collect::<Option<Vec<BigRational>>>()).collect();
    match ldl(&a?) {
        LdlOutcome::NotPsd { y, value } => Some((x, y, value)),
        _ => None,
    }
}

/// Searches `x` for an indefinite `R(x)` (`R` square and symmetric, in `n`
/// variables). `quick` limits the search to the origin and a small grid.
pub(crate) fn find_indefinite(r: &[Vec<Poly>], n: usize, quick: bool) -> Option<MatrixWitness> {
    if let Some(w) = exact_indefinite(r, n, vec![BigRational::zero(); n]) {
        return Some(w);
    }
    if n == 0 || r.is_empty() {
        return None;
    }
    let e = r.iter().flatten().filter_map(Poly::log2_magnitude).max().unwrap_or(0);
    let entries: Vec<Vec<FloatPoly>> =
        r.iter().map(|row| row.iter().map(|p| FloatPoly::scaled(p, e)).collect()).collect();
    let tol = TOL;
    let mut exact_budget = 100usize;
    let m = r.len();
    let work = r.iter().flatten().map(cost).sum::<usize>() + m * m * m;
    let grid_max = (if quick { 200 } else { 3000 }).min(WORK / work).max(1);
    if let Some(w) = grid(n, grid_max, |idx| {
        let l = min_eigenvalue(&entries, &grid_point_f64(idx));
        if l < tol && exact_budget > 0 {
            exact_budget -= 1;
            return exact_indefinite(r, n, grid_point_exact(idx));
        }
        None
    }) {
        return Some(w);
    }
    if quick {
        return None;
    }
    let mut rng = StdRng::seed_from_u64(20_261_216);
    let f = |x: &[f64]| min_eigenvalue(&entries, x);
    let starts = 40;
    let iters = (WORK / (starts * 2 * n * work)).clamp(2, 60);
    for start in 0..starts {
        let scale = [0.5, 1.0, 3.0, 10.0][start % 4];
        let x0: Vec<f64> = (0..n).map(|_| scale * normal(&mut rng)).collect();
        let x = descend(&f, x0, iters, -1e-3);
        if f(&x) < tol {
            for k in [Some(0), Some(1), Some(2), Some(4), Some(8), Some(16), Some(30), None] {
                if let Some(w) = round_point(&x, k).and_then(|xe| exact_indefinite(r, n, xe)) {
                    return Some(w);
                }
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::rat;

    #[test]
    fn grid_covers_all_points_once() {
        let mut count = 0;
        let none: Option<()> = grid(2, 169, |_| {
            count += 1;
            None
        });
        assert!(none.is_none());
        assert_eq!(count, 169);
        let mut zero_dim = 0;
        let _: Option<()> = grid(0, 10, |p| {
            assert!(p.is_empty());
            zero_dim += 1;
            None
        });
        assert_eq!(zero_dim, 1);
    }

    #[test]
    fn odd_degree_has_a_ray_witness() {
        // x³ + 1000: negative only for x < −10.
        let p = Poly::from_terms(1, [(vec![3], rat(1)), (vec![0], rat(1000))]);
        let (x, v) = find_negative(&p).unwrap();
        assert!(v.is_negative());
        assert_eq!(p.eval(&x), Some(v));
    }
}
