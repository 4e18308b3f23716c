//! Exact sum-of-squares certificates over ℚ (work in progress): the checker's
//! polynomial arithmetic.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod poly;

pub use poly::Poly;
