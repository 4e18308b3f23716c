//! Integration of the closed loop `ẋ = S(x)·k(t, x + noise)` with the solvers
//! of the `ode_solvers` crate:
//!
//! - without noise, adaptive Dormand–Prince 5(4) ([`ode_solvers::Dopri5`]),
//!   segment by segment between the output times, so every output row is a
//!   solver point (no interpolation) and the last row is exactly at `t_end`;
//! - with held noise, classic fixed-step Runge–Kutta 4 ([`ode_solvers::Rk4`]),
//!   one hold interval at a time, with a step that divides the interval, so no
//!   step straddles a jump of the measured signal.
//!
//! The state is augmented with `c`, `ċ = |u|²`, so the control effort `∫|u|² dt`
//! is integrated to the same accuracy as the state. A run stops (it does not
//! crash) when the state leaves `f64` or grows past a bound, or when the solver
//! gives up (step size underflow near a singularity of the law); the time and
//! the last good state are reported.

use std::cell::RefCell;

use ode_solvers::dop_shared::{IntegrationError, OutputType, System};
use ode_solvers::{DVector, Dopri5, Rk4};

use super::controller::{ChainedLaw, plant};
use super::noise::Noise;

/// Error tolerances and limits of the adaptive method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance per step.
    pub rtol: f64,
    /// Absolute tolerance per step.
    pub atol: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances { rtol: 1e-10, atol: 1e-12 }
    }
}

/// The adaptive Dormand–Prince 5(4) stepper of one output segment `[a, b]`
/// from `y`, with the settings every simulation here uses: steps of at most
/// `b − a`, the first one `h` (the step the previous segment ended with,
/// shortened to `b − a`; `0`: the solver picks it), at most 100 000 steps,
/// only the solver's own points as output.
pub(crate) fn dopri5<S: System<f64, DVector<f64>>>(
    system: S,
    (a, b): (f64, f64),
    y: DVector<f64>,
    tolerances: Tolerances,
    h: f64,
) -> Dopri5<f64, DVector<f64>, S> {
    let h_max = b - a;
    let h0 = if h > 0.0 { h.min(h_max) } else { 0.0 };
    Dopri5::from_param(
        system,
        a,
        b,
        h_max,
        y,
        tolerances.rtol,
        tolerances.atol,
        0.9,
        0.04,
        0.2,
        10.0,
        h_max,
        h0,
        100_000,
        u32::MAX,
        OutputType::Sparse,
    )
}

/// The last step a segment took (its last two points), to start the next
/// segment with; `h` when it took none.
pub(crate) fn last_step(times: &[f64], h: f64) -> f64 {
    match times {
        [.., s, t] => t - s,
        _ => h,
    }
}

/// How the loop is integrated.
#[derive(Clone, Debug, PartialEq)]
pub enum Method {
    /// Adaptive Dormand–Prince 5(4), output every `dt_out` (the last interval
    /// is shortened so the last row is at `t_end`).
    Adaptive {
        /// Tolerances.
        tolerances: Tolerances,
        /// Output interval.
        dt_out: f64,
    },
    /// Fixed-step RK4 with held measurement noise; output at the hold
    /// boundaries, every `every`-th one, and at `t_end`.
    Held {
        /// The noise.
        noise: Noise,
        /// Nominal RK4 step; it is shortened to divide each hold interval.
        step: f64,
        /// Output every this many hold intervals.
        every: usize,
    },
}

/// One output row: time, true state, and the control applied from then on
/// (computed from the measured state).
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time.
    pub t: f64,
    /// True state.
    pub x: Vec<f64>,
    /// Applied control.
    pub u: [f64; 2],
}

/// Why a run ended before `t_end`.
#[derive(Clone, Debug, PartialEq)]
pub struct Stop {
    /// Time of the last good state.
    pub t: f64,
    /// The last good state.
    pub x: Vec<f64>,
    /// What happened.
    pub reason: String,
}

/// The integrated run.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// Output rows, from `t = 0` to `t_end` (or to the stop).
    pub samples: Vec<Sample>,
    /// `∫|u|² dt` over the run (the augmented state).
    pub effort: f64,
    /// Accepted solver steps.
    pub steps: usize,
    /// Set when the run ended early.
    pub stop: Option<Stop>,
}

/// The closed loop on one segment, with a fixed measurement offset.
struct Segment<'a> {
    law: &'a ChainedLaw,
    n: usize,
    offset: &'a [f64],
    bound: f64,
    measured: RefCell<Vec<f64>>,
    broke: &'a RefCell<Option<String>>,
}

