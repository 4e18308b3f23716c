//! Exact sum-of-squares certificates: `p(x) ≥ 0` and `R(x) ⪰ 0`, proven over ℚ.
//!
//! # What a sum of squares proves
//!
//! A real polynomial that can be written `p = q_1² + … + q_r²` is nonnegative
//! everywhere, and writing it so is a *certificate* anyone can check by
//! expanding. Equivalently (Choi–Lam–Reznick): `p = m(x)ᵀ G m(x)` for a vector
//! of monomials `m(x)` and a symmetric **positive semidefinite** Gram matrix
//! `G`; factor `G = L·diag(d)·Lᵀ` with `d ≥ 0` and the squares are
//! `d_k·(l_kᵀm)²`. Finding `G` is a semidefinite feasibility problem (linear
//! equations on `G`, one per monomial of `p`, plus `G ⪰ 0`).
//!
//! Not every nonnegative polynomial is a sum of squares (Hilbert, 1888; the
//! Motzkin polynomial `x⁴y² + x²y⁴ − 3x²y² + 1` is the classic example), so
//! "no SOS certificate" never means "negative somewhere".
//!
//! # Why round, then project, then check
//!
//! The project's rule: a numeric solver only *proposes*; an exact check
//! over ℚ *decides*. The float proposer ([`propose`]) finds a Gram matrix
//! with some margin inside the PSD cone, but in `f64` it satisfies
//! `p = mᵀGm` only approximately, and an approximate identity proves nothing.
//! So (Peyrl–Parrilo, [`exact`]) its entries are rounded to rationals, the
//! rational matrix is projected *exactly* back onto the affine space of Gram
//! matrices of `p` (a per-monomial correction), and the result is factorised
//! exactly as `L·diag(d)·Lᵀ`. If the margin survived the rounding, every
//! `d_k ≥ 0` and the certificate is exact; [`SosProof::verify`] re-checks it
//! from scratch, independently of how it was found.
//!
//! # What is and is not proven
//!
//! * [`Nonnegativity::Proven`] / [`Psd::Proven`]: an exact certificate that
//!   verifies. `p(x) ≥ 0` (or `R(x) ⪰ 0`) for **every** real `x`.
//! * [`Nonnegativity::Fails`] / [`Psd::Fails`]: an exact rational point (and
//!   vector) where the value is negative, computed in exact arithmetic.
//! * [`Nonnegativity::NotProven`] / [`Psd::NotProven`]: neither. Nonnegative
//!   polynomials that are not sums of squares land here, and so may sums of
//!   squares whose Gram matrices are all singular: the rounding step needs an
//!   interior point. When the real zeros of `p` span a rational kernel
//!   (zeros along lines and rationally parametrised curves), or a Gram
//!   matrix of low rank has one, [`face`] restricts the search to that face
//!   and proves those; a sum of squares all of whose faces are irrational
//!   stays `NotProven`. It also covers polynomials beyond the size limits
//!   ([`Options`]).
//!
//! There is no fourth verdict "holds numerically".
//!
//! # Matrices
//!
//! `R(x) ⪰ 0` for all `x` ⟺ `yᵀR(x)y ≥ 0` for all `x, y`, so [`prove_psd`]
//! proves the scalar quadratic form in the variables `(x, y)` with a basis
//! of monomials `y_k·x^α`. A counterexample is a rational `x` where the exact
//! LDLᵀ of `R(x)` breaks down, which yields `y` with `yᵀR(x)y < 0`.
//!
//! # Example
//!
//! ```
//! use designer_sos::{Nonnegativity, Poly, prove_nonnegative};
//! let x = Poly::var(2, 0);
//! let y = Poly::var(2, 1);
//! // 2x² + 2xy + y² = x² + (x + y)²: not termwise nonnegative.
//! let p = &(&(&x * &x) * &Poly::int(2, 2)) + &(&(&(&x * &y) * &Poly::int(2, 2)) + &(&y * &y));
//! let Nonnegativity::Proven(proof) = prove_nonnegative(&p) else { panic!() };
//! assert!(proof.verify(&p));
//! println!("{} = {}", p.display(&["x", "y"]), proof.render(&["x", "y"]));
//! ```
//!
//! This crate does not depend on Symbolica: its checker is the small
//! [`Poly`] over num-rational's `BigRational` ([`poly`]), and its proposer is
//! pure Rust (nalgebra's symmetric eigendecomposition; no BLAS or LAPACK).
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod basis;
pub mod exact;
pub mod face;
pub mod poly;
pub mod proof;
pub mod propose;
mod verdict;
mod witness;

pub use basis::{BasisError, BasisLimits, GramStructure, gram_basis};
pub use exact::{LdlOutcome, ldl};
pub use poly::Poly;
pub use proof::{MatrixError, PsdProof, SosProof, quadratic_form};
pub use verdict::{Nonnegativity, Options, Psd, prove_nonnegative, prove_nonnegative_with, prove_psd, prove_psd_with};
