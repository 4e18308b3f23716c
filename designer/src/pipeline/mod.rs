//! The design step end to end, on the symbolic thread: plant → design →
//! control law → certificate → code, returning plain data only.

//!
//! - [`summary`]: the plant and design in a few lines ([`DesignSummary`]);
//! - [`formulas`]: the derived formulas in the paper's notation ([`Formulas`]);
//! - [`code`]: the law in the plant's coordinates, lowered to a program, and the Rust file;
//! - [`checks`]: the conditions on the emitted program (`emit.*`);
//! - [`controller`]: what the step returns ([`Controller`]);
//! - [`design`]: the chained form's and a spec's design step;
//! - [`robot`]: a robot's controller in its own coordinates, the same way;
//! - [`claimed`]: the prover's results as plain data for the cross-check.

pub mod certificate_file;
mod checks;
mod claimed;
mod code;
mod controller;
mod design;
mod formulas;
mod robot;
mod summary;

pub use checks::code_checks;
pub use controller::{Controller, FunctionCost, RobotCode};
pub use design::{
    chained, chained_inputs, chained_with_work, finish, from_spec, from_spec_within, work_of_chained, work_of_spec,
};
pub use formulas::Formulas;
pub use robot::robot;
pub use summary::DesignSummary;