impl Segment<'_> {
    fn control(&self, t: f64, x: &[f64]) -> [f64; 2] {
        if self.offset.iter().all(|v| *v == 0.0) {
            return self.law.control(t, x);
        }
        let mut m = self.measured.borrow_mut();
        m.clear();
        m.extend(x.iter().zip(self.offset).map(|(a, b)| a + b));
        self.law.control(t, &m)
    }
}

impl System<f64, DVector<f64>> for Segment<'_> {
    fn system(&self, t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let x = &y.as_slice()[..self.n];
        let u = self.control(t, x);
        let d = dy.as_mut_slice();
        plant(x, u, &mut d[..self.n]);
        d[self.n] = u[0] * u[0] + u[1] * u[1];
    }

    fn solout(&mut self, _t: f64, y: &DVector<f64>, _dy: &DVector<f64>) -> bool {
        let x = &y.as_slice()[..self.n];
        let mut broke = self.broke.borrow_mut();
        if x.iter().any(|v| !v.is_finite()) {
            *broke = Some("the state left f64 (not finite)".into());
        } else if norm(x) > self.bound {
            *broke = Some(format!("|x| exceeded the blow-up bound {:e}", self.bound));
        }
        broke.is_some()
    }
}

/// Euclidean norm.
pub fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// Integrates the loop of `law` from `x0` over `[0, t_end]`; a run that
/// blows up (|x| > `bound` or not finite) or that the solver cannot continue
/// ends early with [`Trajectory::stop`] set.
pub fn integrate(law: &ChainedLaw, x0: &[f64], t_end: f64, method: &Method, bound: f64) -> Trajectory {
    integrate_until(law, x0, t_end, method, bound, &|_, _| false)
}

/// As [`integrate`], but the run also ends (without a [`Stop`]) at the first
/// output row where `done(t, x)` holds; that row is the last one.
pub fn integrate_until(
    law: &ChainedLaw,
    x0: &[f64],
    t_end: f64,
    method: &Method,
    bound: f64,
    done: &dyn Fn(f64, &[f64]) -> bool,
) -> Trajectory {
    run(law, x0, t_end, method, bound, done, Rows::All)
}

/// As [`integrate_until`], but only the first and the last row are kept
/// ([`Trajectory::samples`] has at most two), so memory does not grow with
/// the number of output rows (the sweeps, which classify the final state).
pub fn integrate_until_final(
    law: &ChainedLaw,
    x0: &[f64],
    t_end: f64,
    method: &Method,
    bound: f64,
    done: &dyn Fn(f64, &[f64]) -> bool,
) -> Trajectory {
    run(law, x0, t_end, method, bound, done, Rows::FirstAndLast)
}

/// Which output rows a run keeps.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Rows {
    All,
    FirstAndLast,
}

impl Rows {
    fn push(self, samples: &mut Vec<Sample>, sample: Sample) {
        if self == Rows::FirstAndLast && samples.len() == 2 {
            samples[1] = sample;
        } else {
            samples.push(sample);
        }
    }
}

/// The segments of a run, computed one at a time (no list proportional to
/// their number is ever allocated), and the measurement offset of each.
struct Segments {
    count: usize,
    t_end: f64,
    /// With noise: the hold intervals, one sample each, drawn in order.
    /// Without: `[t_end·i/count, t_end·(i+1)/count]`, no offset.
    noise: Option<(Noise, super::noise::Samples)>,
}

impl Segments {
    fn new(method: &Method, n: usize, t_end: f64) -> Segments {
        match method {
            Method::Adaptive { dt_out, .. } => {
                Segments { count: super::limits::intervals(t_end, *dt_out) as usize, t_end, noise: None }
            }
            Method::Held { noise, .. } => {
                Segments { count: noise.count(t_end), t_end, noise: Some((*noise, noise.stream(n))) }
            }
        }
    }

    fn get(&self, i: usize) -> (f64, f64) {
        match &self.noise {
            None => {
                let time = |i: usize| self.t_end * (i as f64 / self.count as f64);
                (time(i), time(i + 1))
            }
            Some((noise, _)) => noise.interval(i, self.count, self.t_end),
        }
    }

    /// The offset of the next segment (zeros without noise).
    fn next_offset(&mut self, n: usize) -> Vec<f64> {
        match &mut self.noise {
            None => vec![0.0; n],
            Some((_, samples)) => samples.next_sample(),
        }
    }
}

