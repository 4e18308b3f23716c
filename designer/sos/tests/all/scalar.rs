//! Named polynomials: sums of squares are proven, Motzkin-like nonnegative
//! polynomials are never proven nor refuted, indefinite ones fail with an
//! exact witness.

use super::common::{frac, int, poly, rat, sq, var};
use designer_sos::{Nonnegativity, Poly, prove_nonnegative};
use num_traits::Signed;

/// Asserts `Proven` with a certificate that verifies; returns the rendering.
fn proven(p: &Poly, names: &[&str]) -> String {
    match prove_nonnegative(p) {
        Nonnegativity::Proven(proof) => {
            assert!(proof.verify(p), "the proof of {p} does not verify");
            assert!(proof.ldl.1.iter().all(|d| !d.is_negative()));
            proof.render(names)
        }
        other => panic!("{} was not proven: {other:?}", p.display(names)),
    }
}

/// Asserts `Fails` with a witness that is exactly negative.
fn fails(p: &Poly) -> Vec<num_rational::BigRational> {
    match prove_nonnegative(p) {
        Nonnegativity::Fails { witness, value } => {
            assert!(value.is_negative());
            assert_eq!(p.eval(&witness), Some(value), "the reported value is p at the witness");
            witness
        }
        other => panic!("{p} did not fail: {other:?}"),
    }
}

/// Asserts `NotProven` (a nonnegative non-SOS polynomial: neither answer is allowed).
fn not_proven(p: &Poly) {
    match prove_nonnegative(p) {
        Nonnegativity::NotProven { reason } => assert!(!reason.is_empty()),
        other => panic!("{p} must be NotProven, got {other:?}"),
    }
}

#[test]
fn square_plus_square_with_a_negative_coefficient() {
    let (z1, z2, z3) = (var(3, 0), var(3, 1), var(3, 2));
    let p = &sq(&(&(&z1 * &z1) - &z2)) + &sq(&z3);
    assert!(p.terms().values().any(|c| c.is_negative()), "not termwise nonnegative");
    let text = proven(&p, &["z1", "z2", "z3"]);
    assert!(text.contains("z1^2"), "{text}");
}

#[test]
fn off_diagonal_gram_entry() {
    // 2x² + 2xy + y² = x² + (x + y)²: the Gram matrix [[2, 1], [1, 1]] is forced.
    let p = poly(2, &[(&[2, 0], 2), (&[1, 1], 2), (&[0, 2], 1)]);
    let Nonnegativity::Proven(proof) = prove_nonnegative(&p) else { panic!("not proven") };
    assert_eq!(proof.gram[0][1], rat(1));
    assert!(proof.verify(&p));
}

#[test]
fn more_sums_of_squares() {
    let (x, y, z) = (var(3, 0), var(3, 1), var(3, 2));
    let x2 = &x * &x;
    let y2 = &y * &y;
    // (x² − y²)²: boundary, the only PSD Gram matrix is singular and integral.
    proven(&sq(&(&x2 - &y2)), &["x", "y", "z"]);
    // x⁴ + y⁴ − x²y² + x² + 1: strictly inside.
    proven(&(&(&(&(&x2 * &x2) + &(&y2 * &y2)) - &(&x2 * &y2)) + &(&x2 + &int(3, 1))), &[]);
    // (x − 1)², a univariate square with a real zero (rigid Gram).
    proven(&sq(&(&x - &int(3, 1))), &[]);
    // (x + y + z)² + (x − y)² + 1/3·z²: rational weights.
    let p = &(&sq(&(&(&x + &y) + &z)) + &sq(&(&x - &y))) + &sq(&z).scale(&frac(1, 3));
    proven(&p, &[]);
    // x²y² + x² + y² + 1 − xy (AM-GM-style, needs the xy cross term).
    proven(&poly(2, &[(&[2, 2], 1), (&[2, 0], 1), (&[0, 2], 1), (&[0, 0], 1), (&[1, 1], -1)]), &[]);
    // x⁴ − 4x³ + 6x² − 4x + 2 = (x − 1)⁴ + 1.
    proven(&poly(1, &[(&[4], 1), (&[3], -4), (&[2], 6), (&[1], -4), (&[0], 2)]), &["x"]);
    // A degree-6 example in two variables, strictly positive.
    proven(&poly(2, &[(&[6, 0], 1), (&[0, 6], 1), (&[3, 3], -1), (&[2, 0], 1), (&[0, 2], 1), (&[0, 0], 1)]), &[]);
}

#[test]
fn trivial_inputs() {
    assert!(prove_nonnegative(&Poly::zero(0)).is_proven());
    assert!(prove_nonnegative(&Poly::zero(4)).is_proven());
    proven(&int(2, 5), &[]);
    proven(&Poly::constant(0, frac(1, 7)), &[]);
    // A negative constant fails at the empty point.
    let w = fails(&int(0, -1));
    assert!(w.is_empty());
    let w = fails(&int(3, -2));
    assert_eq!(w.len(), 3);
}

#[test]
fn motzkin_is_never_proven_and_never_refuted() {
    not_proven(&poly(2, &[(&[4, 2], 1), (&[2, 4], 1), (&[2, 2], -3), (&[0, 0], 1)]));
    // Scaled and in a third (unused) variable: still not proven.
    not_proven(&poly(3, &[(&[4, 2, 0], 2), (&[2, 4, 0], 2), (&[2, 2, 0], -6), (&[0, 0, 0], 2)]));
}

