//! Prints the verdict and the certificate for a few polynomials and matrices:
//! `cargo run -p designer-sos --example verdicts`.

use designer_sos::{Nonnegativity, Poly, Psd, prove_nonnegative, prove_psd};
use num_bigint::BigInt;
use num_rational::BigRational;

fn poly(n: usize, terms: &[(&[u32], i64)]) -> Poly {
    Poly::from_terms(n, terms.iter().map(|(e, c)| (e.to_vec(), BigRational::from_integer(BigInt::from(*c)))))
}

fn show(name: &str, p: &Poly, names: &[&str]) {
    let t = std::time::Instant::now();
    let v = prove_nonnegative(p);
    let ms = t.elapsed().as_secs_f64() * 1e3;
    println!("{name}: p = {}", p.display(names));
    match v {
        Nonnegativity::Proven(proof) => {
            println!("  proven ({} monomials, {ms:.1} ms): p = {}", proof.basis.len(), proof.render(names))
        }
        Nonnegativity::NotProven { reason } => println!("  not proven ({ms:.1} ms): {reason}"),
        Nonnegativity::Fails { witness, value } => {
            let w: Vec<String> = witness.iter().map(ToString::to_string).collect();
            println!("  fails ({ms:.1} ms): p({}) = {value}", w.join(", "))
        }
    }
}

fn main() {
    let xy = ["x", "y"];
    show(
        "(z1² − z2)² + z3²",
        &poly(3, &[(&[4, 0, 0], 1), (&[2, 1, 0], -2), (&[0, 2, 0], 1), (&[0, 0, 2], 1)]),
        &["z1", "z2", "z3"],
    );
    show("2x² + 2xy + y²", &poly(2, &[(&[2, 0], 2), (&[1, 1], 2), (&[0, 2], 1)]), &xy);
    show("(x² − y²)²", &poly(2, &[(&[4, 0], 1), (&[2, 2], -2), (&[0, 4], 1)]), &xy);
    show(
        "x⁴ + y⁴ − x²y² + x² + 1",
        &poly(2, &[(&[4, 0], 1), (&[0, 4], 1), (&[2, 2], -1), (&[2, 0], 1), (&[0, 0], 1)]),
        &xy,
    );
    show("(x − 1)⁴ + 1", &poly(1, &[(&[4], 1), (&[3], -4), (&[2], 6), (&[1], -4), (&[0], 2)]), &["x"]);
    show(
        "x⁶ + y⁶ − x³y³ + x² + y² + 1",
        &poly(2, &[(&[6, 0], 1), (&[0, 6], 1), (&[3, 3], -1), (&[2, 0], 1), (&[0, 2], 1), (&[0, 0], 1)]),
        &xy,
    );
    show(
        "(x² + y² − 1)²",
        &poly(2, &[(&[4, 0], 1), (&[0, 4], 1), (&[2, 2], 2), (&[2, 0], -2), (&[0, 2], -2), (&[0, 0], 1)]),
        &xy,
    );
    show("Motzkin", &poly(2, &[(&[4, 2], 1), (&[2, 4], 1), (&[2, 2], -3), (&[0, 0], 1)]), &xy);
    show("Choi–Lam S", &poly(2, &[(&[4, 2], 1), (&[0, 4], 1), (&[2, 0], 1), (&[2, 2], -3)]), &xy);
    show("x² − y²", &poly(2, &[(&[2, 0], 1), (&[0, 2], -1)]), &xy);
    show("x²y² − 1", &poly(2, &[(&[2, 2], 1), (&[0, 0], -1)]), &xy);
    show("x³ + 1000", &poly(1, &[(&[3], 1), (&[0], 1000)]), &["x"]);
    show("x² + y² − 3xy + 1", &poly(2, &[(&[2, 0], 1), (&[0, 2], 1), (&[1, 1], -3), (&[0, 0], 1)]), &xy);

    let x = Poly::var(1, 0);
    let one = Poly::int(1, 1);
    for (name, r) in [
        ("[[x²+1, x], [x, 1]]", vec![vec![&(&x * &x) + &one, x.clone()], vec![x.clone(), one.clone()]]),
        ("[[1, x], [x, 1]]", vec![vec![one.clone(), x.clone()], vec![x.clone(), one.clone()]]),
        ("diag(x², 1)", vec![vec![&x * &x, Poly::zero(1)], vec![Poly::zero(1), one.clone()]]),
    ] {
        match prove_psd(&r) {
            Ok(Psd::Proven(proof)) => println!("{name}: proven, yᵀRy = {}", proof.render(&["x"])),
            Ok(Psd::Fails { point, vector, value }) => {
                let s = |v: &[BigRational]| v.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ");
                println!("{name}: fails at x = ({}), y = ({}): yᵀR(x)y = {value}", s(&point), s(&vector))
            }
            Ok(Psd::NotProven { reason }) => println!("{name}: not proven: {reason}"),
            Err(e) => println!("{name}: {e}"),
        }
    }
}
