//! The verdicts and the two entry points, [`prove_nonnegative`] and [`prove_psd`].

use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::basis::{BasisLimits, GramStructure, gram_basis};
use crate::exact::{LdlOutcome, Matrix, ldl, project_affine, round_matrix, two_pow};
use crate::poly::Poly;
use crate::proof::{MatrixError, PsdProof, SosProof, check_matrix, matrix_nvars, quadratic_form_in};
use crate::propose::Proposer;
use crate::witness::{find_indefinite, find_negative, quick_negative};

/// The answer to "is `p(x) ≥ 0` for every real `x`?".
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Nonnegativity {
    /// Yes, with an exact certificate (check it with [`SosProof::verify`]).
    Proven(SosProof),
    /// No certificate was found and no counterexample either. This is *not*
    /// a "no": `p` may be nonnegative without being a sum of squares (the
    /// Motzkin polynomial), or too large for the limits, or a sum of squares
    /// whose every Gram matrix is singular and whose real zeros do not give
    /// a rational face ([`crate::face`]).
    NotProven {
        /// Why, in words.
        reason: String,
    },
    /// No: `p(witness) = value < 0`, computed exactly.
    Fails {
        /// The rational point.
        witness: Vec<BigRational>,
        /// `p` at that point, exactly; negative.
        value: BigRational,
    },
}

impl Nonnegativity {
    /// Whether this is [`Nonnegativity::Proven`].
    pub fn is_proven(&self) -> bool {
        matches!(self, Nonnegativity::Proven(_))
    }

    /// Whether this is [`Nonnegativity::Fails`].
    pub fn is_fails(&self) -> bool {
        matches!(self, Nonnegativity::Fails { .. })
    }
}

/// The answer to "is `R(x) ⪰ 0` for every real `x`?".
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Psd {
    /// Yes, with an exact certificate (check it with [`PsdProof::verify`]).
    Proven(PsdProof),
    /// Neither a certificate nor a counterexample was found; *not* a "no".
    NotProven {
        /// Why, in words.
        reason: String,
    },
    /// No: `vectorᵀ·R(point)·vector = value < 0`, computed exactly.
    Fails {
        /// The rational point `x`.
        point: Vec<BigRational>,
        /// The rational vector `y`.
        vector: Vec<BigRational>,
        /// `yᵀR(x)y`, exactly; negative.
        value: BigRational,
    },
}

impl Psd {
    /// Whether this is [`Psd::Proven`].
    pub fn is_proven(&self) -> bool {
        matches!(self, Psd::Proven(_))
    }

    /// Whether this is [`Psd::Fails`].
    pub fn is_fails(&self) -> bool {
        matches!(self, Psd::Fails { .. })
    }
}

/// The knobs of the search. None of them affects soundness: a verdict
/// `Proven` or `Fails` is exact whatever they are; they only decide how hard
/// the prover tries before answering `NotProven`.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The basis size limits.
    pub limits: BasisLimits,
    /// Polynomials of higher total degree are not attempted.
    pub max_degree: u64,
    /// The PSD margins `ε` (relative to the largest coefficient), tried in order.
    pub margins: Vec<f64>,
    /// Alternating-projection rounds per margin.
    pub iterations: usize,
    /// Rounding precisions, in bits after the binary point of the normalised
    /// Gram matrix (largest coefficient near 1), tried in order after each margin.
    pub precisions: Vec<i32>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            limits: BasisLimits::default(),
            max_degree: 40,
            margins: vec![1e-2, 1e-3, 1e-6, 0.0],
            iterations: 300,
            precisions: vec![0, 2, 6, 10, 16, 24, 32, 40],
        }
    }
}

/// Decides `p ≥ 0` on ℝⁿ as far as it can, with [`Options::default`].
pub fn prove_nonnegative(p: &Poly) -> Nonnegativity {
    prove_nonnegative_with(p, &Options::default())
}

