//! The certificate file of a design (`--certificate`): the design rebuilt on
//! the symbolic thread (plant, design, law: cheap beside the certificate) and
//! written out by [`crate::certificate::file`], with the emitted program and
//! the hashes of the files the run writes.

use std::path::Path;

use serde_json::{Value, json};

use crate::certificate::coordinates_file::coordinates_certificate;
use crate::certificate::file::certificate_file;
use crate::certificate::robot_file::robot_certificate;
use crate::control_law::ControlLaw;
use crate::design::Design;
use crate::notation::program::Program;
use crate::plant::Plant;
use crate::robot::{RobotKind, RobotModel};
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

/// The certificate file of the robot `kind`: the chained law of its order
/// (with `chained_program`, the `control` its files embed) extended by
/// [`crate::certificate::robot_file`] with the robot's `program`.
pub fn of_robot(
    kind: RobotKind,
    program: Option<Program>,
    chained_program: Option<Program>,
    files: Vec<(String, String)>,
) -> Result<Value, crate::Error> {
    symbolic_thread::try_run(move || -> Result<Value, crate::Error> {
        let robot = RobotModel::of(kind);
        let n = robot.z.len();
        let plant = Plant::chained(n);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        let input = json!({ "kind": "robot", "model": kind.module(), "order": n });
        let chained = certificate_file(input, &plant, &design, &law, chained_program.as_ref(), &files);
        let program = program.ok_or_else(|| crate::Error::CertificateFile("the robot has no program".into()))?;
        robot_certificate(chained, &robot, &program).map_err(crate::Error::CertificateFile)
    })?
}

/// The certificate file of the spec at `path` (read again, once: its text is the input).
pub fn of_spec(path: &Path, program: Option<Program>, files: Vec<(String, String)>) -> Result<Value, crate::Error> {
    let spec = crate::spec::load(path)?;
    symbolic_thread::try_run(move || -> Result<Value, crate::Error> {
        let (plant, design) = spec.build()?;
        let law = ControlLaw::derive(&plant, &design);
        let input = json!({ "kind": "spec", "name": spec.name(), "text": spec.source });
        let file = certificate_file(input, &plant, &design, &law, program.as_ref(), &files);
        Ok(coordinates_certificate(file, &plant, program.as_ref()))
    })?
}
