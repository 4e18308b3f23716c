//! Dense matrices of polynomials, with the few operations the design needs.
//!
//! Zero entries are skipped in products, so the sparse matrices of the chained
//! form (`J_ℓ` has `O(n)` nonzeros out of `(n-1)²`) cost `O(n)` per product.

use super::{Poly, Ring, add, mul, neg, sub};

/// An `rows × cols` matrix of polynomials, stored row by row.
#[derive(Clone, Debug, PartialEq)]
pub struct PolyMatrix {
    rows: usize,
    cols: usize,
    entries: Vec<Poly>,
}

impl PolyMatrix {
    /// The `rows × cols` zero matrix.
    pub fn zeros(ring: &Ring, rows: usize, cols: usize) -> PolyMatrix {
        PolyMatrix { rows, cols, entries: vec![ring.zero(); rows * cols] }
    }

    /// A column vector from its entries.
    pub fn column(entries: Vec<Poly>) -> PolyMatrix {
        PolyMatrix { rows: entries.len(), cols: 1, entries }
    }

    /// Builds a matrix from its rows; every row must have `cols` entries.
    pub fn from_rows(rows: Vec<Vec<Poly>>, cols: usize) -> PolyMatrix {
        let nrows = rows.len();
        let mut entries = Vec::with_capacity(nrows * cols);
        for row in rows {
            assert_eq!(row.len(), cols, "ragged matrix");
            entries.extend(row);
        }
        PolyMatrix { rows: nrows, cols, entries }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Entry `(i, j)`.
    pub fn get(&self, i: usize, j: usize) -> &Poly {
        &self.entries[i * self.cols + j]
    }

    /// Sets entry `(i, j)`.
    pub fn set(&mut self, i: usize, j: usize, value: Poly) {
        self.entries[i * self.cols + j] = value;
    }

    /// The entries of a column vector (or of the matrix, row by row).
    pub fn entries(&self) -> &[Poly] {
        &self.entries
    }

    /// `Mᵀ`.
    pub fn transpose(&self) -> PolyMatrix {
        let mut entries = Vec::with_capacity(self.entries.len());
        for j in 0..self.cols {
            for i in 0..self.rows {
                entries.push(self.get(i, j).clone());
            }
        }
        PolyMatrix { rows: self.cols, cols: self.rows, entries }
    }

    /// `M · N`, skipping zero entries of `M`.
    pub fn mul(&self, other: &PolyMatrix) -> PolyMatrix {
        assert_eq!(self.cols, other.rows, "dimension mismatch in product");
        let zero = self.zero_entry();
        let mut entries = vec![zero; self.rows * other.cols];
        for i in 0..self.rows {
            for k in 0..self.cols {
                let a = self.get(i, k);
                if a.is_zero() {
                    continue;
                }
                for j in 0..other.cols {
                    let b = other.get(k, j);
                    if b.is_zero() {
                        continue;
                    }
                    let slot = &mut entries[i * other.cols + j];
                    *slot = add(slot, &mul(a, b));
                }
            }
        }
        PolyMatrix { rows: self.rows, cols: other.cols, entries }
    }

    /// `M · v` for a vector given by its entries.
    pub fn mul_vec(&self, v: &[Poly]) -> Vec<Poly> {
        self.mul(&PolyMatrix::column(v.to_vec())).entries
    }

    /// `M + N`.
    pub fn add(&self, other: &PolyMatrix) -> PolyMatrix {
        self.zip(other, add)
    }

    /// `M - N`.
    pub fn sub(&self, other: &PolyMatrix) -> PolyMatrix {
        self.zip(other, sub)
    }

    /// `-M`.
    pub fn neg(&self) -> PolyMatrix {
        self.map(neg)
    }

    /// Applies `f` to every entry.
    pub fn map(&self, f: impl Fn(&Poly) -> Poly) -> PolyMatrix {
        PolyMatrix { rows: self.rows, cols: self.cols, entries: self.entries.iter().map(f).collect() }
    }

    fn zip(&self, other: &PolyMatrix, f: impl Fn(&Poly, &Poly) -> Poly) -> PolyMatrix {
        assert_eq!((self.rows, self.cols), (other.rows, other.cols), "dimension mismatch");
        let entries = self.entries.iter().zip(&other.entries).map(|(a, b)| f(a, b)).collect();
        PolyMatrix { rows: self.rows, cols: self.cols, entries }
    }

    fn zero_entry(&self) -> Poly {
        self.entries.first().map(|p| p.zero()).expect("empty matrix")
    }

    /// Whether every entry is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.entries.iter().all(Poly::is_zero)
    }

