//! What the numeric library refuses, in one line that names what to change.
//!
//! Every check happens before anything is integrated or written, so an
//! [`Error`] means nothing ran. Each quantity the library checks is a
//! [`Quantity`], named by the flag that sets it on the
//! command line (`--gamma`, `--x0 entry x2`, `--grid-from`): the command line
//! ([`crate::cli`]) prints an error as it is (`--gamma must be > 0, got -1`),
//! and a program that fills a [`crate::Setup`] itself reads the field of the
//! same name.

use std::fmt;

use crate::simulate::kind::LawKind;
use crate::simulate::limits::{show, value};
use designer_common::ORDERS;

/// Everything that stops a simulation, sweep or experiment before it gives a
/// result.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The order of the chained form is outside [`ORDERS`].
    #[error("order {order} is outside {}..={}", ORDERS.start(), ORDERS.end())]
    Order {
        /// The order asked for (for a [`crate::Setup`], the length of `x0`).
        order: i64,
    },
    /// A number outside its accepted range.
    #[error("{what} {reason}, got {}", crate::simulate::limits::value(*value))]
    Input {
        /// Which quantity.
        what: Quantity,
        /// Its value.
        value: f64,
        /// What it must be.
        reason: Reason,
    },
    /// A baseline law asked for at an order it is not defined at.
    #[error(
        "--controller {} is defined for --order 3 only (the paper gives it for the nonholonomic integrator), got \
         order {order}",
        kind.name()
    )]
    Baseline {
        /// The law.
        kind: LawKind,
        /// The order asked for.
        order: usize,
    },
    /// [`crate::Implementation::Generated`] at an order the `generated` crate
    /// does not have.
    #[error(
        "--implementation generated: order {order} is not compiled into the generated crate (orders {:?})",
        generated::ORDERS
    )]
    NotCompiledIn {
        /// The order asked for.
        order: usize,
    },
    /// A sweep of a law other than EPD.
    #[error("a sweep classifies EPD runs only (--controller epd)")]
    NotEpd {
        /// The law asked for.
        kind: LawKind,
    },
    /// Text that names no sweep axis of this order.
    #[error("`{text}` is not a sweep axis; use x1..x{order}, gamma or beta")]
    Axis {
        /// The text given.
        text: String,
        /// The order (the state axes are `x1..x{order}`).
        order: usize,
    },
    /// A run would store more rows than [`crate::limits::MAX_ROWS`].
    #[error(
        "--t-end {} with --dt-out {} gives {} rows of trajectory.csv; at most {} are allowed (raise --dt-out or \
         shorten --t-end)",
        value(*t_end),
        value(*dt_out),
        show(*rows),
        show(*limit)
    )]
    TooManyRows {
        /// The horizon.
        t_end: f64,
        /// The output interval.
        dt_out: f64,
        /// The rows it gives.
        rows: f64,
        /// The limit.
        limit: f64,
    },
    /// A run would store more numbers than [`crate::limits::MAX_VALUES`].
    #[error(
        "--t-end {} with --dt-out {} gives {} rows of {columns} numbers in trajectory.csv; at most {} numbers are \
         allowed (raise --dt-out or shorten --t-end)",
        value(*t_end),
        value(*dt_out),
        show(*rows),
        show(*limit)
    )]
    TooManyValues {
        /// The horizon.
        t_end: f64,
        /// The output interval.
        dt_out: f64,
        /// The rows it gives.
        rows: f64,
        /// The numbers per row (`n + 5`).
        columns: usize,
        /// The limit on rows × columns.
        limit: f64,
    },
    /// A noisy run would take more RK4 steps per hold interval than
    /// [`crate::limits::MAX_RK4_STEPS_PER_HOLD`].
    #[error(
        "--noise-dt {} with --step {} is {} RK4 steps per hold interval; at most {} are allowed (raise --step)",
        value(*noise_dt),
        value(*step),
        show(*steps),
        show(*limit)
    )]
    TooManyHoldSteps {
        /// The noise sample time.
        noise_dt: f64,
        /// The RK4 step.
        step: f64,
        /// The steps per hold interval it gives.
        steps: f64,
        /// The limit.
        limit: f64,
    },
    /// A noisy run would take more RK4 steps than [`crate::limits::MAX_RK4_STEPS`].
    #[error(
        "--t-end {} with --step {} is {} RK4 steps; at most {} are allowed (shorten --t-end or raise --step)",
        value(*t_end),
        value(*step),
        show(*steps),
        show(*limit)
    )]
    TooManySteps {
        /// The horizon.
        t_end: f64,
        /// The RK4 step.
        step: f64,
        /// The steps it gives.
        steps: f64,
        /// The limit.
        limit: f64,
    },
    /// A sweep run would check its class more often than
    /// [`crate::limits::MAX_ROWS`] times.
    #[error(
        "--budget {}{} with --check-every {} is {} class checks per run; at most {} are allowed (raise \
         --check-every or shorten --budget)",
        value(*t_end),
        escalated(*factor),
        value(*check_every),
        show(*checks),
        show(*limit)
    )]
    TooManyChecks {
        /// The horizon.
        t_end: f64,
        /// The longest escalation of the horizon (1 when there is none).
        factor: f64,
        /// The interval between checks.
        check_every: f64,
        /// The checks it gives.
        checks: f64,
        /// The limit.
        limit: f64,
    },
    /// A line sweep's first scan has fewer than 2 or more than
    /// [`crate::limits::MAX_SCAN`] points.
    #[error("--scan must be in 2..={limit}, got {scan}")]
    ScanPoints {
        /// The points asked for.
        scan: usize,
        /// The limit.
        limit: usize,
    },
    /// A sweep interval that is not finite, or wider than the largest `f64`.
    #[error(
        "{} {} and {} {}: the interval must be finite (its width at most the largest f64)",
        Quantity::From(*interval),
        value(*from),
        Quantity::To(*interval),
        value(*to)
    )]
    InfiniteInterval {
        /// Which interval.
        interval: Interval,
        /// Its start.
        from: f64,
        /// Its end.
        to: f64,
    },
    /// A bisection resolution finer than [`crate::limits::finest_resolution`].
    #[error(
        "--resolution must be at least {finest:e} on [{}, {}] (4 units in the last place of f64 there; a finer \
         bracket cannot be bisected), got {}",
        value(*from),
        value(*to),
        value(*resolution)
    )]
    ResolutionTooFine {
        /// The resolution asked for.
        resolution: f64,
        /// The finest one on this interval.
        finest: f64,
        /// The interval's start.
        from: f64,
        /// The interval's end.
        to: f64,
    },
    /// A grid with an axis of fewer than 2 values, or more than
    /// [`crate::limits::MAX_CELLS`] cells.
    #[error("--steps and --grid-steps must each be >= 2 with at most {limit} cells, got {steps} x {grid_steps}")]
    GridSize {
        /// Values of the first axis.
        steps: usize,
        /// Values of the second axis.
        grid_steps: usize,
        /// The limit on cells.
        limit: usize,
    },
    /// A figure could not be drawn or encoded (plotters or the PNG encoder failed).
    #[error("cannot {action} the {format} figure: {reason}")]
    Figure {
        /// `draw` or `encode`.
        action: &'static str,
        /// `SVG` or `PNG`.
        format: &'static str,
        /// What the backend said.
        reason: String,
    },
    /// An output cannot be used or written (named `--out`, the directory
    /// of every numeric subcommand).
    #[error(transparent)]
    Output(#[from] designer_common::output::Error),
}

