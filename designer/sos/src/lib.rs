//! Exact sum-of-squares certificates over ℚ (work in progress): the checker's
//! polynomial arithmetic, the Gram basis and the exact half (rounding,
//! projection, LDLᵀ).
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod basis;
pub mod exact;
pub mod poly;

pub use basis::{BasisError, BasisLimits, GramStructure, gram_basis};
pub use exact::{LdlOutcome, ldl};
pub use poly::Poly;
