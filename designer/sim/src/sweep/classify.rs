//! Where a run ends: the target set, the undesired invariant set of
//! Proposition 4, or (when the horizon is too short to tell) undecided.
//!
//! - **target**: `√(2V) ≤ target_tol`, i.e. `|Hs| ≤ target_tol` and
//!   `|x3| ≤ target_tol`. Since `V̇ = −Q ≤ 0` (eq. (dotv)) this then holds for
//!   all later times: the run stops as soon as it is certified.
//! - **undesired set** `{x2 = 0, w = 0, x3 ≠ 0, Hs ≠ 0}` with
//!   `w = x1 + x3x4 + … + x(n−1)xn` (READING.md): `|x2| ≤ set_tol`,
//!   `|w| ≤ set_tol`, `Hs ≥ away_tol` and `|x3| ≥ away_tol`. Near the set,
//!   `ẋ2 = x3·w − γHs·x2` and `ẇ = −x2·x3·(1 + O(x2))`, a linear system with
//!   trace `−γHs` and determinant `x3²(1 + x3²) > 0`: for `Hs > 0` the set
//!   attracts, so a run found there stays there (for `Hs < 0` it repels, and
//!   such a run is not classified as ending there).
//!
//!   Convergence to the set is slow (the slow eigenvalue is about
//!   `x3²/(γHs)`), so for n = 4 a run is also classified *undesired* as soon
//!   as it is **certified** not to reach the target: with
//!   `E = (1 + x3²)·x2² + w²` one has exactly, along the closed loop,
//!   `Ė = −2x2²·[x2²x3² + γHs(1 + x3²) + w·x3·x4]`, and with `Hs(t) = Hs(T)·e^{−γI(t)}`,
//!   `I(t) = ∫_T^t x2²`, `|x3(t)| ≤ |x3(T)|`, `|x4| ≤ √(2(Hs(T) + β))` and `|w| ≤ √E(T)`,
//!   a bootstrap gives `I(∞) ≤ I*`: then `Hs(∞) ≥ Hs(T)·e^{−γI*} ≥ away_tol`
//!   (and `|x3(∞)| ≥ |x3(T)|·e^{−I*} > 0`), so the run ends with `x2 → 0`
//!   (`∫x2² < ∞`) and `Hs ≠ 0`: not at the target (see [`not_reaching_target`]).
//! - **undecided**: neither by the horizon.

use crate::error::Error;
use crate::simulate::integrate::{Method, integrate_until_final};
use crate::simulate::summary::{lyapunov, partial_energy};
use crate::simulate::{Kind, Setup};

/// The tolerances of the classification.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Criteria {
    /// Target when `√(2V) ≤ target_tol`.
    pub target_tol: f64,
    /// Undesired set when `|x2|, |w| ≤ set_tol` …
    pub set_tol: f64,
    /// … and `Hs, |x3| ≥ away_tol`.
    pub away_tol: f64,
}

impl Default for Criteria {
    fn default() -> Self {
        Criteria { target_tol: 1e-4, set_tol: 1e-6, away_tol: 1e-3 }
    }
}

/// The class of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Class {
    /// Reached the target set.
    Target,
    /// Ended in the undesired invariant set.
    Undesired,
    /// The horizon was too short to tell.
    Undecided,
}

impl Class {
    /// The word used in output.
    pub fn word(self) -> &'static str {
        match self {
            Class::Target => "target",
            Class::Undesired => "undesired",
            Class::Undecided => "undecided",
        }
    }
}

/// The verdict on one run, with the numbers it rests on.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// The class.
    pub class: Class,
    /// When it was decided (or the horizon).
    pub t: f64,
    /// `Hs` then.
    pub hs: f64,
    /// `x3` then.
    pub x3: f64,
    /// `x2` then.
    pub x2: f64,
    /// `w = x1 + x3x4 + … + x(n−1)xn` then.
    pub w: f64,
    /// Set when the integration itself stopped early (blow-up): undecided.
    pub stopped: Option<String>,
}

impl Verdict {
    /// The CSV columns [`Verdict::csv_fields`] fills.
    pub const CSV_COLUMNS: &'static str = "class,t,Hs,x3,x2,w";