#[test]
fn robinson_and_homogeneous_motzkin_reach_the_exact_check_and_are_refused() {
    // Robinson's form: nonnegative, not SOS; its structure has no obstruction,
    // so the proposer runs and every rounded candidate must fail the exact LDLᵀ.
    let robinson = poly(
        3,
        &[
            (&[6, 0, 0], 1),
            (&[0, 6, 0], 1),
            (&[0, 0, 6], 1),
            (&[4, 2, 0], -1),
            (&[2, 4, 0], -1),
            (&[4, 0, 2], -1),
            (&[2, 0, 4], -1),
            (&[0, 4, 2], -1),
            (&[0, 2, 4], -1),
            (&[2, 2, 2], 3),
        ],
    );
    let b = designer_sos::gram_basis(&robinson, &[], designer_sos::BasisLimits::default()).unwrap();
    let s = designer_sos::GramStructure::new(3, b).unwrap();
    assert_eq!(s.obstruction(&robinson), None, "the structure alone does not refuse Robinson's form");
    assert!(!s.is_rigid());
    not_proven(&robinson);
    // The Motzkin form x⁴y² + x²y⁴ − 3x²y²z² + z⁶.
    not_proven(&poly(3, &[(&[4, 2, 0], 1), (&[2, 4, 0], 1), (&[2, 2, 2], -3), (&[0, 0, 6], 1)]));
}

#[test]
fn choi_lam_is_never_proven_and_never_refuted() {
    // S(x, y) = x⁴y² + y⁴ + x² − 3x²y² ≥ 0 (AM-GM), not a sum of squares.
    not_proven(&poly(2, &[(&[4, 2], 1), (&[0, 4], 1), (&[2, 0], 1), (&[2, 2], -3)]));
}

#[test]
fn indefinite_polynomials_fail_with_exact_witnesses() {
    fails(&poly(2, &[(&[2, 0], 1), (&[0, 2], -1)]));
    fails(&poly(2, &[(&[2, 2], 1), (&[0, 0], -1)]));
    // Odd degree: negative along a ray; x³ + 1000 only for x < −10.
    fails(&poly(1, &[(&[3], 1)]));
    fails(&poly(1, &[(&[3], 1), (&[0], 1000)]));
    fails(&poly(2, &[(&[3, 0], 1), (&[0, 2], 5), (&[0, 0], 7)]));
    // Negative top form: x² − x⁴.
    let w = fails(&poly(1, &[(&[2], 1), (&[4], -1)]));
    assert_eq!(w.len(), 1);
    // x² + y² − 3xy + 1: 0 at (1, 1), negative at (2, 2).
    fails(&poly(2, &[(&[2, 0], 1), (&[0, 2], 1), (&[1, 1], -3), (&[0, 0], 1)]));
    // Motzkin minus a little is negative at (1, 1).
    fails(&poly(2, &[(&[4, 2], 1), (&[2, 4], 1), (&[2, 2], -3), (&[0, 0], 1)]).sub_const(frac(1, 100)));
}

/// `p − c`.
trait SubConst {
    fn sub_const(&self, c: num_rational::BigRational) -> Poly;
}

impl SubConst for Poly {
    fn sub_const(&self, c: num_rational::BigRational) -> Poly {
        self - &Poly::constant(self.nvars(), c)
    }
}

#[test]
fn the_rendering_reads_as_a_sum_of_squares() {
    let p = poly(1, &[(&[2], 1), (&[1], -2), (&[0], 1)]);
    let Nonnegativity::Proven(proof) = prove_nonnegative(&p) else { panic!() };
    let squares = proof.squares();
    let mut sum = Poly::zero(1);
    for (d, q) in &squares {
        sum = &sum + &(q * q).scale(d);
    }
    assert_eq!(sum, p);
    assert_eq!(proof.render(&["x"]), "(-x + 1)^2");
}

/// Sums of squares whose every Gram matrix is singular (real zeros along
/// curves): proven by facial reduction on the zeros; the same with a little
/// taken off is refuted, not proven.
#[test]
fn sums_of_squares_with_curves_of_real_zeros_are_proven_on_their_face() {
    let (z1, z2, z3) = (var(3, 0), var(3, 1), var(3, 2));
    let names = ["z1", "z2", "z3"];
    // (z1² + z2²)·((z1 − z2 − z3²)² + z2²): zero on z1 = z2 = 0 and on z2 = 0, z1 = z3²
    let d = &(&z1 - &z2) - &(&z3 * &z3);
    let p = &(&sq(&z1) + &sq(&z2)) * &(&sq(&d) + &sq(&z2));
    proven(&p, &names);
    let z1_cubed = &(&z1 * &z1) * &z1;
    fails(&(&p - &sq(&z1_cubed).scale(&frac(1, 1000))));
    // (z1 − z2²)²·(1 + z3²): zero on the parabola z1 = z2² for every z3
    let q = &sq(&(&z1 - &(&z2 * &z2))) * &(&int(3, 1) + &sq(&z3));
    proven(&q, &names);
}

/// A sum of squares whose real zeros are two isolated irrational points
/// (roots of `2z2⁴ − 7z2² + 4z2 − 1`), so the zeros cut out an irrational
/// face; its decomposition is rational of rank 3, and the low-rank search
/// finds that face.
#[test]
fn a_sum_of_squares_with_isolated_irrational_zeros_is_proven_by_its_rank() {
    let (z1, z2, z3) = (var(3, 0), var(3, 1), var(3, 2));
    let a = &(&int(3, 1) - &z1) + &(&z2 * &z3);
    let b = &z1 - &(&int(3, 2) * &z2);
    let c = &(&(&z3 * &z3) - &(&z1 * &z2)) + &int(3, 3);
    let p = &(&sq(&a) + &sq(&b)) + &sq(&c);
    proven(&p, &["z1", "z2", "z3"]);
    fails(&(&p - &sq(&b).scale(&rat(2))));
}