/// ` (× 16, the longest escalated horizon)`, or nothing for a factor of 1.
pub(crate) fn escalated(factor: f64) -> String {
    if factor == 1.0 { String::new() } else { format!(" (× {factor}, the longest escalated horizon)") }
}

/// A quantity the numeric library checks, named (`Display`) by the flag of
/// `designer-sim` that sets it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// An entry of `x(0)` (0-based index).
    State(usize),
    /// `γ`.
    Gamma,
    /// `β`.
    Beta,
    /// The horizon `T`.
    TEnd,
    /// The adaptive method's relative tolerance.
    Rtol,
    /// The adaptive method's absolute tolerance.
    Atol,
    /// The interval between output rows.
    DtOut,
    /// The noise amplitude `A`.
    Noise,
    /// The noise sample time.
    NoiseDt,
    /// The RK4 step of noisy runs.
    Step,
    /// The blow-up bound on `|x|`.
    BlowUp,
    /// The settling band.
    Band,
    /// The interval between a sweep's class checks.
    CheckEvery,
    /// The time budget of a sweep.
    Budget,
    /// The target tolerance of a sweep's classification.
    TargetTol,
    /// The undesired-set tolerance.
    SetTol,
    /// The away-from-zero tolerance of the undesired set.
    AwayTol,
    /// The bisection resolution of a line sweep.
    Resolution,
    /// The start of a sweep interval.
    From(Interval),
    /// The end of a sweep interval.
    To(Interval),
}

impl fmt::Display for Quantity {
    /// The flag that sets it: `--gamma`, `--x0 entry x2`, `--grid-from`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Quantity::State(i) => return write!(f, "--x0 entry x{}", i + 1),
            Quantity::From(Interval::First) => "--from",
            Quantity::To(Interval::First) => "--to",
            Quantity::From(Interval::Second) => "--grid-from",
            Quantity::To(Interval::Second) => "--grid-to",
            Quantity::Gamma => "--gamma",
            Quantity::Beta => "--beta",
            Quantity::TEnd => "--t-end",
            Quantity::Rtol => "--rtol",
            Quantity::Atol => "--atol",
            Quantity::DtOut => "--dt-out",
            Quantity::Noise => "--noise",
            Quantity::NoiseDt => "--noise-dt",
            Quantity::Step => "--step",
            Quantity::BlowUp => "--blow-up",
            Quantity::Band => "--band",
            Quantity::CheckEvery => "--check-every",
            Quantity::Budget => "--budget",
            Quantity::TargetTol => "--target-tol",
            Quantity::SetTol => "--set-tol",
            Quantity::AwayTol => "--away-tol",
            Quantity::Resolution => "--resolution",
        })
    }
}

