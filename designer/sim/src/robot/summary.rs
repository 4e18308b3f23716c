//! What a robot run measured, and `trajectory.csv`.
//!
//! Definitions (all over the output rows):
//! - the *distance* is that of the rear axle `(x, y)` from its goal
//!   ([`Vehicle::goal`]: the origin; with a trailer `(d, 0)`, where the tractor
//!   is when the trailer axle is at the origin); the *heading error* is
//!   `|wrap(θ)|` (with a trailer the larger of `|wrap(θ0)|` and `|wrap(θ1)|`);
//! - the *time to within 1 cm and 1°* is the first row time from which the
//!   distance stays ≤ 1 cm and the heading error ≤ 1° to the end of the run:
//!   the row after the last one outside ("not reached" if the last row is
//!   outside, 0 if no row ever is);
//! - the *path length* is `Σ|(x, y)(t_{k+1}) − (x, y)(t_k)|`;
//! - a *cusp* is a sign change of `v` between rows, ignoring rows where
//!   `|v| ≤ 1e-9·peak |v|` (numerical zeros).

use super::integrate::RobotRun;
use super::model::{Vehicle, wrap};
use crate::simulate::summary::sign_changes;

/// A pose tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Distance (m).
    pub distance: f64,
    /// Heading error (rad).
    pub heading: f64,
}

/// Parked: within 1 cm and 1°.
pub const PARKED: Tolerance = Tolerance { distance: 0.01, heading: std::f64::consts::PI / 180.0 };

/// Close: within 10 cm and 5° (a coarser measure of the approach).
pub const CLOSE: Tolerance = Tolerance { distance: 0.1, heading: 5.0 * std::f64::consts::PI / 180.0 };

/// The distance of the rear axle from its goal.
pub fn distance(robot: Vehicle, q: &[f64]) -> f64 {
    let goal = robot.goal();
    (q[0] - goal[0]).hypot(q[1] - goal[1])
}

/// The heading error (see the module documentation).
pub fn heading_error(robot: Vehicle, q: &[f64]) -> f64 {
    match robot {
        Vehicle::CarTrailer { .. } => wrap(q[2]).abs().max(wrap(q[4]).abs()),
        _ => wrap(q[2]).abs(),
    }
}

/// The first time from which the run stays within `tol` (see the module
/// documentation); `None`: not reached.
pub fn time_within(run: &RobotRun, tol: Tolerance) -> Option<f64> {
    let inside = |q: &[f64]| distance(run.robot, q) <= tol.distance && heading_error(run.robot, q) <= tol.heading;
    match run.rows.iter().rposition(|r| !inside(&r.q)) {
        None => Some(0.0),
        Some(i) if i + 1 < run.rows.len() => Some(run.rows[i + 1].t),
        Some(_) => None,
    }
}

/// Sign changes of `v` (see the module documentation).
pub fn cusps(run: &RobotRun) -> usize {
    let peak = run.rows.iter().map(|r| r.u[0].abs()).fold(0.0, f64::max);
    sign_changes(run.rows.iter().map(|r| r.u[0]), peak)
}

/// The measured outcome of a robot run.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotSummary {
    /// Last time reached.
    pub t_final: f64,
    /// Pose at `t_final`.
    pub final_pose: Vec<f64>,
    /// Distance from the goal at `t = 0`.
    pub initial_distance: f64,
    /// Distance from the goal at `t_final`.
    pub final_distance: f64,
    /// Heading error at `t_final` (rad).
    pub final_heading: f64,
    /// Length of the path of `(x, y)`.
    pub path_length: f64,
    /// `max |v|`.
    pub peak_speed: f64,
    /// `max |ω|` (or `max |ψ|`).
    pub peak_turn: f64,
    /// Sign changes of `v`.
    pub cusps: usize,
    /// Time to within 1 cm and 1° ([`PARKED`]).
    pub parked: Option<f64>,
    /// Time to within 10 cm and 5° ([`CLOSE`]).
    pub close: Option<f64>,
    /// When and why the run ended early.
    pub stop: Option<(f64, String)>,
}

