//! Designs, certifies and emits energy pumping-and-damping IDA-PBC controllers
//! for nonholonomic systems in chained form (Yi, Ortega, Zhang).

pub mod algebra;
pub mod certificate;
pub mod control_law;
pub mod design;
pub mod engine;
pub mod plant;
