//! The numeric subcommands `simulate`, `sweep` and `experiments`: flags, their
//! validation (one-line errors that name the flag and the accepted range) and
//! a thin layer over [`crate::simulate`], [`crate::sweep`] and
//! [`crate::experiments`]. Nothing here touches Symbolica.
//!
//! The binary `designer-sim` parses [`Cli`]; `designer` holds the same
//! [`SimulateArgs`], [`SweepArgs`] and [`ExperimentsArgs`] in its own
//! subcommands and calls the same [`simulate`], [`sweep`] and [`experiments`].
//!
//! Exit codes: 0 when the run finished; 1 when `simulate`'s run stopped
//! before `--t-end` or `sweep` found no boundary; 2 for bad input or an
//! unusable output path ([`Error::exit_code`]), before anything is written.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::ORDERS;

/// Simulates the closed loops of the certified EPD IDA-PBC controllers and the
/// classic baselines, sweeps where they stop working, and reproduces the
/// paper's experiments (no Symbolica).
#[derive(Debug, Parser)]
#[command(name = "designer-sim", version, about, long_about = None)]
pub struct Cli {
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
}

/// A command line refused, or an output that cannot be used: the one line
/// the binaries print after `error: `, exit code 2.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// What the numeric library refused, in the terms of the flags.
    #[error("{0}")]
    Refused(#[from] crate::Error),
}

impl Error {
    /// The exit code of a refused command: 2.
    pub fn exit_code(&self) -> ExitCode {
        ExitCode::from(2)
    }
}

/// `--order`: an integer in [`ORDERS`] (`designer` parses its `--order` with
/// this too).
pub fn parse_order(s: &str) -> Result<usize, String> {
    let (lo, hi) = (ORDERS.start(), ORDERS.end());
    let n: i64 = s.trim().parse().map_err(|_| format!("`{s}` is not an integer; the order must be in {lo}..={hi}"))?;
    match usize::try_from(n) {
        Ok(n) if ORDERS.contains(&n) => Ok(n),
        _ => Err(format!("{n} is outside {lo}..={hi}")),
    }
}

/// A clap error as the one line `designer-sim` prints (after `error: `).
fn one_line(e: &clap::Error) -> String {
    let text = e.to_string();
    let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
    let mut first = lines.next().unwrap_or("invalid arguments").to_string();
    if first.ends_with(':')
        && let Some(next) = lines.next()
    {
        first = format!("{first} {next}");
    }
    first.strip_prefix("error: ").unwrap_or(&first).to_string()
}

/// Parses `args` (`args[0]` is the program name) and runs; every error is
/// one line on stderr.
pub fn main_with(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("error: {}", one_line(&e));
            return ExitCode::from(2);
        }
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
    }
}
use crate::simulate::{Implementation, Kind, Noise, Setup, Tolerances};
use crate::sweep::classify::Verdict;
use crate::sweep::grid::Range;
use crate::sweep::{Axis, Criteria, Horizon};

/// `--controller`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ControllerArg {
    /// EPD IDA-PBC (Proposition 2 / 4).
    Epd,
    /// Pomet's time-varying law (n = 3).
    Pomet,
    /// Astolfi's discontinuous law (n = 3).
    Astolfi,
}

/// `--implementation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ImplementationArg {
    /// The generated controller when the order is compiled in, else the nalgebra reference.
    Auto,
    /// The generated controller only.
    Generated,
    /// The nalgebra reference of the general formula.
    Reference,
}