fn run(
    law: &ChainedLaw,
    x0: &[f64],
    t_end: f64,
    method: &Method,
    bound: f64,
    done: &dyn Fn(f64, &[f64]) -> bool,
    rows: Rows,
) -> Trajectory {
    let n = x0.len();
    let mut segments = Segments::new(method, n, t_end);
    let count = segments.count;
    let every = match method {
        Method::Adaptive { .. } => 1,
        Method::Held { every, .. } => (*every).max(1),
    };
    let applied = |offset: &[f64], t: f64, x: &[f64]| {
        let measured: Vec<f64> = x.iter().zip(offset).map(|(a, b)| a + b).collect();
        law.control(t, &measured)
    };
    // The offset of the segment being integrated; at its end, the next one's.
    let mut offset = segments.next_offset(n);
    let mut y = DVector::from_iterator(n + 1, x0.iter().copied().chain(std::iter::once(0.0)));
    let mut samples = vec![Sample { t: 0.0, x: x0.to_vec(), u: applied(&offset, 0.0, x0) }];
    let mut steps = 0;
    let mut h: f64 = 0.0;
    for i in 0..count {
        let (a, b) = segments.get(i);
        let broke = RefCell::new(None);
        let system =
            Segment { law, n, offset: &offset, bound, measured: RefCell::new(Vec::with_capacity(n)), broke: &broke };
        let (outcome, times, states) = match method {
            Method::Adaptive { tolerances, .. } => {
                let mut stepper = dopri5(system, (a, b), y.clone(), *tolerances, h);
                let outcome = stepper.integrate().map(|s| s.accepted_steps as usize);
                let (t, x) = stepper.results().get();
                (outcome, t.clone(), x.clone())
            }
            Method::Held { step, .. } => {
                let m = (((b - a) / step) * (1.0 - 1e-12)).ceil().max(1.0);
                let hk = (b - a) / m;
                // Rk4 takes ceil((end − a)/h) steps: ask for m − ½ steps' worth to get exactly m.
                let mut stepper = Rk4::new(system, a, y.clone(), a + (m - 0.5) * hk, hk);
                let outcome = stepper.integrate().map(|s| s.accepted_steps as usize);
                let (t, x) = stepper.results().get();
                (outcome, t.clone(), x.clone())
            }
        };
        let last = states.last().cloned().unwrap_or_else(|| y.clone());
        h = last_step(&times, h);
        let reason = match (outcome, broke.take()) {
            (_, Some(why)) => Some(why),
            (Err(IntegrationError::StepSizeUnderflow { .. }), None) => Some(
                "step size underflow (the law is singular or overflows here, or the span is below the smallest step)"
                    .into(),
            ),
            (Err(e), None) => Some(format!("the solver gave up: {e}")),
            (Ok(count), None) => {
                steps += count;
                None
            }
        };
        if let Some(reason) = reason {
            // Report the last state that is finite and inside the bound.
            let good = states
                .iter()
                .zip(&times)
                .rev()
                .find(|(s, _)| {
                    let x = &s.as_slice()[..n];
                    x.iter().all(|v| v.is_finite()) && norm(x) <= bound
                })
                .map(|(s, t)| (s.clone(), *t))
                .unwrap_or((y.clone(), a));
            let x: Vec<f64> = good.0.as_slice()[..n].to_vec();
            if good.1 > samples.last().map_or(-1.0, |s| s.t) {
                rows.push(&mut samples, Sample { t: good.1, x: x.clone(), u: applied(&offset, good.1, &x) });
            }
            return Trajectory { samples, effort: good.0[n], steps, stop: Some(Stop { t: good.1, x, reason }) };
        }
        y = last;
        let at_end = i + 1 == count;
        if !at_end {
            offset = segments.next_offset(n);
        }
        if at_end || (i + 1) % every == 0 {
            let x: Vec<f64> = y.as_slice()[..n].to_vec();
            let t = if at_end { t_end } else { b };
            let finished = done(t, &x);
            rows.push(&mut samples, Sample { t, u: applied(&offset, t, &x), x });
            if finished {
                break;
            }
        }
    }
    Trajectory { samples, effort: y[n], steps, stop: None }
}

#[cfg(test)]
mod tests {
    use super::super::controller::Implementation;
    use super::super::kind::LawKind;
    use super::*;

