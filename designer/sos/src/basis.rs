//! The monomial vector `m(x)` of a Gram form `p = mᵀ G m`, and its classes.
//!
//! **Which monomials.** If `p = Σ_k q_k²`, every monomial `x^α` of every `q_k`
//! satisfies `2α ∈ New(p)`, the convex hull of the exponents of `p` (Reznick,
//! "Extremal PSD forms with few terms", 1978): the highest and lowest powers
//! of the squares cannot cancel. So `m` may be restricted to the integer
//! points of `½·New(p)`. This module uses a cheap *superset* of that set: the
//! support of `p` lies in the box `min_k ≤ β_k ≤ max_k` (per variable) and in
//! the slabs `lo_g ≤ Σ_{k∈g} β_k ≤ hi_g` (for the group of all variables, and
//! for any extra group the caller names, such as the `y` of a quadratic form
//! `yᵀR(x)y`), and each of these is convex, so `New(p)` lies in their
//! intersection and `½·New(p)` in the halved box and slabs (rounded inwards:
//! `⌈min/2⌉ ≤ α_k ≤ ⌊max/2⌋`). A larger basis never loses a certificate; it
//! only makes the Gram matrix bigger.
//!
//! The candidates are then filtered by a few more supporting hyperplanes of
//! `New(p)` (small integer directions `c`: keep `α` only if
//! `2·c·α ≤ max_{β∈supp p} c·β`), still a superset of `½·New(p)`. This
//! matters beyond size: a monomial outside `½·New(p)` has a zero row in
//! *every* PSD Gram matrix, so keeping it would leave no strictly feasible
//! (interior) Gram matrix, and rounding needs one.
//!
//! **Pruning.** Then, repeatedly: drop `α` if `x^{2α}` is not a monomial of
//! `p` and no *other* pair `α_i + α_j = 2α` (`i ≠ j`) of remaining monomials
//! exists. This is sound: the coefficient of `x^{2α}` in `mᵀGm` is then
//! `G_αα` alone, it must equal 0, and a PSD matrix with a zero diagonal entry
//! has that whole row and column zero, so `x^α` appears in no square.
//!
//! **Classes.** Each Gram entry `(i, j)` contributes to exactly one monomial,
//! `x^{α_i+α_j}`; the entries with the same sum form a *class*, and
//! `p = mᵀGm` says: for every class `γ`, `Σ_{(i,j)∈γ} G_ij = p_γ` (over all
//! ordered pairs, so an off-diagonal entry counts twice). Distinct classes
//! involve disjoint entries, which is why the projection onto this affine space
//! is a per-class correction (see [`crate::exact::project_affine`]).

use std::collections::{BTreeMap, BTreeSet};

use num_traits::{Signed, Zero};

use crate::poly::Poly;

/// Why no Gram basis could be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BasisError {
    /// The candidate set or the pruned basis exceeds the limit (the prover
    /// gives up rather than run for hours).
    TooLarge {
        /// How many monomials had been counted when the limit was hit.
        count: usize,
        /// The limit.
        limit: usize,
    },
}

/// The limits of [`gram_basis`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BasisLimits {
    /// At most this many candidate monomials before pruning.
    pub max_candidates: usize,
    /// At most this many monomials after pruning (the Gram matrix side).
    pub max_basis: usize,
}

impl Default for BasisLimits {
    fn default() -> Self {
        BasisLimits { max_candidates: 20_000, max_basis: 60 }
    }
}

/// `a + b` componentwise, or `None` on overflow or a length mismatch.
pub fn add_exps(a: &[u32], b: &[u32]) -> Option<Vec<u32>> {
    if a.len() != b.len() {
        return None;
    }
    a.iter().zip(b).map(|(x, y)| x.checked_add(*y)).collect()
}

/// `2·a`, or `None` on overflow.
fn double(a: &[u32]) -> Option<Vec<u32>> {
    add_exps(a, a)
}

