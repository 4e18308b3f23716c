//! Exact sum-of-squares certificates over ℚ (work in progress): the checker's
//! polynomial arithmetic, the Gram basis, the exact half (rounding,
//! projection, LDLᵀ), the certificates and the float proposer.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod basis;
pub mod exact;
pub mod poly;
pub mod proof;
pub mod propose;

pub use basis::{BasisError, BasisLimits, GramStructure, gram_basis};
pub use exact::{LdlOutcome, ldl};
pub use poly::Poly;
pub use proof::{MatrixError, PsdProof, SosProof, quadratic_form};
