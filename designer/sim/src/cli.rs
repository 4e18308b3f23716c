//! The command line of the numeric subcommands `simulate`, `sweep` and
//! `experiments`: their flags, and a thin layer over [`crate::Setup::run`],
//! [`crate::sweep_line`], [`crate::sweep_grid`] and [`crate::experiments`].
//! A refusal of the library ([`crate::Error`]) already names the flag and the
//! accepted range and is printed as it is; what only the command line can
//! check (`--x0` against `--order`, `--grid` against `--vary`) is an
//! [`Error`] of its own. Nothing here touches Symbolica.
//!
//! The binary `designer-sim` runs [`main_with`]; `designer` holds the same
//! [`SimulateArgs`], [`SweepArgs`] and [`ExperimentsArgs`] in its own
//! subcommands and calls the same [`simulate`], [`sweep`] and [`experiments`].
//!
//! Exit codes: 0 when the run finished; 1 when `simulate`'s run stopped
//! before `--t-end` or `sweep` found no boundary; 2 for bad input or an
//! unusable output path ([`Error::exit_code`]), before anything is written.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{ArgGroup, Args, Parser, Subcommand, ValueEnum};
use designer_common::cli::{ParseError, parse_or_exit, parse_order, parse_vector};

use crate::error::finite;
use crate::simulate::limits::value;
use crate::{
    Axis, Classification, Criteria, Implementation, Interval, LawKind, Noise, Outcome, Quantity, Range, Reason, Setup,
    SweepHorizon, Tolerances,
};

/// Simulates the closed loops of the certified EPD IDA-PBC controllers and the
/// classic baselines, sweeps where they stop working, and reproduces the
/// paper's experiments (no Symbolica).
#[derive(Debug, Parser)]
// Without a subcommand: one line of error (clap's default would print the whole help).
#[command(name = "designer-sim", version, about, long_about = None, arg_required_else_help = false)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// The subcommands (`designer` has the same three); each one's help text is
// the doc comment of its `Args` struct.
#[derive(Debug, Subcommand)]
enum Command {
    Simulate(SimulateArgs),
    Sweep(SweepArgs),
    Experiments(ExperimentsArgs),
    Parking(crate::robot::cli::ParkingArgs),
}

/// A command line refused, or an output that cannot be used: the one line
/// the binaries print after `error: ` (naming the flag), exit code 2
/// ([`Error::exit_code`]). Nothing was run or written.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// What the numeric library refused (its message names the flag).
    #[error(transparent)]
    Refused(#[from] crate::Error),
    /// A robot flag refused (`--robot`, `--pose`, `--wheelbase`, `--hitch`,
    /// `--law`, `parking --count`), or what the library refused of a robot run.
    #[error("{0}")]
    Robot(#[from] crate::robot::cli::Refusal),
    /// `--x0` has another number of entries than `--order` says.
    #[error("--x0 has {entries} entries but --order is {order}: give exactly {order} numbers")]
    X0Length {
        /// Entries of `--x0`.
        entries: usize,
        /// `--order`.
        order: usize,
    },
    /// `--vary` or `--grid` names no axis.
    #[error("{flag}: {source}")]
    Axis {
        /// `--vary` or `--grid`.
        flag: &'static str,
        /// [`crate::Error::Axis`].
        source: crate::Error,
    },
    /// `--from` and `--to` are equal.
    #[error("--from and --to must differ, both are {}", crate::simulate::limits::value(*value))]
    EmptyInterval {
        /// Their value.
        value: f64,
    },
    /// `--grid` names the axis `--vary` names.
    #[error("--grid must differ from --vary (both are {axis})")]
    SameAxes {
        /// The axis, as a CSV column (`x4`, `gamma`).
        axis: String,
    },
    /// `--grid` without `--grid-from` and `--grid-to`.
    #[error("--grid needs --grid-from and --grid-to")]
    GridEnds,
    /// `--grid` without `--out`.
    #[error("--out DIR is required with --grid (sweep.csv and the heat map go there)")]
    GridOut,
    /// `--law epd-park` without `--grid`.
    #[error(
        "--law epd-park needs --grid: the line mode bisects the EPD law's boundaries, which epd-park does not have"
    )]
    ParkLine,
    /// `--budget` beyond `--t-end`.
    #[error(
        "--budget {} is beyond --t-end {}: the direct integration must reach the budget",
        value(*budget),
        value(*t_end)
    )]
    BudgetBeyondHorizon {
        /// `--budget`.
        budget: f64,
        /// `--t-end`.
        t_end: f64,
    },
}