/// The Gram basis of `p`: the halved box-and-slab superset of `½·New(p)`,
/// pruned as the module documentation describes, in lexicographic order.
///
/// `groups` are extra variable groups whose degree range is halved too (indices
/// out of range are ignored); the group of all variables and every single
/// variable are always used. The zero polynomial has the empty basis.
pub fn gram_basis(p: &Poly, groups: &[Vec<usize>], limits: BasisLimits) -> Result<Vec<Vec<u32>>, BasisError> {
    let n = p.nvars();
    if p.is_zero() {
        return Ok(Vec::new());
    }
    // Halved per-variable bounds.
    let mut lo = vec![u32::MAX; n];
    let mut hi = vec![0u32; n];
    for e in p.terms().keys() {
        for k in 0..n {
            lo[k] = lo[k].min(e[k]);
            hi[k] = hi[k].max(e[k]);
        }
    }
    let lo: Vec<u32> = lo.iter().map(|&m| m.div_ceil(2)).collect();
    let hi: Vec<u32> = hi.iter().map(|&m| m / 2).collect();
    // Halved group-degree bounds (the first group is "all variables").
    let mut all_groups: Vec<Vec<usize>> = vec![(0..n).collect()];
    for g in groups {
        let g: Vec<usize> = g.iter().copied().filter(|&k| k < n).collect();
        if !g.is_empty() {
            all_groups.push(g);
        }
    }
    let bounds: Vec<(u64, u64)> = all_groups
        .iter()
        .map(|g| {
            let degs = p.terms().keys().map(|e| g.iter().map(|&k| u64::from(e[k])).sum::<u64>());
            let (mn, mx) = degs.fold((u64::MAX, 0), |(a, b), d| (a.min(d), b.max(d)));
            (mn.div_ceil(2), mx / 2)
        })
        .collect();
    let max_total = bounds[0].1;

    // Enumerate the box, cutting branches whose total degree is already too high.
    let mut candidates = Vec::new();
    let mut visited = 0usize;
    let mut cur = vec![0u32; n];
    let budget = limits.max_candidates.saturating_mul(20).max(1000);
    let ok = enumerate(0, 0, &lo, &hi, max_total, &mut cur, &mut |a: &[u32]| {
        visited += 1;
        if visited > budget {
            return false;
        }
        let inside = all_groups.iter().zip(&bounds).all(|(g, &(l, h))| {
            let d: u64 = g.iter().map(|&k| u64::from(a[k])).sum();
            l <= d && d <= h
        });
        if inside {
            candidates.push(a.to_vec());
        }
        candidates.len() <= limits.max_candidates
    });
    if !ok {
        return Err(BasisError::TooLarge { count: candidates.len().max(visited), limit: limits.max_candidates });
    }

    let candidates = facet_filter(p, candidates);
    let basis = prune(p, candidates);
    if basis.len() > limits.max_basis {
        return Err(BasisError::TooLarge { count: basis.len(), limit: limits.max_basis });
    }
    Ok(basis)
}

/// Depth-first walk of the box `lo ≤ α ≤ hi` with `|α| ≤ max_total`; `visit`
/// returns `false` to stop (then so does this).
fn enumerate(
    k: usize,
    deg: u64,
    lo: &[u32],
    hi: &[u32],
    max_total: u64,
    cur: &mut Vec<u32>,
    visit: &mut dyn FnMut(&[u32]) -> bool,
) -> bool {
    if k == lo.len() {
        return visit(cur);
    }
    let mut a = lo[k];
    while a <= hi[k] && deg + u64::from(a) <= max_total {
        cur[k] = a;
        if !enumerate(k + 1, deg + u64::from(a), lo, hi, max_total, cur, visit) {
            return false;
        }
        if a == u32::MAX {
            break;
        }
        a += 1;
    }
    cur[k] = 0;
    true
}