/// [`prove_nonnegative`] with explicit options.
///
/// In order: the zero polynomial and positive constants are proven directly;
/// a negative value at the origin or on a small grid fails at once; an odd
/// degree, a basis over the limits, or a structural obstruction (see
/// [`GramStructure::obstruction`]) skips the SOS search; otherwise the float
/// proposer runs and each of its stages is rounded, projected and checked
/// exactly. Whatever did not end in a proof ends in the full counterexample
/// search, and `NotProven` if that finds nothing either.
pub fn prove_nonnegative_with(p: &Poly, o: &Options) -> Nonnegativity {
    let n = p.nvars();
    if p.is_zero() {
        return Nonnegativity::Proven(SosProof::empty());
    }
    let c = p.constant_term();
    if c.is_negative() {
        return Nonnegativity::Fails { witness: vec![BigRational::zero(); n], value: c };
    }
    let d = p.degree();
    if d == 0 {
        let proof = SosProof {
            basis: vec![vec![0; n]],
            gram: vec![vec![c.clone()]],
            ldl: (vec![vec![BigRational::one()]], vec![c]),
        };
        return Nonnegativity::Proven(proof);
    }
    if d > o.max_degree {
        return Nonnegativity::NotProven {
            reason: format!("degree {d} exceeds the prover's limit of {}", o.max_degree),
        };
    }
    if let Some((witness, value)) = quick_negative(p, 2000) {
        return Nonnegativity::Fails { witness, value };
    }
    if d % 2 == 1 {
        return search(
            p,
            format!("p has odd degree {d}, so it is negative somewhere, but no rational witness was found"),
        );
    }
    let basis = match gram_basis(p, &[], o.limits) {
        Ok(b) => b,
        Err(e) => return search(p, format!("the Gram basis is too large ({e:?})")),
    };
    let Some(s) = GramStructure::new(n, basis) else {
        return search(p, "internal: the Gram basis overflows".to_string());
    };
    if let Some(reason) = s.obstruction(p) {
        return search(p, reason);
    }
    if let Some(proof) = sos_search(p, &s, o) {
        return Nonnegativity::Proven(proof);
    }
    search(
        p,
        format!(
            "no exact SOS certificate was found over a basis of {} monomials (p may be nonnegative but not a sum of squares, \
             or a sum of squares with only singular Gram matrices)",
            s.basis.len()
        ),
    )
}

/// The full counterexample search, then `NotProven { reason }`.
fn search(p: &Poly, reason: String) -> Nonnegativity {
    match find_negative(p) {
        Some((witness, value)) => Nonnegativity::Fails { witness, value },
        None => Nonnegativity::NotProven { reason },
    }
}

/// `G` exactly factorised and checked against `p`: a proof, or `None`.
fn exact_check(p: &Poly, s: &GramStructure, g: Matrix) -> Option<SosProof> {
    match ldl(&g) {
        LdlOutcome::Psd { l, d } => {
            let proof = SosProof { basis: s.basis.clone(), gram: g, ldl: (l, d) };
            proof.verify(p).then_some(proof)
        }
        _ => None,
    }
}

/// A certificate inside the cone ([`interior_search`]), or else on a face
/// of it ([`crate::face`]); either is checked exactly against `p`.
fn sos_search(p: &Poly, s: &GramStructure, o: &Options) -> Option<SosProof> {
    interior_search(p, s, o).or_else(|| crate::face::gram_on_face(p, s).and_then(|g| exact_check(p, s, g)))
}

/// Proposer stages, each rounded at several precisions, projected exactly
/// and checked exactly; the first certificate that verifies.
///
/// If none does, a *heuristic* retry: the basis monomials whose diagonal
/// entry in the last float Gram matrix is (relatively) tiny are dropped, and
/// the search runs again on the smaller basis (twice at most). Such
/// monomials are typically forced to zero in every Gram matrix, which leaves
/// no interior point for rounding. Dropping them can only lose
/// certificates, never create a false one: whatever is found is checked
/// exactly against `p`.
fn interior_search(p: &Poly, s: &GramStructure, o: &Options) -> Option<SosProof> {
    let mut current = s.clone();
    for _ in 0..3 {
        let last = match sos_attempt(p, &current, o) {
            Ok(proof) => return Some(proof),
            Err(last) => last?,
        };
        let top = (0..last.nrows()).map(|i| last[(i, i)]).fold(0.0, f64::max);
        if top.is_nan() || top <= 0.0 {
            return None;
        }
        let keep: Vec<Vec<u32>> = current
            .basis
            .iter()
            .enumerate()
            .filter(|&(i, _)| last[(i, i)] > 1e-5 * top)
            .map(|(_, a)| a.clone())
            .collect();
        if keep.len() == current.basis.len() {
            return None;
        }
        let next = GramStructure::new(current.nvars, keep)?;
        if next.obstruction(p).is_some() {
            return None;
        }
        current = next;
    }
    None
}

