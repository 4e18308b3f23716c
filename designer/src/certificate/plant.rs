//! Checks on the plant: `Aᵀ(x) S(x) = 0` and the rank of `S` and `A`
//! (eqs. (model_mech), (constraint)).

use symbolica::domains::rational::Rational;

use super::sign::constant_rank;
use super::{Check, Verdict};
use crate::algebra::PolyMatrix;
use crate::plant::Plant;

/// `Aᵀ(x) S(x) = 0`: every entry of the `(n−m) × m` product is the zero polynomial.
pub fn annihilator(plant: &Plant) -> Check {
    let product = plant.a.transpose().mul(&plant.s);
    let residuals =
        product.nonzero_entries().map(|(i, j, p)| (format!("(AᵀS)[{},{}]", i + 1, j + 1), p)).collect::<Vec<_>>();
    Check::new("plant.annihilator", "eq. (constraint)", "A(x)ᵀ S(x) = 0")
        .zero_residuals(residuals, format!("all {}×{} entries of AᵀS expand to 0", product.rows(), product.cols()))
}

/// `rank S(x) = m` and `rank A(x) = n − m` for every `x`, shown by rows that
/// are constant and already have full rank.
pub fn full_rank(plant: &Plant) -> Check {
    let builder = Check::new(
        "plant.rank",
        "eqs. (model_mech), (constraint)",
        format!("rank S(x) = {} and rank A(x) = {} for all x", plant.m(), plant.n() - plant.m()),
    );
    let s = constant_rows_rank(&plant.s);
    let a = constant_rows_rank(&plant.a);
    let detail = format!(
        "the constant rows of S have rank {s} = m, the constant rows of A have rank {a} = n − m, so no x lowers either rank"
    );
    if s == plant.m() && a == plant.n() - plant.m() {
        builder.holds(detail)
    } else {
        let mut check = builder.not_proven(format!(
            "the constant rows of S have rank {s} (need {}) and of A rank {a} (need {}); rank elsewhere is not examined",
            plant.m(),
            plant.n() - plant.m()
        ));
        check.verdict = Verdict::NotProven;
        check
    }
}

/// The rank of the submatrix formed by the rows whose entries are all constant.
fn constant_rows_rank(m: &PolyMatrix) -> usize {
    let rows: Vec<Vec<Rational>> = (0..m.rows())
        .filter(|&i| (0..m.cols()).all(|j| m.get(i, j).is_constant()))
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).get_constant()).collect())
        .collect();
    constant_rank(&rows)
}