    #[test]
    fn adaptive_run_ends_exactly_at_t_end_and_keeps_v_decreasing() {
        let law = ChainedLaw::new(LawKind::Epd, 3, 5.0, 0.5, Implementation::Auto).unwrap();
        let method = Method::Adaptive { tolerances: Tolerances::default(), dt_out: 0.1 };
        let run = integrate(&law, &[3.0, 2.0, 2.0], 2.05, &method, 1e6);
        assert!(run.stop.is_none());
        assert_eq!(run.samples.last().unwrap().t, 2.05);
        assert_eq!(run.samples.len(), 22);
        let v = |x: &[f64]| {
            let hs = 0.5 * (x[0] * x[0] + x[1] * x[1]) - 0.5;
            0.5 * hs * hs + 0.5 * x[2] * x[2]
        };
        for w in run.samples.windows(2) {
            assert!(v(&w[1].x) <= v(&w[0].x) + 1e-9, "V̇ = −Q ≤ 0 along the run");
        }
        assert!(run.effort > 0.0);
    }

    #[test]
    fn effort_is_the_integral_of_the_squared_control() {
        // Pomet's law from x = 0 is identically zero; from a point it is not.
        // Compare the augmented integral with a fine trapezoid of the rows.
        let law = ChainedLaw::new(LawKind::Pomet, 3, 1.0, 0.0, Implementation::Auto).unwrap();
        let method = Method::Adaptive { tolerances: Tolerances::default(), dt_out: 0.001 };
        let run = integrate(&law, &[1.0, 0.5, -0.5], 3.0, &method, 1e6);
        let trapezoid: f64 = run
            .samples
            .windows(2)
            .map(|w| {
                let f = |u: [f64; 2]| u[0] * u[0] + u[1] * u[1];
                0.5 * (w[1].t - w[0].t) * (f(w[0].u) + f(w[1].u))
            })
            .sum();
        assert!((run.effort - trapezoid).abs() < 1e-5 * run.effort, "{} vs {trapezoid}", run.effort);
    }

    #[test]
    fn held_noise_rows_are_at_hold_boundaries_and_the_run_is_reproducible() {
        let law = ChainedLaw::new(LawKind::Epd, 3, 1.0, 0.0, Implementation::Auto).unwrap();
        let method = Method::Held { noise: Noise { amplitude: 0.1, dt: 0.01, seed: 3 }, step: 0.001, every: 10 };
        let a = integrate(&law, &[3.0, 2.0, 2.0], 1.005, &method, 1e6);
        let b = integrate(&law, &[3.0, 2.0, 2.0], 1.005, &method, 1e6);
        assert_eq!(a, b);
        let t: Vec<f64> = a.samples.iter().map(|s| s.t).collect();
        assert_eq!(t.len(), 12);
        assert!((t[1] - 0.1).abs() < 1e-12 && *t.last().unwrap() == 1.005);
    }

    #[test]
    fn keeping_only_the_final_row_integrates_the_same_run() {
        let law = ChainedLaw::new(LawKind::Epd, 4, 0.5, 0.5, Implementation::Auto).unwrap();
        let method = Method::Adaptive { tolerances: Tolerances::default(), dt_out: 0.5 };
        let done = |_: f64, x: &[f64]| x[1].abs() < 1e-3;
        let all = integrate_until(&law, &[0.5, 1.0, 0.1, 2.0], 50.0, &method, 1e6, &done);
        let last = integrate_until_final(&law, &[0.5, 1.0, 0.1, 2.0], 50.0, &method, 1e6, &done);
        assert!(all.samples.len() > 2);
        assert_eq!(last.samples, [all.samples[0].clone(), all.samples.last().unwrap().clone()]);
        assert_eq!((last.effort, last.steps), (all.effort, all.steps));
    }

    #[test]
    fn a_singular_law_stops_the_run_with_time_and_state() {
        // Astolfi's law from x1 = 0: u2 = p3·x3/0 is infinite at once.
        let law = ChainedLaw::new(LawKind::Astolfi, 3, 1.0, 0.0, Implementation::Auto).unwrap();
        let method = Method::Adaptive { tolerances: Tolerances::default(), dt_out: 0.01 };
        let run = integrate(&law, &[0.0, 1.0, 1.0], 1.0, &method, 1e6);
        let stop = run.stop.expect("stopped");
        assert!(stop.t < 1.0 && stop.x.iter().all(|v| v.is_finite()), "{stop:?}");
    }
}