/// One pass of [`sos_search`]: the proof, or the last float Gram matrix
/// (`None` if there was none, e.g. a rigid structure).
fn sos_attempt(p: &Poly, s: &GramStructure, o: &Options) -> Result<SosProof, Option<nalgebra::DMatrix<f64>>> {
    let n = s.basis.len();
    if n == 0 {
        return if p.is_zero() { Ok(SosProof::empty()) } else { Err(None) };
    }
    if s.is_rigid() {
        // One Gram matrix at most: the projection of 0 is it.
        let mut g = vec![vec![BigRational::zero(); n]; n];
        project_affine(&mut g, s, p);
        return exact_check(p, s, g).ok_or(None);
    }
    let mut proposer = Proposer::new(s, p);
    let mut last = None;
    for &eps in &o.margins {
        let stage = proposer.run(eps, o.iterations);
        if stage.min_eigenvalue.is_nan() {
            return Err(None);
        }
        if stage.min_eigenvalue >= -1e-6 {
            for &k in &o.precisions {
                let Some(mut g) = round_matrix(&stage.gram, k) else { continue };
                let scale = two_pow(stage.scale_exp);
                for x in g.iter_mut().flatten() {
                    *x *= &scale;
                }
                project_affine(&mut g, s, p);
                if let Some(proof) = exact_check(p, s, g) {
                    return Ok(proof);
                }
            }
        }
        last = Some(stage.gram);
    }
    Err(last)
}

/// Decides `R(x) ⪰ 0` for every real `x` as far as it can, with
/// [`Options::default`]. `R` must be square and exactly symmetric
/// (otherwise the error says where it is not).
pub fn prove_psd(r: &[Vec<Poly>]) -> Result<Psd, MatrixError> {
    prove_psd_with(r, &Options::default())
}

/// [`prove_psd`] with explicit options.
///
/// `R(x) ⪰ 0` for all `x` ⟺ `q(x, y) = yᵀR(x)y ≥ 0` for all `x, y`, so an
/// SOS certificate of `q` proves it. `q` is a quadratic form in `y`, so its
/// Gram basis is restricted to monomials `y_k·x^α` (the `y`-degree slab of
/// [`gram_basis`] halves to exactly 1). Constant matrices are decided by an
/// exact LDLᵀ alone; counterexamples come from an exact LDLᵀ of `R` at
/// rational points `x`, which yields `y` whenever `R(x)` is not PSD.
pub fn prove_psd_with(r: &[Vec<Poly>], o: &Options) -> Result<Psd, MatrixError> {
    check_matrix(r)?;
    let n = matrix_nvars(r);
    let m = r.len();
    let q = quadratic_form_in(r, n)?;
    if q.is_zero() {
        return Ok(Psd::Proven(PsdProof { nvars: n, size: m, sos: SosProof::empty() }));
    }
    let fails = |(point, vector, value)| Psd::Fails { point, vector, value };
    if r.iter().flatten().all(|e| e.degree() == 0) {
        let a: Matrix = r.iter().map(|row| row.iter().map(Poly::constant_term).collect()).collect();
        return Ok(match ldl(&a) {
            LdlOutcome::Psd { l, d } => {
                let basis = (0..m)
                    .map(|k| {
                        let mut e = vec![0; n + m];
                        e[n + k] = 1;
                        e
                    })
                    .collect();
                let proof = PsdProof { nvars: n, size: m, sos: SosProof { basis, gram: a, ldl: (l, d) } };
                if proof.verify(r) {
                    Psd::Proven(proof)
                } else {
                    Psd::NotProven { reason: "internal: the constant certificate does not verify".to_string() }
                }
            }
            LdlOutcome::NotPsd { y, value } => Psd::Fails { point: vec![BigRational::zero(); n], vector: y, value },
            LdlOutcome::Malformed(reason) => Psd::NotProven { reason },
        });
    }
    let d = q.degree();
    if d > o.max_degree {
        return Ok(Psd::NotProven {
            reason: format!("degree {d} of yᵀR(x)y exceeds the prover's limit of {}", o.max_degree),
        });
    }
    if let Some(w) = find_indefinite(r, n, true) {
        return Ok(fails(w));
    }
    let search = |reason: String| match find_indefinite(r, n, false) {
        Some(w) => fails(w),
        None => Psd::NotProven { reason },
    };
    let groups = [(0..n).collect::<Vec<_>>(), (n..n + m).collect()];
    let basis = match gram_basis(&q, &groups, o.limits) {
        Ok(b) => b,
        Err(e) => return Ok(search(format!("the Gram basis of yᵀR(x)y is too large ({e:?})"))),
    };
    let Some(s) = GramStructure::new(n + m, basis) else {
        return Ok(search("internal: the Gram basis overflows".to_string()));
    };
    if let Some(reason) = s.obstruction(&q) {
        return Ok(search(format!("yᵀR(x)y: {reason}")));
    }
    if let Some(sos) = sos_search(&q, &s, o) {
        let proof = PsdProof { nvars: n, size: m, sos };
        if proof.verify(r) {
            return Ok(Psd::Proven(proof));
        }
    }
    Ok(search(format!("no exact SOS certificate of yᵀR(x)y was found over a basis of {} monomials", s.basis.len())))
}
