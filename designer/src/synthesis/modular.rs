//! The reduced row echelon form of `M` over ℚ by elimination modulo primes:
//! each prime's RREF is cheap (machine words), the entries are combined by
//! the Chinese remainder theorem and read back as fractions (rational
//! reconstruction), and the result is **verified exactly** before it is
//! used, so a wrong reconstruction can only cost time, never a wrong answer.
//!
//! The check: let `R` be the reconstructed RREF of rank `r` (the rank modulo
//! the primes) and `N` the kernel basis it defines (one vector per free
//! column). If `M·N = 0` exactly, then `span N ⊆ ker M`, and since
//! `rank_ℚ M ≥ rank_p M = r`, `dim ker M ≤ cols − r = dim span N`: the two are
//! equal. `R`'s rows annihilate `N`, so they span `(ker M)^⊥`, the row space
//! of `M`; being in reduced echelon form, `R` is *the* RREF of `M` (it is
//! unique). When the primes do not settle, [`reduce`] returns `None` and the
//! caller eliminates over ℚ.

use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// A sparse row over ℚ: column → nonzero coefficient (`linear::SparseRow`,
/// which builds on this module).
pub type SparseRow = std::collections::BTreeMap<usize, BigRational>;

/// A sparse row modulo a prime: `(column, value)`, columns increasing.
type Row = Vec<(usize, u64)>;

/// At most this many primes before giving up (`62·MAX_PRIMES` bits of modulus).
const MAX_PRIMES: usize = 64;

/// The RREF of `rows` over `cols` columns, as `(pivot column, row)` sorted
/// by pivot, verified exactly; `None` if the primes did not settle.
pub fn reduce(cols: usize, rows: &[SparseRow]) -> Option<Vec<(usize, SparseRow)>> {
    let integer: Vec<Vec<(usize, BigInt)>> = rows.iter().filter(|r| !r.is_empty()).map(integer_row).collect();
    let mut primes = Primes::below(1 << 62);
    // The structure (pivots, and the support of each row) of the best prime
    // so far, the CRT residues of its entries and their modulus.
    let mut pivots: Vec<usize> = Vec::new();
    let mut residues: Vec<Vec<(usize, BigInt)>> = Vec::new();
    let mut modulus = BigInt::one();
    let mut last: Option<Vec<(usize, SparseRow)>> = None;
    for _ in 0..MAX_PRIMES {
        let p = primes.next()?;
        let reduced = rref_mod(cols, &integer, p);
        let these: Vec<usize> = reduced.iter().map(|(c, _)| *c).collect();
        let supports_agree = these == pivots
            && reduced.iter().zip(&residues).all(|((_, a), b)| a.iter().map(|e| e.0).eq(b.iter().map(|e| e.0)));
        if !supports_agree {
            // A new structure wins when its rank is larger, or equal with
            // earlier pivots (an unlucky prime loses rank or moves a pivot
            // right), or the same pivots with more entries (an entry that
            // vanished modulo an unlucky prime); then start again from it.
            let support = |r: &[(usize, Row)]| r.iter().map(|(_, r)| r.len()).sum::<usize>();
            let held = residues.iter().map(Vec::len).sum::<usize>();
            let better = these.len() > pivots.len()
                || (these.len() == pivots.len() && these < pivots)
                || (these == pivots && support(&reduced) > held);
            if !residues.is_empty() && !better {
                continue;
            }
            pivots = these;
            residues = reduced.iter().map(|(_, r)| r.iter().map(|&(c, v)| (c, BigInt::from(v))).collect()).collect();
            modulus = BigInt::from(p);
            last = None;
        } else {
            let m_inverse = inverse(residue(&modulus, p), p);
            for ((_, r), acc) in reduced.iter().zip(residues.iter_mut()) {
                for (&(_, v), (_, a)) in r.iter().zip(acc.iter_mut()) {
                    *a = crt(a, &modulus, m_inverse, v, p);
                }
            }
            modulus *= p;
        }
        // Verified as soon as the fractions read back, and again only when
        // another prime changes them: the check is exact, so one prime
        // suffices when the entries are small (one elimination, not three).
        let Some(candidate) = reconstruct(&pivots, &residues, &modulus) else { continue };
        if last.as_ref() != Some(&candidate) && verified(rows, &candidate) {
            return Some(candidate);
        }
        last = Some(candidate);
    }
    None
}

/// `r` with its denominators cleared (a row's multiple has the same RREF).
fn integer_row(r: &SparseRow) -> Vec<(usize, BigInt)> {
    let lcm = r.values().fold(BigInt::one(), |l, v| l.lcm(v.denom()));
    r.iter().map(|(c, v)| (*c, v.numer() * (&lcm / v.denom()))).collect()
}

/// `v mod p` in `0..p`.
fn residue(v: &BigInt, p: u64) -> u64 {
    let r = v.mod_floor(&BigInt::from(p));
    let (_, digits) = r.to_u64_digits();
    digits.first().copied().unwrap_or(0)
}

