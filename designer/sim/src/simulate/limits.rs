//! The bounds on every count the numeric subcommands derive from their flags
//! (rows, hold intervals, RK4 steps, scan points, bisection steps, grid
//! cells), so that no input makes a run allocate without bound, abort or run
//! for ever. A request beyond a bound is refused up front, in one line that
//! names the flag and the limit (exit code 2 on the command line), before
//! anything is integrated or written.
//!
//! The bounds are far above what the paper's experiments need (E2's longest
//! run has 6 000 rows, a default line sweep 9 scan points and about 30
//! bisection steps).

/// At most this many rows of `trajectory.csv` (`--t-end / --dt-out`, plus the
/// row at `t = 0`), and at most this many class checks per sweep run
/// up to the budget (`--budget / --check-every`).
pub const MAX_ROWS: f64 = 1e7;

/// At most this many numbers in `trajectory.csv` (rows × columns, `n + 5`
/// columns at order `n`): the bound that binds above order 5, where a row is
/// wider.
pub const MAX_VALUES: f64 = 1e8;

/// At most this many RK4 steps in one noisy run (about `--t-end / --step`).
pub const MAX_RK4_STEPS: f64 = 1e8;

/// At most this many RK4 steps per hold interval of the noise
/// (`--noise-dt / --step`): the solver keeps every step of an interval.
pub const MAX_RK4_STEPS_PER_HOLD: f64 = 1e5;

/// At most this many points in a line sweep's first scan (`--scan`).
pub const MAX_SCAN: usize = 100_000;

/// At most this many cells in a grid sweep (`--steps × --grid-steps`).
pub const MAX_CELLS: usize = 1_000_000;

/// A line sweep's bisection stops after this many steps per edge of the
/// boundary, whatever the resolution. With a resolution no finer than
/// [`finest_resolution`] it never gets there (about 53 steps halve any
/// interval down to it); the cap only makes termination evident.
pub const MAX_BISECTION_STEPS: usize = 64;

/// The finest `--resolution` a line sweep over `[from, to]` accepts: four
/// units in the last place of the larger end (`4·ε·max(|from|, |to|)`, and
/// never below four times the smallest positive `f64`). Below that, the
/// midpoint of two neighbouring `f64` values is one of them and the bracket
/// stops shrinking.
pub fn finest_resolution(from: f64, to: f64) -> f64 {
    4.0 * (f64::EPSILON * from.abs().max(to.abs())).max(f64::from_bits(1))
}

/// The number of intervals of length `dt` that cover `[0, t_end]`, as the
/// integrator counts them (`ceil(t_end/dt)`, at least 1), in `f64` so that
/// it cannot overflow.
pub fn intervals(t_end: f64, dt: f64) -> f64 {
    ((t_end / dt) * (1.0 - 1e-12)).ceil().max(1.0)
}

/// A count for a message: in full below 10^15, else in `e` notation with
/// three digits.
pub(crate) fn show(v: f64) -> String {
    if !v.is_finite() {
        format!("more than {:.2e}", f64::MAX)
    } else if v.abs() < 1e15 && v.fract() == 0.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.2e}")
    }
}

/// A flag's value for a message: as given for ordinary magnitudes, else in
/// `e` notation (`1e-9`, not `0.000000001`).
pub(crate) fn value(v: f64) -> String {
    if v == 0.0 || (1e-4..1e15).contains(&v.abs()) || !v.is_finite() { format!("{v}") } else { format!("{v:e}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_finest_resolution_still_shrinks_the_bracket() {
        for (from, to) in [(0.5, 2.0), (-1e300, 1e300), (1e-310, 2e-310), (-3.0, 0.0), (1e9, 1e9 + 1.0)] {
            let r = finest_resolution(from, to);
            let (lo, mut hi): (f64, f64) = (from, to);
            let mut steps = 0;
            while (hi - lo).abs() > r {
                let mid = 0.5 * lo + 0.5 * hi;
                assert!(mid != lo && mid != hi, "[{lo}, {hi}] stalls at resolution {r}");
                hi = mid;
                steps += 1;
            }
            assert!(steps < MAX_BISECTION_STEPS, "{steps} steps for [{from}, {to}]");
        }
    }

    #[test]
    fn counts_do_not_overflow_and_print_in_full() {
        assert_eq!(intervals(60.0, 0.01), 6000.0);
        assert_eq!(intervals(1e300, 1e-300), f64::INFINITY);
        assert_eq!(show(1e11), "100000000000");
        assert_eq!(show(1e302), "1.00e302");
        assert_eq!(show(f64::INFINITY), "more than 1.80e308");
        assert_eq!(value(1e-9), "1e-9");
        assert_eq!(value(0.01), "0.01");
        assert_eq!(value(1e300), "1e300");
    }
}