    /// `class,t,Hs,x3,x2,w` of this verdict, for a CSV row.
    pub fn csv_fields(&self) -> String {
        format!("{},{},{},{},{},{}", self.class.word(), self.t, self.hs, self.x3, self.x2, self.w)
    }

    /// One line: class, time and the numbers.
    pub fn line(&self) -> String {
        let stop = self.stopped.as_deref().map(|s| format!("; stopped: {s}")).unwrap_or_default();
        format!(
            "{} at t = {:.6} (Hs = {:.3e}, x3 = {:.3e}, x2 = {:.3e}, w = {:.3e}){stop}",
            self.class.word(),
            self.t,
            self.hs,
            self.x3,
            self.x2,
            self.w
        )
    }
}

/// `w = x1 + Σ_{k=4..n} x(k−1)·xk`, the second coordinate that vanishes on the undesired set.
pub fn w(x: &[f64]) -> f64 {
    x[0] + (3..x.len()).map(|k| x[k - 1] * x[k]).sum::<f64>()
}

/// For n = 4: lower bounds `(Hs(∞), |x3(∞)|)` certified from the state `x`
/// at some time (module documentation), if the bootstrap closes.
pub fn not_reaching_target(x: &[f64], gamma: f64, beta: f64) -> Option<(f64, f64)> {
    if x.len() != 4 {
        return None;
    }
    let hs = partial_energy(x) - beta;
    let (x2, x3) = (x[1], x[2].abs());
    if hs <= 0.0 || x3 == 0.0 {
        return None;
    }
    let e = (1.0 + x3 * x3) * x2 * x2 + w(x).powi(2);
    let x4_max = (2.0 * (hs + beta)).sqrt();
    let cross = e.sqrt() * x3 * x4_max;
    let m = |i: f64| gamma * hs * (-gamma * i).exp() - cross;
    if m(0.0) <= 0.0 {
        return None;
    }
    // Candidate: twice the first estimate; it closes when E/(2m(I*)) < I*.
    let candidate = e / m(0.0);
    let closes = m(candidate) > 0.0 && e / (2.0 * m(candidate)) < candidate;
    closes.then(|| (hs * (-gamma * candidate).exp(), x3 * (-candidate).exp()))
}

/// The class of the state `x` (or `None`: not yet decided).
pub fn decide(x: &[f64], gamma: f64, beta: f64, c: &Criteria) -> Option<Class> {
    let hs = partial_energy(x) - beta;
    if (2.0 * lyapunov(x, beta)).sqrt() <= c.target_tol {
        return Some(Class::Target);
    }
    if x[1].abs() <= c.set_tol && w(x).abs() <= c.set_tol && hs >= c.away_tol && x[2].abs() >= c.away_tol {
        return Some(Class::Undesired);
    }
    if let Some((hs_inf, _)) = not_reaching_target(x, gamma, beta)
        && hs_inf >= c.away_tol
    {
        return Some(Class::Undesired);
    }
    None
}

/// Integrates `setup` (EPD) until its class is decided or the horizon is reached.
/// Output rows every `check_every` seconds are where the class is checked.
pub fn classify(setup: &Setup, criteria: &Criteria, check_every: f64) -> Result<Verdict, Error> {
    if setup.kind != Kind::Epd {
        return Err(Error::NotEpd { kind: setup.kind });
    }
    setup.validate()?;
    let law = setup.law()?;
    crate::sweep::Horizon { criteria: *criteria, check_every }.check_count(setup.t_end, 1.0)?;
    let method = Method::Adaptive { tolerances: setup.tolerances, dt_out: check_every.min(setup.t_end) };
    let (gamma, beta) = (setup.gamma, setup.beta);
    let run = integrate_until_final(&law, &setup.x0, setup.t_end, &method, setup.blow_up, &|_, x| {
        decide(x, gamma, beta, criteria).is_some()
    });
    let last = run.samples.last().expect("a run has its initial row");
    let class = if run.stop.is_some() {
        Class::Undecided
    } else {
        decide(&last.x, gamma, beta, criteria).unwrap_or(Class::Undecided)
    };
    Ok(Verdict {
        class,
        t: last.t,
        hs: partial_energy(&last.x) - beta,
        x3: last.x[2],
        x2: last.x[1],
        w: w(&last.x),
        stopped: run.stop.map(|s| s.reason),
    })
}
