//! The checker's tests, one binary: the hand-built order-3 certificate and
//! its tamper corpus, the command line, the format reference's example, and
//! random corruptions.

mod binary;
mod certificate;
mod common;
mod format_example;
mod robustness;