impl Error {
    /// The exit code of a refused command: 2.
    pub fn exit_code(&self) -> ExitCode {
        ExitCode::from(2)
    }
}

/// Parses `args` (`args[0]` is the program name) and runs; every error is
/// one line on stderr.
pub fn main_with(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    let cli: Cli = match parse_or_exit(args) {
        Ok(cli) => cli,
        Err(code) => return code,
    };
    run(cli.command).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        e.exit_code()
    })
}

/// Runs one subcommand.
fn run(command: Command) -> Result<ExitCode, Error> {
    match command {
        Command::Simulate(args) => simulate(args),
        Command::Sweep(args) => sweep(args),
        Command::Experiments(args) => experiments(args),
        Command::Parking(args) => Ok(crate::robot::cli::parking(args)?),
    }
}

/// `--controller`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum ControllerArg {
    /// EPD IDA-PBC (Proposition 2 / 4).
    Epd,
    /// Pomet's time-varying law (n = 3).
    Pomet,
    /// Astolfi's discontinuous law (n = 3).
    Astolfi,
}

/// `--implementation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum ImplementationArg {
    /// The generated controller when the order is compiled in, else the nalgebra reference.
    Auto,
    /// The generated controller only.
    Generated,
    /// The nalgebra reference of the general formula.
    Reference,
}

/// Flags shared by `simulate` and `sweep`: the plant, the law and the integrator.
#[derive(Debug, Args)]
struct LoopArgs {
    /// Order n of the chained form (3 ≤ n ≤ 400).
    #[arg(long, value_name = "N", value_parser = parse_order, allow_negative_numbers = true, requires = "x0")]
    order: Option<usize>,
    /// γ > 0, gain of the pumping-and-damping term.
    #[arg(long, value_name = "G", default_value_t = 1.0, allow_hyphen_values = true)]
    gamma: f64,
    /// β ≥ 0, target level of H_ℓ (0 regulates the state to the origin).
    #[arg(long, value_name = "B", default_value_t = 0.0, allow_hyphen_values = true)]
    beta: f64,
    /// Initial state, N comma-separated numbers, e.g. 3,2,2.
    #[arg(long, value_name = "X1,X2,...", value_parser = parse_state, allow_hyphen_values = true, requires = "order")]
    x0: Option<State>,
    /// Relative tolerance of the adaptive Dormand–Prince 5(4) steps.
    #[arg(long, value_name = "TOL", default_value_t = Tolerances::default().rtol)]
    rtol: f64,
    /// Absolute tolerance of the adaptive Dormand–Prince 5(4) steps.
    #[arg(long, value_name = "TOL", default_value_t = Tolerances::default().atol)]
    atol: f64,
    /// Where the EPD law is evaluated.
    #[arg(long, value_enum, default_value_t = ImplementationArg::Auto)]
    implementation: ImplementationArg,
    /// Stop a run when |x| grows past this bound.
    #[arg(long, value_name = "BOUND", default_value_t = crate::simulate::BLOW_UP)]
    blow_up: f64,
}