fn mul(a: u64, b: u64, p: u64) -> u64 {
    ((a as u128 * b as u128) % p as u128) as u64
}

/// `a⁻¹ mod p` (Fermat: `a^(p−2)`).
fn inverse(a: u64, p: u64) -> u64 {
    pow(a, p - 2, p)
}

/// Gauss–Jordan modulo `p` (pivot of each column from the shortest row that
/// has it) of the integer rows.
fn rref_mod(cols: usize, rows: &[Vec<(usize, BigInt)>], p: u64) -> Vec<(usize, Row)> {
    let mut pending: Vec<Row> = rows
        .iter()
        .map(|r| r.iter().map(|(c, v)| (*c, residue(v, p))).filter(|e| e.1 != 0).collect::<Row>())
        .filter(|r| !r.is_empty())
        .collect();
    let mut done: Vec<(usize, Row)> = Vec::new();
    // Every column left of `col` is eliminated from the pending rows, so a
    // row has an entry in `col` exactly when its first entry is there.
    for col in 0..cols {
        let Some(at) =
            pending.iter().enumerate().filter(|(_, r)| r[0].0 == col).min_by_key(|(_, r)| r.len()).map(|(i, _)| i)
        else {
            continue;
        };
        let mut pivot = pending.swap_remove(at);
        let scale = inverse(pivot[0].1, p);
        for e in pivot.iter_mut() {
            e.1 = mul(e.1, scale, p);
        }
        for row in pending.iter_mut().chain(done.iter_mut().map(|(_, r)| r)) {
            if let Ok(k) = row.binary_search_by_key(&col, |e| e.0) {
                let f = row[k].1;
                *row = axpy(row, &pivot, p - f, p);
            }
        }
        pending.retain(|r| !r.is_empty());
        done.push((col, pivot));
    }
    done.sort_by_key(|(c, _)| *c);
    done
}

/// `row + f·pivot` modulo `p`, zeros dropped.
fn axpy(row: &Row, pivot: &Row, f: u64, p: u64) -> Row {
    let mut out = Vec::with_capacity(row.len() + pivot.len());
    let (mut i, mut j) = (0, 0);
    while i < row.len() || j < pivot.len() {
        let (c, v) = match (row.get(i), pivot.get(j)) {
            (Some(a), Some(b)) if a.0 == b.0 => {
                i += 1;
                j += 1;
                (a.0, (a.1 + mul(f, b.1, p)) % p)
            }
            (Some(a), Some(b)) if a.0 < b.0 => {
                i += 1;
                *a
            }
            (Some(a), None) => {
                i += 1;
                *a
            }
            (_, Some(b)) => {
                j += 1;
                (b.0, mul(f, b.1, p))
            }
            (None, None) => unreachable!(),
        };
        if v != 0 {
            out.push((c, v));
        }
    }
    out
}

/// The `x` mod `m·p` with `x ≡ a (mod m)`, `x ≡ b (mod p)`, given
/// `m_inverse = m⁻¹ mod p` (the same for every entry of a prime).
fn crt(a: &BigInt, m: &BigInt, m_inverse: u64, b: u64, p: u64) -> BigInt {
    // x = a + m·((b − a)·m⁻¹ mod p)
    let t = mul((b + p - residue(a, p)) % p, m_inverse, p);
    a + m * BigInt::from(t)
}

/// Every entry as a fraction `n/d` with `|n|, d ≤ √(m/2)`; `None` if one has none.
fn reconstruct(pivots: &[usize], residues: &[Vec<(usize, BigInt)>], m: &BigInt) -> Option<Vec<(usize, SparseRow)>> {
    let bound = (m / 2u32).sqrt();
    pivots
        .iter()
        .zip(residues)
        .map(|(&c, r)| {
            let row = r.iter().map(|(k, a)| rational(a, m, &bound).map(|q| (*k, q))).collect::<Option<SparseRow>>()?;
            Some((c, row))
        })
        .collect()
}

/// The fraction `n/d ≡ a (mod m)` with `|n| ≤ bound`, `0 < d ≤ bound`.
fn rational(a: &BigInt, m: &BigInt, bound: &BigInt) -> Option<BigRational> {
    let (mut r0, mut r1) = (m.clone(), a.mod_floor(m));
    let (mut t0, mut t1) = (BigInt::zero(), BigInt::one());
    while &r1 > bound {
        let q = &r0 / &r1;
        let r2 = &r0 - &q * &r1;
        let t2 = &t0 - &q * &t1;
        (r0, r1, t0, t1) = (r1, r2, t1, t2);
    }
    if t1.is_zero() || &t1.abs() > bound || !r1.gcd(&t1).is_one() {
        return None;
    }
    let (n, d) = if t1.sign() == Sign::Minus { (-r1, -t1) } else { (r1, t1) };
    Some(BigRational::new(n, d))
}

