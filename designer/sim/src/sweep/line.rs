//! A line sweep: vary one parameter between two values, classify a coarse
//! scan in parallel, then bisect the first change from one decided class to
//! the other (target ↔ undesired set, skipping undecided scan points between
//! them) down to a resolution. A run that is undecided at the horizon is run
//! again with the horizon ×4 and ×16 ([`ESCALATION`]); if it is still
//! undecided it is never guessed: the bisection ends and the bracket so far is
//! reported.

use rayon::prelude::*;

use super::classify::{Class, Verdict, classify};
use super::{Axis, Horizon};
use crate::error::{Error, Interval};
use crate::simulate::{Setup, limits};

/// One classified point.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// The parameter value.
    pub value: f64,
    /// Its verdict.
    pub verdict: Verdict,
}

/// The result of a line sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// Every point classified, in the order they were run.
    pub points: Vec<Point>,
    /// The final bracket `(a, b)` of the boundary and the classes at its ends,
    /// if the scan found a change between decided classes.
    pub bracket: Option<((f64, Class), (f64, Class))>,
    /// Why the bisection ended before the resolution (an undecided midpoint).
    pub incomplete: Option<String>,
}

impl Line {
    /// The critical value: the middle of the final bracket.
    pub fn critical(&self) -> Option<f64> {
        self.bracket.map(|((a, _), (b, _))| 0.5 * (a + b))
    }
}

/// Factors by which the horizon of an undecided run is lengthened, in turn.
pub const ESCALATION: [f64; 2] = [4.0, 16.0];

fn run(setup: &Setup, axis: Axis, v: f64, horizon: &Horizon) -> Result<Point, Error> {
    let at = axis.apply(setup, v);
    let mut verdict = classify(&at, &horizon.criteria, horizon.check_every)?;
    for factor in ESCALATION {
        if verdict.class != Class::Undecided || verdict.stopped.is_some() {
            break;
        }
        let longer = Setup { t_end: setup.t_end * factor, ..at.clone() };
        verdict = classify(&longer, &horizon.criteria, horizon.check_every)?;
    }
    Ok(Point { value: v, verdict })
}

/// Checks the counts a line sweep derives from its arguments (see
/// [`crate::simulate::limits`]): `2 ≤ scan ≤ MAX_SCAN`, a finite interval, a
/// resolution no finer than [`limits::finest_resolution`], and at most
/// [`limits::MAX_ROWS`] class checks per run at the longest escalated horizon.
pub fn check(setup: &Setup, from: f64, to: f64, scan: usize, resolution: f64, horizon: &Horizon) -> Result<(), Error> {
    if !(2..=limits::MAX_SCAN).contains(&scan) {
        return Err(Error::ScanPoints { scan, limit: limits::MAX_SCAN });
    }
    if !(from.is_finite() && to.is_finite() && (to - from).is_finite()) {
        return Err(Error::InfiniteInterval { interval: Interval::First, from, to });
    }
    let finest = limits::finest_resolution(from, to);
    if !(resolution >= finest && resolution.is_finite()) {
        return Err(Error::ResolutionTooFine { resolution, finest, from, to });
    }
    horizon.check_count(setup.t_end, ESCALATION[ESCALATION.len() - 1])
}

