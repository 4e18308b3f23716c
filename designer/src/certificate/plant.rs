//! Checks on the plant: `Aᵀ(x) S(x) = 0` and the rank of `S` and `A`
//! (eqs. (model_mech), (constraint)).

use symbolica::domains::rational::Rational;

use super::Check;
use crate::algebra::PolyMatrix;
use crate::algebra::sign::constant_rank;
use crate::plant::Plant;

/// `Aᵀ(x) S(x) = 0`: every entry of the `(n−m) × m` product is the zero polynomial.
pub fn annihilator(plant: &Plant) -> Check {
    let product = plant.a.transpose().mul(&plant.s);
    let residuals =
        product.nonzero_entries().map(|(i, j, p)| (format!("(AᵀS)[{},{}]", i + 1, j + 1), p)).collect::<Vec<_>>();
    Check::new("plant.annihilator", "eq. (constraint)", "A(x)ᵀ S(x) = 0")
        .zero_residuals(residuals, format!("all {}×{} entries of AᵀS expand to 0", product.rows(), product.cols()))
}

/// `rank S(x) = m` and `rank A(x) = n − m` for every `x`: shown by rows that
/// are constant and already have full rank, or else by a square minor whose
/// determinant is proven never to vanish (positive or negative everywhere).
pub fn full_rank(plant: &Plant) -> Check {
    let builder = Check::new(
        "plant.rank",
        "eqs. (model_mech), (constraint)",
        format!("rank S(x) = {} and rank A(x) = {} for all x", plant.m(), plant.n() - plant.m()),
    );
    let mut proofs = Vec::new();
    for (name, m) in [("S", &plant.s), ("A", &plant.a)] {
        match full_column_rank(m, &plant.ring) {
            Ok(proof) => proofs.push(format!("{name}: {proof}")),
            Err(why) => return builder.not_proven(format!("{name}: {why}")),
        }
    }
    builder.holds(proofs.join("; "))
}

fn full_column_rank(m: &PolyMatrix, ring: &crate::algebra::Ring) -> Result<String, String> {
    let k = m.cols();
    let r = constant_rows_rank(m);
    if r == k {
        return Ok(format!("its constant rows have rank {k}, so no x lowers it"));
    }
    if k <= 4 {
        let cols: Vec<usize> = (0..k).collect();
        for rows in crate::algebra::matrix::combinations(m.rows(), k).take(2_000) {
            let det = m.submatrix(&rows, &cols).determinant();
            for (sign, d) in [("positive", det.clone()), ("negative", crate::algebra::neg(&det))] {
                if let crate::algebra::sign::Sign::Nonnegative(_) = crate::algebra::sign::positive(&d, ring) {
                    let names: Vec<String> = rows.iter().map(|i| (i + 1).to_string()).collect();
                    return Ok(format!(
                        "the minor of rows {} has determinant {det}, {sign} everywhere",
                        names.join(", ")
                    ));
                }
            }
        }
    }
    Err(format!(
        "its constant rows have rank {r} < {k}, and no {k}×{k} minor was proven to vanish nowhere; the rank is not proven"
    ))
}

/// The rank of the submatrix formed by the rows whose entries are all constant.
fn constant_rows_rank(m: &PolyMatrix) -> usize {
    let rows: Vec<Vec<Rational>> = (0..m.rows())
        .filter(|&i| (0..m.cols()).all(|j| m.get(i, j).is_constant()))
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).get_constant()).collect())
        .collect();
    constant_rank(&rows)
}

/// The change of coordinates is invertible: `φ(φ⁻¹(x)) = x` and `φ⁻¹(φ(z)) = z`
/// exactly, so the plant designed in `x` is the plant given in `z`.
pub fn coordinates(plant: &Plant) -> Option<Check> {
    let c = plant.coordinates.as_ref()?;
    let n = plant.n();
    let mut residuals = Vec::new();
    for i in 0..n {
        let x = crate::algebra::compose(&c.to_design[i], &c.to_original);
        residuals.push((
            format!("φ{}(φ⁻¹(x)) − {}", i + 1, plant.state_name(i)),
            crate::algebra::sub(&x, &plant.ring.var(i)),
        ));
        let z = crate::algebra::compose(&c.to_original[i], &c.to_design);
        residuals.push((
            format!("φ⁻¹{}(φ(z)) − {}", i + 1, c.original.name(i)),
            crate::algebra::sub(&z, &c.original.var(i)),
        ));
    }
    Some(
        Check::new("plant.coordinates", "the paper's last remark", "x = φ(z) has the polynomial inverse z = φ⁻¹(x)")
            .zero_residuals(
                residuals.iter().map(|(l, p)| (l.clone(), p)),
                "both compositions are the identity, exactly",
            ),
    )
}