/// A run with no row: the law refused the start pose (an overflow, a pose
/// the generated controller does not take), so there is nothing to measure.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("the run stopped before its first sample: {0}")]
pub struct NotStarted(pub String);

/// A comparison in which some runs stopped before their first sample: one
/// line for all of them, naming the first.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "{count} of {total} runs stopped before their first sample (the first: {law} from start {index}: {why}); nothing written"
)]
pub struct Unstarted {
    /// How many.
    pub count: usize,
    /// Of how many runs.
    pub total: usize,
    /// The first one's law.
    pub law: String,
    /// The first one's start (1-based, as in the tables).
    pub index: usize,
    /// Why it stopped.
    pub why: String,
}

impl Unstarted {
    /// `Ok` of every value when none is `Err`, else the [`Unstarted`] of
    /// the failures (`(law, 0-based start, reason)`), in order.
    pub fn collect<T>(results: Vec<Result<T, (String, usize, NotStarted)>>) -> Result<Vec<T>, Unstarted> {
        let total = results.len();
        let count = results.iter().filter(|r| r.is_err()).count();
        let mut ok = Vec::with_capacity(total - count);
        for r in results {
            match r {
                Ok(v) => ok.push(v),
                Err((law, index, NotStarted(why))) => {
                    return Err(Unstarted { count, total, law, index: index + 1, why });
                }
            }
        }
        Ok(ok)
    }
}

/// Measures `run`; [`NotStarted`] when it has no row.
pub fn summarize(run: &RobotRun) -> Result<RobotSummary, NotStarted> {
    let robot = run.robot;
    let (Some(first), Some(last)) = (run.rows.first(), run.rows.last()) else {
        let why = run.stop.as_ref().map_or_else(|| "no sample".to_string(), |(_, why)| why.clone());
        return Err(NotStarted(why));
    };
    Ok(RobotSummary {
        t_final: last.t,
        final_pose: last.q.clone(),
        initial_distance: distance(robot, &first.q),
        final_distance: distance(robot, &last.q),
        final_heading: heading_error(robot, &last.q),
        path_length: run.rows.windows(2).map(|w| (w[1].q[0] - w[0].q[0]).hypot(w[1].q[1] - w[0].q[1])).sum(),
        peak_speed: run.rows.iter().map(|r| r.u[0].abs()).fold(0.0, f64::max),
        peak_turn: run.rows.iter().map(|r| r.u[1].abs()).fold(0.0, f64::max),
        cusps: cusps(run),
        parked: time_within(run, PARKED),
        close: time_within(run, CLOSE),
        stop: run.stop.clone(),
    })
}

/// A time, or "not reached".
pub fn reached(t: Option<f64>) -> String {
    t.map_or_else(|| "not reached".into(), |t| format!("{t:.2} s"))
}

impl RobotSummary {
    /// The ratio of the final to the initial distance from the goal.
    pub fn ratio(&self) -> f64 {
        self.final_distance / self.initial_distance
    }

    /// The summary for a person (not meant to be parsed).
    pub fn text(&self, robot: Vehicle) -> String {
        let turn = if robot == Vehicle::Unicycle { "|omega|" } else { "|psi| (steering rate)" };
        let mut out = String::new();
        match &self.stop {
            Some((t, why)) => out.push_str(&format!("stopped at t = {}: {why}\n", crate::simulate::limits::value(*t))),
            None => out.push_str(&format!("reached t = {}\n", self.t_final)),
        }
        let pose: Vec<String> =
            robot.pose_names().iter().zip(&self.final_pose).map(|(name, v)| format!("{name} = {v:.6e}")).collect();
        out.push_str(&format!("final pose        {}\n", pose.join(", ")));
        let goal = robot.goal();
        out.push_str(&format!(
            "final pose error  distance {:.3e} m from ({}, {}), heading {:.3e} rad ({:.3} deg)\n",
            self.final_distance,
            goal[0],
            goal[1],
            self.final_heading,
            self.final_heading.to_degrees()
        ));
        out.push_str(&format!(
            "distance ratio    final / initial = {:.3e} / {:.6} = {:.4}\n",
            self.final_distance,
            self.initial_distance,
            self.ratio()
        ));
        out.push_str(&format!("path length       {:.6} m\n", self.path_length));
        out.push_str(&format!("peak |v|          {:.6} m/s\n", self.peak_speed));
        out.push_str(&format!("peak {turn}  {:.6}\n", self.peak_turn));
        out.push_str(&format!("cusps             {} (sign changes of v)\n", self.cusps));
        out.push_str(&format!("within 1 cm, 1 deg  {} (from then to the end of the run)\n", reached(self.parked)));
        out.push_str(&format!("within 10 cm, 5 deg {}\n", reached(self.close)));
        out
    }
}