/// Keeps the `α` with `2·(c·α) ≤ max_{β ∈ supp p} c·β` for a fixed set of
/// integer directions `c`: a necessary condition for `α ∈ ½·New(p)`, so
/// dropping the others is sound. The directions are every `c ∈ {−2, …, 2}ⁿ`
/// for `n ≤ 3`, every `c ∈ {−1, 0, 1}ⁿ` for `n ≤ 5`, and `±e_i`,
/// `±e_i ± e_j`, `±(1, …, 1)` beyond.
fn facet_filter(p: &Poly, candidates: Vec<Vec<u32>>) -> Vec<Vec<u32>> {
    let n = p.nvars();
    let mut dirs: Vec<Vec<i64>> = Vec::new();
    if n <= 5 {
        let r: i64 = if n <= 3 { 2 } else { 1 };
        let mut c = vec![-r; n];
        loop {
            if c.iter().any(|&x| x != 0) {
                dirs.push(c.clone());
            }
            let mut k = 0;
            while k < n {
                c[k] += 1;
                if c[k] <= r {
                    break;
                }
                c[k] = -r;
                k += 1;
            }
            if k == n {
                break;
            }
        }
    } else {
        for i in 0..n {
            for s in [-1i64, 1] {
                let mut c = vec![0; n];
                c[i] = s;
                dirs.push(c.clone());
                for j in i + 1..n {
                    for t in [-1i64, 1] {
                        let mut d = c.clone();
                        d[j] = t;
                        dirs.push(d);
                    }
                }
            }
        }
        dirs.push(vec![1; n]);
        dirs.push(vec![-1; n]);
    }
    let dot = |c: &[i64], e: &[u32]| -> i64 { c.iter().zip(e).map(|(a, &b)| a * i64::from(b)).sum() };
    let maxima: Vec<i64> = dirs.iter().map(|c| p.terms().keys().map(|e| dot(c, e)).max().unwrap_or(i64::MIN)).collect();
    candidates.into_iter().filter(|a| dirs.iter().zip(&maxima).all(|(c, &m)| 2 * dot(c, a) <= m)).collect()
}

/// Diagonal-consistency pruning (module documentation), to a fixed point.
fn prune(p: &Poly, candidates: Vec<Vec<u32>>) -> Vec<Vec<u32>> {
    let mut set: BTreeSet<Vec<u32>> = candidates.into_iter().collect();
    loop {
        let mut drop = Vec::new();
        for a in &set {
            let Some(two_a) = double(a) else {
                drop.push(a.clone());
                continue;
            };
            if !p.coeff(&two_a).is_zero() {
                continue;
            }
            let other_pair = set.iter().any(|b| {
                b != a
                    && two_a.iter().zip(b).all(|(t, x)| t >= x)
                    && set.contains(&two_a.iter().zip(b).map(|(t, x)| t - x).collect::<Vec<u32>>())
            });
            if !other_pair {
                drop.push(a.clone());
            }
        }
        if drop.is_empty() {
            return set.into_iter().collect();
        }
        for a in drop {
            set.remove(&a);
        }
    }
}

/// One class: a monomial exponent `γ` and the Gram entries `(i, j)`, `i ≤ j`,
/// with `α_i + α_j = γ`.
pub type Class = (Vec<u32>, Vec<(usize, usize)>);

/// A basis with its classes: the shape of the Gram problem for one polynomial.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GramStructure {
    /// The number of variables.
    pub nvars: usize,
    /// The monomial vector `m`, as exponent vectors.
    pub basis: Vec<Vec<u32>>,
    /// For each monomial `x^γ` that `mᵀGm` can produce: `γ` and the entries
    /// `(i, j)`, `i ≤ j`, with `α_i + α_j = γ`.
    pub classes: Vec<Class>,
}

impl GramStructure {
    /// The classes of `basis` (`None` if an exponent sum overflows or a basis
    /// vector does not have `nvars` entries).
    pub fn new(nvars: usize, basis: Vec<Vec<u32>>) -> Option<GramStructure> {
        let mut map: BTreeMap<Vec<u32>, Vec<(usize, usize)>> = BTreeMap::new();
        for (i, a) in basis.iter().enumerate() {
            if a.len() != nvars {
                return None;
            }
            for (j, b) in basis.iter().enumerate().skip(i) {
                map.entry(add_exps(a, b)?).or_default().push((i, j));
            }
        }
        Some(GramStructure { nvars, basis, classes: map.into_iter().collect() })
    }

    /// Whether the affine space `{G : p = mᵀGm}` has at most one point (every
    /// class is a single entry), so no numeric search is needed.
    pub fn is_rigid(&self) -> bool {
        self.classes.iter().all(|(_, c)| c.len() == 1)
    }