/// Flags shared by `simulate` and `sweep`: the plant, the law and the integrator.
#[derive(Debug, Args)]
pub struct LoopArgs {
    /// Order n of the chained form (3 ≤ n ≤ 200).
    #[arg(long, value_name = "N", value_parser = parse_order, allow_negative_numbers = true)]
    order: usize,
    /// γ > 0, gain of the pumping-and-damping term.
    #[arg(long, value_name = "G", default_value_t = 1.0, allow_hyphen_values = true)]
    gamma: f64,
    /// β ≥ 0, target level of H_ℓ (0 regulates the state to the origin).
    #[arg(long, value_name = "B", default_value_t = 0.0, allow_hyphen_values = true)]
    beta: f64,
    /// Initial state, N comma-separated numbers, e.g. 3,2,2.
    #[arg(long, value_name = "X1,X2,...", value_parser = parse_state, allow_hyphen_values = true)]
    x0: State,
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

/// Simulate the closed loop (EPD, or Pomet's / Astolfi's baseline) and plot it.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    common: LoopArgs,
    /// Horizon T > 0 (the last row of trajectory.csv is at t = T).
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    t_end: f64,
    /// The feedback law (pomet and astolfi exist for --order 3 only).
    #[arg(long, value_enum, default_value_t = ControllerArg::Epd)]
    controller: ControllerArg,
    /// Measurement noise: uniform in [−A, A] on every state, held for --noise-dt.
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    noise: Option<f64>,
    /// Sample time of the noise (a new sample every DT seconds).
    #[arg(long, value_name = "DT", default_value_t = 0.01, allow_hyphen_values = true)]
    noise_dt: f64,
    /// Seed of the noise.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Fixed RK4 step of noisy runs (shortened to divide each hold interval).
    #[arg(long, value_name = "H", default_value_t = 0.001, allow_hyphen_values = true)]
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
    /// Horizon of each run; a run still undecided then is reported undecided.
    #[arg(long, value_name = "T", default_value_t = 400.0, allow_hyphen_values = true)]
    t_end: f64,
    /// Check the class every this many seconds (a decided run stops there).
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
pub struct State(pub Vec<f64>);

fn parse_state(s: &str) -> Result<State, String> {
    parse_vector(s).map(State)
}

/// Parses `a,b,c` into numbers (any finite or non-finite f64; ranges are checked later).
pub fn parse_vector(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(|p| {
            p.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{}` is not a number (expected e.g. 3,2,2)", p.trim().escape_debug()))
        })
        .collect()
}

fn input(message: String) -> Error {
    Error::Refused(crate::Error::Input(message))
}

/// `--out DIR`: a writable directory in which each of `names` is absent or a
/// regular file.
fn out_dir<'a>(dir: &Path, names: impl IntoIterator<Item = &'a str>) -> Result<(), Error> {
    Ok(crate::output::writable_files("--out", dir, names).map_err(crate::Error::from)?)
}

/// The files of a grid sweep.
const GRID_FILES: [&str; 3] = ["sweep.csv", "sweep.svg", "sweep.png"];

impl LoopArgs {
    fn setup(&self, t_end: f64) -> Result<Setup, Error> {
        if self.x0.0.len() != self.order {
            return Err(input(format!(
                "--x0 has {} entries but --order is {}: give exactly {} numbers",
                self.x0.0.len(),
                self.order,
                self.order
            )));
        }
        let mut setup = Setup::epd(self.gamma, self.beta, &self.x0.0, t_end);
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

/// `designer simulate …`.
pub fn simulate(args: SimulateArgs) -> Result<ExitCode, Error> {
    let mut setup = args.common.setup(args.t_end)?;
    setup.kind = match args.controller {
        ControllerArg::Epd => Kind::Epd,
        ControllerArg::Pomet => Kind::Pomet,
        ControllerArg::Astolfi => Kind::Astolfi,
    };
    setup.dt_out = args.dt_out;
    setup.band = args.band;
    setup.step = args.step;
    setup.noise = args.noise.map(|amplitude| Noise { amplitude, dt: args.noise_dt, seed: args.seed });
    setup.validate_run().map_err(input)?;
    setup.law().map_err(input)?;
    out_dir(&args.out, crate::simulate::Outcome::FILES)?;
    let outcome = setup.run().map_err(input)?;
    let written = outcome.write(&args.out)?;
    println!("{}", outcome.title());
    print!("{}", outcome.summary.text(setup.beta));
    for path in written {
        println!("wrote {}", path.display());
    }
    if let Some(stop) = &outcome.summary.stop {
        eprintln!("error: the run stopped at t = {} before --t-end {}: {}", stop.t, setup.t_end, stop.reason);
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

/// `designer sweep …`.
pub fn sweep(args: SweepArgs) -> Result<ExitCode, Error> {
    let mut setup = args.common.setup(args.t_end)?;
    setup.dt_out = args.check_every;
    let n = args.common.order;
    let axis = Axis::parse(&args.vary, n).map_err(|e| input(format!("--vary: {e}")))?;
    for (flag, v) in [("--from", args.from), ("--to", args.to)] {
        if !v.is_finite() {
            return Err(input(format!("{flag} must be a finite number, got {v}")));
        }
    }
    if args.from == args.to {
        return Err(input(format!("--from and --to must differ, both are {}", args.from)));
    }
    if !(args.check_every > 0.0 && args.check_every.is_finite()) {
        return Err(input(format!("--check-every must be > 0, got {}", args.check_every)));
    }
    for (flag, v) in [("--target-tol", args.target_tol), ("--set-tol", args.set_tol), ("--away-tol", args.away_tol)] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(input(format!("{flag} must be > 0, got {v}")));
        }
    }
    setup.validate().map_err(input)?;
    setup.law().map_err(input)?;
    let horizon = Horizon {
        criteria: Criteria { target_tol: args.target_tol, set_tol: args.set_tol, away_tol: args.away_tol },
        check_every: args.check_every,
    };
    match &args.grid {
        None => {
            if !(args.resolution > 0.0 && args.resolution.is_finite()) {
                return Err(input(format!("--resolution must be > 0, got {}", args.resolution)));
            }
            if let Some(dir) = &args.out {
                out_dir(dir, [GRID_FILES[0]])?;
            }
            let line =
                crate::sweep::line::sweep(&setup, axis, args.from, args.to, args.scan, args.resolution, &horizon)
                    .map_err(input)?;
            let mut points = line.points.clone();
            points.sort_by(|a, b| a.value.total_cmp(&b.value));
            let name = axis.name();
            if let Some(dir) = &args.out {
                let mut csv = format!("{},{}\n", axis.column(), Verdict::CSV_COLUMNS);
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
            if let Some(why) = &line.incomplete {
                println!("note: {why}");
            }
            let c = &horizon.criteria;
            println!(
                "criteria: target when sqrt(Hs^2 + x3^2) <= {}; undesired set when |x2|, |w| <= {} and Hs, |x3| >= {}, \
                 or (n = 4) when Hs(inf) >= {} is certified; horizon t = {} (x4, x16 for undecided runs)",
                c.target_tol, c.set_tol, c.away_tol, c.away_tol, setup.t_end
            );
            match (line.bracket, line.critical()) {
                (Some(((a, ca), (b, cb))), Some(critical)) => {
                    println!("bracket: {name} in [{a}, {b}] ({} at {a}, {} at {b})", ca.word(), cb.word());
                    println!("critical {name} = {critical}");
                    Ok(ExitCode::SUCCESS)
                }
                _ => {
                    eprintln!(
                        "error: no change between target and undesired set along {name} in [{}, {}] (see the classes above)",
                        args.from, args.to
                    );
                    Ok(ExitCode::from(1))
                }
            }
        }
        Some(grid_axis) => {
            let b_axis = Axis::parse(grid_axis, n).map_err(|e| input(format!("--grid: {e}")))?;
            if b_axis == axis {
                return Err(input(format!("--grid must differ from --vary (both are {})", axis.column())));
            }
            let (Some(gf), Some(gt)) = (args.grid_from, args.grid_to) else {
                return Err(input("--grid needs --grid-from and --grid-to".into()));
            };
            for (flag, v) in [("--grid-from", gf), ("--grid-to", gt)] {
                if !v.is_finite() {
                    return Err(input(format!("{flag} must be a finite number, got {v}")));
                }
            }
            crate::sweep::grid::check_size(args.steps, args.grid_steps).map_err(input)?;
            let Some(dir) = &args.out else {
                return Err(input("--out DIR is required with --grid (sweep.csv and the heat map go there)".into()));
            };
            out_dir(dir, GRID_FILES)?;
            let a = Range { axis, from: args.from, to: args.to, steps: args.steps };
            let b = Range { axis: b_axis, from: gf, to: gt, steps: args.grid_steps };
            let grid = crate::sweep::grid::sweep(&setup, a, b, &horizon, true).map_err(input)?;
            let title = format!(
                "n = {n}, x(0) = {}, γ = {}, β = {}: where runs end",
                crate::simulate::summary::vector_short(&setup.x0),
                setup.gamma,
                setup.beta
            );
            let figure = grid.heat_map(&title).map_err(|reason| {
                crate::Error::from(crate::output::Error::Unusable { what: "--out", path: dir.clone(), reason })
            })?;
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

/// `designer experiments --out DIR`.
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

    #[test]
    fn vectors_parse_and_name_the_bad_entry() {
        assert_eq!(parse_vector("3,2,-2.5"), Ok(vec![3.0, 2.0, -2.5]));
        assert!(parse_vector("3,x,2").unwrap_err().contains("`x` is not a number"));
        assert!(parse_vector("").is_err());
        assert!(parse_vector("NaN,1,1").unwrap()[0].is_nan(), "NaN parses; validation rejects it later");
    }
}