/// Simulate the closed loop (EPD, or Pomet's / Astolfi's baseline) and plot it:
/// the chained form (--order N --x0 …) or a wheeled robot in the plane
/// (--robot unicycle|car|car-trailer --pose …).
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("plant").required(true).args(["order", "robot"])))]
pub struct SimulateArgs {
    #[command(flatten)]
    common: LoopArgs,
    #[command(flatten)]
    robot: crate::robot::cli::RobotArgs,
    /// Horizon T > 0 (the last row of trajectory.csv is at t = T).
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    t_end: f64,
    /// The feedback law (pomet and astolfi exist for --order 3 only).
    #[arg(long, value_enum, default_value_t = ControllerArg::Epd)]
    controller: ControllerArg,
    /// Measurement noise: uniform in [−A, A] on every state, held for --noise-dt.
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    noise: Option<f64>,
    /// Sample time of the noise (a new sample every DT seconds; needs --noise).
    #[arg(long, value_name = "DT", default_value_t = 0.01, allow_hyphen_values = true, requires = "noise")]
    noise_dt: f64,
    /// Seed of the noise.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Fixed RK4 step of noisy runs (shortened to divide each hold interval; needs --noise).
    #[arg(long, value_name = "H", default_value_t = 0.001, allow_hyphen_values = true, requires = "noise")]
    step: f64,
    /// Interval between the rows of trajectory.csv.
    #[arg(long, value_name = "DT", default_value_t = 0.01, allow_hyphen_values = true)]
    dt_out: f64,
    /// Settling band, as a fraction of the initial error.
    #[arg(long, value_name = "FRACTION", default_value_t = crate::simulate::BAND, allow_hyphen_values = true)]
    band: f64,
    /// Directory for trajectory.csv, trajectory.svg and trajectory.png (must exist).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// Classify runs along a line (bisecting the boundary) or on a grid.
#[derive(Debug, Args)]
#[command(mut_arg("order", |a| a.required(true)), mut_arg("x0", |a| a.required(true)))]
pub struct SweepArgs {
    #[command(flatten)]
    common: LoopArgs,
    /// The parameter to vary: x1..xN (that entry of --x0), gamma or beta.
    #[arg(long, value_name = "AXIS")]
    vary: String,
    /// First value of --vary.
    #[arg(long, value_name = "V", allow_hyphen_values = true)]
    from: f64,
    /// Last value of --vary.
    #[arg(long, value_name = "V", allow_hyphen_values = true)]
    to: f64,
    /// Line mode: points of the first (parallel) scan before bisecting.
    #[arg(long, value_name = "K", default_value_t = 9)]
    scan: usize,
    /// Line mode: bisect until the bracket is this narrow.
    #[arg(long, value_name = "W", default_value_t = 1e-4, allow_hyphen_values = true)]
    resolution: f64,
    /// Time budget: *target* means √(Hs² + x3²) ≤ --target-tol by t = T [default: 400, or --t-end if shorter].
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    budget: Option<f64>,
    /// Horizon of the direct integration (past the budget in windows [t, 2t]); a run in the slow regime is handed
    /// to the reduced model, one still undecided at T is reported undecided.
    #[arg(long, value_name = "T", default_value_t = crate::sweep::DEFAULT_T_END, allow_hyphen_values = true)]
    t_end: f64,
    /// Check the class every this many seconds up to the budget (a decided run stops there).
    #[arg(long, value_name = "DT", default_value_t = 0.5, allow_hyphen_values = true)]
    check_every: f64,
    /// Target when √(2V) = √(Hs² + x3²) ≤ this.
    #[arg(long, value_name = "TOL", default_value_t = Criteria::default().target_tol)]
    target_tol: f64,
    /// Undesired set when |x2| and |x1 + x3x4 + … + x(n−1)xn| ≤ this …
    #[arg(long, value_name = "TOL", default_value_t = Criteria::default().set_tol)]
    set_tol: f64,
    /// … and Hs ≥ this and |x3| ≥ this.
    #[arg(long, value_name = "TOL", default_value_t = Criteria::default().away_tol)]
    away_tol: f64,
    /// Grid mode: the second parameter (x1..xN, gamma or beta).
    #[arg(long, value_name = "AXIS")]
    grid: Option<String>,
    /// Grid mode: first value of --grid.
    #[arg(long, value_name = "V", allow_hyphen_values = true, requires = "grid")]
    grid_from: Option<f64>,
    /// Grid mode: last value of --grid.
    #[arg(long, value_name = "V", allow_hyphen_values = true, requires = "grid")]
    grid_to: Option<f64>,
    /// Grid mode: values of --grid.
    #[arg(long, value_name = "M", default_value_t = 12)]
    grid_steps: usize,
    /// Grid mode: values of --vary.
    #[arg(long, value_name = "N", default_value_t = 12)]
    steps: usize,
    /// Directory for sweep.csv, sweep.svg and sweep.png (required in grid mode).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// The closed loop: epd (the certified law; its runs classified) or epd-park (the certified law with the
    /// escape of docs/reach.md; target by the budget or not — grid mode only).
    #[arg(long, value_enum, value_name = "LAW", default_value_t = SweptLawArg::Epd)]
    law: SweptLawArg,
}

/// `sweep --law`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum SweptLawArg {
    /// The certified EPD law.
    Epd,
    /// The certified law as the main mode of epd-park.
    EpdPark,
}

