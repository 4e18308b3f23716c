//! A line sweep: vary one parameter between two values, classify a coarse
//! scan in parallel, then bisect the first change from one decided class to
//! the other (target ↔ undesired set) down to a resolution. An undecided run
//! is never guessed: it ends the bisection and the bracket so far is reported.

use rayon::prelude::*;

use super::classify::{Class, Verdict, classify};
use super::{Axis, Horizon};
use crate::simulate::Setup;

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

fn run(setup: &Setup, axis: Axis, v: f64, horizon: &Horizon) -> Result<Point, String> {
    let verdict = classify(&axis.apply(setup, v), &horizon.criteria, horizon.check_every)?;
    Ok(Point { value: v, verdict })
}

/// Sweeps `axis` over `[from, to]`: `scan` points in parallel, then bisection
/// to `resolution`.
pub fn sweep(
    setup: &Setup,
    axis: Axis,
    from: f64,
    to: f64,
    scan: usize,
    resolution: f64,
    horizon: &Horizon,
) -> Result<Line, String> {
    let scan = scan.max(2);
    let values: Vec<f64> = (0..scan).map(|i| from + (to - from) * (i as f64 / (scan - 1) as f64)).collect();
    // Validate once up front so a bad value is one error, not one per point.
    axis.apply(setup, from).validate()?;
    axis.apply(setup, to).validate()?;
    let mut points: Vec<Point> =
        values.par_iter().map(|&v| run(setup, axis, v, horizon)).collect::<Result<Vec<_>, String>>()?;
    let decided = |c: Class| c != Class::Undecided;
    let change = points.windows(2).position(|w| {
        let (a, b) = (w[0].verdict.class, w[1].verdict.class);
        decided(a) && decided(b) && a != b
    });
    let Some(i) = change else {
        return Ok(Line { points, bracket: None, incomplete: None });
    };
    let (mut a, ca) = (points[i].value, points[i].verdict.class);
    let (mut b, cb) = (points[i + 1].value, points[i + 1].verdict.class);
    let mut incomplete = None;
    while (b - a).abs() > resolution {
        let mid = 0.5 * (a + b);
        let p = run(setup, axis, mid, horizon)?;
        let class = p.verdict.class;
        points.push(p);
        if class == ca {
            a = mid;
        } else if class == cb {
            b = mid;
        } else {
            incomplete = Some(format!(
                "{} = {mid} is undecided by t = {} (horizon too short near the boundary); bracket left at width {:e}",
                axis.name(),
                setup.t_end,
                (b - a).abs()
            ));
            break;
        }
    }
    Ok(Line { points, bracket: Some(((a, ca), (b, cb))), incomplete })
}
