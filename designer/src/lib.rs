//! Designs, certifies and emits energy pumping-and-damping IDA-PBC controllers
//! for nonholonomic systems in chained form (Yi, Ortega, Zhang).

pub mod algebra;
pub mod certificate;
pub mod cli;
pub mod codegen;
pub mod config;
pub mod control_law;
pub mod crosscheck;
pub mod design;
pub mod emit;
pub mod engine;
pub mod error;
pub mod experiments;
pub mod formula;
pub mod fuzzing;
pub mod output;
pub mod paper;
pub mod pipeline;
pub mod plant;
pub mod reference;
pub mod report;
pub mod simulate;
pub mod spec;
pub mod subcommands;
pub mod sweep;

pub use config::{Config, Drift, Emission};
pub use emit::{Certified, Lang};
pub use error::Error;
pub use pipeline::Controller;