/// Run the paper's experiments E1–E4 and write the figures and report.md.
#[derive(Debug, Args)]
pub struct ExperimentsArgs {
    /// Directory for the figures, the CSV files and report.md (must exist).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// A comma-separated vector given on the command line.
#[derive(Clone, Debug, PartialEq)]
struct State(Vec<f64>);

fn parse_state(s: &str) -> Result<State, ParseError> {
    parse_vector(s).map(State)
}

/// `--out DIR`: a writable directory in which each of `names` is absent or a
/// regular file.
fn out_dir<'a>(dir: &Path, names: impl IntoIterator<Item = &'a str>) -> Result<(), Error> {
    designer_common::output::writable_files("--out", dir, names).map_err(|e| Error::Refused(e.into()))
}

/// The files of a grid sweep.
const GRID_FILES: [&str; 3] = ["sweep.csv", "sweep.svg", "sweep.png"];

impl LoopArgs {
    fn setup(&self, t_end: f64) -> Result<Setup, Error> {
        // clap requires both (sweep), or both unless --robot (simulate, which then never gets here).
        let (Some(order), Some(State(x0))) = (self.order, &self.x0) else {
            unreachable!("clap requires --order with --x0");
        };
        if x0.len() != order {
            return Err(Error::X0Length { entries: x0.len(), order });
        }
        let mut setup = Setup::epd(self.gamma, self.beta, x0, t_end);
        setup.tolerances = Tolerances { rtol: self.rtol, atol: self.atol };
        setup.blow_up = self.blow_up;
        setup.implementation = match self.implementation {
            ImplementationArg::Auto => Implementation::Auto,
            ImplementationArg::Generated => Implementation::Generated,
            ImplementationArg::Reference => Implementation::Reference,
        };
        Ok(setup)
    }
}

