//! The numeric half of the designer, with no Symbolica.
#![warn(missing_docs)]

pub mod cli;
mod error;
pub mod experiments;
pub mod fuzzing;
pub mod output;
pub mod reference;
pub mod simulate;
pub mod sweep;

pub use cli::parse_order;
pub use error::Error;

/// The admissible orders `n` of the chained form, for the design and the
/// simulation alike.
pub const ORDERS: std::ops::RangeInclusive<usize> = 3..=200;
