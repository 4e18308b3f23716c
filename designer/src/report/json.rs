//! The certificate as JSON (`--report FILE`).
//!
//! Schema (version 1), one object:
//!
//! | field | type | meaning |
//! |---|---|---|
//! | `schema_version` | integer | `1`; bumped on any incompatible change |
//! | `generator` | string | `designer <version>` |
//! | `order` | integer | `n` |
//! | `source` | string | the proposition the design instantiates |
//! | `holds` | bool | every condition holds |
//! | `parameters` | array of `{name, assumption}` | declared signs (`> 0`, `>= 0`) |
//! | `conditions` | array of `{id, condition, source, verdict, detail, residual}` | one per check; `verdict` is `holds`, `fails` or `not_proven`; `residual` is `null` unless it fails |
//! | `derived` | object | `u`, `energy_shaping`, `pumping_damping`, `shifted_energy`, `shifted_energy_rate`, `zero_dynamics` (`[name, formula]` pairs), `dissipation`: strings in the paper's notation |
//! | `paper` | array of `{location, printed, agrees, finding}` | the printed formulas against the derived ones |
//! | `costs` | array of `{function, ops: {mul, add, neg}, hand}` | operations per call of each emitted function; `hand` is the same `{mul, add, neg}` for the law factored by hand (`control`, `energy_shaping`, `pumping_damping` of the chained form; see `codegen::hand`), else `null` |

use serde::{Deserialize, Serialize};

use crate::algebra::Assumption;
use crate::pipeline::Controller;

/// The version of the schema written by this build.
pub const SCHEMA_VERSION: u32 = 1;

/// One condition in the JSON report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Condition {
    /// Stable identifier (`C1.matching`).
    pub id: String,
    /// The condition in the paper's notation.
    pub condition: String,
    /// Where in the paper it comes from.
    pub source: String,
    /// `holds`, `fails` or `not_proven`.
    pub verdict: String,
    /// Why it holds, or what fails.
    pub detail: String,
    /// The residual or counterexample, when it fails.
    pub residual: Option<String>,
}

/// A declared parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    /// Its name.
    pub name: String,
    /// `> 0` or `>= 0`.
    pub assumption: String,
}

/// The whole JSON document.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// See [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// `designer <version>`.
    pub generator: String,
    /// The order `n`.
    pub order: usize,
    /// The proposition.
    pub source: String,
    /// Whether every condition holds.
    pub holds: bool,
    /// Declared parameters.
    pub parameters: Vec<Parameter>,
    /// One entry per condition.
    pub conditions: Vec<Condition>,
    /// Derived formulas.
    pub derived: serde_json::Value,
    /// Printed formulas against derived ones.
    pub paper: serde_json::Value,
    /// Operation counts.
    pub costs: serde_json::Value,
}

impl Report {
    /// The report of a design.
    pub fn new(c: &Controller) -> Report {
        let parameters = c
            .parameters
            .iter()
            .map(|p| Parameter {
                name: p.name.clone(),
                assumption: match p.assumption {
                    Assumption::Positive => "> 0".into(),
                    Assumption::Nonnegative => ">= 0".into(),
                },
            })
            .collect();
        let conditions = c
            .checks
            .iter()
            .map(|k| Condition {
                id: k.id.to_string(),
                condition: k.condition.clone(),
                source: k.source.to_string(),
                verdict: serde_json::to_value(k.verdict)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default(),
                detail: k.detail.clone(),
                residual: k.residual.clone(),
            })
            .collect();
        Report {
            schema_version: SCHEMA_VERSION,
            generator: format!("designer {}", env!("CARGO_PKG_VERSION")),
            order: c.order,
            source: c.source.clone(),
            holds: c.holds(),
            parameters,
            conditions,
            derived: serde_json::to_value(&c.formulas).unwrap_or_default(),
            paper: serde_json::to_value(&c.errata).unwrap_or_default(),
            costs: serde_json::to_value(&c.costs).unwrap_or_default(),
        }
    }

    /// Pretty-printed JSON with a trailing newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }
}
