//! Designs, certifies and emits energy pumping-and-damping IDA-PBC controllers
//! for nonholonomic systems in chained form (Yi, Ortega, Zhang).
//!
//! The numeric half — the reference, the closed-loop simulation, the sweeps,
//! the paper's experiments and the file writes — is the Symbolica-free crate
//! `designer_sim`, which this crate depends on (`designer simulate|sweep|experiments`
//! run its command line).

pub mod algebra;
pub mod certificate;
pub mod cli;
pub mod codegen;
pub mod config;
pub mod control_law;
pub mod crosscheck;
pub mod design;
pub mod engine;
pub mod error;
pub mod formula;
pub mod fuzzing;
pub mod library;
pub mod notation;
pub mod paper;
pub mod pipeline;
pub mod plant;
pub mod report;
pub mod spec;
pub mod work;

pub use config::{Certified, Config, Drift, Emission, Lang};
pub use error::Error;
pub use pipeline::Controller;