    /// The nonzero entries as `(i, j, entry)`.
    pub fn nonzero_entries(&self) -> impl Iterator<Item = (usize, usize, &Poly)> {
        self.entries.iter().enumerate().filter(|(_, p)| !p.is_zero()).map(|(k, p)| (k / self.cols, k % self.cols, p))
    }

    /// Whether every entry is a constant.
    pub fn is_constant(&self) -> bool {
        self.entries.iter().all(Poly::is_constant)
    }

    /// The submatrix of the given rows and columns.
    pub fn submatrix(&self, rows: &[usize], cols: &[usize]) -> PolyMatrix {
        let entries = rows.iter().flat_map(|&i| cols.iter().map(move |&j| self.get(i, j).clone())).collect();
        PolyMatrix { rows: rows.len(), cols: cols.len(), entries }
    }

    /// The rows with the given indices.
    pub fn select_rows(&self, rows: &[usize]) -> PolyMatrix {
        let cols: Vec<usize> = (0..self.cols).collect();
        self.submatrix(rows, &cols)
    }

    /// Determinant by fraction-free (Bareiss) elimination: `k³` polynomial
    /// products and exact divisions instead of the `k!` terms of cofactor
    /// expansion, so `SᵀS` and the minors of a plant with many inputs stay
    /// cheap. Each division is exact (Sylvester's identity), so the result is
    /// the determinant itself, the same polynomial whatever the method.
    pub fn determinant(&self) -> Poly {
        assert_eq!(self.rows, self.cols, "determinant of a non-square matrix");
        let k = self.rows;
        assert!(k > 0, "determinant of an empty matrix");
        let mut a: Vec<Vec<Poly>> = (0..k).map(|i| (0..k).map(|j| self.get(i, j).clone()).collect()).collect();
        let mut negate = false;
        let mut previous = self.zero_entry().one();
        for c in 0..k - 1 {
            let Some(p) = (c..k).find(|&r| !a[r][c].is_zero()) else { return self.zero_entry() };
            if p != c {
                a.swap(p, c);
                negate = !negate;
            }
            for i in c + 1..k {
                for j in c + 1..k {
                    let cross = sub(&mul(&a[c][c], &a[i][j]), &mul(&a[i][c], &a[c][j]));
                    a[i][j] = if previous.is_one() {
                        cross
                    } else {
                        cross.try_div(&previous).expect("Bareiss divisions are exact")
                    };
                }
            }
            previous = a[c][c].clone();
        }
        let det = a[k - 1][k - 1].clone();
        if negate { neg(&det) } else { det }
    }

    /// The matrix with row `i` and column `j` removed.
    pub fn minor(&self, i: usize, j: usize) -> PolyMatrix {
        let rows: Vec<usize> = (0..self.rows).filter(|&r| r != i).collect();
        let cols: Vec<usize> = (0..self.cols).filter(|&c| c != j).collect();
        self.submatrix(&rows, &cols)
    }

    /// The adjugate `adj(M)`, with `M · adj(M) = det(M) · I`.
    pub fn adjugate(&self) -> PolyMatrix {
        assert_eq!(self.rows, self.cols, "adjugate of a non-square matrix");
        let k = self.rows;
        let mut adj = PolyMatrix { rows: k, cols: k, entries: vec![self.zero_entry(); k * k] };
        if k == 1 {
            adj.set(0, 0, self.zero_entry().one());
            return adj;
        }
        for i in 0..k {
            for j in 0..k {
                let cofactor = self.minor(i, j).determinant();
                adj.set(j, i, if (i + j) % 2 == 0 { cofactor } else { neg(&cofactor) });
            }
        }
        adj
    }

    /// Whether all off-diagonal entries are zero.
    pub fn is_diagonal(&self) -> bool {
        self.nonzero_entries().all(|(i, j, _)| i == j)
    }
}

/// The gradient `∇f = (∂f/∂x_v)` with respect to the ring variables `vars`.
pub fn gradient(f: &Poly, vars: &[usize]) -> Vec<Poly> {
    vars.iter().map(|&v| f.derivative(v)).collect()
}