/// `M·N = 0` exactly for the kernel `N` of `candidate` (the module's
/// check), computed as: `candidate` is reduced (a 1 at each pivot, 0 at the
/// other pivots) and every row `r` of `M` is `Σ_p r_p·R_p`, the combination
/// of the rows `R_p` its pivot entries select. The two are equivalent: each
/// `R_p` annihilates `N`, so such an `r` does; and an `r` with `r·N = 0` lies
/// in `(span N)^⊥`, the span of the `R_p`, where the pivot entries fix the
/// coefficients. This costs the products of `M`'s pivot entries with their
/// rows, not `rows × kernel vectors` (order 8 at degree 5: 20.8 s before).
fn verified(rows: &[SparseRow], candidate: &[(usize, SparseRow)]) -> bool {
    // A 1 at each pivot, the row's leftmost entry (echelon form).
    if candidate.iter().any(|(c, r)| !r.get(c).is_some_and(One::is_one) || r.keys().next() != Some(c)) {
        return false;
    }
    let by_pivot: std::collections::BTreeMap<usize, &SparseRow> = candidate.iter().map(|(c, r)| (*c, r)).collect();
    if candidate.iter().any(|(c, r)| r.keys().any(|k| k != c && by_pivot.contains_key(k))) {
        return false;
    }
    rows.iter().all(|r| {
        let mut combination = SparseRow::new();
        for (k, a) in r {
            if let Some(row) = by_pivot.get(k) {
                for (c, v) in row.iter() {
                    *combination.entry(*c).or_insert_with(BigRational::zero) += a * v;
                }
            }
        }
        combination.retain(|_, v| !v.is_zero());
        combination == *r
    })
}

/// For each free column `f` of the RREF `rows`: `c_f = 1`, the other free
/// columns 0, each pivot column `−row[f]`.
pub fn kernel(cols: usize, rows: &[(usize, SparseRow)]) -> Vec<SparseRow> {
    let pivots: std::collections::BTreeSet<usize> = rows.iter().map(|(c, _)| *c).collect();
    (0..cols)
        .filter(|c| !pivots.contains(c))
        .map(|f| {
            let mut v = SparseRow::new();
            v.insert(f, BigRational::one());
            for (p, row) in rows {
                if let Some(a) = row.get(&f) {
                    v.insert(*p, -a.clone());
                }
            }
            v
        })
        .collect()
}

/// Primes below a bound, downwards (Miller–Rabin with the bases that are
/// deterministic below 2⁶⁴).
struct Primes {
    next: u64,
}

impl Primes {
    fn below(n: u64) -> Primes {
        Primes { next: n - 1 }
    }

    fn next(&mut self) -> Option<u64> {
        while self.next > 3 {
            let n = self.next;
            self.next -= 1;
            if is_prime(n) {
                return Some(n);
            }
        }
        None
    }
}

fn pow(mut b: u64, mut e: u64, m: u64) -> u64 {
    let mut out = 1u64;
    b %= m;
    while e > 0 {
        if e & 1 == 1 {
            out = mul(out, b, m);
        }
        b = mul(b, b, m);
        e >>= 1;
    }
    out
}

fn is_prime(n: u64) -> bool {
    if n < 2 || n.is_multiple_of(2) {
        return n == 2;
    }
    let (mut d, mut s) = (n - 1, 0);
    while d % 2 == 0 {
        d /= 2;
        s += 1;
    }
    [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37].iter().all(|&a| {
        if a % n == 0 {
            return true;
        }
        let mut x = pow(a, d, n);
        if x == 1 || x == n - 1 {
            return true;
        }
        for _ in 1..s {
            x = mul(x, x, n);
            if x == n - 1 {
                return true;
            }
        }
        false
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn the_primes_are_prime() {
        let mut p = Primes::below(100);
        let got: Vec<u64> = std::iter::from_fn(|| p.next()).collect();
        assert_eq!(got, vec![97, 89, 83, 79, 73, 71, 67, 61, 59, 53, 47, 43, 41, 37, 31, 29, 23, 19, 17, 13, 11, 7, 5]);
        assert!(is_prime((1 << 61) - 1) && !is_prime((1 << 62) - 1));
    }

    #[test]
    fn a_fraction_is_read_back_from_its_residue() {
        let m = BigInt::from(1_000_000_007u64) * BigInt::from(998_244_353u64);
        let bound = (&m / 2u32).sqrt();
        for (n, d) in [(3, 7), (-5, 12), (0, 1), (123_456, 7_891)] {
            let a = (BigInt::from(n) * BigInt::from(d).modinv(&m).unwrap()).mod_floor(&m);
            assert_eq!(rational(&a, &m, &bound), Some(q(n, d)));
        }
    }

    #[test]
    fn a_wrong_candidate_fails_the_check() {
        let rows = vec![
            [(0, q(1, 1)), (1, q(2, 1))].into_iter().collect::<SparseRow>(),
            [(1, q(1, 1)), (2, q(1, 3))].into_iter().collect(),
        ];
        let mut right = reduce(3, &rows).expect("settles");
        assert!(verified(&rows, &right));
        *right[0].1.get_mut(&2).expect("an entry") += q(1, 1_000_000);
        assert!(!verified(&rows, &right));
    }
}