/// Sweeps `axis` over `[from, to]`: `scan` points in parallel, then bisection
/// to `resolution` (at most [`limits::MAX_BISECTION_STEPS`] steps per edge).
/// The arguments are checked first: `2 ≤ scan ≤` [`limits::MAX_SCAN`], a
/// finite interval, a resolution no finer than [`limits::finest_resolution`],
/// and at most [`limits::MAX_ROWS`] class checks per run at the longest
/// escalated horizon.
pub fn sweep(
    setup: &Setup,
    axis: Axis,
    from: f64,
    to: f64,
    scan: usize,
    resolution: f64,
    horizon: &Horizon,
) -> Result<Line, Error> {
    check(setup, from, to, scan, resolution, horizon)?;
    let values: Vec<f64> = (0..scan).map(|i| from + (to - from) * (i as f64 / (scan - 1) as f64)).collect();
    // Validate once up front so a bad value is one error, not one per point.
    axis.apply(setup, from).validate()?;
    axis.apply(setup, to).validate()?;
    let mut points: Vec<Point> =
        values.par_iter().map(|&v| run(setup, axis, v, horizon)).collect::<Result<Vec<_>, Error>>()?;
    // The first decided point, then the first point of the other decided class after it.
    let decided: Vec<usize> = (0..points.len()).filter(|&i| points[i].verdict.class != Class::Undecided).collect();
    let change = decided.windows(2).find(|w| points[w[0]].verdict.class != points[w[1]].verdict.class);
    let Some(&[i, j]) = change else {
        return Ok(Line { points, bracket: None, incomplete: None });
    };
    let (a, ca) = (points[i].value, points[i].verdict.class);
    let (b, cb) = (points[j].value, points[j].verdict.class);
    // Edge of class `ca` coming from `a`: `lo` is `ca`, `hi` is not.
    let bisect =
        |mut lo: f64, mut hi: f64, class: Class, points: &mut Vec<Point>| -> Result<(f64, f64, Class), Error> {
            let mut beyond = points.iter().find(|p| p.value == hi).map_or(Class::Undecided, |p| p.verdict.class);
            for _ in 0..limits::MAX_BISECTION_STEPS {
                if (hi - lo).abs() <= resolution {
                    break;
                }
                // Halves first: the same value as (lo + hi)/2, without overflow.
                let mid = 0.5 * lo + 0.5 * hi;
                let p = run(setup, axis, mid, horizon)?;
                let c = p.verdict.class;
                points.push(p);
                if c == class {
                    lo = mid;
                } else {
                    hi = mid;
                    beyond = c;
                }
            }
            Ok((lo, hi, beyond))
        };
    let (a_edge, a_beyond, beyond) = bisect(a, b, ca, &mut points)?;
    let mut incomplete = None;
    let b_edge = if beyond == cb {
        a_beyond
    } else {
        // An undecided band: find the edge of `cb` coming from `b` too.
        let (lo, hi, _) = bisect(b, a_beyond, cb, &mut points)?;
        incomplete = Some(format!(
            "runs with {} in ({a_beyond}, {hi}) are undecided even at t = {} (the approach is very slow near the \
             boundary); the critical value is the middle of the bracket",
            axis.name(),
            setup.t_end * ESCALATION[ESCALATION.len() - 1],
        ));
        let _ = lo;
        hi
    };
    let (a, b) = (a_edge, b_edge);
    Ok(Line { points, bracket: Some(((a, ca), (b, cb))), incomplete })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_beyond_the_limits_are_refused() {
        let setup = Setup::epd(0.5, 0.5, &[0.5, 1.0, 0.1, 0.5], 400.0);
        let h = Horizon::default();
        assert!(check(&setup, 0.5, 2.0, 9, 1e-4, &h).is_ok());
        assert!(check(&setup, 0.5, 2.0, limits::MAX_SCAN, 1e-4, &h).is_ok());
        let too_many = check(&setup, 0.5, 2.0, limits::MAX_SCAN + 1, 1e-4, &h);
        assert!(matches!(too_many, Err(Error::ScanPoints { scan, .. }) if scan == limits::MAX_SCAN + 1));
        assert!(matches!(check(&setup, 0.5, 2.0, 1, 1e-4, &h), Err(Error::ScanPoints { scan: 1, .. })));
        let finest = limits::finest_resolution(0.5, 2.0);
        assert!(check(&setup, 0.5, 2.0, 9, finest, &h).is_ok());
        assert!(matches!(check(&setup, 0.5, 2.0, 9, finest * 0.99, &h), Err(Error::ResolutionTooFine { .. })));
        let wide = check(&setup, -1e308, 1e308, 9, 1e300, &h);
        assert!(matches!(wide, Err(Error::InfiniteInterval { interval: Interval::First, .. })), "{wide:?}");
        let long = Setup { t_end: 1e6, ..setup };
        let e = check(&long, 0.5, 2.0, 9, 1e-4, &h).unwrap_err();
        assert!(matches!(e, Error::TooManyChecks { factor: 16.0, .. }), "{e:?}");
        assert!(e.to_string().contains("class checks per run"), "{e}");
    }
}
