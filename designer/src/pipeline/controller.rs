//! [`Controller`]: what the design step returns — the certificate, the
//! derived formulas, the code — as plain data.

use serde::Serialize;

use super::formulas::Formulas;
use super::summary::DesignSummary;
use crate::certificate::{Check, Verdict};
use crate::codegen;
use crate::notation::expr::OpCount;
use crate::notation::program::Program;
use crate::paper::Erratum;

/// Operation count of one emitted function.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FunctionCost {
    /// The function.
    pub function: &'static str,
    /// Its operations.
    pub ops: OpCount,
    /// The operations of the same function factored by hand
    /// ([`codegen::hand`]), where the design has such a baseline.
    pub hand: Option<OpCount>,
}

/// Everything the design step found and produced, as plain data.
#[derive(Clone, Debug)]
pub struct Controller {
    /// The generated module's name (`order6`, `brockett`, `car_trailer`).
    pub name: String,
    /// What the plant is (`the chained-form system of order 6`).
    pub title: String,
    /// The number of state coordinates `n` (for a robot: of its chained form).
    pub order: usize,
    /// The proposition the design instantiates.
    pub source: String,
    /// The checks of the certificate, including the faithfulness of the code.
    pub checks: Vec<Check>,
    /// Derived formulas (empty when the law is not polynomial).
    pub formulas: Formulas,
    /// The printed paper against the derivation.
    pub errata: Vec<Erratum>,
    /// The declared parameters and their signs.
    pub parameters: Vec<crate::algebra::Parameter>,
    /// The plant and design, one line each, in the paper's notation.
    pub summary: DesignSummary,
    /// The generated Rust file (`orderN.rs`, a spec's `<name>.rs`, a robot's
    /// `<module>.rs`), when the certificate allowed generating it.
    pub code: Option<String>,
    /// Operation counts of the emitted functions.
    pub costs: Vec<FunctionCost>,
    /// The certified straight-line program behind `code`, for other backends
    /// (C: [`codegen::c`]); present exactly when `code` is.
    pub program: Option<Program>,
    /// For a robot's controller ([`robot`]), what the robot adds; `None` for
    /// the chained form and spec designs.
    pub robot: Option<RobotCode>,
    /// The LaSalle step ([`crate::lasalle`]): the largest invariant set in
    /// `{Q = 0}`, when the certificate proves `V̇ = −Q ≤ 0`.
    pub invariant_sets: Option<crate::lasalle::Rendered>,
}

/// What a robot's controller adds to a [`Controller`].
#[derive(Clone, Debug)]
pub struct RobotCode {
    /// The domain of the transformation, in words.
    pub domain: String,
    /// Its C files: the robot's own (`epd_<robot>.{h,c}`, `epd_<robot>f.{h,c}`)
    /// and the chained law's they include; empty unless every condition holds.
    pub c_files: Vec<codegen::c::CFile>,
    /// The program of the chained law the robot's files embed (its
    /// `control`), for the certificate file; `None` unless every condition holds.
    pub chained_program: Option<crate::notation::program::Program>,
}

impl Controller {
    /// Whether every check holds.
    pub fn holds(&self) -> bool {
        self.checks.iter().all(|c| c.verdict == Verdict::Holds)
    }

    /// The checks that do not hold.
    pub fn failures(&self) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(|c| c.verdict != Verdict::Holds)
    }

    /// What the C files' header comments say about the design.
    pub(crate) fn c_about(&self) -> codegen::c::About {
        codegen::c::About {
            module: self.name.clone(),
            title: self.title.clone(),
            source: self.source.clone(),
            plant: self.summary.plant.clone(),
            partition: self.summary.partition.clone(),
            coordinates: self.summary.coordinates.clone().unwrap_or_default(),
            parameters: self
                .parameters
                .iter()
                .map(|p| format!("{} {}", p.name, p.assumption.relation()))
                .collect::<Vec<_>>()
                .join(", "),
            certificate: self.checks.iter().map(Check::line).collect(),
        }
    }
}
