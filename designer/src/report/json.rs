//! The certificate as JSON (`--report FILE`, or [`crate::Certified::certificate`]
//! from the library), and back: [`Report`] is the typed certificate, and
//! [`Report::from_json`] reads a file written by any build with the same
//! [`SCHEMA_VERSION`].
//!
//! Schema (version 1), one object:
//!
//! | field | type | meaning |
//! |---|---|---|
//! | `schema_version` | integer | `1`; bumped on any incompatible change |
//! | `generator` | string | `designer <version>` |
//! | `name` | string | the generated module's name: `orderN`, the spec's `name`, or the robot's module (`car_trailer`) |
//! | `order` | integer | `n`, the dimension of the state |
//! | `source` | string | the proposition the design instantiates |
//! | `holds` | bool | every condition holds |
//! | `parameters` | array of `{name, assumption}` | declared signs (`> 0`, `>= 0`) |
//! | `conditions` | array of condition objects (below) | one per check, in the order they were checked |
//! | `derived` | object | `u`, `energy_shaping`, `pumping_damping`, `shifted_energy`, `shifted_energy_rate`, `zero_dynamics` (`[name, formula]` pairs), `dissipation`: strings in the paper's notation |
//! | `paper` | array of `{location, printed, agrees, finding}` | the printed formulas against the derived ones |
//! | `costs` | array of `{function, ops: {mul, add, neg, div}, hand}` | operations per call of each emitted function; `hand` is the same `{mul, add, neg, div}` for the law factored by hand (`control`, `energy_shaping`, `pumping_damping` of the chained form; see `codegen::hand`), else `null` |
//! | `invariant_sets` | object or `null` | the LaSalle step (`docs/invariant-sets.md`): `statement`, `found`, `trajectories_bounded`, `sets` (each `{equations, kind, equilibria, paper}`, `kind` one of `target`, `undesired`, `unclassified`); `null` when the certificate does not prove `V̇ = −Q ≤ 0`; absent in reports written before it (read as `null`) |
//!
//! A condition object:
//!
//! | field | type | meaning |
//! |---|---|---|
//! | `id` | string | stable identifier, e.g. `C1.matching`, `C2.epd`, `emit.faithful` |
//! | `condition` | string | the condition in the paper's notation |
//! | `source` | string | where in the paper it comes from |
//! | `verdict` | string | `holds`, `fails` or `not_proven` |
//! | `detail` | string | why it holds, or what fails |
//! | `residual` | string or `null` | the first nonzero residual terms or the counterexample; `null` unless it fails |
//!
//! ```
//! use designer::report::json::Report;
//! use designer::Verdict;
//!
//! let text = r#"{"schema_version": 1, "generator": "designer 0.1.0", "name": "order3", "order": 3,
//!   "source": "Proposition 2", "holds": true, "parameters": [],
//!   "conditions": [{"id": "C1.matching", "condition": "…", "source": "C1",
//!                   "verdict": "holds", "detail": "…", "residual": null}],
//!   "derived": {}, "paper": [], "costs": []}"#;
//! let report = Report::from_json(text)?;
//! assert_eq!(report.condition("C1.matching").unwrap().verdict, Verdict::Holds);
//! # Ok::<(), designer::report::json::ReadError>(())
//! ```

use serde::{Deserialize, Serialize};

use crate::certificate::Verdict;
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
    pub verdict: Verdict,
    /// Why it holds, or what fails.
    pub detail: String,
    /// The residual or counterexample, when it fails.
    pub residual: Option<String>,
}

/// A declared parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DeclaredParameter {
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
    /// The generated module's name (`order6`, `brockett`); empty when read
    /// from a report of a build that did not write it.
    #[serde(default)]
    pub name: String,
    /// The order `n` (the dimension of the state).
    pub order: usize,
    /// The proposition.
    pub source: String,
    /// Whether every condition holds.
    pub holds: bool,
    /// Declared parameters.
    pub parameters: Vec<DeclaredParameter>,
    /// One entry per condition.
    pub conditions: Vec<Condition>,
    /// Derived formulas.
    pub derived: serde_json::Value,
    /// Printed formulas against derived ones.
    pub paper: serde_json::Value,
    /// Operation counts.
    pub costs: serde_json::Value,
    /// The LaSalle step: the largest invariant set in `{Q = 0}` (`null` when
    /// the certificate does not prove `V̇ = −Q ≤ 0`).
    #[serde(default)]
    pub invariant_sets: serde_json::Value,
}

impl Report {
    /// The report of a design.
    pub fn new(c: &Controller) -> Report {
        let parameters = c
            .parameters
            .iter()
            .map(|p| DeclaredParameter { name: p.name.clone(), assumption: p.assumption.relation().into() })
            .collect();
        let conditions = c
            .checks
            .iter()
            .map(|k| Condition {
                id: k.id.to_string(),
                condition: k.condition.clone(),
                source: k.source.to_string(),
                verdict: k.verdict,
                detail: k.detail.clone(),
                residual: k.residual.clone(),
            })
            .collect();
        Report {
            schema_version: SCHEMA_VERSION,
            generator: format!("designer {}", env!("CARGO_PKG_VERSION")),
            name: c.name.clone(),
            order: c.order,
            source: c.source.clone(),
            holds: c.holds(),
            parameters,
            conditions,
            derived: serde_json::to_value(&c.formulas).unwrap_or_default(),
            paper: serde_json::to_value(&c.errata).unwrap_or_default(),
            costs: serde_json::to_value(&c.costs).unwrap_or_default(),
            invariant_sets: serde_json::to_value(&c.invariant_sets).unwrap_or_default(),
        }
    }

    /// Reads a report back, refusing a schema version this build does not write.
    pub fn from_json(text: &str) -> Result<Report, ReadError> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(ReadError::Json)?;
        match value.get("schema_version").and_then(serde_json::Value::as_u64) {
            Some(v) if v == u64::from(SCHEMA_VERSION) => serde_json::from_value(value).map_err(ReadError::Json),
            found => Err(ReadError::Version { found }),
        }
    }

    /// The condition with identifier `id` (`C1.matching`).
    pub fn condition(&self, id: &str) -> Option<&Condition> {
        self.conditions.iter().find(|c| c.id == id)
    }

    /// The conditions that do not hold.
    pub fn failures(&self) -> impl Iterator<Item = &Condition> {
        self.conditions.iter().filter(|c| c.verdict != Verdict::Holds)
    }

    /// Pretty-printed JSON with a trailing newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }
}

/// Why a JSON certificate could not be read back.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// Not JSON, or not of this schema.
    #[error("not a designer certificate: {0}")]
    Json(serde_json::Error),
    /// Written with another schema version.
    #[error("certificate schema_version {} is not {SCHEMA_VERSION}, the version this build reads", found.map_or("missing".to_string(), |v| v.to_string()))]
    Version {
        /// The version found, if any.
        found: Option<u64>,
    },
}