/// `simulate …`: validates (one line naming the flag, before anything is
/// integrated or written), runs, writes `trajectory.csv`, `.svg` and `.png`
/// into `--out`, prints the summary. Exit code 1 when the run stopped before
/// `--t-end` (what was integrated is written).
pub fn simulate(args: SimulateArgs) -> Result<ExitCode, Error> {
    if args.robot.robot.is_some() {
        let c = &args.common;
        let settings = crate::robot::cli::RunSettings {
            gains: crate::robot::Gains { gamma: c.gamma, beta: c.beta },
            t_end: args.t_end,
            dt_out: args.dt_out,
            tolerances: Tolerances { rtol: c.rtol, atol: c.atol },
            out: &args.out,
        };
        return Ok(crate::robot::cli::simulate(&args.robot, settings)?);
    }
    let mut setup = args.common.setup(args.t_end)?;
    setup.kind = match args.controller {
        ControllerArg::Epd => LawKind::Epd,
        ControllerArg::Pomet => LawKind::Pomet,
        ControllerArg::Astolfi => LawKind::Astolfi,
    };
    setup.dt_out = args.dt_out;
    setup.band = args.band;
    setup.step = args.step;
    setup.noise = args.noise.map(|amplitude| Noise { amplitude, dt: args.noise_dt, seed: args.seed });
    setup.validate_run()?;
    setup.law()?;
    out_dir(&args.out, Outcome::FILES)?;
    let outcome = setup.run()?;
    let written = outcome.write(&args.out)?;
    println!("{}", outcome.title());
    print!("{}", outcome.summary.text(setup.beta));
    for path in written {
        println!("wrote {}", path.display());
    }
    if let Some(stop) = &outcome.summary.stop {
        eprintln!(
            "error: the run stopped at t = {} before --t-end {}: {}",
            value(stop.t),
            value(setup.t_end),
            stop.reason
        );
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

/// `sweep …`: a line sweep (scan, then bisect the practical and the
/// tolerance boundary; the closing lines are `bracket: …` for the practical
/// one and `tolerance bracket: …`, exit code 1 when there is neither), or
/// with `--grid` a grid written as `sweep.csv` and a basin map.
pub fn sweep(args: SweepArgs) -> Result<ExitCode, Error> {
    let mut setup = args.common.setup(args.t_end)?;
    setup.dt_out = args.check_every;
    let n = setup.order();
    let axis = Axis::parse(&args.vary, n).map_err(|source| Error::Axis { flag: "--vary", source })?;
    finite(Quantity::From(Interval::First), args.from)?;
    finite(Quantity::To(Interval::First), args.to)?;
    if args.from == args.to {
        return Err(Error::EmptyInterval { value: args.from });
    }
    let budget = args.budget.unwrap_or(crate::sweep::DEFAULT_BUDGET.min(args.t_end));
    let horizon = SweepHorizon {
        criteria: Criteria { target_tol: args.target_tol, set_tol: args.set_tol, away_tol: args.away_tol },
        check_every: args.check_every,
        budget,
    };
    horizon.validate()?;
    if budget > args.t_end && args.t_end.is_finite() {
        return Err(Error::BudgetBeyondHorizon { budget, t_end: args.t_end });
    }
    setup.validate()?;
    setup.law()?;
    let law = match args.law {
        SweptLawArg::Epd => crate::SweptLaw::Epd,
        SweptLawArg::EpdPark => crate::SweptLaw::EpdPark,
    };
    match &args.grid {
        None if law == crate::SweptLaw::EpdPark => Err(Error::ParkLine),
        None => {
            if !(args.resolution > 0.0 && args.resolution.is_finite()) {
                let e = crate::Error::Input {
                    what: Quantity::Resolution,
                    value: args.resolution,
                    reason: Reason::NotPositive,
                };
                return Err(e.into());
            }
            if let Some(dir) = &args.out {
                out_dir(dir, [GRID_FILES[0]])?;
            }
            let line = crate::sweep_line(&setup, axis, args.from, args.to, args.scan, args.resolution, &horizon)?;
            let mut points = line.points.clone();
            points.sort_by(|a, b| a.value.total_cmp(&b.value));
            let name = axis.name();
            if let Some(dir) = &args.out {
                let mut csv = format!("{},{}\n", axis.column(), Classification::CSV_COLUMNS);
                for p in &points {
                    csv.push_str(&format!("{},{}\n", p.value, p.verdict.csv_fields()));
                }
                for path in crate::simulate::write_all(dir, &[(GRID_FILES[0], csv.as_bytes())])? {
                    println!("wrote {}", path.display());
                }
            }
            for p in &points {
                println!("{name} = {}: {}", p.value, p.verdict.line());
            }
            print_line_end(&line, &name, &horizon, (n, setup.t_end), (args.from, args.to))
        }
        Some(grid_axis) => {
            let b_axis = Axis::parse(grid_axis, n).map_err(|source| Error::Axis { flag: "--grid", source })?;
            if b_axis == axis {
                return Err(Error::SameAxes { axis: axis.column() });
            }
            let (Some(gf), Some(gt)) = (args.grid_from, args.grid_to) else {
                return Err(Error::GridEnds);
            };
            finite(Quantity::From(Interval::Second), gf)?;
            finite(Quantity::To(Interval::Second), gt)?;
            crate::sweep::grid::check_size(args.steps, args.grid_steps)?;
            let Some(dir) = &args.out else {
                return Err(Error::GridOut);
            };
            out_dir(dir, GRID_FILES)?;
            let a = Range { axis, from: args.from, to: args.to, steps: args.steps };
            let b = Range { axis: b_axis, from: gf, to: gt, steps: args.grid_steps };
            let grid = crate::sweep::grid::sweep_law(&setup, a, b, &horizon, true, law)?;
            let under = if law == crate::SweptLaw::EpdPark { " under epd-park" } else { "" };
            let title = format!(
                "n = {n}, x(0) = {}, γ = {}, β = {}: where runs end{under}",
                crate::simulate::summary::vector_short(&setup.x0),
                setup.gamma,
                setup.beta
            );
            let figure = grid.heat_map(&title)?;
            let [csv, svg, png] = GRID_FILES;
            let written = crate::simulate::write_all(
                dir,
                &[(csv, grid.csv().as_bytes()), (svg, figure.svg.as_bytes()), (png, &figure.png)],
            )?;
            for (class, count) in grid.counts() {
                println!("{}: {count} cell(s)", class.word());
            }
            for path in written {
                println!("wrote {}", path.display());
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// The closing lines of a line sweep: notes, criteria, one bracket line per
/// boundary found (`bracket:` is the practical one); exit code 1 when none.
fn print_line_end(
    line: &crate::Line,
    name: &str,
    horizon: &SweepHorizon,
    (n, t_end): (usize, f64),
    (from, to): (f64, f64),
) -> Result<ExitCode, Error> {
    for text in line_end(line, name, horizon, (n, t_end)) {
        println!("{text}");
    }
    if line.practical.is_none() && line.tolerance.is_none() {
        let budget = horizon.budget.min(t_end);
        eprintln!(
            "error: no change of class (target by t = {budget}, at all, or not) along {name} in [{from}, {to}] (see the \
             classes above)"
        );
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

/// The text of [`print_line_end`]: a `note:` per incomplete bisection, the
/// criteria the classification of order `n` applies, and the brackets (the
/// practical one belongs to its budget).
fn line_end(line: &crate::Line, name: &str, horizon: &SweepHorizon, (n, t_end): (usize, f64)) -> Vec<String> {
    let mut out: Vec<String> = [&line.practical, &line.tolerance]
        .into_iter()
        .flatten()
        .filter_map(|b| b.incomplete.as_ref())
        .map(|why| format!("note: {why}"))
        .collect();
    let budget = horizon.budget.min(t_end);
    out.push(format!("criteria: {}", horizon.criteria.describe(n, budget, t_end)));
    let show = |b: &crate::sweep::line::Boundary| {
        let ((a, ca), (z, cz)) = (b.a, b.b);
        format!("{name} in [{a}, {z}] ({} at {a}, {} at {z})", ca.word(), cz.word())
    };
    if let Some(b) = &line.practical {
        out.push(format!(
            "bracket: {}: the practical boundary, meeting the target tolerance by t = {budget} (it belongs to this \
             budget: a run that meets the tolerance by t = {budget} meets it by any larger --budget, so a larger one \
             can only move the boundary away from the target side)",
            show(b)
        ));
    }
    if let Some(b) = &line.tolerance {
        out.push(format!(
            "tolerance bracket: {}: the tolerance boundary, meeting the target tolerance at all (where Hs(inf) \
             reaches --target-tol {}; Hs may stall above 0 inside it)",
            show(b),
            horizon.criteria.target_tol
        ));
    }
    out
}

/// `experiments --out DIR`: E1–E4, every figure, a CSV per run and
/// `report.md`, all written or none.
pub fn experiments(args: ExperimentsArgs) -> Result<ExitCode, Error> {
    let names = crate::experiments::file_names();
    out_dir(&args.out, names.iter().map(String::as_str))?;
    let written = crate::experiments::run_all(&args.out, true)?;
    for path in written {
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::line::{Boundary, Edge};
    use crate::{Class, Line};

    #[test]
    fn the_closing_lines_say_what_was_proven_for_the_order_and_that_the_practical_boundary_is_the_budgets() {
        let boundary = |edge, a, b| Boundary { edge, a, b, incomplete: None };
        let line = Line {
            points: Vec::new(),
            practical: Some(boundary(Edge::Practical, (0.92, Class::Target), (0.93, Class::Late))),
            tolerance: Some(boundary(Edge::Tolerance, (1.0059, Class::Late), (1.006, Class::Undesired))),
        };
        let horizon = SweepHorizon::default();
        let text = line_end(&line, "x5(0)", &horizon, (5, 1e9));
        assert_eq!(text.len(), 3, "{text:#?}");
        assert_eq!(text[0], format!("criteria: {}", horizon.criteria.describe(5, 400.0, 1e9)));
        assert!(!text[0].contains("n = 4"), "{}", text[0]);
        assert!(text[1].starts_with("bracket: x5(0) in [0.92, 0.93] (target at 0.92, late at 0.93)"), "{}", text[1]);
        assert!(text[1].contains("it belongs to this budget"), "{}", text[1]);
        assert!(text[2].starts_with("tolerance bracket: x5(0) in [1.0059, 1.006] (late at 1.0059, undesired at"));
        assert!(text[2].contains("where Hs(inf) reaches --target-tol 0.0001"), "{}", text[2]);
    }
}
