//! Designs, certifies and emits energy pumping-and-damping IDA-PBC controllers
//! for nonholonomic systems in chained form (Yi, Ortega, Zhang).
//!
//! One entry, [`Config`]: what to design (an order of the chained form, a
//! spec file, or a robot in its own coordinates), where the outputs go. [`Config::design`] returns a
//! [`Controller`] — the certificate as typed [`Check`]s, the derived formulas,
//! the code — and [`Controller::files`] its code in a [`Lang`], as [`Files`]
//! that [`Files::write_to`] writes and [`Files::diff`] compares. The terminal
//! calls [`Config::emit`] (the CLI's `designer --order N`), [`Config::emit_to`]
//! and [`Config::emit_c_to`] (build scripts) and [`Config::check`] (`--check`)
//! are those steps in one call, with the input and every output path checked
//! before the design and the files written all or none.
//!
//! # Example: a build script
//!
//! The build script of the `build-script` consumer crate
//! (`designer/examples/consumers/build-script/`, built and run by
//! `designer/tests/consumers.rs`): it designs order 6 into `OUT_DIR`, and the
//! crate `include!`s it.
//!
//! `no_run`: Symbolica without a licence key allows one Symbolica thread per
//! user at a time, so doctests (which may run in parallel processes) must not
//! call it; the consumer test runs this file.
//!
#![doc = concat!("```no_run\n", include_str!("../examples/consumers/build-script/build.rs"), "```")]
//!
//! # Layers
//!
//! The modules are private and point down only (`designer/tests/layers.rs`;
//! the map is `docs/ARCHITECTURE.md#layers`): `error`, `formula`, `work_counters` and
//! `hybrid` (the exact constants of `epd-park`)
//! at the bottom; `algebra` is the exact arithmetic (Symbolica, ℚ[x, γ, β])
//! and `generated_lib` reads the generated crate's `lib.rs`; `plant`, `robot`,
//! `notation` (printing and factoring) and `symbolic_thread` (where Symbolica runs)
//! sit on it; `design`, then `control_law` and `spec`, are the paper's ideas
//! and the input; `certificate` proves and `codegen` emits, neither importing
//! the other; `crosscheck` re-proves the certificate independently and
//! `paper` sets the printed formulas against the derived ones; `pipeline`
//! runs them on the symbolic thread; `report`, `synthesis`, `config` and
//! `cli` face the user, and `fuzzing` holds the property of the `cli_args`
//! fuzz target. The numeric half — the reference, the closed-loop
//! simulation, sweeps, the paper's experiments, the file writes — is the
//! Symbolica-free crate [`designer_sim`]; the file writes, [`ORDERS`] and the
//! command-line helpers both binaries use are the leaf crate [`designer_common`]'s.
#![warn(missing_docs)]

mod algebra;
mod budget;
mod certificate;
mod cli;
mod codegen;
mod config;
mod control_law;
mod crosscheck;
mod design;
mod error;
mod formula;
mod fuzzing;
mod generated_lib;
mod hybrid;
mod lasalle;
mod notation;
mod paper;
mod pipeline;
mod plant;
mod progress;
pub mod report;
mod robot;
mod spec;
mod symbolic_thread;
mod synthesis;
mod work_counters;

pub use algebra::{Assumption, Parameter};
pub use certificate::{Check, Verdict};
pub use config::{
    Certified, Config, Drift, Emission, File, Files, Lang, ORDERS, Source, default_c_dir, default_out_dir,
};
pub use error::{Error, Failure, LimitExceeded, SpecError, TemplateError};
pub use notation::expr::OpCount;
pub use paper::Erratum;
pub use pipeline::{Controller, DesignSummary, Formulas, FunctionCost, RobotCode};
pub use robot::{RobotKind, UnknownRobot};
pub use symbolic_thread::lock_path;

/// Not API: the modules as this workspace's acceptance tests, fuzz targets,
/// benchmarks and the `designer` binary reach into them. May change at any
/// commit.
#[doc(hidden)]
pub mod internal {
    /// `algebra`.
    pub mod algebra {
        pub use crate::algebra::*;
    }
    /// `certificate`.
    pub mod certificate {
        pub use crate::certificate::*;
    }
    /// `cli`.
    pub mod cli {
        pub use crate::cli::*;
    }
    /// `codegen`.
    pub mod codegen {
        pub use crate::codegen::*;
    }
    /// `control_law`.
    pub mod control_law {
        pub use crate::control_law::*;
    }
    /// `design`.
    pub mod design {
        pub use crate::design::*;
    }
    /// `symbolic_thread`.
    pub mod symbolic_thread {
        pub use crate::symbolic_thread::*;
    }
    /// `formula`.
    pub mod formula {
        pub use crate::formula::*;
    }
    /// `fuzzing`.
    pub mod fuzzing {
        pub use crate::fuzzing::*;
    }
    /// `lasalle`.
    pub mod lasalle {
        pub use crate::lasalle::*;
    }
    /// `notation`.
    pub mod notation {
        pub use crate::notation::*;
    }
    /// `pipeline`.
    pub mod pipeline {
        pub use crate::pipeline::*;
    }
    /// `plant`.
    pub mod plant {
        pub use crate::plant::*;
    }
    /// `robot`.
    pub mod robot {
        pub use crate::robot::*;
    }
    /// `spec`.
    pub mod spec {
        pub use crate::spec::*;
    }
    /// `synthesis`.
    pub mod synthesis {
        pub use crate::synthesis::*;
    }
    /// `work_counters`.
    pub mod work_counters {
        pub use crate::work_counters::*;
    }
}