/// The Lie derivative `L_f g = ∇gᵀ·f` of `g` along the vector field `f`
/// over the first `f.len()` ring variables (the state): `ġ` along `ẋ = f(x)`.
pub fn lie_derivative(g: &Poly, f: &[Poly]) -> Poly {
    let state: Vec<usize> = (0..f.len()).collect();
    dot(&gradient(g, &state), f)
}

/// The Hessian `∇²f` with respect to the ring variables `vars`.
pub fn hessian(f: &Poly, vars: &[usize]) -> PolyMatrix {
    let grad = gradient(f, vars);
    let rows = grad.iter().map(|g| gradient(g, vars)).collect();
    PolyMatrix::from_rows(rows, vars.len())
}

/// `aᵀ b` for two vectors.
pub fn dot(a: &[Poly], b: &[Poly]) -> Poly {
    assert_eq!(a.len(), b.len(), "dimension mismatch in dot product");
    let zero = a.first().map(|p| p.zero()).expect("empty vector");
    a.iter().zip(b).fold(zero, |acc, (x, y)| add(&acc, &mul(x, y)))
}

/// The `k`-element subsets of `0..n` in lexicographic order.
pub fn combinations(n: usize, k: usize) -> impl Iterator<Item = Vec<usize>> {
    let mut next = if k <= n { Some((0..k).collect::<Vec<_>>()) } else { None };
    std::iter::from_fn(move || {
        let current = next.take()?;
        let mut c = current.clone();
        let mut i = k;
        while i > 0 {
            i -= 1;
            if c[i] < n - k + i {
                c[i] += 1;
                for j in i + 1..k {
                    c[j] = c[j - 1] + 1;
                }
                next = Some(c);
                break;
            }
        }
        Some(current)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn determinant_and_adjugate_of_a_2x2() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(3);
            let (x1, x2) = (ring.x(1), ring.x(2));
            let one = ring.rational(1, 1);
            let m = PolyMatrix::from_rows(vec![vec![x1.clone(), x2.clone()], vec![x2.clone(), one]], 2);
            let det = m.determinant();
            assert_eq!(det, sub(&x1, &mul(&x2, &x2)));
            let prod = m.mul(&m.adjugate());
            assert_eq!(prod.get(0, 0), &det);
            assert!(prod.get(0, 1).is_zero() && prod.get(1, 0).is_zero());
            assert_eq!(prod.get(1, 1), &det);
        });
    }

    /// Bareiss elimination against the Leibniz formula, on a 4×4 polynomial
    /// matrix whose leading entry is zero (so a row swap is needed).
    #[test]
    fn bareiss_determinant_is_the_leibniz_determinant() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(4);
            let x = |k| ring.x(k);
            let c = |n| ring.rational(n, 1);
            let rows = vec![
                vec![ring.zero(), x(1), c(2), mul(&x(2), &x(3))],
                vec![x(4), c(1), x(2), c(-3)],
                vec![mul(&x(1), &x(1)), x(3), c(5), x(4)],
                vec![c(1), sub(&x(2), &x(1)), x(1), c(7)],
            ];
            let m = PolyMatrix::from_rows(rows.clone(), 4);
            let mut leibniz = ring.zero();
            let perms: Vec<[usize; 4]> = (0..4)
                .flat_map(|a| (0..4).flat_map(move |b| (0..4).flat_map(move |c| (0..4).map(move |d| [a, b, c, d]))))
                .filter(|p| (0..4).all(|i| (0..i).all(|j| p[i] != p[j])))
                .collect();
            for p in perms {
                let inversions =
                    (0..4).flat_map(|i| (i + 1..4).map(move |j| (i, j))).filter(|&(i, j)| p[i] > p[j]).count();
                let term = (0..4).fold(ring.rational(1, 1), |acc, i| mul(&acc, &rows[i][p[i]]));
                leibniz = if inversions % 2 == 0 { add(&leibniz, &term) } else { sub(&leibniz, &term) };
            }
            assert_eq!(m.determinant(), leibniz);
        });
    }

    #[test]
    fn gradient_and_hessian_of_a_quadratic() {
        crate::symbolic_thread::run(|| {
            let ring = Ring::chained(3);
            let h = mul(&ring.x(1), &ring.x(2));
            let g = gradient(&h, &[0, 1]);
            assert_eq!(g, vec![ring.x(2), ring.x(1)]);
            let hess = hessian(&h, &[0, 1]);
            assert!(hess.get(0, 0).is_zero());
            assert!(hess.get(0, 1).is_one());
        });
    }
}
