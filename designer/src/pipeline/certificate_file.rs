//! The certificate file of a design (`--certificate`): the design rebuilt on
//! the symbolic thread (plant, design, law: cheap beside the certificate) and
//! written out by [`crate::certificate::file`], with the emitted program and
//! the hashes of the files the run writes.

use std::path::Path;

use serde_json::{Value, json};

use crate::certificate::file::certificate_file;
use crate::control_law::ControlLaw;
use crate::design::Design;
use crate::notation::program::Program;
use crate::plant::Plant;
use crate::symbolic_thread;

/// The certificate file of the chained form of order `n`.
pub fn of_chained(n: usize, program: Option<Program>, files: Vec<(String, String)>) -> Result<Value, crate::Error> {
    Ok(symbolic_thread::try_run(move || {
        let plant = Plant::chained(n);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        certificate_file(json!({ "kind": "order", "order": n }), &plant, &design, &law, program.as_ref(), &files)
    })?)
}

/// The certificate file of the spec at `path` (read again, once: its text is the input).
pub fn of_spec(path: &Path, program: Option<Program>, files: Vec<(String, String)>) -> Result<Value, crate::Error> {
    let spec = crate::spec::load(path)?;
    symbolic_thread::try_run(move || -> Result<Value, crate::Error> {
        let (plant, design) = spec.build()?;
        let law = ControlLaw::derive(&plant, &design);
        let input = json!({ "kind": "spec", "name": spec.name(), "text": spec.source });
        Ok(certificate_file(input, &plant, &design, &law, program.as_ref(), &files))
    })?
}