    /// A reason why no PSD Gram matrix over this basis can represent `p`, if
    /// one is visible from the structure alone: a monomial of `p` that no
    /// pair produces, or a monomial `x^{2α}` with a negative coefficient that
    /// only the diagonal entry `G_αα ≥ 0` produces. Since the basis contains
    /// `½·New(p)`, either means `p` is not a sum of squares at all.
    pub fn obstruction(&self, p: &Poly) -> Option<String> {
        let names: Vec<&str> = Vec::new();
        let classes: BTreeMap<&Vec<u32>, &Vec<(usize, usize)>> = self.classes.iter().map(|(g, c)| (g, c)).collect();
        for (e, c) in p.terms() {
            match classes.get(e) {
                None => {
                    return Some(format!(
                        "the term {} of p is not a product of two monomials of the half Newton polytope, so p is not a sum of squares",
                        Poly::monomial(e.clone(), c.clone()).display(&names)
                    ));
                }
                Some(entries) if entries.len() == 1 && entries[0].0 == entries[0].1 && c.is_negative() => {
                    let a = &self.basis[entries[0].0];
                    return Some(format!(
                        "the coefficient {c} of {} is negative, but only the square of {} produces that monomial, so p is not a sum of squares",
                        Poly::monomial(e.clone(), num_traits::One::one()).display(&names),
                        Poly::monomial(a.clone(), num_traits::One::one()).display(&names),
                    ));
                }
                Some(_) => {}
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::rat;

    fn p(terms: &[(&[u32], i64)]) -> Poly {
        Poly::from_terms(terms[0].0.len(), terms.iter().map(|(e, c)| (e.to_vec(), rat(*c))))
    }

    #[test]
    fn motzkin_basis_is_pruned_to_four() {
        let m = p(&[(&[4, 2], 1), (&[2, 4], 1), (&[2, 2], -3), (&[0, 0], 1)]);
        let b = gram_basis(&m, &[], BasisLimits::default()).unwrap();
        assert_eq!(b, vec![vec![0, 0], vec![1, 1], vec![1, 2], vec![2, 1]]);
        let s = GramStructure::new(2, b).unwrap();
        assert!(s.obstruction(&m).unwrap().contains("negative"));
    }

    #[test]
    fn pruning_drops_unmatched_squares() {
        // (z1² − z2)² + z3²: the basis is {z3, z2, z1²}.
        let q = p(&[(&[4, 0, 0], 1), (&[2, 1, 0], -2), (&[0, 2, 0], 1), (&[0, 0, 2], 1)]);
        let b = gram_basis(&q, &[], BasisLimits::default()).unwrap();
        assert_eq!(b, vec![vec![0, 0, 1], vec![0, 1, 0], vec![2, 0, 0]]);
        let s = GramStructure::new(3, b).unwrap();
        assert!(s.is_rigid());
        assert_eq!(s.obstruction(&q), None);
    }

    #[test]
    fn uncovered_term_is_an_obstruction() {
        // x·y alone: the box halves to {1}, which cannot produce x·y.
        let q = p(&[(&[1, 1], 1)]);
        let b = gram_basis(&q, &[], BasisLimits::default()).unwrap();
        let s = GramStructure::new(2, b).unwrap();
        assert!(s.obstruction(&q).is_some());
    }

    #[test]
    fn facets_cut_the_box() {
        // 1 + x²y⁴ + x⁴y²: the box-and-slab set has 8 points, ½·New(p) has 4;
        // the directions (1, −2) and (−2, 1) cut the other four.
        let q = p(&[(&[0, 0], 1), (&[2, 4], 1), (&[4, 2], 1)]);
        let cands =
            vec![vec![0, 0], vec![1, 0], vec![0, 1], vec![2, 0], vec![0, 2], vec![1, 1], vec![1, 2], vec![2, 1]];
        assert_eq!(facet_filter(&q, cands), vec![vec![0, 0], vec![1, 1], vec![1, 2], vec![2, 1]]);
    }

    #[test]
    fn limits_are_enforced() {
        let q = p(&[(&[20, 20, 20, 20], 1), (&[0, 0, 0, 0], 1)]);
        let tight = BasisLimits { max_candidates: 50, max_basis: 10 };
        assert!(matches!(gram_basis(&q, &[], tight), Err(BasisError::TooLarge { .. })));
    }
}