/// Which interval of a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interval {
    /// The one parameter a line sweep varies; a grid's first (horizontal) axis.
    First,
    /// A grid's second (vertical) axis.
    Second,
}

/// What a number must be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reason {
    /// Finite (not NaN, not ±∞).
    NotFinite,
    /// `> 0`.
    NotPositive,
    /// `≥ 0`.
    Negative,
    /// In `(0, 1)`.
    NotAFraction,
    /// In `(0, noise_dt]` (the RK4 step of a noisy run).
    NotWithinNoiseDt {
        /// The noise sample time.
        noise_dt: f64,
    },
    /// At most `max`: half the largest `f64`, so that the sampled interval
    /// `[−A, A]` has a finite width.
    AboveHalfMax {
        /// The largest value allowed.
        max: f64,
    },
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Reason::NotFinite => f.write_str("must be a finite number"),
            Reason::NotPositive => f.write_str("must be > 0"),
            Reason::Negative => f.write_str("must be >= 0"),
            Reason::NotAFraction => f.write_str("must be in (0, 1)"),
            Reason::NotWithinNoiseDt { noise_dt } => write!(f, "must be in (0, --noise-dt = {}]", value(*noise_dt)),
            Reason::AboveHalfMax { max } => write!(f, "must be at most {max:e} (half the largest f64)"),
        }
    }
}

impl Error {
    /// [`Error::Input`] for `what` at `value`.
    pub(crate) fn input(what: Quantity, value: f64, reason: Reason) -> Error {
        Error::Input { what, value, reason }
    }
}

/// `Ok` when `v` is finite, else [`Reason::NotFinite`].
pub(crate) fn finite(what: Quantity, v: f64) -> Result<(), Error> {
    if v.is_finite() { Ok(()) } else { Err(Error::input(what, v, Reason::NotFinite)) }
}

/// `Ok` when `v` is finite and `> 0`; a non-finite value is [`Reason::NotFinite`].
pub(crate) fn positive(what: Quantity, v: f64) -> Result<(), Error> {
    finite(what, v)?;
    if v > 0.0 { Ok(()) } else { Err(Error::input(what, v, Reason::NotPositive)) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each refusal names the flag to change, as the command line prints it.
    #[test]
    fn refusals_name_the_flag() {
        let output = designer_common::output::Error::Unusable {
            what: crate::simulate::OUTPUT,
            path: "d/trajectory.svg".into(),
            reason: "is a directory".into(),
        };
        let cases: Vec<(Error, &str)> = vec![
            (Error::input(Quantity::Gamma, -1.0, Reason::NotPositive), "--gamma must be > 0, got -1"),
            (
                Error::input(Quantity::State(1), f64::NAN, Reason::NotFinite),
                "--x0 entry x2 must be a finite number, got NaN",
            ),
            (
                Error::input(Quantity::Step, 0.5, Reason::NotWithinNoiseDt { noise_dt: 0.01 }),
                "--step must be in (0, --noise-dt = 0.01], got 0.5",
            ),
            (
                Error::input(Quantity::To(Interval::Second), f64::INFINITY, Reason::NotFinite),
                "--grid-to must be a finite number, got inf",
            ),
            (
                Error::TooManyRows { t_end: 1e9, dt_out: 0.01, rows: 1e11, limit: 1e7 },
                "--t-end 1000000000 with --dt-out 0.01 gives 100000000000 rows of trajectory.csv; at most 10000000 are \
                 allowed (raise --dt-out or shorten --t-end)",
            ),
            (
                Error::TooManyChecks { t_end: 400.0, factor: 16.0, check_every: 1e-5, checks: 6.4e8, limit: 1e7 },
                "--budget 400 (× 16, the longest escalated horizon) with --check-every 1e-5 is 640000000 class checks \
                 per run; at most 10000000 are allowed (raise --check-every or shorten --budget)",
            ),
            (
                Error::InfiniteInterval { interval: Interval::Second, from: -1e308, to: 1e308 },
                "--grid-from -1e308 and --grid-to 1e308: the interval must be finite (its width at most the largest f64)",
            ),
            (
                Error::Baseline { kind: LawKind::Pomet, order: 4 },
                "--controller pomet is defined for --order 3 only (the paper gives it for the nonholonomic integrator), \
                 got order 4",
            ),
            (Error::Output(output), "--out d/trajectory.svg: is a directory"),
        ];
        for (e, line) in cases {
            assert_eq!(e.to_string(), line);
        }
    }
}