/// The header of `trajectory.csv`: `t`, the pose, `v,omega` (`omega` is the
/// turn rate of the unicycle, the steering rate `ψ` of the cars).
pub fn header(robot: Vehicle) -> String {
    let mut cols = vec!["t"];
    cols.extend(robot.pose_names());
    cols.extend(["v", "omega"]);
    cols.join(",")
}

/// `trajectory.csv`, row by row into `w` (shortest round-trip numbers).
pub fn write_csv(run: &RobotRun, w: &mut dyn std::io::Write) -> std::io::Result<()> {
    writeln!(w, "{}", header(run.robot))?;
    for r in &run.rows {
        write!(w, "{}", r.t)?;
        for v in r.q.iter().chain(&r.u) {
            write!(w, ",{v}")?;
        }
        writeln!(w)?;
    }
    Ok(())
}

/// `trajectory.csv` of an `epd-park` run: the columns of [`write_csv`] and
/// the supervisor's `mode` (`epd`, `kick`, `approach`, `hold`) that chose the
/// row's inputs.
pub fn write_csv_with_modes(run: &RobotRun, modes: &[&str], w: &mut dyn std::io::Write) -> std::io::Result<()> {
    writeln!(w, "{},mode", header(run.robot))?;
    for (r, mode) in run.rows.iter().zip(modes) {
        write!(w, "{}", r.t)?;
        for v in r.q.iter().chain(&r.u) {
            write!(w, ",{v}")?;
        }
        writeln!(w, ",{mode}")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::integrate::RobotSample;
    use super::*;

    fn run(rows: &[(f64, [f64; 3], f64)]) -> RobotRun {
        RobotRun {
            robot: Vehicle::Unicycle,
            rows: rows.iter().map(|(t, q, v)| RobotSample { t: *t, q: q.to_vec(), u: [*v, 0.0] }).collect(),
            stop: None,
        }
    }

    #[test]
    fn reaching_means_staying_within() {
        let r = run(&[
            (0.0, [1.0, 0.0, 0.0], 1.0),
            (1.0, [0.005, 0.0, 0.0], -1.0),
            (2.0, [0.02, 0.0, 0.0], 0.0),
            (3.0, [0.0, 0.005, 0.001], 1e-12),
            (4.0, [0.0, 0.001, 0.0], 2.0),
        ]);
        assert_eq!(time_within(&r, PARKED), Some(3.0), "it left the band at t = 2");
        assert_eq!(cusps(&r), 2, "1 → −1 → (0, 1e-12 ignored) → 2");
        let s = summarize(&r).expect("rows");
        assert!((s.path_length - (0.995 + 0.015 + 0.02f64.hypot(0.005) + 0.004)).abs() < 1e-12);
        assert_eq!(s.peak_speed, 2.0);
        let r = run(&[(0.0, [0.0, 0.0, 0.0], 0.0), (1.0, [0.0, 0.0, 0.05], 0.0)]);
        assert_eq!(time_within(&r, PARKED), None, "heading 0.05 rad > 1°: not reached");
        assert_eq!(time_within(&r, CLOSE), Some(0.0));
    }

    #[test]
    fn headers_per_robot() {
        assert_eq!(header(Vehicle::Unicycle), "t,x,y,theta,v,omega");
        assert_eq!(header(Vehicle::Car { wheelbase: 1.0 }), "t,x,y,theta,phi,v,omega");
        assert_eq!(header(Vehicle::CarTrailer { wheelbase: 1.0, hitch: 1.0 }), "t,x,y,theta,phi,theta1,v,omega");
    }
}
